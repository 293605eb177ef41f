//! The analyses' results as trees of named numbers and series, in the names of the JS API. The
//! boundary converts a tree as it is (records to objects, series to `Float64Array`s), so each
//! result's layout is written once, here.

use crate::analysis::frf::{ForcedShape, FrequencyResponse, RoadSpeedResponse};
use crate::analysis::frf_rk4::SteadyStateAmplitudes;
use crate::analysis::spectral::{self, Band, RideMap, RideSpectrum, RideSweep, OUTPUTS};
use crate::measures::record::TransientRecord;
use crate::measures::vibration::{Estimate, RideEstimate, VibrationEvaluation};

use crate::measures::road_rating::{RoadAnalysis, TrackRating};
use crate::model::{DOF_NAMES, INPUT_NAMES};
use std::borrow::Cow;

/// One node of a result.
#[derive(Debug, Clone, PartialEq)]
pub enum Out<'a> {
    /// A number.
    Number(f64),
    /// A number, or `null`.
    Optional(Option<f64>),
    /// A boolean.
    Flag(bool),
    /// A string.
    Text(Cow<'a, str>),
    /// A list of strings.
    Texts(Vec<Cow<'a, str>>),
    /// A series of numbers (a `Float64Array`).
    Series(Cow<'a, [f64]>),
    /// Named fields (an object).
    Record(Vec<(Cow<'a, str>, Out<'a>)>),
    /// A list of results (an array).
    List(Vec<Out<'a>>),
}

fn series(values: &[f64]) -> Out<'_> {
    Out::Series(Cow::Borrowed(values))
}

fn field<'a>(name: &'static str, value: Out<'a>) -> (Cow<'a, str>, Out<'a>) {
    (Cow::Borrowed(name), value)
}

/// Series keyed by coordinate name, `x1` … `gamma`.
fn by_coordinate(series_list: &[Vec<f64>]) -> Out<'_> {
    Out::Record(DOF_NAMES.iter().zip(series_list).map(|(name, s)| field(name, series(s))).collect())
}

/// Series keyed `prefix1` … `prefix4`.
fn numbered<'a>(prefix: &str, series_list: &'a [Vec<f64>]) -> Out<'a> {
    Out::Record(series_list.iter().enumerate().map(|(r, s)| (Cow::Owned(format!("{prefix}{}", r + 1)), series(s))).collect())
}

/// Series keyed by wheel, `y1` … `y4`.
fn numbered_wheels(series_list: &[Vec<f64>]) -> Out<'_> {
    Out::Record(INPUT_NAMES.iter().zip(series_list).map(|(name, s)| field(name, series(s))).collect())
}

/// `{ frequencyHz, amplitude, magnitude, phaseDeg, referenceWheel, referenceAmplitude, unbounded,
/// bodyAcceleration, weightedBodyAcceleration, suspensionTravel, tyreLoad, actuatorForce }`.
pub fn frequency_response(r: &FrequencyResponse) -> Vec<(Cow<'_, str>, Out<'_>)> {
    vec![
        field("frequencyHz", series(&r.frequency_hz)),
        field("amplitude", by_coordinate(&r.amplitude)),
        field("magnitude", by_coordinate(&r.magnitude)),
        field("phaseDeg", by_coordinate(&r.phase_deg)),
        field("referenceWheel", Out::Text(Cow::Borrowed(INPUT_NAMES[r.reference_wheel]))),
        field("referenceAmplitude", Out::Number(r.reference_amplitude)),
        field("unbounded", series(&r.unbounded)),
        field("bodyAcceleration", series(&r.body_acceleration)),
        field("weightedBodyAcceleration", series(&r.weighted_body_acceleration)),
        field("suspensionTravel", numbered_wheels(&r.suspension_travel)),
        field("tyreLoad", numbered_wheels(&r.tyre_load)),
        field(
            "actuatorForce",
            if r.force_magnitude.is_empty() {
                Out::Optional(None)
            } else {
                Out::Record(vec![field("magnitude", numbered("F", &r.force_magnitude)), field("phaseDeg", numbered("F", &r.force_phase_deg))])
            },
        ),
    ]
}

/// `{ frequencyHz, amplitude, steps }` of the RK4 cross-check.
pub fn frequency_response_rk4(r: &SteadyStateAmplitudes) -> Out<'_> {
    let steps: Vec<f64> = r.steps.iter().map(|&s| s as f64).collect();
    Out::Record(vec![field("frequencyHz", series(&r.frequency_hz)), field("amplitude", by_coordinate(&r.amplitude)), field("steps", Out::Series(Cow::Owned(steps)))])
}

/// `{ frequencyHz, amplitude, phaseDeg, unbounded }` of one forced shape.
pub fn forced_shape(r: &ForcedShape) -> Out<'_> {
    Out::Record(vec![
        field("frequencyHz", Out::Number(r.frequency_hz)),
        field("amplitude", series(&r.amplitude)),
        field("phaseDeg", series(&r.phase_deg)),
        field("nondimensional", series(&r.nondimensional)),
        field("unbounded", Out::Flag(r.unbounded)),
    ])
}

/// The frequency response's fields plus `speedMps`, `rearLagDeg` and `criticalSpeeds`.
pub fn road_speed_response(r: &RoadSpeedResponse) -> Out<'_> {
    let mut fields = frequency_response(&r.response);
    fields.push(field("speedMps", series(&r.speed_mps)));
    fields.push(field("rearLagDeg", Out::Number(r.rear_lag_deg)));
    let critical = r
        .critical_speeds
        .iter()
        .map(|c| {
            Out::Record(vec![
                field("group", Out::Number(c.group as f64)),
                field("id", Out::Text(Cow::Borrowed(&c.id))),
                field("label", Out::Text(Cow::Borrowed(&c.label))),
                field("frequencyHz", Out::Number(c.frequency_hz)),
                field("speedMps", Out::Number(c.speed_mps)),
            ])
        })
        .collect();
    fields.push(field("criticalSpeeds", Out::List(critical)));
    Out::Record(fields)
}

/// The ride outputs keyed as the JS API names them: `x1` … `gamma` (and `xs`), `bodyAcceleration`,
/// `weightedBodyAcceleration` (and with a seat `seatAcceleration`, `weightedSeatAcceleration`),
/// `suspensionTravel: { y1 … y4 }`, `tyreLoad: { y1 … y4 }`, and on a controlled car
/// `actuatorForce: { F1 … F4 }` and, for a PSD, `actuatorPower` (the power's cross-spectral
/// density; its integral is a mean, given apart); a car of `n` coordinates has only its own.
fn ride_keys<'a>(values: Vec<Out<'a>>, n: usize, controlled: bool, density: bool) -> Out<'a> {
    debug_assert_eq!(values.len(), OUTPUTS);
    let mut fields = Vec::new();
    let mut groups: Vec<(&'static str, Vec<(Cow<'a, str>, Out<'a>)>)> = Vec::new();
    for (k, (name, value)) in spectral::output_names().into_iter().zip(values).enumerate() {
        if !spectral::output_present(k, n, controlled) || (k == spectral::ACTUATOR_POWER && !density) {
            continue;
        }
        match name.split_once('.') {
            Some((group, key)) => match groups.iter_mut().find(|(g, _)| *g == group) {
                Some((_, members)) => members.push(field(key, value)),
                None => groups.push((group, vec![field(key, value)])),
            },
            None => fields.push(field(name, value)),
        }
    }
    fields.extend(groups.into_iter().map(|(group, members)| field(group, Out::Record(members))));
    Out::Record(fields)
}

/// Numbers keyed by wheel, `y1` … `y4`.
fn by_wheel<'a>(values: impl IntoIterator<Item = Out<'a>>) -> Out<'a> {
    Out::Record(INPUT_NAMES.iter().zip(values).map(|(name, v)| field(name, v)).collect())
}

fn band(b: &Band) -> Out<'static> {
    Out::Series(Cow::Owned(vec![b.low, b.high]))
}

/// `rideSpectrum`'s result.
pub fn ride_spectrum(r: &RideSpectrum) -> Out<'_> {
    Out::Record(vec![
        field("frequencyHz", series(&r.frequency_hz)),
        field("roadPsd", series(&r.road_psd)),
        field("psd", ride_keys(r.psd.iter().map(|s| series(s)).collect(), r.coordinates, r.controlled, true)),
        field("rms", ride_keys(r.rms.iter().map(|&v| Out::Number(v)).collect(), r.coordinates, r.controlled, false)),
        field("meanActuatorPower", Out::Optional(r.controlled.then_some(r.mean_actuator_power))),
        field("staticLoad", by_wheel(r.static_load.iter().map(|&v| Out::Number(v)))),
        field("wheelLiftProbability", by_wheel(r.wheel_lift_probability.iter().map(|&v| Out::Number(v)))),
        field("comfort", Out::Text(Cow::Borrowed(&r.comfort))),
        field("band", band(&r.band)),
        field("generatedRoadBandHz", band(&r.generated_road_band)),
    ])
}

/// `rideVsSpeed`'s result.
pub fn ride_vs_speed(r: &RideSweep) -> Out<'_> {
    Out::Record(vec![
        field("speedMps", series(&r.speed_mps)),
        field("rms", ride_keys(r.rms.iter().map(|s| series(s)).collect(), r.coordinates, r.controlled, false)),
        field("wheelLiftProbability", by_wheel(r.wheel_lift_probability.iter().map(|s| series(s)))),
        field("tyreLoadRatio", series(&r.tyre_load_ratio)),
        field("suspensionTravelMax", series(&r.suspension_travel_max)),
        field("meanActuatorPower", if r.controlled { series(&r.mean_actuator_power) } else { Out::Optional(None) }),
    ])
}

/// `rideMap`'s result.
pub fn ride_map(r: &RideMap) -> Out<'_> {
    let axis = |a: &'_ spectral::MapAxis| Out::Record(vec![field("name", Out::Text(Cow::Owned(a.name.clone()))), field("values", Out::Series(Cow::Owned(a.values.clone())))]);
    Out::Record(vec![
        field("x", axis(&r.x)),
        field("y", axis(&r.y)),
        field("weightedBodyAcceleration", series(&r.weighted_body_acceleration)),
        field("tyreLoadRatio", series(&r.tyre_load_ratio)),
        field("suspensionTravel", series(&r.suspension_travel)),
        field("wheelLiftProbability", series(&r.wheel_lift_probability)),
        field("actuatorForce", series(&r.actuator_force)),
        field("meanActuatorPower", series(&r.mean_actuator_power)),
    ])
}

/// One track of `roadAnalysis`: `{ psd, gd0, waviness, roadClass, iri }`.
fn track_rating(t: &TrackRating) -> Out<'_> {
    Out::Record(vec![
        field("psd", series(&t.psd)),
        field("gd0", Out::Optional(t.gd0)),
        field("waviness", Out::Optional(t.waviness)),
        field("roadClass", t.road_class.map_or(Out::Optional(None), |c| Out::Text(Cow::Owned(c.to_string())))),
        field("iri", Out::Optional(t.iri)),
    ])
}

/// `roadAnalysis`'s result: `{ wavenumber, spacing, segmentLength, fitRange, left, right, coherence }`.
pub fn road_analysis(r: &RoadAnalysis) -> Out<'_> {
    Out::Record(vec![
        field("wavenumber", series(&r.wavenumber)),
        field("spacing", Out::Number(r.spacing)),
        field("segmentLength", Out::Number(r.segment_length)),
        field("fitRange", r.fit_range.map_or(Out::Optional(None), |(lo, hi)| Out::Series(Cow::Owned(vec![lo, hi])))),
        field("left", track_rating(&r.left)),
        field("right", r.right.as_ref().map_or(Out::Optional(None), track_rating)),
        field("coherence", r.coherence.as_deref().map_or(Out::Optional(None), series)),
    ])
}

/// `trackCoherence`'s result: `{ wavenumber, coherence, squared }`, γ and γ² at each wavenumber.
pub fn track_coherence<'a>(wavenumber: &'a [f64], coherence: Vec<f64>) -> Out<'a> {
    let squared: Vec<f64> = coherence.iter().map(|g| g * g).collect();
    Out::Record(vec![
        field("wavenumber", series(wavenumber)),
        field("coherence", Out::Series(Cow::Owned(coherence))),
        field("squared", Out::Series(Cow::Owned(squared))),
    ])
}

/// The series of a transient result, in its order: the names its `outputs` option takes.
pub const TRANSIENT_SERIES: [&str; 15] = [
    "time",
    "response",
    "road",
    "corners",
    "z2",
    "bodyAcceleration",
    "weightedAcceleration",
    "seatAcceleration",
    "weightedSeatAcceleration",
    "suspensionTravel",
    "tyreLoad",
    "staticTyreLoad",
    "energy",
    "actuatorForce",
    "actuatorPower",
];

/// The transient response with its ride measures, statistics and warnings; of its series
/// (`TRANSIENT_SERIES`) only those `outputs` marks, or all without it: a caller that reads the ride
/// measures alone does not pay for copying 28 series of every step into JS.
pub fn transient<'a>(record: &'a TransientRecord, outputs: Option<&[bool]>) -> Out<'a> {
    let (t, ride) = (&record.trajectory, &record.ride);
    let s = &ride.summary;
    let summary = Out::Record(vec![
        field("weightedRms", Out::Optional(s.weighted_rms)),
        field("vibrationDoseValue", Out::Optional(s.vibration_dose_value)),
        field("comfort", Out::Text(Cow::Borrowed(&s.comfort))),
        field("unweightedRms", Out::Number(s.unweighted_rms)),
        field("peakAcceleration", Out::Number(s.peak_acceleration)),
        field("suspensionTravelRms", series(&s.suspension_travel_rms)),
        field("suspensionTravelPeak", series(&s.suspension_travel_peak)),
        field("tyreLoadRms", series(&s.tyre_load_rms)),
        field("tyreLoadRatioPeak", series(&s.tyre_load_ratio_peak)),
        field("wheelLift", Out::Flag(s.wheel_lift)),
        field(
            "actuator",
            match &record.actuator {
                None => Out::Optional(None),
                Some(a) => Out::Record(vec![
                    field("forceRms", series(&a.force_rms)),
                    field("forcePeak", series(&a.force_peak)),
                    field("meanPower", Out::Number(a.mean_power)),
                ]),
            },
        ),
        field(
            "seat",
            match &s.seat {
                None => Out::Optional(None),
                Some(seat) => Out::Record(vec![
                    field("weightedRms", Out::Optional(seat.weighted_rms)),
                    field("vibrationDoseValue", Out::Optional(seat.vibration_dose_value)),
                    field("unweightedRms", Out::Number(seat.unweighted_rms)),
                    field("peakAcceleration", Out::Number(seat.peak_acceleration)),
                ]),
            },
        ),
    ]);
    let stats = Out::Record(vec![
        field("steps", Out::Number(t.stats.steps as f64)),
        field("evaluations", Out::Number(t.stats.evaluations as f64)),
        field("method", Out::Text(Cow::Borrowed(record.method.name()))),
        field("stabilityLimit", Out::Number(t.stats.stability_limit)),
        field("highestFrequencyHz", Out::Number(t.stats.highest_frequency_hz)),
    ]);
    let wanted = |name: &str| outputs.map_or(true, |mask| TRANSIENT_SERIES.iter().position(|n| *n == name).is_some_and(|k| mask.get(k).copied().unwrap_or(false)));
    let mut fields = Vec::with_capacity(TRANSIENT_SERIES.len() + 6);
    for name in TRANSIENT_SERIES {
        if !wanted(name) || (name.starts_with("actuator") && record.actuator.is_none()) {
            continue;
        }
        let value = match name {
            "time" => series(&t.time),
            "response" => by_coordinate(&t.displacement),
            "road" => numbered("y", &t.road),
            "corners" => numbered("z", &ride.corners),
            "z2" => series(&ride.z2),
            "bodyAcceleration" => series(&ride.body_acceleration),
            "weightedAcceleration" => series(&ride.weighted_acceleration),
            "seatAcceleration" => series(&ride.seat_acceleration),
            "weightedSeatAcceleration" => series(&ride.weighted_seat_acceleration),
            "suspensionTravel" => numbered("s", &ride.suspension_travel),
            "tyreLoad" => numbered("f", &ride.tyre_load),
            "staticTyreLoad" => series(&ride.static_tyre_load),
            "actuatorForce" => numbered("F", record.actuator.as_ref().map_or(&[][..], |a| &a.force)),
            "actuatorPower" => series(record.actuator.as_ref().map_or(&[][..], |a| &a.power)),
            _ => series(&t.energy),
        };
        fields.push(field(name, value));
    }
    fields.push(field("tyreContact", Out::Text(Cow::Borrowed(record.tyre_contact.name()))));
    fields.push(field("control", Out::Text(Cow::Borrowed(record.control))));
    fields.push(field(
        "contactEvents",
        Out::List(
            record
                .contact
                .iter()
                .flat_map(|c| &c.events)
                .map(|e| {
                    Out::Record(vec![
                        field("wheel", Out::Text(Cow::Borrowed(INPUT_NAMES[e.wheel]))),
                        field("kind", Out::Text(Cow::Borrowed(if e.lift_off { "liftOff" } else { "touchDown" }))),
                        field("time", Out::Number(e.time)),
                    ])
                })
                .collect(),
        ),
    ));
    fields.push(field(
        "energyBalance",
        match &record.contact {
            None => Out::Optional(None),
            Some(c) => Out::Record(vec![field("tyreWork", series(&c.tyre_work)), field("dissipated", series(&c.dissipated))]),
        },
    ));
    fields.push(field("ride", summary));
    fields.push(field("stats", stats));
    fields.push(field("warnings", Out::Texts(record.warnings.iter().map(|w| Cow::Borrowed(w.as_str())).collect())));
    Out::Record(fields)
}

/// `lqrDesign`'s result: the gain (rows F1…F4 over [q; q̇]), the closed-loop poles as
/// `{ re, im }`, Q, R and N as rows, the Newton steps and the Riccati residual.
pub fn lqr_design(d: &crate::analysis::control::LqrDesign, n: usize) -> Out<'static> {
    let matrix = |m: &nalgebra::DMatrix<f64>| Out::List((0..m.nrows()).map(|i| Out::Series(Cow::Owned(m.row(i).iter().copied().collect()))).collect());
    let states: Vec<Cow<'static, str>> = DOF_NAMES[..n].iter().map(|c| Cow::Borrowed(*c)).chain(DOF_NAMES[..n].iter().map(|c| Cow::Owned(format!("{c}'")))).collect();
    Out::Record(vec![
        field("gain", matrix(&d.gain)),
        field("states", Out::Texts(states)),
        field("closedLoopPoles", Out::List(d.poles.iter().map(|z| Out::Record(vec![field("re", Out::Number(z.re)), field("im", Out::Number(z.im))])).collect())),
        field("Q", matrix(&d.q)),
        field("R", matrix(&d.r)),
        field("N", matrix(&d.n)),
        field("iterations", Out::Number(d.iterations as f64)),
        field("residual", Out::Number(d.residual)),
    ])
}

/// `quarterCarResponse`'s result.
pub fn quarter_response(r: &crate::analysis::control::quarter::QuarterResponse) -> Out<'_> {
    let c = &r.car;
    let p = &r.invariant;
    Out::Record(vec![
        field("car", Out::Record(vec![field("ms", Out::Number(c.ms)), field("mu", Out::Number(c.mu)), field("ks", Out::Number(c.ks)), field("cs", Out::Number(c.cs)), field("kt", Out::Number(c.kt))])),
        field("frequencyHz", series(&r.frequency_hz)),
        field("bodyAcceleration", series(&r.body_acceleration)),
        field("suspensionTravel", series(&r.suspension_travel)),
        field("tyreLoad", series(&r.tyre_load)),
        field("force", series(&r.force)),
        field("gain", Out::Series(Cow::Owned(r.gain.to_vec()))),
        field(
            "invariantPoints",
            Out::Record(vec![
                field("bodyAccelerationHz", Out::Number(p.body_acceleration_hz)),
                field("bodyAcceleration", Out::Number(p.body_acceleration_gain)),
                field("suspensionTravelHz", Out::Number(p.travel_hz)),
                field("suspensionTravel", Out::Number(p.travel_gain)),
            ]),
        ),
    ])
}

/// `evaluateVibration`'s result.
pub fn vibration(e: &VibrationEvaluation) -> Out<'_> {
    let bands = e
        .third_octave
        .iter()
        .map(|b| Out::Record(vec![field("centreHz", Out::Number(b.centre_hz)), field("lowHz", Out::Number(b.low_hz)), field("highHz", Out::Number(b.high_hz)), field("rms", Out::Number(b.rms))]))
        .collect();
    Out::Record(vec![
        field("weighting", Out::Text(Cow::Borrowed(e.weighting.name()))),
        field("sampleRateHz", Out::Number(e.sample_rate_hz)),
        field("duration", Out::Number(e.duration)),
        field("weighted", series(&e.weighted)),
        field("rms", Out::Number(e.rms)),
        field("runningRms", series(&e.running_rms)),
        field("mtvv", Out::Number(e.mtvv)),
        field("vdv", Out::Number(e.vdv)),
        field("crestFactor", Out::Optional(e.crest_factor)),
        field("peak", Out::Number(e.peak)),
        field("comfort", match e.comfort.as_deref() {
            Some(band) => Out::Text(Cow::Borrowed(band)),
            None => Out::Optional(None),
        }),
        field("frequencyHz", series(&e.frequency_hz)),
        field("psd", series(&e.psd)),
        field("recordPsd", series(&e.record_psd)),
        field("psdSegment", Out::Number(e.segment as f64)),
        field("thirdOctave", Out::List(bands)),
    ])
}

/// `estimateRide`'s result.
pub fn ride_estimate(e: &RideEstimate) -> Out<'_> {
    let estimate = |value: &Estimate, name: &'static str, uncertainty: &'static str| [field(name, Out::Number(value.value)), field(uncertainty, Out::Number(value.uncertainty))];
    let pair = |(a, b): (f64, f64)| Out::Series(Cow::Owned(vec![a, b]));
    let b = &e.bounce;
    let mut bounce: Vec<_> = estimate(&b.frequency_hz, "frequencyHz", "frequencyUncertaintyHz").into_iter().chain(estimate(&b.damping_ratio, "dampingRatio", "dampingRatioUncertainty")).collect();
    bounce.push(field("peakHz", Out::Number(b.peak_hz)));
    bounce.push(field("halfPowerHz", pair(b.half_power_hz)));
    bounce.push(field("fitBandHz", pair(b.fit_band_hz)));
    bounce.push(field("model", Out::Record(vec![field("mode", Out::Text(Cow::Borrowed(&b.model.0))), field("frequencyHz", Out::Number(b.model.1)), field("dampingRatio", Out::Number(b.model.2))])));
    let r = &e.road;
    let letter = |c: char| Out::Text(Cow::Owned(c.to_string()));
    let mut road: Vec<_> = estimate(&r.gd0, "gd0", "gd0Uncertainty").into_iter().collect();
    road.push(field("roadClass", letter(r.road_class)));
    road.push(field("classRange", Out::List(vec![letter(r.class_range.0), letter(r.class_range.1)])));
    road.push(field("bandHz", band(&r.band)));
    road.push(field("speedMps", Out::Number(r.speed)));
    Out::Record(vec![
        field("bounce", Out::Record(bounce)),
        field("road", Out::Record(road)),
        field("frequencyHz", series(&e.frequency_hz)),
        field("psd", series(&e.psd)),
        field("modelPsd", series(&e.model_psd)),
    ])
}

// ---------------------------------------------------------------------------------------------
// The small results, as plain objects through serde.

use crate::analysis::modal::{DampedMode, IdentifiedMode, IteratedMode, ModeTable};
use crate::analysis::reduced::ReducedModel;
use crate::model::assembly::System;
use serde::ser::{Serialize, SerializeMap, Serializer};

/// The first `n` rows of a padded matrix (and its first `n` columns too if it is square).
fn rows<const R: usize, const C: usize>(m: &nalgebra::SMatrix<f64, R, C>, n: usize) -> Vec<Vec<f64>> {
    let columns = if R == C { n } else { C };
    (0..n.min(R)).map(|i| (0..columns).map(|j| m[(i, j)]).collect()).collect()
}

/// One group of the assembled matrices.
#[derive(Debug, serde::Serialize)]
pub struct MatrixGroup {
    group: usize,
    dofs: Vec<&'static str>,
    indices: Vec<usize>,
}

/// `systemMatrices()`: M, C, K, Ky, Cy as arrays of rows, with the groups.
#[derive(Debug, serde::Serialize)]
#[allow(non_snake_case)]
pub struct Matrices {
    dofs: Vec<&'static str>,
    dofsLatex: Vec<&'static str>,
    inputs: [&'static str; 4],
    actuators: [&'static str; 4],
    M: Vec<Vec<f64>>,
    C: Vec<Vec<f64>>,
    K: Vec<Vec<f64>>,
    Ky: Vec<Vec<f64>>,
    Cy: Vec<Vec<f64>>,
    Bu: Vec<Vec<f64>>,
    groups: Vec<MatrixGroup>,
    coupled: bool,
}

/// The matrices of an assembled car.
pub fn matrices(sys: &System) -> Matrices {
    Matrices {
        dofs: sys.model.coordinates.iter().map(|c| c.name).collect(),
        dofsLatex: sys.model.coordinates.iter().map(|c| c.latex).collect(),
        inputs: INPUT_NAMES,
        actuators: crate::model::ACTUATOR_NAMES,
        M: rows(&sys.mass, sys.n()),
        C: rows(&sys.damping, sys.n()),
        K: rows(&sys.stiffness, sys.n()),
        Ky: rows(&sys.input_stiffness, sys.n()),
        Cy: rows(&sys.input_damping, sys.n()),
        Bu: (0..sys.n()).map(|i| (0..4).map(|a| sys.point_row(crate::model::points::body_corner(a))[i] - sys.point_row(crate::model::points::axle_end(a))[i]).collect()).collect(),
        groups: sys
            .groups
            .iter()
            .enumerate()
            .map(|(g, idx)| MatrixGroup { group: g + 1, dofs: idx.iter().map(|&i| DOF_NAMES[i]).collect(), indices: idx.clone() })
            .collect(),
        coupled: sys.groups.len() == 1,
    }
}

/// A damped mode paired with an undamped one (its group is that mode's).
#[derive(Debug, serde::Serialize)]
#[serde(rename_all = "camelCase")]
pub struct Paired {
    natural_frequency_hz: f64,
    damped_frequency_hz: f64,
    damping_ratio: f64,
    real: f64,
    imag: f64,
}

/// One entry of `naturalModes()`.
#[derive(Debug, serde::Serialize)]
#[serde(rename_all = "camelCase")]
pub struct Mode<'a> {
    group: usize,
    order: usize,
    id: &'a str,
    name: &'a str,
    label: &'a str,
    frequency_hz: f64,
    omega: f64,
    shape: &'a [f64],
    dominant: &'a str,
    energy_share: &'a [f64],
    paper_frequency_hz: Option<f64>,
    paper_mode: Option<&'static str>,
    modal_damping_ratio: f64,
    damped: Option<Paired>,
}

/// The natural modes with their identities.
pub fn modes(table: &ModeTable) -> Vec<Mode<'_>> {
    table
        .modes
        .iter()
        .map(|m: &IdentifiedMode| Mode {
            group: m.mode.group,
            order: m.order,
            id: &m.id,
            name: &m.name,
            label: &m.label,
            frequency_hz: m.mode.frequency_hz,
            omega: m.mode.omega,
            shape: &m.mode.shape[..table.coordinates],
            dominant: m.dominant,
            energy_share: &m.energy_share[..table.coordinates],
            paper_frequency_hz: m.paper_frequency_hz,
            paper_mode: m.paper_mode,
            modal_damping_ratio: m.modal_damping_ratio,
            damped: m.damped.as_ref().map(|d| Paired {
                natural_frequency_hz: d.natural_frequency_hz,
                damped_frequency_hz: d.damped_frequency_hz,
                damping_ratio: d.damping_ratio,
                real: d.real,
                imag: d.imag,
            }),
        })
        .collect()
}

/// One entry of `dampedModes()`.
#[derive(Debug, serde::Serialize)]
#[serde(rename_all = "camelCase")]
pub struct Damped<'a> {
    group: usize,
    natural_frequency_hz: f64,
    damped_frequency_hz: f64,
    damping_ratio: f64,
    real: f64,
    imag: f64,
    oscillatory: bool,
    mode: Option<&'a str>,
}

/// The damped modes, each with the id of its undamped mode.
pub fn damped(table: &ModeTable) -> Vec<Damped<'_>> {
    table
        .damped
        .iter()
        .map(|(d, id): &(DampedMode, Option<String>)| Damped {
            group: d.group,
            natural_frequency_hz: d.natural_frequency_hz,
            damped_frequency_hz: d.damped_frequency_hz,
            damping_ratio: d.damping_ratio,
            real: d.real,
            imag: d.imag,
            oscillatory: d.oscillatory,
            mode: id.as_deref(),
        })
        .collect()
}

/// One point of an iteration's history.
#[derive(Debug, serde::Serialize)]
#[serde(rename_all = "camelCase")]
pub struct HistoryPoint {
    iteration: usize,
    frequency_hz: f64,
}

/// One entry of `matrixIteration()`.
#[derive(Debug, serde::Serialize)]
#[serde(rename_all = "camelCase")]
pub struct Iterated<'a> {
    group: usize,
    order: usize,
    id: &'a str,
    label: &'a str,
    frequency_hz: f64,
    iterations: usize,
    converged: bool,
    shape: &'a [f64],
    history: Vec<HistoryPoint>,
}

/// The iterated modes, named as the mode table names the mode of the same group and order.
pub fn iterated<'a>(modes: &'a [IteratedMode], names: &'a ModeTable) -> Vec<Iterated<'a>> {
    modes
        .iter()
        .map(|m| {
            let named = names.find(m.group, m.order);
            Iterated {
                group: m.group,
                order: m.order,
                id: named.map_or("", |n| n.id.as_str()),
                label: named.map_or("", |n| n.label.as_str()),
                frequency_hz: m.frequency_hz,
                iterations: m.iterations,
                converged: m.converged,
                shape: &m.shape[..names.coordinates],
                history: m.history.iter().map(|&(iteration, frequency_hz)| HistoryPoint { iteration, frequency_hz }).collect(),
            }
        })
        .collect()
}

/// One reduced model.
#[derive(Debug, serde::Serialize)]
#[serde(rename_all = "camelCase")]
pub struct Reduced<'a> {
    id: &'a str,
    name: &'a str,
    reduction: &'a str,
    dofs: &'a [&'static str],
    frequencies_hz: &'a [f64],
    motions: &'a [Vec<&'static str>],
}

/// `reducedModels()`: an object keyed by each model's id, in the models' order.
pub struct ReducedSet<'a>(pub &'a [ReducedModel]);

impl Serialize for ReducedSet<'_> {
    fn serialize<S: Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        let mut map = serializer.serialize_map(Some(self.0.len()))?;
        for m in self.0 {
            map.serialize_entry(m.id, &Reduced { id: m.id, name: m.name, reduction: m.reduction, dofs: &m.dofs, frequencies_hz: &m.frequencies_hz, motions: &m.motions })?;
        }
        map.end()
    }
}

// ---------------------------------------------------------------------------------------------
// The numbers the text quotes, computed here so that the text runs no analysis of its own.

/// The paper's car's answers that the errata on section 4 quote: its fundamental mode's x1/x3, and
/// the peaks of its frequency response over 0.01–4 Hz to a 0.01 m sinusoidal road at y1. NaN
/// where an analysis fails (it does not for the paper's car). Computed once.
pub fn paper_findings() -> crate::text::derivation::Findings {
    static FINDINGS: std::sync::OnceLock<crate::text::derivation::Findings> = std::sync::OnceLock::new();
    *FINDINGS.get_or_init(compute_paper_findings)
}

fn compute_paper_findings() -> crate::text::derivation::Findings {
    use crate::text::derivation::Findings;
    let Ok(system) = System::new(&crate::model::params::Parameters::default()) else { return Findings::UNKNOWN };
    let mode = crate::analysis::modal::natural_modes(&system).ok().and_then(|m| m.into_iter().next());
    let frequencies: Vec<f64> = (1..=400).map(|i| i as f64 * 0.01).collect();
    let wheels = [Some(crate::analysis::frf::Harmonic { amplitude: 0.01, phase_deg: 0.0 }), None, None, None];
    let response = crate::analysis::frf::frequency_response(&system, &frequencies, &wheels).ok();
    let peak = |i: usize| response.as_ref().map_or(f64::NAN, |r| r.amplitude[i].iter().fold(0.0, |m: f64, &a| if a > m { a } else { m }));
    Findings {
        mode_axle_to_body: mode.map_or(f64::NAN, |m| m.shape[0] / m.shape[2]),
        peak_axle_to_body: peak(0) / peak(2),
        peak_pitch_to_body: peak(3) / peak(2),
    }
}
