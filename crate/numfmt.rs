//! Numbers in messages. Rust's own float formatting (`{}`, `{:e}`, `{:.3}` on an `f64`) brings about
//! 19 KiB of digit-generation code into the wasm module; messages need much less. These three
//! writers cover every message of the solver:
//!
//! - [`number`]: the shortest digits that read back as the same `f64`, laid out as JavaScript's
//!   `Number#toString` does (`0.1`, `1500`, `1e-9`, `1e+21`), so an error echoes a JS caller's value
//!   as they wrote it;
//! - [`exponential`]: a number to some significant digits in exponent form (`1.2346e-3`, `1e12`);
//! - [`fixed`]: a number to a fixed count of decimals (`18.904`).
//!
//! The digits are exact: a double is a dyadic rational m·2^e, whose decimal expansion is finite and
//! is computed here with a small big-integer; rounding and the shortest-digits search work on that
//! expansion (the shortest digits are the fewest that fall inside the interval of reals that
//! round to the double).

/// A non-negative decimal: int(digits) · 10^exp, digits most significant first, no leading zeros
/// (zero is an empty digit list).
#[derive(Clone, Debug, PartialEq)]
struct Decimal {
    digits: Vec<u8>,
    exp: i32,
}

impl Decimal {
    /// The exponent of the leading digit.
    fn lead(&self) -> i32 {
        self.digits.len() as i32 - 1 + self.exp
    }

    fn trim(mut self) -> Self {
        while self.digits.last() == Some(&0) {
            self.digits.pop();
            self.exp += 1;
        }
        self
    }

    /// Rounded (half up) to a multiple of 10^at.
    fn round_at(&self, at: i32) -> Decimal {
        if self.exp >= at || self.digits.is_empty() {
            return self.clone();
        }
        let drop = (at - self.exp) as usize;
        if drop > self.digits.len() {
            return Decimal { digits: Vec::new(), exp: 0 };
        }
        let keep = self.digits.len() - drop;
        let mut digits = self.digits[..keep].to_vec();
        if self.digits[keep] >= 5 {
            let mut i = keep;
            loop {
                if i == 0 {
                    digits.insert(0, 1);
                    break;
                }
                i -= 1;
                if digits[i] == 9 {
                    digits[i] = 0;
                } else {
                    digits[i] += 1;
                    break;
                }
            }
        }
        Decimal { digits, exp: at }.trim()
    }

    /// The two multiples of 10^at around this value, nearer first (a tie goes to the even
    /// last digit, as JavaScript's Number#toString chooses); one if the value is such a multiple.
    fn brackets_at(&self, at: i32) -> Vec<Decimal> {
        if self.exp >= at || self.digits.is_empty() {
            return vec![self.clone()];
        }
        let drop = (at - self.exp) as usize;
        let (kept, dropped): (Vec<u8>, &[u8]) = if drop >= self.digits.len() {
            (Vec::new(), &self.digits[..])
        } else {
            (self.digits[..self.digits.len() - drop].to_vec(), &self.digits[self.digits.len() - drop..])
        };
        // The dropped part against half a unit at `at`: below, exactly half, or above.
        let below_half = if drop > self.digits.len() {
            std::cmp::Ordering::Less
        } else {
            match dropped[0].cmp(&5) {
                std::cmp::Ordering::Equal if dropped[1..].iter().all(|&d| d == 0) => std::cmp::Ordering::Equal,
                std::cmp::Ordering::Equal => std::cmp::Ordering::Greater,
                other => other,
            }
        };
        let down = Decimal { digits: kept, exp: at }.trim();
        let up = Decimal { digits: down.digits.clone(), exp: down.exp }.plus_unit_at(at);
        let even_down = down.digit_at(at).is_multiple_of(2);
        match below_half {
            std::cmp::Ordering::Less => vec![down, up],
            std::cmp::Ordering::Greater => vec![up, down],
            std::cmp::Ordering::Equal if even_down => vec![down, up],
            std::cmp::Ordering::Equal => vec![up, down],
        }
    }

    /// The digit at position 10^at (0 where there is none).
    fn digit_at(&self, at: i32) -> u8 {
        let index = self.lead() - at;
        if self.digits.is_empty() || index < 0 {
            0
        } else {
            self.digits.get(index as usize).copied().unwrap_or(0)
        }
    }

    /// This value plus 10^at, for a value that is a multiple of 10^at.
    fn plus_unit_at(&self, at: i32) -> Decimal {
        // Digits down to position `at`, least significant first, then carry.
        let top = if self.digits.is_empty() { at } else { self.lead().max(at) };
        let mut digits: Vec<u8> = (at..=top).map(|position| self.digit_at(position)).collect();
        let mut i = 0;
        loop {
            if i == digits.len() {
                digits.push(1);
                break;
            }
            if digits[i] == 9 {
                digits[i] = 0;
                i += 1;
            } else {
                digits[i] += 1;
                break;
            }
        }
        digits.reverse();
        while digits.first() == Some(&0) {
            digits.remove(0);
        }
        Decimal { digits, exp: at }.trim()
    }

    /// Rounded to `p` significant digits.
    fn round_significant(&self, p: u32) -> Decimal {
        let rounded = self.round_at(self.lead() - p as i32 + 1);
        // A carry can add a digit (9.96 → 10.0): round once more at the new length.
        if rounded.digits.len() > p as usize { rounded.round_at(rounded.lead() - p as i32 + 1) } else { rounded }
    }

    fn less_than(&self, other: &Decimal) -> bool {
        match (self.digits.is_empty(), other.digits.is_empty()) {
            (_, true) => return false,
            (true, false) => return true,
            _ => {}
        }
        if self.lead() != other.lead() {
            return self.lead() < other.lead();
        }
        let n = self.digits.len().max(other.digits.len());
        for i in 0..n {
            let (a, b) = (self.digits.get(i).copied().unwrap_or(0), other.digits.get(i).copied().unwrap_or(0));
            if a != b {
                return a < b;
            }
        }
        false
    }
}

/// The exact decimal value of m·2^e2.
fn exact(m: u64, e2: i32) -> Decimal {
    // Little-endian 32-bit words.
    let mut n = vec![m as u32, (m >> 32) as u32];
    let mul = |n: &mut Vec<u32>, k: u32| {
        let mut carry = 0u64;
        for w in n.iter_mut() {
            let t = *w as u64 * k as u64 + carry;
            *w = t as u32;
            carry = t >> 32;
        }
        if carry > 0 {
            n.push(carry as u32);
        }
    };
    let (mut count, factor, step, step_factor, exp) =
        if e2 >= 0 { (e2, 2u32, 31, 1u32 << 31, 0) } else { (-e2, 5u32, 13, 1_220_703_125u32, e2) }; // 5^13
    while count >= step {
        mul(&mut n, step_factor);
        count -= step;
    }
    for _ in 0..count {
        mul(&mut n, factor);
    }
    // Base 10^9 chunks, least significant first.
    let mut chunks = Vec::new();
    while n.iter().any(|&w| w != 0) {
        let mut rem = 0u64;
        for w in n.iter_mut().rev() {
            let cur = (rem << 32) | *w as u64;
            *w = (cur / 1_000_000_000) as u32;
            rem = cur % 1_000_000_000;
        }
        while n.last() == Some(&0) {
            n.pop();
        }
        chunks.push(rem as u32);
    }
    let mut digits = Vec::new();
    for (i, chunk) in chunks.iter().rev().enumerate() {
        let text = chunk.to_string();
        if i > 0 {
            digits.extend(std::iter::repeat_n(0, 9 - text.len()));
        }
        digits.extend(text.bytes().map(|b| b - b'0'));
    }
    Decimal { digits, exp }.trim()
}

/// m and e2 with |x| = m·2^e2, for finite x.
fn decompose(x: f64) -> (u64, i32) {
    let bits = x.abs().to_bits();
    let biased = (bits >> 52) as i32;
    let fraction = bits & ((1u64 << 52) - 1);
    if biased == 0 { (fraction, -1074) } else { (fraction | (1u64 << 52), biased - 1075) }
}

/// The fewest digits that read back as x: those between the midpoints to the neighbouring doubles;
/// of two such, the nearer to x, and at a tie the even one (as JavaScript's Number#toString).
fn shortest(x: f64) -> Decimal {
    let (m, e2) = decompose(x);
    let value = exact(m, e2);
    let high = exact(2 * m + 1, e2 - 1);
    // At a power of two the next double down is half as far away.
    let low = if m == 1u64 << 52 && e2 > -1074 { exact(4 * m - 1, e2 - 2) } else { exact(2 * m - 1, e2 - 1) };
    // A midpoint reads back (round half to even) as the double with the even mantissa.
    let inclusive = m % 2 == 0;
    let inside = |c: &Decimal| {
        (low.less_than(c) || (inclusive && *c == low)) && (c.less_than(&high) || (inclusive && *c == high))
    };
    // At each length the two decimals around x, nearer first: at a power of two the interval
    // is lopsided and the farther one can be the one that reads back.
    (1..=17i32)
        .find_map(|p| value.brackets_at(value.lead() - p + 1).into_iter().find(inside))
        .unwrap_or_else(|| value.round_significant(17))
}

fn special(x: f64) -> Option<String> {
    if x.is_nan() {
        Some("NaN".into())
    } else if x.is_infinite() {
        Some(if x > 0.0 { "Infinity" } else { "-Infinity" }.into())
    } else if x == 0.0 {
        Some("0".into())
    } else {
        None
    }
}

fn push_digits(out: &mut String, digits: &[u8]) {
    out.extend(digits.iter().map(|&d| char::from(b'0' + d)));
}

fn exponent_form(out: &mut String, digits: &[u8], e: i32, plus: bool) {
    push_digits(out, &digits[..1]);
    if digits.len() > 1 {
        out.push('.');
        push_digits(out, &digits[1..]);
    }
    out.push('e');
    if e >= 0 && plus {
        out.push('+');
    }
    if e < 0 {
        out.push('-');
    }
    out.push_str(&e.unsigned_abs().to_string());
}

/// The shortest digits that read back as `x`, in JavaScript's layout.
pub fn number(x: f64) -> String {
    if let Some(s) = special(x) {
        return s;
    }
    let d = shortest(x);
    let e = d.lead();
    let mut out = String::new();
    if x < 0.0 {
        out.push('-');
    }
    if (-6..21).contains(&e) {
        if e < 0 {
            out.push_str("0.");
            out.extend(std::iter::repeat_n('0', (-e - 1) as usize));
            push_digits(&mut out, &d.digits);
        } else {
            let whole = e as usize + 1;
            if d.digits.len() <= whole {
                push_digits(&mut out, &d.digits);
                out.extend(std::iter::repeat_n('0', whole - d.digits.len()));
            } else {
                push_digits(&mut out, &d.digits[..whole]);
                out.push('.');
                push_digits(&mut out, &d.digits[whole..]);
            }
        }
    } else {
        exponent_form(&mut out, &d.digits, e, true);
    }
    out
}

/// `x` to `p` significant digits (trailing zeros dropped) in exponent form: `1.2346e-3`, `1e12`.
pub fn exponential(x: f64, p: u32) -> String {
    if let Some(s) = special(x) {
        return s;
    }
    let (m, e2) = decompose(x);
    let d = exact(m, e2).round_significant(p.clamp(1, 17));
    let mut out = String::new();
    if x < 0.0 {
        out.push('-');
    }
    exponent_form(&mut out, &d.digits, d.lead(), false);
    out
}

/// `x` with `decimals` digits after the point (at most 20), rounded half up.
pub fn fixed(x: f64, decimals: u32) -> String {
    if !x.is_finite() {
        return number(x);
    }
    let decimals = decimals.min(20) as i32;
    let (m, e2) = decompose(x);
    let d = exact(m, e2).round_at(-decimals);
    let mut out = String::new();
    if x < 0.0 && !d.digits.is_empty() {
        out.push('-');
    }
    // The digits at positions lead..=-decimals, zero-filled.
    let lead = if d.digits.is_empty() { 0 } else { d.lead().max(0) };
    for position in (-decimals..=lead).rev() {
        if position == -1 {
            out.push('.');
        }
        let index = d.lead() - position;
        let digit = if d.digits.is_empty() || index < 0 { 0 } else { d.digits.get(index as usize).copied().unwrap_or(0) };
        out.push(char::from(b'0' + digit));
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn shortest_digits_in_javascripts_layout() {
        // Expected strings: what JavaScript's Number#toString prints for these values (ECMA-262,
        // Number::toString: positional for exponents −7 < e < 21, else d.ddde±x).
        for (x, s) in [
            (0.1, "0.1"),
            (1500.0, "1500"),
            (-1.0, "-1"),
            (0.3, "0.3"),
            (1.0 / 3.0, "0.3333333333333333"),
            (123456.789, "123456.789"),
            (1e-9, "1e-9"),
            (1e-7, "1e-7"),
            (1.5e-6, "0.0000015"),
            (1e12, "1000000000000"),
            (1e21, "1e+21"),
            (2.5e-300, "2.5e-300"),
            (1.7976931348623157e308, "1.7976931348623157e+308"),
            (5e-324, "5e-324"),
            (2.2250738585072014e-308, "2.2250738585072014e-308"),
            (f64::NAN, "NaN"),
            (f64::NEG_INFINITY, "-Infinity"),
            (0.0, "0"),
            (1e23, "1e+23"),
            (2f64.powi(-44), "5.684341886080802e-14"), // a power of two: the farther neighbour reads back
            (2f64.powi(-25), "2.9802322387695312e-8"), // an exact tie at 17 digits: the even one
            (2f64.powi(60), "1152921504606847000"), // shortest digits, padded with zeros
        ] {
            assert_eq!(number(x), s, "{x:e}");
        }
    }

    /// The significant digits of a written number and the exponent of the first one:
    /// "0.0000015" → ("15", -6), "1500" → ("15", 3), "1.5e-6" → ("15", -6).
    fn digits_and_exponent(text: &str) -> (String, i32) {
        let text = text.trim_start_matches('-');
        let (mantissa, exponent) = match text.split_once('e') {
            Some((m, e)) => (m, e.trim_start_matches('+').parse::<i32>().unwrap()),
            None => (text, 0),
        };
        let point = mantissa.find('.').unwrap_or(mantissa.len()) as i32;
        let all: String = mantissa.chars().filter(|c| *c != '.').collect();
        let leading = all.len() - all.trim_start_matches('0').len();
        let digits = all.trim_matches('0').to_string();
        (digits, exponent + point - 1 - leading as i32)
    }

    #[test]
    fn shortest_digits_read_back_and_match_an_independent_writer() {
        // The reference is Rust's own LowerExp ({:e}), which writes the shortest digits that read
        // back, choosing the nearer of two (Grisu with Dragon4 fallback): a different algorithm
        // from the big-integer search here. The read-back is Rust's correctly rounded parser.
        let mut seed = 0x9e37_79b9_7f4a_7c15_u64;
        let mut values: Vec<f64> = (-1074..=1023).map(|k| 2f64.powi(k)).collect(); // lopsided intervals
        for _ in 0..20_000 {
            seed ^= seed << 13;
            seed ^= seed >> 7;
            seed ^= seed << 17;
            values.push(f64::from_bits(seed));
        }
        for x in values.into_iter().filter(|x| x.is_finite() && *x != 0.0) {
            let s = number(x);
            let back: f64 = s.parse().unwrap();
            assert_eq!(back, x, "{x:e} → {s}");
            let (ours, reference) = (digits_and_exponent(&s), digits_and_exponent(&format!("{x:e}")));
            if ours != reference {
                // Only at an exact tie (2^-25 = 2.98023223876953125e-8 to 17 digits) may the two
                // differ: Rust rounds the 5 up, JavaScript (and this writer) to the even digit.
                let last = |d: &str| d.as_bytes()[d.len() - 1] - b'0';
                assert!(
                    ours.1 == reference.1 && ours.0.len() == reference.0.len() && last(&ours.0) % 2 == 0 && last(&ours.0).abs_diff(last(&reference.0)) == 1,
                    "{x:e} → {s}, independent writer {}",
                    format!("{x:e}")
                );
                let (_, e2) = decompose(x);
                assert!(e2 < 0, "a tie needs a binary fraction: {x:e}");
            }
        }
    }

    #[test]
    fn exponential_and_fixed_forms() {
        assert_eq!(exponential(1e12, 3), "1e12");
        assert_eq!(exponential(1e-9, 3), "1e-9");
        assert_eq!(exponential(0.00123456, 5), "1.2346e-3");
        assert_eq!(exponential(-98765.0, 2), "-9.9e4");
        assert_eq!(exponential(9.96, 2), "1e1");
        assert_eq!(fixed(18.9035, 3), "18.904");
        assert_eq!(fixed(0.036, 3), "0.036");
        assert_eq!(fixed(2.0, 2), "2.00");
        assert_eq!(fixed(-0.0004, 3), "0.000");
        assert_eq!(fixed(-1.25, 1), "-1.3");
        assert_eq!(fixed(10001.0, 0), "10001");
        assert_eq!(fixed(0.0006, 3), "0.001");
        assert_eq!(fixed(999.9996, 3), "1000.000");
        assert_eq!(exponential(1.7976931348623157e308, 3), "1.8e308");
    }
}
