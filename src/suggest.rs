//! "Did you mean …?": the nearest candidate by edit distance, shared by every diagnostic that
//! suggests a name, a field, a unit or a keyword.

/// Words longer than this get no suggestion: nobody slips on a name this long by one letter, and
/// the distance costs the product of the lengths.
const MAX_WORD: usize = 64;
/// At most this many candidates are compared, so that a file of many unknown names among many
/// declared ones (each unknown compared with each name) stays linear in the file.
const MAX_CANDIDATES: usize = 1000;

/// The candidate closest to `word`, if it is close enough to be a plausible slip: at most one edit
/// for short words, two for words of five letters or more; failing that, the first candidate that
/// `word` (three letters or more) begins (`ai_switch` → `ai_switching`). Ties go to the first.
/// Only the first [`MAX_CANDIDATES`] candidates are looked at, and only for words of at most
/// [`MAX_WORD`] characters.
pub fn did_you_mean<'a>(word: &str, candidates: impl IntoIterator<Item = &'a str>) -> Option<&'a str> {
    let length = word.chars().count();
    if length > MAX_WORD {
        return None;
    }
    let limit = if length >= 5 { 2 } else { 1 };
    let word_lower = word.to_lowercase();
    let mut best: Option<(usize, &str)> = None;
    let mut prefixed: Option<&str> = None;
    for c in candidates.into_iter().take(MAX_CANDIDATES) {
        // A candidate far longer than any word suggested for is neither near nor worth lowercasing.
        if c == word || c.len() > 4 * MAX_WORD {
            continue;
        }
        let c_lower = c.to_lowercase();
        if prefixed.is_none() && length >= 3 && c_lower.starts_with(&word_lower) {
            prefixed = Some(c);
        }
        if c.chars().count().abs_diff(length) > limit {
            continue;
        }
        let d = distance(&word_lower, &c_lower);
        if d <= limit && best.is_none_or(|(bd, _)| d < bd) {
            best = Some((d, c));
        }
    }
    best.map(|(_, c)| c).or(prefixed)
}

/// Optimal-string-alignment distance: insertions, deletions, substitutions and swaps of two
/// neighbouring characters (`rmp` → `rpm`) each cost one. Three rows of the table are kept (a
/// swap looks two rows back), so memory is linear in the length.
pub fn distance(a: &str, b: &str) -> usize {
    let a: Vec<char> = a.chars().collect();
    let b: Vec<char> = b.chars().collect();
    if a.len().abs_diff(b.len()) > 3 {
        return a.len().abs_diff(b.len());
    }
    let mut two_back = vec![0usize; b.len() + 1];
    let mut previous: Vec<usize> = (0..=b.len()).collect();
    let mut row = vec![0usize; b.len() + 1];
    for i in 1..=a.len() {
        row[0] = i;
        for j in 1..=b.len() {
            let cost = usize::from(a[i - 1] != b[j - 1]);
            let mut v = (previous[j] + 1).min(row[j - 1] + 1).min(previous[j - 1] + cost);
            if i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1] {
                v = v.min(two_back[j - 2] + 1);
            }
            row[j] = v;
        }
        std::mem::swap(&mut two_back, &mut previous);
        std::mem::swap(&mut previous, &mut row);
    }
    previous[b.len()]
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Hand-counted edit distances (a neighbour swap is one edit).
    #[test]
    fn distance_counts_a_swap_as_one_edit() {
        assert_eq!(distance("rmp", "rpm"), 1);
        assert_eq!(distance("", "abc"), 3);
        assert_eq!(distance("kitten", "sitting"), 3);
        assert_eq!(distance("ca", "abc"), 3);
        assert_eq!(distance("abcdef", "badcfe"), 3);
    }

    #[test]
    fn suggestions_by_distance_then_prefix() {
        let kinds = ["ai_switching", "proportional", "pid"];
        assert_eq!(did_you_mean("proportinal", kinds), Some("proportional"));
        assert_eq!(did_you_mean("ai_switch", kinds), Some("ai_switching"));
        assert_eq!(did_you_mean("xyz", kinds), None);
    }
}
