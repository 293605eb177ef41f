//! The 7-degree-of-freedom full-car suspension model of Bala Raju and Venkatachalam: the model as
//! data, symbolic and numeric assembly of its matrices, modal analysis, frequency and transient
//! response, road inputs and ride measures. The core is plain Rust; `wasm` is the only module that
//! knows about JavaScript.
//!
//! The folders are the layers: `model` (the car as data, its parameters, symbolic algebra and
//! assembly), `analysis` (modes, frequency and transient responses, reduced models), `inputs`
//! (road signals, profiles and road events), `measures` (ride comfort, road holding and road
//! ratings), `spectrum` (the FFT and Welch's spectra), `text` (the derivation), and `wasm`, the
//! boundary. Imports run one way, from the boundary down: `measures` reads `analysis`, which reads
//! `inputs` and `model`; `text` reads `model` only (the caller hands it the analyses' numbers).
//! Below them all: `weighting` (the ISO 8041-1 frequency weightings, the measures of a weighted
//! signal and the ISO 2631-1 comfort bands, which the analyses and the measures share), `linalg`
//! (the small linear algebra and the matrix exponential), `error` (the one error type) and
//! `numfmt` (how messages and equations write numbers). Between the boundary and the analyses,
//! `options` turns a caller's input (a value tree) into each analysis' typed options, naming every
//! refusal by the caller's field path, `output` lays out each result in the JS API's names, and
//! `info` says the model's whole vocabulary to the page (`modelInfo()`: parameters, coordinates and
//! their roles, wheels, signal kinds, roads, ranges), reading every layer and read by none.

pub mod analysis;
pub mod error;
pub mod info;
pub mod inputs;
pub mod linalg;
pub mod measures;
pub mod model;
pub mod numfmt;
pub mod options;
pub mod output;
pub mod spectrum;
pub mod text;
pub mod weighting;

#[cfg(target_arch = "wasm32")]
pub mod wasm;

pub use error::ModelError;
pub use model::assembly::System;
pub use model::params::Parameters;
