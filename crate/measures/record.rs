//! One transient run as the page shows it: the trajectory, its ride measures, the integrator used
//! and every warning of both.

use crate::analysis::transient::{self, Method, TransientOptions, Trajectory};
use crate::error::ModelError;
use crate::measures::ride::{ride_measures, RideMeasures};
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
}

/// Integrates the motion and measures the ride.
pub fn transient_record(system: &System, options: &TransientOptions) -> Result<TransientRecord, ModelError> {
    let trajectory = transient::integrate(system, options)?;
    let (ride, ride_warnings) = ride_measures(system, &trajectory);
    let warnings = trajectory.warnings.iter().chain(&ride_warnings).cloned().collect();
    Ok(TransientRecord { trajectory, ride, method: options.method, warnings })
}
