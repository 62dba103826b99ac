//! The surface syntax: precedence, quantities, comments, spans, and inputs that must not crash.

use crate::common::{assert_clean, codes, compile, primary_texts};

/// The position of node `r` when written `node r at EXPR` (SI metres).
fn position(expr: &str) -> f64 {
    let c = compile(&format!(
        "use std::materials::steel
         rotor t {{
             let d = 6 mm
             node l at 0 mm
             node r at {expr}
             shaft l -> r {{ diameter: d, material: steel }}
             bearing b at l {{ k: 1 N/m }}
         }}"
    ));
    assert_clean(&c);
    c.model.expect("model").rotors[0].nodes[1].x
}

/// Hand-evaluated: `*` and `/` before `+ -`, unary minus below `^`, `^` right-associative,
/// a unit binds to its number, `mm^2` is (mm)².
#[test]
fn precedence_and_units() {
    let cases = [
        ("2 mm + 3 mm * 2", 0.008),
        ("(2 mm + 3 mm) * 2", 0.010),
        ("10 mm / 2 * 3", 0.015),
        ("1 mm * 2^3", 0.008),
        ("1 mm * 2^3^2 / 256", 0.002), // 2^(3^2) = 512
        ("1 mm * -2^2 + 5 mm", 0.001), // -(2^2) = -4
        ("4 mm^2 / 2 mm", 0.002),      // (mm)² over mm
        ("d * 2", 0.012),
        ("pi * 1 m / pi", 1.0),
        ("1 m * (2 mm / 1 mm)^1.5 / 2^1.5", 1.0), // dimensionless base, non-integer power
        ("350mm", 0.35),
        ("1.5e2 mm", 0.15),
    ];
    for (expr, want) in cases {
        let got = position(expr);
        assert!((got - want).abs() < 1e-12, "{expr}: got {got}, want {want}");
    }
}

#[test]
fn comments_and_doc_comments() {
    let c = compile(
        "// a line comment
         /* a block
            comment */
         use std::materials::steel // trailing
         /// The rotor.
         /// Two lines of docs.
         rotor t {
             /// A station.
             node l at 0 mm /* inline */
             node r at 1 m
             //// four slashes: a plain comment
             shaft l -> r { /// the diameter
                            diameter: 1 cm * 2, material: steel }
             bearing b at l { k: 1 N/m }
         }",
    );
    assert_clean(&c);
    assert!((c.model.expect("model").rotors[0].shaft[0].outer_diameter - 0.02).abs() < 1e-15);
}

/// A doc comment after a line that ends in a value without a comma is a doc comment, not a
/// division by a comment (`700 mm` ⏎ `/// …` was `700 mm / // …` and a syntax error), in a
/// rotor's body and in a record; `a / b` still divides.
#[test]
fn a_doc_comment_after_a_value_is_a_doc_comment() {
    let c = compile(
        "material m {
             E: 2e11 Pa
             /// Poisson's ratio.
             nu: 0.3
             rho: 7800 kg/m^3
         }
         rotor t {
             let d = 12 mm / 2
             /// The left end.
             node l at 0 mm
             /// The right end.
             node r at 700 mm
             /// One segment.
             shaft l -> r { diameter: d, material: m }
             bearing b at l { k: 1 N/m }
         }",
    );
    assert_clean(&c);
    let model = c.model.expect("model");
    assert!((model.rotors[0].shaft[0].outer_diameter - 0.006).abs() < 1e-15);
    assert!((model.rotors[0].nodes.last().expect("nodes").x - 0.7).abs() < 1e-15);
}

/// A diagnostic on a value underlines exactly that value, not the blanks and comments after it.
#[test]
fn spans_exclude_trailing_blanks_and_comments() {
    let c = compile(
        "use std::materials::steel
         rotor t {
             node l at 0 mm
             node r at 100 mm + 3 s   // comment
             shaft l -> r { diameter: 6 mm, material: steel }
         }",
    );
    assert_eq!(codes(&c), vec!["rotor::unit::incompatible"]);
    assert_eq!(c.diagnostics[0].secondary.len(), 1);
    let rhs = c.sources.slice(c.diagnostics[0].secondary[0].span);
    assert_eq!((primary_texts(&c)[0].as_deref().unwrap_or(""), rhs), ("100 mm", "3 s"));
}

/// Keywords are contextual: `sensor` names a node, `at` and `step` are field names.
#[test]
fn keywords_as_names() {
    let c = compile(
        "use std::materials::steel
         rotor t {
             node sensor at 0 mm
             node disks at 1 m
             shaft sensor -> disks { diameter: 10 mm, material: steel }
             bearing inner at sensor { k: 1 N/m }
             er_damper er at disks { fluid: f, outer_radius: 45 mm, inner_radius: 10 mm, gap: 1 mm, mass: 1 g, k: 1 N/m }
             amplifier amp -> er { tau: 25 ms, gain: 1000, max_output: 3500 V }
             sensor gap at sensor
             controller ai: ai_switching { sensor: gap, amplifier: amp, step: 1 kV, settle: 0.1 s, period: 1 ms }
         }
         fluid f { alpha: 1 Pa, beta: 1, field_ref: 1 kV/mm, eta: 1 Pa*s }
         study u: unbalance of t { at: disks, mass: 1 g, radius: 1 mm, speed: 0 rpm to 100 rpm step 10 rpm, output: gap }",
    );
    assert_clean(&c);
}

/// No input crashes the front end: every one gives diagnostics and returns.
#[test]
fn hostile_inputs_give_diagnostics() {
    let long_line = format!("rotor t {{ let x = {} }}", "1 + ".repeat(5000) + "1");
    let deep = format!("rotor t {{ let x = {}1{} }}", "(".repeat(10_000), ")".repeat(10_000));
    let many_neg = format!("rotor t {{ let x = {}1 }}", "-".repeat(10_000));
    let pow_chain = format!("rotor t {{ let x = 1{} }}", "^1".repeat(10_000));
    let inputs = [
        "".to_string(),
        "rotor".to_string(),
        "rotor t {".to_string(),
        "\u{FEFF}".to_string(),
        "/* never closed".to_string(),
        "use \"never closed".to_string(),
        "rotor t { node a at 1e999 m }".to_string(),
        "💥 rotor ☃".to_string(),
        long_line,
        deep,
        many_neg,
        pow_chain,
    ];
    for input in &inputs {
        let c = compile(input);
        assert!(
            !c.diagnostics.is_empty(),
            "no diagnostic for {:?}",
            &input[..input.len().min(40)]
        );
    }
}
