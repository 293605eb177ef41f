//! Who each mode is: its rank within its group, its id ("1.2"), what moves (from the kinetic-energy
//! shares mᵢφᵢ²), the paper's tabulated frequency, its modal damping ratio and the damped mode
//! paired with it. Computed once here so that every panel names the same mode the same way.

use super::{damped_modes, natural_modes, DampedMode, NaturalMode};
use crate::linalg::sort_small;
use crate::error::ModelError;
use crate::model::assembly::System;
use crate::model::{Model, MAX_DOF, PAPER_DOF, PAPER_TABLE};

/// A mode of this car and one of the paper's car move alike when the modal assurance criterion of
/// their shapes (over the paper's coordinates, with this car's masses) reaches this. The paper's two
/// axle bounces are close (11.29 and 11.45 Hz) and mix: each is about 2/3 one axle, so a bounce of one
/// axle alone scores about 0.66 with the paper's mode led by that axle. Its two axle rolls are the
/// equal axles rolling in phase and in opposition, so a roll of one axle alone scores 0.5 with
/// each: neither is the same motion.
const SAME_MOTION: f64 = 0.6;

/// A second coordinate holding more than this share of the kinetic energy is named beside the first.
const SECOND_SHARE: f64 = 0.3;

/// One undamped mode with its identity.
#[derive(Debug, Clone, PartialEq)]
pub struct IdentifiedMode {
    /// The mode itself (group, frequency, shape).
    pub mode: NaturalMode,
    /// 1-based rank by frequency within its group.
    pub order: usize,
    /// "group.order", e.g. "1.2".
    pub id: String,
    /// What moves, e.g. "body pitch" or "front axle roll with body roll, in opposition".
    pub name: String,
    /// "id name", e.g. "1.2 body pitch": every panel shows this for this mode.
    pub label: String,
    /// The name of the coordinate with the largest kinetic-energy share.
    pub dominant: &'static str,
    /// Kinetic-energy shares mᵢφᵢ² / Σ mⱼφⱼ², summing to 1, in coordinate order.
    pub energy_share: [f64; MAX_DOF],
    /// The paper's tabulated frequency of the mode of the same motion (section 3), Hz, if one
    /// moves as this mode does (see [`paper_modes`]).
    pub paper_frequency_hz: Option<f64>,
    /// The id in the paper's table of that mode.
    pub paper_mode: Option<&'static str>,
    /// φᵀCφ / (2ω) with the mass-normalised φ: the damping ratio the mode would have if C did
    /// not couple it to the others.
    pub modal_damping_ratio: f64,
    /// The damped mode paired with it, if any (see [`mode_table`]).
    pub damped: Option<DampedMode>,
}

/// The undamped modes with their identities, and the damped modes with the id each is paired with.
#[derive(Debug, Clone, PartialEq)]
pub struct ModeTable {
    /// Undamped modes, ascending by frequency.
    pub modes: Vec<IdentifiedMode>,
    /// Damped modes, ascending by natural frequency, each with the id of its undamped mode.
    pub damped: Vec<(DampedMode, Option<String>)>,
    /// How many coordinates the car has: the shapes' entries beyond are padding.
    pub coordinates: usize,
}

impl ModeTable {
    /// The mode with the given group and order.
    pub fn find(&self, group: usize, order: usize) -> Option<&IdentifiedMode> {
        self.modes.iter().find(|m| m.mode.group == group && m.order == order)
    }
}

/// The rank of each item within its group, by the ascending `key` (items sorted by any key).
fn orders<T>(items: &[T], group: &dyn Fn(&T) -> usize, key: &dyn Fn(&T) -> f64) -> Vec<usize> {
    items
        .iter()
        .map(|a| 1 + items.iter().filter(|b| group(b) == group(a) && key(b).total_cmp(&key(a)).is_lt()).count())
        .collect()
}

/// Kinetic-energy shares of a shape with the mass matrix's diagonal.
pub fn energy_shares(system: &System, shape: &[f64; MAX_DOF]) -> [f64; MAX_DOF] {
    let mut share = [0.0; MAX_DOF];
    for i in 0..system.n() {
        share[i] = system.mass[(i, i)] * shape[i] * shape[i];
    }
    let total: f64 = share.iter().sum();
    if total > 0.0 && total.is_finite() {
        for s in share.iter_mut() {
            *s /= total;
        }
    }
    share
}

/// What moves in a mode: the dominant coordinate's description, or "A with B, in phase / in
/// opposition" when the second share exceeds 0.3; two rolls share their common words ("front and
/// rear axle roll, in phase", "front axle and body roll, …").
pub fn mode_name(model: &Model, shape: &[f64; MAX_DOF], share: &[f64; MAX_DOF]) -> (usize, String) {
    let mut ranked: Vec<usize> = (0..model.coordinates.len()).collect();
    sort_small(&mut ranked, &|&i| -share[i]);
    let (first, second) = (ranked[0], ranked[1]);
    let a = model.coordinates[first].description;
    if share[second] <= SECOND_SHARE {
        return (first, a.to_string());
    }
    let b = model.coordinates[second].description;
    let together = (shape[first] >= 0.0) == (shape[second] >= 0.0);
    // Two motions of one kind share their last words: "front and rear axle roll".
    let (a_words, b_words): (Vec<&str>, Vec<&str>) = (a.split(' ').collect(), b.split(' ').collect());
    let shared = a_words.iter().rev().zip(b_words.iter().rev()).take_while(|(x, y)| x == y).count();
    let common = if shared > 0 && shared < a_words.len() && a.ends_with(" roll") {
        format!("{} and {}", a_words[..a_words.len() - shared].join(" "), b)
    } else {
        format!("{a} with {b}")
    };
    (first, format!("{common}, {}", if together { "in phase" } else { "in opposition" }))
}

/// One row of the paper's table (section 3) with the mode of the paper's car it belongs to.
#[derive(Debug, Clone, PartialEq)]
pub struct PaperMode {
    /// Its id in the paper's car, "1.3".
    pub id: &'static str,
    /// The printed frequency, Hz.
    pub frequency_hz: f64,
    /// Its group in the paper's car.
    pub group: usize,
    /// What moves in it, as [`mode_name`] says it.
    pub name: String,
    /// The paper's car's mass-normalised shape.
    pub shape: [f64; MAX_DOF],
}

/// The paper's table by motion: each printed frequency with the shape and name of the paper's car's
/// mode of that id (the table's order is the modes' rank there), computed once.
pub fn paper_modes() -> &'static [PaperMode] {
    static MODES: std::sync::OnceLock<Vec<PaperMode>> = std::sync::OnceLock::new();
    MODES.get_or_init(|| {
        let Ok(system) = System::new(&crate::Parameters::default()) else { return Vec::new() };
        let Ok(natural) = natural_modes(&system) else { return Vec::new() };
        let order = orders(&natural, &|m| m.group, &|m| m.frequency_hz);
        PAPER_TABLE
            .iter()
            .filter_map(|&(id, frequency_hz)| {
                let (mode, _) = natural.iter().zip(&order).find(|(m, &o)| format!("{}.{o}", m.group) == id)?;
                let (_, name) = mode_name(system.model, &mode.shape, &energy_shares(&system, &mode.shape));
                Some(PaperMode { id, frequency_hz, group: mode.group, name, shape: mode.shape })
            })
            .collect()
    })
}

/// The modal assurance criterion (aᵀMb)² / (aᵀMa · bᵀMb) over the paper's coordinates, M this
/// car's (diagonal) mass matrix: 1 for the same shape, 0 for M-orthogonal ones.
fn assurance(system: &System, a: &[f64; MAX_DOF], b: &[f64; MAX_DOF]) -> f64 {
    let n = system.n().min(PAPER_DOF);
    let product = |x: &[f64; MAX_DOF], y: &[f64; MAX_DOF]| (0..n).map(|i| system.mass[(i, i)] * x[i] * y[i]).sum::<f64>();
    let norm = product(a, a) * product(b, b);
    if norm > 0.0 && norm.is_finite() { product(a, b).powi(2) / norm } else { 0.0 }
}

/// Which row of the paper's table each mode takes (`None` where no row moves as it does): within
/// each group, the one-to-one pairing of the modes with the paper's modes of that group that
/// maximises the summed assurance, each pair kept only if it reaches [`SAME_MOTION`].
fn pair_with_paper(system: &System, natural: &[NaturalMode]) -> Vec<Option<&'static PaperMode>> {
    let paper = paper_modes();
    let mut paired = vec![None; natural.len()];
    let groups = natural.iter().map(|m| m.group).max().unwrap_or(0);
    for g in 1..=groups {
        let ours: Vec<usize> = (0..natural.len()).filter(|&i| natural[i].group == g).collect();
        let theirs: Vec<&PaperMode> = paper.iter().filter(|p| p.group == g).collect();
        let score: Vec<Vec<f64>> = ours.iter().map(|&i| theirs.iter().map(|p| assurance(system, &natural[i].shape, &p.shape)).collect()).collect();
        // Groups hold at most 5 modes: try every assignment (permutations of the paper's rows, or of
        // ours where the paper has fewer).
        let mut best: (f64, Vec<Option<usize>>) = (f64::NEG_INFINITY, vec![None; ours.len()]);
        let mut choice = vec![None; ours.len()];
        fn search(k: usize, used: &mut Vec<bool>, choice: &mut Vec<Option<usize>>, score: &[Vec<f64>], total: f64, best: &mut (f64, Vec<Option<usize>>)) {
            if k == choice.len() {
                if total > best.0 {
                    *best = (total, choice.clone());
                }
                return;
            }
            let free = used.iter().filter(|u| !**u).count();
            // Leave mode k without a row only if the rows left still fit the modes left.
            if free < choice.len() - k {
                choice[k] = None;
                search(k + 1, used, choice, score, total, best);
            }
            for j in 0..used.len() {
                if !used[j] {
                    used[j] = true;
                    choice[k] = Some(j);
                    search(k + 1, used, choice, score, total + score[k][j], best);
                    used[j] = false;
                }
            }
            choice[k] = None;
        }
        search(0, &mut vec![false; theirs.len()], &mut choice, &score, 0.0, &mut best);
        for (k, j) in best.1.into_iter().enumerate() {
            if let Some(j) = j.filter(|&j| score[k][j] >= SAME_MOTION) {
                paired[ours[k]] = Some(theirs[j]);
            }
        }
    }
    paired
}

/// φᵀCφ / (2ω) for a mass-normalised shape.
fn modal_damping_ratio(system: &System, mode: &NaturalMode) -> f64 {
    let phi = nalgebra::SVector::<f64, MAX_DOF>::from_column_slice(&mode.shape);
    (phi.transpose() * system.damping * phi)[(0, 0)] / (2.0 * mode.omega)
}

/// The natural modes with their identities, and the damped modes paired with them. Pairing:
/// within a group, the oscillatory damped modes sorted by |s| are paired by rank with the
/// undamped modes sorted by frequency; overdamped roots pair with nothing.
pub fn mode_table(system: &System) -> Result<ModeTable, ModelError> {
    let natural = natural_modes(system)?;
    let damped = damped_modes(system)?;
    Ok(identify(system, natural, damped))
}

/// [`mode_table`] from modes already computed.
pub fn identify(system: &System, natural: Vec<NaturalMode>, damped: Vec<DampedMode>) -> ModeTable {
    let model = system.model;
    // The paper's table names the modes of its car's groups; a car whose groups differ (a coupled
    // one) has other modes under the same ids, so none is compared with the table.
    let papers_groups = system.groups == crate::model::assembly::full_car_symbolic().groups;
    let order = orders(&natural, &|m| m.group, &|m| m.frequency_hz);
    let paper = if papers_groups { pair_with_paper(system, &natural) } else { vec![None; natural.len()] };
    // Overdamped roots rank after every oscillatory one and so pair with nothing.
    let damped_order = orders(&damped, &|d| d.group, &|d| if d.oscillatory { d.natural_frequency_hz } else { f64::INFINITY });
    let id = |group: usize, order: usize| format!("{group}.{order}");
    let modes: Vec<IdentifiedMode> = natural
        .into_iter()
        .zip(order)
        .zip(paper)
        .map(|((mode, order), paper)| {
            let energy_share = energy_shares(system, &mode.shape);
            let (first, name) = mode_name(model, &mode.shape, &energy_share);
            let id = id(mode.group, order);
            let paired = damped.iter().zip(&damped_order).find(|(d, &o)| d.oscillatory && d.group == mode.group && o == order).map(|(d, _)| d.clone());
            IdentifiedMode {
                order,
                label: format!("{id} {name}"),
                paper_frequency_hz: paper.map(|p| p.frequency_hz),
                paper_mode: paper.map(|p| p.id),
                modal_damping_ratio: modal_damping_ratio(system, &mode),
                dominant: model.coordinates[first].name,
                energy_share,
                name,
                id,
                damped: paired,
                mode,
            }
        })
        .collect();
    let damped = damped
        .into_iter()
        .zip(damped_order)
        .map(|(d, o)| {
            let paired = d.oscillatory && modes.iter().any(|m| m.mode.group == d.group && m.order == o);
            let mode = paired.then(|| id(d.group, o));
            (d, mode)
        })
        .collect();
    ModeTable { modes, damped, coordinates: system.n() }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::Parameters;

    #[test]
    fn the_papers_car_has_the_papers_ids_and_names() {
        let sys = System::new(&Parameters::default()).unwrap();
        let table = mode_table(&sys).unwrap();
        // Paper, section 3: 1.795, 3.869, 11.290, 11.446 Hz (group 1) and 2.129, 18.873, 18.904 Hz (group 2).
        for m in &table.modes {
            let paper = m.paper_frequency_hz.unwrap();
            assert!((m.mode.frequency_hz - paper).abs() / paper < 2e-3, "{} {} vs {paper}", m.id, m.mode.frequency_hz);
            assert_eq!(m.label, format!("{} {}", m.id, m.name));
            assert!((m.energy_share.iter().sum::<f64>() - 1.0).abs() < 1e-12);
        }
        let ids: Vec<&str> = table.modes.iter().map(|m| m.id.as_str()).collect();
        assert_eq!(ids, ["1.1", "2.1", "1.2", "1.3", "1.4", "2.2", "2.3"]);
        // The fundamental is mostly body bounce; the second bounce–pitch mode mostly pitch.
        assert_eq!(table.find(1, 1).unwrap().dominant, "x3");
        assert_eq!(table.find(1, 2).unwrap().dominant, "lambda");
        assert_eq!(table.find(2, 1).unwrap().name, "body roll");
        // The two axle-roll modes, 18.873 and 18.904 Hz: the axles roll against each other, then together.
        // With equal axles (m1 = m2, I1 = I2, k2 = k3) the opposed roll leaves the body still, so its
        // ω² is the closed form 2B²(k1 + k2)/I1 of one axle on its tyres and springs.
        let p = Parameters::default();
        let opposed = (2.0 * p.B * p.B * (p.k1 + p.k2) / p.I1).sqrt() / (2.0 * std::f64::consts::PI);
        assert!((table.find(2, 2).unwrap().mode.frequency_hz - opposed).abs() < 1e-9 * opposed);
        assert_eq!(table.find(2, 2).unwrap().name, "front and rear axle roll, in opposition");
        assert_eq!(table.find(2, 3).unwrap().name, "front and rear axle roll, in phase");
    }

    #[test]
    fn the_papers_values_pair_by_motion_not_by_rank() {
        // The paper's car: each mode takes its own id's row.
        let table = mode_table(&System::new(&Parameters::default()).unwrap()).unwrap();
        assert!(table.modes.iter().all(|m| m.paper_mode == Some(m.id.as_str())));
        let names: Vec<(&str, &str)> = paper_modes().iter().map(|p| (p.id, p.name.as_str())).collect();
        assert_eq!(names[..4], [("1.1", "body bounce"), ("1.2", "body pitch"), ("1.3", "front axle bounce"), ("1.4", "rear axle bounce")]);
        // A stiffer front spring (k2 = 60 000 N/m) lifts front axle bounce above rear axle bounce, so
        // 1.3 is the rear axle's: it takes the paper's rear value 11.446 Hz, 1.4 the front's 11.290 Hz.
        let stiff = Parameters { k2: 60000.0, ..Parameters::default() };
        let table = mode_table(&System::new(&stiff).unwrap()).unwrap();
        let rear = table.find(1, 3).unwrap();
        assert_eq!((rear.dominant, rear.paper_mode, rear.paper_frequency_hz), ("x2", Some("1.4"), Some(11.446)));
        let front = table.find(1, 4).unwrap();
        assert_eq!((front.dominant, front.paper_mode, front.paper_frequency_hz), ("x1", Some("1.3"), Some(11.290)));
        // Both of its axle rolls now move one axle each: neither is the paper's in-phase or opposed
        // roll, so neither takes a printed value.
        assert!([2, 3].iter().all(|&o| table.find(2, o).unwrap().paper_mode.is_none()));
        assert_eq!(table.find(2, 1).unwrap().paper_mode, Some("2.1"));
    }

    #[test]
    fn damped_modes_pair_by_rank_within_the_group() {
        // In the limit of light damping each root's |s| tends to its own mode's ω: with the
        // paper's dampers divided by 1000, every pair agrees to 0.1 %.
        let light = Parameters { c1: 0.1, c2: 2.0, c3: 2.0, ..Parameters::default() };
        let table = mode_table(&System::new(&light).unwrap()).unwrap();
        for m in &table.modes {
            let d = m.damped.as_ref().expect("every mode of the paper's car is underdamped");
            assert_eq!(d.group, m.mode.group);
            assert!((d.natural_frequency_hz - m.mode.frequency_hz).abs() / m.mode.frequency_hz < 1e-3, "{}", m.id);
        }
        // With the paper's damping the rule is by rank: ascending |s| within a group.
        let table = mode_table(&System::new(&Parameters::default()).unwrap()).unwrap();
        for g in [1, 2] {
            let paired: Vec<f64> = (1..).map_while(|o| table.find(g, o)).map(|m| m.damped.as_ref().unwrap().natural_frequency_hz).collect();
            assert!(paired.windows(2).all(|w| w[0] <= w[1]), "group {g}: {paired:?}");
        }
        for (d, id) in &table.damped {
            let m = table.modes.iter().find(|m| Some(&m.id) == id.as_ref()).unwrap();
            assert_eq!(m.damped.as_ref(), Some(d));
        }
    }

    #[test]
    fn overdamped_roots_pair_with_nothing() {
        // A tyre damper of 1e6 N·s/m makes the axle-hop roots overdamped.
        let p = Parameters { c1: 1e6, ..Parameters::default() };
        let sys = System::new(&p).unwrap();
        let table = mode_table(&sys).unwrap();
        let overdamped: Vec<_> = table.damped.iter().filter(|(d, _)| !d.oscillatory).collect();
        assert!(!overdamped.is_empty());
        assert!(overdamped.iter().all(|(_, id)| id.is_none()));
        let paired = table.damped.iter().filter(|(_, id)| id.is_some()).count();
        assert_eq!(paired, table.modes.iter().filter(|m| m.damped.is_some()).count());
    }

    #[test]
    fn modal_damping_ratio_agrees_with_the_state_space_roots_for_light_damping() {
        // Zero damping gives zero; for the paper's lightly damped car φᵀCφ/(2ω) is the first-order
        // estimate of ζ = −Re s/|s| from the state-space eigenvalues, an independent method.
        let sys = System::new(&Parameters { c1: 0.0, c2: 0.0, c3: 0.0, ..Parameters::default() }).unwrap();
        assert!(mode_table(&sys).unwrap().modes.iter().all(|m| m.modal_damping_ratio == 0.0));
        let sys = System::new(&Parameters { c1: 10.0, c2: 200.0, c3: 200.0, ..Parameters::default() }).unwrap();
        for m in &mode_table(&sys).unwrap().modes {
            let zeta = m.damped.as_ref().unwrap().damping_ratio;
            assert!((m.modal_damping_ratio - zeta).abs() < 0.05 * zeta + 1e-4, "{}: {} vs {zeta}", m.id, m.modal_damping_ratio);
        }
    }
}
