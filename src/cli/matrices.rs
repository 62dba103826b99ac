//! `rotor matrices FILE [--rotor R] [--frame rotating|fixed] [--format text|json]`.

use std::path::PathBuf;

use clap::ValueEnum;
use rotor::assembly::{assemble, assemble_general, Frame, Matrix};
use rotor::check::budget;
use rotor::diagnostics::render::render;
use rotor::diagnostics::render::Style;
use rotor::diagnostics::{Code, Diagnostic};
use rotor::report::matrices;
use rotor::source::SourceMap;

use super::{chosen_rotor, compile, say, Format};

#[derive(clap::Args)]
pub struct Args {
    /// The model file.
    file: PathBuf,
    /// The rotor (default: the file's only rotor).
    #[arg(long)]
    rotor: Option<String>,
    /// The frame of the equations.
    #[arg(long, value_enum, default_value_t = FrameArg::Rotating)]
    frame: FrameArg,
    /// Text: full matrices up to 12 DOFs, non-zero triplets beyond. JSON: dense arrays up to 200
    /// DOFs, `{"size", "entries": [[row, col, re, im], …]}` beyond.
    #[arg(long, value_enum, default_value_t = Format::Text)]
    format: Format,
    /// Spin speed [rpm] at which speed-dependent (tabulated) support coefficients are evaluated
    /// (general systems only).
    #[arg(long, default_value_t = 0.0, value_parser = rpm)]
    speed: f64,
}

/// A `--speed` in rpm: a finite number within the language's bound of 1e30 (in rad/s).
fn rpm(text: &str) -> Result<f64, String> {
    let x: f64 = text
        .trim()
        .parse()
        .map_err(|_| format!("expected a number of rpm (e.g. 3000), found `{text}`"))?;
    if x.is_finite() && (x * std::f64::consts::TAU / 60.0).abs() <= 1e30 {
        Ok(x)
    } else {
        Err(format!("{text} rpm is not a finite speed within 1e30 rad/s"))
    }
}

#[derive(Clone, Copy, ValueEnum)]
enum FrameArg {
    /// Turning with the shaft (the paper's Eq. 7a).
    Rotating,
    /// Inertial (Eq. 7b).
    Fixed,
}

pub fn run(args: Args, style: Style) -> u8 {
    let (c, code) = compile(&args.file, style);
    let Some(model) = &c.model else { return code.max(1) };
    let Some(r) = chosen_rotor(model, args.rotor.as_deref(), &args.file) else {
        return 2;
    };
    let frame = match args.frame {
        FrameArg::Rotating => Frame::Rotating,
        FrameArg::Fixed => Frame::Fixed,
    };
    if let Some(d) = too_large(r) {
        say(&render(&d, &SourceMap::default(), style));
        return 1;
    }
    if let Some(support) = r.general_support() {
        return general(r, support, frame, &args, style).max(code);
    }
    let system = assemble(r);
    let fm = system.in_frame(frame);
    // The inputs are bounded in scale (docs/language.md § Lexical rules), so this is the guard
    // that the matrices are too: no NaN or infinity is printed as a number.
    if let Some(name) = non_finite(matrices::named(&fm).into_iter()) {
        return refuse_non_finite(&r.name, name);
    }
    match args.format {
        Format::Text => super::stream(|out| matrices::write_text(out, &r.name, &system.dofs, &fm)),
        Format::Json => super::stream(|out| matrices::write_json(out, &r.name, &system.dofs, &fm)),
    }
    code
}

/// A rotor with a general support: the doubled fixed-frame system at `--speed`; the rotating
/// frame is a coded diagnostic (its coefficients would be periodic in time).
fn general(r: &rotor::model::Rotor, support: String, frame: Frame, args: &Args, style: Style) -> u8 {
    if frame == Frame::Rotating {
        let e = rotor::analysis::AnalysisError::RotatingGeneral {
            rotor: r.name.clone(),
            support,
        };
        let d = Diagnostic::error(Code::FrameRotatingGeneral, e.to_string())
            .help("run `rotor matrices FILE --frame fixed` (and `--speed RPM` for tabulated coefficients)");
        say(&render(&d, &SourceMap::default(), style));
        return 1;
    }
    let system = assemble_general(r);
    let speed = args.speed * std::f64::consts::TAU / 60.0;
    let gm = system.at(speed);
    let parts = matrices::general_named(&gm)
        .into_iter()
        .flat_map(|(name, re, im)| std::iter::once((name, re)).chain(im.map(|im| (name, im))));
    if let Some(name) = non_finite(parts) {
        return refuse_non_finite(&r.name, name);
    }
    match args.format {
        Format::Text => super::stream(|out| matrices::write_text_general(out, &r.name, &system.dofs, &gm, speed)),
        Format::Json => super::stream(|out| matrices::write_json_general(out, &r.name, &system.dofs, &gm, speed)),
    }
    0
}

/// The output budget, checked before assembling: a million-node mesh would print about 1.8 GB of
/// matrices from 3 GB of memory; the budget passes about 55,000 DOFs (27,000 shaft elements).
fn too_large(r: &rotor::model::Rotor) -> Option<Diagnostic> {
    let numbers = budget::matrix_numbers(r);
    (numbers > budget::MAX_OUTPUT_NUMBERS).then(|| {
        Diagnostic::error(
            Code::OutputTooLarge,
            format!(
                "the matrices of rotor `{}` ({} DOFs) would hold about {} numbers, more than rotor's budget of {} \
                 for a result",
                r.name,
                budget::dofs(r),
                budget::estimate(numbers),
                budget::estimate(budget::MAX_OUTPUT_NUMBERS)
            ),
        )
        .help("mesh the rotor coarser (fewer `elements`) to look at its matrices; studies run on finer meshes")
    })
}

/// The first of the named matrices holding a NaN or an infinity.
fn non_finite<'a>(named: impl Iterator<Item = (&'static str, &'a Matrix)>) -> Option<&'static str> {
    named
        .into_iter()
        .find(|(_, m)| m.entries().any(|(_, _, v)| !v.is_finite()))
        .map(|(name, _)| name)
}

/// Exit 1 with the message for a non-finite matrix.
fn refuse_non_finite(rotor: &str, name: &str) -> u8 {
    say(&format!(
        "error: rotor `{rotor}`: the matrix {name} is not finite; the model's values are out of scale \
         (a stiffness, size or property many orders of magnitude from the others): check them"
    ));
    1
}
