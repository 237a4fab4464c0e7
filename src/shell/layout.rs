//! Panel layout: the demo list (left), the demo's headline readouts above its controls,
//! readouts and keys (right), the timeline and F-curves (bottom), the status line, the help
//! overlay; the 3D view fills the rest ([`super::view`]).
//!
//! Every size is a share of the window, so that a layout holds at any window size and UI
//! scale (tests/stage_layout.rs): the demo list and the controls take set fractions of the
//! width, the bottom panel a fraction of the height, and whatever may not fit scrolls. The
//! headline readouts sit above the scrolled controls, so they are never scrolled away.

use super::{KEYS, TEXT as T, Viewer};
use crate::demos::REGISTRY;
use crate::ui::{self, placed};

/// Share of the window's width for the demo list, and its least width in points.
const LIST_SHARE: f32 = 0.17;
const LIST_MIN: f32 = 110.0;
/// Share of the window's width for the controls panel, and its least width in points.
const CONTROLS_SHARE: f32 = 0.28;
const CONTROLS_MIN: f32 = 150.0;
/// Share of the height left under the status line for the timeline and F-curves.
const CURVES_SHARE: f32 = 0.4;

impl Viewer {
    /// The egui layout of one frame.
    pub(super) fn ui(&mut self, ui: &mut egui::Ui) {
        self.visibility.clear();
        let screen = ui.max_rect();
        if !self.panels_hidden {
            let status = egui::Panel::bottom("status").show(ui, |ui| {
                ui.horizontal_wrapped(|ui| {
                    // Until half a second of frames has passed (always, headless) there is
                    // nothing to average yet.
                    let rates = if self.stats.fps > 0.0 {
                        format!(
                            "{:5.1} fps · CPU {:5.2} ms",
                            self.stats.fps, self.stats.cpu_ms
                        )
                    } else {
                        T.fps_not_measured.get().to_string()
                    };
                    ui.monospace(format!("{rates} · {}", self.adapter));
                    ui.label(T.language.fill(&[("name", &self.lang.name())]));
                    if self.stage {
                        ui.label(T.stage_on.get());
                    }
                    ui.label(T.help_hint.get());
                });
            });
            placed::record(ui, "panel: status", status.response.rect);
            let width = |share: f32, min: f32| (screen.width() * share).max(min);
            let list = egui::Panel::left("demos")
                .exact_size(width(LIST_SHARE, LIST_MIN))
                .resizable(false)
                .show(ui, |ui| {
                    egui::ScrollArea::vertical().show(ui, |ui| {
                        placed::scrolled(ui, [false, true], |ui| self.demo_list(ui));
                    });
                });
            placed::record(ui, "panel: demos", list.response.rect);
            let demo = &mut self.demos[self.current];
            let readouts = demo.readouts();
            let deterministic = self.shared.deterministic;
            // One panel (and so one scroll position) per demo.
            let controls = egui::Panel::right(("controls", self.current))
                .exact_size(width(CONTROLS_SHARE, CONTROLS_MIN))
                .resizable(false)
                .show(ui, |ui| {
                    let headlines = ui::readouts::show_headlines(ui, &readouts, deterministic);
                    if !headlines.is_empty() {
                        ui.separator();
                    }
                    self.visibility.extend(headlines);
                    // Vertical only, so that text wraps to the panel; a demo's wide table
                    // scrolls sideways in a scroll area of its own.
                    egui::ScrollArea::vertical().show(ui, |ui| {
                        placed::scrolled(ui, [false, true], |ui| {
                            demo.ui(ui, &self.shared);
                            if readouts.iter().any(|r| r.headline.is_none()) {
                                ui.separator();
                                let shown = ui::readouts::show(ui, &readouts, deterministic);
                                self.visibility.extend(shown);
                            }
                            let keys = demo.keys();
                            if !keys.is_empty() {
                                ui.separator();
                                egui::Grid::new("demo keys").num_columns(2).show(ui, |ui| {
                                    for k in keys {
                                        ui.strong(k.names());
                                        ui.add(egui::Label::new(k.does.get()).wrap());
                                        ui.end_row();
                                    }
                                });
                            }
                        });
                    });
                });
            placed::record(ui, "panel: controls", controls.response.rect);
            if demo.timeline().is_some() {
                // A set share of the height: the plots fill what they are given, and a
                // content-sized panel would shrink by a rounding step every frame.
                let height = (ui.available_height() * CURVES_SHARE).max(60.0);
                let curves = egui::Panel::bottom("curves")
                    .exact_size(height)
                    .resizable(false)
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
                placed::record(ui, "panel: curves", curves.response.rect);
            }
        }
        egui::CentralPanel::no_frame().show(ui, |ui| self.view(ui));
        placed::record(ui, "panel: 3D view", self.view_rect);
        if self.help {
            self.help_window(ui.ctx());
        }
        self.dialog_ui(ui.ctx());
    }

    /// The left panel: the title, the demos, the curve and language switches.
    fn demo_list(&mut self, ui: &mut egui::Ui) {
        ui.heading(T.app_name.get());
        ui.separator();
        for (i, entry) in REGISTRY.iter().enumerate() {
            let label = format!("{}  {}", i + 1, entry.title.get());
            let item = egui::Button::selectable(self.current == i, label).wrap();
            let response = ui.add(item);
            placed::record(ui, format!("demo: {}", entry.id), response.rect);
            if response.clicked() {
                self.current = i;
            }
        }
        ui.separator();
        self.recent_ui(ui);
        ui.separator();
        ui.add(
            egui::Label::new(
                T.curves
                    .fill(&[("representation", &self.shared.representation.label())]),
            )
            .wrap(),
        );
    }

    /// F1: the shell's keys and the current demo's, over the 3D view; what it covers is not
    /// visible (the readouts' `visible` flag says so).
    fn help_window(&mut self, ctx: &egui::Context) {
        let window = egui::Window::new(T.help_title.get())
            .collapsible(false)
            .resizable(false)
            .anchor(egui::Align2::CENTER_CENTER, egui::Vec2::ZERO)
            .show(ctx, |ui| {
                egui::ScrollArea::vertical().show(ui, |ui| {
                    egui::Grid::new("keys")
                        .num_columns(2)
                        .striped(true)
                        .show(ui, |ui| {
                            for (key, what) in KEYS {
                                ui.strong(key.get());
                                ui.label(what.get());
                                ui.end_row();
                            }
                            let entry = &REGISTRY[self.current];
                            for (i, k) in self.demos[self.current].keys().iter().enumerate() {
                                if i == 0 {
                                    ui.end_row();
                                    ui.strong(entry.title.get());
                                    ui.end_row();
                                }
                                ui.strong(k.names());
                                ui.label(k.does.get());
                                ui.end_row();
                            }
                        });
                });
            });
        // Readouts under the window are covered: no longer visible.
        if let Some(window) = window {
            for shown in &mut self.visibility {
                if shown.rect.intersects(window.response.rect) {
                    shown.visible = false;
                }
            }
        }
    }
}
