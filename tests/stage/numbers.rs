//! Numbers typeset for an audience on every screen: no computer notation ("9.353e-5"), never
//! "−0" or "−0.0", a negative's minus the minus sign U+2212 (−21.17°, not the ASCII hyphen of
//! "-21.17°"), at most four significant digits after a decimal point, and the superscripts
//! they use drawn from the bundled fonts.

use super::shown;

/// What is wrong with the numbers in `text`: each number (a run of digits with at most one
/// point, after an optional minus) that is written in e-notation, is a negative zero, has
/// more than four significant digits with a fractional part, or is negative with an ASCII
/// hyphen for its minus (a hyphen after a letter or digit joins words or ranges: "Mat4-",
/// "02-01").
pub fn bad_numbers(text: &str) -> Vec<String> {
    let chars: Vec<char> = text.chars().collect();
    let mut out = Vec::new();
    let mut i = 0;
    while i < chars.len() {
        let starts = chars[i].is_ascii_digit()
            && (i == 0 || !(chars[i - 1].is_alphanumeric() || chars[i - 1] == '.'));
        if !starts {
            i += 1;
            continue;
        }
        let negative = i > 0 && (chars[i - 1] == '-' || chars[i - 1] == '−');
        let hyphen = i > 0
            && chars[i - 1] == '-'
            && (i == 1 || !(chars[i - 2].is_alphanumeric() || chars[i - 2] == '.'));
        let mut j = i;
        while j < chars.len() && (chars[j].is_ascii_digit() || chars[j] == '.') {
            j += 1;
        }
        let token: String = chars[i..j].iter().collect();
        let token = token.trim_end_matches('.');
        let scientific = j + 1 < chars.len()
            && (chars[j] == 'e' || chars[j] == 'E')
            && (chars[j + 1].is_ascii_digit()
                || (matches!(chars[j + 1], '-' | '+')
                    && chars.get(j + 2).is_some_and(char::is_ascii_digit)));
        // A version or a date ("0.10.1") is not a quantity.
        let quantity = token.matches('.').count() <= 1;
        if hyphen {
            out.push(format!("-{token} (an ASCII hyphen for its minus)"));
        }
        if scientific {
            out.push(format!("{token}e… (e-notation)"));
        } else if quantity && negative && token.chars().all(|c| c == '0' || c == '.') {
            out.push(format!("-{token} (negative zero)"));
        } else if quantity && token.contains('.') {
            let significant = token
                .chars()
                .filter(char::is_ascii_digit)
                .skip_while(|&c| c == '0')
                .count();
            if significant > 4 {
                out.push(format!("{token} ({significant} significant digits)"));
            }
        }
        i = j;
    }
    out
}

#[test]
fn bad_numbers_are_found_and_good_ones_pass() {
    assert_eq!(bad_numbers("error 9.353e-5°").len(), 1);
    assert_eq!(bad_numbers("angle −0.0°").len(), 1);
    assert_eq!(bad_numbers("t = 0.12345").len(), 1);
    assert_eq!(bad_numbers("12.345 s").len(), 1);
    assert_eq!(bad_numbers("X -21.17°").len(), 1);
    assert_eq!(bad_numbers("-100").len(), 1);
    assert_eq!(bad_numbers("B = -180°, (-0.5)").len(), 2);
    assert!(bad_numbers("9.4×10⁻⁵°, 379.2 mm, 0.05123, −2.5, 12345 frames").is_empty());
    assert!(bad_numbers("budoux 0.10.1, Mat4, 60 Hz, −0.5, 02-01, Mat4-16").is_empty());
}

#[test]
fn every_screen_shows_its_numbers_typeset() {
    let mut problems = Vec::new();
    for shown in shown() {
        for layout in &shown.layouts {
            for text in &layout.texts {
                for bad in bad_numbers(&text.text) {
                    problems.push(format!(
                        "{} at {}: {bad} in {:?}",
                        layout.demo, shown.name, text.text
                    ));
                }
            }
        }
    }
    problems.sort();
    problems.dedup();
    assert!(
        problems.is_empty(),
        "{} numbers not typeset:\n{}",
        problems.len(),
        problems.join("\n")
    );
}

#[test]
fn superscripts_and_full_width_marks_come_from_the_text_fonts() {
    let mut fonts =
        egui::epaint::text::Fonts::new(Default::default(), kaiten::ui::fonts::definitions());
    let font = egui::FontId::proportional(16.0);
    assert!(
        fonts.has_glyphs(&font, "⁻⁰¹²³⁴⁵⁶⁷⁸⁹×"),
        "a superscript has no glyph"
    );
    // The text fonts come before the icon and emoji fonts: 「？」 of 「この回転は？」 is Noto
    // Sans JP's (egui's emoji-icon-font has one too, heavier).
    let defs = kaiten::ui::fonts::definitions();
    let family = &defs.families[&egui::FontFamily::Proportional];
    let at = |name: &str| family.iter().position(|f| f == name);
    let noto = at("NotoSansJP").expect("Noto Sans JP in the family");
    for fallback in ["egui-icons", "NotoEmoji-Regular", "emoji-icon-font"] {
        if let Some(i) = at(fallback) {
            assert!(noto < i, "{family:?}");
        }
    }
}
