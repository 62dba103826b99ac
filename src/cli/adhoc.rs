//! Ad-hoc studies: `rotor modes|campbell|frf|unbalance|impulse|simulate FILE [--rotor R] [--FIELD VALUE]…`.
//!
//! The flags are the fields of the kind's schema (each command lists its own kind's only), with
//! values written as in the language (`--speed 3000rpm`,
//! `--speed "0 rpm to 10000 rpm step 100 rpm"`, `--voltage "[0 kV, 1.5 kV]"`, `--input "node(5)"`).
//! Each flag's text is parsed alone as one value of its field (so it can never reach beyond it:
//! no `}` ends the study, no `use` is injected) and the study is added to the checked program as
//! a declaration, so the values get exactly the checks and units of a study written in the file;
//! their diagnostics name the flag (`--speed: …`), with no excerpt. A required field without its
//! flag is a usage error before anything is compiled; a diagnostic about the study as a whole
//! names the command (`` `rotor frf` ``), never the appended study's name.

use std::marker::PhantomData;
use std::path::PathBuf;

use clap::{Arg, ArgMatches};

use rotor::analysis::study::run_on;
use rotor::assembly::assemble;
use rotor::check::fields_doc;
use rotor::check::schema::{FieldDefault, FieldSpec, Schema, STUDIES};
use rotor::diagnostics::render::Style;
use rotor::diagnostics::{Code, Diagnostic, Diagnostics};
use rotor::report;
use rotor::resolve::Program;
use rotor::source::{Origin, SourceMap, Span};
use rotor::syntax::ast::{Field, Ident, Item, Record, StudyDecl};

use super::progress::Progress;
use super::{report as print_diagnostics, say, Disk, Format};

/// The name the appended study gets (not a name a model would use).
const STUDY: &str = "_cli_study";
/// The source the study's declaration comes from.
const COMMAND_LINE: &str = "the command line";

/// What every ad-hoc command takes besides its study's fields.
#[derive(clap::Args)]
pub struct Common {
    /// The model file.
    file: PathBuf,
    /// The rotor (default: the file's only rotor).
    #[arg(long)]
    rotor: Option<String>,
    #[arg(long, value_enum, default_value_t = Format::Text)]
    format: Format,
    /// Also write the study's JSON, CSV and SVG into this folder (created if missing).
    #[arg(long)]
    out: Option<PathBuf>,
}

/// A study kind that has an ad-hoc command: its keyword names its schema.
pub trait Kind {
    const NAME: &'static str;
}

macro_rules! kinds {
    ($($ty:ident = $name:literal),*) => {
        $(
            #[doc = concat!("The `rotor ", $name, "` command.")]
            pub struct $ty;
            impl Kind for $ty {
                const NAME: &'static str = $name;
            }
        )*
    };
}

kinds!(
    Modes = "modes",
    Campbell = "campbell",
    Frf = "frf",
    Unbalance = "unbalance",
    Impulse = "impulse",
    Simulate = "simulate"
);

/// The arguments of `rotor KIND`: the common ones, then one `--FIELD VALUE` flag per field of
/// the kind's schema (`check::schema::STUDIES`, the one list of the fields and their docs), so
/// `rotor modes --help` shows the fields of `modes` only.
pub struct Args<K> {
    common: Common,
    /// The fields given as flags, `(field, text)`, in the schema's order.
    fields: Vec<(&'static str, String)>,
    kind: PhantomData<K>,
}

/// The schema of a study kind that has an ad-hoc command.
fn schema(kind: &str) -> &'static Schema {
    STUDIES
        .iter()
        .find(|s| s.kind == kind)
        .expect("every ad-hoc command is a study kind of the schema")
}

/// The flag of one field: `--time_step` also answers to `--time-step`.
fn flag(spec: &'static FieldSpec) -> Arg {
    let help = format!(
        "{}: {} [{}]",
        capitalised(spec.doc),
        fields_doc::type_text(spec).replace("\\|", "|"),
        match spec.default {
            FieldDefault::Required => "required".to_string(),
            FieldDefault::Optional => "optional".to_string(),
            _ => format!("default: {}", fields_doc::default_text(spec)),
        }
    );
    let arg = Arg::new(spec.name).long(spec.name).value_name("VALUE").help(help);
    if spec.name.contains('_') {
        // clap holds names as `&'static str` (its `string` feature is off); the alias lives as
        // long as the command does, the whole run.
        arg.alias(&*spec.name.replace('_', "-").leak())
    } else {
        arg
    }
}

fn capitalised(text: &str) -> String {
    let mut chars = text.chars();
    chars
        .next()
        .map(|c| c.to_uppercase().chain(chars).collect())
        .unwrap_or_default()
}

impl<K: Kind> clap::FromArgMatches for Args<K> {
    fn from_arg_matches(matches: &ArgMatches) -> Result<Self, clap::Error> {
        let fields = schema(K::NAME)
            .fields
            .iter()
            .filter_map(|f| matches.get_one::<String>(f.name).map(|v| (f.name, v.clone())))
            .collect();
        Ok(Args {
            common: Common::from_arg_matches(matches)?,
            fields,
            kind: PhantomData,
        })
    }

    fn update_from_arg_matches(&mut self, matches: &ArgMatches) -> Result<(), clap::Error> {
        *self = Self::from_arg_matches(matches)?;
        Ok(())
    }
}

impl<K: Kind> clap::Args for Args<K> {
    fn augment_args(cmd: clap::Command) -> clap::Command {
        schema(K::NAME)
            .fields
            .iter()
            .fold(Common::augment_args(cmd), |cmd, f| cmd.arg(flag(f)))
    }

    fn augment_args_for_update(cmd: clap::Command) -> clap::Command {
        Self::augment_args(cmd)
    }
}

/// A required field of the kind given no flag: a usage error (exit 2) naming the flag, with no
/// source to point at; `None` when every required flag is there.
fn missing_flags(kind: &str, given: &[(&str, String)], style: Style) -> Option<u8> {
    let missing: Vec<Diagnostic> = schema(kind)
        .fields
        .iter()
        .filter(|f| matches!(f.default, FieldDefault::Required) && !given.iter().any(|(g, _)| g == &f.name))
        .map(|f| {
            Diagnostic::error(Code::FieldMissing, format!("`rotor {kind}` needs `--{}`", f.name)).help(format!(
                "give `--{} VALUE`: {} ({}); `rotor {kind} --help` lists the flags",
                f.name,
                f.doc,
                fields_doc::type_text(f).replace("\\|", "|")
            ))
        })
        .collect();
    if missing.is_empty() {
        return None;
    }
    print_diagnostics(&missing, &SourceMap::default(), style);
    Some(2)
}

/// A diagnostic as the command's user reads it: the appended study is the command, not a study
/// of the file (its name is never the user's), its fields are flags, and a diagnostic about the
/// study as a whole points at nothing (the command line is not a source to show).
fn as_command(d: &Diagnostic, kind: &str, sources: &SourceMap) -> Diagnostic {
    let ours = format!("study `{STUDY}`");
    let theirs = format!("`rotor {kind}`");
    let mut d = d.clone();
    let at_command = |l: &rotor::diagnostics::Label| matches!(&sources.get(l.span.source).origin, Origin::Flag(f) if f == COMMAND_LINE);
    if d.primary.as_ref().is_some_and(at_command) {
        d.primary = None;
        d.help = d.help.map(|h| {
            schema(kind).fields.iter().fold(h, |h, f| {
                h.replace(&format!("add `{}: ", f.name), &format!("give `--{} ", f.name))
            })
        });
    }
    d.secondary.retain(|l| !at_command(l));
    d.message = d.message.replace(&ours, &theirs);
    d.help = d.help.map(|h| h.replace(&ours, &theirs));
    d
}

/// Add the ad-hoc study to the root file: each flag's value a source of its own, parsed alone.
fn add_study(program: &mut Program, diags: &Diagnostics, kind: &str, rotor: &str, flags: &[(&str, &str)]) {
    let line = format!("rotor {kind} --rotor {rotor}");
    let id = program.sources.add(
        COMMAND_LINE.to_string(),
        Origin::Flag(COMMAND_LINE.to_string()),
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

pub fn run<K: Kind>(args: Args<K>, style: Style) -> u8 {
    let kind = K::NAME;
    let Args {
        common: args, fields, ..
    } = args;
    if let Some(code) = missing_flags(kind, &fields, style) {
        return code;
    }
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
    let flags: Vec<(&str, &str)> = fields.iter().map(|(f, v)| (*f, v.as_str())).collect();
    let c = rotor::compile_with(&args.file, &Disk, &mut |program, diags| {
        add_study(program, diags, kind, &rotor, &flags)
    });
    let diagnostics: Vec<Diagnostic> = c.diagnostics.iter().map(|d| as_command(d, kind, &c.sources)).collect();
    let code = print_diagnostics(&diagnostics, &c.sources, style);
    let Some(model) = &c.model else { return code.max(1) };
    let (Some(study), Some(r)) = (model.studies.iter().rfind(|s| s.name == STUDY), model.rotor(&rotor)) else {
        return code.max(1);
    };
    let title = format!("{kind} of {rotor}");
    let progress = Progress::new(&title);
    let outcome = rotor::analysis::limits::check_rotor(&study.settings, study.kind(), r)
        .and_then(|()| run_on(r, &assemble(r), study, &mut |f| progress.set(f)))
        .and_then(super::run::finite);
    progress.finish();
    match outcome {
        Ok((result, value)) => {
            // `--format json` prints the result's own fields; the file is its document.
            let printed = match args.format {
                Format::Text => report::tables::table(&title, &result),
                Format::Json => serde_json::to_string_pretty(&value).unwrap_or_default(),
            };
            if let Some(dir) = &args.out {
                let document = report::json::document(kind, &r.name, result.kind(), value);
                let written = super::output::RunOutput::create(dir).and_then(|mut out| {
                    out.study(
                        kind,
                        &report::figures::Look::of(study).titled(&title),
                        &result,
                        &document,
                        r,
                    )?;
                    out.finish(&args.file)
                });
                if let Err(e) = written {
                    say(&format!("error: cannot write into `{}`: {e}", dir.display()));
                    return 2;
                }
            }
            super::emit(&format!("{printed}\n"));
            for w in super::advice::warnings(study, &format!("`rotor {kind}`"), None, &result, r) {
                say(&rotor::diagnostics::render::render(&w, &c.sources, style));
            }
            code
        }
        Err(e) => {
            say(&rotor::diagnostics::render::render(
                &as_command(&super::study_failure(STUDY, None, &e), kind, &c.sources),
                &c.sources,
                style,
            ));
            code.max(1)
        }
    }
}
