//! Ad-hoc studies: `rotor modes|campbell|frf|unbalance|impulse|simulate FILE [--rotor R] [--FIELD VALUE]…`.
//!
//! The flags are the study's fields with values written as in the language (`--speed 3000rpm`,
//! `--speed "0 rpm to 10000 rpm step 100 rpm"`, `--voltage "[0 kV, 1.5 kV]"`, `--input "node(5)"`).
//! They become a `study` declaration appended to the file in memory, so the values get exactly
//! the checks, units and diagnostics of a study written in the file.

use std::path::{Path, PathBuf};

use rotor::analysis::study::run_on;
use rotor::assembly::assemble;
use rotor::diagnostics::render::{render, Style};
use rotor::report;
use rotor::resolve::Loader;

use super::progress::Progress;
use super::{compile, report as print_diagnostics, Disk, Format};

/// The name the appended study gets (not a name a model would use).
const STUDY: &str = "_cli_study";

#[derive(clap::Args)]
pub struct Args {
    /// The model file.
    file: PathBuf,
    /// The rotor (default: the file's only rotor).
    #[arg(long)]
    rotor: Option<String>,
    #[arg(long, value_enum, default_value_t = Format::Text)]
    format: Format,
    /// Also write the study's JSON, CSV and SVG into this folder.
    #[arg(long)]
    out: Option<PathBuf>,
    /// Spin speed, or a sweep `A to B step C` (campbell, unbalance).
    #[arg(long)]
    speed: Option<String>,
    /// ER damper voltage, or a list (unbalance).
    #[arg(long)]
    voltage: Option<String>,
    /// Number of modes.
    #[arg(long)]
    count: Option<String>,
    /// Excitation orders drawn (campbell), e.g. `[1, 2]`.
    #[arg(long)]
    harmonics: Option<String>,
    /// Where the force acts (frf): a node, element or sensor name, or `node(N)`.
    #[arg(long)]
    input: Option<String>,
    /// Where the response is read (frf, unbalance).
    #[arg(long)]
    output: Option<String>,
    /// Excitation frequencies `A to B step C` (frf).
    #[arg(long)]
    frequency: Option<String>,
    /// Where the unbalance sits (unbalance).
    #[arg(long)]
    at: Option<String>,
    /// Unbalance mass (unbalance).
    #[arg(long)]
    mass: Option<String>,
    /// Unbalance radius (unbalance).
    #[arg(long)]
    radius: Option<String>,
    /// Impulse of the impact (impulse), e.g. `0.05N*s`.
    #[arg(long)]
    impulse: Option<String>,
    /// Simulated time (impulse, simulate).
    #[arg(long)]
    duration: Option<String>,
    /// Controller in the loop (simulate).
    #[arg(long)]
    controller: Option<String>,
    /// The unbalance `{ at: …, mass: …, radius: … }` (simulate).
    #[arg(long)]
    unbalance: Option<String>,
    /// Frame of the equations, `rotating` or `fixed` (simulate).
    #[arg(long)]
    frame: Option<String>,
    /// Time the controller is switched on (simulate).
    #[arg(long)]
    start: Option<String>,
    /// Averaging window of the summary (simulate).
    #[arg(long)]
    window: Option<String>,
    /// Initial state, `steady` or `rest` (simulate).
    #[arg(long)]
    initial: Option<String>,
    /// Largest integrator step (impulse, simulate).
    #[arg(long = "time_step", alias = "time-step")]
    time_step: Option<String>,
}

impl Args {
    /// The study's fields as `name: value` text, in a fixed order.
    fn fields(&self) -> String {
        let given = [
            ("speed", &self.speed),
            ("voltage", &self.voltage),
            ("count", &self.count),
            ("harmonics", &self.harmonics),
            ("input", &self.input),
            ("output", &self.output),
            ("frequency", &self.frequency),
            ("at", &self.at),
            ("mass", &self.mass),
            ("radius", &self.radius),
            ("impulse", &self.impulse),
            ("duration", &self.duration),
            ("controller", &self.controller),
            ("unbalance", &self.unbalance),
            ("frame", &self.frame),
            ("start", &self.start),
            ("window", &self.window),
            ("initial", &self.initial),
            ("time_step", &self.time_step),
        ];
        given
            .iter()
            .filter_map(|(name, v)| v.as_ref().map(|v| format!("{name}: {v}")))
            .collect::<Vec<_>>()
            .join(", ")
    }
}

/// The disk, with a study appended to the root file.
struct WithStudy<'a> {
    root: &'a Path,
    study: String,
}

impl Loader for WithStudy<'_> {
    fn read(&self, path: &Path) -> std::io::Result<Vec<u8>> {
        let mut bytes = Disk.read(path)?;
        if path == self.root {
            bytes.extend_from_slice(format!("\n// `rotor` command line:\n{}\n", self.study).as_bytes());
        }
        Ok(bytes)
    }
}

pub fn run(kind: &str, args: Args, style: Style) -> u8 {
    let (c, code) = compile(&args.file, style);
    let Some(model) = &c.model else { return code.max(1) };
    let rotor = match (&args.rotor, model.rotors.as_slice()) {
        (Some(name), _) => name.clone(),
        (None, [only]) => only.name.clone(),
        (None, rotors) => {
            let names: Vec<&str> = rotors.iter().map(|r| r.name.as_str()).collect();
            eprintln!(
                "error: {} has {} rotors ({}); choose one with --rotor",
                args.file.display(),
                names.len(),
                names.join(", ")
            );
            return 2;
        }
    };
    let study = format!("study {STUDY}: {kind} of {rotor} {{ {} }}", args.fields());
    let c = rotor::compile(
        &args.file,
        &WithStudy {
            root: &args.file,
            study,
        },
    );
    let code = print_diagnostics(&c.diagnostics, &c.sources, style);
    let Some(model) = &c.model else { return code.max(1) };
    let (Some(study), Some(r)) = (model.studies.iter().find(|s| s.name == STUDY), model.rotor(&rotor)) else {
        return code.max(1);
    };
    let title = format!("{kind} of {rotor}");
    let progress = Progress::new(&title);
    let outcome = run_on(r, &assemble(r), study, &mut |f| progress.set(f));
    progress.finish();
    match outcome {
        Ok(result) => {
            if let Some(dir) = &args.out {
                if let Err(e) = super::run::write_files(dir, kind, &title, &result, r) {
                    eprintln!("error: cannot write into `{}`: {e}", dir.display());
                    return 2;
                }
            }
            match args.format {
                Format::Text => super::emit(&format!("{}\n", report::tables::table(&title, &result))),
                Format::Json => super::emit(&format!(
                    "{}\n",
                    serde_json::to_string_pretty(&report::json::value(&result)).unwrap_or_default()
                )),
            }
            code
        }
        Err(e) => {
            eprintln!("{}", render(&super::study_failure(kind, None, &e), &c.sources, style));
            code.max(1)
        }
    }
}
