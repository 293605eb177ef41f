//! Property tests over random valid cars (proptest): the invariants that must hold for any car,
//! not only the paper's. Native only.
#![cfg(not(target_arch = "wasm32"))]

use fullcar::model::assembly::{full_car_symbolic, System};
use fullcar::analysis::frf::{frequency_response, Harmonic};
use fullcar::analysis::modal::{matrix_iteration, natural_modes, IterationSettings};
use fullcar::analysis::transient::{free_vibration, integrate, Method};
use fullcar::Parameters;
use nalgebra::SVector;
use proptest::prelude::*;

/// Random cars spanning small city cars to heavy vans, and odd but valid corners of the space.
fn car() -> impl Strategy<Value = Parameters> {
    (
        (20.0..300.0f64, 20.0..300.0f64, 200.0..4000.0f64),
        (2.0..80.0f64, 2.0..80.0f64, 100.0..3000.0f64, 200.0..6000.0f64),
        (5e4..6e5f64, 5e3..2e5f64, 5e3..2e5f64),
        (0.0..500.0f64, 0.0..8000.0f64, 0.0..8000.0f64),
        (0.4..3.0f64, 0.4..3.0f64, 0.4..1.0f64),
    )
        .prop_map(|((m1, m2, m3), (i1, i2, i3, i4), (k1, k2, k3), (c1, c2, c3), (l1, l2, b))| Parameters {
            m1, m2, m3, I1: i1, I2: i2, I3: i3, I4: i4, k1, k2, k3, c1, c2, c3, L1: l1, L2: l2, B: b,
            ..Parameters::default()
        })
}

/// Whether a car's n × n part of a padded matrix is symmetric positive definite.
fn symmetric_positive_definite(s: &System, m: &fullcar::model::assembly::Mat7) -> bool {
    let m = s.square(m);
    (&m - m.transpose()).abs().max() <= 1e-9 * m.abs().max() && m.cholesky().is_some()
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 256, .. ProptestConfig::default() })]

    #[test]
    fn mass_and_stiffness_are_symmetric_positive_definite(p in car()) {
        let s = System::new(&p).unwrap();
        prop_assert!(symmetric_positive_definite(&s, &s.mass));
        prop_assert!(symmetric_positive_definite(&s, &s.stiffness));
        prop_assert!((s.damping - s.damping.transpose()).abs().max() <= 1e-9 * s.damping.abs().max().max(1.0));
    }

    #[test]
    fn eigenvalues_are_real_positive_and_modes_mass_orthonormal(p in car()) {
        let s = System::new(&p).unwrap();
        let modes = natural_modes(&s).unwrap();
        prop_assert_eq!(modes.len(), 7);
        for a in &modes {
            prop_assert!(a.omega > 0.0 && a.omega.is_finite());
            let phi = SVector::<f64, 8>::from_row_slice(&a.shape);
            let kphi = s.stiffness * phi;
            let residual = (kphi - s.mass * phi * a.omega * a.omega).norm();
            prop_assert!(residual <= 1e-7 * kphi.norm(), "residual {}", residual);
            for b in &modes {
                let psi = SVector::<f64, 8>::from_row_slice(&b.shape);
                let product = (phi.transpose() * s.mass * psi)[(0, 0)];
                let expected = if std::ptr::eq(a, b) { 1.0 } else { 0.0 };
                prop_assert!((product - expected).abs() < 1e-7, "φᵀMψ = {}", product);
            }
        }
    }

    #[test]
    fn matrix_iteration_agrees_with_the_eigen_solver(p in car()) {
        let s = System::new(&p).unwrap();
        let exact = natural_modes(&s).unwrap();
        let iterated = matrix_iteration(&s, IterationSettings { tolerance: 1e-12, max_iterations: 1_000_000 }).unwrap();
        for (e, i) in exact.iter().zip(&iterated) {
            // Nearly equal eigenvalues converge slowly; the Rayleigh quotient still agrees.
            prop_assert!((e.frequency_hz - i.frequency_hz).abs() <= 1e-6 * e.frequency_hz, "{} vs {}", e.frequency_hz, i.frequency_hz);
        }
    }

    #[test]
    fn frequency_response_static_limit(p in car()) {
        // All four wheels raised equally and slowly: the car follows as a rigid body.
        let s = System::new(&p).unwrap();
        let all = [Some(Harmonic { amplitude: 0.01, phase_deg: 0.0 }); 4];
        let r = frequency_response(&s, &[0.0], &all).unwrap();
        for i in 0..3 {
            prop_assert!((r.amplitude[i][0] - 1.0).abs() < 1e-9);
        }
        for i in 3..7 {
            prop_assert!(r.amplitude[i][0].abs() < 1e-9);
        }
    }

    #[test]
    fn free_vibration_conserves_energy_without_damping_and_loses_it_with(p in car(), seed in 0u64..1000) {
        let q0: [f64; 8] = std::array::from_fn(|i| if i == 7 { 0.0 } else { 0.01 * (((seed + 17 * i as u64) % 13) as f64 / 6.0 - 1.0) });
        let undamped = System::new(&p.undamped()).unwrap();
        let t = integrate(&undamped, &free_vibration(q0, [0.0; 8], 1.0, 1e-3, Method::Exact)).unwrap();
        let e0 = t.energy[0];
        prop_assume!(e0 > 1e-12);
        prop_assert!(t.energy.iter().all(|e| (e - e0).abs() <= 1e-8 * e0));
        if p.is_damped() {
            let damped = System::new(&p).unwrap();
            let t = integrate(&damped, &free_vibration(q0, [0.0; 8], 1.0, 1e-3, Method::Exact)).unwrap();
            prop_assert!(t.energy.windows(2).all(|w| w[1] <= w[0] * (1.0 + 1e-9) + 1e-15));
        }
    }

    #[test]
    fn exact_and_rk4_agree_at_a_small_step(p in car()) {
        let s = System::new(&p).unwrap();
        let q0 = [0.01, -0.01, 0.005, 0.002, 0.01, -0.005, 0.003, 0.0];
        let limit = integrate(&s, &free_vibration(q0, [0.0; 8], 1e-3, 1e-3, Method::Exact)).unwrap().stats.stability_limit;
        // ω_max·h ≈ 0.03: RK4's global error is then about 1e-6 of the motion over 0.5 s.
        let h = (limit / 100.0).min(1e-3);
        let exact = integrate(&s, &free_vibration(q0, [0.0; 8], 0.5, h, Method::Exact)).unwrap();
        let rk4 = integrate(&s, &free_vibration(q0, [0.0; 8], 0.5, h, Method::Rk4)).unwrap();
        for i in 0..7 {
            for k in (0..exact.time.len()).step_by(37) {
                prop_assert!((exact.displacement[i][k] - rk4.displacement[i][k]).abs() < 1e-5 * 0.01);
            }
        }
    }

    #[test]
    fn symbolic_entries_evaluate_to_the_papers_closed_forms(p in car()) {
        // The assembled matrices, evaluated from their symbolic entries, against eqs. (11), (12),
        // (16), (17) written out from the paper (C has K's form with c for k).
        let sym = full_car_symbolic();
        let v = p.values();
        let k = paper_matrix(&p, p.k1, p.k2, p.k3);
        let c = paper_matrix(&p, p.c1, p.c2, p.c3);
        let (kmax, cmax) = (k.iter().flatten().fold(0.0f64, |a, b| a.max(b.abs())), c.iter().flatten().fold(1.0f64, |a, b| a.max(b.abs())));
        for i in 0..7 {
            for j in 0..7 {
                prop_assert!((sym.stiffness[i][j].eval_values(&v) - k[i][j]).abs() <= 1e-12 * kmax, "K[{}][{}]", i, j);
                prop_assert!((sym.damping[i][j].eval_values(&v) - c[i][j]).abs() <= 1e-12 * cmax, "C[{}][{}]", i, j);
            }
        }
        let s = System::new(&p).unwrap();
        prop_assert!((s.stiffness[(3, 3)] - k[3][3]).abs() <= 1e-12 * kmax);
    }
}

/// The paper's K (eqs. 12 and 17) or, with damping coefficients, C (eqs. 11 and 16), 7×7.
fn paper_matrix(p: &Parameters, a1: f64, a2: f64, a3: f64) -> [[f64; 7]; 7] {
    let (l1, l2, b2) = (p.L1, p.L2, p.B * p.B);
    let mut m = [[0.0; 7]; 7];
    let g1 = [
        [2.0 * (a1 + a2), 0.0, -2.0 * a2, -2.0 * a2 * l1],
        [0.0, 2.0 * (a1 + a3), -2.0 * a3, 2.0 * a3 * l2],
        [-2.0 * a2, -2.0 * a3, 2.0 * (a2 + a3), 2.0 * (a2 * l1 - a3 * l2)],
        [-2.0 * a2 * l1, 2.0 * a3 * l2, 2.0 * (a2 * l1 - a3 * l2), 2.0 * (a2 * l1 * l1 + a3 * l2 * l2)],
    ];
    let g2 = [
        [2.0 * (a1 + a2) * b2, 0.0, -2.0 * a2 * b2],
        [0.0, 2.0 * (a1 + a3) * b2, -2.0 * a3 * b2],
        [-2.0 * a2 * b2, -2.0 * a3 * b2, 2.0 * (a2 + a3) * b2],
    ];
    for i in 0..4 {
        for j in 0..4 {
            m[i][j] = g1[i][j];
        }
    }
    for i in 0..3 {
        for j in 0..3 {
            m[4 + i][4 + j] = g2[i][j];
        }
    }
    m
}

/// Badly scaled cars at the edges of the accepted range: every result stays physical, or the
/// call says why not.
#[test]
fn ill_conditioned_cars_give_physical_results() {
    use fullcar::analysis::modal::damped_modes;
    let base = Parameters::default();
    let cars = [
        Parameters { m3: 1e-6, ..base },
        Parameters { I1: 1e-9, ..base },
        Parameters { k1: 1e12, ..base },
        Parameters { k2: 1e-9, k3: 1e-9, ..base },
        Parameters { c1: 1e12, ..base },
        Parameters { B: 1e-9, ..base },
        Parameters { m3: 1e12, I3: 1e12, I4: 1e12, ..base },
    ];
    for p in cars {
        let s = System::new(&p).unwrap();
        let modes = natural_modes(&s).unwrap();
        for m in &modes {
            let phi = SVector::<f64, 8>::from_row_slice(&m.shape);
            let kphi = s.stiffness * phi;
            assert!((kphi - s.mass * phi * m.omega * m.omega).norm() <= 1e-6 * kphi.norm(), "{p:?}");
        }
        for d in damped_modes(&s).unwrap() {
            assert!(d.real <= 1e-9 * d.natural_frequency_hz, "a passive car cannot have a growing root: {d:?} for {p:?}");
            assert!(d.damping_ratio >= -1e-9 && d.damping_ratio <= 1.0 + 1e-9, "{d:?}");
        }
        let all = [Some(Harmonic { amplitude: 0.01, phase_deg: 0.0 }); 4];
        let r = frequency_response(&s, &[0.0], &all).unwrap();
        for i in 0..3 {
            assert!((r.amplitude[i][0] - 1.0).abs() < 1e-6, "static lift of coordinate {i} is {} for {p:?}", r.amplitude[i][0]);
        }
    }
}
