//! The plain comments of a file. The grammar skips `//` and `/* */` comments silently, so they are
//! found in the gaps between the parse tree's leaf tokens: a gap holds only blanks, punctuation
//! (`{`, `,`, `:`, …) and comments, and `/` there can only start a comment.

use pest::iterators::Pair;

use crate::syntax::{significant_len, Rule};

/// One comment as written, with where it sits relative to the tokens around it.
#[derive(Clone, Debug)]
pub struct Comment {
    /// Byte offset of its first character.
    pub start: usize,
    /// The text, `//` or `/*` included, without trailing blanks.
    pub text: String,
    /// A `//` comment (it ends its line); otherwise `/* … */`.
    pub is_line: bool,
    /// Nothing but blanks precedes it on its line.
    pub own_line: bool,
    /// An empty line separates it from what precedes it.
    pub blank_before: bool,
    /// Its column in characters.
    pub column: usize,
    /// A `//` line of its own continuing the trailing comment on the line above (or a line
    /// continuing one), at the same column: it stays in that comment's column.
    pub continues: bool,
    end: usize,
}

/// Every plain comment of `text`, in order, given the file's parse tree.
pub fn collect(text: &str, file: &Pair<Rule>) -> Vec<Comment> {
    let mut comments = Vec::new();
    let mut gap_start = 0;
    for leaf in file.clone().into_inner().flatten() {
        if leaf.clone().into_inner().next().is_some() {
            continue;
        }
        // A leaf's span may end in blanks or comments (`sub` is `"-" ~ !">"`): they are gap. A doc
        // comment is one token (and would read as ending at its first `/`).
        let span = leaf.as_span();
        scan_gap(text, gap_start, span.start(), &mut comments);
        gap_start = match leaf.as_rule() {
            Rule::doc_comment => span.end(),
            _ => span.start() + significant_len(leaf.as_str()),
        };
    }
    scan_gap(text, gap_start, text.len(), &mut comments);
    for i in 1..comments.len() {
        let (above, c) = (&comments[i - 1], &comments[i]);
        let continues = c.is_line
            && c.own_line
            && above.is_line
            && (!above.own_line || above.continues)
            && above.column == c.column
            && text[above.end..c.start].matches('\n').count() == 1;
        comments[i].continues = continues;
    }
    comments
}

/// The comments in `text[from..to]`, a stretch between two tokens.
fn scan_gap(text: &str, from: usize, to: usize, out: &mut Vec<Comment>) {
    let bytes = text.as_bytes();
    let mut i = from;
    while i < to {
        if bytes[i] == b'/' && bytes.get(i + 1) == Some(&b'/') {
            let end = text[i..to].find('\n').map_or(to, |p| i + p);
            out.push(comment(text, i, end, true));
            i = end;
        } else if bytes[i] == b'/' && bytes.get(i + 1) == Some(&b'*') {
            let end = text[i + 2..to].find("*/").map_or(to, |p| i + 2 + p + 2);
            out.push(comment(text, i, end, false));
            i = end;
        } else {
            i += 1;
        }
    }
}

fn comment(text: &str, start: usize, end: usize, is_line: bool) -> Comment {
    let line_start = text[..start].rfind('\n').map_or(0, |p| p + 1);
    let before = &text[line_start..start];
    Comment {
        start,
        text: text[start..end].trim_end().to_string(),
        is_line,
        own_line: before.trim_start_matches('\u{FEFF}').trim().is_empty(),
        blank_before: blank_line_before(text, start),
        column: before.chars().count(),
        continues: false,
        end,
    }
}

/// Whether an empty line lies between `pos` and the last non-blank character before it.
pub fn blank_line_before(text: &str, pos: usize) -> bool {
    let blanks = text[..pos]
        .bytes()
        .rev()
        .take_while(|b| matches!(b, b' ' | b'\t' | b'\r' | b'\n'))
        .filter(|&b| b == b'\n')
        .count();
    blanks >= 2 && pos > blanks_len(text, pos)
}

/// Length of the run of blanks ending at `pos`.
fn blanks_len(text: &str, pos: usize) -> usize {
    text[..pos]
        .bytes()
        .rev()
        .take_while(|b| matches!(b, b' ' | b'\t' | b'\r' | b'\n'))
        .count()
}
