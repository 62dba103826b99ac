//! What `rotor run --out DIR` leaves for a reader: the CSV files (metadata lines, units, the
//! JSON's names and numbers) and the report page `index.html`, opened in a real browser
//! (Debian's `chromium`, headless) when one is installed.

use std::collections::BTreeSet;
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::sync::OnceLock;
use std::time::{Duration, Instant};

use serde_json::Value;

use crate::common::repo;

/// The rig's studies run here: one of each kind but `modes`' twin (the simulation is the
/// shortest one, P control).
const STUDIES: [&str; 7] = ["table1", "table1_disk", "fig8", "fig10", "fig11", "fig12", "fig21"];

/// One run of the rig's studies into a folder of the test target's, shared by the tests here.
fn rig_out() -> &'static Path {
    static OUT: OnceLock<PathBuf> = OnceLock::new();
    OUT.get_or_init(|| {
        let dir = Path::new(env!("CARGO_TARGET_TMPDIR")).join("rotor-outputs");
        let _ = std::fs::remove_dir_all(&dir);
        let mut args = vec!["run".to_string(), "models/test_rig.rotor".to_string()];
        args.extend(STUDIES.iter().map(|s| s.to_string()));
        args.extend(["--out".to_string(), dir.display().to_string()]);
        let out = Command::new(env!("CARGO_BIN_EXE_rotor"))
            .args(&args)
            .current_dir(repo())
            .output()
            .expect("the rotor binary runs");
        assert_eq!(out.status.code(), Some(0), "{}", String::from_utf8_lossy(&out.stderr));
        dir
    })
}

fn document(study: &str) -> Value {
    let text = std::fs::read_to_string(rig_out().join(format!("{study}.json"))).expect("JSON file");
    serde_json::from_str(&text).expect("JSON")
}

/// A CSV file as a reader with `comment='#'` sees it: the `# key: value` lines, the header,
/// and the rows.
struct Csv {
    meta: Vec<(String, String)>,
    header: Vec<String>,
    rows: Vec<Vec<String>>,
}

impl Csv {
    fn read(study: &str) -> Csv {
        let text = std::fs::read_to_string(rig_out().join(format!("{study}.csv"))).expect("CSV file");
        let mut meta = Vec::new();
        let mut lines = text.lines().peekable();
        while let Some(line) = lines.next_if(|l| l.starts_with('#')) {
            let (k, v) = line[1..].split_once(':').expect("`# key: value`");
            meta.push((k.trim().to_string(), v.trim().to_string()));
        }
        let split = |l: &str| l.split(',').map(str::to_string).collect::<Vec<_>>();
        let header = split(lines.next().expect("a header line"));
        let rows: Vec<Vec<String>> = lines.map(split).collect();
        assert!(rows.iter().all(|r| r.len() == header.len()), "{study}: ragged rows");
        Csv { meta, header, rows }
    }

    fn meta(&self, key: &str) -> &str {
        self.meta.iter().find(|(k, _)| k == key).map_or("", |(_, v)| v.as_str())
    }

    /// Column `name` as numbers, of the rows where column `select` (if given) reads `value`.
    /// Each is written as the shortest text of its double: what that double formats to again.
    fn numbers(&self, name: &str, select: Option<(&str, &str)>) -> Vec<f64> {
        let at = |n: &str| {
            self.header
                .iter()
                .position(|h| h == n)
                .unwrap_or_else(|| panic!("no column {n}"))
        };
        let (col, filter) = (at(name), select.map(|(n, v)| (at(n), v)));
        self.rows
            .iter()
            .filter(|r| filter.is_none_or(|(c, v)| r[c] == v))
            .map(|r| {
                let x: f64 = r[col]
                    .parse()
                    .unwrap_or_else(|_| panic!("{name}: {:?} is not a number", r[col]));
                let shortest = serde_json::Number::from_f64(x).map(|n| n.to_string());
                assert_eq!(
                    shortest.as_deref(),
                    Some(r[col].as_str()),
                    "{name}: not the shortest form"
                );
                x
            })
            .collect()
    }
}

/// The CSV's numbers against the JSON's. serde_json's default parser (its `float_roundtrip`
/// feature is off) is not correctly rounded: a 17-digit number may come back a few units in the
/// last place off (measured: 2.6e-16 relative), so 1e-15 relative is allowed here. Exactness is
/// checked on the CSV side (`Csv::numbers`: each cell is the shortest text of its double, as the
/// JSON writes it), and the two writers share that formatting (`report::csv::num`).
fn same(csv: Vec<f64>, json: Vec<f64>, what: &str) {
    assert_eq!(csv.len(), json.len(), "{what}: lengths");
    for (i, (a, b)) in csv.iter().zip(&json).enumerate() {
        assert!((a - b).abs() <= 1e-15 * b.abs(), "{what}[{i}]: CSV {a}, JSON {b}");
    }
}

fn floats(v: &Value) -> Vec<f64> {
    v.as_array()
        .expect("an array")
        .iter()
        .map(|x| x.as_f64().expect("a number"))
        .collect()
}

/// Every key of a JSON value, at any depth.
fn keys(v: &Value, out: &mut BTreeSet<String>) {
    match v {
        Value::Object(map) => map.iter().for_each(|(k, x)| {
            out.insert(k.clone());
            keys(x, out);
        }),
        Value::Array(items) => items.iter().for_each(|x| keys(x, out)),
        _ => {}
    }
}

/// The JSON key of a list whose one value a CSV column holds: `speeds_rpm` for `speed_rpm`.
fn plural(column: &str) -> String {
    match column.split_once('_') {
        Some(("frequency", unit)) => format!("frequencies_{unit}"),
        Some((word, unit)) => format!("{word}s_{unit}"),
        None => format!("{column}s"),
    }
}

/// Each CSV names its study, kind, rotor and version as its JSON does, gives every column's unit
/// (as docs/language.md § Data files states them, written out here independently), names each
/// column as a key of the same study's JSON (or the singular of a list's key: `speed_rpm` of
/// `speeds_rpm`; or `mode`, a mode's number), and holds the JSON's numbers, each as the shortest
/// text of its double.
#[test]
fn csv_files_are_self_describing_and_hold_the_json_numbers() {
    let unit = |column: &str| match column {
        "frequency_hz" | "damped_frequency_hz" => "Hz",
        "speed_rad_s" => "rad/s",
        "speed_rpm" => "rpm",
        "re_m_per_n" | "im_m_per_n" | "magnitude_m_per_n" => "m/N",
        "magnitude_db" => "dB",
        "phase_rad" => "rad",
        "time_s" | "time_constant_s" => "s",
        "amplitude_m" | "damper_amplitude_m" | "y_m" | "z_m" | "whirl_radius_m" => "m",
        "voltage_v" | "control_v" | "v_er_v" => "V",
        "whirl" => "-",
        "branch" => "1",
        "mode" | "value" | "damping_ratio" | "log_dec" => "1",
        other => panic!("column {other} has no documented unit"),
    };
    for study in STUDIES {
        let csv = Csv::read(study);
        let doc = document(study);
        for key in ["study", "kind", "rotor", "version"] {
            assert_eq!(csv.meta(key), doc[key].as_str().expect("a word"), "{study}: # {key}");
        }
        let units: Vec<&str> = csv.meta("units").split(',').collect();
        assert_eq!(units.len(), csv.header.len(), "{study}: a unit per column");
        let mut json_keys = BTreeSet::new();
        keys(&doc, &mut json_keys);
        for (column, u) in csv.header.iter().zip(&units) {
            // Unbalance's `branch` is a word (linear/slip/stick), Campbell's a number.
            let expected = if column == "branch" && doc["kind"] == "unbalance" {
                "-"
            } else {
                unit(column)
            };
            assert_eq!(*u, expected, "{study}: unit of {column}");
            assert!(
                json_keys.contains(column) || json_keys.contains(&plural(column)) || column == "mode",
                "{study}: column {column} is no key of its JSON, nor the singular of one"
            );
        }
    }
    let modes = document("table1");
    let f: Vec<f64> = modes["modes"]
        .as_array()
        .expect("modes")
        .iter()
        .map(|m| m["frequency_hz"].as_f64().expect("f"))
        .collect();
    same(
        Csv::read("table1").numbers("frequency_hz", None),
        f,
        "table1 frequency_hz",
    );

    let fig8 = document("fig8");
    let csv = Csv::read("fig8");
    for branch in fig8["branches"].as_array().expect("branches") {
        // The CSV's `branch` is the JSON branch's `number` (from 1, as the table and legend).
        let b = branch["number"].as_u64().expect("a branch number");
        let select = Some(("branch", &*b.to_string()));
        same(
            csv.numbers("frequency_hz", select),
            floats(&branch["frequency_hz"]),
            &format!("fig8 branch {b}"),
        );
        same(
            csv.numbers("speed_rpm", select),
            floats(&fig8["speeds_rpm"]),
            "fig8 speed_rpm",
        );
        same(
            csv.numbers("speed_rad_s", select),
            floats(&fig8["speeds_rad_s"]),
            "fig8 speed_rad_s",
        );
    }

    let fig11 = document("fig11");
    let csv = Csv::read("fig11");
    assert_eq!(csv.meta("speed_rpm"), "0.0");
    for key in [
        "frequencies_hz",
        "re_m_per_n",
        "im_m_per_n",
        "magnitude_db",
        "phase_rad",
    ] {
        let column = if key == "frequencies_hz" { "frequency_hz" } else { key };
        same(csv.numbers(column, None), floats(&fig11[key]), &format!("fig11 {key}"));
    }

    let fig12 = document("fig12");
    let csv = Csv::read("fig12");
    for s in fig12["series"].as_array().expect("series") {
        let v = s["voltage_v"].as_f64().expect("voltage").to_string();
        let select = Some(("voltage_v", &*format!("{v}.0")));
        same(
            csv.numbers("amplitude_m", select),
            floats(&s["amplitude_m"]),
            &format!("fig12 at {v} V"),
        );
        same(
            csv.numbers("phase_rad", select),
            floats(&s["phase_rad"]),
            "fig12 phase_rad",
        );
        same(
            csv.numbers("speed_rpm", select),
            floats(&fig12["speeds_rpm"]),
            "fig12 speed_rpm",
        );
    }

    let fig10 = document("fig10");
    let csv = Csv::read("fig10");
    for run in fig10["runs"].as_array().expect("runs") {
        let v = format!("{}.0", run["voltage_v"].as_f64().expect("voltage"));
        same(
            csv.numbers("y_m", Some(("voltage_v", &v))),
            floats(&run["y_m"]),
            &format!("fig10 at {v} V"),
        );
    }

    let fig21 = document("fig21");
    let csv = Csv::read("fig21");
    for key in ["time_s", "whirl_radius_m", "control_v", "v_er_v"] {
        same(csv.numbers(key, None), floats(&fig21[key]), &format!("fig21 {key}"));
    }
    assert_eq!(csv.meta("controller"), "p");

    let disk = document("table1_disk");
    let csv = Csv::read("table1_disk");
    assert_eq!(csv.meta("vary"), "plate.elements");
    for (row, value) in disk["frequencies_hz"]
        .as_array()
        .expect("rows")
        .iter()
        .zip(floats(&disk["values"]))
    {
        same(
            csv.numbers("frequency_hz", Some(("value", &*value.to_string()))),
            floats(row),
            "table1_disk frequency_hz",
        );
    }
}

/// The page is one self-contained file: listed in the manifest, a section per study in the
/// run's order, nothing fetched from anywhere (no `src=`/`href=` but in-page anchors, the
/// folder's own files and data URIs), and the doc comments as text.
#[test]
fn report_page_is_self_contained() {
    let page = std::fs::read_to_string(rig_out().join("index.html")).expect("index.html written");
    let manifest: Value =
        serde_json::from_str(&std::fs::read_to_string(rig_out().join("rotor-run.json")).expect("manifest"))
            .expect("JSON");
    assert!(manifest["files"]
        .as_array()
        .expect("files")
        .iter()
        .any(|f| f == "index.html"));
    let mut at = 0;
    for study in STUDIES {
        let found = page[at..]
            .find(&format!("<section class=\"study\" id=\"study-{study}\""))
            .map(|i| at + i);
        at = found.unwrap_or_else(|| panic!("no section for {study} after the previous one"));
    }
    for link in page.split(['"', '\'']).filter(|s| s.contains("://")) {
        assert_eq!(link, "http://www.w3.org/2000/svg", "the page links outside itself");
    }
    // The model's doc comment for fig11, as text.
    assert!(page
        .contains("<p class=\"doc\">Fig. 11: FRF at 0 rev/min, force at node 5, displacement at the gap sensor.</p>"));
    assert!(
        page.matches("<svg").count() >= STUDIES.len(),
        "each study's figure inline"
    );
}

/// A browser that `--headless --dump-dom` can run, if one is installed.
fn browser() -> Option<PathBuf> {
    ["chromium", "chromium-browser", "google-chrome"]
        .iter()
        .find_map(|name| {
            std::env::var_os("PATH")
                .iter()
                .flat_map(std::env::split_paths)
                .map(|dir| dir.join(name))
                .find(|p| p.is_file())
        })
}

/// The page in headless Chromium with its self-test (`#selftest`, assets/chart.js): it loads
/// with no error or console message, every study has its section, each chart's hover shows a
/// readout and a drag zooms and a double click resets. One readout is checked against the data:
/// the Campbell chart's branch 1 at the hovered speed is the JSON's frequency at that speed (to
/// the readout's 5 significant figures). Skipped, saying so, where no Chromium is installed
/// (`.ci/run` installs Debian's).
#[test]
fn report_page_works_in_a_browser() {
    let page = rig_out().join("index.html");
    let Some(chromium) = browser() else {
        eprintln!(
            "SKIPPED report_page_works_in_a_browser: no chromium on PATH (Debian: apt-get install chromium); \
             the page's static checks ran in report_page_is_self_contained"
        );
        return;
    };
    let scratch = Path::new(env!("CARGO_TARGET_TMPDIR")).join("rotor-chromium");
    let _ = std::fs::remove_dir_all(&scratch);
    std::fs::create_dir_all(&scratch).expect("a folder for chromium");
    // The DOM and the log go to files: a pipe left unread while waiting would fill and stall it.
    let (dom_path, log_path) = (scratch.join("dom.html"), scratch.join("log.txt"));
    let file = |p: &Path| std::fs::File::create(p).expect("an output file");
    let mut child = Command::new(&chromium)
        .args([
            "--headless",
            "--disable-gpu",
            "--no-sandbox",
            "--no-first-run",
            "--disable-extensions",
        ])
        .arg("--enable-logging=stderr")
        .arg("--v=0")
        .arg("--window-size=1200,900")
        .arg(format!("--user-data-dir={}", scratch.join("profile").display()))
        .arg("--dump-dom")
        .arg(format!("file://{}#selftest", page.display()))
        .stdin(Stdio::null())
        .stdout(file(&dom_path))
        .stderr(file(&log_path))
        .spawn()
        .expect("chromium starts");
    let started = Instant::now();
    while child.try_wait().expect("chromium waits").is_none() {
        if started.elapsed() > Duration::from_secs(90) {
            let _ = child.kill();
            panic!("chromium did not finish within 90 s");
        }
        std::thread::sleep(Duration::from_millis(50));
    }
    let dom = std::fs::read_to_string(&dom_path).expect("the DOM");
    let log = std::fs::read_to_string(&log_path).unwrap_or_default();
    let consoled: Vec<&str> = log.lines().filter(|l| l.contains(":CONSOLE")).collect();
    assert!(consoled.is_empty(), "console messages: {consoled:#?}");
    let start = dom
        .rfind("<pre id=\"selftest-result\">")
        .unwrap_or_else(|| panic!("no self-test result; stderr:\n{log}"));
    let body = &dom[start + "<pre id=\"selftest-result\">".len()..];
    let json = body[..body.find("</pre>").expect("</pre>")]
        .replace("&lt;", "<")
        .replace("&gt;", ">")
        .replace("&amp;", "&");
    let report: Value = serde_json::from_str(&json).expect("the self-test writes JSON");
    assert_eq!(report["errors"], serde_json::json!([]), "errors on the page");
    assert_eq!(
        report["studies"],
        serde_json::json!(STUDIES),
        "a section per study, in order"
    );
    // Charts: Campbell 1, impulse 1, FRF 2, unbalance 2, convergence 1, simulation 3 (modes: none).
    assert_eq!(report["charts"], 10);
    let hovers = report["hovers"].as_array().expect("hovers");
    for h in hovers {
        let readout = h["readout"].as_str().expect("a readout");
        let lines: Vec<&str> = readout.lines().collect();
        assert!(lines.len() >= 2, "{}: hover shows {readout:?}", h["chart"]);
        assert!(
            lines[1].chars().any(|c| c.is_ascii_digit()),
            "{}: {readout:?}",
            h["chart"]
        );
    }
    assert!(
        report["zooms"].as_array().expect("zooms").iter().all(|z| z == true),
        "{}",
        report["zooms"]
    );

    let campbell = hovers
        .iter()
        .find(|h| h["chart"] == "Campbell diagram")
        .expect("Campbell hovered");
    let readout = campbell["readout"].as_str().expect("readout");
    let number = |line: &str| -> f64 {
        let after = line.split([':', '=']).nth(1).expect("a value");
        after
            .split_whitespace()
            .next()
            .expect("a number")
            .parse()
            .expect("a number")
    };
    let speed = number(readout.lines().next().expect("x line"));
    let fig8 = document("fig8");
    let speeds = floats(&fig8["speeds_rpm"]);
    let nearest = (0..speeds.len())
        .min_by(|&a, &b| (speeds[a] - speed).abs().total_cmp(&(speeds[b] - speed).abs()))
        .expect("speeds");
    let line = readout
        .lines()
        .find(|l| l.starts_with("branch 1 "))
        .expect("branch 1 in the readout");
    let expected = floats(&fig8["branches"][0]["frequency_hz"])[nearest];
    assert!(
        (number(line) / expected - 1.0).abs() < 1e-4,
        "{line} against {expected} Hz at {} rpm",
        speeds[nearest]
    );
}
