//! Tests for `rotor::units`: a hand-computed conversion table, dimension errors, Modelica
//! lookup rules, suggestions and the spin/frequency rule.

use rotor::units::*;

/// Evaluates a unit expression such as "N*s/m", "kg/m^3" or "kV/mm": factors separated by
/// `*` and `/`, applied left to right, each a symbol (or `1`) with an optional `^exponent`.
fn eval(expr: &str) -> Quantity {
    let mut acc = Quantity::number(1.0);
    let mut op = '*';
    let mut start = 0;
    let ends = expr.char_indices().chain([(expr.len(), '*')]);
    for (at, c) in ends.filter(|&(_, c)| c == '*' || c == '/') {
        let f = factor(&expr[start..at]);
        acc = if op == '*' { acc.mul(f) } else { acc.div(f) }.expect(expr);
        op = c;
        start = at + c.len_utf8();
    }
    acc
}

fn factor(text: &str) -> Quantity {
    let (symbol, exponent) = text.split_once('^').unwrap_or((text, "1"));
    let base = match symbol {
        "1" => Quantity::number(1.0),
        _ => Quantity::from(lookup(symbol).expect(symbol)),
    };
    let exponent: f64 = exponent.parse().expect(text);
    base.pow(Quantity::number(exponent)).expect(text)
}

fn q(value: f64, unit: &str) -> Quantity {
    Quantity::number(value).mul(eval(unit)).expect(unit)
}

fn assert_close(got: f64, want: f64, what: &str) {
    assert!(
        (got - want).abs() <= 1e-12 * want.abs(),
        "{what}: got {got:e}, want {want:e}"
    );
}

type D = Dimension;

/// 100π = 3000 rpm = 50 Hz of spin, hand-computed from π = 3.14159265358979323846.
const HUNDRED_PI: f64 = 314.159_265_358_979_3;

/// (value, unit expression, field dimension, SI value). All SI values are hand-computed;
/// π-multiples are written out from π = 3.14159265358979323846.
const CONVERSIONS: &[(f64, &str, Dimension, f64)] = &[
    (1.0, "m", D::LENGTH, 1.0),
    (3.0, "um", D::LENGTH, 3e-6),
    (7.0, "µm", D::LENGTH, 7e-6),
    (7.0, "μm", D::LENGTH, 7e-6),
    (2.0, "mm^2", D::AREA, 2e-6),
    (1.0, "mm^3", D::VOLUME, 1e-9),
    (2.0, "L", D::VOLUME, 2e-3),
    (250.0, "mL", D::VOLUME, 2.5e-4),
    (2.0, "kg", D::MASS, 2.0),
    (1.0, "g", D::MASS, 1e-3),
    (5.0, "mg", D::MASS, 5e-6),
    (20.0, "ms", D::TIME, 0.02),
    (15.0, "us", D::TIME, 1.5e-5),
    (2.0, "min", D::TIME, 120.0),
    (1.5, "h", D::TIME, 5400.0),
    (3.0, "A", D::CURRENT, 3.0),
    (20.0, "mA", D::CURRENT, 0.02),
    (293.15, "K", D::TEMPERATURE, 293.15),
    (1.0, "mmol", D::AMOUNT, 1e-3),
    (90.0, "deg", D::ANGLE, std::f64::consts::FRAC_PI_2),
    (3.0, "rev", D::ANGLE, 18.849_555_921_538_76), // 6π
    (0.5, "mrad", D::ANGLE, 5e-4),
    (2.0, "kHz", D::FREQUENCY, 2000.0),
    (10.0, "1/s", D::FREQUENCY, 10.0),
    (100.0, "km/h", D::VELOCITY, 27.777_777_777_777_78), // 100000/3600
    (9.81, "m/s^2", D::ACCELERATION, 9.81),
    (3.0, "kN", D::FORCE, 3000.0),
    (210.0, "GPa", D::PRESSURE, 2.1e11),
    (1.5, "MPa", D::PRESSURE, 1.5e6),
    (5.0, "mPa", D::PRESSURE, 5e-3),
    (1013.25, "hPa", D::PRESSURE, 101_325.0),
    (3.0, "bar", D::PRESSURE, 3e5),
    (100.0, "mbar", D::PRESSURE, 1e4),
    (7850.0, "kg/m^3", D::DENSITY, 7850.0),
    (7.85, "g/cm^3", D::DENSITY, 7850.0),
    (5.0, "N/mm", D::STIFFNESS, 5000.0),
    (2.0, "MN/m", D::STIFFNESS, 2e6),
    (1e3, "N*s/m", D::DAMPING, 1e3),
    (2.0, "kN*s/m", D::DAMPING, 2e3),
    (1.0, "N*s", D::IMPULSE, 1.0),
    (0.5, "kg*m^2", D::MOMENT_OF_INERTIA, 0.5),
    (4.0, "g*cm^2", D::MOMENT_OF_INERTIA, 4e-7),
    (4.0, "J", D::ENERGY, 4.0),
    (2.0, "N*m", D::TORQUE, 2.0),
    (60.0, "W", D::POWER, 60.0),
    (2.5, "kW", D::POWER, 2500.0),
    (3.0, "C", D::CHARGE, 3.0),
    (12.0, "V", D::VOLTAGE, 12.0),
    (11.0, "kV", D::VOLTAGE, 11_000.0),
    (250.0, "mV", D::VOLTAGE, 0.25),
    (4.0, "kOhm", D::RESISTANCE, 4000.0),
    (3.0, "kV/mm", D::ELECTRIC_FIELD, 3e6),
    (2.0, "V/um", D::VOLTAGE_PER_LENGTH, 2e6),
    (1e-3, "Pa*s", D::VISCOSITY, 1e-3),
    (1.0, "rad/s", D::ANGULAR_RATE, 1.0),
    (3000.0, "rpm", D::ANGULAR_RATE, HUNDRED_PI), // 100π
    (3.0, "krpm", D::ANGULAR_RATE, HUNDRED_PI),   // 3000 rpm
    (3000.0, "rev/min", D::ANGULAR_RATE, HUNDRED_PI),
    (50.0, "rev/s", D::ANGULAR_RATE, HUNDRED_PI),
    (180.0, "deg/s", D::ANGULAR_RATE, std::f64::consts::PI),
    // Spin given as a frequency: cycles per second times 2π (the coerce rule).
    (50.0, "Hz", D::ANGULAR_RATE, HUNDRED_PI),
    (1.0, "kHz", D::ANGULAR_RATE, 6_283.185_307_179_587),  // 2000π
    (10.0, "1/s", D::ANGULAR_RATE, 62.831_853_071_795_86), // 20π
];

#[test]
fn conversion_table_matches_hand_computed_si_values() {
    assert!(CONVERSIONS.len() >= 45);
    for &(value, unit, field, want) in CONVERSIONS {
        let what = format!("{value} {unit} as {field}");
        let got = coerce(q(value, unit), field).unwrap_or_else(|e| panic!("{what}: {e}"));
        assert_close(got, want, &what);
    }
}

#[test]
fn adding_length_and_time_is_a_mismatch() {
    let err = q(1.0, "m").add(q(1.0, "s")).unwrap_err();
    assert_eq!(
        err,
        QuantityError::Mismatch {
            op: "+",
            left: D::LENGTH,
            right: D::TIME
        }
    );
    assert_eq!(err.to_string(), "cannot apply `+` to length (m) and time (s)");
    assert!(matches!(
        q(1.0, "N").sub(q(1.0, "Pa")),
        Err(QuantityError::Mismatch { op: "-", .. })
    ));
}

#[test]
fn dimensioned_base_needs_an_integer_exponent() {
    let err = q(2.0, "m").pow(Quantity::number(1.5)).unwrap_err();
    assert_eq!(
        err,
        QuantityError::NonIntegerPowerOfDimensioned {
            base: D::LENGTH,
            exponent: 1.5
        }
    );
    assert!(q(2.0, "m").pow(Quantity::number(f64::NAN)).is_err());
    // An exponent off an integer by rounding noise counts as that integer: 2 m ^ 2 = 4 m².
    let squared = q(2.0, "m").pow(Quantity::number(2.0 + 1e-13)).expect("≈ 2");
    assert_eq!(squared, Quantity::new(4.0, D::AREA));
}

#[test]
fn dimensionless_base_takes_a_real_exponent() {
    // (4 mm / 1 mm)^1.5 = 4^1.5 = 8, hand-computed.
    let ratio = q(4.0, "mm").div(q(1.0, "mm")).expect("ratio");
    let got = ratio.pow(Quantity::number(1.5)).expect("dimensionless");
    assert_eq!(got.dim, D::NONE);
    assert_close(got.value, 8.0, "(4 mm / 1 mm)^1.5");
    let root = Quantity::number(-8.0).pow(Quantity::number(0.5));
    assert_eq!(root, Err(QuantityError::NotFinite));
}

#[test]
fn exponent_with_a_dimension_is_rejected() {
    let err = Quantity::number(2.0).pow(q(1.0, "s")).unwrap_err();
    assert_eq!(err, QuantityError::DimensionedExponent { exponent: D::TIME });
    assert_eq!(err.to_string(), "an exponent must be dimensionless, found time (s)");
}

#[test]
fn division_by_zero_is_not_finite() {
    let err = Quantity::number(1.0).div(Quantity::number(0.0)).unwrap_err();
    assert_eq!(err, QuantityError::NotFinite);
    let huge = Quantity::number(f64::MAX);
    assert_eq!(huge.mul(huge), Err(QuantityError::NotFinite));
}

#[test]
fn dimension_exponent_overflow_is_reported() {
    let m100 = q(1.0, "m").pow(Quantity::number(100.0)).expect("m^100 fits");
    assert_eq!(m100.mul(m100), Err(QuantityError::Overflow));
    assert_eq!(q(1.0, "m").pow(Quantity::number(1e300)), Err(QuantityError::Overflow));
}

#[test]
fn coerce_reports_expected_and_found() {
    let err = coerce(q(1.0, "m"), D::STIFFNESS).unwrap_err();
    assert_eq!(
        err,
        Mismatch {
            expected: D::STIFFNESS,
            found: D::LENGTH
        }
    );
    assert_eq!(err.to_string(), "expected stiffness (kg*s^-2), found length (m)");
}

#[test]
fn frequency_rule_applies_only_where_an_angular_rate_is_expected() {
    // An angular rate is never turned back into a frequency …
    assert!(coerce(q(1.0, "rad/s"), D::FREQUENCY).is_err());
    // … nor is a frequency doubled anywhere but at an angular-rate field …
    assert!(coerce(q(50.0, "Hz"), D::ANGLE).is_err());
    // … nor inside arithmetic.
    assert!(q(50.0, "Hz").add(q(10.0, "rad/s")).is_err());
    // Multiplying by one revolution converts cycles explicitly: 50 Hz * 1 rev = 100π rad/s.
    let spin = q(50.0, "Hz").mul(q(1.0, "rev")).expect("product");
    assert_eq!(spin.dim, D::ANGULAR_RATE);
    assert_close(spin.value, HUNDRED_PI, "50 Hz * 1 rev");
}

#[test]
fn two_pi_times_hertz_is_read_as_cycles_pitfall() {
    // 2*pi*50 Hz is a frequency, so the rule multiplies by 2π again: 200π² rad/s,
    // hand-computed as 200 * 9.869604401089358 = 1973.9208802178716.
    let two_pi_f = Quantity::number(std::f64::consts::TAU)
        .mul(q(50.0, "Hz"))
        .expect("product");
    let got = coerce(two_pi_f, D::ANGULAR_RATE).expect("frequency fits a rate");
    assert_close(got, 1_973.920_880_217_871_6, "2*pi*50 Hz as spin");
}

#[test]
fn whole_symbol_wins_over_prefix_split() {
    let cases: &[(&str, f64, Dimension)] = &[
        ("m", 1.0, D::LENGTH),
        ("min", 60.0, D::TIME),
        ("mm", 1e-3, D::LENGTH),
        ("Pa", 1.0, D::PRESSURE),
        ("mPa", 1e-3, D::PRESSURE),
        ("kg", 1.0, D::MASS),
        ("mg", 1e-6, D::MASS),
        ("krpm", 104.719_755_119_659_77, D::ANGULAR_RATE), // 1000 * 2π/60 = 100π/3
        ("h", 3600.0, D::TIME),
        ("cd", 1.0, D::LUMINOUS),
    ];
    for &(symbol, factor, dim) in cases {
        let unit = lookup(symbol).unwrap_or_else(|e| panic!("{e}"));
        assert_close(unit.factor, factor, symbol);
        assert_eq!(unit.dim, dim, "{symbol}");
    }
}

#[test]
fn unprefixable_units_reject_prefixes() {
    for symbol in ["kmin", "kh", "mdeg", "krev", "kkg", "mkg"] {
        assert!(lookup(symbol).is_err(), "{symbol}");
    }
}

#[test]
fn unknown_symbols_get_sensible_suggestions() {
    let suggestion = |s: &str| lookup(s).unwrap_err().suggestion;
    assert_eq!(suggestion("rmp").as_deref(), Some("rpm"));
    assert_eq!(suggestion("hz").as_deref(), Some("Hz"));
    assert_eq!(suggestion("KN").as_deref(), Some("kN"));
    assert_eq!(suggestion("Mpa").as_deref(), Some("MPa"));
    assert_eq!(suggestion("mm2").as_deref(), Some("mm^2"));
    assert_eq!(suggestion("s-1").as_deref(), Some("s^-1"));
    assert_eq!(suggestion("Pas").as_deref(), Some("Pa*s"));
    assert_eq!(suggestion("Nm").as_deref(), Some("N*m"));
    assert_eq!(suggestion("Ns").as_deref(), Some("N*s"));
    assert_eq!(suggestion("radd").as_deref(), Some("rad"));
    assert_eq!(suggestion("D_s"), None);
    assert_eq!(suggestion("x"), None);
    let err = lookup("rmp").unwrap_err();
    assert_eq!(err.to_string(), "unknown unit `rmp`; did you mean `rpm`?");
    assert_eq!(lookup("D_s").unwrap_err().to_string(), "unknown unit `D_s`");
}

#[test]
fn garbage_never_panics() {
    let long = "m".repeat(100_000);
    let mixed = "µ💥".repeat(10_000);
    for symbol in ["", " ", "💥", "µ", "μ", "^", "*", "m^2", "\u{0}", &long, &mixed] {
        let err = lookup(symbol).unwrap_err();
        assert_eq!(err.symbol, symbol);
    }
    assert_eq!(lookup("").unwrap_err().suggestion, None);
    assert_eq!(lookup("💥").unwrap_err().suggestion, None);
    assert_eq!(lookup(&long).unwrap_err().suggestion, None);
}

#[test]
fn describe_names_known_dimensions() {
    assert_eq!(D::STIFFNESS.describe(), "stiffness (kg*s^-2)");
    assert_eq!(D::LENGTH.describe(), "length (m)");
    assert_eq!(D::PRESSURE.to_string(), "pressure (kg*m^-1*s^-2)");
    assert_eq!(D::ANGULAR_RATE.to_string(), "angular rate (rad*s^-1)");
    assert_eq!(D::FREQUENCY.to_string(), "frequency (s^-1)");
    assert_eq!(D::NONE.to_string(), "dimensionless (1)");
    assert_eq!(D::DAMPING.name(), Some("damping coefficient"));
    let unnamed = D::LENGTH.powi(4).expect("m^4");
    assert_eq!(unnamed.name(), None);
    assert_eq!(unnamed.describe(), "m^4");
}

#[test]
fn tables_are_exposed_in_documented_order() {
    let symbols: Vec<&str> = units().iter().map(|u| u.symbol).collect();
    assert_eq!(&symbols[..3], ["m", "kg", "g"]);
    assert_eq!(symbols.last(), Some(&"rpm"));
    let micro: Vec<&str> = prefixes().iter().filter(|p| p.1 == "micro").map(|p| p.0).collect();
    assert_eq!(micro, ["u", "µ", "μ"]);
    assert!(prefixes().iter().any(|&(s, _, f)| s == "p" && f == 1e-12));
    assert!(prefixes().iter().any(|&(s, _, f)| s == "G" && f == 1e9));
}
