//! The exact discretisation: over each span the state moves by the matrix exponential, with a
//! first-order hold of y between the span's ends and the impulses' road velocity constant. For
//! inputs that are linear between breakpoints (steps, pulses, potholes, impulses) this is the
//! solution to rounding; for smooth ones (a half-sine, a sampled random road) the hold is
//! second order.

use super::group::{dot, fixed, Group};
use super::schedule::Span;
use crate::analysis::statespace::{discretise, Discretised};
use crate::error::ModelError;
use crate::model::INPUTS;

/// One discretised span length in fixed-size form.
struct Map<const S: usize> {
    phi: [[f64; S]; S],
    g0: [[f64; INPUTS]; S],
    g1: [[f64; INPUTS]; S],
    gu: [[f64; INPUTS]; S],
}

impl<const S: usize> Map<S> {
    fn new(d: &Discretised) -> Self {
        Map { phi: fixed(&d.phi), g0: fixed(&d.gamma0), g1: fixed(&d.gamma1), gu: fixed(&d.gamma_velocity) }
    }

    /// z₊ = Φ z + Γ0 y_start + Γ1 y_end + Γu u, skipping the input terms where they are zero.
    fn apply(&self, z: &mut [f64; S], span: &Span, active: &[bool; INPUTS]) {
        let quiet = span.start.iter().chain(span.end.iter()).all(|&v| v == 0.0);
        let pushed = span.velocity.iter().any(|&v| v != 0.0);
        let mut next = [0.0; S];
        for r in 0..S {
            let mut v = dot(&self.phi[r], z);
            if !quiet {
                for w in 0..INPUTS {
                    if active[w] {
                        v += self.g0[r][w] * span.start[w] + self.g1[r][w] * span.end[w];
                    }
                }
            }
            if pushed {
                v += dot(&self.gu[r], &span.velocity);
            }
            next[r] = v;
        }
        *z = next;
    }
}

/// The exact integrator for a group: the step h's map once, a span's own map at each breakpoint.
/// `active` marks the wheels with a displacement signal; the others' columns are skipped.
pub(super) fn stepper<'g, const N: usize, const S: usize>(
    group: &'g Group<N, S>,
    h: f64,
    active: [bool; INPUTS],
) -> Result<impl FnMut(&mut [f64; S], &Span) -> Result<(), ModelError> + 'g, ModelError> {
    let whole = Map::<S>::new(&discretise(group.model, h)?);
    Ok(move |z: &mut [f64; S], span: &Span| {
        if span.whole_step {
            whole.apply(z, span, &active);
        } else {
            Map::<S>::new(&discretise(group.model, span.length)?).apply(z, span, &active);
        }
        Ok(())
    })
}
