//! Ad-hoc studies: `rotor modes|campbell|frf|unbalance|impulse|simulate FILE [--rotor R] [--FIELD VALUE]…`.
//!
//! The flags are the study's fields with values written as in the language (`--speed 3000rpm`,
//! `--speed "0 rpm to 10000 rpm step 100 rpm"`, `--voltage "[0 kV, 1.5 kV]"`, `--input "node(5)"`).
//! Each flag's text is parsed alone as one value of its field (so it can never reach beyond it:
//! no `}` ends the study, no `use` is injected) and the study is added to the checked program as
//! a declaration, so the values get exactly the checks and units of a study written in the file;
//! their diagnostics name the flag (`--speed: …`), with no excerpt.

use std::path::PathBuf;

use rotor::analysis::study::run_on;
use rotor::assembly::assemble;
use rotor::diagnostics::render::Style;
use rotor::diagnostics::Diagnostics;
use rotor::report;
use rotor::resolve::Program;
use rotor::source::{Origin, Span};
use rotor::syntax::ast::{Field, Ident, Item, Record, StudyDecl};

use super::progress::Progress;
use super::{report as print_diagnostics, say, Disk, Format};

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
    /// The study's fields given as flags, `(field, text)`, in a fixed order.
    fn fields(&self) -> Vec<(&'static str, &str)> {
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
            .into_iter()
            .filter_map(|(name, v)| v.as_deref().map(|v| (name, v)))
            .collect()
    }
}

/// Add the ad-hoc study to the root file: each flag's value a source of its own, parsed alone.
fn add_study(program: &mut Program, diags: &Diagnostics, kind: &str, rotor: &str, flags: &[(&str, &str)]) {
    let line = format!("rotor {kind} --rotor {rotor}");
    let id = program.sources.add(
        "the command line".to_string(),
        Origin::Flag("the command line".to_string()),
        line.clone(),
    );
    let whole = Span::new(id, 0, line.len());
    let ident = |name: &str| Ident {
        name: name.to_string(),
        span: whole,
    };
    let mut fields = Vec::new();
    for (field, text) in flags {
        let flag = format!("--{field}");
        let id = program.sources.add(flag.clone(), Origin::Flag(flag), text.to_string());
        match rotor::syntax::parse_value(id, text) {
            Ok(value) => fields.push(Field {
                docs: Vec::new(),
                name: Ident {
                    name: field.to_string(),
                    span: Span::new(id, 0, text.len()),
                },
                value,
            }),
            Err(ds) => diags.extend(ds),
        }
    }
    let decl = StudyDecl {
        docs: Vec::new(),
        name: ident(STUDY),
        kind: ident(kind),
        rotor: ident(rotor),
        record: Record { fields, span: whole },
        span: whole,
    };
    program.units[0].ast.items.push(Item::Study(decl));
}

pub fn run(kind: &str, args: Args, style: Style) -> u8 {
    let c = rotor::compile(&args.file, &Disk);
    let Some(model) = &c.model else {
        return print_diagnostics(&c.diagnostics, &c.sources, style).max(1);
    };
    let names: Vec<&str> = model.rotors.iter().map(|r| r.name.as_str()).collect();
    let rotor = match (&args.rotor, names.as_slice()) {
        (Some(name), _) if names.contains(&name.as_str()) => name.clone(),
        (Some(name), _) => {
            say(&format!(
                "error: --rotor: no rotor {name:?} in {}; it has: {}",
                args.file.display(),
                names.join(", ")
            ));
            return 2;
        }
        (None, [only]) => only.to_string(),
        (None, _) => {
            say(&format!(
                "error: {} has {} rotors ({}); choose one with --rotor",
                args.file.display(),
                names.len(),
                names.join(", ")
            ));
            return 2;
        }
    };
    let flags = args.fields();
    let c = rotor::compile_with(&args.file, &Disk, &mut |program, diags| {
        add_study(program, diags, kind, &rotor, &flags)
    });
    let code = print_diagnostics(&c.diagnostics, &c.sources, style);
    let Some(model) = &c.model else { return code.max(1) };
    let (Some(study), Some(r)) = (model.studies.iter().rfind(|s| s.name == STUDY), model.rotor(&rotor)) else {
        return code.max(1);
    };
    let title = format!("{kind} of {rotor}");
    let progress = Progress::new(&title);
    let outcome = run_on(r, &assemble(r), study, &mut |f| progress.set(f)).and_then(super::run::finite);
    progress.finish();
    match outcome {
        Ok(result) => {
            if let Some(dir) = &args.out {
                let written = super::output::RunOutput::create(dir).and_then(|mut out| {
                    out.study(kind, &title, &result, r)?;
                    out.finish(&args.file)
                });
                if let Err(e) = written {
                    say(&format!("error: cannot write into `{}`: {e}", dir.display()));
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
            say(&rotor::diagnostics::render::render(
                &super::study_failure(kind, None, &e),
                &c.sources,
                style,
            ));
            code.max(1)
        }
    }
}
