//! What a rider and a tyre feel: ride comfort (ISO 2631-1), suspension travel and tyre load
//! (`ride`), and one transient run with its ride measures (`record`).

pub mod record;
pub mod ride;
