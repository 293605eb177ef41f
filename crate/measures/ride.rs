//! Ride measures from a trajectory: body-corner displacements and the paper's comfort quantity
//! z², suspension travel, dynamic tyre load, and the ISO 2631-1 Wk-weighted body acceleration
//! (the weighting of `weighting`, handed the jumps and kinks the inputs put into the acceleration).

use crate::model::assembly::System;
use crate::model::{points, MAX_DOF, INPUTS};
use crate::analysis::transient::Trajectory;
use crate::analysis::statics::static_tyre_loads;
use crate::weighting::{self, comfort_band, peak, rms, vibration_dose_value, Break, Filter, Hold, Weighting};

/// Everything derived from a trajectory.
#[derive(Debug, Clone)]
pub struct RideMeasures {
    /// Vertical displacement of each body corner (above y1..y4).
    pub corners: Vec<Vec<f64>>,
    /// The paper's z²: the sum of the squared corner displacements, m².
    pub z2: Vec<f64>,
    /// Suspension travel: body corner − axle end, m (positive: extension).
    pub suspension_travel: Vec<Vec<f64>>,
    /// Dynamic tyre load k1·(y − axle end), N (positive: more load).
    pub tyre_load: Vec<Vec<f64>>,
    /// Static load on each tyre, N.
    pub static_tyre_load: [f64; INPUTS],
    /// Body vertical acceleration at G3, m/s².
    pub body_acceleration: Vec<f64>,
    /// The same, Wk-weighted, m/s².
    pub weighted_acceleration: Vec<f64>,
    /// The seat's vertical acceleration, m/s² (empty without a seat).
    pub seat_acceleration: Vec<f64>,
    /// The same, Wk-weighted, m/s² (empty without a seat, or with too coarse a step).
    pub weighted_seat_acceleration: Vec<f64>,
    /// Summary numbers.
    pub summary: RideSummary,
}

/// The ride at the seat: where ISO 2631-1 assesses a seated rider.
#[derive(Debug, Clone, PartialEq)]
pub struct SeatRide {
    /// Wk-weighted RMS seat acceleration, m/s²; `None` when the step is too coarse.
    pub weighted_rms: Option<f64>,
    /// Vibration dose value at the seat, m/s^1.75.
    pub vibration_dose_value: Option<f64>,
    /// Unweighted RMS seat acceleration, m/s².
    pub unweighted_rms: f64,
    /// Peak |seat acceleration|, m/s².
    pub peak_acceleration: f64,
}

/// Scalar ride measures.
#[derive(Debug, Clone, PartialEq)]
pub struct RideSummary {
    /// Wk-weighted RMS body acceleration, m/s² (ISO 2631-1); `None` when the step is too coarse.
    pub weighted_rms: Option<f64>,
    /// Vibration dose value (∫a_w⁴dt)^¼, m/s^1.75 (ISO 2631-1, for shocks).
    pub vibration_dose_value: Option<f64>,
    /// The ISO 2631-1 Annex C comfort band(s) the weighted RMS falls in: at the seat when the car
    /// has one, else at the body's G3.
    pub comfort: String,
    /// The ride at the seat, with a seat.
    pub seat: Option<SeatRide>,
    /// Unweighted RMS body acceleration, m/s².
    pub unweighted_rms: f64,
    /// Peak |body acceleration|, m/s².
    pub peak_acceleration: f64,
    /// RMS suspension travel per corner, m.
    pub suspension_travel_rms: [f64; INPUTS],
    /// Peak |suspension travel| per corner, m.
    pub suspension_travel_peak: [f64; INPUTS],
    /// RMS dynamic tyre load per wheel, N.
    pub tyre_load_rms: [f64; INPUTS],
    /// Peak |dynamic tyre load| / static load per wheel.
    pub tyre_load_ratio_peak: [f64; INPUTS],
    /// True when a wheel's dynamic load exceeds its static load: the tyre would leave the road,
    /// which this linear model cannot represent.
    pub wheel_lift: bool,
}




/// The Wk-weighted series of an acceleration sampled every `dt` seconds: exact across the given
/// breaks and fourth order between them, or, where they are not known, as its samples' linear
/// interpolation; `None` for a step longer than the weighting takes.
fn weigh(acceleration: &[f64], dt: f64, breaks: &Option<Vec<Break>>) -> Option<Vec<f64>> {
    let hold = match breaks {
        Some(list) => Hold::Smooth(list),
        None => Hold::Linear,
    };
    Filter::new(Weighting::Wk, dt).ok()?.apply(acceleration, hold).ok()
}

/// Computes the ride measures of a trajectory.
pub fn ride_measures(system: &System, t: &Trajectory) -> (RideMeasures, Vec<String>) {
    ride_measures_with(system, t, None)
}

/// The same, with the tyres' dynamic forces as they acted where a run's tyres could lift (the
/// linear k1·(y − u) otherwise): then a lifted wheel is measured as such, not warned about.
pub fn ride_measures_with(system: &System, t: &Trajectory, tyre_force: Option<&[Vec<f64>]>) -> (RideMeasures, Vec<String>) {
    let count = t.time.len();
    let dt = if count > 1 { t.time[1] - t.time[0] } else { 1.0 };
    let corner_rows: Vec<[f64; MAX_DOF]> = (0..INPUTS).map(|r| system.point_row(points::body_corner(r))).collect();
    let axle_rows: Vec<[f64; MAX_DOF]> = (0..INPUTS).map(|r| system.point_row(points::axle_end(r))).collect();
    // Series by series over contiguous slices: a point's displacement is a sum of a few
    // coordinates times constants, which the compiler vectorises.
    let combination = |row: &[f64; MAX_DOF]| -> Vec<f64> {
        let mut out = vec![0.0; count];
        for (i, &coefficient) in row.iter().enumerate() {
            if coefficient != 0.0 {
                for (o, q) in out.iter_mut().zip(&t.displacement[i]) {
                    *o += coefficient * q;
                }
            }
        }
        out
    };
    let corners: Vec<Vec<f64>> = corner_rows.iter().map(combination).collect();
    let axles: Vec<Vec<f64>> = axle_rows.iter().map(combination).collect();
    let travel: Vec<Vec<f64>> = corners.iter().zip(&axles).map(|(c, a)| c.iter().zip(a).map(|(c, a)| c - a).collect()).collect();
    let k1 = system.params.k1;
    let tyre: Vec<Vec<f64>> = match tyre_force {
        Some(forces) => forces.to_vec(),
        None => axles.iter().zip(&t.road).map(|(a, y)| a.iter().zip(y).map(|(a, y)| k1 * (y - a)).collect()).collect(),
    };
    let mut z2 = vec![0.0; count];
    for c in &corners {
        for (z, v) in z2.iter_mut().zip(c) {
            *z += v * v;
        }
    }
    let body_acceleration = t.body_acceleration.clone();
    let mut warnings = Vec::new();
    let weighted = weigh(&body_acceleration, dt, &t.body_acceleration_breaks);
    if weighted.is_none() && count > 1 {
        warnings.push(format!(
            "the time step {} s is too coarse for the ISO 2631-1 Wk weighting (at most {} s, a sampling of {} Hz): no weighted measures",
            crate::numfmt::number(dt),
            crate::numfmt::number(weighting::longest_step()),
            crate::numfmt::number(weighting::MIN_SAMPLE_RATE_HZ)
        ));
    }
    let weighted = weighted.unwrap_or_default();
    let seat_acceleration = t.seat_acceleration.clone();
    let weighted_seat = if seat_acceleration.is_empty() { Vec::new() } else { weigh(&seat_acceleration, dt, &t.seat_acceleration_breaks).unwrap_or_default() };
    let seat = (!seat_acceleration.is_empty()).then(|| {
        let weighted_rms = (!weighted_seat.is_empty()).then(|| rms(&weighted_seat));
        SeatRide {
            weighted_rms,
            vibration_dose_value: weighted_rms.map(|_| vibration_dose_value(&weighted_seat, dt)),
            unweighted_rms: rms(&seat_acceleration),
            peak_acceleration: peak(&seat_acceleration),
        }
    });
    let static_load = static_tyre_loads(system);
    let (weighted_rms, vdv) = if weighted.is_empty() {
        (None, None)
    } else {
        (Some(rms(&weighted)), Some(vibration_dose_value(&weighted, dt)))
    };
    let mut summary = RideSummary {
        weighted_rms,
        vibration_dose_value: vdv,
        comfort: seat.as_ref().map_or(weighted_rms, |s| s.weighted_rms).map_or_else(|| "not computed: the time step is too coarse".to_string(), comfort_band),
        seat,
        unweighted_rms: rms(&body_acceleration),
        peak_acceleration: peak(&body_acceleration),
        suspension_travel_rms: [0.0; INPUTS],
        suspension_travel_peak: [0.0; INPUTS],
        tyre_load_rms: [0.0; INPUTS],
        tyre_load_ratio_peak: [0.0; INPUTS],
        wheel_lift: false,
    };
    for r in 0..INPUTS {
        summary.suspension_travel_rms[r] = rms(&travel[r]);
        summary.suspension_travel_peak[r] = peak(&travel[r]);
        summary.tyre_load_rms[r] = rms(&tyre[r]);
        summary.tyre_load_ratio_peak[r] = peak(&tyre[r]) / static_load[r];
        // Lift-off: the dynamic unloading −F exceeds the static load.
        // A wheel whose tyres could lift has lifted where its tyre carried nothing.
        if tyre[r].iter().any(|&f| -f > static_load[r] || (tyre_force.is_some() && -f >= static_load[r])) {
            summary.wheel_lift = true;
        }
    }
    if summary.wheel_lift && tyre_force.is_none() {
        warnings.push("a wheel's dynamic unloading exceeds its static load: the real tyre would leave the road, which this linear model does not represent".into());
    }
    (
        RideMeasures {
            corners,
            z2,
            suspension_travel: travel,
            tyre_load: tyre,
            static_tyre_load: static_load,
            body_acceleration,
            weighted_acceleration: weighted,
            seat_acceleration,
            weighted_seat_acceleration: weighted_seat,
            summary,
        },
        warnings,
    )
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::Complex;
    use std::f64::consts::PI;

    #[test]
    fn wk_matches_the_iso_2631_table() {
        // ISO 2631-1:1997, Table 3, Wk weighting factors (×1000): 1 Hz 482, 8 Hz 1036, 16 Hz 768.
        for (f, expected) in [(1.0, 0.482), (8.0, 1.036), (16.0, 0.768)] {
            let w = Weighting::Wk.magnitude(f);
            assert!((w - expected).abs() / expected < 0.01, "Wk({f}) = {w}");
        }
    }

    /// The transient's weighting: Wk over samples of a signal that is smooth after t = 0.
    fn wk_smooth(x: &[f64], dt: f64) -> Vec<f64> {
        Filter::new(Weighting::Wk, dt).unwrap().apply(x, Hold::Smooth(&[])).unwrap()
    }

    #[test]
    fn digital_weighting_follows_the_analog_one() {
        let dt = 1e-3;
        for f in [0.8, 2.0, 5.0, 12.0, 30.0] {
            let n = (20.0 / dt) as usize;
            let x: Vec<f64> = (0..n).map(|k| (2.0 * PI * f * k as f64 * dt).sin()).collect();
            let y = wk_smooth(&x, dt);
            let tail = &y[n / 2..];
            let amplitude = rms(tail) * 2f64.sqrt();
            let expected = Weighting::Wk.magnitude(f);
            assert!((amplitude / expected - 1.0).abs() < 0.02, "f={f}: {amplitude} vs {expected}");
        }
    }

    /// The analog Wk of ISO 2631-1 from the standard's parameters, written out here on its own:
    /// H = Hh·Hl·Ht·Hs with Hh = s²/(s² + ω1 s/Q1 + ω1²), Hl = ω2²/(s² + ω2 s/Q2 + ω2²),
    /// Ht = (1 + s/ω3)/(1 + s/(Q4 ω4) + s²/ω4²), Hs = (1 + s/(Q5 ω5) + s²/ω5²)·(ω5/ω6)²/(1 + s/(Q6 ω6) + s²/ω6²).
    fn analog_wk(f: f64) -> Complex<f64> {
        let s = Complex::new(0.0, 2.0 * PI * f);
        let w = |f: f64| 2.0 * PI * f;
        let (w1, w2, w3, w4, w5, w6) = (w(0.4), w(100.0), w(12.5), w(12.5), w(2.37), w(3.35));
        let (q1, q2, q4, q5, q6) = (1.0 / 2f64.sqrt(), 1.0 / 2f64.sqrt(), 0.63, 0.91, 0.91);
        let hh = s * s / (s * s + s * w1 / q1 + w1 * w1);
        let hl = w2 * w2 / (s * s + s * w2 / q2 + w2 * w2);
        let ht = (1.0 + s / w3) / (1.0 + s / (q4 * w4) + s * s / (w4 * w4));
        let hs = (1.0 + s / (q5 * w5) + s * s / (w5 * w5)) * (w5 / w6).powi(2) / (1.0 + s / (q6 * w6) + s * s / (w6 * w6));
        hh * hl * ht * hs
    }

    #[test]
    fn digital_weighting_has_the_analog_complex_response_from_half_a_hertz_to_twenty() {
        // Filter cos and sin at f, let the start die away (40 s: the 0.4 Hz band limit decays as
        // e^{−1.8 t}), and read the complex response over the last 20 s, a whole number of
        // periods for f a multiple of 0.05 Hz, where the samples of cos and sin are orthogonal.
        // The formula first, against ISO 2631-1:1997 Table 3 (×1000): 1 Hz 482, 8 Hz 1036, 16 Hz 768.
        // A smooth signal (the transient's hold) follows the analog Wk; the same samples taken as a
        // record follow the analog Wk of their linear interpolation, whose response at f is
        // sinc²(f·Δt) (its images beyond the sampling rate are weighted by less than 1e-4).
        for (f, table) in [(1.0, 0.482), (8.0, 1.036), (16.0, 0.768)] {
            assert!((analog_wk(f).norm() / table - 1.0).abs() < 0.01, "analog Wk({f} Hz) = {}", analog_wk(f).norm());
        }
        let dt = 1e-3;
        let (settle, window) = (40_000usize, 20_000usize);
        let (mut worst, mut worst_record) = (0.0f64, 0.0f64);
        let record = Filter::new(Weighting::Wk, dt).unwrap();
        for i in 0..=40 {
            let f = (0.5 * 40f64.powf(i as f64 / 40.0) / 0.05).round() * 0.05;
            let w = 2.0 * PI * f;
            let n = settle + window;
            let c: Vec<f64> = (0..n).map(|k| (w * k as f64 * dt).cos()).collect();
            let response = |y: &[f64]| {
                // y ≈ Re(H e^{iωt}) = Hr cos ωt − Hi sin ωt.
                let (mut re, mut im) = (0.0, 0.0);
                for k in settle..n {
                    let t = k as f64 * dt;
                    re += y[k] * (w * t).cos();
                    im -= y[k] * (w * t).sin();
                }
                Complex::new(re, im) * (2.0 / window as f64)
            };
            let measured = response(&wk_smooth(&c, dt));
            let expected = analog_wk(f);
            let error = (measured - expected).norm() / expected.norm();
            worst = worst.max(error);
            assert!(error < 1e-3, "f = {f} Hz: measured {measured}, analog {expected}, relative error {error:e}");
            let x = PI * f * dt;
            let sinc2 = (x.sin() / x).powi(2);
            let as_record = response(&record.apply(&c, Hold::Linear).unwrap());
            let error = (as_record - expected * sinc2).norm() / expected.norm();
            worst_record = worst_record.max(error);
            assert!(error < 1e-4, "record at f = {f} Hz: {as_record} vs {}", expected * sinc2);
        }
        eprintln!("Wk complex response, 0.5–20 Hz at 1 ms: largest relative error {worst:.2e} (a record against sinc²·Wk: {worst_record:.2e})");
    }

    #[test]
    fn weighted_measures_are_given_up_to_the_stated_longest_step() {
        // The README: null only when the step is longer than 0.02 s, the slowest sampling (50 Hz)
        // that the one weighting takes from a record too.
        let x: Vec<f64> = (0..400).map(|k| (k as f64 * 0.3).sin()).collect();
        assert!((weighting::longest_step() - 0.02).abs() < 1e-15);
        assert!(weigh(&x, 0.02, &Some(Vec::new())).is_some());
        assert!(weigh(&x, 0.02 * (1.0 + 1e-12), &Some(Vec::new())).is_none());
    }

    #[test]
    fn coarse_steps_get_no_weighting_instead_of_a_diverging_one() {
        assert!(weigh(&[1.0, 0.0, 0.0], 0.05, &None).is_none());
        // At the longest step the 100 Hz band limit stays in: the exact discretisation is stable
        // and bounded at any step.
        let y = weigh(&vec![1.0; 200], 0.02, &None).unwrap();
        assert!(y.iter().all(|v| v.is_finite() && v.abs() < 10.0));
    }

    #[test]
    fn the_transients_weighted_acceleration_is_the_analog_weighting_of_its_acceleration() {
        // The criterion: within 1e-3 of its peak. Expected values from tests/reference/weighting.py:
        // the paper's car and the analog Wk as one linear system, integrated exactly between the
        // inputs' events with the tyre damper's impulse at each road jump (its own matrices from
        // the energies). Three cases with a jump or a kink: the paper's impulse (a kink at each
        // edge), a pulse with both edges off the grid (jumps) and a release from an initial state
        // (a jump at t = 0, from the filter at rest).
        use crate::analysis::transient::{integrate, Method, TransientOptions};
        use crate::inputs::signals::{Signal, WheelSignals};
        let text = include_str!("../../tests/reference/weighting.txt");
        let system = System::new(&crate::Parameters::default()).unwrap();
        for (case, method) in [("impulse", Method::Exact), ("pulse", Method::Exact), ("initial", Method::Exact), ("pulse", Method::Rk4)] {
            let mut wheels = WheelSignals::none();
            let (mut q0, v0) = ([0.0; MAX_DOF], [0.0; MAX_DOF]);
            match case {
                "impulse" => wheels.0[0].push(Signal::Impulse { velocity: 500.0, width: 1e-3, delay: 0.0 }),
                "pulse" => wheels.0[0].push(Signal::Pulse { height: 0.1, duration: 0.0375, delay: 0.0123 }),
                _ => {
                    q0[2] = 0.01;
                    q0[3] = 0.002;
                }
            }
            let options = TransientOptions { duration: 1.5, time_step: 1e-3, method, wheels, initial_displacement: q0, initial_velocity: v0 };
            let t = integrate(&system, &options).unwrap();
            let (ride, _) = ride_measures(&system, &t);
            let prefix = format!("transient-{case} ");
            let expected: Vec<f64> = text.lines().find_map(|l| l.strip_prefix(prefix.as_str())).unwrap().split(' ').map(|v| v.parse().unwrap()).collect();
            assert_eq!(expected.len(), ride.weighted_acceleration.len());
            let top = peak(&expected);
            let error = |y: &[f64]| y.iter().zip(&expected).map(|(a, b)| (a - b).abs()).fold(0.0, f64::max) / top;
            let worst = error(&ride.weighted_acceleration);
            // The same samples without their breaks, taken as a record: what the breaks are for.
            let as_record = error(&weigh(&ride.body_acceleration, 1e-3, &None).unwrap());
            eprintln!("transient {case} ({}): worst error {worst:.2e} of the peak {top:.4} m/s² ({as_record:.2e} as a record)", method.name());
            assert!(worst <= 1e-3, "{case}: {worst:e}");
        }
    }

    #[test]
    fn rms_and_dose_stay_finite_for_huge_accelerations() {
        // Closed forms on a constant a over T = n·dt: RMS = a, VDV = a·T^¼; a⁴ alone would
        // overflow at a = 1e100.
        let a = vec![1e100; 1000];
        assert!((rms(&a) / 1e100 - 1.0).abs() < 1e-12);
        assert!((vibration_dose_value(&a, 1e-3) / 1e100 - 1.0).abs() < 1e-12);
        let b = vec![2.0; 16];
        assert!((vibration_dose_value(&b, 0.0625) - 2.0).abs() < 1e-12);
    }

    #[test]
    fn a_rigid_seat_on_the_centre_line_feels_the_body_at_g3() {
        // Closed form: a seat on a spring 10⁴ times stiffer than the suspension, at G3 (ls = bs = 0),
        // moves with the body point under it, x3; its acceleration is the body's. Its own 560 Hz
        // mode is damped (ζ ≈ 0.5) so that the pulse's edges do not leave it ringing.
        let p = crate::Parameters { ms: 80.0, ks: 1e9, cs: 3e5, ls: 0.0, bs: 0.0, ..Default::default() };
        let system = System::new(&p).unwrap();
        let mut wheels = crate::inputs::signals::WheelSignals::none();
        wheels.0[0].push(crate::inputs::signals::Signal::Pulse { height: 0.02, duration: 0.05, delay: 0.0 });
        let options = crate::analysis::transient::TransientOptions { duration: 2.0, time_step: 1e-4, method: crate::analysis::transient::Method::Exact, wheels, initial_displacement: [0.0; MAX_DOF], initial_velocity: [0.0; MAX_DOF] };
        let t = crate::analysis::transient::integrate(&system, &options).unwrap();
        let (ride, _) = ride_measures(&system, &t);
        let seat = ride.summary.seat.as_ref().expect("a seat's ride");
        assert!((seat.unweighted_rms / ride.summary.unweighted_rms - 1.0).abs() < 1e-3, "{} vs {}", seat.unweighted_rms, ride.summary.unweighted_rms);
        let (seat_w, body_w) = (seat.weighted_rms.unwrap(), ride.summary.weighted_rms.unwrap());
        assert!((seat_w / body_w - 1.0).abs() < 1e-3, "{seat_w} vs {body_w}");
        // The comfort band is the seat's.
        assert_eq!(ride.summary.comfort, comfort_band(seat_w));
    }

}
