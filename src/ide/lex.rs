//! A forgiving tokeniser for editor features on text that may not parse (the line being typed):
//! words, numbers, strings and punctuation with their byte ranges; comments and blanks skipped.
//! It never fails: an unterminated string or comment runs to the end of its line or the text.

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum TokenKind {
    Word,
    Number,
    String,
    /// One punctuation character, or `->` or `::`.
    Punct,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Token {
    pub kind: TokenKind,
    pub start: usize,
    pub end: usize,
}

impl Token {
    pub fn text(self, source: &str) -> &str {
        &source[self.start..self.end]
    }
}

fn is_word_start(c: char) -> bool {
    c.is_ascii_alphabetic() || c == '_' || matches!(c, 'µ' | 'μ' | 'Ω')
}

fn is_word_char(c: char) -> bool {
    c.is_ascii_alphanumeric() || c == '_'
}

/// The tokens of `text`, in order.
pub fn tokens(text: &str) -> Vec<Token> {
    let bytes = text.as_bytes();
    let mut out = Vec::new();
    let mut i = 0;
    while let Some(c) = text[i..].chars().next() {
        let start = i;
        if c.is_whitespace() {
            i += c.len_utf8();
            continue;
        }
        if text[i..].starts_with("//") {
            i = text[i..].find('\n').map_or(text.len(), |n| i + n);
            continue;
        }
        if text[i..].starts_with("/*") {
            i = text[i + 2..].find("*/").map_or(text.len(), |n| i + 2 + n + 2);
            continue;
        }
        let kind = if is_word_start(c) {
            i += c.len_utf8();
            while let Some(d) = text[i..].chars().next().filter(|&d| is_word_char(d)) {
                i += d.len_utf8();
            }
            TokenKind::Word
        } else if c.is_ascii_digit() {
            i = number_end(bytes, i);
            TokenKind::Number
        } else if c == '"' {
            let rest = &text[i + 1..];
            i = match rest.find(['"', '\n']) {
                Some(n) if rest.as_bytes()[n] == b'"' => i + 1 + n + 1,
                Some(n) => i + 1 + n,
                None => text.len(),
            };
            TokenKind::String
        } else {
            let two = text[i..].starts_with("->") || text[i..].starts_with("::");
            i += if two { 2 } else { c.len_utf8() };
            TokenKind::Punct
        };
        out.push(Token { kind, start, end: i });
    }
    out
}

/// The end of a number starting at `i`: digits, a fraction, an exponent (as the grammar's).
fn number_end(bytes: &[u8], mut i: usize) -> usize {
    let digits = |mut i: usize| {
        while bytes.get(i).is_some_and(u8::is_ascii_digit) {
            i += 1;
        }
        i
    };
    i = digits(i);
    if bytes.get(i) == Some(&b'.') && bytes.get(i + 1).is_some_and(u8::is_ascii_digit) {
        i = digits(i + 1);
    }
    if matches!(bytes.get(i), Some(b'e' | b'E')) {
        let sign = usize::from(matches!(bytes.get(i + 1), Some(b'+' | b'-')));
        if bytes.get(i + 1 + sign).is_some_and(u8::is_ascii_digit) {
            i = digits(i + 1 + sign);
        }
    }
    i
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn comments_are_skipped_and_units_are_words() {
        let text = "k: 3.0e7 N/m, // stiffness\n /* x */ at -> \"a.rotor\" µm";
        let got: Vec<(&str, TokenKind)> = tokens(text).iter().map(|t| (t.text(text), t.kind)).collect();
        use TokenKind::*;
        assert_eq!(
            got,
            [
                ("k", Word),
                (":", Punct),
                ("3.0e7", Number),
                ("N", Word),
                ("/", Punct),
                ("m", Word),
                (",", Punct),
                ("at", Word),
                ("->", Punct),
                ("\"a.rotor\"", String),
                ("µm", Word),
            ]
        );
    }
}
