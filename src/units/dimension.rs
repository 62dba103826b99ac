//! Physical dimensions: integer exponents over the SI base dimensions plus angle.

use std::fmt;

/// Number of base dimensions: the seven SI ones plus angle.
const BASE_COUNT: usize = 8;

/// Base-unit symbols in the order `base_units` prints them, each with its index in
/// `Dimension.0`. Mass comes first so the mechanical dimensions read the way engineers
/// write them ("kg*m^-1*s^-2"); angle comes last because it is rotor's own addition.
const PRINT_ORDER: [(usize, &str); BASE_COUNT] = [
    (1, "kg"),
    (0, "m"),
    (2, "s"),
    (3, "A"),
    (4, "K"),
    (5, "mol"),
    (6, "cd"),
    (7, "rad"),
];

/// Exponents over the SI base dimensions plus angle (angle is a dimension here, see the
/// module docs). Index order: L (m), M (kg), T (s), I (A), Θ (K), N (mol), J (cd), A (rad).
#[derive(Clone, Copy, PartialEq, Eq, Hash, Debug, PartialOrd, Ord)]
pub struct Dimension(pub [i8; 8]);

impl Dimension {
    pub const NONE: Dimension = Dimension([0; BASE_COUNT]);
    pub const LENGTH: Dimension = Self::base(0);
    pub const MASS: Dimension = Self::base(1);
    pub const TIME: Dimension = Self::base(2);
    pub const CURRENT: Dimension = Self::base(3);
    pub const TEMPERATURE: Dimension = Self::base(4);
    pub const AMOUNT: Dimension = Self::base(5);
    pub const LUMINOUS: Dimension = Self::base(6);
    pub const ANGLE: Dimension = Self::base(7);

    pub const AREA: Dimension = Self::LENGTH.mul(Self::LENGTH);
    pub const VOLUME: Dimension = Self::AREA.mul(Self::LENGTH);
    pub const DENSITY: Dimension = Self::MASS.div(Self::VOLUME);
    pub const VELOCITY: Dimension = Self::LENGTH.div(Self::TIME);
    pub const ACCELERATION: Dimension = Self::VELOCITY.div(Self::TIME);
    pub const FORCE: Dimension = Self::MASS.mul(Self::ACCELERATION);
    pub const PRESSURE: Dimension = Self::FORCE.div(Self::AREA);
    /// N/m.
    pub const STIFFNESS: Dimension = Self::FORCE.div(Self::LENGTH);
    /// N*s/m.
    pub const DAMPING: Dimension = Self::IMPULSE.div(Self::LENGTH);
    /// N*s.
    pub const IMPULSE: Dimension = Self::FORCE.mul(Self::TIME);
    /// kg*m^2.
    pub const MOMENT_OF_INERTIA: Dimension = Self::MASS.mul(Self::AREA);
    /// J = N*m; torque has the same dimension.
    pub const ENERGY: Dimension = Self::FORCE.mul(Self::LENGTH);
    pub const TORQUE: Dimension = Self::ENERGY;
    pub const POWER: Dimension = Self::ENERGY.div(Self::TIME);
    pub const CHARGE: Dimension = Self::CURRENT.mul(Self::TIME);
    pub const VOLTAGE: Dimension = Self::POWER.div(Self::CURRENT);
    pub const RESISTANCE: Dimension = Self::VOLTAGE.div(Self::CURRENT);
    /// V/m.
    pub const ELECTRIC_FIELD: Dimension = Self::VOLTAGE.div(Self::LENGTH);
    /// V/m, the gain of a proportional controller; identical to `ELECTRIC_FIELD`.
    pub const VOLTAGE_PER_LENGTH: Dimension = Self::ELECTRIC_FIELD;
    /// Pa*s.
    pub const VISCOSITY: Dimension = Self::PRESSURE.mul(Self::TIME);
    /// rad/s; every spin speed and excitation frequency in rotor has this dimension.
    pub const ANGULAR_RATE: Dimension = Self::ANGLE.div(Self::TIME);
    /// 1/s (cycles per second, e.g. `Hz`); see `coerce` for how it meets `ANGULAR_RATE`.
    pub const FREQUENCY: Dimension = Self::NONE.div(Self::TIME);

    const fn base(index: usize) -> Dimension {
        let mut exponents = [0; BASE_COUNT];
        exponents[index] = 1;
        Dimension(exponents)
    }

    /// Product dimension. Exponents saturate at the `i8` range so this can never panic;
    /// use `checked_mul` where an overflow has to be reported.
    #[allow(clippy::should_implement_trait)] // `const fn` usable in the constants above
    pub const fn mul(self, o: Dimension) -> Dimension {
        let mut out = [0; BASE_COUNT];
        let mut i = 0;
        while i < BASE_COUNT {
            out[i] = self.0[i].saturating_add(o.0[i]);
            i += 1;
        }
        Dimension(out)
    }

    /// Quotient dimension; saturates like `mul`.
    #[allow(clippy::should_implement_trait)] // `const fn` usable in the constants above
    pub const fn div(self, o: Dimension) -> Dimension {
        let mut out = [0; BASE_COUNT];
        let mut i = 0;
        while i < BASE_COUNT {
            out[i] = self.0[i].saturating_sub(o.0[i]);
            i += 1;
        }
        Dimension(out)
    }

    /// Product dimension, `None` if an exponent leaves the `i8` range.
    pub fn checked_mul(self, o: Dimension) -> Option<Dimension> {
        self.zip_with(o, i8::checked_add)
    }

    /// Quotient dimension, `None` if an exponent leaves the `i8` range.
    pub fn checked_div(self, o: Dimension) -> Option<Dimension> {
        self.zip_with(o, i8::checked_sub)
    }

    fn zip_with(self, o: Dimension, op: fn(i8, i8) -> Option<i8>) -> Option<Dimension> {
        let mut out = [0; BASE_COUNT];
        for (slot, (&a, &b)) in out.iter_mut().zip(self.0.iter().zip(o.0.iter())) {
            *slot = op(a, b)?;
        }
        Some(Dimension(out))
    }

    /// Dimension raised to an integer power, `None` on `i8` overflow.
    pub fn powi(self, n: i32) -> Option<Dimension> {
        let mut out = [0; BASE_COUNT];
        for (slot, &e) in out.iter_mut().zip(self.0.iter()) {
            *slot = i8::try_from(i32::from(e).checked_mul(n)?).ok()?;
        }
        Some(Dimension(out))
    }

    pub fn is_none(self) -> bool {
        self == Self::NONE
    }

    /// Base-unit form such as "kg*m^-1*s^-2", or "1" when dimensionless. Factors with a
    /// positive exponent come first (so an angular rate reads "rad*s^-1"); within each
    /// sign the order is kg, m, s, A, K, mol, cd, rad.
    pub fn base_units(self) -> String {
        let factors = |positive: bool| {
            PRINT_ORDER.into_iter().filter_map(move |(index, symbol)| {
                let e = self.0[index];
                (e != 0 && (e > 0) == positive).then(|| power(symbol, e))
            })
        };
        let all: Vec<String> = factors(true).chain(factors(false)).collect();
        if all.is_empty() {
            "1".to_string()
        } else {
            all.join("*")
        }
    }

    /// The word for a well-known dimension ("stiffness", "angular rate", …), if it has one.
    pub fn name(self) -> Option<&'static str> {
        NAMES.iter().find(|(d, _)| *d == self).map(|&(_, n)| n)
    }

    /// "stiffness (kg*s^-2)" for named dimensions, just the base units otherwise; this is
    /// the form diagnostics use ("expected stiffness (kg*s^-2), found length (m)").
    pub fn describe(self) -> String {
        match self.name() {
            Some(name) => format!("{name} ({})", self.base_units()),
            None => self.base_units(),
        }
    }
}

fn power(symbol: &str, exponent: i8) -> String {
    if exponent == 1 {
        symbol.to_string()
    } else {
        format!("{symbol}^{exponent}")
    }
}

/// Names for `Dimension::name`; each dimension appears at most once (checked by a test).
const NAMES: [(Dimension, &str); 29] = [
    (Dimension::NONE, "dimensionless"),
    (Dimension::LENGTH, "length"),
    (Dimension::MASS, "mass"),
    (Dimension::TIME, "time"),
    (Dimension::CURRENT, "electric current"),
    (Dimension::TEMPERATURE, "temperature"),
    (Dimension::AMOUNT, "amount of substance"),
    (Dimension::LUMINOUS, "luminous intensity"),
    (Dimension::ANGLE, "angle"),
    (Dimension::AREA, "area"),
    (Dimension::VOLUME, "volume"),
    (Dimension::DENSITY, "density"),
    (Dimension::VELOCITY, "velocity"),
    (Dimension::ACCELERATION, "acceleration"),
    (Dimension::FORCE, "force"),
    (Dimension::PRESSURE, "pressure"),
    (Dimension::STIFFNESS, "stiffness"),
    (Dimension::DAMPING, "damping coefficient"),
    (Dimension::IMPULSE, "impulse"),
    (Dimension::MOMENT_OF_INERTIA, "moment of inertia"),
    (Dimension::ENERGY, "energy or torque"),
    (Dimension::POWER, "power"),
    (Dimension::CHARGE, "electric charge"),
    (Dimension::VOLTAGE, "voltage"),
    (Dimension::RESISTANCE, "electric resistance"),
    (Dimension::ELECTRIC_FIELD, "electric field"),
    (Dimension::VISCOSITY, "viscosity"),
    (Dimension::ANGULAR_RATE, "angular rate"),
    (Dimension::FREQUENCY, "frequency"),
];

impl fmt::Display for Dimension {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.describe())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_are_unambiguous() {
        for (i, (a, _)) in NAMES.iter().enumerate() {
            assert!(NAMES[i + 1..].iter().all(|(b, _)| a != b), "{a:?} named twice");
        }
    }

    #[test]
    fn derived_constants_have_hand_written_exponents() {
        //                                 L   M   T  I  Θ  N  J  A
        assert_eq!(Dimension::PRESSURE.0, [-1, 1, -2, 0, 0, 0, 0, 0]);
        assert_eq!(Dimension::DAMPING.0, [0, 1, -1, 0, 0, 0, 0, 0]);
        assert_eq!(Dimension::VOLTAGE.0, [2, 1, -3, -1, 0, 0, 0, 0]);
        assert_eq!(Dimension::VISCOSITY.0, [-1, 1, -1, 0, 0, 0, 0, 0]);
        assert_eq!(Dimension::ANGULAR_RATE.0, [0, 0, -1, 0, 0, 0, 0, 1]);
    }

    #[test]
    fn base_units_put_positive_exponents_first() {
        assert_eq!(Dimension::ANGULAR_RATE.base_units(), "rad*s^-1");
        assert_eq!(Dimension::VOLTAGE.base_units(), "kg*m^2*s^-3*A^-1");
        assert_eq!(Dimension::FREQUENCY.base_units(), "s^-1");
        assert_eq!(Dimension::NONE.base_units(), "1");
    }

    #[test]
    fn exponent_overflow_is_detected_or_saturated() {
        let big = Dimension::LENGTH.powi(127).expect("127 fits in i8");
        assert_eq!(big.checked_mul(Dimension::LENGTH), None);
        assert_eq!(big.mul(Dimension::LENGTH), big);
        assert_eq!(Dimension::LENGTH.powi(128), None);
        assert_eq!(Dimension::LENGTH.powi(i32::MIN), None);
        assert_eq!(Dimension::NONE.powi(i32::MAX), Some(Dimension::NONE));
    }
}
