//! `rotor run FILE [STUDY…] [--out DIR] [--format text|json]`: run the file's studies (all by
//! default), print a table per study, write DIR/STUDY.json, .csv and .svg.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

use rotor::analysis::study::{run_on, StudyResult};
use rotor::assembly::{assemble, System};
use rotor::diagnostics::render::{render, Style};
use rotor::report;

use super::progress::Progress;
use super::{compile, Format};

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
    let unknown: Vec<&String> = args
        .studies
        .iter()
        .filter(|s| !model.studies.iter().any(|m| &m.name == *s))
        .collect();
    if !unknown.is_empty() {
        let names: Vec<&str> = model.studies.iter().map(|s| s.name.as_str()).collect();
        eprintln!(
            "error: no study {:?} in {}; it has: {}",
            unknown,
            args.file.display(),
            names.join(", ")
        );
        return 2;
    }
    if let Err(e) = std::fs::create_dir_all(&args.out) {
        eprintln!("error: cannot create `{}`: {e}", args.out.display());
        return 2;
    }
    let mut systems: BTreeMap<&str, System> = BTreeMap::new();
    let mut json = serde_json::Map::new();
    let mut failed = false;
    for study in model
        .studies
        .iter()
        .filter(|s| args.studies.is_empty() || args.studies.contains(&s.name))
    {
        let Some(rotor) = model.rotor(&study.rotor) else {
            continue;
        };
        let system = systems.entry(rotor.name.as_str()).or_insert_with(|| assemble(rotor));
        let title = format!("study {}: {} of {}", study.name, study.kind().keyword(), study.rotor);
        let progress = Progress::new(&title);
        let outcome = run_on(rotor, system, study, &mut |f| progress.set(f));
        progress.finish();
        match outcome {
            Ok(result) => {
                if let Err(e) = write_files(&args.out, &study.name, &title, &result, rotor) {
                    eprintln!("error: cannot write the results of `{}`: {e}", study.name);
                    return 2;
                }
                match args.format {
                    Format::Text => super::emit(&format!("{}\n", report::tables::table(&title, &result))),
                    Format::Json => {
                        json.insert(study.name.clone(), report::json::value(&result));
                    }
                }
            }
            Err(e) => {
                eprintln!(
                    "{}",
                    render(
                        &super::study_failure(&study.name, Some(study.span), &e),
                        &c.sources,
                        style
                    )
                );
                failed = true;
            }
        }
    }
    if let Format::Json = args.format {
        super::emit(&format!(
            "{}\n",
            serde_json::to_string_pretty(&json).unwrap_or_default()
        ));
    }
    if failed {
        code.max(1)
    } else {
        code
    }
}

pub fn write_files(
    dir: &Path,
    name: &str,
    title: &str,
    result: &StudyResult,
    rotor: &rotor::model::Rotor,
) -> std::io::Result<()> {
    let json = serde_json::to_string_pretty(&report::json::value(result)).unwrap_or_default();
    std::fs::write(dir.join(format!("{name}.json")), json + "\n")?;
    std::fs::write(dir.join(format!("{name}.csv")), report::csv::csv(result))?;
    std::fs::write(
        dir.join(format!("{name}.svg")),
        report::figures::figure(title, result, rotor),
    )?;
    Ok(())
}
