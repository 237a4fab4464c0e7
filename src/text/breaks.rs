//! Where a line of text may break, as a Japanese reader and an English one expect: Japanese
//! between phrases (BudouX, the phrase segmenter behind Chrome's `word-break: auto-phrase`,
//! with its Japanese model from the `budouy` crate), never before a character that may not
//! start a line (kinsoku: 、。）」ー, small kana and their kin) nor after one that may not end
//! it (「（); English and other spaced text after a space only.
//!
//! egui breaks Japanese between any two characters, so a word such as オイラー角 could be cut
//! in the middle; [`crate::ui::wrap`] lays rows out at these points instead.

use std::collections::HashMap;
use std::sync::{Mutex, OnceLock};

/// Characters that may not start a line (JIS X 4051's 行頭禁則, as browsers apply it):
/// closing brackets, the full stop and comma, the prolonged sound mark, small kana, the
/// middle dot, and the Latin punctuation that follows a word.
const NO_LINE_START: &str = "、。，．）〕］｝〉》」』】〙〗〟’”｠»)]}ヽヾーァィゥェォッャュョヮヵヶぁぃぅぇぉっゃゅょゎゕゖㇰㇱㇲㇳㇴㇵㇶㇷㇸㇹㇺㇻㇼㇽㇾㇿ々〻‐゠–〜～・：；？！‼⁇⁈⁉:;,.!?%％…‥°′″℃";

/// Characters that may not end a line (行末禁則): opening brackets and quotes.
const NO_LINE_END: &str = "（〔［｛〈《「『【〘〖〝‘“｟«([{";

/// Whether `c` may not start a line.
pub fn no_line_start(c: char) -> bool {
    NO_LINE_START.contains(c)
}

/// Whether `c` may not end a line.
pub fn no_line_end(c: char) -> bool {
    NO_LINE_END.contains(c)
}

/// Whether `c` is written without spaces between words: kana, kanji, full-width forms and
/// the CJK punctuation around them.
pub fn is_japanese(c: char) -> bool {
    matches!(c,
        '\u{3000}'..='\u{303F}' // CJK symbols and punctuation
        | '\u{3040}'..='\u{30FF}' // hiragana, katakana
        | '\u{31F0}'..='\u{31FF}' // katakana extensions
        | '\u{3400}'..='\u{4DBF}' // CJK extension A
        | '\u{4E00}'..='\u{9FFF}' // CJK unified ideographs
        | '\u{F900}'..='\u{FAFF}' // compatibility ideographs
        | '\u{FF00}'..='\u{FFEF}' // full-width and half-width forms
    )
}

/// The BudouX phrase boundaries of `text`, as byte offsets (a phrase ends before each), for
/// text with Japanese in it; empty for text without. Computed once per text and kept (the
/// window asks for the same strings every frame).
pub fn phrase_boundaries(text: &str) -> Vec<usize> {
    if !text.chars().any(is_japanese) {
        return Vec::new();
    }
    static PARSER: OnceLock<budouy::Parser> = OnceLock::new();
    static CACHE: OnceLock<Mutex<HashMap<String, Vec<usize>>>> = OnceLock::new();
    let cache = CACHE.get_or_init(Default::default);
    if let Some(hit) = cache.lock().ok().and_then(|c| c.get(text).cloned()) {
        return hit;
    }
    let parser = PARSER.get_or_init(budouy::model::load_default_japanese_parser);
    let offsets: Vec<usize> = text.char_indices().map(|(i, _)| i).collect();
    let out: Vec<usize> = parser
        .parse_boundaries(text)
        .into_iter()
        .filter_map(|k| offsets.get(k).copied())
        .collect();
    if let Ok(mut c) = cache.lock() {
        // The strings on show are a few hundred; a user's file names could make more.
        if c.len() > 4096 {
            c.clear();
        }
        c.insert(text.to_string(), out.clone());
    }
    out
}

/// The byte offsets where a line of `text` may break (a row ends before each), in order: after
/// a space; between phrases where Japanese meets Japanese or Latin text (BudouX); never before
/// a character that may not start a line nor after one that may not end it. Line feeds are
/// not break points here: they always end a row.
pub fn break_points(text: &str) -> Vec<usize> {
    let phrases = phrase_boundaries(text);
    let chars: Vec<(usize, char)> = text.char_indices().collect();
    let mut out = Vec::new();
    for w in chars.windows(2) {
        let ((_, before), (at, after)) = (w[0], w[1]);
        if before == '\n' || after == '\n' || after.is_whitespace() {
            continue;
        }
        let allowed = if before.is_whitespace() {
            true
        } else if is_japanese(before) || is_japanese(after) {
            phrases.binary_search(&at).is_ok()
        } else {
            false
        };
        if allowed && !no_line_start(after) && !no_line_end(before) {
            out.push(at);
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    fn pieces(text: &str) -> Vec<&str> {
        let mut out = Vec::new();
        let mut from = 0;
        for b in break_points(text) {
            out.push(&text[from..b]);
            from = b;
        }
        out.push(&text[from..]);
        out
    }

    #[test]
    fn japanese_breaks_between_phrases_and_never_inside_a_word() {
        let text = "オイラー角はジンバルロックを起こします。";
        let p = pieces(text);
        assert!(p.len() >= 2, "{p:?}");
        assert_eq!(p.concat(), text);
        // BudouX keeps オイラー角 whole and puts the particle with it.
        assert!(p[0].starts_with("オイラー角"), "{p:?}");
        for piece in &p[1..] {
            let first = piece.chars().next().unwrap();
            assert!(!no_line_start(first), "{p:?}");
        }
    }

    #[test]
    fn english_breaks_after_spaces_only() {
        assert_eq!(pieces("frame the subject"), ["frame ", "the ", "subject"]);
        assert_eq!(pieces("ZYX"), ["ZYX"]);
    }

    #[test]
    fn kinsoku_keeps_closing_marks_and_small_kana_off_the_line_start() {
        for text in ["（角速度）と「角加速度」。", "シャッフル、キャッシュ。"]
        {
            for piece in pieces(text).iter().skip(1) {
                let first = piece.chars().next().unwrap();
                assert!(!no_line_start(first), "{text}: {piece}");
            }
            for piece in pieces(text).iter().rev().skip(1) {
                let last = piece.chars().last().unwrap();
                assert!(!no_line_end(last), "{text}: {piece}");
            }
        }
    }
}
