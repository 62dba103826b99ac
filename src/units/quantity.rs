//! Quantities (SI value plus dimension), their checked arithmetic, and the field coercion rule.

use std::f64::consts::TAU;
use std::fmt;

use super::dimension::Dimension;
use super::registry::Unit;

/// How far from an integer an exponent of a dimensioned base may be and still count as that
/// integer; absorbs rounding in exponents that were themselves computed (`(6/3)`).
const INTEGER_TOLERANCE: f64 = 1e-12;

/// A value in SI base units (the unit implied by `dim`, e.g. Pa for pressure, rad/s for spin).
#[derive(Clone, Copy, PartialEq, Debug)]
pub struct Quantity {
    pub value: f64,
    pub dim: Dimension,
}

/// Why an arithmetic operation on quantities has no meaningful result.
#[derive(Clone, Copy, PartialEq, Debug)]
pub enum QuantityError {
    /// `+` or `-` on different dimensions; `op` is the operator symbol.
    Mismatch {
        op: &'static str,
        left: Dimension,
        right: Dimension,
    },
    /// A dimensioned base raised to a non-integer power (its dimension would be fractional).
    NonIntegerPowerOfDimensioned { base: Dimension, exponent: f64 },
    /// An exponent that is not dimensionless.
    DimensionedExponent { exponent: Dimension },
    /// A dimension exponent left the `i8` range.
    Overflow,
    /// The value came out infinite or NaN (division by zero, `(-8)^0.5`, f64 overflow).
    NotFinite,
}

impl Quantity {
    pub fn new(value: f64, dim: Dimension) -> Self {
        Quantity { value, dim }
    }

    /// A dimensionless number.
    pub fn number(value: f64) -> Self {
        Quantity::new(value, Dimension::NONE)
    }

    #[allow(clippy::should_implement_trait)] // fallible, so it cannot be `std::ops::Add`
    pub fn add(self, o: Quantity) -> Result<Quantity, QuantityError> {
        let dim = same_dimension("+", self.dim, o.dim)?;
        finite(self.value + o.value, dim)
    }

    #[allow(clippy::should_implement_trait)] // fallible, so it cannot be `std::ops::Sub`
    pub fn sub(self, o: Quantity) -> Result<Quantity, QuantityError> {
        let dim = same_dimension("-", self.dim, o.dim)?;
        finite(self.value - o.value, dim)
    }

    #[allow(clippy::should_implement_trait)] // fallible, so it cannot be `std::ops::Mul`
    pub fn mul(self, o: Quantity) -> Result<Quantity, QuantityError> {
        let dim = self.dim.checked_mul(o.dim).ok_or(QuantityError::Overflow)?;
        finite(self.value * o.value, dim)
    }

    /// Quotient; `NotFinite` for division by zero.
    #[allow(clippy::should_implement_trait)] // fallible, so it cannot be `std::ops::Div`
    pub fn div(self, o: Quantity) -> Result<Quantity, QuantityError> {
        let dim = self.dim.checked_div(o.dim).ok_or(QuantityError::Overflow)?;
        finite(self.value / o.value, dim)
    }

    #[allow(clippy::should_implement_trait)] // named like its fallible siblings
    pub fn neg(self) -> Quantity {
        Quantity::new(-self.value, self.dim)
    }

    /// `self ^ exponent`. The exponent must be dimensionless. A dimensioned base needs an
    /// integer exponent (within 1e-12) because dimensions have integer exponents; a
    /// dimensionless base takes any real exponent.
    pub fn pow(self, exponent: Quantity) -> Result<Quantity, QuantityError> {
        if !exponent.dim.is_none() {
            return Err(QuantityError::DimensionedExponent { exponent: exponent.dim });
        }
        if self.dim.is_none() {
            return finite(self.value.powf(exponent.value), Dimension::NONE);
        }
        let n = integer_exponent(self.dim, exponent.value)?;
        let dim = self.dim.powi(n).ok_or(QuantityError::Overflow)?;
        finite(self.value.powi(n), dim)
    }
}

/// One of a unit, e.g. `1 mm` = 0.001 m.
impl From<Unit> for Quantity {
    fn from(unit: Unit) -> Self {
        Quantity::new(unit.factor, unit.dim)
    }
}

fn same_dimension(op: &'static str, left: Dimension, right: Dimension) -> Result<Dimension, QuantityError> {
    if left == right {
        Ok(left)
    } else {
        Err(QuantityError::Mismatch { op, left, right })
    }
}

fn finite(value: f64, dim: Dimension) -> Result<Quantity, QuantityError> {
    if value.is_finite() {
        Ok(Quantity::new(value, dim))
    } else {
        Err(QuantityError::NotFinite)
    }
}

fn integer_exponent(base: Dimension, exponent: f64) -> Result<i32, QuantityError> {
    let rounded = exponent.round();
    let is_integer = exponent.is_finite() && (exponent - rounded).abs() <= INTEGER_TOLERANCE;
    if !is_integer {
        return Err(QuantityError::NonIntegerPowerOfDimensioned { base, exponent });
    }
    // `as` saturates huge exponents at i32::MAX/MIN; `Dimension::powi` then reports the
    // overflow, since `base` has at least one non-zero exponent.
    Ok(rounded as i32)
}

impl fmt::Display for QuantityError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            QuantityError::Mismatch { op, left, right } => {
                write!(f, "cannot apply `{op}` to {left} and {right}")
            }
            QuantityError::NonIntegerPowerOfDimensioned { base, exponent } => write!(
                f,
                "cannot raise {base} to the non-integer power {exponent}; \
                 only dimensionless values take fractional exponents"
            ),
            QuantityError::DimensionedExponent { exponent } => {
                write!(f, "an exponent must be dimensionless, found {exponent}")
            }
            QuantityError::Overflow => f.write_str("dimension exponent out of range (-128 to 127)"),
            QuantityError::NotFinite => f.write_str("result is not a finite number (e.g. division by zero)"),
        }
    }
}

impl std::error::Error for QuantityError {}

/// A value whose dimension does not fit the field it is given to.
#[derive(Clone, Copy, PartialEq, Eq, Debug)]
pub struct Mismatch {
    pub expected: Dimension,
    pub found: Dimension,
}

impl fmt::Display for Mismatch {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "expected {}, found {}", self.expected, self.found)
    }
}

impl std::error::Error for Mismatch {}

/// Convert `q` to the SI value of a field whose expected dimension is `expected`, applying the
/// one documented rule: where an angular rate (angle/time) is expected, a frequency (1/time)
/// is read as cycles per unit time and multiplied by 2π (so `50 Hz` of spin = `3000 rpm` =
/// 314.159 rad/s). Any other combination must match exactly.
pub fn coerce(q: Quantity, expected: Dimension) -> Result<f64, Mismatch> {
    if q.dim == expected {
        Ok(q.value)
    } else if expected == Dimension::ANGULAR_RATE && q.dim == Dimension::FREQUENCY {
        Ok(q.value * TAU)
    } else {
        Err(Mismatch { expected, found: q.dim })
    }
}
