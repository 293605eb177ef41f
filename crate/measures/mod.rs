//! What a rider and a tyre feel: ride comfort (ISO 2631-1), suspension travel and tyre load
//! (`ride`), and one transient run with its ride measures (`record`); and what a road is like:
//! its PSD, ISO 8608 class, IRI and left/right coherence (`road_rating`).

pub mod record;
pub mod ride;
pub mod road_rating;
