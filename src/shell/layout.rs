//! Panel layout: the demo list (left), the demo's headline readouts above its controls,
//! readouts and keys (right), the timeline and F-curves (bottom), the status line, the help
//! overlay; the 3D view fills the rest ([`super::view`]).
//!
//! Every size is a share of the window, so that a layout holds at any window size and UI
//! scale (tests/viewer/stage_layout.rs): the demo list and the controls take set fractions of the
//! width, the bottom panel a fraction of the height, and whatever may not fit scrolls. The
//! headline readouts sit above the scrolled controls, so they are never scrolled away.

use super::keys::KEYS;
use super::text::TEXT as T;
use super::viewer::{Viewer, as_if_filled, unfilled};
use crate::demos::{Kind, REGISTRY};
use crate::ui::{self, placed};

/// Share of the window's width for the demo list, and its least width in points.
const LIST_SHARE: f32 = 0.17;
const LIST_MIN: f32 = 110.0;
/// Share of the window's width for the controls panel, and its least width in points.
const CONTROLS_SHARE: f32 = 0.28;
const CONTROLS_MIN: f32 = 150.0;
/// Share of the height left under the status line for the timeline and F-curves, and for
/// a demo's [`crate::demos::Demo::large_bottom`] (the 3D view keeps more than half).
const CURVES_SHARE: f32 = 0.4;
const LARGE_CURVES_SHARE: f32 = 0.48;
/// The help window's widest (points; it is narrower where the screen is) and the share of its
/// width for the keys' names, the descriptions taking the rest.
const HELP_MAX_WIDTH: f32 = 720.0;
const HELP_NAME_SHARE: f32 = 0.4;
/// Size in points of a title card's claim (the stage zoom scales it with the window).
const CARD_PT: f32 = 34.0;
/// Size in points of the verdicts under a title card's sentence.
const CARD_VERDICT_PT: f32 = 20.0;

impl Viewer {
    /// The egui layout of one frame.
    pub(super) fn ui(&mut self, ui: &mut egui::Ui) {
        self.report.visibility.clear();
        self.shared.stage = self.look.stage;
        let screen = ui.max_rect();
        let slide = matches!(REGISTRY[self.talk.current].kind, Kind::Screen);
        let panel = unfilled(egui::Frame::side_top_panel(ui.style()));
        // The status line is for the developer: on stage it shows only when asked for (F12).
        let status_line = !self.look.stage || self.overlay.status_on_stage;
        if !self.overlay.panels_hidden && status_line {
            let status = egui::Panel::bottom("status").frame(panel).show(ui, |ui| {
                ui.horizontal_wrapped(|ui| {
                    // Until half a second of frames has passed (always, headless) there is
                    // nothing to average yet.
                    let rates = if self.report.stats.fps > 0.0 {
                        format!(
                            "{:5.1} fps · CPU {:5.2} ms",
                            self.report.stats.fps, self.report.stats.cpu_ms
                        )
                    } else {
                        T.fps_not_measured.get().to_string()
                    };
                    ui.monospace(format!("{rates} · {}", self.gfx.adapter));
                    crate::ui::wrap::rich(ui, T.language.fill(&[("name", &self.look.lang.name())]));
                    if self.look.stage {
                        crate::ui::wrap::rich(ui, T.stage_on.get());
                    }
                    crate::ui::wrap::rich(ui, T.help_hint.get());
                });
            });
            placed::record(ui, "panel: status", status.response.rect);
        }
        // A screen of the talk is a slide: no side panels.
        if !self.overlay.panels_hidden && !slide {
            let width = |share: f32, min: f32| (screen.width() * share).max(min);
            let list = egui::Panel::left("demos")
                .frame(panel)
                .exact_size(width(LIST_SHARE, LIST_MIN))
                .resizable(false)
                .show(ui, |ui| {
                    as_if_filled(ui, |ui| {
                        egui::ScrollArea::vertical().show(ui, |ui| {
                            placed::scrolled(ui, [false, true], |ui| self.demo_list(ui));
                        })
                    })
                });
            placed::record(ui, "panel: demos", list.response.rect);
            let demo = &mut self.demos[self.talk.current];
            let readouts = demo.readouts();
            let deterministic = self.shared.deterministic;
            // One panel (and so one scroll position) per demo.
            let controls = egui::Panel::right(("controls", self.talk.current))
                .frame(panel)
                .exact_size(width(CONTROLS_SHARE, CONTROLS_MIN))
                .resizable(false)
                .show(ui, |ui| {
                    as_if_filled(ui, |ui| {
                        let headlines = ui::readouts::show_headlines(ui, &readouts, deterministic);
                        if !headlines.is_empty() {
                            ui.separator();
                        }
                        self.report.visibility.extend(headlines);
                        // Vertical only, so that text wraps to the panel; a demo's wide table
                        // scrolls sideways in a scroll area of its own.
                        egui::ScrollArea::vertical().show(ui, |ui| {
                            placed::scrolled(ui, [false, true], |ui| {
                                demo.ui(ui, &self.shared);
                                if readouts.iter().any(|r| r.headline.is_none()) {
                                    ui.separator();
                                    let shown = ui::readouts::show(ui, &readouts, deterministic);
                                    self.report.visibility.extend(shown);
                                }
                                let keys = REGISTRY[self.talk.current].keys;
                                if !keys.is_empty() {
                                    ui.separator();
                                    egui::Grid::new("demo keys").num_columns(2).show(ui, |ui| {
                                        for k in keys {
                                            crate::ui::wrap::strong(ui, k.names());
                                            crate::ui::wrap::wrapped(ui, k.does.get());
                                            ui.end_row();
                                        }
                                    });
                                }
                            });
                        });
                    })
                });
            placed::record(ui, "panel: controls", controls.response.rect);
            if demo.timeline().is_some() {
                // A set share of the height: the plots fill what they are given, and a
                // content-sized panel would shrink by a rounding step every frame.
                let share = if demo.large_bottom(&self.shared) {
                    LARGE_CURVES_SHARE
                } else {
                    CURVES_SHARE
                };
                let height = (ui.available_height() * share).max(60.0);
                let curves = egui::Panel::bottom("curves")
                    .frame(panel)
                    .exact_size(height)
                    .resizable(false)
                    // Its separator line would run on across the controls panel (egui draws
                    // it below later panels only), striking through the readouts; the 3D
                    // view's edge marks the boundary anyway.
                    .show_separator_line(false)
                    .show(ui, |ui| {
                        as_if_filled(ui, |ui| {
                            if let Some(t) = demo.timeline() {
                                t.ui(ui);
                            }
                            ui.separator();
                            demo.bottom_ui(ui, &self.shared);
                        })
                    });
                placed::record(ui, "panel: curves", curves.response.rect);
            }
        }
        egui::CentralPanel::no_frame().show(ui, |ui| {
            self.view(ui);
            if slide {
                self.slide(ui);
            }
        });
        placed::record(ui, "panel: 3D view", self.views.view_rect);
        self.toast_ui(ui);
        if self.talk.overview {
            self.overview_ui(ui.ctx(), screen);
        }
        // The overview is the presenter's: no title card over its grid.
        if let Some(card) = self.talk.card.filter(|_| !self.talk.overview) {
            self.card_ui(ui.ctx(), screen, card.entry, card.secs_left);
        }
        if self.overlay.help {
            self.help_window(ui, screen);
        }
        self.dialog_ui(ui.ctx());
        if self.talk.blackout {
            // Over everything, the help and the dialog too: the audience sees black.
            ui.ctx()
                .layer_painter(egui::LayerId::new(
                    egui::Order::Debug,
                    egui::Id::unique("blackout"),
                ))
                .rect_filled(screen, 0.0, egui::Color32::BLACK);
        }
    }

    /// A screen of the talk: its text over its live 3D view, inside a margin.
    fn slide(&mut self, ui: &mut egui::Ui) {
        let margin = (self
            .views
            .view_rect
            .width()
            .min(self.views.view_rect.height())
            * 0.05)
            .max(8.0);
        let area = self.views.view_rect.shrink(margin);
        ui.scope_builder(egui::UiBuilder::new().max_rect(area), |ui| {
            egui::ScrollArea::vertical().show(ui, |ui| {
                placed::scrolled(ui, [false, true], |ui| {
                    self.demos[self.talk.current].ui(ui, &self.shared);
                });
            });
        });
    }

    /// The title card of `entry`: its title and its claim, large, alone on the window (as a
    /// slide would show it).
    fn card_ui(&self, ctx: &egui::Context, screen: egui::Rect, entry: usize, secs_left: f32) {
        let Some(claim) = REGISTRY[entry].claim() else {
            return;
        };
        let layer = egui::LayerId::new(egui::Order::Foreground, egui::Id::unique("title card"));
        ctx.layer_painter(layer)
            .rect_filled(screen, 0.0, egui::Color32::from_rgb(10, 11, 14));
        let width = screen.width() * 0.8;
        // Above the card's own background layer.
        egui::Area::new(egui::Id::unique("title card text"))
            .fade_in(false)
            .order(egui::Order::Tooltip)
            .anchor(egui::Align2::CENTER_CENTER, egui::Vec2::ZERO)
            .interactable(false)
            .show(ctx, |ui| {
                ui.set_max_width(width);
                ui.vertical_centered(|ui| {
                    let number = REGISTRY.demo_number(REGISTRY[entry].id).unwrap_or(0);
                    let title = format!("{number}  {}", REGISTRY[entry].title.get());
                    crate::ui::wrap::rich(
                        ui,
                        egui::RichText::new(title)
                            .size(22.0)
                            .color(egui::Color32::GRAY),
                    );
                    ui.add_space(12.0);
                    crate::ui::wrap::wrapped(
                        ui,
                        egui::RichText::new(claim.get())
                            .size(CARD_PT)
                            .color(egui::Color32::WHITE),
                    );
                    ui.add_space(12.0);
                    self.card_verdicts_ui(ui, &REGISTRY[entry]);
                    ui.add_space(12.0);
                    let secs = crate::readout::format_number(f64::from(secs_left.ceil()));
                    crate::ui::wrap::rich(
                        ui,
                        egui::RichText::new(T.card_hint.fill(&[("secs", &secs)]))
                            .size(14.0)
                            .color(egui::Color32::GRAY),
                    );
                });
            });
    }

    /// Under a title card's sentence: each of its claims' verdict measured on the clip the demo
    /// opens with ("measuring…" until it is in) and, where it does not simply hold, the claims
    /// engine's line on when it does.
    fn card_verdicts_ui(&self, ui: &mut egui::Ui, entry: &crate::demos::Entry) {
        let lang = crate::text::lang();
        for claim in crate::demos::talk::shown(entry, &self.shared.claims) {
            let colour = claim
                .verdict
                .map_or(egui::Color32::GRAY, crate::demos::claims::verdict_color);
            ui.label(
                egui::RichText::new(format!("{} · {}", claim.verdict_text(lang), claim.id))
                    .size(CARD_VERDICT_PT)
                    .color(colour),
            );
            if let Some(condition) = claim.condition(lang) {
                crate::ui::wrap::wrapped(
                    ui,
                    egui::RichText::new(condition)
                        .size(CARD_VERDICT_PT * 0.85)
                        .color(egui::Color32::LIGHT_GRAY),
                );
            }
        }
    }

    /// Esc: every screen of the talk in a grid, the highlighted one and the one on show
    /// marked; a click (or the arrows and Enter) opens one.
    fn overview_ui(&mut self, ctx: &egui::Context, screen: egui::Rect) {
        let layer = egui::LayerId::new(egui::Order::Foreground, egui::Id::unique("overview"));
        ctx.layer_painter(layer)
            .rect_filled(screen, 0.0, egui::Color32::from_rgb(10, 11, 14));
        let columns = super::keys::OVERVIEW_COLUMNS;
        let gap = 8.0;
        let cell_w = (screen.width() - gap * (columns as f32 + 1.0)) / columns as f32;
        let rows = REGISTRY.len().div_ceil(columns);
        let cell_h = ((screen.height() - 40.0) / rows as f32 - gap).max(20.0);
        let mut chosen = None;
        // Above the overview's own background layer.
        egui::Area::new(egui::Id::unique("overview grid"))
            .fade_in(false)
            .order(egui::Order::Tooltip)
            .fixed_pos(screen.min + egui::vec2(gap, gap))
            .show(ctx, |ui| {
                crate::ui::wrap::rich(ui, egui::RichText::new(T.overview_title.get()).strong());
                egui::Grid::new("overview cells")
                    .num_columns(columns)
                    .spacing([gap, gap])
                    .show(ui, |ui| {
                        for (i, entry) in REGISTRY.iter().enumerate() {
                            let title = match REGISTRY.demo_number(entry.id) {
                                Some(n) => format!("{n}  {}", entry.title.get()),
                                None => entry.title.get().to_string(),
                            };
                            let (rect, response) = ui.allocate_exact_size(
                                egui::vec2(cell_w, cell_h),
                                egui::Sense::click(),
                            );
                            let painter = ui.painter_at(rect);
                            painter.rect_filled(rect, 4.0, egui::Color32::from_rgb(5, 5, 7));
                            if let Some(texture) = self.thumbnail(i) {
                                let uv = egui::Rect::from_min_max(
                                    egui::pos2(0.0, 0.0),
                                    egui::pos2(1.0, 1.0),
                                );
                                painter.image(texture, rect, uv, egui::Color32::WHITE);
                            }
                            let galley = painter.layout(
                                title,
                                egui::FontId::proportional(13.0),
                                egui::Color32::WHITE,
                                rect.width() - 8.0,
                            );
                            let text_at =
                                rect.left_bottom() + egui::vec2(4.0, -galley.size().y - 4.0);
                            painter.rect_filled(
                                egui::Rect::from_min_size(text_at, galley.size()).expand(2.0),
                                2.0,
                                egui::Color32::from_black_alpha(180),
                            );
                            painter.galley(text_at, galley, egui::Color32::WHITE);
                            // The highlight (which Enter opens) in amber; the screen on show
                            // behind the overview in white.
                            let stroke = if i == self.talk.highlight {
                                egui::Stroke::new(3.0, egui::Color32::from_rgb(255, 190, 30))
                            } else if i == self.talk.current {
                                egui::Stroke::new(2.0, egui::Color32::WHITE)
                            } else {
                                egui::Stroke::new(1.0, egui::Color32::from_gray(60))
                            };
                            painter.rect_stroke(rect, 4.0, stroke, egui::StrokeKind::Inside);
                            placed::record(ui, format!("overview: {}", entry.id), rect);
                            if response.clicked() {
                                chosen = Some(i);
                            }
                            if (i + 1) % columns == 0 {
                                ui.end_row();
                            }
                        }
                    });
            });
        if let Some(i) = chosen {
            self.talk.current = i;
            self.talk.overview = false;
        }
    }

    /// The message of [`Viewer::notify`] (where S saved), at the bottom of the 3D view.
    fn toast_ui(&self, ui: &mut egui::Ui) {
        let Some((message, _)) = &self.overlay.toast else {
            return;
        };
        egui::Area::new(egui::Id::unique("toast"))
            .fade_in(false)
            .order(egui::Order::Foreground)
            .fixed_pos(self.views.view_rect.left_bottom() + egui::vec2(8.0, -48.0))
            .interactable(false)
            .show(ui.ctx(), |ui| {
                egui::Frame::new()
                    .fill(egui::Color32::from_rgb(20, 60, 30))
                    .inner_margin(8.0)
                    .corner_radius(4.0)
                    .show(ui, |ui| {
                        ui.set_max_width(self.views.view_rect.width() - 32.0);
                        crate::ui::wrap::wrapped(
                            ui,
                            egui::RichText::new(message).color(egui::Color32::WHITE),
                        );
                    });
            });
    }

    /// The left panel: the title, the demos, the curve and language switches.
    fn demo_list(&mut self, ui: &mut egui::Ui) {
        crate::ui::wrap::heading(ui, T.app_name.get());
        ui.separator();
        for (i, entry) in REGISTRY.iter().enumerate() {
            // Demos by their number (the digit keys), the talk's screens by name alone.
            let label = match REGISTRY.demo_number(entry.id) {
                Some(n) => format!("{n}  {}", entry.title.get()),
                None => entry.title.get().to_string(),
            };
            // Wrapped at phrases: the button's padding comes off the width its label has.
            let width = ui.available_width() - 2.0 * ui.spacing().button_padding.x;
            let label = crate::ui::wrap::job(ui, label, width);
            let item = egui::Button::selectable(self.talk.current == i, label);
            let response = ui.add(item);
            placed::record(ui, format!("demo: {}", entry.id), response.rect);
            if response.clicked() {
                self.talk.current = i;
            }
        }
        ui.separator();
        self.recent_ui(ui);
        ui.separator();
        crate::ui::wrap::wrapped(
            ui,
            T.curves
                .fill(&[("representation", &self.shared.representation.label())]),
        );
    }

    /// F1: the shell's keys and the current demo's, over the 3D view; what it covers is not
    /// visible (the readouts' `visible` flag says so). The window fits the screen at any size
    /// and scale: each key's name takes a share of its width and the description the rest,
    /// both wrapping, and the list scrolls when it is taller than the screen.
    fn help_window(&mut self, ui: &egui::Ui, screen: egui::Rect) {
        let margin = 2.0 * ui.spacing().item_spacing.y + 8.0;
        let width = (screen.width() - 2.0 * margin).min(HELP_MAX_WIDTH);
        // The title bar and the window's frame, above and below the list.
        let chrome = 2.0 * ui.spacing().interact_size.y + 4.0 * ui.spacing().window_margin.topf();
        let height = screen.height() - 2.0 * margin - chrome;
        let window = egui::Window::new(T.help_title.get())
            .collapsible(false)
            .resizable(false)
            .anchor(egui::Align2::CENTER_CENTER, egui::Vec2::ZERO)
            .min_width(width)
            .max_width(width)
            .show(ui.ctx(), |ui| {
                egui::ScrollArea::vertical()
                    .max_height(height)
                    .min_scrolled_height(height)
                    .auto_shrink([false, true])
                    .show(ui, |ui| {
                        placed::scrolled(ui, [false, true], |ui| {
                            placed::scope(ui, "help: keys", |ui| self.help_rows(ui));
                        });
                    });
            });
        if let Some(window) = &window {
            placed::record(ui, "window: help", window.response.rect);
        }
        // Readouts under the window are covered: no longer visible.
        if let Some(window) = window {
            for shown in &mut self.report.visibility {
                if shown.rect.intersects(window.response.rect) {
                    shown.visible = false;
                }
            }
        }
    }

    /// The help's rows: the shell's keys, then the demo's under its title.
    fn help_rows(&self, ui: &mut egui::Ui) {
        let name_width = (ui.available_width() * HELP_NAME_SHARE).floor();
        let row = |ui: &mut egui::Ui, name: &str, what: &str| {
            ui.horizontal_top(|ui| {
                ui.allocate_ui_with_layout(
                    egui::vec2(name_width, 0.0),
                    egui::Layout::top_down(egui::Align::Min),
                    |ui| {
                        ui.set_width(name_width);
                        crate::ui::wrap::wrapped(ui, egui::RichText::new(name).strong());
                    },
                );
                crate::ui::wrap::wrapped(ui, what);
            });
        };
        for (key, what) in KEYS {
            row(ui, key.get(), what.get());
        }
        let keys = REGISTRY[self.talk.current].keys;
        if !keys.is_empty() {
            ui.add_space(ui.spacing().interact_size.y / 2.0);
            crate::ui::wrap::wrapped(
                ui,
                egui::RichText::new(REGISTRY[self.talk.current].title.get()).strong(),
            );
            for k in keys {
                row(ui, &k.names(), k.does.get());
            }
        }
    }
}
