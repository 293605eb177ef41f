//! The TypeScript declarations of the API's results, `crate/wasm/results.d.ts` (the wasm modules
//! carry it into `www/pkg/*.d.ts`), generated from the results themselves: each export's result
//! is computed here as the boundary computes it, for cars and options that reach each of its
//! variants (a seat, a controller, unilateral tyre contact, a second track), and its type is read
//! off the trees the boundary converts, so it follows the code's names and serde's renames: a
//! series is a `Float64Array`, a key missing from some results is optional, a field that is `null`
//! in some is `T | null`. The test fails while the committed file differs from what the results
//! give; `UPDATE_TYPES=1 cargo test --test result_types` rewrites it.
#![cfg(not(target_arch = "wasm32"))]

use fullcar::analysis::control::Control;
use fullcar::analysis::modal::{self, identity};
use fullcar::analysis::{frf, frf_rk4, spectral};
use fullcar::options::{self, record, Value};
use fullcar::output::{self, Out};
use fullcar::{Parameters, System};
use serde_json::Value as Json;

/// The type of a result, as far as its values show it.
#[derive(Debug, Clone, PartialEq)]
enum Shape {
    Number,
    Bool,
    Text,
    Null,
    /// A `Float64Array`.
    Series,
    /// An array; `None` while only empty ones were seen.
    List(Option<Box<Shape>>),
    /// An object's fields, each with whether some results lack it.
    Record(Vec<(String, Shape, bool)>),
    Union(Vec<Shape>),
}

fn of_out(out: &Out) -> Shape {
    match out {
        Out::Number(_) => Shape::Number,
        // A number the result may leave out as `null`; a bare `null` may stand for a record too.
        Out::Optional(Some(_)) => Shape::Union(vec![Shape::Number, Shape::Null]),
        Out::Optional(None) => Shape::Null,
        Out::Flag(_) => Shape::Bool,
        Out::Text(_) => Shape::Text,
        Out::Texts(_) => Shape::List(Some(Box::new(Shape::Text))),
        Out::Series(_) => Shape::Series,
        Out::List(items) => Shape::List(items.iter().map(of_out).reduce(merge).map(Box::new)),
        Out::Record(fields) => Shape::Record(fields.iter().map(|(k, v)| (k.to_string(), of_out(v), false)).collect()),
    }
}

fn of_json(value: &Json) -> Shape {
    match value {
        Json::Null => Shape::Null,
        Json::Bool(_) => Shape::Bool,
        Json::Number(_) => Shape::Number,
        Json::String(_) => Shape::Text,
        Json::Array(items) => Shape::List(items.iter().map(of_json).reduce(merge).map(Box::new)),
        Json::Object(fields) => Shape::Record(fields.iter().map(|(k, v)| (k.clone(), of_json(v), false)).collect()),
    }
}

/// A serde result as the boundary serializes it (maps as objects, `None` as `null`).
fn serde<T: serde::Serialize + ?Sized>(value: &T) -> Shape {
    of_json(&serde_json::to_value(value).expect("a result serializes"))
}

/// Two shapes of the same result: records field by field, arrays by element, else a union.
fn merge(a: Shape, b: Shape) -> Shape {
    match (a, b) {
        (a, b) if a == b => a,
        (Shape::List(x), Shape::List(y)) => Shape::List(match (x, y) {
            (None, v) | (v, None) => v,
            (Some(x), Some(y)) => Some(Box::new(merge(*x, *y))),
        }),
        (Shape::Record(a), Shape::Record(b)) => {
            let mut fields: Vec<(String, Shape, bool)> = a
                .into_iter()
                .map(|(k, s, optional)| match b.iter().find(|(kb, _, _)| *kb == k) {
                    Some((_, sb, ob)) => (k, merge(s, sb.clone()), optional || *ob),
                    None => (k, s, true),
                })
                .collect();
            for (k, s, _) in b {
                if !fields.iter().any(|(ka, _, _)| *ka == k) {
                    fields.push((k, s, true));
                }
            }
            Shape::Record(fields)
        }
        (a, b) => {
            let mut members = Vec::new();
            for s in [a, b] {
                match s {
                    Shape::Union(inner) => members.extend(inner),
                    s => members.push(s),
                }
            }
            let mut union: Vec<Shape> = Vec::new();
            for s in members {
                match union.iter().position(|u| std::mem::discriminant(u) == std::mem::discriminant(&s)) {
                    Some(i) => union[i] = merge(union[i].clone(), s),
                    None => union.push(s),
                }
            }
            union.sort_by_key(|s| matches!(s, Shape::Null));
            if union.len() == 1 { union.remove(0) } else { Shape::Union(union) }
        }
    }
}

fn render(shape: &Shape, indent: usize) -> String {
    match shape {
        Shape::Number => "number".into(),
        Shape::Bool => "boolean".into(),
        Shape::Text => "string".into(),
        Shape::Null => "null".into(),
        Shape::Series => "Float64Array".into(),
        Shape::List(None) => "unknown[]".into(),
        Shape::List(Some(item)) => match **item {
            Shape::Record(_) | Shape::Union(_) => format!("Array<{}>", render(item, indent)),
            _ => format!("{}[]", render(item, indent)),
        },
        Shape::Union(members) => members.iter().map(|m| render(m, indent)).collect::<Vec<_>>().join(" | "),
        Shape::Record(fields) => {
            let pad = "  ".repeat(indent + 1);
            let mut out = String::from("{\n");
            for (key, value, optional) in fields {
                let name = if key.chars().all(|c| c.is_ascii_alphanumeric() || c == '_') && !key.starts_with(|c: char| c.is_ascii_digit()) { key.clone() } else { format!("{key:?}") };
                out += &format!("{pad}{name}{}: {};\n", if *optional { "?" } else { "" }, render(value, indent + 1));
            }
            out + &"  ".repeat(indent) + "}"
        }
    }
}

/// One named result: an interface for an object, an element interface and an array type for a
/// list of objects.
fn declare(name: &str, doc: &str, samples: Vec<Shape>) -> String {
    let shape = samples.into_iter().reduce(merge).expect("at least one sample");
    match &shape {
        Shape::Record(_) => format!("/** {doc} */\nexport interface {name} {}\n", render(&shape, 0)),
        Shape::List(Some(item)) if matches!(**item, Shape::Record(_)) => {
            format!("/** One entry of {doc} */\nexport interface {name} {}\n", render(item, 0))
        }
        _ => format!("/** {doc} */\nexport type {name} = {};\n", render(&shape, 0)),
    }
}

fn n(x: f64) -> Value {
    Value::Number(x)
}
fn text(s: &str) -> Value {
    Value::Text(s.into())
}
fn list(values: &[f64]) -> Value {
    Value::List(values.iter().map(|&x| n(x)).collect())
}
fn with(base: &Value, extra: &[(&str, Value)]) -> Value {
    let Value::Record(entries) = base else { unreachable!() };
    let mut entries = entries.clone();
    entries.extend(extra.iter().map(|(k, v)| (k.to_string(), v.clone())));
    Value::Record(entries)
}

/// The cars every analysis is run on: the paper's, one with a seat, one with anti-roll bars and
/// an offset body (its groups couple).
fn cars() -> Vec<System> {
    let paper = Parameters::default();
    let seat = paper.with("ms", 80.0).unwrap();
    let coupled = paper.with("kr1", 20_000.0).unwrap().with("e", 0.05).unwrap();
    [paper, seat, coupled].iter().map(|p| System::new(p).unwrap()).collect()
}

/// The controllers an analysis with `control` is run under.
fn controls() -> Vec<Value> {
    vec![
        Value::Undefined,
        record(&[("kind", text("skyhook")), ("gain", n(2000.0))]),
        record(&[("kind", text("lqr"))]),
        record(&[("kind", text("semiActive")), ("cMin", n(300.0)), ("cMax", n(4000.0)), ("gain", n(2000.0))]),
    ]
}

fn controlled(value: &Value, system: &System) -> Option<System> {
    let control = options::control(value).unwrap();
    match control {
        Control::SemiActive(_) => None,
        control => Some(control.closed_loop(system).unwrap()),
    }
}

fn table(system: &System) -> modal::ModeTable {
    identity::identify(system, modal::natural_modes(system).unwrap(), modal::damped_modes(system).unwrap())
}

/// The declarations of every result, in the order of the API.
fn declarations() -> String {
    let cars = cars();
    let mut out = String::new();
    let mut add = |name: &str, doc: &str, samples: Vec<Shape>| out.push_str(&declare(name, doc, samples));

    add("ModelInfo", "`modelInfo()`: the model's parameters, coordinates, wheels, groups, signals and ranges.", vec![serde(&fullcar::info::model_info())]);
    add("Preset", "`presets()`: a ready-made car with its source.", vec![serde(&fullcar::model::presets::presets())]);
    add("TransientPreset", "`transientPresets()`: a transient case, as options for `transientResponse`.", vec![serde(&fullcar::model::presets::transient_cases())]);
    add("Structure", "`Car.structure()`: this car's coordinates and groups.", cars.iter().map(|c| serde(&fullcar::info::structure(c))).collect());
    add("SystemMatrices", "`systemMatrices()`: M, C, K, Ky, Cy, Bu as arrays of rows, with the groups.", cars.iter().map(|c| serde(&output::matrices(c))).collect());
    // An overdamped body mode has no oscillating damped mode to pair with.
    let overdamped = System::new(&Parameters { c2: 2.0e5, c3: 2.0e5, ..Parameters::default() }).unwrap();
    add("NaturalMode", "`naturalModes()`: an undamped mode with its identity.", cars.iter().chain([&overdamped]).map(|c| serde(&output::modes(&table(c)))).collect());
    let mut damped: Vec<Shape> = cars.iter().map(|c| serde(&output::damped(&table(c)))).collect();
    for control in controls() {
        let options = record(&[("control", control)]);
        if let Some(closed) = controlled(&options, &cars[0]) {
            let natural = modal::natural_modes(&cars[0]).unwrap();
            damped.push(serde(&output::damped(&identity::identify(&closed, natural, modal::damped_modes(&closed).unwrap()))));
        }
    }
    add("DampedMode", "`dampedModes()`: a damped mode (or closed-loop pole) with its undamped mode's id.", damped);
    add(
        "IteratedMode",
        "`matrixIteration()`: a mode found by the paper's matrix iteration, with its history.",
        cars.iter()
            .map(|c| {
                let modes = modal::matrix_iteration(c, options::iteration(&Value::Undefined).unwrap()).unwrap();
                let names = table(c);
                serde(&output::iterated(&modes, &names))
            })
            .collect(),
    );
    add("ReducedModels", "`reducedModels()`: the quarter-car and half-car reductions, keyed by id.", cars.iter().map(|c| serde(&output::ReducedSet(&fullcar::analysis::reduced::reduced_models(&c.params).unwrap()))).collect());
    add(
        "LqrDesign",
        "`lqrDesign()`: the LQ-optimal gain with its closed-loop poles and the cost's Q, R and N.",
        cars.iter()
            .map(|c| {
                let weights = options::lqr_weights(&Value::Undefined, "weights").unwrap();
                of_out(&output::lqr_design(&fullcar::analysis::control::lqr::design(c, &weights).unwrap(), c.n()))
            })
            .collect(),
    );
    let frequencies = list(&[0.5, 1.0, 1.5, 5.0, 12.0]);
    add(
        "QuarterCarResponse",
        "`quarterCarResponse()`: the front quarter car under a controller, with the invariant points.",
        controls()
            .into_iter()
            .filter_map(|control| {
                // The quarter car takes the linear controllers; a semi-active one is refused.
                let value = record(&[("frequenciesHz", frequencies.clone()), ("control", control)]);
                let car = fullcar::analysis::control::quarter::QuarterCar::front(&cars[0].params);
                let r = fullcar::analysis::control::quarter::quarter_response(&car, &options::control(&value).unwrap(), &options::quarter_car(&value).unwrap()).ok()?;
                Some(of_out(&output::quarter_response(&r)))
            })
            .collect(),
    );
    let wheels = record(&[("y1", record(&[("amplitude", n(0.01))])), ("y3", record(&[("amplitude", n(0.01)), ("phaseDeg", n(90.0))]))]);
    let harmonic = record(&[("frequenciesHz", frequencies.clone()), ("wheels", wheels.clone())]);
    let mut frequency_response = Vec::new();
    let mut road_speed = Vec::new();
    let mut ride_spectrum = Vec::new();
    let mut ride_vs_speed = Vec::new();
    let road = record(&[("roadClass", text("C"))]);
    for car in &cars {
        for control in controls() {
            let with_control = |v: &Value| with(v, &[("control", control.clone())]);
            let Some(system) = controlled(&with_control(&record(&[])), car) else { continue };
            let (f, w) = options::frequency_response(&with_control(&harmonic)).unwrap();
            frequency_response.push(of_out(&Out::Record(output::frequency_response(&frf::frequency_response(&system, &f, &w).unwrap()))));
            let speed = options::road_speed(&with_control(&record(&[("wavelength", n(5.0)), ("speedsMps", list(&[5.0, 10.0, 20.0, 30.0]))]))).unwrap();
            road_speed.push(of_out(&output::road_speed_response(&frf::road_speed_response(&system, &speed, &table(car)).unwrap())));
            let (r, band, grid) = options::ride_spectrum(&with_control(&with(&road, &[("speedMps", n(20.0))]))).unwrap();
            let grid = grid.unwrap_or_else(|| spectral::default_grid(band));
            ride_spectrum.push(of_out(&output::ride_spectrum(&spectral::ride_spectrum(&system, &r, band, &grid).unwrap())));
            let (r, speeds, band) = options::ride_vs_speed(&with_control(&with(&road, &[("speedsMps", list(&[10.0, 20.0]))]))).unwrap();
            ride_vs_speed.push(of_out(&output::ride_vs_speed(&spectral::ride_vs_speed(&system, &r, &speeds, band).unwrap())));
        }
    }
    add("FrequencyResponse", "`frequencyResponse()`: the steady-state response to harmonic road input, eq. (24).", frequency_response);
    let (f, w) = options::frequency_response(&harmonic).unwrap();
    add("FrequencyResponseRk4", "`frequencyResponseRk4()`: the paper's RK4 to steady state, as a cross-check.", vec![of_out(&output::frequency_response_rk4(&frf_rk4::frequency_response_rk4(&cars[0], &f[..2], &w).unwrap()))]);
    let (f, w) = options::forced_shape(&record(&[("frequencyHz", n(1.2)), ("wheels", wheels.clone())])).unwrap();
    add("ForcedShape", "`forcedShape()`: the steady-state motion at one frequency.", cars.iter().map(|c| of_out(&output::forced_shape(&frf::forced_shape(c, f, &w).unwrap()))).collect());
    add("RoadSpeedResponse", "`roadSpeedResponse()`: the response to a sinusoidal road over a range of speeds, eq. (21).", road_speed);
    let pulse = record(&[("kind", text("pulse")), ("height", n(0.1)), ("duration", n(0.05))]);
    let runs = [
        record(&[("duration", n(1.0)), ("timeStep", n(1e-3)), ("wheels", record(&[("y1", pulse.clone())]))]),
        record(&[("duration", n(1.0)), ("timeStep", n(1e-3)), ("wheels", record(&[("y1", pulse.clone())])), ("outputs", Value::List(vec![]))]),
        record(&[
            ("duration", n(1.0)),
            ("timeStep", n(1e-3)),
            ("tyreContact", text("unilateral")),
            ("road", record(&[("kind", text("bump")), ("length", n(0.5)), ("height", n(0.15)), ("speed", n(15.0))])),
        ]),
    ];
    let mut transient = Vec::new();
    for car in &cars {
        for run in &runs {
            for control in controls() {
                let value = with(run, &[("control", control)]);
                let opts = options::transient(&value, car).unwrap();
                let outputs = options::outputs(&value, &output::TRANSIENT_SERIES).unwrap();
                let contact = options::tyre_contact(&value).unwrap();
                let control = options::control(&value).unwrap();
                let record = fullcar::measures::record::transient_record_controlled(car, &opts, contact, &control).unwrap();
                transient.push(of_out(&output::transient(&record, outputs.as_deref())));
            }
        }
    }
    add("TransientResponse", "`transientResponse()`: the time series (those `outputs` names), ride measures, statistics and warnings.", transient);
    add("RideSpectrum", "`rideSpectrum()`: ride on an ISO 8608 random road in the frequency domain.", ride_spectrum);
    add("RideVsSpeed", "`rideVsSpeed()`: the spectral ride measures against speed.", ride_vs_speed);
    let map = with(&road, &[("speedMps", n(20.0)), ("x", record(&[("name", text("k2")), ("values", list(&[3e4, 6e4]))])), ("y", record(&[("name", text("c2")), ("values", list(&[1000.0, 3000.0]))]))]);
    add(
        "RideMap",
        "`rideMap()`: the spectral ride measures over a grid of two parameters.",
        controls()
            .into_iter()
            .filter_map(|control| {
                // The map takes the linear controllers; a semi-active one is refused.
                let value = with(&map, &[("control", control)]);
                let (r, x, y, band) = options::ride_map(&value).unwrap();
                Some(of_out(&output::ride_map(&spectral::ride_map(&cars[0].params, &r, &x, &y, band, &options::control(&value).unwrap()).ok()?)))
            })
            .collect(),
    );
    let rate = 1000.0;
    let samples: Vec<f64> = (0..120_000).map(|k| (2.0 * std::f64::consts::PI * 2.0 * k as f64 / rate).sin()).collect();
    let estimate = options::ride_estimate(&record(&[("sampleRateHz", n(rate)), ("speedMps", n(20.0))])).unwrap();
    add("RideEstimate", "`estimateRide()`: a record's bounce and the ISO 8608 class that explains it.", vec![of_out(&output::ride_estimate(&fullcar::measures::vibration::estimate_ride(&cars[0], &samples, &estimate).unwrap()))]);
    let distance: Vec<f64> = (0..2048).map(|i| i as f64 * 0.1).collect();
    let left: Vec<f64> = distance.iter().map(|x| 0.005 * (0.7 * x).sin() + 0.002 * (3.1 * x).sin()).collect();
    let right: Vec<f64> = distance.iter().map(|x| 0.004 * (0.9 * x).sin() + 0.002 * (2.3 * x).cos()).collect();
    let flat = vec![0.0; distance.len()];
    add(
        "RoadAnalysis",
        "`roadAnalysis()`: a road profile's PSD, ISO 8608 class and IRI per track, and their coherence.",
        [(left.clone(), None), (left.clone(), Some(right)), (flat, None)]
            .into_iter()
            .filter_map(|(l, r)| fullcar::measures::road_rating::analyse(&distance, &l, r.as_deref()).ok().map(|a| of_out(&output::road_analysis(&a))))
            .collect(),
    );
    let (wavenumber, width, model) = options::track_coherence(&record(&[("wavenumber", list(&[0.0, 0.1, 1.0])), ("trackWidth", n(1.5))])).unwrap();
    add("TrackCoherence", "`trackCoherence()`: the coherence model's γ and γ² against wavenumber.", vec![of_out(&output::track_coherence(&wavenumber, wavenumber.iter().map(|&k| model.at(k, width)).collect()))]);
    add(
        "VibrationEvaluation",
        "`evaluateVibration()`: a record evaluated to ISO 2631-1.",
        ["Wk", "none"]
            .iter()
            .map(|w| {
                let (step, weighting) = options::vibration(&record(&[("sampleRateHz", n(rate)), ("weighting", text(w))])).unwrap();
                of_out(&output::vibration(&fullcar::measures::vibration::evaluate_vibration(&samples, step, weighting).unwrap()))
            })
            .collect(),
    );
    add(
        "SymbolicMatrices",
        "`symbolicMatrices()`: M, C, K, Ky, Cy as LaTeX and plain text, with the springs and dampers behind each entry.",
        cars.iter()
            .map(|c| {
                let (symbolic, sources) = fullcar::text::matrices::symbolic_parts(fullcar::model::Extensions::of(&c.params));
                serde(&serde_json::json!({ "symbolic": serde_json::to_value(symbolic).unwrap(), "sources": serde_json::to_value(sources).unwrap() }))
            })
            .collect(),
    );
    let findings = output::paper_findings();
    add("Derivation", "`derivation()`: the derivation of the equations of motion, step by step.", cars.iter().map(|c| serde(&fullcar::text::derivation::derivation(&c.params, &findings))).collect());
    add("Erratum", "`errata()`: a difference between the paper's printed equations and the derivation.", vec![serde(&fullcar::text::derivation::errata(&findings))]);
    out
}

const HEADER: &str = "// The API's result types, generated by tests/result_types.rs from the results the analyses\n// give (`UPDATE_TYPES=1 cargo test --test result_types` rewrites it); not edited by hand.\n";

#[test]
fn the_committed_result_types_are_the_ones_the_results_give() {
    let generated = format!("{HEADER}{}", declarations());
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("crate/wasm/results.d.ts");
    if std::env::var_os("UPDATE_TYPES").is_some() {
        std::fs::write(&path, &generated).unwrap();
    }
    let committed = std::fs::read_to_string(&path).unwrap_or_default();
    if committed != generated {
        let line = committed.lines().zip(generated.lines()).position(|(a, b)| a != b).unwrap_or(committed.lines().count().min(generated.lines().count()));
        panic!(
            "crate/wasm/results.d.ts differs from the results' types from line {} on (committed: {:?}, generated: {:?}); run UPDATE_TYPES=1 cargo test --test result_types",
            line + 1,
            committed.lines().nth(line),
            generated.lines().nth(line)
        );
    }
}

#[test]
fn shapes_merge_into_optional_keys_and_nullable_fields() {
    let a = Shape::Record(vec![("x".into(), Shape::Number, false), ("y".into(), Shape::Series, false)]);
    let b = Shape::Record(vec![("x".into(), Shape::Null, false)]);
    assert_eq!(render(&merge(a, b), 0), "{\n  x: number | null;\n  y?: Float64Array;\n}");
    assert_eq!(render(&merge(Shape::List(None), Shape::List(Some(Box::new(Shape::Text)))), 0), "string[]");
}
