//! What the road does to the wheels: signals per wheel (`signals`), ISO 8608 random profiles
//! (`road`), and road events met by the whole car, built into the four wheels' signals
//! (`road_events`: a bump, a pothole, a random road).

pub mod road;
pub mod road_events;
pub mod signals;
