//! Tyres that can lift (`tyreContact: "unilateral"`): a tyre pushes but never pulls. While a
//! wheel is on the road its tyre is the linear spring and damper of the model; its total force,
//! the static load F_s plus k1·δ + c1·δ̇ (δ = y − u, the tyre's dynamic compression), may not fall
//! below zero, and where it would the wheel lifts off: the tyre then carries nothing, a dynamic
//! force of −F_s on its axle end, until the wheel comes back down onto the road, where the tyre's
//! total compression F_s/k1 + δ returns to zero from below.
//!
//! A lifted wheel breaks the car's symmetry, so the motion is integrated for the whole car, all
//! its coordinates at once, by RK4 (sub-stepped within its stability limit), each step cut at the
//! road's breakpoints and at every lift-off and touch-down, which are located within the step by
//! bisection on the RK4 solution to rounding. Beside the motion it integrates the work the tyres
//! do on the axles and the energy the suspension's dampers dissipate, so that the energy
//! bookkeeping can be checked: E(t) − E(0) = W_tyres(t) − D(t), E the car's energy above the tyres.
//!
//! The same integrator carries the semi-active dampers (`crate::analysis::control::SemiActive`):
//! each corner's suspension damper is taken out of the linear part and acts as c(t)·(ż − u̇), its
//! coefficient set by its law at every stage from the state; its dissipation joins D(t). With
//! linear tyres no wheel ever switches.

use super::{Trajectory, TransientOptions};
use crate::analysis::control::{Kinematics, SemiActive};
use crate::error::ModelError;
use crate::measures::ride::{point_row, static_tyre_loads};
use crate::model::assembly::System;
use crate::model::{points, ElementKind, INPUTS, MAX_DOF};

/// One lift-off or touch-down.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ContactEvent {
    /// The wheel, 0..4 (y1…y4).
    pub wheel: usize,
    /// True for a lift-off, false for a touch-down.
    pub lift_off: bool,
    /// When, s.
    pub time: f64,
}

/// What a unilateral run adds to the trajectory.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct ContactRecord {
    /// Every lift-off and touch-down, in time order.
    pub events: Vec<ContactEvent>,
    /// The work the tyres' dynamic forces have done on the axles since t = 0, J, per sample.
    pub tyre_work: Vec<f64>,
    /// The energy the dampers above the tyres have dissipated since t = 0, J, per sample.
    pub dissipated: Vec<f64>,
    /// Each tyre's dynamic force on its axle end, N, per sample: F − F_s, so that F_s plus it is
    /// the total tyre force, never negative.
    pub tyre_force: Vec<Vec<f64>>,
    /// With semi-active dampers: each one's force on its body corner, N, per sample (else empty).
    pub damper_force: Vec<Vec<f64>>,
}

/// The state integrated: q, q̇, and the two energy accumulators.
#[derive(Clone, Copy)]
struct State {
    q: [f64; MAX_DOF],
    v: [f64; MAX_DOF],
    work: f64,
    dissipated: f64,
}

/// The car split at its tyres: the matrices of everything above them, and each tyre's lever.
struct Split {
    n: usize,
    inverse_mass: [f64; MAX_DOF],
    stiffness: [[f64; MAX_DOF]; MAX_DOF],
    damping: [[f64; MAX_DOF]; MAX_DOF],
    /// u_r = axle[r]·q, the axle end over wheel r.
    axle: [[f64; MAX_DOF]; INPUTS],
    k1: f64,
    c1: f64,
    static_load: [f64; INPUTS],
    /// The semi-active dampers with the corners' and axle ends' rows, where the car has them.
    semi: Option<(SemiActive, Kinematics)>,
}

impl Split {
    fn new(system: &System, semi: Option<&SemiActive>) -> Result<Split, ModelError> {
        let n = system.n();
        let p = &system.params;
        let mut inverse_mass = [0.0; MAX_DOF];
        for i in 0..n {
            // The model's mass matrix is diagonal: every coordinate is referred to its body's centre.
            inverse_mass[i] = 1.0 / system.mass[(i, i)];
        }
        let axle: [[f64; MAX_DOF]; INPUTS] = std::array::from_fn(|r| point_row(system, points::axle_end(r)));
        // The tyres' springs and dampers are the elements that stand on the road.
        let on_road = |kind: ElementKind| system.model.elements.iter().filter(move |e| e.kind == kind && system.model.points[e.lower].body.is_none()).count();
        if on_road(ElementKind::Spring) != INPUTS || on_road(ElementKind::Damper) != INPUTS {
            return Err(ModelError::numerical("unilateral tyre contact", "the model's tyres are not one spring and one damper per wheel"));
        }
        let mut stiffness = [[0.0; MAX_DOF]; MAX_DOF];
        let mut damping = [[0.0; MAX_DOF]; MAX_DOF];
        let kinematics = Kinematics::of(system);
        // A semi-active car's suspension dampers (c2 front, c3 rear, along each corner's extension)
        // leave the linear part: their laws act in `derivative`.
        let suspension = |r: usize| if semi.is_some() { if r < 2 { p.c2 } else { p.c3 } } else { 0.0 };
        for i in 0..n {
            for j in 0..n {
                let tyres: f64 = axle.iter().map(|a| a[i] * a[j]).sum();
                let dampers: f64 = (0..INPUTS).map(|r| suspension(r) * kinematics.bu[r][i] * kinematics.bu[r][j]).sum();
                stiffness[i][j] = system.loop_stiffness[(i, j)] - p.k1 * tyres;
                damping[i][j] = system.loop_damping[(i, j)] - p.c1 * tyres - dampers;
            }
        }
        Ok(Split { n, inverse_mass, stiffness, damping, axle, k1: p.k1, c1: p.c1, static_load: static_tyre_loads(system), semi: semi.map(|s| (*s, kinematics)) })
    }

    /// Each semi-active damper's force on its body corner at a state, −c·(ż − u̇), and the power
    /// they dissipate (zeros without them).
    fn dampers(&self, v: &[f64; MAX_DOF]) -> ([f64; INPUTS], f64) {
        let Some((law, k)) = &self.semi else { return ([0.0; INPUTS], 0.0) };
        let mut force = [0.0; INPUTS];
        let mut dissipated = 0.0;
        for r in 0..INPUTS {
            let corner: f64 = (0..self.n).map(|i| k.corner[r][i] * v[i]).sum();
            let axle: f64 = (0..self.n).map(|i| k.axle[r][i] * v[i]).sum();
            let rate = corner - axle;
            let c = law.coefficient(corner, axle, rate);
            force[r] = -c * rate;
            dissipated += c * rate * rate;
        }
        (force, dissipated)
    }

    fn axle_end(&self, r: usize, x: &[f64; MAX_DOF]) -> f64 {
        (0..self.n).map(|i| self.axle[r][i] * x[i]).sum()
    }

    /// The tyre's dynamic force on its axle end, and the spring's total force k1·(F_s/k1 + δ).
    fn tyre(&self, r: usize, s: &State, road: &Road, contact: bool) -> (f64, f64) {
        let delta = road.y[r] - self.axle_end(r, &s.q);
        let rate = road.dy[r] - self.axle_end(r, &s.v);
        let spring = self.static_load[r] + self.k1 * delta;
        if contact {
            (self.k1 * delta + self.c1 * rate, spring)
        } else {
            (-self.static_load[r], spring)
        }
    }

    /// ṡ at a state for the road and the contact of each wheel.
    fn derivative(&self, s: &State, road: &Road, contact: &[bool; INPUTS]) -> State {
        let mut force = [0.0; MAX_DOF];
        let mut work = 0.0;
        for r in 0..INPUTS {
            let (f, _) = self.tyre(r, s, road, contact[r]);
            work += f * self.axle_end(r, &s.v);
            for i in 0..self.n {
                force[i] += self.axle[r][i] * f;
            }
        }
        let (dampers, mut dissipated) = self.dampers(&s.v);
        if let Some((_, k)) = &self.semi {
            for (r, f) in dampers.iter().enumerate() {
                for i in 0..self.n {
                    force[i] += k.bu[r][i] * f;
                }
            }
        }
        let mut a = [0.0; MAX_DOF];
        for i in 0..self.n {
            let mut fi = force[i];
            for j in 0..self.n {
                fi -= self.stiffness[i][j] * s.q[j] + self.damping[i][j] * s.v[j];
                dissipated += s.v[i] * self.damping[i][j] * s.v[j];
            }
            a[i] = fi * self.inverse_mass[i];
        }
        State { q: s.v, v: a, work, dissipated }
    }

    /// The energy above the tyres: ½q̇ᵀMq̇ + ½qᵀK_s q.
    fn energy(&self, s: &State) -> f64 {
        let mut e = 0.0;
        for i in 0..self.n {
            e += 0.5 * s.v[i] * s.v[i] / self.inverse_mass[i];
            for j in 0..self.n {
                e += 0.5 * s.q[i] * self.stiffness[i][j] * s.q[j];
            }
        }
        e
    }
}

/// The road under the wheels at one time: y and ẏ (the damper-only velocity of an impulse included).
#[derive(Clone, Copy)]
struct Road {
    y: [f64; INPUTS],
    dy: [f64; INPUTS],
}

fn road_at(options: &TransientOptions, t: f64, inside: f64) -> Road {
    let signals = &options.wheels.0;
    Road {
        y: std::array::from_fn(|r| signals[r].iter().map(|s| s.value_on_piece(t, inside)).sum()),
        dy: std::array::from_fn(|r| signals[r].iter().map(|s| s.slope_on_piece(t, inside) + s.damper_velocity(inside)).sum()),
    }
}

fn axpy(s: &State, k: &State, h: f64) -> State {
    State {
        q: std::array::from_fn(|i| s.q[i] + h * k.q[i]),
        v: std::array::from_fn(|i| s.v[i] + h * k.v[i]),
        work: s.work + h * k.work,
        dissipated: s.dissipated + h * k.dissipated,
    }
}

/// One RK4 step of length h from t within the road piece that holds `inside`.
fn rk4(split: &Split, options: &TransientOptions, s: &State, t: f64, h: f64, inside: f64, contact: &[bool; INPUTS]) -> State {
    let (r0, r1, r2) = (road_at(options, t, inside), road_at(options, t + 0.5 * h, inside), road_at(options, t + h, inside));
    let k1 = split.derivative(s, &r0, contact);
    let k2 = split.derivative(&axpy(s, &k1, 0.5 * h), &r1, contact);
    let k3 = split.derivative(&axpy(s, &k2, 0.5 * h), &r1, contact);
    let k4 = split.derivative(&axpy(s, &k3, h), &r2, contact);
    State {
        q: std::array::from_fn(|i| s.q[i] + h / 6.0 * (k1.q[i] + 2.0 * k2.q[i] + 2.0 * k3.q[i] + k4.q[i])),
        v: std::array::from_fn(|i| s.v[i] + h / 6.0 * (k1.v[i] + 2.0 * k2.v[i] + 2.0 * k3.v[i] + k4.v[i])),
        work: s.work + h / 6.0 * (k1.work + 2.0 * k2.work + 2.0 * k3.work + k4.work),
        dissipated: s.dissipated + h / 6.0 * (k1.dissipated + 2.0 * k2.dissipated + 2.0 * k3.dissipated + k4.dissipated),
    }
}

/// The contact switches and their arming: a lifted wheel can touch down only once its tyre's
/// compression has been non-positive since it lifted (so a lift-off with the tyre still
/// compressed by its damper's pull does not count as an immediate touch-down).
#[derive(Clone, Copy)]
struct Contact {
    on: [bool; INPUTS],
    armed: [bool; INPUTS],
    /// Whether the tyres can lift at all (linear tyres never switch).
    unilateral: bool,
}

impl Contact {
    /// Which wheels switch at the end of a stretch that reached state `s` with road `road`.
    fn switching(&self, split: &Split, s: &State, road: &Road) -> [bool; INPUTS] {
        if !self.unilateral {
            return [false; INPUTS];
        }
        std::array::from_fn(|r| {
            let (dynamic, spring) = split.tyre(r, s, road, self.on[r]);
            if self.on[r] {
                split.static_load[r] + dynamic < 0.0
            } else {
                self.armed[r] && spring > 0.0
            }
        })
    }
}

/// Integrates the whole car, its tyres able to lift (`unilateral`) or linear, with semi-active
/// dampers where `semi` is given, over the trajectory's samples, overwriting its motion,
/// accelerations and energy; `limit` is RK4's stability limit for the car in contact.
pub(super) fn integrate(system: &System, options: &TransientOptions, breakpoints: &[(usize, Vec<f64>)], limit: f64, out: &mut Trajectory, unilateral: bool, semi: Option<&SemiActive>) -> Result<ContactRecord, ModelError> {
    let split = Split::new(system, semi)?;
    let n = split.n;
    let h = options.time_step;
    let count = out.time.len();
    let steps = count - 1;
    // Removing a tyre lowers the car's stiffness and damping, so the limit in contact bounds them all.
    let pieces = ((h / (0.5 * limit)).ceil().max(1.0)) as usize;
    let mut record = ContactRecord {
        events: Vec::new(),
        tyre_work: vec![0.0; count],
        dissipated: vec![0.0; count],
        tyre_force: vec![vec![0.0; count]; INPUTS],
        damper_force: if semi.is_some() { vec![vec![0.0; count]; INPUTS] } else { Vec::new() },
    };
    let mut s = State { q: [0.0; MAX_DOF], v: [0.0; MAX_DOF], work: 0.0, dissipated: 0.0 };
    s.q[..n].copy_from_slice(&options.initial_displacement[..n]);
    s.v[..n].copy_from_slice(&options.initial_velocity[..n]);
    let mut contact = Contact { on: [true; INPUTS], armed: [false; INPUTS], unilateral };
    let start = road_at(options, 0.0, 0.0);
    for r in (0..INPUTS).filter(|_| unilateral) {
        let (dynamic, spring) = split.tyre(r, &s, &start, true);
        if split.static_load[r] + dynamic < 0.0 {
            // A road that drops away at t = 0 (a pothole starting there) lifts the wheel at once.
            contact.on[r] = false;
            contact.armed[r] = spring <= 0.0;
            record.events.push(ContactEvent { wheel: r, lift_off: true, time: 0.0 });
        }
    }
    let mut next_irregular = breakpoints.iter().peekable();
    let body = 2;
    let seat = (n > crate::model::PAPER_DOF).then_some(crate::model::PAPER_DOF);
    let sample = |out: &mut Trajectory, record: &mut ContactRecord, k: usize, s: &State, contact: &Contact, t: f64, inside: f64| {
        let road = road_at(options, t, inside);
        for i in 0..n {
            out.displacement[i][k] = s.q[i];
            out.velocity[i][k] = s.v[i];
        }
        let d = split.derivative(s, &road, &contact.on);
        out.body_acceleration[k] = d.v[body];
        if let Some(i) = seat {
            out.seat_acceleration[k] = d.v[i];
        }
        out.energy[k] = split.energy(s);
        record.tyre_work[k] = s.work;
        record.dissipated[k] = s.dissipated;
        for r in 0..INPUTS {
            record.tyre_force[r][k] = split.tyre(r, s, &road, contact.on[r]).0;
        }
        if !record.damper_force.is_empty() {
            let (force, _) = split.dampers(&s.v);
            for r in 0..INPUTS {
                record.damper_force[r][k] = force[r];
            }
        }
    };
    sample(out, &mut record, 0, &s, &contact, 0.0, 0.0);
    for k in 0..steps {
        let (t0, t1) = (k as f64 * h, (k + 1) as f64 * h);
        let mut cuts = vec![t0];
        if let Some((_, points)) = next_irregular.next_if(|(step, _)| *step == k) {
            cuts.extend(points.iter().copied().filter(|&b| b > t0 && b < t1));
        }
        cuts.push(t1);
        for piece in cuts.windows(2) {
            let (a, b) = (piece[0], piece[1]);
            let inside = 0.5 * (a + b);
            let sub = (b - a) / pieces as f64;
            for m in 0..pieces {
                let mut t = a + m as f64 * sub;
                let end = if m + 1 == pieces { b } else { a + (m + 1) as f64 * sub };
                // Advance to `end`, stopping at each lift-off or touch-down on the way.
                let mut guard = 0;
                while t < end {
                    let trial = rk4(&split, options, &s, t, end - t, inside, &contact.on);
                    let switching = contact.switching(&split, &trial, &road_at(options, end, inside));
                    if !switching.iter().any(|&w| w) {
                        s = trial;
                        break;
                    }
                    // The earliest switch: bisect on "some wheel has switched" along the RK4 step.
                    let (mut lo, mut hi) = (0.0, end - t);
                    for _ in 0..60 {
                        let mid = 0.5 * (lo + hi);
                        let probe = rk4(&split, options, &s, t, mid, inside, &contact.on);
                        if contact.switching(&split, &probe, &road_at(options, t + mid, inside)).iter().any(|&w| w) {
                            hi = mid;
                        } else {
                            lo = mid;
                        }
                        if hi - lo <= 1e-15 * (t + hi).max(1e-300) {
                            break;
                        }
                    }
                    let at = rk4(&split, options, &s, t, hi, inside, &contact.on);
                    let road = road_at(options, t + hi, inside);
                    let switched = contact.switching(&split, &at, &road);
                    s = at;
                    t += hi;
                    for r in 0..INPUTS {
                        if switched[r] {
                            let lift_off = contact.on[r];
                            contact.on[r] = !lift_off;
                            let (_, spring) = split.tyre(r, &s, &road, false);
                            contact.armed[r] = lift_off && spring <= 0.0;
                            record.events.push(ContactEvent { wheel: r, lift_off, time: t });
                        }
                    }
                    guard += 1;
                    if guard > 64 {
                        return Err(ModelError::option("timeStep", h, "a step in which the wheels lift off and touch down at most 64 times (the contact chatters): use a shorter step"));
                    }
                }
                // A lifted wheel is armed for touch-down once its tyre is no longer compressed.
                let road = road_at(options, end, inside);
                for r in 0..INPUTS {
                    if !contact.on[r] && !contact.armed[r] && split.tyre(r, &s, &road, false).1 <= 0.0 {
                        contact.armed[r] = true;
                    }
                }
            }
        }
        sample(out, &mut record, k + 1, &s, &contact, t1, if cuts.len() > 2 { 0.5 * (cuts[cuts.len() - 2] + t1) } else { 0.5 * (t0 + t1) });
    }
    if out.displacement.iter().chain(&out.velocity).flatten().chain(&out.energy).any(|v| !v.is_finite()) {
        return Err(ModelError::numerical("transient response", "the solution with unilateral tyres overflowed; check the inputs and the step"));
    }
    Ok(record)
}

#[cfg(test)]
mod tests {
    use super::super::{integrate_with_contact, Method, TransientOptions, TyreContact};
    use super::*;
    use crate::inputs::signals::{bump, BumpShape, Sides};
    use crate::model::params::Parameters;

    fn run(height: f64, length: f64, kmh: f64, h: f64, contact: TyreContact) -> (System, Trajectory, Option<ContactRecord>) {
        let system = System::new(&Parameters::default()).unwrap();
        let p = system.params;
        // A bump is a smooth hump, a pothole a sharp-edged hole.
        let shape = if height > 0.0 { BumpShape::HalfSine } else { BumpShape::Pulse };
        let wheels = bump(length, height, kmh / 3.6, Sides::Right, shape, 0.1, p.L1 + p.L2).unwrap();
        let options = TransientOptions { duration: 1.5, time_step: h, method: Method::Exact, wheels, initial_displacement: [0.0; MAX_DOF], initial_velocity: [0.0; MAX_DOF] };
        let (t, record) = integrate_with_contact(&system, &options, contact).unwrap();
        (system, t, record)
    }

    #[test]
    fn a_small_bump_lifts_no_wheel_and_leaves_the_linear_answer_exactly() {
        // A 2 cm hump 0.9 m long at 20 km/h (the light rear tyres, 1.9 kN each, would lift at 40).
        let (_, linear, none) = run(0.02, 0.9, 20.0, 1e-3, TyreContact::Linear);
        let (_, unilateral, record) = run(0.02, 0.9, 20.0, 1e-3, TyreContact::Unilateral);
        assert!(none.is_none() && record.is_none(), "no wheel lifts on a 2 cm bump");
        assert_eq!(linear.displacement, unilateral.displacement);
        assert_eq!(linear.energy, unilateral.energy);
    }

    #[test]
    fn a_deep_pothole_lifts_the_wheels_whose_tyres_then_never_pull_and_the_energy_closes() {
        let (system, linear, _) = run(-0.15, 0.6, 60.0, 1e-3, TyreContact::Linear);
        // The linear tyre would pull: its total force falls below zero in the hole.
        assert!(super::super::pulls(&system, &TransientOptions { duration: 1.5, time_step: 1e-3, method: Method::Exact, wheels: bump(0.6, -0.15, 60.0 / 3.6, Sides::Right, BumpShape::Pulse, 0.1, 3.5).unwrap(), initial_displacement: [0.0; MAX_DOF], initial_velocity: [0.0; MAX_DOF] }, &linear));
        let static_load = static_tyre_loads(&system);
        let mut times = Vec::new();
        let mut misses = Vec::new();
        for h in [1e-3, 5e-4, 2.5e-4] {
            let (_, t, record) = run(-0.15, 0.6, 60.0, h, TyreContact::Unilateral);
            let record = record.expect("the wheels leave the road");
            // The right wheels (y1 front, y3 rear) lift and land; the left ones stay down.
            for wheel in [0, 2] {
                assert!(record.events.iter().any(|e| e.wheel == wheel && e.lift_off) && record.events.iter().any(|e| e.wheel == wheel && !e.lift_off), "wheel {wheel}: {:?}", record.events);
            }
            assert!(record.events.iter().all(|e| e.wheel == 0 || e.wheel == 2), "{:?}", record.events);
            // A tyre pushes but never pulls: static load plus dynamic force ≥ 0 at every sample.
            for r in 0..INPUTS {
                let least = record.tyre_force[r].iter().fold(f64::INFINITY, |m, &f| m.min(static_load[r] + f));
                assert!(least >= -1e-9 * static_load[r], "wheel {r}: total tyre force {least} N");
            }
            // Energy bookkeeping: E(t) − E(0) = W_tyres(t) − D(t), to RK4's accuracy.
            let scale = t.energy.iter().fold(0.0f64, |m, &e| m.max(e.abs()));
            let worst = (0..t.time.len()).map(|k| (t.energy[k] - t.energy[0] - record.tyre_work[k] + record.dissipated[k]).abs()).fold(0.0, f64::max);
            assert!(worst <= 1e-4 * scale, "the energy misses by {worst} J of {scale} J at h = {h}");
            misses.push(worst);
            times.push(record.events.iter().map(|e| e.time).collect::<Vec<f64>>());
        }
        // Lift-off and touch-down times converge as the step halves.
        assert!(times.windows(2).all(|w| w[0].len() == w[1].len()), "{times:?}");
        let gap = |a: &[f64], b: &[f64]| a.iter().zip(b).map(|(x, y)| (x - y).abs()).fold(0.0, f64::max);
        let (first, second) = (gap(&times[0], &times[1]), gap(&times[1], &times[2]));
        assert!(second <= first.max(1e-12) && second < 1e-5, "event times moved by {first} s, then {second} s");
        // And the bookkeeping closes ever better: RK4's error shrinks with the step.
        assert!(misses[2] < misses[1] && misses[1] < misses[0], "{misses:?}");
    }
}
