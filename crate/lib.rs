//! The 7-degree-of-freedom full-car suspension model of Bala Raju and Venkatachalam: the model as
//! data, symbolic and numeric assembly of its matrices, modal analysis, frequency and transient
//! response, road inputs and ride measures. The core is plain Rust; `wasm` is the only module that
//! knows about JavaScript.

pub mod assembly;
pub mod derivation;
pub mod error;
pub mod frf;
pub mod frf_rk4;
pub mod modal;
pub mod model;
pub mod numfmt;
pub mod params;
pub mod presets;
pub mod reduced;
pub mod ride;
pub mod road;
pub mod signals;
pub mod statespace;
pub mod symbolic;
pub mod transient;

#[cfg(target_arch = "wasm32")]
pub mod wasm;

pub use assembly::System;
pub use error::ModelError;
pub use params::Parameters;
