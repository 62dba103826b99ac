//! Physical units for rotor: dimensions, the unit table, quantities and the spin/frequency rule.
//!
//! # Dimension system
//!
//! A [`Dimension`] is a vector of integer exponents over the seven SI base dimensions —
//! length (m), mass (kg), time (s), electric current (A), temperature (K), amount of
//! substance (mol), luminous intensity (cd) — plus **angle** (rad) as an eighth base
//! dimension. Every [`Quantity`] stores its value in SI base units (Pa, N/m, rad/s, …), so
//! a unit is just a factor and a dimension ([`Unit`]). Temperatures are absolute (K only;
//! no offset units such as degC).
//!
//! Treating angle as a dimension lets rotor tell a spin speed (rad/s) from a plain rate
//! (1/s) and reject a spin speed given in `mm/s`. The price is that `rad` is not
//! dimensionless: `ω * r` has dimension m·rad/s, not m/s, and a dimensionless number
//! cannot be given where an angle is expected (write `0.5 rad`).
//!
//! Arithmetic is checked: `+` and `-` need equal dimensions; an exponent must be
//! dimensionless, and a dimensioned base only takes integer exponents (within 1e-12),
//! while a dimensionless base (`(x / 1 mm)^1.5`) takes any real exponent; non-finite
//! results (division by zero, `(-8)^0.5`) are errors, never silent `inf`/`NaN`.
//!
//! # Unit symbols and lookup
//!
//! Symbols, prefixes and the lookup order follow the Modelica Language Specification,
//! chapter "Unit Expressions", section "The Syntax of Unit Expressions":
//!
//! * a symbol is first looked up as a whole unit, and only if that fails as an SI prefix
//!   followed by a unit, so `m` is metre (never a lone milli), `min` is minute, `Pa` is
//!   pascal, `cd` is candela, `h` is hour, while `mm`, `mPa`, `hPa`, `kN`, `krpm` are
//!   prefixed;
//! * prefixes are Modelica's list (`Q` … `q`, with `u` for micro); rotor also accepts
//!   `µ` (U+00B5) and `μ` (U+03BC) for micro;
//! * an exponent applies to the prefixed unit: `mm^2` is (10⁻³ m)² = 10⁻⁶ m². [`lookup`]
//!   only resolves single symbols; the caller applies operators and exponents;
//! * `kg` is the SI mass unit, but prefixes attach to `g` (`mg`, `ug`); `kg` is a whole
//!   symbol and cannot be prefixed again.
//!
//! Departures from Modelica: operators are written `*`, `/` and `^` (the caller's
//! grammar), not `.` and juxtaposed exponents; `min`, `h`, `deg`, `rev` and `kg` take no
//! prefix; `rpm`, `rev` and `bar` are rotor additions; day, eV and debye are left out.
//! [`units`] lists the table in its documented order and [`prefixes`] the prefixes.
//!
//! An unknown symbol yields [`UnknownUnit`] with at most one suggestion, the first of:
//! two symbols missing their `*` whose product is a named dimension (`Nm` → `N*m`,
//! `Pas` → `Pa*s`); a case-only slip (`hz` → `Hz`, `KN` → `kN`); a Modelica-style
//! exponent (`mm2` → `mm^2`); the nearest accepted symbol within an edit distance of at
//! most 2 and at most a third of the symbol's length, an adjacent swap counting once
//! (`rmp` → `rpm`). Otherwise there is none (`D_s`, `💥`).
//!
//! # The spin/frequency rule
//!
//! `rpm`, `rev/s`, `rad/s` and `deg/s` have dimension angle/time ([`Dimension::ANGULAR_RATE`]);
//! `Hz` and `1/s` have dimension 1/time ([`Dimension::FREQUENCY`]), read as cycles per
//! second. rotor has no field of dimension FREQUENCY: every frequency-like field (spin
//! speed, excitation frequency, …) is declared ANGULAR_RATE and stored in rad/s.
//!
//! [`coerce`] applies exactly one rule when a value meets its field: where an angular
//! rate is expected, a frequency is taken as cycles per unit time and multiplied by 2π.
//! So `50 Hz`, `3000 rpm`, `50 rev/s` and `314.159 rad/s` are the same spin. Every other
//! pairing must match exactly, and the rule applies only at the field, not inside
//! arithmetic: `50 Hz + 10 rad/s` is a dimension error.
//!
//! Pitfall: `2*pi*50 Hz` is still a frequency (1/time), so it is read as cycles and
//! becomes 2π·(2π·50) rad/s ≈ 1974 rad/s. Write `50 Hz`, `2*pi*50 rad/s`, or convert a
//! frequency explicitly by multiplying with `rev` (`f * 1 rev` is an angular rate).

mod dimension;
mod quantity;
mod registry;

pub use dimension::Dimension;
pub use quantity::{coerce, Mismatch, Quantity, QuantityError};
pub use registry::{lookup, prefixes, units, Unit, UnitInfo, UnknownUnit};
