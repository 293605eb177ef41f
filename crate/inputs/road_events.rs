//! Road events met by the whole car, built into the four wheels' signals: a bump or pothole, a
//! two-track ISO 8608 random road, or a measured two-track profile. Each checks the numbers it is
//! given and names them as `road.*`, including the limits that only the car's wheelbase decides
//! (when the rear wheels arrive) or the run's duration (when the profile ends).

use super::profile::{self, MeasuredProfile, Track};
use super::road::{class_gd0, track_seeds, RoadProfile, TrackModel};
use super::signals::{self, BumpShape, Sides, WheelSignals, MAX_SIGNAL_TIME};
use crate::error::ModelError;
use std::sync::Arc;

/// A bump of `length` m and `height` m (negative for a pothole) met at `speed` m/s by the given
/// sides; the front wheels meet it at `start` s, the rear ones a wheelbase/V later.
pub fn bump(length: f64, height: f64, speed: f64, sides: Sides, shape: BumpShape, start: f64, wheelbase: f64) -> Result<WheelSignals, ModelError> {
    if !(0.0..=MAX_SIGNAL_TIME).contains(&start) {
        return Err(ModelError::option("road.start", start, "a time ≥ 0 s").with_range(0.0, MAX_SIGNAL_TIME, "s"));
    }
    let wheels = signals::bump(length, height, speed, sides, shape, start, wheelbase)?;
    // The rear wheels' delay is a signal time too: a slow car with a long wheelbase can push it
    // past the limit, which is the speed's doing, not a field the caller wrote.
    if start + wheelbase / speed > MAX_SIGNAL_TIME {
        let slowest = wheelbase / (MAX_SIGNAL_TIME - start).max(f64::MIN_POSITIVE);
        return Err(ModelError::option("road.speed", speed, format!("a speed at which the rear wheels meet the bump within 1e6 s (at least {} m/s for this wheelbase)", crate::numfmt::exponential(slowest, 3))).with_min(slowest, "m/s"));
    }
    Ok(wheels)
}

/// Both tracks of an ISO 8608 road of class `class` ("A".."H"), crossed at `speed` m/s, with the
/// random phases drawn from `seed` (a whole number ≥ 0): the same seed gives the same road. The
/// tracks are independent (each from its own seed), identical (the left track under both) or
/// coherent (the right track built from the left's lines and the independent right track's, for
/// a car of track width `track_width` m: see [`RoadProfile::coherent_with`]).
pub fn iso8608(class: &str, speed: f64, seed: f64, tracks: TrackModel, wheelbase: f64, track_width: f64) -> Result<WheelSignals, ModelError> {
    let mut chars = class.chars();
    let (Some(letter), None) = (chars.next(), chars.next()) else {
        let short: String = class.chars().take(40).collect();
        return Err(ModelError::option("road.roadClass", crate::error::quoted(&short), "one letter A..H"));
    };
    let gd0 = class_gd0(letter)?;
    if !(speed > 0.0 && speed <= crate::inputs::signals::MAX_SPEED) {
        return Err(ModelError::option("road.speed", speed, "a speed > 0 and ≤ 200 m/s").with_range(f64::MIN_POSITIVE, crate::inputs::signals::MAX_SPEED, "m/s"));
    }
    if !((0.0..=9.007_199_254_740_991e15).contains(&seed) && seed.fract() == 0.0) {
        return Err(ModelError::option("road.seed", seed, "a whole number ≥ 0"));
    }
    if let TrackModel::Coherent(c) = &tracks {
        c.validate("road.coherence")?;
    }
    let (right_seed, left_seed) = track_seeds(seed as u64);
    let left = RoadProfile::iso8608(gd0, left_seed);
    let (right, left) = match tracks {
        TrackModel::Independent => (Arc::new(Track::Random(RoadProfile::iso8608(gd0, right_seed))), Arc::new(Track::Random(left))),
        TrackModel::Identical => {
            let both = Arc::new(Track::Random(left));
            (both.clone(), both)
        }
        TrackModel::Coherent(c) => {
            let right = RoadProfile::coherent_with(&left, &RoadProfile::iso8608(gd0, right_seed), &c, track_width);
            (Arc::new(Track::Random(right)), Arc::new(Track::Random(left)))
        }
    };
    Ok(signals::road_profile_wheels(right, left, speed, 0.0, wheelbase))
}

/// A measured two-track profile crossed at `speed` m/s: elevations `left` and `right` (the left
/// track's when absent) at `distance`, linear between points. The front wheels reach the first
/// point at `start` s (level road at the first elevation before it), the rear wheels a wheelbase
/// later; a negative `start` puts the front wheels −start·speed metres into the profile at t = 0
/// (−wheelbase/speed sets the rear wheels on its first point). The run of `duration` s must end
/// before the front wheels leave the last point.
pub fn profile(distance: &[f64], left: &[f64], right: Option<&[f64]>, speed: f64, start: f64, duration: f64, wheelbase: f64) -> Result<WheelSignals, ModelError> {
    let mut tracks: Vec<(&str, &[f64])> = vec![("left", left)];
    if let Some(right) = right {
        tracks.push(("right", right));
    }
    profile::validate("road", distance, &tracks)?;
    if !(speed.is_finite() && speed > 0.0 && speed <= crate::inputs::signals::MAX_SPEED) {
        return Err(ModelError::option("road.speed", speed, "a speed > 0 and ≤ 200 m/s").with_range(f64::MIN_POSITIVE, crate::inputs::signals::MAX_SPEED, "m/s"));
    }
    if !(start.is_finite() && start.abs() <= MAX_SIGNAL_TIME) {
        return Err(ModelError::option("road.start", start, "a time from −1e6 to 1e6 s at which the front wheels reach the profile's first point").with_range(-MAX_SIGNAL_TIME, MAX_SIGNAL_TIME, "s"));
    }
    let left = Arc::new(Track::Measured(MeasuredProfile::new(distance, left)));
    let length = distance[distance.len() - 1] - distance[0];
    let end = start + length / speed;
    if duration.is_finite() && duration > end * (1.0 + 1e-12) {
        use crate::numfmt::{fixed, number};
        return Err(ModelError::option(
            "duration",
            duration,
            format!(
                "a duration ≤ {} s, when the front wheels leave the profile ({} m long, at {} m/s from t = {} s); this duration needs {} m of profile",
                fixed(end, 3),
                number(length),
                number(speed),
                number(start),
                fixed((duration - start) * speed, 2)
            ),
        ));
    }
    let right = match right {
        Some(right) => Arc::new(Track::Measured(MeasuredProfile::new(distance, right))),
        None => left.clone(),
    };
    Ok(signals::road_profile_wheels(right, left, speed, speed * start, wheelbase))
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
            assert_eq!(iso8608(bad, 20.0, 1.0, TrackModel::Independent, 3.5, 1.5).unwrap_err().parts().field, "road.roadClass");
        }
        assert_eq!(iso8608("C", 20.0, 0.5, TrackModel::Independent, 3.5, 1.5).unwrap_err().parts().field, "road.seed");
        assert_eq!(iso8608("C", 0.0, 1.0, TrackModel::Independent, 3.5, 1.5).unwrap_err().parts().field, "road.speed");
        let bad = super::super::road::Coherence { p: -1.0, ..Default::default() };
        assert_eq!(iso8608("C", 20.0, 1.0, TrackModel::Coherent(bad), 3.5, 1.5).unwrap_err().parts().field, "road.coherence.p");
    }

    #[test]
    fn a_profile_names_its_bad_fields_and_a_duration_beyond_its_end() {
        let d = [0.0, 10.0, 20.0];
        let z = [0.0, 0.01, 0.0];
        let field = |r: Result<WheelSignals, ModelError>| r.unwrap_err().parts().field.to_string();
        assert_eq!(field(profile(&d, &z, None, 0.0, 0.0, 1.0, 3.5)), "road.speed");
        assert_eq!(field(profile(&d, &z, None, 10.0, -2e6, 1.0, 3.5)), "road.start");
        // Starting 1.5 s into it, the front wheels leave the 20 m profile at 0.5 s.
        assert_eq!(field(profile(&d, &z, None, 10.0, -1.5, 1.0, 3.5)), "duration");
        assert!(profile(&d, &z, None, 10.0, -1.5, 0.5, 3.5).is_ok());
        assert_eq!(field(profile(&d, &z, Some(&[0.0, 1.0]), 10.0, 0.0, 1.0, 3.5)), "road.right[2]");
        assert_eq!(field(profile(&[0.0, 10.0, 5.0], &z, None, 10.0, 0.0, 1.0, 3.5)), "road.distance[2]");
        // 20 m at 10 m/s from t = 0.5 s: the front wheels leave the profile at 2.5 s.
        let e = profile(&d, &z, None, 10.0, 0.5, 3.0, 3.5).unwrap_err();
        assert_eq!(e.parts().field, "duration");
        assert!(e.to_string().contains("2.500 s") && e.to_string().contains("25.00 m"), "{e}");
        assert!(profile(&d, &z, None, 10.0, 0.5, 2.5, 3.5).is_ok());
    }

    use crate::analysis::transient::{integrate, Method, TransientOptions, Trajectory};
    use crate::inputs::road::Coherence;
    use crate::inputs::signals::Signal;
    use crate::model::MAX_DOF;
    use crate::{Parameters, System};

    fn run(system: &System, wheels: WheelSignals, duration: f64, h: f64, method: Method) -> Trajectory {
        integrate(system, &TransientOptions { duration, time_step: h, method, wheels, initial_displacement: [0.0; MAX_DOF], initial_velocity: [0.0; MAX_DOF] }).unwrap()
    }

    /// The largest difference of two runs' coordinates, relative to the largest coordinate.
    fn difference(a: &Trajectory, b: &Trajectory) -> f64 {
        let scale = a.displacement.iter().flatten().fold(0.0f64, |m, v| m.max(v.abs()));
        a.displacement.iter().flatten().zip(b.displacement.iter().flatten()).fold(0.0f64, |m, (x, y)| m.max((x - y).abs())) / scale
    }

    #[test]
    fn a_profile_drives_the_car_as_the_same_road_given_as_wheel_signals() {
        // Two independent paths: sums of sines under each wheel as harmonic signals (the rear
        // ones delayed by the wheelbase, zero before), and the same sines sampled into a measured
        // profile at every half step's road distance, read by the road signal. Sines that start
        // at zero, so that the level approach before the profile is the harmonics' zero.
        let system = System::new(&Parameters::default()).unwrap();
        let (speed, h, duration): (f64, f64, f64) = (10.0, 1e-3, 3.0);
        let wheelbase = system.params.L1 + system.params.L2;
        let right_waves = [(0.01, 4.0), (0.004, 1.3)];
        let left_waves = [(0.008, 2.5), (0.005, 7.0)];
        let spacing = speed * h / 2.0;
        let points = (speed * duration / spacing).round() as usize + 1;
        let distance: Vec<f64> = (0..points).map(|i| i as f64 * spacing).collect();
        let elevation = |waves: &[(f64, f64)]| -> Vec<f64> {
            (0..points).map(|i| waves.iter().map(|&(a, wavelength)| a * (2.0 * std::f64::consts::PI * (speed / wavelength) * (i as f64 * h / 2.0)).sin()).sum()).collect()
        };
        let profile_wheels = profile(&distance, &elevation(&left_waves), Some(&elevation(&right_waves)), speed, 0.0, duration, wheelbase).unwrap();
        let mut signal_wheels = WheelSignals::none();
        for (r, waves) in [(0, &right_waves), (1, &left_waves), (2, &right_waves), (3, &left_waves)] {
            let delay = if r < 2 { 0.0 } else { wheelbase / speed };
            for &(amplitude, wavelength) in waves.iter() {
                signal_wheels.0[r].push(Signal::Harmonic { amplitude, frequency_hz: speed / wavelength, phase_deg: 0.0, delay });
            }
        }
        for method in [Method::Exact, Method::Rk4] {
            let (a, b) = (run(&system, profile_wheels.clone(), duration, h, method), run(&system, signal_wheels.clone(), duration, h, method));
            let d = difference(&a, &b);
            assert!(d < 1e-10, "{method:?}: relative difference {d:e}");
            // The rear wheels meet the road a wheelbase later: y3(t) = y1(t − (L1 + L2)/V), and
            // the level first elevation (0) before.
            let lag = (wheelbase / speed / h).round() as usize;
            for k in 0..a.time.len() {
                let expected = if k >= lag { a.road[0][k - lag] } else { 0.0 };
                assert!((a.road[2][k] - expected).abs() < 1e-15 && (a.road[3][k] - if k >= lag { a.road[1][k - lag] } else { 0.0 }).abs() < 1e-15, "sample {k}");
            }
        }
    }

    #[test]
    fn a_random_road_sampled_into_a_profile_runs_as_that_road() {
        // The generated class-C tracks, sampled at the half steps from the rear wheels' start
        // (start = −wheelbase/V puts them on the first point), against the generator itself: the
        // same road on both paths, the same static equilibrium on it at t = 0.
        let system = System::new(&Parameters::default()).unwrap();
        let wheelbase = system.params.L1 + system.params.L2;
        let (speed, h, duration): (f64, f64, f64) = (20.0, 1e-3, 2.0);
        let generated = iso8608("C", speed, 5.0, TrackModel::Independent, wheelbase, 2.0 * system.params.B).unwrap();
        let (right, left) = match (&generated.0[0][0], &generated.0[1][0]) {
            (Signal::Road { profile: r, .. }, Signal::Road { profile: l, .. }) => (r.clone(), l.clone()),
            _ => panic!("a road signal"),
        };
        let spacing = speed * h / 2.0;
        let points = ((speed * duration + wheelbase) / spacing).round() as usize + 1;
        let distance: Vec<f64> = (0..points).map(|i| i as f64 * spacing - wheelbase).collect();
        let sample = |t: &Track| distance.iter().map(|&x| t.height(x)).collect::<Vec<f64>>();
        let measured = profile(&distance, &sample(&left), Some(&sample(&right)), speed, -wheelbase / speed, duration, wheelbase).unwrap();
        for method in [Method::Exact, Method::Rk4] {
            let (a, b) = (run(&system, measured.clone(), duration, h, method), run(&system, generated.clone(), duration, h, method));
            assert!(difference(&a, &b) < 1e-10, "{method:?}: {:e}", difference(&a, &b));
            assert!(a.displacement[2][0] != 0.0 && (a.displacement[2][0] - b.displacement[2][0]).abs() < 1e-15, "the same start on the road");
        }
    }

    #[test]
    fn coherent_tracks_at_their_limits_are_independent_and_identical_tracks_to_the_bit() {
        let system = System::new(&Parameters::default()).unwrap();
        let wheelbase = system.params.L1 + system.params.L2;
        let road = |tracks| iso8608("C", 20.0, 9.0, tracks, wheelbase, 2.0 * system.params.B).unwrap();
        let bits = |t: &Trajectory| t.displacement.iter().chain(&t.road).flatten().map(|v| v.to_bits()).collect::<Vec<u64>>();
        let one = Coherence { omega_p: 3.0, p: 0.0, a: 1.0, w: 2.0 };
        let zero = Coherence { omega_p: 1e-100, p: 1.0, a: 1.0, w: 2.0 };
        for method in [Method::Exact, Method::Rk4] {
            let go = |tracks| run(&system, road(tracks), 2.0, 1e-3, method);
            assert_eq!(bits(&go(TrackModel::Coherent(one))), bits(&go(TrackModel::Identical)), "{method:?}: γ = 1");
            assert_eq!(bits(&go(TrackModel::Coherent(zero))), bits(&go(TrackModel::Independent)), "{method:?}: γ → 0");
            let identical = go(TrackModel::Identical);
            assert!((0..identical.time.len()).all(|k| identical.road[0][k] == identical.road[1][k]));
            assert!(identical.displacement[6].iter().all(|v| v.abs() < 1e-15), "no roll on identical tracks");
        }
    }
}
