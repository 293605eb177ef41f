//! The simpler models of the paper's Figure 1, reduced from the full car's parameters, so that
//! their natural frequencies can be set beside the full car's.

use crate::error::ModelError;
use crate::analysis::modal::generalized_symmetric_eigen;
use crate::model::params::Parameters;
use nalgebra::DMatrix;
use std::f64::consts::PI;

/// One reduced model's frequencies and what its coordinates are.
#[derive(Debug, Clone, PartialEq)]
pub struct ReducedModel {
    /// Short identifier.
    pub id: &'static str,
    /// Plain name.
    pub name: &'static str,
    /// How its parameters come from the full car's.
    pub reduction: &'static str,
    /// Coordinates.
    pub dofs: Vec<&'static str>,
    /// Natural frequencies, Hz, ascending.
    pub frequencies_hz: Vec<f64>,
}

/// Stiffness matrix of springs given as (k, deflection row over the coordinates).
fn stiffness(n: usize, springs: &[(f64, Vec<f64>)]) -> DMatrix<f64> {
    let mut k = DMatrix::zeros(n, n);
    for (coefficient, d) in springs {
        for i in 0..n {
            for j in 0..n {
                k[(i, j)] += coefficient * d[i] * d[j];
            }
        }
    }
    k
}

fn frequencies(masses: &[f64], springs: &[(f64, Vec<f64>)]) -> Result<Vec<f64>, ModelError> {
    let n = masses.len();
    let m = DMatrix::from_diagonal(&nalgebra::DVector::from_column_slice(masses));
    let (values, _) = generalized_symmetric_eigen(&stiffness(n, springs), &m)?;
    Ok(values.iter().map(|w2| w2.max(0.0).sqrt() / (2.0 * PI)).collect())
}

/// The quarter cars (front and rear), the pitch-plane and the roll-plane half cars.
pub fn reduced_models(p: &Parameters) -> Result<Vec<ReducedModel>, ModelError> {
    p.validate()?;
    let wheelbase = p.L1 + p.L2;
    // Static share of the body on one front / rear corner (lever rule).
    let front_share = p.m3 * p.L2 / wheelbase / 2.0;
    let rear_share = p.m3 * p.L1 / wheelbase / 2.0;
    // Quarter car: [body corner zs, wheel zu]; spring zs − zu, tyre zu.
    let quarter = |ms: f64, mu: f64, ks: f64| frequencies(&[ms, mu], &[(ks, vec![1.0, -1.0]), (p.k1, vec![0.0, 1.0])]);
    let b = p.B;
    Ok(vec![
        ReducedModel {
            id: "quarterFront",
            name: "quarter car, front corner",
            reduction: "sprung mass m3·L2/(2(L1 + L2)), unsprung m1/2, spring k2, tyre k1",
            dofs: vec!["body corner", "wheel"],
            frequencies_hz: quarter(front_share, p.m1 / 2.0, p.k2)?,
        },
        ReducedModel {
            id: "quarterRear",
            name: "quarter car, rear corner",
            reduction: "sprung mass m3·L1/(2(L1 + L2)), unsprung m2/2, spring k3, tyre k1",
            dofs: vec!["body corner", "wheel"],
            frequencies_hz: quarter(rear_share, p.m2 / 2.0, p.k3)?,
        },
        ReducedModel {
            id: "halfPitch",
            name: "half car, bounce and pitch",
            reduction: "body m3, I4; axles m1, m2; springs 2k2, 2k3; tyres 2k1 per axle",
            dofs: vec!["x1", "x2", "x3", "lambda"],
            frequencies_hz: frequencies(
                &[p.m1, p.m2, p.m3, p.I4],
                &[
                    (2.0 * p.k1, vec![1.0, 0.0, 0.0, 0.0]),
                    (2.0 * p.k1, vec![0.0, 1.0, 0.0, 0.0]),
                    (2.0 * p.k2, vec![-1.0, 0.0, 1.0, p.L1]),
                    (2.0 * p.k3, vec![0.0, -1.0, 1.0, -p.L2]),
                ],
            )?,
        },
        ReducedModel {
            id: "halfRoll",
            name: "half car, bounce and roll",
            reduction: "body m3, I3; one wheel mass (m1 + m2)/2 per side; spring k2 + k3 and tyre 2k1 per side",
            dofs: vec!["x3", "gamma", "right wheel", "left wheel"],
            frequencies_hz: frequencies(
                &[p.m3, p.I3, (p.m1 + p.m2) / 2.0, (p.m1 + p.m2) / 2.0],
                &[
                    (p.k2 + p.k3, vec![1.0, -b, -1.0, 0.0]),
                    (p.k2 + p.k3, vec![1.0, b, 0.0, -1.0]),
                    (2.0 * p.k1, vec![0.0, 0.0, 1.0, 0.0]),
                    (2.0 * p.k1, vec![0.0, 0.0, 0.0, 1.0]),
                ],
            )?,
        },
    ])
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::assembly::System;
    use crate::analysis::modal::natural_modes;

    #[test]
    fn quarter_car_matches_its_closed_form() {
        // Closed form of the 2-DOF quarter car: ω² roots of
        // ms·mu·ω⁴ − (ks·mu + (ks + kt)·ms)·ω² + ks·kt = 0.
        let p = Parameters::default();
        let q = &reduced_models(&p).unwrap()[0];
        let ms = p.m3 * p.L2 / (p.L1 + p.L2) / 2.0;
        let mu = p.m1 / 2.0;
        let (a, bb, c) = (ms * mu, -(p.k2 * mu + (p.k2 + p.k1) * ms), p.k2 * p.k1);
        let disc = (bb * bb - 4.0 * a * c).sqrt();
        let roots = [(-bb - disc) / (2.0 * a), (-bb + disc) / (2.0 * a)];
        for (f, w2) in q.frequencies_hz.iter().zip(roots) {
            assert!((f - w2.sqrt() / (2.0 * PI)).abs() < 1e-9);
        }
    }

    #[test]
    fn pitch_half_car_is_exactly_group_1_of_this_full_car() {
        // The paper's car decouples, so the bounce–pitch half car is its group 1.
        let p = Parameters::default();
        let half = &reduced_models(&p).unwrap()[2];
        let full: Vec<f64> = natural_modes(&System::new(&p).unwrap()).unwrap().iter().filter(|m| m.group == 1).map(|m| m.frequency_hz).collect();
        for (a, b) in half.frequencies_hz.iter().zip(&full) {
            assert!((a - b).abs() < 1e-9 * b);
        }
    }
}
