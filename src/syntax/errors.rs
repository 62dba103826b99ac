//! Pest's parse errors → our diagnostics: friendly names for what was expected, the offending
//! token underlined in whole-file byte offsets, and a hint for the common slips.

use std::collections::BTreeSet;

use pest::error::{Error, ErrorVariant, InputLocation};

use super::Rule;
use crate::diagnostics::{Code, Diagnostic};
use crate::source::{SourceId, Span};
use crate::suggest::did_you_mean;

/// The keywords a misspelt statement or declaration is compared with.
fn keywords() -> impl Iterator<Item = &'static str> {
    super::DECLARATION_KEYWORDS
        .iter()
        .chain(super::STATEMENT_KEYWORDS)
        .chain(&["remove"])
        .copied()
}

pub fn from_pest(source: SourceId, text: &str, e: &Error<Rule>) -> Diagnostic {
    if let Some(d) = unterminated(source, text) {
        return d;
    }
    let rule_pos = match e.location {
        InputLocation::Pos(p) => p,
        InputLocation::Span((s, _)) => s,
    };
    // Pest places the error where the furthest *rule* began; a literal token (`:`, `}`) may have
    // been tried further on, and that is where the text really goes wrong.
    let (token_pos, tokens_there) = tokens(e);
    let (pos, expected) = if token_pos > rule_pos {
        (token_pos, tokens_there)
    } else {
        (rule_pos, expected(e))
    };
    let found = token_at(text, pos);
    let span = if found.is_empty() {
        last_char(source, text)
    } else {
        Span::new(source, pos, pos + found.len())
    };
    let found_text = if found.is_empty() {
        "the end of the file".to_string()
    } else {
        format!("`{found}`")
    };
    let message = if expected.is_empty() {
        format!("unexpected {found_text}")
    } else {
        format!("expected {}, found {found_text}", join_or(&expected))
    };
    let label = if found.is_empty() {
        "the file ends here".to_string()
    } else {
        "not expected here".to_string()
    };
    let diag = Diagnostic::error(Code::SyntaxUnexpected, message).at(span, label);
    if let Some(open) = unclosed_brace(text, pos) {
        let line = text[..open].matches('\n').count() + 1;
        return diag
            .also(Span::new(source, open, open + 1), "this `{` is still open here")
            .help(format!(
                "the `{{` on line {line} is never closed: end its record or block with `}}`"
            ));
    }
    let help = unit_product(text, pos)
        .or_else(|| hint(found, &expected))
        .unwrap_or_else(|| "see docs/language.md for the form of each declaration".to_string());
    diag.help(help)
}

/// The `{` a syntax error at `pos` most likely comes from not closing: the innermost one still
/// open at `pos`, when the file has more `{` than `}` (so one is missing), it was opened on an
/// earlier line, and the error's line is indented no deeper than the line that opened it (a new
/// statement or declaration has begun while it is still open). Comments and strings are skipped.
fn unclosed_brace(text: &str, pos: usize) -> Option<usize> {
    let mut open: Vec<usize> = Vec::new();
    let (mut opened, mut closed) = (0usize, 0usize);
    let mut innermost = None;
    let bytes = text.as_bytes();
    let mut i = 0;
    while i < bytes.len() {
        if i >= pos && innermost.is_none() {
            innermost = Some(open.last().copied());
        }
        match (bytes[i], bytes.get(i + 1)) {
            (b'/', Some(b'/')) => i = text[i..].find('\n').map_or(bytes.len(), |p| i + p),
            (b'/', Some(b'*')) => i = text[i + 2..].find("*/").map_or(bytes.len(), |p| i + p + 3),
            (b'"', _) => i = text[i + 1..].find(['"', '\n']).map_or(bytes.len(), |p| i + p + 1),
            (b'{', _) => {
                opened += 1;
                open.push(i);
            }
            (b'}', _) => {
                closed += 1;
                open.pop();
            }
            _ => {}
        }
        i += 1;
    }
    let brace = innermost.unwrap_or(open.last().copied())?;
    let line_start = |at: usize| text[..at].rfind('\n').map_or(0, |p| p + 1);
    let indent = |start: usize| text[start..].len() - text[start..].trim_start_matches([' ', '\t']).len();
    let (brace_line, error_line) = (line_start(brace), line_start(pos.min(text.len())));
    (opened > closed && brace_line < error_line && indent(error_line) <= indent(brace_line)).then_some(brace)
}

/// `0.1 kg m^2` or `100 N s/m`: units written side by side, which the grammar reads as a unit
/// and then the start of the next field. The value's text, from the field's `:` to the word the
/// error is in, is a number and two or more unit-like words; the help writes them joined by `*`.
fn unit_product(text: &str, pos: usize) -> Option<String> {
    let pos = pos.min(text.len());
    let line_start = text[..pos].rfind('\n').map_or(0, |p| p + 1);
    let value_start = line_start + text[line_start..pos].rfind(':')? + 1;
    let end = pos + text[pos..].find([',', '}', ']', '\n', ';']).unwrap_or(text.len() - pos);
    let words: Vec<&str> = text[value_start..end].split_whitespace().collect();
    let unit_like = |w: &str| {
        w.starts_with(|c: char| c.is_alphabetic() || c == '_')
            && w.chars().all(|c| c.is_alphanumeric() || "_*/^-()".contains(c))
    };
    let (number, units) = words.split_first()?;
    let is_number = number.starts_with(|c: char| c.is_ascii_digit()) && number.parse::<f64>().is_ok();
    (is_number && units.len() >= 2 && units.iter().all(|w| unit_like(w))).then(|| {
        format!(
            "units multiply with `*`: write `{number} {}` (`{}` is read as the unit `{}` followed by a new field)",
            units.join("*"),
            units.join(" "),
            units[0]
        )
    })
}

/// What the parser would have accepted, in words, sorted and without repeats.
fn expected(e: &Error<Rule>) -> Vec<String> {
    let mut out = BTreeSet::new();
    if let ErrorVariant::ParsingError { positives, .. } = &e.variant {
        out.extend(positives.iter().filter_map(|r| describe(*r)));
    }

    out.extend(tokens(e).1);
    let mut words: Vec<String> = out.into_iter().collect();
    collapse_keywords(&mut words);
    words
}

/// Pest's furthest position and the punctuation it tried there, as `` `:` ``.
fn tokens(e: &Error<Rule>) -> (usize, Vec<String>) {
    let Some(attempts) = e.parse_attempts() else {
        return (0, Vec::new());
    };
    let mut out: Vec<String> = attempts
        .expected_tokens()
        .iter()
        .map(|t| t.to_string())
        // `;` after a statement is optional everywhere: never what the user is missing.
        // Nor are operators worth listing after a complete value.
        // Character ranges (`'/'..'/'`, from lookaheads) print as `a..b`: not tokens to type.
        .filter(|t| {
            is_punctuation(t) && !t.contains("..") && !matches!(t.as_str(), ";" | "*" | "+" | "-" | "/" | "^" | ".")
        })
        .map(|t| format!("`{t}`"))
        .collect();
    out.sort();
    out.dedup();
    (attempts.max_position, out)
}

/// The last visible character of the file, where "the file ends here" points.
fn last_char(source: SourceId, text: &str) -> Span {
    let trimmed = text.trim_end();
    let start = trimmed.char_indices().last().map_or(0, |(i, _)| i);
    Span::new(source, start, trimmed.len())
}

/// Many statement keywords at once read better as one phrase.
fn collapse_keywords(words: &mut Vec<String>) {
    let keywords: Vec<&String> = words
        .iter()
        .filter(|w| w.starts_with('`') && w[1..].starts_with(char::is_alphabetic))
        .collect();
    if keywords.len() < 4 {
        return;
    }
    let is_top = words.iter().any(|w| w == "`study`");
    let phrase = if is_top {
        "a declaration (`use`, `material`, `fluid`, `rotor`, `study`)"
    } else {
        "a statement (`let`, `node`, `shaft`, `disk`, `bearing`, …)"
    };
    words.retain(|w| !(w.starts_with('`') && w[1..].starts_with(char::is_alphabetic)));
    words.insert(0, phrase.to_string());
}

fn is_punctuation(t: &str) -> bool {
    !t.is_empty()
        && t.chars()
            .all(|c| !c.is_alphanumeric() && c != '_' && !c.is_whitespace())
        && !matches!(t, "//" | "/*" | "*/" | "///" | "////" | "\"" | "\u{FEFF}")
}

/// A friendly name for a rule, or `None` for rules that only add noise.
fn describe(rule: Rule) -> Option<String> {
    let text = match rule {
        Rule::ident => "a name",
        Rule::field_name | Rule::field => "a field name",
        Rule::number | Rule::quantity => "a number",
        Rule::unit | Rule::unit_name | Rule::unit_factor | Rule::unit_atom => "a unit",
        Rule::unit_power => "an integer exponent",
        Rule::expr | Rule::path | Rule::paren | Rule::value => "a value",
        Rule::add | Rule::sub | Rule::mul | Rule::div | Rule::pow => "an operator",
        Rule::record => "`{`",
        Rule::list => "`[`",
        Rule::string => "a file path in quotes",
        Rule::use_root => "`std` or a file path in quotes",
        Rule::node_ref | Rule::node_ref_call => "a node",
        Rule::element_kind => "an element kind",
        Rule::EOI => "the end of the file",
        Rule::use_decl => "`use`",
        Rule::material_decl => "`material`",
        Rule::fluid_decl => "`fluid`",
        Rule::rotor_decl | Rule::variant_decl => "`rotor`",
        Rule::study_decl => "`study`",
        Rule::let_stmt => "`let`",
        Rule::node_stmt => "`node`",
        Rule::shaft_stmt => "`shaft`",
        Rule::element_stmt => "`disk`",
        Rule::amplifier_stmt => "`amplifier`",
        Rule::sensor_stmt => "`sensor`",
        Rule::controller_stmt => "`controller`",
        Rule::remove_stmt => "`remove`",
        Rule::kw_use => "`use`",
        Rule::kw_as => "`as`",
        Rule::kw_std => "`std`",
        Rule::kw_material => "`material`",
        Rule::kw_fluid => "`fluid`",
        Rule::kw_rotor => "`rotor`",
        Rule::kw_with => "`with`",
        Rule::kw_remove => "`remove`",
        Rule::kw_let => "`let`",
        Rule::kw_node => "`node`",
        Rule::kw_at => "`at`",
        Rule::kw_shaft => "`shaft`",
        Rule::kw_disk => "`disk`",
        Rule::kw_flexible_disk => "`flexible_disk`",
        Rule::kw_bearing => "`bearing`",
        Rule::kw_coupling => "`coupling`",
        Rule::kw_er_damper => "`er_damper`",
        Rule::kw_pedestal => "`pedestal`",
        Rule::kw_table => "`table`",
        Rule::kw_amplifier => "`amplifier`",
        Rule::kw_sensor => "`sensor`",
        Rule::kw_controller => "`controller`",
        Rule::kw_study => "`study`",
        Rule::kw_of => "`of`",
        Rule::kw_to => "`to`",
        Rule::kw_step => "`step`",
        Rule::kw_pi => "`pi`",
        _ => return None,
    };
    Some(text.to_string())
}

fn join_or(words: &[String]) -> String {
    match words {
        [] => String::new(),
        [one] => one.clone(),
        [init @ .., last] => format!("{} or {last}", init.join(", ")),
    }
}

/// The word, number or character at `pos` (empty at the end of the file), at most 40 bytes.
fn token_at(text: &str, pos: usize) -> &str {
    let rest = text.get(pos..).unwrap_or("");
    let Some(first) = rest.chars().next() else {
        return "";
    };
    let is_word = |c: char| c.is_alphanumeric() || c == '_' || c == '.';
    let end = if is_word(first) {
        rest.find(|c: char| !is_word(c)).unwrap_or(rest.len())
    } else {
        first.len_utf8()
    };
    let mut len = end.min(40).max(first.len_utf8());
    while !rest.is_char_boundary(len) {
        len -= 1;
    }
    &rest[..len]
}

/// Hints for slips people make: a misspelt keyword, `=` for `:`.
fn hint(found: &str, expected: &[String]) -> Option<String> {
    if found == "=" && expected.iter().any(|e| e == "`:`") {
        return Some("fields are written `name: value`".to_string());
    }
    if found.chars().next().is_some_and(char::is_alphabetic) {
        if let Some(k) = did_you_mean(found, keywords()) {
            return Some(format!("did you mean `{k}`?"));
        }
    }
    if found == "," && expected.iter().any(|e| e.starts_with("a statement")) {
        return Some("statements of a rotor are separated by new lines or `;`, not commas".to_string());
    }
    None
}

/// An unclosed `/*` or `"` explains any later error better than the parser's guess.
fn unterminated(source: SourceId, text: &str) -> Option<Diagnostic> {
    let bytes = text.as_bytes();
    let mut i = 0;
    while i < bytes.len() {
        match (bytes[i], bytes.get(i + 1)) {
            (b'/', Some(b'/')) => i = text[i..].find('\n').map_or(bytes.len(), |p| i + p),
            (b'/', Some(b'*')) => match text[i + 2..].find("*/") {
                Some(p) => i += p + 3,
                None => {
                    return Some(
                        Diagnostic::error(Code::SyntaxUnterminatedComment, "block comment is never closed")
                            .at(Span::new(source, i, i + 2), "opened here")
                            .help("close it with `*/`"),
                    )
                }
            },
            (b'"', _) => match text[i + 1..].find(['"', '\n']) {
                Some(p) if bytes[i + 1 + p] == b'"' => i += p + 1,
                _ => {
                    return Some(
                        Diagnostic::error(Code::SyntaxUnterminatedString, "string is never closed")
                            .at(Span::new(source, i, i + 1), "opened here")
                            .help("close the path with `\"` on the same line"),
                    )
                }
            },
            _ => {}
        }
        i += 1;
    }
    None
}
