//! Text → syntax tree. Parsing never fails: it returns the tree (empty where the text does not
//! parse) and the diagnostics. This module knows nothing of units or physics.

pub mod ast;
mod build;
mod errors;
mod limits;

use pest::Parser as _;
use pest_derive::Parser;

use crate::diagnostics::Diagnostic;
use crate::source::SourceId;

#[derive(Parser)]
#[grammar = "../grammar/rotor.pest"]
pub(crate) struct RotorParser;

/// Parse one file's text.
pub fn parse(source: SourceId, text: &str) -> (ast::File, Vec<Diagnostic>) {
    if let Some(d) = limits::check_nesting(source, text) {
        return (ast::File { items: Vec::new() }, vec![d]);
    }
    // Literal tokens (`{`, `->`) only appear in pest's error detail; the cost is small.
    pest::set_error_detail(true);
    match RotorParser::parse(Rule::file, text) {
        Ok(mut pairs) => {
            let file = pairs.next().expect("the file rule always yields one pair");
            let mut builder = build::Builder::new(source);
            let tree = builder.file(file);
            (tree, builder.into_diagnostics())
        }
        Err(e) => (
            ast::File { items: Vec::new() },
            vec![errors::from_pest(source, text, &e)],
        ),
    }
}

/// Parse a lone expression (used by the CLI for values such as `--speed 3000rpm`).
pub fn parse_expr(source: SourceId, text: &str) -> Result<ast::Expr, Vec<Diagnostic>> {
    if let Some(d) = limits::check_nesting(source, text) {
        return Err(vec![d]);
    }
    pest::set_error_detail(true);
    match RotorParser::parse(Rule::expr_entry, text) {
        Ok(mut pairs) => {
            let entry = pairs.next().expect("the entry rule always yields one pair");
            let mut builder = build::Builder::new(source);
            let expr = entry.into_inner().next().map(|p| builder.expr(p));
            let diags = builder.into_diagnostics();
            match expr {
                Some(e) if diags.is_empty() => Ok(e),
                _ => Err(diags),
            }
        }
        Err(e) => Err(vec![errors::from_pest(source, text, &e)]),
    }
}
