//! Text for readers: the step-by-step derivation with the paper's errata (`derivation`) and the
//! writer of numbers shared by messages and equations (`numfmt`).

pub mod derivation;
pub mod numfmt;
