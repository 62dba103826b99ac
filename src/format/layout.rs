//! The canonical layout, written from the parse tree's tokens (so numbers, units and
//! parentheses stay as written): one declaration or statement per line, four blanks per level,
//! the line breaks between fields and list items kept, runs of like statements aligned.

use pest::iterators::Pair;

use super::comments::{blank_line_before, Comment};
use super::printer::Printer;
use crate::syntax::{significant_len, Rule};

/// Blanks per level of nesting.
const INDENT: usize = 4;

pub struct Layout<'a> {
    text: &'a str,
    comments: Vec<Comment>,
    p: Printer<'a>,
}

/// The statements whose heads line up in runs (a table, as the shipped models write them).
/// Elements align with elements of their own kind (`bearing left` and `bearing right`).
#[derive(Clone, Debug, PartialEq)]
enum Class {
    Node,
    Shaft,
    Element(String),
    Study,
}

/// The columns of an alignable statement: the texts padded to one width along a run.
struct Head {
    class: Class,
    columns: Vec<String>,
}

fn start(pair: &Pair<Rule>) -> usize {
    pair.as_span().start()
}

/// Just past the pair's last token.
fn end(pair: &Pair<Rule>) -> usize {
    start(pair) + significant_len(pair.as_str())
}

/// Where the pair's closing bracket is (its rule ends with one).
fn close(pair: &Pair<Rule>) -> usize {
    pair.as_span().end() - 1
}

fn children<'i>(pair: &Pair<'i, Rule>) -> Vec<Pair<'i, Rule>> {
    pair.clone().into_inner().collect()
}

/// The node reference as canonically written: `brg_l` or `node(5)`.
fn node_ref_text(pair: &Pair<Rule>) -> String {
    let inner = pair.clone().into_inner().next().expect("node reference");
    match inner.as_rule() {
        Rule::ident => inner.as_str().to_string(),
        _ => format!("node({})", inner.into_inner().nth(1).expect("number").as_str()),
    }
}

impl<'a> Layout<'a> {
    pub fn new(text: &'a str, comments: Vec<Comment>) -> Layout<'a> {
        Layout {
            text,
            p: Printer::new(text, comments.clone()),
            comments,
        }
    }

    pub fn finish(self) -> String {
        self.p.finish()
    }

    pub fn file(&mut self, file: Pair<'a, Rule>) {
        let items: Vec<Pair<'a, Rule>> = file.into_inner().filter(|p| p.as_rule() != Rule::EOI).collect();
        self.entries(&items, 0);
    }

    /// The source has a line break between `from` and `to`.
    fn breaks(&self, from: usize, to: usize) -> bool {
        self.text[from..to].contains('\n')
    }

    /// A comment starts in `from..to` (with `own_line_only`, one on a line of its own that does
    /// not continue a trailing comment).
    fn comment_between(&self, from: usize, to: usize, own_line_only: bool) -> bool {
        self.comments
            .iter()
            .any(|c| c.start >= from && c.start < to && (!own_line_only || (c.own_line && !c.continues)))
    }

    /// Declarations or statements, one per line at `indent`, heads aligned along runs.
    fn entries(&mut self, entries: &[Pair<'a, Rule>], indent: usize) {
        let heads: Vec<Option<Head>> = entries.iter().map(|e| self.head(e)).collect();
        let widths = self.run_widths(entries, &heads);
        for (entry, widths) in entries.iter().zip(&widths) {
            self.p.newline_keeping_blank(indent, start(entry));
            let saved = self.p.set_continuation(indent + INDENT);
            self.entry(entry, indent, widths);
            self.p.set_continuation(saved);
        }
    }

    /// For each entry, the widths its head columns are padded to: the widest of its run. A run
    /// is a sequence of alignable statements of one class with no empty line, comment line or
    /// doc comment between them.
    fn run_widths(&self, entries: &[Pair<Rule>], heads: &[Option<Head>]) -> Vec<Vec<usize>> {
        let mut widths = vec![Vec::new(); entries.len()];
        let mut run_start = 0;
        for i in 0..=entries.len() {
            let continues = i > 0
                && i < entries.len()
                && matches!((&heads[i - 1], &heads[i]), (Some(a), Some(b)) if a.class == b.class)
                && !has_docs(&entries[i])
                && !blank_line_before(self.text, start(&entries[i]))
                && !self.comment_between(start(&entries[i - 1]), start(&entries[i]), true);
            if continues {
                continue;
            }
            let run: Vec<&Head> = heads[run_start..i].iter().flatten().collect();
            if let Some(first) = run.first() {
                let w: Vec<usize> = (0..first.columns.len())
                    .map(|k| run.iter().map(|h| h.columns[k].chars().count()).max().unwrap_or(0))
                    .collect();
                for slot in &mut widths[run_start..i] {
                    *slot = w.clone();
                }
            }
            run_start = i;
        }
        widths
    }

    /// The head columns of a statement that can be aligned: one of the classes, no comment
    /// inside its head, its record (if any) not laid out as a block.
    fn head(&self, entry: &Pair<Rule>) -> Option<Head> {
        let parts: Vec<Pair<Rule>> = children(entry)
            .into_iter()
            .filter(|p| p.as_rule() != Rule::doc_comment)
            .collect();
        let text = |i: usize| parts[i].as_str().to_string();
        let (class, columns, head_end) = match entry.as_rule() {
            Rule::node_stmt => (Class::Node, vec![format!("node {}", text(1))], start(&parts[2])),
            Rule::shaft_stmt => (
                Class::Shaft,
                vec![format!(
                    "shaft {} -> {}",
                    node_ref_text(&parts[1]),
                    node_ref_text(&parts[2])
                )],
                start(&parts[3]),
            ),
            Rule::element_stmt => (
                Class::Element(text(0)),
                vec![
                    format!("{} {}", text(0), text(1)),
                    format!("at {}", node_ref_text(&parts[3])),
                ],
                start(&parts[4]),
            ),
            Rule::study_decl => (
                Class::Study,
                vec![format!("study {}:", text(1)), format!("{} of {}", text(2), text(4))],
                start(&parts[5]),
            ),
            _ => return None,
        };
        let record = parts.last().expect("a statement has parts");
        let block = record.as_rule() == Rule::record && self.is_block(record);
        (!block && !self.comment_between(start(&parts[0]), head_end, false)).then_some(Head { class, columns })
    }

    /// A record or list laid out as a block: its opening bracket ends its line in the source.
    fn is_block(&self, pair: &Pair<Rule>) -> bool {
        match pair.clone().into_inner().next() {
            Some(first) => self.breaks(start(pair) + 1, start(&first)),
            None => false,
        }
    }

    /// Pad the head column `k` (written `len` characters wide) to its run's width.
    fn pad(&mut self, widths: &[usize], k: usize, len: usize) {
        if let Some(w) = widths.get(k) {
            self.p.punct(&" ".repeat(w.saturating_sub(len)));
        }
    }

    fn word(&mut self, pair: &Pair<Rule>) {
        self.p.word(start(pair), pair.as_str());
    }

    /// `word` then a blank.
    fn word_space(&mut self, pair: &Pair<Rule>) {
        self.word(pair);
        self.p.space();
    }

    /// The doc comments at the front of `parts`, each on its own line at the current column;
    /// the rest of the parts.
    fn docs<'p>(&mut self, parts: &'p [Pair<'a, Rule>]) -> &'p [Pair<'a, Rule>] {
        let column = self.p.column();
        let n = parts.iter().take_while(|p| p.as_rule() == Rule::doc_comment).count();
        for doc in &parts[..n] {
            self.p.word(start(doc), doc.as_str().trim_end());
            self.p.newline(column);
        }
        &parts[n..]
    }

    fn entry(&mut self, entry: &Pair<'a, Rule>, indent: usize, widths: &[usize]) {
        let all = children(entry);
        let parts = self.docs(&all);
        match entry.as_rule() {
            Rule::use_decl => self.use_decl(parts),
            Rule::material_decl | Rule::fluid_decl => {
                self.word_space(&parts[0]);
                self.word_space(&parts[1]);
                self.record(&parts[2]);
            }
            Rule::rotor_decl => {
                self.word_space(&parts[0]);
                self.word_space(&parts[1]);
                self.body(entry, end(&parts[1]), &parts[2..], indent);
            }
            Rule::variant_decl => {
                self.word_space(&parts[0]);
                self.word_space(&parts[1]);
                self.p.punct("=");
                self.p.space();
                self.word_space(&parts[2]);
                self.word_space(&parts[3]);
                self.body(entry, end(&parts[3]), &parts[4..], indent);
            }
            Rule::study_decl => {
                self.word_space(&parts[0]);
                self.word(&parts[1]);
                self.p.punct(":");
                self.pad(widths, 0, parts[1].as_str().chars().count() + 7);
                self.p.space();
                self.word_space(&parts[2]);
                self.word_space(&parts[3]);
                self.word(&parts[4]);
                let len = parts[2].as_str().chars().count() + 4 + parts[4].as_str().chars().count();
                self.pad(widths, 1, len);
                self.p.space();
                self.record(&parts[5]);
            }
            _ => self.stmt(entry.as_rule(), parts, widths),
        }
    }

    /// `{ statements }` of a rotor or variant (opening after `after`), closing `decl`.
    fn body(&mut self, decl: &Pair<'a, Rule>, after: usize, stmts: &[Pair<'a, Rule>], indent: usize) {
        let open = after + self.text[after..].find('{').expect("a body opens");
        self.p.word(open, "{");
        self.entries(stmts, indent + INDENT);
        self.close_block(close(decl), indent, "}");
    }

    /// The comments before a block's closing bracket, inside it; then the bracket.
    fn close_block(&mut self, pos: usize, indent: usize, bracket: &str) {
        self.p.newline(indent + INDENT);
        self.p.flush_comments(pos);
        self.p.newline(indent);
        self.p.word(pos, bracket);
    }

    fn use_decl(&mut self, parts: &[Pair<'a, Rule>]) {
        self.word_space(&parts[0]);
        let root = parts[1].clone().into_inner().next().expect("use root");
        self.word(&root);
        let mut rest = parts[2..].iter();
        while let Some(p) = rest.next() {
            if p.as_rule() == Rule::kw_as {
                self.p.space();
                self.word_space(p);
                if let Some(alias) = rest.next() {
                    self.word(alias);
                }
            } else {
                self.p.punct("::");
                self.word(p);
            }
        }
    }

    /// A rotor statement (after its doc comments).
    fn stmt(&mut self, rule: Rule, parts: &[Pair<'a, Rule>], widths: &[usize]) {
        match rule {
            Rule::let_stmt => {
                self.word_space(&parts[0]);
                self.word_space(&parts[1]);
                self.p.punct("=");
                self.p.space();
                self.expr(&parts[2]);
            }
            Rule::node_stmt => {
                self.word_space(&parts[0]);
                self.word(&parts[1]);
                self.pad(widths, 0, 5 + parts[1].as_str().chars().count());
                self.p.space();
                self.word_space(&parts[2]);
                self.expr(&parts[3]);
            }
            Rule::shaft_stmt => {
                self.word_space(&parts[0]);
                self.node_ref(&parts[1]);
                self.p.space();
                self.p.punct("->");
                self.p.space();
                self.node_ref(&parts[2]);
                let len = 10 + node_ref_text(&parts[1]).chars().count() + node_ref_text(&parts[2]).chars().count();
                self.pad(widths, 0, len);
                self.p.space();
                self.record(&parts[3]);
            }
            Rule::element_stmt => {
                self.word_space(&parts[0]);
                self.word(&parts[1]);
                let len = parts[0].as_str().chars().count() + 1 + parts[1].as_str().chars().count();
                self.pad(widths, 0, len);
                self.p.space();
                self.word_space(&parts[2]);
                self.node_ref(&parts[3]);
                self.pad(widths, 1, 3 + node_ref_text(&parts[3]).chars().count());
                self.p.space();
                self.record(&parts[4]);
            }
            Rule::amplifier_stmt => {
                self.word_space(&parts[0]);
                self.word_space(&parts[1]);
                self.p.punct("->");
                self.p.space();
                self.word_space(&parts[2]);
                self.record(&parts[3]);
            }
            Rule::sensor_stmt => {
                self.word_space(&parts[0]);
                self.word_space(&parts[1]);
                self.word_space(&parts[2]);
                self.node_ref(&parts[3]);
                if let Some(record) = parts.get(4) {
                    self.p.space();
                    self.record(record);
                }
            }
            Rule::controller_stmt => {
                self.word_space(&parts[0]);
                self.word(&parts[1]);
                self.p.punct(":");
                self.p.space();
                self.word_space(&parts[2]);
                self.record(&parts[3]);
            }
            Rule::remove_stmt => {
                self.word_space(&parts[0]);
                for (i, name) in parts[1..].iter().enumerate() {
                    if i > 0 {
                        self.p.punct(",");
                        self.p.space();
                    }
                    self.word(name);
                }
            }
            other => unreachable!("statement rule {other:?}"),
        }
    }

    fn node_ref(&mut self, pair: &Pair<'a, Rule>) {
        let inner = pair.clone().into_inner().next().expect("node reference");
        match inner.as_rule() {
            Rule::ident => self.word(&inner),
            _ => self.node_number(&inner),
        }
    }

    /// `node(N)`.
    fn node_number(&mut self, call: &Pair<'a, Rule>) {
        let parts = children(call);
        self.word(&parts[0]);
        self.p.punct("(");
        self.word(&parts[1]);
        self.p.word(close(call), ")");
    }

    /// `{ … }`: as a block when `{` ends its line in the source, otherwise hanging (the fields
    /// after `{ `, continued lines aligned with the first field).
    fn record(&mut self, record: &Pair<'a, Rule>) {
        let fields = children(record);
        self.p.word(start(record), "{");
        if fields.is_empty() {
            self.p.word(close(record), "}");
        } else if self.is_block(record) {
            self.block(&fields, close(record), "}", false, Self::field);
        } else {
            self.p.space();
            self.hanging(&fields, Self::field);
            self.p.space();
            self.p.word(close(record), "}");
        }
    }

    /// `[ … ]`, laid out as a record is (commas are required between items).
    fn list(&mut self, list: &Pair<'a, Rule>) {
        let items = children(list);
        self.p.word(start(list), "[");
        if items.is_empty() {
            self.p.word(close(list), "]");
        } else if self.is_block(list) {
            self.block(&items, close(list), "]", true, Self::value);
        } else {
            self.hanging(&items, Self::value);
            self.p.word(close(list), "]");
        }
    }

    /// Elements after the opening bracket, broken where the source breaks them, continued
    /// lines at the first element's column; a comma after every element but the last.
    fn hanging(&mut self, elements: &[Pair<'a, Rule>], write: fn(&mut Self, &Pair<'a, Rule>)) {
        let column = self.p.column();
        let saved = self.p.set_continuation(column);
        for (i, element) in elements.iter().enumerate() {
            if i > 0 {
                self.p.punct(",");
                if self.breaks(end(&elements[i - 1]), start(element)) {
                    self.p.newline(column);
                } else {
                    self.p.space();
                }
            }
            write(self, element);
        }
        self.p.set_continuation(saved);
    }

    /// Elements on the lines after the opening bracket, one level in, broken where the source
    /// breaks them; commas between elements on one line (and at line ends in a list, where they
    /// are required); the closing bracket on its own line.
    fn block(
        &mut self,
        elements: &[Pair<'a, Rule>],
        close_pos: usize,
        bracket: &str,
        list: bool,
        write: fn(&mut Self, &Pair<'a, Rule>),
    ) {
        let indent = self.p.indent();
        let inner = indent + INDENT;
        let saved = self.p.set_continuation(inner + INDENT);
        for (i, element) in elements.iter().enumerate() {
            let breaks = i == 0 || self.breaks(end(&elements[i - 1]), start(element));
            if i > 0 && (list || !breaks) {
                self.p.punct(",");
            }
            if breaks {
                self.p.newline_keeping_blank(inner, start(element));
            } else {
                self.p.space();
            }
            write(self, element);
        }
        self.p.set_continuation(saved);
        self.close_block(close_pos, indent, bracket);
    }

    /// `name: value`, after the field's doc comments.
    fn field(&mut self, field: &Pair<'a, Rule>) {
        let all = children(field);
        let parts = self.docs(&all);
        self.word(&parts[0]);
        self.p.punct(":");
        self.p.space();
        self.value(&parts[1]);
    }

    fn value(&mut self, value: &Pair<'a, Rule>) {
        let parts = children(value);
        let first = &parts[0];
        match first.as_rule() {
            Rule::list => self.list(first),
            Rule::record => self.record(first),
            Rule::table => {
                let table = children(first);
                self.word_space(&table[0]);
                self.record(&table[1]);
            }
            _ => {
                self.expr(first);
                if let Some(tail) = parts.get(1) {
                    for part in children(tail) {
                        self.p.space();
                        if part.as_rule() == Rule::expr {
                            self.expr(&part);
                        } else {
                            self.word(&part);
                        }
                    }
                }
            }
        }
    }

    /// Blanks around `+ - * /`, none around `^` or after a unary minus.
    fn expr(&mut self, expr: &Pair<'a, Rule>) {
        for part in children(expr) {
            // An operator's pair may hold the blanks after it (`sub` is `"-" ~ !">"`).
            match part.as_rule() {
                Rule::add | Rule::sub | Rule::mul | Rule::div => {
                    self.p.space();
                    self.p.word(start(&part), operator(part.as_rule()));
                    self.p.space();
                }
                Rule::neg | Rule::pow => self.p.word(start(&part), operator(part.as_rule())),
                _ => self.primary(&part),
            }
        }
    }

    fn primary(&mut self, primary: &Pair<'a, Rule>) {
        match primary.as_rule() {
            Rule::quantity => {
                let parts = children(primary);
                self.word(&parts[0]);
                if let Some(unit) = parts.get(1) {
                    self.p.space();
                    self.unit(unit);
                }
            }
            Rule::path => {
                for (i, part) in children(primary).iter().enumerate() {
                    if i > 0 {
                        self.p.punct(".");
                    }
                    self.word(part);
                }
            }
            Rule::node_ref_call => self.node_number(primary),
            Rule::paren => {
                self.p.word(start(primary), "(");
                self.expr(&children(primary)[0]);
                self.p.word(close(primary), ")");
            }
            _ => self.word(primary),
        }
    }

    /// A unit without blanks: `N*s/m`, `kg/m^3`, `(m/V)^2`.
    fn unit(&mut self, unit: &Pair<'a, Rule>) {
        for part in children(unit) {
            match part.as_rule() {
                Rule::unit_op => self.word(&part),
                _ => self.unit_factor(&part),
            }
        }
    }

    fn unit_factor(&mut self, factor: &Pair<'a, Rule>) {
        let parts = children(factor);
        let atom = children(&parts[0]).remove(0);
        if atom.as_rule() == Rule::unit_name {
            self.word(&atom);
        } else {
            self.p.word(start(&parts[0]), "(");
            self.unit(&atom);
            self.p.word(close(&parts[0]), ")");
        }
        if let Some(power) = parts.get(1) {
            self.p.punct("^");
            self.word(power);
        }
    }
}

fn operator(rule: Rule) -> &'static str {
    match rule {
        Rule::add => "+",
        Rule::mul => "*",
        Rule::div => "/",
        Rule::pow => "^",
        _ => "-",
    }
}

fn has_docs(entry: &Pair<Rule>) -> bool {
    entry
        .clone()
        .into_inner()
        .next()
        .is_some_and(|p| p.as_rule() == Rule::doc_comment)
}
