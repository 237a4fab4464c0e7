//! Small generic controls the demos share: the Euler convention picker (also the F-curve
//! panel's), a row editing an orientation as Euler angles, a colour swatch.

use super::palette;
use crate::rotation::EulerConvention;
use glam::DQuat;

crate::text::table! {
    /// The strings of the shared widgets (this file, the timeline, the F-curve panel, the
    /// track plots, the worker's status line).
    pub TEXT: Strings {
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
