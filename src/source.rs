//! Source files and byte spans: one `SourceMap` holds every file of a compile (the root file, its
//! imports and the embedded stdlib), so a diagnostic can point into any of them.

use serde::Serialize;

/// Index of a file in the [`SourceMap`].
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize)]
pub struct SourceId(pub u32);

/// A byte range `start..end` in one source file.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize)]
pub struct Span {
    pub source: SourceId,
    pub start: u32,
    pub end: u32,
}

impl Span {
    pub fn new(source: SourceId, start: usize, end: usize) -> Span {
        Span {
            source,
            start: start as u32,
            end: end as u32,
        }
    }

    /// The smallest span covering both (which must be in the same file).
    pub fn to(self, other: Span) -> Span {
        Span {
            source: self.source,
            start: self.start.min(other.start),
            end: self.end.max(other.end),
        }
    }

    pub fn len(self) -> usize {
        (self.end - self.start) as usize
    }

    pub fn is_empty(self) -> bool {
        self.end == self.start
    }
}

/// Where a file came from: a path on disk, or the stdlib embedded in the binary.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Origin {
    Path(std::path::PathBuf),
    Stdlib(&'static str),
    /// The value of a command-line flag (`--speed`), shown by the flag's name, never as an
    /// excerpt.
    Flag(String),
}

#[derive(Debug)]
pub struct SourceFile {
    /// The name shown in diagnostics: the path as given, or `<std>/materials.rotor`.
    pub name: String,
    pub origin: Origin,
    pub text: String,
    /// Byte offset of the start of each line (after each `\n`), so a diagnostic finds its lines
    /// without scanning the file: rendering N diagnostics stays linear in N.
    line_starts: Vec<u32>,
}

impl SourceFile {
    /// 0-based line of a byte offset (an offset just after a `\n` is on the next line).
    pub fn line_of(&self, offset: usize) -> usize {
        self.line_starts.partition_point(|&s| s as usize <= offset) - 1
    }

    /// Byte offset where 0-based `line` starts (the text's length past the last line).
    pub fn line_start(&self, line: usize) -> usize {
        self.line_starts.get(line).map_or(self.text.len(), |&s| s as usize)
    }

    /// Byte offset just past the `\n` ending `line` (or the end of the text).
    pub fn line_end(&self, line: usize) -> usize {
        self.line_start(line + 1)
    }

    /// Number of lines (a final line without `\n` counts).
    pub fn line_count(&self) -> usize {
        self.line_starts.len()
    }
}

/// Every file of one compile, in the order they were loaded.
#[derive(Debug, Default)]
pub struct SourceMap {
    files: Vec<SourceFile>,
}

impl SourceMap {
    pub fn new() -> SourceMap {
        SourceMap::default()
    }

    pub fn add(&mut self, name: String, origin: Origin, text: String) -> SourceId {
        let line_starts = std::iter::once(0)
            .chain(text.match_indices('\n').map(|(i, _)| i as u32 + 1))
            .collect();
        self.files.push(SourceFile {
            name,
            origin,
            text,
            line_starts,
        });
        SourceId(self.files.len() as u32 - 1)
    }

    pub fn get(&self, id: SourceId) -> &SourceFile {
        &self.files[id.0 as usize]
    }

    pub fn find(&self, origin: &Origin) -> Option<SourceId> {
        self.files
            .iter()
            .position(|f| &f.origin == origin)
            .map(|i| SourceId(i as u32))
    }

    /// The text a span covers.
    pub fn slice(&self, span: Span) -> &str {
        let text = &self.get(span.source).text;
        text.get(span.start as usize..span.end as usize).unwrap_or("")
    }

    /// 1-based line and column (in characters) of a byte offset.
    pub fn line_col(&self, source: SourceId, offset: u32) -> (usize, usize) {
        let text = &self.get(source).text;
        let offset = (offset as usize).min(text.len());
        let before = &text[..floor_char_boundary(text, offset)];
        let line = before.matches('\n').count() + 1;
        let col = before.rsplit('\n').next().map_or(0, |l| l.chars().count()) + 1;
        (line, col)
    }

    pub fn len(&self) -> usize {
        self.files.len()
    }

    pub fn is_empty(&self) -> bool {
        self.files.is_empty()
    }
}

fn floor_char_boundary(text: &str, mut offset: usize) -> usize {
    while !text.is_char_boundary(offset) {
        offset -= 1;
    }
    offset
}
