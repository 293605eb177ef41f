//! Ready-made cars and the paper's transient cases.

use crate::model::params::Parameters;

/// A named parameter set with its source.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Preset {
    /// Identifier, used in the URL hash as `preset=`.
    pub id: &'static str,
    /// Plain name.
    pub name: &'static str,
    /// What it represents.
    pub description: &'static str,
    /// Where its numbers come from.
    pub source: &'static str,
    /// The parameters.
    pub params: Parameters,
}

/// The presets: the paper's car first.
pub fn presets() -> Vec<Preset> {
    let paper = Parameters::default();
    vec![
        Preset {
            id: "paper",
            name: "The paper's car",
            description: "The car of the paper's section 3, with this project's assumed damping.",
            source: "Bala Raju & Venkatachalam, section 3 (masses, inertias, stiffnesses, lengths); damping assumed, see c1–c3.",
            params: paper,
        },
        Preset {
            id: "comfort",
            name: "Comfort-tuned springs",
            description: "The paper's car on softer springs: each body corner's ride frequency lowered from 2.25 Hz to 1.5 Hz, with dampers keeping ζ ≈ 0.3.",
            source: "Derived from the paper's car. Ride frequencies of about 1–1.5 Hz are usual for passenger cars (T. D. Gillespie, Fundamentals of Vehicle Dynamics, SAE 1992, ch. 6): k = m3/4·(2π·1.5 Hz)², c = 0.3·2·sqrt(k·m3/4).",
            params: Parameters { k2: 22_200.0, k3: 22_200.0, c2: 1_410.0, c3: 1_410.0, ..paper },
        },
        Preset {
            id: "laden",
            name: "Fully laden",
            description: "The paper's car with four occupants of 75 kg spread over the cabin around the body's centre of mass (so L1 and L2 stay); roll and pitch inertia grow in proportion to the mass (same radii of gyration).",
            source: "Derived from the paper's car; 75 kg per occupant is the design mass of ISO 2416 (68 kg person + 7 kg luggage).",
            params: Parameters { m3: 1_300.0, I3: 650.0, I4: 1_300.0, ..paper },
        },
        Preset {
            id: "antiRoll",
            name: "With anti-roll bars",
            description: "The paper's car with a front anti-roll bar of 20 000 N·m/rad and a rear one of 10 000 N·m/rad: the roll modes stiffen, bounce and pitch do not move, and the two groups stay apart.",
            source: "Derived from the paper's car. Its springs alone resist roll with 2k·B² = 56 250 N·m/rad per axle; bars adding a third of that at the front and a sixth at the rear give the front-biased roll stiffness usual for passenger cars (T. D. Gillespie, Fundamentals of Vehicle Dynamics, SAE 1992, ch. 8).",
            params: Parameters { kr1: 20_000.0, kr2: 10_000.0, ..paper },
        },
        Preset {
            id: "seat",
            name: "With a driver's seat",
            description: "The paper's car with the driver on a sprung seat: 80 kg on 40 000 N/m and 800 N·s/m, 0.3 m ahead of G3 and 0.35 m to its left. The seat adds an eighth coordinate, and standing off the centre line it couples roll to bounce and pitch; the ride is then assessed at the seat.",
            source: "The seat's mass is ISO 2416's 75 kg occupant and 5 kg of moving seat; its 3.6 Hz frequency lies within the 2–6 Hz of car seats (M. J. Griffin, Handbook of Human Vibration, Academic Press 1990, ch. 13); position and damping are this project's assumptions.",
            params: Parameters { ms: 80.0, ks: 40_000.0, cs: 800.0, ls: 0.3, bs: 0.35, ..paper },
        },
    ]
}

use serde::Serialize;

/// A wheel signal in the shape `transientResponse` accepts.
#[derive(Debug, Clone, Serialize)]
#[serde(tag = "kind", rename_all = "camelCase")]
pub enum SignalSpec {
    /// Rectangular pulse.
    #[serde(rename_all = "camelCase")]
    Pulse { height: f64, duration: f64, delay: f64 },
    /// Velocity impulse through the tyre damper.
    #[serde(rename_all = "camelCase")]
    Impulse { velocity: f64, width: f64, delay: f64 },
}

/// Wheel signals by wheel name.
#[derive(Debug, Clone, Serialize, Default)]
pub struct WheelSpecs {
    /// Front right.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub y1: Option<SignalSpec>,
}

/// A road event in the shape `transientResponse` accepts.
#[derive(Debug, Clone, Serialize)]
#[serde(tag = "kind", rename_all = "camelCase")]
pub enum RoadSpec {
    /// A bump or pothole.
    #[serde(rename_all = "camelCase")]
    Bump { length: f64, height: f64, speed: f64, sides: &'static str, shape: &'static str },
    /// An ISO 8608 random road.
    #[serde(rename = "iso8608", rename_all = "camelCase")]
    Iso8608 { road_class: &'static str, speed: f64, seed: u32 },
}

/// Options of one case.
#[derive(Debug, Clone, Serialize)]
#[serde(rename_all = "camelCase")]
pub struct CaseOptions {
    /// s.
    pub duration: f64,
    /// s.
    pub time_step: f64,
    /// "exact" or "rk4".
    pub method: &'static str,
    /// Per-wheel signals.
    pub wheels: WheelSpecs,
    /// A road event.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub road: Option<RoadSpec>,
}

/// A named transient case with the interpretation it rests on.
#[derive(Debug, Clone, Serialize)]
#[serde(rename_all = "camelCase")]
pub struct TransientCase {
    /// Identifier.
    pub id: &'static str,
    /// Plain name.
    pub name: &'static str,
    /// What the case is and how the paper's words were read.
    pub explanation: &'static str,
    /// Options for `transientResponse`.
    pub options: CaseOptions,
}

/// The paper's pulse and impulse (section 5), then a bump, a pothole and a random road.
pub fn transient_cases() -> Vec<TransientCase> {
    let options = |wheels: WheelSpecs, road: Option<RoadSpec>, duration: f64| CaseOptions { duration, time_step: 1e-3, method: "exact", wheels, road };
    vec![
        TransientCase {
            id: "paperPulse",
            name: "Paper: pulse y1(0) = 0.1 m",
            explanation: "The paper raises the road under the front right wheel by 0.1 m at t = 0 but does not say for how long. Read here as a rectangular block: y1 = 0.1 m for 0 ≤ t < 0.05 s, then 0 (a 1 m-long step-up-step-down at 72 km/h). The road is flat before t = 0; at each edge the tyre damper c1 gives the axle an impulse c1·Δy.",
            options: options(WheelSpecs { y1: Some(SignalSpec::Pulse { height: 0.1, duration: 0.05, delay: 0.0 }) }, None, 4.0),
        },
        TransientCase {
            id: "paperImpulse",
            name: "Paper: impulse ẏ1(0) = 500 m/s",
            explanation: "The paper sets the road velocity under the front right wheel to 500 m/s at t = 0 while y1 stays 0, in an RK4 integration that samples its inputs: the velocity can only act for one step and only through the tyre damper. Read here as that impulse: ẏ1 = 500 m/s for 1 ms with y1 = 0, so the tyre damper pushes the axle with c1·500 m/s·1 ms (50 N·s with c1 = 100 N·s/m, an impulsive blow like a sharp edge). With c1 = 0 it has no effect.",
            options: options(WheelSpecs { y1: Some(SignalSpec::Impulse { velocity: 500.0, width: 1e-3, delay: 0.0 }) }, None, 4.0),
        },
        TransientCase {
            id: "speedBump",
            name: "Speed bump, both sides, 20 km/h",
            explanation: "A half-sine hump 0.07 m high and 0.9 m long crossed at 5.6 m/s by both wheels of each axle; the rear wheels meet it a wheelbase later.",
            options: options(WheelSpecs::default(), Some(RoadSpec::Bump { length: 0.9, height: 0.07, speed: 20.0 / 3.6, sides: "both", shape: "halfSine" }), 4.0),
        },
        TransientCase {
            id: "pothole",
            name: "Pothole, right side, 50 km/h",
            explanation: "A sharp-edged hole 0.05 m deep and 0.6 m long under the right wheels at 13.9 m/s: the car rolls as well as pitches.",
            options: options(WheelSpecs::default(), Some(RoadSpec::Bump { length: 0.6, height: -0.05, speed: 50.0 / 3.6, sides: "right", shape: "pulse" }), 4.0),
        },
        TransientCase {
            id: "isoRoadC",
            name: "ISO 8608 class C road, 72 km/h",
            explanation: "A random road of class C (average), two independent tracks, at 20 m/s for 10 s, seeded so that it is the same every time.",
            options: options(WheelSpecs::default(), Some(RoadSpec::Iso8608 { road_class: "C", speed: 20.0, seed: 1 }), 10.0),
        },
    ]
}
