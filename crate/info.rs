//! Static facts about the model for the page: the parameters with units, the coordinates with
//! their symbols and the one wording of each, the wheels, the groups and the paper's table, all
//! derived from the model data.

use crate::model::assembly::full_car_symbolic;
use crate::model::params::{self, ParameterInfo};
use crate::model::{group_name, PAPER_TABLE, WHEELS};
use serde::Serialize;

/// One coordinate.
#[derive(Debug, Clone, Serialize)]
#[serde(rename_all = "camelCase")]
pub struct DofInfo {
    /// JS name (`x1`, `lambda`, …).
    pub name: &'static str,
    /// LaTeX symbol.
    pub latex: &'static str,
    /// Unicode symbol ("x₁").
    pub plain: &'static str,
    /// Unicode symbol of the nondimensional coordinate ("x̃₁").
    pub nondimensional: &'static str,
    /// LaTeX of the nondimensional coordinate.
    pub nondimensional_latex: &'static str,
    /// "m" or "rad".
    pub unit: &'static str,
    /// What moves ("front axle bounce").
    pub description: &'static str,
    /// Which way is positive ("up", "front up", "left up").
    pub positive: &'static str,
    /// "bounce", "pitch" or "roll".
    pub motion: &'static str,
    /// Its group in the paper's car, 1-based (0 for a coordinate the paper's car lacks).
    pub group: usize,
    /// Present only with its extension (the seat's xs with ms > 0); the car's `structure()` says
    /// which coordinates it has.
    pub optional: bool,
    /// The body it moves ("front axle", "body", "driver's seat").
    pub body: &'static str,
    /// What that body is in the car: "axle", "body" or "seat".
    pub role: &'static str,
    /// For an axle's coordinate, which axle: "front" or "rear".
    pub axle: Option<&'static str>,
    /// The parameter that is its inertia ("m1", "I4").
    pub inertia: &'static str,
}

/// One wheel (road input).
#[derive(Debug, Clone, Serialize)]
#[serde(rename_all = "camelCase")]
pub struct InputInfo {
    /// JS name (`y1`…).
    pub name: &'static str,
    /// LaTeX symbol.
    pub latex: &'static str,
    /// Unicode symbol.
    pub plain: &'static str,
    /// "front right" …
    pub corner: &'static str,
    /// "front" or "rear".
    pub axle: &'static str,
    /// "right" or "left".
    pub side: &'static str,
    /// "FR", "FL", "RR", "RL".
    pub short: &'static str,
    /// The parameter of the tyre spring under it ("k1").
    pub tyre_spring: &'static str,
    /// The parameter of the tyre damping under it ("c1").
    pub tyre_damper: &'static str,
    /// The parameter of the suspension spring above it ("k2" front, "k3" rear).
    pub spring: &'static str,
    /// The parameter of the suspension damper above it ("c2" front, "c3" rear).
    pub damper: &'static str,
    /// The parameter that is its distance along the car from G3 ("L1" ahead, "L2" behind).
    pub axle_distance: &'static str,
    /// The parameter that is its distance across the car from the centre line ("B").
    pub half_track: &'static str,
}

/// One group of coordinates that the paper's car decouples.
#[derive(Debug, Clone, Serialize)]
pub struct GroupInfo {
    /// 1-based.
    pub group: usize,
    /// "bounce and pitch", "roll".
    pub name: String,
    /// Its coordinates' names.
    pub dofs: Vec<&'static str>,
}

/// One row of the paper's table.
#[derive(Debug, Clone, Serialize)]
#[serde(rename_all = "camelCase")]
pub struct PaperRow {
    /// Mode id, "1.1" …
    pub id: &'static str,
    /// Hz.
    pub frequency_hz: f64,
    /// What moves in that mode of the paper's car ("front axle bounce"): the motion the value is paired by.
    pub name: String,
}

/// The paper's table by group, Hz.
#[derive(Debug, Clone, Serialize)]
#[serde(rename_all = "camelCase")]
pub struct PaperFrequencies {
    /// Bounce and pitch.
    pub group1: Vec<f64>,
    /// Roll.
    pub group2: Vec<f64>,
}

/// One of the coherence model's class presets.
#[derive(Debug, Clone, Serialize)]
#[serde(rename_all = "camelCase")]
pub struct CoherencePreset {
    /// The ISO 8608 class, "A".."E".
    pub class: String,
    /// Ω_p, rad/m.
    pub omega_p: f64,
    /// The exponent p.
    pub p: f64,
    /// The exponent a on the track width.
    pub a: f64,
    /// The exponent w.
    pub w: f64,
}

/// One ISO 8608 road class: its geometric mean Gd(n0) and the bounds a factor 2 either side.
#[derive(Debug, Clone, Serialize)]
#[serde(rename_all = "camelCase")]
pub struct RoadClassInfo {
    /// The class, "A".."H".
    pub class: String,
    /// The geometric mean Gd(n0), m³.
    pub gd0: f64,
    /// The lower bound, half the mean, m³ (`roadAnalysis` puts anything below B's lower bound in A).
    pub lower: f64,
    /// The upper bound, twice the mean, m³ (`roadAnalysis` puts anything above G's upper bound in H).
    pub upper: f64,
    /// The road quality it is usually named by ("very good" for A … "very poor" for E; none for F–H).
    pub quality: Option<&'static str>,
}

/// What the road inputs offer: the ISO 8608 classes, the tracks' relations and the coherence model's presets.
#[derive(Debug, Clone, Serialize)]
#[serde(rename_all = "camelCase")]
pub struct RoadInfo {
    /// ISO 8608's classes A–H by their Gd(n0).
    pub classes: Vec<RoadClassInfo>,
    /// The reference wavenumber n0 of Gd(n0), cycles/m.
    pub n0: f64,
    /// The classes' waviness w, Gd(n) = Gd(n0)·(n/n0)^−w.
    pub waviness: f64,
    /// ISO 8608's fitting range and the band generated roads cover, cycles/m.
    pub band: [f64; 2],
    /// The names `tracks` takes.
    pub track_models: [&'static str; 3],
    /// The track patterns of a sinusoidal road, as `roadSpeedResponse`'s `tracks` takes them.
    pub track_patterns: [&'static str; 3],
    /// The sides a bump can be met by, as a bump's `sides` takes them.
    pub bump_sides: [&'static str; 3],
    /// The shapes of a bump, as a bump's `shape` takes them.
    pub bump_shapes: [&'static str; 2],
    /// The coherence presets, classes A–E.
    pub coherence_presets: Vec<CoherencePreset>,
    /// The preset coherent tracks take without `coherence`.
    pub default_coherence: &'static str,
    /// Where the coherence model comes from.
    pub coherence_source: &'static str,
}

/// Everything `modelInfo()` answers.
#[derive(Debug, Clone, Serialize)]
#[serde(rename_all = "camelCase")]
pub struct ModelInfo {
    /// The parameters, the paper's 16 and the extensions'.
    pub parameters: Vec<ParameterInfo>,
    /// Where the assumed damping comes from.
    pub damping_source: &'static str,
    /// Where the seat's assumed values come from.
    pub seat_source: &'static str,
    /// Every coordinate a car can have: the paper's 7 and the seat's xs (optional).
    pub dofs: Vec<DofInfo>,
    /// The 4 wheels.
    pub inputs: Vec<InputInfo>,
    /// The groups of the paper's car.
    pub groups: Vec<GroupInfo>,
    /// The paper's table by mode id.
    pub paper_table: Vec<PaperRow>,
    /// The same by group.
    pub paper_frequencies: PaperFrequencies,
    /// The road inputs' vocabulary.
    pub roads: RoadInfo,
    /// The matrices of the equations of motion, in the page's order.
    pub matrices: [crate::model::MatrixInfo; 6],
    /// The actuators of a controlled car, one per corner: `{ name, latex, plain, corner }`.
    pub actuators: Vec<ActuatorInfo>,
    /// The kinds of wheel signal with their fields, units and starting values.
    pub signals: [crate::inputs::signals::SignalKind; 5],
    /// Which parameter switches which extension on (the rule `Extensions::of` evaluates).
    pub extensions: [crate::model::ExtensionSwitch; crate::model::EXTENSION_SWITCHES.len()],
    /// The ranges the page's fields keep to.
    pub ranges: Ranges,
}

/// One range a field of the page keeps to.
#[derive(Debug, Clone, Copy, Serialize)]
pub struct Range {
    /// Smallest value.
    pub min: f64,
    /// Largest value.
    pub max: f64,
    /// Its unit.
    pub unit: &'static str,
}

/// The ranges the page's fields keep to, each inside what the solver accepts.
#[derive(Debug, Clone, Copy, Serialize)]
#[serde(rename_all = "camelCase")]
pub struct Ranges {
    /// A driving speed, km/h: 1 km/h up to 700 km/h, below the solver's 200 m/s (720 km/h).
    pub speed_kmh: Range,
    /// The highest frequency of the frequency response's plot, Hz: well past the paper's highest
    /// mode (18.9 Hz), and the solver takes up to 10 kHz.
    pub plot_frequency_hz: Range,
}

/// The ranges the page's fields keep to.
pub const RANGES: Ranges = Ranges {
    speed_kmh: Range { min: 1.0, max: 700.0, unit: "km/h" },
    plot_frequency_hz: Range { min: 1.0, max: 200.0, unit: "Hz" },
};

/// The parameter that a position is (`L1`, or `−L2` for a point behind G3), if it is one.
fn parameter_of(position: &crate::model::symbolic::Poly) -> Option<&'static str> {
    params::PARAMETER_NAMES.iter().copied().find(|&name| {
        let p = crate::model::symbolic::Poly::param(name);
        *position == p || *position == -&p
    })
}

/// One actuator of a controlled car.
#[derive(Debug, Clone, Serialize)]
pub struct ActuatorInfo {
    /// "F1" …
    pub name: &'static str,
    /// LaTeX symbol of its force.
    pub latex: &'static str,
    /// Unicode symbol ("F₁").
    pub plain: &'static str,
    /// The corner it acts at ("front right").
    pub corner: &'static str,
}

/// The model's facts, from the model data and the paper's car's groups.
pub fn model_info() -> ModelInfo {
    // Every coordinate a car can have: the paper's seven and the seat's (marked optional).
    let model = crate::model::assembly::model_for(crate::model::Extensions { seat: true, ..Default::default() });
    let groups = &full_car_symbolic().groups;
    let group_of = |i: usize| groups.iter().position(|g| g.contains(&i)).map_or(0, |g| g + 1);
    let dofs = model
        .coordinates
        .iter()
        .enumerate()
        .map(|(i, c)| DofInfo {
            name: c.name,
            latex: c.latex,
            plain: c.plain,
            nondimensional: c.nondimensional,
            nondimensional_latex: c.nondimensional_latex,
            unit: c.motion.unit(),
            description: c.description,
            positive: c.positive,
            motion: c.motion.name(),
            group: group_of(i),
            optional: i >= crate::model::PAPER_DOF,
            body: model.bodies[c.body].name,
            role: model.bodies[c.body].role.name(),
            axle: model.bodies[c.body].role.axle().map(crate::model::Axle::name),
            inertia: c.inertia,
        })
        .collect();
    // Each wheel's springs and dampers, and where it stands, from the model's elements and points.
    let element = |r: usize, kind: crate::model::ElementKind, tyre: bool| {
        model
            .elements
            .iter()
            .find(|e| e.kind == kind && if tyre { e.lower == crate::model::points::road(r) } else { e.upper == crate::model::points::body_corner(r) })
            .map_or("", |e| e.coefficient)
    };
    let inputs = WHEELS
        .iter()
        .enumerate()
        .map(|(r, w)| {
            let road = &model.points[crate::model::points::road(r)];
            InputInfo {
                name: w.name,
                latex: w.latex,
                plain: w.plain,
                corner: w.corner,
                axle: w.axle.name(),
                side: w.side.name(),
                short: w.short,
                tyre_spring: element(r, crate::model::ElementKind::Spring, true),
                tyre_damper: element(r, crate::model::ElementKind::Damper, true),
                spring: element(r, crate::model::ElementKind::Spring, false),
                damper: element(r, crate::model::ElementKind::Damper, false),
                axle_distance: parameter_of(&road.along).unwrap_or(""),
                half_track: parameter_of(&road.lateral).unwrap_or(""),
            }
        })
        .collect();
    let groups = groups
        .iter()
        .enumerate()
        .map(|(g, idx)| GroupInfo { group: g + 1, name: group_name(&model.coordinates, idx), dofs: idx.iter().map(|&i| model.coordinates[i].name).collect() })
        .collect();
    let of_group = |g: &str| PAPER_TABLE.iter().filter(|(id, _)| id.starts_with(g)).map(|&(_, f)| f).collect();
    ModelInfo {
        parameters: params::parameter_info(),
        damping_source: params::DAMPING_SOURCE,
        seat_source: params::SEAT_SOURCE,
        dofs,
        inputs,
        groups,
        paper_table: crate::analysis::modal::identity::paper_modes().iter().map(|p| PaperRow { id: p.id, frequency_hz: p.frequency_hz, name: p.name.clone() }).collect(),
        paper_frequencies: PaperFrequencies { group1: of_group("1."), group2: of_group("2.") },
        roads: RoadInfo {
            classes: "ABCDEFGH"
                .chars()
                .enumerate()
                .filter_map(|(k, class)| {
                    let quality = crate::inputs::road::CLASS_QUALITY.get(k).copied();
                    crate::inputs::road::class_gd0(class).ok().map(|gd0| RoadClassInfo { class: class.to_string(), gd0, lower: gd0 / 2.0, upper: gd0 * 2.0, quality })
                })
                .collect(),
            n0: crate::inputs::road::N0,
            waviness: crate::inputs::road::WAVINESS,
            band: [crate::inputs::road::BAND.0, crate::inputs::road::BAND.1],
            track_models: crate::inputs::road::TRACK_MODELS,
            track_patterns: crate::analysis::frf::TRACK_PATTERNS,
            bump_sides: crate::inputs::signals::BUMP_SIDES,
            bump_shapes: crate::inputs::signals::BUMP_SHAPES,
            coherence_presets: crate::inputs::road::COHERENCE_PRESETS
                .iter()
                .filter_map(|&(class, _, _)| crate::inputs::road::Coherence::preset(class).map(|c| CoherencePreset { class: class.to_string(), omega_p: c.omega_p, p: c.p, a: c.a, w: c.w }))
                .collect(),
            default_coherence: "C",
            coherence_source: "Project Chrono, src/chrono_vehicle/terrain/RandomSurfaceTerrain.cpp: γ(Ω) = (1 + (Ω·b^a/Ω_p)^w)^−p, Ω the angular spatial frequency (rad/m), b the track width 2B; taken as the coherence, the tracks' cross-spectrum γ·G",
        },
        matrices: crate::model::MATRICES,
        actuators: (0..4).map(|a| ActuatorInfo { name: crate::model::ACTUATOR_NAMES[a], latex: crate::model::ACTUATOR_LATEX[a], plain: crate::model::ACTUATOR_PLAIN[a], corner: crate::model::CORNER_NAMES[a] }).collect(),
        signals: crate::inputs::signals::SIGNAL_KINDS,
        extensions: crate::model::EXTENSION_SWITCHES,
        ranges: RANGES,
    }
}

/// One car's structure: its coordinates, the groups its matrices split into, and why.
#[derive(Debug, Clone, Serialize)]
#[serde(rename_all = "camelCase")]
pub struct Structure {
    /// Its coordinates' names, in matrix order.
    pub dofs: Vec<&'static str>,
    /// Its groups, found from its matrices.
    pub groups: Vec<GroupInfo>,
    /// True when the paper's two groups no longer split.
    pub coupled: bool,
    /// The springs and dampers behind the entries that join the paper's groups (none when split).
    pub coupled_by: Vec<&'static str>,
    /// Why the groups split, or what breaks the split, in a sentence or two.
    pub explanation: String,
}

/// The structure of an assembled car, from its own matrices.
pub fn structure(system: &crate::model::assembly::System) -> Structure {
    let model = system.model;
    let s = system.symbolic;
    let paper = &full_car_symbolic().groups;
    // The paper's group of each coordinate; one the paper lacks counts as a bounce (group 1).
    let paper_group = |i: usize| paper.iter().position(|g| g.contains(&i)).unwrap_or(0);
    let mut coupled_by: Vec<&'static str> = Vec::new();
    for (matrix, sources) in [(&s.stiffness, &s.stiffness_sources), (&s.damping, &s.damping_sources)] {
        for (i, row) in sources.iter().enumerate() {
            for (j, elements) in row.iter().enumerate() {
                // An entry where the sides cancel lists its elements too: only nonzero ones couple.
                if paper_group(i) == paper_group(j) || matrix[i][j].is_zero() {
                    continue;
                }
                // Elements of one coefficient whose terms cancel (a left and a right spring at ±B)
                // do not couple: only those whose summed contribution k·dᵢ·dⱼ survives are named.
                for &e in elements {
                    let coefficient = model.elements[e].coefficient;
                    let net = elements.iter().filter(|&&f| model.elements[f].coefficient == coefficient).fold(crate::model::symbolic::Poly::zero(), |sum, &f| {
                        let delta = model.elements[f].deflection(model);
                        &sum + &(&delta.coordinates[i] * &delta.coordinates[j])
                    });
                    if !net.is_zero() && !coupled_by.contains(&model.elements[e].name) {
                        coupled_by.push(model.elements[e].name);
                    }
                }
            }
        }
    }
    let groups: Vec<GroupInfo> = system
        .groups
        .iter()
        .enumerate()
        .map(|(g, idx)| GroupInfo { group: g + 1, name: group_name(&model.coordinates, idx), dofs: idx.iter().map(|&i| model.coordinates[i].name).collect() })
        .collect();
    let coupled = groups.len() < paper.len();
    let p = &system.params;
    let explanation = if coupled {
        let mut reasons = Vec::new();
        if system.extensions.offset {
            let side = if p.e > 0.0 { "left" } else { "right" };
            reasons.push(format!("the body's mass centre G₃ lies e = {} m to the {side} of the centre line, so its right corners are B + e and its left corners B − e from it", crate::numfmt::number(p.e)));
        }
        if system.extensions.seat_aside {
            let side = if p.bs > 0.0 { "left" } else { "right" };
            reasons.push(format!("the seat stands bs = {} m to the {side} of G₃, so its spring pulls on the body's roll as well as its bounce", crate::numfmt::number(p.bs)));
        }
        let reasons = if reasons.is_empty() { "the model is not symmetric about the centre line".to_string() } else { reasons.join("; ") };
        format!(
            "What breaks the symmetry: {reasons}. The right side's terms no longer cancel the left side's, so entries between bounce–pitch and roll are nonzero ({}), the matrices form one block, and every mode mixes bounce, pitch and roll.",
            coupled_by.join(", ")
        )
    } else {
        let mut text = "Symmetry splits the equations: every tyre and spring sits at ±B from the centre line through G₃, so bounce and pitch move each left–right pair equally and roll moves it oppositely; in every entry between the groups the right side's term cancels the left's.".to_string();
        if system.extensions.seat {
            text.push_str(" The seat stands on the centre line (bs = 0), so it joins bounce and pitch and leaves roll alone.");
        }
        if system.extensions.front_bar || system.extensions.rear_bar {
            text.push_str(" The anti-roll bars twist only with the difference of the body's and the axles' roll, so they stiffen the roll group and keep the split.");
        }
        text
    };
    Structure { dofs: model.coordinates.iter().map(|c| c.name).collect(), groups, coupled, coupled_by, explanation }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_road_vocabulary_is_the_inputs_own() {
        // Chrono's presets for classes A–E, and the default the options take.
        let roads = model_info().roads;
        let presets: Vec<(String, f64, f64)> = roads.coherence_presets.iter().map(|c| (c.class.clone(), c.omega_p, c.p)).collect();
        assert_eq!(presets, [("A", 8.5, 3.5), ("B", 5.3, 2.2), ("C", 3.0, 1.3), ("D", 1.6, 0.8), ("E", 0.8, 0.5)].map(|(c, o, p)| (c.to_string(), o, p)));
        let default = crate::inputs::road::Coherence::default();
        assert_eq!(crate::inputs::road::Coherence::preset(roads.default_coherence.chars().next().unwrap()), Some(default));
        assert_eq!(roads.track_models, ["independent", "identical", "coherent"]);
        // ISO 8608's classes: 16e-6 m³ for A, four times more per class, bounds a factor 2 either side,
        // and the class roadAnalysis gives each mean is its own.
        let classes: Vec<(String, f64)> = roads.classes.iter().map(|c| (c.class.clone(), c.gd0)).collect();
        assert_eq!(classes, [("A", 16.0), ("B", 64.0), ("C", 256.0), ("D", 1024.0), ("E", 4096.0), ("F", 16384.0), ("G", 65536.0), ("H", 262144.0)].map(|(c, g)| (c.to_string(), g * 1e-6)));
        for c in &roads.classes {
            assert_eq!((c.lower, c.upper), (c.gd0 / 2.0, c.gd0 * 2.0));
            assert_eq!(crate::measures::road_rating::road_class(c.gd0).to_string(), c.class);
        }
        assert_eq!((roads.n0, roads.waviness), (0.1, 2.0));
    }

    #[test]
    fn the_papers_car_has_two_named_groups_and_the_papers_table() {
        let info = model_info();
        let names: Vec<&str> = info.groups.iter().map(|g| g.name.as_str()).collect();
        assert_eq!(names, ["bounce and pitch", "roll"]);
        assert_eq!(info.groups[0].dofs, ["x1", "x2", "x3", "lambda"]);
        // Paper, section 3.
        assert_eq!(info.paper_frequencies.group1, [1.795, 3.869, 11.290, 11.446]);
        assert_eq!(info.paper_frequencies.group2, [2.129, 18.873, 18.904]);
        let shorts: Vec<&str> = info.inputs.iter().map(|w| w.short).collect();
        assert_eq!(shorts, ["FR", "FL", "RR", "RL"]);
        assert_eq!(info.dofs[3].unit, "rad");
        assert_eq!(info.dofs[0].unit, "m");
    }

    #[test]
    fn the_coordinates_are_the_papers_in_its_order_on_its_bodies() {
        // Domain brief: x1, x2, x3, λ, γ1, γ2, γ (the paper's X1..X7); x1, γ1 the front axle, x2, γ2 the
        // rear axle, x3, λ, γ the body; I1, I2 the axles' roll, I3 the body's roll, I4 its pitch.
        let info = model_info();
        let facts: Vec<(&str, &str, Option<&str>, &str, &str)> = info.dofs.iter().map(|d| (d.name, d.role, d.axle, d.motion, d.inertia)).collect();
        assert_eq!(
            facts,
            [
                ("x1", "axle", Some("front"), "bounce", "m1"),
                ("x2", "axle", Some("rear"), "bounce", "m2"),
                ("x3", "body", None, "bounce", "m3"),
                ("lambda", "body", None, "pitch", "I4"),
                ("gamma1", "axle", Some("front"), "roll", "I1"),
                ("gamma2", "axle", Some("rear"), "roll", "I2"),
                ("gamma", "body", None, "roll", "I3"),
                ("xs", "seat", None, "bounce", "ms"),
            ]
        );
        assert_eq!(info.dofs.iter().map(|d| d.body).collect::<Vec<_>>(), ["front axle", "rear axle", "body", "body", "front axle", "rear axle", "body", "driver's seat"]);
    }

    #[test]
    fn the_wheels_are_the_papers_with_their_springs_dampers_and_positions() {
        // Domain brief: y1 front right, y2 front left, y3 rear right, y4 rear left; every tyre k1, c1;
        // front corners k2, c2 and rear corners k3, c3; G3 L1 behind the front axle and L2 ahead of
        // the rear one; tyres and springs at ±B.
        let wheels: Vec<(&str, &str, &str, &str, &str, &str, &str, &str, &str)> =
            model_info().inputs.iter().map(|w| (w.name, w.axle, w.side, w.tyre_spring, w.tyre_damper, w.spring, w.damper, w.axle_distance, w.half_track)).collect();
        assert_eq!(
            wheels,
            [
                ("y1", "front", "right", "k1", "c1", "k2", "c2", "L1", "B"),
                ("y2", "front", "left", "k1", "c1", "k2", "c2", "L1", "B"),
                ("y3", "rear", "right", "k1", "c1", "k3", "c3", "L2", "B"),
                ("y4", "rear", "left", "k1", "c1", "k3", "c3", "L2", "B"),
            ]
        );
    }

    #[test]
    fn the_extension_rule_switches_each_part_on_by_its_parameter() {
        use crate::model::{params::Parameters, Extensions};
        let switches: Vec<(&str, &str, Option<&str>)> = model_info().extensions.iter().map(|x| (x.name, x.parameter, x.requires)).collect();
        assert_eq!(switches, [("frontBar", "kr1", None), ("rearBar", "kr2", None), ("offset", "e", None), ("seat", "ms", None), ("seatAhead", "ls", Some("seat")), ("seatAside", "bs", Some("seat"))]);
        // The paper's car has none; a negative offset is an offset; the seat's position counts only with
        // the seat (the defaults put it 0.3 m ahead of G3 and 0.35 m to its left).
        let of = |p: Parameters| Extensions::of(&p);
        assert!(of(Parameters::default()).is_none());
        assert_eq!(of(Parameters { e: -0.05, ..Parameters::default() }), Extensions { offset: true, ..Default::default() });
        assert_eq!(of(Parameters { kr2: 1.0, ..Parameters::default() }), Extensions { rear_bar: true, ..Default::default() });
        let seated = Extensions { seat: true, seat_ahead: true, seat_aside: true, ..Default::default() };
        assert_eq!(of(Parameters { ms: 80.0, ..Parameters::default() }), seated);
        assert_eq!(of(Parameters { ms: 80.0, bs: 0.0, ..Parameters::default() }), Extensions { seat_aside: false, ..seated });
    }

    #[test]
    fn the_signal_kinds_carry_the_papers_cases_and_si_units() {
        let kinds = model_info().signals;
        let field = |kind: &str, key: &str| *kinds.iter().find(|k| k.kind == kind).unwrap().fields.iter().find(|f| f.key == key).unwrap();
        // Domain brief: the pulse y1(0) = 0.1 m and the impulse ẏ1(0) = 500 m/s.
        assert_eq!((field("pulse", "height").default, field("pulse", "height").unit), (0.1, "m"));
        assert_eq!((field("impulse", "velocity").default, field("impulse", "velocity").unit), (500.0, "m/s"));
        assert_eq!(field("harmonic", "frequencyHz").unit, "Hz");
        assert_eq!(field("harmonic", "phaseDeg").unit, "°");
        for kind in &kinds {
            assert!(kind.fields.iter().any(|f| f.key == "delay" && f.unit == "s" && f.optional), "{} has an optional delay in s", kind.kind);
        }
    }

    #[test]
    fn the_pages_ranges_lie_inside_what_the_solver_accepts() {
        let ranges = model_info().ranges;
        // 3.6 km/h per m/s.
        assert!(ranges.speed_kmh.max / 3.6 <= crate::inputs::signals::MAX_SPEED);
        assert!(crate::inputs::road_events::iso8608("C", ranges.speed_kmh.max / 3.6, 1.0, crate::inputs::road::TrackModel::Independent, 3.5, 1.5).is_ok());
        assert!(crate::inputs::road_events::iso8608("C", ranges.speed_kmh.min / 3.6, 1.0, crate::inputs::road::TrackModel::Independent, 3.5, 1.5).is_ok());
        // The plot reaches past the paper's highest natural frequency, 18.904 Hz.
        assert!(ranges.plot_frequency_hz.max > 18.904 && ranges.plot_frequency_hz.max <= crate::analysis::frf::MAX_FREQUENCY_HZ);
    }

    #[test]
    fn an_offset_body_is_one_block_joined_by_its_springs_and_dampers() {
        use crate::model::{assembly::System, params::Parameters};
        let paper = structure(&System::new(&Parameters::default()).unwrap());
        assert!(!paper.coupled && paper.coupled_by.is_empty() && paper.explanation.starts_with("Symmetry"));
        let bars = structure(&System::new(&Parameters { kr1: 20_000.0, ..Parameters::default() }).unwrap());
        assert!(!bars.coupled && bars.explanation.contains("anti-roll"));
        let offset = structure(&System::new(&Parameters { e: 0.1, ..Parameters::default() }).unwrap());
        assert!(offset.coupled && offset.groups.len() == 1 && offset.explanation.contains("e = 0.1 m to the left"), "{offset:?}");
        // Every suspension spring and damper joins the groups (K and C gain e-terms); no tyre does.
        assert_eq!(offset.coupled_by.len(), 8, "{:?}", offset.coupled_by);
        assert!(offset.coupled_by.iter().all(|name| !name.contains("tyre")));
    }
}
