//! The frequency weightings of human vibration, one implementation for the whole crate: ISO 8041-1's
//! whole-body Wk (vertical, ISO 2631-1) and Wd (horizontal), the motion-sickness Wf, and "none";
//! their analog transfer functions and magnitudes, their time-domain filter of a sampled signal,
//! and the measures of a weighted signal (RMS, running RMS and MTVV, VDV, peak), and the ISO 2631-1
//! comfort bands a weighted RMS falls in. A layer below the analyses (the frequency response
//! weighs its body acceleration, the spectral ride its PSDs) and the measures (the transient's
//! ride, a recorded ride): it reads only `linalg` and `error`.
//!
//! Each weighting is a cascade of analog second-order sections (ISO 8041-1:2017, 5.6 and annex A;
//! ISO 2631-1:1997, annex A): the band limits Hh = s²/(s² + ω1 s/Q1 + ω1²) and
//! Hl = ω2²/(s² + ω2 s/Q2 + ω2²) with Q1 = Q2 = 1/√2, the acceleration–velocity transition
//! Ht = (1 + s/ω3)/(1 + s/(Q4ω4) + s²/ω4²) and the upward step
//! Hs = (s² + ω5 s/Q5 + ω5²)/(s² + ω6 s/Q6 + ω6²).
//!
//! The filter integrates the analog cascade exactly (matrix exponential) for a signal that is
//! linear between samples. What "the signal" is must be said: a record's samples stand for their
//! linear interpolation (`Hold::Linear`), which is then weighted exactly; a signal known to be
//! smooth between known breaks (`Hold::Smooth`, the transient's accelerations, whose jumps and
//! kinks sit at the inputs' breakpoints) is weighted exactly across each break, and between them
//! with the samples corrected by −δ²/12 for the linear interpolation's sinc² response, so that the
//! smooth part's weighting is fourth order in the step and no jump is smoothed.

use crate::error::ModelError;
use nalgebra::{Complex, DMatrix};
use std::f64::consts::{FRAC_1_SQRT_2, PI};

/// A frequency weighting of ISO 8041-1.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Weighting {
    /// Wk: whole body, vertical (z), seated, standing or recumbent (ISO 2631-1).
    Wk,
    /// Wd: whole body, horizontal (x, y).
    Wd,
    /// Wf: motion sickness, vertical.
    Wf,
    /// No weighting: the signal as it is.
    None,
}

/// The weightings' names in the JS API, in `Weighting::ALL`'s order.
pub const WEIGHTING_NAMES: [&str; 4] = ["Wk", "Wd", "Wf", "none"];

/// The parameters of a weighting as ISO 8041-1:2017 Table 3 gives them: frequencies in Hz,
/// `None` where the standard writes ∞ (that term is absent).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct WeightingParameters {
    /// High-pass band limit f1 (Q1 = 1/√2).
    pub f1: f64,
    /// Low-pass band limit f2 (Q2 = 1/√2).
    pub f2: f64,
    /// The transition's zero f3.
    pub f3: Option<f64>,
    /// The transition's pole pair f4 and its Q4.
    pub f4: f64,
    /// Q4.
    pub q4: f64,
    /// The upward step (f5, Q5, f6, Q6), if the weighting has one.
    pub step: Option<(f64, f64, f64, f64)>,
}

/// One analog section: (numerator, denominator) coefficients of s², s, 1.
type Section = ([f64; 3], [f64; 3]);
/// Most sections of a weighting (band limits, transition, step).
const MAX_SECTIONS: usize = 4;
/// Most states of a weighting's cascade.
const MAX_STATES: usize = 2 * MAX_SECTIONS;

impl Weighting {
    /// Every weighting, in `WEIGHTING_NAMES`' order.
    pub const ALL: [Weighting; 4] = [Weighting::Wk, Weighting::Wd, Weighting::Wf, Weighting::None];

    /// The JS name ("Wk", "Wd", "Wf", "none").
    pub fn name(self) -> &'static str {
        WEIGHTING_NAMES[self as usize]
    }

    /// The weighting of a JS name.
    pub fn from_name(name: &str) -> Option<Weighting> {
        WEIGHTING_NAMES.iter().position(|n| *n == name).map(|k| Weighting::ALL[k])
    }

    /// ISO 8041-1:2017 Table 3 (the same Wk as ISO 2631-1:1997 Table A.2); `None` for no weighting.
    pub fn parameters(self) -> Option<WeightingParameters> {
        match self {
            Weighting::Wk => Some(WeightingParameters { f1: 0.4, f2: 100.0, f3: Some(12.5), f4: 12.5, q4: 0.63, step: Some((2.37, 0.91, 3.35, 0.91)) }),
            Weighting::Wd => Some(WeightingParameters { f1: 0.4, f2: 100.0, f3: Some(2.0), f4: 2.0, q4: 0.63, step: None }),
            Weighting::Wf => Some(WeightingParameters { f1: 0.08, f2: 0.63, f3: None, f4: 0.25, q4: 0.86, step: Some((0.0625, 0.80, 0.10, 0.80)) }),
            Weighting::None => None,
        }
    }

    /// The frequency at which ISO 8041-1 states each weighting's reference factor, Hz: 100 rad/s
    /// (15.915 Hz) for the whole-body weightings, 2.5 rad/s (0.3979 Hz) for Wf.
    pub fn reference_frequency_hz(self) -> f64 {
        match self {
            Weighting::Wf => 2.5 / (2.0 * PI),
            _ => 100.0 / (2.0 * PI),
        }
    }

    /// The weighting's analog sections, band limits first.
    fn sections(self) -> &'static [Section] {
        static ALL: std::sync::OnceLock<[([Section; MAX_SECTIONS], usize); 4]> = std::sync::OnceLock::new();
        let (sections, count) = &ALL.get_or_init(|| Weighting::ALL.map(build_sections))[self as usize];
        &sections[..*count]
    }

    /// W(i2πf) of the analog weighting.
    pub fn response(self, f: f64) -> Complex<f64> {
        let s = Complex::new(0.0, 2.0 * PI * f);
        let poly = |c: &[f64; 3]| s * s * c[0] + s * c[1] + c[2];
        self.sections().iter().map(|(b, a)| poly(b) / poly(a)).product()
    }

    /// |W(f)| of the analog weighting.
    pub fn magnitude(self, f: f64) -> f64 {
        self.gain_squared(f).sqrt()
    }

    /// |W(f)|² of the analog weighting, in real arithmetic: at s = iω a section's numerator is
    /// (b2 − b0ω²) + i·b1ω, and likewise its denominator (the spectral ride measures' hot loop).
    pub fn gain_squared(self, f: f64) -> f64 {
        let w = 2.0 * PI * f;
        let w2 = w * w;
        let square = |c: &[f64; 3]| (c[2] - c[0] * w2) * (c[2] - c[0] * w2) + c[1] * c[1] * w2;
        self.sections().iter().map(|(b, a)| square(b) / square(a)).product()
    }
}

/// The sections of a weighting from its parameters (ISO 8041-1 annex A's formulas).
fn build_sections(weighting: Weighting) -> ([Section; MAX_SECTIONS], usize) {
    let mut out = [([0.0; 3], [0.0; 3]); MAX_SECTIONS];
    let Some(p) = weighting.parameters() else { return (out, 0) };
    let w = |f: f64| 2.0 * PI * f;
    let (w1, w2, w4) = (w(p.f1), w(p.f2), w(p.f4));
    let q = FRAC_1_SQRT_2;
    // High-pass band limit: s² / (s² + ω1 s/Q1 + ω1²).
    out[0] = ([1.0, 0.0, 0.0], [1.0, w1 / q, w1 * w1]);
    // Low-pass band limit: ω2² / (s² + ω2 s/Q2 + ω2²).
    out[1] = ([0.0, 0.0, w2 * w2], [1.0, w2 / q, w2 * w2]);
    // Acceleration–velocity transition: (1 + s/ω3) / (1 + s/(Q4ω4) + s²/ω4²); f3 = ∞ drops s/ω3.
    let zero = p.f3.map_or(0.0, |f3| 1.0 / w(f3));
    out[2] = ([0.0, zero, 1.0], [1.0 / (w4 * w4), 1.0 / (p.q4 * w4), 1.0]);
    let mut count = 3;
    if let Some((f5, q5, f6, q6)) = p.step {
        let (w5, w6) = (w(f5), w(f6));
        // Upward step: (s² + ω5 s/Q5 + ω5²) / (s² + ω6 s/Q6 + ω6²).
        out[3] = ([1.0, w5 / q5, w5 * w5], [1.0, w6 / q6, w6 * w6]);
        count = 4;
    }
    (out, count)
}

/// The cascade of sections as one state-space system (A, B, C, D), each section realised with
/// its states scaled by its own ω0 = √a2 so that every entry is of the order of ω0:
///   x1' = ω0 x2,  x2' = −ω0 x1 − a1 x2 + ω0 u,
///   y = (b2 − b0 a2)/ω0² x1 + (b1 − b0 a1)/ω0 x2 + b0 u   (after dividing by a0).
fn state_space(sections: &[Section]) -> (DMatrix<f64>, Vec<f64>, Vec<f64>, f64) {
    let n = 2 * sections.len();
    let mut a = DMatrix::zeros(n, n);
    let mut b = vec![0.0; n];
    let mut c = vec![0.0; n];
    let mut d = 1.0;
    for (i, (num, den)) in sections.iter().enumerate() {
        let (b0, b1, b2) = (num[0] / den[0], num[1] / den[0], num[2] / den[0]);
        let (a1, a2) = (den[1] / den[0], den[2] / den[0]);
        let w0 = a2.sqrt();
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
        for ck in c.iter_mut().take(j) {
            *ck *= b0;
        }
        c[j] = (b2 - b0 * a2) / (w0 * w0);
        c[j + 1] = (b1 - b0 * a1) / w0;
        d *= b0;
    }
    (a, b, c, d)
}

/// A discontinuity of a signal that is otherwise smooth: at `time` (s) its value jumps by `jump`
/// and its slope by `slope_jump` (per second), as the transient's accelerations do where a road
/// input steps or kinks.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Break {
    /// When, s (from the first sample at t = 0).
    pub time: f64,
    /// The jump in value, a(t⁺) − a(t⁻).
    pub jump: f64,
    /// The jump in slope, a′(t⁺) − a′(t⁻), per second.
    pub slope_jump: f64,
}

/// What the samples of a signal stand for.
#[derive(Debug, Clone, Copy)]
pub enum Hold<'a> {
    /// A record: the signal is the samples' linear interpolation (first-order hold), which the
    /// filter weights exactly. Sample k is at t = k·Δt; before t = 0 the signal is zero.
    Linear,
    /// A signal smooth between the given breaks (in any order; those outside (0, last sample]
    /// are ignored; the samples take the value after a break that falls on one): exact across
    /// each break, fourth order in the step between them.
    Smooth(&'a [Break]),
}

/// The fastest sampling the weighting takes from a record, Hz.
pub const MAX_SAMPLE_RATE_HZ: f64 = 10_000.0;
/// The slowest, Hz: Wk's 12.5 Hz transition then sits at a quarter of the sampling rate.
pub const MIN_SAMPLE_RATE_HZ: f64 = 50.0;

/// The longest step the weighting accepts, s (1/50 Hz).
pub fn longest_step() -> f64 {
    1.0 / MIN_SAMPLE_RATE_HZ
}

/// A weighting discretised for one sampling step: the exact map of its analog cascade over the
/// step for an input linear within it, z₊ = Φz + Γ0·u_k + Γ1·u_{k+1}, with y = C z + D u.
#[derive(Debug, Clone)]
pub struct Filter {
    /// The weighting.
    pub weighting: Weighting,
    /// The step, s.
    pub step: f64,
    states: usize,
    a: DMatrix<f64>,
    b: Vec<f64>,
    phi: [[f64; MAX_STATES]; MAX_STATES],
    gamma0: [f64; MAX_STATES],
    gamma1: [f64; MAX_STATES],
    c: [f64; MAX_STATES],
    d: f64,
}

/// ∫₀^τ e^{Aσ}B dσ and ∫₀^τ e^{Aσ}B(τ − σ) dσ, the state at τ after a unit step and a unit ramp
/// started at 0, from one exponential of [[Aτ, Bτ, 0], [0, 0, 1], [0, 0, 0]] (Van Loan).
fn step_and_ramp(a: &DMatrix<f64>, b: &[f64], tau: f64) -> Result<(Vec<f64>, Vec<f64>), ModelError> {
    let n = a.nrows();
    let mut e = DMatrix::zeros(n + 2, n + 2);
    e.view_mut((0, 0), (n, n)).copy_from(&(a * tau));
    for (r, &br) in b.iter().enumerate() {
        e[(r, n)] = br * tau;
    }
    e[(n, n + 1)] = 1.0;
    let x = crate::linalg::expm(&e)?;
    Ok(((0..n).map(|r| x[(r, n)]).collect(), (0..n).map(|r| tau * x[(r, n + 1)]).collect()))
}

impl Filter {
    /// The weighting discretised for a step `step` (s): any step > 0 up to [`longest_step`]; the
    /// callers refuse steps outside their own ranges at their own fields, so this refuses at
    /// `timeStep`.
    pub fn new(weighting: Weighting, step: f64) -> Result<Filter, ModelError> {
        if !(step.is_finite() && step > 0.0 && step <= longest_step()) {
            return Err(ModelError::option("timeStep", step, format!("a step > 0 and ≤ {} s", crate::numfmt::number(longest_step()))).with_range(f64::MIN_POSITIVE, longest_step(), "s"));
        }
        let (a, b, c, d) = state_space(weighting.sections());
        let n = a.nrows();
        let mut filter = Filter { weighting, step, states: n, a, b, phi: [[0.0; MAX_STATES]; MAX_STATES], gamma0: [0.0; MAX_STATES], gamma1: [0.0; MAX_STATES], c: [0.0; MAX_STATES], d };
        if n == 0 {
            return Ok(filter);
        }
        // Van Loan: exp([[A h, B h, 0], [0, 0, 1], [0, 0, 0]]) holds Φ, ∫e^{Aτ}dτ B and the hold term.
        let mut e = DMatrix::zeros(n + 2, n + 2);
        e.view_mut((0, 0), (n, n)).copy_from(&(&filter.a * step));
        for r in 0..n {
            e[(r, n)] = filter.b[r] * step;
        }
        e[(n, n + 1)] = 1.0;
        let x = crate::linalg::expm(&e)?;
        for r in 0..n {
            for k in 0..n {
                filter.phi[r][k] = x[(r, k)];
            }
            filter.gamma1[r] = x[(r, n + 1)];
            filter.gamma0[r] = x[(r, n)] - x[(r, n + 1)];
            filter.c[r] = c[r];
        }
        Ok(filter)
    }

    /// The weighted signal at the sample times, the filter starting from rest (ISO 8041-1: the
    /// signal is zero before its first sample).
    pub fn apply(&self, samples: &[f64], hold: Hold) -> Result<Vec<f64>, ModelError> {
        let len = samples.len();
        let n = self.states;
        if n == 0 {
            return Ok(samples.to_vec());
        }
        let h = self.step;
        let end = len.saturating_sub(1) as f64 * h;
        let mut breaks: Vec<Break> = match hold {
            Hold::Linear => Vec::new(),
            Hold::Smooth(list) => list.iter().copied().filter(|b| b.time > 0.0 && b.time <= end && b.jump.is_finite() && b.slope_jump.is_finite()).collect(),
        };
        breaks.sort_by(|x, y| x.time.total_cmp(&y.time));
        // Each break sits in the step (t_k, t_{k+1}] with t = k·h as the samples are; within it
        // the signal is the hold of the samples plus r(t) − (its hold), r(t) = J + S·(t − b) after
        // b: a term that lives in that one step (beyond it r is linear, which the hold carries).
        let located: Vec<(usize, f64, Break)> = breaks
            .iter()
            .map(|b| {
                let mut k = ((b.time / h).ceil() as usize).saturating_sub(1).min(len.saturating_sub(2));
                while k + 1 < len - 1 && ((k + 1) as f64) * h < b.time {
                    k += 1;
                }
                while k > 0 && (k as f64) * h >= b.time {
                    k -= 1;
                }
                (k, (k + 1) as f64 * h - b.time, *b)
            })
            .collect();
        // The samples the hold runs through: as they are for a record; for a smooth signal less
        // a twelfth of the second difference of its smooth part p = a − Σr (the breaks' r are
        // linear away from their step, so only the two samples beside each break change), one-
        // sided at the ends (p is smooth after t = 0, where the filter starts from rest).
        let mut held = samples.to_vec();
        if matches!(hold, Hold::Smooth(_)) && len >= 3 {
            let mut second: Vec<f64> = (0..len).map(|k| if k == 0 || k == len - 1 { 0.0 } else { samples[k - 1] - 2.0 * samples[k] + samples[k + 1] }).collect();
            for &(k, tau, b) in &located {
                let after = b.jump + b.slope_jump * tau;
                if k >= 1 {
                    second[k] -= after;
                }
                if k + 1 < len - 1 {
                    second[k + 1] -= -after + b.slope_jump * h;
                }
            }
            second[0] = second[1];
            second[len - 1] = second[len - 2];
            for (u, s) in held.iter_mut().zip(&second) {
                *u -= s / 12.0;
            }
        }
        // Each break's term at the end of its step: J·(step − Γ1) + S·(ramp − τΓ1).
        let mut kicks: Vec<(usize, [f64; MAX_STATES])> = Vec::with_capacity(located.len());
        for &(k, tau, b) in &located {
            let mut kick = [0.0; MAX_STATES];
            let (step_response, ramp_response) = if tau > 0.0 { step_and_ramp(&self.a, &self.b, tau)? } else { (vec![0.0; n], vec![0.0; n]) };
            for r in 0..n {
                kick[r] = b.jump * (step_response[r] - self.gamma1[r]) + b.slope_jump * (ramp_response[r] - tau * self.gamma1[r]);
            }
            kicks.push((k, kick));
        }
        let mut kicks = kicks.into_iter().peekable();
        // A cascade is block lower triangular: section i's states depend on sections 0..=i only.
        let reach: [usize; MAX_STATES] = std::array::from_fn(|r| (2 * (r / 2 + 1)).min(n));
        let (p, g0, g1, c, d) = (&self.phi, &self.gamma0, &self.gamma1, &self.c, self.d);
        let mut state = [0.0; MAX_STATES];
        let mut out = Vec::with_capacity(len);
        for k in 0..len {
            out.push((0..n).map(|r| c[r] * state[r]).sum::<f64>() + d * samples[k]);
            if k + 1 < len {
                let (u, next) = (held[k], held[k + 1]);
                let mut z: [f64; MAX_STATES] = std::array::from_fn(|r| if r < n { (0..reach[r]).map(|j| p[r][j] * state[j]).sum::<f64>() + g0[r] * u + g1[r] * next } else { 0.0 });
                while let Some((_, kick)) = kicks.next_if(|(at, _)| *at == k) {
                    for r in 0..n {
                        z[r] += kick[r];
                    }
                }
                state = z;
            }
        }
        if out.iter().any(|v| !v.is_finite()) {
            return Err(ModelError::numerical("frequency weighting", "the weighted signal overflowed"));
        }
        Ok(out)
    }
}

/// The largest |v|.
pub fn peak(v: &[f64]) -> f64 {
    // Comparisons, not f64::max: in wasm that is a call to fmax for every sample.
    v.iter().fold(0.0, |m, x| if x.abs() > m { x.abs() } else { m })
}

/// The root mean square, scaled by the peak so that squares of large values cannot overflow.
pub fn rms(v: &[f64]) -> f64 {
    let top = peak(v);
    if v.is_empty() || top == 0.0 || !top.is_finite() {
        return if v.is_empty() { 0.0 } else { top };
    }
    top * (v.iter().map(|x| (x / top) * (x / top)).sum::<f64>() / v.len() as f64).sqrt()
}

/// The vibration dose value (Σ a⁴ Δt)^¼ (ISO 2631-1, 6.3.2), scaled by the peak so that fourth
/// powers cannot overflow (a⁴ does above 1e77 m/s²).
pub fn vibration_dose_value(a: &[f64], dt: f64) -> f64 {
    let top = peak(a);
    if top == 0.0 || !top.is_finite() {
        return top;
    }
    top * (a.iter().map(|x| (x / top).powi(4)).sum::<f64>() * dt).powf(0.25)
}

/// The running RMS of ISO 2631-1, 6.3.1, with linear integration over τ (s): at each sample the
/// RMS over the τ before it, the signal zero before its start (the filter is at rest there); τ is
/// taken as the nearest whole number of samples.
pub fn running_rms(a: &[f64], dt: f64, tau: f64) -> Vec<f64> {
    let window = ((tau / dt).round() as usize).max(1);
    let top = peak(a);
    if top == 0.0 || !top.is_finite() {
        return vec![0.0; a.len()];
    }
    // Sums of squares by prefix sums, in units of the peak.
    let mut prefix = Vec::with_capacity(a.len() + 1);
    prefix.push(0.0);
    let mut total = 0.0;
    for x in a {
        total += (x / top) * (x / top);
        prefix.push(total);
    }
    (0..a.len()).map(|k| top * ((prefix[k + 1] - prefix[(k + 1).saturating_sub(window)]).max(0.0) / window as f64).sqrt()).collect()
}

/// The running RMS's time constant for the MTVV, s (ISO 2631-1, 6.3.1: τ = 1 s).
pub const RUNNING_RMS_SECONDS: f64 = 1.0;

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

#[cfg(test)]
mod tests {
    #[test]
    fn comfort_bands_follow_annex_c() {
        assert_eq!(comfort_band(0.2), "not uncomfortable");
        assert_eq!(comfort_band(0.55), "a little uncomfortable to fairly uncomfortable");
        assert_eq!(comfort_band(3.0), "extremely uncomfortable");
    }

    use super::*;

    /// The standard's numbers, read from the independent reference `tests/reference/weighting.py`.
    fn reference(key: &str) -> Vec<Vec<f64>> {
        let text = include_str!("../tests/reference/weighting.txt");
        let prefix = format!("{key} ");
        text.lines().filter_map(|l| l.strip_prefix(prefix.as_str())).map(|rest| rest.split(' ').map(|v| v.parse().unwrap_or_else(|_| panic!("{key}: {v}"))).collect()).collect()
    }

    #[test]
    fn every_weighting_is_within_iso_8041_tolerances_at_each_third_octave() {
        // The reference writes the standard's exact |W| (its formulas, evaluated by SciPy's
        // freqs on the product polynomial) at every one-third-octave frequency 10^(n/10) Hz of
        // Annex B's tables. Tolerances used (ISO 8041-1, 5.6.3, for whole-body weightings): ±1 dB
        // (+12.2 %/−10.9 %) from 10^−0.2 to 10^1.8 Hz, ±2 dB (+25.9 %/−20.6 %) beyond within the
        // tables; Wf, whose nominal range is a decade lower, the same bands shifted down a decade.
        // Ours is the same formula, so it must in fact agree to rounding: 1e-9 is asserted too.
        let mut checked = 0;
        for weighting in [Weighting::Wk, Weighting::Wd, Weighting::Wf] {
            let shift = if weighting == Weighting::Wf { -1.0 } else { 0.0 };
            for row in reference(&format!("table {}", weighting.name())) {
                let (band, expected) = (row[0], row[1]);
                let f = 10f64.powf(band / 10.0);
                let ours = weighting.magnitude(f);
                let exponent = f.log10() - shift;
                let (up, down) = if (-0.2 - 1e-9..=1.8 + 1e-9).contains(&exponent) { (1.122, 0.891) } else { (1.259, 0.794) };
                assert!(ours <= up * expected && ours >= down * expected, "{} at {f} Hz: {ours} vs the standard's {expected}", weighting.name());
                assert!((ours / expected - 1.0).abs() < 1e-9, "{} at {f} Hz: {ours} vs {expected}", weighting.name());
                checked += 1;
            }
        }
        assert!(checked > 90, "{checked} points");
    }

    #[test]
    fn reference_factors_are_the_standards() {
        // ISO 8041-1 Table 3: Wk 0.7718 and Wd 0.1261 at 15.915 Hz (100 rad/s), Wf 0.3888 at
        // 0.3979 Hz (2.5 rad/s), to the four figures printed.
        for (w, expected) in [(Weighting::Wk, 0.7718), (Weighting::Wd, 0.1261), (Weighting::Wf, 0.3888)] {
            let ours = w.magnitude(w.reference_frequency_hz());
            assert!((ours - expected).abs() < 0.5e-4, "{}: {ours} vs {expected}", w.name());
        }
        assert_eq!(Weighting::None.magnitude(3.0), 1.0);
        // ISO 2631-1:1997 Table 3 (×1000) as a second source: 1 Hz 482, 8 Hz 1036, 16 Hz 768.
        for (f, table) in [(1.0, 0.482), (8.0, 1.036), (16.0, 0.768)] {
            assert!((Weighting::Wk.magnitude(f) / table - 1.0).abs() < 0.002, "Wk({f})");
        }
    }

    #[test]
    fn the_sampled_filter_meets_the_tolerances_with_sines_at_each_third_octave() {
        // An instrument's test with sinusoidal signals (ISO 8041-1, 13.x): the filter's steady
        // response to a sampled sine at each third-octave frequency up to 0.18 of the sampling
        // rate, from the amplitude over whole periods after the start has died away, within the
        // tolerances above, at the slowest and a usual rate. The samples stand for their linear
        // interpolation, whose sinc²(f/fs) is −3.2 % at a tenth of the rate and reaches the −1 dB
        // tolerance at 0.18 of it: a record conforms up to 0.18·fs (18 Hz at 100 Hz sampling).
        for rate in [50.0, 1000.0] {
            let h = 1.0 / rate;
            for weighting in [Weighting::Wk, Weighting::Wd] {
                let filter = Filter::new(weighting, h).unwrap();
                for band in -2..=22 {
                    let f = 10f64.powf(band as f64 / 10.0);
                    if f > 0.18 * rate {
                        continue;
                    }
                    let periods = (f * 20.0).ceil().max(4.0);
                    let settle = (30.0 * rate) as usize;
                    let n = settle + (periods / f * rate).round() as usize;
                    let x: Vec<f64> = (0..n).map(|k| (2.0 * PI * f * k as f64 * h).sin()).collect();
                    let y = filter.apply(&x, Hold::Linear).unwrap();
                    let amplitude = rms(&y[settle..]) * 2f64.sqrt();
                    let expected = weighting.magnitude(f);
                    let exponent = f.log10();
                    let (up, down) = if (-0.2..=1.8).contains(&exponent) { (1.122, 0.891) } else { (1.259, 0.794) };
                    assert!(amplitude <= up * expected && amplitude >= down * expected, "{} at {f} Hz, {rate} Hz sampling: {amplitude} vs {expected}", weighting.name());
                }
            }
        }
    }

    #[test]
    fn a_record_is_weighted_as_its_linear_interpolation_exactly() {
        // Expected values from outside: the reference's analytic piecewise solution (partial
        // fractions of the weighting, each pole's response to a piecewise-linear input) for the
        // linear interpolation of a stepped record's samples, at three rates.
        for row in reference("stepped-record-spec") {
            let (rate, weighting) = (row[0], Weighting::ALL[row[1] as usize]);
            let samples = stepped_record(rate);
            let y = Filter::new(weighting, 1.0 / rate).unwrap().apply(&samples, Hold::Linear).unwrap();
            let expected = &reference(&format!("stepped-record {} {}", rate, weighting.name()))[0];
            let top = peak(expected);
            let worst = y.iter().zip(expected).map(|(a, b)| (a - b).abs()).fold(0.0, f64::max) / top;
            eprintln!("record as its linear interpolation, {} at {rate} Hz: worst error {worst:.2e} of the peak", weighting.name());
            assert!(worst < 1e-9, "{} at {rate} Hz: {worst:e}", weighting.name());
        }
    }

    /// The stepped record both sides sample: steps at off-grid times (0.2345 s: +1, 0.61 s: −2.5,
    /// 1.0071 s: +1.5) on a 2 Hz sine of 0.3, over 3 s; the sample on a step's time takes the
    /// value after it.
    pub(crate) fn stepped_signal(t: f64) -> f64 {
        let steps = [(0.2345, 1.0), (0.61, -2.5), (1.0071, 1.5)];
        0.3 * (2.0 * PI * 2.0 * t).sin() + steps.iter().filter(|(at, _)| t >= *at).map(|s| s.1).sum::<f64>()
    }

    pub(crate) fn stepped_record(rate: f64) -> Vec<f64> {
        (0..(3.0 * rate).round() as usize + 1).map(|k| stepped_signal(k as f64 / rate)).collect()
    }

    #[test]
    fn a_stepped_signal_is_weighted_as_the_analog_one() {
        // The criterion: the weighted series equals the analog weighting of the signal itself
        // (the sine with its vertical steps) to ≤ 1e-3 of its peak. The steps are handed over as
        // breaks; the reference integrates the analog filter across them in closed form and the
        // sine by the partial fractions' exact response to it.
        for row in reference("stepped-record-spec") {
            let (rate, weighting) = (row[0], Weighting::ALL[row[1] as usize]);
            let breaks = [Break { time: 0.2345, jump: 1.0, slope_jump: 0.0 }, Break { time: 0.61, jump: -2.5, slope_jump: 0.0 }, Break { time: 1.0071, jump: 1.5, slope_jump: 0.0 }];
            let y = Filter::new(weighting, 1.0 / rate).unwrap().apply(&stepped_record(rate), Hold::Smooth(&breaks)).unwrap();
            let expected = &reference(&format!("stepped-analog {} {}", rate, weighting.name()))[0];
            let top = peak(expected);
            let worst = y.iter().zip(expected).map(|(a, b)| (a - b).abs()).fold(0.0, f64::max) / top;
            // The same record taken as its linear interpolation (no breaks): the steps become
            // ramps over a step, which the weighting sees.
            let plain = Filter::new(weighting, 1.0 / rate).unwrap().apply(&stepped_record(rate), Hold::Linear).unwrap();
            let plain_worst = plain.iter().zip(expected).map(|(a, b)| (a - b).abs()).fold(0.0, f64::max) / top;
            eprintln!("stepped signal, {} at {rate} Hz: worst error {worst:.2e} of the peak with its breaks, {plain_worst:.2e} as a plain record", weighting.name());
            assert!(worst <= 1e-3, "{} at {rate} Hz: {worst:e}", weighting.name());
        }
    }

    #[test]
    fn a_saw_tooth_is_weighted_as_the_analog_one() {
        // ISO 8041-1's test signal (100 rad/s, 1 m/s² zero to peak, vertical falls) in bursts of
        // 4 cycles, weighted with its falls and its bursts' kinks as breaks, against the
        // reference's analytic solution; ≤ 1e-3 of the peak.
        for row in reference("sawtooth-analog-spec") {
            let (rate, cycles) = (row[0], row[1] as usize);
            let (samples, breaks) = saw_tooth_bursts(rate, cycles, 20.0);
            let y = Filter::new(Weighting::Wk, 1.0 / rate).unwrap().apply(&samples, Hold::Smooth(&breaks)).unwrap();
            let expected = &reference(&format!("sawtooth-analog {rate} {cycles}"))[0];
            let top = peak(expected);
            let worst = y.iter().zip(expected).map(|(a, b)| (a - b).abs()).fold(0.0, f64::max) / top;
            let plain = Filter::new(Weighting::Wk, 1.0 / rate).unwrap().apply(&samples, Hold::Linear).unwrap();
            let plain_worst = plain.iter().zip(expected).map(|(a, b)| (a - b).abs()).fold(0.0, f64::max) / top;
            eprintln!("saw-tooth, {cycles} cycles at {rate} Hz: worst error {worst:.2e} of the peak with its breaks, {plain_worst:.2e} as a plain record");
            assert!(worst <= 1e-3, "{rate} Hz: {worst:e}");
        }
    }

    /// ISO 8041-1's saw-tooth of 100 rad/s, 1 m/s² zero to peak: each cycle rises from an upward
    /// zero crossing to +1, falls vertically to −1 and rises back to 0. `cycles` cycles from 1 s
    /// and every 10 s (0 cycles: continuous from 1 s) over `duration` s; the samples and breaks.
    pub(crate) fn saw_tooth_bursts(rate: f64, cycles: usize, duration: f64) -> (Vec<f64>, Vec<Break>) {
        let period = 2.0 * PI / 100.0;
        let slope = 2.0 / period;
        let starts: Vec<f64> = if cycles == 0 { vec![1.0] } else { (0..).map(|k| 1.0 + 10.0 * k as f64).take_while(|&s| s < duration).collect() };
        let length = |start: f64| if cycles == 0 { f64::INFINITY } else { (cycles as f64 * period).min(duration - start) };
        let value = |t: f64| -> f64 {
            for &s in &starts {
                if t >= s && t < s + length(s) {
                    let phase = ((t - s) / period).fract();
                    return if phase < 0.5 { slope * phase * period } else { slope * (phase - 1.0) * period };
                }
            }
            0.0
        };
        let n = (duration * rate).round() as usize;
        let samples = (0..n).map(|k| value(k as f64 / rate)).collect();
        let mut breaks = Vec::new();
        for &s in &starts {
            let end = s + length(s);
            breaks.push(Break { time: s, jump: 0.0, slope_jump: slope });
            let mut fall = s + 0.5 * period;
            while fall < end.min(duration) {
                breaks.push(Break { time: fall, jump: -2.0, slope_jump: 0.0 });
                fall += period;
            }
            if end < duration {
                breaks.push(Break { time: end, jump: 0.0, slope_jump: -slope });
            }
        }
        (samples, breaks)
    }

    #[test]
    fn saw_tooth_bursts_give_the_standards_rms_vdv_and_mtvv() {
        // ISO 8041-1's saw-tooth burst test for Wk (60 s, bursts from 1 s every 10 s, the filter
        // from rest), at 1 kHz. Expected values: the standard's for 1 cycle (RMS 0.0299, VDV
        // 0.323, MTVV 0.0944) and the continuous signal (0.362, 1.15, 0.364), tolerance 10 %
        // (VDV 12 %); for 2, 4, 8 and 16 cycles, which DOMAIN.md does not list, the reference's
        // analog simulation (its closed-form weighting of the exact saw-tooth, measures from
        // its output sampled at 10 kHz), within 1 %.
        let standard = [(1usize, 0.0299, 0.323, 0.0944), (0, 0.362, 1.15, 0.364)];
        for row in reference("burst") {
            let cycles = row[0] as usize;
            let (reference_rms, reference_vdv, reference_mtvv) = (row[1], row[2], row[3]);
            let rate = 1000.0;
            let (samples, breaks) = saw_tooth_bursts(rate, cycles, 60.0);
            let y = Filter::new(Weighting::Wk, 1.0 / rate).unwrap().apply(&samples, Hold::Smooth(&breaks)).unwrap();
            let (r, v, m) = (rms(&y), vibration_dose_value(&y, 1.0 / rate), peak(&running_rms(&y, 1.0 / rate, RUNNING_RMS_SECONDS)));
            let name = if cycles == 0 { "continuous".to_string() } else { format!("{cycles} cycles") };
            match standard.iter().find(|s| s.0 == cycles) {
                Some(&(_, sr, sv, sm)) => {
                    eprintln!("burst {name}: RMS {r:.4} (ISO {sr}), VDV {v:.4} (ISO {sv}), MTVV {m:.4} (ISO {sm})");
                    assert!((r / sr - 1.0).abs() <= 0.10 && (v / sv - 1.0).abs() <= 0.12 && (m / sm - 1.0).abs() <= 0.10, "{name}: {r} {v} {m}");
                }
                None => eprintln!("burst {name}: RMS {r:.4} (reference {reference_rms:.4}), VDV {v:.4} ({reference_vdv:.4}), MTVV {m:.4} ({reference_mtvv:.4})"),
            }
            for (ours, theirs, what) in [(r, reference_rms, "RMS"), (v, reference_vdv, "VDV"), (m, reference_mtvv, "MTVV")] {
                assert!((ours / theirs - 1.0).abs() < 0.01, "{name} {what}: {ours} vs the reference's {theirs}");
            }
        }
    }

    #[test]
    fn running_rms_and_vdv_follow_their_closed_forms() {
        // A constant a over T: RMS a, VDV a·T^¼; the running RMS rises as a·√(t/τ) until τ.
        let a = vec![2.0; 3000];
        let running = running_rms(&a, 1e-3, 1.0);
        assert!((running[499] - 2.0 * 0.5f64.sqrt()).abs() < 1e-12);
        assert!((running[2999] - 2.0).abs() < 1e-12);
        assert!((vibration_dose_value(&a, 1e-3) - 2.0 * 3f64.powf(0.25)).abs() < 1e-12);
        let huge = vec![1e100; 1000];
        assert!((rms(&huge) / 1e100 - 1.0).abs() < 1e-12 && (vibration_dose_value(&huge, 1e-3) / 1e100 - 1.0).abs() < 1e-12);
        assert!((running_rms(&huge, 1e-3, 1.0)[999] / 1e100 - 1.0).abs() < 1e-12);
    }

    #[test]
    fn steps_are_refused_outside_the_range() {
        assert!(Filter::new(Weighting::Wk, 0.02).is_ok());
        assert_eq!(Filter::new(Weighting::Wk, 0.02 * (1.0 + 1e-12)).unwrap_err().field(), Some("timeStep"));
        assert!(Filter::new(Weighting::Wk, 0.0).is_err() && Filter::new(Weighting::Wk, f64::NAN).is_err());
        // No weighting passes the samples through.
        let x = [1.0, -2.0, 3.0];
        assert_eq!(Filter::new(Weighting::None, 1e-3).unwrap().apply(&x, Hold::Linear).unwrap(), x.to_vec());
    }
}
