//! What the road does to the wheels: signals per wheel (`signals`), ISO 8608 random profiles and
//! the coherence of two tracks (`road`), measured profiles (`profile`), and road events met by the
//! whole car, built into the four wheels' signals (`road_events`: a bump, a pothole, a random
//! road, a measured profile).

pub mod profile;
pub mod road;
pub mod road_events;
pub mod signals;
