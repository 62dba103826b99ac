//! The unit table, the SI prefixes, and Modelica-style symbol lookup with suggestions.

use std::f64::consts::{PI, TAU};
use std::fmt;

use super::dimension::Dimension;

/// A resolved unit symbol: `factor` is the SI value of one of it, e.g. `mm` = 0.001 m.
#[derive(Clone, Copy, PartialEq, Debug)]
pub struct Unit {
    pub factor: f64,
    pub dim: Dimension,
}

/// One row of the unit table.
#[derive(Clone, Copy, PartialEq, Debug)]
pub struct UnitInfo {
    pub symbol: &'static str,
    pub name: &'static str,
    /// SI value of one of this unit.
    pub factor: f64,
    pub dim: Dimension,
    /// Whether an SI prefix may be put in front (`kN` yes, `kmin` no).
    pub prefixable: bool,
}

/// A symbol that is neither a unit nor a prefixed unit.
#[derive(Clone, PartialEq, Eq, Debug)]
pub struct UnknownUnit {
    pub symbol: String,
    /// What the user probably meant, if anything is close enough (rules in the module docs).
    pub suggestion: Option<String>,
}

const fn unit(symbol: &'static str, name: &'static str, factor: f64, dim: Dimension, prefixable: bool) -> UnitInfo {
    UnitInfo {
        symbol,
        name,
        factor,
        dim,
        prefixable,
    }
}

/// Order: base units of rotor's dimension system (L, M, T, I, Θ, N, J, angle), then SI
/// derived units with special names, then the non-SI units accepted for use with SI.
static UNITS: [UnitInfo; 25] = [
    unit("m", "metre", 1.0, Dimension::LENGTH, true),
    // `kg` is the SI unit but prefixes go on `g`; `kg` itself is a whole symbol so
    // it is found before any prefix split, and `kkg` is rejected.
    unit("kg", "kilogram", 1.0, Dimension::MASS, false),
    unit("g", "gram", 1e-3, Dimension::MASS, true),
    unit("s", "second", 1.0, Dimension::TIME, true),
    unit("A", "ampere", 1.0, Dimension::CURRENT, true),
    unit("K", "kelvin", 1.0, Dimension::TEMPERATURE, true),
    unit("mol", "mole", 1.0, Dimension::AMOUNT, true),
    unit("cd", "candela", 1.0, Dimension::LUMINOUS, true),
    unit("rad", "radian", 1.0, Dimension::ANGLE, true),
    unit("Hz", "hertz", 1.0, Dimension::FREQUENCY, true),
    unit("N", "newton", 1.0, Dimension::FORCE, true),
    unit("Pa", "pascal", 1.0, Dimension::PRESSURE, true),
    unit("J", "joule", 1.0, Dimension::ENERGY, true),
    unit("W", "watt", 1.0, Dimension::POWER, true),
    unit("C", "coulomb", 1.0, Dimension::CHARGE, true),
    unit("V", "volt", 1.0, Dimension::VOLTAGE, true),
    unit("Ohm", "ohm", 1.0, Dimension::RESISTANCE, true),
    unit("min", "minute", 60.0, Dimension::TIME, false),
    unit("h", "hour", 3600.0, Dimension::TIME, false),
    unit("L", "litre", 1e-3, Dimension::VOLUME, true),
    unit("l", "litre", 1e-3, Dimension::VOLUME, true),
    unit("bar", "bar", 1e5, Dimension::PRESSURE, true),
    unit("deg", "degree", PI / 180.0, Dimension::ANGLE, false),
    unit("rev", "revolution", TAU, Dimension::ANGLE, false),
    unit(
        "rpm",
        "revolution per minute",
        TAU / 60.0,
        Dimension::ANGULAR_RATE,
        true,
    ),
];

/// Modelica's prefix list, largest first, plus `µ` (micro sign) and `μ` (Greek mu) as
/// aliases of `u`.
static PREFIXES: [(&str, &str, f64); 26] = [
    ("Q", "quetta", 1e30),
    ("R", "ronna", 1e27),
    ("Y", "yotta", 1e24),
    ("Z", "zetta", 1e21),
    ("E", "exa", 1e18),
    ("P", "peta", 1e15),
    ("T", "tera", 1e12),
    ("G", "giga", 1e9),
    ("M", "mega", 1e6),
    ("k", "kilo", 1e3),
    ("h", "hecto", 1e2),
    ("da", "deca", 1e1),
    ("d", "deci", 1e-1),
    ("c", "centi", 1e-2),
    ("m", "milli", 1e-3),
    ("u", "micro", 1e-6),
    ("\u{b5}", "micro", 1e-6),
    ("\u{3bc}", "micro", 1e-6),
    ("n", "nano", 1e-9),
    ("p", "pico", 1e-12),
    ("f", "femto", 1e-15),
    ("a", "atto", 1e-18),
    ("z", "zepto", 1e-21),
    ("y", "yocto", 1e-24),
    ("r", "ronto", 1e-27),
    ("q", "quecto", 1e-30),
];

/// The whole unit table in its documented order (base, derived, accepted non-SI).
pub fn units() -> &'static [UnitInfo] {
    &UNITS
}

/// `(symbol, name, factor)` for every accepted prefix, largest first.
pub fn prefixes() -> &'static [(&'static str, &'static str, f64)] {
    &PREFIXES
}

/// Resolve one unit symbol (no operators, no exponent) following Modelica: the symbol is
/// first tried as a whole (`m`, `min`, `Pa`, `kg`), and only then as prefix + prefixable
/// unit (`mm`, `kN`, `krpm`). Never panics; on failure the error carries a suggestion.
pub fn lookup(symbol: &str) -> Result<Unit, UnknownUnit> {
    resolve(symbol).ok_or_else(|| UnknownUnit {
        symbol: symbol.to_string(),
        suggestion: suggest(symbol),
    })
}

fn resolve(symbol: &str) -> Option<Unit> {
    whole(symbol).or_else(|| prefixed(symbol))
}

fn whole(symbol: &str) -> Option<Unit> {
    UNITS.iter().find(|u| u.symbol == symbol).map(as_unit)
}

fn prefixed(symbol: &str) -> Option<Unit> {
    PREFIXES.iter().find_map(|&(prefix, _, scale)| {
        let rest = symbol.strip_prefix(prefix)?;
        let base = UNITS.iter().find(|u| u.prefixable && u.symbol == rest)?;
        Some(Unit {
            factor: scale * base.factor,
            dim: base.dim,
        })
    })
}

fn as_unit(info: &UnitInfo) -> Unit {
    Unit {
        factor: info.factor,
        dim: info.dim,
    }
}

/// A likely intended spelling, tried in this order: two symbols missing their `*`
/// (`Pas` → `Pa*s`), a case-only slip (`hz` → `Hz`, `KN` → `kN`), a Modelica-style
/// exponent (`mm2` → `mm^2`), then the nearest accepted symbol by edit distance
/// (`rmp` → `rpm`).
fn suggest(symbol: &str) -> Option<String> {
    if symbol.is_empty() {
        return None;
    }
    missing_operator(symbol)
        .or_else(|| case_slip(symbol))
        .or_else(|| modelica_exponent(symbol))
        .or_else(|| nearest(symbol))
}

/// The accepted symbol equal to `symbol` up to ASCII case with the fewest case changes
/// (`Mpa` → `MPa` rather than `mPa`).
fn case_slip(symbol: &str) -> Option<String> {
    candidates()
        .filter(|c| c.eq_ignore_ascii_case(symbol))
        .min_by_key(|c| c.bytes().zip(symbol.bytes()).filter(|(a, b)| a != b).count())
}

/// Modelica writes exponents as trailing integers (`m2`, `s-1`); rotor needs `^`.
fn modelica_exponent(symbol: &str) -> Option<String> {
    let base = symbol.trim_end_matches(|c: char| c.is_ascii_digit());
    let digits = &symbol[base.len()..];
    let base = base.strip_suffix('-').unwrap_or(base);
    let exponent = &symbol[base.len()..];
    let resolves = !digits.is_empty() && resolve(base).is_some();
    resolves.then(|| format!("{base}^{exponent}"))
}

/// Two symbols written without `*` whose product is a named quantity (`Nm` → `N*m`,
/// `Ns` → `N*s`). Requiring a name keeps nonsense splits such as `KN` → `K*N` out, so
/// that spelling falls through to the case slip `kN`.
fn missing_operator(symbol: &str) -> Option<String> {
    // Bounds the work on long garbage: two operands can never be longer than this.
    if symbol.chars().count() > 2 * longest_operand() {
        return None;
    }
    symbol
        .char_indices()
        .skip(1)
        .map(|(at, _)| symbol.split_at(at))
        .find(|(left, right)| named_product(left, right))
        .map(|(left, right)| format!("{left}*{right}"))
}

fn named_product(left: &str, right: &str) -> bool {
    let (Some(l), Some(r)) = (resolve(left), resolve(right)) else {
        return false;
    };
    l.dim.checked_mul(r.dim).and_then(Dimension::name).is_some()
}

/// Nearest candidate by optimal-string-alignment distance (a swap of neighbours costs 1,
/// so `rmp` is one step from `rpm`). The allowed distance grows with the input like
/// rustc's suggestions (a third of its length, at most 2) and must leave at least one
/// character untouched, so short unrelated names such as `D_s` get no suggestion.
/// Ties go to the earlier candidate: whole symbols in table order, then prefixed ones.
fn nearest(symbol: &str) -> Option<String> {
    let input: Vec<char> = symbol.chars().collect();
    let limit = (input.len().max(3) / 3).min(2);
    if input.len() > longest_operand() + limit {
        return None;
    }
    let mut best: Option<(usize, String)> = None;
    for candidate in candidates() {
        let distance = crate::suggest::distance(symbol, &candidate);
        let close = distance <= limit && distance < input.len();
        if close && best.as_ref().is_none_or(|(d, _)| distance < *d) {
            best = Some((distance, candidate));
        }
    }
    best.map(|(_, candidate)| candidate)
}

/// Every symbol `lookup` accepts: whole symbols first, then prefix + prefixable unit.
fn candidates() -> impl Iterator<Item = String> {
    let wholes = UNITS.iter().map(|u| u.symbol.to_string());
    let prefixed = PREFIXES.iter().flat_map(|&(prefix, _, _)| {
        UNITS
            .iter()
            .filter(|u| u.prefixable)
            .map(move |u| format!("{prefix}{}", u.symbol))
    });
    wholes.chain(prefixed)
}

/// Length in chars of the longest symbol `lookup` can accept.
fn longest_operand() -> usize {
    let longest_prefix = PREFIXES.iter().map(|(p, _, _)| p.chars().count()).max().unwrap_or(0);
    UNITS
        .iter()
        .map(|u| u.symbol.chars().count() + if u.prefixable { longest_prefix } else { 0 })
        .max()
        .unwrap_or(0)
}

impl fmt::Display for UnknownUnit {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "unknown unit `{}`", self.symbol)?;
        match &self.suggestion {
            Some(s) => write!(f, "; did you mean `{s}`?"),
            None => Ok(()),
        }
    }
}

impl std::error::Error for UnknownUnit {}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn symbols_are_unique() {
        for (i, a) in UNITS.iter().enumerate() {
            assert!(UNITS[i + 1..].iter().all(|b| a.symbol != b.symbol), "{}", a.symbol);
        }
    }

    /// Every prefix + unit spelling must mean exactly that, unless a whole symbol takes
    /// the spelling first; the only such case is `kg`, which means the same thing.
    #[test]
    fn prefix_splits_are_unambiguous() {
        let mut shadowed = Vec::new();
        for &(prefix, _, scale) in &PREFIXES {
            for base in UNITS.iter().filter(|u| u.prefixable) {
                let spelling = format!("{prefix}{}", base.symbol);
                let found = lookup(&spelling).expect("prefixed unit resolves");
                let want = scale * base.factor;
                assert!((found.factor - want).abs() <= 1e-15 * want, "{spelling}");
                assert_eq!(found.dim, base.dim, "{spelling}");
                if whole(&spelling).is_some() {
                    shadowed.push(spelling);
                }
            }
        }
        assert_eq!(shadowed, ["kg"]);
    }

    #[test]
    fn longest_operand_covers_two_letter_prefixes() {
        // "da" + "rpm" or "da" + "mol" or "da" + "Ohm"
        assert_eq!(longest_operand(), 5);
    }
}
