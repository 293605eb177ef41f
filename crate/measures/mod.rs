//! What a rider and a tyre feel: ride comfort (ISO 2631-1), suspension travel and tyre load.

pub mod ride;
