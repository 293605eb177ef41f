//! The car at rest under gravity: the static tyre loads that a tyre's lift-off, the dynamic load
//! ratio and the road-holding measures are read against.

use crate::model::assembly::System;
use crate::model::{points, INPUTS};

/// Standard gravity, m/s².
pub const GRAVITY: f64 = 9.80665;

/// Static tyre loads: the body's weight split by the lever rule, plus half an axle each. A car
/// with a seat, or one not symmetric about its centre line (its body's mass centre off it),
/// shares its weight as its springs decide: the loads come from the static deflection.
pub fn static_tyre_loads(system: &System) -> [f64; INPUTS] {
    let p = &system.params;
    if system.extensions.offset || system.extensions.seat {
        if let Some(loads) = static_loads_from_deflection(system) {
            return loads;
        }
    }
    let wheelbase = p.L1 + p.L2;
    let front = GRAVITY * (p.m3 * p.L2 / wheelbase + p.m1) / 2.0;
    let rear = GRAVITY * (p.m3 * p.L1 / wheelbase + p.m2) / 2.0;
    [front, front, rear, rear]
}

/// The tyre loads at the static deflection q₀ under gravity, K q₀ = −g·m on each bounce
/// coordinate (its mass centre's weight): each tyre carries k₁ times its compression −u₀ (the
/// road at rest). `None` if K cannot be factored.
fn static_loads_from_deflection(system: &System) -> Option<[f64; INPUTS]> {
    let n = system.model.coordinates.len();
    let k = nalgebra::DMatrix::from_fn(n, n, |i, j| system.stiffness[(i, j)]);
    let weight = nalgebra::DVector::from_fn(n, |i, _| {
        if system.model.coordinates[i].motion == crate::model::Motion::Bounce { -GRAVITY * system.mass[(i, i)] } else { 0.0 }
    });
    let q = k.cholesky()?.solve(&weight);
    let mut loads = [0.0; INPUTS];
    for (r, load) in loads.iter_mut().enumerate() {
        let row = system.point_row(points::axle_end(r));
        *load = -system.params.k1 * (0..n).map(|i| row[i] * q[i]).sum::<f64>();
    }
    loads.iter().all(|l| l.is_finite()).then_some(loads)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn static_loads_of_an_asymmetric_body_equal_the_independent_reference() {
        // tests/reference/fullcar_extended.py solves K q0 = −g m from its own matrices.
        let seat = crate::Parameters { ms: 80.0, ks: 40_000.0, cs: 800.0, ls: 0.3, bs: 0.35, ..Default::default() };
        let all = crate::Parameters { kr1: 20_000.0, kr2: 10_000.0, e: 0.1, ..seat };
        for (case, p) in [("c", crate::Parameters { e: 0.1, ..Default::default() }), ("b", seat), ("abc", all)] {
            let loads = static_tyre_loads(&System::new(&p).unwrap());
            for (ours, reference) in loads.iter().zip(crate::model::reference::case_numbers("static", case)) {
                assert!((ours - reference).abs() <= 1e-9 * reference, "case {case}: {ours} N against {reference} N");
            }
            // The left wheels carry more: G3 and the seat are to the left.
            assert!(loads[1] > loads[0] && loads[3] > loads[2]);
            // And the tyres carry the whole weight.
            let weight = GRAVITY * (p.m1 + p.m2 + p.m3 + p.ms);
            assert!((loads.iter().sum::<f64>() - weight).abs() <= 1e-9 * weight);
        }
    }

    #[test]
    fn static_loads_carry_the_weight() {
        let s = System::new(&crate::Parameters::default()).unwrap();
        let loads = static_tyre_loads(&s);
        let p = s.params;
        let total: f64 = loads.iter().sum();
        assert!((total - GRAVITY * (p.m1 + p.m2 + p.m3)).abs() < 1e-9);
        // Moments about G3 balance for the body's share.
        let body_front = 2.0 * loads[0] - GRAVITY * p.m1;
        let body_rear = 2.0 * loads[2] - GRAVITY * p.m2;
        assert!((body_front * p.L1 - body_rear * p.L2).abs() < 1e-6);
    }
}
