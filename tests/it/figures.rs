//! The figures a user reads: the mode shapes' interpolation between nodes, the Campbell diagram's
//! marked crossings and branch numbers against the table, CSV and JSON, and `rotor draw`.

use std::process::Command;

use nalgebra::{DMatrix, DVector};
use rotor::analysis::study::{run_on, StudyResult};
use rotor::assembly::assemble;
use rotor::elements::shaft::{cowper_shear_coefficient, matrices, section};
use rotor::model::{Model, Study};
use rotor::report::{csv, figures, json, modes_figure, tables};

use crate::common::{compile, compile_repo, repo};

fn model(path: &str) -> Model {
    compile_repo(path).model.expect("the shipped model checks")
}

/// A cantilever of `elements` shaft elements (diameter 20 mm bored to 8 mm, 300 mm of steel) of
/// the given beam theory: clamped at x = 0, a tip load P at x = L. The FE nodal values, then the
/// element's interpolation at 9 points per element against the closed form
/// v(x) = P x²(3L − x)/(6EI) + P x/(κGA) (Timoshenko; the shear term 0 for Euler–Bernoulli):
/// without distributed load the exact deflection is a cubic (plus the linear shear part) on every
/// element, so the interpolation must reproduce it to rounding (1e-10 of the tip deflection).
fn cantilever(theory: &str, elements: usize) {
    let c = compile(&format!(
        "use std::materials::steel\n\
         rotor beam {{\n\
           node a at 0 mm\n\
           node b at 300 mm\n\
           shaft a -> b {{ diameter: 20 mm, inner_diameter: 8 mm, material: steel, elements: {elements}, theory: {theory} }}\n\
           bearing s at a {{ k: 1e7 N/m }}\n\
         }}\n"
    ));
    let model = c.model.expect("the cantilever checks");
    let rotor = &model.rotors[0];
    let n = 2 * rotor.nodes.len();
    let mut k = DMatrix::<f64>::zeros(n, n);
    for e in &rotor.shaft {
        let at = 2 * (e.nodes[0] as usize - 1);
        let ke = matrices(e).k0;
        for i in 0..4 {
            for j in 0..4 {
                k[(at + i, at + j)] += ke[(i, j)];
            }
        }
    }
    // Clamp node 1 (Z and ψ), load the tip.
    let p = 10.0;
    let free = k.view((2, 2), (n - 2, n - 2)).into_owned();
    let mut f = DVector::<f64>::zeros(n - 2);
    f[n - 4] = p;
    let u = free.lu().solve(&f).expect("the clamped beam is stiff");
    let q = |dof: usize| if dof < 2 { 0.0 } else { u[dof - 2] };
    let e0 = &rotor.shaft[0];
    let (area, inertia) = section(e0);
    let young = e0.material.e;
    let shear = if theory == "timoshenko" {
        let kappa = cowper_shear_coefficient(e0.material.nu, e0.inner_diameter / e0.outer_diameter);
        kappa * e0.material.shear_modulus() * area
    } else {
        f64::INFINITY
    };
    let length = 0.3;
    let exact = |x: f64| p * x * x * (3.0 * length - x) / (6.0 * young * inertia) + p * x / shear;
    let tip = exact(length);
    for e in &rotor.shaft {
        let (a, b) = (e.nodes[0] as usize - 1, e.nodes[1] as usize - 1);
        let nodal = [q(2 * a), q(2 * a + 1), q(2 * b), q(2 * b + 1)];
        let x0 = rotor.nodes[a].x;
        for i in 0..=8 {
            let xi = f64::from(i) / 8.0;
            let got = modes_figure::interpolate(e, nodal, xi);
            let want = exact(x0 + xi * e.length);
            assert!(
                (got - want).abs() <= 1e-10 * tip,
                "{theory}, {elements} elements: v({}) = {got:e}, exact {want:e}",
                x0 + xi * e.length
            );
        }
    }
}

#[test]
fn the_mode_shape_interpolation_reproduces_a_cantilever_exactly() {
    for elements in [1, 3] {
        cantilever("timoshenko", elements);
        cantilever("euler_bernoulli", elements);
    }
}

fn study<'a>(model: &'a Model, name: &str) -> &'a Study {
    model.studies.iter().find(|s| s.name == name).expect("the study exists")
}

fn run(model: &Model, study: &Study) -> StudyResult {
    let rotor = model.rotor(&study.rotor).expect("its rotor");
    run_on(rotor, &assemble(rotor), study, &mut |_| {}).expect("the study runs")
}

/// The texts of an SVG document, in order.
fn texts(svg: &str) -> Vec<String> {
    svg.split("<text")
        .skip(1)
        .filter_map(|t| {
            let body = &t[t.find('>')? + 1..];
            Some(body[..body.find("</text>")?].trim().to_string())
        })
        .collect()
}

/// The highest y tick label (right-aligned numbers) of a one-panel figure.
fn top_y_tick(svg: &str) -> f64 {
    svg.split("<text")
        .skip(1)
        .filter(|t| t[..t.find('>').unwrap_or(0)].contains("text-anchor=\"end\""))
        .filter_map(|t| t[t.find('>')? + 1..t.find("</text>")?].trim().parse::<f64>().ok())
        .fold(f64::NEG_INFINITY, f64::max)
}

/// Goal: the crossings the Campbell diagram marks and labels are the critical speeds the table
/// prints, and the branches are numbered from 1 alike in the table, the CSV, the JSON and the
/// legend (the paper's Fig. 8, study `fig8`).
#[test]
fn campbell_marks_the_critical_speeds_the_table_prints() {
    let model = model("models/test_rig.rotor");
    let fig8 = study(&model, "fig8");
    let result = run(&model, fig8);
    let StudyResult::Campbell(r) = &result else {
        panic!("a Campbell result")
    };
    let rotor = model.rotor("test_rig").expect("rig");
    let table = tables::table("fig8", &result);
    let svg = figures::figure(&figures::Look::of(fig8), &result, rotor);

    // The table's critical-speed rows: speed [rpm] (6 figures), …, branch.
    let rows: Vec<(f64, usize)> = table
        .lines()
        .skip_while(|l| !l.contains("critical speeds:"))
        .skip(2)
        .map(|l| {
            let w: Vec<&str> = l.split_whitespace().collect();
            (w[0].parse().expect("speed"), w[3].parse().expect("branch"))
        })
        .collect();
    assert_eq!(rows.len(), r.critical_speeds.len());
    assert!(rows.len() >= 3, "fig8 crosses 1× at least three times: {rows:?}");
    // Every crossing's label gives its speed to 4 figures; the labels give no other speed.
    let labelled: Vec<f64> = texts(&svg)
        .iter()
        .filter(|t| t.ends_with(" rpm") && (t.starts_with("F ") || t.starts_with("B ")))
        .flat_map(|t| {
            t.trim_end_matches(" rpm")
                .split(", ")
                .map(|part| part[2..].parse::<f64>().expect("a speed"))
                .collect::<Vec<_>>()
        })
        .collect();
    assert_eq!(labelled.len(), rows.len(), "one label per crossing: {labelled:?}");
    for ((speed, _), label) in rows.iter().zip(&labelled) {
        let rounded: f64 = rotor::number::sig(*speed, 4).parse().expect("a number");
        assert_eq!(*label, rounded, "table {speed} rpm, label {label} rpm");
    }
    // The circles: one per crossing, plus the two legend glyphs (forward, backward).
    assert_eq!(svg.matches("<circle").count(), rows.len() + 2);
    // The frequency axis ends above the fifth pair (740 Hz at 10,000 rpm), not at the sixth
    // (1757 Hz), which the legend says is off scale.
    let top = top_y_tick(&svg);
    assert!((700.0..800.0).contains(&top), "highest frequency tick {top} Hz");
    assert!(texts(&svg).iter().any(|t| t.starts_with("11 F (off scale")));

    // Branch numbers: 1-based everywhere, the same whirl beside the same number.
    let branch_rows: Vec<(usize, String)> = table
        .lines()
        .skip_while(|l| !l.trim_start().starts_with("branch"))
        .skip(1)
        .take(r.branches.len())
        .map(|l| {
            let w: Vec<&str> = l.split_whitespace().collect();
            (w[0].parse().expect("number"), w[1].to_string())
        })
        .collect();
    let doc = json::document("fig8", "test_rig", result.kind(), json::value(&result));
    let csv = csv::csv(&result, &doc);
    // The CSV's rows (after its `#` lines and header): branch, whirl, speed, ….
    let csv_branches: std::collections::BTreeSet<(usize, String)> = csv
        .lines()
        .filter(|l| !l.starts_with('#'))
        .skip(1)
        .map(|l| {
            let w: Vec<&str> = l.split(',').collect();
            (w[0].parse().expect("a branch number"), w[1].to_string())
        })
        .collect();
    let texts = texts(&svg);
    for (i, (number, whirl)) in branch_rows.iter().enumerate() {
        assert_eq!(*number, i + 1);
        assert!(
            csv_branches.contains(&(*number, whirl.clone())),
            "CSV branch {number} {whirl}"
        );
        assert_eq!(doc["branches"][i]["number"], serde_json::json!(number));
        let tag = if whirl == "backward" { "B" } else { "F" };
        assert!(
            texts.iter().any(|t| t.starts_with(&format!("{number} {tag}"))),
            "legend entry {number} {tag}"
        );
    }
    for (c, (_, branch)) in doc["critical_speeds"].as_array().expect("criticals").iter().zip(&rows) {
        assert_eq!(c["branch"], serde_json::json!(branch), "JSON and table name one branch");
    }
}

/// Goal: the study's `frequency_axis` sets the diagram's range and `color_by: log_dec` colours
/// the branches by class, named in the legend.
#[test]
fn campbell_axis_and_log_dec_colours_from_the_file() {
    let rig = std::fs::read_to_string(repo().join("models/test_rig.rotor")).expect("the rig");
    let c = crate::common::compile_with(
        "use \"test_rig.rotor\"::test_rig\n\
         study c: campbell of test_rig { speed: 0 rpm to 6000 rpm step 500 rpm, count: 2,\n\
                                         frequency_axis: [0 Hz, 200 Hz], color_by: log_dec }\n",
        &[("test_rig.rotor", &rig)],
    );
    let model = c.model.expect("checks");
    let s = study(&model, "c");
    let result = run(&model, s);
    let svg = figures::figure(&figures::Look::of(s), &result, model.rotor("test_rig").expect("rig"));
    let texts = texts(&svg);
    let top = top_y_tick(&svg);
    assert_eq!(top, 200.0, "the axis ends where the field says");
    assert!(texts.iter().any(|t| t.starts_with("log dec 0 ≤ δ")), "{texts:?}");
    assert!(texts.iter().any(|t| t == "backward branch"));
}

fn rotor_cli(args: &[&str]) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_rotor"))
        .args(args)
        .current_dir(repo())
        .output()
        .expect("the rotor binary runs")
}

/// Goal: `rotor draw` writes the model's drawing — every FE node numbered 1…14 as the paper
/// numbers them (models/test_rig.rotor's header), one shaft rectangle per element (13), each
/// component named — refuses an unknown `--rotor`, and `rotor run --out` leaves the
/// drawing beside the studies' files.
#[test]
fn rotor_draw_from_the_command_line() {
    let dir = std::env::temp_dir().join(format!("rotor-draw-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("a temporary folder");
    let out = dir.join("rig.svg");
    let o = rotor_cli(&["draw", "models/test_rig.rotor", "--out", out.to_str().expect("utf-8")]);
    assert_eq!(o.status.code(), Some(0), "{}", String::from_utf8_lossy(&o.stderr));
    let svg = std::fs::read_to_string(&out).expect("the drawing");
    let texts = texts(&svg);
    for n in 1..=14 {
        assert!(texts.contains(&n.to_string()), "node {n} numbered: {texts:?}");
    }
    for name in [
        "left (bearing)",
        "right (bearing)",
        "plate (flexible disk)",
        "er (ER damper)",
        "flex (coupling)",
        "gap (sensor)",
    ] {
        assert!(texts.iter().any(|t| t == name), "{name} named: {texts:?}");
    }
    assert_eq!(
        svg.matches("fill=\"#C9D3DF\"").count(),
        13,
        "one rectangle per shaft element"
    );

    let o = rotor_cli(&[
        "draw",
        "models/test_rig.rotor",
        "--rotor",
        "nosuch",
        "--out",
        out.to_str().expect("utf-8"),
    ]);
    assert_eq!(o.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&o.stderr).contains("no rotor `nosuch`"));

    let run_dir = dir.join("run");
    let o = rotor_cli(&[
        "run",
        "models/test_rig.rotor",
        "table1",
        "--out",
        run_dir.to_str().expect("utf-8"),
    ]);
    assert_eq!(o.status.code(), Some(0), "{}", String::from_utf8_lossy(&o.stderr));
    let drawn = std::fs::read_to_string(run_dir.join("test_rig_drawing.svg")).expect("the run's drawing");
    assert_eq!(drawn, svg, "the same drawing");
    let manifest = std::fs::read_to_string(run_dir.join("rotor-run.json")).expect("manifest");
    assert!(manifest.contains("test_rig_drawing.svg"));
    let _ = std::fs::remove_dir_all(&dir);
}

/// Goal: one panel per mode, each with its shaft line and the flexible disk's face (two data
/// lines), the key naming every kind of component the rig has, the whirl in each title.
#[test]
fn mode_shapes_draw_the_disk_and_the_components() {
    let model = model("models/test_rig.rotor");
    let table1 = study(&model, "table1");
    let result = run(&model, table1);
    let svg = figures::figure(
        &figures::Look::of(table1),
        &result,
        model.rotor("test_rig").expect("rig"),
    );
    assert_eq!(svg.matches("<polyline").count(), 2 * 5);
    let texts = texts(&svg);
    for key in [
        "bearing",
        "flexible disk (face, edge on)",
        "ER damper",
        "coupling",
        "sensor",
    ] {
        assert!(texts.iter().any(|t| t == key), "{key} in the key");
    }
    assert_eq!(
        texts
            .iter()
            .filter(|t| t.starts_with("mode ") && t.contains("standing"))
            .count(),
        5
    );
}
