//! Ride on a random road in the frequency domain (Wong, *Theory of Ground Vehicles*, ch. 7;
//! Mitschke & Wallentowitz): a linear car driven by a stationary random road answers with the
//! response PSD S_o(f) = Σ_tracks |H_o,front(f) + H_o,rear(f)·e^{−iωτ}|²·G(f), where H is the
//! steady-state transfer from a wheel's road height to the output, τ = (L1 + L2)/V the time the
//! rear wheel of a track needs to reach the front wheel's road, and G(f) = Gd(f/V)/V the temporal
//! road PSD of ISO 8608's spatial Gd(n). The RMS of an output is the square root of the integral
//! of its PSD over a frequency band: exact for the linear model, with no random-seed noise.

use crate::analysis::control::{Control, Feedback, Kinematics};
use crate::analysis::frf::{MAX_FREQUENCIES, MAX_FREQUENCY_HZ};
use crate::error::ModelError;
use crate::inputs::road::N0;
use crate::analysis::statics::static_tyre_loads;
use crate::weighting::comfort_band;
use crate::weighting::Weighting;
use crate::model::assembly::System;
use crate::model::params::Parameters;
use crate::model::{points, MAX_DOF, DOF_NAMES, INPUTS};
use nalgebra::Complex;
use std::f64::consts::PI;

type C64 = Complex<f64>;

/// Index of the body bounce x3 (the ride measures' body acceleration is ẍ3 at G3).
const BODY_BOUNCE: usize = 2;
/// The two wheel tracks as (front wheel, rear wheel): y1 front right and y3 rear right run on
/// the right track, y2 front left and y4 rear left on the left one.
const TRACKS: [(usize, usize); 2] = [(0, 2), (1, 3)];

/// The outputs whose PSD and RMS are computed, in this order: the coordinates (MAX_DOF slots,
/// the car's first n used), the body acceleration ẍ3, its ISO 2631-1 Wk-weighted value, the
/// seat's acceleration ẍs and its weighted value (zero without a seat), the suspension travel at
/// each corner (body corner minus axle end, m), the dynamic tyre load at each wheel (N) and, for
/// a controlled car, each actuator's force (N) and their power (the cross-spectrum of force and
/// extension rate, whose integral is the mean power, W).
pub const OUTPUTS: usize = ACTUATOR_POWER + 1;
/// Output index of the body acceleration.
pub const BODY_ACCELERATION: usize = MAX_DOF;
/// Output index of the Wk-weighted body acceleration.
pub const WEIGHTED_BODY_ACCELERATION: usize = MAX_DOF + 1;
/// Output index of the seat's acceleration (with the seat only).
pub const SEAT_ACCELERATION: usize = MAX_DOF + 2;
/// Output index of the Wk-weighted seat acceleration, where ISO 2631-1 assesses a seated rider.
pub const WEIGHTED_SEAT_ACCELERATION: usize = MAX_DOF + 3;
/// Output index of the suspension travel at wheel r: `SUSPENSION_TRAVEL + r`.
pub const SUSPENSION_TRAVEL: usize = MAX_DOF + 4;
/// Output index of the dynamic tyre load at wheel r: `TYRE_LOAD + r`.
pub const TYRE_LOAD: usize = MAX_DOF + 4 + INPUTS;
/// Output index of actuator a's force: `ACTUATOR_FORCE + a`.
pub const ACTUATOR_FORCE: usize = MAX_DOF + 4 + 2 * INPUTS;
/// Output index of the actuators' power Σ F_a·ṡ_a (its "PSD" a cross-spectral density, W/Hz).
pub const ACTUATOR_POWER: usize = ACTUATOR_FORCE + INPUTS;
/// Index of the seat's bounce xs among the coordinates.
const SEAT_BOUNCE: usize = crate::model::PAPER_DOF;

/// Whether output `k` exists for a car with `n` coordinates: its coordinates, the seat's
/// accelerations only with the seat, the actuators' only on a controlled car.
pub fn output_present(k: usize, n: usize, controlled: bool) -> bool {
    match k {
        _ if k < MAX_DOF => k < n,
        SEAT_ACCELERATION | WEIGHTED_SEAT_ACCELERATION => n > SEAT_BOUNCE,
        _ if k >= ACTUATOR_FORCE => controlled,
        _ => true,
    }
}

/// The output whose weighted RMS the comfort band reads: the seat's when there is one (ISO
/// 2631-1 assesses a seated rider at the seat), else the body's at G3.
pub fn comfort_output(system: &System) -> usize {
    if system.n() > SEAT_BOUNCE {
        WEIGHTED_SEAT_ACCELERATION
    } else {
        WEIGHTED_BODY_ACCELERATION
    }
}

/// The output names used by the JS API, in output order.
pub fn output_names() -> [&'static str; OUTPUTS] {
    let mut names = [""; OUTPUTS];
    names[..MAX_DOF].copy_from_slice(&DOF_NAMES);
    names[BODY_ACCELERATION] = "bodyAcceleration";
    names[WEIGHTED_BODY_ACCELERATION] = "weightedBodyAcceleration";
    names[SEAT_ACCELERATION] = "seatAcceleration";
    names[WEIGHTED_SEAT_ACCELERATION] = "weightedSeatAcceleration";
    for r in 0..INPUTS {
        names[SUSPENSION_TRAVEL + r] = ["suspensionTravel.y1", "suspensionTravel.y2", "suspensionTravel.y3", "suspensionTravel.y4"][r];
        names[TYRE_LOAD + r] = ["tyreLoad.y1", "tyreLoad.y2", "tyreLoad.y3", "tyreLoad.y4"][r];
        names[ACTUATOR_FORCE + r] = ["actuatorForce.F1", "actuatorForce.F2", "actuatorForce.F3", "actuatorForce.F4"][r];
    }
    names[ACTUATOR_POWER] = "actuatorPower";
    names
}

pub use crate::inputs::road::{Coherence, TrackModel};

/// A stationary random road driven at a constant speed.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RoadSpectrum {
    /// Gd(n0), m³ (ISO 8608, n0 = 0.1 cycles/m).
    pub gd0: f64,
    /// Waviness w of Gd(n) = Gd(n0)·(n/n0)^−w.
    pub waviness: f64,
    /// Speed V, m/s.
    pub speed: f64,
    /// Left–right relation.
    pub tracks: TrackModel,
}

impl RoadSpectrum {
    /// The one-sided temporal road PSD G(f) = Gd(f/V)/V, m²/Hz.
    pub fn temporal_psd(&self, f: f64) -> f64 {
        let n = f / (self.speed * N0);
        // ISO 8608's waviness 2 without a call to powf (the integrand's hottest term).
        let shape = if self.waviness == 2.0 { 1.0 / (n * n) } else { n.powf(-self.waviness) };
        self.gd0 * shape / self.speed
    }

    /// Checks the road's numbers, naming the field.
    pub fn validate(&self) -> Result<(), ModelError> {
        if !(self.gd0.is_finite() && self.gd0 > 0.0 && self.gd0 <= 1.0) {
            return Err(ModelError::option("gd0", self.gd0, "a road roughness Gd(n0) > 0 and ≤ 1 m³ (ISO 8608 class A is 1.6e-5, H 0.262)").with_range(f64::MIN_POSITIVE, 1.0, "m³"));
        }
        if !(self.waviness.is_finite() && self.waviness >= 0.5 && self.waviness <= 4.0) {
            return Err(ModelError::option("waviness", self.waviness, "a waviness from 0.5 to 4 (ISO 8608 uses 2)").with_range(0.5, 4.0, ""));
        }
        if !(self.speed.is_finite() && self.speed > 0.0 && self.speed <= 200.0) {
            return Err(ModelError::option("speedMps", self.speed, "a speed > 0 and ≤ 200 m/s").with_range(f64::MIN_POSITIVE, 200.0, "m/s"));
        }
        if let TrackModel::Coherent(c) = &self.tracks {
            c.validate("coherence")?;
        }
        Ok(())
    }
}

/// Gd(n0) of an ISO 8608 class letter A..H (geometric mean of the class), m³.
pub fn class_roughness(class: &str) -> Result<f64, ModelError> {
    let mut chars = class.chars();
    match (chars.next(), chars.next()) {
        (Some(letter), None) if "ABCDEFGH".contains(letter.to_ascii_uppercase()) => crate::inputs::road::class_gd0(letter),
        _ => Err(ModelError::option("roadClass", crate::error::quoted(&class.chars().take(40).collect::<String>()), "one of the ISO 8608 classes \"A\" … \"H\"")),
    }
}

/// The frequency band of the RMS integrals, Hz.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Band {
    /// Lower limit, Hz.
    pub low: f64,
    /// Upper limit, Hz.
    pub high: f64,
}

impl Default for Band {
    /// 0.5–50 Hz: ISO 2631-1's range for health and comfort starts at 0.5 Hz, and the car's
    /// fastest mode (≈ 19 Hz) lies well inside.
    fn default() -> Self {
        Band { low: 0.5, high: 50.0 }
    }
}

impl Band {
    /// Checks the band, naming the field.
    pub fn validate(&self) -> Result<(), ModelError> {
        if !(self.low.is_finite() && self.low >= 0.01 && self.low < self.high && self.high <= 1000.0) {
            return Err(ModelError::option(
                "bandHz",
                format!("[{}, {}]", crate::numfmt::number(self.low), crate::numfmt::number(self.high)),
                "[low, high] with 0.01 ≤ low < high ≤ 1000 Hz",
            ));
        }
        Ok(())
    }
}

/// The fixed linear maps from the coordinates to the outputs of one car.
struct Outputs {
    system: System,
    /// Body corner and axle end rows of each wheel (coefficients of the coordinates).
    corner: [[f64; MAX_DOF]; INPUTS],
    axle: [[f64; MAX_DOF]; INPUTS],
}

impl Outputs {
    fn new(system: System) -> Outputs {
        let corner = std::array::from_fn(|r| system.point_row(points::body_corner(r)));
        let axle = std::array::from_fn(|r| system.point_row(points::axle_end(r)));
        Outputs { system, corner, axle }
    }

    /// The complex response of every coordinate to R road inputs u (one column each: the
    /// phasors of the four wheels' heights) at ω; `false` where the dynamic stiffness is
    /// singular (an undamped resonance).
    fn coordinate_response<const R: usize>(&self, omega: f64, u: &[[C64; INPUTS]; R], q: &mut [[C64; R]; MAX_DOF]) -> bool {
        let s = &self.system;
        let w2 = omega * omega;
        for idx in &s.groups {
            let n = idx.len();
            let mut a = [C64::new(0.0, 0.0); MAX_DOF * MAX_DOF];
            let mut b = [[C64::new(0.0, 0.0); R]; MAX_DOF];
            for (r, &i) in idx.iter().enumerate() {
                for (c, &j) in idx.iter().enumerate() {
                    a[r * n + c] = C64::new(s.loop_stiffness[(i, j)] - w2 * s.mass[(i, j)], omega * s.loop_damping[(i, j)]);
                }
                for k in 0..INPUTS {
                    let force = C64::new(s.input_stiffness[(i, k)], omega * s.input_damping[(i, k)]);
                    for (bj, uj) in b[r].iter_mut().zip(u) {
                        *bj += force * uj[k];
                    }
                }
            }
            if !crate::linalg::solve_columns(&mut a[..n * n], &mut b[..n], n) {
                return false;
            }
            for (r, &i) in idx.iter().enumerate() {
                q[i] = b[r];
            }
        }
        true
    }

    /// The complex value of every output for one road input column u with coordinates q; the
    /// Wk-weighted outputs carry the unweighted acceleration (the weighting enters as |W|²), and
    /// the actuators' power slot nothing (its density is a cross-spectrum, `power_density`).
    fn phasors(&self, omega: f64, u: &[C64; INPUTS], q: &[C64; MAX_DOF]) -> [C64; OUTPUTS] {
        let mut o = [C64::new(0.0, 0.0); OUTPUTS];
        o[..MAX_DOF].copy_from_slice(q);
        let acceleration = q[BODY_BOUNCE] * (-omega * omega);
        o[BODY_ACCELERATION] = acceleration;
        o[WEIGHTED_BODY_ACCELERATION] = acceleration;
        let seat = q[SEAT_BOUNCE] * (-omega * omega);
        o[SEAT_ACCELERATION] = seat;
        o[WEIGHTED_SEAT_ACCELERATION] = seat;
        let p = &self.system.params;
        let tyre = C64::new(p.k1, omega * p.c1);
        for wheel in 0..INPUTS {
            let mut corner = C64::new(0.0, 0.0);
            let mut axle = C64::new(0.0, 0.0);
            for i in 0..MAX_DOF {
                corner += q[i] * self.corner[wheel][i];
                axle += q[i] * self.axle[wheel][i];
            }
            o[SUSPENSION_TRAVEL + wheel] = corner - axle;
            // Dynamic tyre force, compression positive: k1(y − u) + c1(ẏ − u̇).
            o[TYRE_LOAD + wheel] = tyre * (u[wheel] - axle);
        }
        if let Some(feedback) = &self.system.feedback {
            // F = −(Gq + iωGv)·q.
            for a in 0..INPUTS {
                o[ACTUATOR_FORCE + a] = (0..MAX_DOF).map(|i| -C64::new(feedback.gain_q[a][i], omega * feedback.gain_v[a][i]) * q[i]).sum();
            }
        }
        o
    }

    /// Σ_a Re(F_a·conj(iω·s_a)) of the forces of `forces` and the travels (the actuators'
    /// extensions) of `travels`: the actuators' power density for one pair of input columns.
    fn power_density(omega: f64, forces: &[C64; OUTPUTS], travels: &[C64; OUTPUTS]) -> f64 {
        (0..INPUTS).map(|a| (forces[ACTUATOR_FORCE + a] * (travels[SUSPENSION_TRAVEL + a] * C64::new(0.0, omega)).conj()).re).sum()
    }

    /// Adds |o|²·g of every output of one road input column to `out` (for the actuators' power,
    /// its density Re(F·conj(ṡ))·g).
    fn add_outputs(&self, omega: f64, weight_squared: f64, g: f64, u: &[C64; INPUTS], q: &[C64; MAX_DOF], out: &mut [f64; OUTPUTS]) {
        let o = self.phasors(omega, u, q);
        for (k, v) in o.iter().enumerate() {
            out[k] += if is_weighted(k) { g * weight_squared * v.norm_sqr() } else { g * v.norm_sqr() };
        }
        if self.system.feedback.is_some() {
            out[ACTUATOR_POWER] += g * Self::power_density(omega, &o, &o);
        }
    }

    /// Adds the cross term 2·g·Re(o_a·conj(o_b)) of two road input columns whose inputs have the
    /// real cross-spectrum g (coherent tracks) to `out` (for the power, g·(P_ab + P_ba)).
    #[allow(clippy::too_many_arguments)]
    fn add_cross(&self, omega: f64, weight_squared: f64, g: f64, ua: &[C64; INPUTS], qa: &[C64; MAX_DOF], ub: &[C64; INPUTS], qb: &[C64; MAX_DOF], out: &mut [f64; OUTPUTS]) {
        let (a, b) = (self.phasors(omega, ua, qa), self.phasors(omega, ub, qb));
        for k in 0..OUTPUTS {
            let cross = 2.0 * g * (a[k] * b[k].conj()).re;
            out[k] += if is_weighted(k) { weight_squared * cross } else { cross };
        }
        if self.system.feedback.is_some() {
            out[ACTUATOR_POWER] += g * (Self::power_density(omega, &a, &b) + Self::power_density(omega, &b, &a));
        }
    }

    /// The one-sided PSD of every output at f (Hz) on a road; +∞ at an undamped resonance.
    /// Each track is one input column: its front wheel's road and the same road τ later at its
    /// rear wheel, e^{−iωτ}; independent tracks add their PSDs, identical ones add their inputs,
    /// and coherent ones add to the independent tracks' PSDs the cross term of their
    /// cross-spectrum γ·G, 2γG·Re(o_right·conj(o_left)) (γ = 1 is computed as identical tracks).
    fn psd(&self, road: &RoadSpectrum, f: f64, out: &mut [f64; OUTPUTS]) {
        let omega = 2.0 * PI * f;
        let tau = (self.system.params.L1 + self.system.params.L2) / road.speed;
        let lag = C64::from_polar(1.0, -omega * tau);
        let mut columns = [[C64::new(0.0, 0.0); INPUTS]; 2];
        for (column, &(front, rear)) in columns.iter_mut().zip(&TRACKS) {
            column[front] = C64::new(1.0, 0.0);
            column[rear] = lag;
        }
        let g = road.temporal_psd(f);
        let weight_squared = Weighting::Wk.gain_squared(f);
        out.fill(0.0);
        let gamma = match road.tracks {
            TrackModel::Independent => 0.0,
            TrackModel::Identical => 1.0,
            TrackModel::Coherent(c) => c.at(f / road.speed, 2.0 * self.system.params.B),
        };
        let solved = if road.tracks == TrackModel::Identical || gamma >= 1.0 {
            let both = [std::array::from_fn(|k| columns[0][k] + columns[1][k])];
            let mut q = [[C64::new(0.0, 0.0); 1]; MAX_DOF];
            let ok = self.coordinate_response(omega, &both, &mut q);
            self.add_outputs(omega, weight_squared, g, &both[0], &q.map(|row| row[0]), out);
            ok
        } else {
            let mut q = [[C64::new(0.0, 0.0); 2]; MAX_DOF];
            let ok = self.coordinate_response(omega, &columns, &mut q);
            let (right, left) = (q.map(|row| row[0]), q.map(|row| row[1]));
            self.add_outputs(omega, weight_squared, g, &columns[0], &right, out);
            self.add_outputs(omega, weight_squared, g, &columns[1], &left, out);
            if gamma > 0.0 {
                self.add_cross(omega, weight_squared, gamma * g, &columns[0], &right, &columns[1], &left, out);
            }
            ok
        };
        if !solved {
            out.fill(f64::INFINITY);
        }
    }
}

/// Whether output `k` is Wk-weighted.
fn is_weighted(k: usize) -> bool {
    k == WEIGHTED_BODY_ACCELERATION || k == WEIGHTED_SEAT_ACCELERATION
}

/// Gauss–Kronrod 7–15 nodes on [−1, 1] (the positive half and the centre) and weights.
const KRONROD_NODES: [f64; 8] = [
    0.991_455_371_120_812_6, 0.949_107_912_342_758_5, 0.864_864_423_359_769_1, 0.741_531_185_599_394_4,
    0.586_087_235_467_691_1, 0.405_845_151_377_397_2, 0.207_784_955_007_898_5, 0.0,
];
const KRONROD_WEIGHTS: [f64; 8] = [
    0.022_935_322_010_529_22, 0.063_092_092_629_978_55, 0.104_790_010_322_250_2, 0.140_653_259_715_525_9,
    0.169_004_726_639_267_9, 0.190_350_578_064_785_4, 0.204_432_940_075_298_9, 0.209_482_141_084_727_8,
];
/// Gauss weights of the 7-point rule, on Kronrod nodes 1, 3, 5 and the centre.
const GAUSS_WEIGHTS: [f64; 4] = [0.129_484_966_168_869_7, 0.279_705_391_489_276_7, 0.381_830_050_505_118_9, 0.417_959_183_673_469_4];

/// One panel of the adaptive quadrature in u = ln f: its ends, its Kronrod estimate of each
/// output's integral and the estimate's error (|Kronrod − Gauss|).
struct Panel {
    low: f64,
    high: f64,
    value: [f64; OUTPUTS],
    error: [f64; OUTPUTS],
}

/// The relative accuracy asked of every RMS² integral.
const RELATIVE_TOLERANCE: f64 = 1e-6;
/// Most panels, a guard against a pathological car: 15 PSD evaluations each.
const MAX_PANELS: usize = 400;

fn panel(outputs: &Outputs, road: &RoadSpectrum, low: f64, high: f64) -> Panel {
    let centre = 0.5 * (low + high);
    let half = 0.5 * (high - low);
    let mut value = [0.0; OUTPUTS];
    let mut gauss = [0.0; OUTPUTS];
    let mut s = [0.0; OUTPUTS];
    // ∫ S(f) df = ∫ S(e^u)·e^u du.
    let mut add = |u: f64, kronrod: f64, gauss_weight: f64| {
        let f = u.exp();
        outputs.psd(road, f, &mut s);
        for k in 0..OUTPUTS {
            let g = s[k] * f;
            value[k] += kronrod * g;
            gauss[k] += gauss_weight * g;
        }
    };
    for (j, (&x, &w)) in KRONROD_NODES.iter().zip(&KRONROD_WEIGHTS).enumerate() {
        let gauss_weight = if j % 2 == 1 { GAUSS_WEIGHTS[j / 2] } else { 0.0 };
        if x == 0.0 {
            add(centre, w, GAUSS_WEIGHTS[3]);
        } else {
            add(centre - half * x, w, gauss_weight);
            add(centre + half * x, w, gauss_weight);
        }
    }
    let mut error = [0.0; OUTPUTS];
    for k in 0..OUTPUTS {
        value[k] *= half;
        error[k] = (value[k] - gauss[k] * half).abs();
    }
    Panel { low, high, value, error }
}

/// ∫ S_o(f) df over the band for every output, adaptively in ln f: the band is first cut at the
/// car's natural frequencies (the PSD's peaks), then the panel with the largest relative error
/// is halved until every output meets the tolerance.
fn band_integrals(outputs: &Outputs, road: &RoadSpectrum, band: Band, peaks: &[f64], wanted: &[bool; OUTPUTS]) -> [f64; OUTPUTS] {
    let (u0, u1) = (band.low.ln(), band.high.ln());
    let mut cuts: Vec<f64> = (0..=4).map(|k| u0 + (u1 - u0) * k as f64 / 4.0).collect();
    cuts.extend(peaks.iter().filter(|&&f| f > band.low && f < band.high).map(|f| f.ln()));
    crate::linalg::sort_small(&mut cuts, &|u: &f64| *u);
    cuts.dedup_by(|a, b| (*a - *b).abs() < 1e-9);
    let mut panels: Vec<Panel> = cuts.windows(2).map(|w| panel(outputs, road, w[0], w[1])).collect();
    loop {
        let mut total = [0.0; OUTPUTS];
        let mut error = [0.0; OUTPUTS];
        for p in &panels {
            for k in 0..OUTPUTS {
                total[k] += p.value[k];
                error[k] += p.error[k];
            }
        }
        let converged = (0..OUTPUTS).all(|k| !wanted[k] || !(error[k] > RELATIVE_TOLERANCE * total[k].abs()) || !total[k].is_finite());
        if converged || panels.len() >= MAX_PANELS {
            return total;
        }
        // Halve the panel that contributes most to the worst output's relative error (the
        // actuators' power may be negative: its size is what counts).
        let worst = (0..OUTPUTS)
            .filter(|&k| wanted[k] && total[k] != 0.0 && total[k].is_finite())
            .fold((0, 0.0), |(wk, we), k| if error[k] / total[k].abs() > we { (k, error[k] / total[k].abs()) } else { (wk, we) })
            .0;
        let i = (0..panels.len()).fold(0, |best, i| if panels[i].error[worst] > panels[best].error[worst] { i } else { best });
        let p = panels.swap_remove(i);
        let mid = 0.5 * (p.low + p.high);
        panels.push(panel(outputs, road, p.low, mid));
        panels.push(panel(outputs, road, mid, p.high));
    }
}

/// The ride of one car on one road: PSDs on a grid, RMS over a band, loads and comfort.
#[derive(Debug, Clone, PartialEq)]
pub struct RideSpectrum {
    /// The grid of the PSDs, Hz.
    pub frequency_hz: Vec<f64>,
    /// The temporal road PSD G(f) of one track, m²/Hz.
    pub road_psd: Vec<f64>,
    /// `psd[output][k]`: one-sided PSD per Hz (m²/Hz, rad²/Hz, (m/s²)²/Hz, N²/Hz).
    pub psd: Vec<Vec<f64>>,
    /// RMS of every output over the band.
    pub rms: [f64; OUTPUTS],
    /// Static tyre load of each wheel, N.
    pub static_load: [f64; INPUTS],
    /// The Gaussian probability that a wheel's dynamic load exceeds its static load, i.e. that
    /// the tyre would leave the road: P(|F| > F_static) / 2 = ½·erfc(F_static / (σ_F·√2)).
    pub wheel_lift_probability: [f64; INPUTS],
    /// ISO 2631-1 annex C band of the weighted RMS acceleration at the seat, or at the body
    /// without one.
    pub comfort: String,
    /// The car's number of coordinates (the outputs beyond them are absent).
    pub coordinates: usize,
    /// Whether the car is controlled (the actuators' outputs are present).
    pub controlled: bool,
    /// The actuators' mean power, W (0 for a passive car).
    pub mean_actuator_power: f64,
    /// The band of the RMS integrals, Hz.
    pub band: Band,
    /// The temporal frequencies a generated ISO 8608 road (`inputs::road`) covers at this
    /// speed, Hz: for comparing a time-domain run with the spectrum over the same band.
    pub generated_road_band: Band,
}

/// The ride measures (RMS, loads, comfort) without PSDs: what speed sweeps and maps need.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RideRms {
    /// RMS of every output over the band.
    pub rms: [f64; OUTPUTS],
    /// Static tyre loads, N.
    pub static_load: [f64; INPUTS],
    /// Wheel-lift probabilities.
    pub wheel_lift_probability: [f64; INPUTS],
    /// The actuators' mean power, W: the integral of their power's cross-spectral density.
    pub mean_actuator_power: f64,
}

impl RideRms {
    /// The largest RMS dynamic tyre load over the wheels, as a fraction of the static load.
    pub fn tyre_load_ratio(&self) -> f64 {
        (0..INPUTS).map(|r| self.rms[TYRE_LOAD + r] / self.static_load[r]).fold(0.0, f64::max)
    }
    /// The largest RMS suspension travel over the corners, m.
    pub fn suspension_travel(&self) -> f64 {
        (0..INPUTS).map(|r| self.rms[SUSPENSION_TRAVEL + r]).fold(0.0, f64::max)
    }
    /// The largest RMS actuator force over the corners, N.
    pub fn actuator_force(&self) -> f64 {
        (0..INPUTS).map(|a| self.rms[ACTUATOR_FORCE + a]).fold(0.0, f64::max)
    }
}

/// ½·erfc(x/√2) = P(Z > x) for a standard normal Z: Numerical Recipes' Chebyshev fit of erfc
/// (fractional error below 1.2e-7 everywhere).
pub fn normal_tail(x: f64) -> f64 {
    let z = x.abs() / std::f64::consts::SQRT_2;
    let t = 1.0 / (1.0 + 0.5 * z);
    let poly = -z * z - 1.265_512_23
        + t * (1.000_023_68
            + t * (0.374_091_96 + t * (0.096_784_18 + t * (-0.186_288_06 + t * (0.278_868_07 + t * (-1.135_203_98 + t * (1.488_515_87 + t * (-0.822_152_23 + t * 0.170_872_77))))))));
    let erfc = t * poly.exp();
    if x >= 0.0 {
        0.5 * erfc
    } else {
        1.0 - 0.5 * erfc
    }
}

/// The ride measures of a car on a road over a band.
pub fn ride_rms(system: &System, road: &RoadSpectrum, band: Band) -> Result<RideRms, ModelError> {
    road.validate()?;
    band.validate()?;
    ride_rms_of(system, road, band, &[true; OUTPUTS], &natural_frequencies(system)?)
}

/// The outputs a design map reports: the weighted acceleration, suspension travel, tyre load and
/// the actuators' force and power.
fn map_outputs() -> [bool; OUTPUTS] {
    std::array::from_fn(|k| k == WEIGHTED_BODY_ACCELERATION || k >= SUSPENSION_TRAVEL)
}

/// The ride measures, integrated to the tolerance for the `wanted` outputs (the others are
/// computed on the same panels, to whatever accuracy those give).
/// The car's natural frequencies, Hz: the PSDs' peaks, where the quadrature cuts its panels.
fn natural_frequencies(system: &System) -> Result<Vec<f64>, ModelError> {
    Ok(crate::analysis::modal::natural_modes(system)?.iter().map(|m| m.frequency_hz).collect())
}

fn ride_rms_of(system: &System, road: &RoadSpectrum, band: Band, wanted: &[bool; OUTPUTS], peaks: &[f64]) -> Result<RideRms, ModelError> {
    road.validate()?;
    band.validate()?;
    let outputs = Outputs::new(system.clone());
    let squares = band_integrals(&outputs, road, band, peaks, wanted);
    let mean_actuator_power = squares[ACTUATOR_POWER];
    let mut rms = squares.map(|s| s.max(0.0).sqrt());
    // The power's integral is a mean, not a mean square: it has no RMS.
    rms[ACTUATOR_POWER] = 0.0;
    let static_load = static_tyre_loads(system);
    let wheel_lift_probability = std::array::from_fn(|r| {
        let sigma = rms[TYRE_LOAD + r];
        if sigma > 0.0 {
            normal_tail(static_load[r] / sigma)
        } else {
            0.0
        }
    });
    Ok(RideRms { rms, static_load, wheel_lift_probability, mean_actuator_power })
}

/// The default PSD grid: 400 log-spaced frequencies over the band.
pub fn default_grid(band: Band) -> Vec<f64> {
    let n = 400;
    (0..n).map(|k| band.low * (band.high / band.low).powf(k as f64 / (n - 1) as f64)).collect()
}

/// PSDs on a grid and the ride measures over a band.
pub fn ride_spectrum(system: &System, road: &RoadSpectrum, band: Band, frequencies_hz: &[f64]) -> Result<RideSpectrum, ModelError> {
    if frequencies_hz.len() > MAX_FREQUENCIES {
        return Err(ModelError::option("frequenciesHz", format!("{} values", frequencies_hz.len()), format!("at most {MAX_FREQUENCIES} values")));
    }
    for (i, &f) in frequencies_hz.iter().enumerate() {
        if !(f.is_finite() && f > 0.0 && f <= MAX_FREQUENCY_HZ) {
            return Err(ModelError::option(format!("frequenciesHz[{i}]"), f, format!("a frequency > 0 and ≤ {} Hz", crate::numfmt::number(MAX_FREQUENCY_HZ))).with_range(f64::MIN_POSITIVE, MAX_FREQUENCY_HZ, "Hz"));
        }
    }
    let measures = ride_rms(system, road, band)?;
    let outputs = Outputs::new(system.clone());
    let mut psd = vec![vec![0.0; frequencies_hz.len()]; OUTPUTS];
    let mut s = [0.0; OUTPUTS];
    for (k, &f) in frequencies_hz.iter().enumerate() {
        outputs.psd(road, f, &mut s);
        for (series, v) in psd.iter_mut().zip(s) {
            series[k] = v;
        }
    }
    Ok(RideSpectrum {
        frequency_hz: frequencies_hz.to_vec(),
        road_psd: frequencies_hz.iter().map(|&f| road.temporal_psd(f)).collect(),
        psd,
        rms: measures.rms,
        static_load: measures.static_load,
        wheel_lift_probability: measures.wheel_lift_probability,
        comfort: comfort_band(measures.rms[comfort_output(system)]),
        coordinates: system.n(),
        controlled: system.feedback.is_some(),
        mean_actuator_power: measures.mean_actuator_power,
        band,
        generated_road_band: Band { low: crate::inputs::road::BAND.0 * road.speed, high: crate::inputs::road::BAND.1 * road.speed },
    })
}

/// The one-sided PSD of one output (`BODY_ACCELERATION`, …) at each frequency (Hz) on a road,
/// without the RMS integrals: what a measured PSD is compared with. Linear in the road's Gd(n0),
/// so a road of gd0 = 1 m³ gives the PSD per unit roughness.
pub fn output_psd(system: &System, road: &RoadSpectrum, output: usize, frequencies_hz: &[f64]) -> Result<Vec<f64>, ModelError> {
    road.validate()?;
    let outputs = Outputs::new(system.clone());
    let mut s = [0.0; OUTPUTS];
    Ok(frequencies_hz
        .iter()
        .map(|&f| {
            outputs.psd(road, f, &mut s);
            s[output]
        })
        .collect())
}

/// Most speeds in one sweep, and most cells in one map.
pub const MAX_SPEEDS: usize = 1000;
/// Most cells of a design map.
pub const MAX_MAP_CELLS: usize = 10_000;

/// The ride measures against speed.
#[derive(Debug, Clone, PartialEq)]
pub struct RideSweep {
    /// The speeds, m/s.
    pub speed_mps: Vec<f64>,
    /// `rms[output][speed]`.
    pub rms: Vec<Vec<f64>>,
    /// `wheel_lift_probability[wheel][speed]`.
    pub wheel_lift_probability: Vec<Vec<f64>>,
    /// The largest RMS tyre load ÷ static load over the wheels, per speed.
    pub tyre_load_ratio: Vec<f64>,
    /// The largest RMS suspension travel over the corners, per speed, m.
    pub suspension_travel_max: Vec<f64>,
    /// The actuators' mean power per speed, W (zeros for a passive car).
    pub mean_actuator_power: Vec<f64>,
    /// The car's number of coordinates (the outputs beyond them are absent).
    pub coordinates: usize,
    /// Whether the car is controlled.
    pub controlled: bool,
}

/// The ride measures at each speed (the road's own `speed` is not used).
pub fn ride_vs_speed(system: &System, road: &RoadSpectrum, speeds_mps: &[f64], band: Band) -> Result<RideSweep, ModelError> {
    if speeds_mps.is_empty() || speeds_mps.len() > MAX_SPEEDS {
        return Err(ModelError::option("speedsMps", format!("{} values", speeds_mps.len()), format!("1 to {MAX_SPEEDS} speeds")));
    }
    let mut peaks: Option<Vec<f64>> = None;
    let mut sweep = RideSweep {
        speed_mps: speeds_mps.to_vec(),
        rms: vec![Vec::with_capacity(speeds_mps.len()); OUTPUTS],
        wheel_lift_probability: vec![Vec::with_capacity(speeds_mps.len()); INPUTS],
        tyre_load_ratio: Vec::with_capacity(speeds_mps.len()),
        suspension_travel_max: Vec::with_capacity(speeds_mps.len()),
        mean_actuator_power: Vec::with_capacity(speeds_mps.len()),
        coordinates: system.n(),
        controlled: system.feedback.is_some(),
    };
    for (i, &v) in speeds_mps.iter().enumerate() {
        let at = RoadSpectrum { speed: v, ..*road };
        at.validate().map_err(|e| match e.field() {
            Some("speedMps") => ModelError::option(format!("speedsMps[{i}]"), v, "a speed > 0 and ≤ 200 m/s").with_range(f64::MIN_POSITIVE, 200.0, "m/s"),
            _ => e,
        })?;
        band.validate()?;
        // The car is the same at every speed: its natural frequencies are found once.
        if peaks.is_none() {
            peaks = Some(natural_frequencies(system)?);
        }
        let m = ride_rms_of(system, &at, band, &[true; OUTPUTS], peaks.as_deref().unwrap_or_default())?;
        for (series, value) in sweep.rms.iter_mut().zip(m.rms) {
            series.push(value);
        }
        for (series, value) in sweep.wheel_lift_probability.iter_mut().zip(m.wheel_lift_probability) {
            series.push(value);
        }
        sweep.tyre_load_ratio.push(m.tyre_load_ratio());
        sweep.suspension_travel_max.push(m.suspension_travel());
        sweep.mean_actuator_power.push(m.mean_actuator_power);
    }
    Ok(sweep)
}

/// One axis of a design map: a parameter and its values.
#[derive(Debug, Clone, PartialEq)]
pub struct MapAxis {
    /// The parameter's name (`k2`, `c2`, …).
    pub name: String,
    /// Its values.
    pub values: Vec<f64>,
}

/// A design map over two parameters, row-major with y outer.
#[derive(Debug, Clone, PartialEq)]
pub struct RideMap {
    /// The axes, as asked for.
    pub x: MapAxis,
    /// The second axis (outer).
    pub y: MapAxis,
    /// Wk-weighted RMS body acceleration, m/s².
    pub weighted_body_acceleration: Vec<f64>,
    /// Largest RMS dynamic tyre load / static load over the wheels.
    pub tyre_load_ratio: Vec<f64>,
    /// Largest RMS suspension travel over the corners, m.
    pub suspension_travel: Vec<f64>,
    /// Largest wheel-lift probability over the wheels.
    pub wheel_lift_probability: Vec<f64>,
    /// Largest RMS actuator force over the corners, N (zeros for a passive car).
    pub actuator_force: Vec<f64>,
    /// The actuators' mean power, W.
    pub mean_actuator_power: Vec<f64>,
}

/// The ride measures over a grid of two parameters (y outer, x inner) under a controller; a cell
/// whose car is invalid is refused with the axis and value that make it so. Skyhook, groundhook
/// and the hybrid act on each cell's own car; an LQR gain is designed once, for the base car, and
/// applied to every cell (one controller on varied hardware, and a map at the speed of one design).
pub fn ride_map(base: &Parameters, road: &RoadSpectrum, x: &MapAxis, y: &MapAxis, band: Band, control: &Control) -> Result<RideMap, ModelError> {
    road.validate()?;
    band.validate()?;
    for (axis, field) in [(x, "x"), (y, "y")] {
        if base.get(&axis.name).is_none() {
            return Err(ModelError::option(format!("{field}.name"), crate::error::quoted(&axis.name.chars().take(40).collect::<String>()), "the name of a car parameter (k2, c2, …)"));
        }
        if axis.values.is_empty() {
            return Err(ModelError::option(format!("{field}.values"), "an empty list", "at least one value"));
        }
    }
    if x.name == y.name {
        return Err(ModelError::option("y.name", crate::error::quoted(&y.name), "a parameter other than x.name"));
    }
    let cells = x.values.len().saturating_mul(y.values.len());
    if cells > MAX_MAP_CELLS {
        return Err(ModelError::option("x.values", format!("{} × {} cells", x.values.len(), y.values.len()), format!("at most {MAX_MAP_CELLS} cells")));
    }
    let mut map = RideMap {
        x: x.clone(),
        y: y.clone(),
        weighted_body_acceleration: Vec::with_capacity(cells),
        tyre_load_ratio: Vec::with_capacity(cells),
        suspension_travel: Vec::with_capacity(cells),
        wheel_lift_probability: Vec::with_capacity(cells),
        actuator_force: Vec::with_capacity(cells),
        mean_actuator_power: Vec::with_capacity(cells),
    };
    let designed = match control {
        Control::Lqr(_) => control.feedback(&System::new(base)?)?,
        _ => None,
    };
    for (j, &vy) in y.values.iter().enumerate() {
        for (i, &vx) in x.values.iter().enumerate() {
            let cell = |axis: &'static str, k: usize| {
                move |e: ModelError| match e {
                    ModelError::InvalidParameter { field, value, expected, .. } => ModelError::option(format!("{axis}.values[{k}]"), value, format!("a valid {field}: {expected}")),
                    other => other,
                }
            };
            let p = base.with(&x.name, vx).map_err(cell("x", i))?.with(&y.name, vy).map_err(cell("y", j))?;
            let passive = System::new(&p)?;
            let system = match &designed {
                // The base car's gain on this cell's car, through this cell's actuator kinematics.
                Some(gain) => passive.with_feedback(Feedback { bu: Kinematics::of(&passive).bu, ..gain.clone() }),
                None => control.closed_loop(&passive)?,
            };
            let m = ride_rms_of(&system, road, band, &map_outputs(), &natural_frequencies(&system)?)?;
            map.weighted_body_acceleration.push(m.rms[WEIGHTED_BODY_ACCELERATION]);
            map.tyre_load_ratio.push(m.tyre_load_ratio());
            map.suspension_travel.push(m.suspension_travel());
            map.wheel_lift_probability.push(m.wheel_lift_probability.iter().fold(0.0f64, |a, &b| a.max(b)));
            map.actuator_force.push(m.actuator_force());
            map.mean_actuator_power.push(m.mean_actuator_power);
        }
    }
    Ok(map)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn paper() -> System {
        System::new(&Parameters::default()).unwrap()
    }

    fn road(class: &str, speed: f64, tracks: TrackModel) -> RoadSpectrum {
        RoadSpectrum { gd0: class_roughness(class).unwrap(), waviness: 2.0, speed, tracks }
    }

    #[test]
    fn a_rigid_seat_at_g3_feels_the_body_and_a_soft_one_isolates_it() {
        // Closed forms: a seat on a spring 10⁴ times the suspension's at G3 moves with x3, so its
        // RMS accelerations equal the body's; a seat whose own frequency (1 Hz) lies far below the
        // body's wheel-hop and pitch frequencies filters them, so its unweighted RMS is smaller.
        let rigid = System::new(&Parameters { ms: 80.0, ks: 1e9, cs: 0.0, ls: 0.0, bs: 0.0, ..Parameters::default() }).unwrap();
        let rd = road("C", 20.0, TrackModel::Independent);
        let r = ride_spectrum(&rigid, &rd, Band::default(), &[1.0, 2.0]).unwrap();
        for (seat, body) in [(SEAT_ACCELERATION, BODY_ACCELERATION), (WEIGHTED_SEAT_ACCELERATION, WEIGHTED_BODY_ACCELERATION)] {
            assert!((r.rms[seat] / r.rms[body] - 1.0).abs() < 1e-3, "{}: {} vs {}", output_names()[seat], r.rms[seat], r.rms[body]);
        }
        assert_eq!(r.comfort, comfort_band(r.rms[WEIGHTED_SEAT_ACCELERATION]), "the comfort band is the seat's");
        let k = 80.0 * (2.0 * PI * 1.0f64).powi(2);
        let soft = System::new(&Parameters { ms: 80.0, ks: k, cs: 0.3 * 2.0 * (k * 80.0).sqrt(), ls: 0.0, bs: 0.0, ..Parameters::default() }).unwrap();
        let s = ride_spectrum(&soft, &rd, Band::default(), &[1.0]).unwrap();
        assert!(s.rms[SEAT_ACCELERATION] < s.rms[BODY_ACCELERATION], "{} vs {}", s.rms[SEAT_ACCELERATION], s.rms[BODY_ACCELERATION]);
        // Without a seat those outputs are absent.
        assert!(!output_present(SEAT_ACCELERATION, 7, false) && output_present(SEAT_ACCELERATION, 8, false));
    }

    #[test]
    fn identical_tracks_excite_no_roll() {
        let r = ride_rms(&paper(), &road("C", 20.0, TrackModel::Identical), Band::default()).unwrap();
        for i in 4..MAX_DOF {
            assert_eq!(r.rms[i], 0.0, "{} moves on identical tracks", DOF_NAMES[i]);
        }
        assert!(r.rms[BODY_BOUNCE] > 0.0);
    }

    #[test]
    fn roughness_scales_every_rms_by_its_square_root() {
        // Linearity: RMS ∝ √Gd(n0); class D is 4× class C.
        let c = ride_rms(&paper(), &road("C", 25.0, TrackModel::Independent), Band::default()).unwrap();
        let d = ride_rms(&paper(), &road("D", 25.0, TrackModel::Independent), Band::default()).unwrap();
        for k in (0..OUTPUTS).filter(|&k| output_present(k, 7, false)) {
            assert!((d.rms[k] / c.rms[k] - 2.0).abs() < 1e-9, "{}: {}", output_names()[k], d.rms[k] / c.rms[k]);
        }
    }

    #[test]
    fn adaptive_integral_matches_a_dense_trapezoid() {
        let sys = paper();
        let rd = road("B", 15.0, TrackModel::Independent);
        let band = Band { low: 0.5, high: 40.0 };
        let fast = ride_rms(&sys, &rd, band).unwrap();
        // Independent check of the adaptive integral: a plain trapezoid on 400 000 log-spaced points.
        let outputs = Outputs::new(sys.clone());
        let n = 400_000;
        let (u0, u1) = (band.low.ln(), band.high.ln());
        let mut sum = [0.0; OUTPUTS];
        let mut s = [0.0; OUTPUTS];
        for k in 0..=n {
            let u = u0 + (u1 - u0) * k as f64 / n as f64;
            let f = u.exp();
            outputs.psd(&rd, f, &mut s);
            let w = if k == 0 || k == n { 0.5 } else { 1.0 } * (u1 - u0) / n as f64;
            for o in 0..OUTPUTS {
                sum[o] += w * s[o] * f;
            }
        }
        for o in (0..OUTPUTS).filter(|&o| output_present(o, 7, false)) {
            let reference = sum[o].sqrt();
            assert!((fast.rms[o] / reference - 1.0).abs() < 1e-6, "{}: {} vs {}", output_names()[o], fast.rms[o], reference);
        }
    }

    #[test]
    fn rms_equals_the_independent_numpy_reference() {
        // tests/reference/ride_spectrum.py: the matrices from the energies, a dense 7×7 solve and
        // SciPy's quad, for 3 cars × 2 road classes × 3 speeds, every output.
        let text = include_str!("../../tests/reference/ride_spectrum.txt");
        let mut cars = std::collections::HashMap::new();
        let mut checked = 0;
        let mut worst = 0.0f64;
        for line in text.lines().filter(|l| !l.starts_with('#')) {
            let words: Vec<&str> = line.split_whitespace().collect();
            match words[0] {
                "car" => {
                    let p = words[2..].iter().fold(Parameters::default(), |p, change| {
                        let (name, value) = change.split_once('=').unwrap();
                        p.with(name, value.parse().unwrap()).unwrap()
                    });
                    cars.insert(words[1].to_string(), System::new(&p).unwrap());
                }
                "rms" => {
                    let system = &cars[words[1]];
                    let rd = RoadSpectrum { gd0: class_roughness(words[2]).unwrap(), waviness: 2.0, speed: words[3].parse().unwrap(), tracks: TrackModel::Independent };
                    let k = output_names().iter().position(|&n| n == words[4]).unwrap();
                    let expected: f64 = words[5].parse().unwrap();
                    let got = ride_rms(system, &rd, Band::default()).unwrap().rms[k];
                    let error = (got / expected - 1.0).abs();
                    worst = worst.max(error);
                    assert!(error <= 1e-6, "{line}: got {got}");
                    checked += 1;
                }
                other => panic!("unknown line kind {other}"),
            }
        }
        assert_eq!(checked, 3 * 2 * 3 * (0..OUTPUTS).filter(|&k| output_present(k, 7, false)).count());
        eprintln!("worst relative difference from the NumPy reference: {worst:e}");
    }

    #[test]
    fn coherent_tracks_equal_the_independent_numpy_reference() {
        // tests/reference/road_profile.py: the matrices from the kinematics, a dense complex solve,
        // the tracks' spectral matrix G·[[1, γ], [γ, 1]] with Chrono's γ and the rear wheels'
        // delay, SciPy's quad; 2 cars × 3 speeds × 4 coherence models, every output.
        let text = include_str!("../../tests/reference/road_profile.txt");
        let cars: std::collections::HashMap<&str, Parameters> = [("paper", Parameters::default()), ("soft", Parameters { k2: 25000.0, k3: 25000.0, c2: 1500.0, c3: 1500.0, ..Parameters::default() })].into_iter().collect();
        let mut cache: std::collections::HashMap<String, RideRms> = std::collections::HashMap::new();
        let (mut checked, mut worst) = (0, 0.0f64);
        for line in text.lines().filter(|l| l.starts_with("coherent_rms ")) {
            let w: Vec<&str> = line.split_whitespace().collect();
            let [speed, omega_p, p, a, exponent]: [f64; 5] = [w[3], w[5], w[6], w[7], w[8]].map(|v| v.parse().unwrap());
            let key = w[1..9].join(" ");
            let rms = cache.entry(key).or_insert_with(|| {
                let rd = RoadSpectrum { tracks: TrackModel::Coherent(Coherence { omega_p, p, a, w: exponent }), ..road(w[2], speed, TrackModel::Independent) };
                ride_rms(&System::new(&cars[w[1]]).unwrap(), &rd, Band::default()).unwrap()
            });
            let k = output_names().iter().position(|&n| n == w[9]).unwrap();
            let expected: f64 = w[10].parse().unwrap();
            let error = (rms.rms[k] / expected - 1.0).abs();
            worst = worst.max(error);
            assert!(error <= 1e-6, "{line}: got {}", rms.rms[k]);
            checked += 1;
        }
        assert_eq!(checked, 2 * 3 * 4 * 17);
        eprintln!("coherent tracks: worst relative difference from the NumPy reference {worst:e}");
    }

    #[test]
    fn coherence_at_its_limits_gives_independent_and_identical_tracks_to_the_bit() {
        // p = 0: γ = 1 at every frequency, computed as identical tracks; Ω_p = 1e-100: γ below
        // 1e-190, whose cross term cannot move a bit of the independent tracks' sum.
        let sys = paper();
        let grid = default_grid(Band::default());
        let limit = |tracks: TrackModel| ride_spectrum(&sys, &road("C", 20.0, tracks), Band::default(), &grid).unwrap();
        let bits = |r: &RideSpectrum| r.rms.iter().chain(r.psd.iter().flatten()).map(|v| v.to_bits()).collect::<Vec<u64>>();
        let one = Coherence { omega_p: 3.0, p: 0.0, a: 1.0, w: 2.0 };
        let zero = Coherence { omega_p: 1e-100, p: 1.0, a: 1.0, w: 2.0 };
        assert_eq!(bits(&limit(TrackModel::Coherent(one))), bits(&limit(TrackModel::Identical)));
        assert_eq!(bits(&limit(TrackModel::Coherent(zero))), bits(&limit(TrackModel::Independent)));
        // In between, roll lies below the independent tracks' value: least on Chrono's class A
        // preset (coherent up to the shortest waves), most on class E's.
        let roll = |c: Coherence| limit(TrackModel::Coherent(c)).rms[6];
        let independent = limit(TrackModel::Independent).rms[6];
        let (a, c, e) = (roll(Coherence::preset('A').unwrap()), roll(Coherence::default()), roll(Coherence::preset('E').unwrap()));
        assert!(independent > e && e > c && c > a && a > 0.0, "{independent} {a} {c} {e}");
        let bad = RoadSpectrum { tracks: TrackModel::Coherent(Coherence { omega_p: 0.0, ..one }), ..road("C", 20.0, TrackModel::Independent) };
        assert_eq!(ride_rms(&sys, &bad, Band::default()).unwrap_err().field(), Some("coherence.omegaP"));
    }

    /// σ(RMS)/RMS expected of a record of `duration` s of a Gaussian process with PSD S(f):
    /// var(mean square) ≈ (1/T)·∫S² df for a record much longer than the process' memory
    /// (Bendat & Piersol, *Random Data*, §8.2), so σ(RMS)/RMS ≈ ½·√(∫S² df / T) / ∫S df.
    fn rms_scatter(outputs: &Outputs, road: &RoadSpectrum, band: Band, duration: f64) -> [f64; OUTPUTS] {
        let n = 20_000;
        let (u0, u1) = (band.low.ln(), band.high.ln());
        let (mut mean, mut square) = ([0.0; OUTPUTS], [0.0; OUTPUTS]);
        let mut s = [0.0; OUTPUTS];
        for k in 0..=n {
            let f = (u0 + (u1 - u0) * k as f64 / n as f64).exp();
            outputs.psd(road, f, &mut s);
            let w = if k == 0 || k == n { 0.5 } else { 1.0 } * (u1 - u0) / n as f64 * f;
            for o in 0..OUTPUTS {
                mean[o] += w * s[o];
                square[o] += w * s[o] * s[o];
            }
        }
        std::array::from_fn(|o| 0.5 * (square[o] / duration).sqrt() / mean[o])
    }

    /// The transient solver on a generated ISO 8608 class C road (independent tracks, the band
    /// inputs::road::BAND) at 20 m/s for 120 s, against the spectrum of the same car over the same
    /// band: every measure within four standard deviations of one record's scatter, plus 0.5 % for
    /// what the time domain leaves out (the tyre damper's share of the tyre load, c1·ω/k1 ≤ 3 %
    /// below 10 Hz, squared, and the start from rest).
    fn time_domain_agrees_with_the_spectrum(system: &System, control: &'static str) {
        use crate::analysis::transient::{Method, TransientOptions, TyreContact};
        let speed = 20.0;
        let duration = 120.0;
        let wheels = crate::inputs::road_events::iso8608("C", speed, 7.0, TrackModel::Independent, system.params.L1 + system.params.L2, 2.0 * system.params.B).unwrap();
        let options = TransientOptions { duration, time_step: 2e-3, method: Method::Exact, wheels, initial_displacement: [0.0; MAX_DOF], initial_velocity: [0.0; MAX_DOF] };
        let record = crate::measures::record::transient_record_closed(system, &options, TyreContact::Linear, control).unwrap();
        let ride = &record.ride.summary;
        let road = road("C", speed, TrackModel::Independent);
        let band = Band { low: crate::inputs::road::BAND.0 * speed, high: crate::inputs::road::BAND.1 * speed };
        let spectral = ride_rms(system, &road, band).unwrap();
        let scatter = rms_scatter(&Outputs::new(system.clone()), &road, band, duration);
        let mut pairs = vec![(WEIGHTED_BODY_ACCELERATION, ride.weighted_rms.unwrap()), (BODY_ACCELERATION, ride.unweighted_rms)];
        for r in 0..INPUTS {
            pairs.push((SUSPENSION_TRAVEL + r, ride.suspension_travel_rms[r]));
            pairs.push((TYRE_LOAD + r, ride.tyre_load_rms[r]));
            if let Some(actuator) = &record.actuator {
                pairs.push((ACTUATOR_FORCE + r, actuator.force_rms[r]));
            }
        }
        for (k, time_domain) in pairs {
            let relative = time_domain / spectral.rms[k] - 1.0;
            let bound = 4.0 * scatter[k] + 0.005;
            eprintln!("{control} {:28} time {time_domain:.5e} spectral {:.5e} difference {relative:+.4} (1σ {:.4})", output_names()[k], spectral.rms[k], scatter[k]);
            assert!(relative.abs() <= bound, "{control} {}: time domain {time_domain}, spectral {}, difference {relative:+.4} beyond ±{bound:.4}", output_names()[k], spectral.rms[k]);
        }
    }

    #[test]
    fn a_long_random_road_in_the_time_domain_agrees_within_its_statistical_scatter() {
        time_domain_agrees_with_the_spectrum(&paper(), "passive");
    }

    #[test]
    fn under_lqr_the_time_domain_and_the_spectrum_agree_within_their_statistical_scatter() {
        // The same check of the closed loop: its motion and its actuators' forces.
        let closed = Control::Lqr(crate::analysis::control::LqrWeights::default()).closed_loop(&paper()).unwrap();
        time_domain_agrees_with_the_spectrum(&closed, "lqr");
    }

    #[test]
    fn normal_tail_matches_known_values() {
        // Standard normal upper tail: P(Z > 1) = 0.158655254, P(Z > 2) = 0.022750132, P(Z > 3) = 0.001349898.
        for (x, p) in [(0.0, 0.5), (1.0, 0.158_655_254), (2.0, 0.022_750_132), (3.0, 0.001_349_898), (-1.0, 0.841_344_746)] {
            assert!((normal_tail(x) / p - 1.0).abs() < 2e-7, "{x}: {}", normal_tail(x));
        }
    }

    #[test]
    fn map_cell_equals_the_spectrum_of_that_car() {
        let base = Parameters::default();
        let rd = road("C", 20.0, TrackModel::Independent);
        let x = MapAxis { name: "k2".into(), values: vec![30_000.0, 60_000.0] };
        let y = MapAxis { name: "c2".into(), values: vec![1000.0, 3000.0] };
        let map = ride_map(&base, &rd, &x, &y, Band::default(), &Control::Passive).unwrap();
        let p = base.with("k2", 60_000.0).unwrap().with("c2", 1000.0).unwrap();
        let single = ride_rms(&System::new(&p).unwrap(), &rd, Band::default()).unwrap();
        // The map integrates only what it reports, to the same tolerance.
        assert!((map.weighted_body_acceleration[1] / single.rms[WEIGHTED_BODY_ACCELERATION] - 1.0).abs() < 1e-6);
        assert!((map.tyre_load_ratio[1] / single.tyre_load_ratio() - 1.0).abs() < 1e-6);
        assert!((map.suspension_travel[1] / single.suspension_travel() - 1.0).abs() < 1e-6);
    }

    #[test]
    fn refusals_name_their_field() {
        let sys = paper();
        let bad = RoadSpectrum { speed: -1.0, ..road("C", 20.0, TrackModel::Independent) };
        assert_eq!(ride_rms(&sys, &bad, Band::default()).unwrap_err().field(), Some("speedMps"));
        assert_eq!(class_roughness("Z").unwrap_err().field(), Some("roadClass"));
        let err = ride_rms(&sys, &road("C", 20.0, TrackModel::Independent), Band { low: 5.0, high: 1.0 }).unwrap_err();
        assert_eq!(err.field(), Some("bandHz"));
    }
}
