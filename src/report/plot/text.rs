//! Text as laid out: estimated advance widths (DejaVu Sans metrics), shrinking to fit, cleaning.

/// Approximate advance width of `text` at `size` pixels (DejaVu Sans metrics, in em).
pub fn text_width(text: &str, size: f64) -> f64 {
    text.chars().map(char_em).sum::<f64>() * size
}

fn char_em(c: char) -> f64 {
    match c {
        'i' | 'j' | 'l' | '\'' | '|' => 0.28,
        ' ' | '.' | ',' | ':' | ';' | '!' | '·' | 'I' | 'J' => 0.32,
        'f' | 't' | '/' | '\\' | '-' | '(' | ')' | '[' | ']' | '{' | '}' => 0.39,
        'r' => 0.41,
        '°' | '"' | '*' => 0.5,
        's' | 'z' | 'c' | 'k' => 0.56,
        'v' | 'x' | 'y' | 'L' | 'F' | 'T' | 'Y' => 0.6,
        'a' | 'b' | 'd' | 'e' | 'g' | 'h' | 'n' | 'o' | 'p' | 'q' | 'u' | 'µ' | 'E' | 'P' | 'S' => 0.63,
        '0'..='9' | '+' | '=' | '<' | '>' | '~' | '^' | '_' | '$' | '#' | '×' | '±' => 0.64,
        'K' | 'A' | 'B' | 'R' | 'V' | 'X' | 'Z' | 'C' => 0.69,
        'w' | 'D' | 'H' | 'N' | 'U' => 0.77,
        'G' | 'O' | 'Q' | '&' => 0.79,
        'm' | 'M' | '%' | '@' => 0.9,
        'W' => 0.99,
        c if c.is_ascii() => 0.64,
        c if (c as u32) >= 0x2E80 => 1.0,
        _ => 0.7,
    }
}

/// The size (≤ `size`) at which `text` fits in `room` pixels; `factor` widens the estimate
/// (bold).
pub fn fit(text: &str, size: f64, room: f64, factor: f64) -> f64 {
    let w = text_width(text, size) * factor;
    if w <= room || w <= 0.0 {
        return size;
    }
    ((size * room / w * 2.0).floor() / 2.0).clamp(size.min(6.0), size)
}

/// Text as drawn: control characters (line breaks included) become spaces.
pub fn clean(text: &str) -> String {
    text.chars()
        .map(|c| if c.is_control() { ' ' } else { c })
        .collect::<String>()
        .trim()
        .to_string()
}
