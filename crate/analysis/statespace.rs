//! The state-space form of each decoupled group, without road velocities, and its exact
//! discretisation by the matrix exponential.
//!
//! With v = q̇ − M⁻¹Cy·y the equations M q̈ + C q̇ + K q = Ky y + Cy ẏ become
//!   q̇ = v + M⁻¹Cy y,   v̇ = −M⁻¹K q − M⁻¹C v + (M⁻¹Ky − M⁻¹C M⁻¹Cy) y,
//! so a step in y needs no Dirac impulse in ẏ: the velocity jump M⁻¹Cy·Δy comes out of the
//! output equation, exactly as the impulsive damper force of a step would give. A road velocity
//! u fed to the tyre dampers alone (an impulse, y = 0) is the force Cy·u: v̇ gains M⁻¹Cy·u.

use crate::model::assembly::System;
use crate::error::ModelError;
use crate::model::INPUTS;
use nalgebra::DMatrix;

/// One group's continuous-time model ż = A z + B y, z = [q; v], with the output maps.
#[derive(Debug, Clone)]
pub struct GroupModel {
    /// Coordinate indices of the group.
    pub coordinates: Vec<usize>,
    /// A, 2n×2n: the usual state matrix [[0, I], [−M⁻¹K, −M⁻¹C]].
    pub a: DMatrix<f64>,
    /// B, 2n×4.
    pub b: DMatrix<f64>,
    /// M⁻¹Cy, n×4: q̇ = v + (M⁻¹Cy) y.
    pub velocity_feedthrough: DMatrix<f64>,
    /// B_u = [0; M⁻¹Cy], 2n×4: how a road velocity fed to the tyre dampers alone enters ż.
    pub velocity_input: DMatrix<f64>,
}

impl GroupModel {
    /// Builds the model of the group made of the given coordinates.
    pub fn new(system: &System, coordinates: &[usize]) -> Result<GroupModel, ModelError> {
        let n = coordinates.len();
        let m = System::block(&system.mass, coordinates);
        // The equations of motion's matrices: with actuators feeding back, the closed loop's.
        let k = System::block(&system.loop_stiffness, coordinates);
        let c = System::block(&system.loop_damping, coordinates);
        let ky = System::input_block(&system.input_stiffness, coordinates);
        let cy = System::input_block(&system.input_damping, coordinates);
        let m_inv = m.try_inverse().ok_or_else(|| ModelError::numerical("state-space model", "the mass matrix is singular"))?;
        let minv_c = &m_inv * &c;
        let minv_cy = &m_inv * &cy;
        let a = crate::linalg::companion(&k, &c, &m_inv);
        let mut b = DMatrix::zeros(2 * n, INPUTS);
        b.view_mut((0, 0), (n, INPUTS)).copy_from(&minv_cy);
        b.view_mut((n, 0), (n, INPUTS)).copy_from(&(&m_inv * &ky - &minv_c * &minv_cy));
        let mut velocity_input = DMatrix::zeros(2 * n, INPUTS);
        velocity_input.view_mut((n, 0), (n, INPUTS)).copy_from(&minv_cy);
        Ok(GroupModel { coordinates: coordinates.to_vec(), a, b, velocity_feedthrough: minv_cy, velocity_input })
    }

    /// Number of coordinates n (the state has 2n).
    pub fn size(&self) -> usize {
        self.coordinates.len()
    }
}

/// The exact discrete-time map of one group over a step h with a first-order (linear) hold of
/// the input between samples and a constant damper-only road velocity u over the step:
/// z₊ = Φ z + Γ0 y_k + Γ1 y_{k+1} + Γu u.
#[derive(Debug, Clone)]
pub struct Discretised {
    /// Φ = e^{Ah}.
    pub phi: DMatrix<f64>,
    /// Γ0 = ∫₀ʰ e^{Aτ}B dτ − Γ1.
    pub gamma0: DMatrix<f64>,
    /// Γ1 = (1/h)∫₀ʰ e^{Aτ}B (h − τ) dτ.
    pub gamma1: DMatrix<f64>,
    /// Γu = ∫₀ʰ e^{Aτ} dτ B_u.
    pub gamma_velocity: DMatrix<f64>,
}

/// Discretises a group exactly, from one exponential of the augmented matrix
/// [[A h, B h, B_u h, 0], [0, 0, 0, I], [0, 0, 0, 0], [0, 0, 0, 0]] (Van Loan's block method):
/// its first block row holds Φ, ∫e^{Aτ}dτ·B, ∫e^{Aτ}dτ·B_u and the first-order-hold term.
pub fn discretise(model: &GroupModel, h: f64) -> Result<Discretised, ModelError> {
    let s = 2 * model.size();
    let total = s + 3 * INPUTS;
    let mut e = DMatrix::zeros(total, total);
    e.view_mut((0, 0), (s, s)).copy_from(&(&model.a * h));
    e.view_mut((0, s), (s, INPUTS)).copy_from(&(&model.b * h));
    e.view_mut((0, s + INPUTS), (s, INPUTS)).copy_from(&(&model.velocity_input * h));
    for i in 0..INPUTS {
        e[(s + i, s + 2 * INPUTS + i)] = 1.0;
    }
    let x = expm(&e)?;
    let phi = x.view((0, 0), (s, s)).into_owned();
    let integral = x.view((0, s), (s, INPUTS)).into_owned();
    let gamma_velocity = x.view((0, s + INPUTS), (s, INPUTS)).into_owned();
    let gamma1 = x.view((0, s + 2 * INPUTS), (s, INPUTS)).into_owned();
    Ok(Discretised { phi, gamma0: integral - &gamma1, gamma1, gamma_velocity })
}

pub use crate::linalg::expm;

/// The free passive car's energy E = ½qᵀKq + ½vᵀMv as a quadratic form ½zᵀPz, P = blockdiag(K, M).
pub fn energy_norm(stiffness: &DMatrix<f64>, mass: &DMatrix<f64>) -> DMatrix<f64> {
    let n = stiffness.nrows();
    let mut p = DMatrix::zeros(2 * n, 2 * n);
    p.view_mut((0, 0), (n, n)).copy_from(stiffness);
    p.view_mut((n, n), (n, n)).copy_from(mass);
    p
}

/// How much one step z₊ = Φ z can raise a quadratic form zᵀPz that the free system never raises
/// (the passive car's energy, `energy_norm`; for a controlled car a Lyapunov function of its closed
/// loop): max over z of the ratio, as ‖LᵀΦL⁻ᵀ‖₂² with P = LLᵀ, by power iteration. The exact flow
/// gives at most 1; more means the matrix exponential has lost its accuracy (a car whose time
/// scales span too many orders for the step), and `None` that the form cannot be factored.
pub fn energy_gain(phi: &DMatrix<f64>, p: &DMatrix<f64>) -> Option<f64> {
    let n = p.nrows() / 2;
    let p = p.clone();
    let l = p.cholesky()?.unpack();
    let lt = l.transpose();
    // G = Lᵀ Φ L⁻ᵀ, with L⁻ᵀ applied as a triangular solve on Φᵀ's side: G = Lᵀ (L⁻¹ Φᵀ)ᵀ.
    let right = l.solve_lower_triangular(&phi.transpose())?.transpose();
    let g = &lt * right;
    if !g.iter().all(|v| v.is_finite()) {
        return None;
    }
    let gtg = g.transpose() * &g;
    let mut x = nalgebra::DVector::from_fn(2 * n, |i, _| 1.0 + 0.37 * i as f64);
    let mut estimate = 0.0;
    for _ in 0..60 {
        let y = &gtg * &x;
        let norm = y.norm();
        if !(norm.is_finite() && norm > 0.0) {
            return if norm == 0.0 { Some(0.0) } else { None };
        }
        estimate = norm / x.norm();
        x = y / norm;
    }
    Some(estimate)
}

/// How far a discretised step misses the static equilibrium it must keep: under a constant y the
/// exact map holds z = [K⁻¹Ky y; −M⁻¹Cy y] fixed, and under a constant damper-only velocity u it
/// holds [K⁻¹Cy u; 0], K the equations of motion's stiffness (`loop_stiffness`: the closed loop's
/// where actuators feed back the displacements). Returns the largest residual (Φ − I)z + Γ·input
/// over the wheels, in the passive energy norm of `stiffness` and `mass` relative to the
/// equilibrium's own spring energy (an amplitude ratio): rounding gives about 1e-15; a large value
/// means the input terms have lost their accuracy. `None` when a stiffness cannot be factored.
pub fn equilibrium_residual(model: &GroupModel, d: &Discretised, stiffness: &DMatrix<f64>, mass: &DMatrix<f64>, loop_stiffness: &DMatrix<f64>, input_stiffness: &DMatrix<f64>) -> Option<f64> {
    let n = model.size();
    stiffness.clone().cholesky()?;
    let k = loop_stiffness.clone().lu();
    let energy = |q: &nalgebra::DVector<f64>, v: &nalgebra::DVector<f64>| (q.dot(&(stiffness * q)) + v.dot(&(mass * v))).max(0.0).sqrt();
    let mut worst: f64 = 0.0;
    let identity = DMatrix::<f64>::identity(2 * n, 2 * n);
    let step = &d.phi - identity;
    let cy = mass * &model.velocity_feedthrough;
    for w in 0..INPUTS {
        // Displacement input: q = K⁻¹Ky e_w, v = −M⁻¹Cy e_w, driven through Γ0 + Γ1.
        let q = k.solve(&input_stiffness.column(w).into_owned())?;
        let v = -model.velocity_feedthrough.column(w).into_owned();
        // Damper-only velocity: q = K⁻¹Cy e_w, v = 0, driven through Γu.
        let qu = k.solve(&cy.column(w).into_owned())?;
        let vu = nalgebra::DVector::zeros(n);
        let cases = [(q, v, &d.gamma0 + &d.gamma1), (qu, vu, d.gamma_velocity.clone())];
        for (q, v, gamma) in cases {
            let scale = energy(&q, &nalgebra::DVector::zeros(n));
            if !(scale > 0.0) {
                continue;
            }
            let mut z = nalgebra::DVector::zeros(2 * n);
            z.rows_mut(0, n).copy_from(&q);
            z.rows_mut(n, n).copy_from(&v);
            let r = &step * z + gamma.column(w);
            let error = energy(&r.rows(0, n).into_owned(), &r.rows(n, n).into_owned()) / scale;
            if !error.is_finite() {
                return Some(f64::INFINITY);
            }
            worst = worst.max(error);
        }
    }
    Some(worst)
}

/// |R(z)| of the classical RK4 stability function R(z) = 1 + z + z²/2 + z³/6 + z⁴/24.
pub fn rk4_amplification(re: f64, im: f64) -> f64 {
    let z = nalgebra::Complex::new(re, im);
    let r = 1.0 + z + z * z / 2.0 + z * z * z / 6.0 + z * z * z * z / 24.0;
    r.norm()
}

/// The largest step for which RK4 is stable for every eigenvalue s (given as (re, im)):
/// max h with |R(h s)| ≤ 1 for all s, by bisection.
pub fn rk4_step_limit(eigenvalues: &[(f64, f64)]) -> f64 {
    let stable = |h: f64| eigenvalues.iter().all(|&(re, im)| rk4_amplification(h * re, h * im) <= 1.0 + 1e-12);
    let radius = eigenvalues.iter().map(|&(re, im)| (re * re + im * im).sqrt()).fold(0.0, f64::max);
    if radius == 0.0 {
        return f64::INFINITY;
    }
    // RK4's stability region reaches −2.785 on the real axis and ±2.828 on the imaginary one, and
    // nowhere further than |z| ≈ 3 (well inside 4): grow the bracket until it is unstable.
    let (mut lo, mut hi) = (0.0, 3.0 / radius);
    while stable(hi) {
        lo = hi;
        hi *= 2.0;
        if hi * radius > 64.0 {
            return hi;
        }
    }
    for _ in 0..80 {
        let mid = 0.5 * (lo + hi);
        if stable(mid) {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    lo
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::params::Parameters;

    #[test]
    fn expm_of_a_rotation_generator_is_a_rotation() {
        // Closed form: exp([[0, w], [−w, 0]] t) = [[cos wt, sin wt], [−sin wt, cos wt]].
        let w = 7.3;
        let t = 2.1;
        let a = DMatrix::from_row_slice(2, 2, &[0.0, w * t, -w * t, 0.0]);
        let e = expm(&a).unwrap();
        assert!((e[(0, 0)] - (w * t).cos()).abs() < 1e-12);
        assert!((e[(0, 1)] - (w * t).sin()).abs() < 1e-12);
        assert!((e[(1, 0)] + (w * t).sin()).abs() < 1e-12);
    }

    #[test]
    fn rk4_limit_on_the_imaginary_axis_is_two_root_two() {
        // Closed form: |R(iy)|² = 1 − y⁶/72 + y⁸/576, which is 1 at y = √8.
        let h = rk4_step_limit(&[(0.0, 1.0)]);
        assert!((h - 8f64.sqrt()).abs() < 1e-9, "{h}");
    }

    #[test]
    fn a_step_of_the_papers_car_keeps_its_equilibrium_and_does_not_raise_its_energy() {
        // Closed forms: a passive free system loses energy, so every step's gain is at most 1
        // (exactly 1 with the dampers removed); a constant input's static equilibrium is a fixed
        // point of the step.
        for p in [Parameters::default(), Parameters::default().undamped()] {
            let sys = System::new(&p).unwrap();
            for idx in &sys.groups {
                let g = GroupModel::new(&sys, idx).unwrap();
                let d = discretise(&g, 1e-3).unwrap();
                let gain = energy_gain(&d.phi, &energy_norm(&System::block(&sys.stiffness, idx), &System::block(&sys.mass, idx))).unwrap();
                assert!(gain <= 1.0 + 1e-12, "{gain}");
                if p.c1 == 0.0 {
                    assert!((gain - 1.0).abs() < 1e-10, "{gain}");
                }
                let k = System::block(&sys.stiffness, idx);
                let residual = equilibrium_residual(&g, &d, &k, &System::block(&sys.mass, idx), &k, &System::input_block(&sys.input_stiffness, idx)).unwrap();
                assert!(residual < 1e-12, "{residual}");
            }
        }
    }

    #[test]
    fn first_order_hold_is_exact_for_a_ramp() {
        // A ramp input is reproduced exactly by the linear hold: compare with a very fine RK4.
        let sys = System::new(&Parameters::default()).unwrap();
        let g = GroupModel::new(&sys, &sys.groups[0]).unwrap();
        let h = 0.01;
        let d = discretise(&g, h).unwrap();
        let slope = 0.3; // m/s on every wheel
        let mut z = nalgebra::DVector::zeros(8);
        for k in 0..50 {
            let y0 = nalgebra::DVector::from_element(4, slope * h * k as f64);
            let y1 = nalgebra::DVector::from_element(4, slope * h * (k + 1) as f64);
            z = &d.phi * &z + &d.gamma0 * y0 + &d.gamma1 * y1;
        }
        // Fine RK4 reference with the analytic ramp.
        let mut r = nalgebra::DVector::zeros(8);
        let fine = 1e-4;
        let f = |t: f64, z: &nalgebra::DVector<f64>| &g.a * z + &g.b * nalgebra::DVector::from_element(4, slope * t);
        let mut t = 0.0;
        for _ in 0..5000 {
            let k1 = f(t, &r);
            let k2 = f(t + fine / 2.0, &(&r + &k1 * (fine / 2.0)));
            let k3 = f(t + fine / 2.0, &(&r + &k2 * (fine / 2.0)));
            let k4 = f(t + fine, &(&r + &k3 * fine));
            r += (k1 + k2 * 2.0 + k3 * 2.0 + k4) * (fine / 6.0);
            t += fine;
        }
        assert!((&z - &r).amax() < 1e-10 * r.amax().max(1e-3), "{}", (&z - &r).amax());
    }
}
