//! One transient run as the page shows it: the trajectory, its ride measures, the integrator used
//! and every warning of both.

use crate::analysis::control::{ActuatorRecord, Control, Kinematics};
use crate::analysis::transient::{self, contact::ContactRecord, Method, TransientOptions, Trajectory, TyreContact};
use crate::error::ModelError;
use crate::measures::ride::{ride_measures_with, RideMeasures};
use crate::model::assembly::System;

/// A transient response with its ride measures.
#[derive(Debug, Clone)]
pub struct TransientRecord {
    /// The motion.
    pub trajectory: Trajectory,
    /// Comfort and road-holding measures of it.
    pub ride: RideMeasures,
    /// The integrator used.
    pub method: Method,
    /// The integrator's warnings, then the ride measures'.
    pub warnings: Vec<String>,
    /// How the tyres met the road.
    pub tyre_contact: TyreContact,
    /// With unilateral tyres and a wheel that lifted: the lift-offs, touch-downs and energy terms.
    pub contact: Option<ContactRecord>,
    /// The controller's kind ("passive", "skyhook", …).
    pub control: &'static str,
    /// A controlled car's actuator forces and power, with their measures.
    pub actuator: Option<ActuatorRecord>,
}

/// Integrates the motion and measures the ride.
pub fn transient_record(system: &System, options: &TransientOptions) -> Result<TransientRecord, ModelError> {
    transient_record_with(system, options, TyreContact::Linear)
}

/// The same with the given tyre contact.
pub fn transient_record_with(system: &System, options: &TransientOptions, tyre_contact: TyreContact) -> Result<TransientRecord, ModelError> {
    let (trajectory, contact) = transient::integrate_with_contact(system, options, tyre_contact)?;
    let (ride, ride_warnings) = ride_measures_with(system, &trajectory, contact.as_ref().map(|c| c.tyre_force.as_slice()));
    let warnings = trajectory.warnings.iter().chain(&ride_warnings).cloned().collect();
    Ok(TransientRecord { trajectory, ride, method: options.method, warnings, tyre_contact, contact, control: "passive", actuator: None })
}

/// The same under a controller: a linear law integrates the closed loop (its actuator forces
/// read back from the motion, F = −Gq q − Gv q̇), semi-active dampers the nonlinear car by RK4.
pub fn transient_record_controlled(system: &System, options: &TransientOptions, tyre_contact: TyreContact, control: &Control) -> Result<TransientRecord, ModelError> {
    let Control::SemiActive(semi) = control else {
        return transient_record_closed(&control.closed_loop(system)?, options, tyre_contact, control.name());
    };
    let (trajectory, contact) = transient::integrate_semi_active(system, options, tyre_contact, semi)?;
    let lifted = !contact.events.is_empty();
    let (ride, ride_warnings) = ride_measures_with(system, &trajectory, lifted.then_some(contact.tyre_force.as_slice()));
    let warnings = trajectory.warnings.iter().chain(&ride_warnings).cloned().collect();
    let actuator = ActuatorRecord::new(contact.damper_force.clone(), &Kinematics::of(system).bu, &trajectory.velocity);
    Ok(TransientRecord { trajectory, ride, method: Method::Rk4, warnings, tyre_contact, contact: lifted.then_some(contact), control: control.name(), actuator: Some(actuator) })
}

/// The record of a car whose linear controller (if any) is already closed around it
/// (`System::with_feedback`), named `control`; its actuator forces read back from the motion.
pub fn transient_record_closed(closed: &System, options: &TransientOptions, tyre_contact: TyreContact, control: &'static str) -> Result<TransientRecord, ModelError> {
    let mut record = transient_record_with(closed, options, tyre_contact)?;
    record.actuator = closed.feedback.as_deref().map(|f| ActuatorRecord::of_feedback(f, &record.trajectory.displacement, &record.trajectory.velocity));
    record.control = control;
    Ok(record)
}
