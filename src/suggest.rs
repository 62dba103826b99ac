//! "Did you mean …?": the nearest candidate by edit distance, shared by every diagnostic that
//! suggests a name, a field, a unit or a keyword.

/// The candidate closest to `word`, if it is close enough to be a plausible slip: at most one edit
/// for short words, two for words of five letters or more; failing that, the first candidate that
/// `word` (three letters or more) begins (`ai_switch` → `ai_switching`). Ties go to the first.
pub fn did_you_mean<'a>(word: &str, candidates: impl IntoIterator<Item = &'a str>) -> Option<&'a str> {
    let limit = if word.chars().count() >= 5 { 2 } else { 1 };
    let word_lower = word.to_lowercase();
    let mut best: Option<(usize, &str)> = None;
    let mut prefixed: Option<&str> = None;
    for c in candidates {
        if c == word {
            continue;
        }
        let c_lower = c.to_lowercase();
        let d = distance(&word_lower, &c_lower);
        if d <= limit && best.is_none_or(|(bd, _)| d < bd) {
            best = Some((d, c));
        }
        if prefixed.is_none() && word.chars().count() >= 3 && c_lower.starts_with(&word_lower) {
            prefixed = Some(c);
        }
    }
    best.map(|(_, c)| c).or(prefixed)
}

/// Optimal-string-alignment distance: insertions, deletions, substitutions and swaps of two
/// neighbouring characters (`rmp` → `rpm`) each cost one.
pub fn distance(a: &str, b: &str) -> usize {
    let a: Vec<char> = a.chars().collect();
    let b: Vec<char> = b.chars().collect();
    if a.len().abs_diff(b.len()) > 3 {
        return a.len().abs_diff(b.len());
    }
    let mut d = vec![vec![0usize; b.len() + 1]; a.len() + 1];
    for (i, row) in d.iter_mut().enumerate() {
        row[0] = i;
    }
    for (j, cell) in d[0].iter_mut().enumerate() {
        *cell = j;
    }
    for i in 1..=a.len() {
        for j in 1..=b.len() {
            let cost = usize::from(a[i - 1] != b[j - 1]);
            let mut v = (d[i - 1][j] + 1).min(d[i][j - 1] + 1).min(d[i - 1][j - 1] + cost);
            if i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1] {
                v = v.min(d[i - 2][j - 2] + 1);
            }
            d[i][j] = v;
        }
    }
    d[a.len()][b.len()]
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
    }

    #[test]
    fn suggestions_by_distance_then_prefix() {
        let kinds = ["ai_switching", "proportional", "pid"];
        assert_eq!(did_you_mean("proportinal", kinds), Some("proportional"));
        assert_eq!(did_you_mean("ai_switch", kinds), Some("ai_switching"));
        assert_eq!(did_you_mean("xyz", kinds), None);
    }
}
