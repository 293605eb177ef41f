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
//! each corner's suspension damper is taken out of the linear part and acts as c(t)·(ż − u̇); its
//! dissipation joins D(t). With linear tyres no wheel ever switches. A continuous law's
//! coefficient is set at every stage from the state, its force being continuous in it. An on-off
//! law's force jumps where its velocity w_i (ż_i skyhook, −u̇_i groundhook) crosses zero, and there
//! the motion can slide along w_i = 0, both sides' fields pointing at it, where a law read at every
//! stage chatters and converges slowly. So it is integrated as Filippov's solution: each damper is
//! hard (cMax), soft (cMin) or sliding, held over a stretch, and its switches are located within
//! the steps in the same bracket as a wheel's (the probes placed by ITP from the switches'
//! margins, a few where bisection takes some forty): w_i crossing zero, and the rate ż_i − u̇_i
//! changing sign (hard ↔ soft: the force is continuous there but its slope is not, and RK4 keeps
//! its order only across a located kink). Where w_i reaches zero and the field points at the
//! surface from both sides (ẇ_i with the damper hard and with it soft has either sign), the damper
//! slides with the force that holds ẇ_i = 0 (the equivalent control, one small linear system for
//! the dampers sliding together), until that force's coefficient −F_i/(ż_i − u̇_i) reaches cMin or
//! cMax, where it leaves into that side.

use super::{Trajectory, TransientOptions};
use crate::analysis::control::{Kinematics, SemiActive, SemiActiveLaw, Switching};
use crate::error::ModelError;
use crate::analysis::statics::static_tyre_loads;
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
    /// With on-off dampers: every switch of a damper between hard, soft and sliding, in time order.
    pub damper_switches: Vec<DamperSwitch>,
}

/// What an on-off damper does from one switch to the next.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum DamperState {
    /// At cMax.
    Hard,
    /// At cMin.
    Soft,
    /// Sliding along its law's velocity = 0 with the force that holds it there, between the levels.
    Sliding,
}

/// One switch of an on-off damper.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DamperSwitch {
    /// The corner, 0..4 (over y1…y4).
    pub corner: usize,
    /// What the damper does from here on.
    pub state: DamperState,
    /// When, s.
    pub time: f64,
}

/// How one semi-active damper acts over a stretch of the motion.
#[derive(Debug, Clone, Copy, PartialEq)]
enum Mode {
    /// Read from its law at every stage: a continuous law, or an on-off one whose law's velocity is
    /// still exactly zero (the car at rest), which is on no side yet.
    Law,
    /// On-off, off the switching surface: the law's velocity w on `side` (±1) of zero, the damper
    /// hard or soft as side·rate is positive or not. It crosses once side·w falls below `below`:
    /// zero, or the rounding-sized value of the other sign that a slide left w at when it left into
    /// this side (w then starts into the side tangentially, and must not count as crossing back).
    Set { side: f64, hard: bool, below: f64 },
    /// On-off, sliding along w = 0 with the equivalent force.
    Sliding,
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
    /// Whether they are on-off (integrated as Filippov's solution).
    on_off: bool,
    /// On-off: each law's velocity row, w_i = law_rows[i]·q̇ (the corner's row skyhook, minus the
    /// axle end's groundhook).
    law_rows: [[f64; MAX_DOF]; INPUTS],
    /// q̈ per newton of damper i's force: M⁻¹ times Bu's column i.
    per_force: [[f64; MAX_DOF]; INPUTS],
    /// ∂ẇ_i/∂F_j = law_rows[i]·per_force[j], constant: the sliding dampers' linear system.
    coupling: [[f64; INPUTS]; INPUTS],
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
        let axle: [[f64; MAX_DOF]; INPUTS] = std::array::from_fn(|r| system.point_row(points::axle_end(r)));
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
        let on_off = semi.is_some_and(|s| s.switching == Switching::OnOff);
        let law_rows: [[f64; MAX_DOF]; INPUTS] = std::array::from_fn(|r| match semi.map(|s| s.law) {
            Some(SemiActiveLaw::Groundhook) => std::array::from_fn(|i| -kinematics.axle[r][i]),
            _ => kinematics.corner[r],
        });
        let per_force: [[f64; MAX_DOF]; INPUTS] = std::array::from_fn(|r| std::array::from_fn(|i| kinematics.bu[r][i] * inverse_mass[i]));
        let coupling = std::array::from_fn(|r| std::array::from_fn(|j| (0..n).map(|i| law_rows[r][i] * per_force[j][i]).sum()));
        Ok(Split {
            n,
            inverse_mass,
            stiffness,
            damping,
            axle,
            k1: p.k1,
            c1: p.c1,
            static_load: static_tyre_loads(system),
            semi: semi.map(|s| (*s, kinematics)),
            on_off,
            law_rows,
            per_force,
            coupling,
        })
    }

    /// An on-off damper's law velocity w_r at velocities v.
    fn law_velocity(&self, r: usize, v: &[f64; MAX_DOF]) -> f64 {
        (0..self.n).map(|i| self.law_rows[r][i] * v[i]).sum()
    }

    /// Damper r's rate ż_r − u̇_r at velocities v (zero without semi-active dampers).
    fn rate(&self, r: usize, v: &[f64; MAX_DOF]) -> f64 {
        let Some((_, k)) = &self.semi else { return 0.0 };
        let corner: f64 = (0..self.n).map(|i| k.corner[r][i] * v[i]).sum();
        let axle: f64 = (0..self.n).map(|i| k.axle[r][i] * v[i]).sum();
        corner - axle
    }

    /// The sliding dampers' forces F_S from coupling_SS·F_S = rhs_S, by Gaussian elimination with
    /// partial pivoting; `None` where their rows are dependent (four skyhook corners of one rigid
    /// body: the fourth's velocity follows from the other three's).
    fn held_forces(&self, sliding: &[bool; INPUTS], rhs: &[f64; INPUTS]) -> Option<[f64; INPUTS]> {
        let mut index = [0usize; INPUTS];
        let mut m = 0;
        for r in (0..INPUTS).filter(|&r| sliding[r]) {
            index[m] = r;
            m += 1;
        }
        let mut a = [[0.0; INPUTS + 1]; INPUTS];
        let mut scale = 0.0f64;
        for p in 0..m {
            for q in 0..m {
                a[p][q] = self.coupling[index[p]][index[q]];
                scale = scale.max(a[p][q].abs());
            }
            a[p][m] = rhs[index[p]];
        }
        for col in 0..m {
            let pivot = (col..m).fold(col, |best, row| if a[row][col].abs() > a[best][col].abs() { row } else { best });
            if !(a[pivot][col].abs() > 1e-9 * scale) {
                return None;
            }
            a.swap(col, pivot);
            for row in col + 1..m {
                let f = a[row][col] / a[col][col];
                for c in col..=m {
                    a[row][c] -= f * a[col][c];
                }
            }
        }
        let mut x = [0.0; INPUTS];
        for p in (0..m).rev() {
            let known: f64 = (p + 1..m).map(|q| a[p][q] * x[index[q]]).sum();
            x[index[p]] = (a[p][m] - known) / a[p][p];
        }
        Some(x)
    }

    /// Each semi-active damper's force on its body corner at a state, −c·(ż − u̇), and the power
    /// they dissipate (zeros without them; a sliding one's force is left at zero, for `evaluate`).
    fn dampers(&self, v: &[f64; MAX_DOF], modes: &[Mode; INPUTS]) -> ([f64; INPUTS], f64) {
        let Some((law, k)) = &self.semi else { return ([0.0; INPUTS], 0.0) };
        let mut force = [0.0; INPUTS];
        let mut dissipated = 0.0;
        for r in 0..INPUTS {
            let corner: f64 = (0..self.n).map(|i| k.corner[r][i] * v[i]).sum();
            let axle: f64 = (0..self.n).map(|i| k.axle[r][i] * v[i]).sum();
            let rate = corner - axle;
            let c = match modes[r] {
                Mode::Law => law.coefficient(corner, axle, rate),
                Mode::Set { hard: true, .. } => law.c_max,
                Mode::Set { hard: false, .. } => law.c_min,
                Mode::Sliding => continue,
            };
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

    /// ṡ at a state for the road, the contact of each wheel and the dampers' modes.
    fn derivative(&self, s: &State, road: &Road, contact: &[bool; INPUTS], modes: &[Mode; INPUTS]) -> State {
        self.evaluate(s, road, contact, modes).0
    }

    /// ṡ at a state, with each semi-active damper's force on its body corner.
    fn evaluate(&self, s: &State, road: &Road, contact: &[bool; INPUTS], modes: &[Mode; INPUTS]) -> (State, [f64; INPUTS]) {
        let mut force = [0.0; MAX_DOF];
        let mut work = 0.0;
        for r in 0..INPUTS {
            let (f, _) = self.tyre(r, s, road, contact[r]);
            work += f * self.axle_end(r, &s.v);
            for i in 0..self.n {
                force[i] += self.axle[r][i] * f;
            }
        }
        let (mut dampers, mut dissipated) = self.dampers(&s.v, modes);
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
        // Sliding dampers carry the forces that hold their law's velocities still, ẇ_S = 0, given
        // everything else (Filippov's equivalent control). A slide starts only where its rows are
        // independent, and they do not change, so the solve cannot fail here.
        if modes.contains(&Mode::Sliding) {
            let sliding = modes.map(|m| m == Mode::Sliding);
            let rhs = std::array::from_fn(|r| if sliding[r] { -(0..self.n).map(|i| self.law_rows[r][i] * a[i]).sum::<f64>() } else { 0.0 });
            if let Some(held) = self.held_forces(&sliding, &rhs) {
                for r in (0..INPUTS).filter(|&r| sliding[r]) {
                    dampers[r] = held[r];
                    dissipated -= held[r] * self.rate(r, &s.v);
                    for i in 0..self.n {
                        a[i] += self.per_force[r][i] * held[r];
                    }
                }
            }
        }
        (State { q: s.v, v: a, work, dissipated }, dampers)
    }

    /// Which on-off dampers switch at the end of a stretch that reached `s` (with the modes it was
    /// integrated with): a set one whose law's velocity has crossed zero or whose rate has changed
    /// sign, a sliding one whose force's coefficient has left (cMin, cMax). With each one's margin
    /// to its switch, which falls through zero there (m/s set, N·s/m sliding; +∞ for none), to
    /// place the probes that locate it.
    fn damper_switching(&self, s: &State, road: &Road, contact: &[bool; INPUTS], modes: &[Mode; INPUTS]) -> ([bool; INPUTS], [f64; INPUTS]) {
        let Some((law, _)) = self.semi.as_ref().filter(|_| self.on_off) else { return ([false; INPUTS], [f64::INFINITY; INPUTS]) };
        let held = if modes.contains(&Mode::Sliding) { self.evaluate(s, road, contact, modes).1 } else { [0.0; INPUTS] };
        let mut switched = [false; INPUTS];
        let mut margin = [f64::INFINITY; INPUTS];
        for r in 0..INPUTS {
            match modes[r] {
                Mode::Law => {}
                Mode::Set { side, hard, below } => {
                    let (w, rate) = (side * self.law_velocity(r, &s.v), side * self.rate(r, &s.v));
                    switched[r] = w < below || (rate > 0.0) != hard;
                    margin[r] = (w - below).min(if hard { rate } else { -rate });
                }
                Mode::Sliding => {
                    let c = -held[r] / self.rate(r, &s.v);
                    switched[r] = !inside_levels(law, c);
                    margin[r] = (c - law.c_min).min(law.c_max - c);
                }
            }
        }
        (switched, margin)
    }

    /// The mode of on-off damper r set on side `side` of its law's velocity at velocities v.
    fn set(&self, r: usize, side: f64, v: &[f64; MAX_DOF]) -> Mode {
        Mode::Set { side, hard: side * self.rate(r, v) > 0.0, below: (side * self.law_velocity(r, v)).min(0.0) }
    }

    /// Applies the on-off dampers' switches found at `s` at time t (`switched`, from
    /// `damper_switching` on the modes that reached it), with the contact from here on; then every
    /// slide whose force is out of the levels leaves (`release`).
    #[allow(clippy::too_many_arguments)]
    fn switch_dampers(&self, s: &State, road: &Road, contact: &[bool; INPUTS], modes: &mut [Mode; INPUTS], switched: [bool; INPUTS], t: f64, log: &mut Vec<DamperSwitch>) {
        for r in (0..INPUTS).filter(|&r| switched[r]) {
            let before = modes[r];
            modes[r] = match before {
                Mode::Set { side, below, .. } if side * self.law_velocity(r, &s.v) < below => {
                    // ẇ_r with the damper hard and with it soft. The hard side is the one where
                    // w·rate > 0, w of the rate's sign sv: where the hard field points back at the
                    // surface from there (sv·ẇ < 0) and the soft one from the other side (sv·ẇ > 0),
                    // the motion slides; else it crosses.
                    let sv = sign(self.rate(r, &s.v));
                    let pull = |hard: bool| {
                        let mut trial = *modes;
                        trial[r] = Mode::Set { side, hard, below };
                        let a = self.derivative(s, road, contact, &trial).v;
                        (0..self.n).map(|i| self.law_rows[r][i] * a[i]).sum::<f64>()
                    };
                    let mut sliding = modes.map(|m| m == Mode::Sliding);
                    sliding[r] = true;
                    if sv * pull(true) < 0.0 && 0.0 < sv * pull(false) && self.held_forces(&sliding, &[0.0; INPUTS]).is_some() {
                        Mode::Sliding
                    } else {
                        self.set(r, -side, &s.v)
                    }
                }
                Mode::Set { side, below, .. } => Mode::Set { side, hard: side * self.rate(r, &s.v) > 0.0, below },
                Mode::Sliding => {
                    let held = self.evaluate(s, road, contact, modes).1;
                    self.leave(r, -held[r] / self.rate(r, &s.v), &s.v)
                }
                Mode::Law => Mode::Law,
            };
            note(log, r, before, modes[r], t);
        }
        self.release(s, road, contact, modes, t, log);
    }

    /// Ends every slide whose force's coefficient is not strictly between cMin and cMax at `s`
    /// (after a switch elsewhere, or at a kink in the road, the force a slide needs can jump).
    fn release(&self, s: &State, road: &Road, contact: &[bool; INPUTS], modes: &mut [Mode; INPUTS], t: f64, log: &mut Vec<DamperSwitch>) {
        let Some((law, _)) = &self.semi else { return };
        for r in 0..INPUTS {
            if modes[r] == Mode::Sliding {
                let held = self.evaluate(s, road, contact, modes).1;
                let c = -held[r] / self.rate(r, &s.v);
                if !inside_levels(law, c) {
                    modes[r] = self.leave(r, c, &s.v);
                    note(log, r, Mode::Sliding, modes[r], t);
                }
            }
        }
    }

    /// The mode a slide leaves into when its coefficient has reached c: the hard side (side·rate >
    /// 0) at cMax, the soft one at cMin.
    fn leave(&self, r: usize, c: f64, v: &[f64; MAX_DOF]) -> Mode {
        let sv = sign(self.rate(r, v));
        let side = if sv != 0.0 {
            if c >= self.semi.map_or(f64::INFINITY, |(law, _)| law.c_max) {
                sv
            } else {
                -sv
            }
        } else if self.law_velocity(r, v) != 0.0 {
            // Without a rate both levels give no force: either side will do, so the one w is on.
            sign(self.law_velocity(r, v))
        } else {
            1.0
        };
        self.set(r, side, v)
    }

    /// Sets each on-off damper that has no side yet (at rest, w = 0) on the side its law's
    /// velocity has moved to. Until then its law is read at every stage, for at most the first
    /// step in which the car moves, while its motion is still small.
    fn assign(&self, s: &State, modes: &mut [Mode; INPUTS], t: f64, log: &mut Vec<DamperSwitch>) {
        if !self.on_off {
            return;
        }
        for r in 0..INPUTS {
            let w = self.law_velocity(r, &s.v);
            if modes[r] == Mode::Law && w != 0.0 {
                modes[r] = self.set(r, sign(w), &s.v);
                note(log, r, Mode::Law, modes[r], t);
            }
        }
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

/// Whether an equivalent coefficient lies strictly between the levels (a NaN does not).
fn inside_levels(law: &SemiActive, c: f64) -> bool {
    law.c_min < c && c < law.c_max
}

/// ±1 by the sign of x, 0 for zero.
fn sign(x: f64) -> f64 {
    if x > 0.0 {
        1.0
    } else if x < 0.0 {
        -1.0
    } else {
        0.0
    }
}

/// What an on-off damper in a mode shows the record (`None` while its law is read pointwise).
fn shown(mode: Mode) -> Option<DamperState> {
    match mode {
        Mode::Law => None,
        Mode::Set { hard: true, .. } => Some(DamperState::Hard),
        Mode::Set { hard: false, .. } => Some(DamperState::Soft),
        Mode::Sliding => Some(DamperState::Sliding),
    }
}

/// Logs a damper's switch where what it does changes.
fn note(log: &mut Vec<DamperSwitch>, corner: usize, before: Mode, after: Mode, time: f64) {
    if let Some(state) = shown(after).filter(|&now| shown(before) != Some(now)) {
        log.push(DamperSwitch { corner, state, time });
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

/// One RK4 step of length h, the road read at its start, middle and end (within one piece of it:
/// the callers read it as `road_at(options, t, inside)`, at t + h/2 and t + h).
fn rk4(split: &Split, s: &State, h: f64, [r0, r1, r2]: [&Road; 3], contact: &[bool; INPUTS], modes: &[Mode; INPUTS]) -> State {
    let k1 = split.derivative(s, r0, contact, modes);
    let k2 = split.derivative(&axpy(s, &k1, 0.5 * h), r1, contact, modes);
    let k3 = split.derivative(&axpy(s, &k2, 0.5 * h), r1, contact, modes);
    let k4 = split.derivative(&axpy(s, &k3, h), r2, contact, modes);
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
    /// Which wheels switch at the end of a stretch that reached state `s` with road `road`, with
    /// each one's margin to its switch (the total tyre force on the road, minus the spring's
    /// force off it, N; +∞ where it cannot switch), to place the probes that locate it.
    fn switching(&self, split: &Split, s: &State, road: &Road) -> ([bool; INPUTS], [f64; INPUTS]) {
        let mut switched = [false; INPUTS];
        let mut margin = [f64::INFINITY; INPUTS];
        if self.unilateral {
            for r in 0..INPUTS {
                let (dynamic, spring) = split.tyre(r, s, road, self.on[r]);
                if self.on[r] {
                    switched[r] = split.static_load[r] + dynamic < 0.0;
                    margin[r] = split.static_load[r] + dynamic;
                } else if self.armed[r] {
                    switched[r] = spring > 0.0;
                    margin[r] = -spring;
                }
            }
        }
        (switched, margin)
    }
}

/// ITP's placement of the probes that locate a switch in [lo, hi] (I. F. D. Oliveira and R. H. C.
/// Takahashi, ACM Transactions on Mathematical Software 47(1), 2020): the regula falsi root of the
/// first margin to cross zero, nudged toward the midpoint and kept within a radius about it that
/// shrinks so that the bracket reaches the tolerance within bisection's count of probes plus one,
/// and superlinearly where the margins are smooth.
struct Itp {
    /// ε, half the bracket's final width, s.
    tolerance: f64,
    /// n_max: bisection's probe count to 2ε, plus one.
    budget: f64,
    /// κ1 = 0.2 over the first bracket's width (κ2 = 2).
    spread: f64,
}

impl Itp {
    /// The placement for a first bracket `width` wide, to a final half-width of `tolerance`.
    fn new(width: f64, tolerance: f64) -> Itp {
        Itp { tolerance, budget: (width / (2.0 * tolerance)).log2().ceil().max(0.0) + 1.0, spread: 0.2 / width }
    }

    /// Probe j (from 0) in [lo, hi] for margins `before` at lo and `after` at hi; the midpoint
    /// where no margin goes from positive to negative across the bracket.
    fn probe(&self, j: usize, lo: f64, hi: f64, before: &[f64], after: &[f64]) -> f64 {
        let half = 0.5 * (lo + hi);
        let falsi = before.iter().zip(after).filter(|(b, a)| **b > 0.0 && **a < 0.0).map(|(b, a)| lo + (hi - lo) * (b / (b - a))).fold(f64::INFINITY, f64::min);
        if !(falsi > lo && falsi < hi) {
            return half;
        }
        let toward = (half - falsi).signum();
        let nudge = self.spread * (hi - lo) * (hi - lo);
        let truncated = if nudge <= (half - falsi).abs() { falsi + toward * nudge } else { half };
        let radius = (self.tolerance * 2f64.powf(self.budget - j as f64) - 0.5 * (hi - lo)).max(0.0);
        if (truncated - half).abs() <= radius {
            truncated
        } else {
            half - toward * radius
        }
    }
}

/// The most lift-offs, touch-downs and damper switches one RK4 step may locate: more are
/// chattering (Zeno: switches ever closer together, which would stall the run), and refused.
pub(super) const SWITCHES_PER_STEP: usize = 64;

/// Integrates the whole car, its tyres able to lift (`unilateral`) or linear, with semi-active
/// dampers where `semi` is given, over the trajectory's samples, overwriting its motion,
/// accelerations and energy; `limit` is RK4's stability limit for the car in contact. An RK4 step
/// that locates more than `cap` switches (`SWITCHES_PER_STEP` but in tests) is refused at `timeStep`.
#[allow(clippy::too_many_arguments)]
pub(super) fn integrate(system: &System, options: &TransientOptions, breakpoints: &[(usize, Vec<f64>)], limit: f64, out: &mut Trajectory, unilateral: bool, semi: Option<&SemiActive>, cap: usize) -> Result<ContactRecord, ModelError> {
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
        damper_switches: Vec::new(),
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
    // Each on-off damper starts on the side its law's velocity is on (none yet at rest).
    let mut modes = [Mode::Law; INPUTS];
    split.assign(&s, &mut modes, 0.0, &mut record.damper_switches);
    let mut next_irregular = breakpoints.iter().peekable();
    let body = 2;
    let seat = (n > crate::model::PAPER_DOF).then_some(crate::model::PAPER_DOF);
    let sample = |out: &mut Trajectory, record: &mut ContactRecord, k: usize, s: &State, contact: &Contact, modes: &[Mode; INPUTS], t: f64, inside: f64| {
        let road = road_at(options, t, inside);
        for i in 0..n {
            out.displacement[i][k] = s.q[i];
            out.velocity[i][k] = s.v[i];
        }
        let (d, force) = split.evaluate(s, &road, &contact.on, modes);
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
            for r in 0..INPUTS {
                record.damper_force[r][k] = force[r];
            }
        }
    };
    sample(out, &mut record, 0, &s, &contact, &modes, 0.0, 0.0);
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
            // A kink in the road makes the tyres' damping forces jump, and with them the force a
            // slide needs: a slide may end at once there.
            split.release(&s, &road_at(options, a, inside), &contact.on, &mut modes, a, &mut record.damper_switches);
            let sub = (b - a) / pieces as f64;
            for m in 0..pieces {
                let mut t = a + m as f64 * sub;
                let end = if m + 1 == pieces { b } else { a + (m + 1) as f64 * sub };
                // Advance to `end`, stopping at each lift-off or touch-down and each switch of an
                // on-off damper on the way.
                let mut guard = 0;
                while t < end {
                    let start = road_at(options, t, inside);
                    let trial_road = road_at(options, t + (end - t), inside);
                    let trial = rk4(&split, &s, end - t, [&start, &road_at(options, t + 0.5 * (end - t), inside), &trial_road], &contact.on, &modes);
                    // Whether anything has switched by a probe's end, with every switch's margin.
                    let switches = |probe: &State, road: &Road| {
                        let (wheels, tyres) = contact.switching(&split, probe, road);
                        let (dampers, levels) = split.damper_switching(probe, road, &contact.on, &modes);
                        let mut margin = [0.0; 2 * INPUTS];
                        margin[..INPUTS].copy_from_slice(&tyres);
                        margin[INPUTS..].copy_from_slice(&levels);
                        (wheels.iter().chain(&dampers).any(|&w| w), margin)
                    };
                    let (switched, mut after) = switches(&trial, &road_at(options, end, inside));
                    if !switched {
                        s = trial;
                        split.assign(&s, &mut modes, end, &mut record.damper_switches);
                        break;
                    }
                    // The earliest switch, bracketed along the RK4 step: nothing has switched by
                    // `lo`, something by `hi`. Bisection places the probes, except with on-off
                    // dampers, whose many switches (some two hundred a second on a rough road)
                    // would take some forty probes each: there ITP places them (`itp`) from the
                    // switches' margins, in about nine, never more than bisection's count plus one.
                    // The bracket and its test are the same.
                    let (mut lo, mut hi) = (0.0, end - t);
                    // The state and road at `hi`, where the switch will be taken.
                    let (mut at, mut road) = (trial, trial_road);
                    let mut before = if split.on_off { switches(&s, &start).1 } else { [0.0; 2 * INPUTS] };
                    let search = Itp::new(hi - lo, 0.5e-15 * (t + hi).max(1e-300));
                    for j in 0..60 {
                        let mid = if split.on_off { search.probe(j, lo, hi, &before, &after) } else { 0.5 * (lo + hi) };
                        let end_road = road_at(options, t + mid, inside);
                        let probe = rk4(&split, &s, mid, [&start, &road_at(options, t + 0.5 * mid, inside), &end_road], &contact.on, &modes);
                        let (switched, margin) = switches(&probe, &end_road);
                        if switched {
                            hi = mid;
                            after = margin;
                            (at, road) = (probe, end_road);
                        } else {
                            lo = mid;
                            before = margin;
                        }
                        if hi - lo <= 1e-15 * (t + hi).max(1e-300) {
                            break;
                        }
                    }
                    // Both from the modes that reached `at`; the dampers then switch with the new contact.
                    let switched = contact.switching(&split, &at, &road).0;
                    let flipped = split.damper_switching(&at, &road, &contact.on, &modes).0;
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
                    split.switch_dampers(&s, &road, &contact.on, &mut modes, flipped, t, &mut record.damper_switches);
                    split.assign(&s, &mut modes, t, &mut record.damper_switches);
                    guard += 1;
                    if guard > cap {
                        return Err(ModelError::option(
                            "timeStep",
                            h,
                            format!("a step in which the wheels lift off and touch down and the on-off dampers switch at most {cap} times in all (they chatter): use a shorter step"),
                        ));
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
        sample(out, &mut record, k + 1, &s, &contact, &modes, t1, if cuts.len() > 2 { 0.5 * (cuts[cuts.len() - 2] + t1) } else { 0.5 * (t0 + t1) });
    }
    if out.displacement.iter().chain(&out.velocity).flatten().chain(&out.energy).any(|v| !v.is_finite()) {
        return Err(ModelError::numerical("transient response", "the solution with unilateral tyres overflowed; check the inputs and the step"));
    }
    Ok(record)
}

#[cfg(test)]
mod tests {
    use super::super::{integrate_semi_active, integrate_with_contact, semi_active_within, Method, TransientOptions, TyreContact};
    use super::*;
    use crate::inputs::signals::{bump, BumpShape, Sides, Signal, WheelSignals};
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

    /// The reference's four half-sine bumps (tests/reference/control.py), for `duration` s at step h.
    fn bumps(duration: f64, h: f64) -> TransientOptions {
        let mut wheels = WheelSignals::none();
        for (r, (height, delay)) in [(0.05, 0.1), (0.03, 0.1), (0.05, 0.45), (0.03, 0.45)].into_iter().enumerate() {
            wheels.0[r].push(Signal::HalfSine { height, duration: 0.15, delay });
        }
        TransientOptions { duration, time_step: h, method: Method::Rk4, wheels, initial_displacement: [0.0; MAX_DOF], initial_velocity: [0.0; MAX_DOF] }
    }

    fn on_off(law: SemiActiveLaw) -> SemiActive {
        SemiActive { law, gain: 0.0, c_min: 300.0, c_max: 5000.0, switching: Switching::OnOff }
    }

    #[test]
    fn an_on_off_damper_is_hard_soft_or_sliding_with_its_law_velocity_held_and_a_force_between_the_levels() {
        let system = System::new(&Parameters::default()).unwrap();
        let k = Kinematics::of(&system);
        for law in [SemiActiveLaw::Skyhook, SemiActiveLaw::Groundhook] {
            let semi = on_off(law);
            let (t, record) = integrate_semi_active(&system, &bumps(3.0, 1e-3), TyreContact::Linear, &semi).unwrap();
            let miss = |t: &Trajectory, record: &ContactRecord| (0..t.time.len()).map(|j| (t.energy[j] - t.energy[0] - record.tyre_work[j] + record.dissipated[j]).abs()).fold(0.0, f64::max);
            let row = |rows: &[[f64; MAX_DOF]; INPUTS], c: usize, j: usize| (0..system.n()).map(|i| rows[c][i] * t.velocity[i][j]).sum::<f64>();
            // The law's velocity w (ż skyhook, −u̇ groundhook) and the rate ż − u̇ at sample j.
            let w = |c: usize, j: usize| if law == SemiActiveLaw::Skyhook { row(&k.corner, c, j) } else { -row(&k.axle, c, j) };
            let rate = |c: usize, j: usize| row(&k.corner, c, j) - row(&k.axle, c, j);
            let largest = (0..INPUTS).flat_map(|c| (0..t.time.len()).map(move |j| (c, j))).fold(0.0f64, |m, (c, j)| m.max(w(c, j).abs()));
            let mut seen = [0usize; 3];
            for c in 0..INPUTS {
                for (j, &time) in t.time.iter().enumerate() {
                    let Some(state) = record.damper_switches.iter().filter(|s| s.corner == c && s.time <= time).last().map(|s| s.state) else { continue };
                    if record.damper_switches.iter().any(|s| s.corner == c && (s.time - time).abs() < 1e-9) {
                        continue;
                    }
                    let (f, v) = (record.damper_force[c][j], rate(c, j));
                    match state {
                        DamperState::Sliding => {
                            seen[2] += 1;
                            assert!(w(c, j).abs() <= 1e-9 * largest, "{law:?} damper {c} at {time} s slides with w = {}", w(c, j));
                            let coefficient = -f / v;
                            assert!((semi.c_min..=semi.c_max).contains(&coefficient), "{law:?} damper {c} at {time} s: {coefficient} N·s/m");
                        }
                        // Hard where the law's force has the sign a damper gives (w·rate > 0), soft elsewhere.
                        DamperState::Hard => {
                            seen[0] += 1;
                            assert!(f == -semi.c_max * v && w(c, j) * v >= 0.0, "{law:?} damper {c} at {time} s: hard with w = {}, rate {v}", w(c, j));
                        }
                        DamperState::Soft => {
                            seen[1] += 1;
                            assert!(f == -semi.c_min * v && w(c, j) * v <= 0.0, "{law:?} damper {c} at {time} s: soft with w = {}, rate {v}", w(c, j));
                        }
                    }
                }
            }
            assert!(seen.iter().all(|&n| n > 0), "{law:?}: samples hard, soft, sliding {seen:?}");
            // The bookkeeping holds the slides' dissipation too, E(t) − E(0) = W_tyres(t) − D(t), to
            // RK4's error, which falls at its fourth order as the step halves (a lost term would not).
            let scale = t.energy.iter().fold(0.0f64, |m, &e| m.max(e.abs()));
            let (worst, half) = (miss(&t, &record), {
                let (t, record) = integrate_semi_active(&system, &bumps(3.0, 5e-4), TyreContact::Linear, &semi).unwrap();
                miss(&t, &record)
            });
            assert!(worst <= 1e-4 * scale && half <= worst / 10.0, "{law:?}: the energy misses by {worst} J, then {half} J, of {scale} J");
        }
    }

    #[test]
    fn on_off_dampers_over_a_deep_pothole_let_the_wheels_lift_and_only_dissipate() {
        let system = System::new(&Parameters::default()).unwrap();
        let p = system.params;
        let wheels = bump(0.6, -0.15, 60.0 / 3.6, Sides::Right, BumpShape::Pulse, 0.1, p.L1 + p.L2).unwrap();
        let options = TransientOptions { duration: 1.5, time_step: 1e-3, method: Method::Exact, wheels, initial_displacement: [0.0; MAX_DOF], initial_velocity: [0.0; MAX_DOF] };
        let static_load = static_tyre_loads(&system);
        let k = Kinematics::of(&system);
        for law in [SemiActiveLaw::Skyhook, SemiActiveLaw::Groundhook] {
            let (t, record) = integrate_semi_active(&system, &options, TyreContact::Unilateral, &on_off(law)).unwrap();
            assert!(record.events.iter().any(|e| e.lift_off), "{law:?}: no wheel lifts");
            assert!(record.damper_switches.iter().any(|s| s.state == DamperState::Sliding), "{law:?}: no damper slides");
            for r in 0..INPUTS {
                let least = record.tyre_force[r].iter().fold(f64::INFINITY, |m, &f| m.min(static_load[r] + f));
                assert!(least >= -1e-9 * static_load[r], "{law:?} wheel {r}: total tyre force {least} N");
                for j in 0..t.time.len() {
                    let rate: f64 = (0..system.n()).map(|i| k.bu[r][i] * t.velocity[i][j]).sum();
                    assert!(record.damper_force[r][j] * rate <= 1e-9, "{law:?} damper {r} gives power at {} s", t.time[j]);
                }
            }
            let scale = t.energy.iter().fold(0.0f64, |m, &e| m.max(e.abs()));
            let worst = (0..t.time.len()).map(|j| (t.energy[j] - t.energy[0] - record.tyre_work[j] + record.dissipated[j]).abs()).fold(0.0, f64::max);
            assert!(worst <= 1e-4 * scale, "{law:?}: the energy misses by {worst} J of {scale} J");
        }
    }

    #[test]
    fn a_step_that_switches_more_often_than_the_cap_is_refused_at_the_time_step() {
        // Chattering cannot be provoked on purpose; a cap of one switch per step stands in for it.
        let system = System::new(&Parameters::default()).unwrap();
        let options = bumps(1.0, 5e-3);
        let semi = on_off(SemiActiveLaw::Skyhook);
        let e = semi_active_within(&system, &options, TyreContact::Linear, &semi, 1).unwrap_err();
        assert_eq!(e.field(), Some("timeStep"));
        assert!(e.to_string().contains("use a shorter step"), "{e}");
        assert!(semi_active_within(&system, &options, TyreContact::Linear, &semi, SWITCHES_PER_STEP).is_ok());
    }

    #[test]
    fn itp_locates_a_smooth_switch_in_a_few_probes_and_any_within_bisections_count_plus_one() {
        let tolerance = 0.5e-15;
        // Probes to a bracket 2ε wide, `switched` the bracket's test, `margin` what ITP reads.
        let count = |margin: &dyn Fn(f64) -> f64, switched: &dyn Fn(f64) -> bool| {
            let search = Itp::new(1.0, tolerance);
            let (mut lo, mut hi, mut before, mut after) = (0.0, 1.0, [margin(0.0)], [margin(1.0)]);
            let mut probes = 0;
            while hi - lo > 2.0 * tolerance {
                let mid = search.probe(probes, lo, hi, &before, &after);
                probes += 1;
                if switched(mid) {
                    (hi, after) = (mid, [margin(mid)]);
                } else {
                    (lo, before) = (mid, [margin(mid)]);
                }
            }
            probes
        };
        let bisection = (1.0 / (2.0 * tolerance)).log2().ceil() as usize;
        // A smooth margin, as a damper's law velocity is along a step, switched where it is negative.
        let margin = |x: f64| 0.3 - x + 0.2 * x * x * x;
        let smooth = count(&margin, &|x| margin(x) < 0.0);
        assert!(smooth <= 10, "{smooth} probes");
        // A margin that says nothing of where the switch is (a switch it does not describe).
        let blind = count(&|x: f64| if x < 0.7 { 1.0 } else { -1.0 }, &|x| x >= 0.7);
        assert!(blind <= bisection + 1, "{blind} probes against bisection's {bisection}");
    }
}
