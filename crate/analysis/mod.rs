//! What the model answers: natural and damped modes and the paper's matrix iteration (`modal`),
//! steady-state frequency response (`frf`, and the paper's RK4 method in `frf_rk4`), the state
//! space and its integrators (`statespace`, `transient`), and the quarter- and half-car
//! reductions (`reduced`).

pub mod frf;
pub mod frf_rk4;
pub mod modal;
pub mod reduced;
pub mod spectral;
pub mod statespace;
pub mod transient;
