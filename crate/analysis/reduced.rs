//! The simpler models of the paper's Figure 1, reduced from the full car's parameters, so that
//! their natural frequencies can be set beside the full car's.

use crate::error::ModelError;
use crate::model::params::Parameters;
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
    /// For each frequency, the full car's coordinates whose motion that mode describes (the body
    /// corner's bounce is the body's `x3`, a wheel's hop its axle's bounce, a half car's wheels
    /// in opposition the axles' roll), so that the page can set it beside the full-car mode that
    /// moves those coordinates most, rather than beside the nearest frequency. Empty if unknown.
    pub motions: Vec<Vec<&'static str>>,
}

/// A chain of springs over n coordinates: spring i has stiffness `k` and stretches by `d · x`.
/// Every reduced model has as many springs as coordinates, and its deflection rows are
/// independent (the geometry L1 + L2 > 0 and B > 0 sees to that), so D is square and invertible.
type Springs<'a> = &'a [(f64, Vec<f64>)];

/// ω² of K φ = ω² M φ with K = Dᵀ diag(k) D and M diagonal, ascending, each one positive.
///
/// K is never formed: adding stiffnesses loses the small ones (k1 + k2 with k1 = 1e-9 and
/// k2 = 1e12 is k2 in floating point, and with it the soft mode, the body and wheels bouncing
/// together on the tyres), and the symmetric QR algorithm resolves eigenvalues only to ε times the
/// largest. Instead ω are the singular values of G = diag(√k)·D·M^(−1/2), since GᵀG = M^(−1/2) K
/// M^(−1/2); G is the geometry D (entries 1 and lever arms) scaled by rows and by columns, and
/// the preconditioned one-sided Jacobi method (Drmač & Veselić, "New fast and accurate Jacobi SVD
/// algorithm", SIAM J. Matrix Anal. Appl. 29, 2008: rows sorted by norm, QR with column pivoting,
/// one-sided Jacobi on Rᵀ) resolves the singular values of such a matrix each to rounding
/// relative to itself, whatever the scalings, so no mode is clamped to zero or lost.
fn squared_frequencies(masses: &[f64], springs: Springs) -> Result<Vec<f64>, ModelError> {
    let n = masses.len();
    // Plain n×n arrays, row-major (n ≤ 4): the kernels below need no matrix library.
    let mut g: Vec<f64> = (0..n * n).map(|i| springs[i / n].0.sqrt() * springs[i / n].1[i % n] / masses[i % n].sqrt()).collect();
    if !g.iter().all(|x| x.is_finite()) {
        return Err(ModelError::numerical("reduced models", "a scaled spring row is not finite"));
    }
    // Rows by decreasing norm, so that Householder QR is row-wise backward stable (Cox & Higham).
    let row_norm = |g: &[f64], r: usize| g[r * n..(r + 1) * n].iter().map(|x| x * x).sum::<f64>();
    let mut rows: Vec<usize> = (0..n).collect();
    crate::linalg::sort_small(&mut rows, &|&r| -row_norm(&g, r));
    g = rows.iter().flat_map(|&r| g[r * n..(r + 1) * n].to_vec()).collect();
    pivoted_qr_r(&mut g, n);
    // Jacobi on Rᵀ: the columns of Rᵀ are the rows of R.
    let mut x: Vec<f64> = (0..n * n).map(|i| g[(i % n) * n + i / n]).collect();
    let mut sigma = one_sided_jacobi(&mut x, n)?;
    crate::linalg::sort_small(&mut sigma, &|v| *v);
    let values: Vec<f64> = sigma.iter().map(|s| s * s).collect();
    match values.iter().position(|w2| !(w2.is_finite() && *w2 > 0.0)) {
        // D is invertible and every k > 0, so G is nonsingular: a zero here is a numerical failure.
        Some(c) => Err(ModelError::numerical("reduced models", format!("mode {} came out as ω² = {}", c + 1, crate::numfmt::number(values[c])))),
        None => Ok(values),
    }
}

/// Householder QR with column pivoting (largest remaining column first) of a row-major n×n
/// matrix, in place: R is left in the upper triangle, zeros below.
fn pivoted_qr_r(a: &mut [f64], n: usize) {
    for k in 0..n {
        let norm = |a: &[f64], c: usize| (k..n).map(|r| a[r * n + c] * a[r * n + c]).sum::<f64>().sqrt();
        let best = (k..n).fold(k, |best, c| if norm(a, c) > norm(a, best) { c } else { best });
        for r in 0..n {
            a.swap(r * n + k, r * n + best);
        }
        let alpha = norm(a, k);
        if alpha == 0.0 {
            continue;
        }
        // Reflector v = x − βe₀ with β = −sign(x₀)‖x‖, applied as I − 2vvᵀ/vᵀv (no cancellation in v₀).
        let beta = if a[k * n + k] >= 0.0 { -alpha } else { alpha };
        let mut v: Vec<f64> = (k..n).map(|r| a[r * n + k]).collect();
        v[0] -= beta;
        let vv: f64 = v.iter().map(|x| x * x).sum();
        for c in k + 1..n {
            let f = 2.0 * (k..n).map(|r| v[r - k] * a[r * n + c]).sum::<f64>() / vv;
            for r in k..n {
                a[r * n + c] -= f * v[r - k];
            }
        }
        a[k * n + k] = beta;
        for r in k + 1..n {
            a[r * n + k] = 0.0;
        }
    }
}

/// Singular values of a row-major n×n matrix by one-sided (Hestenes) Jacobi: rotate pairs of
/// columns until every pair is orthogonal to rounding relative to their norms (n·ε); the column
/// norms are then the singular values.
fn one_sided_jacobi(x: &mut [f64], n: usize) -> Result<Vec<f64>, ModelError> {
    // n·ε, not ε: the computed cosine of two orthogonal columns wanders by a few ε from rotation
    // to rotation (LAPACK's dgesvj uses √m·ε).
    let tolerance = n as f64 * f64::EPSILON;
    let dot = |x: &[f64], p: usize, q: usize| (0..n).map(|r| x[r * n + p] * x[r * n + q]).sum::<f64>();
    for _sweep in 0..60 {
        let mut rotated = false;
        for p in 0..n {
            for q in p + 1..n {
                let (alpha, beta, gamma) = (dot(x, p, p).sqrt(), dot(x, q, q).sqrt(), dot(x, p, q));
                if gamma == 0.0 || gamma.abs() <= tolerance * alpha * beta {
                    continue;
                }
                rotated = true;
                // tan θ of the rotation that makes the two columns orthogonal, the smaller root.
                let zeta = (beta - alpha) * (beta + alpha) / (2.0 * gamma);
                let t = if zeta.abs() > 1e150 { 0.5 / zeta } else { zeta.signum() / (zeta.abs() + (1.0 + zeta * zeta).sqrt()) };
                let c = 1.0 / (1.0 + t * t).sqrt();
                let s = c * t;
                for r in 0..n {
                    let (xp, xq) = (x[r * n + p], x[r * n + q]);
                    x[r * n + p] = c * xp - s * xq;
                    x[r * n + q] = s * xp + c * xq;
                }
            }
        }
        if !rotated {
            return Ok((0..n).map(|c| dot(x, c, c).sqrt()).collect());
        }
    }
    Err(ModelError::numerical("reduced models", "the Jacobi singular value iteration did not converge in 60 sweeps"))
}

/// The mode shapes φ (ascending in frequency) of K φ = ω² M φ with K = Dᵀ diag(k) D, from the
/// symmetric eigenproblem of M^(−1/2) K M^(−1/2); used only to tell which motion each mode is
/// (its frequencies come from `squared_frequencies`, which keeps the soft modes exact). None if
/// the eigenvalues come out non-finite.
fn shapes(masses: &[f64], springs: Springs) -> Option<Vec<Vec<f64>>> {
    let n = masses.len();
    let a = nalgebra::DMatrix::from_fn(n, n, |i, j| {
        springs.iter().map(|(k, d)| k * d[i] * d[j]).sum::<f64>() / (masses[i] * masses[j]).sqrt()
    });
    let scale = a.amax();
    if !(scale.is_finite() && scale > 0.0) {
        return None;
    }
    let eigen = nalgebra::SymmetricEigen::new(a / scale);
    let mut order: Vec<usize> = (0..n).collect();
    crate::linalg::sort_small(&mut order, &|&c| eigen.eigenvalues[c]);
    let out: Vec<Vec<f64>> = order.iter().map(|&c| (0..n).map(|i| eigen.eigenvectors[(i, c)] / masses[i].sqrt()).collect()).collect();
    out.iter().flatten().all(|x| x.is_finite()).then_some(out)
}

/// Kinetic-energy shares mᵢφᵢ² of one mode, summing to 1.
fn energy_shares(masses: &[f64], shape: &[f64]) -> Vec<f64> {
    let e: Vec<f64> = masses.iter().zip(shape).map(|(m, x)| m * x * x).collect();
    let total: f64 = e.iter().sum();
    e.iter().map(|x| x / total).collect()
}

/// The index of the largest of a few numbers.
fn largest(values: &[f64]) -> usize {
    (0..values.len()).fold(0, |best, i| if values[i] > values[best] { i } else { best })
}

/// A quarter car's modes: the body corner's bounce is the body's, the wheel's hop is its axle's.
fn quarter_motions(masses: [f64; 2], ks: f64, kt: f64, axle: &'static str) -> Vec<Vec<&'static str>> {
    let springs: [(f64, Vec<f64>); 2] = [(ks, vec![1.0, -1.0]), (kt, vec![0.0, 1.0])];
    shapes(&masses, &springs).map_or_else(Vec::new, |modes| {
        modes.iter().map(|phi| if largest(&energy_shares(&masses, phi)) == 0 { vec!["x3"] } else { vec![axle] }).collect()
    })
}

fn frequencies(masses: &[f64], springs: Springs) -> Result<Vec<f64>, ModelError> {
    Ok(squared_frequencies(masses, springs)?.iter().map(|w2| w2.sqrt() / (2.0 * PI)).collect())
}

/// The quarter car's two frequencies, Hz, in closed form without cancellation.
///
/// ω² solves (ω²)² − S ω² + P = 0 with a = ks/ms, b = ks/mu, c = kt/mu, S = a + b + c, P = a·c
/// (det(K − ω² M) = 0 for K = [[ks, −ks], [−ks, ks + kt]], M = diag(ms, mu)). Its discriminant
/// S² − 4P = (a − c)² + b² + 2b(a + c) is a sum of non-negative terms, the large root
/// (S + √(S² − 4P))/2 adds positive numbers, and the small root is P over the large one
/// (Vieta), so neither root is a difference of near-equal numbers: the soft mode is resolved to
/// rounding for any ratio of the stiffnesses.
fn quarter_car(ms: f64, mu: f64, ks: f64, kt: f64) -> Vec<f64> {
    let (a, b, c) = (ks / ms, ks / mu, kt / mu);
    let sum = a + b + c;
    let discriminant = (a - c).powi(2) + b * b + 2.0 * b * (a + c);
    let high = 0.5 * (sum + discriminant.sqrt());
    let low = a * c / high;
    vec![low.sqrt() / (2.0 * PI), high.sqrt() / (2.0 * PI)]
}

/// The quarter cars (front and rear), the pitch-plane and the roll-plane half cars.
pub fn reduced_models(p: &Parameters) -> Result<Vec<ReducedModel>, ModelError> {
    p.validate()?;
    let wheelbase = p.L1 + p.L2;
    // Static share of the body on one front / rear corner (lever rule).
    let front_share = p.m3 * p.L2 / wheelbase / 2.0;
    let rear_share = p.m3 * p.L1 / wheelbase / 2.0;
    // Quarter car: [body corner zs, wheel zu]; spring zs − zu, tyre zu.
    let quarter = |ms: f64, mu: f64, ks: f64| quarter_car(ms, mu, ks, p.k1);
    let b = p.B;
    let pitch_masses = [p.m1, p.m2, p.m3, p.I4];
    let pitch_springs = [
        (2.0 * p.k1, vec![1.0, 0.0, 0.0, 0.0]),
        (2.0 * p.k1, vec![0.0, 1.0, 0.0, 0.0]),
        (2.0 * p.k2, vec![-1.0, 0.0, 1.0, p.L1]),
        (2.0 * p.k3, vec![0.0, -1.0, 1.0, -p.L2]),
    ];
    let roll_masses = [p.m3, p.I3, (p.m1 + p.m2) / 2.0, (p.m1 + p.m2) / 2.0];
    let roll_springs = [
        (p.k2 + p.k3, vec![1.0, -b, -1.0, 0.0]),
        (p.k2 + p.k3, vec![1.0, b, 0.0, -1.0]),
        (2.0 * p.k1, vec![0.0, 0.0, 1.0, 0.0]),
        (2.0 * p.k1, vec![0.0, 0.0, 0.0, 1.0]),
    ];
    Ok(vec![
        ReducedModel {
            id: "quarterFront",
            name: "quarter car, front corner",
            reduction: "sprung mass m3·L2/(2(L1 + L2)), unsprung m1/2, spring k2, tyre k1",
            dofs: vec!["body corner", "wheel"],
            frequencies_hz: quarter(front_share, p.m1 / 2.0, p.k2),
            motions: quarter_motions([front_share, p.m1 / 2.0], p.k2, p.k1, "x1"),
        },
        ReducedModel {
            id: "quarterRear",
            name: "quarter car, rear corner",
            reduction: "sprung mass m3·L1/(2(L1 + L2)), unsprung m2/2, spring k3, tyre k1",
            dofs: vec!["body corner", "wheel"],
            frequencies_hz: quarter(rear_share, p.m2 / 2.0, p.k3),
            motions: quarter_motions([rear_share, p.m2 / 2.0], p.k3, p.k1, "x2"),
        },
        ReducedModel {
            id: "halfPitch",
            name: "half car, bounce and pitch",
            reduction: "body m3, I4; axles m1, m2; springs 2k2, 2k3; tyres 2k1 per axle",
            dofs: vec!["x1", "x2", "x3", "lambda"],
            frequencies_hz: frequencies(&pitch_masses, &pitch_springs)?,
            // Its coordinates are the full car's: each mode is the motion of its largest share.
            motions: shapes(&pitch_masses, &pitch_springs).map_or_else(Vec::new, |modes| {
                modes.iter().map(|phi| vec![["x1", "x2", "x3", "lambda"][largest(&energy_shares(&pitch_masses, phi))]]).collect()
            }),
        },
        ReducedModel {
            id: "halfRoll",
            name: "half car, bounce and roll",
            reduction: "body m3, I3; one wheel mass (m1 + m2)/2 per side; spring k2 + k3 and tyre 2k1 per side",
            dofs: vec!["x3", "gamma", "right wheel", "left wheel"],
            frequencies_hz: frequencies(&roll_masses, &roll_springs)?,
            // Body bounce, body roll, or the wheels: in phase they are the axles' bounce, in
            // opposition the axles' roll.
            motions: shapes(&roll_masses, &roll_springs).map_or_else(Vec::new, |modes| {
                modes
                    .iter()
                    .map(|phi| {
                        let e = energy_shares(&roll_masses, phi);
                        match largest(&[e[0], e[1], e[2] + e[3]]) {
                            0 => vec!["x3"],
                            1 => vec!["gamma"],
                            _ if phi[2] * phi[3] >= 0.0 => vec!["x1", "x2"],
                            _ => vec!["gamma1", "gamma2"],
                        }
                    })
                    .collect()
            }),
        },
    ])
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::assembly::System;
    use crate::analysis::modal::natural_modes;

    #[test]
    fn each_reduced_mode_names_the_motion_it_describes() {
        // The paper's car: a heavy body on soft springs over light axles on stiff tyres, so each
        // simpler model's slow modes move the body and its fast ones the wheels (the physics of a
        // quarter car: ms ≫ mu and ks ≪ kt), and a half car's wheels hop together or in opposition.
        let models = reduced_models(&Parameters::default()).unwrap();
        let by = |id: &str| models.iter().find(|m| m.id == id).unwrap().motions.clone();
        assert_eq!(by("quarterFront"), [vec!["x3"], vec!["x1"]]);
        assert_eq!(by("quarterRear"), [vec!["x3"], vec!["x2"]]);
        assert_eq!(by("halfPitch"), [vec!["x3"], vec!["lambda"], vec!["x1"], vec!["x2"]]);
        let roll = by("halfRoll");
        assert_eq!(roll.len(), 4);
        assert!(roll[..2].contains(&vec!["x3"]) && roll[..2].contains(&vec!["gamma"]), "{roll:?}");
        assert!(roll[2..].contains(&vec!["x1", "x2"]) && roll[2..].contains(&vec!["gamma1", "gamma2"]), "{roll:?}");
    }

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

    /// Front quarter car's masses of `p`: (body corner, wheel).
    fn front_quarter(p: &Parameters) -> (f64, f64) {
        (p.m3 * p.L2 / (p.L1 + p.L2) / 2.0, p.m1 / 2.0)
    }

    #[test]
    fn soft_quarter_car_mode_is_the_whole_corner_on_its_tyre() {
        // Dividing the characteristic equation ms·mu·ω⁴ − (ks·mu + (ks + kt)·ms)·ω² + ks·kt = 0 by
        // ks gives ω² = kt / (ms + mu + kt·ms/ks − ms·mu·ω²/ks): for ks ≫ kt the small root is
        // kt/(ms + mu) to relative order kt/ks + ω²·mu/ks (body and wheel bounce as one mass on the
        // tyre), here 1e-21 and 2e-8. The paper's car has ms = 1000·2.5/7 = 357.14 kg and
        // mu = 50 kg, so k1 = 1e-9 N/m gives 2.494e-7 Hz and k1 = 1e-3 N/m gives 2.494e-4 Hz.
        for (k1, k2, tolerance, approx) in [(1e-9, 1e12, 1e-12, 2.494e-7), (1e-3, 5e4, 1e-7, 2.494e-4), (1e-9, 5e4, 1e-12, 2.494e-7)] {
            let p = Parameters { k1, k2, ..Parameters::default() };
            let (ms, mu) = front_quarter(&p);
            let expected = (k1 / (ms + mu)).sqrt() / (2.0 * PI);
            let f = reduced_models(&p).unwrap()[0].frequencies_hz[0];
            assert!((f - expected).abs() <= tolerance * expected, "k1 = {k1}, k2 = {k2}: {f} Hz, expected {expected} Hz");
            assert!((f - approx).abs() < 1e-3 * approx, "{f} Hz");
        }
        // And the stiff mode: the wheel on the spring, the body standing still, ω² ≈ ks/mu.
        let p = Parameters { k1: 1e-9, k2: 1e12, ..Parameters::default() };
        let (ms, mu) = front_quarter(&p);
        let stiff = (p.k2 * (1.0 / ms + 1.0 / mu)).sqrt() / (2.0 * PI);
        let f = reduced_models(&p).unwrap()[0].frequencies_hz[1];
        assert!((f - stiff).abs() < 1e-12 * stiff, "{f} Hz against {stiff} Hz");
    }

    #[test]
    fn soft_half_car_modes_are_the_rigid_car_on_its_tyres() {
        // With k2 = k3 = 1e12 N/m the body and axles move as one rigid car on tyres of 1e-9 N/m,
        // to relative order k1/k2 = 1e-21. Bounce–pitch: x1 = x3 + L1·λ, x2 = x3 − L2·λ, two tyres
        // of 2k1 per axle, so in (x3, λ) K = 2k1·[[2, L1 − L2], [L1 − L2, L1² + L2²]] and
        // M = [[m1 + m2 + m3, m1·L1 − m2·L2], [m1·L1 − m2·L2, I4 + m1·L1² + m2·L2²]], whose
        // det(K − ω²M) = 0 is a quadratic in ω². Bounce–roll: each wheel moves with its side of
        // the body (x3 ∓ B·γ) on 2k1, so bounce ω² = 4k1/(m1 + m2 + m3) and roll
        // ω² = 4k1·B²/(I3 + (m1 + m2)·B²).
        let p = Parameters { k1: 1e-9, k2: 1e12, k3: 1e12, ..Parameters::default() };
        let models = reduced_models(&p).unwrap();
        let (mxx, mxl, mll) = (p.m1 + p.m2 + p.m3, p.m1 * p.L1 - p.m2 * p.L2, p.I4 + p.m1 * p.L1 * p.L1 + p.m2 * p.L2 * p.L2);
        let (kxx, kxl, kll) = (4.0 * p.k1, 2.0 * p.k1 * (p.L1 - p.L2), 2.0 * p.k1 * (p.L1 * p.L1 + p.L2 * p.L2));
        let (a, bb, c) = (mxx * mll - mxl * mxl, -(kxx * mll + kll * mxx - 2.0 * kxl * mxl), kxx * kll - kxl * kxl);
        let disc = (bb * bb - 4.0 * a * c).sqrt();
        let pitch = [(-bb - disc) / (2.0 * a), (-bb + disc) / (2.0 * a)];
        let mass = mxx;
        let mut roll = [4.0 * p.k1 / mass, 4.0 * p.k1 * p.B * p.B / (p.I3 + (p.m1 + p.m2) * p.B * p.B)];
        roll.sort_by(f64::total_cmp);
        for (model, expected) in [(&models[2], pitch), (&models[3], roll)] {
            for (f, w2) in model.frequencies_hz.iter().zip(expected) {
                let expected = w2.sqrt() / (2.0 * PI);
                assert!((f - expected).abs() < 1e-9 * expected, "{}: {f} Hz, expected {expected} Hz", model.id);
            }
        }
    }

    /// A reduced model written out: masses, springs (k, deflection row) and |det D|.
    type Network = (Vec<f64>, Vec<(f64, Vec<f64>)>, f64);

    /// Masses, springs and |det D| of the four reduced models of `p`, written out from their
    /// definitions (the deflection matrices' determinants by hand: 1, 1, L1 + L2 and 2B).
    fn networks(p: &Parameters) -> Vec<Network> {
        let wheelbase = p.L1 + p.L2;
        let wheel = (p.m1 + p.m2) / 2.0;
        vec![
            (vec![p.m3 * p.L2 / wheelbase / 2.0, p.m1 / 2.0], vec![(p.k2, vec![1.0, -1.0]), (p.k1, vec![0.0, 1.0])], 1.0),
            (vec![p.m3 * p.L1 / wheelbase / 2.0, p.m2 / 2.0], vec![(p.k3, vec![1.0, -1.0]), (p.k1, vec![0.0, 1.0])], 1.0),
            (
                vec![p.m1, p.m2, p.m3, p.I4],
                vec![(2.0 * p.k1, vec![1.0, 0.0, 0.0, 0.0]), (2.0 * p.k1, vec![0.0, 1.0, 0.0, 0.0]), (2.0 * p.k2, vec![-1.0, 0.0, 1.0, p.L1]), (2.0 * p.k3, vec![0.0, -1.0, 1.0, -p.L2])],
                wheelbase,
            ),
            (
                vec![p.m3, p.I3, wheel, wheel],
                vec![(p.k2 + p.k3, vec![1.0, -p.B, -1.0, 0.0]), (p.k2 + p.k3, vec![1.0, p.B, 0.0, -1.0]), (2.0 * p.k1, vec![0.0, 0.0, 1.0, 0.0]), (2.0 * p.k1, vec![0.0, 0.0, 0.0, 1.0])],
                2.0 * p.B,
            ),
        ]
    }

    /// A parameter value from the extremes of the accepted range or anywhere between (log-uniform).
    fn extreme() -> impl proptest::strategy::Strategy<Value = f64> {
        use proptest::prelude::*;
        prop_oneof![
            prop::sample::select(vec![1e-9, 1e-3, 1.0, 1e3, 1e12]),
            (-9.0..12.0f64).prop_map(|e| 10f64.powf(e)),
        ]
    }

    proptest::proptest! {
        #![proptest_config(proptest::prelude::ProptestConfig { cases: 2000, .. proptest::prelude::ProptestConfig::default() })]

        #[test]
        fn every_accepted_car_has_positive_finite_frequencies_that_keep_det_and_traces(
            masses in proptest::collection::vec(extreme(), 6),
            springs in proptest::collection::vec(extreme(), 3),
            lengths in proptest::collection::vec(extreme(), 3),
        ) {
            let p = Parameters {
                m1: masses[0], m2: masses[1], m3: masses[2], I3: masses[3], I4: masses[4], I1: masses[5],
                k1: springs[0], k2: springs[1], k3: springs[2],
                L1: lengths[0], L2: lengths[1], B: lengths[2],
                ..Parameters::default()
            };
            let models = reduced_models(&p).unwrap();
            for (model, (m, k, det_d)) in models.iter().zip(networks(&p)) {
                let w2: Vec<f64> = model.frequencies_hz.iter().map(|f| (2.0 * PI * f).powi(2)).collect();
                proptest::prop_assert!(w2.iter().all(|v| v.is_finite() && *v > 0.0), "{}: {:?} Hz for {:?}", model.id, model.frequencies_hz, p);
                proptest::prop_assert!(w2.windows(2).all(|pair| pair[0] <= pair[1]), "{}: not ascending {:?}", model.id, model.frequencies_hz);
                // det(K)/det(M) = Π k · det(D)² / Π m is the product of the ω², here to 1e-6 relative
                // (100 000 such cars: at worst 6e-8 for the pitch half car, 6e-14 for the others).
                let log_det = k.iter().map(|(k, _)| k.ln()).sum::<f64>() + 2.0 * det_d.ln() - m.iter().map(|m| m.ln()).sum::<f64>();
                let log_product: f64 = w2.iter().map(|v| v.ln()).sum();
                proptest::prop_assert!((log_product - log_det).abs() < 1e-6, "{}: Σ ln ω² = {log_product}, ln det(K)/det(M) = {log_det} for {:?}", model.id, p);
                // trace(M⁻¹K) = Σ k·Σⱼ dⱼ²/mⱼ is the sum of the ω², a sum of positive terms.
                let trace: f64 = k.iter().map(|(k, d)| k * d.iter().zip(&m).map(|(d, m)| d * d / m).sum::<f64>()).sum();
                proptest::prop_assert!((w2.iter().sum::<f64>() - trace).abs() < 1e-9 * trace, "{}: Σ ω² = {}, trace {trace}", model.id, w2.iter().sum::<f64>());
            }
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
