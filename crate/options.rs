//! A caller's input as a small value tree (read once by the boundary, or built natively), and the
//! typed parameters and options of every analysis built from it. Every refusal names the field by
//! the path the caller wrote ("wheels.y1[0].height", "road.speed", "m3"); the ranges themselves
//! are checked by the analyses, each in one place.

use crate::analysis::control::{Control, LqrWeights, SemiActive, SemiActiveLaw, Switching};
use crate::analysis::frf::{self, Harmonic, RoadSpeedOptions, Tracks, WheelHarmonics};
use crate::analysis::modal::IterationSettings;
use crate::analysis::spectral::{self, Band, MapAxis, RoadSpectrum};
use crate::analysis::transient::{Method, TransientOptions, TyreContact};
use crate::error::ModelError;
use crate::inputs::road::{Coherence, TrackModel};
use crate::inputs::signals::{BumpShape, Sides, Signal, WheelSignals};
use crate::measures::vibration::EstimateOptions;
use crate::weighting::{Weighting, WEIGHTING_NAMES};
use crate::model::params::{Parameters, PAPER_PARAMETER_COUNT, PARAMETER_NAMES};
use crate::model::{MAX_DOF, DOF_NAMES, INPUT_NAMES};
use crate::System;

/// `"?"`: the mark of an optional field in the option tables' TypeScript.
macro_rules! optional_mark {
    (optional) => {
        "?"
    };
}

/// The option objects, each one table: a constant of the keys the reader accepts (anything else is
/// refused as an unknown key) and, from the same rows, its TypeScript interface, all of them in
/// `OPTIONS_TYPESCRIPT` (with the type aliases after `@types`) for the wasm modules' declarations.
/// A row is `key: "type"` for a field the reader requires, `key: optional "type"` for one it does not.
macro_rules! option_objects {
    ($( $(#[doc = $doc:literal])* $keys:ident = $interface:ident { $( $key:ident : $($optional:ident)? $type:literal ),* $(,)? } )* @types { $( $alias:literal )* }) => {
        $( $(#[doc = $doc])* pub const $keys: &[&str] = &[$( stringify!($key) ),*]; )*

        /// The TypeScript declarations of every option object, from the tables the reader checks keys against.
        pub const OPTIONS_TYPESCRIPT: &str = concat!(
            $( $( "/**", $doc, " */\n", )* "export interface ", stringify!($interface), " {\n", $( "  ", stringify!($key), $( optional_mark!($optional), )? ": ", $type, ";\n", )* "}\n", )*
            $( $alias, "\n", )*
        );
    };
}

option_objects! {
    /// `matrixIteration`'s options (absent ones take the defaults).
    ITERATION_KEYS = IterationOptions { tolerance: optional "number", maxIterations: optional "number" }
    /// One wheel's harmonic input: amplitude in m, phase in degrees.
    HARMONIC_KEYS = Harmonic { amplitude: "number", phaseDeg: optional "number" }
    /// The harmonic inputs by wheel (`INPUT_NAMES`); a wheel left out has none.
    WHEEL_HARMONIC_KEYS = WheelHarmonics { y1: optional "Harmonic", y2: optional "Harmonic", y3: optional "Harmonic", y4: optional "Harmonic" }
    /// `frequencyResponse`'s and `frequencyResponseRk4`'s options.
    FREQUENCY_RESPONSE_KEYS = FrequencyResponseOptions { frequenciesHz: "NumberList", wheels: "WheelHarmonics", control: optional "Control" }
    /// `forcedShape`'s options.
    FORCED_SHAPE_KEYS = ForcedShapeOptions { frequencyHz: "number", wheels: "WheelHarmonics", control: optional "Control" }
    /// `roadSpeedResponse`'s options: a sinusoidal road of one wavelength (m) at each speed (m/s).
    ROAD_SPEED_KEYS = RoadSpeedOptions { wavelength: "number", speedsMps: "NumberList", amplitude: optional "number", tracks: optional "\"inPhase\" | \"antiPhase\" | \"rightOnly\"", control: optional "Control" }
    /// The coherence of the two tracks: one of Chrono's class presets, or the model's parameters.
    COHERENCE_KEYS = Coherence { preset: optional "\"A\" | \"B\" | \"C\" | \"D\" | \"E\"", omegaP: optional "number", p: optional "number", a: optional "number", w: optional "number" }
    /// `rideSpectrum`'s options: an ISO 8608 road (`roadClass` or `gd0`) at one speed.
    RIDE_SPECTRUM_KEYS = RideSpectrumOptions {
        roadClass: optional "RoadClass", gd0: optional "number", waviness: optional "number", speedMps: "number", bandHz: optional "[number, number]",
        frequenciesHz: optional "NumberList", tracks: optional "TrackModel", coherence: optional "Coherence", control: optional "Control",
    }
    /// `rideVsSpeed`'s options: the road at each speed.
    RIDE_VS_SPEED_KEYS = RideVsSpeedOptions {
        roadClass: optional "RoadClass", gd0: optional "number", waviness: optional "number", speedsMps: "NumberList", bandHz: optional "[number, number]",
        tracks: optional "TrackModel", coherence: optional "Coherence", control: optional "Control",
    }
    /// One axis of `rideMap`: a car parameter and its values.
    MAP_AXIS_KEYS = MapAxis { name: "keyof CarParameters", values: "NumberList" }
    /// `rideMap`'s options: the road at one speed over a grid of two parameters.
    RIDE_MAP_KEYS = RideMapOptions {
        roadClass: optional "RoadClass", gd0: optional "number", waviness: optional "number", speedMps: "number", x: "MapAxis", y: "MapAxis",
        bandHz: optional "[number, number]", tracks: optional "TrackModel", coherence: optional "Coherence", control: optional "Control",
    }
    /// A step of height h (m) from the delay (s) on.
    STEP_KEYS = StepSignal { kind: "\"step\"", height: "number", delay: optional "number" }
    /// A rectangular pulse of height h for a duration.
    PULSE_KEYS = PulseSignal { kind: "\"pulse\"", height: "number", duration: "number", delay: optional "number" }
    /// A half sine of height h for a duration.
    HALF_SINE_KEYS = HalfSineSignal { kind: "\"halfSine\"", height: "number", duration: "number", delay: optional "number" }
    /// A sine of amplitude a (m) and frequency f (Hz).
    HARMONIC_SIGNAL_KEYS = HarmonicSignal { kind: "\"harmonic\"", amplitude: "number", frequencyHz: "number", phaseDeg: optional "number", delay: optional "number" }
    /// A road velocity (m/s) fed to the tyre damper for a short width (s).
    IMPULSE_KEYS = ImpulseSignal { kind: "\"impulse\"", velocity: "number", width: "number", delay: optional "number" }
    /// The signals by wheel (`INPUT_NAMES`): one or a list each.
    WHEEL_SIGNAL_KEYS = WheelSignals { y1: optional "Signal | Signal[]", y2: optional "Signal | Signal[]", y3: optional "Signal | Signal[]", y4: optional "Signal | Signal[]" }
    /// A bump of a length (m) and height (m) met at a speed (m/s).
    BUMP_ROAD_KEYS = BumpRoad {
        kind: "\"bump\"", length: "number", height: "number", speed: "number", sides: optional "\"both\" | \"right\" | \"left\"",
        shape: optional "\"halfSine\" | \"pulse\"", start: optional "number",
    }
    /// An ISO 8608 random road of a class at a speed (m/s).
    ISO8608_ROAD_KEYS = Iso8608Road { kind: "\"iso8608\"", roadClass: "RoadClass", speed: "number", seed: optional "number", tracks: optional "TrackModel", coherence: optional "Coherence" }
    /// A measured road: distances (m) with the left track's elevations (m), the right's if it differs.
    PROFILE_ROAD_KEYS = ProfileRoad { kind: "\"profile\"", distance: "NumberList", left: "NumberList", right: optional "NumberList", speed: "number", start: optional "number" }
    /// The initial state, one number per coordinate.
    INITIAL_KEYS = InitialState { displacement: optional "NumberList", velocity: optional "NumberList" }
    /// `transientResponse`'s options.
    TRANSIENT_KEYS = TransientOptions {
        duration: "number", timeStep: "number", method: optional "\"exact\" | \"rk4\"", wheels: optional "WheelSignals", road: optional "Road",
        initial: optional "InitialState", outputs: optional "TransientSeries[]", tyreContact: optional "\"linear\" | \"unilateral\"", control: optional "Control",
    }
    /// No controller: the passive car.
    PASSIVE_KEYS = PassiveControl { kind: "\"passive\"" }
    /// A skyhook or groundhook damper of a gain (N·s/m).
    HOOK_KEYS = HookControl { kind: "\"skyhook\" | \"groundhook\"", gain: "number" }
    /// A blend of skyhook (alpha) and groundhook (1 − alpha).
    HYBRID_KEYS = HybridControl { kind: "\"hybrid\"", gain: "number", alpha: "number" }
    /// The LQ-optimal actuator of the weights.
    LQR_KEYS = LqrControl { kind: "\"lqr\"", weights: optional "LqrWeights" }
    /// A semi-active damper between cMin and cMax (N·s/m).
    SEMI_ACTIVE_KEYS = SemiActiveControl {
        kind: "\"semiActive\"", law: optional "\"skyhook\" | \"groundhook\"", gain: optional "number", cMin: "number", cMax: "number",
        switching: optional "\"continuous\" | \"onOff\"",
    }
    /// The LQR cost's weights (`LqrWeights::NAMES`); absent ones take the defaults.
    LQR_WEIGHT_KEYS = LqrWeights { heave: optional "number", pitch: optional "number", roll: optional "number", travel: optional "number", tyre: optional "number", force: optional "number" }
    /// `dampedModes`' options.
    DAMPED_MODES_KEYS = DampedModesOptions { control: optional "Control" }
    /// `quarterCarResponse`'s options.
    QUARTER_CAR_KEYS = QuarterCarOptions { frequenciesHz: "NumberList", control: optional "Control" }
    /// `roadAnalysis`'s input: distances (m) and elevations (m).
    ROAD_ANALYSIS_KEYS = RoadProfile { distance: "NumberList", left: "NumberList", right: optional "NumberList" }
    /// `trackCoherence`'s options: wavenumbers (cycles/m) and a track width (m).
    TRACK_COHERENCE_KEYS = TrackCoherenceOptions { wavenumber: "NumberList", trackWidth: "number", coherence: optional "Coherence" }
    /// `evaluateVibration`'s options: the record's step (s) or rate (Hz), and the weighting.
    VIBRATION_KEYS = VibrationOptions { timeStep: optional "number", sampleRateHz: optional "number", weighting: optional "\"Wk\" | \"Wd\" | \"Wf\" | \"none\"" }
    /// `estimateRide`'s options: the record's step or rate and the speed it was taken at (m/s).
    RIDE_ESTIMATE_KEYS = RideEstimateOptions { timeStep: optional "number", sampleRateHz: optional "number", speedMps: "number", bandHz: optional "[number, number]", tracks: optional "\"independent\" | \"identical\"" }
    @types {
        "/** Numbers as an array or a Float64Array. */\nexport type NumberList = number[] | Float64Array;"
        "/** An ISO 8608 road class. */\nexport type RoadClass = \"A\" | \"B\" | \"C\" | \"D\" | \"E\" | \"F\" | \"G\" | \"H\";"
        "/** How the two tracks of a random road relate. */\nexport type TrackModel = \"independent\" | \"identical\" | \"coherent\";"
        "/** One wheel's input signal, by its kind. */\nexport type Signal = StepSignal | PulseSignal | HalfSineSignal | HarmonicSignal | ImpulseSignal;"
        "/** A road, by its kind. */\nexport type Road = BumpRoad | Iso8608Road | ProfileRoad;"
        "/** A controller, by its kind. */\nexport type Control = PassiveControl | HookControl | HybridControl | LqrControl | SemiActiveControl;"
        "/** A series of a transient result, as `outputs` names it. */\nexport type TransientSeries = \"time\" | \"response\" | \"road\" | \"corners\" | \"z2\" | \"bodyAcceleration\" | \"weightedAcceleration\" | \"seatAcceleration\" | \"weightedSeatAcceleration\" | \"suspensionTravel\" | \"tyreLoad\" | \"staticTyreLoad\" | \"energy\" | \"actuatorForce\" | \"actuatorPower\";"
    }
}

/// `transientResponse`'s methods, in `Method`'s order.
pub const METHODS: [&str; 2] = ["exact", "rk4"];
/// The tyre contact models, in `TyreContact`'s order.
pub const TYRE_CONTACTS: [&str; 2] = ["linear", "unilateral"];
/// A semi-active damper's laws, in `SemiActiveLaw`'s order.
pub const SEMI_ACTIVE_LAWS: [&str; 2] = ["skyhook", "groundhook"];
/// A semi-active damper's switching, in `Switching`'s order.
pub const SWITCHINGS: [&str; 2] = ["continuous", "onOff"];
/// The track models `estimateRide` takes, in `TrackModel`'s order.
pub const ESTIMATE_TRACKS: [&str; 2] = ["independent", "identical"];

/// A caller's value, as far as the options need to know it.
#[derive(Debug, Clone, PartialEq)]
pub enum Value {
    /// Absent, or `undefined`.
    Undefined,
    /// `null`.
    Null,
    /// A boolean.
    Bool(bool),
    /// A number (any double, NaN included).
    Number(f64),
    /// A string (long strings cut: no option takes a long one).
    Text(String),
    /// An array, element by element.
    List(Vec<Value>),
    /// A `Float64Array`'s numbers.
    Numbers(Vec<f64>),
    /// A plain object's own string-keyed properties, in order.
    Record(Vec<(String, Value)>),
    /// Anything else, described ("a function", "an Int32Array").
    Other(&'static str),
}

impl Value {
    /// The value as an error message quotes it.
    pub fn describe(&self) -> String {
        match self {
            Value::Undefined => "undefined".into(),
            Value::Null => "null".into(),
            Value::Bool(b) => format!("the boolean {b}"),
            Value::Number(n) => crate::numfmt::number(*n),
            Value::Text(s) => {
                let short: String = s.chars().take(40).collect();
                format!("the string {}", crate::error::quoted(&short))
            }
            Value::List(_) | Value::Numbers(_) => "an array".into(),
            Value::Record(_) => "an object".into(),
            Value::Other(what) => (*what).into(),
        }
    }

    /// Whether the field counts as not given (`undefined` or `null`).
    pub fn is_absent(&self) -> bool {
        matches!(self, Value::Undefined | Value::Null)
    }
}

/// `path.key`, or `key` at the root.
fn join(path: &str, key: &str) -> String {
    if path.is_empty() {
        key.to_string()
    } else {
        format!("{path}.{key}")
    }
}

/// The fields of one object, with its path, after its keys were checked.
struct Fields<'a> {
    entries: &'a [(String, Value)],
    path: String,
}

const UNDEFINED: Value = Value::Undefined;

impl<'a> Fields<'a> {
    /// The object at `path` whose keys are all in `allowed`.
    fn new(value: &'a Value, path: &str, allowed: &[&str]) -> Result<Self, ModelError> {
        let Value::Record(entries) = value else {
            return Err(ModelError::option(if path.is_empty() { "options" } else { path }, value.describe(), "an object"));
        };
        if let Some((key, _)) = entries.iter().find(|(k, _)| !allowed.contains(&k.as_str())) {
            let short: String = key.chars().take(40).collect();
            return Err(ModelError::unknown_option(join(path, &short), allowed));
        }
        Ok(Fields { entries, path: path.to_string() })
    }

    fn get(&self, key: &str) -> &'a Value {
        self.entries.iter().find(|(k, _)| k == key).map_or(&UNDEFINED, |(_, v)| v)
    }

    fn path(&self, key: &str) -> String {
        join(&self.path, key)
    }

    /// An optional finite number.
    fn optional_number(&self, key: &str) -> Result<Option<f64>, ModelError> {
        finite(self.get(key), &self.path(key))
    }

    /// A required finite number.
    fn number(&self, key: &str) -> Result<f64, ModelError> {
        self.optional_number(key)?.ok_or_else(|| ModelError::option(self.path(key), "missing", "a number"))
    }

    /// An optional string.
    fn text(&self, key: &str) -> Result<Option<&'a str>, ModelError> {
        match self.get(key) {
            v if v.is_absent() => Ok(None),
            Value::Text(s) => Ok(Some(s)),
            v => Err(ModelError::option(self.path(key), v.describe(), "a string")),
        }
    }

    /// An optional string that must be one of `choices`, quoted in the message.
    fn choice(&self, key: &str, choices: &[&str]) -> Result<Option<usize>, ModelError> {
        let Some(s) = self.text(key)? else { return Ok(None) };
        choices.iter().position(|c| *c == s).map(Some).ok_or_else(|| {
            let quoted: Vec<String> = choices.iter().map(|c| crate::error::quoted(c)).collect();
            let expected = match quoted.split_last() {
                Some((last, rest)) if !rest.is_empty() => format!("{} or {last}", rest.join(", ")),
                _ => quoted.concat(),
            };
            let short: String = s.chars().take(40).collect();
            ModelError::option(self.path(key), crate::error::quoted(&short), expected)
        })
    }
}

/// A number that, if given, is finite.
fn finite(value: &Value, path: &str) -> Result<Option<f64>, ModelError> {
    match value {
        v if v.is_absent() => Ok(None),
        Value::Number(n) if n.is_finite() => Ok(Some(*n)),
        Value::Number(n) => Err(ModelError::option(path, *n, "a finite number")),
        v => Err(ModelError::option(path, v.describe(), "a number")),
    }
}

/// A list of numbers (an array or a `Float64Array`) of at most `max` entries. Non-numbers are
/// refused here; the ranges are the analysis' to check.
fn numbers(value: &Value, path: &str, max: usize, what: &str) -> Result<Vec<f64>, ModelError> {
    let out: Vec<f64> = match value {
        Value::Numbers(n) => n.clone(),
        Value::List(items) => items
            .iter()
            .enumerate()
            .map(|(i, v)| match v {
                Value::Number(n) => Ok(*n),
                v => Err(ModelError::option(format!("{path}[{i}]"), v.describe(), "a number")),
            })
            .collect::<Result<_, _>>()?,
        v => return Err(ModelError::option(path, v.describe(), "an array of numbers or a Float64Array")),
    };
    if out.len() > max {
        return Err(ModelError::option(path, format!("{} values", out.len()), format!("at most {max} {what}")));
    }
    Ok(out)
}

/// The car's parameters from an object with the paper's 16 names and any of the extensions'
/// (absent ones take their defaults, which leave the paper's car unchanged), validated.
pub fn parameters(value: &Value) -> Result<Parameters, ModelError> {
    let Value::Record(entries) = value else {
        return Err(ModelError::option("params", value.describe(), "an object"));
    };
    if let Some((key, _)) = entries.iter().find(|(k, _)| !PARAMETER_NAMES.contains(&k.as_str())) {
        let short: String = key.chars().take(40).collect();
        return Err(ModelError::UnknownField { field: short, expected: PARAMETER_NAMES.join(", "), parameter: true });
    }
    let mut values = Parameters::default().values();
    for (i, name) in PARAMETER_NAMES.iter().enumerate() {
        let invalid = |value: String| ModelError::InvalidParameter { field: name.to_string(), value, expected: "a number".into(), limits: None };
        values[i] = match entries.iter().find(|(k, _)| k == name).map(|(_, v)| v) {
            None | Some(Value::Undefined) if i >= PAPER_PARAMETER_COUNT => continue,
            None | Some(Value::Undefined) => return Err(invalid("missing".into())),
            Some(Value::Number(n)) => *n,
            Some(other) => return Err(invalid(other.describe())),
        };
    }
    Parameters::from_values(values)
}

/// `{ tolerance?, maxIterations? }` of the matrix iteration; absent options take the defaults.
pub fn iteration(value: &Value) -> Result<IterationSettings, ModelError> {
    if value.is_absent() {
        return Ok(IterationSettings::default());
    }
    let f = Fields::new(value, "", ITERATION_KEYS)?;
    IterationSettings::from_options(f.optional_number("tolerance")?, f.optional_number("maxIterations")?)
}

/// `{ y1: { amplitude, phaseDeg? }, … }` at `path`.
fn harmonic_wheels(value: &Value, path: &str) -> Result<WheelHarmonics, ModelError> {
    let f = Fields::new(value, path, WHEEL_HARMONIC_KEYS)?;
    let mut wheels: WheelHarmonics = [None; 4];
    for (r, name) in INPUT_NAMES.iter().enumerate() {
        let w = f.get(name);
        if w.is_absent() {
            continue;
        }
        let h = Fields::new(w, &f.path(name), HARMONIC_KEYS)?;
        wheels[r] = Some(Harmonic { amplitude: h.number("amplitude")?, phase_deg: h.optional_number("phaseDeg")?.unwrap_or(0.0) });
    }
    Ok(wheels)
}

/// `{ frequenciesHz, wheels }` of `frequencyResponse` and its RK4 cross-check.
pub fn frequency_response(value: &Value) -> Result<(Vec<f64>, WheelHarmonics), ModelError> {
    let f = Fields::new(value, "", FREQUENCY_RESPONSE_KEYS)?;
    let list = f.get("frequenciesHz");
    if matches!(list, Value::Undefined) {
        return Err(ModelError::option("frequenciesHz", "missing", "an array of frequencies in Hz"));
    }
    let frequencies = numbers(list, "frequenciesHz", frf::MAX_FREQUENCIES, "frequencies")?;
    let wheels = f.get("wheels");
    if matches!(wheels, Value::Undefined) {
        return Err(ModelError::option("wheels", "missing", "an object such as { y1: { amplitude: 0.01, phaseDeg: 0 } }"));
    }
    Ok((frequencies, harmonic_wheels(wheels, "wheels")?))
}

/// `{ frequencyHz, wheels }` of `forcedShape`.
pub fn forced_shape(value: &Value) -> Result<(f64, WheelHarmonics), ModelError> {
    let f = Fields::new(value, "", FORCED_SHAPE_KEYS)?;
    Ok((f.number("frequencyHz")?, harmonic_wheels(f.get("wheels"), "wheels")?))
}

/// `{ wavelength, speedsMps, amplitude?, tracks? }` of `roadSpeedResponse`.
pub fn road_speed(value: &Value) -> Result<RoadSpeedOptions, ModelError> {
    let f = Fields::new(value, "", ROAD_SPEED_KEYS)?;
    let wavelength = f.number("wavelength")?;
    let amplitude = f.optional_number("amplitude")?.unwrap_or(0.01);
    let tracks = [Tracks::InPhase, Tracks::AntiPhase, Tracks::RightOnly][f.choice("tracks", &frf::TRACK_PATTERNS)?.unwrap_or(0)];
    let speeds_mps = numbers(f.get("speedsMps"), "speedsMps", frf::MAX_FREQUENCIES, "speeds")?;
    Ok(RoadSpeedOptions { wavelength, speeds_mps, amplitude, tracks })
}

/// `coherence: { preset: "A".."E" }` or `{ omegaP, p, a?, w? }` at `path` (Chrono's class C preset
/// when absent), validated.
fn coherence(value: &Value, path: &str) -> Result<Coherence, ModelError> {
    if value.is_absent() {
        return Ok(Coherence::default());
    }
    let f = Fields::new(value, path, COHERENCE_KEYS)?;
    if let Some(preset) = f.text("preset")? {
        if let Some((key, _)) = f.entries.iter().find(|(k, v)| k != "preset" && !v.is_absent()) {
            return Err(ModelError::option(f.path(key), "given beside preset", "either preset or omegaP and p (with a and w), not both"));
        }
        let mut chars = preset.chars();
        return match (chars.next(), chars.next()) {
            (Some(class), None) if Coherence::preset(class).is_some() => Ok(Coherence::preset(class).unwrap_or_default()),
            _ => {
                let short: String = preset.chars().take(40).collect();
                Err(ModelError::option(f.path("preset"), crate::error::quoted(&short), "one of Chrono's class presets \"A\" … \"E\""))
            }
        };
    }
    let c = Coherence { omega_p: f.number("omegaP")?, p: f.number("p")?, a: f.optional_number("a")?.unwrap_or(1.0), w: f.optional_number("w")?.unwrap_or(2.0) };
    c.validate(path)?;
    Ok(c)
}

/// `tracks: "independent" | "identical" | "coherent"` with, for coherent tracks only, an optional
/// `coherence`; `path` is the object's own path ("" or "road").
fn tracks(f: &Fields) -> Result<TrackModel, ModelError> {
    let model = f.choice("tracks", &crate::inputs::road::TRACK_MODELS)?.unwrap_or(0);
    let given = f.get("coherence");
    if model != 2 && !given.is_absent() {
        return Err(ModelError::option(f.path("coherence"), "given", "no coherence unless tracks is \"coherent\""));
    }
    Ok(match model {
        0 => TrackModel::Independent,
        1 => TrackModel::Identical,
        _ => TrackModel::Coherent(coherence(given, &f.path("coherence"))?),
    })
}

/// The road of the ride calls, `roadClass` or `gd0` with `waviness`, `tracks` and `coherence`,
/// at `speed`.
fn ride_road(f: &Fields, speed: f64) -> Result<RoadSpectrum, ModelError> {
    let gd0 = match (f.text("roadClass")?, f.optional_number("gd0")?) {
        (Some(class), None) => spectral::class_roughness(class)?,
        (None, Some(gd0)) => gd0,
        (Some(_), Some(_)) => return Err(ModelError::option(f.path("gd0"), "given beside roadClass", "either roadClass or gd0, not both")),
        (None, None) => return Err(ModelError::option(f.path("roadClass"), "missing", "an ISO 8608 class \"A\" … \"H\" (or gd0, Gd(n0) in m³)")),
    };
    let waviness = f.optional_number("waviness")?.unwrap_or(2.0);
    Ok(RoadSpectrum { gd0, waviness, speed, tracks: tracks(f)? })
}

/// `bandHz: [low, high]`, by default 0.5–50 Hz.
fn band(f: &Fields) -> Result<Band, ModelError> {
    let v = f.get("bandHz");
    if v.is_absent() {
        return Ok(Band::default());
    }
    match numbers(v, &f.path("bandHz"), 2, "numbers")?.as_slice() {
        &[low, high] => Ok(Band { low, high }),
        _ => Err(ModelError::option(f.path("bandHz"), v.describe(), "[low, high] in Hz")),
    }
}

/// `rideSpectrum`'s options: the road at one speed, the band and the PSD grid (if given).
pub fn ride_spectrum(value: &Value) -> Result<(RoadSpectrum, Band, Option<Vec<f64>>), ModelError> {
    let f = Fields::new(value, "", RIDE_SPECTRUM_KEYS)?;
    let road = ride_road(&f, f.number("speedMps")?)?;
    let grid = f.get("frequenciesHz");
    let grid = if grid.is_absent() { None } else { Some(numbers(grid, "frequenciesHz", frf::MAX_FREQUENCIES, "frequencies")?) };
    Ok((road, band(&f)?, grid))
}

/// `rideVsSpeed`'s options: the road (its speed unset), the speeds and the band.
pub fn ride_vs_speed(value: &Value) -> Result<(RoadSpectrum, Vec<f64>, Band), ModelError> {
    let f = Fields::new(value, "", RIDE_VS_SPEED_KEYS)?;
    let speeds = numbers(f.get("speedsMps"), "speedsMps", spectral::MAX_SPEEDS, "speeds")?;
    Ok((ride_road(&f, speeds.first().copied().unwrap_or(1.0))?, speeds, band(&f)?))
}

/// One axis of `rideMap`: `{ name, values }`.
fn map_axis(value: &Value, path: &str) -> Result<MapAxis, ModelError> {
    let f = Fields::new(value, path, MAP_AXIS_KEYS)?;
    let name = f.text("name")?.ok_or_else(|| ModelError::option(f.path("name"), "missing", "the name of a car parameter (k2, c2, …)"))?;
    Ok(MapAxis { name: name.to_string(), values: numbers(f.get("values"), &f.path("values"), spectral::MAX_MAP_CELLS, "values")? })
}

/// `rideMap`'s options: the road, the two axes and the band.
pub fn ride_map(value: &Value) -> Result<(RoadSpectrum, MapAxis, MapAxis, Band), ModelError> {
    let f = Fields::new(value, "", RIDE_MAP_KEYS)?;
    let road = ride_road(&f, f.number("speedMps")?)?;
    Ok((road, map_axis(f.get("x"), "x")?, map_axis(f.get("y"), "y")?, band(&f)?))
}

/// "one of step, pulse, …": the kinds `wheels` takes, from the signal table.
fn signal_kinds() -> String {
    format!("one of {}", crate::inputs::signals::SIGNAL_KINDS.iter().map(|k| k.kind).collect::<Vec<_>>().join(", "))
}

/// One signal object at `path`, by its `kind`, validated.
fn signal(value: &Value, path: &str) -> Result<Signal, ModelError> {
    let kind = match value {
        Value::Record(entries) => entries.iter().find(|(k, _)| k == "kind").map_or(&UNDEFINED, |(_, v)| v),
        v => return Err(ModelError::option(path, v.describe(), "an object")),
    };
    let kind = match kind {
        Value::Text(s) => s.as_str(),
        v if v.is_absent() => return Err(ModelError::option(join(path, "kind"), "missing", signal_kinds())),
        v => return Err(ModelError::option(join(path, "kind"), v.describe(), "a string")),
    };
    let Some(spec) = crate::inputs::signals::signal_kind(kind) else {
        let short: String = kind.chars().take(40).collect();
        return Err(ModelError::option(join(path, "kind"), crate::error::quoted(&short), signal_kinds()));
    };
    let keys: Vec<&str> = std::iter::once("kind").chain(spec.fields.iter().map(|field| field.key)).collect();
    let f = Fields::new(value, path, &keys)?;
    let delay = f.optional_number("delay")?.unwrap_or(0.0);
    let signal = match kind {
        "step" => Signal::Step { height: f.number("height")?, delay },
        "pulse" => Signal::Pulse { height: f.number("height")?, duration: f.number("duration")?, delay },
        "halfSine" => Signal::HalfSine { height: f.number("height")?, duration: f.number("duration")?, delay },
        "harmonic" => Signal::Harmonic {
            amplitude: f.number("amplitude")?,
            frequency_hz: f.number("frequencyHz")?,
            phase_deg: f.optional_number("phaseDeg")?.unwrap_or(0.0),
            delay,
        },
        _ => Signal::Impulse { velocity: f.number("velocity")?, width: f.number("width")?, delay },
    };
    signal.validate(path)?;
    Ok(signal)
}

/// Most signals per wheel.
pub const MAX_SIGNALS: usize = 64;

/// `{ y1: Signal | Signal[], … }`, each signal validated under the path the caller wrote.
fn wheel_signals(value: &Value) -> Result<WheelSignals, ModelError> {
    let mut wheels = WheelSignals::none();
    if value.is_absent() {
        return Ok(wheels);
    }
    let f = Fields::new(value, "wheels", WHEEL_SIGNAL_KEYS)?;
    for (r, name) in INPUT_NAMES.iter().enumerate() {
        let path = f.path(name);
        match f.get(name) {
            v if v.is_absent() => {}
            Value::List(items) if items.len() > MAX_SIGNALS => {
                return Err(ModelError::option(path, format!("{} signals", items.len()), format!("at most {MAX_SIGNALS} signals per wheel")));
            }
            Value::List(items) => {
                for (i, item) in items.iter().enumerate() {
                    wheels.0[r].push(signal(item, &format!("{path}[{i}]"))?);
                }
            }
            one => wheels.0[r].push(signal(one, &path)?),
        }
    }
    Ok(wheels)
}

/// A profile's series at `path`: numbers (an array or a `Float64Array`) of at most
/// `profile::MAX_PROFILE_POINTS`; their values are the profile's to check.
fn profile_series(f: &Fields, key: &str) -> Result<Option<Vec<f64>>, ModelError> {
    let v = f.get(key);
    if v.is_absent() {
        return Ok(None);
    }
    numbers(v, &f.path(key), crate::inputs::profile::MAX_PROFILE_POINTS, "points").map(Some)
}

/// A profile's required series.
fn required_series(f: &Fields, key: &str, what: &str) -> Result<Vec<f64>, ModelError> {
    profile_series(f, key)?.ok_or_else(|| ModelError::option(f.path(key), "missing", what.to_string()))
}

const ROAD_KINDS: &str = "\"bump\", \"iso8608\" or \"profile\"";

/// `road: { kind: "bump", … } | { kind: "iso8608", … } | { kind: "profile", … }`, built into the
/// wheels' signals for this car; a profile also checks that it lasts the run's `duration`.
fn road(value: &Value, system: &System, duration: f64) -> Result<WheelSignals, ModelError> {
    let kind = match value {
        Value::Record(entries) => entries.iter().find(|(k, _)| k == "kind").map_or(&UNDEFINED, |(_, v)| v),
        v => return Err(ModelError::option("road", v.describe(), "an object")),
    };
    let wheelbase = system.params.L1 + system.params.L2;
    match kind {
        Value::Text(k) if k == "bump" => {
            let f = Fields::new(value, "road", BUMP_ROAD_KEYS)?;
            let sides = [Sides::Both, Sides::Right, Sides::Left][f.choice("sides", &crate::inputs::signals::BUMP_SIDES)?.unwrap_or(0)];
            let shape = [BumpShape::HalfSine, BumpShape::Pulse][f.choice("shape", &crate::inputs::signals::BUMP_SHAPES)?.unwrap_or(0)];
            let start = f.optional_number("start")?.unwrap_or(0.0);
            crate::inputs::road_events::bump(f.number("length")?, f.number("height")?, f.number("speed")?, sides, shape, start, wheelbase)
        }
        Value::Text(k) if k == "iso8608" => {
            let f = Fields::new(value, "road", ISO8608_ROAD_KEYS)?;
            let class = f.text("roadClass")?.ok_or_else(|| ModelError::option("road.roadClass", "missing", "a class letter A..H"))?;
            let tracks = tracks(&f)?;
            crate::inputs::road_events::iso8608(class, f.number("speed")?, f.optional_number("seed")?.unwrap_or(1.0), tracks, wheelbase, 2.0 * system.params.B)
        }
        Value::Text(k) if k == "profile" => {
            let f = Fields::new(value, "road", PROFILE_ROAD_KEYS)?;
            let distance = required_series(&f, "distance", "an array of distances, m")?;
            let left = required_series(&f, "left", "an array of the left track's elevations, m")?;
            let right = profile_series(&f, "right")?;
            let start = f.optional_number("start")?.unwrap_or(0.0);
            crate::inputs::road_events::profile(&distance, &left, right.as_deref(), f.number("speed")?, start, duration, wheelbase)
        }
        Value::Undefined | Value::Null => Err(ModelError::option("road.kind", "missing", ROAD_KINDS)),
        Value::Text(other) => {
            let short: String = other.chars().take(40).collect();
            Err(ModelError::option("road.kind", crate::error::quoted(&short), ROAD_KINDS))
        }
        other => Err(ModelError::option("road.kind", other.describe(), "a string")),
    }
}

/// `roadAnalysis`'s input `{ distance, left, right? }`: the series, unchecked.
pub fn road_analysis(value: &Value) -> Result<(Vec<f64>, Vec<f64>, Option<Vec<f64>>), ModelError> {
    let f = Fields::new(value, "", ROAD_ANALYSIS_KEYS)?;
    let distance = required_series(&f, "distance", "an array of distances, m")?;
    let left = required_series(&f, "left", "an array of the left track's elevations, m")?;
    Ok((distance, left, profile_series(&f, "right")?))
}

/// `trackCoherence`'s input `{ wavenumber, trackWidth, coherence? }`: the wavenumbers (cycles/m,
/// finite, ≥ 0), the track width b (m) and the coherence model (Chrono's class C preset without it).
pub fn track_coherence(value: &Value) -> Result<(Vec<f64>, f64, Coherence), ModelError> {
    let f = Fields::new(value, "", TRACK_COHERENCE_KEYS)?;
    let given = f.get("wavenumber");
    if given.is_absent() {
        return Err(ModelError::option("wavenumber", "missing", "an array of wavenumbers, cycles/m"));
    }
    let wavenumber = numbers(given, "wavenumber", crate::inputs::profile::MAX_PROFILE_POINTS, "wavenumbers")?;
    if let Some((i, n)) = wavenumber.iter().enumerate().find(|(_, n)| !(n.is_finite() && **n >= 0.0)) {
        return Err(ModelError::option(format!("wavenumber[{i}]"), *n, "a wavenumber ≥ 0, cycles/m").with_min(0.0, "cycles/m"));
    }
    let track_width = f.number("trackWidth")?;
    if !(track_width.is_finite() && track_width > 0.0 && track_width <= 100.0) {
        return Err(ModelError::option("trackWidth", track_width, "a track width b > 0 and ≤ 100 m (the paper's car: 2B = 1.5 m)").with_range(f64::MIN_POSITIVE, 100.0, "m"));
    }
    Ok((wavenumber, track_width, coherence(f.get("coherence"), "coherence")?))
}

/// `initial: { displacement?: [n], velocity?: [n] }`, one number per coordinate of the car (7, or
/// 8 with the seat).
fn initial(value: &Value, n: usize) -> Result<([f64; MAX_DOF], [f64; MAX_DOF]), ModelError> {
    let mut state = ([0.0; MAX_DOF], [0.0; MAX_DOF]);
    if value.is_absent() {
        return Ok(state);
    }
    let f = Fields::new(value, "initial", INITIAL_KEYS)?;
    for (key, target) in [("displacement", &mut state.0), ("velocity", &mut state.1)] {
        let list = f.get(key);
        if list.is_absent() {
            continue;
        }
        let path = f.path(key);
        let given = numbers(list, &path, n, "numbers")?;
        if given.len() != n {
            return Err(ModelError::option(path, format!("{} values", given.len()), format!("{n} numbers, one per coordinate ({})", DOF_NAMES[..n].join(", "))));
        }
        target[..n].copy_from_slice(&given);
    }
    Ok(state)
}

/// The options of `transientResponse`, the road's signals built for this car.
pub fn transient(value: &Value, system: &System) -> Result<TransientOptions, ModelError> {
    let f = Fields::new(value, "", TRANSIENT_KEYS)?;
    let duration = f.number("duration")?;
    let time_step = f.number("timeStep")?;
    let method = [Method::Exact, Method::Rk4][f.choice("method", &METHODS)?.unwrap_or(0)];
    let mut wheels = wheel_signals(f.get("wheels"))?;
    let road_value = f.get("road");
    if !road_value.is_absent() {
        wheels.extend(road(road_value, system, duration)?);
    }
    let (initial_displacement, initial_velocity) = initial(f.get("initial"), system.n())?;
    Ok(TransientOptions { duration, time_step, method, wheels, initial_displacement, initial_velocity })
}

/// `outputs` of a transient run: which of its series (`names`, in the result's order) the result
/// carries, as a mask over `names`; `None` (absent) for all of them.
pub fn outputs(value: &Value, names: &[&str]) -> Result<Option<Vec<bool>>, ModelError> {
    let outputs = match value {
        Value::Record(entries) => entries.iter().find(|(k, _)| k == "outputs").map_or(&UNDEFINED, |(_, v)| v),
        _ => &UNDEFINED,
    };
    if outputs.is_absent() {
        return Ok(None);
    }
    let expected = || format!("one of {}", names.iter().map(|n| crate::error::quoted(n)).collect::<Vec<_>>().join(", "));
    let Value::List(items) = outputs else {
        return Err(ModelError::option("outputs", outputs.describe(), format!("an array of names, each {}", expected())));
    };
    let mut mask = vec![false; names.len()];
    for (i, item) in items.iter().enumerate() {
        let position = match item {
            Value::Text(s) => names.iter().position(|n| n == s),
            _ => None,
        };
        match position {
            Some(k) => mask[k] = true,
            None => return Err(ModelError::option(format!("outputs[{i}]"), item.describe(), expected())),
        }
    }
    Ok(Some(mask))
}

/// `tyreContact` of the transient options: "linear" (the default) or "unilateral".
pub fn tyre_contact(value: &Value) -> Result<TyreContact, ModelError> {
    let f = Fields::new(value, "", TRANSIENT_KEYS)?;
    Ok([TyreContact::Linear, TyreContact::Unilateral][f.choice("tyreContact", &TYRE_CONTACTS)?.unwrap_or(0)])
}

/// The kinds of controller, as `control.kind` takes them.
pub const CONTROL_KINDS: [&str; 6] = ["passive", "skyhook", "groundhook", "hybrid", "lqr", "semiActive"];

/// `control` of an analysis' options (absent: the passive car): `{ kind, … }` with the
/// controller's own fields (`crate::analysis::control`). Missing LQR weights take the defaults.
pub fn control(options: &Value) -> Result<Control, ModelError> {
    let value = match options {
        Value::Record(entries) => entries.iter().find(|(k, _)| k == "control").map_or(&UNDEFINED, |(_, v)| v),
        _ => &UNDEFINED,
    };
    if value.is_absent() {
        return Ok(Control::Passive);
    }
    let kind = match value {
        Value::Record(entries) => entries.iter().find(|(k, _)| k == "kind").map_or(&UNDEFINED, |(_, v)| v),
        v => return Err(ModelError::option("control", v.describe(), "an object such as { kind: \"skyhook\", gain: 2000 }")),
    };
    let kinds = || CONTROL_KINDS.iter().map(|k| crate::error::quoted(k)).collect::<Vec<_>>().join(", ");
    let kind = match kind {
        Value::Text(k) if CONTROL_KINDS.contains(&k.as_str()) => k.as_str(),
        Value::Text(k) => return Err(ModelError::option("control.kind", crate::error::quoted(&k.chars().take(40).collect::<String>()), format!("one of {}", kinds()))),
        v if v.is_absent() => return Err(ModelError::option("control.kind", "missing", format!("one of {}", kinds()))),
        v => return Err(ModelError::option("control.kind", v.describe(), "a string")),
    };
    let keys = match kind {
        "passive" => PASSIVE_KEYS,
        "skyhook" | "groundhook" => HOOK_KEYS,
        "hybrid" => HYBRID_KEYS,
        "lqr" => LQR_KEYS,
        _ => SEMI_ACTIVE_KEYS,
    };
    let f = Fields::new(value, "control", keys)?;
    let control = match kind {
        "passive" => Control::Passive,
        "skyhook" => Control::Skyhook { gain: f.number("gain")? },
        "groundhook" => Control::Groundhook { gain: f.number("gain")? },
        "hybrid" => Control::Hybrid { gain: f.number("gain")?, alpha: f.number("alpha")? },
        "lqr" => Control::Lqr(lqr_weights(f.get("weights"), "control.weights")?),
        _ => {
            let law = [SemiActiveLaw::Skyhook, SemiActiveLaw::Groundhook][f.choice("law", &SEMI_ACTIVE_LAWS)?.unwrap_or(0)];
            let switching = [Switching::Continuous, Switching::OnOff][f.choice("switching", &SWITCHINGS)?.unwrap_or(0)];
            let gain = match switching {
                Switching::Continuous => f.number("gain")?,
                Switching::OnOff => f.optional_number("gain")?.unwrap_or(0.0),
            };
            Control::SemiActive(SemiActive { law, gain, c_min: f.number("cMin")?, c_max: f.number("cMax")?, switching })
        }
    };
    control.validate()?;
    Ok(control)
}

/// LQR weights `{ heave?, pitch?, roll?, travel?, tyre?, force? }` at `path` (absent ones, or
/// the whole object absent, take the defaults), validated.
pub fn lqr_weights(value: &Value, path: &str) -> Result<LqrWeights, ModelError> {
    let mut values = LqrWeights::default().values();
    if !value.is_absent() {
        let w = Fields::new(value, path, LQR_WEIGHT_KEYS)?;
        for (v, name) in values.iter_mut().zip(LqrWeights::NAMES) {
            if let Some(x) = w.optional_number(name)? {
                *v = x;
            }
        }
    }
    let [heave, pitch, roll, travel, tyre, force] = values;
    let weights = LqrWeights { heave, pitch, roll, travel, tyre, force };
    weights.validate_at(path)?;
    Ok(weights)
}

/// Options that may hold only the given keys (`dampedModes`' `{ control }`).
pub fn keys_only(value: &Value, allowed: &[&str]) -> Result<(), ModelError> {
    Fields::new(value, "", allowed).map(|_| ())
}

/// `quarterCarResponse`'s `{ frequenciesHz, control? }`: the frequencies.
pub fn quarter_car(value: &Value) -> Result<Vec<f64>, ModelError> {
    let f = Fields::new(value, "", QUARTER_CAR_KEYS)?;
    let list = f.get("frequenciesHz");
    if list.is_absent() {
        return Err(ModelError::option("frequenciesHz", "missing", "an array of frequencies in Hz"));
    }
    numbers(list, "frequenciesHz", frf::MAX_FREQUENCIES, "frequencies")
}

/// A record's samples: a `Float64Array` or an array of numbers, each finite (refused at
/// `samples[i]`), at most `measures::vibration::MAX_RECORD_SAMPLES`.
pub fn record_samples(value: &Value) -> Result<Vec<f64>, ModelError> {
    let max = crate::measures::vibration::MAX_RECORD_SAMPLES;
    let samples = match value {
        Value::Numbers(n) => n.clone(),
        Value::List(items) if items.len() <= max => items
            .iter()
            .enumerate()
            .map(|(i, v)| match v {
                Value::Number(n) => Ok(*n),
                v => Err(ModelError::option(format!("samples[{i}]"), v.describe(), "a number (an acceleration, m/s²)")),
            })
            .collect::<Result<_, _>>()?,
        Value::List(items) => return Err(ModelError::option("samples", format!("{} values", items.len()), format!("at most {max} samples"))),
        v => return Err(ModelError::option("samples", v.describe(), "a Float64Array or an array of accelerations, m/s²")),
    };
    if let Some(i) = samples.iter().position(|v| !v.is_finite()) {
        return Err(ModelError::option(format!("samples[{i}]"), samples[i], "a finite acceleration, m/s²"));
    }
    Ok(samples)
}

/// A record's sampling step from `timeStep` (s) or `sampleRateHz`, exactly one.
fn record_step(f: &Fields) -> Result<f64, ModelError> {
    crate::measures::vibration::record_step(f.optional_number("timeStep")?, f.optional_number("sampleRateHz")?)
}

/// `evaluateVibration`'s options `{ timeStep | sampleRateHz, weighting? }`: the step and the
/// weighting ("Wk" by default, ISO 2631-1's vertical one).
pub fn vibration(value: &Value) -> Result<(f64, Weighting), ModelError> {
    let f = Fields::new(value, "", VIBRATION_KEYS)?;
    let weighting = Weighting::ALL[f.choice("weighting", &WEIGHTING_NAMES)?.unwrap_or(0)];
    Ok((record_step(&f)?, weighting))
}

/// `estimateRide`'s options `{ timeStep | sampleRateHz, speedMps, bandHz?, tracks? }`.
pub fn ride_estimate(value: &Value) -> Result<EstimateOptions, ModelError> {
    let f = Fields::new(value, "", RIDE_ESTIMATE_KEYS)?;
    let step = record_step(&f)?;
    let speed = f.number("speedMps")?;
    let band = if f.get("bandHz").is_absent() { None } else { Some(band(&f)?) };
    let tracks = [TrackModel::Independent, TrackModel::Identical][f.choice("tracks", &ESTIMATE_TRACKS)?.unwrap_or(0)];
    Ok(EstimateOptions { step, speed, band, tracks })
}

/// Shorthand for building values natively (tests, benches): a record from pairs.
pub fn record(pairs: &[(&str, Value)]) -> Value {
    Value::Record(pairs.iter().map(|(k, v)| (k.to_string(), v.clone())).collect())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn n(x: f64) -> Value {
        Value::Number(x)
    }
    fn field_of(e: ModelError) -> String {
        e.parts().field.to_string()
    }

    /// The fields of an interface of `OPTIONS_TYPESCRIPT`, each with whether it is optional.
    fn interface_fields(name: &str) -> Vec<(String, bool)> {
        let start = OPTIONS_TYPESCRIPT.find(&format!("export interface {name} {{\n")).unwrap_or_else(|| panic!("no interface {name}"));
        let body = &OPTIONS_TYPESCRIPT[start..];
        let body = &body[body.find('\n').unwrap() + 1..body.find("\n}").unwrap()];
        body.lines().map(|line| {
            let key = line.trim().split(':').next().unwrap();
            (key.trim_end_matches('?').to_string(), key.ends_with('?'))
        }).collect()
    }

    /// The string literals of a union type alias of `OPTIONS_TYPESCRIPT`.
    fn union_members(name: &str) -> Vec<String> {
        let line = OPTIONS_TYPESCRIPT.lines().find(|l| l.starts_with(&format!("export type {name} = "))).unwrap_or_else(|| panic!("no type {name}"));
        line.split('"').skip(1).step_by(2).map(str::to_string).collect()
    }

    #[test]
    fn the_option_types_name_what_the_model_tables_name() {
        // Each signal's interface has the signal table's fields, optional where it says so.
        for (interface, kind) in [("StepSignal", "step"), ("PulseSignal", "pulse"), ("HalfSineSignal", "halfSine"), ("HarmonicSignal", "harmonic"), ("ImpulseSignal", "impulse")] {
            let spec = crate::inputs::signals::signal_kind(kind).unwrap();
            let expected: Vec<(String, bool)> = std::iter::once(("kind".to_string(), false)).chain(spec.fields.iter().map(|f| (f.key.to_string(), f.optional))).collect();
            assert_eq!(interface_fields(interface), expected, "{interface}");
        }
        assert_eq!(crate::inputs::signals::SIGNAL_KINDS.len(), 5, "a new signal kind needs its interface here");
        for keys in [WHEEL_HARMONIC_KEYS, WHEEL_SIGNAL_KEYS] {
            assert_eq!(keys, INPUT_NAMES);
        }
        assert_eq!(LQR_WEIGHT_KEYS, LqrWeights::NAMES);
        assert_eq!(union_members("TransientSeries"), crate::output::TRANSIENT_SERIES);
        let weightings: Vec<String> = interface_fields("VibrationOptions").iter().map(|(k, _)| k.clone()).collect();
        assert_eq!(weightings, ["timeStep", "sampleRateHz", "weighting"]);
        assert!(OPTIONS_TYPESCRIPT.contains(&format!("weighting?: {};", WEIGHTING_NAMES.map(|w| format!("\"{w}\"")).join(" | "))));
        // Every controller kind has its interface.
        let kinds: Vec<String> = ["PassiveControl", "HookControl", "HybridControl", "LqrControl", "SemiActiveControl"]
            .iter()
            .flat_map(|i| OPTIONS_TYPESCRIPT[OPTIONS_TYPESCRIPT.find(&format!("interface {i} ")).unwrap()..].lines().nth(1).unwrap().split('"').skip(1).step_by(2).map(str::to_string).collect::<Vec<_>>())
            .collect();
        assert_eq!(kinds, CONTROL_KINDS);
    }

    #[test]
    fn every_choice_the_types_offer_is_one_the_reader_takes() {
        let choices: [(&str, &str, &[&str]); 12] = [
            ("RoadSpeedOptions", "tracks", &frf::TRACK_PATTERNS),
            ("RideSpectrumOptions", "tracks", &crate::inputs::road::TRACK_MODELS),
            ("RideVsSpeedOptions", "tracks", &crate::inputs::road::TRACK_MODELS),
            ("RideMapOptions", "tracks", &crate::inputs::road::TRACK_MODELS),
            ("Iso8608Road", "tracks", &crate::inputs::road::TRACK_MODELS),
            ("BumpRoad", "sides", &crate::inputs::signals::BUMP_SIDES),
            ("BumpRoad", "shape", &crate::inputs::signals::BUMP_SHAPES),
            ("TransientOptions", "method", &METHODS),
            ("TransientOptions", "tyreContact", &TYRE_CONTACTS),
            ("SemiActiveControl", "law", &SEMI_ACTIVE_LAWS),
            ("SemiActiveControl", "switching", &SWITCHINGS),
            ("RideEstimateOptions", "tracks", &ESTIMATE_TRACKS),
        ];
        let mut checked = 0;
        for (interface, key, list) in choices.iter().copied().chain([("VibrationOptions", "weighting", &WEIGHTING_NAMES[..])]) {
            let start = OPTIONS_TYPESCRIPT.find(&format!("export interface {interface} {{")).unwrap();
            let body = &OPTIONS_TYPESCRIPT[start..start + OPTIONS_TYPESCRIPT[start..].find("\n}").unwrap()];
            let line = body.lines().find(|l| l.trim().starts_with(&format!("{key}?:")) || l.trim().starts_with(&format!("{key}:"))).unwrap();
            let ty = line.split_once(':').unwrap().1.trim().trim_end_matches(';');
            let members: Vec<String> = match ty {
                "TrackModel" => union_members("TrackModel"),
                ty => ty.split('"').skip(1).step_by(2).map(str::to_string).collect(),
            };
            assert_eq!(members, list, "{interface}.{key}");
            checked += 1;
        }
        assert_eq!(checked, choices.len() + 1);
        // Every field typed as a choice of strings (other than a kind) is one of those above.
        let mut interface = "";
        for line in OPTIONS_TYPESCRIPT.lines() {
            if let Some(name) = line.strip_prefix("export interface ") {
                interface = name.trim_end_matches(" {");
            } else if let Some((key, ty)) = line.strip_prefix("  ").and_then(|l| l.split_once(": ")) {
                let key = key.trim_end_matches('?');
                if key != "kind" && (ty.starts_with('"') || ty == "TrackModel;") && (interface, key) != ("Coherence", "preset") && interface != "VibrationOptions" {
                    assert!(choices.iter().any(|(i, k, _)| (*i, *k) == (interface, key)), "{interface}.{key} is a choice without its check here");
                }
            }
        }
        // The road classes and coherence presets the types offer are the ones the model knows.
        for class in union_members("RoadClass") {
            assert!(spectral::class_roughness(&class).is_ok(), "{class}");
        }
        assert!(spectral::class_roughness("I").is_err());
        let presets = OPTIONS_TYPESCRIPT.lines().find(|l| l.trim().starts_with("preset?:")).unwrap();
        for preset in presets.split('"').skip(1).step_by(2) {
            assert!(Coherence::preset(preset.chars().next().unwrap()).is_some(), "{preset}");
        }
        assert!(Coherence::preset('F').is_none());
    }

    #[test]
    fn a_key_the_reader_refuses_is_one_its_table_lacks() {
        let harmonic = record(&[("frequenciesHz", Value::List(vec![n(1.0)])), ("wheels", record(&[("y1", record(&[("amplitude", n(0.01))]))]))]);
        assert!(frequency_response(&harmonic).is_ok());
        for key in FREQUENCY_RESPONSE_KEYS {
            assert!(interface_fields("FrequencyResponseOptions").iter().any(|(k, _)| k == key));
        }
        let mut extra = harmonic.clone();
        if let Value::Record(e) = &mut extra {
            e.push(("frequencyHz".into(), n(1.0)));
        }
        assert_eq!(field_of(frequency_response(&extra).unwrap_err()), "frequencyHz");
        assert!(!interface_fields("FrequencyResponseOptions").iter().any(|(k, _)| k == "frequencyHz"));
    }

    #[test]
    fn parameters_name_the_field_or_the_unknown_key() {
        let d = Parameters::default();
        let entries: Vec<(String, Value)> = PARAMETER_NAMES.iter().zip(d.values()).map(|(k, v)| (k.to_string(), n(v))).collect();
        assert_eq!(parameters(&Value::Record(entries.clone())).unwrap(), d);
        let mut bad = entries.clone();
        bad[2].1 = n(-1.0);
        assert_eq!(field_of(parameters(&Value::Record(bad)).unwrap_err()), "m3");
        let mut typo = entries.clone();
        typo.push(("k_2".into(), n(6e4)));
        let e = parameters(&Value::Record(typo)).unwrap_err();
        assert_eq!((e.parts().field, e.parts().kind), ("k_2", "unknownField"));
        assert!(e.to_string().starts_with("unknown field params.k_2"));
        let missing: Vec<_> = entries.into_iter().filter(|(k, _)| k != "m2").collect();
        assert!(parameters(&Value::Record(missing)).unwrap_err().to_string().contains("m2 = missing"));
    }

    #[test]
    fn nested_fields_are_named_by_the_path_the_caller_wrote() {
        let sys = System::new(&Parameters::default()).unwrap();
        let pulse = |d: f64| record(&[("kind", Value::Text("pulse".into())), ("height", n(0.1)), ("duration", n(d))]);
        // One signal: its path has no index.
        let one = record(&[("duration", n(1.0)), ("timeStep", n(1e-3)), ("wheels", record(&[("y2", pulse(-1.0))]))]);
        assert_eq!(field_of(transient(&one, &sys).unwrap_err()), "wheels.y2.duration");
        // A list: the index of the bad one.
        let list = record(&[("duration", n(1.0)), ("timeStep", n(1e-3)), ("wheels", record(&[("y1", Value::List(vec![pulse(0.1), pulse(-1.0)]))]))]);
        assert_eq!(field_of(transient(&list, &sys).unwrap_err()), "wheels.y1[1].duration");
        let typo = record(&[("duration", n(1.0)), ("timeStep", n(1e-3)), ("metod", Value::Text("rk4".into()))]);
        let e = transient(&typo, &sys).unwrap_err();
        assert_eq!((field_of(e.clone()), e.parts().kind), ("metod".to_string(), "unknownField"));
        let harmonic = record(&[("frequenciesHz", Value::List(vec![n(1.0)])), ("wheels", record(&[("y1", record(&[("amplitude", Value::Text("big".into()))]))]))]);
        assert_eq!(field_of(frequency_response(&harmonic).unwrap_err()), "wheels.y1.amplitude");
        let bad_element = record(&[("frequenciesHz", Value::List(vec![n(1.0), Value::Null])), ("wheels", record(&[]))]);
        assert_eq!(field_of(frequency_response(&bad_element).unwrap_err()), "frequenciesHz[1]");
    }

    #[test]
    fn a_records_options_and_samples_are_refused_at_their_fields() {
        let text = |s: &str| Value::Text(s.into());
        assert_eq!(vibration(&record(&[("sampleRateHz", n(100.0))])).unwrap(), (0.01, Weighting::Wk));
        assert_eq!(vibration(&record(&[("timeStep", n(0.001)), ("weighting", text("Wf"))])).unwrap(), (0.001, Weighting::Wf));
        assert_eq!(field_of(vibration(&record(&[("sampleRateHz", n(20.0))])).unwrap_err()), "sampleRateHz");
        assert_eq!(field_of(vibration(&record(&[("timeStep", n(1.0))])).unwrap_err()), "timeStep");
        assert_eq!(field_of(vibration(&record(&[("sampleRateHz", n(100.0)), ("weighting", text("Wz"))])).unwrap_err()), "weighting");
        assert_eq!(field_of(vibration(&record(&[("sampleRate", n(100.0))])).unwrap_err()), "sampleRate");
        assert_eq!(record_samples(&Value::Numbers(vec![1.0, 2.0])).unwrap(), vec![1.0, 2.0]);
        assert_eq!(field_of(record_samples(&Value::Numbers(vec![1.0, f64::NAN])).unwrap_err()), "samples[1]");
        assert_eq!(field_of(record_samples(&Value::List(vec![n(1.0), text("x")])).unwrap_err()), "samples[1]");
        assert_eq!(field_of(record_samples(&text("x")).unwrap_err()), "samples");
        let e = ride_estimate(&record(&[("sampleRateHz", n(100.0)), ("speedMps", n(20.0)), ("bandHz", Value::List(vec![n(1.0), n(10.0)]))])).unwrap();
        assert_eq!((e.speed, e.band.unwrap().high), (20.0, 10.0));
        assert_eq!(field_of(ride_estimate(&record(&[("sampleRateHz", n(100.0))])).unwrap_err()), "speedMps");
    }

    #[test]
    fn outputs_name_the_series_wanted_and_refuse_unknown_ones_by_index() {
        let names = ["time", "response", "energy"];
        let text = |s: &str| Value::Text(s.into());
        assert_eq!(outputs(&record(&[("duration", n(1.0))]), &names).unwrap(), None);
        let some = record(&[("outputs", Value::List(vec![text("energy"), text("time")]))]);
        assert_eq!(outputs(&some, &names).unwrap(), Some(vec![true, false, true]));
        assert_eq!(outputs(&record(&[("outputs", Value::List(vec![]))]), &names).unwrap(), Some(vec![false; 3]));
        let e = outputs(&record(&[("outputs", Value::List(vec![text("time"), text("speed")]))]), &names).unwrap_err();
        assert_eq!(field_of(e.clone()), "outputs[1]");
        assert!(e.to_string().contains("\"speed\""), "{e}");
        assert_eq!(field_of(outputs(&record(&[("outputs", text("time"))]), &names).unwrap_err()), "outputs");
    }

    #[test]
    fn road_profiles_and_coherence_are_refused_at_the_field_the_caller_wrote() {
        let sys = System::new(&Parameters::default()).unwrap();
        let text = |s: &str| Value::Text(s.into());
        let list = |v: &[f64]| Value::List(v.iter().map(|&x| n(x)).collect());
        let distance: Vec<f64> = (0..40).map(|i| i as f64 * 0.5).collect();
        let mut bad_distance = distance.clone();
        bad_distance[17] = bad_distance[16];
        let profile = |d: &[f64], left: Value, extra: &[(&str, Value)]| {
            let mut road = vec![("kind", text("profile")), ("distance", Value::Numbers(d.to_vec())), ("left", left), ("speed", n(10.0))];
            road.extend_from_slice(extra);
            record(&[("duration", n(1.0)), ("timeStep", n(1e-3)), ("road", record(&road))])
        };
        let flat = list(&[0.0; 40]);
        assert!(transient(&profile(&distance, flat.clone(), &[]), &sys).is_ok());
        assert_eq!(field_of(transient(&profile(&bad_distance, flat.clone(), &[]), &sys).unwrap_err()), "road.distance[17]");
        let mut bumpy = vec![0.0; 40];
        bumpy[3] = f64::NAN;
        assert_eq!(field_of(transient(&profile(&distance, list(&bumpy), &[]), &sys).unwrap_err()), "road.left[3]");
        assert_eq!(field_of(transient(&profile(&distance, list(&[0.0; 39]), &[]), &sys).unwrap_err()), "road.left[39]");
        assert_eq!(field_of(transient(&profile(&distance, flat.clone(), &[("right", list(&[0.0; 41]))]), &sys).unwrap_err()), "road.right[40]");
        assert_eq!(field_of(transient(&profile(&distance, flat.clone(), &[("right", text("x"))]), &sys).unwrap_err()), "road.right");
        assert_eq!(field_of(transient(&profile(&distance, flat.clone(), &[("start", n(-1e7))]), &sys).unwrap_err()), "road.start");
        // 19.5 m at 10 m/s lasts 1.95 s: a 3 s run is refused at its duration.
        let mut long = profile(&distance, flat.clone(), &[]);
        if let Value::Record(e) = &mut long {
            e[0].1 = n(3.0);
        }
        let e = transient(&long, &sys).unwrap_err();
        assert_eq!(field_of(e.clone()), "duration");
        assert!(e.to_string().contains("1.950 s"), "{e}");
        let no_left = record(&[("duration", n(1.0)), ("timeStep", n(1e-3)), ("road", record(&[("kind", text("profile")), ("distance", list(&distance)), ("speed", n(10.0))]))]);
        assert_eq!(field_of(transient(&no_left, &sys).unwrap_err()), "road.left");
        // Coherence: only with coherent tracks, a preset or the parameters, each named.
        let iso = |extra: &[(&str, Value)]| {
            let mut road = vec![("kind", text("iso8608")), ("roadClass", text("C")), ("speed", n(20.0))];
            road.extend_from_slice(extra);
            record(&[("duration", n(0.1)), ("timeStep", n(1e-3)), ("road", record(&road))])
        };
        assert!(transient(&iso(&[("tracks", text("coherent"))]), &sys).is_ok());
        assert!(transient(&iso(&[("tracks", text("coherent")), ("coherence", record(&[("preset", text("E"))]))]), &sys).is_ok());
        assert_eq!(field_of(transient(&iso(&[("coherence", record(&[("preset", text("E"))]))]), &sys).unwrap_err()), "road.coherence");
        assert_eq!(field_of(transient(&iso(&[("tracks", text("coherent")), ("coherence", record(&[("preset", text("F"))]))]), &sys).unwrap_err()), "road.coherence.preset");
        assert_eq!(field_of(transient(&iso(&[("tracks", text("coherent")), ("coherence", record(&[("preset", text("A")), ("p", n(1.0))]))]), &sys).unwrap_err()), "road.coherence.p");
        assert_eq!(field_of(transient(&iso(&[("tracks", text("coherent")), ("coherence", record(&[("omegaP", n(3.0))]))]), &sys).unwrap_err()), "road.coherence.p");
        assert_eq!(field_of(transient(&iso(&[("tracks", text("coherent")), ("coherence", record(&[("omegaP", n(-3.0)), ("p", n(1.0))]))]), &sys).unwrap_err()), "road.coherence.omegaP");
        assert_eq!(field_of(transient(&iso(&[("tracks", text("coherent")), ("coherence", record(&[("omega_p", n(3.0))]))]), &sys).unwrap_err()), "road.coherence.omega_p");
        assert_eq!(field_of(transient(&iso(&[("tracks", text("parallel"))]), &sys).unwrap_err()), "road.tracks");
        let ride = |extra: &[(&str, Value)]| {
            let mut o = vec![("roadClass", text("C")), ("speedMps", n(20.0))];
            o.extend_from_slice(extra);
            record(&o)
        };
        let (road, _, _) = ride_spectrum(&ride(&[("tracks", text("coherent")), ("coherence", record(&[("omegaP", n(2.0)), ("p", n(1.0)), ("w", n(1.5))]))])).unwrap();
        assert_eq!(road.tracks, TrackModel::Coherent(Coherence { omega_p: 2.0, p: 1.0, a: 1.0, w: 1.5 }));
        assert_eq!(ride_spectrum(&ride(&[("tracks", text("coherent"))])).unwrap().0.tracks, TrackModel::Coherent(Coherence::default()));
        assert_eq!(field_of(ride_spectrum(&ride(&[("tracks", text("coherent")), ("coherence", record(&[("omegaP", n(2.0)), ("p", n(1.0)), ("a", n(f64::INFINITY))]))])).unwrap_err()), "coherence.a");
        assert_eq!(field_of(ride_vs_speed(&record(&[("roadClass", text("C")), ("speedsMps", list(&[10.0])), ("tracks", text("identical")), ("coherence", record(&[]))])).unwrap_err()), "coherence");
        // trackCoherence's input.
        let widths = |b: f64| record(&[("wavenumber", list(&[0.0, 0.1, 1.0])), ("trackWidth", n(b))]);
        let (wn, b, c) = track_coherence(&widths(1.5)).unwrap();
        assert_eq!((wn, b, c), (vec![0.0, 0.1, 1.0], 1.5, Coherence::default()));
        assert_eq!(field_of(track_coherence(&widths(0.0)).unwrap_err()), "trackWidth");
        assert_eq!(field_of(track_coherence(&record(&[("wavenumber", list(&[0.1, -1.0])), ("trackWidth", n(1.5))])).unwrap_err()), "wavenumber[1]");
        assert_eq!(field_of(track_coherence(&record(&[("trackWidth", n(1.5))])).unwrap_err()), "wavenumber");
        let preset = record(&[("wavenumber", list(&[0.1])), ("trackWidth", n(1.5)), ("coherence", record(&[("preset", text("E"))]))]);
        assert_eq!(track_coherence(&preset).unwrap().2, Coherence::preset('E').unwrap());
        assert_eq!(field_of(track_coherence(&record(&[("wavenumber", list(&[0.1])), ("trackWidth", n(1.5)), ("coherence", record(&[("preset", text("F"))]))])).unwrap_err()), "coherence.preset");
        // roadAnalysis's input.
        assert_eq!(field_of(road_analysis(&record(&[("distance", list(&distance))])).unwrap_err()), "left");
        assert_eq!(field_of(road_analysis(&record(&[("distance", list(&distance)), ("left", flat.clone()), ("rigth", flat.clone())])).unwrap_err()), "rigth");
        let (d, l, r) = road_analysis(&record(&[("distance", list(&distance)), ("left", flat)])).unwrap();
        assert_eq!((d.len(), l.len(), r), (40, 40, None));
    }
}
