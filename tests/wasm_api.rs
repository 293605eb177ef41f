//! The JS API as course-material scripts see it, run headless in Node by wasm-bindgen-test.
#![cfg(target_arch = "wasm32")]

use fullcar::wasm;
use js_sys::{Array, Float64Array, Object, Reflect};
use wasm_bindgen::{JsCast, JsValue};
use wasm_bindgen_test::wasm_bindgen_test;

fn get(v: &JsValue, key: &str) -> JsValue {
    Reflect::get(v, &JsValue::from_str(key)).unwrap()
}
fn num(v: &JsValue, key: &str) -> f64 {
    get(v, key).as_f64().unwrap()
}
fn set(o: &JsValue, key: &str, value: JsValue) {
    Reflect::set(o, &JsValue::from_str(key), &value).unwrap();
}
fn params() -> JsValue {
    wasm::default_parameters().unwrap()
}
fn with(key: &str, value: JsValue) -> JsValue {
    let p = params();
    set(&p, key, value);
    p
}
fn error_message(r: Result<JsValue, JsValue>) -> String {
    let e: JsValue = r.err().expect("expected an error").into();
    assert!(e.is_instance_of::<js_sys::Error>(), "errors are JS Error objects");
    e.dyn_into::<js_sys::Error>().unwrap().message().into()
}
fn object(pairs: &[(&str, JsValue)]) -> JsValue {
    let o: JsValue = Object::new().into();
    for (k, v) in pairs {
        set(&o, k, v.clone());
    }
    o
}
fn series(v: &JsValue) -> Vec<f64> {
    v.clone().dyn_into::<Float64Array>().expect("a Float64Array").to_vec()
}

/// Paper, section 3: group 1: 1.795, 3.869, 11.290, 11.446 Hz; group 2: 2.129, 18.873, 18.904 Hz.
#[wasm_bindgen_test]
fn natural_modes_reproduce_the_papers_table() {
    let modes = Array::from(&wasm::natural_modes(params()).unwrap());
    let paper = [(1, 1.795), (2, 2.129), (1, 3.869), (1, 11.290), (1, 11.446), (2, 18.873), (2, 18.904)];
    assert_eq!(modes.length(), 7);
    for (m, (group, f)) in modes.iter().zip(paper) {
        assert_eq!(num(&m, "group") as i32, group);
        let ours = num(&m, "frequencyHz");
        assert!((ours - f).abs() / f < 2e-3, "{ours} vs {f}");
        assert_eq!(Array::from(&get(&m, "shape")).length(), 7);
    }
}

#[wasm_bindgen_test]
fn results_are_plain_objects_not_maps() {
    let m = wasm::system_matrices(params()).unwrap();
    assert!(!m.is_instance_of::<js_sys::Map>());
    let dofs: Vec<String> = Array::from(&get(&m, "dofs")).iter().map(|d| d.as_string().unwrap()).collect();
    assert_eq!(dofs, ["x1", "x2", "x3", "lambda", "gamma1", "gamma2", "gamma"]);
    let k = Array::from(&get(&m, "K"));
    let row3 = Array::from(&k.get(3));
    // eq. (12): K(4,4) = 2(k2 L1² + k3 L2²) = 2(5e4·1 + 5e4·6.25)
    assert!((row3.get(3).as_f64().unwrap() - 725_000.0).abs() < 1e-6);
    let latex = Array::from(&get(&get(&get(&wasm::symbolic_matrices(JsValue::UNDEFINED).unwrap(), "symbolic"), "K"), "latex"));
    assert_eq!(Array::from(&latex.get(3)).get(3).as_string().unwrap(), "2(k_2L_1^{2} + k_3L_2^{2})");
    let info = wasm::model_info().unwrap();
    assert!(!info.is_instance_of::<js_sys::Map>());
}

#[wasm_bindgen_test]
fn matrix_iteration_agrees_with_the_eigen_solver_through_the_api() {
    let exact = Array::from(&wasm::natural_modes(params()).unwrap());
    let iterated = Array::from(&wasm::matrix_iteration(params(), JsValue::UNDEFINED).unwrap());
    for (a, b) in exact.iter().zip(iterated.iter()) {
        let (fa, fb) = (num(&a, "frequencyHz"), num(&b, "frequencyHz"));
        assert!((fa - fb).abs() / fa < 1e-6);
        assert!(get(&b, "converged").as_bool().unwrap());
        assert!(Array::from(&get(&b, "history")).length() >= 1);
    }
}

#[wasm_bindgen_test]
fn bad_parameters_name_the_field_and_the_module_survives() {
    let cases: Vec<(&str, JsValue)> = vec![
        ("m3", JsValue::from_f64(-1.0)),
        ("k1", JsValue::from_f64(f64::NAN)),
        ("B", JsValue::from_f64(f64::INFINITY)),
        ("I4", JsValue::from_str("heavy")),
        ("c2", JsValue::from_f64(-5.0)),
        ("L1", JsValue::NULL),
        ("k2", JsValue::from_f64(1e308)),
    ];
    for (field, value) in cases {
        let message = error_message(wasm::natural_modes(with(field, value)));
        assert!(message.contains(field), "{message}");
    }
    let missing = params();
    Reflect::delete_property(missing.unchecked_ref::<Object>(), &JsValue::from_str("m2")).unwrap();
    assert!(error_message(wasm::system_matrices(missing)).contains("m2"));
    assert!(error_message(wasm::natural_modes(with("m4", JsValue::from_f64(1.0)))).contains("m4"));
    assert!(error_message(wasm::natural_modes(JsValue::from_str("car"))).contains("params"));
    // Still answering correctly after all of that.
    let modes = Array::from(&wasm::natural_modes(params()).unwrap());
    assert!((num(&modes.get(0), "frequencyHz") - 1.795).abs() < 0.01);
}

#[wasm_bindgen_test]
fn frequency_response_static_limit_and_typed_arrays() {
    let wheels = object(&[
        ("y1", object(&[("amplitude", 0.01.into())])),
        ("y2", object(&[("amplitude", 0.01.into())])),
        ("y3", object(&[("amplitude", 0.01.into())])),
        ("y4", object(&[("amplitude", 0.01.into())])),
    ]);
    let frequencies: JsValue = Float64Array::from(&[0.0, 0.001][..]).into();
    let r = wasm::frequency_response(params(), object(&[("frequenciesHz", frequencies), ("wheels", wheels)])).unwrap();
    let amplitude = get(&r, "amplitude");
    for key in ["x1", "x2", "x3"] {
        for a in series(&get(&amplitude, key)) {
            assert!((a - 1.0).abs() < 1e-6, "{key}: {a}");
        }
    }
    for key in ["lambda", "gamma1", "gamma2", "gamma"] {
        assert!(series(&get(&amplitude, key)).iter().all(|a| a.abs() < 1e-6));
    }
    let bad = object(&[("frequenciesHz", Array::of1(&JsValue::from_str("1")).into()), ("wheels", object(&[("y1", object(&[("amplitude", 0.01.into())]))]))]);
    assert!(error_message(wasm::frequency_response(params(), bad)).contains("frequenciesHz[0]"));
}

#[wasm_bindgen_test]
fn transient_presets_run_and_give_finite_series() {
    let cases = Array::from(&wasm::transient_presets().unwrap());
    assert!(cases.length() >= 2);
    for case in cases.iter() {
        let r = wasm::transient_response(params(), get(&case, "options")).unwrap();
        let time = series(&get(&r, "time"));
        let x1 = series(&get(&get(&r, "response"), "x1"));
        assert_eq!(time.len(), x1.len());
        assert!(x1.iter().all(|v| v.is_finite()));
        assert!(series(&get(&r, "z2")).iter().all(|v| v.is_finite() && *v >= 0.0));
        assert!(num(&get(&r, "ride"), "weightedRms").is_finite());
    }
}

#[wasm_bindgen_test]
fn transient_refuses_unstable_rk4_and_absurd_durations() {
    let wheels = object(&[("y1", object(&[("kind", "step".into()), ("height", 0.01.into())]))]);
    let opts = object(&[("duration", 1.0.into()), ("timeStep", 0.05.into()), ("method", "rk4".into()), ("wheels", wheels.clone())]);
    let m = error_message(wasm::transient_response(params(), opts));
    assert!(m.contains("timeStep") && m.contains("stability limit"), "{m}");
    let opts = object(&[("duration", 1e12.into()), ("timeStep", 1.0.into()), ("wheels", wheels)]);
    assert!(error_message(wasm::transient_response(params(), opts)).contains("duration"));
}

/// A record through the boundary: a Float64Array longer than the options' 100 000-entry bound is
/// read, evaluated (a 2 Hz sine of 1 m/s² unweighted: RMS 1/√2) and read against the car; bad
/// samples and rates are refused at their fields.
#[wasm_bindgen_test]
fn a_record_is_evaluated_and_refused_at_its_fields() {
    let rate = 1000.0;
    let samples: Vec<f64> = (0..120_000).map(|k| (2.0 * std::f64::consts::PI * 2.0 * k as f64 / rate).sin()).collect();
    let array: JsValue = Float64Array::from(&samples[..]).into();
    let options = object(&[("sampleRateHz", JsValue::from_f64(rate)), ("weighting", JsValue::from_str("none"))]);
    let e = wasm::evaluate_vibration(array.clone(), options).unwrap();
    assert!((num(&e, "rms") - 0.5f64.sqrt()).abs() < 1e-9);
    assert_eq!(series(&get(&e, "weighted")).len(), samples.len());
    assert_eq!(series(&get(&e, "runningRms")).len(), samples.len());
    assert!(get(&e, "comfort").is_null(), "no comfort band but for Wk");
    assert!(Array::from(&get(&e, "thirdOctave")).length() > 10);
    let wk = wasm::evaluate_vibration(array.clone(), object(&[("timeStep", JsValue::from_f64(1e-3))])).unwrap();
    assert!(get(&wk, "comfort").as_string().is_some());
    let field = |r: Result<JsValue, JsValue>| get(&r.err().unwrap(), "field").as_string().unwrap();
    assert_eq!(field(wasm::evaluate_vibration(array.clone(), object(&[("sampleRateHz", JsValue::from_f64(20.0))]))), "sampleRateHz");
    let bad = Array::of3(&JsValue::from_f64(1.0), &JsValue::from_f64(f64::NAN), &JsValue::from_f64(2.0));
    assert_eq!(field(wasm::evaluate_vibration(bad.into(), object(&[("sampleRateHz", JsValue::from_f64(100.0))]))), "samples[1]");
    let estimate = wasm::estimate_ride(params(), array, object(&[("sampleRateHz", JsValue::from_f64(rate)), ("speedMps", JsValue::from_f64(20.0))])).unwrap();
    assert!(get(&get(&estimate, "road"), "roadClass").as_string().is_some());
}
