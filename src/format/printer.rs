//! Lines being built: words placed with the spacing the layout asks for, the file's comments
//! flushed in source order as the words passing them are written, and trailing comments aligned
//! at the end.

use super::comments::{blank_line_before, Comment};

/// Blanks between the longest code of a run of lines and their trailing comments.
const COMMENT_GAP: usize = 2;

#[derive(Debug, Default)]
struct Line {
    indent: usize,
    code: String,
    /// A `//` comment ending the line.
    comment: Option<String>,
    /// A comment-only line continuing the trailing comment of the line above (written at its
    /// column in the source): aligned with it.
    continues: bool,
}

impl Line {
    fn width(&self) -> usize {
        self.indent + self.code.chars().count()
    }
}

/// What comes before the next word.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Before {
    Nothing,
    Space,
    /// A new line at this indentation.
    Newline(usize),
}

pub struct Printer<'a> {
    text: &'a str,
    comments: Vec<Comment>,
    next_comment: usize,
    lines: Vec<Line>,
    current: Option<Line>,
    before: Before,
    /// An empty line is to precede the next line.
    blank: bool,
    /// Indentation of a line that a comment forces where the layout wanted none.
    continuation: usize,
    /// The source position before which an empty line carries over to the next word's line.
    blank_check: Option<usize>,
}

impl<'a> Printer<'a> {
    pub fn new(text: &'a str, comments: Vec<Comment>) -> Printer<'a> {
        Printer {
            text,
            comments,
            next_comment: 0,
            lines: Vec::new(),
            current: None,
            before: Before::Newline(0),
            blank: false,
            continuation: 0,
            blank_check: None,
        }
    }

    /// Write `word`, whose source starts at `pos`: the comments before `pos` are written first.
    pub fn word(&mut self, pos: usize, word: &str) {
        self.flush_comments(pos);
        if let Some(at) = self.blank_check.take() {
            self.blank |= blank_line_before(self.text, at);
        }
        self.put(word);
    }

    /// Write punctuation that has no position of its own (`:`, `,`, `->`).
    pub fn punct(&mut self, word: &str) {
        self.put(word);
    }

    /// A blank before the next word (unless a new line is already asked for).
    pub fn space(&mut self) {
        if self.before == Before::Nothing {
            self.before = Before::Space;
        }
    }

    /// Start the next word on a new line at `indent`.
    pub fn newline(&mut self, indent: usize) {
        self.before = Before::Newline(indent);
    }

    /// Start the next word, at `pos` in the source, on a new line at `indent`, after an empty
    /// line if the source has one right before it (after any comments before it).
    pub fn newline_keeping_blank(&mut self, indent: usize, pos: usize) {
        self.before = Before::Newline(indent);
        self.blank_check = Some(pos);
    }

    pub fn set_continuation(&mut self, indent: usize) -> usize {
        std::mem::replace(&mut self.continuation, indent)
    }

    /// The indentation of the line being written (or about to be).
    pub fn indent(&self) -> usize {
        match (self.before, &self.current) {
            (Before::Newline(i), _) => i,
            (_, Some(line)) => line.indent,
            (_, None) => 0,
        }
    }

    /// The column the next word starts at.
    pub fn column(&self) -> usize {
        match (self.before, &self.current) {
            (Before::Newline(i), _) => i,
            (Before::Space, Some(line)) => line.width() + 1,
            (_, Some(line)) => line.width(),
            (_, None) => 0,
        }
    }

    fn put(&mut self, word: &str) {
        match self.before {
            Before::Newline(indent) => self.start_line(indent),
            Before::Space => self.line().code.push(' '),
            Before::Nothing => {}
        }
        self.line().code.push_str(word);
        self.before = Before::Nothing;
    }

    fn line(&mut self) -> &mut Line {
        self.current.get_or_insert_with(Line::default)
    }

    fn end_line(&mut self) {
        if let Some(line) = self.current.take() {
            self.lines.push(line);
        }
    }

    fn start_line(&mut self, indent: usize) {
        self.end_line();
        let after_opening = self.lines.last().is_none_or(|l| {
            l.comment.is_none() && (l.code.ends_with('{') || l.code.ends_with('[') || l.code.is_empty())
        });
        if std::mem::take(&mut self.blank) && !after_opening {
            self.lines.push(Line::default());
        }
        self.current = Some(Line {
            indent,
            ..Line::default()
        });
    }

    /// Write the comments that start before `pos`.
    pub fn flush_comments(&mut self, pos: usize) {
        while let Some(c) = self.comments.get(self.next_comment).filter(|c| c.start < pos).cloned() {
            self.next_comment += 1;
            if c.own_line || self.current.is_none() {
                self.own_line_comment(&c);
            } else if c.is_line {
                self.line().comment = Some(c.text);
                if !matches!(self.before, Before::Newline(_)) {
                    self.before = Before::Newline(self.continuation);
                }
            } else {
                self.inline_comment(&c.text);
            }
        }
    }

    /// A comment on a line of its own, at the indentation the next word was to have.
    fn own_line_comment(&mut self, c: &Comment) {
        let indent = match self.before {
            Before::Newline(i) => i,
            _ => self.continuation,
        };
        if c.blank_before {
            self.blank = true;
        }
        self.start_line(indent);
        let line = self.line();
        line.code = c.text.clone();
        line.continues = c.continues;
        self.end_line();
        self.before = Before::Newline(indent);
    }

    /// A `/* … */` between two words of a line.
    fn inline_comment(&mut self, text: &str) {
        let keep = self.before;
        self.before = Before::Space;
        self.put(text);
        self.before = match keep {
            Before::Newline(i) => Before::Newline(i),
            _ => Before::Space,
        };
    }

    /// The text: every remaining comment written, trailing comments aligned, one final newline.
    pub fn finish(mut self) -> String {
        self.newline(0);
        self.flush_comments(usize::MAX);
        self.end_line();
        align_trailing_comments(&mut self.lines);
        let mut out = String::new();
        for line in &self.lines {
            let mut s = " ".repeat(line.indent);
            s.push_str(&line.code);
            if let Some(comment) = &line.comment {
                s.push_str(comment);
            }
            out.push_str(s.trim_end());
            out.push('\n');
        }
        out
    }
}

/// Runs of consecutive lines that end in a comment get their comments in one column, two blanks
/// past the longest code; a comment line continuing such a comment joins its run.
fn align_trailing_comments(lines: &mut [Line]) {
    let mut i = 0;
    while i < lines.len() {
        if lines[i].comment.is_none() {
            i += 1;
            continue;
        }
        let mut end = i + 1;
        while end < lines.len() && (lines[end].comment.is_some() || lines[end].continues) {
            end += 1;
        }
        let run = &mut lines[i..end];
        let column = run.iter().filter(|l| !l.continues).map(Line::width).max().unwrap_or(0) + COMMENT_GAP;
        for line in run {
            if line.continues {
                line.indent = column;
            } else {
                let pad = column - line.width();
                line.code.push_str(&" ".repeat(pad));
            }
        }
        i = end;
    }
}
