//! One decoupled group's stepping: its matrices in fixed-size form (so the step loops unroll), the
//! outputs it records at each sample, and the loop that hands each integrator the spans between
//! breakpoints.

use super::schedule::Span;
use super::{Method, Run, TransientOptions, Trajectory};
use crate::analysis::statespace::GroupModel;
use crate::error::ModelError;
use crate::model::assembly::System;
use crate::model::INPUTS;

/// Fixed-size, row-major copy of a matrix, zero beyond its own size (a group run in a larger
/// fixed size: its extra coordinates have no dynamics and stay at rest).
pub(super) fn fixed<const R: usize, const C: usize>(m: &nalgebra::DMatrix<f64>) -> [[f64; C]; R] {
    padded(m, |r| r, |c| c)
}

/// The same for a matrix over the state [q; v] (rows, and columns if `square`): a group of n
/// coordinates run in a size of R/2 keeps its q in the first n slots and its v from slot R/2 on.
pub(super) fn fixed_state<const R: usize, const C: usize>(m: &nalgebra::DMatrix<f64>, square: bool) -> [[f64; C]; R] {
    let n = m.nrows() / 2;
    let state = move |i: usize, size: usize| if i < n { Some(i) } else if i >= size / 2 && i - size / 2 < n { Some(n + i - size / 2) } else { None };
    padded(m, move |r| state(r, R).unwrap_or(usize::MAX), move |c| if square { state(c, C).unwrap_or(usize::MAX) } else { c })
}

/// Entry (row(r), column(c)) of m at (r, c), zero where either falls outside m.
fn padded<const R: usize, const C: usize>(m: &nalgebra::DMatrix<f64>, row: impl Fn(usize) -> usize, column: impl Fn(usize) -> usize) -> [[f64; C]; R] {
    let mut out = [[0.0; C]; R];
    for (r, line) in out.iter_mut().enumerate() {
        for (c, v) in line.iter_mut().enumerate() {
            *v = m.get((row(r), column(c))).copied().unwrap_or(0.0);
        }
    }
    out
}

#[inline(always)]
pub(super) fn dot<const C: usize>(row: &[f64; C], x: &[f64; C]) -> f64 {
    let mut s = 0.0;
    for c in 0..C {
        s += row[c] * x[c];
    }
    s
}

/// A group of N coordinates (state size S = 2N) in fixed-size form.
pub(super) struct Group<'m, const N: usize, const S: usize> {
    /// The continuous model, for spans of other lengths than h.
    pub model: &'m GroupModel,
    /// A of ż = A z + B y + B_u u.
    pub a: [[f64; S]; S],
    /// B, the road displacements' input matrix.
    pub b: [[f64; INPUTS]; S],
    /// B_u, the damper-only road velocities' input matrix.
    pub bu: [[f64; INPUTS]; S],
    /// q̇ = v + feed·y.
    feed: [[f64; INPUTS]; N],
    half_m: [[f64; N]; N],
    half_k: [[f64; N]; N],
    ky: [[f64; INPUTS]; N],
    /// The v̇ row of the body's bounce x3, whose acceleration is recorded.
    bounce_row: Option<usize>,
    /// The same for the seat's bounce xs, where the car has a seat.
    seat_row: Option<usize>,
}

impl<'m, const N: usize, const S: usize> Group<'m, N, S> {
    /// The fixed-size matrices of a group.
    pub fn new(system: &System, model: &'m GroupModel) -> Self {
        let idx = &model.coordinates;
        Group {
            model,
            a: fixed_state(&model.a, true),
            b: fixed_state(&model.b, false),
            bu: fixed_state(&model.velocity_input, false),
            feed: fixed(&model.velocity_feedthrough),
            half_m: fixed(&(System::block(&system.mass, idx) * 0.5)),
            half_k: fixed(&(System::block(&system.stiffness, idx) * 0.5)),
            ky: fixed(&System::input_block(&system.input_stiffness, idx)),
            // The body's bounce has no road feed-through, so ẍ3 is its v̇ row of ż.
            bounce_row: idx.iter().position(|&i| i == 2).filter(|&r| (0..INPUTS).all(|w| model.velocity_feedthrough[(r, w)] == 0.0)),
            seat_row: idx.iter().position(|&i| i == crate::model::PAPER_DOF).filter(|&r| (0..INPUTS).all(|w| model.velocity_feedthrough[(r, w)] == 0.0)),
        }
    }

    /// z(0) = [q0; q̇(0⁻) − M⁻¹Cy·y(0⁻)]: v = q̇ − M⁻¹Cy·y is continuous across a jump of y, with
    /// y(0⁻) the road that was already there (a profile; signals start from a flat road). A
    /// signal's jump at t = 0 then gives q̇(0⁺) = v + M⁻¹Cy·y(0⁺): the damper's impulse.
    fn initial_state(&self, options: &TransientOptions, pre_road: &[f64; INPUTS]) -> [f64; S] {
        let mut z = [0.0; S];
        for (r, &i) in self.model.coordinates.iter().enumerate() {
            z[r] = options.initial_displacement[i];
            z[N + r] = options.initial_velocity[i] - dot(&self.feed[r], pre_road);
        }
        z
    }

    /// Records sample k: q, q̇, the body's acceleration and the group's share of the energy,
    /// ½q̇ᵀMq̇ + ½qᵀKq − qᵀKy·y (exact because K and M are block diagonal).
    fn record(&self, z: &[f64; S], y: &[f64; INPUTS], u: &[f64; INPUTS], k: usize, out: &mut Trajectory) {
        // Most samples of a pulse or a bump have the road flat: skip its terms there.
        let flat = y.iter().all(|&w| w == 0.0);
        let mut q = [0.0; N];
        let mut v = [0.0; N];
        for r in 0..N {
            q[r] = z[r];
            v[r] = if flat { z[N + r] } else { z[N + r] + dot(&self.feed[r], y) };
        }
        let mut e = 0.0;
        for r in 0..N {
            let spring = if flat { dot(&self.half_k[r], &q) } else { dot(&self.half_k[r], &q) - dot(&self.ky[r], y) };
            e += v[r] * dot(&self.half_m[r], &v) + q[r] * spring;
        }
        out.energy[k] += e;
        for (r, &i) in self.model.coordinates.iter().enumerate() {
            out.displacement[i][k] = q[r];
            out.velocity[i][k] = v[r];
        }
        if let Some(r) = self.bounce_row {
            let mut a = dot(&self.a[N + r], z);
            if !flat {
                a += dot(&self.b[N + r], y);
            }
            if u.iter().any(|&w| w != 0.0) {
                a += dot(&self.bu[N + r], u);
            }
            out.body_acceleration[k] = a;
        }
        if let Some(r) = self.seat_row {
            let mut a = dot(&self.a[N + r], z);
            if !flat {
                a += dot(&self.b[N + r], y);
            }
            if u.iter().any(|&w| w != 0.0) {
                a += dot(&self.bu[N + r], u);
            }
            out.seat_acceleration[k] = a;
        }
    }

    /// Integrates the group from t = 0 over the run's steps: each step whole when no breakpoint
    /// falls inside it, else span by span, cut at its breakpoints. `advance` is the integrator.
    pub fn drive(&self, run: &Run, out: &mut Trajectory, mut advance: impl FnMut(&mut [f64; S], &Span) -> Result<(), ModelError>) -> Result<(), ModelError> {
        let Run { start: options, schedule, grid, pre_road, steps } = run;
        let h = options.time_step;
        let mut z = self.initial_state(options, pre_road);
        self.record(&z, &grid[0], &schedule.velocity(0.0), 0, out);
        let mut irregular = schedule.irregular_steps().iter().peekable();
        let mut spans = 0;
        for k in 0..*steps {
            match irregular.next_if(|(step, _)| *step == k) {
                None => {
                    let span = Span {
                        length: h,
                        whole_step: true,
                        start: grid[2 * k],
                        middle: grid[2 * k + 1],
                        end: grid[2 * k + 2],
                        velocity: schedule.velocity((k as f64 + 0.5) * h),
                    };
                    advance(&mut z, &span)?;
                    spans += 1;
                }
                Some((_, points)) => {
                    for span in schedule.spans(k, points) {
                        advance(&mut z, &span)?;
                        spans += 1;
                    }
                }
            }
            self.record(&z, &grid[2 * k + 2], &schedule.velocity((k + 1) as f64 * h), k + 1, out);
        }
        out.stats.evaluations += spans * if options.method == Method::Rk4 { 4 } else { 1 };
        Ok(())
    }
}
