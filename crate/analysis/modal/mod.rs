//! Modal analysis: undamped natural frequencies and mass-normalised modes (paper, eq. 20) in
//! `eigen`, the paper's own matrix iteration with sweeping as an independent second solver in
//! `iteration`, the damped modes from the eigenvalues of the state-space matrix in `damped`, and
//! who each mode is (its id, name and damped partner) in `identity`.

pub mod damped;
pub mod eigen;
pub mod identity;
pub mod iteration;

pub use damped::{damped_modes, state_eigenvalues, state_matrix, DampedMode};
pub use eigen::natural_modes;
pub use identity::{mode_table, IdentifiedMode, ModeTable};
pub use iteration::{matrix_iteration, IteratedMode, IterationSettings, HISTORY_LIMIT, MAX_ITERATIONS};
// The state space builds its matrix with the companion form, and the reduced models sort with the
// small sort; both live in `linalg` now and are named here for those callers.

use crate::model::MAX_DOF;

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
    pub shape: [f64; MAX_DOF],
}

/// Flips a shape so that its largest-magnitude component is positive.
pub(crate) fn orient(shape: &mut [f64]) {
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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::assembly::System;
    use std::f64::consts::PI;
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
    fn frequencies_of_the_extended_cars_equal_the_independent_reference() {
        // tests/reference/fullcar_extended.py: SymPy energies, Lagrange, SciPy's eigh.
        let seat = Parameters { ms: 80.0, ks: 40_000.0, cs: 800.0, ls: 0.3, bs: 0.35, ..Parameters::default() };
        let cases = [
            ("paper", Parameters::default()),
            ("a", Parameters { kr1: 20_000.0, kr2: 10_000.0, ..Parameters::default() }),
            ("b", seat),
            ("b0", Parameters { bs: 0.0, ..seat }),
            ("c", Parameters { e: 0.1, ..Parameters::default() }),
            ("abc", Parameters { kr1: 20_000.0, kr2: 10_000.0, e: 0.1, ..seat }),
        ];
        for (case, p) in cases {
            let expected = crate::model::reference::case_numbers("frequencies", case);
            let system = System::new(&p).unwrap();
            let modes = natural_modes(&system).unwrap();
            assert_eq!(modes.len(), expected.len(), "case {case}");
            // The solver's groups are the sets the reference finds coupled.
            let groups: Vec<Vec<String>> = system.groups.iter().map(|g| g.iter().map(|&i| system.model.coordinates[i].name.to_string()).collect()).collect();
            assert_eq!(groups, crate::model::reference::case_groups(case), "case {case}");
            for (m, f) in modes.iter().zip(&expected) {
                assert!((m.frequency_hz - f).abs() <= 1e-9 * f, "case {case}: {} Hz against the reference {f} Hz", m.frequency_hz);
            }
        }
    }

    #[test]
    fn modes_are_mass_orthonormal_with_small_residual() {
        let sys = system();
        let modes = natural_modes(&sys).unwrap();
        for a in &modes {
            let phi = nalgebra::SVector::<f64, MAX_DOF>::from_row_slice(&a.shape);
            let residual = (sys.stiffness * phi - sys.mass * phi * a.omega * a.omega).norm();
            assert!(residual < 1e-8 * (sys.stiffness * phi).norm(), "residual {residual}");
            for b in &modes {
                let psi = nalgebra::SVector::<f64, MAX_DOF>::from_row_slice(&b.shape);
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
