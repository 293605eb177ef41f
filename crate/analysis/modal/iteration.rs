//! The paper's method (section 3): matrix iteration on the dynamical matrix with sweeping, per
//! group, with its convergence history: an independent check of the eigen-solver.

use super::orient;
use crate::error::ModelError;
use crate::linalg::sort_small;
use crate::model::assembly::System;
use crate::model::MAX_DOF;
use nalgebra::{DMatrix, DVector};
use std::f64::consts::PI;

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
    pub shape: [f64; MAX_DOF],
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
        out.extend(iterate_group(system, g + 1, idx, settings)?);
    }
    sort_small(&mut out, &|m| m.frequency_hz);
    Ok(out)
}

/// Every mode of one group, lowest first, each found on the dynamical matrix swept of the ones before.
fn iterate_group(system: &System, group: usize, idx: &[usize], settings: IterationSettings) -> Result<Vec<IteratedMode>, ModelError> {
    let n = idx.len();
    let k = System::block(&system.stiffness, idx);
    let m = System::block(&system.mass, idx);
    let k_inv = k
        .clone()
        .lu()
        .try_inverse()
        .ok_or_else(|| ModelError::numerical("matrix iteration", format!("the stiffness matrix of group {group} is singular")))?;
    let dynamical = &k_inv * &m;
    let mut sweep = DMatrix::<f64>::identity(n, n);
    // The modes found so far in this group, mass-normalised, with M·φ.
    let mut found: Vec<(Vec<f64>, Vec<f64>)> = Vec::new();
    let mut out = Vec::with_capacity(n);
    for order in 1..=n {
        // Start from a vector with every component, then sweep it.
        let mut start = &sweep * DVector::from_fn(n, |i, _| 1.0 + 0.1 * i as f64);
        normalise_max(&mut start);
        let run = power_iteration(&(&dynamical * &sweep), &k, &m, &found, start.as_slice(), settings)?;
        let x = DVector::from_column_slice(&run.vector);
        let frequency_hz = rayleigh(&k, &m, &x).max(0.0).sqrt() / (2.0 * PI);
        let mut history = run.history;
        if history.last().map(|h| h.0) != Some(run.iterations) {
            history.push((run.iterations, frequency_hz));
        }
        let modal_mass = (x.transpose() * &m * &x)[(0, 0)];
        let phi = &x / modal_mass.sqrt();
        let mut shape = [0.0; MAX_DOF];
        for (r, &i) in idx.iter().enumerate() {
            shape[i] = phi[r];
        }
        orient(&mut shape);
        // Sweeping matrix: removes the component along the mode just found.
        found.push((phi.iter().copied().collect(), (&m * &phi).iter().copied().collect()));
        sweep = &sweep - (&phi * (phi.transpose() * &m)) * &sweep;
        out.push(IteratedMode { group, order, frequency_hz, shape, iterations: run.iterations, converged: run.converged, history });
    }
    Ok(out)
}

/// What one power iteration ended with.
struct Run {
    /// The last iterate, largest component 1.
    vector: Vec<f64>,
    iterations: usize,
    converged: bool,
    history: Vec<(usize, f64)>,
}

/// x ← D x, swept of the `found` modes and scaled to a largest component of 1, until the shape
/// changes by less than the tolerance. Plain arrays in the loop: thousands of iterations for the
/// close pairs, no allocation.
fn power_iteration(d: &DMatrix<f64>, k: &DMatrix<f64>, m: &DMatrix<f64>, found: &[(Vec<f64>, Vec<f64>)], start: &[f64], settings: IterationSettings) -> Result<Run, ModelError> {
    let n = start.len();
    let flat = |a: &DMatrix<f64>| -> Vec<f64> { (0..n * n).map(|e| a[(e / n, e % n)]).collect() };
    let (dflat, kflat, mflat) = (flat(d), flat(k), flat(m));
    let quadratic = |a: &[f64], x: &[f64]| -> f64 { (0..n).map(|r| x[r] * (0..n).map(|c| a[r * n + c] * x[c]).sum::<f64>()).sum() };
    let mut cur = [0.0f64; MAX_DOF];
    let mut nxt = [0.0f64; MAX_DOF];
    cur[..n].copy_from_slice(start);
    let mut history = History::default();
    for it in 1..=settings.max_iterations {
        for r in 0..n {
            nxt[r] = dflat[r * n..(r + 1) * n].iter().zip(&cur[..n]).map(|(a, b)| a * b).sum();
        }
        // Sweep the iterate too: exact arithmetic makes this redundant after D·S, but in
        // floating point it keeps rounding from reviving the modes already found.
        for (phi, m_phi) in found {
            let c: f64 = m_phi.iter().zip(&nxt[..n]).map(|(a, b)| a * b).sum();
            for r in 0..n {
                nxt[r] -= c * phi[r];
            }
        }
        let big = nxt[..n].iter().fold(0.0f64, |big, &v| if v.abs() > big.abs() { v } else { big });
        if big == 0.0 || !big.is_finite() {
            return Err(ModelError::numerical("matrix iteration", "the iterate vanished"));
        }
        let mut change = 0.0f64;
        for r in 0..n {
            nxt[r] /= big;
            change = change.max((nxt[r] - cur[r]).abs());
        }
        std::mem::swap(&mut cur, &mut nxt);
        // The Rayleigh quotient, only where the history keeps a point.
        history.record(it, || quadratic(&kflat, &cur[..n]) / quadratic(&mflat, &cur[..n]));
        if change < settings.tolerance {
            return Ok(Run { vector: cur[..n].to_vec(), iterations: it, converged: true, history: history.points });
        }
    }
    Ok(Run { vector: cur[..n].to_vec(), iterations: settings.max_iterations, converged: false, history: history.points })
}

/// The frequency estimates of one run, thinned to at most [`HISTORY_LIMIT`] points: all of the
/// first 50, then evenly spaced, the spacing doubling whenever the limit is reached.
#[derive(Default)]
struct History {
    points: Vec<(usize, f64)>,
    thinning: usize,
}

impl History {
    /// Records iteration `it` if the thinning keeps it; `w2` gives ω² only then.
    fn record(&mut self, it: usize, w2: impl FnOnce() -> f64) {
        let thinning = self.thinning.max(1);
        if !(it <= 50 || it.is_multiple_of(thinning)) {
            return;
        }
        self.points.push((it, w2().max(0.0).sqrt() / (2.0 * PI)));
        if self.points.len() >= HISTORY_LIMIT {
            // Keep the first 50, then every other of the rest, and double the spacing.
            let tail: Vec<(usize, f64)> = self.points.split_off(50).into_iter().step_by(2).collect();
            self.points.extend(tail);
            self.thinning = thinning * 2;
        }
    }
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
