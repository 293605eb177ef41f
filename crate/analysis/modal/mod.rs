//! Modal analysis: undamped natural frequencies and mass-normalised modes (paper, eq. 20), the
//! paper's own matrix iteration with sweeping as an independent second solver, and the damped
//! modes from the eigenvalues of the state-space matrix.

pub mod identity;

pub use identity::{mode_table, IdentifiedMode, ModeTable};

use crate::model::assembly::System;
use crate::error::ModelError;
use crate::model::DOF;
use nalgebra::{Complex, DMatrix, DVector};
use std::f64::consts::PI;

/// A complex root for a message: `-1.234e0 + 5.678e1i`.
fn complex_text(s: &Complex<f64>) -> String {
    let sign = if s.im < 0.0 { '-' } else { '+' };
    format!("{} {sign} {}i", crate::text::numfmt::exponential(s.re, 4), crate::text::numfmt::exponential(s.im.abs(), 4))
}

/// Sorts a short slice in place by insertion. The slices sorted here hold at most 14 items, and
/// one shared, non-generic comparison keeps the wasm module small (each `sort_by` closure would
/// bring its own copy of the standard library's sort).
pub(crate) fn sort_small<T>(v: &mut [T], key: &dyn Fn(&T) -> f64) {
    for i in 1..v.len() {
        let mut j = i;
        while j > 0 && key(&v[j]).total_cmp(&key(&v[j - 1])).is_lt() {
            v.swap(j, j - 1);
            j -= 1;
        }
    }
}

/// One undamped natural mode.
#[derive(Debug, Clone, PartialEq)]
pub struct NaturalMode {
    /// Decoupled group, 1 (bounce–pitch) or 2 (roll).
    pub group: usize,
    /// Natural frequency, Hz.
    pub frequency_hz: f64,
    /// Circular natural frequency, rad/s.
    pub omega: f64,
    /// Mass-normalised shape (φᵀMφ = 1) in coordinate order; largest component positive.
    pub shape: [f64; DOF],
}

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
    let (values, vectors) = match a.clone().cholesky().map(|c| c.inverse()) {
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
        let shifted = a - DMatrix::<f64>::identity(n, n) * shift;
        let lu = shifted.lu();
        let mut x = vectors.column(c).into_owned();
        for _ in 0..2 {
            match lu.solve(&x) {
                Some(y) if y.iter().all(|v| v.is_finite()) && y.norm() > 0.0 => x = &y / y.norm(),
                _ => break,
            }
        }
        refined.set_column(c, &x);
    }
    // Gram–Schmidt, twice for safety, keeping each vector's direction.
    for _ in 0..2 {
        for c in 0..n {
            let mut x = refined.column(c).into_owned();
            for d in 0..c {
                let q = refined.column(d).into_owned();
                x -= &q * q.dot(&x);
            }
            let norm = x.norm();
            if norm > 0.0 {
                refined.set_column(c, &(x / norm));
            }
        }
    }
    for c in 0..n {
        let x = refined.column(c);
        eigenvalues[c] = x.dot(&(a * x));
    }
    nalgebra::SymmetricEigen { eigenvectors: refined, eigenvalues }
}

/// Flips a shape so that its largest-magnitude component is positive.
fn orient(shape: &mut [f64]) {
    let mut best = 0.0f64;
    for &v in shape.iter() {
        if v.abs() > best.abs() + 1e-12 * best.abs().max(1e-300) {
            best = v;
        }
    }
    if best < 0.0 {
        for v in shape.iter_mut() {
            *v = -*v;
        }
    }
}

/// The undamped natural modes of every group, ascending by frequency.
pub fn natural_modes(system: &System) -> Result<Vec<NaturalMode>, ModelError> {
    let mut modes = Vec::with_capacity(DOF);
    for (g, idx) in system.groups.iter().enumerate() {
        let k = System::block(&system.stiffness, idx);
        let m = System::block(&system.mass, idx);
        let (values, shapes) = generalized_symmetric_eigen(&k, &m)?;
        for (c, &w2) in values.iter().enumerate() {
            if !(w2 > 0.0) || !w2.is_finite() {
                return Err(ModelError::numerical(
                    "modal analysis",
                    format!("eigenvalue ω² = {} of group {} is not positive: the stiffness matrix is not positive definite", crate::text::numfmt::number(w2), g + 1),
                ));
            }
            let mut shape = [0.0; DOF];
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

/// One mode found by matrix iteration, with its convergence history.
#[derive(Debug, Clone, PartialEq)]
pub struct IteratedMode {
    /// Group, 1 or 2.
    pub group: usize,
    /// Order within the group, from the lowest (1).
    pub order: usize,
    /// Natural frequency, Hz.
    pub frequency_hz: f64,
    /// Mass-normalised shape, coordinate order.
    pub shape: [f64; DOF],
    /// Iterations used.
    pub iterations: usize,
    /// Whether the tolerance was met.
    pub converged: bool,
    /// The frequency estimate (Hz, Rayleigh quotient) after each iteration, thinned to at most
    /// `HISTORY_LIMIT` entries (all early ones, then evenly spaced, always the last).
    pub history: Vec<(usize, f64)>,
}

/// Settings of the matrix iteration.
#[derive(Debug, Clone, Copy)]
pub struct IterationSettings {
    /// Stop when the relative change of the shape between iterations falls below this.
    pub tolerance: f64,
    /// Give up after this many iterations per mode.
    pub max_iterations: usize,
}

impl Default for IterationSettings {
    fn default() -> Self {
        IterationSettings { tolerance: 1e-10, max_iterations: 200_000 }
    }
}

/// Most iterations per mode a caller may ask for.
pub const MAX_ITERATIONS: usize = 1_000_000;

impl IterationSettings {
    /// Settings from a caller's options, each defaulted when absent, validated.
    pub fn from_options(tolerance: Option<f64>, max_iterations: Option<f64>) -> Result<Self, ModelError> {
        let defaults = IterationSettings::default();
        let max_iterations = match max_iterations {
            None => defaults.max_iterations,
            // Only whole numbers in range convert; anything else keeps its value for the message.
            Some(n) if n.fract() == 0.0 && (1.0..=MAX_ITERATIONS as f64).contains(&n) => n as usize,
            Some(n) => return Err(max_iterations_error(n)),
        };
        let settings = IterationSettings { tolerance: tolerance.unwrap_or(defaults.tolerance), max_iterations };
        settings.validate()?;
        Ok(settings)
    }

    /// Checks the tolerance (in (0, 1)) and the iteration limit (1 to [`MAX_ITERATIONS`]).
    pub fn validate(&self) -> Result<(), ModelError> {
        if !(self.tolerance > 0.0 && self.tolerance < 1.0) {
            return Err(ModelError::option("tolerance", self.tolerance, "a number in (0, 1)"));
        }
        if self.max_iterations == 0 || self.max_iterations > MAX_ITERATIONS {
            return Err(max_iterations_error(self.max_iterations as f64));
        }
        Ok(())
    }
}

fn max_iterations_error(n: f64) -> ModelError {
    ModelError::option("maxIterations", n, format!("an integer from 1 to {MAX_ITERATIONS}"))
}

/// Most history entries kept per mode.
pub const HISTORY_LIMIT: usize = 200;

/// The paper's method (section 3): matrix iteration on the dynamical matrix D = K⁻¹M, which
/// converges to the lowest mode, then sweeping: D ← D·S with S = I − φφᵀM/(φᵀMφ) removes the
/// modes found so far. Each group is iterated separately, as the paper does with eq. (20a, b).
pub fn matrix_iteration(system: &System, settings: IterationSettings) -> Result<Vec<IteratedMode>, ModelError> {
    settings.validate()?;
    let mut out = Vec::new();
    for (g, idx) in system.groups.iter().enumerate() {
        let n = idx.len();
        let k = System::block(&system.stiffness, idx);
        let m = System::block(&system.mass, idx);
        let k_inv = k
            .clone()
            .lu()
            .try_inverse()
            .ok_or_else(|| ModelError::numerical("matrix iteration", format!("the stiffness matrix of group {} is singular", g + 1)))?;
        let dynamical = &k_inv * &m;
        let mut sweep = DMatrix::<f64>::identity(n, n);
        // The modes found so far in this group, mass-normalised, with M·φ.
        let mut found: Vec<(Vec<f64>, Vec<f64>)> = Vec::new();
        for order in 1..=n {
            let d = &dynamical * &sweep;
            // Start from a vector with every component, then sweep it.
            let mut x = &sweep * DVector::from_fn(n, |i, _| 1.0 + 0.1 * i as f64);
            normalise_max(&mut x);
            let mut history = Vec::new();
            let mut converged = false;
            let mut iterations = 0;
            let mut thinning = 1usize;
            // Plain arrays in the loop: thousands of iterations for the close pairs, no allocation.
            let dflat: Vec<f64> = (0..n * n).map(|e| d[(e / n, e % n)]).collect();
            let kflat: Vec<f64> = (0..n * n).map(|e| k[(e / n, e % n)]).collect();
            let mflat: Vec<f64> = (0..n * n).map(|e| m[(e / n, e % n)]).collect();
            let quadratic = |a: &[f64], x: &[f64]| -> f64 { (0..n).map(|r| x[r] * (0..n).map(|c| a[r * n + c] * x[c]).sum::<f64>()).sum() };
            let mut cur = [0.0f64; DOF];
            let mut nxt = [0.0f64; DOF];
            cur[..n].copy_from_slice(x.as_slice());
            for it in 1..=settings.max_iterations {
                iterations = it;
                for r in 0..n {
                    let row = &dflat[r * n..(r + 1) * n];
                    nxt[r] = row.iter().zip(&cur[..n]).map(|(a, b)| a * b).sum();
                }
                // Sweep the iterate too: exact arithmetic makes this redundant after D·S, but in
                // floating point it keeps rounding from reviving the modes already found.
                for (phi, m_phi) in &found {
                    let c: f64 = m_phi.iter().zip(&nxt[..n]).map(|(a, b)| a * b).sum();
                    for r in 0..n {
                        nxt[r] -= c * phi[r];
                    }
                }
                let mut big = 0.0f64;
                for &v in &nxt[..n] {
                    if v.abs() > big.abs() {
                        big = v;
                    }
                }
                if big == 0.0 || !big.is_finite() {
                    return Err(ModelError::numerical("matrix iteration", "the iterate vanished"));
                }
                let mut change = 0.0f64;
                for r in 0..n {
                    nxt[r] /= big;
                    change = change.max((nxt[r] - cur[r]).abs());
                }
                std::mem::swap(&mut cur, &mut nxt);
                if it <= 50 || it % thinning == 0 {
                    // The Rayleigh quotient, only where the history keeps a point.
                    let w2 = quadratic(&kflat, &cur[..n]) / quadratic(&mflat, &cur[..n]);
                    history.push((it, w2.max(0.0).sqrt() / (2.0 * PI)));
                    if history.len() >= HISTORY_LIMIT {
                        // Keep the first 50, then every other of the rest, and double the spacing.
                        let tail: Vec<(usize, f64)> = history.split_off(50).into_iter().step_by(2).collect();
                        history.extend(tail);
                        thinning *= 2;
                    }
                }
                if change < settings.tolerance {
                    converged = true;
                    break;
                }
            }
            let x = DVector::from_column_slice(&cur[..n]);
            let w2 = rayleigh(&k, &m, &x);
            let frequency_hz = w2.max(0.0).sqrt() / (2.0 * PI);
            if history.last().map(|h| h.0) != Some(iterations) {
                history.push((iterations, frequency_hz));
            }
            let modal_mass = (x.transpose() * &m * &x)[(0, 0)];
            let scaled = &x / modal_mass.sqrt();
            let mut shape = [0.0; DOF];
            for (r, &i) in idx.iter().enumerate() {
                shape[i] = scaled[r];
            }
            orient(&mut shape);
            // Sweeping matrix: removes the component along the mode just found.
            let phi = &scaled;
            found.push((phi.iter().copied().collect(), (&m * phi).iter().copied().collect()));
            sweep = &sweep - (phi * (phi.transpose() * &m)) * &sweep;
            out.push(IteratedMode { group: g + 1, order, frequency_hz, shape, iterations, converged, history });
        }
    }
    sort_small(&mut out, &|m| m.frequency_hz);
    Ok(out)
}

fn normalise_max(x: &mut DVector<f64>) -> f64 {
    let mut big = 0.0f64;
    for v in x.iter() {
        if v.abs() > big.abs() {
            big = *v;
        }
    }
    if big != 0.0 {
        *x /= big;
    }
    big
}

fn rayleigh(k: &DMatrix<f64>, m: &DMatrix<f64>, x: &DVector<f64>) -> f64 {
    (x.transpose() * k * x)[(0, 0)] / (x.transpose() * m * x)[(0, 0)]
}

/// One damped mode: a pair of complex-conjugate eigenvalues of the state matrix, or one real one.
#[derive(Debug, Clone, PartialEq)]
pub struct DampedMode {
    /// Group, 1 or 2.
    pub group: usize,
    /// Eigenvalue s = σ + iω_d (the one with ω_d ≥ 0).
    pub real: f64,
    /// Imaginary part ω_d ≥ 0, rad/s.
    pub imag: f64,
    /// |s|/2π: the undamped natural frequency of this mode, Hz.
    pub natural_frequency_hz: f64,
    /// ω_d/2π, Hz; 0 for a non-oscillating (overdamped) root.
    pub damped_frequency_hz: f64,
    /// ζ = −σ/|s|.
    pub damping_ratio: f64,
    /// Whether the root is part of an oscillating pair.
    pub oscillatory: bool,
}

/// The companion matrix [[0, I], [−N⁻¹S, −N⁻¹D]] of the quadratic N s² + D s + S, given N⁻¹.
pub(crate) fn companion(stiffness: &DMatrix<f64>, damping: &DMatrix<f64>, inertia_inverse: &DMatrix<f64>) -> DMatrix<f64> {
    let n = stiffness.nrows();
    let mut a = DMatrix::zeros(2 * n, 2 * n);
    for i in 0..n {
        a[(i, n + i)] = 1.0;
    }
    a.view_mut((n, 0), (n, n)).copy_from(&(-(inertia_inverse * stiffness)));
    a.view_mut((n, n), (n, n)).copy_from(&(-(inertia_inverse * damping)));
    a
}

/// The state matrix [[0, I], [−M⁻¹K, −M⁻¹C]] of one group.
pub fn state_matrix(system: &System, idx: &[usize]) -> Result<DMatrix<f64>, ModelError> {
    let k = System::block(&system.stiffness, idx);
    let c = System::block(&system.damping, idx);
    let m = System::block(&system.mass, idx);
    let m_inv = m.try_inverse().ok_or_else(|| ModelError::numerical("state matrix", "the mass matrix is singular"))?;
    Ok(companion(&k, &c, &m_inv))
}

/// Eigenvalues of a square matrix by balancing (a diagonal similarity that evens out the scales of
/// displacements and velocities) and the real Schur form.
fn eigenvalues(mut a: DMatrix<f64>) -> Result<Vec<Complex<f64>>, String> {
    nalgebra::linalg::balancing::balance_parlett_reinsch(&mut a);
    let scale = a.amax().max(f64::MIN_POSITIVE);
    let schur = nalgebra::Schur::try_new(a, 1e-14 * scale, 100_000).ok_or("the Schur decomposition did not converge")?;
    Ok(schur.complex_eigenvalues().iter().copied().collect())
}

/// The 2n roots of det(s²M + sC + K) = 0 of one group, those with Im s ≥ 0 returned.
///
/// The usual linearisation [[0, I], [−M⁻¹K, −M⁻¹C]] finds the large roots to full relative
/// accuracy but the small ones only to about ε·max|s|; the reversed one in μ = 1/s,
/// [[0, I], [−K⁻¹M, −K⁻¹C]], does the opposite. A car with a tiny mass or a huge damper has roots
/// ten decades apart, so each root is taken from the linearisation that resolves it.
fn group_roots(system: &System, idx: &[usize]) -> Result<Vec<Complex<f64>>, String> {
    let k = System::block(&system.stiffness, idx);
    let c = System::block(&system.damping, idx);
    let m = System::block(&system.mass, idx);
    let m_inv = m.clone().try_inverse().ok_or("the mass matrix is singular")?;
    let k_inv = k.clone().try_inverse().ok_or("the stiffness matrix is singular")?;
    let mut direct = eigenvalues(companion(&k, &c, &m_inv))?;
    let mut reversed: Vec<Complex<f64>> = eigenvalues(companion(&m, &c, &k_inv))?
        .into_iter()
        .map(|mu| if mu.norm() > 0.0 { Complex::new(1.0, 0.0) / mu } else { Complex::new(f64::INFINITY, 0.0) })
        .collect();
    // By modulus; a conjugate pair has one modulus, so both of its members come from one list.
    sort_small(&mut direct, &|z| z.norm());
    sort_small(&mut reversed, &|z| z.norm());
    if direct.len() != reversed.len() {
        return Err("the two linearisations disagree on the number of roots".into());
    }
    // Split where the direct form's absolute error ε·max|s| matches the reversed form's ε/min|μ|.
    let largest = direct.last().map_or(1.0, |z| z.norm());
    let smallest = reversed.iter().map(|z| z.norm()).find(|v| *v > 0.0).unwrap_or(1.0);
    let split = (largest * smallest).sqrt();
    let roots = direct
        .iter()
        .zip(&reversed)
        .map(|(d, r)| if d.norm() >= split || !r.norm().is_finite() { *d } else { *r })
        .filter(|z| z.im >= 0.0)
        .collect();
    Ok(roots)
}

/// The eigenvalues of every group's usual state matrix, unpolished: accurate for the large roots,
/// which are all that step-size limits need. Cheaper than `damped_modes`.
pub fn state_eigenvalues(system: &System) -> Result<Vec<Complex<f64>>, ModelError> {
    let mut out = Vec::new();
    for (g, idx) in system.groups.iter().enumerate() {
        let a = state_matrix(system, idx)?;
        out.extend(eigenvalues(a).map_err(|reason| ModelError::numerical("state-matrix eigenvalues", format!("group {}: {reason}", g + 1)))?);
    }
    Ok(out)
}

/// Polishes state-matrix eigenvalues as roots of det(s²M + sC + K) = 0 by Newton's method,
/// s ← s − 1/tr(Q(s)⁻¹Q′(s)). The Schur form is accurate to about ε‖A‖, which is far too coarse for
/// the slow roots of a badly scaled car (a tiny mass beside a stiff tyre); Newton restores their
/// relative accuracy. A polish that would move a root by more than 1e-3 of itself, or onto
/// another root, is not kept.
fn polish_roots(system: &System, idx: &[usize], estimates: &[Complex<f64>], scale: f64) -> Vec<Complex<f64>> {
    let n = idx.len();
    let entry = |m: &crate::model::assembly::Mat7, r: usize, c: usize| m[(idx[r], idx[c])];
    let newton_step = |s: Complex<f64>| -> Option<Complex<f64>> {
        let q: Vec<Complex<f64>> = (0..n * n)
            .map(|e| {
                let (r, c) = (e / n, e % n);
                s * s * entry(&system.mass, r, c) + s * entry(&system.damping, r, c) + entry(&system.stiffness, r, c)
            })
            .collect();
        let mut trace = Complex::new(0.0, 0.0);
        for c in 0..n {
            let mut a = q.clone();
            let mut b: Vec<Complex<f64>> = (0..n).map(|r| s * 2.0 * entry(&system.mass, r, c) + entry(&system.damping, r, c)).collect();
            if !crate::analysis::frf::solve_in_place(&mut a, &mut b, n) {
                return None;
            }
            trace += b[c];
        }
        let step = Complex::new(1.0, 0.0) / trace;
        (step.re.is_finite() && step.im.is_finite()).then_some(step)
    };
    let mut roots: Vec<Complex<f64>> = estimates
        .iter()
        .map(|&s0| {
            let mut s = s0;
            for _ in 0..8 {
                match newton_step(s) {
                    Some(step) if step.norm() <= 1e-12 * s.norm() => {
                        s -= step;
                        break;
                    }
                    Some(step) => s -= step,
                    None => break,
                }
            }
            if (s - s0).norm() <= 1e-3 * s0.norm() + 1e-12 * scale && s.re.is_finite() && s.im.is_finite() {
                Complex::new(s.re, s.im.max(0.0))
            } else {
                s0
            }
        })
        .collect();
    // Two estimates polished onto one root: keep the Schur values of both.
    for i in 0..roots.len() {
        for j in i + 1..roots.len() {
            if (roots[i] - roots[j]).norm() <= 1e-9 * roots[i].norm() && (estimates[i] - estimates[j]).norm() > 1e-9 * estimates[i].norm() {
                roots[i] = estimates[i];
                roots[j] = estimates[j];
            }
        }
    }
    roots
}

/// Damped modes of every group from the state-matrix eigenvalues, ascending by natural frequency.
pub fn damped_modes(system: &System) -> Result<Vec<DampedMode>, ModelError> {
    let mut out = Vec::new();
    for (g, idx) in system.groups.iter().enumerate() {
        let roots = group_roots(system, idx).map_err(|reason| ModelError::numerical("damped modes", format!("group {}: {reason}", g + 1)))?;
        let scale = roots.iter().map(|s| s.norm()).fold(1.0, f64::max);
        let roots = polish_roots(system, idx, &roots, scale);
        for s in roots.iter() {
            if s.re > 1e-6 * s.norm() {
                return Err(ModelError::numerical(
                    "damped modes",
                    format!("group {} has a root {} with a positive real part, impossible for passive springs and dampers: the car's time scales are too far apart for double precision", g + 1, complex_text(s)),
                ));
            }
            let modulus = s.norm();
            if !modulus.is_finite() || modulus == 0.0 {
                return Err(ModelError::numerical("damped modes", format!("eigenvalue {} of group {} is degenerate", complex_text(s), g + 1)));
            }
            let oscillatory = s.im > 1e-9 * modulus;
            out.push(DampedMode {
                group: g + 1,
                real: s.re,
                imag: if oscillatory { s.im } else { 0.0 },
                natural_frequency_hz: modulus / (2.0 * PI),
                damped_frequency_hz: if oscillatory { s.im / (2.0 * PI) } else { 0.0 },
                damping_ratio: -s.re / modulus,
                oscillatory,
            });
        }
    }
    sort_small(&mut out, &|m| m.natural_frequency_hz);
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::params::Parameters;

    /// Paper, section 3: printed natural frequencies, Hz.
    const PAPER_GROUP_1: [f64; 4] = [1.795, 3.869, 11.290, 11.446];
    const PAPER_GROUP_2: [f64; 3] = [2.129, 18.873, 18.904];

    fn system() -> System {
        System::new(&Parameters::default()).unwrap()
    }

    #[test]
    fn reproduces_the_papers_table_within_0_2_percent() {
        let modes = natural_modes(&system()).unwrap();
        let g1: Vec<f64> = modes.iter().filter(|m| m.group == 1).map(|m| m.frequency_hz).collect();
        let g2: Vec<f64> = modes.iter().filter(|m| m.group == 2).map(|m| m.frequency_hz).collect();
        for (ours, paper) in g1.iter().zip(PAPER_GROUP_1).chain(g2.iter().zip(PAPER_GROUP_2)) {
            assert!((ours - paper).abs() / paper < 2e-3, "{ours} vs paper {paper}");
        }
        assert_eq!((g1.len(), g2.len()), (4, 3));
    }

    #[test]
    fn modes_are_mass_orthonormal_with_small_residual() {
        let sys = system();
        let modes = natural_modes(&sys).unwrap();
        for a in &modes {
            let phi = nalgebra::SVector::<f64, 7>::from_row_slice(&a.shape);
            let residual = (sys.stiffness * phi - sys.mass * phi * a.omega * a.omega).norm();
            assert!(residual < 1e-8 * (sys.stiffness * phi).norm(), "residual {residual}");
            for b in &modes {
                let psi = nalgebra::SVector::<f64, 7>::from_row_slice(&b.shape);
                let product = (phi.transpose() * sys.mass * psi)[(0, 0)];
                let expected = if std::ptr::eq(a, b) { 1.0 } else { 0.0 };
                assert!((product - expected).abs() < 1e-9, "{product}");
            }
        }
    }

    #[test]
    fn roll_group_with_a_rigid_body_has_the_closed_form_axle_roll_frequencies() {
        // Closed form: with the body's roll inertia huge, γ stays 0 and each axle rolls alone on
        // its tyres and springs: ω² = 2(k1 + k2)B²/I1 at the front, 2(k1 + k3)B²/I2 at the rear.
        let p = Parameters { I3: 1e12, I2: 37.0, ..Parameters::default() };
        let modes = natural_modes(&System::new(&p).unwrap()).unwrap();
        let roll: Vec<f64> = modes.iter().filter(|m| m.group == 2).map(|m| m.omega).collect();
        let front = (2.0 * (p.k1 + p.k2) * p.B * p.B / p.I1).sqrt();
        let rear = (2.0 * (p.k1 + p.k3) * p.B * p.B / p.I2).sqrt();
        for expected in [front, rear] {
            assert!(roll.iter().any(|w| (w - expected).abs() < 1e-6 * expected), "{expected} not in {roll:?}");
        }
    }

    #[test]
    fn matrix_iteration_agrees_with_the_eigen_solver() {
        let sys = system();
        let exact = natural_modes(&sys).unwrap();
        let iterated = matrix_iteration(&sys, IterationSettings::default()).unwrap();
        assert_eq!(exact.len(), iterated.len());
        for (e, i) in exact.iter().zip(&iterated) {
            assert_eq!(e.group, i.group);
            assert!((e.frequency_hz - i.frequency_hz).abs() / e.frequency_hz < 1e-6, "{} vs {}", e.frequency_hz, i.frequency_hz);
            assert!(i.converged, "mode {} of group {} after {} iterations", i.order, i.group, i.iterations);
            let dot: f64 = e.shape.iter().zip(&i.shape).map(|(a, b)| a * b).sum::<f64>();
            let norm_e: f64 = e.shape.iter().map(|a| a * a).sum::<f64>().sqrt();
            let norm_i: f64 = i.shape.iter().map(|a| a * a).sum::<f64>().sqrt();
            assert!((dot.abs() / (norm_e * norm_i) - 1.0).abs() < 1e-6);
            assert!(i.history.len() <= HISTORY_LIMIT + 1);
        }
    }

    #[test]
    fn damped_modes_are_stable_and_reduce_to_the_undamped_ones() {
        let p = Parameters::default();
        let undamped = natural_modes(&System::new(&p).unwrap()).unwrap();
        let damped = damped_modes(&System::new(&p).unwrap()).unwrap();
        assert_eq!(damped.len(), 7);
        for d in &damped {
            assert!(d.oscillatory && d.real < 0.0, "{d:?}");
            assert!(d.damping_ratio > 0.0 && d.damping_ratio < 1.0);
        }
        // The body-bounce mode moves little with ride damping of ζ ≈ 0.2.
        assert!((damped[0].natural_frequency_hz - undamped[0].frequency_hz).abs() / undamped[0].frequency_hz < 0.03);
        let none = damped_modes(&System::new(&p.undamped()).unwrap()).unwrap();
        for (u, d) in undamped.iter().zip(&none) {
            assert!((u.frequency_hz - d.damped_frequency_hz).abs() < 1e-7 * u.frequency_hz);
            assert!(d.damping_ratio.abs() < 1e-7);
        }
    }

    #[test]
    fn single_oscillator_damping_ratio_matches_closed_form() {
        // With springs of 1 N/m and no suspension damping the front axle bounces alone on its
        // tyres: a single oscillator, ζ = c/(2√(k m)) with k = 2k1, c = 2c1, m = m1.
        let p = Parameters { k2: 1.0, k3: 1.0, c2: 0.0, c3: 0.0, c1: 500.0, ..Parameters::default() };
        let damped = damped_modes(&System::new(&p).unwrap()).unwrap();
        // Front axle bounce: k = 2k1 (+ 2k2 ≈ 0), c = 2c1, m = m1.
        let k = 2.0 * p.k1 + 2.0 * p.k2;
        let zeta = 2.0 * p.c1 / (2.0 * (k * p.m1).sqrt());
        let wn = (k / p.m1).sqrt() / (2.0 * PI);
        let found = damped.iter().find(|d| d.group == 1 && (d.natural_frequency_hz - wn).abs() < 0.01 * wn);
        let found = found.expect("axle hop mode");
        assert!((found.damping_ratio - zeta).abs() < 1e-3, "{} vs {}", found.damping_ratio, zeta);
    }
}
