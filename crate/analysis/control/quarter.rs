//! The quarter car (the front one of the reduced models) with an actuator between its sprung and
//! unsprung masses, under the same laws as the full car: what no controller can change.
//!
//! With any force F between the masses, ms ẍs = ks(xu − xs) + cs(ẋu − ẋs) + F and
//! mu ẍu = −ks(xu − xs) − cs(ẋu − ẋs) − F + kt(y − xu); their sum, ms ẍs + mu ẍu = kt(y − xu), holds
//! whatever F is (Hedrick & Butsuen's invariant points):
//! - at ω² = kt/mu, mu ẍu = −kt xu, so ms ẍs = kt y: the body's acceleration is kt/ms per metre
//!   of road;
//! - at ω² = kt/(ms + mu), −ω²(ms s + (ms + mu) xu) = kt(y − xu) with s = xs − xu gives
//!   s = −(ms + mu)/ms·y: the suspension travel is (ms + mu)/ms per metre of road.
//! The tyre is taken without damping, for which these hold exactly.

use super::lqr::{care, Problem};
use super::Control;
use crate::error::ModelError;
use crate::model::params::Parameters;
use nalgebra::{Complex, DMatrix};
use std::f64::consts::PI;

type C64 = Complex<f64>;

/// A quarter car: sprung mass on a spring and damper, on an unsprung mass on a tyre spring.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct QuarterCar {
    /// Sprung mass, kg.
    pub ms: f64,
    /// Unsprung mass, kg.
    pub mu: f64,
    /// Suspension spring, N/m.
    pub ks: f64,
    /// Suspension damper, N·s/m.
    pub cs: f64,
    /// Tyre spring, N/m.
    pub kt: f64,
}

impl QuarterCar {
    /// The front quarter car of the reduced models: the body's static share on a front corner
    /// m3·L2/(2(L1 + L2)), half the front axle, k2, c2 and k1 (the tyre's damping c1 left out).
    pub fn front(p: &Parameters) -> QuarterCar {
        QuarterCar { ms: p.m3 * p.L2 / (2.0 * (p.L1 + p.L2)), mu: p.m1 / 2.0, ks: p.k2, cs: p.c2, kt: p.k1 }
    }

    /// The two frequencies at which no force between the masses changes the response.
    pub fn invariant_points(&self) -> InvariantPoints {
        let acceleration_omega = (self.kt / self.mu).sqrt();
        let travel_omega = (self.kt / (self.ms + self.mu)).sqrt();
        InvariantPoints {
            body_acceleration_hz: acceleration_omega / (2.0 * PI),
            body_acceleration_gain: self.kt / self.ms,
            travel_hz: travel_omega / (2.0 * PI),
            travel_gain: (self.ms + self.mu) / self.ms,
        }
    }

    /// M, C, K over [xs, xu].
    fn matrices(&self) -> ([[f64; 2]; 2], [[f64; 2]; 2], [[f64; 2]; 2]) {
        let (ks, cs, kt) = (self.ks, self.cs, self.kt);
        ([[self.ms, 0.0], [0.0, self.mu]], [[cs, -cs], [-cs, cs]], [[ks, -ks], [-ks, ks + kt]])
    }
}

/// Hedrick & Butsuen's invariant points of a quarter car.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct InvariantPoints {
    /// √(kt/mu)/2π, Hz.
    pub body_acceleration_hz: f64,
    /// |ẍs/y| there: kt/ms, s⁻².
    pub body_acceleration_gain: f64,
    /// √(kt/(ms + mu))/2π, Hz.
    pub travel_hz: f64,
    /// |(xs − xu)/y| there: (ms + mu)/ms.
    pub travel_gain: f64,
}

/// The quarter car's response per metre of road height.
#[derive(Debug, Clone, PartialEq)]
pub struct QuarterResponse {
    /// The car.
    pub car: QuarterCar,
    /// Frequencies, Hz.
    pub frequency_hz: Vec<f64>,
    /// |ẍs/y|, s⁻².
    pub body_acceleration: Vec<f64>,
    /// |(xs − xu)/y|.
    pub suspension_travel: Vec<f64>,
    /// |kt(y − xu)/y|, N/m.
    pub tyre_load: Vec<f64>,
    /// |F/y|, N/m.
    pub force: Vec<f64>,
    /// The invariant points.
    pub invariant: InvariantPoints,
    /// The feedback F = −g·[xs, xu, ẋs, ẋu].
    pub gain: [f64; 4],
}

/// The gain [gq_s, gq_u, gv_s, gv_u] of F = −g·x for a controller on the quarter car.
pub fn quarter_gain(car: &QuarterCar, control: &Control) -> Result<[f64; 4], ModelError> {
    control.validate()?;
    Ok(match *control {
        Control::Passive => [0.0; 4],
        Control::Skyhook { gain } => [0.0, 0.0, gain, 0.0],
        Control::Groundhook { gain } => [0.0, 0.0, 0.0, -gain],
        Control::Hybrid { gain, alpha } => [0.0, 0.0, alpha * gain, -(1.0 - alpha) * gain],
        Control::Lqr(w) => {
            if w.heave == 0.0 && w.travel == 0.0 && w.tyre == 0.0 {
                return Err(ModelError::option("control.weights", "heave, travel and tyre all 0", "at least one of heave, travel and tyre > 0 for the quarter car, which has no pitch or roll"));
            }
            let (m, c, k) = car.matrices();
            let a = DMatrix::from_row_slice(4, 4, &[
                0.0, 0.0, 1.0, 0.0,
                0.0, 0.0, 0.0, 1.0,
                -k[0][0] / m[0][0], -k[0][1] / m[0][0], -c[0][0] / m[0][0], -c[0][1] / m[0][0],
                -k[1][0] / m[1][1], -k[1][1] / m[1][1], -c[1][0] / m[1][1], -c[1][1] / m[1][1],
            ]);
            let b = DMatrix::from_column_slice(4, 1, &[0.0, 0.0, 1.0 / car.ms, -1.0 / car.mu]);
            // Outputs: the body's acceleration, the travel xs − xu, the tyre's deflection xu.
            let cz = DMatrix::from_row_slice(3, 4, &[a[(2, 0)], a[(2, 1)], a[(2, 2)], a[(2, 3)], 1.0, -1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0]);
            let dz = DMatrix::from_column_slice(3, 1, &[1.0 / car.ms, 0.0, 0.0]);
            let problem = Problem::from_outputs(a, b, &cz, &dz, &[w.heave, w.travel, w.tyre], w.force);
            let start = DMatrix::from_row_slice(1, 4, &[0.0, 0.0, (car.ks * car.ms).sqrt(), -(car.ks * car.ms).sqrt()]);
            let g = care(&problem, Some(start)).map_err(|reason| ModelError::numerical("quarter-car LQR design", reason))?.gain;
            [g[(0, 0)], g[(0, 1)], g[(0, 2)], g[(0, 3)]]
        }
        Control::SemiActive(_) => {
            return Err(ModelError::option("control.kind", "\"semiActive\"", "a linear controller: a semi-active damper makes the quarter car nonlinear, with no frequency response"));
        }
    })
}

/// The quarter car's frequency response under a controller.
pub fn quarter_response(car: &QuarterCar, control: &Control, frequencies_hz: &[f64]) -> Result<QuarterResponse, ModelError> {
    crate::analysis::frf::validate_frequencies(frequencies_hz)?;
    let gain = quarter_gain(car, control)?;
    let (m, c, k) = car.matrices();
    // The actuator acts +1 on xs, −1 on xu: K + Bu·Gq, C + Bu·Gv.
    let bu = [1.0, -1.0];
    let mut response = QuarterResponse {
        car: *car,
        frequency_hz: frequencies_hz.to_vec(),
        body_acceleration: Vec::with_capacity(frequencies_hz.len()),
        suspension_travel: Vec::with_capacity(frequencies_hz.len()),
        tyre_load: Vec::with_capacity(frequencies_hz.len()),
        force: Vec::with_capacity(frequencies_hz.len()),
        invariant: car.invariant_points(),
        gain,
    };
    for &f in frequencies_hz {
        let w = 2.0 * PI * f;
        let mut a = [C64::new(0.0, 0.0); 4];
        for i in 0..2 {
            for j in 0..2 {
                let kk = k[i][j] + bu[i] * gain[j];
                let cc = c[i][j] + bu[i] * gain[2 + j];
                a[2 * i + j] = C64::new(kk - w * w * m[i][j], w * cc);
            }
        }
        let mut x = [C64::new(0.0, 0.0), C64::new(car.kt, 0.0)];
        if !crate::linalg::solve_in_place(&mut a, &mut x, 2) {
            for series in [&mut response.body_acceleration, &mut response.suspension_travel, &mut response.tyre_load, &mut response.force] {
                series.push(f64::INFINITY);
            }
            continue;
        }
        let force = -(C64::new(gain[0], w * gain[2]) * x[0] + C64::new(gain[1], w * gain[3]) * x[1]);
        response.body_acceleration.push((x[0] * (w * w)).norm());
        response.suspension_travel.push((x[0] - x[1]).norm());
        response.tyre_load.push((car.kt * (C64::new(1.0, 0.0) - x[1])).norm());
        response.force.push(force.norm());
    }
    Ok(response)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::analysis::control::LqrWeights;

    #[test]
    fn every_controller_passes_through_the_invariant_points_of_their_closed_forms() {
        // Closed forms (module comment): |ẍs/y| = kt/ms at √(kt/mu), |s/y| = (ms + mu)/ms at √(kt/(ms + mu)).
        let car = QuarterCar::front(&Parameters::default());
        let points = car.invariant_points();
        let controls = [
            Control::Passive,
            Control::Skyhook { gain: 2000.0 },
            Control::Groundhook { gain: 1000.0 },
            Control::Hybrid { gain: 2000.0, alpha: 0.4 },
            Control::Lqr(LqrWeights::default()),
            Control::Lqr(LqrWeights { heave: 0.2, travel: 4e4, tyre: 1e6, force: 1e-6, ..LqrWeights::default() }),
        ];
        for control in controls {
            let r = quarter_response(&car, &control, &[points.body_acceleration_hz, points.travel_hz]).unwrap();
            let expected_a = car.kt / car.ms;
            let expected_s = (car.ms + car.mu) / car.ms;
            assert!((r.body_acceleration[0] - expected_a).abs() <= 1e-9 * expected_a, "{control:?}: {} vs {expected_a}", r.body_acceleration[0]);
            assert!((r.suspension_travel[1] - expected_s).abs() <= 1e-9 * expected_s, "{control:?}: {} vs {expected_s}", r.suspension_travel[1]);
        }
    }

    #[test]
    fn skyhook_lowers_the_body_resonance_and_lqr_forces_are_finite() {
        let car = QuarterCar::front(&Parameters::default());
        let f1 = 1.2;
        let passive = quarter_response(&car, &Control::Passive, &[f1]).unwrap();
        let sky = quarter_response(&car, &Control::Skyhook { gain: 4000.0 }, &[f1]).unwrap();
        assert!(sky.body_acceleration[0] < 0.7 * passive.body_acceleration[0], "{} vs {}", sky.body_acceleration[0], passive.body_acceleration[0]);
        assert_eq!(passive.force[0], 0.0);
        let lqr = quarter_response(&car, &Control::Lqr(LqrWeights::default()), &[0.5, 1.0, 5.0, 12.0]).unwrap();
        assert!(lqr.force.iter().all(|f| f.is_finite() && *f > 0.0));
    }
}
