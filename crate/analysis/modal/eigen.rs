//! The undamped natural modes (paper, eq. 20): the symmetric generalized eigenproblem
//! K φ = ω² M φ of each decoupled group, solved to full relative accuracy across ten decades.

use super::{orient, NaturalMode};
use crate::error::ModelError;
use crate::linalg::sort_small;
use crate::model::assembly::System;
use crate::model::MAX_DOF;
use nalgebra::{DMatrix, DVector};
use std::f64::consts::PI;

/// The ratio of largest to smallest eigenvalue ω² up to which the QR algorithm on A alone is used.
const WIDE_SPREAD: f64 = 1e6;

/// Symmetric generalized eigenproblem K φ = ω² M φ for one block, by Cholesky reduction of M
/// and the symmetric QR algorithm. Returns (ω², shapes as columns) sorted ascending.
pub(crate) fn generalized_symmetric_eigen(k: &DMatrix<f64>, m: &DMatrix<f64>) -> Result<(Vec<f64>, DMatrix<f64>), ModelError> {
    let n = k.nrows();
    let chol = m.clone().cholesky().ok_or_else(|| ModelError::numerical("modal analysis", "the mass matrix is not positive definite"))?;
    let l = chol.l();
    let l_inv = l
        .clone()
        .try_inverse()
        .ok_or_else(|| ModelError::numerical("modal analysis", "the Cholesky factor of M is singular"))?;
    let a = &l_inv * k * l_inv.transpose();
    let a = (&a + a.transpose()) * 0.5;
    if !a.iter().all(|x| x.is_finite()) {
        return Err(ModelError::numerical("modal analysis", "the reduced stiffness matrix is not finite"));
    }
    let solve = |matrix: DMatrix<f64>| {
        nalgebra::SymmetricEigen::try_new(matrix, f64::EPSILON, 10_000)
            .ok_or_else(|| ModelError::numerical("modal analysis", "the symmetric eigen-solver did not converge in 10000 iterations"))
    };
    let direct = solve(a.clone())?;
    // The QR algorithm resolves eigenvalues to about ε·max λ, so a car whose modes span ten
    // decades (a 1e-9 kg·m² axle) loses its slow ones; the inverse matrix resolves those. Each
    // eigenpair is taken from whichever of the two resolves it.
    // Eigenvalues within six decades of each other (three in frequency) are all resolved by the
    // QR algorithm to about 1e6·ε relative, which the refinement below takes to rounding level:
    // the inverse matrix (a second eigen-decomposition) is needed only for wider spreads.
    let (low, high) = direct.eigenvalues.iter().fold((f64::INFINITY, 0.0f64), |(l, h), &v| (l.min(v), h.max(v)));
    let narrow = low > 0.0 && high.is_finite() && high <= WIDE_SPREAD * low;
    let (values, vectors) = match (!narrow).then(|| a.clone().cholesky().map(|c| c.inverse())).flatten() {
        Some(a_inv) => {
            let inverse = solve((&a_inv + a_inv.transpose()) * 0.5)?;
            combine_spectra(&direct, &inverse)
        }
        None => (direct.eigenvalues.iter().copied().collect(), direct.eigenvectors.clone()),
    };
    let eig = refine(&a, &values, &vectors);
    let mut order: Vec<usize> = (0..n).collect();
    sort_small(&mut order, &|&i| eig.eigenvalues[i]);
    let values: Vec<f64> = order.iter().map(|&i| eig.eigenvalues[i]).collect();
    let vectors = l_inv.transpose() * &eig.eigenvectors;
    let shapes = DMatrix::from_fn(n, n, |r, c| vectors[(r, order[c])]);
    Ok((values, shapes))
}

/// Merges the eigenpairs of A and of A⁻¹ (same vectors, reciprocal values), sorted ascending:
/// the large eigenvalues from A, the small ones from A⁻¹, split at the geometric mean of the
/// extremes where both have the same absolute error.
fn combine_spectra(direct: &nalgebra::SymmetricEigen<f64, nalgebra::Dyn>, inverse: &nalgebra::SymmetricEigen<f64, nalgebra::Dyn>) -> (Vec<f64>, DMatrix<f64>) {
    let n = direct.eigenvalues.len();
    let mut d: Vec<usize> = (0..n).collect();
    sort_small(&mut d, &|&i| direct.eigenvalues[i]);
    // Ascending λ = 1/μ is descending μ.
    let mut r: Vec<usize> = (0..n).collect();
    sort_small(&mut r, &|&i| -inverse.eigenvalues[i]);
    let largest = direct.eigenvalues.iter().copied().fold(0.0, f64::max);
    let smallest = 1.0 / inverse.eigenvalues.iter().copied().fold(0.0, f64::max);
    let split = (largest * smallest).sqrt();
    let mut values = Vec::with_capacity(n);
    let mut vectors = DMatrix::zeros(n, n);
    for c in 0..n {
        let from_direct = direct.eigenvalues[d[c]];
        if from_direct >= split || !split.is_finite() {
            values.push(from_direct);
            vectors.set_column(c, &direct.eigenvectors.column(d[c]));
        } else {
            values.push(1.0 / inverse.eigenvalues[r[c]]);
            vectors.set_column(c, &inverse.eigenvectors.column(r[c]));
        }
    }
    (values, vectors)
}

/// Polishes eigenpairs of a symmetric matrix by two steps of shifted inverse iteration, then
/// re-orthonormalises. nalgebra's symmetric QR returns accurate eigenvalues, but for close
/// eigenvalues (the paper's 18.873/18.904 Hz pair) its vectors can carry residuals of 1e-5 relative;
/// after this step they are at rounding level.
fn refine(a: &DMatrix<f64>, values: &[f64], vectors: &DMatrix<f64>) -> nalgebra::SymmetricEigen<f64, nalgebra::Dyn> {
    let n = a.nrows();
    let scale = a.amax().max(f64::MIN_POSITIVE);
    let mut refined = vectors.clone();
    let mut eigenvalues = DVector::from_column_slice(values);
    for c in 0..n {
        // Just above the eigenvalue, relative to it, so the shift stays nearest to its own pair.
        let shift = values[c] + 1e-10 * values[c].abs().max(1e-300 * scale);
        // A − shift·I factorised once on the stack (partial pivoting), solved twice.
        let mut lu = [0.0; MAX_DOF * MAX_DOF];
        for r in 0..n {
            for k in 0..n {
                lu[r * n + k] = a[(r, k)] - if r == k { shift } else { 0.0 };
            }
        }
        let mut pivots = [0usize; MAX_DOF];
        let factored = factor(&mut lu[..n * n], &mut pivots[..n], n);
        let mut x = [0.0; MAX_DOF];
        for (r, v) in x[..n].iter_mut().enumerate() {
            *v = vectors[(r, c)];
        }
        for _ in 0..2 {
            if !factored {
                break;
            }
            let mut y = x;
            substitute(&lu[..n * n], &pivots[..n], &mut y[..n], n);
            let norm = y[..n].iter().map(|v| v * v).sum::<f64>().sqrt();
            if y[..n].iter().all(|v| v.is_finite()) && norm > 0.0 && norm.is_finite() {
                for (xi, yi) in x[..n].iter_mut().zip(&y[..n]) {
                    *xi = yi / norm;
                }
            } else {
                break;
            }
        }
        for r in 0..n {
            refined[(r, c)] = x[r];
        }
    }
    // Gram–Schmidt, twice for safety, keeping each vector's direction.
    for _ in 0..2 {
        for c in 0..n {
            for d in 0..c {
                let dot: f64 = (0..n).map(|r| refined[(r, d)] * refined[(r, c)]).sum();
                for r in 0..n {
                    refined[(r, c)] -= refined[(r, d)] * dot;
                }
            }
            let norm = refined.column(c).norm();
            if norm > 0.0 {
                for r in 0..n {
                    refined[(r, c)] /= norm;
                }
            }
        }
    }
    for c in 0..n {
        let x = refined.column(c);
        eigenvalues[c] = x.dot(&(a * x));
    }
    nalgebra::SymmetricEigen { eigenvectors: refined, eigenvalues }
}

/// LU factorisation with partial pivoting of an n×n row-major matrix in place; `false` if a pivot
/// is exactly zero (the shifted matrix is singular in floating point).
fn factor(lu: &mut [f64], pivots: &mut [usize], n: usize) -> bool {
    for col in 0..n {
        let p = (col..n).fold(col, |p, r| if lu[r * n + col].abs() > lu[p * n + col].abs() { r } else { p });
        pivots[col] = p;
        if lu[p * n + col] == 0.0 {
            return false;
        }
        if p != col {
            for k in 0..n {
                lu.swap(col * n + k, p * n + k);
            }
        }
        let inv = 1.0 / lu[col * n + col];
        for r in col + 1..n {
            let f = lu[r * n + col] * inv;
            lu[r * n + col] = f;
            for k in col + 1..n {
                lu[r * n + k] -= f * lu[col * n + k];
            }
        }
    }
    true
}

/// Solves with a factorisation from [`factor`], in place.
fn substitute(lu: &[f64], pivots: &[usize], x: &mut [f64], n: usize) {
    // Every row exchange first (the stored multipliers are in the final row order), then L.
    for col in 0..n {
        x.swap(col, pivots[col]);
    }
    for col in 0..n {
        for r in col + 1..n {
            x[r] -= lu[r * n + col] * x[col];
        }
    }
    for col in (0..n).rev() {
        for k in col + 1..n {
            x[col] -= lu[col * n + k] * x[k];
        }
        x[col] /= lu[col * n + col];
    }
}

/// The undamped natural modes of every group, ascending by frequency.
///
/// The paper's car against its printed table (section 3), which an exact eigen-solution matches to
/// about 0.15 %:
///
/// ```
/// use fullcar::analysis::modal::natural_modes;
/// use fullcar::{Parameters, System};
/// let modes = natural_modes(&System::new(&Parameters::default()).unwrap()).unwrap();
/// // Printed, Hz: group 1 (bounce and pitch) 1.795, 3.869, 11.290, 11.446; group 2 (roll) 2.129,
/// // 18.873, 18.904; here in ascending order with their groups.
/// let printed = [(1.795, 1), (2.129, 2), (3.869, 1), (11.290, 1), (11.446, 1), (18.873, 2), (18.904, 2)];
/// assert_eq!(modes.len(), printed.len());
/// for (mode, (hz, group)) in modes.iter().zip(printed) {
///     assert!((mode.frequency_hz / hz - 1.0).abs() < 2e-3, "{} Hz against the printed {hz} Hz", mode.frequency_hz);
///     assert_eq!(mode.group, group);
/// }
/// ```
pub fn natural_modes(system: &System) -> Result<Vec<NaturalMode>, ModelError> {
    let mut modes = Vec::with_capacity(MAX_DOF);
    for (g, idx) in system.groups.iter().enumerate() {
        let k = System::block(&system.stiffness, idx);
        let m = System::block(&system.mass, idx);
        let (values, shapes) = generalized_symmetric_eigen(&k, &m)?;
        for (c, &w2) in values.iter().enumerate() {
            if !(w2 > 0.0) || !w2.is_finite() {
                return Err(ModelError::numerical(
                    "modal analysis",
                    format!("eigenvalue ω² = {} of group {} is not positive: the stiffness matrix is not positive definite", crate::numfmt::number(w2), g + 1),
                ));
            }
            let mut shape = [0.0; MAX_DOF];
            for (r, &i) in idx.iter().enumerate() {
                shape[i] = shapes[(r, c)];
            }
            orient(&mut shape);
            let omega = w2.sqrt();
            modes.push(NaturalMode { group: g + 1, frequency_hz: omega / (2.0 * PI), omega, shape });
        }
    }
    sort_small(&mut modes, &|m| m.frequency_hz);
    Ok(modes)
}
