//! Spectra of sampled records, shared by every analysis that reads one (road profiles here,
//! acceleration records elsewhere): a radix-2 FFT and Welch's averaged periodograms, auto and
//! cross (P. D. Welch, *The use of fast Fourier transform for the estimation of power spectra*,
//! IEEE Trans. Audio Electroacoust. 15 (1967) 70–73). The estimate is the one
//! `scipy.signal.welch` / `csd` give with their defaults and a power-of-two segment: a periodic
//! Hann window, segments overlapping by half, each segment's mean removed, a one-sided density
//! (bins between 0 and the Nyquist frequency doubled). `tests/reference/road_profile.py` checks it
//! against SciPy.

use std::f64::consts::PI;

/// The twiddle factors e^(−2πik/n), k < n/2, of one transform length: computed once per length,
/// so that a Welch estimate over many segments pays for its sines once.
struct Twiddles {
    cos: Vec<f64>,
    sin: Vec<f64>,
}

impl Twiddles {
    fn new(n: usize) -> Twiddles {
        let (sin, cos) = (0..n / 2).map(|k| (-2.0 * PI * k as f64 / n as f64).sin_cos()).unzip();
        Twiddles { cos, sin }
    }

    /// The forward DFT X_k = Σ x_j e^(−2πijk/n) in place (iterative, decimation in time).
    fn transform(&self, re: &mut [f64], im: &mut [f64]) {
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
            let stride = n / len;
            for start in (0..n).step_by(len) {
                for k in 0..len / 2 {
                    let (c, s) = (self.cos[k * stride], self.sin[k * stride]);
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
}

/// The forward DFT X_k = Σ x_j·e^(−2πijk/n) of (re, im) in place. n must be a power of two and
/// both slices of that length; anything else is left as it is (every caller here passes a power
/// of two).
pub fn fft_in_place(re: &mut [f64], im: &mut [f64]) {
    let n = re.len();
    debug_assert!(n == im.len() && n.is_power_of_two(), "fft_in_place: lengths {} and {}", n, im.len());
    if n != im.len() || !n.is_power_of_two() || n < 2 {
        return;
    }
    Twiddles::new(n).transform(re, im);
}

/// The segment length actually used: the largest power of two not above the one asked for nor
/// the record's length; 0 when that is below 4 (no spectrum).
pub fn segment_length(asked: usize, samples: usize) -> usize {
    let most = asked.min(samples);
    if most < 4 {
        return 0;
    }
    1 << (usize::BITS - 1 - most.leading_zeros())
}

/// Welch's averaged cross-periodogram of two records on one grid, with both auto-spectra.
#[derive(Debug, Clone, PartialEq)]
pub struct CrossSpectrum {
    /// Bin frequencies k/(N·Δ), k = 0…N/2 (cycles per unit of the sample spacing).
    pub frequency: Vec<f64>,
    /// One-sided PSD of the first record.
    pub pxx: Vec<f64>,
    /// One-sided PSD of the second record.
    pub pyy: Vec<f64>,
    /// Real part of the one-sided cross-spectral density conj(X)·Y (SciPy's `csd` convention).
    pub pxy_re: Vec<f64>,
    /// Imaginary part of the cross-spectral density.
    pub pxy_im: Vec<f64>,
    /// The number of segments averaged.
    pub segments: usize,
    /// The segment length used, samples.
    pub segment: usize,
}

impl CrossSpectrum {
    /// The magnitude-squared coherence |Pxy|²/(Pxx·Pyy) per bin (0 where either PSD is zero).
    pub fn coherence(&self) -> Vec<f64> {
        (0..self.frequency.len())
            .map(|k| {
                let d = self.pxx[k] * self.pyy[k];
                if d > 0.0 {
                    ((self.pxy_re[k] * self.pxy_re[k] + self.pxy_im[k] * self.pxy_im[k]) / d).min(1.0)
                } else {
                    0.0
                }
            })
            .collect()
    }
}

/// The one-sided PSD of a record by Welch's method: segments of `segment` samples (taken as
/// [`segment_length`] gives it) overlapping by half, each with its mean removed and a periodic
/// Hann window, averaged; units of the record squared per unit of frequency (m²/(cycles/m) = m³
/// for a road profile sampled in metres). Returns (frequency, psd), both empty when the record is
/// shorter than 4 samples or the spacing is not positive.
pub fn welch(signal: &[f64], sample_spacing: f64, segment: usize) -> (Vec<f64>, Vec<f64>) {
    let s = estimate(signal, None, sample_spacing, segment);
    (s.frequency, s.pxx)
}

/// Welch's cross-spectrum of two records of the same spacing (the shorter length is used), with
/// both auto-spectra, scaled as [`welch`].
pub fn welch_cross(x: &[f64], y: &[f64], sample_spacing: f64, segment: usize) -> CrossSpectrum {
    let n = x.len().min(y.len());
    estimate(&x[..n], Some(&y[..n]), sample_spacing, segment)
}

fn estimate(x: &[f64], y: Option<&[f64]>, spacing: f64, asked: usize) -> CrossSpectrum {
    let segment = segment_length(asked, x.len());
    let empty = CrossSpectrum { frequency: Vec::new(), pxx: Vec::new(), pyy: Vec::new(), pxy_re: Vec::new(), pxy_im: Vec::new(), segments: 0, segment: 0 };
    if segment == 0 || !(spacing.is_finite() && spacing > 0.0) {
        return empty;
    }
    let bins = segment / 2 + 1;
    let window: Vec<f64> = (0..segment).map(|i| 0.5 - 0.5 * (2.0 * PI * i as f64 / segment as f64).cos()).collect();
    let power: f64 = window.iter().map(|w| w * w).sum();
    let twiddles = Twiddles::new(segment);
    let mut pxx = vec![0.0; bins];
    let mut pyy = vec![0.0; if y.is_some() { bins } else { 0 }];
    let mut pxy_re = pyy.clone();
    let mut pxy_im = pyy.clone();
    let (mut xr, mut xi) = (vec![0.0; segment], vec![0.0; segment]);
    let (mut yr, mut yi) = (vec![0.0; segment], vec![0.0; segment]);
    let prepare = |record: &[f64], re: &mut [f64], im: &mut [f64]| {
        let mean = record.iter().sum::<f64>() / segment as f64;
        for ((r, i), (v, w)) in re.iter_mut().zip(im.iter_mut()).zip(record.iter().zip(&window)) {
            *r = (v - mean) * w;
            *i = 0.0;
        }
        twiddles.transform(re, im);
    };
    let step = segment / 2;
    let mut segments = 0;
    let mut start = 0;
    while start + segment <= x.len() {
        prepare(&x[start..start + segment], &mut xr, &mut xi);
        for k in 0..bins {
            pxx[k] += xr[k] * xr[k] + xi[k] * xi[k];
        }
        if let Some(y) = y {
            prepare(&y[start..start + segment], &mut yr, &mut yi);
            for k in 0..bins {
                pyy[k] += yr[k] * yr[k] + yi[k] * yi[k];
                // conj(X)·Y
                pxy_re[k] += xr[k] * yr[k] + xi[k] * yi[k];
                pxy_im[k] += xr[k] * yi[k] - xi[k] * yr[k];
            }
        }
        segments += 1;
        start += step;
    }
    // Density: Δ/Σw² per segment, averaged; one-sided: the bins strictly between 0 and Nyquist
    // carry their negative-frequency twins too.
    let scale = spacing / (power * segments as f64);
    for series in [&mut pxx, &mut pyy, &mut pxy_re, &mut pxy_im] {
        for (k, v) in series.iter_mut().enumerate() {
            *v *= if k == 0 || k == bins - 1 { scale } else { 2.0 * scale };
        }
    }
    let frequency = (0..bins).map(|k| k as f64 / (segment as f64 * spacing)).collect();
    CrossSpectrum { frequency, pxx, pyy, pxy_re, pxy_im, segments, segment }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The DFT by its definition, O(n²): the independent reference of the FFT.
    fn dft(re: &[f64], im: &[f64]) -> (Vec<f64>, Vec<f64>) {
        let n = re.len();
        (0..n)
            .map(|k| {
                (0..n).fold((0.0, 0.0), |(sr, si), j| {
                    let (s, c) = (-2.0 * PI * ((j * k) % n) as f64 / n as f64).sin_cos();
                    (sr + re[j] * c - im[j] * s, si + re[j] * s + im[j] * c)
                })
            })
            .unzip()
    }

    #[test]
    fn fft_equals_the_direct_dft() {
        let mut rng = crate::inputs::road::SplitMix64::new(5);
        for n in [2usize, 4, 8, 64, 512] {
            let re: Vec<f64> = (0..n).map(|_| rng.next_f64() - 0.5).collect();
            let im: Vec<f64> = (0..n).map(|_| rng.next_f64() - 0.5).collect();
            let (dr, di) = dft(&re, &im);
            let (mut fr, mut fi) = (re.clone(), im.clone());
            fft_in_place(&mut fr, &mut fi);
            for k in 0..n {
                assert!((fr[k] - dr[k]).abs() < 1e-12 * n as f64 && (fi[k] - di[k]).abs() < 1e-12 * n as f64, "n {n}, bin {k}");
            }
        }
        // Anything but a power of two is left alone (in release builds; debug builds assert).
        if !cfg!(debug_assertions) {
            let (mut r, mut i) = (vec![1.0, 2.0, 3.0], vec![0.0; 3]);
            fft_in_place(&mut r, &mut i);
            assert_eq!(r, vec![1.0, 2.0, 3.0]);
        }
    }

    #[test]
    fn welch_keeps_the_variance_and_places_a_sine() {
        // Parseval, on average: the integral of the one-sided PSD of white noise is its variance;
        // and a sine of amplitude a puts a²/2 into the bins around its frequency.
        let mut rng = crate::inputs::road::SplitMix64::new(9);
        let noise: Vec<f64> = (0..1 << 16).map(|_| rng.next_f64() - 0.5).collect();
        let (f, p) = welch(&noise, 0.01, 1024);
        let df = f[1] - f[0];
        let integral: f64 = p.iter().sum::<f64>() * df;
        assert!((integral / (1.0 / 12.0) - 1.0).abs() < 0.02, "{integral}");
        let (a, frequency) = (0.3, 12.5);
        let sine: Vec<f64> = (0..1 << 14).map(|i| a * (2.0 * PI * frequency * i as f64 * 0.01).sin()).collect();
        let (f, p) = welch(&sine, 0.01, 1024);
        let peak = (0..p.len()).fold(0, |b, k| if p[k] > p[b] { k } else { b });
        assert!((f[peak] - frequency).abs() <= f[1]);
        let power: f64 = p.iter().sum::<f64>() * f[1];
        assert!((power / (a * a / 2.0) - 1.0).abs() < 1e-3, "{power}");
    }

    #[test]
    fn coherence_is_one_for_a_filtered_copy_and_near_zero_for_independent_records() {
        let mut rng = crate::inputs::road::SplitMix64::new(11);
        let x: Vec<f64> = (0..1 << 15).map(|_| rng.next_f64() - 0.5).collect();
        let z: Vec<f64> = (0..1 << 15).map(|_| rng.next_f64() - 0.5).collect();
        // y = a moving sum of x: a linear filter, coherence 1 wherever its gain is not zero, but
        // for the sample of x's past that each segment's first sample of y holds (tapered by the
        // window, a few 1e-3 at most).
        let y: Vec<f64> = (0..x.len()).map(|i| x[i] + 0.5 * x[i.saturating_sub(1)]).collect();
        let c = welch_cross(&x, &y, 1.0, 256).coherence();
        assert!(c[1..c.len() - 1].iter().all(|&g| g > 0.99), "{:?}", &c[..4]);
        let c = welch_cross(&x, &z, 1.0, 256);
        assert_eq!(c.segments, 2 * (1 << 15) / 256 - 1);
        // Independent records: the estimate's mean is its bias, about 1/K for K segments.
        let mean = c.coherence().iter().sum::<f64>() / c.frequency.len() as f64;
        assert!(mean < 3.0 / c.segments as f64, "{mean}");
    }

    #[test]
    fn short_records_and_odd_segments_are_handled() {
        assert_eq!(segment_length(1000, 5000), 512);
        assert_eq!(segment_length(4096, 300), 256);
        assert_eq!(segment_length(2, 300), 0);
        assert_eq!(welch(&[1.0, 2.0, 3.0], 0.1, 8), (Vec::new(), Vec::new()));
        let (f, p) = welch(&[1.0, 2.0, 3.0, 4.0, 5.0], 0.5, 4);
        assert_eq!((f.len(), p.len()), (3, 3));
        assert!((f[2] - 1.0).abs() < 1e-15, "the Nyquist bin of a 0.5 spacing is 1");
    }
}
