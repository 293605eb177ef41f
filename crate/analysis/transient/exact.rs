//! The exact discretisation: over each span the state moves by the matrix exponential, with a
//! first-order hold of y between the span's ends and the impulses' road velocity constant. For
//! inputs that are linear between breakpoints (steps, pulses, potholes, impulses) this is the
//! solution to rounding; for smooth ones (a half-sine, a sampled random road) the hold is
//! second order.

use super::group::{dot, fixed_state, Group};
use super::schedule::Span;
use crate::analysis::statespace::{discretise, energy_gain, equilibrium_residual, Discretised};
use nalgebra::DMatrix;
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
        Map { phi: fixed_state(&d.phi, true), g0: fixed_state(&d.gamma0, false), g1: fixed_state(&d.gamma1, false), gu: fixed_state(&d.gamma_velocity, false) }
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

/// What each discretised map of a group is checked against: the group's passive K and M (the
/// energy norm of the equilibrium check), the equations of motion's stiffness (the closed loop's
/// where actuators feed back), Ky, and a quadratic form the free motion never raises (the passive
/// energy blockdiag(K, M), or a Lyapunov function of a controlled car's closed loop).
pub(super) struct Checks {
    /// The group's K.
    pub stiffness: DMatrix<f64>,
    /// The group's M.
    pub mass: DMatrix<f64>,
    /// The group's stiffness in its equations of motion.
    pub loop_stiffness: DMatrix<f64>,
    /// The group's Ky.
    pub input_stiffness: DMatrix<f64>,
    /// P of the form zᵀPz that the exact flow cannot raise.
    pub norm: DMatrix<f64>,
}

/// The exact integrator for a group over `steps` steps: the step h's map once, a span's own map
/// at each breakpoint.
/// `active` marks the wheels with a displacement signal; the others' columns are skipped.
pub(super) fn stepper<'g, const N: usize, const S: usize>(
    group: &'g Group<N, S>,
    h: f64,
    steps: usize,
    active: [bool; INPUTS],
    checks: Checks,
) -> Result<impl FnMut(&mut [f64; S], &Span) -> Result<(), ModelError> + 'g, ModelError> {
    let discretised = move |length: f64| discretise(group.model, length).map_err(|e| refusal(h, &e.to_string(), None));
    let d = discretised(h)?;
    // The free car is passive (or, controlled, has a Lyapunov function), and a constant road holds
    // it in its static equilibrium: a step that raises that form or drifts from that equilibrium
    // is the exponential's rounding at work (time scales many orders apart), not the car, and
    // would answer noise. The spans cut at breakpoints are shorter than h, where the exponential
    // needs fewer squarings and is more accurate still, so the whole step's map is the one checked.
    match energy_gain(&d.phi, &checks.norm) {
        Some(gain) if gain <= MAX_ENERGY_GAIN => {}
        Some(gain) => return Err(refusal(h, &format!("a step would raise the free car's energy by a factor {}, which a passive car cannot do", crate::numfmt::exponential(gain, 3)), Some(MAX_ENERGY_GAIN))),
        None => return Err(refusal(h, "its energy norm cannot be formed in floating point", None)),
    }
    match equilibrium_residual(group.model, &d, &checks.stiffness, &checks.mass, &checks.loop_stiffness, &checks.input_stiffness) {
        // Each step may drift by r; over the run that must stay below 1e-5 of the equilibrium.
        Some(r) if r * steps as f64 <= MAX_DRIFT => {}
        Some(r) => return Err(refusal(h, &format!("a step would drift from the static equilibrium under a constant road by {} of it, {} over the {steps} steps", crate::numfmt::exponential(r, 3), crate::numfmt::exponential(r * steps as f64, 3)), Some(MAX_DRIFT))),
        None => return Err(refusal(h, "its stiffness matrix is not positive definite", None)),
    }
    let whole = Map::<S>::new(&d);
    Ok(move |z: &mut [f64; S], span: &Span| {
        if span.whole_step {
            whole.apply(z, span, &active);
        } else {
            Map::<S>::new(&discretised(span.length)?).apply(z, span, &active);
        }
        Ok(())
    })
}

/// The refusal of a car the matrix exponential cannot represent, with the reason.
/// The largest factor by which one step's map may raise the free car's energy (rounding only).
const MAX_ENERGY_GAIN: f64 = 1.0 + 1e-8;
/// The largest drift from the static equilibrium under a constant road over a run, as a fraction of it.
const MAX_DRIFT: f64 = 1e-5;

/// `limit` is the check's own bound where it has one: the energy's gain factor per step, or the
/// drift from equilibrium over the run as a fraction of it.
fn refusal(h: f64, reason: &str, limit: Option<f64>) -> ModelError {
    ModelError::option(
        "timeStep",
        h,
        format!("a car whose matrix exponential over the step can be computed accurately; for this car's parameters, whose time scales lie too many orders apart, {reason}: check the parameters"),
    )
    .with_limit(crate::error::EXACT_ACCURACY, limit, "")
}
