//! Damped modes: the roots of det(s²M + sC + K) = 0 of each group from the state-space matrix,
//! taken from whichever of two linearisations resolves each root and polished by Newton's method.

use crate::error::ModelError;
use crate::linalg::{companion, solve_columns, sort_small};
use crate::model::MAX_DOF;
use crate::model::assembly::System;
use nalgebra::{Complex, DMatrix};
use std::f64::consts::PI;

/// A complex root for a message: `-1.234e0 + 5.678e1i`.
fn complex_text(s: &Complex<f64>) -> String {
    let sign = if s.im < 0.0 { '-' } else { '+' };
    format!("{} {sign} {}i", crate::numfmt::exponential(s.re, 4), crate::numfmt::exponential(s.im.abs(), 4))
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

/// The state matrix [[0, I], [−M⁻¹K, −M⁻¹C]] of one group.
pub fn state_matrix(system: &System, idx: &[usize]) -> Result<DMatrix<f64>, ModelError> {
    let k = System::block(&system.loop_stiffness, idx);
    let c = System::block(&system.loop_damping, idx);
    let m = System::block(&system.mass, idx);
    let m_inv = m.try_inverse().ok_or_else(|| ModelError::numerical("state matrix", "the mass matrix is singular"))?;
    Ok(companion(&k, &c, &m_inv))
}

/// The ratio of largest to smallest root modulus up to which the usual linearisation alone is used.
const WIDE_SPREAD: f64 = 1e3;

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
    let k = System::block(&system.loop_stiffness, idx);
    let c = System::block(&system.loop_damping, idx);
    let m = System::block(&system.mass, idx);
    let m_inv = m.clone().try_inverse().ok_or("the mass matrix is singular")?;
    let k_inv = k.clone().try_inverse().ok_or("the stiffness matrix is singular")?;
    let mut direct = eigenvalues(companion(&k, &c, &m_inv))?;
    sort_small(&mut direct, &|z| z.norm());
    // Roots within three decades of each other are all resolved by the usual form to about
    // 1e3·ε relative, which the Newton polish takes to rounding level: the reversed form (a
    // second Schur decomposition, half of this function's time) is needed only for wider spreads.
    let (smallest, largest) = (direct.first().map_or(0.0, |z| z.norm()), direct.last().map_or(0.0, |z| z.norm()));
    if smallest > 0.0 && largest.is_finite() && largest <= WIDE_SPREAD * smallest {
        return Ok(direct.into_iter().filter(|z| z.im >= 0.0).collect());
    }
    let mut reversed: Vec<Complex<f64>> = eigenvalues(companion(&m, &c, &k_inv))?
        .into_iter()
        .map(|mu| if mu.norm() > 0.0 { Complex::new(1.0, 0.0) / mu } else { Complex::new(f64::INFINITY, 0.0) })
        .collect();
    // By modulus; a conjugate pair has one modulus, so both of its members come from one list.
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
    // tr(Q⁻¹Q′) from one elimination of Q with the n columns of Q′ as right-hand sides (one
    // factorisation per step instead of one per column), on the stack.
    let newton_step = |s: Complex<f64>| -> Option<Complex<f64>> {
        let zero = Complex::new(0.0, 0.0);
        let mut q = [zero; MAX_DOF * MAX_DOF];
        let mut dq = [[zero; MAX_DOF]; MAX_DOF];
        for r in 0..n {
            for c in 0..n {
                q[r * n + c] = s * s * entry(&system.mass, r, c) + s * entry(&system.loop_damping, r, c) + entry(&system.loop_stiffness, r, c);
                dq[r][c] = s * 2.0 * entry(&system.mass, r, c) + entry(&system.loop_damping, r, c);
            }
        }
        if !solve_columns(&mut q[..n * n], &mut dq[..n], n) {
            return None;
        }
        let trace: Complex<f64> = (0..n).map(|c| dq[c][c]).sum();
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
                let why = if system.feedback.is_some() {
                    "the controller makes the car unstable".to_string()
                } else {
                    "impossible for passive springs and dampers: the car's time scales are too far apart for double precision".to_string()
                };
                return Err(ModelError::numerical("damped modes", format!("group {} has a root {} with a positive real part: {why}", g + 1, complex_text(s))));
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
