//! Where the inputs are not smooth. Every signal is smooth between listed breakpoints (a step's
//! or a pulse's edges, a bump's ends, an impulse's start and end, a rear wheel's delayed copy of
//! each), so both integrators step exactly onto each breakpoint and read the inputs on each side
//! of it as one-sided limits: a jump at any time, on the sample grid or off it, is then treated
//! exactly (to rounding by the matrix exponential, to RK4's order by RK4).

use crate::inputs::signals::WheelSignals;
use crate::model::INPUTS;

/// One stretch of time over which the inputs are smooth, with what an integrator reads there.
#[derive(Debug, Clone, Copy)]
pub(super) struct Span {
    /// Its length, s.
    pub length: f64,
    /// True for a whole step h with no breakpoint inside (the precomputed step applies).
    pub whole_step: bool,
    /// y at its start (the right-hand limit).
    pub start: [f64; INPUTS],
    /// y at its middle (RK4's middle stages).
    pub middle: [f64; INPUTS],
    /// y at its end (the left-hand limit).
    pub end: [f64; INPUTS],
    /// The damper-only road velocity u (impulses), constant over the span, m/s.
    pub velocity: [f64; INPUTS],
}

/// The breakpoints of a run, by step.
pub(super) struct Schedule<'a> {
    wheels: &'a WheelSignals,
    h: f64,
    /// (k, the breakpoints in (t_k, t_{k+1}]), in step order.
    irregular: Vec<(usize, Vec<f64>)>,
    /// Whether any signal is an impulse.
    has_velocity: bool,
}

impl<'a> Schedule<'a> {
    /// The breakpoints of every wheel's signals that fall in (0, steps·h]; one at t = 0 needs
    /// nothing, as the start takes the right-hand limit.
    pub fn new(wheels: &'a WheelSignals, h: f64, steps: usize) -> Schedule<'a> {
        let end = steps as f64 * h;
        let mut times: Vec<f64> = wheels.0.iter().flatten().flat_map(|s| s.breakpoints()).filter(|&b| b > 0.0 && b <= end).collect();
        times.sort_by(f64::total_cmp);
        times.dedup();
        let mut irregular: Vec<(usize, Vec<f64>)> = Vec::new();
        for b in times {
            // The step k with t_k < b ≤ t_{k+1}, with t_k computed as the samples are.
            let mut k = ((b / h).ceil() as usize).saturating_sub(1).min(steps.saturating_sub(1));
            while k + 1 < steps && ((k + 1) as f64) * h < b {
                k += 1;
            }
            while k > 0 && (k as f64) * h >= b {
                k -= 1;
            }
            match irregular.last_mut() {
                Some((last, points)) if *last == k => points.push(b),
                _ => irregular.push((k, vec![b])),
            }
        }
        let has_velocity = wheels.0.iter().flatten().any(|s| s.impulse().is_some());
        Schedule { wheels, h, irregular, has_velocity }
    }

    /// The steps that hold a breakpoint, in order, with their breakpoints.
    pub fn irregular_steps(&self) -> &[(usize, Vec<f64>)] {
        &self.irregular
    }

    /// The spans of step k cut at the given breakpoints: [t_k, b1], [b1, b2], …, [bm, t_{k+1}],
    /// each read on the piece that holds its midpoint.
    pub fn spans(&self, k: usize, points: &[f64]) -> Vec<Span> {
        let mut cuts = Vec::with_capacity(points.len() + 2);
        cuts.push(k as f64 * self.h);
        cuts.extend_from_slice(points);
        let last = (k + 1) as f64 * self.h;
        if *cuts.last().unwrap_or(&f64::NAN) != last {
            cuts.push(last);
        }
        cuts.windows(2)
            .filter(|w| w[1] > w[0])
            .map(|w| {
                let (a, b) = (w[0], w[1]);
                let inside = 0.5 * (a + b);
                Span {
                    length: b - a,
                    whole_step: false,
                    start: self.on_piece(a, inside),
                    middle: self.on_piece(inside, inside),
                    end: self.on_piece(b, inside),
                    velocity: self.velocity(inside),
                }
            })
            .collect()
    }

    /// y(t) on the piece that holds `inside`.
    fn on_piece(&self, t: f64, inside: f64) -> [f64; INPUTS] {
        std::array::from_fn(|r| self.wheels.0[r].iter().map(|s| s.value_on_piece(t, inside)).sum())
    }

    /// The impulses' road velocity u(t), right-continuous (v on delay ≤ t < delay + width).
    pub fn velocity(&self, t: f64) -> [f64; INPUTS] {
        if !self.has_velocity {
            return [0.0; INPUTS];
        }
        std::array::from_fn(|r| self.wheels.0[r].iter().map(|s| s.damper_velocity(t)).sum())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::inputs::signals::Signal;

    #[test]
    fn steps_are_cut_at_each_breakpoint_and_read_on_each_side() {
        // A pulse from 0.0125 s to 0.05 s (the end on a sample) and an impulse of 0.3 ms inside
        // one step, at h = 5 ms: the jumps sit in steps 2 and 9 (0.05 s is step 9's right end),
        // the impulse's two edges in step 4.
        let mut w = WheelSignals::none();
        w.0[0].push(Signal::Pulse { height: 0.1, duration: 0.0375, delay: 0.0125 });
        w.0[1].push(Signal::Impulse { velocity: 2.0, width: 3e-4, delay: 0.0201 });
        let s = Schedule::new(&w, 5e-3, 20);
        let steps: Vec<usize> = s.irregular_steps().iter().map(|(k, _)| *k).collect();
        assert_eq!(steps, vec![2, 4, 9]);
        let rising = s.spans(2, &s.irregular_steps()[0].1);
        assert_eq!(rising.len(), 2);
        assert!((rising[0].length - 2.5e-3).abs() < 1e-15 && rising[0].end[0] == 0.0 && rising[1].start[0] == 0.1);
        let impulse = s.spans(4, &s.irregular_steps()[1].1);
        assert_eq!(impulse.len(), 3);
        assert!((impulse[1].length - 3e-4).abs() < 1e-15);
        assert_eq!([impulse[0].velocity[1], impulse[1].velocity[1], impulse[2].velocity[1]], [0.0, 2.0, 0.0]);
        // The step that ends on the falling edge reads the pulse's top up to its end.
        let falling = s.spans(9, &s.irregular_steps()[2].1);
        assert_eq!(falling.len(), 1);
        assert_eq!((falling[0].start[0], falling[0].end[0]), (0.1, 0.1));
    }
}
