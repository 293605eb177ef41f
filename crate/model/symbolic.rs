//! A small polynomial type over the parameter symbols: sums of coefficient × product of symbols,
//! with like terms collected, and display that factors out common factors as the paper does,
//! e.g. `2(k_1 + k_2)B^2`.

use crate::model::params::{Parameters, PARAMETER_COUNT, PARAMETER_NAMES};
use std::cmp::Ordering;
use std::collections::BTreeMap;
use std::ops::{Add, Mul, Neg, Sub};

/// LaTeX of each parameter symbol, in the order of `PARAMETER_NAMES` (the parameter table's column).
pub const SYMBOL_LATEX: [&str; PARAMETER_COUNT] = crate::model::params::PARAMETER_LATEX;

/// A parameter symbol, by its index in `PARAMETER_NAMES`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub struct Symbol(pub u8);

impl Symbol {
    /// The symbol of the named parameter; `None` for an unknown name.
    pub fn named(name: &str) -> Option<Symbol> {
        PARAMETER_NAMES.iter().position(|&n| n == name).map(|i| Symbol(i as u8))
    }
    /// The paper's name, as used in JS and in URLs.
    pub fn name(self) -> &'static str {
        PARAMETER_NAMES[self.0 as usize]
    }
    /// LaTeX of the symbol.
    pub fn latex(self) -> &'static str {
        SYMBOL_LATEX[self.0 as usize]
    }
}

/// A product of symbols with exponents.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub struct Monomial {
    powers: [u8; PARAMETER_COUNT],
}

impl Monomial {
    /// The monomial 1.
    pub fn one() -> Self {
        Monomial::default()
    }
    /// A single symbol.
    pub fn symbol(s: Symbol) -> Self {
        let mut m = Monomial::default();
        m.powers[s.0 as usize] = 1;
        m
    }
    /// Product of two monomials.
    pub fn times(&self, other: &Monomial) -> Self {
        let mut m = *self;
        for i in 0..PARAMETER_COUNT {
            m.powers[i] = m.powers[i].saturating_add(other.powers[i]);
        }
        m
    }
    /// Whether this is the monomial 1.
    pub fn is_one(&self) -> bool {
        self.powers.iter().all(|&p| p == 0)
    }
    /// Exponent of a symbol.
    pub fn power(&self, s: Symbol) -> u8 {
        self.powers[s.0 as usize]
    }
    /// The symbols with multiplicity, in parameter order: the sort key and the display order.
    fn sequence(&self) -> Vec<u8> {
        let mut v = Vec::new();
        for (i, &p) in self.powers.iter().enumerate() {
            for _ in 0..p {
                v.push(i as u8);
            }
        }
        v
    }
    /// Greatest common divisor of two monomials.
    fn gcd(&self, other: &Monomial) -> Monomial {
        let mut m = Monomial::default();
        for i in 0..PARAMETER_COUNT {
            m.powers[i] = self.powers[i].min(other.powers[i]);
        }
        m
    }
    /// This monomial divided by a divisor of it.
    fn divided_by(&self, d: &Monomial) -> Monomial {
        let mut m = *self;
        for i in 0..PARAMETER_COUNT {
            m.powers[i] -= d.powers[i];
        }
        m
    }
    /// Value for the given parameter values.
    pub fn eval(&self, values: &[f64; PARAMETER_COUNT]) -> f64 {
        let mut r = 1.0;
        for (i, &p) in self.powers.iter().enumerate() {
            for _ in 0..p {
                r *= values[i];
            }
        }
        r
    }
    fn write(&self, out: &mut String, style: Style) {
        let mut first = true;
        for (i, &p) in self.powers.iter().enumerate() {
            if p == 0 {
                continue;
            }
            match style {
                Style::Latex => {
                    out.push_str(SYMBOL_LATEX[i]);
                    if p > 1 {
                        out.push_str(&format!("^{{{p}}}"));
                    }
                }
                Style::Text => {
                    if !first {
                        out.push('*');
                    }
                    out.push_str(PARAMETER_NAMES[i]);
                    if p > 1 {
                        out.push_str(&format!("^{p}"));
                    }
                }
            }
            first = false;
        }
    }
}

impl Ord for Monomial {
    fn cmp(&self, other: &Self) -> Ordering {
        self.sequence().cmp(&other.sequence())
    }
}
impl PartialOrd for Monomial {
    fn partial_cmp(&self, other: &Self) -> Option<Ordering> {
        Some(self.cmp(other))
    }
}

/// Output notation.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Style {
    /// LaTeX, e.g. `2(k_1 + k_2)B^{2}`.
    Latex,
    /// Plain text, e.g. `2*(k1 + k2)*B^2`.
    Text,
}

/// A polynomial: a map from monomial to non-zero coefficient.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Poly {
    terms: BTreeMap<Monomial, f64>,
}

/// A coefficient that a sum brings within this of zero, relative to the larger of 1 and the term
/// added, is dropped as cancelled. The model's coefficients are small integers and ±1 lever
/// signs, so only exact cancellation (as between the left and right sides) reaches it.
const CANCEL: f64 = 1e-12;

impl Poly {
    /// The zero polynomial.
    pub fn zero() -> Self {
        Poly::default()
    }
    /// A constant.
    pub fn constant(c: f64) -> Self {
        Poly::term(c, Monomial::one())
    }
    /// A single symbol.
    pub fn symbol(s: Symbol) -> Self {
        Poly::term(1.0, Monomial::symbol(s))
    }
    /// The named parameter as a polynomial. Panics on an unknown name; only for model tables.
    pub fn param(name: &str) -> Self {
        Poly::symbol(Symbol::named(name).expect("model tables use known parameter names"))
    }
    /// coefficient × monomial.
    pub fn term(c: f64, m: Monomial) -> Self {
        let mut p = Poly::zero();
        p.add_term(m, c);
        p
    }
    fn add_term(&mut self, m: Monomial, c: f64) {
        let entry = self.terms.entry(m).or_insert(0.0);
        *entry += c;
        if entry.abs() <= CANCEL * c.abs().max(1.0) {
            self.terms.remove(&m);
        }
    }
    /// Whether the polynomial is identically zero.
    pub fn is_zero(&self) -> bool {
        self.terms.is_empty()
    }
    /// The terms, in display order.
    pub fn terms(&self) -> impl Iterator<Item = (&Monomial, &f64)> {
        self.terms.iter()
    }
    /// Value for the given parameters.
    pub fn eval(&self, p: &Parameters) -> f64 {
        self.eval_values(&p.values())
    }
    /// Value for parameter values in the paper's order.
    pub fn eval_values(&self, values: &[f64; PARAMETER_COUNT]) -> f64 {
        self.terms.iter().map(|(m, c)| c * m.eval(values)).sum()
    }
    /// Multiplies by a number.
    pub fn scale(&self, k: f64) -> Self {
        let mut p = Poly::zero();
        for (m, c) in &self.terms {
            p.add_term(*m, c * k);
        }
        p
    }

    /// LaTeX with the common factor taken out: `2(k_1 + k_2)B^{2}`.
    pub fn latex(&self) -> String {
        self.render(Style::Latex)
    }
    /// Plain text with the common factor taken out: `2*(k1 + k2)*B^2`.
    pub fn text(&self) -> String {
        self.render(Style::Text)
    }

    /// Renders with factoring: sign, integer content and common monomial are taken out front,
    /// the remaining sum in parentheses, then the common symbols (the paper's `2(k_1 + k_2)B^2`).
    pub fn render(&self, style: Style) -> String {
        if self.terms.is_empty() {
            return "0".to_string();
        }
        let monomials: Vec<&Monomial> = self.terms.keys().collect();
        let mut common = *monomials[0];
        for m in &monomials[1..] {
            common = common.gcd(m);
        }
        let coefficients: Vec<f64> = self.terms.values().copied().collect();
        let all_negative = coefficients.iter().all(|&c| c < 0.0);
        let sign = if all_negative { -1.0 } else { 1.0 };
        let content = numeric_content(&coefficients);
        let mut out = String::new();
        if all_negative {
            out.push('-');
        }
        let single = self.terms.len() == 1;
        if single {
            let (m, c) = self.terms.iter().next().map(|(m, c)| (*m, *c)).unwrap_or_default();
            write_coefficient(&mut out, (c * sign).abs(), m.is_one(), style);
            m.write(&mut out, style);
            return out;
        }
        let factor = content;
        let has_prefix = (factor - 1.0).abs() > 1e-12;
        if has_prefix {
            out.push_str(&format_number(factor));
            if style == Style::Text {
                out.push('*');
            }
        }
        out.push('(');
        let mut first = true;
        for (m, c) in &self.terms {
            let reduced = m.divided_by(&common);
            let value = c * sign / factor;
            if first {
                if value < 0.0 {
                    out.push('-');
                }
            } else {
                out.push_str(if value < 0.0 { " - " } else { " + " });
            }
            write_coefficient(&mut out, value.abs(), reduced.is_one(), style);
            reduced.write(&mut out, style);
            first = false;
        }
        out.push(')');
        if !common.is_one() {
            if style == Style::Text {
                out.push('*');
            }
            common.write(&mut out, style);
        }
        out
    }
}

/// Writes |c| before a monomial: nothing for 1 unless the monomial is 1 as well.
fn write_coefficient(out: &mut String, c: f64, monomial_is_one: bool, style: Style) {
    if (c - 1.0).abs() < 1e-12 && !monomial_is_one {
        return;
    }
    out.push_str(&format_number(c));
    if !monomial_is_one && style == Style::Text {
        out.push('*');
    }
}

/// The greatest common integer divisor of coefficients that are all integers, else 1.
fn numeric_content(c: &[f64]) -> f64 {
    let integral = c.iter().all(|x| (x - x.round()).abs() < 1e-9 && x.abs() < 1e15);
    if !integral {
        return 1.0;
    }
    let mut g: u64 = 0;
    for x in c {
        g = gcd(g, x.round().abs() as u64);
    }
    if g == 0 {
        1.0
    } else {
        g as f64
    }
}

fn gcd(a: u64, b: u64) -> u64 {
    if b == 0 {
        a
    } else {
        gcd(b, a % b)
    }
}

/// Formats a coefficient: integers without a decimal point, others with up to 6 significant digits.
pub fn format_number(x: f64) -> String {
    if (x - x.round()).abs() < 1e-9 && x.abs() < 1e15 {
        format!("{}", x.round() as i64)
    } else {
        let s = crate::numfmt::fixed(x, 6);
        s.trim_end_matches('0').trim_end_matches('.').to_string()
    }
}

impl Add for &Poly {
    type Output = Poly;
    fn add(self, rhs: &Poly) -> Poly {
        let mut p = self.clone();
        for (m, c) in &rhs.terms {
            p.add_term(*m, *c);
        }
        p
    }
}
impl Sub for &Poly {
    type Output = Poly;
    fn sub(self, rhs: &Poly) -> Poly {
        self + &(-rhs)
    }
}
impl Neg for &Poly {
    type Output = Poly;
    fn neg(self) -> Poly {
        self.scale(-1.0)
    }
}
impl Mul for &Poly {
    type Output = Poly;
    fn mul(self, rhs: &Poly) -> Poly {
        let mut p = Poly::zero();
        for (ma, ca) in &self.terms {
            for (mb, cb) in &rhs.terms {
                p.add_term(ma.times(mb), ca * cb);
            }
        }
        p
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn s(n: &str) -> Poly {
        Poly::param(n)
    }

    #[test]
    fn collects_like_terms_and_cancels() {
        let k1 = s("k1");
        let k2 = s("k2");
        let p = &(&k1 + &k2) + &(&k1 - &k2);
        assert_eq!(p, k1.scale(2.0));
        assert!((&k1 - &k1).is_zero());
    }

    #[test]
    fn factors_like_the_paper() {
        let b2 = &s("B") * &s("B");
        let p = &(&s("k1").scale(2.0) * &b2) + &(&s("k2").scale(2.0) * &b2);
        assert_eq!(p.latex(), "2(k_1 + k_2)B^{2}");
        assert_eq!(p.text(), "2*(k1 + k2)*B^2");
        let q = &(&s("k2") * &s("L1")).scale(2.0) - &(&s("k3") * &s("L2")).scale(2.0);
        assert_eq!(q.latex(), "2(k_2L_1 - k_3L_2)");
        let r = (&s("k2") * &s("L1")).scale(-2.0);
        assert_eq!(r.latex(), "-2k_2L_1");
        assert_eq!(Poly::constant(1.0).latex(), "1");
        assert_eq!(Poly::zero().latex(), "0");
        let n = &s("k2").scale(-2.0) - &s("k3").scale(2.0);
        assert_eq!(n.latex(), "-2(k_2 + k_3)");
    }

    #[test]
    fn evaluates() {
        let p = Parameters::default();
        let e = &(&s("k2") * &s("L1")).scale(2.0) - &(&(&s("k3") * &s("L2")) * &s("L2")).scale(3.0);
        let expected = 2.0 * p.k2 * p.L1 - 3.0 * p.k3 * p.L2 * p.L2;
        assert!((e.eval(&p) - expected).abs() < 1e-9);
    }
}
