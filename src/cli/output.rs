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
}

impl RunOutput {
    pub fn create(dir: &Path) -> std::io::Result<RunOutput> {
        std::fs::create_dir_all(dir)?;
        Ok(RunOutput {
            dir: dir.to_path_buf(),
            files: Vec::new(),
        })
    }

    /// Write a study's JSON, CSV and SVG as `NAME.json`, `NAME.csv`, `NAME.svg`.
    pub fn study(
        &mut self,
        name: &str,
        look: &report::figures::Look,
        result: &StudyResult,
        rotor: &rotor::model::Rotor,
    ) -> std::io::Result<()> {
        let json = serde_json::to_string_pretty(&report::json::document(name, &rotor.name, result)).unwrap_or_default();
        self.file(&format!("{name}.json"), (json + "\n").as_bytes())?;
        self.file(&format!("{name}.csv"), report::csv::csv(result).as_bytes())?;
        self.file(
            &format!("{name}.svg"),
            report::figures::figure(look, result, rotor).as_bytes(),
        )
    }

    fn file(&mut self, name: &str, bytes: &[u8]) -> std::io::Result<()> {
        write_atomic(&self.dir.join(name), bytes)?;
        self.files.push(name.to_string());
        Ok(())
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

/// Where the result holds a number that is not finite (serde writes NaN and infinity as
/// `null`): the path of the first one, e.g. `modes[2].frequency_hz`.
pub fn non_finite(result: &StudyResult) -> Option<String> {
    first_null(&report::json::value(result), "", false)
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
        assert_eq!(non_finite(&frf(vec![1e-6, 2e-6])), None);
        assert_eq!(non_finite(&frf(vec![1e-6, f64::NAN])).as_deref(), Some("re_m_per_n[1]"));
        assert_eq!(
            non_finite(&frf(vec![f64::INFINITY, 0.0])).as_deref(),
            Some("re_m_per_n[0]")
        );
    }
}
