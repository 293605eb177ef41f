//! Text for readers: the step-by-step derivation with the paper's errata (`derivation`), the
//! symbolic matrices as LaTeX and plain text (`matrices`) and the writer of numbers shared by
//! messages and equations (`numfmt`).

pub mod derivation;
pub mod matrices;
pub mod numfmt;
