//! Ride measures from a trajectory: body-corner displacements and the paper's comfort quantity
//! z², suspension travel, dynamic tyre load, and the ISO 2631-1 Wk-weighted body acceleration.

use crate::model::assembly::System;
use crate::model::{points, MAX_DOF, INPUTS};
use crate::analysis::transient::Trajectory;
use nalgebra::{DMatrix, DVector};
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

/// Static tyre loads: the body's weight split by the lever rule, plus half an axle each. A car
/// with a seat, or one not symmetric about its centre line (its body's mass centre off it),
/// shares its weight as its springs decide: the loads come from the static deflection.
pub fn static_tyre_loads(system: &System) -> [f64; INPUTS] {
    let p = &system.params;
    if system.extensions.offset || system.extensions.seat {
        if let Some(loads) = static_loads_from_deflection(system) {
            return loads;
        }
    }
    let wheelbase = p.L1 + p.L2;
    let front = GRAVITY * (p.m3 * p.L2 / wheelbase + p.m1) / 2.0;
    let rear = GRAVITY * (p.m3 * p.L1 / wheelbase + p.m2) / 2.0;
    [front, front, rear, rear]
}

/// The tyre loads at the static deflection q₀ under gravity, K q₀ = −g·m on each bounce
/// coordinate (its mass centre's weight): each tyre carries k₁ times its compression −u₀ (the
/// road at rest). `None` if K cannot be factored.
fn static_loads_from_deflection(system: &System) -> Option<[f64; INPUTS]> {
    let n = system.model.coordinates.len();
    let k = nalgebra::DMatrix::from_fn(n, n, |i, j| system.stiffness[(i, j)]);
    let weight = nalgebra::DVector::from_fn(n, |i, _| {
        if system.model.coordinates[i].motion == crate::model::Motion::Bounce { -GRAVITY * system.mass[(i, i)] } else { 0.0 }
    });
    let q = k.cholesky()?.solve(&weight);
    let mut loads = [0.0; INPUTS];
    for (r, load) in loads.iter_mut().enumerate() {
        let row = point_row(system, points::axle_end(r));
        *load = -system.params.k1 * (0..n).map(|i| row[i] * q[i]).sum::<f64>();
    }
    loads.iter().all(|l| l.is_finite()).then_some(loads)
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
/// s², s, 1.
/// The low-pass band limit is the last; the sampled weighting leaves it out when the sampling is
/// too coarse for it (`include_low_pass` false gives the first three).
fn wk_sections(include_low_pass: bool) -> &'static [([f64; 3], [f64; 3])] {
    static SECTIONS: std::sync::OnceLock<[([f64; 3], [f64; 3]); 4]> = std::sync::OnceLock::new();
    let all = SECTIONS.get_or_init(wk_all_sections);
    if include_low_pass {
        all
    } else {
        &all[..3]
    }
}

fn wk_all_sections() -> [([f64; 3], [f64; 3]); 4] {
    let w = |f: f64| 2.0 * PI * f;
    let q1 = std::f64::consts::FRAC_1_SQRT_2;
    let (w1, w2, w3, w4, w5, w6) = (w(0.4), w(100.0), w(12.5), w(12.5), w(2.37), w(3.35));
    let (q4, q5, q6) = (0.63, 0.91, 0.91);
    [
        // High-pass band limit: s² / (s² + ω1 s/Q1 + ω1²).
        ([1.0, 0.0, 0.0], [1.0, w1 / q1, w1 * w1]),
        // Acceleration–velocity transition: (1 + s/ω3) / (1 + s/(Q4ω4) + s²/ω4²).
        ([0.0, 1.0 / w3, 1.0], [1.0 / (w4 * w4), 1.0 / (q4 * w4), 1.0]),
        // Upward step: (s² + ω5 s/Q5 + ω5²) / (s² + ω6 s/Q6 + ω6²).
        ([1.0, w5 / q5, w5 * w5], [1.0, w6 / q6, w6 * w6]),
        // Low-pass band limit: ω2² / (s² + ω2 s/Q1 + ω2²).
        ([0.0, 0.0, w2 * w2], [1.0, w2 / q1, w2 * w2]),
    ]
}

/// The sampling must put the 12.5 Hz corner at no more than 0.9 of the Nyquist frequency.
const WK_CORNER_OF_NYQUIST: f64 = 0.9;

/// The longest time step the Wk weighting accepts, s (0.036 s): its 12.5 Hz sections set it.
pub fn wk_longest_step() -> f64 {
    WK_CORNER_OF_NYQUIST / (2.0 * 12.5)
}

/// |Wk(f)| of the analog weighting.
pub fn wk_magnitude(f: f64) -> f64 {
    wk_gain_squared(f).sqrt()
}

/// |Wk(f)|² of the analog weighting, in real arithmetic: at s = iω a section's numerator is
/// (b2 − b0ω²) + i·b1ω, and likewise its denominator (the spectral ride measures' hot loop).
pub fn wk_gain_squared(f: f64) -> f64 {
    let w = 2.0 * PI * f;
    let w2 = w * w;
    let square = |c: &[f64; 3]| (c[2] - c[0] * w2) * (c[2] - c[0] * w2) + c[1] * c[1] * w2;
    wk_sections(true).iter().map(|(b, a)| square(b) / square(a)).product()
}

/// The cascade of sections as one state-space system (A, B, C, D), each section realised with
/// its states scaled by its own ω0 = √a2 so that every entry is of the order of ω0:
///   x1' = ω0 x2,  x2' = −ω0 x1 − a1 x2 + ω0 u,
///   y = (b2 − b0 a2)/ω0² x1 + (b1 − b0 a1)/ω0 x2 + b0 u   (after dividing by a0).
fn wk_state_space(sections: &[([f64; 3], [f64; 3])]) -> (DMatrix<f64>, DVector<f64>, DVector<f64>, f64) {
    let n = 2 * sections.len();
    let mut a = DMatrix::zeros(n, n);
    let mut b = DVector::zeros(n);
    let mut c = DVector::zeros(n);
    let mut d = 1.0;
    for (i, (num, den)) in sections.iter().enumerate() {
        let (b0, b1, b2) = (num[0] / den[0], num[1] / den[0], num[2] / den[0]);
        let (a1, a2) = (den[1] / den[0], den[2] / den[0]);
        let w0 = a2.sqrt();
        let (ci, di) = ([(b2 - b0 * a2) / (w0 * w0), (b1 - b0 * a1) / w0], b0);
        let j = 2 * i;
        a[(j, j + 1)] = w0;
        a[(j + 1, j)] = -w0;
        a[(j + 1, j + 1)] = -a1;
        // The section's input is the previous sections' output y = C x + D u: its ω0 column
        // takes C's row into A and D into B.
        for k in 0..j {
            a[(j + 1, k)] += w0 * c[k];
        }
        b[j + 1] = w0 * d;
        // This section's output over the cascade so far.
        for k in 0..j {
            c[k] *= di;
        }
        c[j] = ci[0];
        c[j + 1] = ci[1];
        d *= di;
    }
    (a, b, c, d)
}

/// Applies the Wk weighting to a signal sampled every `dt` seconds. The analog cascade is
/// discretised exactly (matrix exponential) for the signal's linear interpolation between
/// samples, whose response is sinc²(ωdt/2); the samples are first corrected by −δ²/12 (their
/// second difference), which flattens that to 1 − O((ωdt)⁴), so the complex response follows the
/// analog Wk to about 1e-5 up to 20 Hz at 1 ms, with no phase lead. The 100 Hz band limit is kept
/// only when it lies below 0.45 of the sampling rate. Returns the weighted signal and whether the
/// band limit was applied, or `None` when the step is longer than `wk_longest_step`.
pub fn wk_filter(signal: &[f64], dt: f64) -> Option<(Vec<f64>, bool)> {
    if !(dt > 0.0 && dt <= wk_longest_step()) {
        return None;
    }
    let include_low_pass = 100.0 < 0.45 / dt;
    let (a, b, c, d) = wk_state_space(wk_sections(include_low_pass));
    let n = a.nrows();
    // Van Loan: exp([[A dt, B dt, 0], [0, 0, 1], [0, 0, 0]]) holds Φ, ∫e^{Aτ}dτ B and the hold term.
    let mut e = DMatrix::zeros(n + 2, n + 2);
    e.view_mut((0, 0), (n, n)).copy_from(&(&a * dt));
    e.view_mut((0, n), (n, 1)).copy_from(&(&b * dt));
    e[(n, n + 1)] = 1.0;
    let x = crate::analysis::statespace::expm(&e).ok()?;
    let phi = x.view((0, 0), (n, n)).into_owned();
    let gamma1 = x.view((0, n + 1), (n, 1)).into_owned();
    let gamma0 = x.view((0, n), (n, 1)).into_owned() - &gamma1;
    // The correction u_k − (u_{k−1} − 2u_k + u_{k+1})/12, with the signal zero before its start
    // (the car is at rest before t = 0) and continued linearly past its end.
    let len = signal.len();
    let at = |k: isize| -> f64 {
        if k < 0 {
            0.0
        } else if (k as usize) < len {
            signal[k as usize]
        } else if len >= 2 {
            2.0 * signal[len - 1] - signal[len - 2]
        } else {
            signal.last().copied().unwrap_or(0.0)
        }
    };
    let corrected: Vec<f64> = (0..len as isize).map(|k| at(k) - (at(k - 1) - 2.0 * at(k) + at(k + 1)) / 12.0).collect();
    // Fixed-size copies (at most four sections, eight states; unused ones stay zero), so the
    // per-sample loop allocates nothing.
    const MAX: usize = 8;
    let mut p = [[0.0; MAX]; MAX];
    let (mut g0, mut g1, mut cc) = ([0.0; MAX], [0.0; MAX], [0.0; MAX]);
    for r in 0..n {
        for k in 0..n {
            p[r][k] = phi[(r, k)];
        }
        g0[r] = gamma0[r];
        g1[r] = gamma1[r];
        cc[r] = c[r];
    }
    let mut state = [0.0; MAX];
    let mut out = Vec::with_capacity(len);
    // A cascade is block lower triangular: section i's states depend on sections 0..=i only.
    let reach: [usize; MAX] = std::array::from_fn(|r| (2 * (r / 2 + 1)).min(MAX));
    for k in 0..len {
        let u = corrected[k];
        out.push((0..MAX).map(|r| cc[r] * state[r]).sum::<f64>() + d * u);
        if let Some(&next) = corrected.get(k + 1) {
            state = std::array::from_fn(|r| (0..reach[r]).map(|j| p[r][j] * state[j]).sum::<f64>() + g0[r] * u + g1[r] * next);
        }
    }
    Some((out, include_low_pass))
}

/// The root mean square, scaled by the peak so that squares of large values cannot overflow.
fn rms(v: &[f64]) -> f64 {
    let top = peak(v);
    if v.is_empty() || top == 0.0 || !top.is_finite() {
        return if v.is_empty() { 0.0 } else { top };
    }
    top * (v.iter().map(|x| (x / top) * (x / top)).sum::<f64>() / v.len() as f64).sqrt()
}

/// The vibration dose value (Σ a⁴ dt)^¼ (ISO 2631-1), scaled by the peak so that fourth powers
/// cannot overflow (a⁴ does above 1e77 m/s²).
fn vibration_dose_value(a: &[f64], dt: f64) -> f64 {
    let top = peak(a);
    if top == 0.0 || !top.is_finite() {
        return top;
    }
    top * (a.iter().map(|x| (x / top).powi(4)).sum::<f64>() * dt).powf(0.25)
}

fn peak(v: &[f64]) -> f64 {
    // Comparisons, not f64::max: in wasm that is a call to fmax for every sample.
    v.iter().fold(0.0, |m, x| if x.abs() > m { x.abs() } else { m })
}

/// Numeric rows of a point's displacement over the coordinates.
pub(crate) fn point_row(system: &System, point: usize) -> [f64; MAX_DOF] {
    system.point_row(point)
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
    let corner_rows: Vec<[f64; MAX_DOF]> = (0..INPUTS).map(|r| point_row(system, points::body_corner(r))).collect();
    let axle_rows: Vec<[f64; MAX_DOF]> = (0..INPUTS).map(|r| point_row(system, points::axle_end(r))).collect();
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
    let weighting = wk_filter(&body_acceleration, dt);
    match &weighting {
        None => warnings.push(format!("the time step {} s is too coarse for the ISO 2631-1 Wk weighting (at most {} s): no weighted measures", crate::text::numfmt::number(dt), crate::text::numfmt::fixed(wk_longest_step(), 3))),
        Some((_, false)) => warnings.push(format!("the time step {} s is too coarse for the Wk weighting's 100 Hz band limit; it was left out", crate::text::numfmt::number(dt))),
        Some((_, true)) => {}
    }
    let weighted = weighting.map(|(w, _)| w).unwrap_or_default();
    let seat_acceleration = t.seat_acceleration.clone();
    let weighted_seat = if seat_acceleration.is_empty() { Vec::new() } else { wk_filter(&seat_acceleration, dt).map(|(w, _)| w).unwrap_or_default() };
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
        for (f, table) in [(1.0, 0.482), (8.0, 1.036), (16.0, 0.768)] {
            assert!((analog_wk(f).norm() / table - 1.0).abs() < 0.01, "analog Wk({f} Hz) = {}", analog_wk(f).norm());
        }
        let dt = 1e-3;
        let (settle, window) = (40_000usize, 20_000usize);
        let mut worst = 0.0f64;
        for i in 0..=40 {
            let f = (0.5 * 40f64.powf(i as f64 / 40.0) / 0.05).round() * 0.05;
            let w = 2.0 * PI * f;
            let n = settle + window;
            let c: Vec<f64> = (0..n).map(|k| (w * k as f64 * dt).cos()).collect();
            let (y, limited) = wk_filter(&c, dt).unwrap();
            assert!(limited);
            // y ≈ Re(H e^{iωt}) = Hr cos ωt − Hi sin ωt.
            let (mut re, mut im) = (0.0, 0.0);
            for k in settle..n {
                let t = k as f64 * dt;
                re += y[k] * (w * t).cos();
                im -= y[k] * (w * t).sin();
            }
            let measured = Complex::new(re, im) * (2.0 / window as f64);
            let expected = analog_wk(f);
            let error = (measured - expected).norm() / expected.norm();
            worst = worst.max(error);
            assert!(error < 1e-3, "f = {f} Hz: measured {measured}, analog {expected}, relative error {error:e}");
        }
        eprintln!("Wk complex response, 0.5–20 Hz at 1 ms: largest relative error {worst:.2e}");
    }

    #[test]
    fn weighted_measures_are_given_up_to_the_stated_longest_step() {
        // The README: null only when the step is longer than 0.036 s.
        let x: Vec<f64> = (0..400).map(|k| (k as f64 * 0.3).sin()).collect();
        assert!((wk_longest_step() - 0.036).abs() < 1e-15);
        assert!(wk_filter(&x, 0.036).is_some());
        assert!(wk_filter(&x, 0.036 * (1.0 + 1e-12)).is_none());
    }

    #[test]
    fn coarse_steps_get_no_weighting_instead_of_a_diverging_one() {
        assert!(wk_filter(&[1.0, 0.0, 0.0], 0.05).is_none());
        let (y, limited) = wk_filter(&vec![1.0; 200], 0.02).unwrap();
        assert!(!limited && y.iter().all(|v| v.is_finite() && v.abs() < 10.0));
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
    fn comfort_bands_follow_annex_c() {
        assert_eq!(comfort_band(0.2), "not uncomfortable");
        assert_eq!(comfort_band(0.55), "a little uncomfortable to fairly uncomfortable");
        assert_eq!(comfort_band(3.0), "extremely uncomfortable");
    }

    #[test]
    fn static_loads_of_an_asymmetric_body_equal_the_independent_reference() {
        // tests/reference/fullcar_extended.py solves K q0 = −g m from its own matrices.
        let seat = crate::Parameters { ms: 80.0, ks: 40_000.0, cs: 800.0, ls: 0.3, bs: 0.35, ..Default::default() };
        let all = crate::Parameters { kr1: 20_000.0, kr2: 10_000.0, e: 0.1, ..seat };
        for (case, p) in [("c", crate::Parameters { e: 0.1, ..Default::default() }), ("b", seat), ("abc", all)] {
            let loads = static_tyre_loads(&System::new(&p).unwrap());
            for (ours, reference) in loads.iter().zip(crate::model::reference::case_numbers("static", case)) {
                assert!((ours - reference).abs() <= 1e-9 * reference, "case {case}: {ours} N against {reference} N");
            }
            // The left wheels carry more: G3 and the seat are to the left.
            assert!(loads[1] > loads[0] && loads[3] > loads[2]);
            // And the tyres carry the whole weight.
            let weight = GRAVITY * (p.m1 + p.m2 + p.m3 + p.ms);
            assert!((loads.iter().sum::<f64>() - weight).abs() <= 1e-9 * weight);
        }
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
