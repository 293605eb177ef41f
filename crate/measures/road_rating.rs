//! Ratings of a road profile, one or two tracks: the displacement PSD Gd(n) of each track
//! (Welch's method on a uniform resample), the ISO 8608 line Gd(n0)·(n/n0)^−w fitted to it with the
//! class it falls in, the International Roughness Index of each track (ASTM E1926; Sayers,
//! Gillespie and Paterson, World Bank Technical Paper 46, 1986) and the two tracks'
//! magnitude-squared coherence.

use crate::error::ModelError;
use crate::inputs::profile::{self, MeasuredProfile};
use crate::inputs::road::{class_gd0, BAND, N0};
use crate::spectrum;
use nalgebra::{DMatrix, DVector};

/// The golden quarter car per unit sprung mass (ASTM E1926; World Bank TP 46): tyre k1/ms, s⁻².
pub const GOLDEN_K1: f64 = 653.0;
/// Suspension spring k2/ms, s⁻².
pub const GOLDEN_K2: f64 = 63.3;
/// Suspension damper c/ms, s⁻¹.
pub const GOLDEN_C: f64 = 6.0;
/// Unsprung to sprung mass mu/ms.
pub const GOLDEN_MU: f64 = 0.15;
/// The golden car's speed, 80 km/h, m/s.
pub const IRI_SPEED: f64 = 80.0 / 3.6;
/// The base of the moving average that stands for the tyre's envelope, m.
pub const IRI_BASE: f64 = 0.25;
/// The stretch over which the golden car's initial state is found, m.
pub const IRI_LEAD_IN: f64 = 11.0;

/// One track's ratings.
#[derive(Debug, Clone, PartialEq)]
pub struct TrackRating {
    /// One-sided displacement PSD Gd(n) on the analysis' wavenumbers, m³.
    pub psd: Vec<f64>,
    /// The fitted ISO 8608 Gd(n0), m³ (None when fewer than three bands are covered).
    pub gd0: Option<f64>,
    /// The fitted waviness w.
    pub waviness: Option<f64>,
    /// The ISO 8608 class the fitted Gd(n0) falls in, "A".."H".
    pub road_class: Option<char>,
    /// IRI, m/km (None for a profile shorter than 11 m).
    pub iri: Option<f64>,
}

/// The ratings of a one- or two-track profile.
#[derive(Debug, Clone, PartialEq)]
pub struct RoadAnalysis {
    /// Wavenumbers of the PSD, from the first bin above 0 to the Nyquist wavenumber, cycles/m.
    pub wavenumber: Vec<f64>,
    /// The spacing of the uniform samples analysed, m.
    pub spacing: f64,
    /// The Welch segment's length, m.
    pub segment_length: f64,
    /// The wavenumber range the ISO 8608 fit covered, cycles/m (None without a fit).
    pub fit_range: Option<(f64, f64)>,
    /// The left track.
    pub left: TrackRating,
    /// The right track, if given.
    pub right: Option<TrackRating>,
    /// The magnitude-squared coherence of the two tracks on `wavenumber`, if both are given.
    pub coherence: Option<Vec<f64>>,
}

/// The profile on a uniform grid: the given elevations when the distances are uniform within
/// 1e-6 of their mean spacing, else the linear interpolant at that spacing (as many points).
/// Returns (spacing, elevations per track).
pub fn uniform(distance: &[f64], tracks: &[&[f64]]) -> (f64, Vec<Vec<f64>>) {
    let n = distance.len();
    let spacing = (distance[n - 1] - distance[0]) / (n - 1) as f64;
    let regular = distance.iter().enumerate().all(|(i, &d)| (d - (distance[0] + spacing * i as f64)).abs() <= 1e-6 * spacing);
    let series = tracks
        .iter()
        .map(|z| if regular { z.to_vec() } else { MeasuredProfile::new(distance, z).heights(0.0, spacing, n) })
        .collect();
    (spacing, series)
}

/// The Welch segment for a record of `samples`: the largest power of two at most a quarter of it,
/// so that at least seven half-overlapping segments are averaged.
pub fn segment_for(samples: usize) -> usize {
    spectrum::segment_length(samples / 4, samples)
}

/// Rates a profile: distances (m, strictly increasing) with the left track's elevations and the
/// right track's if given (m), each checked and refused at its index.
pub fn analyse(distance: &[f64], left: &[f64], right: Option<&[f64]>) -> Result<RoadAnalysis, ModelError> {
    let mut named: Vec<(&str, &[f64])> = vec![("left", left)];
    if let Some(r) = right {
        named.push(("right", r));
    }
    profile::validate("", distance, &named)?;
    let given: Vec<&[f64]> = named.iter().map(|(_, z)| *z).collect();
    let (spacing, tracks) = uniform(distance, &given);
    let segment = segment_for(tracks[0].len());
    let spectra = match tracks.get(1) {
        Some(r) => spectrum::welch_cross(&tracks[0], r, spacing, segment),
        None => {
            let (frequency, pxx) = spectrum::welch(&tracks[0], spacing, segment);
            spectrum::CrossSpectrum { frequency, pxx, pyy: Vec::new(), pxy_re: Vec::new(), pxy_im: Vec::new(), segments: 0, segment }
        }
    };
    let skip = |v: &[f64]| v.iter().skip(1).copied().collect::<Vec<f64>>();
    let wavenumber = skip(&spectra.frequency);
    let fit_range = fit_bands(&wavenumber, spacing).map(|bands| (bands[0].1, bands[bands.len() - 1].2));
    let rate = |z: &[f64], psd: Vec<f64>| -> Result<TrackRating, ModelError> {
        let fit = fit_iso8608(&wavenumber, &psd, spacing);
        Ok(TrackRating { gd0: fit.map(|f| f.0), waviness: fit.map(|f| f.1), road_class: fit.map(|f| road_class(f.0)), iri: iri(z, spacing)?, psd })
    };
    let left = rate(&tracks[0], skip(&spectra.pxx))?;
    let (right, coherence) = match tracks.get(1) {
        Some(r) => (Some(rate(r, skip(&spectra.pyy))?), Some(skip(&spectra.coherence()))),
        None => (None, None),
    };
    Ok(RoadAnalysis { wavenumber, spacing, segment_length: segment as f64 * spacing, fit_range, left, right, coherence })
}

/// The ISO 8608 class ("A".."H") of a Gd(n0) in m³: each class spans a factor 2 either side of its
/// geometric mean (A 16e-6 … H 262144e-6), A below 32e-6 and H from 131072e-6 on.
pub fn road_class(gd0: f64) -> char {
    let classes = ['A', 'B', 'C', 'D', 'E', 'F', 'G', 'H'];
    let above = classes[..7].iter().filter(|&&c| gd0 >= 2.0 * class_gd0(c).unwrap_or(f64::INFINITY)).count();
    classes[above]
}

/// The third-octave bands of ISO 8608's fitting range 0.011–2.83 cycles/m (centres 2^(k/3),
/// k = −19…4, tiling 2^−6.5 … 2^1.5) that a Welch estimate with these wavenumbers covers: above
/// 1.5 bins (the lowest bins carry the window's leakage of the removed mean) and below the
/// Nyquist wavenumber, each holding at least one bin. Each band is (centre, low, high); None when
/// fewer than three are covered.
fn fit_bands(wavenumber: &[f64], spacing: f64) -> Option<Vec<(f64, f64, f64)>> {
    let resolution = *wavenumber.first()?;
    let nyquist = 0.5 / spacing;
    let bands: Vec<(f64, f64, f64)> = (-19..=4)
        .map(|k| (k as f64 / 3.0, k as f64 / 3.0 - 1.0 / 6.0, k as f64 / 3.0 + 1.0 / 6.0))
        .map(|(c, l, h)| (2f64.powf(c), 2f64.powf(l), 2f64.powf(h)))
        .filter(|&(_, lo, hi)| lo >= 1.5 * resolution && hi <= nyquist && lo >= BAND.0 * (1.0 - 1e-12) && hi <= BAND.1 * (1.0 + 1e-12))
        .filter(|&(_, lo, hi)| wavenumber.iter().any(|&n| n >= lo && n < hi))
        .collect();
    (bands.len() >= 3).then_some(bands)
}

/// The ISO 8608 line fitted to a PSD: the PSD is averaged over the bins in each covered
/// third-octave band of the fitting range (ISO 8608 presents PSDs so smoothed), and the line
/// Gd(n0)·(n/n0)^−w is the one whose own averages over the same bins match the PSD's in the
/// least-squares sense of their logarithms, each band weighing the same. That is the least-squares
/// fit of ln Gd against ln n, with each band's abscissa where the line takes its band mean, so that
/// an exact ISO line is fitted exactly on any grid. (A fit to the raw bins would weigh the top
/// octave most, where a linear grid puts most of its bins, and take logarithms of single noisy
/// estimates, which biases them.) Returns (Gd(n0) m³, w), or None with fewer than three bands or
/// a band without power.
pub fn fit_iso8608(wavenumber: &[f64], psd: &[f64], spacing: f64) -> Option<(f64, f64)> {
    let bands = fit_bands(wavenumber, spacing)?;
    // Per band: ln(n_i/n0) of its bins, and ln of the PSD's mean over them.
    let mut data: Vec<(Vec<f64>, f64)> = Vec::with_capacity(bands.len());
    for (_, lo, hi) in bands {
        let (mut logs, mut sum) = (Vec::new(), 0.0);
        for (&n, &g) in wavenumber.iter().zip(psd).filter(|(&n, _)| n >= lo && n < hi) {
            logs.push((n / N0).ln());
            sum += g;
        }
        let mean = sum / logs.len() as f64;
        if !(mean > 0.0 && mean.is_finite()) {
            return None;
        }
        data.push((logs, mean.ln()));
    }
    let m = data.len() as f64;
    // The line's band mean, ln mean_i (n_i/n0)^−w, and its derivative in w.
    let model = |w: f64| -> Vec<(f64, f64)> {
        data.iter()
            .map(|(logs, _)| {
                let (mut e, mut eu) = (0.0, 0.0);
                for &u in logs {
                    let x = (-w * u).exp();
                    e += x;
                    eu += x * u;
                }
                ((e / logs.len() as f64).ln(), -eu / e)
            })
            .collect()
    };
    // ln Gd(n0) = mean(y − f) for a given w; Gauss–Newton on w (the problem is nearly linear:
    // a few steps reach rounding).
    let mut w = 2.0;
    for _ in 0..50 {
        let f = model(w);
        let c = data.iter().zip(&f).map(|((_, y), (fb, _))| y - fb).sum::<f64>() / m;
        let mean_slope = f.iter().map(|(_, d)| d).sum::<f64>() / m;
        let (mut num, mut den) = (0.0, 0.0);
        for ((_, y), (fb, d)) in data.iter().zip(&f) {
            let r = y - fb - c;
            num += (d - mean_slope) * r;
            den += (d - mean_slope) * (d - mean_slope);
        }
        let step = num / den;
        if !step.is_finite() {
            return None;
        }
        w += step;
        if step.abs() < 1e-13 {
            break;
        }
    }
    let f = model(w);
    let c = data.iter().zip(&f).map(|((_, y), (fb, _))| y - fb).sum::<f64>() / m;
    (c.is_finite() && w.is_finite()).then(|| (c.exp(), w))
}

/// The golden car's exact discretisation over one sample interval dt = Δ/V with the input's
/// slope held over the interval (ASTM E1926's state-transition matrix S and input vector P):
/// states (z_s, ż_s, z_u, ż_u) of ż = A z + b·y, here of the slope form, where every state is the
/// distance derivative of the elevation form's and the input is the profile's slope.
fn golden_car_step(spacing: f64) -> Result<(DMatrix<f64>, DVector<f64>), ModelError> {
    let (k1, k2, c, mu) = (GOLDEN_K1, GOLDEN_K2, GOLDEN_C, GOLDEN_MU);
    let a = DMatrix::from_row_slice(4, 4, &[0.0, 1.0, 0.0, 0.0, -k2, -c, k2, c, 0.0, 0.0, 0.0, 1.0, k2 / mu, c / mu, -(k1 + k2) / mu, -c / mu]);
    let b = DVector::from_column_slice(&[0.0, 0.0, 0.0, k1 / mu]);
    let dt = spacing / IRI_SPEED;
    let s = crate::analysis::statespace::expm(&(&a * dt))?;
    // P = A⁻¹(S − I)·b: the response over dt to a unit input held constant.
    let rhs = (&s - DMatrix::identity(4, 4)) * b;
    let p = a.lu().solve(&rhs).ok_or_else(|| ModelError::numerical("IRI", "the golden car's state matrix is singular"))?;
    Ok((s, p))
}

/// The rectified slope |z_s' − z_u'| of the golden car after each sample (m/m): the summand of the
/// IRI. The profile (uniform spacing Δ, m) is smoothed by the 250 mm moving average, which the
/// standard applies as slopes over k = max(1, nint(0.25 m/Δ)) samples, (z_(i+k) − z_i)/(k·Δ); the
/// car starts with both masses on the mean slope of the first 11 m and no relative motion. None
/// for a profile shorter than 11 m.
pub fn rectified_slopes(elevation: &[f64], spacing: f64) -> Result<Option<Vec<f64>>, ModelError> {
    let n = elevation.len();
    if !(spacing > 0.0) || n < 2 || (n - 1) as f64 * spacing < IRI_LEAD_IN * (1.0 - 1e-9) {
        return Ok(None);
    }
    let k = ((IRI_BASE / spacing).round() as usize).max(1);
    if k >= n {
        return Ok(None);
    }
    let lead = ((IRI_LEAD_IN / spacing).round() as usize).clamp(1, n - 1);
    let initial = (elevation[lead] - elevation[0]) / (lead as f64 * spacing);
    let (s, p) = golden_car_step(spacing)?;
    let s: [[f64; 4]; 4] = std::array::from_fn(|i| std::array::from_fn(|j| s[(i, j)]));
    let p: [f64; 4] = std::array::from_fn(|i| p[i]);
    let mut z = [initial, 0.0, initial, 0.0];
    let base = k as f64 * spacing;
    let mut out = Vec::with_capacity(n - k);
    for i in 0..n - k {
        let slope = (elevation[i + k] - elevation[i]) / base;
        let next: [f64; 4] = std::array::from_fn(|r| s[r][0] * z[0] + s[r][1] * z[1] + s[r][2] * z[2] + s[r][3] * z[3] + p[r] * slope);
        z = next;
        out.push((z[0] - z[2]).abs());
    }
    Ok(Some(out))
}

/// The International Roughness Index of a profile sampled at a uniform spacing (m): the mean of
/// the golden car's rectified slope over the profile, m/km (ASTM E1926). None under 11 m.
pub fn iri(elevation: &[f64], spacing: f64) -> Result<Option<f64>, ModelError> {
    Ok(rectified_slopes(elevation, spacing)?.map(|r| 1000.0 * r.iter().sum::<f64>() / r.len() as f64))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::inputs::road::{track_seeds, Coherence, RoadProfile};
    use std::f64::consts::PI;

    #[test]
    fn classes_follow_iso_8608s_bounds() {
        for (gd0, class) in [(1e-6, 'A'), (31.9e-6, 'A'), (32e-6, 'B'), (256e-6, 'C'), (511e-6, 'C'), (1024e-6, 'D'), (4096e-6, 'E'), (16384e-6, 'F'), (65536e-6, 'G'), (262144e-6, 'H'), (10.0, 'H')] {
            assert_eq!(road_class(gd0), class, "{gd0}");
        }
    }

    #[test]
    fn an_exact_iso_line_is_fitted_exactly() {
        // A PSD that is the ISO line itself, on a coarse and a fine grid: the fit compares the
        // line's own band means with the PSD's, so it returns Gd(n0) and w to rounding.
        let spacing = 0.05;
        for (gd0, w, bins) in [(256e-6, 2.0, 8192), (64e-6, 2.5, 8192), (1e-3, 1.5, 1024)] {
            let n: Vec<f64> = (1..=bins).map(|k| k as f64 / (2.0 * bins as f64 * spacing)).collect();
            let tolerance = 1e-9;
            let psd: Vec<f64> = n.iter().map(|&x| gd0 * (x / N0).powf(-w)).collect();
            let (g, fitted) = fit_iso8608(&n, &psd, spacing).unwrap();
            assert!((g / gd0 - 1.0).abs() < tolerance && (fitted - w).abs() < tolerance, "{g} {fitted}");
        }
        // Too short a record covers fewer than three bands: no fit.
        assert_eq!(fit_iso8608(&[0.5, 1.0], &[1.0, 1.0], 0.5), None);
    }

    #[test]
    fn a_non_uniform_profile_is_resampled_and_a_uniform_one_kept() {
        let d = [0.0, 0.1, 0.2, 0.3];
        let z = [0.0, 1.0, 2.0, 3.0];
        assert_eq!(uniform(&d, &[&z]).1[0], z.to_vec());
        let (spacing, r) = uniform(&[0.0, 0.05, 0.3, 0.6], &[&[0.0, 0.5, 3.0, 6.0]]);
        assert!((spacing - 0.2).abs() < 1e-15);
        for (a, b) in r[0].iter().zip([0.0, 2.0, 4.0, 6.0]) {
            assert!((a - b).abs() < 1e-12, "{a} vs {b}");
        }
    }

    #[test]
    fn a_level_or_inclined_road_has_no_roughness() {
        // A plane: the car starts on its slope and nothing moves relative to it.
        let z: Vec<f64> = (0..2000).map(|i| 0.01 * i as f64 * 0.05 + 2.0).collect();
        assert!(iri(&z, 0.05).unwrap().unwrap() < 1e-9);
        assert_eq!(iri(&z[..100], 0.05).unwrap(), None, "5 m is less than the 11 m lead-in");
    }

    /// The golden car's relative response (z_s − z_u)/y to an elevation input at ω, from its
    /// equations (per unit sprung mass), solved as a 2×2 complex system.
    fn relative_transfer(omega: f64) -> f64 {
        use nalgebra::Complex;
        let i = Complex::new(0.0, omega);
        let (k1, k2, c, mu) = (GOLDEN_K1, GOLDEN_K2, GOLDEN_C, GOLDEN_MU);
        // [s² + cs + k2, −(cs + k2); −(cs + k2), mu s² + cs + k2 + k1] [zs; zu] = [0; k1 y]
        let (a, b, d) = (i * i + i * c + k2, -(i * c + k2), i * i * mu + i * c + k2 + k1);
        let det = a * d - b * b;
        let zs = -b * k1 / det;
        let zu = a * k1 / det;
        (zs - zu).norm()
    }

    #[test]
    fn iri_of_a_sinusoid_follows_the_golden_cars_frequency_response() {
        // In-crate check (the reference values of tests/reference/road_profile.py are checked in
        // the integration test below): over whole periods after the start-up, the mean rectified
        // slope of A·sin(2πx/L) is (2/π)·|H(ω)|·(2π/L)·A·sinc(0.25/L), ω = 2πV/L.
        let (spacing, wavelength, amplitude): (f64, f64, f64) = (0.0025, 10.0, 0.002);
        let period = (wavelength / spacing).round() as usize;
        let z: Vec<f64> = (0..period * 80).map(|i| amplitude * (2.0 * PI * i as f64 * spacing / wavelength).sin()).collect();
        let r = rectified_slopes(&z, spacing).unwrap().unwrap();
        let tail = &r[r.len() - 40 * period..];
        let measured = tail.iter().sum::<f64>() / tail.len() as f64;
        let u = IRI_BASE / wavelength;
        let expected = 2.0 / PI * relative_transfer(2.0 * PI * IRI_SPEED / wavelength) * 2.0 * PI / wavelength * amplitude * (PI * u).sin() / (PI * u);
        assert!((measured / expected - 1.0).abs() < 1e-6, "{measured} vs {expected}");
    }

    #[test]
    fn analysis_of_a_generated_coherent_road_finds_its_class_and_coherence() {
        let (gd0, spacing, n) = (class_gd0('C').unwrap(), 0.1, 40_001);
        let (right_seed, left_seed) = track_seeds(3);
        let left = RoadProfile::iso8608(gd0, left_seed);
        let right = RoadProfile::coherent_with(&left, &RoadProfile::iso8608(gd0, right_seed), &Coherence::default(), 1.5);
        let d: Vec<f64> = (0..n).map(|i| i as f64 * spacing).collect();
        let (zl, zr) = (left.heights(0.0, spacing, n), right.heights(0.0, spacing, n));
        let a = analyse(&d, &zl, Some(&zr)).unwrap();
        for t in [&a.left, a.right.as_ref().unwrap()] {
            assert_eq!(t.road_class, Some('C'));
            assert!(t.iri.unwrap() > 1.0 && t.iri.unwrap() < 20.0);
        }
        let c = a.coherence.unwrap();
        let at = |n: f64| c[a.wavenumber.iter().position(|&k| k >= n).unwrap()];
        assert!(at(0.02) > 0.5 && at(2.0) < 0.2, "{} {}", at(0.02), at(2.0));
        assert!(analyse(&d, &zl, None).unwrap().coherence.is_none());
        assert_eq!(analyse(&[0.0, 1.0, 1.0], &[0.0; 3], None).unwrap_err().parts().field, "distance[2]");
        assert_eq!(analyse(&[0.0, 1.0, 2.0], &[0.0; 3], Some(&[0.0; 2])).unwrap_err().parts().field, "right[2]");
    }

    /// The reference profiles of `tests/reference/road_profile.py`: (name, spacing, samples).
    fn reference_profiles() -> Vec<(String, f64, Vec<f64>)> {
        let mut out: Vec<(String, f64, Vec<f64>)> = Vec::new();
        for line in REFERENCE.lines() {
            let words: Vec<&str> = line.split_whitespace().collect();
            match words.first() {
                Some(&"profile") => out.push((words[1].to_string(), words[2].parse().unwrap(), Vec::new())),
                Some(&"z") => out.last_mut().unwrap().2.extend(words[1..].iter().map(|v| v.parse::<f64>().unwrap())),
                _ => {}
            }
        }
        out
    }

    const REFERENCE: &str = include_str!("../../tests/reference/road_profile.txt");

    /// The reference lines of one kind, split into words after the kind.
    fn reference(kind: &str) -> Vec<Vec<&'static str>> {
        REFERENCE.lines().filter_map(|l| l.strip_prefix(kind).filter(|rest| rest.starts_with(' '))).map(|rest| rest.split_whitespace().collect()).collect()
    }

    #[test]
    fn iri_of_sinusoids_equals_the_golden_cars_closed_form_from_the_reference() {
        // tests/reference/road_profile.py: (2/π)·|H(ω)|·A·(2π/L)·sinc(0.25/L) from the golden car's
        // own equations, solved in NumPy. The crate's standard simulation, averaged over whole
        // periods once the start-up (≥ 15 s) has died away, 4000 samples to a period.
        let lines = reference("iri_sine");
        assert_eq!(lines.len(), 6);
        for w in lines {
            let [wavelength, amplitude, spacing]: [f64; 3] = std::array::from_fn(|i| w[i].parse().unwrap());
            let (lead, measured): (usize, usize) = (w[3].parse().unwrap(), w[4].parse().unwrap());
            let expected: f64 = w[5].parse().unwrap();
            let period = (wavelength / spacing).round() as usize;
            let k = (IRI_BASE / spacing).round() as usize;
            let z: Vec<f64> = (0..(lead + measured) * period + k).map(|i| amplitude * (2.0 * PI * i as f64 * spacing / wavelength).sin()).collect();
            let r = rectified_slopes(&z, spacing).unwrap().unwrap();
            let window = &r[lead * period..(lead + measured) * period];
            let iri = 1000.0 * window.iter().sum::<f64>() / window.len() as f64;
            eprintln!("L = {wavelength} m: IRI {iri:.9} m/km, closed form {expected:.9}");
            assert!((iri / expected - 1.0).abs() < 1e-6, "L = {wavelength}: {iri} vs {expected}");
        }
    }

    #[test]
    fn iri_of_the_reference_profile_equals_scipys_simulation_of_the_standard() {
        // The same samples (written by the reference), the standard's equations simulated in
        // SciPy (expm, the same smoothing and start): to 1e-9.
        let profiles = reference_profiles();
        assert_eq!(profiles.len(), 2);
        for ((name, spacing, z), w) in profiles.iter().zip(reference("iri_profile")) {
            assert_eq!(w[0], name);
            let expected: f64 = w[1].parse().unwrap();
            let got = iri(z, *spacing).unwrap().unwrap();
            eprintln!("{name}: IRI {got} m/km (SciPy {expected})");
            assert!((got / expected - 1.0).abs() < 1e-9, "{name}: {got} vs {expected}");
            // And through roadAnalysis, whose distances are these samples' own.
            let d: Vec<f64> = (0..z.len()).map(|i| i as f64 * spacing).collect();
            let a = analyse(&d, z, None).unwrap();
            assert!((a.left.iri.unwrap() / expected - 1.0).abs() < 1e-9);
        }
    }

    #[test]
    fn welch_and_coherence_equal_scipys() {
        // scipy.signal.welch and coherence of the reference tracks, nperseg 256.
        let profiles = reference_profiles();
        let (spacing, left, right) = (profiles[0].1, &profiles[0].2, &profiles[1].2);
        let s = spectrum::welch_cross(left, right, spacing, 256);
        let largest = s.pxx.iter().fold(0.0f64, |m, &v| m.max(v));
        for w in reference("welch") {
            let k: usize = w[0].parse().unwrap();
            let (f, p): (f64, f64) = (w[1].parse().unwrap(), w[2].parse().unwrap());
            assert!((s.frequency[k] - f).abs() < 1e-12, "bin {k}");
            assert!((s.pxx[k] - p).abs() <= 1e-9 * p + 1e-12 * largest, "bin {k}: {} vs {p}", s.pxx[k]);
        }
        let c = s.coherence();
        for w in reference("coherence") {
            let k: usize = w[0].parse().unwrap();
            let expected: f64 = w[1].parse().unwrap();
            assert!((c[k] - expected).abs() < 1e-9, "bin {k}: {} vs {expected}", c[k]);
        }
    }

    /// Welch's equivalent degrees of freedom per bin for K Hann segments overlapping by half
    /// (Welch 1967: ν = 2K²/(K + 2(K − 1)ρ²), ρ = 0.167 the window's correlation at half overlap).
    fn welch_dof(segments: usize) -> f64 {
        let k = segments as f64;
        2.0 * k * k / (k + 2.0 * (k - 1.0) * 0.167f64.powi(2))
    }

    /// The number of independent bins in a run of M Hann-windowed bins: neighbours' powers
    /// correlate by (2/3)², second neighbours' by (1/6)² (the window's kernel −¼, ½, −¼).
    fn independent_bins(m: usize) -> f64 {
        let m = m as f64;
        m * m / (m + 2.0 * (m - 1.0).max(0.0) * 4.0 / 9.0 + 2.0 * (m - 2.0).max(0.0) / 36.0)
    }

    #[test]
    fn fitted_lines_of_generated_roads_lie_within_their_statistical_bounds() {
        // The crate's generator, classes A–E, three seeds each, 4 km at 0.05 m. The bound on the
        // fit, derived here, is honest about two sources: (1) Welch's estimate of a Gaussian road:
        // a band mean over M bins with ν degrees of freedom each has var(ln) ≈ 2/(ν·M_eff); (2)
        // this generator's line structure: a band holds 25/3 lines (one per generator band), and
        // each of its two edges cuts a generator band whose line falls on either side, a Bernoulli
        // share of one line's power: var(ln) ≤ 2·¼/(25/3)². The generator is not Gaussian (its
        // band powers are exact but for (2)), so (1) overstates its scatter: the bound is
        // conservative. Both propagate through the unweighted least squares to Gd(n0) and w; the
        // test allows four standard deviations.
        let (spacing, n) = (0.05, 80_001);
        for class in ['A', 'B', 'C', 'D', 'E'] {
            let gd0 = class_gd0(class).unwrap();
            let mut iris = Vec::new();
            for seed in [1u64, 2, 3] {
                let z = RoadProfile::iso8608(gd0, seed * 7919 + class as u64).heights(0.0, spacing, n);
                let d: Vec<f64> = (0..n).map(|i| i as f64 * spacing).collect();
                let a = analyse(&d, &z, None).unwrap();
                let (fit_gd0, fit_w) = (a.left.gd0.unwrap(), a.left.waviness.unwrap());
                let segments = (n - segment_for(n) / 2) / (segment_for(n) / 2);
                let nu = welch_dof(segments);
                let bands = fit_bands(&a.wavenumber, spacing).unwrap();
                let points: Vec<(f64, f64)> = bands
                    .iter()
                    .map(|&(centre, lo, hi)| {
                        let m = a.wavenumber.iter().filter(|&&k| k >= lo && k < hi).count();
                        let lines = 25.0 / 3.0;
                        ((centre / N0).ln(), 2.0 / (nu * independent_bins(m)) + 2.0 * 0.25 / (lines * lines))
                    })
                    .collect();
                let m = points.len() as f64;
                let mean_x = points.iter().map(|p| p.0).sum::<f64>() / m;
                let sxx: f64 = points.iter().map(|p| (p.0 - mean_x).powi(2)).sum();
                let var_w: f64 = points.iter().map(|(x, v)| (x - mean_x).powi(2) * v).sum::<f64>() / (sxx * sxx);
                let var_c: f64 = points.iter().map(|(x, v)| (1.0 / m - mean_x * (x - mean_x) / sxx).powi(2) * v).sum();
                let (error_c, error_w) = ((fit_gd0 / gd0).ln(), fit_w - 2.0);
                eprintln!(
                    "class {class}, seed {seed}: Gd(n0) {:.1}e-6 m³ ({:+.2} σ), w {fit_w:.4} ({:+.2} σ), class {}, IRI {:.2} m/km",
                    fit_gd0 * 1e6,
                    error_c / var_c.sqrt(),
                    error_w / var_w.sqrt(),
                    a.left.road_class.unwrap(),
                    a.left.iri.unwrap()
                );
                assert!(error_c.abs() <= 4.0 * var_c.sqrt(), "class {class} seed {seed}: Gd(n0) {fit_gd0} off by {error_c} in ln, bound {}", 4.0 * var_c.sqrt());
                assert!(error_w.abs() <= 4.0 * var_w.sqrt(), "class {class} seed {seed}: w {fit_w}, bound {}", 4.0 * var_w.sqrt());
                assert_eq!(a.left.road_class, Some(class));
                iris.push(a.left.iri.unwrap());
            }
            // Beside Project Chrono's relation for w = 2, IRI ≈ 2.21·√(Φ0·10⁶) m/km with Φ0 the
            // angular form Φ(1 rad/m) = Gd(n0)·2π·n0² (RandomSurfaceTerrain.cpp, ApplyAmplitudes).
            let chrono = 2.21 * (gd0 * 2.0 * PI * N0 * N0 * 1e6).sqrt();
            eprintln!("class {class}: IRI {:.2} m/km (mean of 3 roads), Chrono's relation {chrono:.2} m/km", iris.iter().sum::<f64>() / 3.0);
        }
    }
}
