//! What a run leaves in its output folder: each file written to a temporary name and renamed
//! into place (a reader never sees half a file, a planted symlink is replaced rather than
//! followed), and `rotor-run.json` listing this run's files, so older files there are
//! recognisable. Also the last guard on results: no NaN or infinity leaves as a number.

use std::fs::OpenOptions;
use std::io::Write;
use std::path::{Path, PathBuf};

use rotor::analysis::study::StudyResult;
use rotor::report;

/// The manifest's name inside the output folder.
pub const MANIFEST: &str = "rotor-run.json";

/// One run's output folder and the files written into it so far.
pub struct RunOutput {
    dir: PathBuf,
    files: Vec<String>,
    /// The SVG files written, in order, each with the study it belongs to (`None`: the model's,
    /// such as a drawing), for the report page.
    figures: Vec<(Option<String>, report::html::Figure)>,
    /// The study whose files are being written.
    current: Option<String>,
}

impl RunOutput {
    pub fn create(dir: &Path) -> std::io::Result<RunOutput> {
        std::fs::create_dir_all(dir)?;
        Ok(RunOutput {
            dir: dir.to_path_buf(),
            files: Vec::new(),
            figures: Vec::new(),
            current: None,
        })
    }

    /// Write a study's JSON (its `document`, `report::json::document`), CSV and SVG as
    /// `NAME.json`, `NAME.csv`, `NAME.svg`; `look` is how the figure is drawn.
    pub fn study(
        &mut self,
        name: &str,
        look: &report::figures::Look,
        result: &StudyResult,
        document: &serde_json::Value,
        rotor: &rotor::model::Rotor,
    ) -> std::io::Result<()> {
        self.current = Some(name.to_string());
        let written = self.study_files(name, look, result, document, rotor);
        self.current = None;
        written
    }

    fn study_files(
        &mut self,
        name: &str,
        look: &report::figures::Look,
        result: &StudyResult,
        document: &serde_json::Value,
        rotor: &rotor::model::Rotor,
    ) -> std::io::Result<()> {
        let json = serde_json::to_string_pretty(document).unwrap_or_default();
        self.file(&format!("{name}.json"), (json + "\n").as_bytes())?;
        self.file(&format!("{name}.csv"), report::csv::csv(result, document).as_bytes())?;
        self.file(
            &format!("{name}.svg"),
            report::figures::figure(look, result, rotor).as_bytes(),
        )
    }

    /// Write the drawing of `rotor` as `<rotor>_drawing.svg`, once per run.
    pub fn drawing(&mut self, rotor: &rotor::model::Rotor) -> std::io::Result<()> {
        let name = super::draw::drawing_name(&rotor.name);
        if self.files.contains(&name) {
            return Ok(());
        }
        self.file(&name, report::drawing::drawing(rotor).as_bytes())
    }

    fn file(&mut self, name: &str, bytes: &[u8]) -> std::io::Result<()> {
        write_atomic(&self.dir.join(name), bytes)?;
        self.files.push(name.to_string());
        if name.ends_with(".svg") {
            let figure = report::html::Figure {
                name: name.to_string(),
                svg: String::from_utf8_lossy(bytes).into_owned(),
            };
            self.figures.push((self.current.clone(), figure));
        }
        Ok(())
    }

    /// The files written for study `name` so far, and its figures.
    pub fn study_output(&self, name: &str) -> (Vec<String>, Vec<report::html::Figure>) {
        let files = [".json", ".csv"]
            .iter()
            .map(|ext| format!("{name}{ext}"))
            .filter(|f| self.files.contains(f))
            .collect();
        let figures = self
            .figures
            .iter()
            .filter(|(study, _)| study.as_deref() == Some(name))
            .map(|(_, f)| f.clone())
            .collect();
        (files, figures)
    }

    /// Write the report page `index.html` (`report::html`), with the model's own figures (those
    /// written outside a study, such as a drawing) added to `page`.
    pub fn page(&mut self, mut page: report::html::Page) -> std::io::Result<()> {
        page.model_figures = self
            .figures
            .iter()
            .filter(|(study, _)| study.is_none())
            .map(|(_, f)| f.clone())
            .collect();
        self.file(report::html::PAGE, report::html::page(&page).as_bytes())
    }

    /// Write the manifest: the model, the studies' files of this run, in order.
    pub fn finish(self, model: &Path) -> std::io::Result<()> {
        let manifest = serde_json::json!({
            "rotor_version": env!("CARGO_PKG_VERSION"),
            "model": model.display().to_string(),
            "files": self.files,
        });
        let text = serde_json::to_string_pretty(&manifest).unwrap_or_default() + "\n";
        write_atomic(&self.dir.join(MANIFEST), text.as_bytes())
    }
}

/// Write `bytes` to `path` through a new temporary file beside it, then rename it over `path`.
/// The temporary file is created exclusively (`O_EXCL`: never through an existing name or link);
/// the rename replaces whatever entry `path` was, a symlink included, without following it.
pub fn write_atomic(path: &Path, bytes: &[u8]) -> std::io::Result<()> {
    let name = path.file_name().and_then(|n| n.to_str()).unwrap_or("out");
    let tmp = path.with_file_name(format!(".{name}.{}.tmp", std::process::id()));
    // A leftover of a crashed run with this process id: remove the entry (not what it links to).
    if std::fs::symlink_metadata(&tmp).is_ok() {
        std::fs::remove_file(&tmp)?;
    }
    let result = OpenOptions::new()
        .write(true)
        .create_new(true)
        .open(&tmp)
        .and_then(|mut f| f.write_all(bytes).and_then(|_| f.flush()))
        .and_then(|_| std::fs::rename(&tmp, path));
    if result.is_err() {
        let _ = std::fs::remove_file(&tmp);
    }
    result
}

/// Keys whose value is documented as possibly `null` (docs/language.md § Command line).
const NULLABLE: &[&str] = &[
    "log_dec",
    "time_constant_s",
    "decay_time_s",
    "uncontrolled_mean_whirl_m",
    "controlled_mean_whirl_m",
    "controlled_stick_fraction",
    "controller",
    "q_factor",
];

/// Where the result's JSON value (`report::json::value`) holds a number that is not finite
/// (serde writes NaN and infinity as `null`): the path of the first one, e.g.
/// `modes[2].frequency_hz`.
pub fn non_finite(value: &serde_json::Value) -> Option<String> {
    first_null(value, "", false)
}

fn first_null(v: &serde_json::Value, at: &str, nullable: bool) -> Option<String> {
    match v {
        serde_json::Value::Null if !nullable => Some(if at.is_empty() {
            "the result".to_string()
        } else {
            at.to_string()
        }),
        serde_json::Value::Array(items) => items
            .iter()
            .enumerate()
            .find_map(|(i, x)| first_null(x, &format!("{at}[{i}]"), nullable)),
        serde_json::Value::Object(map) => map.iter().find_map(|(k, x)| {
            let path = if at.is_empty() { k.clone() } else { format!("{at}.{k}") };
            first_null(x, &path, NULLABLE.contains(&k.as_str()))
        }),
        _ => None,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use rotor::analysis::frf::FrfResult;

    fn frf(re: Vec<f64>) -> StudyResult {
        StudyResult::Frf(FrfResult {
            speed_rad_s: 0.0,
            input_node: 1,
            output_node: 2,
            frequencies_hz: vec![1.0, 2.0],
            im: vec![0.0; re.len()],
            magnitude_m_per_n: vec![0.0; re.len()],
            magnitude_db: vec![0.0; re.len()],
            phase_rad: vec![0.0; re.len()],
            directions: None,
            peaks: Vec::new(),
            re,
        })
    }

    /// A NaN or an infinity anywhere in a result is found, by its path; a finite result passes.
    #[test]
    fn non_finite_numbers_are_found_by_path() {
        let at = |re| non_finite(&report::json::value(&frf(re)));
        assert_eq!(at(vec![1e-6, 2e-6]), None);
        assert_eq!(at(vec![1e-6, f64::NAN]).as_deref(), Some("re_m_per_n[1]"));
        assert_eq!(at(vec![f64::INFINITY, 0.0]).as_deref(), Some("re_m_per_n[0]"));
    }
}
