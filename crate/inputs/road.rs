//! ISO 8608 random road profiles: displacement PSD Gd(n) = Gd(n0)·(n/n0)^−2 with n0 = 0.1
//! cycles/m, built as a sum of sinusoids with seeded random phases (reproducible).

use crate::error::ModelError;
use std::f64::consts::PI;

/// ISO 8608 reference spatial frequency n0, cycles/m.
pub const N0: f64 = 0.1;
/// Waviness exponent w.
pub const WAVINESS: f64 = 2.0;
/// The spatial-frequency band generated, cycles/m (ISO 8608's range for classification).
pub const BAND: (f64, f64) = (0.011, 2.83);
/// Number of sinusoids per track.
pub const COMPONENTS: usize = 200;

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
    /// One track of class Gd(n0), seeded: log-spaced bands over `BAND`, one sinusoid at each
    /// band's geometric centre carrying the band's variance ∫Gd dn.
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
            frequencies.push((a * b).sqrt());
            amplitudes.push((2.0 * variance).sqrt());
            phases.push(2.0 * PI * rng.next_f64());
        }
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

/// Derives the seeds of the two tracks from one seed: the tracks are independent.
pub fn track_seeds(seed: u64) -> (u64, u64) {
    let mut rng = SplitMix64::new(seed);
    (rng.next_u64(), rng.next_u64())
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Radix-2 FFT (test-only, independent of the generator): in place, n a power of two.
    fn fft(re: &mut [f64], im: &mut [f64]) {
        let n = re.len();
        let mut j = 0;
        for i in 1..n {
            let mut bit = n >> 1;
            while j & bit != 0 {
                j ^= bit;
                bit >>= 1;
            }
            j |= bit;
            if i < j {
                re.swap(i, j);
                im.swap(i, j);
            }
        }
        let mut len = 2;
        while len <= n {
            let ang = -2.0 * PI / len as f64;
            for start in (0..n).step_by(len) {
                for k in 0..len / 2 {
                    let (s, c) = (ang * k as f64).sin_cos();
                    let (a, b) = (start + k, start + k + len / 2);
                    let tr = re[b] * c - im[b] * s;
                    let ti = re[b] * s + im[b] * c;
                    re[b] = re[a] - tr;
                    im[b] = im[a] - ti;
                    re[a] += tr;
                    im[a] += ti;
                }
            }
            len <<= 1;
        }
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
