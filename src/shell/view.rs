//! The central 3D view: the renderers' image, the mouse (orbit, pan, zoom, picking and dragging
//! handed to the demo as rays) and the banner of a file that failed to open.

use super::viewer::Viewer;
use crate::render::{Label, OrbitCamera};
use egui::{PointerButton, Sense};
use glam::Vec2;

impl Viewer {
    /// The central 3D view with its mouse handling and the error banner.
    pub(super) fn view(&mut self, ui: &mut egui::Ui) {
        let rect = ui.max_rect();
        self.views.view_rect = rect;
        let response = ui.allocate_rect(rect, Sense::click_and_drag());
        let demo = &mut self.demos[self.talk.current];
        if demo.view_hidden() {
            ui.painter()
                .rect_filled(rect, 0.0, egui::Color32::from_rgb(12, 13, 17));
            ui.painter().text(
                rect.center(),
                egui::Align2::CENTER_CENTER,
                "?",
                // A window so small that the panels leave no view must not ask egui for a
                // 0 px font (it panics).
                egui::FontId::proportional((rect.height().min(rect.width()) * 0.4).max(1.0)),
                egui::Color32::from_gray(70),
            );
            ui.painter().text(
                rect.center_bottom() - egui::vec2(0.0, 24.0),
                egui::Align2::CENTER_CENTER,
                super::TEXT.view_hidden.get(),
                egui::FontId::proportional(16.0),
                egui::Color32::from_gray(140),
            );
        } else {
            // The 3D view itself is drawn straight into the window before egui.
            paint_labels(
                ui,
                rect,
                &self.views.cameras[self.talk.current],
                &self.views.labels,
            );
        }

        let ray_at = |pos: egui::Pos2, camera: &OrbitCamera| {
            let ndc = Vec2::new(
                (pos.x - rect.min.x) / rect.width().max(1.0) * 2.0 - 1.0,
                1.0 - (pos.y - rect.min.y) / rect.height().max(1.0) * 2.0,
            );
            camera.ray(ndc, rect.width() / rect.height().max(1.0))
        };
        let camera = &mut self.views.cameras[self.talk.current];
        if response.clicked()
            && let Some(pos) = response.interact_pointer_pos()
        {
            demo.pointer_pressed(ray_at(pos, camera));
        }
        if response.drag_started_by(PointerButton::Primary) {
            let origin = ui.input(|i| i.pointer.press_origin());
            self.views.drag_captured =
                origin.is_some_and(|p| demo.pointer_pressed(ray_at(p, camera)));
        }
        let delta = response.drag_delta();
        let delta = Vec2::new(delta.x, delta.y);
        if response.dragged_by(PointerButton::Primary) {
            if self.views.drag_captured {
                if let Some(pos) = response.interact_pointer_pos() {
                    demo.pointer_dragged(ray_at(pos, camera));
                }
            } else {
                camera.orbit(delta);
            }
        }
        if response.dragged_by(PointerButton::Secondary)
            || response.dragged_by(PointerButton::Middle)
        {
            camera.pan(delta, rect.height());
        }
        if response.drag_stopped() {
            self.views.drag_captured = false;
        }
        if response.hovered() {
            let scroll = ui.input(|i| i.smooth_scroll_delta.y);
            if scroll != 0.0 {
                camera.zoom(scroll);
            }
        }
        if response.double_clicked() {
            self.views.needs_framing[self.talk.current] = true;
        }

        if let Some(banner_text) = self.error() {
            let banner = egui::Rect::from_min_size(
                rect.min + egui::vec2(8.0, 8.0),
                egui::vec2(rect.width() - 16.0, 0.0),
            );
            let mut dismissed = false;
            ui.scope_builder(egui::UiBuilder::new().max_rect(banner), |ui| {
                egui::Frame::new()
                    .fill(egui::Color32::from_rgb(90, 20, 20))
                    .inner_margin(8.0)
                    .corner_radius(4.0)
                    .show(ui, |ui| {
                        ui.horizontal_wrapped(|ui| {
                            crate::ui::wrap::colored(ui, egui::Color32::WHITE, banner_text);
                            dismissed = ui.button(super::TEXT.dismiss.get()).clicked();
                        });
                    });
            });
            if dismissed {
                self.overlay.error = None;
            }
        }
    }
}

/// Paints the scene's labels over the 3D view in `rect`, each centred on where `camera`
/// projects its point (labels behind the eye are left out), in the headline text style on a
/// dark backdrop so it reads at stage scale over any colour.
fn paint_labels(ui: &egui::Ui, rect: egui::Rect, camera: &OrbitCamera, labels: &[Label]) {
    let clip_from_world = camera.clip_from_world(rect.width() / rect.height().max(1.0));
    let font = ui
        .style()
        .text_styles
        .get(&crate::ui::fonts::headline())
        .cloned()
        .unwrap_or_else(|| egui::FontId::proportional(20.0));
    let painter = ui.painter_at(rect);
    for label in labels {
        let clip = clip_from_world * label.pos.extend(1.0);
        if clip.w <= 0.0 {
            continue;
        }
        let ndc = clip.truncate() / clip.w;
        let at = egui::pos2(
            rect.min.x + (ndc.x + 1.0) * 0.5 * rect.width(),
            rect.min.y + (1.0 - ndc.y) * 0.5 * rect.height(),
        );
        let color = crate::ui::palette::egui_color(label.color);
        let galley = painter.layout_no_wrap(label.text.clone(), font.clone(), color);
        let text_rect = egui::Align2::CENTER_CENTER.anchor_size(at, galley.size());
        painter.rect_filled(
            text_rect.expand(4.0),
            4.0,
            egui::Color32::from_black_alpha(160),
        );
        painter.galley(text_rect.min, galley, color);
    }
}
