//! Transient response (paper, section 5) by two integrators behind one interface: the paper's
//! classical RK4 (`rk4`), and the exact discretisation of the linear model (`exact`). Both step
//! exactly onto every breakpoint of the inputs (`schedule`), so a jump is treated exactly at any
//! time; `grid` samples the inputs, `group` steps one decoupled group and records its outputs.

pub mod contact;
mod exact;
mod grid;
mod group;
mod rk4;
mod schedule;

use crate::analysis::statespace::{rk4_step_limit, GroupModel};
use crate::error::ModelError;
use crate::inputs::signals::{Signal, WheelSignals};
use crate::weighting::Break;
use crate::model::assembly::System;
use crate::model::{ElementKind, MAX_DOF, INPUTS};
use grid::input_grid;
use schedule::Schedule;
use std::f64::consts::PI;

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
    /// The matrix exponential, stepping onto every breakpoint: exact for inputs linear between
    /// breakpoints, a first-order hold of smooth ones.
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
    pub initial_displacement: [f64; MAX_DOF],
    /// q̇(0⁻), before any road input at t = 0 acts.
    pub initial_velocity: [f64; MAX_DOF],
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
    /// The car's highest undamped natural frequency, Hz.
    pub highest_frequency_hz: f64,
    /// The fastest eigenvalue of the damped system as max|s|/2π, Hz: what RK4's stability limit
    /// and the aliasing warning follow.
    pub fastest_eigenvalue_hz: f64,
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
    /// The seat's vertical acceleration ẍs, m/s² (empty without a seat).
    pub seat_acceleration: Vec<f64>,
    /// Where the body's acceleration jumps or kinks (the inputs' breakpoints), for its
    /// weighting; `None` when they are not known (a run whose wheels lifted).
    pub body_acceleration_breaks: Option<Vec<Break>>,
    /// The same for the seat's acceleration (`None` without a seat).
    pub seat_acceleration_breaks: Option<Vec<Break>>,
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
        return Err(ModelError::option("duration", duration, format!("a duration > 0 and ≤ {} s", crate::numfmt::number(MAX_DURATION))).with_range(f64::MIN_POSITIVE, MAX_DURATION, "s"));
    }
    if !(time_step.is_finite() && time_step >= MIN_TIME_STEP && time_step <= duration) {
        return Err(ModelError::option("timeStep", time_step, format!("a step ≥ {} s and ≤ the duration ({} s)", crate::numfmt::exponential(MIN_TIME_STEP, 3), crate::numfmt::number(duration))).with_range(MIN_TIME_STEP, duration, "s"));
    }
    let steps = (duration / time_step - 1e-9).ceil();
    if steps > MAX_STEPS as f64 {
        return Err(ModelError::option(
            "timeStep",
            time_step,
            format!("a step giving at most {MAX_STEPS} steps (duration/timeStep = {}); use a step ≥ {} s", crate::numfmt::fixed(steps, 0), crate::numfmt::exponential(duration / MAX_STEPS as f64, 4)),
        ).with_min(duration / MAX_STEPS as f64, "s"));
    }
    Ok(steps as usize)
}

/// Numeric deflection rows (d over q, e over y) and coefficient of every spring, for the energy.
fn spring_rows(system: &System) -> Vec<(f64, [f64; MAX_DOF], [f64; INPUTS])> {
    let model = system.model;
    let values = system.params.values();
    model
        .elements
        .iter()
        .filter(|e| e.kind == ElementKind::Spring)
        .map(|e| {
            let delta = e.deflection(model);
            let k = system.params.get(e.coefficient).unwrap_or(0.0);
            let mut d = [0.0; MAX_DOF];
            let mut y = [0.0; INPUTS];
            for i in 0..MAX_DOF {
                d[i] = delta.coordinates[i].eval_values(&values);
            }
            for r in 0..INPUTS {
                y[r] = delta.inputs[r].eval_values(&values);
            }
            (k, d, y)
        })
        .collect()
}

/// The eigenvalues (re, im), the fastest |s|/2π and the highest undamped natural frequency, Hz.
pub(crate) type Spectrum = (Vec<(f64, f64)>, f64, f64);

/// What the car's spectrum sets for a run: the eigenvalues (re, im) of every group's state
/// matrix, the fastest of them as max|s|/2π (Hz; RK4's stability limit follows from them), and the
/// highest undamped natural frequency (Hz).
/// A passive car has no growing root, so a slightly positive real part (rounding on a slow root)
/// is taken as zero rather than as a reason to refuse every step.
pub(crate) fn spectrum(system: &System) -> Result<Spectrum, ModelError> {
    let roots = crate::analysis::modal::state_eigenvalues(system)?;
    let eig: Vec<(f64, f64)> = roots.iter().map(|s| (s.re.min(0.0), s.im)).collect();
    let fastest = roots.iter().map(|s| s.norm()).fold(0.0, |a: f64, b| if b > a { b } else { a }) / (2.0 * PI);
    let highest = crate::analysis::modal::natural_modes(system)?.iter().map(|m| m.frequency_hz).fold(0.0, |a: f64, b| if b > a { b } else { a });
    Ok((eig, fastest, highest))
}

/// Integrates the motion.
///
/// A 0.05 m step under all four wheels at t = 0: the tyre dampers pass the step's impulse to the
/// axles at once, m1·Δẋ1 = 2c1·Δy (two tyres per axle); once the motion has died away the car stands
/// 0.05 m higher as a whole, in static equilibrium on the raised road.
///
/// ```
/// use fullcar::analysis::transient::{integrate, Method, TransientOptions};
/// use fullcar::inputs::signals::{Signal, WheelSignals};
/// use fullcar::model::MAX_DOF;
/// use fullcar::{Parameters, System};
/// let p = Parameters::default();
/// let car = System::new(&p).unwrap();
/// let mut wheels = WheelSignals::none();
/// for wheel in wheels.0.iter_mut() {
///     wheel.push(Signal::Step { height: 0.05, delay: 0.0 });
/// }
/// let options = TransientOptions { duration: 10.0, time_step: 1e-3, method: Method::Exact, wheels, initial_displacement: [0.0; MAX_DOF], initial_velocity: [0.0; MAX_DOF] };
/// let run = integrate(&car, &options).unwrap();
/// assert!((run.velocity[0][0] - 2.0 * p.c1 * 0.05 / p.m1).abs() < 1e-12);
/// let last = run.time.len() - 1;
/// assert!((run.time[last] - 10.0).abs() < 1e-9);
/// for bounce in 0..3 {
///     assert!((run.displacement[bounce][last] - 0.05).abs() < 1e-6); // x1, x2, x3
/// }
/// ```
pub fn integrate(system: &System, options: &TransientOptions) -> Result<Trajectory, ModelError> {
    integrate_with_spectrum(system, options, &spectrum(system)?)
}

/// How a tyre meets the road.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum TyreContact {
    /// The paper's linear tyre, which pulls as well as pushes.
    #[default]
    Linear,
    /// A tyre that pushes but never pulls: a wheel whose total tyre force would fall below zero
    /// lifts off the road until it comes back down.
    Unilateral,
}

impl TyreContact {
    /// The JS name: "linear" or "unilateral".
    pub fn name(self) -> &'static str {
        match self {
            TyreContact::Linear => "linear",
            TyreContact::Unilateral => "unilateral",
        }
    }
}

/// Integrates the motion with the given tyre contact. With unilateral tyres the linear answer
/// stands wherever every tyre's total force stays non-negative at every sample (the tyres never
/// pull, so the two models agree exactly); otherwise the whole run is integrated again with the
/// wheels free to lift, and the record of it is returned beside the motion.
pub fn integrate_with_contact(system: &System, options: &TransientOptions, contact: TyreContact) -> Result<(Trajectory, Option<contact::ContactRecord>), ModelError> {
    let car_spectrum = spectrum(system)?;
    let mut out = integrate_with_spectrum(system, options, &car_spectrum)?;
    if contact == TyreContact::Linear || !pulls(system, options, &out) {
        return Ok((out, None));
    }
    let steps = out.time.len() - 1;
    let schedule = Schedule::new(&options.wheels, options.time_step, steps);
    let limit = rk4_step_limit(&car_spectrum.0);
    let record = contact::integrate(system, options, schedule.irregular_steps(), limit, &mut out, true, None, contact::SWITCHES_PER_STEP)?;
    // A wheel that lifts or lands makes its own jumps and kinks, which no input lists.
    out.body_acceleration_breaks = None;
    out.seat_acceleration_breaks = None;
    out.warnings.push(format!(
        "a wheel left the road ({} lift-off{}): from t = 0 the whole car was integrated with unilateral tyres by RK4{}",
        record.events.iter().filter(|e| e.lift_off).count(),
        if record.events.iter().filter(|e| e.lift_off).count() == 1 { "" } else { "s" },
        if options.method == Method::Exact { " (the matrix exponential holds only for a linear car)" } else { "" }
    ));
    Ok((out, Some(record)))
}

/// Whether a linear run has a tyre pulling at some sample: its total force F_s + k1·δ + c1·δ̇
/// below zero.
fn pulls(system: &System, options: &TransientOptions, t: &Trajectory) -> bool {
    let p = &system.params;
    let static_load = crate::analysis::statics::static_tyre_loads(system);
    (0..INPUTS).any(|r| {
        let row = system.point_row(crate::model::points::axle_end(r));
        (0..t.time.len()).any(|k| {
            let time = t.time[k];
            let u: f64 = (0..system.n()).map(|i| row[i] * t.displacement[i][k]).sum();
            let du: f64 = (0..system.n()).map(|i| row[i] * t.velocity[i][k]).sum();
            let dy: f64 = options.wheels.0[r].iter().map(|s| s.slope_on_piece(time, time) + s.damper_velocity(time)).sum();
            static_load[r] + p.k1 * (t.road[r][k] - u) + p.c1 * (dy - du) < 0.0
        })
    })
}

/// The body's bounce x3, whose acceleration at G3 the ride measures weight.
const BODY_BOUNCE: usize = 2;

/// Where the acceleration of coordinate `i` jumps or kinks over (0, end]: at the inputs'
/// breakpoints, by amounts that follow from the inputs' one-sided limits alone, since q and the
/// state's v = q̇ − M⁻¹Cy·y are continuous across them. From M q̈ = Ky y + Cy w − C q̇ − K q, with
/// w = ẏ + u the damper's road velocity (u an impulse's): a road jump Δy moves q̇ by M⁻¹Cy·Δy (the
/// tyre damper's impulse), so
///   Δq̈ = M⁻¹(Ky Δy + Cy Δw − C Δq̇),   Δ(d q̈/dt) = M⁻¹(Ky Δẏ + Cy Δẇ − C Δq̈ − K Δq̇),
/// row i. `None` for a coordinate whose acceleration the road feeds through (M⁻¹Cy's row i not
/// zero: a Dirac then, and Δẇ would be needed): the body's and the seat's are not fed.
fn acceleration_breaks(system: &System, wheels: &WheelSignals, end: f64, i: usize) -> Option<Vec<Break>> {
    let n = system.n();
    let m_inv = system.square(&system.mass).try_inverse()?;
    // The equations of motion's matrices: a controlled car's closed loop.
    let (c, k) = (system.square(&system.loop_damping), system.square(&system.loop_stiffness));
    let ky = nalgebra::DMatrix::from_fn(n, INPUTS, |r, w| system.input_stiffness[(r, w)]);
    let cy = nalgebra::DMatrix::from_fn(n, INPUTS, |r, w| system.input_damping[(r, w)]);
    let feed = &m_inv * &cy;
    if feed.row(i).iter().any(|v| v.abs() > 1e-12 * feed.amax()) {
        return None;
    }
    // Every breakpoint bounds a piece, those at t = 0 too (the filter's start from rest takes
    // the jump there); a break is kept for those in (0, end].
    let mut times: Vec<f64> = wheels.0.iter().flatten().flat_map(|s| s.breakpoints()).filter(|b| b.is_finite()).collect();
    times.sort_by(f64::total_cmp);
    times.dedup();
    let mut breaks = Vec::new();
    for (j, &b) in times.iter().enumerate() {
        if !(b > 0.0 && b <= end) {
            continue;
        }
        // A time inside the piece on each side, where every signal reads that piece.
        let before = 0.5 * (b + if j > 0 { times[j - 1] } else { b - 1.0 });
        let after = 0.5 * (b + times.get(j + 1).copied().unwrap_or(b + 1.0));
        let change = |f: &dyn Fn(&Signal, f64) -> f64| nalgebra::DVector::from_fn(INPUTS, |w, _| wheels.0[w].iter().map(|s| f(s, after) - f(s, before)).sum::<f64>());
        let dy = change(&|s, inside| s.value_on_piece(b, inside));
        let dslope = change(&|s, inside| s.slope_on_piece(b, inside));
        let du = change(&|s, inside| s.damper_velocity(inside));
        let dq_dot = &feed * &dy;
        let dq_ddot = &m_inv * (&ky * &dy + &cy * (&dslope + &du) - &c * &dq_dot);
        let djerk = &m_inv * (&ky * &dslope - &c * &dq_ddot - &k * &dq_dot);
        let (jump, slope_jump) = (dq_ddot[i], djerk[i]);
        if jump != 0.0 || slope_jump != 0.0 {
            breaks.push(Break { time: b, jump, slope_jump });
        }
    }
    Some(breaks)
}

/// Checks the initial state: finite and at most 1000 in each entry.
fn validate_initial(options: &TransientOptions) -> Result<(), ModelError> {
    for i in 0..MAX_DOF {
        for (name, v) in [("initial.displacement", options.initial_displacement[i]), ("initial.velocity", options.initial_velocity[i])] {
            if !(v.is_finite() && v.abs() <= 1e3) {
                return Err(ModelError::option(format!("{name}[{i}]"), v, "a finite number with |value| ≤ 1000").with_range(-1e3, 1e3, ""));
            }
        }
    }
    Ok(())
}

/// Refuses an RK4 step beyond the stability limit and warns when the step aliases the fastest mode.
fn check_step(options: &TransientOptions, limit: f64, fastest: f64, highest: f64) -> Result<Vec<String>, ModelError> {
    let h = options.time_step;
    if options.method == Method::Rk4 && h > limit {
        return Err(ModelError::option(
            "timeStep",
            h,
            format!(
                "a step within RK4's stability limit {limit} s for this car, set by its fastest eigenvalue (|s|/2π = {} Hz; highest undamped natural frequency {} Hz); use timeStep ≤ {limit} s or method \"exact\"",
                crate::numfmt::fixed(fastest, 3),
                crate::numfmt::fixed(highest, 3),
                limit = crate::numfmt::exponential(limit, 5),
            ),
        )
        .with_limit(crate::error::RK4_STEP_LIMIT, Some(limit), "s"));
    }
    let mut warnings = Vec::new();
    if h * fastest * 2.0 > 1.0 {
        warnings.push(format!(
            "timeStep {} s samples the fastest mode (|s|/2π = {} Hz) fewer than twice per period: the samples alias it; use timeStep ≤ {} s to resolve it",
            crate::numfmt::number(h),
            crate::numfmt::fixed(fastest, 2),
            crate::numfmt::exponential(0.5 / fastest, 3)
        ));
    }
    Ok(warnings)
}

/// The road profile already under each wheel at t = 0⁻ (signals start from a flat road).
fn road_before_start(wheels: &WheelSignals) -> [f64; INPUTS] {
    std::array::from_fn(|r| wheels.0[r].iter().filter(|s| matches!(s, Signal::Road { .. })).map(|s| s.value(0.0)).sum())
}

/// One run laid out, what each group's integration reads: the options with the state the car
/// starts from, the inputs sampled at the steps (and their midpoints, for RK4), the breakpoint
/// schedule, the road already under the wheels at t = 0⁻, and the number of steps.
struct Run<'w> {
    start: TransientOptions,
    grid: Vec<[f64; INPUTS]>,
    schedule: Schedule<'w>,
    pre_road: [f64; INPUTS],
    steps: usize,
}

/// A run made ready: the trajectory's samples allocated (time, road), and the run laid out.
struct Prepared<'w> {
    out: Trajectory,
    run: Run<'w>,
}

/// Validates the options against the car's spectrum and lays the run out.
fn prepare<'w>(system: &System, options: &'w TransientOptions, spectrum: &Spectrum) -> Result<Prepared<'w>, ModelError> {
    let steps = step_count(options.duration, options.time_step)?;
    options.wheels.validate()?;
    validate_initial(options)?;
    let h = options.time_step;
    let (eigenvalues, fastest, highest) = (&spectrum.0, spectrum.1, spectrum.2);
    let limit = rk4_step_limit(eigenvalues);
    let mut warnings = check_step(options, limit, fastest, highest)?;
    let has_impulse = options.wheels.0.iter().flatten().any(|s| s.impulse().is_some());
    if has_impulse && system.params.c1 == 0.0 {
        warnings.push("an impulse in road velocity acts only through the tyre damping c1, which is 0: it has no effect".into());
    }
    let grid = input_grid(&options.wheels, h, steps, options.method == Method::Rk4);
    let schedule = Schedule::new(&options.wheels, h, steps);
    let count = steps + 1;
    let out = Trajectory {
        time: (0..count).map(|k| k as f64 * h).collect(),
        displacement: vec![vec![0.0; count]; system.n()],
        velocity: vec![vec![0.0; count]; system.n()],
        body_acceleration: vec![0.0; count],
        seat_acceleration: if system.n() > crate::model::PAPER_DOF { vec![0.0; count] } else { Vec::new() },
        body_acceleration_breaks: acceleration_breaks(system, &options.wheels, steps as f64 * h, BODY_BOUNCE),
        seat_acceleration_breaks: if system.n() > crate::model::PAPER_DOF { acceleration_breaks(system, &options.wheels, steps as f64 * h, crate::model::PAPER_DOF) } else { None },
        road: (0..INPUTS).map(|r| (0..count).map(|k| grid[2 * k][r]).collect()).collect(),
        energy: vec![0.0; count],
        stats: Stats { steps, evaluations: 0, stability_limit: limit, highest_frequency_hz: highest, fastest_eigenvalue_hz: fastest },
        warnings,
    };
    // A road profile is not flat before t = 0: start on it in static equilibrium,
    // q(0) = q0 + K⁻¹Ky·y(0), instead of dropping the car onto it with a step at t = 0.
    let pre_road = road_before_start(&options.wheels);
    let mut start = options.clone();
    if pre_road.iter().any(|&y| y != 0.0) {
        let n = system.n();
        let force = nalgebra::DVector::from_fn(n, |i, _| (0..INPUTS).map(|r| system.input_stiffness[(i, r)] * pre_road[r]).sum::<f64>());
        // The closed loop's static equilibrium where actuators feed back the displacements.
        let offset = system
            .square(&system.loop_stiffness)
            .lu()
            .solve(&force)
            .ok_or_else(|| ModelError::numerical("transient response", "the stiffness matrix is singular"))?;
        for i in 0..n {
            start.initial_displacement[i] += offset[i];
        }
    }
    Ok(Prepared { out, run: Run { start, grid, schedule, pre_road, steps } })
}

/// Refuses a run whose solution is not finite.
fn check_finite(out: &Trajectory) -> Result<(), ModelError> {
    if out.displacement.iter().chain(&out.velocity).flatten().chain(&out.energy).chain(&out.body_acceleration).chain(&out.seat_acceleration).any(|v| !v.is_finite()) {
        return Err(ModelError::numerical("transient response", "the solution overflowed; check the inputs and the step"));
    }
    Ok(())
}

/// Integrates the motion with the car's spectrum already known, for callers that integrate the
/// same car many times.
pub(crate) fn integrate_with_spectrum(system: &System, options: &TransientOptions, spectrum: &Spectrum) -> Result<Trajectory, ModelError> {
    let Prepared { mut out, run } = prepare(system, options, spectrum)?;
    for idx in &system.groups {
        let model = GroupModel::new(system, idx)?;
        integrate_group(system, &model, &run, &mut out)?;
    }
    road_energy(system, &mut out);
    check_finite(&out)?;
    // A controlled car's actuators work on it, so its energy may rise between breakpoints; its
    // steps were checked against a Lyapunov function of the closed loop instead.
    if options.method == Method::Exact && system.feedback.is_none() {
        check_passive(&out, &options.wheels, &run.schedule, options.time_step)?;
    }
    Ok(out)
}

/// Integrates the car with semi-active dampers in place of its suspension dampers c2 and c3: a
/// nonlinear car, integrated whole by RK4 (`contact`), sub-stepped within the stability limit of
/// the car with every damper at cMin and at cMax, each step cut at the road's breakpoints and, for
/// on-off dampers (Filippov's solution), at each damper's switch; its tyres linear or able to
/// lift. Returns the motion and the record of the dampers' forces and switches (and of any
/// lift-off), whatever `options.method` asks (the matrix exponential holds only for a linear car,
/// which the warnings say).
pub fn integrate_semi_active(system: &System, options: &TransientOptions, tyres: TyreContact, semi: &crate::analysis::control::SemiActive) -> Result<(Trajectory, contact::ContactRecord), ModelError> {
    semi_active_within(system, options, tyres, semi, contact::SWITCHES_PER_STEP)
}

/// `integrate_semi_active`, refusing a step that locates more than `cap` switches.
fn semi_active_within(system: &System, options: &TransientOptions, tyres: TyreContact, semi: &crate::analysis::control::SemiActive, cap: usize) -> Result<(Trajectory, contact::ContactRecord), ModelError> {
    crate::analysis::control::Control::SemiActive(*semi).validate()?;
    let at = |c: f64| System::new(&crate::model::params::Parameters { c2: c, c3: c, ..system.params });
    let (least, most) = (spectrum(&at(semi.c_min)?)?, spectrum(&at(semi.c_max)?)?);
    let limit = rk4_step_limit(&least.0).min(rk4_step_limit(&most.0));
    // Laid out as an exact run, which no step length refuses: RK4 is sub-stepped below.
    let layout = TransientOptions { method: Method::Exact, ..options.clone() };
    let Prepared { mut out, run } = prepare(system, &layout, if most.1 >= least.1 { &most } else { &least })?;
    out.stats.stability_limit = limit;
    let record = contact::integrate(system, &run.start, run.schedule.irregular_steps(), limit, &mut out, tyres == TyreContact::Unilateral, Some(semi), cap)?;
    // The dampers' laws (and a wheel that lifts) make jumps and kinks of their own, which no input lists.
    out.body_acceleration_breaks = None;
    out.seat_acceleration_breaks = None;
    out.stats.evaluations = 4 * out.stats.steps * ((options.time_step / (0.5 * limit)).ceil().max(1.0) as usize);
    if options.method == Method::Exact {
        out.warnings.push("semi-active dampers make the car nonlinear: it was integrated by RK4 (the matrix exponential holds only for a linear car)".into());
    }
    check_finite(&out)?;
    Ok((out, record))
}

/// The most energy a passive car's exact run may gain while the road holds still, as a fraction of its peak.
const MAX_PASSIVE_GAIN: f64 = 1e-6;

/// With inputs that are constant between breakpoints (steps, pulses, potholes, impulses) a
/// passive car cannot gain energy between them: the exact method's answer is refused when its
/// energy rises by more than `MAX_PASSIVE_GAIN` of its peak over the steps where the road holds
/// still, the sign of a car whose time scales lie too many orders apart for the matrix exponential.
fn check_passive(out: &Trajectory, wheels: &WheelSignals, schedule: &Schedule, h: f64) -> Result<(), ModelError> {
    let constant_between_breakpoints = wheels.0.iter().flatten().all(|s| matches!(s, Signal::Step { .. } | Signal::Pulse { .. } | Signal::Impulse { .. }));
    if !constant_between_breakpoints {
        return Ok(());
    }
    let mut irregular = schedule.irregular_steps().iter().map(|(k, _)| *k).peekable();
    let mut gained = 0.0;
    for k in 0..out.energy.len() - 1 {
        if irregular.next_if_eq(&k).is_some() || schedule.velocity((k as f64 + 0.5) * h).iter().any(|&u| u != 0.0) {
            continue;
        }
        gained += (out.energy[k + 1] - out.energy[k]).max(0.0);
    }
    let peak = out.energy.iter().fold(0.0f64, |m, e| m.max(e.abs()));
    if gained > MAX_PASSIVE_GAIN * peak {
        return Err(ModelError::option(
            "timeStep",
            h,
            format!(
                "a car whose matrix exponential over the step can be computed accurately; for this car's parameters, whose time scales lie too many orders apart, the answer gains {} J of energy while the road holds still (peak {} J), which a passive car cannot do: check the parameters",
                crate::numfmt::exponential(gained, 3),
                crate::numfmt::exponential(peak, 3)
            ),
        )
        .with_limit(crate::error::EXACT_ACCURACY, Some(MAX_PASSIVE_GAIN), ""));
    }
    Ok(())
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

/// Integrates one group of the run into `out`.
fn integrate_group(system: &System, model: &GroupModel, run: &Run, out: &mut Trajectory) -> Result<(), ModelError> {
    // The paper's car splits into groups of 4 and 3 (its matrices' structure does not depend on
    // the numbers), each run in its own fully unrolled copy of the stepper. The extensions' groups
    // (the seat joining bounce and pitch: 5; an asymmetric car: 7, or 8 with the seat) share one
    // copy of the largest size, their spare coordinates at rest, to keep the module small.
    match model.size() {
        3 => run_group::<3, 6>(system, model, run, out),
        4 => run_group::<4, 8>(system, model, run, out),
        5..=MAX_DOF => run_group::<MAX_DOF, { 2 * MAX_DOF }>(system, model, run, out),
        other => Err(ModelError::numerical("transient response", format!("a group of {other} coordinates is not supported"))),
    }
}

/// Integrates one group of N coordinates (state size S = 2N) with the chosen integrator.
fn run_group<const N: usize, const S: usize>(system: &System, model: &GroupModel, run: &Run, out: &mut Trajectory) -> Result<(), ModelError> {
    let group = group::Group::<N, S>::new(system, model);
    let options = &run.start;
    match options.method {
        Method::Exact => {
            // Wheels with no displacement signal contribute nothing: their columns are skipped.
            let active: [bool; INPUTS] = std::array::from_fn(|w| options.wheels.0[w].iter().any(|s| s.impulse().is_none()));
            let idx = &model.coordinates;
            let (stiffness, mass) = (System::block(&system.stiffness, idx), System::block(&system.mass, idx));
            let passive = crate::analysis::statespace::energy_norm(&stiffness, &mass);
            // A controlled car's energy may rise (its actuators work); a Lyapunov function of its
            // closed loop, AᵀP + PA = −blockdiag(K, M), never does.
            let norm = if system.feedback.is_some() {
                crate::analysis::control::lqr::lyapunov(&model.a, &passive).ok_or_else(|| ModelError::numerical("transient response", "the controller makes the car unstable: its closed loop has no Lyapunov function"))?
            } else {
                passive
            };
            let checks = exact::Checks { loop_stiffness: System::block(&system.loop_stiffness, idx), input_stiffness: System::input_block(&system.input_stiffness, idx), stiffness, mass, norm };
            group.drive(run, out, exact::stepper(&group, options.time_step, run.steps, active, checks)?)
        }
        Method::Rk4 => group.drive(run, out, rk4::stepper(&group)),
    }
}

/// Free vibration from an initial state, with no road input.
pub fn free_vibration(q0: [f64; MAX_DOF], v0: [f64; MAX_DOF], duration: f64, time_step: f64, method: Method) -> TransientOptions {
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
            let t = integrate(&s, &free_vibration(q0, [0.0; MAX_DOF], 2.0, 1e-3, method)).unwrap();
            for k in (0..t.time.len()).step_by(157) {
                for i in 0..s.n() {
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
        let t = integrate(&s, &free_vibration(q0, [0.0; MAX_DOF], 1.0, 1e-3, Method::Exact)).unwrap();
        for k in (0..t.time.len()).step_by(50) {
            let expected = -m.omega * m.omega * t.displacement[2][k];
            assert!((t.body_acceleration[k] - expected).abs() < 1e-9 * (m.omega * m.omega * q0[2]).abs().max(1e-12));
        }
    }

    #[test]
    fn a_released_mode_of_a_car_with_extensions_oscillates_at_its_frequency() {
        // Closed form: released from rest in an undamped mode φ, the car moves φ·cos ωt. The
        // seat on the centre line gives a group of 5 coordinates, the offset body with a seat one
        // of 8: the groups that run in the shared size-8 stepper.
        let seat = Parameters { ms: 80.0, ks: 40_000.0, cs: 800.0, ls: 0.3, bs: 0.0, ..Parameters::default() };
        for p in [seat, Parameters { e: 0.1, kr1: 20_000.0, bs: 0.35, ..seat }, Parameters { e: 0.1, ..Parameters::default() }] {
            let s = sys(p.undamped());
            let modes = natural_modes(&s).unwrap();
            for m in [&modes[0], &modes[modes.len() - 1]] {
                let scale = 0.01 / m.shape.iter().map(|v| v.abs()).fold(0.0, f64::max);
                let q0 = m.shape.map(|v| v * scale);
                for method in [Method::Exact, Method::Rk4] {
                    let t = integrate(&s, &free_vibration(q0, [0.0; MAX_DOF], 0.5, 1e-4, method)).unwrap();
                    for k in (0..t.time.len()).step_by(97) {
                        for i in 0..s.n() {
                            let expected = q0[i] * (m.omega * t.time[k]).cos();
                            assert!((t.displacement[i][k] - expected).abs() < 1e-8, "{method:?} {} Hz t={} i={i}: {} vs {expected}", m.frequency_hz, t.time[k], t.displacement[i][k]);
                        }
                    }
                }
            }
        }
    }

    #[test]
    fn energy_is_conserved_without_damping_and_decays_with_it() {
        let q0 = [0.01, -0.005, 0.02, 0.003, 0.01, -0.01, 0.004, 0.0];
        let undamped = integrate(&sys(Parameters::default().undamped()), &free_vibration(q0, [0.0; MAX_DOF], 5.0, 1e-3, Method::Exact)).unwrap();
        let e0 = undamped.energy[0];
        assert!(undamped.energy.iter().all(|e| (e - e0).abs() < 1e-9 * e0));
        let rk4 = integrate(&sys(Parameters::default().undamped()), &free_vibration(q0, [0.0; MAX_DOF], 5.0, 1e-3, Method::Rk4)).unwrap();
        assert!(rk4.energy.iter().all(|e| (e - e0).abs() < 1e-4 * e0), "RK4 drift is tiny at this step");
        let damped = integrate(&sys(Parameters::default()), &free_vibration(q0, [0.0; MAX_DOF], 5.0, 1e-3, Method::Exact)).unwrap();
        assert!(damped.energy.windows(2).all(|w| w[1] <= w[0] * (1.0 + 1e-12)));
        assert!(*damped.energy.last().unwrap() < 1e-3 * damped.energy[0]);
    }

    #[test]
    fn rk4_converges_at_fourth_order_to_the_exact_solution() {
        let s = sys(Parameters::default());
        let q0 = [0.01, 0.0, 0.02, 0.003, 0.01, 0.0, 0.004, 0.0];
        let v0 = [0.1, 0.0, 0.0, 0.0, 0.0, 0.2, 0.0, 0.0];
        let exact = integrate(&s, &free_vibration(q0, v0, 1.0, 1e-3, Method::Exact)).unwrap();
        let err = |h: f64| {
            let r = integrate(&s, &free_vibration(q0, v0, 1.0, h, Method::Rk4)).unwrap();
            let last = r.time.len() - 1;
            (0..s.n()).map(|i| (r.displacement[i][last] - exact.displacement[i][exact.time.len() - 1]).abs()).fold(0.0, f64::max)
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
        let opts = TransientOptions { duration: 12.0, time_step: 1e-3, method: Method::Exact, wheels: w, initial_displacement: [0.0; MAX_DOF], initial_velocity: [0.0; MAX_DOF] };
        let t = integrate(&s, &opts).unwrap();
        let x = complex_response(&s, omega(f), &[Some(Harmonic { amplitude: 0.01, phase_deg: 0.0 }), None, None, Some(Harmonic { amplitude: 0.004, phase_deg: 40.0 })]).unwrap();
        for k in (t.time.len() - 400)..t.time.len() {
            for i in 0..s.n() {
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
            let opts = TransientOptions { duration: 1.0, time_step: h, method: Method::Exact, wheels: w, initial_displacement: [0.0; MAX_DOF], initial_velocity: [0.0; MAX_DOF] };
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
        let e = integrate(&s, &free_vibration([0.0; MAX_DOF], [0.0; MAX_DOF], 1.0, 0.05, Method::Rk4)).unwrap_err().to_string();
        assert!(e.contains("timeStep") && e.contains("stability limit"), "{e}");
        assert!(integrate(&s, &free_vibration([0.0; MAX_DOF], [0.0; MAX_DOF], 1.0, 0.05, Method::Exact)).is_ok());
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
        let t = integrate(&s, &TransientOptions { duration: 0.01, time_step: 1e-4, method: Method::Exact, wheels: w, initial_displacement: [0.0; MAX_DOF], initial_velocity: [0.0; MAX_DOF] }).unwrap();
        let expected = 2.0 * p.c1 * 0.05 / p.m1;
        assert!((t.velocity[0][0] - expected).abs() < 1e-12, "{} vs {}", t.velocity[0][0], expected);
    }

    #[test]
    fn a_random_road_starts_in_static_equilibrium_not_with_a_drop() {
        let s = sys(Parameters::default());
        let profile = std::sync::Arc::new(crate::inputs::profile::Track::Random(crate::inputs::road::RoadProfile::iso8608(crate::inputs::road::class_gd0('C').unwrap(), 3)));
        let wheels = crate::inputs::signals::road_profile_wheels(profile.clone(), profile, 20.0, 0.0, 3.5);
        let t = integrate(&s, &TransientOptions { duration: 5.0, time_step: 1e-3, method: Method::Exact, wheels, initial_displacement: [0.0; MAX_DOF], initial_velocity: [0.0; MAX_DOF] }).unwrap();
        let rms = (t.body_acceleration.iter().map(|a| a * a).sum::<f64>() / t.time.len() as f64).sqrt();
        // In static equilibrium only the road's velocity acts at t = 0, through c1: a small force.
        assert!(t.body_acceleration[0].abs() < 0.1 * rms, "{} vs rms {rms}", t.body_acceleration[0]);
        // The start is on the road: the body's static offset is the road's mean under its corners.
        assert!(t.displacement[2][0] != 0.0);
    }

    #[test]
    fn a_car_the_exponential_cannot_represent_is_refused_not_answered_with_noise() {
        // Valid but extreme: a 29 g axle on a tyre damper of 2.6e11 N·s/m (a time scale m1/c1 of
        // 1e-13 s against a 1 ms step). A 0.6 m pulse gives it at most the damper's kick energy
        // ½Δyᵀ Cyᵀ M⁻¹ Cy Δy plus the tyre spring's ½k1Δy² (closed form, passive car between the
        // edges); an answer above that is noise, and the step must be refused instead, naming it.
        let p = Parameters {
            m1: 0.029_391_106_174_802_53, m2: 89.598_560_416_081_57, m3: 76.755_184_696_095_82, I1: 0.254_068_611_304_934_24, I2: 0.000_349_228_954_718_611_06,
            I3: 1.0, I4: 5.393_855_672_178_224, k1: 1e12, k2: 1.0, k3: 1e-9, c1: 255_376_205_430.106_78, c2: 9.765_117_057_394_52e-8,
            c3: 0.000_165_357_952_858_572_25, L1: 0.000_913_590_403_869_992, L2: 1.0, B: 1.0,
            ..Parameters::default()
        };
        let s = sys(p);
        let mut w = WheelSignals::none();
        w.0[0].push(Signal::Pulse { height: 0.6, duration: 0.05, delay: 0.0 });
        let options = TransientOptions { duration: 1.0, time_step: 1e-3, method: Method::Exact, wheels: w, initial_displacement: [0.0; MAX_DOF], initial_velocity: [0.0; MAX_DOF] };
        let kick = 0.5 * 0.36 * p.c1 * p.c1 * (1.0 / p.m1 + p.B * p.B / p.I1);
        let bound = 2.0 * (kick + 0.5 * p.k1 * 0.36);
        match integrate(&s, &options) {
            Ok(t) => assert!(t.energy.iter().all(|&e| e <= bound), "energy {:e} J above the bound {bound:e} J", t.energy.iter().fold(0.0f64, |m, &e| m.max(e))),
            Err(e) => {
                let message = e.to_string();
                assert!(message.contains("timeStep") && message.contains("time scales"), "{message}");
            }
        }
    }

    #[test]
    fn extreme_valid_cars_are_answered_within_the_energy_bound_or_refused() {
        // Cars drawn log-uniformly over the accepted ranges (1e-9 to 1e12, lengths to 1e3 m;
        // every other car over 1e-2 to 1e7, lengths 1e-2 to 10 m, odd but nearer a car),
        // each hit by a 0.6 m step under y1 at t = 0. From then on the road is constant and the
        // car passive, so its energy never exceeds what the step gave it at t = 0⁺ (closed form:
        // the tyre damper's kick ½Δy²c1²(1/m1 + B²/I1) and the tyre spring's ½k1Δy²). Every answer
        // must be finite and within that; a car that cannot be computed must be refused, naming
        // a field.
        let mut rng = crate::inputs::road::SplitMix64::new(17);
        let mut draw = |lo: f64, hi: f64| (lo.ln() + (hi.ln() - lo.ln()) * rng.next_f64()).exp();
        let (mut answered, mut refused) = (0, 0);
        for trial in 0..300 {
            let (lengths, others) = if trial % 2 == 0 { ((1e-9, 1e3), (1e-9, 1e12)) } else { ((1e-2, 10.0), (1e-2, 1e7)) };
            let v: Vec<f64> = (0..16).map(|i| if i >= 13 { draw(lengths.0, lengths.1) } else { draw(others.0, others.1) }).collect();
            let p = Parameters { m1: v[0], m2: v[1], m3: v[2], I1: v[3], I2: v[4], I3: v[5], I4: v[6], k1: v[7], k2: v[8], k3: v[9], c1: v[10], c2: v[11], c3: v[12], L1: v[13], L2: v[14], B: v[15], ..Parameters::default() };
            let Ok(s) = System::new(&p) else { continue };
            let mut w = WheelSignals::none();
            w.0[0].push(Signal::Step { height: 0.6, delay: 0.0 });
            let options = TransientOptions { duration: 0.5, time_step: 1e-3, method: Method::Exact, wheels: w, initial_displacement: [0.0; MAX_DOF], initial_velocity: [0.0; MAX_DOF] };
            match integrate(&s, &options) {
                Ok(t) => {
                    answered += 1;
                    let given = 0.5 * 0.36 * (p.c1 * p.c1 * (1.0 / p.m1 + p.B * p.B / p.I1) + p.k1);
                    let most = t.energy.iter().fold(0.0f64, |m, &e| m.max(e));
                    // The exact method's promise for the car it accepts: a drift from the
                    // equilibrium below 1e-5 of it over the run, so the energy within 1e-4.
                    assert!(most <= given * (1.0 + 1e-4), "{p:?}: energy {most:e} J above the {given:e} J the step gave");
                    let (ride, _) = crate::measures::ride::ride_measures(&s, &t);
                    assert!(ride.summary.vibration_dose_value.is_some_and(f64::is_finite) && ride.summary.weighted_rms.is_some_and(f64::is_finite), "{p:?}");
                }
                Err(e) => {
                    refused += 1;
                    assert!(e.field().is_some() || e.to_string().contains("failed"), "{e}");
                }
            }
        }
        eprintln!("answered {answered}, refused {refused}");
        assert!(answered > 20 && refused > 20, "answered {answered}, refused {refused}");
    }

    #[test]
    fn too_many_steps_are_refused() {
        let s = sys(Parameters::default());
        let e = integrate(&s, &free_vibration([0.0; MAX_DOF], [0.0; MAX_DOF], 1000.0, 1e-4, Method::Exact)).unwrap_err().to_string();
        assert!(e.contains("timeStep") && e.contains("200000"), "{e}");
    }
}
