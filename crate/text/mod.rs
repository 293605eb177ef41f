//! Text for readers: the step-by-step derivation with the paper's errata (`derivation`), the
//! symbolic matrices as LaTeX and plain text (`matrices`). Numbers are written by
//! [`crate::numfmt`], which messages and the model share.

pub mod derivation;
pub mod matrices;
