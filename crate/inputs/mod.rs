//! What the road does to the wheels: signals per wheel (`signals`) and ISO 8608 random profiles
//! (`road`).

pub mod road;
pub mod signals;
