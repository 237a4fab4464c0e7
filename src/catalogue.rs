//! Every string table, by area: each entry's of the talk (from the registry) and the library's
//! own (the shell, the widgets and readouts, the readers' and algorithms' errors). It sits at
//! the top of the library so that the string machinery below (`text`) knows no table; the
//! tests walk it (a glyph for every character, the same placeholders in both languages).

use crate::text::Tr;

/// One area's strings, by field name.
pub type Table = Vec<(&'static str, Tr)>;

/// Every table once, by area: the registry's entries in talk order (by id; screens share one
/// table, listed once), then the library's.
pub fn all() -> Vec<(&'static str, Table)> {
    let mut tables: Vec<(&'static str, Table)> = Vec::new();
    for entry in crate::demos::REGISTRY.iter() {
        let strings = (entry.strings)();
        if !tables.iter().any(|(_, t)| *t == strings) {
            tables.push((entry.id, strings));
        }
    }
    tables.extend([
        ("shell", crate::shell::TEXT.entries()),
        ("presenter", crate::shell::presenter::TEXT.entries()),
        ("lineup", crate::demos::lineup::TEXT.entries()),
        ("talk", crate::demos::talk::TEXT.entries()),
        ("readouts", crate::readout::TEXT.entries()),
        ("widgets", crate::ui::widgets::TEXT.entries()),
        ("mocap", crate::mocap::text::TEXT.entries()),
        ("mesh", crate::mesh::TEXT.entries()),
        (
            "compression-errors",
            crate::anim::compression::TEXT.entries(),
        ),
        ("blend-weights", crate::anim::blend_weights::TEXT.entries()),
        (
            "blend-space-errors",
            crate::anim::blend_space::TEXT.entries(),
        ),
        ("ik-errors", crate::anim::ik::TEXT.entries()),
        ("skin-errors", crate::anim::skin::TEXT.entries()),
        ("mass-errors", crate::physics::mass::TEXT.entries()),
        ("average-errors", crate::rotation::average::TEXT.entries()),
    ]);
    tables
}

#[cfg(test)]
mod tests {
    use super::*;
    use egui::{FontFamily, FontId};

    /// Every string of every table: not empty, and the same placeholders in both languages
    /// (a Japanese sentence that drops `{t}` would show a figure in English only).
    #[test]
    fn every_entry_has_both_languages_with_the_same_placeholders() {
        let mut count = 0;
        for (area, entries) in all() {
            for (name, tr) in entries {
                assert!(!tr.en.trim().is_empty(), "{area}.{name}: empty English");
                assert!(!tr.ja.trim().is_empty(), "{area}.{name}: empty Japanese");
                assert_eq!(
                    Tr::placeholders(tr.en),
                    Tr::placeholders(tr.ja),
                    "{area}.{name}: placeholders differ between {:?} and {:?}",
                    tr.en,
                    tr.ja
                );
                count += 1;
            }
        }
        assert!(count > 20, "only {count} strings in the table");
    }

    /// Every demo of the registry brings its own table, with its title in it.
    #[test]
    fn every_entry_of_the_talk_brings_its_table() {
        for entry in crate::demos::REGISTRY.iter() {
            let strings = (entry.strings)();
            assert!(
                strings.iter().any(|(_, tr)| *tr == entry.title),
                "{}: its title is not in its table",
                entry.id
            );
        }
    }

    /// Every character of every string in both languages has a glyph: no tofu boxes.
    #[test]
    fn every_string_of_the_table_has_glyphs_in_the_bundled_fonts() {
        let mut fonts =
            egui::epaint::text::Fonts::new(Default::default(), crate::ui::fonts::definitions());
        let mut missing = std::collections::BTreeMap::<char, String>::new();
        for (area, entries) in all() {
            for (name, tr) in entries {
                for text in [tr.en, tr.ja] {
                    for c in text.chars().filter(|c| !c.is_whitespace()) {
                        for family in [FontFamily::Proportional, FontFamily::Monospace] {
                            if !fonts.has_glyph(&FontId::new(13.0, family), c) {
                                missing.entry(c).or_insert_with(|| format!("{area}.{name}"));
                            }
                        }
                    }
                }
            }
        }
        assert!(
            missing.is_empty(),
            "no glyph for (run tools/subset-font.sh): {missing:?}"
        );
    }
}
