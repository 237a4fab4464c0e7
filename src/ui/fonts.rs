//! Fonts and text sizes: egui's default fonts with Noto Sans JP (a subset, compiled in, see
//! assets/ATTRIBUTION.md and tools/subset-font.sh) as the fallback for every glyph they lack,
//! and the text style of headline readouts.

use egui::{FontFamily, FontId, TextStyle};
use std::sync::Arc;

/// Noto Sans JP Regular, subset to Latin, kana, the Jōyō kanji and every character of the
/// string table (tools/subset-font.sh makes it).
pub const NOTO_SANS_JP: &[u8] = include_bytes!("../../assets/NotoSansJP-subset.ttf");

/// The text style of headline readouts: the figure a slide is about, read from the back of a
/// hall (20 pt: 32 px at the stage scale of a 1920×1080 screen).
pub fn headline() -> TextStyle {
    TextStyle::Name("headline".into())
}

/// Noto Sans Light's superscripts and subscripts (U+2070–209F, ¹ ² ³; tools/subset-font.sh):
/// the superscript minus of 9.4×10⁻⁵ and J⁻¹, which neither Ubuntu-Light nor Noto Sans JP has.
pub const NOTO_SANS_SUPERSCRIPTS: &[u8] = include_bytes!("../../assets/NotoSans-superscripts.ttf");

/// egui's last-resort fonts (icons and emoji): the text fonts come before them, so that a
/// character of the text (「？」, ※, ▶) is drawn in the text's font and weight.
const FALLBACK_FONTS: [&str; 3] = ["egui-icons", "NotoEmoji-Regular", "emoji-icon-font"];

/// egui's fonts with Noto Sans JP and the superscripts after its text fonts, before its
/// icon and emoji fonts, in both families: Latin keeps egui's look, kana, kanji and
/// full-width punctuation come from Noto Sans JP, and the superscripts Ubuntu-Light lacks
/// from Noto Sans.
pub fn definitions() -> egui::FontDefinitions {
    let mut defs = egui::FontDefinitions::default();
    defs.font_data.insert(
        "NotoSansJP".into(),
        Arc::new(egui::FontData::from_static(NOTO_SANS_JP)),
    );
    defs.font_data.insert(
        "NotoSansSuperscripts".into(),
        Arc::new(egui::FontData::from_static(NOTO_SANS_SUPERSCRIPTS)),
    );
    for family in [FontFamily::Proportional, FontFamily::Monospace] {
        let fonts = defs.families.entry(family).or_default();
        let at = fonts
            .iter()
            .position(|f| FALLBACK_FONTS.contains(&f.as_str()))
            .unwrap_or(fonts.len());
        fonts.splice(
            at..at,
            ["NotoSansJP".to_string(), "NotoSansSuperscripts".to_string()],
        );
    }
    defs
}

/// Installs the fonts and the headline text style in `ctx`.
pub fn install(ctx: &egui::Context) {
    ctx.set_fonts(definitions());
    ctx.all_styles_mut(|style| {
        style
            .text_styles
            .insert(headline(), FontId::proportional(20.0));
    });
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A user's data in Japanese renders too: every kana and the Jōyō kanji of everyday
    /// joint names.
    #[test]
    fn kana_and_common_kanji_of_joint_names_have_glyphs() {
        let mut fonts = egui::epaint::text::Fonts::new(Default::default(), definitions());
        let kana: String = ('\u{3041}'..='\u{3096}')
            .chain('\u{30A1}'..='\u{30FA}')
            .collect();
        let font = FontId::proportional(13.0);
        assert!(fonts.has_glyphs(&font, &kana));
        assert!(fonts.has_glyphs(&font, "左右腕肘手首脚膝足腰頭首胸肩指親骨盤"));
        // A character outside the subset really is reported missing (the test can fail).
        assert!(!fonts.has_glyph(&font, '\u{4E02}'));
    }
}
