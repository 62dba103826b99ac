//! Byte offsets ↔ editor positions. Spans are byte offsets into UTF-8 text; the language server
//! protocol counts a line's characters in UTF-16 code units (its default encoding), so `µ` is one
//! unit and an emoji two.

/// A 0-based line and a column in UTF-16 code units.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord)]
pub struct Position {
    pub line: u32,
    pub character: u32,
}

/// The start of each line of a text, for conversions both ways without rescanning it.
#[derive(Clone, Debug)]
pub struct LineIndex {
    starts: Vec<usize>,
    len: usize,
}

impl LineIndex {
    pub fn new(text: &str) -> LineIndex {
        let starts = std::iter::once(0)
            .chain(text.match_indices('\n').map(|(i, _)| i + 1))
            .collect();
        LineIndex {
            starts,
            len: text.len(),
        }
    }

    /// The position of byte `offset` (clamped to the text, and down to a character boundary).
    pub fn position(&self, text: &str, offset: usize) -> Position {
        let offset = floor_boundary(text, offset.min(self.len));
        let line = self.starts.partition_point(|&s| s <= offset) - 1;
        let character = text[self.starts[line]..offset].encode_utf16().count();
        Position {
            line: line as u32,
            character: character as u32,
        }
    }

    /// The byte offset of `pos`; a column past the line's end is its end (before the `\n`), a
    /// line past the text's end is the text's end, a column inside a surrogate pair is the
    /// character's start.
    pub fn offset(&self, text: &str, pos: Position) -> usize {
        let Some(&start) = self.starts.get(pos.line as usize) else {
            return self.len;
        };
        let end = self.starts.get(pos.line as usize + 1).map_or(self.len, |&e| e - 1);
        let mut units = 0u32;
        for (i, c) in text[start..end].char_indices() {
            units += c.len_utf16() as u32;
            if units > pos.character {
                return start + i;
            }
        }
        end
    }
}

fn floor_boundary(text: &str, mut offset: usize) -> usize {
    while !text.is_char_boundary(offset) {
        offset -= 1;
    }
    offset
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn utf16_columns_count_surrogate_pairs_twice() {
        // `µ` is 2 bytes and 1 UTF-16 unit; `𝜔` (U+1D714) is 4 bytes and 2 units.
        let text = "a µm\n𝜔 = 1\n";
        let index = LineIndex::new(text);
        assert_eq!(index.position(text, 4), Position { line: 0, character: 3 }); // before `m`
        assert_eq!(index.offset(text, Position { line: 0, character: 3 }), 4);
        let after_omega = "a µm\n𝜔".len();
        assert_eq!(index.position(text, after_omega), Position { line: 1, character: 2 });
        assert_eq!(index.offset(text, Position { line: 1, character: 2 }), after_omega);
        // Inside the pair: the character's start.
        assert_eq!(index.offset(text, Position { line: 1, character: 1 }), "a µm\n".len());
        // Past the line's end: before its `\n`; past the last line: the end.
        assert_eq!(index.offset(text, Position { line: 0, character: 99 }), 4 + 1);
        assert_eq!(index.offset(text, Position { line: 9, character: 0 }), text.len());
    }
}
