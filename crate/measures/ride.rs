//! Ride measures from a trajectory: body-corner displacements and the paper's comfort quantity
//! z², suspension travel, dynamic tyre load, and the ISO 2631-1 Wk-weighted body acceleration.

use crate::model::assembly::{full_car_model, System};
use crate::model::{points, DOF, INPUTS};
use crate::analysis::transient::Trajectory;
use nalgebra::Complex;
use std::f64::consts::PI;

/// Standard gravity, m/s².
pub const GRAVITY: f64 = 9.80665;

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
    /// Summary numbers.
    pub summary: RideSummary,
}

/// Scalar ride measures.
#[derive(Debug, Clone, PartialEq)]
pub struct RideSummary {
    /// Wk-weighted RMS body acceleration, m/s² (ISO 2631-1); `None` when the step is too coarse.
    pub weighted_rms: Option<f64>,
    /// Vibration dose value (∫a_w⁴dt)^¼, m/s^1.75 (ISO 2631-1, for shocks).
    pub vibration_dose_value: Option<f64>,
    /// The ISO 2631-1 Annex C comfort band(s) the weighted RMS falls in.
    pub comfort: String,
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

/// Static tyre loads: the body's weight split by the lever rule, plus half an axle each.
pub fn static_tyre_loads(system: &System) -> [f64; INPUTS] {
    let p = &system.params;
    let wheelbase = p.L1 + p.L2;
    let front = GRAVITY * (p.m3 * p.L2 / wheelbase + p.m1) / 2.0;
    let rear = GRAVITY * (p.m3 * p.L1 / wheelbase + p.m2) / 2.0;
    [front, front, rear, rear]
}

/// ISO 2631-1 annex C: the comfort band(s) of a weighted RMS acceleration (the bands overlap).
pub fn comfort_band(a: f64) -> String {
    const BANDS: [(f64, f64, &str); 6] = [
        (0.0, 0.315, "not uncomfortable"),
        (0.315, 0.63, "a little uncomfortable"),
        (0.5, 1.0, "fairly uncomfortable"),
        (0.8, 1.6, "uncomfortable"),
        (1.25, 2.5, "very uncomfortable"),
        (2.0, f64::INFINITY, "extremely uncomfortable"),
    ];
    let names: Vec<&str> = BANDS.iter().filter(|(lo, hi, _)| a >= *lo && a < *hi).map(|b| b.2).collect();
    names.join(" to ")
}

/// The Wk weighting's analog sections (ISO 2631-1): (numerator, denominator) coefficients of
/// s², s, 1, with the frequency at which the bilinear transform is prewarped.
fn wk_sections(include_low_pass: bool) -> Vec<([f64; 3], [f64; 3], f64)> {
    let w = |f: f64| 2.0 * PI * f;
    let q1 = std::f64::consts::FRAC_1_SQRT_2;
    let (w1, w2, w3, w4, w5, w6) = (w(0.4), w(100.0), w(12.5), w(12.5), w(2.37), w(3.35));
    let (q4, q5, q6) = (0.63, 0.91, 0.91);
    let mut s = vec![
        // High-pass band limit: s² / (s² + ω1 s/Q1 + ω1²).
        ([1.0, 0.0, 0.0], [1.0, w1 / q1, w1 * w1], w1),
        // Acceleration–velocity transition: (1 + s/ω3) / (1 + s/(Q4ω4) + s²/ω4²).
        ([0.0, 1.0 / w3, 1.0], [1.0 / (w4 * w4), 1.0 / (q4 * w4), 1.0], w4),
        // Upward step: (s² + ω5 s/Q5 + ω5²) / (s² + ω6 s/Q6 + ω6²).
        ([1.0, w5 / q5, w5 * w5], [1.0, w6 / q6, w6 * w6], (w5 * w6).sqrt()),
    ];
    if include_low_pass {
        // Low-pass band limit: ω2² / (s² + ω2 s/Q1 + ω2²).
        s.push(([0.0, 0.0, w2 * w2], [1.0, w2 / q1, w2 * w2], w2));
    }
    s
}

/// Largest ω0·dt/2 for which a section is transformed: 0.9 of π/2.
const WK_PREWARP_LIMIT: f64 = 0.9 * std::f64::consts::FRAC_PI_2;

/// The longest time step the Wk weighting accepts, s: its 12.5 Hz sections set it.
pub fn wk_longest_step() -> f64 {
    2.0 * WK_PREWARP_LIMIT / (2.0 * PI * 12.5)
}

/// |Wk(f)| of the analog weighting.
pub fn wk_magnitude(f: f64) -> f64 {
    let s = Complex::new(0.0, 2.0 * PI * f);
    wk_sections(true)
        .iter()
        .map(|(b, a, _)| ((b[0] * s * s + b[1] * s + b[2]) / (a[0] * s * s + a[1] * s + a[2])).norm())
        .product()
}

/// Applies the Wk weighting to a signal sampled every `dt` seconds: one bilinear-transformed
/// biquad per section, prewarped at the section's frequency. The 100 Hz band limit is kept only
/// when it lies below 0.45 of the sampling rate. Returns the weighted signal and whether the
/// band limit was applied, or `None` when the samples are too coarse for the other sections
/// (ω0·dt/2 near π/2, where the prewarped transform's poles would leave the unit circle).
pub fn wk_filter(signal: &[f64], dt: f64) -> Option<(Vec<f64>, bool)> {
    let include_low_pass = 100.0 < 0.45 / dt;
    let sections = wk_sections(include_low_pass);
    if !(dt > 0.0) || sections.iter().any(|(_, _, w0)| w0 * dt / 2.0 >= WK_PREWARP_LIMIT) {
        return None;
    }
    let mut y = signal.to_vec();
    for (b, a, w0) in sections {
        // Prewarped bilinear: s = K(1 − z⁻¹)/(1 + z⁻¹), K = ω0 / tan(ω0 dt/2).
        let k = w0 / (w0 * dt / 2.0).tan();
        let k2 = k * k;
        let (b0, b1, b2) = (b[0] * k2 + b[1] * k + b[2], 2.0 * (b[2] - b[0] * k2), b[0] * k2 - b[1] * k + b[2]);
        let (a0, a1, a2) = (a[0] * k2 + a[1] * k + a[2], 2.0 * (a[2] - a[0] * k2), a[0] * k2 - a[1] * k + a[2]);
        let (b0, b1, b2, a1, a2) = (b0 / a0, b1 / a0, b2 / a0, a1 / a0, a2 / a0);
        let (mut x1, mut x2, mut y1, mut y2) = (0.0, 0.0, 0.0, 0.0);
        for v in y.iter_mut() {
            let x0 = *v;
            let out = b0 * x0 + b1 * x1 + b2 * x2 - a1 * y1 - a2 * y2;
            x2 = x1;
            x1 = x0;
            y2 = y1;
            y1 = out;
            *v = out;
        }
    }
    Some((y, include_low_pass))
}

fn rms(v: &[f64]) -> f64 {
    if v.is_empty() {
        return 0.0;
    }
    (v.iter().map(|x| x * x).sum::<f64>() / v.len() as f64).sqrt()
}

fn peak(v: &[f64]) -> f64 {
    // Comparisons, not f64::max: in wasm that is a call to fmax for every sample.
    v.iter().fold(0.0, |m, x| if x.abs() > m { x.abs() } else { m })
}

/// Numeric rows of a point's displacement over the coordinates.
fn point_row(system: &System, point: usize) -> [f64; DOF] {
    let model = full_car_model();
    let values = system.params.values();
    let mut row = [0.0; DOF];
    for (i, c) in model.points[point].displacement.coordinates.iter().enumerate() {
        row[i] = c.eval_values(&values);
    }
    row
}

/// Computes the ride measures of a trajectory.
pub fn ride_measures(system: &System, t: &Trajectory) -> (RideMeasures, Vec<String>) {
    let count = t.time.len();
    let dt = if count > 1 { t.time[1] - t.time[0] } else { 1.0 };
    let corner_rows: Vec<[f64; DOF]> = (0..INPUTS).map(|r| point_row(system, points::body_corner(r))).collect();
    let axle_rows: Vec<[f64; DOF]> = (0..INPUTS).map(|r| point_row(system, points::axle_end(r))).collect();
    // Series by series over contiguous slices: a point's displacement is a sum of a few
    // coordinates times constants, which the compiler vectorises.
    let combination = |row: &[f64; DOF]| -> Vec<f64> {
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
    let tyre: Vec<Vec<f64>> = axles.iter().zip(&t.road).map(|(a, y)| a.iter().zip(y).map(|(a, y)| k1 * (y - a)).collect()).collect();
    let mut z2 = vec![0.0; count];
    for c in &corners {
        for (z, v) in z2.iter_mut().zip(c) {
            *z += v * v;
        }
    }
    let body_acceleration = t.body_acceleration.clone();
    let mut warnings = Vec::new();
    let weighting = wk_filter(&body_acceleration, dt);
    match &weighting {
        None => warnings.push(format!("the time step {} s is too coarse for the ISO 2631-1 Wk weighting (at most {} s): no weighted measures", crate::text::numfmt::number(dt), crate::text::numfmt::fixed(wk_longest_step(), 3))),
        Some((_, false)) => warnings.push(format!("the time step {} s is too coarse for the Wk weighting's 100 Hz band limit; it was left out", crate::text::numfmt::number(dt))),
        Some((_, true)) => {}
    }
    let weighted = weighting.map(|(w, _)| w).unwrap_or_default();
    let static_load = static_tyre_loads(system);
    let (weighted_rms, vdv) = if weighted.is_empty() {
        (None, None)
    } else {
        (Some(rms(&weighted)), Some((weighted.iter().map(|a| a.powi(4)).sum::<f64>() * dt).powf(0.25)))
    };
    let mut summary = RideSummary {
        weighted_rms,
        vibration_dose_value: vdv,
        comfort: weighted_rms.map_or_else(|| "not computed: the time step is too coarse".to_string(), comfort_band),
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
        if tyre[r].iter().any(|&f| -f > static_load[r]) {
            summary.wheel_lift = true;
        }
    }
    if summary.wheel_lift {
        warnings.push("a wheel's dynamic unloading exceeds its static load: the real tyre would leave the road, which this linear model does not represent".into());
    }
    (
        RideMeasures { corners, z2, suspension_travel: travel, tyre_load: tyre, static_tyre_load: static_load, body_acceleration, weighted_acceleration: weighted, summary },
        warnings,
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn wk_matches_the_iso_2631_table() {
        // ISO 2631-1:1997, Table 3, Wk weighting factors (×1000): 1 Hz 482, 8 Hz 1036, 16 Hz 768.
        for (f, expected) in [(1.0, 0.482), (8.0, 1.036), (16.0, 0.768)] {
            let w = wk_magnitude(f);
            assert!((w - expected).abs() / expected < 0.01, "Wk({f}) = {w}");
        }
    }

    #[test]
    fn digital_weighting_follows_the_analog_one() {
        let dt = 1e-3;
        for f in [0.8, 2.0, 5.0, 12.0, 30.0] {
            let n = (20.0 / dt) as usize;
            let x: Vec<f64> = (0..n).map(|k| (2.0 * PI * f * k as f64 * dt).sin()).collect();
            let (y, limited) = wk_filter(&x, dt).unwrap();
            assert!(limited);
            let tail = &y[n / 2..];
            let amplitude = rms(tail) * 2f64.sqrt();
            assert!((amplitude / wk_magnitude(f) - 1.0).abs() < 0.02, "f={f}: {amplitude} vs {}", wk_magnitude(f));
        }
    }

    #[test]
    fn coarse_steps_get_no_weighting_instead_of_a_diverging_one() {
        assert!(wk_filter(&[1.0, 0.0, 0.0], 0.05).is_none());
        let (y, limited) = wk_filter(&vec![1.0; 200], 0.02).unwrap();
        assert!(!limited && y.iter().all(|v| v.is_finite() && v.abs() < 10.0));
    }

    #[test]
    fn comfort_bands_follow_annex_c() {
        assert_eq!(comfort_band(0.2), "not uncomfortable");
        assert_eq!(comfort_band(0.55), "a little uncomfortable to fairly uncomfortable");
        assert_eq!(comfort_band(3.0), "extremely uncomfortable");
    }

    #[test]
    fn static_loads_carry_the_weight() {
        let s = System::new(&crate::Parameters::default()).unwrap();
        let loads = static_tyre_loads(&s);
        let p = s.params;
        let total: f64 = loads.iter().sum();
        assert!((total - GRAVITY * (p.m1 + p.m2 + p.m3)).abs() < 1e-9);
        // Moments about G3 balance for the body's share.
        let body_front = 2.0 * loads[0] - GRAVITY * p.m1;
        let body_rear = 2.0 * loads[2] - GRAVITY * p.m2;
        assert!((body_front * p.L1 - body_rear * p.L2).abs() < 1e-6);
    }
}
