//! The independent reference of `tests/reference/fullcar_extended.py` (SymPy energies, Lagrange's
//! equations, SciPy's eigen-solver), read for the tests: natural frequencies, coupled sets and
//! static tyre loads per case, and every coefficient of the equations of motion with all the
//! extensions, as polynomials.

use crate::model::symbolic::{Poly, Symbol};

const TEXT: &str = include_str!("../../tests/reference/fullcar_extended.txt");

/// One line's values for a case, e.g. the frequencies of case "a".
pub fn case_numbers(kind: &str, case: &str) -> Vec<f64> {
    let line = case_line(kind, case);
    line.split(' ').map(|v| v.parse().unwrap_or_else(|_| panic!("reference {kind} {case}: {v}"))).collect()
}

/// The coupled sets of a case, by coordinate name.
pub fn case_groups(case: &str) -> Vec<Vec<String>> {
    case_line("groups", case).split('|').map(|g| g.split(',').map(str::to_string).collect()).collect()
}

fn case_line(kind: &str, case: &str) -> &'static str {
    let prefix = format!("{kind} {case} ");
    TEXT.lines().find_map(|l| l.strip_prefix(prefix.as_str())).unwrap_or_else(|| panic!("reference has no {kind} {case}"))
}

/// Entry (i, j) of matrix `key` ("M", "C", "K", "Ky", "Cy") of the car with every extension. The
/// terms whose symbols this build does not know are left out, with `known` false if any were.
pub fn term(key: &str, i: usize, j: usize) -> (Poly, bool) {
    let prefix = format!("term {key} {i} {j} ");
    let text = TEXT.lines().find_map(|l| l.strip_prefix(prefix.as_str())).unwrap_or_else(|| panic!("reference has no {key}[{i}][{j}]"));
    let mut poly = Poly::zero();
    let mut known = true;
    if text == "0" {
        return (poly, known);
    }
    'terms: for part in text.split(';') {
        let (coefficient, symbols) = part.split_once(':').expect("coefficient:symbols");
        let mut t = Poly::constant(coefficient.parse().expect("coefficient"));
        for factor in symbols.split(',').filter(|f| !f.is_empty()) {
            let (name, power) = factor.split_once('^').expect("symbol^power");
            let Some(symbol) = Symbol::named(name) else {
                known = false;
                continue 'terms;
            };
            for _ in 0..power.parse::<u32>().expect("power") {
                t = &t * &Poly::symbol(symbol);
            }
        }
        poly = &poly + &t;
    }
    (poly, known)
}
