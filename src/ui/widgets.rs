//! Small generic controls the demos share: the Euler convention picker (also the F-curve
//! panel's), a row editing an orientation as Euler angles, a colour swatch.

use super::palette;
use crate::rotation::EulerConvention;
use glam::DQuat;

/// A combo box of the 24 Euler conventions (`id` keeps two on one screen apart); true if the
/// choice changed.
pub fn convention_picker(ui: &mut egui::Ui, id: &str, conv: &mut EulerConvention) -> bool {
    let before = *conv;
    egui::ComboBox::from_id_salt(id)
        .selected_text(format!("Euler {conv}"))
        .show_ui(ui, |ui| {
            for c in EulerConvention::ALL {
                let kind = if c.intrinsic {
                    "intrinsic"
                } else {
                    "extrinsic"
                };
                ui.selectable_value(conv, c, format!("{c} ({kind})"));
            }
        });
    *conv != before
}

/// One row editing orientation `q` as Euler angles of `conv` in degrees (a curve editor's key);
/// true if it changed.
pub fn euler_deg_editor(
    ui: &mut egui::Ui,
    label: &str,
    conv: EulerConvention,
    q: &mut DQuat,
) -> bool {
    let mut deg = conv.extract(*q).angles * (180.0 / std::f64::consts::PI);
    let mut changed = false;
    ui.horizontal(|ui| {
        ui.label(label);
        for (i, axis) in conv.axes.iter().enumerate() {
            ui.label(axis.letter().to_string());
            changed |= ui
                .add(
                    egui::DragValue::new(&mut deg[i])
                        .speed(0.5)
                        .suffix("°")
                        .max_decimals(1),
                )
                .changed();
        }
    });
    if changed {
        *q = conv.to_quat(deg * (std::f64::consts::PI / 180.0));
    }
    changed
}

/// A colour swatch in the current row: which skeleton a control or label is about.
pub fn swatch(ui: &mut egui::Ui, color: [f32; 4]) {
    let (rect, _) = ui.allocate_exact_size(egui::vec2(14.0, 14.0), egui::Sense::hover());
    ui.painter()
        .rect_filled(rect, 3.0, palette::egui_color(color));
}
