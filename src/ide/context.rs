//! Where in the language an offset is, read from the tokens before it, so that completion works
//! on the half-written line that does not parse yet: at the top level, in a rotor's body, at a
//! field's name or value in a record whose kind (and so schema) the header before its `{` names.

use super::lex::{tokens, Token, TokenKind};
use crate::check::schema::{self, FieldSpec, FieldType, Schema};
use crate::syntax::ast::ElementKind;

/// The record kinds a `{` can open, as its header names them.
#[derive(Clone, Debug)]
pub enum Block {
    /// `rotor NAME {` or `rotor NAME = BASE with {`: statements.
    Rotor { name: String, variant: bool },
    /// A record with these fields: a declaration's (`bearing left at brg_l {`, `study s: modes of
    /// r {`), a record-valued field's (`unbalance: {`) or a table's (`table {`).
    Record { kind: String, fields: &'static [FieldSpec] },
    /// A record whose kind is not known (a typo in the header, an unknown study kind).
    Unknown,
}

/// One open `{`, innermost last.
#[derive(Clone, Debug)]
pub struct Frame {
    pub block: Block,
    /// The rotor whose names are in scope: the enclosing rotor's, or the one a study is `of`.
    pub rotor: Option<String>,
    /// Index of the `{` token.
    open: usize,
}

/// What is being written at the offset.
#[derive(Clone, Debug)]
pub enum Place {
    /// Between declarations.
    TopLevel,
    /// After `use`, with the `::`-separated words written so far (`use std::materials::`).
    UsePath(Vec<String>),
    /// A statement's first word in a rotor's body.
    Statement {
        variant: bool,
    },
    /// After `at` or `->` in a rotor statement: a node (or, after an amplifier's `->`, an element).
    NodeName,
    /// The kind after `controller NAME:` or `study NAME:`.
    ControllerKind,
    StudyKind,
    /// The rotor after a study's `of`.
    RotorName,
    /// A field name in a record; `present` are the fields already written in it.
    FieldName {
        kind: String,
        fields: &'static [FieldSpec],
        present: Vec<String>,
    },
    /// A field's value. `after_number`: the value so far ends in a number (a unit comes next).
    FieldValue {
        field: &'static FieldSpec,
        after_number: bool,
    },
    /// After `NAME.`: a field of the declaration `NAME`.
    Member(String),
    /// Nothing to offer (inside a comment or string, a record of unknown kind).
    Nothing,
}

#[derive(Clone, Debug)]
pub struct Context {
    pub place: Place,
    /// Where the word being written starts (the completion replaces from here to the offset).
    pub word_start: usize,
    /// The word written so far.
    pub prefix: String,
    /// The innermost open `{`, if any.
    pub frame: Option<Frame>,
}

const ELEMENTS: &[(&str, ElementKind)] = &[
    ("disk", ElementKind::Disk),
    ("flexible_disk", ElementKind::FlexibleDisk),
    ("bearing", ElementKind::Bearing),
    ("coupling", ElementKind::Coupling),
    ("er_damper", ElementKind::ErDamper),
    ("pedestal", ElementKind::Pedestal),
];

/// The context at byte `offset` of `text`.
pub fn at(text: &str, offset: usize) -> Context {
    let offset = offset.min(text.len());
    let all = tokens(text);
    // The word under the cursor (ending at it or spanning it) is the prefix, not context.
    let mut before: Vec<Token> = all.iter().copied().take_while(|t| t.start < offset).collect();
    let (word_start, prefix) = match before.last() {
        Some(t) if t.end >= offset && t.kind == TokenKind::Word => {
            let p = text[t.start..offset].to_string();
            let s = t.start;
            before.pop();
            (s, p)
        }
        Some(t) if t.end > offset => {
            // Inside a string or a number: nothing to complete there.
            return Context {
                place: Place::Nothing,
                word_start: offset,
                prefix: String::new(),
                frame: None,
            };
        }
        _ => (offset, String::new()),
    };
    if in_comment(text, offset) {
        return Context {
            place: Place::Nothing,
            word_start,
            prefix,
            frame: None,
        };
    }
    let frames = frames(text, &before);
    let frame = frames.last().cloned();
    let place = place(text, &before, frame.as_ref(), offset);
    Context {
        place,
        word_start,
        prefix,
        frame,
    }
}

/// Whether `offset` is inside a `//` comment on its line (block comments are rare in models).
fn in_comment(text: &str, offset: usize) -> bool {
    let line_start = text[..offset].rfind('\n').map_or(0, |i| i + 1);
    let line = &text[line_start..offset];
    // A `//` outside a string.
    let mut in_string = false;
    let bytes = line.as_bytes();
    for (i, &b) in bytes.iter().enumerate() {
        match b {
            b'"' => in_string = !in_string,
            b'/' if !in_string && bytes.get(i + 1) == Some(&b'/') => return true,
            _ => {}
        }
    }
    false
}

/// The open `{`s before the offset, outermost first.
fn frames(text: &str, toks: &[Token]) -> Vec<Frame> {
    let mut stack: Vec<Frame> = Vec::new();
    for (i, t) in toks.iter().enumerate() {
        match t.text(text) {
            "{" => {
                let parent = stack.last();
                let (block, rotor) = header(text, &toks[..i], parent);
                stack.push(Frame { block, rotor, open: i });
            }
            "}" => {
                stack.pop();
            }
            _ => {}
        }
    }
    stack
}

/// What the tokens just before a `{` declare, and the rotor in scope inside it.
fn header(text: &str, toks: &[Token], parent: Option<&Frame>) -> (Block, Option<String>) {
    let word = |back: usize| -> Option<&str> { toks.len().checked_sub(back).map(|i| toks[i].text(text)) };
    let inherited = parent.and_then(|p| p.rotor.clone());
    let parent_fields = parent.and_then(|p| match &p.block {
        Block::Record { fields, .. } => Some(*fields),
        _ => None,
    });
    // A record-valued field `NAME: {` or a table `NAME: table {`.
    if word(1) == Some(":") || word(1) == Some("table") {
        let table = word(1) == Some("table");
        let name = if table { word(3) } else { word(2) };
        let spec = name.and_then(|n| parent_fields?.iter().find(|f| f.name == n));
        let block = match spec.map(|s| s.ty) {
            Some(FieldType::Record(fields)) if !table => Block::Record {
                kind: spec.map_or("", |s| s.name).to_string(),
                fields,
            },
            Some(FieldType::Coefficient(dim)) if table => Block::Record {
                kind: "table".to_string(),
                fields: schema::table_fields(dim),
            },
            _ => Block::Unknown,
        };
        return (block, inherited);
    }
    if word(1) == Some("with") {
        return (
            Block::Rotor {
                name: word(4).unwrap_or("").to_string(),
                variant: true,
            },
            word(4).map(str::to_string),
        );
    }
    if word(2) == Some("rotor") {
        let name = word(1).unwrap_or("");
        return (
            Block::Rotor {
                name: name.to_string(),
                variant: false,
            },
            Some(name.to_string()),
        );
    }
    let record = |s: &'static Schema| Block::Record {
        kind: s.kind.to_string(),
        fields: s.fields,
    };
    match word(2) {
        Some("material") => return (record(&schema::MATERIAL), None),
        Some("fluid") => return (record(&schema::FLUID), None),
        _ => {}
    }
    // `study NAME: KIND of ROTOR {`
    if word(6) == Some("study") && word(4) == Some(":") && word(2) == Some("of") {
        let kind = word(3).unwrap_or("");
        let block = schema::STUDIES
            .iter()
            .find(|s| s.kind == kind)
            .map_or(Block::Unknown, record);
        return (block, word(1).map(str::to_string));
    }
    // `controller NAME: KIND {`
    if word(4) == Some("controller") && word(2) == Some(":") {
        let kind = word(1).unwrap_or("");
        let block = schema::CONTROLLERS
            .iter()
            .find(|s| s.kind == kind)
            .map_or(Block::Unknown, record);
        return (block, inherited);
    }
    // `KIND NAME at NODE {` (elements, sensors) and `KIND A -> B {` (shafts, amplifiers), where
    // a node may be `node(N)`: strip the last reference, then read the word before the joint.
    let ref_len = if word(1) == Some(")") && word(4) == Some("node") {
        4
    } else {
        1
    };
    let keyword = match word(ref_len + 1) {
        Some("at") => word(ref_len + 3),
        Some("->") => {
            let from_len = if word(ref_len + 2) == Some(")") { 4 } else { 1 };
            word(ref_len + 1 + from_len + 1)
        }
        _ => None,
    };
    let block = match keyword {
        Some("shaft") => record(&schema::SHAFT),
        Some("amplifier") => record(&schema::AMPLIFIER),
        Some("sensor") => record(&schema::SENSOR),
        Some(k) => ELEMENTS
            .iter()
            .find(|(w, _)| *w == k)
            .map_or(Block::Unknown, |(_, kind)| record(schema::element(*kind))),
        None => Block::Unknown,
    };
    (block, inherited)
}

/// What is written at the offset, given the tokens before it and the innermost open `{`.
fn place(text: &str, toks: &[Token], frame: Option<&Frame>, offset: usize) -> Place {
    let last = |back: usize| -> Option<&str> { toks.len().checked_sub(back).map(|i| toks[i].text(text)) };
    if let Some(p) = use_path(text, toks, frame) {
        return p;
    }
    if last(1) == Some(".") {
        if let Some(t) = toks
            .len()
            .checked_sub(2)
            .map(|i| toks[i])
            .filter(|t| t.kind == TokenKind::Word)
        {
            return Place::Member(t.text(text).to_string());
        }
    }
    if last(1) == Some(":") && last(3) == Some("controller") {
        return Place::ControllerKind;
    }
    if last(1) == Some(":") && last(3) == Some("study") {
        return Place::StudyKind;
    }
    if last(1) == Some("of") && last(5) == Some("study") {
        return Place::RotorName;
    }
    let Some(frame) = frame else {
        return Place::TopLevel;
    };
    match &frame.block {
        Block::Unknown => Place::Nothing,
        Block::Rotor { variant, .. } => {
            if matches!(last(1), Some("at") | Some("->")) {
                Place::NodeName
            } else if statement_start(text, toks, frame.open, offset) {
                Place::Statement { variant: *variant }
            } else {
                Place::Nothing
            }
        }
        Block::Record { kind, fields } => record_place(text, &toks[frame.open + 1..], kind, fields, offset),
    }
}

/// `use std::materials::…`: the words after `use` so far, if the cursor continues a `use`.
fn use_path(text: &str, toks: &[Token], frame: Option<&Frame>) -> Option<Place> {
    if frame.is_some() {
        return None;
    }
    let use_at = toks.iter().rposition(|t| t.text(text) == "use")?;
    let rest = &toks[use_at + 1..];
    // Alternating root (`std` or a string), `::`, word, `::`, …, ending in `::` or right after `use`.
    let mut words = Vec::new();
    for (i, t) in rest.iter().enumerate() {
        let expect_word = i % 2 == 0;
        let s = t.text(text);
        if expect_word && (t.kind == TokenKind::Word || t.kind == TokenKind::String) {
            words.push(s.to_string());
        } else if !expect_word && s == "::" {
        } else {
            return None;
        }
    }
    rest.len().is_multiple_of(2).then_some(Place::UsePath(words))
}

/// Whether a rotor statement starts here: right after the body's `{`, after a `}` or `;`, or on
/// a new line after a complete statement (statements are not separated otherwise).
fn statement_start(text: &str, toks: &[Token], open: usize, offset: usize) -> bool {
    let Some(prev) = toks.last() else { return true };
    if toks.len() - 1 == open || matches!(prev.text(text), "}" | ";") {
        return true;
    }
    let newline_between = text[prev.end..offset].contains('\n');
    newline_between && ends_value(text, *prev)
}

/// Whether a token can end a value (so a word after it on a new line begins something new).
fn ends_value(text: &str, t: Token) -> bool {
    matches!(t.kind, TokenKind::Word | TokenKind::Number | TokenKind::String) || matches!(t.text(text), ")" | "]" | "}")
}

/// Inside a record: at a field's name, or in a field's value.
fn record_place(text: &str, body: &[Token], kind: &str, fields: &'static [FieldSpec], offset: usize) -> Place {
    // The record's own tokens (nested brackets skipped): the last `:` names the field being
    // written unless a `,` or a new line after a finished value came after it.
    let mut depth = 0i32;
    let mut present = Vec::new();
    let mut current: Option<(&str, usize)> = None; // field name, index of its `:`
    for (i, t) in body.iter().enumerate() {
        match t.text(text) {
            "{" | "[" | "(" => depth += 1,
            "}" | "]" | ")" => depth -= 1,
            ":" if depth == 0 && i > 0 => {
                let name = body[i - 1].text(text);
                present.push(name.to_string());
                current = Some((name, i));
            }
            "," if depth == 0 => current = None,
            _ => {}
        }
    }
    let field_name = |present| Place::FieldName {
        kind: kind.to_string(),
        fields,
        present,
    };
    let Some((name, colon)) = current else {
        return field_name(present);
    };
    let value = &body[colon + 1..];
    if let Some(prev) = value.last() {
        // `k: 3.0e7 N/m` ⏎ `c` — the previous field is finished.
        if depth == 0 && text[prev.end..offset].contains('\n') && ends_value(text, *prev) {
            return field_name(present);
        }
    }
    let Some(field) = fields.iter().find(|f| f.name == name) else {
        return Place::Nothing;
    };
    let after_number = value.last().is_some_and(|t| {
        t.kind == TokenKind::Number
            || (t.kind == TokenKind::Punct && matches!(t.text(text), "*" | "/" | "^" | "("))
                && value.iter().any(|t| t.kind == TokenKind::Number)
    });
    Place::FieldValue { field, after_number }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn place_at(text: &str) -> Place {
        let offset = text.find('|').expect("a cursor mark");
        let text = text.replacen('|', "", 1);
        at(&text, offset).place
    }

    fn field_names(p: Place) -> (String, Vec<String>) {
        match p {
            Place::FieldName { kind, present, .. } => (kind, present),
            other => panic!("not a field name: {other:?}"),
        }
    }

    #[test]
    fn headers_name_their_record_kind() {
        let r = "rotor r {\n node a at 0 mm\n";
        assert_eq!(
            field_names(place_at(&format!("{r} bearing b at a {{ k: 1 N/m, | }}"))).0,
            "bearing"
        );
        assert_eq!(
            field_names(place_at(&format!("{r} bearing b at node(3) {{ | }}"))).0,
            "bearing"
        );
        assert_eq!(field_names(place_at(&format!("{r} shaft a -> b {{ d| }}"))).0, "shaft");
        assert_eq!(
            field_names(place_at(&format!("{r} shaft node(1) -> node(2) {{ | }}"))).0,
            "shaft"
        );
        assert_eq!(
            field_names(place_at(&format!("{r} amplifier amp -> er {{ | }}"))).0,
            "amplifier"
        );
        // `sensor` as a node name does not make the bearing a sensor.
        assert_eq!(
            field_names(place_at(&format!("{r} bearing b at sensor {{ | }}"))).0,
            "bearing"
        );
        assert_eq!(
            field_names(place_at(&format!("{r} controller c: pid {{ | }}"))).0,
            "pid"
        );
        assert_eq!(field_names(place_at("study s: campbell of r { |")).0, "campbell");
        assert_eq!(
            field_names(place_at("material m { E: 1 Pa, | }")),
            ("material".into(), vec!["E".into()])
        );
        assert_eq!(
            field_names(place_at("study s: simulate of r { unbalance: { | } }")).0,
            "unbalance"
        );
        // `k` is isotropic and constant; the 2×2 coefficients may be tables.
        assert_eq!(
            field_names(place_at(&format!("{r} bearing b at a {{ kyy: table {{ | }} }}"))).0,
            "table"
        );
    }

    #[test]
    fn values_statements_and_top_level() {
        let r = "rotor r {\n node a at 0 mm\n";
        match place_at(&format!("{r} shaft a -> b {{ diameter: 6 mm, material: | }}")) {
            Place::FieldValue { field, after_number } => {
                assert_eq!((field.name, after_number), ("material", false))
            }
            other => panic!("{other:?}"),
        }
        match place_at(&format!("{r} shaft a -> b {{ diameter: 6 | }}")) {
            Place::FieldValue { field, after_number } => assert_eq!((field.name, after_number), ("diameter", true)),
            other => panic!("{other:?}"),
        }
        // A new line after a finished value starts the next field.
        let (_, present) = field_names(place_at(&format!("{r} disk d at a {{ mass: 1 kg\n  | }}")));
        assert_eq!(present, ["mass"]);
        assert_eq!(
            format!("{:?}", place_at(&format!("{r}  |"))),
            format!("{:?}", Place::Statement { variant: false })
        );
        assert_eq!(
            format!("{:?}", place_at(&format!("{r} bearing b at |"))),
            format!("{:?}", Place::NodeName)
        );
        assert_eq!(
            format!("{:?}", place_at("rotor v = r with { | }")),
            format!("{:?}", Place::Statement { variant: true })
        );
        assert_eq!(
            format!("{:?}", place_at("use std::materials::steel\n|")),
            format!("{:?}", Place::TopLevel)
        );
        assert_eq!(
            format!("{:?}", place_at("use std::|")),
            format!("{:?}", Place::UsePath(vec!["std".into()]))
        );
        assert_eq!(
            format!("{:?}", place_at("study s: |")),
            format!("{:?}", Place::StudyKind)
        );
        assert_eq!(
            format!("{:?}", place_at("study s: modes of |")),
            format!("{:?}", Place::RotorName)
        );
        assert_eq!(
            format!("{:?}", place_at("rotor r { let x = steel.| }")),
            format!("{:?}", Place::Member("steel".into()))
        );
        assert_eq!(
            format!("{:?}", place_at("// material: |")),
            format!("{:?}", Place::Nothing)
        );
    }
}
