//! `rotor run FILE [STUDY…] [--out DIR] [--format text|json]`: run the file's studies (all by
//! default), print a table per study, write DIR/STUDY.json, .csv and .svg, the drawing of each
//! rotor run, DIR/ROTOR_drawing.svg, and the report page DIR/index.html.

use std::collections::BTreeMap;
use std::path::PathBuf;

use rotor::analysis::limits;
use rotor::analysis::study::{run_on, StudyResult};
use rotor::analysis::AnalysisError;
use rotor::assembly::{assemble, System};
use rotor::diagnostics::render::{render, Style};
use rotor::diagnostics::{Code, Diagnostic};
use rotor::report;
use rotor::report::html;

use super::output::{non_finite, RunOutput, MANIFEST};
use super::progress::Progress;
use super::{compile, say, Format};

#[derive(clap::Args)]
pub struct Args {
    /// The model file.
    file: PathBuf,
    /// Studies to run (default: all, in file order).
    studies: Vec<String>,
    /// Folder for the JSON, CSV and SVG files.
    #[arg(long, default_value = "out")]
    out: PathBuf,
    #[arg(long, value_enum, default_value_t = Format::Text)]
    format: Format,
}

pub fn run(args: Args, style: Style) -> u8 {
    let (c, code) = compile(&args.file, style);
    let Some(model) = &c.model else { return code.max(1) };
    if model.studies.is_empty() {
        say(&render(&no_studies(&args.file, model), &c.sources, style));
        return code;
    }
    let unknown: Vec<&String> = args
        .studies
        .iter()
        .filter(|s| !model.studies.iter().any(|m| &m.name == *s))
        .collect();
    if !unknown.is_empty() {
        let names: Vec<&str> = model.studies.iter().map(|s| s.name.as_str()).collect();
        say(&format!(
            "error: no study {:?} in {}; it has: {}",
            unknown,
            args.file.display(),
            names.join(", ")
        ));
        return 2;
    }
    let mut out = match RunOutput::create(&args.out) {
        Ok(out) => out,
        Err(e) => {
            say(&format!("error: cannot create `{}`: {e}", args.out.display()));
            return 2;
        }
    };
    let mut systems: BTreeMap<&str, System> = BTreeMap::new();
    let mut json: Vec<(String, serde_json::Value)> = Vec::new();
    let mut sections: Vec<html::Section> = Vec::new();
    let mut failed = false;
    for study in model
        .studies
        .iter()
        .filter(|s| args.studies.is_empty() || args.studies.contains(&s.name))
    {
        let Some(rotor) = model.rotor(&study.rotor) else {
            continue;
        };
        if let Err(e) = out.drawing(rotor) {
            say(&format!("error: cannot write the drawing of `{}`: {e}", rotor.name));
            return 2;
        }
        let title = format!("study {}: {} of {}", study.name, study.kind().keyword(), study.rotor);
        let mut section = html::Section {
            name: study.name.clone(),
            kind: study.kind().keyword().to_string(),
            rotor: study.rotor.clone(),
            title: title.clone(),
            doc: Some(study.doc.clone()).filter(|d| !d.is_empty()),
            outcome: html::Outcome::Failed(String::new()),
            files: Vec::new(),
            figures: Vec::new(),
        };
        // Refused before the rotor is assembled (2 GB for 10⁶ FE nodes) when its method would
        // not fit the memory budget.
        let outcome = match limits::check_rotor(&study.settings, study.kind(), rotor) {
            Err(e) => Err(e),
            Ok(()) => {
                let system = systems.entry(rotor.name.as_str()).or_insert_with(|| assemble(rotor));
                let progress = Progress::new(&title);
                let outcome = run_on(rotor, system, study, &mut |f| progress.set(f)).and_then(finite);
                progress.finish();
                outcome
            }
        };
        match outcome {
            Ok((result, value)) => {
                // The result's JSON, built once: the file, `--format json` and the page share it.
                let document = report::json::document(&study.name, &rotor.name, result.kind(), value);
                let look = report::figures::Look::of(study);
                if let Err(e) = out.study(&study.name, &look, &result, &document, rotor) {
                    say(&format!("error: cannot write the results of `{}`: {e}", study.name));
                    return 2;
                }
                let table = report::tables::table(&title, &result);
                if let Format::Text = args.format {
                    super::emit(&format!("{table}\n"));
                }
                (section.files, section.figures) = out.study_output(&study.name);
                section.outcome = html::Outcome::Done {
                    table,
                    charts: html::charts(&result),
                };
                let named = format!("study `{}`", study.name);
                for w in super::advice::warnings(study, &named, Some(study.span), &result, rotor) {
                    say(&render(&w, &c.sources, style));
                }
                if let Format::Json = args.format {
                    json.push((study.name.clone(), document));
                }
            }
            Err(e) => {
                say(&render(
                    &super::study_failure(&study.name, Some(study.span), &e),
                    &c.sources,
                    style,
                ));
                section.outcome = html::Outcome::Failed(e.to_string());
                failed = true;
            }
        }
        sections.push(section);
    }
    let page = html::Page {
        file: args.file.display().to_string(),
        summary: report::summary::summary(&args.file.display().to_string(), model, 0),
        model_figures: Vec::new(),
        studies: sections,
    };
    if let Err(e) = out.page(page) {
        say(&format!(
            "error: cannot write `{}`: {e}",
            args.out.join(html::PAGE).display()
        ));
        return 2;
    }
    if let Err(e) = out.finish(&args.file) {
        say(&format!(
            "error: cannot write `{}`: {e}",
            args.out.join(MANIFEST).display()
        ));
        return 2;
    }
    if let Format::Json = args.format {
        super::emit(&format!(
            "{}\n",
            serde_json::to_string_pretty(&report::json::InOrder(&json)).unwrap_or_default()
        ));
    }
    if failed {
        code.max(1)
    } else {
        code
    }
}

/// A file with nothing to run: said, not silent. A warning (exit 0): the file itself is fine.
fn no_studies(file: &std::path::Path, model: &rotor::model::Model) -> Diagnostic {
    let rotor = model.rotors.first().map_or("ROTOR", |r| r.name.as_str());
    Diagnostic::warning(
        Code::StudyNone,
        format!("{} declares no study: nothing to run", file.display()),
    )
    .help(format!(
        "add one, e.g. `study first: modes of {rotor} {{ speed: 0 rpm, count: 6 }}`, or run one ad hoc: `rotor modes {}`",
        file.display()
    ))
}

/// A result with a NaN or an infinity is a failure of its study, never numbers on the way out.
/// A finite result comes back with its JSON value (`report::json::value`), the form the check
/// reads and every output is made from.
pub fn finite(result: StudyResult) -> Result<(StudyResult, serde_json::Value), AnalysisError> {
    let value = report::json::value(&result);
    match non_finite(&value) {
        None => Ok((result, value)),
        Some(at) => Err(AnalysisError::Unsupported(format!(
            "the result is not finite at `{at}`; the model's values are out of scale (a stiffness, \
             size or property many orders of magnitude from the others): check them"
        ))),
    }
}
