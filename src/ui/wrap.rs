//! The one way text wraps in kaiten's widgets: rows laid out at the break points of
//! [`crate::text::breaks`] (Japanese between BudouX phrases with kinsoku, English at spaces),
//! each row as wide as fits, and handed to egui as a job with its line feeds already in, so
//! that egui's own wrapping (which breaks Japanese between any two characters) never runs.

use crate::text::breaks::break_points;
use egui::text::LayoutJob;
use egui::{Color32, FontSelection, Response, RichText, Ui, WidgetText};

/// The rows of `text` in `width`, where `measure` gives a string's width: as many pieces
/// between break points on a row as fit (a row's trailing space included), line feeds always
/// ending a row. A piece wider than `width` on its own is cut
/// between characters, still keeping kinsoku.
pub fn rows(text: &str, width: f32, mut measure: impl FnMut(&str) -> f32) -> Vec<String> {
    let mut out = Vec::new();
    for paragraph in text.split('\n') {
        let points = break_points(paragraph);
        let mut pieces = Vec::with_capacity(points.len() + 1);
        let mut from = 0;
        for &b in &points {
            pieces.push(&paragraph[from..b]);
            from = b;
        }
        pieces.push(&paragraph[from..]);
        let mut row = String::new();
        for piece in pieces {
            let candidate = format!("{row}{piece}");
            // The space a row breaks at stays on it and counts: a row wider than `width`
            // would push its panel wider.
            if row.is_empty() || measure(&candidate) <= width {
                row = candidate;
            } else {
                out.push(std::mem::take(&mut row));
                row = piece.to_string();
            }
            // One piece too wide for any row: cut it between characters.
            while measure(&row) > width && row.chars().count() > 1 {
                let cut = widest_fit(&row, width, &mut measure);
                out.push(row[..cut].to_string());
                row = row[cut..].to_string();
            }
        }
        out.push(row);
    }
    out
}

/// The byte offset of the longest head of `row` that fits `width` (at least one character),
/// moved back where it would start the rest with a character that may not start a line.
fn widest_fit(row: &str, width: f32, measure: &mut impl FnMut(&str) -> f32) -> usize {
    let ends: Vec<usize> = row.char_indices().map(|(i, _)| i).skip(1).collect();
    let mut cut = ends[0];
    for &e in &ends {
        if measure(&row[..e]) > width {
            break;
        }
        cut = e;
    }
    let first_cut = cut;
    while let Some(next) = row[cut..].chars().next() {
        if !crate::text::breaks::no_line_start(next) {
            break;
        }
        match row[..cut].char_indices().last() {
            Some((i, _)) if i > 0 => cut = i,
            _ => return first_cut,
        }
    }
    cut
}

/// `job` (one format throughout, as a label's text is) laid out in rows ([`rows`]) `width`
/// points wide, as a job egui does not wrap again; a job of several formats is left to
/// egui's own wrapping at `width`.
pub fn rewrap(ui: &Ui, mut job: LayoutJob, width: f32) -> LayoutJob {
    job.wrap.max_width = width;
    if job.sections.len() != 1 {
        return job;
    }
    let format = job.sections[0].format.clone();
    let (font, color) = (format.font_id.clone(), format.color);
    let rows = ui.fonts_mut(|f| {
        rows(&job.text, width, |s| {
            f.layout_no_wrap(s.to_string(), font.clone(), color)
                .size()
                .x
        })
    });
    let mut out = LayoutJob::single_section(rows.join("\n"), format);
    out.halign = job.halign;
    out.justify = job.justify;
    out.wrap.max_width = f32::INFINITY;
    out
}

/// A label of `text` (a string or `egui::RichText`), as `Ui::label` lays it out, except that
/// where `ui` wraps text (its wrap mode), it wraps at the break points of
/// [`crate::text::breaks`] to the width `ui` has left. Every label of the window goes through
/// here or [`wrapped`].
pub fn rich(ui: &mut Ui, text: impl Into<WidgetText>) -> Response {
    if ui.wrap_mode() == egui::TextWrapMode::Wrap {
        wrapped(ui, text)
    } else {
        ui.label(text)
    }
}

/// A label of `text` always wrapped to the width `ui` has left, at the break points of
/// [`crate::text::breaks`] (`egui::Label::wrap`'s counterpart).
pub fn wrapped(ui: &mut Ui, text: impl Into<WidgetText>) -> Response {
    let width = ui.available_width().max(1.0);
    let job = text
        .into()
        .into_layout_job(ui.style(), FontSelection::Default, ui.text_valign());
    let job = rewrap(ui, (*job).clone(), width);
    ui.add(egui::Label::new(job).extend())
}

/// `Ui::strong` through [`rich`].
pub fn strong(ui: &mut Ui, text: impl Into<RichText>) -> Response {
    rich(ui, text.into().strong())
}

/// `Ui::heading` through [`rich`].
pub fn heading(ui: &mut Ui, text: impl Into<RichText>) -> Response {
    rich(ui, text.into().heading())
}

/// `Ui::small` through [`rich`].
pub fn small(ui: &mut Ui, text: impl Into<RichText>) -> Response {
    rich(ui, text.into().small())
}

/// `Ui::weak` through [`rich`].
pub fn weak(ui: &mut Ui, text: impl Into<RichText>) -> Response {
    rich(ui, text.into().weak())
}

/// `text` as a job of rows `width` points wide ([`rewrap`]), for a widget that takes its text
/// as a job (a selectable button's label).
pub fn job(ui: &Ui, text: impl Into<WidgetText>, width: f32) -> LayoutJob {
    let job = text
        .into()
        .into_layout_job(ui.style(), FontSelection::Default, ui.text_valign());
    rewrap(ui, (*job).clone(), width.max(1.0))
}

/// The height `text` takes as a [`wrapped`] label `width` points wide: what a plot leaves
/// under it for a note that may wrap.
pub fn height(ui: &Ui, text: impl Into<WidgetText>, width: f32) -> f32 {
    let job = job(ui, text, width);
    ui.fonts_mut(|f| f.layout_job(job)).size().y
}

/// `Ui::colored_label` through [`rich`].
pub fn colored(ui: &mut Ui, color: Color32, text: impl Into<RichText>) -> Response {
    rich(ui, text.into().color(color))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Every character one unit wide.
    fn count(s: &str) -> f32 {
        s.chars().count() as f32
    }

    #[test]
    fn rows_fill_the_width_and_give_back_the_text() {
        let text = "the quick brown fox jumps over the lazy dog";
        let r = rows(text, 10.0, count);
        assert_eq!(r.concat(), text);
        assert!(r.iter().all(|row| count(row) <= 10.0), "{r:?}");
        assert_eq!(r[0], "the quick ");
    }

    #[test]
    fn japanese_rows_end_at_phrases() {
        let text = "オイラー角はジンバルロックを起こします。";
        let r = rows(text, 8.0, count);
        assert_eq!(r.concat(), text);
        assert!(r.len() >= 2, "{r:?}");
        let boundaries = crate::text::breaks::break_points(text);
        let mut at = 0;
        for row in &r[..r.len() - 1] {
            at += row.len();
            assert!(boundaries.contains(&at), "{r:?} breaks at {at}");
        }
    }

    #[test]
    fn a_word_too_long_for_the_row_is_cut_and_line_feeds_end_rows() {
        let r = rows("abcdefghij\nxy", 4.0, count);
        assert_eq!(r, ["abcd", "efgh", "ij", "xy"]);
    }
}
