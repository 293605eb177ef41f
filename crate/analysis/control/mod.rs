//! Suspension control: four force actuators, one at each corner in parallel with its spring and
//! damper, between the body corner z_i and the axle end u_i. A force F_i > 0 pushes the corner up
//! and the axle end down, so the equations of motion gain Bu·F,
//!   M q̈ + C q̇ + K q = Ky y + Cy ẏ + Bu F,   Bu's column i = ∂z_i/∂q − ∂u_i/∂q,
//! the virtual work F_i·(δz_i − δu_i) of the actuator (its force times its extension).
//!
//! The linear laws feed back the motion, F = −Gq q − Gv q̇, and so only change the car's matrices:
//! K + Bu·Gq and C + Bu·Gv (`System::with_feedback`); every linear response then runs on the
//! closed loop unchanged. Skyhook (Karnopp) damps the body corner against an inertial "sky",
//! groundhook the axle end against the ground, the hybrid blends them, and the LQ-optimal gain of
//! `lqr` weighs comfort, suspension travel, road holding and force (Hrovat's survey of optimal
//! active suspensions; Tseng & Hrovat 2015, Vehicle System Dynamics 53(7)). A semi-active damper
//! can only dissipate: its law is nonlinear, so only the transient response integrates it
//! (`crate::analysis::transient`). `quarter` is the quarter car with the same laws, where the
//! invariant points of Hedrick & Butsuen show what no controller can change.

pub mod lqr;
pub mod quarter;
#[cfg(test)]
mod reference;

use crate::error::ModelError;
use crate::model::assembly::System;
use crate::model::{INPUTS, MAX_DOF};

pub use crate::model::assembly::{Feedback, Kinematics};
pub use lqr::{LqrDesign, LqrWeights};

/// The largest gain or damping coefficient a controller accepts, N·s/m: a hundred times the
/// stiffest damper of a road car, still finite in every product the analyses form.
pub const MAX_GAIN: f64 = 1.0e6;

/// Which motion a semi-active damper's law follows.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum SemiActiveLaw {
    /// The body corner's absolute velocity (Karnopp's skyhook).
    Skyhook,
    /// The axle end's absolute velocity (groundhook).
    Groundhook,
}

/// How a semi-active damper follows its law.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Switching {
    /// The law's damping coefficient, clipped to [cMin, cMax] (clipped skyhook).
    Continuous,
    /// cMax where the law asks for a dissipative force, else cMin.
    OnOff,
}

/// A semi-active damper at each corner, in place of the passive c2 (front) and c3 (rear).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SemiActive {
    /// The law.
    pub law: SemiActiveLaw,
    /// The law's gain, N·s/m (unused by on-off switching).
    pub gain: f64,
    /// Least damping coefficient, N·s/m.
    pub c_min: f64,
    /// Largest damping coefficient, N·s/m.
    pub c_max: f64,
    /// Continuous (clipped) or on-off.
    pub switching: Switching,
}

impl SemiActive {
    /// The damping coefficient at one corner for the corner's absolute velocity ż, the axle end's
    /// u̇ and the damper's rate v = ż − u̇: the law's force F = −gain·ż (skyhook) or gain·u̇
    /// (groundhook) where a damper can give it (F·v < 0, a force against the rate), its
    /// coefficient −F/v clipped to [cMin, cMax]; cMin where the law would need energy.
    pub fn coefficient(&self, corner_velocity: f64, axle_velocity: f64, rate: f64) -> f64 {
        // The law's force per unit gain: skyhook −ż, groundhook +u̇.
        let wanted = match self.law {
            SemiActiveLaw::Skyhook => -corner_velocity,
            SemiActiveLaw::Groundhook => axle_velocity,
        };
        if !(wanted * rate < 0.0) {
            return self.c_min;
        }
        match self.switching {
            Switching::OnOff => self.c_max,
            // −gain·wanted/rate > 0 here; a vanishing rate asks for an unbounded coefficient, cMax.
            Switching::Continuous => (-self.gain * wanted / rate).clamp(self.c_min, self.c_max),
        }
    }
}

/// A controller of the four actuators (option `control`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Control {
    /// No actuators: the paper's car.
    Passive,
    /// F_i = −gain·ż_i.
    Skyhook {
        /// N·s/m.
        gain: f64,
    },
    /// F_i = gain·u̇_i.
    Groundhook {
        /// N·s/m.
        gain: f64,
    },
    /// alpha·skyhook + (1 − alpha)·groundhook.
    Hybrid {
        /// N·s/m.
        gain: f64,
        /// The skyhook share, 0 ≤ alpha ≤ 1.
        alpha: f64,
    },
    /// The LQ-optimal full-state feedback for these weights.
    Lqr(LqrWeights),
    /// Semi-active dampers (nonlinear: transient response only).
    SemiActive(SemiActive),
}

impl Control {
    /// The JS name of the controller's kind.
    pub fn name(&self) -> &'static str {
        match self {
            Control::Passive => "passive",
            Control::Skyhook { .. } => "skyhook",
            Control::Groundhook { .. } => "groundhook",
            Control::Hybrid { .. } => "hybrid",
            Control::Lqr(_) => "lqr",
            Control::SemiActive(_) => "semiActive",
        }
    }

    /// Checks the controller's numbers, naming each field by its path under `control`.
    pub fn validate(&self) -> Result<(), ModelError> {
        let gain = |g: f64, field: &str| -> Result<(), ModelError> {
            if g.is_finite() && (0.0..=MAX_GAIN).contains(&g) {
                Ok(())
            } else {
                Err(ModelError::option(field, g, "a gain from 0 to 1e6 N·s/m").with_range(0.0, MAX_GAIN, "N·s/m"))
            }
        };
        match *self {
            Control::Passive => Ok(()),
            Control::Skyhook { gain: g } | Control::Groundhook { gain: g } => gain(g, "control.gain"),
            Control::Hybrid { gain: g, alpha } => {
                gain(g, "control.gain")?;
                if alpha.is_finite() && (0.0..=1.0).contains(&alpha) {
                    Ok(())
                } else {
                    Err(ModelError::option("control.alpha", alpha, "a skyhook share from 0 to 1").with_range(0.0, 1.0, ""))
                }
            }
            Control::Lqr(w) => w.validate(),
            Control::SemiActive(s) => {
                gain(s.gain, "control.gain")?;
                gain(s.c_min, "control.cMin")?;
                gain(s.c_max, "control.cMax")?;
                if s.c_max < s.c_min {
                    return Err(ModelError::option("control.cMax", s.c_max, format!("at least cMin = {} N·s/m", crate::numfmt::number(s.c_min))).with_range(s.c_min, MAX_GAIN, "N·s/m"));
                }
                Ok(())
            }
        }
    }

    /// The linear feedback of this controller for a car (`None` for the passive car). A
    /// semi-active damper is not linear and is refused here, at `control.kind`.
    pub fn feedback(&self, system: &System) -> Result<Option<Feedback>, ModelError> {
        self.validate()?;
        let k = Kinematics::of(system);
        let zero = [[0.0; MAX_DOF]; INPUTS];
        let velocity = |sky: f64, ground: f64| -> [[f64; MAX_DOF]; INPUTS] {
            // F = −sky·ż + ground·u̇ = −(sky·corner − ground·axle)·q̇.
            std::array::from_fn(|a| std::array::from_fn(|i| sky * k.corner[a][i] - ground * k.axle[a][i]))
        };
        let gains = match *self {
            Control::Passive => return Ok(None),
            Control::Skyhook { gain } => (zero, velocity(gain, 0.0)),
            Control::Groundhook { gain } => (zero, velocity(0.0, gain)),
            Control::Hybrid { gain, alpha } => (zero, velocity(alpha * gain, (1.0 - alpha) * gain)),
            Control::Lqr(weights) => {
                let design = lqr::design(system, &weights)?;
                return Ok(Some(design.feedback(system.n(), k.bu)));
            }
            Control::SemiActive(_) => {
                return Err(ModelError::option(
                    "control.kind",
                    "\"semiActive\"",
                    "a linear controller here (\"passive\", \"skyhook\", \"groundhook\", \"hybrid\" or \"lqr\"): a semi-active damper can only dissipate, so the car with it is nonlinear and has no frequency response; transientResponse integrates it",
                ))
            }
        };
        Ok(Some(Feedback { bu: k.bu, gain_q: gains.0, gain_v: gains.1 }))
    }

    /// The car with this controller: the closed loop of a linear law, the car itself when passive.
    pub fn closed_loop(&self, system: &System) -> Result<System, ModelError> {
        Ok(match self.feedback(system)? {
            Some(feedback) => system.with_feedback(feedback),
            None => system.clone(),
        })
    }
}

/// The actuators' forces and power over a run, with their ride measures.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct ActuatorRecord {
    /// F_i per sample, N (a semi-active damper's force on its body corner).
    pub force: Vec<Vec<f64>>,
    /// Σ F_i·(ż_i − u̇_i) per sample, W: the power the actuators give the car (negative for dampers).
    pub power: Vec<f64>,
    /// RMS of each force, N.
    pub force_rms: [f64; INPUTS],
    /// Peak |F| of each force, N.
    pub force_peak: [f64; INPUTS],
    /// The mean power, W.
    pub mean_power: f64,
}

impl ActuatorRecord {
    /// The record of given forces on a trajectory's velocities.
    pub fn new(force: Vec<Vec<f64>>, bu: &[[f64; MAX_DOF]; INPUTS], velocity: &[Vec<f64>]) -> ActuatorRecord {
        let count = force.first().map_or(0, Vec::len);
        let mut power = vec![0.0; count];
        for (a, f) in force.iter().enumerate() {
            for (i, v) in velocity.iter().enumerate() {
                let b = bu[a][i];
                if b != 0.0 {
                    for k in 0..count {
                        power[k] += f[k] * b * v[k];
                    }
                }
            }
        }
        let rms = |s: &[f64]| if s.is_empty() { 0.0 } else { (s.iter().map(|x| x * x).sum::<f64>() / s.len() as f64).sqrt() };
        let force_rms = std::array::from_fn(|a| force.get(a).map_or(0.0, |f| rms(f)));
        let force_peak = std::array::from_fn(|a| force.get(a).map_or(0.0, |f| f.iter().fold(0.0f64, |m, x| m.max(x.abs()))));
        let mean_power = if count == 0 { 0.0 } else { power.iter().sum::<f64>() / count as f64 };
        ActuatorRecord { force, power, force_rms, force_peak, mean_power }
    }

    /// The forces of a linear feedback along a trajectory.
    pub fn of_feedback(feedback: &Feedback, displacement: &[Vec<f64>], velocity: &[Vec<f64>]) -> ActuatorRecord {
        let count = displacement.first().map_or(0, Vec::len);
        let force = (0..INPUTS)
            .map(|a| {
                let mut f = vec![0.0; count];
                for (i, (q, v)) in displacement.iter().zip(velocity).enumerate() {
                    let (gq, gv) = (feedback.gain_q[a][i], feedback.gain_v[a][i]);
                    if gq != 0.0 || gv != 0.0 {
                        for k in 0..count {
                            f[k] -= gq * q[k] + gv * v[k];
                        }
                    }
                }
                f
            })
            .collect();
        ActuatorRecord::new(force, &feedback.bu, velocity)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::params::Parameters;

    #[test]
    fn bu_is_the_corner_row_minus_the_axle_row_as_the_paper_car_has_them() {
        // Domain conventions: front corners x3 + L1λ ∓ Bγ, axle ends x1 ∓ Bγ1 (− on the y1 side).
        let p = Parameters::default();
        let k = Kinematics::of(&System::new(&p).unwrap());
        // Actuator 1 (front right): +x3 + L1·λ − B·γ on the body, −x1 + B·γ1 on the axle.
        let expected = [-1.0, 0.0, 1.0, p.L1, p.B, 0.0, -p.B, 0.0];
        assert_eq!(k.bu[0], expected);
        // Actuator 4 (rear left): x3 − L2·λ + B·γ, −x2 − B·γ2.
        assert_eq!(k.bu[3], [0.0, -1.0, 1.0, -p.L2, 0.0, -p.B, p.B, 0.0]);
    }

    #[test]
    fn passive_control_is_the_car_itself_bit_for_bit() {
        let s = System::new(&Parameters::default()).unwrap();
        let c = Control::Passive.closed_loop(&s).unwrap();
        assert_eq!(c.loop_stiffness, s.stiffness);
        assert_eq!(c.loop_damping, s.damping);
        assert_eq!(c.groups, s.groups);
        assert!(c.feedback.is_none());
    }

    #[test]
    fn skyhook_adds_gain_times_bu_times_the_corner_rows_and_keeps_the_two_groups() {
        let s = System::new(&Parameters::default()).unwrap();
        let g = 2000.0;
        let c = Control::Skyhook { gain: g }.closed_loop(&s).unwrap();
        let k = Kinematics::of(&s);
        for i in 0..7 {
            for j in 0..7 {
                let added: f64 = (0..4).map(|a| k.bu[a][i] * g * k.corner[a][j]).sum();
                assert!((c.loop_damping[(i, j)] - s.damping[(i, j)] - added).abs() <= 1e-9 * g, "({i}, {j})");
            }
        }
        assert_eq!(c.loop_stiffness, s.stiffness);
        assert_eq!(c.groups, s.groups, "symmetric actuators keep bounce–pitch and roll apart");
    }

    #[test]
    fn a_semi_active_damper_dissipates_and_stays_within_its_bounds() {
        for law in [SemiActiveLaw::Skyhook, SemiActiveLaw::Groundhook] {
            for switching in [Switching::Continuous, Switching::OnOff] {
                let s = SemiActive { law, gain: 3000.0, c_min: 300.0, c_max: 5000.0, switching };
                for &(z, u) in &[(0.3, -0.1), (-0.2, 0.4), (0.01, 0.0099), (1.0, 1.0), (0.0, 0.0), (-0.5, -0.2)] {
                    let c = s.coefficient(z, u, z - u);
                    assert!((300.0..=5000.0).contains(&c), "{law:?} {switching:?}: {c}");
                }
            }
        }
        // Clipped skyhook in range gives the skyhook force: c·v = gain·ż.
        let s = SemiActive { law: SemiActiveLaw::Skyhook, gain: 3000.0, c_min: 300.0, c_max: 5000.0, switching: Switching::Continuous };
        let (z, u) = (0.2, -0.1);
        assert!((s.coefficient(z, u, z - u) * (z - u) - 3000.0 * z).abs() < 1e-9);
        // Where the law would push energy in (the skyhook force −gain·ż along the rate), the least damping.
        assert_eq!(s.coefficient(0.1, 0.4, -0.3), 300.0);
    }

    #[test]
    fn bad_gains_are_refused_at_their_field_with_their_range() {
        let e = Control::Hybrid { gain: 1000.0, alpha: 1.5 }.validate().unwrap_err();
        assert_eq!(e.field(), Some("control.alpha"));
        assert_eq!(e.range(), Some((0.0, 1.0)));
        let e = Control::Skyhook { gain: -1.0 }.validate().unwrap_err();
        assert_eq!(e.field(), Some("control.gain"));
        let semi = SemiActive { law: SemiActiveLaw::Skyhook, gain: 1.0, c_min: 500.0, c_max: 100.0, switching: Switching::OnOff };
        assert_eq!(Control::SemiActive(semi).validate().unwrap_err().field(), Some("control.cMax"));
        let s = System::new(&Parameters::default()).unwrap();
        let e = Control::SemiActive(SemiActive { c_max: 1000.0, ..semi }).feedback(&s).unwrap_err();
        assert_eq!(e.field(), Some("control.kind"));
    }
}

#[cfg(test)]
mod transient_tests {
    use super::*;
    use crate::analysis::transient::{Method, TransientOptions, TyreContact};
    use crate::inputs::signals::{Signal, WheelSignals};
    use crate::measures::record::{transient_record_controlled, transient_record_with};
    use crate::model::params::Parameters;

    fn bumps() -> WheelSignals {
        let mut w = WheelSignals::none();
        for (r, (height, delay)) in [(0.05, 0.1), (0.03, 0.1), (0.05, 0.45), (0.03, 0.45)].into_iter().enumerate() {
            w.0[r].push(Signal::HalfSine { height, duration: 0.15, delay });
        }
        w
    }

    fn options(method: Method, h: f64) -> TransientOptions {
        TransientOptions { duration: 3.0, time_step: h, method, wheels: bumps(), initial_displacement: [0.0; MAX_DOF], initial_velocity: [0.0; MAX_DOF] }
    }

    #[test]
    fn a_passive_control_option_gives_the_passive_run_bit_for_bit() {
        let s = System::new(&Parameters::default()).unwrap();
        let plain = transient_record_with(&s, &options(Method::Exact, 1e-3), TyreContact::Linear).unwrap();
        let passive = transient_record_controlled(&s, &options(Method::Exact, 1e-3), TyreContact::Linear, &Control::Passive).unwrap();
        assert_eq!(plain.trajectory.displacement, passive.trajectory.displacement);
        assert_eq!(plain.ride.weighted_acceleration, passive.ride.weighted_acceleration);
        assert!(passive.actuator.is_none());
    }

    #[test]
    fn a_controlled_run_by_the_exponential_agrees_with_rk4_and_its_forces_follow_the_law() {
        // Two integrators of the closed loop: the exact map and RK4 at a tenth of the step. The
        // exact map holds the half-sine bumps linearly between samples, an error of about
        // (ωh)²/12 ≈ 4e-5 of the peak for their 21 rad/s at h = 1 ms.
        let s = System::new(&Parameters::default()).unwrap();
        for control in [Control::Skyhook { gain: 2000.0 }, Control::Lqr(LqrWeights::default())] {
            let exact = transient_record_controlled(&s, &options(Method::Exact, 1e-3), TyreContact::Linear, &control).unwrap();
            let rk4 = transient_record_controlled(&s, &options(Method::Rk4, 1e-4), TyreContact::Linear, &control).unwrap();
            let peak = exact.trajectory.displacement[2].iter().fold(0.0f64, |m, x| m.max(x.abs()));
            for k in (0..exact.trajectory.time.len()).step_by(50) {
                let d = (exact.trajectory.displacement[2][k] - rk4.trajectory.displacement[2][10 * k]).abs();
                assert!(d < 1e-4 * peak, "{control:?} t = {}: {d}", exact.trajectory.time[k]);
            }
            let a = exact.actuator.unwrap();
            assert!(a.force_rms.iter().all(|f| *f > 0.0));
            if let Control::Skyhook { gain } = control {
                // F1 = −gain·ż1 at every sample, ż1 the front right corner's velocity.
                let k = Kinematics::of(&s);
                for j in (0..exact.trajectory.time.len()).step_by(37) {
                    let z: f64 = (0..7).map(|i| k.corner[0][i] * exact.trajectory.velocity[i][j]).sum();
                    assert!((a.force[0][j] + gain * z).abs() <= 1e-9 * gain * 1.0f64.max(z.abs()));
                }
            }
        }
    }

    #[test]
    fn semi_active_dampers_only_dissipate_and_stay_within_their_bounds() {
        let s = System::new(&Parameters::default()).unwrap();
        for switching in [Switching::Continuous, Switching::OnOff] {
            let semi = SemiActive { law: SemiActiveLaw::Skyhook, gain: 3000.0, c_min: 300.0, c_max: 5000.0, switching };
            let r = transient_record_controlled(&s, &options(Method::Rk4, 1e-3), TyreContact::Linear, &Control::SemiActive(semi)).unwrap();
            let a = r.actuator.unwrap();
            // A damper's power F·ṡ is never positive.
            assert!(a.power.iter().all(|&p| p <= 1e-9), "{}", a.power.iter().fold(f64::MIN, |m, &p| m.max(p)));
            assert!(a.mean_power < 0.0);
            assert!(r.trajectory.displacement[2].iter().all(|x| x.is_finite()));
        }
    }
}
