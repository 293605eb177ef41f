//! Transient response (paper, section 5) by two integrators behind one interface: the paper's
//! classical RK4, and the exact discretisation of the linear model with a first-order hold.

use crate::model::assembly::System;
use crate::error::ModelError;
use crate::model::{ElementKind, DOF, INPUTS};
use crate::inputs::signals::{Signal, WheelSignals};
use crate::analysis::statespace::{discretise, rk4_step_limit, GroupModel};
use crate::inputs::road::RoadProfile;
use std::f64::consts::PI;
use std::sync::Arc;

/// Most time steps in one call; the output holds about 30 series of this length.
pub const MAX_STEPS: usize = 200_000;
/// Longest duration accepted, s.
pub const MAX_DURATION: f64 = 3600.0;
/// Shortest time step accepted, s: far below any mode of a car, far above underflow.
pub const MIN_TIME_STEP: f64 = 1e-7;

/// The integrator.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Method {
    /// Classical fourth-order Runge–Kutta, the paper's method.
    Rk4,
    /// The matrix exponential with a first-order input hold: exact for inputs linear between samples.
    Exact,
}

impl Method {
    /// The JS name.
    pub fn name(self) -> &'static str {
        match self {
            Method::Rk4 => "rk4",
            Method::Exact => "exact",
        }
    }
}

/// What to integrate.
#[derive(Debug, Clone)]
pub struct TransientOptions {
    /// End time, s; samples are t = 0, h, …, N·h with N = ⌈duration/h⌉, so the last may pass it.
    pub duration: f64,
    /// Step h, s.
    pub time_step: f64,
    /// Integrator.
    pub method: Method,
    /// Road inputs.
    pub wheels: WheelSignals,
    /// q(0).
    pub initial_displacement: [f64; DOF],
    /// q̇(0⁻), before any road input at t = 0 acts.
    pub initial_velocity: [f64; DOF],
}

/// Counters, in the manner of ODE solvers' statistics.
#[derive(Debug, Clone, PartialEq)]
pub struct Stats {
    /// Steps taken.
    pub steps: usize,
    /// Right-hand-side evaluations (RK4) or matrix–vector steps (exact).
    pub evaluations: usize,
    /// The RK4 stability limit for this car, s.
    pub stability_limit: f64,
    /// The highest natural frequency |s|/2π of the damped system, Hz.
    pub highest_frequency_hz: f64,
}

/// The integrated motion.
#[derive(Debug, Clone)]
pub struct Trajectory {
    /// Sample times, s.
    pub time: Vec<f64>,
    /// q per coordinate.
    pub displacement: Vec<Vec<f64>>,
    /// q̇ per coordinate.
    pub velocity: Vec<Vec<f64>>,
    /// Body vertical acceleration ẍ3, m/s².
    pub body_acceleration: Vec<f64>,
    /// Road inputs y per wheel.
    pub road: Vec<Vec<f64>>,
    /// Mechanical energy ½q̇ᵀMq̇ + ½Σkδ², J.
    pub energy: Vec<f64>,
    /// Counters.
    pub stats: Stats,
    /// Conditions the user should know about.
    pub warnings: Vec<String>,
}

/// Validates the options and returns the number of steps.
pub fn step_count(duration: f64, time_step: f64) -> Result<usize, ModelError> {
    if !(duration.is_finite() && duration > 0.0 && duration <= MAX_DURATION) {
        return Err(ModelError::option("duration", duration, format!("a duration > 0 and ≤ {} s", crate::text::numfmt::number(MAX_DURATION))));
    }
    if !(time_step.is_finite() && time_step >= MIN_TIME_STEP && time_step <= duration) {
        return Err(ModelError::option("timeStep", time_step, format!("a step ≥ {} s and ≤ the duration ({} s)", crate::text::numfmt::exponential(MIN_TIME_STEP, 3), crate::text::numfmt::number(duration))));
    }
    let steps = (duration / time_step - 1e-9).ceil();
    if steps > MAX_STEPS as f64 {
        return Err(ModelError::option(
            "timeStep",
            time_step,
            format!("a step giving at most {MAX_STEPS} steps (duration/timeStep = {}); use a step ≥ {} s", crate::text::numfmt::fixed(steps, 0), crate::text::numfmt::exponential(duration / MAX_STEPS as f64, 4)),
        ));
    }
    Ok(steps as usize)
}

/// The inputs on the half-step grid t = j·h/2, j = 0..2N, for every wheel. RK4 reads the
/// midpoints (odd j); the exact method reads only the sample times (even j), so with
/// `midpoints` false the odd entries are left at zero and cost nothing.
fn input_grid(wheels: &WheelSignals, h: f64, steps: usize, midpoints: bool) -> Vec<[f64; INPUTS]> {
    let count = 2 * steps + 1;
    let stride = if midpoints { 1 } else { 2 };
    let samples = (count - 1) / stride + 1;
    let mut grid = vec![[0.0; INPUTS]; count];
    // Road distance between two entries read, for a wheel moving at `speed`.
    let spacing = |speed: f64| speed * h / 2.0 * stride as f64;
    let tracks = shared_tracks(wheels, spacing, samples);
    for (r, list) in wheels.0.iter().enumerate() {
        for s in list {
            match s {
                Signal::Road { profile, speed, offset } => {
                    let dx = spacing(*speed);
                    let shared = tracks.iter().find_map(|t| t.slice(profile, dx, -offset, samples));
                    let own;
                    let heights = match shared {
                        Some(heights) => heights,
                        None => {
                            own = profile.heights(-offset, dx, samples);
                            &own[..]
                        }
                    };
                    for (j, z) in heights.iter().enumerate() {
                        grid[j * stride][r] += z;
                    }
                }
                Signal::Impulse { .. } => {}
                other => {
                    for (j, row) in grid.iter_mut().enumerate().step_by(stride) {
                        row[r] += other.value(j as f64 * h / 2.0);
                    }
                }
            }
        }
    }
    grid
}

/// One road profile sampled once for every wheel that runs over it at the same spacing.
struct SharedTrack {
    profile: Arc<RoadProfile>,
    dx: f64,
    start: f64,
    heights: Vec<f64>,
}

impl SharedTrack {
    /// The `samples` heights from x0 on, if this track holds them.
    fn slice(&self, profile: &Arc<RoadProfile>, dx: f64, x0: f64, samples: usize) -> Option<&[f64]> {
        if !Arc::ptr_eq(&self.profile, profile) || self.dx != dx {
            return None;
        }
        let lead = whole_samples(x0 - self.start, dx)?;
        self.heights.get(lead..lead + samples)
    }
}

/// `distance / dx` if it is a whole number of samples (to rounding), else None.
fn whole_samples(distance: f64, dx: f64) -> Option<usize> {
    let n = distance / dx;
    let whole = n.round();
    ((0.0..=1e7).contains(&whole) && (n - whole).abs() <= 1e-9 * whole.max(1.0)).then_some(whole as usize)
}

/// The front and rear wheels of a track meet the same profile a wheelbase apart. When that delay
/// is a whole number of samples, the profile is evaluated once, from the earliest point any wheel
/// needs, and each wheel reads its stretch of it (the heights are a sum of 200 sinusoids per
/// sample, the costly part of a random-road run).
fn shared_tracks(wheels: &WheelSignals, dx_of: impl Fn(f64) -> f64, samples: usize) -> Vec<SharedTrack> {
    let mut groups: Vec<(&Arc<RoadProfile>, f64, Vec<f64>)> = Vec::new();
    for s in wheels.0.iter().flatten() {
        if let Signal::Road { profile, speed, offset } = s {
            let dx = dx_of(*speed);
            match groups.iter_mut().find(|(p, d, _)| Arc::ptr_eq(p, profile) && *d == dx) {
                Some((_, _, starts)) => starts.push(-offset),
                None => groups.push((profile, dx, vec![-offset])),
            }
        }
    }
    groups
        .into_iter()
        .filter(|(_, _, starts)| starts.len() > 1)
        .filter_map(|(profile, dx, starts)| {
            let start = starts.iter().copied().fold(f64::INFINITY, f64::min);
            let leads: Option<Vec<usize>> = starts.iter().map(|&x0| whole_samples(x0 - start, dx)).collect();
            let longest = leads?.into_iter().max()? + samples;
            // Only when the wheels' stretches overlap: at a crawl or a tiny step the delay can be
            // many runs long, and one long evaluation would cost more than one per wheel.
            (longest < starts.len() * samples)
                .then(|| SharedTrack { profile: profile.clone(), dx, start, heights: profile.heights(start, dx, longest) })
        })
        .collect()
}

/// Numeric deflection rows (d over q, e over y) and coefficient of every spring, for the energy.
fn spring_rows(system: &System) -> Vec<(f64, [f64; DOF], [f64; INPUTS])> {
    let model = crate::model::assembly::full_car_model();
    let values = system.params.values();
    model
        .elements
        .iter()
        .filter(|e| e.kind == ElementKind::Spring)
        .map(|e| {
            let delta = e.deflection(model);
            let k = system.params.get(e.coefficient).unwrap_or(0.0);
            let mut d = [0.0; DOF];
            let mut y = [0.0; INPUTS];
            for i in 0..DOF {
                d[i] = delta.coordinates[i].eval_values(&values);
            }
            for r in 0..INPUTS {
                y[r] = delta.inputs[r].eval_values(&values);
            }
            (k, d, y)
        })
        .collect()
}

/// The eigenvalues (re, im) of every group's state matrix, and the highest |s|.
/// A passive car has no growing root, so a slightly positive real part (rounding on a slow root)
/// is taken as zero rather than as a reason to refuse every step.
pub(crate) fn spectrum(system: &System) -> Result<(Vec<(f64, f64)>, f64), ModelError> {
    let roots = crate::analysis::modal::state_eigenvalues(system)?;
    let eig: Vec<(f64, f64)> = roots.iter().map(|s| (s.re.min(0.0), s.im)).collect();
    let top = roots.iter().map(|s| s.norm()).fold(0.0, |a: f64, b| if b > a { b } else { a }) / (2.0 * PI);
    Ok((eig, top))
}

/// Integrates the motion.
pub fn integrate(system: &System, options: &TransientOptions) -> Result<Trajectory, ModelError> {
    integrate_with_spectrum(system, options, &spectrum(system)?)
}

/// Integrates the motion with the car's spectrum already known, for callers that integrate the
/// same car many times.
pub(crate) fn integrate_with_spectrum(system: &System, options: &TransientOptions, spectrum: &(Vec<(f64, f64)>, f64)) -> Result<Trajectory, ModelError> {
    let steps = step_count(options.duration, options.time_step)?;
    options.wheels.validate()?;
    for i in 0..DOF {
        for (name, v) in [("initial.displacement", options.initial_displacement[i]), ("initial.velocity", options.initial_velocity[i])] {
            if !(v.is_finite() && v.abs() <= 1e3) {
                return Err(ModelError::option(format!("{name}[{i}]"), v, "a finite number with |value| ≤ 1000"));
            }
        }
    }
    let h = options.time_step;
    let (eigenvalues, highest) = (&spectrum.0, spectrum.1);
    let limit = rk4_step_limit(eigenvalues);
    let mut warnings = Vec::new();
    if options.method == Method::Rk4 && h > limit {
        return Err(ModelError::option(
            "timeStep",
            h,
            format!(
                "a step within RK4's stability limit {limit} s for this car (highest natural frequency {} Hz); use timeStep ≤ {limit} s or method \"exact\"",
                crate::text::numfmt::fixed(highest, 3),
                limit = crate::text::numfmt::exponential(limit, 5),
            ),
        ));
    }
    if h * highest * 2.0 > 1.0 {
        warnings.push(format!(
            "timeStep {} s samples the highest mode ({} Hz) fewer than twice per period: the samples alias it; use timeStep ≤ {} s to resolve it",
            crate::text::numfmt::number(h),
            crate::text::numfmt::fixed(highest, 2),
            crate::text::numfmt::exponential(0.5 / highest, 3)
        ));
    }
    let grid = input_grid(&options.wheels, h, steps, options.method == Method::Rk4);
    // Road-velocity impulses, as the ∫ẏ dt each sample receives: spread evenly over the steps
    // that their width covers (at least one), so a wide one acts as the force it is.
    let mut impulses: Vec<[f64; INPUTS]> = Vec::new();
    for (r, list) in options.wheels.0.iter().enumerate() {
        for s in list {
            if let Some((strength, delay, width)) = s.impulse() {
                let first = (delay / h - 1e-9).ceil().max(0.0) as usize;
                let count = ((width / h).round() as usize).max(1);
                if impulses.is_empty() {
                    impulses = vec![[0.0; INPUTS]; steps + 1];
                }
                for k in first..(first + count).min(steps + 1) {
                    impulses[k][r] += strength / count as f64;
                }
            }
        }
    }
    if !impulses.is_empty() && system.params.c1 == 0.0 {
        warnings.push("an impulse in road velocity acts only through the tyre damping c1, which is 0: it has no effect".into());
    }
    let count = steps + 1;
    let mut out = Trajectory {
        time: (0..count).map(|k| k as f64 * h).collect(),
        displacement: vec![vec![0.0; count]; DOF],
        velocity: vec![vec![0.0; count]; DOF],
        body_acceleration: vec![0.0; count],
        road: (0..INPUTS).map(|r| (0..count).map(|k| grid[2 * k][r]).collect()).collect(),
        energy: vec![0.0; count],
        stats: Stats { steps, evaluations: 0, stability_limit: limit, highest_frequency_hz: highest },
        warnings,
    };
    // A road profile is not flat before t = 0: start on it in static equilibrium,
    // q(0) = q0 + K⁻¹Ky·y(0), instead of dropping the car onto it with a step at t = 0.
    let pre_road: [f64; INPUTS] = std::array::from_fn(|r| options.wheels.0[r].iter().filter(|s| matches!(s, Signal::Road { .. })).map(|s| s.value(0.0)).sum());
    let mut start = options.clone();
    if pre_road.iter().any(|&y| y != 0.0) {
        let y = nalgebra::SVector::<f64, INPUTS>::from_row_slice(&pre_road);
        let offset = system
            .stiffness
            .cholesky()
            .map(|c| c.solve(&(system.input_stiffness * y)))
            .ok_or_else(|| ModelError::numerical("transient response", "the stiffness matrix is not positive definite"))?;
        for i in 0..DOF {
            start.initial_displacement[i] += offset[i];
        }
    }
    for idx in &system.groups {
        let model = GroupModel::new(system, idx)?;
        integrate_group(system, &model, &start, &grid, &impulses, &pre_road, steps, &mut out)?;
    }
    road_energy(system, &mut out);
    if out.displacement.iter().flatten().any(|v| !v.is_finite()) {
        return Err(ModelError::numerical("transient response", "the solution overflowed; check the inputs and the step"));
    }
    Ok(out)
}

/// ½yᵀK_yy y: the part of the springs' energy that depends on the road alone (K_yy = Σ k·e·eᵀ),
/// over its non-zero entries only.
fn road_energy(system: &System, out: &mut Trajectory) {
    let mut kyy = [[0.0; INPUTS]; INPUTS];
    for (k, _, e) in spring_rows(system) {
        for r in 0..INPUTS {
            for c in 0..INPUTS {
                kyy[r][c] += 0.5 * k * e[r] * e[c];
            }
        }
    }
    for r in 0..INPUTS {
        for c in 0..INPUTS {
            let coefficient = kyy[r][c];
            if coefficient == 0.0 || out.road[r].iter().all(|&y| y == 0.0) || out.road[c].iter().all(|&y| y == 0.0) {
                continue;
            }
            for ((e, a), b) in out.energy.iter_mut().zip(&out.road[r]).zip(&out.road[c]) {
                *e += coefficient * a * b;
            }
        }
    }
}

/// Fixed-size, row-major copy of a matrix, so the step loops unroll.
fn fixed<const R: usize, const C: usize>(m: &nalgebra::DMatrix<f64>) -> [[f64; C]; R] {
    let mut out = [[0.0; C]; R];
    for (r, row) in out.iter_mut().enumerate() {
        for (c, v) in row.iter_mut().enumerate() {
            *v = m[(r, c)];
        }
    }
    out
}

#[inline(always)]
fn dot<const C: usize>(row: &[f64; C], x: &[f64; C]) -> f64 {
    let mut s = 0.0;
    for c in 0..C {
        s += row[c] * x[c];
    }
    s
}

#[allow(clippy::too_many_arguments)]
fn integrate_group(
    system: &System,
    model: &GroupModel,
    options: &TransientOptions,
    grid: &[[f64; INPUTS]],
    impulses: &[[f64; INPUTS]],
    pre_road: &[f64; INPUTS],
    steps: usize,
    out: &mut Trajectory,
) -> Result<(), ModelError> {
    macro_rules! sized {
        ($($n:literal => $s:literal),*) => {
            match model.size() {
                $($n => run_group::<$n, $s>(system, model, options, grid, impulses, pre_road, steps, out),)*
                other => Err(ModelError::numerical("transient response", format!("a group of {other} coordinates is not supported"))),
            }
        };
    }
    // The full car always splits into groups of 4 and 3 (its matrices' structure does not depend
    // on the numbers); each size is a fully unrolled copy of the stepper, so only these two exist.
    sized!(3 => 6, 4 => 8)
}

/// Integrates one group of N coordinates (state size S = 2N) and records its outputs and its
/// share of the energy, ½q̇ᵀMq̇ + ½qᵀKq − qᵀKy·y (exact because K and M are block diagonal).
fn run_group<const N: usize, const S: usize>(
    system: &System,
    model: &GroupModel,
    options: &TransientOptions,
    grid: &[[f64; INPUTS]],
    impulses: &[[f64; INPUTS]],
    pre_road: &[f64; INPUTS],
    steps: usize,
    out: &mut Trajectory,
) -> Result<(), ModelError> {
    let h = options.time_step;
    let idx = &model.coordinates;
    let a: [[f64; S]; S] = fixed(&model.a);
    let b: [[f64; INPUTS]; S] = fixed(&model.b);
    let feed: [[f64; INPUTS]; N] = fixed(&model.velocity_feedthrough);
    let half_m: [[f64; N]; N] = fixed(&(System::block(&system.mass, idx) * 0.5));
    let half_k: [[f64; N]; N] = fixed(&(System::block(&system.stiffness, idx) * 0.5));
    let ky: [[f64; INPUTS]; N] = fixed(&System::input_block(&system.input_stiffness, idx));
    // The body's bounce x3 has no road feed-through, so ẍ3 is its v̇ row of A z + B y.
    let bounce_row = idx.iter().position(|&i| i == 2).filter(|&r| feed[r].iter().all(|&f| f == 0.0));
    let mut z = [0.0; S];
    // v = q̇ − M⁻¹Cy·y is continuous across a jump of y, so z(0) = [q0; q̇(0⁻) − M⁻¹Cy·y(0⁻)],
    // with y(0⁻) the road that was already there (a profile; signals start from a flat road).
    // A signal's jump at t = 0 then gives q̇(0⁺) = v + M⁻¹Cy·y(0⁺): the damper's impulse.
    for (r, &i) in idx.iter().enumerate() {
        z[r] = options.initial_displacement[i];
        z[N + r] = options.initial_velocity[i] - dot(&feed[r], pre_road);
    }
    let record = |z: &[f64; S], k: usize, out: &mut Trajectory| {
        let y = &grid[2 * k];
        // Most samples of a pulse or a bump have the road flat: skip its terms there.
        let flat = y.iter().all(|&w| w == 0.0);
        let mut q = [0.0; N];
        let mut v = [0.0; N];
        for r in 0..N {
            q[r] = z[r];
            v[r] = if flat { z[N + r] } else { z[N + r] + dot(&feed[r], y) };
        }
        let mut e = 0.0;
        for r in 0..N {
            let spring = if flat { dot(&half_k[r], &q) } else { dot(&half_k[r], &q) - dot(&ky[r], y) };
            e += v[r] * dot(&half_m[r], &v) + q[r] * spring;
        }
        out.energy[k] += e;
        for (r, &i) in idx.iter().enumerate() {
            out.displacement[i][k] = q[r];
            out.velocity[i][k] = v[r];
        }
        if let Some(r) = bounce_row {
            out.body_acceleration[k] = if flat { dot(&a[N + r], z) } else { dot(&a[N + r], z) + dot(&b[N + r], y) };
        }
    };
    let apply_impulses = |k: usize, z: &mut [f64; S]| {
        if let Some(kick) = impulses.get(k) {
            for r in 0..N {
                z[N + r] += dot(&feed[r], kick);
            }
        }
    };
    apply_impulses(0, &mut z);
    record(&z, 0, out);
    let active: [bool; INPUTS] = std::array::from_fn(|w| grid.iter().any(|y| y[w] != 0.0));
    match options.method {
        Method::Exact => {
            let d = discretise(model, h)?;
            let phi: [[f64; S]; S] = fixed(&d.phi);
            let g0: [[f64; INPUTS]; S] = fixed(&d.gamma0);
            let g1: [[f64; INPUTS]; S] = fixed(&d.gamma1);
            for k in 0..steps {
                let (y0, y1) = (&grid[2 * k], &grid[2 * k + 2]);
                let quiet = y0.iter().chain(y1.iter()).all(|&v| v == 0.0);
                let mut next = [0.0; S];
                for r in 0..S {
                    let mut v = dot(&phi[r], &z);
                    if !quiet {
                        for w in 0..INPUTS {
                            if active[w] {
                                v += g0[r][w] * y0[w] + g1[r][w] * y1[w];
                            }
                        }
                    }
                    next[r] = v;
                }
                z = next;
                apply_impulses(k + 1, &mut z);
                record(&z, k + 1, out);
            }
            out.stats.evaluations += steps;
        }
        Method::Rk4 => {
            let derivative = |z: &[f64; S], y: &[f64; INPUTS]| -> [f64; S] { std::array::from_fn(|r| dot(&a[r], z) + dot(&b[r], y)) };
            for k in 0..steps {
                let (y0, ym, y1) = (&grid[2 * k], &grid[2 * k + 1], &grid[2 * k + 2]);
                let k1 = derivative(&z, y0);
                let k2 = derivative(&std::array::from_fn(|r| z[r] + 0.5 * h * k1[r]), ym);
                let k3 = derivative(&std::array::from_fn(|r| z[r] + 0.5 * h * k2[r]), ym);
                let k4 = derivative(&std::array::from_fn(|r| z[r] + h * k3[r]), y1);
                for r in 0..S {
                    z[r] += h / 6.0 * (k1[r] + 2.0 * k2[r] + 2.0 * k3[r] + k4[r]);
                }
                apply_impulses(k + 1, &mut z);
                record(&z, k + 1, out);
            }
            out.stats.evaluations += 4 * steps;
        }
    }
    Ok(())
}

/// Free vibration from an initial state, with no road input.
pub fn free_vibration(q0: [f64; DOF], v0: [f64; DOF], duration: f64, time_step: f64, method: Method) -> TransientOptions {
    TransientOptions { duration, time_step, method, wheels: WheelSignals::none(), initial_displacement: q0, initial_velocity: v0 }
}

/// The circular frequency of f Hz.
pub fn omega(f: f64) -> f64 {
    2.0 * PI * f
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::analysis::frf::{complex_response, Harmonic};
    use crate::analysis::modal::natural_modes;
    use crate::model::params::Parameters;

    fn sys(p: Parameters) -> System {
        System::new(&p).unwrap()
    }

    #[test]
    fn undamped_mode_release_oscillates_at_its_frequency() {
        // Closed form: released from a mode shape, q(t) = φ cos(ωt).
        let s = sys(Parameters::default().undamped());
        let modes = natural_modes(&s).unwrap();
        let m = &modes[2];
        let scale = 0.01 / m.shape.iter().map(|v| v.abs()).fold(0.0, f64::max);
        let q0 = m.shape.map(|v| v * scale);
        for method in [Method::Exact, Method::Rk4] {
            let t = integrate(&s, &free_vibration(q0, [0.0; DOF], 2.0, 1e-3, method)).unwrap();
            for k in (0..t.time.len()).step_by(157) {
                for i in 0..DOF {
                    let expected = q0[i] * (m.omega * t.time[k]).cos();
                    assert!((t.displacement[i][k] - expected).abs() < 1e-8, "{method:?} t={} i={i}", t.time[k]);
                }
            }
        }
    }

    #[test]
    fn body_acceleration_of_a_released_mode_is_minus_omega_squared_times_its_bounce() {
        // Closed form: q(t) = φ cos ωt, so ẍ3 = −ω² x3 at every sample.
        let s = sys(Parameters::default().undamped());
        let m = natural_modes(&s).unwrap()[0].clone();
        let q0 = m.shape.map(|v| v * 0.1);
        let t = integrate(&s, &free_vibration(q0, [0.0; DOF], 1.0, 1e-3, Method::Exact)).unwrap();
        for k in (0..t.time.len()).step_by(50) {
            let expected = -m.omega * m.omega * t.displacement[2][k];
            assert!((t.body_acceleration[k] - expected).abs() < 1e-9 * (m.omega * m.omega * q0[2]).abs().max(1e-12));
        }
    }

    #[test]
    fn energy_is_conserved_without_damping_and_decays_with_it() {
        let q0 = [0.01, -0.005, 0.02, 0.003, 0.01, -0.01, 0.004];
        let undamped = integrate(&sys(Parameters::default().undamped()), &free_vibration(q0, [0.0; DOF], 5.0, 1e-3, Method::Exact)).unwrap();
        let e0 = undamped.energy[0];
        assert!(undamped.energy.iter().all(|e| (e - e0).abs() < 1e-9 * e0));
        let rk4 = integrate(&sys(Parameters::default().undamped()), &free_vibration(q0, [0.0; DOF], 5.0, 1e-3, Method::Rk4)).unwrap();
        assert!(rk4.energy.iter().all(|e| (e - e0).abs() < 1e-4 * e0), "RK4 drift is tiny at this step");
        let damped = integrate(&sys(Parameters::default()), &free_vibration(q0, [0.0; DOF], 5.0, 1e-3, Method::Exact)).unwrap();
        assert!(damped.energy.windows(2).all(|w| w[1] <= w[0] * (1.0 + 1e-12)));
        assert!(*damped.energy.last().unwrap() < 1e-3 * damped.energy[0]);
    }

    #[test]
    fn rk4_converges_at_fourth_order_to_the_exact_solution() {
        let s = sys(Parameters::default());
        let q0 = [0.01, 0.0, 0.02, 0.003, 0.01, 0.0, 0.004];
        let v0 = [0.1, 0.0, 0.0, 0.0, 0.0, 0.2, 0.0];
        let exact = integrate(&s, &free_vibration(q0, v0, 1.0, 1e-3, Method::Exact)).unwrap();
        let err = |h: f64| {
            let r = integrate(&s, &free_vibration(q0, v0, 1.0, h, Method::Rk4)).unwrap();
            let last = r.time.len() - 1;
            (0..DOF).map(|i| (r.displacement[i][last] - exact.displacement[i][exact.time.len() - 1]).abs()).fold(0.0, f64::max)
        };
        let (e1, e2) = (err(4e-3), err(2e-3));
        let order = (e1 / e2).log2();
        assert!((order - 4.0).abs() < 0.3, "observed order {order} ({e1:e}, {e2:e})");
    }

    #[test]
    fn harmonic_input_settles_on_the_frequency_response() {
        // Two independent methods: the complex FRF solve and time integration to steady state.
        let s = sys(Parameters::default());
        let f = 2.5;
        let mut w = WheelSignals::none();
        w.0[0].push(Signal::Harmonic { amplitude: 0.01, frequency_hz: f, phase_deg: 0.0, delay: 0.0 });
        w.0[3].push(Signal::Harmonic { amplitude: 0.004, frequency_hz: f, phase_deg: 40.0, delay: 0.0 });
        let opts = TransientOptions { duration: 12.0, time_step: 1e-3, method: Method::Exact, wheels: w, initial_displacement: [0.0; DOF], initial_velocity: [0.0; DOF] };
        let t = integrate(&s, &opts).unwrap();
        let x = complex_response(&s, omega(f), &[Some(Harmonic { amplitude: 0.01, phase_deg: 0.0 }), None, None, Some(Harmonic { amplitude: 0.004, phase_deg: 40.0 })]).unwrap();
        for k in (t.time.len() - 400)..t.time.len() {
            for i in 0..DOF {
                let expected = (x[i] * nalgebra::Complex::new(0.0, omega(f) * t.time[k]).exp()).im;
                // The linear hold's error on a sine is about (ωh)²/12 ≈ 2e-5 relative here.
                assert!((t.displacement[i][k] - expected).abs() < 1e-4 * x[i].norm().max(1e-4), "i={i}: {} vs {expected}", t.displacement[i][k]);
            }
        }
    }

    #[test]
    fn first_order_hold_is_second_order_for_smooth_inputs() {
        let s = sys(Parameters::default());
        let run = |h: f64| {
            let mut w = WheelSignals::none();
            w.0[0].push(Signal::Harmonic { amplitude: 0.01, frequency_hz: 4.0, phase_deg: 0.0, delay: 0.0 });
            let opts = TransientOptions { duration: 1.0, time_step: h, method: Method::Exact, wheels: w, initial_displacement: [0.0; DOF], initial_velocity: [0.0; DOF] };
            let t = integrate(&s, &opts).unwrap();
            t.displacement[0][t.time.len() - 1]
        };
        let reference = run(1e-5 * 2.5);
        let (e1, e2) = ((run(0.02) - reference).abs(), (run(0.01) - reference).abs());
        let order = (e1 / e2).log2();
        assert!(order > 1.8, "observed order {order}");
    }

    #[test]
    fn rk4_beyond_its_stability_limit_is_refused_with_the_limit() {
        let s = sys(Parameters::default());
        let e = integrate(&s, &free_vibration([0.0; DOF], [0.0; DOF], 1.0, 0.05, Method::Rk4)).unwrap_err().to_string();
        assert!(e.contains("timeStep") && e.contains("stability limit"), "{e}");
        assert!(integrate(&s, &free_vibration([0.0; DOF], [0.0; DOF], 1.0, 0.05, Method::Exact)).is_ok());
    }

    #[test]
    fn step_input_jumps_the_axle_velocity_by_the_damper_impulse() {
        // A step Δy under a tyre with damper c1 gives the axle the impulse c1·Δy at once:
        // m1·Δẋ1 = c1·Δy (closed form for the instant after the step).
        let p = Parameters::default();
        let s = sys(p);
        let mut w = WheelSignals::none();
        w.0[0].push(Signal::Step { height: 0.05, delay: 0.0 });
        w.0[1].push(Signal::Step { height: 0.05, delay: 0.0 });
        let t = integrate(&s, &TransientOptions { duration: 0.01, time_step: 1e-4, method: Method::Exact, wheels: w, initial_displacement: [0.0; DOF], initial_velocity: [0.0; DOF] }).unwrap();
        let expected = 2.0 * p.c1 * 0.05 / p.m1;
        assert!((t.velocity[0][0] - expected).abs() < 1e-12, "{} vs {}", t.velocity[0][0], expected);
    }

    #[test]
    fn a_random_road_starts_in_static_equilibrium_not_with_a_drop() {
        let s = sys(Parameters::default());
        let profile = std::sync::Arc::new(crate::inputs::road::RoadProfile::iso8608(crate::inputs::road::class_gd0('C').unwrap(), 3));
        let wheels = crate::inputs::signals::road_profile_wheels(profile.clone(), profile, 20.0, 3.5);
        let t = integrate(&s, &TransientOptions { duration: 5.0, time_step: 1e-3, method: Method::Exact, wheels, initial_displacement: [0.0; DOF], initial_velocity: [0.0; DOF] }).unwrap();
        let rms = (t.body_acceleration.iter().map(|a| a * a).sum::<f64>() / t.time.len() as f64).sqrt();
        // In static equilibrium only the road's velocity acts at t = 0, through c1: a small force.
        assert!(t.body_acceleration[0].abs() < 0.1 * rms, "{} vs rms {rms}", t.body_acceleration[0]);
        // The start is on the road: the body's static offset is the road's mean under its corners.
        assert!(t.displacement[2][0] != 0.0);
    }

    #[test]
    fn the_road_grid_equals_each_wheels_direct_sum() {
        // The grid shares one evaluation of a track between its front and rear wheels when the
        // wheelbase delay is a whole number of samples (3.5 m at 20 m/s and 1 ms: 175) and not
        // otherwise (21.3 m/s); either way each entry must equal the wheel's own direct sum of
        // cosines, Signal::value.
        let right = std::sync::Arc::new(crate::inputs::road::RoadProfile::iso8608(crate::inputs::road::class_gd0('C').unwrap(), 3));
        let left = std::sync::Arc::new(crate::inputs::road::RoadProfile::iso8608(crate::inputs::road::class_gd0('C').unwrap(), 4));
        // 0.01 m/s: a delay of 350 s, far longer than the run, so nothing is shared.
        for speed in [20.0, 21.3, 0.01] {
            let wheels = crate::inputs::signals::road_profile_wheels(right.clone(), left.clone(), speed, 3.5);
            for midpoints in [false, true] {
                let (h, steps) = (1e-3, 1200);
                let grid = input_grid(&wheels, h, steps, midpoints);
                for j in (0..grid.len()).step_by(if midpoints { 7 } else { 14 }) {
                    for r in 0..INPUTS {
                        let direct: f64 = wheels.0[r].iter().map(|s| s.value(j as f64 * h / 2.0)).sum();
                        assert!((grid[j][r] - direct).abs() < 1e-12, "speed {speed}, sample {j}, wheel {r}");
                    }
                }
            }
        }
    }

    #[test]
    fn too_many_steps_are_refused() {
        let s = sys(Parameters::default());
        let e = integrate(&s, &free_vibration([0.0; DOF], [0.0; DOF], 1000.0, 1e-4, Method::Exact)).unwrap_err().to_string();
        assert!(e.contains("timeStep") && e.contains("200000"), "{e}");
    }
}
