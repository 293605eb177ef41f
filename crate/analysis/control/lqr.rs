//! The LQ-optimal active suspension (Hrovat's survey of optimal active suspensions; Tseng & Hrovat
//! 2015, Vehicle System Dynamics 53(7)): full-state feedback F = −G x, x = [q; q̇], minimising
//!   J = ∫ (heave·ẍ3² + pitch·λ̈² + roll·γ̈² + travel·Σ s_i² + tyre·Σ d_i² + force·Σ F_i²) dt
//! for the car on a flat road, s_i = z_i − u_i the suspension travel and d_i = u_i the tyre's
//! deflection. The accelerations depend on the force (q̈ = −M⁻¹K q − M⁻¹C q̇ + M⁻¹Bu F), so with
//! the outputs z = Cz x + Dz F and their weights W the cost has a cross term:
//!   Q = CzᵀWCz, N = CzᵀWDz, R = DzᵀWDz + force·I,
//! and G = R⁻¹(BᵀP + Nᵀ) with P the stabilising solution of the algebraic Riccati equation
//!   AᵀP + PA − (PB + N)R⁻¹(BᵀP + Nᵀ) + Q = 0,
//! found by Newton–Kleinman iteration (Kleinman 1968) from the passive car, which is stable: each
//! step solves one Lyapunov equation, by the complex Schur form (Bartels–Stewart).

use super::Feedback;
use crate::error::ModelError;
use crate::model::assembly::System;
use crate::model::{INPUTS, MAX_DOF};
use nalgebra::{Complex, DMatrix};

type C64 = Complex<f64>;

/// The largest weight accepted: far beyond any design, still finite in the cost's products.
pub const MAX_WEIGHT: f64 = 1.0e12;

/// The weights of the LQ cost.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LqrWeights {
    /// On the body's vertical acceleration ẍ3², (m/s²)⁻².
    pub heave: f64,
    /// On the body's pitch acceleration λ̈², (rad/s²)⁻².
    pub pitch: f64,
    /// On the body's roll acceleration γ̈², (rad/s²)⁻².
    pub roll: f64,
    /// On each corner's suspension travel s_i², m⁻².
    pub travel: f64,
    /// On each tyre's deflection d_i², m⁻².
    pub tyre: f64,
    /// On each actuator's force F_i², N⁻²; must be positive.
    pub force: f64,
}

impl Default for LqrWeights {
    /// A comfort-first design: 1 m/s² of acceleration weighs as much as 1 cm of travel or of tyre
    /// deflection and 1 kN of force. On the paper's car on a class C road at 20 m/s it lowers a_w
    /// from 0.96 to 0.68 m/s² for 0.53 kN of RMS force (this project's choice; the design map's
    /// front shows the rest of the trade-off).
    fn default() -> Self {
        LqrWeights { heave: 1.0, pitch: 1.0, roll: 1.0, travel: 1e4, tyre: 1e4, force: 1e-6 }
    }
}

impl LqrWeights {
    /// The weights' names in the JS API, in field order.
    pub const NAMES: [&'static str; 6] = ["heave", "pitch", "roll", "travel", "tyre", "force"];

    /// The weights in `NAMES` order.
    pub fn values(&self) -> [f64; 6] {
        [self.heave, self.pitch, self.roll, self.travel, self.tyre, self.force]
    }

    /// Refuses weights that leave the problem ill-posed, at `control.weights.<name>`.
    pub fn validate(&self) -> Result<(), ModelError> {
        self.validate_at("control.weights")
    }

    /// The same, naming the fields under `path` (`weights` for `lqrDesign`).
    pub fn validate_at(&self, path: &str) -> Result<(), ModelError> {
        for (name, w) in Self::NAMES.iter().zip(self.values()) {
            if !(w.is_finite() && (0.0..=MAX_WEIGHT).contains(&w)) {
                return Err(ModelError::option(format!("{path}.{name}"), w, "a weight from 0 to 1e12").with_range(0.0, MAX_WEIGHT, ""));
            }
        }
        if !(self.force > 0.0) {
            return Err(ModelError::option(format!("{path}.force"), self.force, "a weight > 0: a force that costs nothing would be unbounded").with_min(f64::MIN_POSITIVE, ""));
        }
        if self.values()[..5].iter().all(|&w| w == 0.0) {
            return Err(ModelError::option(path, "every output weight 0", "at least one of heave, pitch, roll, travel and tyre > 0: with nothing to gain the best force is none"));
        }
        Ok(())
    }
}

/// A designed LQ controller.
#[derive(Debug, Clone, PartialEq)]
pub struct LqrDesign {
    /// G, 4 × 2n: row a is actuator a's force over [q; q̇], F = −G x.
    pub gain: DMatrix<f64>,
    /// The closed loop's eigenvalues, sorted by modulus then imaginary part.
    pub poles: Vec<C64>,
    /// Q, 2n × 2n.
    pub q: DMatrix<f64>,
    /// R, 4 × 4.
    pub r: DMatrix<f64>,
    /// N, 2n × 4.
    pub n: DMatrix<f64>,
    /// Newton–Kleinman steps taken.
    pub iterations: usize,
    /// ‖AᵀP + PA − (PB + N)R⁻¹(BᵀP + Nᵀ) + Q‖_F / ‖Q‖_F.
    pub residual: f64,
}

impl LqrDesign {
    /// The gain as the actuators' feedback of a car with `n` coordinates and actuator columns `bu`.
    pub fn feedback(&self, n: usize, bu: [[f64; MAX_DOF]; INPUTS]) -> Feedback {
        Feedback {
            bu,
            gain_q: std::array::from_fn(|a| std::array::from_fn(|i| if i < n { self.gain[(a, i)] } else { 0.0 })),
            gain_v: std::array::from_fn(|a| std::array::from_fn(|i| if i < n { self.gain[(a, n + i)] } else { 0.0 })),
        }
    }
}

/// A linear plant ẋ = A x + B F with the cost's Q, R and N.
pub struct Problem {
    /// A.
    pub a: DMatrix<f64>,
    /// B.
    pub b: DMatrix<f64>,
    /// Q.
    pub q: DMatrix<f64>,
    /// R.
    pub r: DMatrix<f64>,
    /// N.
    pub n: DMatrix<f64>,
}

impl Problem {
    /// The plant and cost of weighted outputs z = Cz x + Dz F, weights `w` (one per row).
    pub fn from_outputs(a: DMatrix<f64>, b: DMatrix<f64>, cz: &DMatrix<f64>, dz: &DMatrix<f64>, w: &[f64], force: f64) -> Problem {
        let weights = DMatrix::from_diagonal(&nalgebra::DVector::from_column_slice(w));
        let wc = &weights * cz;
        let wd = &weights * dz;
        let m = b.ncols();
        Problem { q: cz.transpose() * &wc, n: cz.transpose() * &wd, r: dz.transpose() * &wd + DMatrix::identity(m, m) * force, a, b }
    }
}

/// The car's plant x = [q; q̇] with the four actuators, and its cost for the weights.
pub fn problem(system: &System, w: &LqrWeights) -> Result<Problem, ModelError> {
    let n = system.n();
    let k = System::block(&system.stiffness, &(0..n).collect::<Vec<_>>());
    let c = System::block(&system.damping, &(0..n).collect::<Vec<_>>());
    let m = System::block(&system.mass, &(0..n).collect::<Vec<_>>());
    let m_inv = m.try_inverse().ok_or_else(|| ModelError::numerical("LQR design", "the mass matrix is singular"))?;
    let kinematics = super::Kinematics::of(system);
    let bu = DMatrix::from_fn(n, INPUTS, |i, a| kinematics.bu[a][i]);
    let a = crate::linalg::companion(&k, &c, &m_inv);
    let minv_bu = &m_inv * &bu;
    let mut b = DMatrix::zeros(2 * n, INPUTS);
    b.view_mut((n, 0), (n, INPUTS)).copy_from(&minv_bu);
    // The outputs: the body's three accelerations (rows of ẋ's lower half), then each corner's
    // travel and each tyre's deflection.
    let coordinate = |name: &str| system.model.coordinates.iter().position(|c| c.name == name);
    let accelerations = [("x3", w.heave), ("lambda", w.pitch), ("gamma", w.roll)];
    let rows = 3 + 2 * INPUTS;
    let mut cz = DMatrix::zeros(rows, 2 * n);
    let mut dz = DMatrix::zeros(rows, INPUTS);
    let mut weights = vec![0.0; rows];
    for (r, (name, weight)) in accelerations.iter().enumerate() {
        let i = coordinate(name).ok_or_else(|| ModelError::numerical("LQR design", format!("the model has no coordinate {name}")))?;
        cz.row_mut(r).copy_from(&a.row(n + i));
        dz.row_mut(r).copy_from(&b.row(n + i));
        weights[r] = *weight;
    }
    for corner in 0..INPUTS {
        for i in 0..n {
            cz[(3 + corner, i)] = kinematics.bu[corner][i];
            cz[(3 + INPUTS + corner, i)] = kinematics.axle[corner][i];
        }
        weights[3 + corner] = w.travel;
        weights[3 + INPUTS + corner] = w.tyre;
    }
    Ok(Problem::from_outputs(a, b, &cz, &dz, &weights, w.force))
}

/// The LQ-optimal controller of a car for the weights.
pub fn design(system: &System, w: &LqrWeights) -> Result<LqrDesign, ModelError> {
    w.validate()?;
    let p = problem(system, w)?;
    // An undamped car is not stable: the Newton steps then start from a damping of each
    // actuator's own extension rate, F = −c·Buᵀq̇ (symmetric added damping), of the order of the
    // body's critical damping.
    let n = system.n();
    let c0 = 0.5 * (system.stiffness.diagonal().max() * system.mass.diagonal().max()).sqrt();
    let kinematics = super::Kinematics::of(system);
    let start = DMatrix::from_fn(INPUTS, 2 * n, |a, j| if j >= n { c0 * kinematics.bu[a][j - n] } else { 0.0 });
    let solution = care(&p, Some(start)).map_err(|reason| ModelError::numerical("LQR design", reason))?;
    let closed = &p.a - &p.b * &solution.gain;
    let mut poles = eigenvalues(closed).map_err(|reason| ModelError::numerical("LQR design", reason))?;
    crate::linalg::sort_small(&mut poles, &|z| z.norm() + 1e-9 * z.im * z.norm().max(1.0) / z.norm().max(1e-300));
    Ok(LqrDesign { gain: solution.gain, poles, q: p.q, r: p.r, n: p.n, iterations: solution.iterations, residual: solution.residual })
}

/// The stabilising solution of a Riccati equation.
pub struct Solution {
    /// P.
    pub p: DMatrix<f64>,
    /// G = R⁻¹(BᵀP + Nᵀ).
    pub gain: DMatrix<f64>,
    /// Newton steps.
    pub iterations: usize,
    /// The relative residual of the Riccati equation.
    pub residual: f64,
}

/// Eigenvalues of a real matrix (balanced, real Schur form).
pub fn eigenvalues(mut a: DMatrix<f64>) -> Result<Vec<C64>, String> {
    nalgebra::linalg::balancing::balance_parlett_reinsch(&mut a);
    let scale = a.amax().max(f64::MIN_POSITIVE);
    let schur = nalgebra::Schur::try_new(a, 1e-15 * scale, 100_000).ok_or("the Schur decomposition did not converge")?;
    Ok(schur.complex_eigenvalues().iter().copied().collect())
}

/// Solves AᵀP + PA − (PB + N)R⁻¹(BᵀP + Nᵀ) + Q = 0 by Newton–Kleinman: from a gain G₀ for which
/// A − BG₀ is stable (none, for a stable A; else `start`), each step solves
/// (A − BG)ᵀP + P(A − BG) + Q − NG − GᵀNᵀ + GᵀRG = 0 for P and takes G = R⁻¹(BᵀP + Nᵀ); the steps
/// converge quadratically and keep A − BG stable.
pub fn care(p: &Problem, start: Option<DMatrix<f64>>) -> Result<Solution, String> {
    let states = p.a.nrows();
    let r_inv = p.r.clone().cholesky().ok_or("R is not positive definite")?.inverse();
    let stable = |m: &DMatrix<f64>| eigenvalues(m.clone()).map(|e| e.iter().all(|z| z.re < 0.0));
    let mut gain = DMatrix::zeros(p.b.ncols(), states);
    if !stable(&p.a)? {
        gain = match start {
            Some(g) if stable(&(&p.a - &p.b * &g))? => g,
            _ => return Err("the passive car is not stable (it has an undamped mode) and no stabilising start was found".into()),
        };
    }
    let mut iterations = 0;
    let mut solution = None;
    for step in 1..=60 {
        iterations = step;
        let closed = &p.a - &p.b * &gain;
        let weight = &p.q - &p.n * &gain - gain.transpose() * p.n.transpose() + gain.transpose() * &p.r * &gain;
        let riccati = lyapunov(&closed, &weight).ok_or("a Lyapunov equation of the Newton step could not be solved")?;
        let next = &r_inv * (p.b.transpose() * &riccati + p.n.transpose());
        let change = (&next - &gain).amax();
        let size = next.amax();
        gain = next;
        if !(change.is_finite() && size.is_finite()) {
            return Err("the Newton iteration diverged".into());
        }
        // Quadratic convergence: from a change of 1e-10 the step just taken is at rounding level
        // (the Lyapunov solves' floor, about 1e-11 of the gain); stepping on only wanders there.
        if change <= 1e-10 * size {
            solution = Some(riccati);
            break;
        }
    }
    let riccati = solution.ok_or("the Newton iteration did not converge in 60 steps")?;
    let pb_n = &riccati * &p.b + &p.n;
    let residual_matrix = p.a.transpose() * &riccati + &riccati * &p.a - &pb_n * &r_inv * pb_n.transpose() + &p.q;
    let residual = residual_matrix.norm() / p.q.norm().max(f64::MIN_POSITIVE);
    Ok(Solution { p: riccati, gain, iterations, residual })
}

/// Solves Fᵀ X + X F + C = 0 for a stable F (every eigenvalue in the open left half plane) and
/// a symmetric C, by the real Schur form F = U T Uᵀ (T quasi-upper-triangular: 1×1 blocks for
/// real eigenvalues, 2×2 for complex pairs): with Y = UᵀXU the equation is TᵀY + YT = −UᵀCU,
/// solved block by block, each block a Sylvester equation of at most 4 unknowns (Bartels &
/// Stewart 1972). `None` when F has eigenvalues summing to zero (not stable).
pub fn lyapunov(f: &DMatrix<f64>, c: &DMatrix<f64>) -> Option<DMatrix<f64>> {
    let m = f.nrows();
    let scale = f.amax().max(f64::MIN_POSITIVE);
    let (u, t) = nalgebra::Schur::try_new(f.clone(), 1e-15 * scale, 100_000)?.unpack();
    let rhs = u.transpose() * c * &u;
    // The diagonal blocks: (start, size).
    let mut blocks = Vec::with_capacity(m);
    let mut i = 0;
    while i < m {
        let size = if i + 1 < m && t[(i + 1, i)] != 0.0 { 2 } else { 1 };
        blocks.push((i, size));
        i += size;
    }
    let mut y = DMatrix::<f64>::zeros(m, m);
    for &(l, q) in &blocks {
        for &(k, p) in &blocks {
            // −C̃_kl − Σ_{i<k} T_ikᵀ Y_il − Σ_{j<l} Y_kj T_jl, then T_kkᵀ Y_kl + Y_kl T_ll = that.
            let mut b = [[0.0f64; 2]; 2];
            for r in 0..p {
                for s in 0..q {
                    let (row, col) = (k + r, l + s);
                    let mut v = -rhs[(row, col)];
                    for i in 0..k {
                        v -= t[(i, row)] * y[(i, col)];
                    }
                    for j in 0..l {
                        v -= y[(row, j)] * t[(j, col)];
                    }
                    b[r][s] = v;
                }
            }
            // The small system over vec(Y_kl) (row-major r·q + s): Σ_a T[k+a][k+r]·Y[a][s] + Σ_b Y[r][b]·T[l+b][l+s].
            let size = p * q;
            let mut a = [[0.0f64; 4]; 4];
            let mut x = [0.0f64; 4];
            for r in 0..p {
                for s in 0..q {
                    let row = r * q + s;
                    x[row] = b[r][s];
                    for aa in 0..p {
                        a[row][aa * q + s] += t[(k + aa, k + r)];
                    }
                    for bb in 0..q {
                        a[row][r * q + bb] += t[(l + bb, l + s)];
                    }
                }
            }
            if !solve_small(&mut a, &mut x, size, 1e-14 * scale) {
                return None;
            }
            for r in 0..p {
                for s in 0..q {
                    y[(k + r, l + s)] = x[r * q + s];
                }
            }
        }
    }
    let x = &u * y * u.transpose();
    let symmetric = (&x + x.transpose()) * 0.5;
    symmetric.iter().all(|v| v.is_finite()).then_some(symmetric)
}

/// Gaussian elimination with partial pivoting on an n×n system, n ≤ 4, in place; `false` when a
/// pivot falls below `tiny`.
fn solve_small(a: &mut [[f64; 4]; 4], b: &mut [f64; 4], n: usize, tiny: f64) -> bool {
    for col in 0..n {
        let pivot = (col..n).fold(col, |p, r| if a[r][col].abs() > a[p][col].abs() { r } else { p });
        if !(a[pivot][col].abs() > tiny) {
            return false;
        }
        a.swap(col, pivot);
        b.swap(col, pivot);
        for r in col + 1..n {
            let factor = a[r][col] / a[col][col];
            for c in col..n {
                a[r][c] -= factor * a[col][c];
            }
            b[r] -= factor * b[col];
        }
    }
    for col in (0..n).rev() {
        let mut v = b[col];
        for c in col + 1..n {
            v -= a[col][c] * b[c];
        }
        b[col] = v / a[col][col];
    }
    true
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::params::Parameters;

    #[test]
    fn the_lyapunov_solution_satisfies_its_equation() {
        // A stable, non-normal matrix with complex eigenvalues: the residual is the check.
        let f = DMatrix::from_row_slice(4, 4, &[-1.0, 2.0, 0.0, 0.3, -3.0, -0.5, 1.0, 0.0, 0.0, 0.2, -2.0, 5.0, 0.1, 0.0, -5.0, -0.1]);
        let c = DMatrix::from_row_slice(4, 4, &[2.0, 0.5, 0.0, 0.1, 0.5, 1.0, 0.2, 0.0, 0.0, 0.2, 3.0, 0.4, 0.1, 0.0, 0.4, 1.5]);
        let x = lyapunov(&f, &c).unwrap();
        let residual = f.transpose() * &x + &x * &f + &c;
        assert!(residual.amax() < 1e-12 * c.amax(), "{residual}");
    }

    #[test]
    fn a_scalar_riccati_equation_has_its_closed_form() {
        // ẋ = a x + b u, J = ∫ q x² + r u²: P = r(a + √(a² + b²q/r))/b², G = bP/r.
        let (a, b, q, r) = (-0.7, 2.0, 3.0, 0.5);
        let p = Problem { a: DMatrix::from_element(1, 1, a), b: DMatrix::from_element(1, 1, b), q: DMatrix::from_element(1, 1, q), r: DMatrix::from_element(1, 1, r), n: DMatrix::zeros(1, 1) };
        let s = care(&p, None).unwrap();
        let expected = r * (a + (a * a + b * b * q / r).sqrt()) / (b * b);
        assert!((s.p[(0, 0)] - expected).abs() < 1e-13 * expected, "{} vs {expected}", s.p[(0, 0)]);
        assert!((s.gain[(0, 0)] - b * expected / r).abs() < 1e-12);
    }

    #[test]
    fn the_cars_design_is_stable_and_satisfies_the_riccati_equation() {
        for p in [Parameters::default(), Parameters { ms: 80.0, ..Parameters::default() }] {
            let system = System::new(&p).unwrap();
            let d = design(&system, &LqrWeights::default()).unwrap();
            assert!(d.residual < 1e-10, "residual {}", d.residual);
            assert!(d.poles.iter().all(|z| z.re < 0.0), "{:?}", d.poles);
            assert_eq!(d.poles.len(), 2 * system.n());
        }
    }

    #[test]
    fn ill_posed_weights_are_refused_at_their_field() {
        let force = LqrWeights { force: 0.0, ..LqrWeights::default() }.validate().unwrap_err();
        assert_eq!(force.field(), Some("control.weights.force"));
        let none = LqrWeights { heave: 0.0, pitch: 0.0, roll: 0.0, travel: 0.0, tyre: 0.0, force: 1.0 }.validate().unwrap_err();
        assert_eq!(none.field(), Some("control.weights"));
        assert_eq!(LqrWeights { travel: f64::NAN, ..LqrWeights::default() }.validate().unwrap_err().field(), Some("control.weights.travel"));
    }
}

#[cfg(test)]
mod group_tests {
    use super::*;
    use crate::analysis::control::Control;
    use crate::model::params::Parameters;

    #[test]
    fn an_lqr_gain_keeps_the_symmetric_cars_two_groups_and_an_asymmetric_car_coupled() {
        let paper = System::new(&Parameters::default()).unwrap();
        let closed = Control::Lqr(LqrWeights::default()).closed_loop(&paper).unwrap();
        assert_eq!(closed.groups, paper.groups);
        let offset = System::new(&Parameters { e: 0.1, ..Parameters::default() }).unwrap();
        assert_eq!(Control::Lqr(LqrWeights::default()).closed_loop(&offset).unwrap().groups.len(), 1);
    }
}
