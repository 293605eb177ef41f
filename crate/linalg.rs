//! The small linear algebra the analyses share: a complex Gaussian elimination for the frequency
//! response and the damped modes' Newton polish, the companion matrix of a quadratic eigenproblem
//! for the state space, the matrix exponential (the exact method's step and the weighting filters'
//! discretisation), and a sort for the short lists of modes and roots.

use crate::error::ModelError;
use nalgebra::{Complex, DMatrix};

type C64 = Complex<f64>;

/// Solves the n×n complex system `a x = b` in place by Gaussian elimination with partial
/// pivoting. Returns false when a pivot vanishes (the matrix is singular in floating point).
pub fn solve_in_place(a: &mut [C64], b: &mut [C64], n: usize) -> bool {
    // |re| + |im| ranks pivots as well as the modulus and needs no square root.
    let size = |z: &C64| z.re.abs() + z.im.abs();
    let scale = a.iter().map(size).fold(0.0, |m, s| if s > m { s } else { m });
    let tiny = scale * 1e-300;
    for col in 0..n {
        let mut pivot = col;
        for r in col + 1..n {
            if size(&a[r * n + col]) > size(&a[pivot * n + col]) {
                pivot = r;
            }
        }
        if size(&a[pivot * n + col]) <= tiny {
            return false;
        }
        if pivot != col {
            for c in 0..n {
                a.swap(col * n + c, pivot * n + c);
            }
            b.swap(col, pivot);
        }
        let inv = C64::new(1.0, 0.0) / a[col * n + col];
        for r in col + 1..n {
            let factor = a[r * n + col] * inv;
            if factor == C64::new(0.0, 0.0) {
                continue;
            }
            for c in col..n {
                let v = a[col * n + c];
                a[r * n + c] -= factor * v;
            }
            let v = b[col];
            b[r] -= factor * v;
        }
    }
    for col in (0..n).rev() {
        let mut s = b[col];
        for c in col + 1..n {
            s -= a[col * n + c] * b[c];
        }
        b[col] = s / a[col * n + col];
    }
    true
}

/// Gaussian elimination with partial pivoting on an n×n complex matrix (row-major) with R
/// right-hand sides (the columns of `b`, one row per equation); the solutions replace `b`. `false`
/// if the matrix is singular in floating point. `solve_in_place` is the one-column case, kept
/// apart for the frequency response's hot loop: written through this generic one it measured
/// twice as slow (0.45 → 0.8 ms for 1000 frequencies natively).
pub fn solve_columns<const R: usize>(a: &mut [C64], b: &mut [[C64; R]], n: usize) -> bool {
    let size = |z: &C64| z.re.abs() + z.im.abs();
    let tiny = a.iter().map(size).fold(0.0, |m, s| if s > m { s } else { m }) * 1e-300;
    for col in 0..n {
        let pivot = (col..n).fold(col, |p, r| if size(&a[r * n + col]) > size(&a[p * n + col]) { r } else { p });
        if !(size(&a[pivot * n + col]) > tiny) {
            return false;
        }
        if pivot != col {
            for c in 0..n {
                a.swap(col * n + c, pivot * n + c);
            }
            b.swap(col, pivot);
        }
        let inv = C64::new(1.0, 0.0) / a[col * n + col];
        for r in col + 1..n {
            let factor = a[r * n + col] * inv;
            for c in col..n {
                let v = a[col * n + c];
                a[r * n + c] -= factor * v;
            }
            let pivot_row = b[col];
            for (x, p) in b[r].iter_mut().zip(pivot_row) {
                *x -= factor * p;
            }
        }
    }
    for col in (0..n).rev() {
        let mut s = b[col];
        for c in col + 1..n {
            let known = b[c];
            for (x, k) in s.iter_mut().zip(known) {
                *x -= a[col * n + c] * k;
            }
        }
        let inv = C64::new(1.0, 0.0) / a[col * n + col];
        b[col] = s.map(|x| x * inv);
    }
    b[..n].iter().flatten().all(|x| x.re.is_finite() && x.im.is_finite())
}

/// The companion matrix [[0, I], [−N⁻¹S, −N⁻¹D]] of the quadratic N s² + D s + S, given N⁻¹.
pub fn companion(stiffness: &DMatrix<f64>, damping: &DMatrix<f64>, inertia_inverse: &DMatrix<f64>) -> DMatrix<f64> {
    let n = stiffness.nrows();
    let mut a = DMatrix::zeros(2 * n, 2 * n);
    for i in 0..n {
        a[(i, n + i)] = 1.0;
    }
    a.view_mut((n, 0), (n, n)).copy_from(&(-(inertia_inverse * stiffness)));
    a.view_mut((n, n), (n, n)).copy_from(&(-(inertia_inverse * damping)));
    a
}

/// Sorts a short slice in place by insertion. The slices sorted here hold at most 14 items, and
/// one shared, non-generic comparison keeps the wasm module small (each `sort_by` closure would
/// bring its own copy of the standard library's sort).
pub fn sort_small<T>(v: &mut [T], key: &dyn Fn(&T) -> f64) {
    for i in 1..v.len() {
        let mut j = i;
        while j > 0 && key(&v[j]).total_cmp(&key(&v[j - 1])).is_lt() {
            v.swap(j, j - 1);
            j -= 1;
        }
    }
}

/// The matrix exponential by scaling and squaring with a degree-18 Taylor polynomial after
/// scaling the 1-norm below 1/4 (truncation error below 1e-28 relative before squaring).
pub fn expm(a: &DMatrix<f64>) -> Result<DMatrix<f64>, ModelError> {
    let n = a.nrows();
    let norm = (0..n).map(|j| a.column(j).iter().map(|v| v.abs()).sum::<f64>()).fold(0.0, f64::max);
    if !norm.is_finite() {
        return Err(ModelError::numerical("matrix exponential", "the matrix has non-finite entries"));
    }
    let squarings = if norm > 0.25 { (norm / 0.25).log2().ceil() as i32 } else { 0 };
    if squarings > 200 {
        return Err(ModelError::numerical("matrix exponential", format!("the step is too long for the model's time scales (‖A·h‖₁ = {})", crate::numfmt::exponential(norm, 3))));
    }
    let scaled = a / 2f64.powi(squarings);
    let mut result = DMatrix::<f64>::identity(n, n);
    let mut term = DMatrix::<f64>::identity(n, n);
    for k in 1..=18 {
        term = &term * &scaled / k as f64;
        result += &term;
    }
    for _ in 0..squarings {
        result = &result * &result;
    }
    if result.iter().all(|v| v.is_finite()) {
        Ok(result)
    } else {
        Err(ModelError::numerical("matrix exponential", "the result overflowed"))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn solves_a_complex_system_with_pivoting() {
        // [[0, 1], [2, i]] x = [1, 2 + i]: the first pivot is zero, so rows swap; x = [1, 1] by hand.
        let mut a = [C64::new(0.0, 0.0), C64::new(1.0, 0.0), C64::new(2.0, 0.0), C64::new(0.0, 1.0)];
        let mut b = [C64::new(1.0, 0.0), C64::new(2.0, 1.0)];
        assert!(solve_in_place(&mut a, &mut b, 2));
        assert!((b[0] - C64::new(1.0, 0.0)).norm() < 1e-15 && (b[1] - C64::new(1.0, 0.0)).norm() < 1e-15);
        let mut singular = [C64::new(1.0, 0.0), C64::new(2.0, 0.0), C64::new(2.0, 0.0), C64::new(4.0, 0.0)];
        assert!(!solve_in_place(&mut singular, &mut [C64::new(1.0, 0.0); 2], 2));
    }

    #[test]
    fn companion_of_one_oscillator_has_its_roots() {
        // m s² + c s + k with m = 2, c = 4, k = 10: s = −1 ± 2i, so trace −2 and determinant 5.
        let a = companion(&DMatrix::from_element(1, 1, 10.0), &DMatrix::from_element(1, 1, 4.0), &DMatrix::from_element(1, 1, 0.5));
        assert_eq!((a.trace(), a.determinant()), (-2.0, 5.0));
    }

    #[test]
    fn sorts_by_key() {
        let mut v = [3.0, -1.0, 2.0, f64::INFINITY, 0.0];
        sort_small(&mut v, &|x| *x);
        assert_eq!(v, [-1.0, 0.0, 2.0, 3.0, f64::INFINITY]);
    }
}
