//! Limits checked before parsing, so that no input can exhaust the stack of the parser or of the
//! passes that walk the tree.

use crate::diagnostics::{Code, Diagnostic};
use crate::source::{SourceId, Span};

/// Deepest nesting of `( [ {` a file may have; real models use three or four.
pub const MAX_NESTING: usize = 64;

/// The first bracket that opens deeper than [`MAX_NESTING`], skipping comments and strings.
pub fn check_nesting(source: SourceId, text: &str) -> Option<Diagnostic> {
    let bytes = text.as_bytes();
    let mut depth = 0usize;
    let mut i = 0;
    while i < bytes.len() {
        match bytes[i] {
            b'/' if bytes.get(i + 1) == Some(&b'/') => i = skip_until(bytes, i, b"\n"),
            b'/' if bytes.get(i + 1) == Some(&b'*') => i = skip_until(bytes, i + 2, b"*/"),
            b'"' => i = skip_until(bytes, i + 1, b"\""),
            b'(' | b'[' | b'{' => {
                depth += 1;
                if depth > MAX_NESTING {
                    return Some(
                        Diagnostic::error(Code::SyntaxTooDeep, "brackets nest too deeply")
                            .at(Span::new(source, i, i + 1), format!("nesting level {depth}"))
                            .help(format!(
                                "rotor accepts at most {MAX_NESTING} levels of `(`, `[` and `{{`; \
                                 name intermediate values with `let`"
                            )),
                    );
                }
            }
            b')' | b']' | b'}' => depth = depth.saturating_sub(1),
            _ => {}
        }
        i += 1;
    }
    None
}

/// The index of the last byte of the first `end` at or after `from` (or the end of the text).
fn skip_until(bytes: &[u8], from: usize, end: &[u8]) -> usize {
    bytes[from.min(bytes.len())..]
        .windows(end.len())
        .position(|w| w == end)
        .map_or(bytes.len(), |p| from + p + end.len() - 1)
}
