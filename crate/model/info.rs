//! Static facts about the model for the page: the parameters with units, the coordinates with
//! their symbols and the one wording of each, the wheels, the groups and the paper's table, all
//! derived from the model data.

use super::assembly::full_car_symbolic;
use super::params::{self, ParameterInfo};
use super::{group_name, PAPER_TABLE, WHEELS};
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
    pub matrices: [super::MatrixInfo; 6],
    /// The actuators of a controlled car, one per corner: `{ name, latex, plain, corner }`.
    pub actuators: Vec<ActuatorInfo>,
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
    let model = super::assembly::model_for(super::Extensions { seat: true, ..Default::default() });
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
            optional: i >= super::PAPER_DOF,
        })
        .collect();
    let inputs = WHEELS
        .iter()
        .map(|w| InputInfo { name: w.name, latex: w.latex, plain: w.plain, corner: w.corner, axle: w.axle.name(), side: w.side.name(), short: w.short })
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
                .filter_map(|class| crate::inputs::road::class_gd0(class).ok().map(|gd0| RoadClassInfo { class: class.to_string(), gd0, lower: gd0 / 2.0, upper: gd0 * 2.0 }))
                .collect(),
            n0: crate::inputs::road::N0,
            waviness: crate::inputs::road::WAVINESS,
            band: [crate::inputs::road::BAND.0, crate::inputs::road::BAND.1],
            track_models: ["independent", "identical", "coherent"],
            coherence_presets: crate::inputs::road::COHERENCE_PRESETS
                .iter()
                .filter_map(|&(class, _, _)| crate::inputs::road::Coherence::preset(class).map(|c| CoherencePreset { class: class.to_string(), omega_p: c.omega_p, p: c.p, a: c.a, w: c.w }))
                .collect(),
            default_coherence: "C",
            coherence_source: "Project Chrono, src/chrono_vehicle/terrain/RandomSurfaceTerrain.cpp: γ(Ω) = (1 + (Ω·b^a/Ω_p)^w)^−p, Ω the angular spatial frequency (rad/m), b the track width 2B; taken as the coherence, the tracks' cross-spectrum γ·G",
        },
        matrices: super::MATRICES,
        actuators: (0..4).map(|a| ActuatorInfo { name: super::ACTUATOR_NAMES[a], latex: super::ACTUATOR_LATEX[a], plain: super::ACTUATOR_PLAIN[a], corner: super::CORNER_NAMES[a] }).collect(),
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
                    let net = elements.iter().filter(|&&f| model.elements[f].coefficient == coefficient).fold(super::symbolic::Poly::zero(), |sum, &f| {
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
