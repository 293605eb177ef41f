//! The numeric exports: parameters, model facts, the `Car` class with one method per analysis,
//! and the functional exports, each of which builds a `Car` and calls its method.

use super::options::*;
use super::*;
use crate::analysis::frf;
use crate::analysis::modal::{self, IdentifiedMode, ModeTable, NaturalMode};
use crate::analysis::transient;
use crate::model::assembly::{full_car_model, full_car_symbolic};
use crate::model::{DOF_LATEX, DOF_NAMES, INPUT_NAMES, PAPER_TABLE, WHEELS};
use std::cell::OnceCell;

/// The paper's car (section 3) with this project's assumed damping.
#[wasm_bindgen(js_name = defaultParameters)]
pub fn default_parameters() -> JsResult {
    to_js(&Parameters::default())
}

/// The validated parameters as a plain object; throws like `new Car`.
#[wasm_bindgen(js_name = validateParameters)]
pub fn validate_parameters(params: JsValue) -> JsResult {
    to_js(&parse_parameters(&params).map_err(js_error)?)
}

#[derive(Serialize)]
#[serde(rename_all = "camelCase")]
struct DofInfo {
    name: &'static str,
    latex: &'static str,
    plain: &'static str,
    nondimensional: &'static str,
    nondimensional_latex: &'static str,
    unit: &'static str,
    description: &'static str,
    positive: &'static str,
    motion: &'static str,
    group: usize,
}

#[derive(Serialize)]
#[serde(rename_all = "camelCase")]
struct InputInfo {
    name: &'static str,
    latex: &'static str,
    plain: &'static str,
    corner: &'static str,
    axle: &'static str,
    side: &'static str,
    short: &'static str,
}

#[derive(Serialize)]
struct GroupName {
    group: usize,
    name: String,
    dofs: Vec<&'static str>,
}

#[derive(Serialize)]
#[serde(rename_all = "camelCase")]
struct PaperRow {
    id: &'static str,
    frequency_hz: f64,
}

#[derive(Serialize)]
#[serde(rename_all = "camelCase")]
struct PaperFrequencies {
    group1: Vec<f64>,
    group2: Vec<f64>,
}

#[derive(Serialize)]
#[serde(rename_all = "camelCase")]
struct ModelInfo {
    parameters: Vec<params::ParameterInfo>,
    damping_source: &'static str,
    dofs: Vec<DofInfo>,
    inputs: Vec<InputInfo>,
    groups: Vec<GroupName>,
    paper_table: Vec<PaperRow>,
    paper_frequencies: PaperFrequencies,
}

/// Static facts about the model: parameters with units, coordinates, wheels, groups, the paper's table.
#[wasm_bindgen(js_name = modelInfo)]
pub fn model_info() -> JsResult {
    let model = full_car_model();
    let groups = &full_car_symbolic().groups;
    let group_of = |i: usize| groups.iter().position(|g| g.contains(&i)).map_or(0, |g| g + 1);
    let dofs = model
        .coordinates
        .iter()
        .enumerate()
        .map(|(i, c)| DofInfo {
            name: c.name,
            latex: c.latex,
            plain: c.plain,
            nondimensional: c.nondimensional,
            nondimensional_latex: c.nondimensional_latex,
            unit: c.motion.unit(),
            description: c.description,
            positive: c.positive,
            motion: c.motion.name(),
            group: group_of(i),
        })
        .collect();
    let inputs = WHEELS
        .iter()
        .map(|w| InputInfo { name: w.name, latex: w.latex, plain: w.plain, corner: w.corner, axle: w.axle.name(), side: w.side.name(), short: w.short })
        .collect();
    let groups = groups
        .iter()
        .enumerate()
        .map(|(g, idx)| GroupName { group: g + 1, name: crate::model::group_name(&model.coordinates, idx), dofs: idx.iter().map(|&i| DOF_NAMES[i]).collect() })
        .collect();
    let of_group = |g: &str| PAPER_TABLE.iter().filter(|(id, _)| id.starts_with(g)).map(|&(_, f)| f).collect();
    to_js(&ModelInfo {
        parameters: params::parameter_info(),
        damping_source: params::DAMPING_SOURCE,
        dofs,
        inputs,
        groups,
        paper_table: PAPER_TABLE.iter().map(|&(id, frequency_hz)| PaperRow { id, frequency_hz }).collect(),
        paper_frequencies: PaperFrequencies { group1: of_group("1."), group2: of_group("2.") },
    })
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
struct PresetOut {
    id: &'static str,
    name: &'static str,
    description: &'static str,
    source: &'static str,
    params: Parameters,
}

/// The paper's transient cases and common road events, as options for `transientResponse`.
#[wasm_bindgen(js_name = transientPresets)]
pub fn transient_presets() -> JsResult {
    to_js(&crate::model::presets::transient_cases())
}

// ---------------------------------------------------------------------------------------------
// Results as JS.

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

#[derive(Serialize)]
#[serde(rename_all = "camelCase")]
struct DampedOut<'a> {
    group: usize,
    natural_frequency_hz: f64,
    damped_frequency_hz: f64,
    damping_ratio: f64,
    real: f64,
    imag: f64,
    oscillatory: bool,
    mode: Option<&'a str>,
}

impl<'a> DampedOut<'a> {
    fn new(m: &modal::DampedMode, mode: Option<&'a str>) -> Self {
        DampedOut {
            group: m.group,
            natural_frequency_hz: m.natural_frequency_hz,
            damped_frequency_hz: m.damped_frequency_hz,
            damping_ratio: m.damping_ratio,
            real: m.real,
            imag: m.imag,
            oscillatory: m.oscillatory,
            mode,
        }
    }
}

#[derive(Serialize)]
#[serde(rename_all = "camelCase")]
struct PairedOut {
    natural_frequency_hz: f64,
    damped_frequency_hz: f64,
    damping_ratio: f64,
    real: f64,
    imag: f64,
}

#[derive(Serialize)]
#[serde(rename_all = "camelCase")]
struct ModeOut<'a> {
    group: usize,
    order: usize,
    id: &'a str,
    name: &'a str,
    label: &'a str,
    frequency_hz: f64,
    omega: f64,
    shape: [f64; 7],
    dominant: &'a str,
    energy_share: [f64; 7],
    paper_frequency_hz: Option<f64>,
    modal_damping_ratio: f64,
    damped: Option<PairedOut>,
}

impl<'a> ModeOut<'a> {
    fn new(m: &'a IdentifiedMode) -> Self {
        ModeOut {
            group: m.mode.group,
            order: m.order,
            id: &m.id,
            name: &m.name,
            label: &m.label,
            frequency_hz: m.mode.frequency_hz,
            omega: m.mode.omega,
            shape: m.mode.shape,
            dominant: m.dominant,
            energy_share: m.energy_share,
            paper_frequency_hz: m.paper_frequency_hz,
            modal_damping_ratio: m.modal_damping_ratio,
            damped: m.damped.as_ref().map(|d| PairedOut {
                natural_frequency_hz: d.natural_frequency_hz,
                damped_frequency_hz: d.damped_frequency_hz,
                damping_ratio: d.damping_ratio,
                real: d.real,
                imag: d.imag,
            }),
        }
    }
}

#[derive(Serialize)]
#[serde(rename_all = "camelCase")]
struct HistoryOut {
    iteration: usize,
    frequency_hz: f64,
}

#[derive(Serialize)]
#[serde(rename_all = "camelCase")]
struct IteratedOut<'a> {
    group: usize,
    order: usize,
    id: &'a str,
    label: &'a str,
    frequency_hz: f64,
    iterations: usize,
    converged: bool,
    shape: [f64; 7],
    history: Vec<HistoryOut>,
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

// ---------------------------------------------------------------------------------------------
// The car.

/// A validated car, assembled once, with one method per analysis. Its natural modes are computed
/// at most once and shared by the analyses that name modes.
#[wasm_bindgen]
pub struct Car {
    system: System,
    natural: OnceCell<Result<Vec<NaturalMode>, ModelError>>,
    table: OnceCell<Result<ModeTable, ModelError>>,
}

impl Car {
    fn from_parameters(p: Parameters) -> Result<Car, ModelError> {
        Ok(Car { system: System::new(&p)?, natural: OnceCell::new(), table: OnceCell::new() })
    }

    fn natural(&self) -> Result<&Vec<NaturalMode>, JsValue> {
        self.natural.get_or_init(|| modal::natural_modes(&self.system)).as_ref().map_err(|e| js_error(e.clone()))
    }

    fn table(&self) -> Result<&ModeTable, JsValue> {
        let natural = self.natural()?.clone();
        let built = self.table.get_or_init(|| Ok(modal::identity::identify(&self.system, natural, modal::damped_modes(&self.system)?)));
        built.as_ref().map_err(|e| js_error(e.clone()))
    }

    /// The undamped modes' identities without the damped modes (for labels only).
    fn labels(&self) -> Result<ModeTable, JsValue> {
        Ok(modal::identity::identify(&self.system, self.natural()?.clone(), Vec::new()))
    }
}

#[wasm_bindgen]
impl Car {
    /// Validates the 16 parameters once and assembles M, C, K, Ky, Cy once.
    #[wasm_bindgen(constructor)]
    pub fn new(params: JsValue) -> Result<Car, JsValue> {
        let p = parse_parameters(&params).map_err(js_error)?;
        Car::from_parameters(p).map_err(js_error)
    }

    /// The validated parameters as a plain object.
    pub fn params(&self) -> JsResult {
        to_js(&self.system.params)
    }

    /// M, C, K, Ky, Cy of M q̈ + C q̇ + K q = Ky y + Cy ẏ, numeric, with the groups.
    #[wasm_bindgen(js_name = systemMatrices)]
    pub fn system_matrices(&self) -> JsResult {
        let sys = &self.system;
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

    /// Undamped natural modes (eq. 20), ascending by frequency, mass-normalised, with their identities.
    #[wasm_bindgen(js_name = naturalModes)]
    pub fn natural_modes(&self) -> JsResult {
        let out: Vec<ModeOut> = self.table()?.modes.iter().map(ModeOut::new).collect();
        to_js(&out)
    }

    /// Damped modes from the eigenvalues of the state-space matrix of each group, each with the
    /// id of the undamped mode it is paired with.
    #[wasm_bindgen(js_name = dampedModes)]
    pub fn damped_modes(&self) -> JsResult {
        let out: Vec<DampedOut> = self.table()?.damped.iter().map(|(d, id)| DampedOut::new(d, id.as_deref())).collect();
        to_js(&out)
    }

    /// The paper's matrix iteration with sweeping, per group, with its convergence history.
    #[wasm_bindgen(js_name = matrixIteration)]
    pub fn matrix_iteration(&self, options: JsValue) -> JsResult {
        let settings = parse_iteration(&options).map_err(js_error)?;
        let modes = modal::matrix_iteration(&self.system, settings).map_err(js_error)?;
        let labels = self.labels()?;
        let out: Vec<IteratedOut> = modes
            .iter()
            .map(|m| {
                let named = labels.find(m.group, m.order);
                IteratedOut {
                    group: m.group,
                    order: m.order,
                    id: named.map_or("", |n| n.id.as_str()),
                    label: named.map_or("", |n| n.label.as_str()),
                    frequency_hz: m.frequency_hz,
                    iterations: m.iterations,
                    converged: m.converged,
                    shape: m.shape,
                    history: m.history.iter().map(|&(iteration, frequency_hz)| HistoryOut { iteration, frequency_hz }).collect(),
                }
            })
            .collect();
        to_js(&out)
    }

    /// Quarter-car and half-car reductions (paper, Figure 1) with their natural frequencies.
    #[wasm_bindgen(js_name = reducedModels)]
    pub fn reduced_models(&self) -> JsResult {
        let models = crate::analysis::reduced::reduced_models(&self.system.params).map_err(js_error)?;
        let o = Object::new();
        for m in models {
            let id = m.id;
            let value = to_js(&ReducedOut { id: m.id, name: m.name, reduction: m.reduction, dofs: m.dofs, frequencies_hz: m.frequencies_hz })?;
            set(&o, id, &value);
        }
        Ok(o.into())
    }

    /// Steady-state response to harmonic road input (section 4), nondimensional as in eq. (24).
    #[wasm_bindgen(js_name = frequencyResponse)]
    pub fn frequency_response(&self, options: JsValue) -> JsResult {
        let (frequencies, wheels) = parse_frf_options(&options).map_err(js_error)?;
        let r = frf::frequency_response(&self.system, &frequencies, &wheels).map_err(js_error)?;
        Ok(frf_object(&r).into())
    }

    /// The paper's method: RK4 to steady state at each frequency, as a cross-check.
    #[wasm_bindgen(js_name = frequencyResponseRk4)]
    pub fn frequency_response_rk4(&self, options: JsValue) -> JsResult {
        let (frequencies, wheels) = parse_frf_options(&options).map_err(js_error)?;
        let r = crate::analysis::frf_rk4::frequency_response_rk4(&self.system, &frequencies, &wheels).map_err(js_error)?;
        let o = Object::new();
        set(&o, "frequencyHz", &float_array(&r.frequency_hz));
        set(&o, "amplitude", &coordinate_object(&r.amplitude));
        let steps: Vec<f64> = r.steps.iter().map(|&s| s as f64).collect();
        set(&o, "steps", &float_array(&steps));
        Ok(o.into())
    }

    /// Steady-state motion at one frequency, physical units, for animating the forced response.
    #[wasm_bindgen(js_name = forcedShape)]
    pub fn forced_shape(&self, options: JsValue) -> JsResult {
        let (f, wheels) = parse_forced(&options).map_err(js_error)?;
        let r = frf::frequency_response(&self.system, &[f], &wheels).map_err(js_error)?;
        let o = Object::new();
        let amplitude: Vec<f64> = r.magnitude.iter().map(|m| m[0]).collect();
        let phase: Vec<f64> = r.phase_deg.iter().map(|m| m[0]).collect();
        set(&o, "frequencyHz", &JsValue::from_f64(f));
        set(&o, "amplitude", &float_array(&amplitude));
        set(&o, "phaseDeg", &float_array(&phase));
        set(&o, "unbounded", &JsValue::from_bool(!r.unbounded.is_empty()));
        Ok(o.into())
    }

    /// The response to a sinusoidal road of one wavelength over a range of speeds (eq. 21: f = V/L).
    #[wasm_bindgen(js_name = roadSpeedResponse)]
    pub fn road_speed_response(&self, options: JsValue) -> JsResult {
        let sys = &self.system;
        let (wavelength, speeds, amplitude, tracks) = parse_road_speed(&options).map_err(js_error)?;
        let run = || -> Result<Object, ModelError> {
            for (i, &v) in speeds.iter().enumerate() {
                if !(v.is_finite() && (0.0..=200.0).contains(&v)) {
                    return Err(ModelError::option(format!("speedsMps[{i}]"), v, "a speed from 0 to 200 m/s"));
                }
            }
            let wheels = frf::road_wheels(sys, wavelength, amplitude, tracks)?;
            let frequencies: Vec<f64> = speeds.iter().map(|v| v / wavelength).collect();
            if let Some(i) = frequencies.iter().position(|&f| f > frf::MAX_FREQUENCY_HZ) {
                return Err(ModelError::option(
                    format!("speedsMps[{i}]"),
                    speeds[i],
                    format!("a speed whose excitation V/L stays within {} Hz on this {} m wavelength", crate::text::numfmt::number(frf::MAX_FREQUENCY_HZ), crate::text::numfmt::number(wavelength)),
                ));
            }
            let r = frf::frequency_response(sys, &frequencies, &wheels)?;
            let o = frf_object(&r);
            set(&o, "speedMps", &float_array(&speeds));
            let rear_lag = -wheels[2].map_or(0.0, |h| h.phase_deg);
            set(&o, "rearLagDeg", &JsValue::from_f64(rear_lag));
            Ok(o)
        };
        let o = run().map_err(js_error)?;
        let labels = self.labels()?;
        let critical = Array::new();
        for m in &labels.modes {
            let c = Object::new();
            set(&c, "group", &JsValue::from_f64(m.mode.group as f64));
            set(&c, "id", &JsValue::from_str(&m.id));
            set(&c, "label", &JsValue::from_str(&m.label));
            set(&c, "frequencyHz", &JsValue::from_f64(m.mode.frequency_hz));
            set(&c, "speedMps", &JsValue::from_f64(m.mode.frequency_hz * wavelength));
            critical.push(&c);
        }
        set(&o, "criticalSpeeds", &critical);
        Ok(o.into())
    }

    /// Transient response (section 5) to per-wheel signals and/or a road, by RK4 or the exact method.
    #[wasm_bindgen(js_name = transientResponse)]
    pub fn transient_response(&self, options: JsValue) -> JsResult {
        let opts = parse_transient(&options, &self.system).map_err(js_error)?;
        let method = opts.method;
        let t = transient::integrate(&self.system, &opts).map_err(js_error)?;
        let (ride, ride_warnings) = crate::measures::ride::ride_measures(&self.system, &t);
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
    }
}

// ---------------------------------------------------------------------------------------------
// The functional exports: one car per call.

/// M, C, K, Ky, Cy of M q̈ + C q̇ + K q = Ky y + Cy ẏ, numeric, with the groups (the symbolic
/// entries are `symbolicMatrices` in the text module).
#[wasm_bindgen(js_name = systemMatrices)]
pub fn system_matrices(params: JsValue) -> JsResult {
    Car::new(params)?.system_matrices()
}

/// Undamped natural modes (eq. 20), ascending by frequency, mass-normalised.
#[wasm_bindgen(js_name = naturalModes)]
pub fn natural_modes(params: JsValue) -> JsResult {
    Car::new(params)?.natural_modes()
}

/// The paper's matrix iteration with sweeping, per group, with its convergence history.
#[wasm_bindgen(js_name = matrixIteration)]
pub fn matrix_iteration(params: JsValue, options: JsValue) -> JsResult {
    Car::new(params)?.matrix_iteration(options)
}

/// Damped modes from the eigenvalues of the state-space matrix of each group.
#[wasm_bindgen(js_name = dampedModes)]
pub fn damped_modes(params: JsValue) -> JsResult {
    Car::new(params)?.damped_modes()
}

/// Quarter-car and half-car reductions (paper, Figure 1) with their natural frequencies.
#[wasm_bindgen(js_name = reducedModels)]
pub fn reduced_models(params: JsValue) -> JsResult {
    Car::new(params)?.reduced_models()
}

/// Steady-state response to harmonic road input (section 4), nondimensional as in eq. (24).
#[wasm_bindgen(js_name = frequencyResponse)]
pub fn frequency_response(params: JsValue, options: JsValue) -> JsResult {
    Car::new(params)?.frequency_response(options)
}

/// The paper's method: RK4 to steady state at each frequency, as a cross-check.
#[wasm_bindgen(js_name = frequencyResponseRk4)]
pub fn frequency_response_rk4(params: JsValue, options: JsValue) -> JsResult {
    Car::new(params)?.frequency_response_rk4(options)
}

/// Steady-state motion at one frequency, physical units, for animating the forced response.
#[wasm_bindgen(js_name = forcedShape)]
pub fn forced_shape(params: JsValue, options: JsValue) -> JsResult {
    Car::new(params)?.forced_shape(options)
}

/// The response to a sinusoidal road of one wavelength over a range of speeds (eq. 21: f = V/L).
#[wasm_bindgen(js_name = roadSpeedResponse)]
pub fn road_speed_response(params: JsValue, options: JsValue) -> JsResult {
    Car::new(params)?.road_speed_response(options)
}

/// Transient response (section 5) to per-wheel signals and/or a road, by RK4 or the exact method.
#[wasm_bindgen(js_name = transientResponse)]
pub fn transient_response(params: JsValue, options: JsValue) -> JsResult {
    Car::new(params)?.transient_response(options)
}
