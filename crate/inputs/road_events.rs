//! Road events met by the whole car, built into the four wheels' signals: a bump or pothole, or a
//! two-track ISO 8608 random road. Each checks the numbers it is given and names them as `road.*`,
//! including the limits that only the car's wheelbase decides (when the rear wheels arrive).

use super::road::{class_gd0, track_seeds, RoadProfile};
use super::signals::{self, BumpShape, Sides, WheelSignals, MAX_SIGNAL_TIME};
use crate::error::ModelError;
use std::sync::Arc;

/// A bump of `length` m and `height` m (negative for a pothole) met at `speed` m/s by the given
/// sides; the front wheels meet it at `start` s, the rear ones a wheelbase/V later.
pub fn bump(length: f64, height: f64, speed: f64, sides: Sides, shape: BumpShape, start: f64, wheelbase: f64) -> Result<WheelSignals, ModelError> {
    if !(0.0..=MAX_SIGNAL_TIME).contains(&start) {
        return Err(ModelError::option("road.start", start, "a time ≥ 0 s"));
    }
    let wheels = signals::bump(length, height, speed, sides, shape, start, wheelbase)?;
    // The rear wheels' delay is a signal time too: a slow car with a long wheelbase can push it
    // past the limit, which is the speed's doing, not a field the caller wrote.
    if start + wheelbase / speed > MAX_SIGNAL_TIME {
        let slowest = wheelbase / (MAX_SIGNAL_TIME - start).max(f64::MIN_POSITIVE);
        return Err(ModelError::option("road.speed", speed, format!("a speed at which the rear wheels meet the bump within 1e6 s (at least {} m/s for this wheelbase)", crate::text::numfmt::exponential(slowest, 3))));
    }
    Ok(wheels)
}

/// Both tracks of an ISO 8608 road of class `class` ("A".."H"), crossed at `speed` m/s, with the
/// random phases drawn from `seed` (a whole number ≥ 0): the same seed gives the same road.
pub fn iso8608(class: &str, speed: f64, seed: f64, wheelbase: f64) -> Result<WheelSignals, ModelError> {
    let mut chars = class.chars();
    let (Some(letter), None) = (chars.next(), chars.next()) else {
        let short: String = class.chars().take(40).collect();
        return Err(ModelError::option("road.roadClass", crate::error::quoted(&short), "one letter A..H"));
    };
    let gd0 = class_gd0(letter)?;
    if !(speed > 0.0 && speed <= 200.0) {
        return Err(ModelError::option("road.speed", speed, "a speed > 0 and ≤ 200 m/s"));
    }
    if !((0.0..=9.007_199_254_740_991e15).contains(&seed) && seed.fract() == 0.0) {
        return Err(ModelError::option("road.seed", seed, "a whole number ≥ 0"));
    }
    let (right, left) = track_seeds(seed as u64);
    let right = Arc::new(RoadProfile::iso8608(gd0, right));
    let left = Arc::new(RoadProfile::iso8608(gd0, left));
    Ok(signals::road_profile_wheels(right, left, speed, wheelbase))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_rear_delay_beyond_the_limit_names_the_speed() {
        // Wheelbase 2e6 m at 1 m/s: the rear wheels would arrive 2e6 s later.
        let e = bump(0.5, 0.05, 1.0, Sides::Both, BumpShape::HalfSine, 0.0, 2e6).unwrap_err();
        assert_eq!(e.parts().field, "road.speed");
        assert!(bump(0.5, 0.05, 10.0, Sides::Both, BumpShape::HalfSine, 0.0, 3.5).is_ok());
    }

    #[test]
    fn road_classes_are_one_letter() {
        for bad in ["", "CC", "Z"] {
            assert_eq!(iso8608(bad, 20.0, 1.0, 3.5).unwrap_err().parts().field, "road.roadClass");
        }
        assert_eq!(iso8608("C", 20.0, 0.5, 3.5).unwrap_err().parts().field, "road.seed");
        assert_eq!(iso8608("C", 0.0, 1.0, 3.5).unwrap_err().parts().field, "road.speed");
    }
}
