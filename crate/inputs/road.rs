//! ISO 8608 random road profiles: displacement PSD Gd(n) = Gd(n0)·(n/n0)^−2 with n0 = 0.1
//! cycles/m, built as a sum of sinusoids with seeded random frequencies and phases
//! (reproducible). Each track draws its own frequencies, so two independent tracks share no
//! spectral line, and the lines are not on a common grid, so the profile has no period. Two
//! tracks can also be the same road, or coherent by a model of how real roads' left and right
//! tracks relate ([`Coherence`]).

use crate::error::ModelError;
use std::f64::consts::PI;

/// ISO 8608 reference spatial frequency n0, cycles/m.
pub const N0: f64 = 0.1;
/// Waviness exponent w.
pub const WAVINESS: f64 = 2.0;
/// The spatial-frequency band generated, cycles/m: ISO 8608's eight octave bands centred on
/// 2^k cycles/m, k = −6…1, from 2^−6.5 ≈ 0.011 to 2^1.5 ≈ 2.83.
pub const BAND: (f64, f64) = (0.011_048_543_456_039_806, 2.828_427_124_746_190_3);
/// Number of sinusoids per track, one per log-spaced band: 25 per octave, so the bands nest in
/// ISO 8608's octave bands and each octave holds exactly its share of the variance.
pub const COMPONENTS: usize = 200;

/// The road quality the classes A–E are usually named by (very good to very poor); F–H have none.
pub const CLASS_QUALITY: [&str; 5] = ["very good", "good", "average", "poor", "very poor"];

/// Geometric mean Gd(n0) of each class A..H, m³ (ISO 8608; 10⁻⁶ m³ × 16·4^k).
pub fn class_gd0(class: char) -> Result<f64, ModelError> {
    let index = "ABCDEFGH".find(class.to_ascii_uppercase()).ok_or_else(|| ModelError::option("road.roadClass", class, "one of the ISO 8608 classes A, B, C, D, E, F, G, H"))?;
    Ok(16.0e-6 * 4f64.powi(index as i32))
}

/// The one-sided displacement PSD Gd(n) of a class, m³.
pub fn psd(gd0: f64, n: f64) -> f64 {
    gd0 * (n / N0).powf(-WAVINESS)
}

/// A road profile: z(x) = Σ a_k cos(2π n_k x + φ_k).
#[derive(Debug, Clone, PartialEq)]
pub struct RoadProfile {
    /// Spatial frequencies n_k, cycles/m.
    pub frequencies: Vec<f64>,
    /// Amplitudes a_k = sqrt(2·Gd(n_k)·Δn_k), m.
    pub amplitudes: Vec<f64>,
    /// Phases φ_k, rad.
    pub phases: Vec<f64>,
}

/// A small, seedable generator (SplitMix64): reproducible phases without a dependency.
pub struct SplitMix64(u64);

impl SplitMix64 {
    /// A generator for a seed.
    pub fn new(seed: u64) -> Self {
        SplitMix64(seed)
    }
    /// The next 64 random bits.
    pub fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }
    /// Uniform in [0, 1).
    pub fn next_f64(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 / (1u64 << 53) as f64
    }
}

impl RoadProfile {
    /// One track of class Gd(n0), seeded: log-spaced bands over `BAND`, each carried by one
    /// sinusoid with the band's variance ∫Gd dn, at a frequency drawn uniformly within the band
    /// and a uniform random phase (random-frequency harmonic superposition, after Shinozuka and
    /// Deodatis, Appl. Mech. Rev. 44 (1991): the drawn frequencies make the sum aperiodic and,
    /// drawn per track, make two tracks incoherent). The spectrum is kept band by band: the
    /// variance in each band is exact whatever the draw.
    pub fn iso8608(gd0: f64, seed: u64) -> RoadProfile {
        let mut rng = SplitMix64::new(seed);
        let (lo, hi) = BAND;
        let ratio = (hi / lo).powf(1.0 / COMPONENTS as f64);
        let mut frequencies = Vec::with_capacity(COMPONENTS);
        let mut amplitudes = Vec::with_capacity(COMPONENTS);
        let mut phases = Vec::with_capacity(COMPONENTS);
        for k in 0..COMPONENTS {
            let a = lo * ratio.powi(k as i32);
            let b = a * ratio;
            // ∫_a^b Gd0 (n/n0)^−2 dn = Gd0 n0² (1/a − 1/b)
            let variance = gd0 * N0 * N0 * (1.0 / a - 1.0 / b);
            frequencies.push(a + (b - a) * rng.next_f64());
            amplitudes.push((2.0 * variance).sqrt());
            phases.push(2.0 * PI * rng.next_f64());
        }
        RoadProfile { frequencies, amplitudes, phases }
    }

    /// The right track of a road whose left track is `left`, coherent with it by `coherence`
    /// for a track width b (m): built from `independent` (a track of the same class drawn from
    /// its own seed, as an independent right track is) and the left track's own components.
    /// In each band k, the left track's line at n_k joins with amplitude γ_k·a_k and the
    /// independent line with √(1 − γ_k²)·a'_k, γ_k = γ(n_k): the cross-spectrum with the left
    /// track is γ·Gd, and the band keeps its variance exactly, as every generated track does.
    /// At γ = 0 the track is `independent` and at γ = 1 the left track, to the last bit.
    pub fn coherent_with(left: &RoadProfile, independent: &RoadProfile, coherence: &Coherence, track_width: f64) -> RoadProfile {
        let n = left.frequencies.len().min(independent.frequencies.len());
        let gamma: Vec<f64> = left.frequencies[..n].iter().map(|&f| coherence.at(f, track_width).clamp(0.0, 1.0)).collect();
        let mut frequencies = independent.frequencies[..n].to_vec();
        frequencies.extend_from_slice(&left.frequencies[..n]);
        let mut amplitudes: Vec<f64> = independent.amplitudes[..n].iter().zip(&gamma).map(|(a, g)| a * (1.0 - g * g).sqrt()).collect();
        amplitudes.extend(left.amplitudes[..n].iter().zip(&gamma).map(|(a, g)| a * g));
        let mut phases = independent.phases[..n].to_vec();
        phases.extend_from_slice(&left.phases[..n]);
        RoadProfile { frequencies, amplitudes, phases }
    }

    /// Height z(x), m.
    pub fn height(&self, x: f64) -> f64 {
        let mut z = 0.0;
        for k in 0..self.frequencies.len() {
            z += self.amplitudes[k] * (2.0 * PI * self.frequencies[k] * x + self.phases[k]).cos();
        }
        z
    }

    /// Heights at x0, x0 + dx, …: the same sum, each component by the recurrence
    /// cos(φ + (j+1)θ) = 2cosθ·cos(φ + jθ) − cos(φ + (j−1)θ), one multiply and one subtraction
    /// per sample. Four components advance together, so they do not wait on one another.
    pub fn heights(&self, x0: f64, dx: f64, count: usize) -> Vec<f64> {
        const LANES: usize = 4;
        let mut out = vec![0.0; count];
        let n = self.frequencies.len();
        for first in (0..n).step_by(LANES) {
            let lanes = (n - first).min(LANES);
            let mut w = [0.0; LANES];
            let mut a = [0.0; LANES]; // unused lanes keep a zero amplitude
            let mut twice_cos = [0.0; LANES];
            let mut step = [(0.0, 1.0); LANES];
            for l in 0..lanes {
                w[l] = 2.0 * PI * self.frequencies[first + l];
                a[l] = self.amplitudes[first + l];
                step[l] = (w[l] * dx).sin_cos();
                twice_cos[l] = 2.0 * step[l].1;
            }
            let mut i = 0;
            while i < count {
                // Restart exactly every 128 samples, so rounding cannot accumulate.
                let mut current = [0.0; LANES];
                let mut previous = [0.0; LANES];
                for l in 0..lanes {
                    let (s, c) = (w[l] * (x0 + dx * i as f64) + self.phases[first + l]).sin_cos();
                    current[l] = c;
                    previous[l] = c * step[l].1 + s * step[l].0; // cos(φ − θ)
                }
                let end = (i + 128).min(count);
                for value in &mut out[i..end] {
                    let mut sum = 0.0;
                    for l in 0..LANES {
                        sum += a[l] * current[l];
                        let next = twice_cos[l] * current[l] - previous[l];
                        previous[l] = current[l];
                        current[l] = next;
                    }
                    *value += sum;
                }
                i = end;
            }
        }
        out
    }

    /// The profile's variance Σ a_k²/2, m².
    pub fn variance(&self) -> f64 {
        self.amplitudes.iter().map(|a| a * a / 2.0).sum()
    }
}

/// The names of the track models as `tracks` takes them, in `TrackModel`'s order.
pub const TRACK_MODELS: [&str; 3] = ["independent", "identical", "coherent"];

/// How the left and right tracks of a road relate.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum TrackModel {
    /// Two independent tracks with the same PSD (the usual assumption; excites roll).
    Independent,
    /// The same road under both tracks: no roll input at all.
    Identical,
    /// Tracks with the same PSD whose cross-spectrum is γ(n)·Gd(n), γ given by the model.
    Coherent(Coherence),
}

/// The coherence γ of a road's left and right tracks, in the form of Project Chrono's random
/// terrain (`src/chrono_vehicle/terrain/RandomSurfaceTerrain.cpp`, `Coherence`):
/// γ(Ω) = (1 + (Ω·b^a/Ω_p)^w)^−p, with Ω = 2π·n the angular spatial frequency (rad/m, n in
/// cycles/m), b the track width (m), and Ω_p, p, a, w the model's parameters. Chrono's presets
/// for ISO 8608 classes A–E have (Ω_p, p) = (8.5, 3.5), (5.3, 2.2), (3.0, 1.3), (1.6, 0.8),
/// (0.8, 0.5), a = 1 and w = 2 (the classes' waviness). Chrono names the function the coherence
/// and blends the tracks' phases with it without saying whether it is the coherence or its
/// square; this crate takes it as the coherence γ itself, the cross-spectrum G_LR = γ·G of two
/// tracks of PSD G, so that the magnitude-squared coherence a Welch estimate measures is γ².
/// γ is 1 at long wavelengths and falls towards 0 at short ones, as measured roads' does.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Coherence {
    /// Ω_p, rad/m: the angular spatial frequency where Ω·b^a/Ω_p reaches 1.
    pub omega_p: f64,
    /// The exponent p of the fall-off.
    pub p: f64,
    /// The exponent a on the track width.
    pub a: f64,
    /// The exponent w.
    pub w: f64,
}

/// Chrono's coherence presets (Ω_p rad/m, p) for ISO 8608 classes A–E, with a = 1 and w = 2.
pub const COHERENCE_PRESETS: [(char, f64, f64); 5] = [('A', 8.5, 3.5), ('B', 5.3, 2.2), ('C', 3.0, 1.3), ('D', 1.6, 0.8), ('E', 0.8, 0.5)];

impl Default for Coherence {
    /// Chrono's preset for ISO 8608 class C, a typical paved road in use.
    fn default() -> Self {
        Coherence::preset('C').unwrap_or(Coherence { omega_p: 3.0, p: 1.3, a: 1.0, w: 2.0 })
    }
}

impl Coherence {
    /// Chrono's preset for a class "A".."E".
    pub fn preset(class: char) -> Option<Coherence> {
        COHERENCE_PRESETS.iter().find(|(c, _, _)| *c == class.to_ascii_uppercase()).map(|&(_, omega_p, p)| Coherence { omega_p, p, a: 1.0, w: 2.0 })
    }

    /// γ at spatial frequency n (cycles/m) for a track width b (m).
    pub fn at(&self, n: f64, track_width: f64) -> f64 {
        let x = 2.0 * PI * n * track_width.powf(self.a) / self.omega_p;
        (1.0 + x.powf(self.w)).powf(-self.p)
    }

    /// Checks the parameters, naming each field under `path` (e.g. `road.coherence.omegaP`).
    pub fn validate(&self, path: &str) -> Result<(), ModelError> {
        let checks = [
            ("omegaP", self.omega_p, self.omega_p > 0.0 && self.omega_p <= 1e6, "an angular spatial frequency Ω_p > 0 and ≤ 1e6 rad/m (Chrono's class C preset: 3)"),
            ("p", self.p, (0.0..=100.0).contains(&self.p), "an exponent p from 0 to 100 (0: identical tracks)"),
            ("a", self.a, (-10.0..=10.0).contains(&self.a), "an exponent a from −10 to 10 (Chrono's presets: 1)"),
            ("w", self.w, self.w > 0.0 && self.w <= 10.0, "an exponent w > 0 and ≤ 10 (Chrono's presets: 2)"),
        ];
        for (name, value, ok, expected) in checks {
            if !(value.is_finite() && ok) {
                return Err(ModelError::option(format!("{path}.{name}"), value, expected));
            }
        }
        Ok(())
    }
}

/// Derives the seeds of the two tracks from one seed: the tracks are independent.
pub fn track_seeds(seed: u64) -> (u64, u64) {
    let mut rng = SplitMix64::new(seed);
    (rng.next_u64(), rng.next_u64())
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The crate's radix-2 FFT (checked against the direct DFT in `crate::spectrum`), independent
    /// of the generator: in place, n a power of two.
    fn fft(re: &mut [f64], im: &mut [f64]) {
        crate::spectrum::fft_in_place(re, im);
    }

    #[test]
    fn class_values_follow_iso_8608() {
        assert!((class_gd0('A').unwrap() - 16e-6).abs() < 1e-18);
        assert!((class_gd0('c').unwrap() - 256e-6).abs() < 1e-18);
        assert!((class_gd0('H').unwrap() - 262144e-6).abs() < 1e-15);
        assert!(class_gd0('Z').unwrap_err().to_string().contains("roadClass"));
    }

    #[test]
    fn heights_by_recurrence_equal_the_direct_sum() {
        // Relative to the road's RMS height, so every class is held to the same standard.
        for class in ['A', 'C', 'H'] {
            let p = RoadProfile::iso8608(class_gd0(class).unwrap(), 7);
            let rms = p.variance().sqrt();
            for (x0, dx, count) in [(-3.0, 0.01, 2000), (-3.5, 0.02, 10_176), (0.0, 0.001, 4000), (0.0, 1e-6, 3000)] {
                let fast = p.heights(x0, dx, count);
                for (i, z) in fast.iter().enumerate().step_by(37) {
                    let error = (z - p.height(x0 + dx * i as f64)).abs();
                    assert!(error < 1e-11 * rms, "class {class}, x0 {x0}, dx {dx}, sample {i}: error {error:e} m, rms {rms:e} m");
                }
            }
        }
    }

    #[test]
    fn same_seed_same_road_other_seed_other_road() {
        let a = RoadProfile::iso8608(1e-4, 42);
        assert_eq!(a, RoadProfile::iso8608(1e-4, 42));
        assert_ne!(a, RoadProfile::iso8608(1e-4, 43));
    }

    /// Hann-windowed FFT of one stretch, returning (re, im).
    fn windowed_spectrum(x: &[f64]) -> (Vec<f64>, Vec<f64>) {
        let n = x.len();
        let mut re: Vec<f64> = x.iter().enumerate().map(|(i, v)| v * 0.5 * (1.0 - (2.0 * PI * i as f64 / n as f64).cos())).collect();
        let mut im = vec![0.0; n];
        fft(&mut re, &mut im);
        (re, im)
    }

    /// Welch's magnitude-squared coherence of two series: Hann segments of `segment` samples
    /// overlapping by half, |⟨X Y*⟩|² / (⟨|X|²⟩⟨|Y|²⟩) per frequency bin.
    fn welch_coherence(x: &[f64], y: &[f64], segment: usize) -> Vec<f64> {
        let (mut sxx, mut syy) = (vec![0.0; segment / 2], vec![0.0; segment / 2]);
        let (mut sxy_re, mut sxy_im) = (vec![0.0; segment / 2], vec![0.0; segment / 2]);
        let mut start = 0;
        while start + segment <= x.len() {
            let (xr, xi) = windowed_spectrum(&x[start..start + segment]);
            let (yr, yi) = windowed_spectrum(&y[start..start + segment]);
            for k in 0..segment / 2 {
                sxx[k] += xr[k] * xr[k] + xi[k] * xi[k];
                syy[k] += yr[k] * yr[k] + yi[k] * yi[k];
                // X·conj(Y)
                sxy_re[k] += xr[k] * yr[k] + xi[k] * yi[k];
                sxy_im[k] += xi[k] * yr[k] - xr[k] * yi[k];
            }
            start += segment / 2;
        }
        (0..segment / 2).map(|k| (sxy_re[k] * sxy_re[k] + sxy_im[k] * sxy_im[k]) / (sxx[k] * syy[k])).collect()
    }

    #[test]
    fn the_two_tracks_of_a_road_are_incoherent() {
        // Independent tracks have zero coherence; Welch's estimate over K segments has a bias of
        // about 1/K (here 38 segments of 102.4 m over 2 km), so its mean stays well below 0.1. Two
        // tracks built on the same spectral lines would read ≈ 1.
        let dx = 0.1;
        let samples = 20_000; // 2 km
        let segment = 1024;
        for seed in [1u64, 2, 3, 4, 5] {
            let (right, left) = track_seeds(seed);
            let gd0 = class_gd0('C').unwrap();
            let zr = RoadProfile::iso8608(gd0, right).heights(0.0, dx, samples);
            let zl = RoadProfile::iso8608(gd0, left).heights(0.0, dx, samples);
            let coherence = welch_coherence(&zr, &zl, segment);
            let resolution = 1.0 / (segment as f64 * dx);
            let band: Vec<f64> = (0..segment / 2).filter(|&k| (0.05..=2.0).contains(&(k as f64 * resolution))).map(|k| coherence[k]).collect();
            let mean = band.iter().sum::<f64>() / band.len() as f64;
            eprintln!("seed {seed}: mean left–right coherence over 0.05–2 cycles/m {mean:.3}");
            assert!(mean < 0.1, "seed {seed}: mean coherence {mean}");
        }
    }

    #[test]
    fn coherent_tracks_have_the_models_coherence_within_its_statistical_bounds() {
        // Coherent class-C tracks (Chrono's presets A, C and E, track width 1.5 m), 8 km at
        // 0.1 m, Welch over 2048-sample segments (77 of them), summed over ISO 8608's octave
        // bands (which nest the generator's bands): the band coherence |ΣPxy|²/(ΣPxx·ΣPyy)
        // against the model's for these very lines, (Σγ_k·σ_k²/Σσ_k²)². The bound is that of a
        // Gaussian process (Bendat & Piersol, Random Data, §9.2.3): var(γ̂²) ≈ 2γ²(1 − γ²)²/n_d and
        // a bias ≈ (1 − γ²)²/n_d, with n_d the band's independent averages, ν/2 per independent
        // bin (ν Welch's degrees of freedom, about half the band's bins independent under a Hann
        // window); four standard deviations plus the bias. (A sum of lines is not Gaussian: the
        // bound is the yardstick of the estimate's own scatter, not a property of the generator.)
        let (dx, samples, segment) = (0.1, 80_000, 2048);
        let gd0 = class_gd0('C').unwrap();
        for (preset, seed) in [('A', 21u64), ('C', 22), ('E', 23)] {
            let coherence = Coherence::preset(preset).unwrap();
            let (right_seed, left_seed) = track_seeds(seed);
            let left = RoadProfile::iso8608(gd0, left_seed);
            let right = RoadProfile::coherent_with(&left, &RoadProfile::iso8608(gd0, right_seed), &coherence, 1.5);
            // The right track keeps the class's spectrum: its variance is the left's, band by band.
            assert!((right.variance() / left.variance() - 1.0).abs() < 1e-12);
            let s = crate::spectrum::welch_cross(&left.heights(0.0, dx, samples), &right.heights(0.0, dx, samples), dx, segment);
            let k_segments = s.segments as f64;
            let nu = 2.0 * k_segments * k_segments / (k_segments + 2.0 * (k_segments - 1.0) * 0.167f64.powi(2));
            for octave in -6..=1 {
                let (lo, hi) = (2f64.powf(octave as f64 - 0.5), 2f64.powf(octave as f64 + 0.5));
                let bins: Vec<usize> = (1..s.frequency.len()).filter(|&k| s.frequency[k] >= lo && s.frequency[k] < hi).collect();
                let sum = |v: &[f64]| bins.iter().map(|&k| v[k]).sum::<f64>();
                let (re, im) = (sum(&s.pxy_re), sum(&s.pxy_im));
                let measured = (re * re + im * im) / (sum(&s.pxx) * sum(&s.pyy));
                let (mut cross, mut power) = (0.0, 0.0);
                for k in 0..COMPONENTS {
                    if (lo..hi).contains(&left.frequencies[k]) {
                        let variance = left.amplitudes[k].powi(2) / 2.0;
                        cross += coherence.at(left.frequencies[k], 1.5) * variance;
                        power += variance;
                    }
                }
                let model = (cross / power).powi(2);
                let n_d = nu / 2.0 * (bins.len() as f64 / 2.0).max(1.0);
                let sigma = (2.0 * model * (1.0 - model).powi(2) / n_d).sqrt();
                let bias = (1.0 - model).powi(2) / n_d;
                eprintln!("preset {preset}, octave {lo:.4}–{hi:.4} cycles/m: coherence² {measured:.4}, model {model:.4} (σ {sigma:.4}, {} bins)", bins.len());
                assert!((measured - model).abs() <= 4.0 * sigma + bias, "preset {preset}, octave {lo}–{hi}: {measured} vs {model}");
            }
        }
    }

    /// The ready profile shipped with the page, `www/data/road-class-c.json`: 500 m of a class C
    /// road at 0.05 m, coherent tracks (Chrono's class C preset, the paper's track 2B = 1.5 m),
    /// seed 1, elevations in mm to 0.1 mm (below 1e-4 of the road's own PSD at 2.83 cycles/m).
    fn ready_profile() -> String {
        let (spacing, points, seed, width) = (0.05, 10_001, 1u64, 1.5);
        let gd0 = class_gd0('C').unwrap_or(256e-6);
        let (right_seed, left_seed) = track_seeds(seed);
        let left = RoadProfile::iso8608(gd0, left_seed);
        let right = RoadProfile::coherent_with(&left, &RoadProfile::iso8608(gd0, right_seed), &Coherence::default(), width);
        let mm = |p: &RoadProfile| p.heights(0.0, spacing, points).iter().map(|z| format!("{:.1}", z * 1000.0).replace("-0.0", "0.0")).collect::<Vec<String>>().join(",");
        format!(
            "{{\"about\":\"Generated, not measured: 500 m of an ISO 8608 class C road (Gd(n0) = 256e-6 m3), two tracks coherent by Project Chrono's class C preset (omegaP 3 rad/m, p 1.3) for a track width of 1.5 m, seed 1, made by this project's road generator (crate/inputs/road.rs). Regenerate with: cargo test --lib write_the_ready_profile -- --ignored\",\"roadClass\":\"C\",\"spacing\":{spacing},\"unit\":\"mm\",\"left\":[{}],\"right\":[{}]}}\n",
            mm(&left),
            mm(&right)
        )
    }

    const READY_PROFILE: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/www/data/road-class-c.json");

    #[test]
    #[ignore = "writes www/data/road-class-c.json"]
    fn write_the_ready_profile() {
        std::fs::write(READY_PROFILE, ready_profile()).unwrap();
    }

    /// The numbers of a JSON array `"key":[…]` in the ready profile's text.
    fn json_numbers(text: &str, key: &str) -> Vec<f64> {
        let start = text.find(&format!("\"{key}\":[")).unwrap() + key.len() + 4;
        let end = start + text[start..].find(']').unwrap();
        text[start..end].split(',').map(|v| v.parse().unwrap()).collect()
    }

    #[test]
    fn the_ready_profile_is_the_generators_and_small() {
        // Compared number by number within one unit of its last digit (a platform's sine may differ in
        // the last bit, which can flip a rounding), then rated: class C on both tracks.
        let shipped = std::fs::read_to_string(READY_PROFILE).unwrap();
        assert!(shipped.len() < 150 * 1024, "{} bytes", shipped.len());
        let fresh = ready_profile();
        for key in ["left", "right"] {
            let (a, b) = (json_numbers(&shipped, key), json_numbers(&fresh, key));
            assert_eq!(a.len(), 10_001);
            assert!(a.iter().zip(&b).all(|(x, y)| (x - y).abs() <= 0.1 + 1e-9), "www/data/road-class-c.json is not what the generator gives: regenerate it");
        }
        let mm = |key| json_numbers(&shipped, key).iter().map(|z| z / 1000.0).collect::<Vec<f64>>();
        let d: Vec<f64> = (0..10_001).map(|i| i as f64 * 0.05).collect();
        let rated = crate::measures::road_rating::analyse(&d, &mm("left"), Some(&mm("right"))).unwrap();
        assert_eq!((rated.left.road_class, rated.right.as_ref().unwrap().road_class), (Some('C'), Some('C')));
        eprintln!("ready profile: IRI left {:.2}, right {:.2} m/km", rated.left.iri.unwrap(), rated.right.unwrap().iri.unwrap());
    }

    #[test]
    fn a_road_does_not_repeat_within_a_run() {
        // A sum of lines on a common grid of spacing Δn repeats every 1/Δn metres; drawn
        // frequencies do not. The profile's correlation with itself shifted by any lag from 200 m
        // to 2 km stays far from the 1 of a repeat.
        let p = RoadProfile::iso8608(class_gd0('C').unwrap(), 11);
        let dx = 0.5;
        let z = p.heights(0.0, dx, 16_000); // 8 km
        let variance = p.variance();
        let window = 8000; // 4 km
        let mut worst = 0.0f64;
        for lag in (400..=4000).step_by(10) {
            let c = (0..window).map(|i| z[i] * z[i + lag]).sum::<f64>() / window as f64 / variance;
            worst = worst.max(c);
        }
        assert!(worst < 0.6, "largest correlation at a lag of 200 m–2 km: {worst}");
    }

    #[test]
    fn generated_band_is_iso_8608s_eight_octaves() {
        assert!((BAND.0 - 2f64.powf(-6.5)).abs() < 1e-17 && (BAND.1 - 2f64.powf(1.5)).abs() < 1e-15);
    }

    #[test]
    fn octave_band_power_matches_the_class_within_ten_percent() {
        // Hann-windowed periodogram of 19.7 km, summed over ISO 8608's octave bands (centred on
        // 2^k cycles/m, edges 2^(k ± 1/2)), against ∫Gd dn.
        for (class, seed) in [('A', 5u64), ('C', 6), ('E', 7)] {
            let gd0 = class_gd0(class).unwrap();
            let (right, _) = track_seeds(seed);
            let profile = RoadProfile::iso8608(gd0, right);
            let n = 1 << 17;
            let dx = 0.15; // Nyquist 3.3 cycles/m, above the band's top 2.83
            let heights = profile.heights(0.0, dx, n);
            let window_power: f64 = (0..n).map(|i| (0.5 * (1.0 - (2.0 * PI * i as f64 / n as f64).cos())).powi(2)).sum();
            let (re, im) = windowed_spectrum(&heights);
            let length = n as f64 * dx;
            for k in -6..=1 {
                let (lo, hi) = (2f64.powf(k as f64 - 0.5), 2f64.powf(k as f64 + 0.5));
                let measured: f64 = (1..n / 2).filter(|&k| (lo..hi).contains(&(k as f64 / length))).map(|k| 2.0 * (re[k] * re[k] + im[k] * im[k]) / (n as f64 * window_power)).sum();
                let expected = gd0 * N0 * N0 * (1.0 / lo - 1.0 / hi);
                let ratio = measured / expected;
                eprintln!("class {class}, {lo:.4}–{hi:.4} cycles/m: {ratio:.4}");
                assert!((0.9..=1.1).contains(&ratio), "class {class}, band {lo}–{hi}: measured/expected = {ratio}");
            }
        }
    }

    #[test]
    fn measured_psd_matches_the_class_in_octave_bands() {
        // Periodogram of a long sampled profile, summed over octave bands, against ∫Gd dn.
        let gd0 = class_gd0('D').unwrap();
        let profile = RoadProfile::iso8608(gd0, 2026);
        let n = 1 << 16;
        let dx = 0.1; // Nyquist 5 cycles/m, above the band's top 2.83
        let mut re = profile.heights(0.0, dx, n);
        let mut im = vec![0.0; n];
        let length = n as f64 * dx;
        fft(&mut re, &mut im);
        let mut lo = 0.02;
        while lo * 2.0 <= 2.5 {
            let hi = lo * 2.0;
            let mut measured = 0.0;
            for k in 1..n / 2 {
                let f = k as f64 / length;
                if f >= lo && f < hi {
                    // One-sided periodogram power in the bin: 2|X|²/N².
                    measured += 2.0 * (re[k] * re[k] + im[k] * im[k]) / (n as f64 * n as f64);
                }
            }
            let expected = gd0 * N0 * N0 * (1.0 / lo - 1.0 / hi);
            let ratio = measured / expected;
            assert!((0.8..1.25).contains(&ratio), "band {lo}–{hi}: measured/expected = {ratio}");
            lo = hi;
        }
        // Total variance against the closed form over the generated band.
        let closed = gd0 * N0 * N0 * (1.0 / BAND.0 - 1.0 / BAND.1);
        assert!((profile.variance() / closed - 1.0).abs() < 1e-9);
    }
}
