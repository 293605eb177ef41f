//! What a rider and a tyre feel: ride comfort (ISO 2631-1), suspension travel and tyre load
//! (`ride`), one transient run with its ride measures (`record`), a recorded ride evaluated and
//! read against the model (`vibration`); and what a road is like: its PSD, ISO 8608 class, IRI
//! and left/right coherence (`road_rating`). The frequency weightings they apply are the layer
//! below, `crate::weighting`, which the analyses share.

pub mod record;
pub mod ride;
pub mod road_rating;
pub mod vibration;
