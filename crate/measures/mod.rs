//! What a rider and a tyre feel: ride comfort (ISO 2631-1), suspension travel and tyre load
//! (`ride`), one transient run with its ride measures (`record`), the frequency weightings of
//! ISO 8041-1 and the measures of a weighted signal (`weighting`), and a recorded ride evaluated
//! and read against the model (`vibration`).

pub mod record;
pub mod ride;
pub mod vibration;
pub mod weighting;
