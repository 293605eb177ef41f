//! The numeric exports: parameters, matrices, modes, frequency and transient responses.

use super::*;
use crate::model::assembly::{full_car_model, full_car_symbolic};
use crate::analysis::modal::{self, IterationSettings};
use crate::model::{CORNER_NAMES, DOF_LATEX, DOF_NAMES, INPUT_LATEX, INPUT_NAMES};


/// The paper's car (section 3) with this project's assumed damping.
#[wasm_bindgen(js_name = defaultParameters)]
pub fn default_parameters() -> JsResult {
    to_js(&Parameters::default())
}

#[derive(Serialize)]
#[serde(rename_all = "camelCase")]
struct DofInfo {
    name: &'static str,
    latex: &'static str,
    description: &'static str,
    motion: &'static str,
    group: usize,
}

#[derive(Serialize)]
#[serde(rename_all = "camelCase")]
struct InputInfo {
    name: &'static str,
    latex: &'static str,
    corner: &'static str,
}

#[derive(Serialize)]
#[serde(rename_all = "camelCase")]
struct PaperFrequencies {
    group1: [f64; 4],
    group2: [f64; 3],
}

#[derive(Serialize)]
#[serde(rename_all = "camelCase")]
struct ModelInfo {
    parameters: Vec<params::ParameterInfo>,
    damping_source: &'static str,
    dofs: Vec<DofInfo>,
    inputs: Vec<InputInfo>,
    paper_frequencies: PaperFrequencies,
}

/// Static facts about the model: parameters with units, coordinates, inputs, the paper's table.
#[wasm_bindgen(js_name = modelInfo)]
pub fn model_info() -> JsResult {
    let model = full_car_model();
    let symbolic = full_car_symbolic();
    let group_of = |i: usize| symbolic.groups.iter().position(|g| g.contains(&i)).map_or(0, |g| g + 1);
    let dofs = model
        .coordinates
        .iter()
        .enumerate()
        .map(|(i, c)| DofInfo {
            name: c.name,
            latex: c.latex,
            description: c.description,
            motion: match c.motion {
                crate::model::Motion::Bounce => "bounce",
                crate::model::Motion::Pitch => "pitch",
                crate::model::Motion::Roll => "roll",
            },
            group: group_of(i),
        })
        .collect();
    let inputs = (0..4).map(|r| InputInfo { name: INPUT_NAMES[r], latex: INPUT_LATEX[r], corner: CORNER_NAMES[r] }).collect();
    to_js(&ModelInfo {
        parameters: params::parameter_info(),
        damping_source: params::DAMPING_SOURCE,
        dofs,
        inputs,
        // Paper, section 3: the printed table of natural frequencies, Hz, for comparison only.
        paper_frequencies: PaperFrequencies { group1: [1.795, 3.869, 11.290, 11.446], group2: [2.129, 18.873, 18.904] },
    })
}

fn rows<const R: usize, const C: usize>(m: &nalgebra::SMatrix<f64, R, C>) -> Vec<Vec<f64>> {
    (0..R).map(|i| (0..C).map(|j| m[(i, j)]).collect()).collect()
}
#[derive(Serialize)]
struct GroupInfo {
    group: usize,
    dofs: Vec<&'static str>,
    indices: Vec<usize>,
}

#[derive(Serialize)]
#[allow(non_snake_case)]
struct Matrices {
    dofs: [&'static str; 7],
    dofsLatex: [&'static str; 7],
    inputs: [&'static str; 4],
    M: Vec<Vec<f64>>,
    C: Vec<Vec<f64>>,
    K: Vec<Vec<f64>>,
    Ky: Vec<Vec<f64>>,
    Cy: Vec<Vec<f64>>,
    groups: Vec<GroupInfo>,
    coupled: bool,
}

/// M, C, K, Ky, Cy of M q̈ + C q̇ + K q = Ky y + Cy ẏ, numeric, with the groups (the symbolic
/// entries are `symbolicMatrices` in the text module).
#[wasm_bindgen(js_name = systemMatrices)]
pub fn system_matrices(params: JsValue) -> JsResult {
    let sys = system(&params)?;
    to_js(&Matrices {
        dofs: DOF_NAMES,
        dofsLatex: DOF_LATEX,
        inputs: INPUT_NAMES,
        M: rows(&sys.mass),
        C: rows(&sys.damping),
        K: rows(&sys.stiffness),
        Ky: rows(&sys.input_stiffness),
        Cy: rows(&sys.input_damping),
        groups: sys
            .groups
            .iter()
            .enumerate()
            .map(|(g, idx)| GroupInfo { group: g + 1, dofs: idx.iter().map(|&i| DOF_NAMES[i]).collect(), indices: idx.clone() })
            .collect(),
        coupled: sys.groups.len() == 1,
    })
}

#[derive(Serialize)]
#[serde(rename_all = "camelCase")]
struct ModeOut {
    group: usize,
    frequency_hz: f64,
    omega: f64,
    shape: [f64; 7],
}

/// Undamped natural modes (eq. 20), ascending by frequency, mass-normalised.
#[wasm_bindgen(js_name = naturalModes)]
pub fn natural_modes(params: JsValue) -> JsResult {
    let sys = system(&params)?;
    let modes = modal::natural_modes(&sys).map_err(js_error)?;
    let out: Vec<ModeOut> = modes.into_iter().map(|m| ModeOut { group: m.group, frequency_hz: m.frequency_hz, omega: m.omega, shape: m.shape }).collect();
    to_js(&out)
}

#[derive(Serialize)]
#[serde(rename_all = "camelCase")]
struct HistoryOut {
    iteration: usize,
    frequency_hz: f64,
}

#[derive(Serialize)]
#[serde(rename_all = "camelCase")]
struct IteratedOut {
    group: usize,
    order: usize,
    frequency_hz: f64,
    iterations: usize,
    converged: bool,
    shape: [f64; 7],
    history: Vec<HistoryOut>,
}

/// The paper's matrix iteration with sweeping, per group, with its convergence history.
#[wasm_bindgen(js_name = matrixIteration)]
pub fn matrix_iteration(params: JsValue, options: JsValue) -> JsResult {
    let sys = system(&params)?;
    let mut settings = IterationSettings::default();
    if !options.is_undefined() && !options.is_null() {
        expect_object(&options, "options").map_err(js_error)?;
        if let Some(t) = optional_number(&options, "tolerance", "options.").map_err(js_error)? {
            settings.tolerance = t;
        }
        if let Some(n) = optional_number(&options, "maxIterations", "options.").map_err(js_error)? {
            if !(n >= 1.0 && n <= 1e6 && n.fract() == 0.0) {
                return Err(js_error(ModelError::option("options.maxIterations", n, "an integer from 1 to 1000000")));
            }
            settings.max_iterations = n as usize;
        }
    }
    let modes = modal::matrix_iteration(&sys, settings).map_err(js_error)?;
    let out: Vec<IteratedOut> = modes
        .into_iter()
        .map(|m| IteratedOut {
            group: m.group,
            order: m.order,
            frequency_hz: m.frequency_hz,
            iterations: m.iterations,
            converged: m.converged,
            shape: m.shape,
            history: m.history.into_iter().map(|(iteration, frequency_hz)| HistoryOut { iteration, frequency_hz }).collect(),
        })
        .collect();
    to_js(&out)
}

#[derive(Serialize)]
#[serde(rename_all = "camelCase")]
struct DampedOut {
    group: usize,
    natural_frequency_hz: f64,
    damped_frequency_hz: f64,
    damping_ratio: f64,
    real: f64,
    imag: f64,
    oscillatory: bool,
}

/// Damped modes from the eigenvalues of the state-space matrix of each group.
#[wasm_bindgen(js_name = dampedModes)]
pub fn damped_modes(params: JsValue) -> JsResult {
    let sys = system(&params)?;
    let modes = modal::damped_modes(&sys).map_err(js_error)?;
    let out: Vec<DampedOut> = modes
        .into_iter()
        .map(|m| DampedOut {
            group: m.group,
            natural_frequency_hz: m.natural_frequency_hz,
            damped_frequency_hz: m.damped_frequency_hz,
            damping_ratio: m.damping_ratio,
            real: m.real,
            imag: m.imag,
            oscillatory: m.oscillatory,
        })
        .collect();
    to_js(&out)
}

// ---------------------------------------------------------------------------------------------
// Options parsing shared by the response calls.

use crate::analysis::frf::{self, Harmonic, Tracks, WheelHarmonics};
use crate::inputs::signals::{self, BumpShape, Sides, Signal, WheelSignals};
use crate::analysis::transient::{self, Method, TransientOptions};
use std::sync::Arc;

/// Rejects keys outside `allowed`, naming the first unknown one.
fn check_keys(value: &JsValue, allowed: &[&str], path: &str) -> Result<(), ModelError> {
    for key in keys(value)? {
        if !allowed.contains(&key.as_str()) {
            let short: String = key.chars().take(40).collect();
            return Err(ModelError::UnknownField { field: format!("{path}{short} (expected one of {})", allowed.join(", ")) });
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
fn parse_harmonic_wheels(value: &JsValue, path: &str) -> Result<WheelHarmonics, ModelError> {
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
fn parse_signal(value: &JsValue, path: &str) -> Result<Signal, ModelError> {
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
fn parse_wheel_signals(value: &JsValue) -> Result<WheelSignals, ModelError> {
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
fn parse_road(value: &JsValue, sys: &System) -> Result<WheelSignals, ModelError> {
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

fn coordinate_object(series: &[Vec<f64>]) -> Object {
    let o = Object::new();
    for (i, name) in DOF_NAMES.iter().enumerate() {
        set(&o, name, &float_array(&series[i]));
    }
    o
}

fn numbered_object(prefix: &str, series: &[Vec<f64>]) -> Object {
    let o = Object::new();
    for (r, s) in series.iter().enumerate() {
        set(&o, &format!("{prefix}{}", r + 1), &float_array(s));
    }
    o
}

fn parse_frf_options(options: &JsValue) -> Result<(Vec<f64>, WheelHarmonics), ModelError> {
    expect_object(options, "options")?;
    check_keys(options, &["frequenciesHz", "wheels"], "options.")?;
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

fn frf_object(r: &frf::FrequencyResponse) -> Object {
    let o = Object::new();
    set(&o, "frequencyHz", &float_array(&r.frequency_hz));
    set(&o, "amplitude", &coordinate_object(&r.amplitude));
    set(&o, "magnitude", &coordinate_object(&r.magnitude));
    set(&o, "phaseDeg", &coordinate_object(&r.phase_deg));
    set(&o, "referenceWheel", &JsValue::from_str(INPUT_NAMES[r.reference_wheel]));
    set(&o, "referenceAmplitude", &JsValue::from_f64(r.reference_amplitude));
    set(&o, "unbounded", &float_array(&r.unbounded));
    o
}

/// Steady-state response to harmonic road input (section 4), nondimensional as in eq. (24).
#[wasm_bindgen(js_name = frequencyResponse)]
pub fn frequency_response(params: JsValue, options: JsValue) -> JsResult {
    let sys = system(&params)?;
    let (frequencies, wheels) = parse_frf_options(&options).map_err(js_error)?;
    let r = frf::frequency_response(&sys, &frequencies, &wheels).map_err(js_error)?;
    Ok(frf_object(&r).into())
}

/// The paper's method: RK4 to steady state at each frequency, as a cross-check.
#[wasm_bindgen(js_name = frequencyResponseRk4)]
pub fn frequency_response_rk4(params: JsValue, options: JsValue) -> JsResult {
    let sys = system(&params)?;
    let (frequencies, wheels) = parse_frf_options(&options).map_err(js_error)?;
    let r = crate::analysis::frf_rk4::frequency_response_rk4(&sys, &frequencies, &wheels).map_err(js_error)?;
    let o = Object::new();
    set(&o, "frequencyHz", &float_array(&r.frequency_hz));
    set(&o, "amplitude", &coordinate_object(&r.amplitude));
    let steps: Vec<f64> = r.steps.iter().map(|&s| s as f64).collect();
    set(&o, "steps", &float_array(&steps));
    Ok(o.into())
}

/// Steady-state motion at one frequency, physical units, for animating the forced response.
#[wasm_bindgen(js_name = forcedShape)]
pub fn forced_shape(params: JsValue, options: JsValue) -> JsResult {
    let sys = system(&params)?;
    let run = || -> Result<JsValue, ModelError> {
        expect_object(&options, "options")?;
        check_keys(&options, &["frequencyHz", "wheels"], "options.")?;
        let f = required_number(&options, "frequencyHz", "")?;
        let wheels = parse_harmonic_wheels(&get(&options, "wheels")?, "wheels")?;
        let r = frf::frequency_response(&sys, &[f], &wheels)?;
        let o = Object::new();
        let amplitude: Vec<f64> = r.magnitude.iter().map(|m| m[0]).collect();
        let phase: Vec<f64> = r.phase_deg.iter().map(|m| m[0]).collect();
        set(&o, "frequencyHz", &JsValue::from_f64(f));
        set(&o, "amplitude", &float_array(&amplitude));
        set(&o, "phaseDeg", &float_array(&phase));
        set(&o, "unbounded", &JsValue::from_bool(!r.unbounded.is_empty()));
        Ok(o.into())
    };
    run().map_err(js_error)
}

/// The response to a sinusoidal road of one wavelength over a range of speeds (eq. 21: f = V/L).
#[wasm_bindgen(js_name = roadSpeedResponse)]
pub fn road_speed_response(params: JsValue, options: JsValue) -> JsResult {
    let sys = system(&params)?;
    let run = || -> Result<JsValue, ModelError> {
        expect_object(&options, "options")?;
        check_keys(&options, &["wavelength", "speedsMps", "amplitude", "tracks"], "options.")?;
        let wavelength = required_number(&options, "wavelength", "")?;
        let amplitude = optional_number(&options, "amplitude", "")?.unwrap_or(0.01);
        let tracks = match optional_string(&options, "tracks", "")?.as_deref() {
            None | Some("inPhase") => Tracks::InPhase,
            Some("antiPhase") => Tracks::AntiPhase,
            Some("rightOnly") => Tracks::RightOnly,
            Some(other) => return Err(ModelError::option("tracks", format!("{other:?}"), "\"inPhase\", \"antiPhase\" or \"rightOnly\"")),
        };
        let speeds = number_list(&get(&options, "speedsMps")?, "speedsMps", frf::MAX_FREQUENCIES)?;
        for (i, &v) in speeds.iter().enumerate() {
            if !(v.is_finite() && (0.0..=200.0).contains(&v)) {
                return Err(ModelError::option(format!("speedsMps[{i}]"), v, "a speed from 0 to 200 m/s"));
            }
        }
        let wheels = frf::road_wheels(&sys, wavelength, amplitude, tracks)?;
        let frequencies: Vec<f64> = speeds.iter().map(|v| v / wavelength).collect();
        if let Some(i) = frequencies.iter().position(|&f| f > frf::MAX_FREQUENCY_HZ) {
            return Err(ModelError::option(
                format!("speedsMps[{i}]"),
                speeds[i],
                format!("a speed whose excitation V/L stays within {} Hz on this {} m wavelength", crate::text::numfmt::number(frf::MAX_FREQUENCY_HZ), crate::text::numfmt::number(wavelength)),
            ));
        }
        let r = frf::frequency_response(&sys, &frequencies, &wheels)?;
        let o = frf_object(&r);
        set(&o, "speedMps", &float_array(&speeds));
        let rear_lag = -wheels[2].map_or(0.0, |h| h.phase_deg);
        set(&o, "rearLagDeg", &JsValue::from_f64(rear_lag));
        let modes = modal::natural_modes(&sys)?;
        let critical = Array::new();
        for m in &modes {
            let c = Object::new();
            set(&c, "group", &JsValue::from_f64(m.group as f64));
            set(&c, "frequencyHz", &JsValue::from_f64(m.frequency_hz));
            set(&c, "speedMps", &JsValue::from_f64(m.frequency_hz * wavelength));
            critical.push(&c);
        }
        set(&o, "criticalSpeeds", &critical);
        Ok(o.into())
    };
    run().map_err(js_error)
}

fn parse_initial(value: &JsValue) -> Result<([f64; 7], [f64; 7]), ModelError> {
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

/// Transient response (section 5) to per-wheel signals and/or a road, by RK4 or the exact method.
#[wasm_bindgen(js_name = transientResponse)]
pub fn transient_response(params: JsValue, options: JsValue) -> JsResult {
    let sys = system(&params)?;
    let run = || -> Result<JsValue, ModelError> {
        expect_object(&options, "options")?;
        check_keys(&options, &["duration", "timeStep", "method", "wheels", "road", "initial"], "options.")?;
        let duration = required_number(&options, "duration", "")?;
        let time_step = required_number(&options, "timeStep", "")?;
        let method = match optional_string(&options, "method", "")?.as_deref() {
            None | Some("exact") => Method::Exact,
            Some("rk4") => Method::Rk4,
            Some(other) => return Err(ModelError::option("method", format!("{other:?}"), "\"rk4\" or \"exact\"")),
        };
        let mut wheels = parse_wheel_signals(&get(&options, "wheels")?)?;
        let road = get(&options, "road")?;
        if !road.is_undefined() && !road.is_null() {
            wheels.extend(parse_road(&road, &sys)?);
        }
        let (initial_displacement, initial_velocity) = parse_initial(&get(&options, "initial")?)?;
        let opts = TransientOptions { duration, time_step, method, wheels, initial_displacement, initial_velocity };
        let t = transient::integrate(&sys, &opts)?;
        let (ride, ride_warnings) = crate::measures::ride::ride_measures(&sys, &t);
        let o = Object::new();
        set(&o, "time", &float_array(&t.time));
        set(&o, "response", &coordinate_object(&t.displacement));
        set(&o, "road", &numbered_object("y", &t.road));
        set(&o, "corners", &numbered_object("z", &ride.corners));
        set(&o, "z2", &float_array(&ride.z2));
        set(&o, "bodyAcceleration", &float_array(&ride.body_acceleration));
        set(&o, "weightedAcceleration", &float_array(&ride.weighted_acceleration));
        set(&o, "suspensionTravel", &numbered_object("s", &ride.suspension_travel));
        set(&o, "tyreLoad", &numbered_object("f", &ride.tyre_load));
        set(&o, "staticTyreLoad", &float_array(&ride.static_tyre_load));
        set(&o, "energy", &float_array(&t.energy));
        let s = &ride.summary;
        let summary = Object::new();
        let optional = |v: Option<f64>| v.map_or(JsValue::NULL, JsValue::from_f64);
        set(&summary, "weightedRms", &optional(s.weighted_rms));
        set(&summary, "vibrationDoseValue", &optional(s.vibration_dose_value));
        set(&summary, "comfort", &JsValue::from_str(&s.comfort));
        set(&summary, "unweightedRms", &JsValue::from_f64(s.unweighted_rms));
        set(&summary, "peakAcceleration", &JsValue::from_f64(s.peak_acceleration));
        set(&summary, "suspensionTravelRms", &float_array(&s.suspension_travel_rms));
        set(&summary, "suspensionTravelPeak", &float_array(&s.suspension_travel_peak));
        set(&summary, "tyreLoadRms", &float_array(&s.tyre_load_rms));
        set(&summary, "tyreLoadRatioPeak", &float_array(&s.tyre_load_ratio_peak));
        set(&summary, "wheelLift", &JsValue::from_bool(s.wheel_lift));
        set(&o, "ride", &summary);
        let stats = Object::new();
        set(&stats, "steps", &JsValue::from_f64(t.stats.steps as f64));
        set(&stats, "evaluations", &JsValue::from_f64(t.stats.evaluations as f64));
        set(&stats, "method", &JsValue::from_str(method.name()));
        set(&stats, "stabilityLimit", &JsValue::from_f64(t.stats.stability_limit));
        set(&stats, "highestFrequencyHz", &JsValue::from_f64(t.stats.highest_frequency_hz));
        set(&o, "stats", &stats);
        let warnings = Array::new();
        for w in t.warnings.iter().chain(ride_warnings.iter()) {
            warnings.push(&JsValue::from_str(w));
        }
        set(&o, "warnings", &warnings);
        Ok(o.into())
    };
    run().map_err(js_error)
}

#[derive(Serialize)]
#[serde(rename_all = "camelCase")]
struct PresetOut {
    id: &'static str,
    name: &'static str,
    description: &'static str,
    source: &'static str,
    params: Parameters,
}

/// Ready-made cars, the paper's first, each with its source.
#[wasm_bindgen]
pub fn presets() -> JsResult {
    let out: Vec<PresetOut> = crate::model::presets::presets()
        .into_iter()
        .map(|p| PresetOut { id: p.id, name: p.name, description: p.description, source: p.source, params: p.params })
        .collect();
    to_js(&out)
}

#[derive(Serialize)]
#[serde(rename_all = "camelCase")]
struct ReducedOut {
    id: &'static str,
    name: &'static str,
    reduction: &'static str,
    dofs: Vec<&'static str>,
    frequencies_hz: Vec<f64>,
}

/// Quarter-car and half-car reductions (paper, Figure 1) with their natural frequencies.
#[wasm_bindgen(js_name = reducedModels)]
pub fn reduced_models(params: JsValue) -> JsResult {
    let p = parse_parameters(&params).map_err(js_error)?;
    let models = crate::analysis::reduced::reduced_models(&p).map_err(js_error)?;
    let o = Object::new();
    for m in models {
        let id = m.id;
        let value = to_js(&ReducedOut { id: m.id, name: m.name, reduction: m.reduction, dofs: m.dofs, frequencies_hz: m.frequencies_hz })?;
        set(&o, id, &value);
    }
    Ok(o.into())
}

/// The paper's transient cases and common road events, as options for `transientResponse`.
#[wasm_bindgen(js_name = transientPresets)]
pub fn transient_presets() -> JsResult {
    to_js(&crate::model::presets::transient_cases())
}
