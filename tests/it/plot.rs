//! Tests for `rotor::report::plot`: determinism, robustness against awkward data, and the
//! content of the SVG (texts, decade labels, one polyline per visible line).
//!
//! `ROTOR_PLOT_DIR=/some/dir cargo test plot::` also writes the typical-use examples there as
//! SVG, for looking at (e.g. `rsvg-convert -o campbell.png campbell.svg`).

use rotor::report::plot::{envelope, svg, svg_grid, text_width, Chart, Mark, Note, Series};

// ---------------------------------------------------------------------------------------------
// Helpers

fn series(label: &str, points: Vec<(f64, f64)>, mark: Mark, color: usize) -> Series {
    Series {
        label: label.to_string(),
        points,
        mark,
        color,
    }
}

fn line(label: &str, points: Vec<(f64, f64)>, color: usize) -> Series {
    series(label, points, Mark::Line, color)
}

fn chart(title: &str, x_label: &str, y_label: &str, series: Vec<Series>) -> Chart {
    Chart::new(title, x_label, y_label, series)
}

/// A tick label's value: plain (`0.25`), or a power of ten (`10⁻⁴`, `2.5×10⁶`).
fn value(label: &str) -> Option<f64> {
    if let Ok(v) = label.parse() {
        return Some(v);
    }
    let (mantissa, power) = match label.split_once('×') {
        Some((m, p)) => (m.parse::<f64>().ok()?, p),
        None if label.starts_with('-') => (-1.0, &label[1..]),
        None => (1.0, label),
    };
    let exponent: String = power
        .strip_prefix("10")?
        .chars()
        .map(|c| match c {
            '⁻' => Some('-'),
            c => "⁰¹²³⁴⁵⁶⁷⁸⁹"
                .chars()
                .position(|d| d == c)
                .map(|d| char::from(b'0' + d as u8)),
        })
        .collect::<Option<String>>()?;
    Some(mantissa * 10f64.powi(exponent.parse().ok()?))
}

fn linspace(a: f64, b: f64, n: usize) -> Vec<f64> {
    (0..n).map(|i| a + (b - a) * i as f64 / (n - 1) as f64).collect()
}

/// A document that starts with `<svg`, ends with `</svg>`, has balanced tags, quoted
/// attributes, known entities and no stray `<`/`>`. Panics with the reason otherwise.
fn check_well_formed(doc: &str) {
    let doc = doc.trim();
    assert!(
        doc.starts_with("<svg"),
        "does not start with <svg: {:?}",
        &doc[..doc.len().min(60)]
    );
    assert!(doc.ends_with("</svg>"), "does not end with </svg>");
    let mut stack: Vec<&str> = Vec::new();
    let mut rest = doc;
    while let Some(open) = rest.find('<') {
        check_text(&rest[..open]);
        let after = &rest[open + 1..];
        let close =
            tag_end(after).unwrap_or_else(|| panic!("unterminated tag near {:?}", &after[..after.len().min(60)]));
        let tag = &after[..close];
        rest = &after[close + 1..];
        if let Some(name) = tag.strip_prefix('/') {
            let top = stack
                .pop()
                .unwrap_or_else(|| panic!("closing </{name}> with nothing open"));
            assert_eq!(top, name.trim(), "mismatched closing tag");
            continue;
        }
        let self_closing = tag.ends_with('/');
        let body = tag.trim_end_matches('/');
        let name_end = body.find(|c: char| c.is_whitespace()).unwrap_or(body.len());
        let name = &body[..name_end];
        assert!(
            !name.is_empty() && name.chars().all(|c| c.is_ascii_alphanumeric() || c == '-' || c == ':'),
            "bad tag name {name:?}"
        );
        check_attributes(&body[name_end..]);
        if !self_closing {
            stack.push(name);
        }
        if stack.is_empty() {
            assert!(rest.trim().is_empty(), "content after the root element");
        }
    }
    check_text(rest);
    assert!(stack.is_empty(), "unclosed tags: {stack:?}");
}

/// The end of a tag (the `>` outside quotes).
fn tag_end(s: &str) -> Option<usize> {
    let mut quoted = false;
    for (i, c) in s.char_indices() {
        match c {
            '"' => quoted = !quoted,
            '>' if !quoted => return Some(i),
            '<' if !quoted => return None,
            _ => {}
        }
    }
    None
}

fn check_attributes(mut s: &str) {
    loop {
        s = s.trim_start();
        if s.is_empty() {
            return;
        }
        let eq = s.find('=').unwrap_or_else(|| panic!("attribute without value: {s:?}"));
        let name = s[..eq].trim();
        assert!(
            name.chars().all(|c| c.is_ascii_alphanumeric() || c == '-' || c == ':'),
            "bad attribute {name:?}"
        );
        let value = s[eq + 1..]
            .strip_prefix('"')
            .unwrap_or_else(|| panic!("unquoted attribute {name}"));
        let end = value
            .find('"')
            .unwrap_or_else(|| panic!("unterminated attribute {name}"));
        check_text(&value[..end]);
        s = &value[end + 1..];
    }
}

/// Character data: no raw `<`, `>`, only the XML entities, no control characters.
fn check_text(s: &str) {
    assert!(!s.contains('<') && !s.contains('>'), "raw angle bracket in {s:?}");
    for (i, _) in s.match_indices('&') {
        let entity = &s[i..];
        assert!(
            ["&amp;", "&lt;", "&gt;", "&quot;", "&apos;", "&#"]
                .iter()
                .any(|e| entity.starts_with(e)),
            "bad entity in {s:?}"
        );
    }
    assert!(
        !s.chars().any(|c| c.is_control() && c != '\n' && c != '\t' && c != '\r'),
        "control character in {s:?}"
    );
}

/// The words drawn: the content of every `<text>` element, unescaped.
fn texts(doc: &str) -> Vec<String> {
    doc.split("<text")
        .skip(1)
        .filter_map(|t| {
            let start = t.find('>')? + 1;
            let end = t.find("</text>")?;
            Some(
                t[start..end]
                    .trim()
                    .replace("&lt;", "<")
                    .replace("&gt;", ">")
                    .replace("&quot;", "\"")
                    .replace("&apos;", "'")
                    .replace("&amp;", "&"),
            )
        })
        .collect()
}

fn has_text(doc: &str, want: &str) -> bool {
    texts(doc).iter().any(|t| t == want)
}

fn count(doc: &str, what: &str) -> usize {
    doc.matches(what).count()
}

/// The `points` of every polyline, in pixels (user units over the viewBox scale).
fn polylines(doc: &str) -> Vec<Vec<(f64, f64)>> {
    let scale = scale(doc);
    doc.split("<polyline")
        .skip(1)
        .map(|p| {
            let start = p.find("points=\"").expect("points") + 8;
            let end = start + p[start..].find('"').expect("end of points");
            p[start..end]
                .split_whitespace()
                .map(|xy| {
                    let (x, y) = xy.split_once(',').expect("x,y");
                    (
                        x.parse::<f64>().expect("x") / scale,
                        y.parse::<f64>().expect("y") / scale,
                    )
                })
                .collect()
        })
        .collect()
}

/// The size the document declares.
fn size(doc: &str) -> (f64, f64) {
    let attr = |name: &str| -> f64 {
        let key = format!("{name}=\"");
        let start = doc.find(&key).expect(name) + key.len();
        doc[start..start + doc[start..].find('"').unwrap()].parse().unwrap()
    };
    (attr("width"), attr("height"))
}

/// viewBox units per pixel.
fn scale(doc: &str) -> f64 {
    let start = doc.find("viewBox=\"").expect("viewBox") + 9;
    let view: Vec<f64> = doc[start..start + doc[start..].find('"').unwrap()]
        .split_whitespace()
        .map(|v| v.parse().unwrap())
        .collect();
    view[2] / size(doc).0
}

/// Writes `doc` as `name`.svg into $ROTOR_PLOT_DIR when that is set.
fn keep(name: &str, doc: &str) {
    if let Some(dir) = std::env::var_os("ROTOR_PLOT_DIR") {
        let path = std::path::Path::new(&dir).join(format!("{name}.svg"));
        std::fs::write(&path, doc).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    }
}

// ---------------------------------------------------------------------------------------------
// The typical uses

/// Campbell diagram: 6 modes, forward and backward whirl, the 1× line dashed, critical speeds
/// as hollow circles.
fn campbell() -> Chart {
    let speeds = linspace(0.0, 10_000.0, 41);
    let modes = [
        (45.0, 0.0020),
        (120.0, 0.0042),
        (210.0, 0.0060),
        (330.0, 0.0030),
        (450.0, 0.0050),
        (560.0, 0.0022),
    ];
    let mut list = Vec::new();
    let mut critical = Vec::new();
    for (i, &(f0, slope)) in modes.iter().enumerate() {
        for (whirl, sign) in [("F", 1.0), ("B", -1.0)] {
            let points = speeds.iter().map(|&n| (n, f0 + sign * slope * n)).collect();
            list.push(series(&format!("mode {} {whirl}", i + 1), points, Mark::Line, i));
            let n = f0 / (1.0 / 60.0 - sign * slope);
            if (0.0..=10_000.0).contains(&n) {
                critical.push((n, n / 60.0));
            }
        }
    }
    list.push(series(
        "1×",
        vec![(0.0, 0.0), (10_000.0, 10_000.0 / 60.0)],
        Mark::Dashed,
        7,
    ));
    list.push(series("critical speeds", critical, Mark::Circles, 3));
    Chart {
        x_range: Some((0.0, 10_000.0)),
        y_range: Some((0.0, 600.0)),
        ..chart("Campbell diagram", "speed (rpm)", "frequency (Hz)", list)
    }
}

/// Unbalance response amplitude in metres, log axis, three supply voltages.
fn unbalance() -> Chart {
    let speeds = linspace(0.0, 12_000.0, 241);
    let list = [(100.0, 0.08), (200.0, 0.15), (300.0, 0.3)]
        .iter()
        .enumerate()
        .map(|(i, &(volts, zeta))| {
            let points = speeds
                .iter()
                .map(|&n| {
                    let r: f64 = n / 4_200.0;
                    let a = 2e-5 * (r * r + 0.05) / ((1.0 - r * r).powi(2) + (2.0 * zeta * r).powi(2)).sqrt();
                    (n, a)
                })
                .collect();
            line(&format!("{volts} V"), points, i)
        })
        .collect();
    Chart {
        y_log: true,
        ..chart("Unbalance response at bearing A", "speed (rpm)", "amplitude (m)", list)
    }
}

/// FRF: magnitude in dB and phase in degrees of two modes.
fn frf() -> Vec<Chart> {
    let f = linspace(1.0, 500.0, 500);
    let h = |f: f64| {
        let mode = |fn_: f64, z: f64, g: f64| {
            let r = f / fn_;
            let (re, im) = (1.0 - r * r, 2.0 * z * r);
            let d = re * re + im * im;
            (g * re / d, -g * im / d)
        };
        let (a, b) = mode(85.0, 0.03, 1e-6);
        let (c, d) = mode(310.0, 0.05, 4e-7);
        (a + c, b + d)
    };
    let magnitude = f.iter().map(|&f| (f, 20.0 * h(f).0.hypot(h(f).1).log10())).collect();
    let phase = f.iter().map(|&f| (f, h(f).1.atan2(h(f).0).to_degrees())).collect();
    vec![
        chart(
            "Receptance at the disc",
            "frequency (Hz)",
            "magnitude (dB re 1 m/N)",
            vec![line("", magnitude, 0)],
        ),
        Chart {
            y_range: Some((-180.0, 180.0)),
            ..chart("", "frequency (Hz)", "phase (°)", vec![line("", phase, 0)])
        },
    ]
}

/// Mode shapes along a 1.2 m shaft, one panel per mode, with the nodes as dots.
fn mode_shapes() -> Vec<Chart> {
    let x = linspace(0.0, 1200.0, 25);
    [48.2, 131.7, 262.4, 431.0, 640.9]
        .iter()
        .enumerate()
        .map(|(k, &f)| {
            let w = |x: f64| {
                let s = x / 1200.0;
                ((k as f64 + 1.0) * std::f64::consts::PI * (0.1 + 0.8 * s)).sin() * (1.0 - 0.3 * s)
            };
            let fine: Vec<_> = linspace(0.0, 1200.0, 121).iter().map(|&x| (x, w(x))).collect();
            let nodes: Vec<_> = x.iter().map(|&x| (x, w(x))).collect();
            chart(
                &format!("mode {}: {f} Hz", k + 1),
                "axial position (mm)",
                "deflection (–)",
                vec![
                    line("", vec![(0.0, 0.0), (1200.0, 0.0)], 7),
                    line("", fine, k),
                    series("", nodes, Mark::Dots, k),
                ],
            )
        })
        .collect()
}

/// Time history: orbit coordinates during a run-up with a dropout (NaN) in the middle.
fn time_history() -> Chart {
    let t = linspace(0.0, 0.5, 2001);
    let x = t
        .iter()
        .map(|&t| {
            let v = 40e-6 * (2.0 * std::f64::consts::PI * (50.0 + 60.0 * t) * t).sin() * (1.0 + 2.0 * t);
            (t, if (0.30..0.31).contains(&t) { f64::NAN } else { v })
        })
        .collect();
    let y = t
        .iter()
        .map(|&t| {
            (
                t,
                30e-6 * (2.0 * std::f64::consts::PI * (50.0 + 60.0 * t) * t).cos() * (1.0 + 2.0 * t),
            )
        })
        .collect();
    chart(
        "Displacement at probe 1",
        "time (s)",
        "displacement (m)",
        vec![line("x", x, 0), line("y", y, 3)],
    )
}

// ---------------------------------------------------------------------------------------------
// Tests

#[test]
fn the_same_chart_gives_the_same_bytes() {
    for c in [campbell(), unbalance(), time_history()] {
        assert_eq!(svg(&c, 800, 500), svg(&c.clone(), 800, 500), "{}", c.title);
    }
    assert_eq!(
        svg_grid(&mode_shapes(), 3, 400, 300, "Mode shapes"),
        svg_grid(&mode_shapes(), 3, 400, 300, "Mode shapes")
    );
}

#[test]
fn the_typical_uses_are_well_formed_and_labelled() {
    let c = svg(&campbell(), 900, 560);
    keep("campbell", &c);
    check_well_formed(&c);
    for t in [
        "Campbell diagram",
        "speed (rpm)",
        "frequency (Hz)",
        "mode 1 F",
        "mode 6 B",
        "1×",
        "critical speeds",
    ] {
        assert!(has_text(&c, t), "{t} missing");
    }
    assert!(has_text(&c, "10000") && has_text(&c, "600"), "{:?}", texts(&c));
    assert!(c.contains("stroke-dasharray"), "the 1× line is dashed");
    assert!(
        count(&c, "fill=\"none\" stroke=") >= 4,
        "critical speeds are hollow circles"
    );

    let small = svg(&campbell(), 480, 300);
    keep("campbell_small", &small);
    check_well_formed(&small);

    let u = svg(&unbalance(), 800, 500);
    keep("unbalance", &u);
    check_well_formed(&u);
    for t in ["100 V", "200 V", "300 V", "10⁻⁶", "10⁻⁵", "10⁻⁴"] {
        assert!(has_text(&u, t), "{t} missing from {:?}", texts(&u));
    }

    let f = svg_grid(&frf(), 1, 800, 330, "FRF, bearing A to disc");
    keep("frf", &f);
    check_well_formed(&f);
    assert_eq!(size(&f).0, 800.0);
    assert!(size(&f).1 > 660.0, "two panels and a title");
    for t in [
        "FRF, bearing A to disc",
        "Receptance at the disc",
        "phase (°)",
        "-180",
        "-90",
        "0",
        "90",
        "180",
    ] {
        assert!(has_text(&f, t), "{t} missing from {:?}", texts(&f));
    }

    let m = svg_grid(&mode_shapes(), 3, 400, 300, "Mode shapes");
    keep("modes", &m);
    check_well_formed(&m);
    assert_eq!(size(&m).0, 1200.0);
    for k in 1..=5 {
        assert!(
            texts(&m).iter().any(|t| t.starts_with(&format!("mode {k}:"))),
            "mode {k}"
        );
    }

    let t = svg(&time_history(), 800, 400);
    keep("time", &t);
    check_well_formed(&t);
    assert_eq!(count(&t, "<polyline"), 3, "the dropout splits x into two lines");
}

#[test]
fn awkward_data_gives_a_valid_document() {
    let nan = f64::NAN;
    let inf = f64::INFINITY;
    let cases: Vec<(&str, Chart)> = vec![
        ("empty chart", chart("", "", "", vec![])),
        ("empty series", chart("t", "x", "y", vec![line("a", vec![], 0)])),
        (
            "all NaN",
            chart(
                "t",
                "x",
                "y",
                vec![line("a", vec![(nan, nan), (1.0, nan), (nan, 2.0)], 0)],
            ),
        ),
        (
            "infinities",
            chart(
                "t",
                "x",
                "y",
                vec![line("a", vec![(inf, 1.0), (1.0, -inf), (-inf, inf)], 0)],
            ),
        ),
        (
            "single point",
            chart("t", "x", "y", vec![series("a", vec![(3.0, 4.0)], Mark::Circles, 0)]),
        ),
        (
            "single point line",
            chart("t", "x", "y", vec![line("a", vec![(3.0, 4.0)], 0)]),
        ),
        (
            "equal values",
            chart(
                "t",
                "x",
                "y",
                vec![line("a", vec![(2.0, 5.0), (2.0, 5.0), (2.0, 5.0)], 0)],
            ),
        ),
        (
            "zeros",
            chart("t", "x", "y", vec![line("a", vec![(0.0, 0.0), (0.0, 0.0)], 0)]),
        ),
        (
            "huge",
            chart(
                "t",
                "x",
                "y",
                vec![line("a", vec![(-1e308, 1e300), (1e308, f64::MAX), (0.0, -f64::MAX)], 0)],
            ),
        ),
        (
            "tiny",
            chart(
                "t",
                "x",
                "y",
                vec![line("a", vec![(0.0, 1e-310), (1e-300, 3e-310), (2e-300, 5e-324)], 0)],
            ),
        ),
        (
            "offset",
            chart(
                "t",
                "x",
                "y",
                vec![line("a", vec![(1e16, 1.0), (1e16 + 2.0, 1.0 + 1e-15)], 0)],
            ),
        ),
        (
            "many points",
            chart(
                "t",
                "x",
                "y",
                vec![line(
                    "a",
                    (0..20_000).map(|i| (i as f64, (i as f64 * 0.1).sin())).collect(),
                    0,
                )],
            ),
        ),
        (
            "awkward text",
            chart(
                "<b>&\"'\u{0}\n",
                "a\tb",
                "µ°×",
                vec![line("<&>", vec![(0.0, 1.0), (1.0, 2.0)], usize::MAX)],
            ),
        ),
    ];
    let mut cases = cases;
    let log = |name, points: Vec<(f64, f64)>| {
        (
            name,
            Chart {
                y_log: true,
                ..chart(
                    "t",
                    "x",
                    "y",
                    vec![line("a", points, 0), series("b", vec![(1.0, 0.0)], Mark::Dots, 1)],
                )
            },
        )
    };
    cases.push(log(
        "log with zero and negatives",
        vec![(0.0, 0.0), (1.0, -1.0), (2.0, 1e-3), (3.0, 0.0), (4.0, 2e-3)],
    ));
    cases.push(log("log all non-positive", vec![(0.0, 0.0), (1.0, -1.0)]));
    cases.push(log("log one decade value", vec![(0.0, 1e-3), (1.0, 1e-3)]));
    cases.push(log("log huge span", vec![(0.0, 5e-324), (1.0, f64::MAX)]));
    cases.push(log("log narrow", vec![(0.0, 2.1e-5), (1.0, 2.3e-5)]));
    let ranges = [
        (Some((nan, 1.0)), Some((inf, -inf))),
        (Some((5.0, 5.0)), Some((3.0, 3.0))),
        (Some((10.0, -10.0)), Some((1.0, -1.0))),
        (Some((-1e308, 1e308)), Some((0.0, 0.0))),
    ];
    for (x_range, y_range) in ranges {
        cases.push((
            "ranges",
            Chart {
                x_range,
                y_range,
                ..chart("t", "x", "y", vec![line("a", vec![(0.0, 1.0), (2.0, 3.0)], 0)])
            },
        ));
        cases.push((
            "log ranges",
            Chart {
                x_range,
                y_range,
                y_log: true,
                ..chart("t", "x", "y", vec![line("a", vec![(0.0, 1.0), (2.0, 3.0)], 0)])
            },
        ));
    }

    for (name, c) in &cases {
        for (w, h) in [(800, 500), (0, 0), (1, 1), (40, 30), (3000, 120), (120, 3000)] {
            let doc =
                std::panic::catch_unwind(|| svg(c, w, h)).unwrap_or_else(|_| panic!("{name} at {w}×{h} panicked"));
            check_well_formed(&doc);
        }
    }
    for name in [
        "empty chart",
        "empty series",
        "all NaN",
        "infinities",
        "log all non-positive",
    ] {
        let c = &cases.iter().find(|(n, _)| *n == name).unwrap().1;
        assert!(has_text(&svg(c, 600, 400), "no data"), "{name} says no data");
    }
    let awkward = svg(&cases.iter().find(|(n, _)| *n == "awkward text").unwrap().1, 600, 400);
    assert!(has_text(&awkward, "<b>&\"'"), "{:?}", texts(&awkward));
    assert!(has_text(&awkward, "<&>"));

    let all: Vec<Chart> = cases.into_iter().map(|(_, c)| c).collect();
    keep("awkward", &svg_grid(&all, 5, 300, 200, "awkward data"));
    for columns in [0, 1, 4, 100] {
        check_well_formed(&svg_grid(&all, columns, 300, 200, "all of them"));
    }
    let none = svg_grid(&[], 3, 300, 200, "");
    check_well_formed(&none);
    assert!(has_text(&none, "no data"));
}

#[test]
fn one_polyline_per_line_series_with_two_finite_points() {
    let nan = f64::NAN;
    let list = vec![
        line("solid", vec![(0.0, 0.0), (1.0, 1.0), (2.0, 0.5)], 0),
        series("dashed", vec![(0.0, 1.0), (2.0, 1.0)], Mark::Dashed, 1),
        line("one point", vec![(1.0, 0.2)], 2),
        line("one finite point", vec![(nan, 0.2), (1.5, 0.3), (nan, nan)], 3),
        series("dots", vec![(0.5, 0.5), (1.5, 0.5)], Mark::Dots, 4),
        series("circles", vec![(0.5, 0.7), (1.5, 0.7)], Mark::Circles, 5),
        line("", vec![(0.0, 0.3), (2.0, 0.3)], 6),
        line("empty", vec![], 7),
    ];
    let expected = list
        .iter()
        .filter(|s| matches!(s.mark, Mark::Line | Mark::Dashed))
        .filter(|s| s.points.iter().filter(|p| p.0.is_finite() && p.1.is_finite()).count() >= 2)
        .count();
    let doc = svg(&chart("lines", "x", "y", list), 640, 400);
    assert_eq!(expected, 3);
    assert_eq!(count(&doc, "<polyline"), expected);
    assert_eq!(
        count(&doc, "stroke-dasharray"),
        2,
        "the dashed line and its legend glyph"
    );
    assert_eq!(count(&doc, "<circle"), 4 + 2, "the markers and two legend glyphs");
    for t in ["solid", "dashed", "one point", "dots", "circles", "empty"] {
        assert!(has_text(&doc, t), "legend entry {t}");
    }
}

#[test]
fn a_non_finite_point_breaks_the_line() {
    let points = vec![
        (0.0, 0.0),
        (1.0, 1.0),
        (2.0, f64::NAN),
        (3.0, 1.0),
        (4.0, 0.0),
        (f64::INFINITY, 1.0),
        (5.0, 1.0),
        (6.0, 2.0),
    ];
    let doc = svg(&chart("gaps", "x", "y", vec![line("", points, 0)]), 640, 400);
    assert_eq!(count(&doc, "<polyline"), 3);
    // The pieces do not join: each ends left of where the next starts.
    let lines = polylines(&doc);
    for w in lines.windows(2) {
        assert!(w[0].last().unwrap().0 < w[1].first().unwrap().0);
    }
}

#[test]
fn log_axis_skips_non_positive_values_and_labels_decades() {
    let points = vec![
        (0.0, 3e-6),
        (1.0, 0.0),
        (2.0, 2e-5),
        (3.0, 4e-4),
        (4.0, -1.0),
        (5.0, 8e-4),
    ];
    let c = Chart {
        y_log: true,
        ..chart("log", "x", "y", vec![line("a", points, 0)])
    };
    let doc = svg(&c, 640, 400);
    check_well_formed(&doc);
    for t in ["10⁻⁶", "10⁻⁵", "10⁻⁴", "10⁻³"] {
        assert!(has_text(&doc, t), "{t} missing from {:?}", texts(&doc));
    }
    assert!(
        !has_text(&doc, "10⁻⁷") && !has_text(&doc, "10⁻²"),
        "the range is whole decades around the data"
    );
    assert_eq!(count(&doc, "<polyline"), 1, "only (2, 2e-5)–(3, 4e-4) is unbroken");
}

#[test]
fn linear_tick_labels_are_short() {
    let cases = [
        (0.0, 0.3),
        (0.1, 0.7),
        (-2.5e-4, 7.5e-4),
        (1e6, 3e6),
        (0.0, 10_000.0),
        (-1.0, 1.0),
        (1e-9, 3e-9),
        (299.7, 300.2),
    ];
    for (a, b) in cases {
        let c = chart("", "", "", vec![line("", vec![(a, a), (b, b)], 0)]);
        let doc = svg(&c, 640, 400);
        let labels = texts(&doc);
        assert!(labels.len() >= 4, "{a}..{b}: {labels:?}");
        for l in &labels {
            let v: f64 = value(l).unwrap_or_else(|| panic!("{a}..{b}: label {l:?} is not a number"));
            assert!(
                v >= a - (b - a) * 0.1 && v <= b + (b - a) * 0.1,
                "{a}..{b}: {l} outside the range"
            );
            let mantissa = l.split('×').next().unwrap();
            // Leading zeros never count, nor trailing zeros of an integer (10000: 1 figure).
            let mantissa = mantissa.trim_start_matches(['-', '0', '.']);
            let mantissa = if mantissa.contains('.') {
                mantissa
            } else {
                mantissa.trim_end_matches('0')
            };
            let digits = mantissa.chars().filter(char::is_ascii_digit).count();
            assert!(digits <= 4, "{a}..{b}: {l} has more than 4 significant figures");
        }
    }
    let doc = svg(
        &chart("", "", "", vec![line("", vec![(0.0, 0.0), (0.3, 0.3)], 0)]),
        640,
        400,
    );
    let values: Vec<f64> = texts(&doc).iter().map(|t| t.parse().unwrap()).collect();
    assert!(values.contains(&0.3) && values.contains(&0.1), "{:?}", texts(&doc));
}

#[test]
fn fixed_ranges_clip_the_data() {
    let points: Vec<_> = linspace(-10.0, 10.0, 201).into_iter().map(|x| (x, x * x)).collect();
    let c = Chart {
        x_range: Some((-2.0, 2.0)),
        ..chart("zoom", "x", "y", vec![line("", points, 0)])
    };
    let doc = svg(&c, 640, 400);
    let lines = polylines(&doc);
    assert_eq!(lines.len(), 1);
    // The y range follows the points in view (0..4), so the parabola spans the plot height and
    // every vertex stays inside the document.
    let (w, h) = size(&doc);
    let ys: Vec<f64> = lines[0].iter().map(|p| p.1).collect();
    assert!(lines[0]
        .iter()
        .all(|&(x, y)| (0.0..=w).contains(&x) && (0.0..=h).contains(&y)));
    let span = ys.iter().cloned().fold(f64::MIN, f64::max) - ys.iter().cloned().fold(f64::MAX, f64::min);
    assert!(span > 0.6 * h, "span {span} of {h}");
    let values: Vec<f64> = texts(&doc).iter().filter_map(|t| t.parse().ok()).collect();
    for v in [-2.0, 2.0, 4.0] {
        assert!(values.contains(&v), "{v} is labelled: {:?}", texts(&doc));
    }

    let c = Chart {
        y_range: Some((10.0, 20.0)),
        x_range: Some((-2.0, 2.0)),
        ..c
    };
    assert_eq!(count(&svg(&c, 640, 400), "<polyline"), 0, "nothing in view");
}

#[test]
fn legend_only_when_a_series_has_a_label() {
    let unlabelled = chart("t", "x", "y", vec![line("", vec![(0.0, 0.0), (1.0, 1.0)], 0)]);
    let labelled = chart("t", "x", "y", vec![line("shaft", vec![(0.0, 0.0), (1.0, 1.0)], 0)]);
    assert_eq!(count(&svg(&unlabelled, 640, 400), "<rect"), 1, "the background only");
    let doc = svg(&labelled, 640, 400);
    assert_eq!(count(&doc, "<rect"), 2, "background and legend box");
    assert!(has_text(&doc, "shaft"));
}

#[test]
fn colours_wrap_around_the_palette() {
    let stroke = |color| {
        let doc = svg(
            &chart("", "", "", vec![line("", vec![(0.0, 0.0), (1.0, 1.0)], color)]),
            300,
            200,
        );
        let p = &doc[doc.find("<polyline").unwrap()..];
        let s = p.find("stroke=\"").unwrap() + 8;
        p[s..s + 7].to_string()
    };
    let first: Vec<String> = (0..10).map(stroke).collect();
    let mut distinct = first.clone();
    distinct.sort();
    distinct.dedup();
    assert!(distinct.len() >= 8, "{first:?}");
    assert_eq!(stroke(10), first[0]);
    assert_eq!(stroke(23), first[3]);
}

/// The font sizes of the `<text>` elements.
fn font_sizes(doc: &str) -> Vec<f64> {
    doc.split("<text")
        .skip(1)
        .filter_map(|t| {
            let k = t.find("font-size=\"")? + 11;
            t[k..k + t[k..].find('"')?].parse().ok()
        })
        .collect()
}

/// Envelope decimation keeps the global maximum and minimum exactly, where thinning to the
/// same number of points does not: a 1964 Hz tone sampled every 50 µs for 1 s (the paper's
/// Fig. 10 case, decaying), into 520 columns.
#[test]
fn envelope_keeps_the_extremes_exactly() {
    let n = 20_001;
    let t: Vec<f64> = (0..n).map(|i| i as f64 * 5e-5).collect();
    let y: Vec<f64> = t
        .iter()
        .map(|&t| (-3.0 * t).exp() * (std::f64::consts::TAU * 1964.0 * t + 0.3).sin() + 0.1 * t)
        .collect();
    let max = y.iter().cloned().fold(f64::MIN, f64::max);
    let min = y.iter().cloned().fold(f64::MAX, f64::min);
    let points = envelope(&t, &y, &y, (0.0, 1.0), 520);
    assert!(points.len() <= 2 * 520, "{} points", points.len());
    let got_max = points.iter().map(|p| p.1).fold(f64::MIN, f64::max);
    let got_min = points.iter().map(|p| p.1).fold(f64::MAX, f64::min);
    assert_eq!(got_max, max, "global maximum");
    assert_eq!(got_min, min, "global minimum");
    // Every k-th sample (the old thinning) misses the peak by more than 1 %.
    let thinned = y.iter().step_by(n / 520).cloned().fold(f64::MIN, f64::max);
    assert!(
        thinned < 0.99 * max,
        "the case must be one thinning gets wrong: {thinned} vs {max}"
    );
    // Bands (each point standing for several steps) are honoured too, and a window leaves out
    // what lies outside it.
    let lo: Vec<f64> = y.iter().map(|v| v - 1.0).collect();
    let hi: Vec<f64> = y.iter().map(|v| v + 1.0).collect();
    let windowed = envelope(&t, &lo, &hi, (0.5, 0.6), 100);
    let inside: Vec<usize> = (0..n).filter(|&i| (0.5..=0.6).contains(&t[i])).collect();
    let want = inside.iter().map(|&i| hi[i]).fold(f64::MIN, f64::max);
    assert_eq!(windowed.iter().map(|p| p.1).fold(f64::MIN, f64::max), want);
    assert!(windowed.iter().all(|p| (0.5..=0.6).contains(&p.0)));
}

/// Integral data (element counts) get whole-number ticks only, never 1.5.
#[test]
fn integral_data_get_integer_ticks() {
    let c = chart(
        "",
        "elements",
        "f",
        vec![line("", vec![(1.0, 47.09), (2.0, 47.0912), (3.0, 47.09119)], 0)],
    );
    let doc = svg(&c, 520, 340);
    let labels = texts(&doc);
    for x in ["1", "2", "3"] {
        assert!(has_text(&doc, x), "{x} missing from {labels:?}");
    }
    assert!(!has_text(&doc, "1.5") && !has_text(&doc, "2.5"), "{labels:?}");
    // The y labels of a nearly flat curve have at most 5 significant figures, never `4.709119e1`.
    for l in labels.iter().filter(|l| value(l).is_some()) {
        assert!(!l.contains('e'), "{l}");
        let digits = l.chars().filter(char::is_ascii_digit).count();
        assert!(digits <= 6, "{l} in {labels:?}");
    }
}

/// Log axes are labelled by decades as powers of ten (outside 0.01…10000) or plain numbers.
#[test]
fn log_axes_are_labelled_by_decades() {
    let c = Chart {
        y_log: true,
        ..chart("", "x", "y", vec![line("", vec![(0.0, 2e-7), (1.0, 3e-3)], 0)])
    };
    let doc = svg(&c, 520, 340);
    for t in ["10⁻⁶", "10⁻⁵", "10⁻⁴", "10⁻³"] {
        assert!(has_text(&doc, t), "{t} missing from {:?}", texts(&doc));
    }
    assert!(texts(&doc).iter().all(|t| !t.contains("e-")), "{:?}", texts(&doc));
    let c = Chart {
        y_log: true,
        ..chart("", "x", "y", vec![line("", vec![(0.0, 0.5), (1.0, 400.0)], 0)])
    };
    let doc = svg(&c, 520, 340);
    for t in ["0.1", "1", "10", "100", "1000"] {
        assert!(has_text(&doc, t), "{t} missing from {:?}", texts(&doc));
    }
}

/// A circle drawn with equal aspect spans as many pixels across as up, in a wide panel and in a
/// tall one.
#[test]
fn equal_aspect_draws_a_circle_round() {
    let circle: Vec<(f64, f64)> = (0..=360)
        .map(|k| {
            let a = (k as f64).to_radians();
            (30.0 * a.cos(), 30.0 * a.sin())
        })
        .collect();
    for (w, h) in [(640, 300), (300, 640)] {
        let c = Chart {
            equal_aspect: true,
            x_range: Some((-32.0, 32.0)),
            y_range: Some((-32.0, 32.0)),
            ..chart("orbit", "Y [µm]", "Z [µm]", vec![line("", circle.clone(), 0)])
        };
        let doc = svg(&c, w, h);
        let p = &polylines(&doc)[0];
        let extent = |f: fn(&(f64, f64)) -> f64| {
            let v: Vec<f64> = p.iter().map(f).collect();
            v.iter().cloned().fold(f64::MIN, f64::max) - v.iter().cloned().fold(f64::MAX, f64::min)
        };
        let (across, up) = (extent(|q| q.0), extent(|q| q.1));
        assert!((across - up).abs() <= 0.5, "{w}×{h}: {across} px across, {up} px up");
        assert!(across > 0.4 * w.min(h) as f64, "{w}×{h}: {across} px");
    }
}

/// Text prints at 8 pt or more when the figure is scaled to a journal's column (85 mm), or,
/// for a figure wider than 640 px (a double-column one), to the page's width (175 mm).
#[test]
fn text_is_readable_at_column_width() {
    for (width, printed_mm) in [(400, 85.0), (520, 85.0), (640, 85.0), (800, 175.0), (1200, 175.0)] {
        let doc = svg(&unbalance(), width, width * 5 / 8);
        let smallest = font_sizes(&doc).into_iter().fold(f64::MAX, f64::min);
        let printed = smallest * (printed_mm / 25.4 * 72.0) / width as f64;
        assert!(
            printed >= 8.0 - 1e-9,
            "{width} px: {smallest} px prints at {printed:.2} pt"
        );
    }
}

/// Notes near one another are placed clear of each other (their boxes, by the layout's own
/// width estimate, do not overlap) and keep their text.
#[test]
fn notes_do_not_overlap() {
    let points: Vec<(f64, f64)> = (0..50).map(|i| (i as f64, (i as f64 * 0.3).sin())).collect();
    let notes: Vec<Note> = [10.0, 10.5, 11.0, 30.0]
        .iter()
        .map(|&x| Note {
            at: (x, (x * 0.3).sin()),
            text: format!("peak at {x}"),
        })
        .collect();
    let c = Chart {
        notes,
        ..chart("", "x", "y", vec![line("", points, 0)])
    };
    let doc = svg(&c, 520, 340);
    let boxes: Vec<(f64, f64, f64, f64)> = doc
        .split("<text")
        .skip(1)
        .filter(|t| t.contains(">peak at"))
        .map(|t| {
            let attr = |name: &str| {
                let k = t.find(&format!(" {name}=\"")).unwrap() + name.len() + 3;
                t[k..k + t[k..].find('"').unwrap()].parse::<f64>().unwrap()
            };
            let (x, y, size) = (attr("x"), attr("y"), attr("font-size"));
            let text = &t[t.find('>').unwrap() + 1..t.find("</text>").unwrap()];
            (x, y - 0.8 * size, x + text_width(text, size), y + 0.2 * size)
        })
        .collect();
    assert_eq!(boxes.len(), 4);
    for (i, a) in boxes.iter().enumerate() {
        for b in &boxes[i + 1..] {
            let overlap = a.0 < b.2 && b.0 < a.2 && a.1 < b.3 && b.1 < a.3;
            assert!(!overlap, "{a:?} and {b:?} overlap");
        }
    }
}
