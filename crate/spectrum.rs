//! Spectra of sampled series: a radix-2 FFT and Welch's averaged periodogram. Small and
//! self-contained (no dependency), shared by every analysis that estimates a PSD from samples
//! (a recorded ride, a road profile).

use std::f64::consts::PI;

/// The forward DFT X_k = Σ_n x_n·e^{−2πikn/N} of (re, im) in place, unnormalised: iterative
/// radix-2 (Cooley–Tukey, bit-reversed input) for a power-of-two length, the direct O(N²) sum for
/// any other, so that every length gets the right answer. Slices of unequal length are
/// transformed over the shorter one.
pub fn fft_in_place(re: &mut [f64], im: &mut [f64]) {
    let n = re.len().min(im.len());
    let (re, im) = (&mut re[..n], &mut im[..n]);
    if n < 2 {
        return;
    }
    if !n.is_power_of_two() {
        direct_dft(re, im);
        return;
    }
    let bits = n.trailing_zeros();
    for i in 0..n {
        let j = i.reverse_bits() >> (usize::BITS - bits);
        if j > i {
            re.swap(i, j);
            im.swap(i, j);
        }
    }
    let mut half = 1;
    while half < n {
        // The twiddles of this stage from one sine and cosine each, by exact angles (no
        // recurrence, whose rounding grows with the length).
        let step = -PI / half as f64;
        for k in 0..half {
            let (s, c) = (step * k as f64).sin_cos();
            let mut start = 0;
            while start < n {
                let (a, b) = (start + k, start + k + half);
                let tr = re[b] * c - im[b] * s;
                let ti = re[b] * s + im[b] * c;
                re[b] = re[a] - tr;
                im[b] = im[a] - ti;
                re[a] += tr;
                im[a] += ti;
                start += 2 * half;
            }
        }
        half *= 2;
    }
}

/// The DFT by its definition, for lengths that are not powers of two.
fn direct_dft(re: &mut [f64], im: &mut [f64]) {
    let n = re.len();
    let mut out_re = vec![0.0; n];
    let mut out_im = vec![0.0; n];
    for k in 0..n {
        for j in 0..n {
            // (k·j) mod n keeps the angle small and exact.
            let (s, c) = (-2.0 * PI * ((k * j) % n) as f64 / n as f64).sin_cos();
            out_re[k] += re[j] * c - im[j] * s;
            out_im[k] += re[j] * s + im[j] * c;
        }
    }
    re.copy_from_slice(&out_re);
    im.copy_from_slice(&out_im);
}

/// The segment length Welch's method uses for a request: the largest power of two not above
/// `segment` nor the signal's length (0 when fewer than two samples).
pub fn welch_segment(signal_length: usize, segment: usize) -> usize {
    let limit = segment.min(signal_length);
    if limit < 2 {
        0
    } else {
        1 << (usize::BITS - 1 - limit.leading_zeros())
    }
}

/// Welch's one-sided PSD of a series sampled every `sample_spacing` seconds (or metres):
/// segments of `segment` samples (rounded down to a power of two, at most the signal's length),
/// overlapping by half, each with its mean removed and a periodic Hann window, their
/// periodograms averaged (P. D. Welch, IEEE Trans. Audio Electroacoust. 15 (1967) 70–73).
/// Returns (frequency, PSD): frequencies k/(L·Δ) for k = 0 … L/2 and the density in units² per
/// hertz (per cycle/m), scaled so that Σ PSD·Δf is the mean square of the windowed segments: the
/// same numbers as SciPy's `welch(x, fs, "hann", L, L/2, detrend="constant")`. Empty when the
/// signal has fewer than two samples or the spacing is not positive.
pub fn welch(signal: &[f64], sample_spacing: f64, segment: usize) -> (Vec<f64>, Vec<f64>) {
    let length = welch_segment(signal.len(), segment);
    if length < 2 || !(sample_spacing > 0.0 && sample_spacing.is_finite()) {
        return (Vec::new(), Vec::new());
    }
    let window: Vec<f64> = (0..length).map(|n| 0.5 - 0.5 * (2.0 * PI * n as f64 / length as f64).cos()).collect();
    let window_power: f64 = window.iter().map(|w| w * w).sum();
    let hop = length / 2;
    let count = (signal.len() - length) / hop + 1;
    let bins = length / 2 + 1;
    let mut sum = vec![0.0; bins];
    let (mut re, mut im) = (vec![0.0; length], vec![0.0; length]);
    for s in 0..count {
        let piece = &signal[s * hop..s * hop + length];
        let mean = piece.iter().sum::<f64>() / length as f64;
        for ((r, &x), &w) in re.iter_mut().zip(piece).zip(&window) {
            *r = (x - mean) * w;
        }
        im.fill(0.0);
        fft_in_place(&mut re, &mut im);
        for (k, total) in sum.iter_mut().enumerate() {
            *total += re[k] * re[k] + im[k] * im[k];
        }
    }
    let rate = 1.0 / sample_spacing;
    let scale = 1.0 / (rate * window_power * count as f64);
    let psd = sum
        .iter()
        .enumerate()
        .map(|(k, &p)| {
            // One-sided: every bin but DC and Nyquist holds its negative-frequency twin too.
            let twice = if k == 0 || k == length / 2 { 1.0 } else { 2.0 };
            twice * p * scale
        })
        .collect();
    let frequency = (0..bins).map(|k| k as f64 * rate / length as f64).collect();
    (frequency, psd)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_fft_equals_the_direct_dft() {
        // Expected values by the definition, summed here independently of the butterflies.
        let mut rng = crate::inputs::road::SplitMix64::new(7);
        for n in [1usize, 2, 4, 8, 64, 1024, 6, 12, 100] {
            let x: Vec<f64> = (0..n).map(|_| rng.next_f64() - 0.5).collect();
            let y: Vec<f64> = (0..n).map(|_| rng.next_f64() - 0.5).collect();
            let (mut re, mut im) = (x.clone(), y.clone());
            fft_in_place(&mut re, &mut im);
            for k in 0..n {
                let (mut er, mut ei) = (0.0, 0.0);
                for j in 0..n {
                    let angle = -2.0 * PI * (k as f64) * (j as f64) / n as f64;
                    er += x[j] * angle.cos() - y[j] * angle.sin();
                    ei += x[j] * angle.sin() + y[j] * angle.cos();
                }
                let scale = (n as f64).sqrt();
                assert!((re[k] - er).abs() < 1e-12 * scale && (im[k] - ei).abs() < 1e-12 * scale, "n = {n}, k = {k}: ({}, {}) vs ({er}, {ei})", re[k], im[k]);
            }
        }
    }

    #[test]
    fn welch_finds_a_sine_and_keeps_the_variance() {
        // Closed forms: a sine of amplitude A at a bin frequency carries A²/2 under its peak;
        // white noise of variance σ² has a flat PSD of 2σ²Δt and Σ PSD·Δf = σ².
        let dt = 0.01;
        let n = 8192;
        let f0 = 6.25; // bin 64 of 1024 at 100 Hz
        let x: Vec<f64> = (0..n).map(|k| 0.7 * (2.0 * PI * f0 * k as f64 * dt).sin()).collect();
        let (f, p) = welch(&x, dt, 1024);
        assert_eq!((f.len(), p.len()), (513, 513));
        let df = f[1] - f[0];
        let peak = (0..p.len()).fold(0, |b, k| if p[k] > p[b] { k } else { b });
        assert!((f[peak] - f0).abs() < 1e-12);
        let power: f64 = p.iter().sum::<f64>() * df;
        assert!((power / (0.49 / 2.0) - 1.0).abs() < 1e-9, "{power}");
        let mut rng = crate::inputs::road::SplitMix64::new(3);
        // Uniform noise on ±½: variance 1/12.
        let noise: Vec<f64> = (0..200_000).map(|_| rng.next_f64() - 0.5).collect();
        let (f, p) = welch(&noise, dt, 256);
        let df = f[1] - f[0];
        let variance: f64 = p.iter().sum::<f64>() * df;
        assert!((variance * 12.0 - 1.0).abs() < 0.01, "{variance}");
        let mean_level = p[1..p.len() - 1].iter().sum::<f64>() / (p.len() - 2) as f64;
        assert!((mean_level / (2.0 * dt / 12.0) - 1.0).abs() < 0.02, "{mean_level}");
    }

    #[test]
    fn welch_equals_scipy() {
        // tests/reference/weighting.py: scipy.signal.welch of the same analytic signal.
        let text = include_str!("../tests/reference/weighting.txt");
        let line = |key: &str| -> Vec<f64> {
            let prefix = format!("{key} ");
            text.lines().find_map(|l| l.strip_prefix(prefix.as_str())).unwrap_or_else(|| panic!("no {key}")).split(' ').map(|v| v.parse().unwrap()).collect()
        };
        let spec = line("welch-signal");
        let (rate, count, segment) = (spec[0], spec[1] as usize, spec[2] as usize);
        let x: Vec<f64> = (0..count).map(|k| welch_test_signal(k as f64 / rate)).collect();
        let (f, p) = welch(&x, 1.0 / rate, segment);
        let (ef, ep) = (line("welch-frequency"), line("welch-psd"));
        assert_eq!(f.len(), ef.len());
        let top = ep.iter().cloned().fold(0.0, f64::max);
        for k in 0..f.len() {
            assert!((f[k] - ef[k]).abs() < 1e-12 * rate);
            assert!((p[k] - ep[k]).abs() <= 1e-10 * top, "bin {k}: {} vs SciPy {}", p[k], ep[k]);
        }
        // A segment that is not a power of two is rounded down, and the length bounds it.
        assert_eq!(welch_segment(1000, 300), 256);
        assert_eq!(welch_segment(100, 4096), 64);
        assert_eq!(welch_segment(1, 8), 0);
        assert!(welch(&[1.0], 0.01, 8).0.is_empty());
    }

    /// The signal both this test and the Python reference sample: two tones and a trend.
    fn welch_test_signal(t: f64) -> f64 {
        (2.0 * PI * 3.3 * t).sin() + 0.5 * (2.0 * PI * 12.1 * t + 0.3).cos() + 0.1 * t
    }
}
