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

/// egui's fonts with Noto Sans JP after them in both families: Latin keeps egui's look, and
/// kana, kanji and full-width punctuation come from Noto.
pub fn definitions() -> egui::FontDefinitions {
    let mut defs = egui::FontDefinitions::default();
    defs.font_data.insert(
        "NotoSansJP".into(),
        Arc::new(egui::FontData::from_static(NOTO_SANS_JP)),
    );
    for family in [FontFamily::Proportional, FontFamily::Monospace] {
        defs.families
            .entry(family)
            .or_default()
            .push("NotoSansJP".into());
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
