//! The transient solver against an independent reference: the analytic piecewise solution of the
//! full 14-state second-order form through its eigen-decomposition. Native only.
//!
//! The reference does not use the solver's state-space form (v = q̇ − M⁻¹Cy·y, groups, the matrix
//! exponential by Taylor series) nor its signals: it works on x = [q; q̇] of all seven coordinates,
//!   ẋ = A x + [0; M⁻¹(Ky y + Cy ẏ)],
//! with inputs that are piecewise constant in y (steps, pulses, potholes) and in ẏ (the impulse's
//! road velocity, with y = 0). Between breakpoints the forcing is constant, so
//!   x(t) = x_p + V e^{Λ(t − b)} V⁻¹ (x(b⁺) − x_p),   x_p = [K⁻¹(Ky y + Cy u); 0],
//! and a jump Δy at b gives the axle ends the damper's impulse: q̇(b⁺) = q̇(b⁻) + M⁻¹Cy·Δy.
#![cfg(not(target_arch = "wasm32"))]

use fullcar::analysis::transient::{integrate, Method, TransientOptions, Trajectory};
use fullcar::inputs::signals::{bump, BumpShape, Sides, Signal, WheelSignals};
use fullcar::{Parameters, System};
use nalgebra::{Complex, DMatrix, DVector};

type C64 = Complex<f64>;

/// A piecewise-constant input, described independently of the solver's signals.
#[derive(Clone, Copy)]
enum Piece {
    /// y_wheel = height on [from, to) (to = ∞ for a step).
    Level { wheel: usize, height: f64, from: f64, to: f64 },
    /// ẏ_wheel = velocity on [from, to) while y stays 0: the force Cy·velocity.
    Velocity { wheel: usize, velocity: f64, from: f64, to: f64 },
}

struct Reference {
    m_inv: DMatrix<f64>,
    k: DMatrix<f64>,
    ky: DMatrix<f64>,
    cy: DMatrix<f64>,
    v: DMatrix<C64>,
    v_inv: DMatrix<C64>,
    lambda: Vec<C64>,
}

impl Reference {
    fn new(s: &System) -> Reference {
        let n = 7;
        let m = DMatrix::from_fn(n, n, |i, j| s.mass[(i, j)]);
        let c = DMatrix::from_fn(n, n, |i, j| s.damping[(i, j)]);
        let k = DMatrix::from_fn(n, n, |i, j| s.stiffness[(i, j)]);
        let ky = DMatrix::from_fn(n, 4, |i, j| s.input_stiffness[(i, j)]);
        let cy = DMatrix::from_fn(n, 4, |i, j| s.input_damping[(i, j)]);
        let m_inv = m.clone().try_inverse().unwrap();
        let mut a = DMatrix::<f64>::zeros(2 * n, 2 * n);
        for i in 0..n {
            a[(i, n + i)] = 1.0;
        }
        a.view_mut((n, 0), (n, n)).copy_from(&(-&m_inv * &k));
        a.view_mut((n, n), (n, n)).copy_from(&(-&m_inv * &c));
        // Eigenvalues from the real Schur form; eigenvectors by inverse iteration on each.
        let lambda: Vec<C64> = a.complex_eigenvalues().iter().copied().collect();
        let ac = a.map(|x| C64::new(x, 0.0));
        let mut v = DMatrix::<C64>::zeros(2 * n, 2 * n);
        for (j, &l) in lambda.iter().enumerate() {
            let shifted = &ac - DMatrix::<C64>::identity(2 * n, 2 * n) * (l * (1.0 + 1e-13));
            let lu = shifted.lu();
            let mut x = DVector::<C64>::from_fn(2 * n, |i, _| C64::new(1.0 + 0.1 * i as f64, 0.3 - 0.05 * i as f64));
            for _ in 0..3 {
                x = lu.solve(&x).unwrap();
                let norm = x.norm();
                x /= C64::new(norm, 0.0);
            }
            v.set_column(j, &x);
        }
        let v_inv = v.clone().try_inverse().unwrap();
        // The decomposition must reproduce A: an outside check on the reference itself.
        let lam = DMatrix::<C64>::from_diagonal(&DVector::from_vec(lambda.clone()));
        let residual = (&v * lam * &v_inv - &ac).iter().fold(0.0f64, |m, z| m.max(z.norm()));
        assert!(residual < 1e-9 * a.amax(), "eigen-decomposition residual {residual:e}");
        Reference { m_inv, k, ky, cy, v, v_inv, lambda }
    }

    /// q(t) at every sample t_k = k·h, k = 0..=steps, for the given pieces, from rest on a flat road.
    fn displacement(&self, pieces: &[Piece], h: f64, steps: usize) -> Vec<Vec<f64>> {
        let n = 7;
        let mut breaks: Vec<f64> = vec![0.0];
        for p in pieces {
            let (from, to) = match *p {
                Piece::Level { from, to, .. } | Piece::Velocity { from, to, .. } => (from, to),
            };
            breaks.push(from);
            if to.is_finite() {
                breaks.push(to);
            }
        }
        breaks.sort_by(|a, b| a.partial_cmp(b).unwrap());
        breaks.dedup();
        let inputs_at = |t: f64| -> ([f64; 4], [f64; 4]) {
            let (mut y, mut u) = ([0.0; 4], [0.0; 4]);
            for p in pieces {
                match *p {
                    Piece::Level { wheel, height, from, to } if t >= from && t < to => y[wheel] += height,
                    Piece::Velocity { wheel, velocity, from, to } if t >= from && t < to => u[wheel] += velocity,
                    _ => {}
                }
            }
            (y, u)
        };
        let equilibrium = |y: &[f64; 4], u: &[f64; 4]| -> DVector<f64> {
            let f = &self.ky * DVector::from_row_slice(y) + &self.cy * DVector::from_row_slice(u);
            let q = self.k.clone().cholesky().unwrap().solve(&f);
            let mut x = DVector::zeros(2 * n);
            x.rows_mut(0, n).copy_from(&q);
            x
        };
        let mut x = DVector::<f64>::zeros(2 * n);
        let mut y_before = [0.0; 4];
        // Per interval: its start, the equilibrium and the modal coefficients of the deviation.
        let mut intervals: Vec<(f64, DVector<f64>, DVector<C64>)> = Vec::new();
        for (j, &b) in breaks.iter().enumerate() {
            let (y, u) = inputs_at(b);
            let dy = DVector::from_fn(4, |r, _| y[r] - y_before[r]);
            let kick = &self.m_inv * &self.cy * dy;
            for i in 0..n {
                x[n + i] += kick[i];
            }
            let xp = equilibrium(&y, &u);
            let coefficients = &self.v_inv * (&x - &xp).map(|v| C64::new(v, 0.0));
            intervals.push((b, xp.clone(), coefficients.clone()));
            if let Some(&next) = breaks.get(j + 1) {
                x = self.evaluate(&xp, &coefficients, next - b);
            }
            y_before = y;
        }
        let mut out = vec![vec![0.0; steps + 1]; n];
        for k in 0..=steps {
            let t = k as f64 * h;
            let (b, xp, c) = intervals.iter().rev().find(|(b, _, _)| *b <= t).unwrap();
            let x = self.evaluate(xp, c, t - b);
            for i in 0..n {
                out[i][k] = x[i];
            }
        }
        out
    }

    fn evaluate(&self, xp: &DVector<f64>, coefficients: &DVector<C64>, tau: f64) -> DVector<f64> {
        let e = DVector::<C64>::from_fn(coefficients.len(), |i, _| coefficients[i] * (self.lambda[i] * tau).exp());
        let x = &self.v * e;
        DVector::from_fn(xp.len(), |i, _| xp[i] + x[i].re)
    }
}

fn run(s: &System, wheels: &WheelSignals, h: f64, duration: f64, method: Method) -> Trajectory {
    let options = TransientOptions { duration, time_step: h, method, wheels: wheels.clone(), initial_displacement: [0.0; 8], initial_velocity: [0.0; 8] };
    integrate(s, &options).unwrap()
}

/// The largest error over the samples, per coordinate relative to that coordinate's peak.
fn error_of_peak(t: &Trajectory, reference: &[Vec<f64>]) -> (f64, usize) {
    let mut worst = (0.0, 0);
    for i in 0..7 {
        let peak = reference[i].iter().fold(0.0f64, |m, v| m.max(v.abs()));
        let error = t.displacement[i].iter().zip(&reference[i]).fold(0.0f64, |m, (a, b)| m.max((a - b).abs()));
        if peak > 0.0 && error / peak > worst.0 {
            worst = (error / peak, i);
        }
    }
    worst
}

const NAMES: [&str; 7] = ["x1", "x2", "x3", "lambda", "gamma1", "gamma2", "gamma"];

/// Four cases with off-grid times on two wheels each: (name, solver signals, reference pieces).
fn cases(s: &System) -> Vec<(&'static str, WheelSignals, Vec<Piece>)> {
    let mut step = WheelSignals::none();
    step.0[0].push(Signal::Step { height: 0.05, delay: 0.012_345_67 });
    step.0[3].push(Signal::Step { height: -0.03, delay: 0.234_567_8 });
    let step_pieces = vec![
        Piece::Level { wheel: 0, height: 0.05, from: 0.012_345_67, to: f64::INFINITY },
        Piece::Level { wheel: 3, height: -0.03, from: 0.234_567_8, to: f64::INFINITY },
    ];
    let mut pulse = WheelSignals::none();
    pulse.0[0].push(Signal::Pulse { height: 0.1, duration: 0.045_678_9, delay: 0.012_345_7 });
    pulse.0[2].push(Signal::Pulse { height: 0.05, duration: 0.033_333_3, delay: 0.111_111_1 });
    let pulse_pieces = vec![
        Piece::Level { wheel: 0, height: 0.1, from: 0.012_345_7, to: 0.012_345_7 + 0.045_678_9 },
        Piece::Level { wheel: 2, height: 0.05, from: 0.111_111_1, to: 0.111_111_1 + 0.033_333_3 },
    ];
    // A 0.6 m pothole 0.05 m deep under the right wheels at 50 km/h: the rear wheel meets it a
    // wheelbase/V later, off the grid.
    let (speed, start) = (50.0 / 3.6, 0.012_345_6);
    let wheelbase = s.params.L1 + s.params.L2;
    let pothole = bump(0.6, -0.05, speed, Sides::Right, BumpShape::Pulse, start, wheelbase).unwrap();
    let pothole_pieces = vec![
        Piece::Level { wheel: 0, height: -0.05, from: start, to: start + 0.6 / speed },
        Piece::Level { wheel: 2, height: -0.05, from: start + wheelbase / speed, to: start + wheelbase / speed + 0.6 / speed },
    ];
    // One impulse a step wide, one shorter than a step, both off the grid.
    let mut impulse = WheelSignals::none();
    impulse.0[0].push(Signal::Impulse { velocity: 500.0, width: 1e-3, delay: 0.000_567_8 });
    impulse.0[1].push(Signal::Impulse { velocity: -300.0, width: 0.000_3, delay: 0.023_456_7 });
    let impulse_pieces = vec![
        Piece::Velocity { wheel: 0, velocity: 500.0, from: 0.000_567_8, to: 0.000_567_8 + 1e-3 },
        Piece::Velocity { wheel: 1, velocity: -300.0, from: 0.023_456_7, to: 0.023_456_7 + 0.000_3 },
    ];
    vec![("step", step, step_pieces), ("pulse", pulse, pulse_pieces), ("pothole", pothole, pothole_pieces), ("impulse", impulse, impulse_pieces)]
}

#[test]
fn exact_method_is_exact_across_jumps_off_the_grid() {
    let s = System::new(&Parameters::default()).unwrap();
    let reference = Reference::new(&s);
    let (h, duration) = (1e-3, 3.0);
    let steps = 3000;
    for (name, wheels, pieces) in cases(&s) {
        let expected = reference.displacement(&pieces, h, steps);
        let (error, worst) = error_of_peak(&run(&s, &wheels, h, duration, Method::Exact), &expected);
        eprintln!("exact, {name}: largest error {error:.3e} of the peak ({})", NAMES[worst]);
        assert!(error <= 1e-8, "exact, {name}: error {error:e} of the peak of {}", NAMES[worst]);
    }
}

#[test]
fn rk4_keeps_its_fourth_order_across_jumps_off_the_grid() {
    let s = System::new(&Parameters::default()).unwrap();
    let reference = Reference::new(&s);
    let duration = 1.0;
    for (name, wheels, pieces) in cases(&s) {
        let errors: Vec<f64> = [4e-3f64, 2e-3, 1e-3]
            .iter()
            .map(|&h| {
                let steps = (duration / h).round() as usize;
                error_of_peak(&run(&s, &wheels, h, duration, Method::Rk4), &reference.displacement(&pieces, h, steps)).0
            })
            .collect();
        let orders = [(errors[0] / errors[1]).log2(), (errors[1] / errors[2]).log2()];
        eprintln!("rk4, {name}: errors {:.3e}, {:.3e}, {:.3e} at 4, 2, 1 ms; observed orders {:.2}, {:.2}", errors[0], errors[1], errors[2], orders[0], orders[1]);
        assert!(orders.iter().all(|&p| p >= 3.5), "rk4, {name}: observed orders {orders:?} (errors {errors:?})");
    }
}

#[test]
fn the_papers_pulse_and_impulse_at_one_millisecond() {
    // The presets: y1 = 0.1 m for 0 ≤ t < 0.05 s, and ẏ1 = 500 m/s for 1 ms from t = 0.
    let s = System::new(&Parameters::default()).unwrap();
    let reference = Reference::new(&s);
    let (h, duration) = (1e-3, 4.0);
    let mut pulse = WheelSignals::none();
    pulse.0[0].push(Signal::Pulse { height: 0.1, duration: 0.05, delay: 0.0 });
    let mut impulse = WheelSignals::none();
    impulse.0[0].push(Signal::Impulse { velocity: 500.0, width: 1e-3, delay: 0.0 });
    let presets = [
        ("paper pulse", pulse, vec![Piece::Level { wheel: 0, height: 0.1, from: 0.0, to: 0.05 }]),
        ("paper impulse", impulse, vec![Piece::Velocity { wheel: 0, velocity: 500.0, from: 0.0, to: 1e-3 }]),
    ];
    for (name, wheels, pieces) in presets {
        let expected = reference.displacement(&pieces, h, 4000);
        for (method, bound) in [(Method::Exact, 1e-6), (Method::Rk4, 1e-4)] {
            let t = run(&s, &wheels, h, duration, method);
            let (error, worst) = error_of_peak(&t, &expected);
            let per: Vec<String> = (0..7)
                .map(|i| {
                    let peak = expected[i].iter().fold(0.0f64, |m, v| m.max(v.abs()));
                    let e = t.displacement[i].iter().zip(&expected[i]).fold(0.0f64, |m, (a, b)| m.max((a - b).abs()));
                    format!("{} {:.2e}", NAMES[i], e / peak)
                })
                .collect();
            eprintln!("{name}, {method:?}: {}", per.join(", "));
            assert!(error <= bound, "{name}, {method:?}: error {error:e} of the peak of {}", NAMES[worst]);
        }
    }
}
