//! What the model answers: natural and damped modes, the paper's matrix iteration and each mode's
//! identity (`modal`), steady-state frequency response, forced shape and road-speed response
//! (`frf`, and the paper's RK4 method in `frf_rk4`), the state space and its integrators
//! (`statespace`, `transient`), the car at rest under gravity (`statics`), the ride on a random road
//! in the frequency domain (`spectral`), and the quarter- and half-car reductions (`reduced`).

pub mod control;
pub mod frf;
pub mod frf_rk4;
pub mod modal;
pub mod reduced;
pub mod spectral;
pub mod statespace;
pub mod statics;
pub mod transient;
