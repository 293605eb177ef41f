//! Reading the response calls' options from JS into the core's typed options.

use super::*;
use crate::analysis::frf::{self, Harmonic, Tracks, WheelHarmonics};
use crate::analysis::modal::IterationSettings;
use crate::analysis::transient::{Method, TransientOptions};
use crate::inputs::signals::{self, BumpShape, Sides, Signal, WheelSignals};
use crate::model::INPUT_NAMES;
use std::sync::Arc;

/// Rejects keys outside `allowed`, naming the first unknown one.
fn check_keys(value: &JsValue, allowed: &[&str], path: &str) -> Result<(), ModelError> {
    for key in keys(value)? {
        if !allowed.contains(&key.as_str()) {
            let short: String = key.chars().take(40).collect();
            return Err(ModelError::unknown_option(format!("{path}{short}"), allowed));
        }
    }
    Ok(())
}

/// A required finite number.
fn required_number(value: &JsValue, key: &str, path: &str) -> Result<f64, ModelError> {
    optional_number(value, key, path)?.ok_or_else(|| ModelError::option(format!("{path}{key}"), "missing", "a number"))
}

/// An optional string field.
fn optional_string(value: &JsValue, key: &str, path: &str) -> Result<Option<String>, ModelError> {
    let v = get(value, key)?;
    if v.is_undefined() || v.is_null() {
        return Ok(None);
    }
    v.as_string().map(Some).ok_or_else(|| ModelError::option(format!("{path}{key}"), describe(&v), "a string"))
}

/// A list of numbers from an Array or a typed array, at most `max` long.
fn number_list(value: &JsValue, path: &str, max: usize) -> Result<Vec<f64>, ModelError> {
    if let Some(t) = value.dyn_ref::<Float64Array>() {
        let length = t.length() as usize;
        if length > max {
            return Err(ModelError::option(path, format!("{length} values"), format!("at most {max} values")));
        }
        return Ok(t.to_vec());
    }
    if !Array::is_array(value) {
        return Err(ModelError::option(path, describe(value), "an array of numbers or a Float64Array"));
    }
    let length = array_length(value, path)?;
    if length > max {
        return Err(ModelError::option(path, format!("{length} values"), format!("at most {max} values")));
    }
    let mut out = Vec::with_capacity(length);
    for i in 0..length {
        let item = element(value, i, path)?;
        match item.as_f64() {
            Some(n) => out.push(n),
            None => return Err(ModelError::option(format!("{path}[{i}]"), describe(&item), "a number")),
        }
    }
    Ok(out)
}

fn wheel_index(key: &str) -> Option<usize> {
    INPUT_NAMES.iter().position(|&n| n == key)
}

/// `{ y1: { amplitude, phaseDeg }, … }`.
pub(super) fn parse_harmonic_wheels(value: &JsValue, path: &str) -> Result<WheelHarmonics, ModelError> {
    expect_object(value, path)?;
    check_keys(value, &INPUT_NAMES, &format!("{path}."))?;
    let mut wheels: WheelHarmonics = [None; 4];
    for (r, name) in INPUT_NAMES.iter().enumerate() {
        let w = get(value, name)?;
        if w.is_undefined() || w.is_null() {
            continue;
        }
        let p = format!("{path}.{name}.");
        expect_object(&w, &format!("{path}.{name}"))?;
        check_keys(&w, &["amplitude", "phaseDeg"], &p)?;
        wheels[r] = Some(Harmonic { amplitude: required_number(&w, "amplitude", &p)?, phase_deg: optional_number(&w, "phaseDeg", &p)?.unwrap_or(0.0) });
    }
    Ok(wheels)
}

/// One signal object, by its `kind`.
pub(super) fn parse_signal(value: &JsValue, path: &str) -> Result<Signal, ModelError> {
    expect_object(value, path)?;
    let p = format!("{path}.");
    let kind = optional_string(value, "kind", &p)?.ok_or_else(|| ModelError::option(format!("{path}.kind"), "missing", "one of step, pulse, halfSine, harmonic, impulse"))?;
    let delay = || optional_number(value, "delay", &p).map(|d| d.unwrap_or(0.0));
    let signal = match kind.as_str() {
        "step" => {
            check_keys(value, &["kind", "height", "delay"], &p)?;
            Signal::Step { height: required_number(value, "height", &p)?, delay: delay()? }
        }
        "pulse" => {
            check_keys(value, &["kind", "height", "duration", "delay"], &p)?;
            Signal::Pulse { height: required_number(value, "height", &p)?, duration: required_number(value, "duration", &p)?, delay: delay()? }
        }
        "halfSine" => {
            check_keys(value, &["kind", "height", "duration", "delay"], &p)?;
            Signal::HalfSine { height: required_number(value, "height", &p)?, duration: required_number(value, "duration", &p)?, delay: delay()? }
        }
        "harmonic" => {
            check_keys(value, &["kind", "amplitude", "frequencyHz", "phaseDeg", "delay"], &p)?;
            Signal::Harmonic {
                amplitude: required_number(value, "amplitude", &p)?,
                frequency_hz: required_number(value, "frequencyHz", &p)?,
                phase_deg: optional_number(value, "phaseDeg", &p)?.unwrap_or(0.0),
                delay: delay()?,
            }
        }
        "impulse" => {
            check_keys(value, &["kind", "velocity", "width", "delay"], &p)?;
            Signal::Impulse { velocity: required_number(value, "velocity", &p)?, width: required_number(value, "width", &p)?, delay: delay()? }
        }
        other => {
            let short: String = other.chars().take(40).collect();
            return Err(ModelError::option(format!("{path}.kind"), format!("{short:?}"), "one of step, pulse, halfSine, harmonic, impulse"));
        }
    };
    signal.validate(path)?;
    Ok(signal)
}

/// Most signals per wheel.
const MAX_SIGNALS: usize = 64;

/// `{ y1: Signal | Signal[], … }`.
pub(super) fn parse_wheel_signals(value: &JsValue) -> Result<WheelSignals, ModelError> {
    let mut wheels = WheelSignals::none();
    if value.is_undefined() || value.is_null() {
        return Ok(wheels);
    }
    expect_object(value, "wheels")?;
    check_keys(value, &INPUT_NAMES, "wheels.")?;
    for key in keys(value)? {
        let Some(r) = wheel_index(&key) else { continue };
        let v = get(value, &key)?;
        if v.is_undefined() || v.is_null() {
            continue;
        }
        if Array::is_array(&v) {
            let path = format!("wheels.{key}");
            let length = array_length(&v, &path)?;
            if length > MAX_SIGNALS {
                return Err(ModelError::option(path, format!("{length} signals"), format!("at most {MAX_SIGNALS} signals per wheel")));
            }
            for i in 0..length {
                wheels.0[r].push(parse_signal(&element(&v, i, &path)?, &format!("{path}[{i}]"))?);
            }
        } else {
            wheels.0[r].push(parse_signal(&v, &format!("wheels.{key}"))?);
        }
    }
    Ok(wheels)
}

/// `road: { kind: "bump", … } | { kind: "iso8608", … }` into wheel signals.
pub(super) fn parse_road(value: &JsValue, sys: &System) -> Result<WheelSignals, ModelError> {
    expect_object(value, "road")?;
    let p = "road.";
    let wheelbase = sys.params.L1 + sys.params.L2;
    let kind = optional_string(value, "kind", p)?.ok_or_else(|| ModelError::option("road.kind", "missing", "\"bump\" or \"iso8608\""))?;
    match kind.as_str() {
        "bump" => {
            check_keys(value, &["kind", "length", "height", "speed", "sides", "shape", "start"], p)?;
            let sides = match optional_string(value, "sides", p)?.as_deref() {
                None | Some("both") => Sides::Both,
                Some("right") => Sides::Right,
                Some("left") => Sides::Left,
                Some(other) => return Err(ModelError::option("road.sides", format!("{other:?}"), "\"both\", \"right\" or \"left\"")),
            };
            let shape = match optional_string(value, "shape", p)?.as_deref() {
                None | Some("halfSine") => BumpShape::HalfSine,
                Some("pulse") => BumpShape::Pulse,
                Some(other) => return Err(ModelError::option("road.shape", format!("{other:?}"), "\"halfSine\" or \"pulse\"")),
            };
            let start = optional_number(value, "start", p)?.unwrap_or(0.0);
            if !(0.0..=signals::MAX_SIGNAL_TIME).contains(&start) {
                return Err(ModelError::option("road.start", start, "a time ≥ 0 s"));
            }
            signals::bump(required_number(value, "length", p)?, required_number(value, "height", p)?, required_number(value, "speed", p)?, sides, shape, start, wheelbase)
        }
        "iso8608" => {
            check_keys(value, &["kind", "roadClass", "speed", "seed"], p)?;
            let class = optional_string(value, "roadClass", p)?.ok_or_else(|| ModelError::option("road.roadClass", "missing", "a class letter A..H"))?;
            let mut chars = class.chars();
            let (Some(letter), None) = (chars.next(), chars.next()) else {
                return Err(ModelError::option("road.roadClass", format!("{class:?}"), "one letter A..H"));
            };
            let gd0 = crate::inputs::road::class_gd0(letter)?;
            let speed = required_number(value, "speed", p)?;
            if !(speed > 0.0 && speed <= 200.0) {
                return Err(ModelError::option("road.speed", speed, "a speed > 0 and ≤ 200 m/s"));
            }
            let seed = optional_number(value, "seed", p)?.unwrap_or(1.0);
            if !(seed >= 0.0 && seed <= 9.007_199_254_740_991e15 && seed.fract() == 0.0) {
                return Err(ModelError::option("road.seed", seed, "a whole number ≥ 0"));
            }
            let (right, left) = crate::inputs::road::track_seeds(seed as u64);
            let right = Arc::new(crate::inputs::road::RoadProfile::iso8608(gd0, right));
            let left = Arc::new(crate::inputs::road::RoadProfile::iso8608(gd0, left));
            Ok(signals::road_profile_wheels(right, left, speed, wheelbase))
        }
        other => Err(ModelError::option("road.kind", format!("{other:?}"), "\"bump\" or \"iso8608\"")),
    }
}


pub(super) fn parse_frf_options(options: &JsValue) -> Result<(Vec<f64>, WheelHarmonics), ModelError> {
    expect_object(options, "options")?;
    check_keys(options, &["frequenciesHz", "wheels"], "")?;
    let f = get(options, "frequenciesHz")?;
    if f.is_undefined() {
        return Err(ModelError::option("frequenciesHz", "missing", "an array of frequencies in Hz"));
    }
    let frequencies = number_list(&f, "frequenciesHz", frf::MAX_FREQUENCIES)?;
    let wheels = get(options, "wheels")?;
    if wheels.is_undefined() {
        return Err(ModelError::option("wheels", "missing", "an object such as { y1: { amplitude: 0.01, phaseDeg: 0 } }"));
    }
    Ok((frequencies, parse_harmonic_wheels(&wheels, "wheels")?))
}


pub(super) fn parse_initial(value: &JsValue) -> Result<([f64; 7], [f64; 7]), ModelError> {
    let mut q = [0.0; 7];
    let mut v = [0.0; 7];
    if value.is_undefined() || value.is_null() {
        return Ok((q, v));
    }
    expect_object(value, "initial")?;
    check_keys(value, &["displacement", "velocity"], "initial.")?;
    for (key, target) in [("displacement", &mut q), ("velocity", &mut v)] {
        let list = get(value, key)?;
        if list.is_undefined() || list.is_null() {
            continue;
        }
        let numbers = number_list(&list, &format!("initial.{key}"), 7)?;
        if numbers.len() != 7 {
            return Err(ModelError::option(format!("initial.{key}"), format!("{} values", numbers.len()), "7 numbers, one per coordinate (x1, x2, x3, lambda, gamma1, gamma2, gamma)"));
        }
        target.copy_from_slice(&numbers);
    }
    Ok((q, v))
}


/// `{ tolerance, maxIterations }`, both optional; the options themselves may be absent.
pub(super) fn parse_iteration(options: &JsValue) -> Result<IterationSettings, ModelError> {
    if options.is_undefined() || options.is_null() {
        return Ok(IterationSettings::default());
    }
    expect_object(options, "options")?;
    check_keys(options, &["tolerance", "maxIterations"], "")?;
    IterationSettings::from_options(optional_number(options, "tolerance", "")?, optional_number(options, "maxIterations", "")?)
}

/// `{ frequencyHz, wheels }` of `forcedShape`.
pub(super) fn parse_forced(options: &JsValue) -> Result<(f64, WheelHarmonics), ModelError> {
    expect_object(options, "options")?;
    check_keys(options, &["frequencyHz", "wheels"], "")?;
    let f = required_number(options, "frequencyHz", "")?;
    let wheels = parse_harmonic_wheels(&get(options, "wheels")?, "wheels")?;
    Ok((f, wheels))
}

/// `{ wavelength, speedsMps, amplitude, tracks }` of `roadSpeedResponse`.
pub(super) fn parse_road_speed(options: &JsValue) -> Result<(f64, Vec<f64>, f64, Tracks), ModelError> {
    expect_object(options, "options")?;
    check_keys(options, &["wavelength", "speedsMps", "amplitude", "tracks"], "")?;
    let wavelength = required_number(options, "wavelength", "")?;
    let amplitude = optional_number(options, "amplitude", "")?.unwrap_or(0.01);
    let tracks = match optional_string(options, "tracks", "")?.as_deref() {
        None | Some("inPhase") => Tracks::InPhase,
        Some("antiPhase") => Tracks::AntiPhase,
        Some("rightOnly") => Tracks::RightOnly,
        Some(other) => return Err(ModelError::option("tracks", format!("{other:?}"), "\"inPhase\", \"antiPhase\" or \"rightOnly\"")),
    };
    let speeds = number_list(&get(options, "speedsMps")?, "speedsMps", frf::MAX_FREQUENCIES)?;
    Ok((wavelength, speeds, amplitude, tracks))
}

/// The options of `transientResponse`, the road's wheel signals built for this car.
pub(super) fn parse_transient(options: &JsValue, sys: &System) -> Result<TransientOptions, ModelError> {
    expect_object(options, "options")?;
    check_keys(options, &["duration", "timeStep", "method", "wheels", "road", "initial"], "")?;
    let duration = required_number(options, "duration", "")?;
    let time_step = required_number(options, "timeStep", "")?;
    let method = match optional_string(options, "method", "")?.as_deref() {
        None | Some("exact") => Method::Exact,
        Some("rk4") => Method::Rk4,
        Some(other) => return Err(ModelError::option("method", format!("{other:?}"), "\"rk4\" or \"exact\"")),
    };
    let mut wheels = parse_wheel_signals(&get(options, "wheels")?)?;
    let road = get(options, "road")?;
    if !road.is_undefined() && !road.is_null() {
        wheels.extend(parse_road(&road, sys)?);
    }
    let (initial_displacement, initial_velocity) = parse_initial(&get(options, "initial")?)?;
    Ok(TransientOptions { duration, time_step, method, wheels, initial_displacement, initial_velocity })
}
