//! Assembly of M, C, K and the input matrices Ky, Cy of M q̈ + C q̇ + K q = Ky y + Cy ẏ
//! (paper, eq. 8) from the model's element list, symbolically and numerically, and detection of
//! the decoupled groups from the matrices' structure.

use crate::model::{ElementKind, Extensions, Model, MAX_DOF, INPUTS};
use crate::model::params::{Parameters, PARAMETER_COUNT};
use crate::model::symbolic::Poly;
use nalgebra::{DMatrix, SMatrix};
use std::sync::OnceLock;

/// A matrix of polynomials, row-major.
pub type PolyMatrix = Vec<Vec<Poly>>;
/// Which elements contribute to each entry, row-major.
pub type Contributions = Vec<Vec<Vec<usize>>>;

/// The symbolic system: every entry as a polynomial over the parameters, with its contributors.
#[derive(Debug, Clone)]
pub struct SymbolicSystem {
    /// Mass matrix (from the kinetic energy).
    pub mass: PolyMatrix,
    /// Damping matrix (from the dissipation function).
    pub damping: PolyMatrix,
    /// Stiffness matrix (from the potential energy).
    pub stiffness: PolyMatrix,
    /// Input stiffness matrix, 7×4.
    pub input_stiffness: PolyMatrix,
    /// Input damping matrix, 7×4.
    pub input_damping: PolyMatrix,
    /// Elements contributing to each damping entry.
    pub damping_sources: Contributions,
    /// Elements contributing to each stiffness entry.
    pub stiffness_sources: Contributions,
    /// Elements contributing to each input-stiffness entry.
    pub input_stiffness_sources: Contributions,
    /// Elements contributing to each input-damping entry.
    pub input_damping_sources: Contributions,
    /// Bu, n×4: actuator a's column is its body corner's displacement row minus its axle end's,
    /// the virtual work of a force between them (`crate::analysis::control`).
    pub actuators: PolyMatrix,
    /// The decoupled groups: coordinate indices of each connected block, in order of first index.
    pub groups: Vec<Vec<usize>>,
}

fn zeros(rows: usize, cols: usize) -> PolyMatrix {
    vec![vec![Poly::zero(); cols]; rows]
}

fn no_sources(rows: usize, cols: usize) -> Contributions {
    vec![vec![Vec::new(); cols]; rows]
}

/// Derives the symbolic matrices from the model.
///
/// For an element of coefficient k and deflection δ = d·q + e·y, the energy ½kδ² contributes
/// k·dᵢdⱼ to Kᵢⱼ and, moved to the right-hand side, −k·dᵢeᵣ to Ky (the same for dampers with δ̇).
pub fn assemble_symbolic(model: &Model) -> SymbolicSystem {
    let n = model.coordinates.len();
    let mut mass = zeros(n, n);
    for (i, c) in model.coordinates.iter().enumerate() {
        mass[i][i] = Poly::param(c.inertia);
    }
    let mut damping = zeros(n, n);
    let mut stiffness = zeros(n, n);
    let mut input_stiffness = zeros(n, INPUTS);
    let mut input_damping = zeros(n, INPUTS);
    let mut damping_sources = no_sources(n, n);
    let mut stiffness_sources = no_sources(n, n);
    let mut input_stiffness_sources = no_sources(n, INPUTS);
    let mut input_damping_sources = no_sources(n, INPUTS);
    for (index, element) in model.elements.iter().enumerate() {
        let delta = element.deflection(model);
        let coefficient = Poly::param(element.coefficient);
        let (matrix, sources, input_matrix, input_sources) = match element.kind {
            ElementKind::Spring => (&mut stiffness, &mut stiffness_sources, &mut input_stiffness, &mut input_stiffness_sources),
            ElementKind::Damper => (&mut damping, &mut damping_sources, &mut input_damping, &mut input_damping_sources),
        };
        for i in 0..n {
            let di = &delta.coordinates[i];
            if di.is_zero() {
                continue;
            }
            let kdi = &coefficient * di;
            for j in 0..n {
                let dj = &delta.coordinates[j];
                if dj.is_zero() {
                    continue;
                }
                matrix[i][j] = &matrix[i][j] + &(&kdi * dj);
                sources[i][j].push(index);
            }
            for r in 0..INPUTS {
                let er = &delta.inputs[r];
                if er.is_zero() {
                    continue;
                }
                input_matrix[i][r] = &input_matrix[i][r] - &(&kdi * er);
                input_sources[i][r].push(index);
            }
        }
    }
    let groups = detect_groups(&[&mass, &damping, &stiffness]);
    let mut actuators = zeros(n, INPUTS);
    for (a, column) in (0..INPUTS).map(|a| (a, model.points[crate::model::points::body_corner(a)].displacement.minus(&model.points[crate::model::points::axle_end(a)].displacement))) {
        for (i, row) in actuators.iter_mut().enumerate() {
            row[a] = column.coordinates[i].clone();
        }
    }
    SymbolicSystem {
        actuators,
        mass,
        damping,
        stiffness,
        input_stiffness,
        input_damping,
        damping_sources,
        stiffness_sources,
        input_stiffness_sources,
        input_damping_sources,
        groups,
    }
}

/// The connected components of the coordinates, joined wherever an off-diagonal entry of any of
/// the given square matrices is not identically zero.
pub fn detect_groups(matrices: &[&PolyMatrix]) -> Vec<Vec<usize>> {
    let n = matrices.first().map_or(0, |m| m.len());
    let mut parent: Vec<usize> = (0..n).collect();
    fn find(parent: &mut [usize], i: usize) -> usize {
        let mut r = i;
        while parent[r] != r {
            r = parent[r];
        }
        parent[i] = r;
        r
    }
    for m in matrices {
        for i in 0..n {
            for j in 0..n {
                if i != j && !m[i][j].is_zero() {
                    let (a, b) = (find(&mut parent, i), find(&mut parent, j));
                    if a != b {
                        parent[a.max(b)] = a.min(b);
                    }
                }
            }
        }
    }
    let mut groups: Vec<Vec<usize>> = Vec::new();
    let mut root_of_group: Vec<usize> = Vec::new();
    for i in 0..n {
        let r = find(&mut parent, i);
        match root_of_group.iter().position(|&g| g == r) {
            Some(g) => groups[g].push(i),
            None => {
                root_of_group.push(r);
                groups.push(vec![i]);
            }
        }
    }
    groups
}

/// The connected components of the first `n` coordinates, joined wherever an off-diagonal entry
/// of any of the numeric matrices is not zero, in order of first index (as `detect_groups`).
pub fn numeric_groups(matrices: &[&Mat7], n: usize) -> Vec<Vec<usize>> {
    // Each coordinate's group label, merged by relabelling (n ≤ 8: no union-find needed).
    let mut label: [usize; MAX_DOF] = std::array::from_fn(|i| i);
    for m in matrices {
        for i in 0..n {
            for j in 0..n {
                if i != j && m[(i, j)] != 0.0 && label[i] != label[j] {
                    let (keep, drop) = (label[i].min(label[j]), label[i].max(label[j]));
                    for l in label.iter_mut().take(n) {
                        if *l == drop {
                            *l = keep;
                        }
                    }
                }
            }
        }
    }
    let mut groups: Vec<Vec<usize>> = Vec::new();
    let mut labels: Vec<usize> = Vec::new();
    for i in 0..n {
        match labels.iter().position(|&l| l == label[i]) {
            Some(g) => groups[g].push(i),
            None => {
                labels.push(label[i]);
                groups.push(vec![i]);
            }
        }
    }
    groups
}

/// The paper's model, assembled once.
pub fn full_car_symbolic() -> &'static SymbolicSystem {
    symbolic_for(Extensions::default())
}

/// The paper's model description, built once.
pub fn full_car_model() -> &'static Model {
    model_for(Extensions::default())
}

/// The model with the given extensions, built once for each set.
pub fn model_for(extensions: Extensions) -> &'static Model {
    static MODELS: [OnceLock<Model>; Extensions::COUNT] = [const { OnceLock::new() }; Extensions::COUNT];
    MODELS[extensions.index()].get_or_init(|| crate::model::full_car_with(extensions))
}

/// The symbolic system of the model with the given extensions, assembled once for each set.
pub fn symbolic_for(extensions: Extensions) -> &'static SymbolicSystem {
    static SYSTEMS: [OnceLock<SymbolicSystem>; Extensions::COUNT] = [const { OnceLock::new() }; Extensions::COUNT];
    SYSTEMS[extensions.index()].get_or_init(|| assemble_symbolic(model_for(extensions)))
}

/// A square matrix over the coordinates, MAX_DOF × MAX_DOF: a car's n × n matrix in its top-left
/// corner and zeros beyond (a fixed size keeps the analyses free of allocation).
pub type Mat7 = SMatrix<f64, MAX_DOF, MAX_DOF>;
/// The input matrices, MAX_DOF × 4, likewise padded.
pub type Mat7x4 = SMatrix<f64, MAX_DOF, INPUTS>;

/// The rows of the corners and the axle ends, and Bu, of a car.
#[derive(Debug, Clone, Copy)]
pub struct Kinematics {
    /// z_i = corner[i]·q, the body corner above wheel i.
    pub corner: [[f64; MAX_DOF]; INPUTS],
    /// u_i = axle[i]·q, the axle end above wheel i.
    pub axle: [[f64; MAX_DOF]; INPUTS],
    /// Bu's column i = corner[i] − axle[i]: the actuator's extension s_i = z_i − u_i.
    pub bu: [[f64; MAX_DOF]; INPUTS],
}

impl Kinematics {
    /// The car's corner and axle-end rows.
    pub fn of(system: &System) -> Kinematics {
        let corner = std::array::from_fn(|r| system.point_row(crate::model::points::body_corner(r)));
        let axle = std::array::from_fn(|r| system.point_row(crate::model::points::axle_end(r)));
        let bu = std::array::from_fn(|r: usize| std::array::from_fn(|i| corner[r][i] - axle[r][i]));
        Kinematics { corner, axle, bu }
    }
}

/// The actuators' linear feedback F = −Gq q − Gv q̇ with their kinematics: designed by the
/// controllers (`crate::analysis::control`), carried by the closed-loop car (`System::with_feedback`).
#[derive(Debug, Clone, PartialEq)]
pub struct Feedback {
    /// Bu's columns, one per actuator (corner, in wheel order y1…y4), over the coordinates.
    pub bu: [[f64; MAX_DOF]; INPUTS],
    /// Gq: each actuator's row over the displacements.
    pub gain_q: [[f64; MAX_DOF]; INPUTS],
    /// Gv: each actuator's row over the velocities.
    pub gain_v: [[f64; MAX_DOF]; INPUTS],
}

impl Feedback {
    /// The actuators' forces at one state, N.
    pub fn forces(&self, q: &[f64], v: &[f64]) -> [f64; INPUTS] {
        std::array::from_fn(|a| -(0..q.len()).map(|i| self.gain_q[a][i] * q[i] + self.gain_v[a][i] * v[i]).sum::<f64>())
    }
}

/// The numeric system for one parameter set.
#[derive(Debug, Clone)]
pub struct System {
    /// Mass matrix M.
    pub mass: Mat7,
    /// Damping matrix C.
    pub damping: Mat7,
    /// Stiffness matrix K.
    pub stiffness: Mat7,
    /// Input stiffness Ky.
    pub input_stiffness: Mat7x4,
    /// Input damping Cy.
    pub input_damping: Mat7x4,
    /// The stiffness of the equations of motion: K, plus Bu·Gq where actuators feed back the
    /// displacements (`with_feedback`). Every response reads it; the modes and energies read K.
    pub loop_stiffness: Mat7,
    /// The damping of the equations of motion: C, plus Bu·Gv where actuators feed back the velocities.
    pub loop_damping: Mat7,
    /// The actuators' linear feedback F = −Gq q − Gv q̇, where the car is controlled.
    pub feedback: Option<Box<Feedback>>,
    /// The decoupled groups (coordinate indices) of the equations of motion.
    pub groups: Vec<Vec<usize>>,
    /// The parameters it was built from.
    pub params: Parameters,
    /// The extensions its parameters switch on.
    pub extensions: Extensions,
    /// Its model description (the paper's car with those extensions).
    pub model: &'static Model,
    /// Its symbolic matrices.
    pub symbolic: &'static SymbolicSystem,
}

fn evaluate<const R: usize, const C: usize>(m: &PolyMatrix, values: &[f64; PARAMETER_COUNT]) -> SMatrix<f64, R, C> {
    SMatrix::<f64, R, C>::from_fn(|i, j| m.get(i).and_then(|row| row.get(j)).map_or(0.0, |p| p.eval_values(values)))
}

impl System {
    /// Evaluates the symbolic matrices of the full car, with the extensions its parameters switch
    /// on, for validated parameters.
    ///
    /// The paper's car (section 2): M holds the masses and inertias on its diagonal in the
    /// coordinates' order x1, x2, x3, λ, γ1, γ2, γ, and eq. (1)'s x1 coefficient is 2(k1 + k2).
    ///
    /// ```
    /// use fullcar::{Parameters, System};
    /// let car = System::new(&Parameters::default()).unwrap();
    /// // m1, m2, m3 (kg); I4 the body's pitch, I1, I2 the axles' roll, I3 the body's roll (kg·m²).
    /// let diagonal: Vec<f64> = (0..car.n()).map(|i| car.mass[(i, i)]).collect();
    /// assert_eq!(diagonal, [100.0, 100.0, 1000.0, 1000.0, 20.0, 20.0, 500.0]);
    /// // k1 = 2×10⁵ N/m, k2 = 0.5×10⁵ N/m.
    /// assert_eq!(car.stiffness[(0, 0)], 2.0 * (2.0e5 + 0.5e5));
    /// ```
    pub fn new(params: &Parameters) -> Result<System, crate::ModelError> {
        params.validate()?;
        let extensions = Extensions::of(params);
        let s = symbolic_for(extensions);
        let v = params.values();
        let (damping, stiffness) = (evaluate(&s.damping, &v), evaluate(&s.stiffness, &v));
        Ok(System {
            mass: evaluate(&s.mass, &v),
            damping,
            stiffness,
            input_stiffness: evaluate(&s.input_stiffness, &v),
            input_damping: evaluate(&s.input_damping, &v),
            loop_stiffness: stiffness,
            loop_damping: damping,
            feedback: None,
            groups: s.groups.clone(),
            params: *params,
            extensions,
            model: model_for(extensions),
            symbolic: s,
        })
    }

    /// The number of coordinates this car has (7, or 8 with the seat).
    pub fn n(&self) -> usize {
        self.model.coordinates.len()
    }

    /// Numeric row of a point's vertical displacement over the coordinates (a body corner, an
    /// axle end: `crate::model::points`).
    pub fn point_row(&self, point: usize) -> [f64; MAX_DOF] {
        let values = self.params.values();
        let mut row = [0.0; MAX_DOF];
        for (i, c) in self.model.points[point].displacement.coordinates.iter().enumerate() {
            row[i] = c.eval_values(&values);
        }
        row
    }

    /// The same car with actuators at its corners feeding back its motion, F = −Gq q − Gv q̇:
    /// its equations of motion gain Bu·Gq and Bu·Gv (Bu's column i the corner's kinematic row
    /// minus the axle end's), and its groups are those of the closed loop. The passive matrices,
    /// which the modes and energies read, stay as they are.
    pub fn with_feedback(&self, feedback: Feedback) -> System {
        let n = self.n();
        let bu = feedback.bu;
        let mut added_stiffness = Mat7::zeros();
        let mut added_damping = Mat7::zeros();
        for i in 0..n {
            for j in 0..n {
                for (a, column) in bu.iter().enumerate() {
                    added_stiffness[(i, j)] += column[i] * feedback.gain_q[a][j];
                    added_damping[(i, j)] += column[i] * feedback.gain_v[a][j];
                }
            }
        }
        // A gain computed numerically (LQR) for a symmetric car is symmetric only to rounding: its
        // terms between the passive car's groups are then some 1e-15 of its others. Below 1e-9 of
        // them they are that rounding, and are dropped, so that the closed loop keeps the groups
        // its physics keeps; a controller that does join them (an asymmetric law) is far above.
        let group_of = |i: usize| self.groups.iter().position(|g| g.contains(&i));
        for added in [&mut added_stiffness, &mut added_damping] {
            let largest = added.amax();
            for i in 0..n {
                for j in 0..n {
                    if group_of(i) != group_of(j) && added[(i, j)].abs() <= 1e-9 * largest {
                        added[(i, j)] = 0.0;
                    }
                }
            }
        }
        let loop_stiffness = self.stiffness + added_stiffness;
        let loop_damping = self.damping + added_damping;
        let groups = numeric_groups(&[&self.mass, &loop_damping, &loop_stiffness], n);
        System { loop_stiffness, loop_damping, feedback: Some(Box::new(feedback)), groups, ..self.clone() }
    }

    /// This car's n × n part of a padded matrix.
    pub fn square(&self, m: &Mat7) -> DMatrix<f64> {
        let n = self.n();
        DMatrix::from_fn(n, n, |i, j| m[(i, j)])
    }

    /// The square sub-block of a padded matrix on the given coordinates.
    pub fn block(m: &Mat7, idx: &[usize]) -> DMatrix<f64> {
        DMatrix::from_fn(idx.len(), idx.len(), |i, j| m[(idx[i], idx[j])])
    }

    /// The rows of a padded input matrix on the given coordinates.
    pub fn input_block(m: &Mat7x4, idx: &[usize]) -> DMatrix<f64> {
        DMatrix::from_fn(idx.len(), INPUTS, |i, j| m[(idx[i], j)])
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::symbolic::Poly;

    fn s(n: &str) -> Poly {
        Poly::param(n)
    }
    fn prod(f: f64, names: &[&str]) -> Poly {
        names.iter().fold(Poly::constant(f), |acc, n| &acc * &s(n))
    }
    fn sum(parts: &[Poly]) -> Poly {
        parts.iter().fold(Poly::zero(), |acc, p| &acc + p)
    }

    /// The paper's K(1) (eq. 12) and K(2) (eq. 17), transcribed from the printed text.
    fn paper_stiffness() -> Vec<Vec<Poly>> {
        let z = Poly::zero;
        let g1 = vec![
            vec![sum(&[prod(2.0, &["k1"]), prod(2.0, &["k2"])]), z(), prod(-2.0, &["k2"]), prod(-2.0, &["k2", "L1"])],
            vec![z(), sum(&[prod(2.0, &["k1"]), prod(2.0, &["k3"])]), prod(-2.0, &["k3"]), prod(2.0, &["k3", "L2"])],
            vec![prod(-2.0, &["k2"]), prod(-2.0, &["k3"]), sum(&[prod(2.0, &["k2"]), prod(2.0, &["k3"])]), sum(&[prod(2.0, &["k2", "L1"]), prod(-2.0, &["k3", "L2"])])],
            vec![prod(-2.0, &["k2", "L1"]), prod(2.0, &["k3", "L2"]), sum(&[prod(2.0, &["k2", "L1"]), prod(-2.0, &["k3", "L2"])]), sum(&[prod(2.0, &["k2", "L1", "L1"]), prod(2.0, &["k3", "L2", "L2"])])],
        ];
        let g2 = vec![
            vec![sum(&[prod(2.0, &["k1", "B", "B"]), prod(2.0, &["k2", "B", "B"])]), z(), prod(-2.0, &["k2", "B", "B"])],
            vec![z(), sum(&[prod(2.0, &["k1", "B", "B"]), prod(2.0, &["k3", "B", "B"])]), prod(-2.0, &["k3", "B", "B"])],
            vec![prod(-2.0, &["k2", "B", "B"]), prod(-2.0, &["k3", "B", "B"]), sum(&[prod(2.0, &["k2", "B", "B"]), prod(2.0, &["k3", "B", "B"])])],
        ];
        let mut k = vec![vec![Poly::zero(); 7]; 7];
        for i in 0..4 {
            for j in 0..4 {
                k[i][j] = g1[i][j].clone();
            }
        }
        for i in 0..3 {
            for j in 0..3 {
                k[4 + i][4 + j] = g2[i][j].clone();
            }
        }
        k
    }

    /// Renames k→c in a polynomial matrix: the paper's C (eqs. 11, 16) has K's form.
    fn k_to_c(m: &[Vec<Poly>]) -> Vec<Vec<Poly>> {
        let map = [("k1", "c1"), ("k2", "c2"), ("k3", "c3")];
        let rename = |p: &Poly| {
            let mut out = Poly::zero();
            for (mono, coef) in p.terms() {
                let mut t = Poly::constant(*coef);
                for sym in 0..16u8 {
                    let symbol = crate::model::symbolic::Symbol(sym);
                    let name = map.iter().find(|(k, _)| *k == symbol.name()).map_or(symbol.name(), |(_, c)| c);
                    for _ in 0..mono.power(symbol) {
                        t = &t * &s(name);
                    }
                }
                out = &out + &t;
            }
            out
        };
        m.iter().map(|row| row.iter().map(rename).collect()).collect()
    }

    #[test]
    fn stiffness_and_damping_equal_the_papers_eqs_11_12_16_17() {
        let sys = full_car_symbolic();
        let paper_k = paper_stiffness();
        assert_eq!(sys.stiffness, paper_k);
        assert_eq!(sys.damping, k_to_c(&paper_k));
    }

    #[test]
    fn mass_matrix_equals_eqs_10_and_15() {
        let sys = full_car_symbolic();
        let diag = ["m1", "m2", "m3", "I4", "I1", "I2", "I3"];
        for i in 0..7 {
            for j in 0..7 {
                let expected = if i == j { s(diag[i]) } else { Poly::zero() };
                assert_eq!(sys.mass[i][j], expected, "M[{i}][{j}]");
            }
        }
    }

    #[test]
    fn input_matrices_match_eqs_1_to_4_and_14() {
        // Eq. (14): x1 row k1(y1 + y2), x2 row k1(y3 + y4); eqs. (2), (4): −k1B(y1 − y2), −k1B(y3 − y4).
        let sys = full_car_symbolic();
        let k1 = s("k1");
        let k1b = prod(1.0, &["k1", "B"]);
        let expected = [
            [k1.clone(), k1.clone(), Poly::zero(), Poly::zero()],
            [Poly::zero(), Poly::zero(), k1.clone(), k1.clone()],
            [Poly::zero(), Poly::zero(), Poly::zero(), Poly::zero()],
            [Poly::zero(), Poly::zero(), Poly::zero(), Poly::zero()],
            [-&k1b, k1b.clone(), Poly::zero(), Poly::zero()],
            [Poly::zero(), Poly::zero(), -&k1b, k1b.clone()],
            [Poly::zero(), Poly::zero(), Poly::zero(), Poly::zero()],
        ];
        for i in 0..7 {
            for r in 0..4 {
                assert_eq!(sys.input_stiffness[i][r], expected[i][r], "Ky[{i}][{r}]");
            }
        }
    }

    #[test]
    fn groups_are_detected_from_the_matrices() {
        assert_eq!(full_car_symbolic().groups, vec![vec![0, 1, 2, 3], vec![4, 5, 6]]);
    }

    #[test]
    fn springs_at_another_track_couple_the_groups() {
        // Move the front-right body corner's lateral arm: the roll/bounce decoupling must break.
        let mut model = crate::model::full_car();
        let corner = crate::model::points::body_corner(0);
        model.points[corner].displacement.coordinates[6] = Poly::constant(-0.5);
        let sys = assemble_symbolic(&model);
        assert_eq!(sys.groups.len(), 1);
    }

    #[test]
    fn extended_matrices_equal_the_independent_sympy_derivation_term_by_term() {
        // tests/reference/fullcar_extended.py derives M, C, K, Ky, Cy from the energies with every
        // extension; the terms of extensions this model lacks are left out of the comparison.
        let all = Extensions { front_bar: true, rear_bar: true, offset: true, seat: true, seat_ahead: true, seat_aside: true };
        let sys = symbolic_for(all);
        let n = model_for(all).coordinates.len();
        for (key, matrix, columns) in [("M", &sys.mass, n), ("C", &sys.damping, n), ("K", &sys.stiffness, n), ("Ky", &sys.input_stiffness, INPUTS), ("Cy", &sys.input_damping, INPUTS)] {
            for i in 0..n {
                for j in 0..columns {
                    let (expected, _) = crate::model::reference::term(key, i, j);
                    assert_eq!(matrix[i][j], expected, "{key}[{i}][{j}]: {} against the reference {}", matrix[i][j].text(), expected.text());
                }
            }
        }
    }

    #[test]
    fn bars_keep_the_two_groups_and_the_offset_couples_them() {
        let groups = |p: Parameters| System::new(&p).unwrap().groups;
        let paper = groups(Parameters::default());
        assert_eq!(groups(Parameters { kr1: 20_000.0, kr2: 10_000.0, ..Parameters::default() }), paper);
        assert_eq!(groups(Parameters { e: 0.1, ..Parameters::default() }), vec![(0..7).collect::<Vec<_>>()]);
        // The reference finds the same sets from its own matrices.
        assert_eq!(crate::model::reference::case_groups("a").len(), 2);
        assert_eq!(crate::model::reference::case_groups("c").len(), 1);
        // With every extension at zero the model is the paper's, entry by entry.
        assert_eq!(symbolic_for(Extensions::of(&Parameters::default())).stiffness, full_car_symbolic().stiffness);
    }

    #[test]
    fn numeric_matrices_are_symmetric_and_evaluate_the_symbolic_ones() {
        let p = Parameters::default();
        let sys = System::new(&p).unwrap();
        assert!((sys.stiffness - sys.stiffness.transpose()).abs().max() < 1e-9);
        assert!((sys.damping - sys.damping.transpose()).abs().max() < 1e-9);
        assert_eq!(sys.n(), 7);
        // eq. (12), entry (4,4): 2(k2 L1² + k3 L2²)
        let expected = 2.0 * (p.k2 * p.L1 * p.L1 + p.k3 * p.L2 * p.L2);
        assert!((sys.stiffness[(3, 3)] - expected).abs() < 1e-6);
        assert!(sys.square(&sys.stiffness).cholesky().is_some(), "K is positive definite");
        assert!(sys.square(&sys.mass).cholesky().is_some(), "M is positive definite");
    }
}
