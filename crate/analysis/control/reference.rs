//! The controllers against the independent reference of `tests/reference/control.py` (its own
//! SymPy matrices, SciPy's `solve_continuous_are` with the cross term, dense complex solves of the
//! whole closed loop, `solve_ivp` for the semi-active dampers), read from its committed output.

use super::quarter::{quarter_response, QuarterCar};
use super::*;
use crate::analysis::frf::{frequency_response, Harmonic, WheelHarmonics};
use crate::analysis::transient::{Method, TransientOptions, TyreContact};
use crate::inputs::signals::{Signal, WheelSignals};
use crate::measures::record::transient_record_controlled;
use crate::model::params::Parameters;
use nalgebra::Complex;

const TEXT: &str = include_str!("../../../tests/reference/control.txt");

/// The lines that start with `prefix`, the rest of each as numbers.
fn lines(prefix: &str) -> Vec<Vec<f64>> {
    let prefix = format!("{prefix} ");
    TEXT.lines().filter_map(|l| l.strip_prefix(prefix.as_str())).map(|rest| rest.split(' ').map(|v| v.parse().unwrap_or_else(|_| panic!("{prefix}: {v}"))).collect()).collect()
}

fn car(name: &str) -> System {
    let d = Parameters::default();
    let p = match name {
        "paper" => d,
        "seat" => Parameters { ms: 80.0, ks: 40_000.0, cs: 800.0, ls: 0.3, bs: 0.35, ..d },
        "offset" => Parameters { e: 0.1, kr1: 20_000.0, kr2: 10_000.0, ..d },
        other => panic!("no car {other}"),
    };
    System::new(&p).unwrap()
}

fn weights(name: &str) -> LqrWeights {
    match name {
        "comfort" => LqrWeights { heave: 1.0, pitch: 1.0, roll: 1.0, travel: 1e4, tyre: 1e5, force: 1e-7 },
        "handling" => LqrWeights { heave: 0.2, pitch: 0.5, roll: 2.0, travel: 4e4, tyre: 1e6, force: 1e-6 },
        other => panic!("no weights {other}"),
    }
}

fn controller(name: &str) -> Control {
    match name {
        "passive" => Control::Passive,
        "skyhook" => Control::Skyhook { gain: 2000.0 },
        "groundhook" => Control::Groundhook { gain: 1000.0 },
        "hybrid" => Control::Hybrid { gain: 2000.0, alpha: 0.4 },
        "lqr" => Control::Lqr(weights("comfort")),
        other => panic!("no controller {other}"),
    }
}

const CARS: [&str; 3] = ["paper", "seat", "offset"];

#[test]
fn lqr_gains_and_closed_loop_poles_equal_scipys_for_three_cars() {
    for name in CARS {
        let system = car(name);
        for w in ["comfort", "handling"] {
            let design = lqr::design(&system, &weights(w)).unwrap();
            let expected = &lines(&format!("lqr {name} {w} gain"))[0];
            let n2 = 2 * system.n();
            assert_eq!(expected.len(), 4 * n2, "{name} {w}");
            let scale = expected.iter().fold(0.0f64, |m, v| m.max(v.abs()));
            for (k, &e) in expected.iter().enumerate() {
                let got = design.gain[(k / n2, k % n2)];
                assert!((got - e).abs() <= 1e-8 * scale, "{name} {w} G[{}][{}] = {got} against {e}", k / n2, k % n2);
            }
            let poles = &lines(&format!("lqr {name} {w} poles"))[0];
            for pair in poles.chunks(2) {
                let p = Complex::new(pair[0], pair[1]);
                let nearest = design.poles.iter().map(|q| (q - p).norm()).fold(f64::INFINITY, f64::min);
                assert!(nearest <= 1e-8 * p.norm(), "{name} {w}: pole {p} missed by {nearest}");
            }
        }
    }
}

/// The reference's two input sets.
fn inputs(set: &str) -> WheelHarmonics {
    match set {
        "y1" => [Some(Harmonic { amplitude: 0.01, phase_deg: 0.0 }), None, None, None],
        _ => {
            let (a, phase) = ([0.01, 0.005, 0.008, 0.002], [0.0, 60.0, -90.0, 170.0]);
            std::array::from_fn(|r| Some(Harmonic { amplitude: a[r], phase_deg: phase[r] }))
        }
    }
}

#[test]
fn controlled_frequency_responses_equal_dense_complex_solves_of_the_closed_loop() {
    for name in CARS {
        let system = car(name);
        let n = system.n();
        for control in ["passive", "skyhook", "groundhook", "hybrid", "lqr"] {
            let closed = controller(control).closed_loop(&system).unwrap();
            for set in ["y1", "mixed"] {
                let rows = lines(&format!("frf {name} {control} {set}"));
                let frequencies: Vec<f64> = rows.iter().map(|r| r[0]).collect();
                let r = frequency_response(&closed, &frequencies, &inputs(set)).unwrap();
                for (k, row) in rows.iter().enumerate() {
                    let x: Vec<Complex<f64>> = row[1..1 + 2 * n].chunks(2).map(|c| Complex::new(c[0], c[1])).collect();
                    let scale = x.iter().fold(0.0f64, |m, v| m.max(v.norm()));
                    for i in 0..n {
                        let got = Complex::from_polar(r.magnitude[i][k], r.phase_deg[i][k].to_radians());
                        assert!((got - x[i]).norm() <= 1e-9 * scale, "{name} {control} {set} {} Hz coordinate {i}: {got} against {}", frequencies[k], x[i]);
                    }
                    let forces: Vec<Complex<f64>> = row[1 + 2 * n..].chunks(2).map(|c| Complex::new(c[0], c[1])).collect();
                    let force_scale = forces.iter().fold(0.0f64, |m, v| m.max(v.norm()));
                    for a in 0..INPUTS {
                        let got = if r.force_magnitude.is_empty() { Complex::new(0.0, 0.0) } else { Complex::from_polar(r.force_magnitude[a][k], r.force_phase_deg[a][k].to_radians()) };
                        assert!((got - forces[a]).norm() <= 1e-9 * force_scale.max(1e-300), "{name} {control} {set} {} Hz F{}: {got} against {}", frequencies[k], a + 1, forces[a]);
                    }
                }
            }
        }
    }
}

#[test]
fn the_quarter_cars_gain_response_and_invariant_points_equal_the_references() {
    let q = QuarterCar::front(&Parameters::default());
    let quarter_lqr = Control::Lqr(LqrWeights { heave: 1.0, pitch: 0.0, roll: 0.0, travel: 1e4, tyre: 1e5, force: 1e-7 });
    let gain = &lines("quarter paper lqr gain")[0];
    let design = super::quarter::quarter_gain(&q, &quarter_lqr).unwrap();
    let scale = gain.iter().fold(0.0f64, |m, v| m.max(v.abs()));
    for (got, e) in design.iter().zip(gain) {
        assert!((got - e).abs() <= 1e-8 * scale, "quarter LQR gain {got} against {e}");
    }
    let closed = &lines("quarter paper closedform")[0];
    for (name, control) in [("passive", Control::Passive), ("skyhook", Control::Skyhook { gain: 2000.0 }), ("groundhook", Control::Groundhook { gain: 1000.0 }), ("lqr", quarter_lqr)] {
        let rows = lines(&format!("quarterfrf paper {name}"));
        let frequencies: Vec<f64> = rows.iter().map(|r| r[0]).collect();
        let r = quarter_response(&q, &control, &frequencies).unwrap();
        for (k, row) in rows.iter().enumerate() {
            let (xs, xu, f) = (Complex::new(row[1], row[2]), Complex::new(row[3], row[4]), Complex::new(row[5], row[6]));
            let w = 2.0 * std::f64::consts::PI * frequencies[k];
            // The reference drives 1 cm of road; the crate answers per metre.
            let expected = [(xs * w * w).norm() / 0.01, (xs - xu).norm() / 0.01, f.norm() / 0.01];
            for (got, e) in [r.body_acceleration[k], r.suspension_travel[k], r.force[k]].iter().zip(expected) {
                assert!((got - e).abs() <= 1e-9 * e.max(1e-12), "{name} {} Hz: {got} against {e}", frequencies[k]);
            }
        }
        let invariant = &lines(&format!("quarter paper {name} invariant"))[0];
        let at = quarter_response(&q, &control, &[r.invariant.body_acceleration_hz, r.invariant.travel_hz]).unwrap();
        for (got, reference, closed_form) in [(at.body_acceleration[0], invariant[0], closed[0]), (at.suspension_travel[1], invariant[1], closed[1])] {
            assert!((got - closed_form).abs() <= 1e-9 * closed_form && (reference - closed_form).abs() <= 1e-9 * closed_form, "{name}: {got}, reference {reference}, closed form {closed_form}");
        }
    }
}

#[test]
fn semi_active_transients_follow_the_references_solve_ivp_within_a_thousandth_of_the_peak() {
    let system = car("paper");
    let mut wheels = WheelSignals::none();
    for (r, (height, delay)) in [(0.05, 0.1), (0.03, 0.1), (0.05, 0.45), (0.03, 0.45)].into_iter().enumerate() {
        wheels.0[r].push(Signal::HalfSine { height, duration: 0.15, delay });
    }
    let semi = |law, switching, gain| Control::SemiActive(SemiActive { law, gain, c_min: 300.0, c_max: 5000.0, switching });
    for (case, control, step) in [
        // A continuous law's clip kinks its force where no step is cut, so RK4 is about second
        // order across it (1e-4 of the peak at 1 ms, 1e-6 at 0.1 ms): these run at 0.1 ms.
        ("sa_sky_cont", semi(SemiActiveLaw::Skyhook, Switching::Continuous, 3000.0), 1e-4),
        ("sa_ground_cont", semi(SemiActiveLaw::Groundhook, Switching::Continuous, 1500.0), 1e-4),
        ("passive", Control::Passive, 1e-4),
        // An on-off law is integrated as Filippov's solution, as the reference's is, with every
        // switch located: RK4 keeps its fourth order (2e-6 of the peak at the page's 1 ms step,
        // 1e-4 at 2.5 ms, past 1e-3 in force at 5 ms).
        ("sa_sky_onoff", semi(SemiActiveLaw::Skyhook, Switching::OnOff, 0.0), 1e-3),
        ("sa_ground_onoff", semi(SemiActiveLaw::Groundhook, Switching::OnOff, 0.0), 1e-3),
    ] {
        let options = TransientOptions { duration: 3.0, time_step: step, method: Method::Rk4, wheels: wheels.clone(), initial_displacement: [0.0; MAX_DOF], initial_velocity: [0.0; MAX_DOF] };
        let r = transient_record_controlled(&system, &options, TyreContact::Linear, &control).unwrap();
        let t = &r.trajectory;
        let prefix = format!("semi {case} ");
        let rows: Vec<Vec<f64>> = TEXT.lines().filter_map(|l| l.strip_prefix(prefix.as_str())).filter(|rest| !rest.starts_with("peak")).map(|rest| rest.split(' ').map(|v| v.parse().unwrap()).collect()).collect();
        let peaks = lines(&format!("semi {case} peak"))[0].clone();
        // Each coordinate against its own peak in the reference: x3, λ, γ.
        let peak_of = |column: usize| rows.iter().fold(0.0f64, |m, r| m.max(r[column].abs()));
        let (mut worst_x, mut worst_a, mut worst_f) = (0.0f64, 0.0f64, 0.0f64);
        for row in &rows {
            let k = (row[0] / options.time_step).round() as usize;
            for (i, column) in [(2, 1), (3, 2), (6, 3)] {
                worst_x = worst_x.max((t.displacement[i][k] - row[column]).abs() / peak_of(column));
            }
            worst_a = worst_a.max((t.body_acceleration[k] - row[4]).abs());
            if let Some(a) = &r.actuator {
                for c in 0..INPUTS {
                    worst_f = worst_f.max((a.force[c][k] - row[5 + c]).abs());
                }
            }
        }
        eprintln!("{case} at {step} s: motion {worst_x:e} of its peak, ẍ3 {worst_a:e} m/s², forces {worst_f:e} N");
        let bound = 1e-3;
        assert!(worst_x <= bound, "{case}: the motion is off by {worst_x} of its peak");
        assert!(worst_a <= 1e-3 * peaks[1], "{case}: ẍ3 off by {worst_a} m/s² of a {} m/s² peak", peaks[1]);
        if peaks[2] > 0.0 {
            assert!(worst_f <= 1e-3 * peaks[2], "{case}: forces off by {worst_f} N of a {} N peak", peaks[2]);
        }
        if let Control::SemiActive(s @ SemiActive { switching: Switching::OnOff, .. }) = control {
            on_off_samples_are_off_the_switches_and_slide_where_the_reference_does(&system, &options, &s, case, &rows);
        }
    }
}

/// An on-off run's samples against its switches. At a sample on a switch F and ẍ3 jump, and each
/// solution holds one one-sided limit (the crate the side it has reached, the reference the side
/// its piece was on), so such a sample could only be compared with the nearer of the two limits.
/// Here none is within a microsecond of a switch (the nearest, 7.7 µs), so every sample compares
/// pointwise; this asserts it, so that a step or a reference that put a sample on a switch fails
/// here, naming it, rather than as a mismatch in force. At the road's kinks (the bumps' ends, all
/// samples) only the tyres' damping jumps, which no compared quantity feels unless a groundhook
/// damper slides across one, its held force then taking the jump (the crate's sample the left
/// limit, the reference's the bump's closed piece): this asserts that none does. And the crate
/// slides at as many samples as the reference says it does.
fn on_off_samples_are_off_the_switches_and_slide_where_the_reference_does(system: &System, options: &TransientOptions, semi: &SemiActive, case: &str, rows: &[Vec<f64>]) {
    use crate::analysis::transient::contact::DamperState;
    let (_, record) = crate::analysis::transient::integrate_semi_active(system, options, TyreContact::Linear, semi).unwrap();
    let switches = &record.damper_switches;
    let kinks = [0.1, 0.25, 0.45, 0.6];
    // What corner c does at time t: its last switch at or before t (none before it first moves).
    let state = |c: usize, t: f64| switches.iter().filter(|s| s.corner == c && s.time <= t).last().map(|s| s.state);
    let mut sliding = 0;
    for row in rows {
        let t = row[0];
        let nearest = switches.iter().map(|s| (s.time - t).abs()).fold(f64::INFINITY, f64::min);
        assert!(nearest > 1e-6, "{case}: a damper switches {nearest} s from the sample at {t} s");
        for c in 0..INPUTS {
            let now = state(c, t);
            sliding += usize::from(now == Some(DamperState::Sliding));
            if kinks.iter().any(|&k| (k - t).abs() < 1e-12) {
                assert_ne!(now, Some(DamperState::Sliding), "{case}: damper {} slides across the kink at {t} s", c + 1);
            }
        }
    }
    // The reference's note: "# semi <case>: N of M corner samples on a sliding (Filippov) arc".
    let note = format!("# semi {case}: ");
    let expected: usize = TEXT.lines().find_map(|l| l.strip_prefix(note.as_str())).and_then(|rest| rest.split(' ').next()).and_then(|n| n.parse().ok()).unwrap_or_else(|| panic!("{case}: no sliding count in the reference"));
    assert_eq!(sliding, expected, "{case}: corner samples on a sliding arc");
}
