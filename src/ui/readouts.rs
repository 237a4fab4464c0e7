//! Readouts on screen: the panel under a demo's controls and the large headline figures
//! ([`show`], [`show_headlines`]), and where each was shown ([`Shown`]). The readouts
//! themselves, their ids and the one formatting rule are headless: `crate::readout`.

use crate::readout::{Readout, TEXT, Value};
use crate::ui::placed;

/// The value as shown: with `deterministic`, timings read "(timing)" so that pictures of the
/// same state are the same.
fn shown_value(r: &Readout, deterministic: bool) -> String {
    match r.value {
        Value::Timing { .. } if deterministic => TEXT.timing.get().to_string(),
        Value::Quantity { value, unit } if value.abs() < r.resolution => {
            Value::Quantity { value: 0.0, unit }.display()
        }
        _ => r.value.display(),
    }
}

/// A readout as it was shown in a frame.
#[derive(Clone, Debug, PartialEq)]
pub struct Shown {
    /// Its id.
    pub id: String,
    /// Where its label and value were laid out (points).
    pub rect: egui::Rect,
    /// Fully on screen: inside what its panel or scroll area showed (the shell clears it for
    /// what a window covers).
    pub visible: bool,
}

impl Shown {
    fn new(ui: &egui::Ui, id: &str, rect: egui::Rect) -> Self {
        Self {
            id: id.to_string(),
            rect,
            visible: ui.clip_rect().expand(0.5).contains_rect(rect),
        }
    }
}

/// Width of `text` on one line in `style`.
fn text_width(ui: &egui::Ui, text: &str, style: egui::TextStyle) -> f32 {
    egui::WidgetText::from(text)
        .into_galley(ui, Some(egui::TextWrapMode::Extend), f32::INFINITY, style)
        .size()
        .x
}

/// Shows the readouts that are not headlines: a striped two-column grid where the panel is wide
/// enough for the longest label beside the longest value, otherwise each label over its value,
/// both wrapped to the panel. Returns where each was shown.
pub fn show(ui: &mut egui::Ui, readouts: &[Readout], deterministic: bool) -> Vec<Shown> {
    let rows: Vec<(&Readout, String)> = readouts
        .iter()
        .filter(|r| r.headline.is_none())
        .map(|r| (r, shown_value(r, deterministic)))
        .collect();
    let widest = |f: &dyn Fn(&(&Readout, String)) -> f32| rows.iter().map(f).fold(0.0, f32::max);
    let label_width = widest(&|(r, _)| text_width(ui, &r.label, egui::TextStyle::Body));
    let value_width = widest(&|(_, v)| text_width(ui, v, egui::TextStyle::Monospace));
    let spacing = ui.spacing().item_spacing.x * 3.0;
    let grid = label_width + value_width + spacing <= ui.available_width();
    let mut visible = Vec::new();
    placed::scope(ui, "table: readouts", |ui| {
        if grid {
            egui::Grid::new("readouts")
                .num_columns(2)
                .striped(true)
                .show(ui, |ui| {
                    for (r, value) in &rows {
                        let label = crate::ui::wrap::rich(ui, &r.label).rect;
                        let value = ui.monospace(value).rect;
                        visible.push(Shown::new(ui, &r.id, label.union(value)));
                        ui.end_row();
                    }
                });
        } else {
            for (r, value) in &rows {
                let rect = ui
                    .vertical(|ui| {
                        crate::ui::wrap::wrapped(ui, &r.label);
                        crate::ui::wrap::wrapped(ui, egui::RichText::new(value).monospace());
                    })
                    .response
                    .rect;
                visible.push(Shown::new(ui, &r.id, rect));
            }
        }
    });
    visible
}

/// Shows the headline readouts, large and in their colours, each its label over its value;
/// returns where each was shown.
pub fn show_headlines(ui: &mut egui::Ui, readouts: &[Readout], deterministic: bool) -> Vec<Shown> {
    let mut visible = Vec::new();
    for r in readouts {
        let Some(color) = r.headline else { continue };
        let rect = ui
            .vertical(|ui| {
                crate::ui::wrap::wrapped(ui, &r.label);
                crate::ui::wrap::wrapped(
                    ui,
                    egui::RichText::new(shown_value(r, deterministic))
                        .text_style(crate::ui::fonts::headline())
                        .color(crate::ui::palette::egui_color(color)),
                );
            })
            .response
            .rect;
        placed::record(ui, format!("headline: {}", r.id), rect);
        visible.push(Shown::new(ui, &r.id, rect));
    }
    visible
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rounding_noise_below_the_resolution_shows_as_zero_and_keeps_its_value() {
        let r = Readout::quantity("apart", "apart", 1.403e-14, "°").resolution(1e-9);
        assert_eq!(shown_value(&r, false), "0°");
        assert_eq!(r.value.number(), Some(1.403e-14));
        let r = Readout::quantity("apart", "apart", 2e-9, "°").resolution(1e-9);
        assert_eq!(shown_value(&r, false), "2×10⁻⁹°");
    }
}
