//! A figure's title as a reader wants it: the study's doc comment (its first sentence, cut at a
//! clause if long), else what the study is, of which rotor, and its name.

use crate::model::{Study, StudyKind};

/// Longest title kept whole (titles wrap onto up to three lines); a longer first sentence is cut
/// at its last clause before this.
const LONGEST: usize = 80;

/// The title of `study`'s figure.
pub fn figure_title(study: &Study) -> String {
    let doc = first_sentence(&study.doc);
    if !doc.is_empty() {
        return doc;
    }
    format!("{} of {} (study {})", kind_words(study.kind()), study.rotor, study.name)
}

/// What a kind's figure shows, capitalised.
pub fn kind_words(kind: StudyKind) -> &'static str {
    match kind {
        StudyKind::Modes => "Mode shapes",
        StudyKind::Campbell => "Campbell diagram",
        StudyKind::Frf => "Frequency response",
        StudyKind::Unbalance => "Unbalance response",
        StudyKind::Impulse => "Impulse response",
        StudyKind::Simulate => "Time simulation",
        StudyKind::Convergence => "Mesh convergence",
    }
}

/// The text up to its first full stop followed by a capital (so `Fig. 8` and `2.4 krev/min`
/// stay whole), without the stop; cut at the last `, ` or `; ` before a word if still longer
/// than [`LONGEST`] characters.
fn first_sentence(doc: &str) -> String {
    let words: Vec<&str> = doc.split_whitespace().collect();
    let text = words.join(" ");
    let chars: Vec<char> = text.chars().collect();
    let mut end = chars.len();
    for i in 0..chars.len() {
        if chars[i] == '.'
            && (i + 1 == chars.len() || (chars[i + 1] == ' ' && chars.get(i + 2).is_some_and(|c| c.is_uppercase())))
        {
            end = i;
            break;
        }
    }
    let sentence: String = chars[..end].iter().collect();
    if sentence.chars().count() <= LONGEST {
        return sentence;
    }
    let chars: Vec<char> = sentence.chars().collect();
    let cut = (1..LONGEST.min(chars.len() - 1)).rev().find(|&i| {
        matches!(chars[i], ',' | ';') && chars[i + 1] == ' ' && chars.get(i + 2).is_some_and(|c| c.is_alphabetic())
    });
    match cut {
        Some(i) => chars[..i].iter().collect(),
        None => sentence,
    }
}

#[cfg(test)]
mod tests {
    use super::first_sentence;

    /// Goal: the titles of the shipped models read as the paper's captions (models/test_rig.rotor's
    /// doc comments): abbreviations and decimals do not end a sentence, a long one is cut at a clause.
    #[test]
    fn titles_from_doc_comments() {
        assert_eq!(
            first_sentence("Fig. 8: Campbell diagram with the 1x line."),
            "Fig. 8: Campbell diagram with the 1x line"
        );
        assert_eq!(
            first_sentence("Table 1 and Fig. 9: the lowest modes at rest, V_ER = 0."),
            "Table 1 and Fig. 9: the lowest modes at rest, V_ER = 0"
        );
        assert_eq!(
            first_sentence(
                "Figs. 17–19: AI control at 2.4, 4.5 and 7.5 krev/min, switched on at 2 s as in the paper \
                 (section 5.5), so the first t_d after it is the uncontrolled response. The run starts."
            ),
            "Figs. 17–19: AI control at 2.4, 4.5 and 7.5 krev/min"
        );
        assert_eq!(first_sentence(""), "");
    }
}
