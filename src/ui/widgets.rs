//! Small generic controls the demos share: the Euler convention picker (also the F-curve
//! panel's), a row editing an orientation as Euler angles, a colour swatch.

use super::palette;
use crate::rotation::EulerConvention;
use glam::DQuat;

crate::text::table! {
    /// The strings of the shared widgets (this file, the timeline, the F-curve panel, the
    /// track plots, the worker's status line).
    pub TEXT: Strings {
        space_key: "Space", "スペース";
        euler_conv: "Euler {conv}", "オイラー角 {conv}";
        intrinsic: "intrinsic", "内因性";
        extrinsic: "extrinsic", "外因性";
        play: "Play", "再生";
        pause: "Pause", "一時停止";
        speed: "speed", "速度";
        looping: "loop", "ループ";
        euler: "Euler", "オイラー角";
        expmap: "expmap", "expmap";
        euler_and_expmap: "Euler + expmap", "オイラー角 + expmap";
        unwrapped: "unwrapped", "アンラップ";
        unwrapped_hover: "raw: each frame extracted on its own (orientation, jumps at ±180°); unwrapped: made continuous (rotation)",
            "raw: フレームごとに個別に抽出 (姿勢、±180° で跳ぶ); アンラップ: 連続にしたもの (回転)";
        showing: "showing {representation} (E)", "表示: {representation} (E)";
        gimbal_lock_samples: "gimbal lock at {n} samples", "ジンバルロック: {n} サンプル";
        expmap_break: "expmap: no continuous curve at {t} s{more} (near the identity after whole turns, with a new axis)",
            "expmap: {t} 秒{more}で連続なカーブがありません (整数回の回転の後、恒等回転の近くで軸が変わるため)";
        and_more: " and {n} more", " ほか {n} 箇所";
        euler_angles_deg: "Euler angles (°)", "オイラー角 (°)";
        rotvec_deg: "expmap: rotation vector (°)", "expmap: 回転ベクトル (°)";
        euler_channel: "Euler {conv} {axis} ({k}) °", "オイラー角 {conv} {axis} ({k}) °";
        rotvec_channel: "rotation vector {axis} °", "回転ベクトル {axis} °";
        worker_no_thread: "{label}: cannot start a worker thread: {error}", "{label}: ワーカースレッドを開始できません: {error}";
        worker_failed: "{label}: the computation failed", "{label}: 計算に失敗しました";
    }
}

/// A combo box of the 24 Euler conventions (`id` keeps two on one screen apart); true if the
/// choice changed.
pub fn convention_picker(ui: &mut egui::Ui, id: &str, conv: &mut EulerConvention) -> bool {
    let before = *conv;
    egui::ComboBox::from_id_salt(id)
        .selected_text(TEXT.euler_conv.fill(&[("conv", conv)]))
        .show_ui(ui, |ui| {
            for c in EulerConvention::ALL {
                let kind = if c.intrinsic {
                    TEXT.intrinsic
                } else {
                    TEXT.extrinsic
                }
                .get();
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
    // The decomposition's rounding noise (1.3×10⁻¹⁴° where an angle is 0) shows as 0.
    let mut deg = (conv.extract(*q).angles * (180.0 / std::f64::consts::PI))
        .map(|d| if d.abs() < 1e-9 { 0.0 } else { d });
    let mut changed = false;
    // Wrapped: three value boxes do not fit beside each other in a narrow panel.
    ui.horizontal_wrapped(|ui| {
        crate::ui::wrap::rich(ui, label);
        for (i, axis) in conv.axes.iter().enumerate() {
            crate::ui::wrap::rich(ui, axis.letter().to_string());
            changed |= ui
                .add(
                    egui::DragValue::new(&mut deg[i])
                        .custom_formatter(crate::ui::widgets::typeset)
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

/// The shortest slider track [`fitted_slider`] puts beside what comes before it or beside its
/// text (points); where that does not fit, the slider starts a new row or its text goes above.
const MIN_TRACK: f32 = 60.0;

/// Adds `slider` with its text `text` and its track shortened so that the track, its value box
/// (as wide as `widest_value` needs) and the text fit in the width `ui` has left: a slider does
/// not wrap, and at egui's fixed track width it runs out of a narrow panel. Where even a
/// `MIN_TRACK` track does not fit beside the text, the text goes on a line of its own above
/// the slider; in a wrapping row, a slider that does not fit after what came before it starts
/// the next row. `slider` comes without [`egui::Slider::text`]: this adds it.
pub fn fitted_slider(
    ui: &mut egui::Ui,
    slider: egui::Slider<'_>,
    text: &str,
    widest_value: &str,
) -> egui::Response {
    let width = |ui: &egui::Ui, s: &str, style: egui::TextStyle| {
        egui::WidgetText::from(s)
            .into_galley(ui, Some(egui::TextWrapMode::Extend), f32::INFINITY, style)
            .size()
            .x
    };
    let spacing = ui.spacing().item_spacing.x;
    let value = (width(ui, widest_value, egui::TextStyle::Button)
        + 2.0 * ui.spacing().button_padding.x)
        .max(ui.spacing().interact_size.x);
    let text_width = if text.is_empty() {
        0.0
    } else {
        width(ui, text, egui::TextStyle::Body) + spacing
    };
    // What the track may take of the rest of the current row (a wrapping row's available
    // width is the whole row's, not what is left of it).
    let room = |ui: &egui::Ui| ui.available_size_before_wrap().x - value - spacing - 2.0;
    let layout = *ui.layout();
    let wrapping = layout.main_wrap && layout.main_dir.is_horizontal();
    if wrapping && room(ui) - text_width < MIN_TRACK {
        ui.end_row();
    }
    let inline = text.is_empty() || room(ui) - text_width >= MIN_TRACK;
    if !inline {
        crate::ui::wrap::rich(ui, text);
        if wrapping {
            ui.end_row();
        }
    }
    // At most twice egui's own width: a longer track gains nothing and shows more decimals
    // than `widest_value` has.
    let track = (room(ui) - if inline { text_width } else { 0.0 })
        .min(2.0 * ui.spacing().slider_width)
        .max(24.0);
    let slider = if inline && !text.is_empty() {
        slider.text(text)
    } else {
        slider
    };
    ui.scope(|ui| {
        ui.spacing_mut().slider_width = track;
        ui.add(slider)
    })
    .inner
}

/// A colour swatch in the current row: which skeleton a control or label is about.
pub fn swatch(ui: &mut egui::Ui, color: [f32; 4]) {
    let (rect, _) = ui.allocate_exact_size(egui::vec2(14.0, 14.0), egui::Sense::hover());
    ui.painter()
        .rect_filled(rect, 3.0, palette::egui_color(color));
}

/// A swatch and its label, the label wrapped in the width left beside the swatch (in a
/// wrapping row a label wider than that would go onto a row of its own, away from its swatch).
pub fn legend_row(
    ui: &mut egui::Ui,
    color: [f32; 4],
    text: impl Into<egui::WidgetText>,
) -> egui::Response {
    ui.horizontal_top(|ui| {
        swatch(ui, color);
        ui.vertical(|ui| crate::ui::wrap::wrapped(ui, text)).inner
    })
    .inner
}

/// The text of a slider's or drag value's number: [`crate::readout::format_number`], the one
/// formatter (at most four significant digits, never "-0"), for `custom_formatter`.
pub fn typeset(value: f64, _decimals: std::ops::RangeInclusive<usize>) -> String {
    crate::readout::format_number(value)
}
