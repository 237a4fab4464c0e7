//! Panel layout: the demo list (left), the demo's controls, readouts and keys (right), the
//! timeline and F-curves (bottom), the status line, the help overlay; the 3D view fills the
//! rest ([`super::view`]).

use super::{KEYS, Viewer};
use crate::demos::REGISTRY;
use crate::ui;

impl Viewer {
    /// The egui layout of one frame.
    pub(super) fn ui(&mut self, ui: &mut egui::Ui) {
        if !self.panels_hidden {
            egui::Panel::bottom("status").show(ui, |ui| {
                ui.horizontal(|ui| {
                    // Until half a second of frames has passed (always, headless) there is
                    // nothing to average yet.
                    let rates = if self.stats.fps > 0.0 {
                        format!(
                            "{:5.1} fps · CPU {:5.2} ms",
                            self.stats.fps, self.stats.cpu_ms
                        )
                    } else {
                        "fps: not measured yet".to_string()
                    };
                    ui.monospace(format!("{rates} · {}", self.adapter));
                    ui.with_layout(egui::Layout::right_to_left(egui::Align::Center), |ui| {
                        ui.label("F1: keys");
                    });
                });
            });
            egui::Panel::left("demos")
                .default_size(190.0)
                .show(ui, |ui| {
                    ui.heading("kaiten");
                    ui.separator();
                    for (i, entry) in REGISTRY.iter().enumerate() {
                        let label = format!("{}  {}", i + 1, entry.title);
                        if ui.selectable_label(self.current == i, label).clicked() {
                            self.current = i;
                        }
                    }
                    ui.separator();
                    ui.label(format!(
                        "curves: {} (E)",
                        self.shared.representation.label()
                    ));
                });
            let demo = &mut self.demos[self.current];
            // One panel (and so one remembered width) per demo: a wide table in one demo must
            // not widen the panel of every later one.
            egui::Panel::right(("controls", self.current))
                .default_size(300.0)
                .show(ui, |ui| {
                    egui::ScrollArea::vertical().show(ui, |ui| {
                        demo.ui(ui, &self.shared);
                        let readouts = demo.readouts();
                        if !readouts.is_empty() {
                            ui.separator();
                            ui::readouts::show(ui, &readouts, self.shared.deterministic);
                        }
                        let keys = demo.keys();
                        if !keys.is_empty() {
                            ui.separator();
                            egui::Grid::new("demo keys").num_columns(2).show(ui, |ui| {
                                for k in keys {
                                    ui.strong(k.names());
                                    ui.label(k.does);
                                    ui.end_row();
                                }
                            });
                        }
                    });
                });
            if demo.timeline().is_some() {
                // A set height (40% of what is left, within 140..320 points): the plots fill
                // what they are given, and a content-sized panel would shrink by a rounding
                // step every frame.
                let height = (ui.available_height() * 0.4).clamp(140.0, 320.0);
                egui::Panel::bottom("curves")
                    .exact_size(height)
                    // Its separator line would run on across the controls panel (egui draws
                    // it below later panels only), striking through the readouts; the 3D
                    // view's edge marks the boundary anyway.
                    .show_separator_line(false)
                    .show(ui, |ui| {
                        if let Some(t) = demo.timeline() {
                            t.ui(ui);
                        }
                        ui.separator();
                        demo.bottom_ui(ui, &self.shared);
                    });
            }
        }
        egui::CentralPanel::no_frame().show(ui, |ui| self.view(ui));
        if self.help {
            egui::Window::new("Keys")
                .collapsible(false)
                .resizable(false)
                .anchor(egui::Align2::CENTER_CENTER, egui::Vec2::ZERO)
                .show(ui.ctx(), |ui| {
                    egui::Grid::new("keys")
                        .num_columns(2)
                        .striped(true)
                        .show(ui, |ui| {
                            for (key, what) in KEYS {
                                ui.strong(*key);
                                ui.label(*what);
                                ui.end_row();
                            }
                            let entry = &REGISTRY[self.current];
                            for (i, k) in self.demos[self.current].keys().iter().enumerate() {
                                if i == 0 {
                                    ui.end_row();
                                    ui.strong(entry.title);
                                    ui.end_row();
                                }
                                ui.strong(k.names());
                                ui.label(k.does);
                                ui.end_row();
                            }
                        });
                });
        }
    }
}
