//! A recorded ride: its evaluation to ISO 2631-1 with an ISO 8041-1 weighting (the weighted
//! series, RMS, running RMS and MTVV, VDV, crest factor, comfort band, PSD and one-third-octave
//! bands), and what the record says beside the model: the body's bounce frequency and damping
//! ratio from its PSD's peak, and the ISO 8608 road class that explains it at a speed.

use crate::analysis::spectral::{self, Band, RoadSpectrum, TrackModel, BODY_ACCELERATION};
use crate::error::ModelError;
use crate::weighting::{self, comfort_band, peak, rms, running_rms, vibration_dose_value, Filter, Hold, Weighting, RUNNING_RMS_SECONDS};
use crate::model::assembly::System;
use crate::spectrum::welch;
use crate::numfmt;

/// Most samples of one record (an hour at 500 Hz, 200 s at 10 kHz).
pub const MAX_RECORD_SAMPLES: usize = 2_000_000;
/// The shortest record, s: the running RMS and the MTVV integrate over 1 s.
pub const MIN_RECORD_SECONDS: f64 = 1.0;

/// The sampling step of a record from `timeStep` (s) or `sampleRateHz`, exactly one of them,
/// within 50 Hz to 10 kHz; a refusal names the field given.
pub fn record_step(time_step: Option<f64>, sample_rate_hz: Option<f64>) -> Result<f64, ModelError> {
    let (low, high) = (weighting::MIN_SAMPLE_RATE_HZ, weighting::MAX_SAMPLE_RATE_HZ);
    match (time_step, sample_rate_hz) {
        (Some(_), Some(rate)) => Err(ModelError::option("sampleRateHz", rate, "timeStep or sampleRateHz, not both")),
        (None, None) => Err(ModelError::option("sampleRateHz", "missing", format!("a sampling rate from {} to {} Hz (or timeStep, s)", numfmt::number(low), numfmt::number(high)))),
        (None, Some(rate)) if (low..=high).contains(&rate) => Ok(1.0 / rate),
        (None, Some(rate)) => Err(ModelError::option("sampleRateHz", rate, format!("a sampling rate from {} to {} Hz", numfmt::number(low), numfmt::number(high)))),
        (Some(step), None) if step * high >= 1.0 - 1e-12 && step * low <= 1.0 + 1e-12 => Ok(step),
        (Some(step), None) => Err(ModelError::option("timeStep", step, format!("a step from {} to {} s (a sampling from {} to {} Hz)", numfmt::number(1.0 / high), numfmt::number(1.0 / low), numfmt::number(low), numfmt::number(high)))),
    }
}

/// Checks a record's samples: each finite (refused at `samples[i]`), at most
/// [`MAX_RECORD_SAMPLES`], at least 1 s long (N samples last N·Δt).
pub fn check_record(samples: &[f64], step: f64) -> Result<(), ModelError> {
    if let Some(i) = samples.iter().position(|v| !v.is_finite()) {
        return Err(ModelError::option(format!("samples[{i}]"), samples[i], "a finite acceleration, m/s²"));
    }
    if samples.len() > MAX_RECORD_SAMPLES {
        return Err(ModelError::option("samples", format!("{} samples", samples.len()), format!("at most {MAX_RECORD_SAMPLES} samples")));
    }
    let needed = (MIN_RECORD_SECONDS / step - 1e-9).ceil() as usize;
    if samples.len() < needed {
        return Err(ModelError::option("samples", format!("{} samples ({} s)", samples.len(), numfmt::number(samples.len() as f64 * step)), format!("a record of at least {} s: {needed} samples at this rate", numfmt::number(MIN_RECORD_SECONDS))));
    }
    Ok(())
}

/// The Welch segment for a record of `n` samples: the largest power of two not above n/4, so
/// that at least seven half-overlapping segments are averaged, and at most 2¹⁶.
pub fn psd_segment(n: usize) -> usize {
    crate::spectrum::segment_length((n / 4).clamp(2, 1 << 16), n)
}

/// One one-third-octave band of a weighted signal.
#[derive(Debug, Clone, PartialEq)]
pub struct ThirdOctave {
    /// The band's nominal centre (IEC 61260: 1, 1.25, 1.6, 2, 2.5, 3.15, 4, 5, 6.3, 8 × 10ⁿ), Hz.
    pub centre_hz: f64,
    /// Its exact edges 10^(k/10 ∓ 1/20), Hz.
    pub low_hz: f64,
    /// The upper edge, Hz.
    pub high_hz: f64,
    /// The RMS within it, from the PSD, m/s².
    pub rms: f64,
}

/// The nominal centres of one decade, IEC 61260-1's preferred numbers.
const NOMINAL: [f64; 10] = [1.0, 1.25, 1.6, 2.0, 2.5, 3.15, 4.0, 5.0, 6.3, 8.0];

/// The RMS in each one-third-octave band from band `first` (10^(first/10) Hz) up to the last
/// whose upper edge lies below `nyquist`, from a one-sided PSD on a uniform grid (each value
/// standing for the bin Δf wide around its frequency, so that the bands' mean squares add up to
/// the PSD's).
pub fn third_octaves(frequency: &[f64], psd: &[f64], first: i32, nyquist: f64) -> Vec<ThirdOctave> {
    if frequency.len() < 2 || !nyquist.is_finite() {
        return Vec::new();
    }
    let df = frequency[1] - frequency[0];
    let mut out = Vec::new();
    for k in first.. {
        let centre = 10f64.powf(k as f64 / 10.0);
        let (low, high) = (centre * 10f64.powf(-0.05), centre * 10f64.powf(0.05));
        if high > nyquist {
            break;
        }
        let square: f64 = frequency
            .iter()
            .zip(psd)
            .map(|(&f, &p)| {
                let (a, b) = ((f - 0.5 * df).max(0.0), f + 0.5 * df);
                p * (b.min(high) - a.max(low)).max(0.0)
            })
            .sum();
        let decade = k.div_euclid(10);
        let nominal = NOMINAL[k.rem_euclid(10) as usize] * 10f64.powi(decade);
        out.push(ThirdOctave { centre_hz: nominal, low_hz: low, high_hz: high, rms: square.max(0.0).sqrt() });
    }
    out
}

/// A record evaluated to ISO 2631-1.
#[derive(Debug, Clone, PartialEq)]
pub struct VibrationEvaluation {
    /// The weighting applied.
    pub weighting: Weighting,
    /// The sampling rate, Hz.
    pub sample_rate_hz: f64,
    /// The record's length N·Δt, s.
    pub duration: f64,
    /// The weighted acceleration at the samples, m/s².
    pub weighted: Vec<f64>,
    /// Its RMS over the record, a_w (ISO 2631-1, 6.1), m/s².
    pub rms: f64,
    /// The running RMS with 1 s linear integration (ISO 2631-1, 6.3.1), m/s².
    pub running_rms: Vec<f64>,
    /// The maximum transient vibration value, the largest running RMS (6.3.1), m/s².
    pub mtvv: f64,
    /// The vibration dose value (6.3.2), m/s^1.75.
    pub vdv: f64,
    /// The largest |weighted acceleration|, m/s².
    pub peak: f64,
    /// Peak ÷ RMS (ISO 2631-1, 6.2.1); `None` for a record that is zero throughout.
    pub crest_factor: Option<f64>,
    /// ISO 2631-1 annex C's comfort band(s) of the RMS, for Wk only.
    pub comfort: Option<String>,
    /// The PSDs' frequencies, Hz.
    pub frequency_hz: Vec<f64>,
    /// Welch's PSD of the weighted signal, (m/s²)²/Hz.
    pub psd: Vec<f64>,
    /// Welch's PSD of the record as given, (m/s²)²/Hz.
    pub record_psd: Vec<f64>,
    /// The Welch segment, samples.
    pub segment: usize,
    /// The weighted signal's one-third-octave bands.
    pub third_octave: Vec<ThirdOctave>,
}

/// Evaluates a record sampled every `step` seconds (validated by [`record_step`]): the samples
/// stand for their linear interpolation, zero before the first (the weighting starts from rest).
pub fn evaluate_vibration(samples: &[f64], step: f64, weighting: Weighting) -> Result<VibrationEvaluation, ModelError> {
    check_record(samples, step)?;
    let weighted = Filter::new(weighting, step)?.apply(samples, Hold::Linear)?;
    let running = running_rms(&weighted, step, RUNNING_RMS_SECONDS);
    let (a_w, top) = (rms(&weighted), peak(&weighted));
    let segment = psd_segment(samples.len());
    let (frequency_hz, psd) = welch(&weighted, step, segment);
    let (_, record_psd) = welch(samples, step, segment);
    // Wf (motion sickness) matters from 0.1 Hz, the whole-body weightings from 0.5 Hz.
    let first = if weighting == Weighting::Wf { -10 } else { -3 };
    let third_octave = third_octaves(&frequency_hz, &psd, first, 0.5 / step);
    Ok(VibrationEvaluation {
        weighting,
        sample_rate_hz: 1.0 / step,
        duration: samples.len() as f64 * step,
        mtvv: peak(&running),
        running_rms: running,
        vdv: vibration_dose_value(&weighted, step),
        peak: top,
        crest_factor: (a_w > 0.0).then(|| top / a_w),
        comfort: (weighting == Weighting::Wk).then(|| comfort_band(a_w)),
        rms: a_w,
        weighted,
        frequency_hz,
        psd,
        record_psd,
        segment,
        third_octave,
    })
}

/// A number with its standard uncertainty.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Estimate {
    /// The value.
    pub value: f64,
    /// Its standard uncertainty (one standard deviation).
    pub uncertainty: f64,
}

/// The body's bounce read from a record's PSD.
#[derive(Debug, Clone, PartialEq)]
pub struct BounceEstimate {
    /// The undamped natural frequency of the fitted mode, Hz.
    pub frequency_hz: Estimate,
    /// Its damping ratio ζ.
    pub damping_ratio: Estimate,
    /// The PSD's peak, Hz.
    pub peak_hz: f64,
    /// The half-power points around it, Hz (the fit's start: ζ ≈ Δf/2f).
    pub half_power_hz: (f64, f64),
    /// The bins fitted, Hz.
    pub fit_band_hz: (f64, f64),
    /// The model's bounce mode: its id, natural frequency (Hz) and damping ratio.
    pub model: (String, f64, f64),
}

/// The road that explains a record at a speed.
#[derive(Debug, Clone, PartialEq)]
pub struct RoadEstimate {
    /// Gd(n0), m³ (ISO 8608, n0 = 0.1 cycles/m), least squares against the model.
    pub gd0: Estimate,
    /// The ISO 8608 class whose bounds (a factor 2 about its geometric mean) hold it.
    pub road_class: char,
    /// The classes Gd(n0) ± 2σ reaches, lowest and highest.
    pub class_range: (char, char),
    /// The band compared, Hz.
    pub band: Band,
    /// The speed, m/s.
    pub speed: f64,
}

/// What a record says beside the model.
#[derive(Debug, Clone, PartialEq)]
pub struct RideEstimate {
    /// The body's bounce.
    pub bounce: BounceEstimate,
    /// The road.
    pub road: RoadEstimate,
    /// The PSDs' frequencies, Hz.
    pub frequency_hz: Vec<f64>,
    /// Welch's PSD of the record, (m/s²)²/Hz.
    pub psd: Vec<f64>,
    /// The model's body-acceleration PSD on the estimated road, (m/s²)²/Hz (0 outside the band).
    pub model_psd: Vec<f64>,
}

/// The options of [`estimate_ride`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct EstimateOptions {
    /// The record's sampling step, s.
    pub step: f64,
    /// The car's speed, m/s.
    pub speed: f64,
    /// The band of the road fit, Hz (default 0.5–20 Hz, at most 0.4 of the sampling rate).
    pub band: Option<Band>,
    /// How the left and right tracks relate (independent by default).
    pub tracks: TrackModel,
}

/// Where the body's bounce peak is looked for, Hz: road vehicles bounce at 0.8–2.5 Hz
/// (Gillespie, *Fundamentals of Vehicle Dynamics*, ch. 5), with room either side.
const BOUNCE_SEARCH_HZ: (f64, f64) = (0.5, 4.0);

/// ln of one mode's body-acceleration PSD shape on a road of waviness 2: the road's velocity PSD
/// is then flat, the body's velocity follows the base-excitation transmissibility
/// |T|² = (1 + (2ζr)²)/((1 − r²)² + (2ζr)²), r = f/fₙ, and its acceleration f²·|T|².
fn single_mode(f: f64, natural: f64, zeta: f64) -> f64 {
    let r = f / natural;
    let two_zeta_r = 2.0 * zeta * r;
    (f * f * (1.0 + two_zeta_r * two_zeta_r) / ((1.0 - r * r).powi(2) + two_zeta_r * two_zeta_r)).ln()
}

/// The bounce from the PSD's peak in [`BOUNCE_SEARCH_HZ`]: the half-power points give the start,
/// then a least-squares fit of ln PSD to ln(A·f²|T|²) over the bins around the peak down to a
/// quarter of it (Levenberg–Marquardt in ln A, fₙ, ζ), with the standard errors of the fit
/// from its residual scatter (statistical only: the single-mode form's own bias for a car whose
/// pitch and wheel modes lie near is not in them).
fn fit_bounce(frequency: &[f64], psd: &[f64]) -> Result<PeakFit, ModelError> {
    let refuse = |why: &str| ModelError::option("samples", why.to_string(), format!("a record whose PSD shows the body's bounce as a peak between {} and {} Hz", BOUNCE_SEARCH_HZ.0, BOUNCE_SEARCH_HZ.1));
    let inside: Vec<usize> = (0..frequency.len()).filter(|&k| frequency[k] >= BOUNCE_SEARCH_HZ.0 && frequency[k] <= BOUNCE_SEARCH_HZ.1 && psd[k] > 0.0).collect();
    if inside.len() < 3 {
        return Err(refuse("too few PSD bins there (a record too short for that resolution)"));
    }
    let top = inside.iter().copied().fold(inside[0], |b, k| if psd[k] > psd[b] { k } else { b });
    if top == inside[0] || top == inside[inside.len() - 1] {
        return Err(refuse("a PSD that rises to the end of that range, with no peak inside"));
    }
    let crossing = |range: &mut dyn Iterator<Item = usize>, level: f64| -> Option<f64> {
        let mut previous = top;
        for k in range {
            if psd[k] < level {
                let (f0, f1, p0, p1) = (frequency[previous], frequency[k], psd[previous], psd[k]);
                return Some(f0 + (f1 - f0) * (p0 - level) / (p0 - p1));
            }
            previous = k;
        }
        None
    };
    let half = 0.5 * psd[top];
    let low = crossing(&mut (0..top).rev(), half).unwrap_or(frequency[0]);
    let high = crossing(&mut (top + 1..frequency.len()), half).unwrap_or(frequency[frequency.len() - 1]);
    // The bins fitted: contiguous about the peak while above a quarter of it, two at least on
    // each side.
    let quarter = 0.25 * psd[top];
    let mut first = top;
    while first > 1 && (psd[first - 1] >= quarter || top - first < 2) && psd[first - 1] > 0.0 {
        first -= 1;
    }
    let mut last = top;
    while last + 1 < frequency.len() && (psd[last + 1] >= quarter || last - top < 2) && psd[last + 1] > 0.0 {
        last += 1;
    }
    let bins: Vec<usize> = (first..=last).collect();
    if bins.len() < 5 {
        return Err(refuse("too few PSD bins about the peak to fit"));
    }
    let data: Vec<f64> = bins.iter().map(|&k| psd[k].ln()).collect();
    let residuals = |natural: f64, zeta: f64| -> (f64, Vec<f64>) {
        // ln A by least squares for given fₙ, ζ: the mean difference.
        let shape: Vec<f64> = bins.iter().map(|&k| single_mode(frequency[k], natural, zeta)).collect();
        let ln_a = data.iter().zip(&shape).map(|(d, s)| d - s).sum::<f64>() / bins.len() as f64;
        (ln_a, data.iter().zip(&shape).map(|(d, s)| d - ln_a - s).collect())
    };
    let sse = |r: &[f64]| r.iter().map(|v| v * v).sum::<f64>();
    let (mut natural, mut zeta) = (frequency[top], ((high - low) / (2.0 * frequency[top])).clamp(0.02, 1.0));
    let mut lambda = 1e-3;
    let mut current = sse(&residuals(natural, zeta).1);
    // Levenberg–Marquardt over (fₙ, ζ) with ln A eliminated; a step that leaves fₙ > 0 and
    // 0.005 < ζ < 2 and lowers the sum of squares is taken.
    for _ in 0..200 {
        let (jacobian, r) = jacobian(&bins, frequency, &data, natural, zeta);
        let jt_j = jacobian.transpose() * &jacobian;
        let jt_r = jacobian.transpose() * nalgebra::DVector::from_vec(r);
        let mut improved = false;
        for _ in 0..20 {
            let mut damped = jt_j;
            for i in 0..3 {
                damped[(i, i)] *= 1.0 + lambda;
            }
            let Some(step) = damped.lu().solve(&jt_r) else { break };
            let (n1, z1) = (natural + step[1], zeta + step[2]);
            if n1 > 0.0 && z1 > 0.005 && z1 < 2.0 {
                let trial = sse(&residuals(n1, z1).1);
                if trial < current {
                    let converged = (current - trial) <= 1e-12 * current.max(1e-300);
                    natural = n1;
                    zeta = z1;
                    current = trial;
                    lambda = (lambda / 3.0).max(1e-12);
                    improved = !converged;
                    break;
                }
            }
            lambda *= 4.0;
        }
        if !improved {
            break;
        }
    }
    let (jacobian, r) = jacobian(&bins, frequency, &data, natural, zeta);
    let dof = (bins.len() - 3) as f64;
    let variance = sse(&r) / dof;
    let covariance = (jacobian.transpose() * &jacobian).try_inverse().ok_or_else(|| refuse("a peak whose shape fixes no frequency and damping"))? * variance;
    Ok(PeakFit {
        natural: Estimate { value: natural, uncertainty: covariance[(1, 1)].max(0.0).sqrt() },
        zeta: Estimate { value: zeta, uncertainty: covariance[(2, 2)].max(0.0).sqrt() },
        peak_hz: frequency[top],
        half_power_hz: (low, high),
        fit_band_hz: (frequency[first], frequency[last]),
    })
}

/// One mode fitted at a PSD's peak.
struct PeakFit {
    natural: Estimate,
    zeta: Estimate,
    peak_hz: f64,
    half_power_hz: (f64, f64),
    fit_band_hz: (f64, f64),
}

/// The Jacobian of the single-mode model (ln A, fₙ, ζ) on the bins, by central differences,
/// and the residuals at (fₙ, ζ) with ln A at its least-squares value.
fn jacobian(bins: &[usize], frequency: &[f64], data: &[f64], natural: f64, zeta: f64) -> (nalgebra::OMatrix<f64, nalgebra::Dyn, nalgebra::U3>, Vec<f64>) {
    let shape = |n: f64, z: f64| -> Vec<f64> { bins.iter().map(|&k| single_mode(frequency[k], n, z)).collect() };
    let base = shape(natural, zeta);
    let ln_a = data.iter().zip(&base).map(|(d, s)| d - s).sum::<f64>() / bins.len() as f64;
    let (hn, hz) = (1e-6 * natural, 1e-6 * zeta.max(1e-3));
    let (n_plus, n_minus) = (shape(natural + hn, zeta), shape(natural - hn, zeta));
    let (z_plus, z_minus) = (shape(natural, zeta + hz), shape(natural, zeta - hz));
    let j = nalgebra::OMatrix::<f64, nalgebra::Dyn, nalgebra::U3>::from_fn(bins.len(), |k, c| match c {
        0 => 1.0,
        1 => (n_plus[k] - n_minus[k]) / (2.0 * hn),
        _ => (z_plus[k] - z_minus[k]) / (2.0 * hz),
    });
    let r = data.iter().zip(&base).map(|(d, s)| d - ln_a - s).collect();
    (j, r)
}

/// The ISO 8608 class letter of a Gd(n0) (m³): the class whose geometric mean 16·4^k × 10⁻⁶ m³
/// lies within a factor 2 of it (A below 32e-6, H from 131 072e-6).
pub fn road_class_of(gd0: f64) -> char {
    let k = ((gd0 / 16e-6).log(4.0) + 0.5).floor().clamp(0.0, 7.0) as u8;
    (b'A' + k) as char
}

/// The Welch bins' effective count per bin for a Hann window: its equivalent noise bandwidth of
/// 1.5 bins means neighbouring bins share data (Harris, Proc. IEEE 66 (1978), Table 1).
const HANN_NOISE_BANDWIDTH: f64 = 1.5;

/// Reads a record against the model: its bounce from the PSD's peak, and the road Gd(n0) that
/// makes the model's body-acceleration PSD (ẍ3 at G3) best explain it at the speed. The model's
/// PSD is linear in Gd(n0), S(f) = Gd(n0)·P(f), so with each bin's relative scatter the same (a
/// Welch estimate's is), weighted least squares gives Gd(n0) = mean of S/P over the band, with
/// the standard uncertainty sd(S/P)/√(m/1.5) over its m bins.
pub fn estimate_ride(system: &System, samples: &[f64], options: &EstimateOptions) -> Result<RideEstimate, ModelError> {
    let step = options.step;
    check_record(samples, step)?;
    let probe = RoadSpectrum { gd0: 1.0, waviness: 2.0, speed: options.speed, tracks: options.tracks };
    probe.validate()?;
    let nyquist = 0.5 / step;
    let band = match options.band {
        Some(b) => {
            if !(b.low.is_finite() && b.high.is_finite() && b.low > 0.0 && b.low < b.high && b.high <= nyquist) {
                return Err(ModelError::option("bandHz", format!("[{}, {}]", numfmt::number(b.low), numfmt::number(b.high)), format!("[low, high] with 0 < low < high ≤ {} Hz (half the sampling rate)", numfmt::number(nyquist))));
            }
            b
        }
        None => Band { low: 0.5, high: 20.0f64.min(0.4 / step) },
    };
    let segment = psd_segment(samples.len());
    let (frequency_hz, psd) = welch(samples, step, segment);
    let fit = fit_bounce(&frequency_hz, &psd)?;
    let bins: Vec<usize> = (1..frequency_hz.len()).filter(|&k| frequency_hz[k] >= band.low && frequency_hz[k] <= band.high).collect();
    if bins.len() < 3 {
        return Err(ModelError::option("bandHz", format!("[{}, {}]", numfmt::number(band.low), numfmt::number(band.high)), format!("a band holding at least 3 of the PSD's bins, {} Hz apart", numfmt::number(frequency_hz[1]))));
    }
    let grid: Vec<f64> = bins.iter().map(|&k| frequency_hz[k]).collect();
    let unit = spectral::output_psd(system, &probe, BODY_ACCELERATION, &grid)?;
    let ratios: Vec<f64> = bins.iter().zip(&unit).filter(|(_, p)| **p > 0.0 && p.is_finite()).map(|(&k, p)| psd[k] / p).collect();
    if ratios.len() < 3 {
        return Err(ModelError::numerical("road estimate", "the model's body acceleration vanishes over the band"));
    }
    let m = ratios.len() as f64;
    let gd0 = ratios.iter().sum::<f64>() / m;
    let spread = (ratios.iter().map(|r| (r - gd0) * (r - gd0)).sum::<f64>() / (m - 1.0)).sqrt();
    let gd0 = Estimate { value: gd0, uncertainty: spread / (m / HANN_NOISE_BANDWIDTH).sqrt() };
    let mut model_psd = vec![0.0; frequency_hz.len()];
    for (&k, p) in bins.iter().zip(&unit) {
        model_psd[k] = gd0.value * p;
    }
    let table = crate::analysis::modal::identity::mode_table(system)?;
    let bounce_mode = table.modes.iter().fold(&table.modes[0], |best, m| if m.energy_share[2] > best.energy_share[2] { m } else { best });
    let model_zeta = bounce_mode.damped.as_ref().map_or(bounce_mode.modal_damping_ratio, |d| d.damping_ratio);
    Ok(RideEstimate {
        bounce: BounceEstimate {
            frequency_hz: fit.natural,
            damping_ratio: fit.zeta,
            peak_hz: fit.peak_hz,
            half_power_hz: fit.half_power_hz,
            fit_band_hz: fit.fit_band_hz,
            model: (bounce_mode.id.clone(), bounce_mode.mode.frequency_hz, model_zeta),
        },
        road: RoadEstimate {
            gd0,
            road_class: road_class_of(gd0.value),
            class_range: (road_class_of((gd0.value - 2.0 * gd0.uncertainty).max(0.0)), road_class_of(gd0.value + 2.0 * gd0.uncertainty)),
            band,
            speed: options.speed,
        },
        frequency_hz,
        psd,
        model_psd,
    })
}

/// Adds white noise of the given RMS to a record, from a seeded generator (Box–Muller on
/// SplitMix64): a sensor's noise on a generated record.
pub fn with_noise(samples: &[f64], rms_noise: f64, seed: u64) -> Vec<f64> {
    let mut rng = crate::inputs::road::SplitMix64::new(seed);
    samples
        .iter()
        .map(|&a| {
            let (u1, u2) = (1.0 - rng.next_f64(), rng.next_f64());
            a + rms_noise * (-2.0 * u1.ln()).sqrt() * (2.0 * std::f64::consts::PI * u2).cos()
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::analysis::transient::{Method, TransientOptions};
    use crate::model::MAX_DOF;

    /// The body acceleration of the paper's car on a generated ISO 8608 road at a speed, 60 s
    /// integrated at 2 ms and taken at 100 Hz, with sensor noise of 0.02 m/s² RMS.
    fn generated_record(class: &str, speed: f64, seed: f64) -> Vec<f64> {
        let system = System::new(&crate::Parameters::default()).unwrap();
        let wheels = crate::inputs::road_events::iso8608(class, speed, seed, crate::inputs::road::TrackModel::Independent, system.params.L1 + system.params.L2, 2.0 * system.params.B).unwrap();
        let options = TransientOptions { duration: 60.0, time_step: 2e-3, method: Method::Exact, wheels, initial_displacement: [0.0; MAX_DOF], initial_velocity: [0.0; MAX_DOF] };
        let t = crate::analysis::transient::integrate(&system, &options).unwrap();
        let taken: Vec<f64> = t.body_acceleration.iter().step_by(5).take(6000).copied().collect();
        with_noise(&taken, 0.02, seed as u64 + 11)
    }

    #[test]
    fn the_road_class_of_a_generated_road_is_recovered_within_one_class() {
        // The crate's own ISO 8608 roads (two independent tracks) under the paper's car, its
        // body acceleration plus noise: the class read back is the one generated, within one.
        let system = System::new(&crate::Parameters::default()).unwrap();
        for (class, speed, seed) in [("B", 20.0, 1.0), ("C", 20.0, 2.0), ("D", 15.0, 3.0), ("C", 30.0, 4.0)] {
            let record = generated_record(class, speed, seed);
            let estimate = estimate_ride(&system, &record, &EstimateOptions { step: 0.01, speed, band: None, tracks: TrackModel::Independent }).unwrap();
            let truth = crate::inputs::road::class_gd0(class.chars().next().unwrap()).unwrap();
            let r = &estimate.road;
            eprintln!(
                "class {class} at {speed} m/s: Gd(n0) = {:.3e} ± {:.1e} m³ (generated {truth:.3e}), class {} ({}–{}); bounce {:.3} ± {:.3} Hz, ζ = {:.3} ± {:.3} (model {} {:.3} Hz, ζ = {:.3})",
                r.gd0.value, r.gd0.uncertainty, r.road_class, r.class_range.0, r.class_range.1,
                estimate.bounce.frequency_hz.value, estimate.bounce.frequency_hz.uncertainty, estimate.bounce.damping_ratio.value, estimate.bounce.damping_ratio.uncertainty,
                estimate.bounce.model.0, estimate.bounce.model.1, estimate.bounce.model.2
            );
            let letter = class.chars().next().unwrap();
            assert!((r.road_class as i32 - letter as i32).abs() <= 1, "class {class}: read {}", r.road_class);
            // The bounce read model-free from the peak lies near the model's bounce mode: within
            // 6 % in frequency and 0.1 in ζ here (the single-mode form's bias for this car, whose
            // pitch mode at 3.9 Hz and wheelbase filter shape the peak, exceeds the fit's own
            // statistical uncertainty).
            let b = &estimate.bounce;
            assert!((b.frequency_hz.value / b.model.1 - 1.0).abs() < 0.06 && (b.damping_ratio.value - b.model.2).abs() < 0.1, "{b:?}");
            // The estimate lies within three of its standard uncertainties and 30 % of the truth.
            assert!((r.gd0.value - truth).abs() <= 3.0 * r.gd0.uncertainty + 0.05 * truth, "{} ± {} vs {truth}", r.gd0.value, r.gd0.uncertainty);
        }
    }

    /// The shipped sample record's header line, which says how it was made.
    const SAMPLE_HEADER: &str = "# Sample ride made by the fullcar crate's model (cargo test --lib write_sample_ride -- --ignored): the body's vertical acceleration at G3 of the paper's car (default parameters) on an ISO 8608 class C road (Gd(n0) = 256e-6 m^3, two independent tracks, seed 1) at 20 m/s (72 km/h), integrated exactly at 2 ms and taken at 100 Hz for 60 s, plus white noise of 0.02 m/s^2 RMS";

    #[test]
    #[ignore = "writes www/data/sample-ride.csv"]
    fn write_sample_ride() {
        let record = generated_record("C", 20.0, 1.0);
        let mut text = format!("{SAMPLE_HEADER}\ntime_s,acceleration_m_s2\n");
        for (k, a) in record.iter().enumerate() {
            text.push_str(&format!("{:.2},{:.4}\n", k as f64 * 0.01, a));
        }
        let path = concat!(env!("CARGO_MANIFEST_DIR"), "/www/data/sample-ride.csv");
        std::fs::create_dir_all(std::path::Path::new(path).parent().unwrap()).unwrap();
        std::fs::write(path, &text).unwrap();
        assert!(text.len() <= 100 * 1024, "{} bytes", text.len());
    }

    #[test]
    fn the_shipped_sample_record_reads_as_the_road_it_was_made_on() {
        // www/data/sample-ride.csv (made by write_sample_ride, above): its evaluation, and its
        // road read back as class C within one class.
        let text = include_str!("../../www/data/sample-ride.csv");
        assert!(text.starts_with(SAMPLE_HEADER) && text.len() <= 100 * 1024);
        let samples: Vec<f64> = text.lines().skip(2).map(|l| l.split(',').nth(1).unwrap().parse().unwrap()).collect();
        assert_eq!(samples.len(), 6000);
        let e = evaluate_vibration(&samples, 0.01, Weighting::Wk).unwrap();
        let system = System::new(&crate::Parameters::default()).unwrap();
        let r = estimate_ride(&system, &samples, &EstimateOptions { step: 0.01, speed: 20.0, band: None, tracks: TrackModel::Independent }).unwrap();
        eprintln!(
            "sample ride: a_w = {:.4} m/s², VDV = {:.4} m/s^1.75, MTVV = {:.4} m/s², crest factor {:.2}, peak {:.4}, comfort \"{}\"; bounce {:.3} ± {:.3} Hz, ζ = {:.3} ± {:.3} (model {:.3} Hz, ζ = {:.3}); Gd(n0) = {:.3e} ± {:.1e} m³, class {} ({}–{})",
            e.rms, e.vdv, e.mtvv, e.crest_factor.unwrap(), e.peak, e.comfort.as_deref().unwrap(),
            r.bounce.frequency_hz.value, r.bounce.frequency_hz.uncertainty, r.bounce.damping_ratio.value, r.bounce.damping_ratio.uncertainty, r.bounce.model.1, r.bounce.model.2,
            r.road.gd0.value, r.road.gd0.uncertainty, r.road.road_class, r.road.class_range.0, r.road.class_range.1
        );
        assert!((r.road.road_class as i32 - 'C' as i32).abs() <= 1);
        // Against the spectral ride measures of the same car on the same class and speed: the
        // record's a_w lies within 10 % (one 60 s record's scatter, its band, its noise).
        let spectral = spectral::ride_rms(&system, &RoadSpectrum { gd0: 256e-6, waviness: 2.0, speed: 20.0, tracks: TrackModel::Independent }, Band::default()).unwrap();
        let expected = spectral.rms[spectral::WEIGHTED_BODY_ACCELERATION];
        assert!((e.rms / expected - 1.0).abs() < 0.1, "a_w {} vs the spectrum's {expected}", e.rms);
    }

    #[test]
    fn the_bounce_of_a_single_mode_is_recovered() {
        // Closed form: samples of a PSD exactly A·f²|T|² (fₙ = 1.3 Hz, ζ = 0.25) with the scatter
        // of a Welch estimate are fitted back to within their uncertainty.
        let frequency: Vec<f64> = (0..200).map(|k| k as f64 * 0.05).collect();
        let mut rng = crate::inputs::road::SplitMix64::new(5);
        let psd: Vec<f64> = frequency.iter().map(|&f| if f == 0.0 { 0.0 } else { 0.1 * single_mode(f, 1.3, 0.25).exp() * (1.0 + 0.2 * (rng.next_f64() - 0.5)) }).collect();
        let PeakFit { natural, zeta, .. } = fit_bounce(&frequency, &psd).unwrap();
        assert!((natural.value - 1.3).abs() < 3.0 * natural.uncertainty + 1e-3, "{natural:?}");
        assert!((zeta.value - 0.25).abs() < 3.0 * zeta.uncertainty + 1e-3, "{zeta:?}");
        assert!(natural.uncertainty < 0.05 && zeta.uncertainty < 0.05);
    }

    #[test]
    fn classes_have_their_iso_8608_bounds() {
        // ISO 8608: geometric means 16·4^k × 1e-6 m³, bounds a factor 2 either side.
        assert_eq!(road_class_of(16e-6), 'A');
        assert_eq!(road_class_of(31.9e-6), 'A');
        assert_eq!(road_class_of(32.1e-6), 'B');
        assert_eq!(road_class_of(256e-6), 'C');
        assert_eq!(road_class_of(1e-9), 'A');
        assert_eq!(road_class_of(1.0), 'H');
    }

    #[test]
    fn a_record_is_evaluated_and_its_bands_add_up() {
        // A 2 Hz sine of amplitude 1 m/s² for 60 s at 200 Hz, unweighted: RMS 1/√2, peak 1,
        // crest factor √2, VDV (∫sin⁴)^¼ = (3T/8)^¼, the MTVV 1/√2; the third octave holding
        // 2 Hz carries its power, and the bands' mean squares add up to the PSD's.
        let rate = 200.0;
        let x: Vec<f64> = (0..12_000).map(|k| (2.0 * std::f64::consts::PI * 2.0 * k as f64 / rate).sin()).collect();
        let e = evaluate_vibration(&x, 1.0 / rate, Weighting::None).unwrap();
        assert!((e.rms - 0.5f64.sqrt()).abs() < 1e-9 && (e.peak - 1.0).abs() < 1e-9);
        assert!((e.crest_factor.unwrap() - 2f64.sqrt()).abs() < 1e-8);
        assert!((e.vdv / (3.0 * 60.0 / 8.0f64).powf(0.25) - 1.0).abs() < 1e-6);
        assert!((e.mtvv - 0.5f64.sqrt()).abs() < 1e-6);
        assert_eq!(e.comfort, None);
        let band = e.third_octave.iter().find(|b| b.centre_hz == 2.0).unwrap();
        assert!((band.rms / 0.5f64.sqrt() - 1.0).abs() < 0.01, "{band:?}");
        assert_eq!(e.third_octave.first().unwrap().centre_hz, 0.5);
        assert!(e.third_octave.last().unwrap().high_hz <= 100.0);
        let total: f64 = e.third_octave.iter().map(|b| b.rms * b.rms).sum();
        assert!((total / 0.5 - 1.0).abs() < 0.01, "{total}");
        // Wk: its comfort band; Wf starts at 0.1 Hz.
        let wk = evaluate_vibration(&x, 1.0 / rate, Weighting::Wk).unwrap();
        assert_eq!(wk.comfort.as_deref(), Some(comfort_band(wk.rms).as_str()));
        assert!((wk.rms / (Weighting::Wk.magnitude(2.0) * 0.5f64.sqrt()) - 1.0).abs() < 0.01, "{}", wk.rms);
        assert_eq!(evaluate_vibration(&x, 1.0 / rate, Weighting::Wf).unwrap().third_octave[0].centre_hz, 0.1);
    }

    #[test]
    fn refusals_name_their_field() {
        assert_eq!(record_step(None, Some(49.0)).unwrap_err().field(), Some("sampleRateHz"));
        assert_eq!(record_step(None, Some(10_001.0)).unwrap_err().field(), Some("sampleRateHz"));
        assert_eq!(record_step(Some(0.03), None).unwrap_err().field(), Some("timeStep"));
        assert_eq!(record_step(Some(1e-5), None).unwrap_err().field(), Some("timeStep"));
        assert_eq!(record_step(None, None).unwrap_err().field(), Some("sampleRateHz"));
        assert_eq!(record_step(Some(0.01), Some(100.0)).unwrap_err().field(), Some("sampleRateHz"));
        assert!((record_step(Some(0.02), None).unwrap() - 0.02).abs() < 1e-15 && (record_step(None, Some(1e4)).unwrap() - 1e-4).abs() < 1e-18);
        let mut x = vec![0.1; 100];
        assert!(evaluate_vibration(&x, 0.01, Weighting::Wk).is_ok());
        assert_eq!(evaluate_vibration(&x[..99], 0.01, Weighting::Wk).unwrap_err().field(), Some("samples"));
        x[42] = f64::NAN;
        assert_eq!(evaluate_vibration(&x, 0.01, Weighting::Wk).unwrap_err().field(), Some("samples[42]"));
        x[42] = f64::INFINITY;
        assert_eq!(evaluate_vibration(&x, 0.01, Weighting::Wk).unwrap_err().field(), Some("samples[42]"));
        let system = System::new(&crate::Parameters::default()).unwrap();
        let record = generated_record("C", 20.0, 2.0);
        let bad_band = EstimateOptions { step: 0.01, speed: 20.0, band: Some(Band { low: 1.0, high: 60.0 }), tracks: TrackModel::Independent };
        assert_eq!(estimate_ride(&system, &record, &bad_band).unwrap_err().field(), Some("bandHz"));
        let bad_speed = EstimateOptions { speed: -1.0, band: None, ..bad_band };
        assert_eq!(estimate_ride(&system, &record, &bad_speed).unwrap_err().field(), Some("speedMps"));
    }
}
