//! The paper's own frequency-response method (section 4): integrate the forced equations with
//! RK4 from rest at each frequency until the transient has died, then read the amplitude of
//! each coordinate over whole periods. A cross-check of the complex solve in `frf`.

use crate::model::assembly::System;
use crate::error::ModelError;
use crate::analysis::frf::{nondimensional_scale, validate_frequencies, validate_wheels, WheelHarmonics};
use crate::model::MAX_DOF;
use crate::inputs::signals::{Signal, WheelSignals};
use crate::analysis::statespace::rk4_step_limit;
use crate::analysis::transient::{integrate_with_spectrum, spectrum, Method, TransientOptions};
use std::f64::consts::PI;

/// Most frequencies in one call: each one is a full time integration.
pub const MAX_RK4_FREQUENCIES: usize = 200;
/// Most RK4 steps in one call, all frequencies together: about a second of work, never a hang.
pub const MAX_RK4_TOTAL_STEPS: usize = 4_000_000;

/// Amplitudes from time integration, in the layout of `FrequencyResponse`.
#[derive(Debug, Clone, PartialEq)]
pub struct SteadyStateAmplitudes {
    /// Frequencies, Hz.
    pub frequency_hz: Vec<f64>,
    /// Nondimensional amplitude (eq. 24) per coordinate and frequency.
    pub amplitude: Vec<Vec<f64>>,
    /// Steps integrated per frequency.
    pub steps: Vec<usize>,
}

/// Amplitude of the component at ω of samples over whole periods (a one-bin Fourier fit).
fn harmonic_amplitude(samples: &[f64], times: &[f64], omega: f64) -> f64 {
    let n = samples.len() as f64;
    let (mut a, mut b) = (0.0, 0.0);
    for (x, t) in samples.iter().zip(times) {
        a += x * (omega * t).sin();
        b += x * (omega * t).cos();
    }
    2.0 * (a * a + b * b).sqrt() / n
}

/// Integrates to steady state at each frequency with RK4 and returns the amplitudes.
pub fn frequency_response_rk4(system: &System, frequencies_hz: &[f64], wheels: &WheelHarmonics) -> Result<SteadyStateAmplitudes, ModelError> {
    validate_frequencies(frequencies_hz)?;
    if frequencies_hz.len() > MAX_RK4_FREQUENCIES {
        return Err(ModelError::option("frequenciesHz", format!("{} values", frequencies_hz.len()), format!("at most {MAX_RK4_FREQUENCIES} frequencies for the RK4 cross-check")));
    }
    let (_, ym) = validate_wheels(wheels)?;
    let modes = crate::analysis::modal::damped_modes(system)?;
    let slowest_decay = modes.iter().map(|m| -m.real).fold(f64::INFINITY, f64::min);
    if !(slowest_decay > 1e-3) {
        return Err(ModelError::option(
            "params",
            format!("slowest decay rate {} 1/s", crate::numfmt::exponential(slowest_decay, 3)),
            "damping (c1, c2, c3) that makes every mode decay: without it the free vibration never dies out and there is no steady state to read",
        ));
    }
    let car_spectrum = spectrum(system)?;
    let limit = rk4_step_limit(&car_spectrum.0);
    let scale = nondimensional_scale(system);
    // Until e^(−σt) < 1e-7 of the start.
    let settle = (7.0 * 10f64.ln() / slowest_decay).min(600.0);
    let mut amplitude = vec![vec![0.0; frequencies_hz.len()]; system.n()];
    let mut steps_used = Vec::with_capacity(frequencies_hz.len());
    for (k, &f) in frequencies_hz.iter().enumerate() {
        if f <= 0.0 {
            return Err(ModelError::option(format!("frequenciesHz[{k}]"), f, "a frequency > 0 (a steady state at 0 Hz has no period)").with_min(f64::MIN_POSITIVE, "Hz"));
        }
        let period = 1.0 / f;
        // Whole periods; at least 64 steps a period, and short against the highest mode
        // (ω_max·h ≈ 0.14) so that RK4's own error on the quasi-static high modes stays near 1e-6.
        let per_period = ((period / (limit / 20.0)).ceil() as usize).max(64);
        let h = period / per_period as f64;
        let periods = (settle / period).ceil().max(4.0) + 2.0;
        let total_steps = (periods as usize).saturating_mul(per_period);
        if total_steps > crate::analysis::transient::MAX_STEPS {
            return Err(ModelError::option(format!("frequenciesHz[{k}]"), f, "a frequency whose steady state can be reached within 200000 RK4 steps"));
        }
        let so_far = steps_used.iter().sum::<usize>() + total_steps;
        if so_far > MAX_RK4_TOTAL_STEPS {
            return Err(ModelError::option(
                "frequenciesHz",
                format!("{} values", frequencies_hz.len()),
                format!("fewer frequencies: reaching steady state needs {so_far} RK4 steps by frequenciesHz[{k}], over the limit of {MAX_RK4_TOTAL_STEPS}"),
            ));
        }
        let mut signals = WheelSignals::none();
        for (r, w) in wheels.iter().enumerate() {
            if let Some(hm) = w {
                signals.0[r].push(Signal::Harmonic { amplitude: hm.amplitude, frequency_hz: f, phase_deg: hm.phase_deg, delay: 0.0 });
            }
        }
        let options = TransientOptions {
            duration: total_steps as f64 * h,
            time_step: h,
            method: Method::Rk4,
            wheels: signals,
            initial_displacement: [0.0; MAX_DOF],
            initial_velocity: [0.0; MAX_DOF],
        };
        let t = integrate_with_spectrum(system, &options, &car_spectrum)?;
        // The last two periods, without the duplicate end sample.
        let end = t.time.len() - 1;
        let start = end - 2 * per_period;
        for i in 0..system.n() {
            let a = harmonic_amplitude(&t.displacement[i][start..end], &t.time[start..end], 2.0 * PI * f);
            amplitude[i][k] = a * scale[i] / ym;
        }
        steps_used.push(total_steps);
    }
    Ok(SteadyStateAmplitudes { frequency_hz: frequencies_hz.to_vec(), amplitude, steps: steps_used })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::analysis::frf::{frequency_response, Harmonic};
    use crate::model::params::Parameters;

    #[test]
    fn rk4_steady_state_equals_the_complex_solve() {
        let sys = System::new(&Parameters::default()).unwrap();
        let wheels = [Some(Harmonic { amplitude: 0.01, phase_deg: 0.0 }), None, None, None];
        let f = [0.7, 1.8, 2.13, 5.0, 11.3, 19.0];
        let rk4 = frequency_response_rk4(&sys, &f, &wheels).unwrap();
        let exact = frequency_response(&sys, &f, &wheels).unwrap();
        for i in 0..sys.n() {
            for k in 0..f.len() {
                let (a, b) = (rk4.amplitude[i][k], exact.amplitude[i][k]);
                assert!((a - b).abs() < 1e-4 * b.max(1e-3), "coordinate {i} at {} Hz: {a} vs {b}", f[k]);
            }
        }
    }

    #[test]
    fn undamped_car_has_no_steady_state() {
        let sys = System::new(&Parameters::default().undamped()).unwrap();
        let wheels = [Some(Harmonic { amplitude: 0.01, phase_deg: 0.0 }), None, None, None];
        assert!(frequency_response_rk4(&sys, &[1.0], &wheels).unwrap_err().to_string().contains("damping"));
    }
}
