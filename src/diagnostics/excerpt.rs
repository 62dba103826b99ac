//! The part of a file a diagnostic shows: only the lines around its labels, so rendering costs
//! what is shown, not the file's size; long lines clipped around the labels ("…" for the rest);
//! control and bidirectional-override characters escaped (`\u{1b}`), so a file cannot drive the
//! terminal it is shown on. Offsets map both ways between the file and the excerpt.

use crate::source::SourceFile;

/// Lines longer than this (in bytes) are clipped to a window of this width around the labels.
pub const MAX_LINE: usize = 240;
/// Bytes kept before a label's start in a clipped line.
const LEAD: usize = 40;
/// A label over more lines than this is shown by its first line only.
const MAX_LABEL_LINES: usize = 20;
/// Labels whose excerpt would together pass this many lines are shown as separate excerpts.
const MAX_BLOCK_LINES: usize = 60;

/// A contiguous run of the file's lines, `first..=last`, shown together.
#[derive(Clone, Copy, Debug)]
pub struct Block {
    pub first: usize,
    pub last: usize,
    /// Where the block starts in the excerpt text.
    pub start: usize,
}

/// A stretch of the file and what stands for it in the excerpt: the same bytes, or a
/// replacement (an escape, or "…" for a clipped stretch).
#[derive(Clone, Copy, Debug)]
struct Piece {
    file: usize,
    file_len: usize,
    excerpt: usize,
    verbatim: bool,
}

#[derive(Debug)]
pub struct Excerpt {
    pub text: String,
    pub blocks: Vec<Block>,
    pieces: Vec<Piece>,
}

impl Excerpt {
    /// The excerpt of `file` for labels over the byte ranges `spans` (in the file).
    pub fn new(file: &SourceFile, spans: &[(usize, usize)]) -> Excerpt {
        let mut spans: Vec<(usize, usize)> = spans.iter().map(|&s| clip_span(file, s)).collect();
        spans.sort_unstable();
        let mut ex = Excerpt {
            text: String::new(),
            blocks: Vec::new(),
            pieces: Vec::new(),
        };
        for (first, last, labels) in blocks(file, &spans) {
            ex.push_block(file, first, last, &labels);
        }
        ex
    }

    fn push_block(&mut self, file: &SourceFile, first: usize, last: usize, labels: &[(usize, usize)]) {
        self.blocks.push(Block {
            first,
            last,
            start: self.text.len(),
        });
        // One column window for the block's long lines, placed at its first label.
        let column = labels.first().map_or(0, |&(s, _)| s - file.line_start(file.line_of(s)));
        let from = column.saturating_sub(LEAD);
        for line in first..=last {
            let (start, end) = (file.line_start(line), file.line_end(line));
            if end - start > MAX_LINE {
                self.push_clipped(file, start, end, from);
            } else {
                self.push_text(file, start, end);
            }
        }
    }

    /// A long line: "…", the window `from .. from + MAX_LINE` of its columns, "…", the newline.
    fn push_clipped(&mut self, file: &SourceFile, start: usize, end: usize, from: usize) {
        let text = &file.text;
        let body_end = if text[..end].ends_with('\n') { end - 1 } else { end };
        let a = floor(text, (start + from).min(body_end));
        let b = floor(text, (a + MAX_LINE).min(body_end));
        if a > start {
            self.push_replacement(start, a - start, "…");
        }
        self.push_text(file, a, b);
        if b < body_end {
            self.push_replacement(b, body_end - b, "…");
        }
        self.push_text(file, body_end, end);
    }

    /// `start..end` of the file, verbatim but for escaped characters.
    fn push_text(&mut self, file: &SourceFile, start: usize, end: usize) {
        let text = &file.text[start..end];
        let mut run = 0;
        for (i, c) in text.char_indices() {
            let lone_cr = c == '\r' && !text[i + 1..].starts_with('\n');
            if is_unsafe(c) || lone_cr {
                self.push_verbatim(start + run, &text[run..i]);
                self.push_replacement(start + i, c.len_utf8(), &escape(c));
                run = i + c.len_utf8();
            }
        }
        self.push_verbatim(start + run, &text[run..]);
    }

    fn push_verbatim(&mut self, file: usize, text: &str) {
        if text.is_empty() {
            return;
        }
        self.pieces.push(Piece {
            file,
            file_len: text.len(),
            excerpt: self.text.len(),
            verbatim: true,
        });
        self.text.push_str(text);
    }

    fn push_replacement(&mut self, file: usize, file_len: usize, with: &str) {
        self.pieces.push(Piece {
            file,
            file_len,
            excerpt: self.text.len(),
            verbatim: false,
        });
        self.text.push_str(with);
    }

    /// The excerpt offset of file offset `at`: exact in shown text, the start of the replacement
    /// inside a replaced stretch, the nearest shown place outside the excerpt.
    pub fn to_excerpt(&self, at: usize) -> usize {
        let i = self.pieces.partition_point(|p| p.file <= at);
        if i == 0 {
            return 0;
        }
        let p = self.pieces[i - 1];
        if at >= p.file + p.file_len {
            // Past this piece: the start of the next one (or the end of the excerpt).
            return self.pieces.get(i).map_or(self.text.len(), |n| n.excerpt);
        }
        if p.verbatim {
            p.excerpt + (at - p.file)
        } else {
            p.excerpt
        }
    }

    /// The file offset of excerpt offset `at` (the start of the stretch for a replacement).
    pub fn to_file(&self, at: usize) -> usize {
        let i = self.pieces.partition_point(|p| p.excerpt <= at);
        if i == 0 {
            return self.pieces.first().map_or(0, |p| p.file);
        }
        let p = self.pieces[i - 1];
        if p.verbatim {
            p.file + (at - p.excerpt).min(p.file_len)
        } else {
            p.file
        }
    }

    /// The block an excerpt offset lies in.
    pub fn block_at(&self, at: usize) -> Block {
        let i = self.blocks.partition_point(|b| b.start <= at).max(1);
        self.blocks[i - 1]
    }

    /// The block after `block` (to keep the renderer from joining the two).
    pub fn next_block(&self, block: Block) -> Option<Block> {
        self.blocks.iter().find(|b| b.start > block.start).copied()
    }
}

/// A span cut to its first line when it covers too many; kept within the file.
fn clip_span(file: &SourceFile, (start, end): (usize, usize)) -> (usize, usize) {
    let len = file.text.len();
    let (start, end) = (start.min(len), end.min(len).max(start.min(len)));
    let (first, last) = (file.line_of(start), file.line_of(end.saturating_sub(1).max(start)));
    if last - first >= MAX_LABEL_LINES {
        let stop = file.line_end(first);
        let stop = if file.text[..stop].ends_with('\n') {
            stop - 1
        } else {
            stop
        };
        return (start, stop.max(start));
    }
    (start, end)
}

/// A block's first and last line, and the label spans it shows.
type Lines = (usize, usize, Vec<(usize, usize)>);

/// Group sorted label spans into blocks of lines, joining two where the renderer would show them
/// in one excerpt (miette joins a label into the previous excerpt when its context line is within
/// the previous excerpt's start line plus its end line count), unless the block grows too long.
fn blocks(file: &SourceFile, spans: &[(usize, usize)]) -> Vec<Lines> {
    let last_line = file.line_count() - 1;
    let lines = |&(s, e): &(usize, usize)| {
        let first = file.line_of(s);
        let last = file.line_of(e.saturating_sub(1).max(s));
        (first.saturating_sub(1), (last + 1).min(last_line))
    };
    let mut out: Vec<Lines> = Vec::new();
    for span in spans {
        let (first, last) = lines(span);
        if let Some((bf, bl, labels)) = out.last_mut() {
            // The renderer's test: start line + (end line + 1) ≥ the next context's start line.
            let joins = *bf + (*bl + 1) >= first;
            if joins && last.max(*bl) - *bf < MAX_BLOCK_LINES {
                *bl = (*bl).max(last);
                labels.push(*span);
                continue;
            }
        }
        out.push((first, last, vec![*span]));
    }
    out
}

/// Characters never shown raw: C0 and C1 controls (but tab and newline), DEL, the line and
/// paragraph separators (U+2028, U+2029: a terminal or editor may break the line there), and the
/// invisible and bidirectional formatting characters that can make text read otherwise (soft
/// hyphen, Arabic letter mark, Mongolian vowel separator, zero-width and directional marks, word
/// joiners and invisible operators, BOM, interlinear annotations, tag characters).
pub fn is_unsafe(c: char) -> bool {
    (c.is_control() && c != '\n' && c != '\t')
        || matches!(
            c,
            '\u{00AD}'
                | '\u{061C}'
                | '\u{180E}'
                | '\u{200B}'..='\u{200F}'
                | '\u{2028}'..='\u{202E}'
                | '\u{2060}'..='\u{206F}'
                | '\u{FEFF}'
                | '\u{FFF9}'..='\u{FFFB}'
                | '\u{E0000}'..='\u{E007F}'
        )
}

/// Words (runs without white space) longer than this are clipped in messages, labels and help.
pub const MAX_WORD_CHARS: usize = 64;

/// `text` with every word longer than [`MAX_WORD_CHARS`] shortened to its first 40 and last 16
/// characters around `…`: a message repeats the names it is about, and a 70,000-character name
/// would be repeated whole in the message, the label and the help.
pub fn clip_words(text: &str) -> String {
    if text.split_whitespace().all(|w| w.chars().count() <= MAX_WORD_CHARS) {
        return text.to_string();
    }
    let mut out = String::with_capacity(text.len().min(4 * 1024));
    let mut word: Vec<char> = Vec::new();
    let flush = |word: &mut Vec<char>, out: &mut String| {
        if word.len() > MAX_WORD_CHARS {
            out.extend(&word[..40]);
            out.push('…');
            out.extend(&word[word.len() - 16..]);
        } else {
            out.extend(word.iter());
        }
        word.clear();
    };
    for c in text.chars() {
        if c.is_whitespace() {
            flush(&mut word, &mut out);
            out.push(c);
        } else {
            word.push(c);
        }
    }
    flush(&mut word, &mut out);
    out
}

fn escape(c: char) -> String {
    format!("\\u{{{:x}}}", c as u32)
}

/// `text` with every unsafe character escaped (messages, labels, file names).
pub fn sanitize(text: &str) -> String {
    if !text.chars().any(|c| is_unsafe(c) || c == '\r') {
        return text.to_string();
    }
    text.chars()
        .map(|c| {
            if is_unsafe(c) || c == '\r' {
                escape(c)
            } else {
                c.to_string()
            }
        })
        .collect()
}

fn floor(text: &str, mut at: usize) -> usize {
    while !text.is_char_boundary(at) {
        at -= 1;
    }
    at
}
