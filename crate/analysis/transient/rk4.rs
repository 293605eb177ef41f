//! The paper's integrator, classical fourth-order Runge–Kutta, reading the inputs at its stage
//! times. Between breakpoints the inputs are smooth, so a step cut at each breakpoint keeps the
//! method's fourth order across a jump.

use super::group::{dot, Group};
use super::schedule::Span;
use crate::error::ModelError;
use crate::model::INPUTS;

/// The RK4 integrator for a group.
pub(super) fn stepper<'g, const N: usize, const S: usize>(group: &'g Group<N, S>) -> impl FnMut(&mut [f64; S], &Span) -> Result<(), ModelError> + 'g {
    move |z: &mut [f64; S], span: &Span| {
        let h = span.length;
        let pushed = span.velocity.iter().any(|&v| v != 0.0);
        let derivative = |z: &[f64; S], y: &[f64; INPUTS]| -> [f64; S] {
            std::array::from_fn(|r| {
                let f = dot(&group.a[r], z) + dot(&group.b[r], y);
                if pushed {
                    f + dot(&group.bu[r], &span.velocity)
                } else {
                    f
                }
            })
        };
        let k1 = derivative(z, &span.start);
        let k2 = derivative(&std::array::from_fn(|r| z[r] + 0.5 * h * k1[r]), &span.middle);
        let k3 = derivative(&std::array::from_fn(|r| z[r] + 0.5 * h * k2[r]), &span.middle);
        let k4 = derivative(&std::array::from_fn(|r| z[r] + h * k3[r]), &span.end);
        for r in 0..S {
            z[r] += h / 6.0 * (k1[r] + 2.0 * k2[r] + 2.0 * k3[r] + k4[r]);
        }
        Ok(())
    }
}
