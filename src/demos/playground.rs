//! `playground`: one orientation in every representation at once. Edit any of them (Euler in
//! any of the 24 conventions, quaternion, axis-angle, rotation vector, half-angle log, matrix)
//! and the others follow. The gimbal gizmo shows the Euler rings; as the middle angle nears its
//! singular value the first and third rings line up and the lock indicator lights, and the
//! wiggle control moves slider 1, then slider 3: near the lock both turn the bunny the same way.
//!
//! Beside it the talk's trade-off table ([`crate::rotation::tradeoffs::TABLE`]) with nanoseconds
//! measured live when the demo is built, with the operations of `benches/rotation.rs`.
//!
//! The global switch (E) picks the 3D gizmo: Euler shows the gimbal rings, expmap the rotation
//! vector as an arrow (axis × angle), both shows both.

use super::demo::{Demo, DemoKey, Entry, Kind, Shared};
use super::scene::CENTRE;
use super::script::{Act, Script, at};
use crate::mocap::procedural::Builtin;
use crate::readout::Readout;
use crate::render::DrawData;
use crate::rotation::euler::LOCK_WARN_DEG;
use crate::rotation::tradeoffs::{Cost, Describes, TABLE};
use crate::rotation::{Axis, AxisAngle, EulerConvention, LogQuat, RotVec};
use crate::text::Tr;
use crate::ui::palette::BUNNY;
use crate::ui::palette::{self, AXIS_COLORS, EXPMAP_WHITE, SELECTED};
use crate::ui::placed;
use crate::ui::widgets::fitted_slider;
use glam::{DMat3, DQuat, DVec3};
use std::hint::black_box;
use std::time::Instant;

crate::text::table! {
    /// The `playground` demo's strings (crate::text).
    pub(crate) TEXT: Strings {
        title: "Playground: every representation", "プレイグラウンド: すべての表現";
        claim: "Every representation has its trade-offs; Euler angles lock when the middle angle reaches ±90°.",
            "どの表現にも得失がある: オイラー角は中央の角が ±90° になるとジンバルロックする。";
        speaker_notes: "Drag the middle angle to ±90° and point at the headline: the outer axes line up. The table beside it is the talk's comparison with kaiten's own figures. Caveat: the lock is in the numbers, not in the orientation.",
            "中央の角を ±90° までドラッグし、見出しの数値を示す: 外側の 2 軸が一直線に並ぶ。横の表は講演の比較表に kaiten の計測値を添えたもの。注意: ロックは数値の問題で、姿勢の問題ではない。";
        key_gimbal: "middle angle to gimbal lock", "中間の角度をジンバルロックへ";
        key_wiggle: "wiggle slider 1 then 3", "スライダー 1、次に 3 を揺らす";
        key_table: "trade-off table", "トレードオフ表";
        heading: "Every representation", "すべての表現";
        intro: "Edit any of them; the others follow.", "どれを編集しても、ほかが追従します。";
        deg: "deg", "度";
        rad: "rad", "rad";
        quaternion: "Quaternion (x, y, z, w)", "クォータニオン (x, y, z, w)";
        quat_length: "|q| as typed: {n} (normalised for use)", "入力した |q|: {n} (使うときに正規化)";
        axis_angle: "Axis-angle", "軸角";
        angle: "angle", "角度";
        rotation_vector: "Rotation vector (axis × angle)", "回転ベクトル (軸 × 角度)";
        half_angle_log: "Quaternion log: half the rotation vector", "クォータニオンの対数 (回転ベクトルの半分)";
        matrix: "Matrix (rows)", "回転行列 (行ごと)";
        matrix_note: "An edited matrix is re-orthonormalised (nearest rotation).",
            "編集した行列は再び正規直交化されます (最も近い回転)。";
        locked: "GIMBAL LOCK: sliders 1 and 3 turn the same axis", "ジンバルロック: スライダー 1 と 3 が同じ軸で回ります";
        not_locked: "no gimbal lock", "ジンバルロックなし";
        to_lock: "Middle angle to lock (G)", "中間の角度をロックへ (G)";
        wiggle: "wiggle 1 then 3 (W)", "1、次に 3 を揺らす (W)";
        wiggling: "wiggling slider {k} ({axis}) by ±{deg}°", "スライダー {k} ({axis}) を ±{deg}° 揺らしています";
        show_table: "Trade-off table (T)", "トレードオフ表 (T)";
        col_describes: "describes", "表すもの";
        col_floats: "floats", "float 数";
        col_compose: "compose", "合成";
        col_rotate: "rotate v", "ベクトル回転";
        orientation: "orientation", "姿勢";
        rotation: "rotation", "回転";
        cost_exact: "{m} mul + {a} add", "乗算 {m} + 加算 {a}";
        cost_approx: "{a} add (approx.)", "加算 {a} (近似)";
        cost_via: "via quaternion", "クォータニオン経由";
        table_note: "ns: kaiten's own, measured live when this demo was built ({arch} {profile} build, median of {rounds} rounds × {inputs} f64 operations, {ms} ms in all); the same operations as benches/rotation.rs.",
            "ns: kaiten 自身の値。このデモの生成時にその場で計測 ({arch} {profile} ビルド、{inputs} 回の f64 演算 × {rounds} ラウンドの中央値、計 {ms} ms)。benches/rotation.rs と同じ演算です。";
        interpolation_line: "{name}: interpolation {how}", "{name}: 補間は{how}";
        name_matrix: "matrix", "回転行列";
        name_quaternion: "quaternion", "クォータニオン";
        name_euler: "Euler angles", "オイラー角";
        name_axis_angle: "axis-angle", "軸角";
        name_expmap: "expmap", "expmap";
        interp_matrix: "poor (needs re-orthonormalising)", "不向き (再正規直交化が必要)";
        interp_quaternion: "exact (SLERP)", "厳密 (SLERP)";
        interp_euler: "poor (order-dependent, gimbal lock)", "不向き (回転順序に依存、ジンバルロック)";
        interp_axis_angle: "poor", "不向き";
        interp_expmap: "approximate (3 additions)", "近似 (加算 3 回)";
        middle_angle: "Euler {conv} middle angle", "オイラー角 {conv} の中間の角度";
        outer_apart: "axes of sliders 1 and 3 apart", "スライダー 1 と 3 の軸のなす角";
        rotation_angle: "rotation angle", "回転角";
    }
}

/// The playground demo in the talk's registry.
pub const ENTRY: Entry = Entry {
    id: "playground",
    title: TEXT.title,
    kind: Kind::Demo { claim: TEXT.claim },
    notes: TEXT.speaker_notes,
    minutes: 3.0,
    claims: &[],
    clip: Builtin::Dance,
    keys: KEYS,
    script: SCRIPT,
    build: || Box::new(Playground::new()),
    strings: || TEXT.entries(),
};
/// The performance: the wiggle first (every representation agrees), then the gimbal lock
/// (Euler's edge), then the trade-off table.
const SCRIPT: Script = Script {
    secs: 14.0,
    steps: &[
        at(0.5, Act::Key(egui::Key::W)),
        at(5.0, Act::Key(egui::Key::G)),
        at(10.0, Act::Key(egui::Key::T)),
    ],
};

/// The keys this demo takes.
const KEYS: &[DemoKey] = &[
    DemoKey::new(&[egui::Key::G], TEXT.key_gimbal),
    DemoKey::new(&[egui::Key::W], TEXT.key_wiggle),
    DemoKey::new(&[egui::Key::T], TEXT.key_table),
];

/// The names of the rows of [`TABLE`], in its order (its own `name`s, in both languages: a
/// test checks the English against the table).
const ROW_NAMES: [Tr; 5] = [
    TEXT.name_matrix,
    TEXT.name_quaternion,
    TEXT.name_euler,
    TEXT.name_axis_angle,
    TEXT.name_expmap,
];

/// The rows' `interpolation` texts of [`TABLE`], in both languages (checked like
/// [`ROW_NAMES`]).
const ROW_INTERPOLATION: [Tr; 5] = [
    TEXT.interp_matrix,
    TEXT.interp_quaternion,
    TEXT.interp_euler,
    TEXT.interp_axis_angle,
    TEXT.interp_expmap,
];

/// The convention the playground opens in.
const XYZ: EulerConvention = EulerConvention::intrinsic([Axis::X, Axis::Y, Axis::Z]);
/// Amplitude of the wiggle (degrees) and the time each slider wiggles (seconds).
const WIGGLE_DEG: f64 = 20.0;
const WIGGLE_SECS: f64 = 1.5;
/// Inputs per timed round and rounds per operation at start-up (the median is shown).
const TIMING_INPUTS: usize = 512;
const TIMING_ROUNDS: usize = 9;

/// Which editor changed the orientation (the others are refreshed from it).
#[derive(Clone, Copy, PartialEq, Eq)]
enum Edited {
    Euler,
    Quat,
    AxisAngle,
    RotVec,
    Log,
    Matrix,
}

/// Median nanoseconds per operation measured at start-up, per row of [`TABLE`].
#[derive(Clone, Debug, PartialEq)]
pub struct Measured {
    /// Composing two rotations (Euler and axis-angle via quaternions, expmap by adding logs).
    pub compose_ns: [f64; 5],
    /// Rotating a vector (all but matrix and quaternion via a quaternion).
    pub rotate_ns: [f64; 5],
    /// Wall time the whole measurement took.
    pub total_ms: f64,
}

/// Median ns per call of `op` over the pairs `(a[i], b[i])`.
fn time_ns<A: Copy, B: Copy, R>(a: &[A], b: &[B], op: impl Fn(A, B) -> R) -> f64 {
    let mut rounds: Vec<f64> = (0..TIMING_ROUNDS)
        .map(|_| {
            let start = Instant::now();
            for (&x, &y) in black_box(a).iter().zip(black_box(b)) {
                black_box(op(x, y));
            }
            start.elapsed().as_secs_f64() * 1e9 / a.len() as f64
        })
        .collect();
    rounds.sort_by(f64::total_cmp);
    rounds[rounds.len() / 2]
}

impl Measured {
    /// Times the operations of `benches/rotation.rs` (f64, Euler ZXY) on fixed inputs.
    pub fn now() -> Self {
        let start = Instant::now();
        let conv: EulerConvention = EulerConvention::intrinsic([Axis::Z, Axis::X, Axis::Y]);
        let qa: Vec<DQuat> = (0..TIMING_INPUTS)
            .map(|i| XYZ.to_quat(DVec3::new(0.37, 0.71, 1.13) * (i as f64 + 1.0)))
            .collect();
        let qb: Vec<DQuat> = qa
            .iter()
            .map(|q| q.conjugate() * DQuat::from_rotation_y(0.3))
            .collect();
        let v: Vec<DVec3> = qa.iter().map(|q| *q * DVec3::X).collect();
        let m = |qs: &[DQuat]| qs.iter().map(|&q| DMat3::from_quat(q)).collect::<Vec<_>>();
        let e = |qs: &[DQuat]| {
            qs.iter()
                .map(|&q| conv.extract(q).angles)
                .collect::<Vec<_>>()
        };
        let aa = |qs: &[DQuat]| {
            qs.iter()
                .map(|&q| AxisAngle::from_quat(q))
                .collect::<Vec<_>>()
        };
        let l = |qs: &[DQuat]| {
            qs.iter()
                .map(|&q| LogQuat::from_orientation(q))
                .collect::<Vec<_>>()
        };
        let (ma, mb, ea, eb, aa_a, aa_b, la, lb) = (
            m(&qa),
            m(&qb),
            e(&qa),
            e(&qb),
            aa(&qa),
            aa(&qb),
            l(&qa),
            l(&qb),
        );
        let compose_ns = [
            time_ns(&ma, &mb, |a, b| a * b),
            time_ns(&qa, &qb, |a, b| a * b),
            time_ns(&ea, &eb, |a, b| {
                conv.extract(conv.to_quat(a) * conv.to_quat(b)).angles
            }),
            time_ns(&aa_a, &aa_b, |a, b| {
                AxisAngle::from_quat(a.to_quat() * b.to_quat())
            }),
            time_ns(&la, &lb, |a, b| LogQuat(a.0 + b.0)),
        ];
        let rotate_ns = [
            time_ns(&ma, &v, |m, x| m * x),
            time_ns(&qa, &v, |q, x| q * x),
            time_ns(&ea, &v, |e, x| conv.to_quat(e) * x),
            time_ns(&aa_a, &v, |a, x| a.to_quat() * x),
            time_ns(&la, &v, |l, x| l.to_quat() * x),
        ];
        Self {
            compose_ns,
            rotate_ns,
            total_ms: start.elapsed().as_secs_f64() * 1e3,
        }
    }
}

/// The talk's words for a cost.
fn cost_text(cost: Cost) -> String {
    match cost {
        Cost::Exact { multiplies, adds } => {
            TEXT.cost_exact.fill(&[("m", &multiplies), ("a", &adds)])
        }
        Cost::Approximate { adds } => TEXT.cost_approx.fill(&[("a", &adds)]),
        Cost::ViaOtherForm => TEXT.cost_via.get().into(),
    }
}

/// The playground demo.
pub struct Playground {
    /// The orientation every editor shows (the quaternion as edited, sign kept).
    q: DQuat,
    conv: EulerConvention,
    degrees: bool,
    /// Editor state: each editor keeps its own numbers while it is being dragged.
    euler: DVec3,
    quat: DQuat,
    axis: DVec3,
    angle: f64,
    rotvec: DVec3,
    log: DVec3,
    matrix: DMat3,
    wiggle: bool,
    wiggle_secs: f64,
    show_table: bool,
    measured: Measured,
}

impl Default for Playground {
    fn default() -> Self {
        Self::new()
    }
}

impl Playground {
    /// Euler XYZ (30°, 60°, 20°) in degrees, the table closed (T opens it); times the table's
    /// operations once.
    pub fn new() -> Self {
        let euler = DVec3::new(30.0, 60.0, 20.0) * (std::f64::consts::PI / 180.0);
        let mut p = Self {
            q: DQuat::IDENTITY,
            conv: XYZ,
            degrees: true,
            euler,
            quat: DQuat::IDENTITY,
            axis: DVec3::X,
            angle: 0.0,
            rotvec: DVec3::ZERO,
            log: DVec3::ZERO,
            matrix: DMat3::IDENTITY,
            wiggle: false,
            wiggle_secs: 0.0,
            show_table: false,
            measured: Measured::now(),
        };
        p.set(XYZ.to_quat(euler), Edited::Euler);
        p
    }

    /// The figures the table shows.
    pub fn measured(&self) -> &Measured {
        &self.measured
    }

    /// The orientation on show (without the wiggle).
    pub fn orientation(&self) -> DQuat {
        self.q
    }

    /// Sets the Euler angles (radians) in `conv`, as the Euler editor does.
    pub fn set_euler(&mut self, conv: EulerConvention, angles: DVec3) {
        self.conv = conv;
        self.euler = angles;
        self.set(conv.to_quat(angles), Edited::Euler);
    }

    /// Sets the quaternion, as its editor does.
    pub fn set_quat(&mut self, q: DQuat) {
        self.quat = q;
        self.set(q.normalize(), Edited::Quat);
    }

    /// Turns the wiggle on or off.
    pub fn set_wiggle(&mut self, on: bool) {
        self.wiggle = on;
        self.wiggle_secs = 0.0;
    }

    /// Stores `q` and refreshes every editor but `source`.
    fn set(&mut self, q: DQuat, source: Edited) {
        if !q.is_finite() {
            return;
        }
        self.q = q;
        if source != Edited::Euler {
            self.euler = self.conv.extract(q).angles;
        }
        if source != Edited::Quat {
            self.quat = q;
        }
        if source != Edited::AxisAngle {
            let aa = AxisAngle::from_quat(q);
            (self.axis, self.angle) = (aa.axis, aa.angle);
        }
        if source != Edited::RotVec {
            self.rotvec = RotVec::from_quat(q).0;
        }
        if source != Edited::Log {
            self.log = LogQuat::from_orientation(q).0;
        }
        if source != Edited::Matrix {
            self.matrix = DMat3::from_quat(q);
        }
    }

    /// Index of the slider being wiggled (0 or 2) and its offset in radians.
    fn wiggle_offset(&self) -> (usize, f64) {
        let segment = (self.wiggle_secs / WIGGLE_SECS) as usize;
        let phase = self.wiggle_secs / WIGGLE_SECS - segment as f64;
        let offset = WIGGLE_DEG.to_radians() * (phase * std::f64::consts::TAU).sin();
        (if segment.is_multiple_of(2) { 0 } else { 2 }, offset)
    }

    /// The Euler angles on show: the editor's, plus the wiggle.
    fn shown_euler(&self) -> DVec3 {
        let mut angles = self.euler;
        if self.wiggle {
            let (k, offset) = self.wiggle_offset();
            angles[k] += offset;
        }
        angles
    }

    /// The world-space axis about which slider `k` turns the bunny at the current angles.
    fn slider_axis(&self, k: usize) -> DVec3 {
        self.conv.turning_axis(self.euler, k)
    }

    /// Angle in degrees between the lines of the axes of sliders 1 and 3: 0 means gimbal lock
    /// (both sliders turn the bunny the same way).
    pub fn slider_axes_angle_deg(&self) -> f64 {
        self.conv.outer_axes_angle_deg(self.euler)
    }

    fn unit(&self) -> (f64, &'static str) {
        if self.degrees {
            (180.0 / std::f64::consts::PI, "°")
        } else {
            (1.0, " rad")
        }
    }

    /// Drag values for a 3-vector in the current angle unit; true when one changed.
    fn vec3_editor(ui: &mut egui::Ui, v: &mut DVec3, scale: f64, suffix: &str) -> bool {
        let mut changed = false;
        ui.horizontal_wrapped(|ui| {
            for (k, name) in ["x", "y", "z"].iter().enumerate() {
                let mut value = v[k] * scale;
                crate::ui::wrap::rich(ui, *name);
                let r = ui.add(
                    egui::DragValue::new(&mut value)
                        .custom_formatter(crate::ui::widgets::typeset)
                        .speed(0.01 * scale.max(1.0))
                        .max_decimals(3)
                        .suffix(suffix),
                );
                if r.changed() {
                    v[k] = value / scale;
                    changed = true;
                }
            }
        });
        changed
    }

    fn editors_ui(&mut self, ui: &mut egui::Ui) {
        let (scale, suffix) = self.unit();
        ui.horizontal_wrapped(|ui| {
            if crate::ui::widgets::convention_picker(ui, "playground convention", &mut self.conv) {
                self.euler = self.conv.extract(self.q).angles;
            }
            ui.selectable_value(&mut self.degrees, true, TEXT.deg.get());
            ui.selectable_value(&mut self.degrees, false, TEXT.rad.get());
        });
        let mut changed = false;
        for (k, axis) in self.conv.axes.iter().enumerate() {
            let mut value = self.euler[k] * scale;
            let range = std::f64::consts::PI * scale;
            let r = fitted_slider(
                ui,
                egui::Slider::new(&mut value, -range..=range)
                    .custom_formatter(crate::ui::widgets::typeset)
                    .suffix(suffix)
                    .max_decimals(2),
                &format!("{} ({})", axis.letter(), k + 1),
                &format!("−{range:.2}{suffix}"),
            );
            if r.changed() {
                self.euler[k] = value / scale;
                changed = true;
            }
        }
        if changed {
            self.set(self.conv.to_quat(self.euler), Edited::Euler);
        }

        crate::ui::wrap::strong(ui, TEXT.quaternion.get());
        let mut quat = self.quat.to_array();
        let mut changed = false;
        ui.horizontal_wrapped(|ui| {
            for (k, name) in ["x", "y", "z", "w"].iter().enumerate() {
                crate::ui::wrap::rich(ui, *name);
                changed |= ui
                    .add(
                        egui::DragValue::new(&mut quat[k])
                            .custom_formatter(crate::ui::widgets::typeset)
                            .speed(0.005)
                            .max_decimals(4),
                    )
                    .changed();
            }
        });
        if changed && DQuat::from_array(quat).length() > 1e-9 {
            self.quat = DQuat::from_array(quat);
            self.set(self.quat.normalize(), Edited::Quat);
        }
        crate::ui::wrap::rich(
            ui,
            TEXT.quat_length
                .fill(&[("n", &crate::readout::format_number(self.quat.length()))]),
        );

        crate::ui::wrap::strong(ui, TEXT.axis_angle.get());
        let mut axis_changed = Self::vec3_editor(ui, &mut self.axis, 1.0, "");
        let mut angle = self.angle * scale;
        let full_turn = std::f64::consts::TAU * scale;
        axis_changed |= fitted_slider(
            ui,
            egui::Slider::new(&mut angle, 0.0..=full_turn)
                .custom_formatter(crate::ui::widgets::typeset)
                .suffix(suffix),
            TEXT.angle.get(),
            &format!("{full_turn:.3}{suffix}"),
        )
        .changed();
        if axis_changed && let Ok(aa) = AxisAngle::new(self.axis, angle / scale) {
            self.angle = aa.angle;
            self.set(aa.to_quat(), Edited::AxisAngle);
        }

        crate::ui::wrap::strong(ui, TEXT.rotation_vector.get());
        if Self::vec3_editor(ui, &mut self.rotvec, scale, suffix) {
            self.set(RotVec(self.rotvec).to_quat(), Edited::RotVec);
        }
        crate::ui::wrap::strong(ui, TEXT.half_angle_log.get());
        if Self::vec3_editor(ui, &mut self.log, scale, suffix) {
            self.set(LogQuat(self.log).to_quat(), Edited::Log);
        }

        crate::ui::wrap::strong(ui, TEXT.matrix.get());
        let mut changed = false;
        for row in 0..3 {
            ui.horizontal_wrapped(|ui| {
                for col in 0..3 {
                    let mut value = self.matrix.col(col)[row];
                    if ui
                        .add(
                            egui::DragValue::new(&mut value)
                                .custom_formatter(crate::ui::widgets::typeset)
                                .speed(0.005)
                                .max_decimals(3),
                        )
                        .changed()
                    {
                        self.matrix.col_mut(col)[row] = value;
                        changed = true;
                    }
                }
            });
        }
        if changed {
            self.set(nearest_rotation(self.matrix), Edited::Matrix);
        }
        crate::ui::wrap::rich(ui, TEXT.matrix_note.get());
    }

    fn table_ui(&self, ui: &mut egui::Ui) {
        // Seven columns are wider than the panel at most sizes: the table scrolls sideways.
        egui::ScrollArea::horizontal()
            .id_salt("trade-offs scroll")
            .show(ui, |ui| {
                placed::scrolled(ui, [true, false], |ui| {
                    placed::scope(ui, "table: trade-offs", |ui| self.table_grid(ui));
                });
            });
        crate::ui::wrap::rich(
            ui,
            TEXT.table_note.fill(&[
                ("arch", &std::env::consts::ARCH),
                (
                    "profile",
                    &if cfg!(debug_assertions) {
                        "debug"
                    } else {
                        "release"
                    },
                ),
                ("rounds", &TIMING_ROUNDS),
                ("inputs", &TIMING_INPUTS),
                ("ms", &crate::readout::format_number(self.measured.total_ms)),
            ]),
        );
        for (name, how) in ROW_NAMES.iter().zip(ROW_INTERPOLATION) {
            crate::ui::wrap::rich(
                ui,
                TEXT.interpolation_line
                    .fill(&[("name", &name.get()), ("how", &how.get())]),
            );
        }
    }

    fn table_grid(&self, ui: &mut egui::Ui) {
        egui::Grid::new("trade-offs")
            .striped(true)
            .num_columns(7)
            .show(ui, |ui| {
                let headers = [
                    "",
                    TEXT.col_describes.get(),
                    TEXT.col_floats.get(),
                    TEXT.col_compose.get(),
                    "ns",
                    TEXT.col_rotate.get(),
                    "ns",
                ];
                for h in headers {
                    crate::ui::wrap::strong(ui, h);
                }
                ui.end_row();
                for (k, row) in TABLE.iter().enumerate() {
                    crate::ui::wrap::rich(ui, ROW_NAMES[k].get());
                    crate::ui::wrap::rich(
                        ui,
                        match row.describes {
                            Describes::Orientation => TEXT.orientation,
                            Describes::Rotation => TEXT.rotation,
                        }
                        .get(),
                    );
                    crate::ui::wrap::rich(ui, row.floats.to_string());
                    crate::ui::wrap::rich(ui, cost_text(row.compose));
                    ui.monospace(crate::readout::format_number(self.measured.compose_ns[k]));
                    crate::ui::wrap::rich(ui, cost_text(row.rotate_vector));
                    ui.monospace(crate::readout::format_number(self.measured.rotate_ns[k]));
                    ui.end_row();
                }
            });
    }
}

/// The rotation nearest an edited 3×3 matrix (nalgebra's iterative polar projection), as a
/// quaternion.
fn nearest_rotation(m: DMat3) -> DQuat {
    let cols = m.to_cols_array();
    let n = nalgebra::Matrix3::from_column_slice(&cols);
    let r = nalgebra::Rotation3::from_matrix_eps(&n, 1e-12, 100, nalgebra::Rotation3::identity());
    let q = nalgebra::UnitQuaternion::from_rotation_matrix(&r);
    DQuat::from_xyzw(q.i, q.j, q.k, q.w)
}

impl Demo for Playground {
    fn update(&mut self, dt_secs: f32) {
        if self.wiggle {
            self.wiggle_secs = (self.wiggle_secs + f64::from(dt_secs)) % (4.0 * WIGGLE_SECS);
        }
    }

    fn ui(&mut self, ui: &mut egui::Ui, _shared: &Shared) {
        crate::ui::wrap::heading(ui, TEXT.heading.get());
        crate::ui::wrap::rich(ui, TEXT.intro.get());
        self.editors_ui(ui);
        ui.separator();
        let locked = self.slider_axes_angle_deg() < LOCK_WARN_DEG;
        let (color, text) = if locked {
            (palette::LOCK_ORANGE, TEXT.locked)
        } else {
            (palette::QUIET_TEXT, TEXT.not_locked)
        };
        crate::ui::wrap::colored(ui, color, egui::RichText::new(text.get()).strong());
        ui.horizontal_wrapped(|ui| {
            if ui
                .add(egui::Button::new(TEXT.to_lock.get()).wrap())
                .clicked()
            {
                self.key(egui::Key::G);
            }
            ui.checkbox(&mut self.wiggle, TEXT.wiggle.get());
        });
        if self.wiggle {
            let (k, _) = self.wiggle_offset();
            crate::ui::wrap::rich(
                ui,
                TEXT.wiggling.fill(&[
                    ("k", &(k + 1)),
                    ("axis", &self.conv.axes[k].letter()),
                    ("deg", &WIGGLE_DEG),
                ]),
            );
        }
        ui.separator();
        ui.checkbox(&mut self.show_table, TEXT.show_table.get());
        if self.show_table {
            self.table_ui(ui);
        }
    }

    fn scene(&self, draw: &mut DrawData, shared: &Shared) {
        draw.grid_spacing = Some(0.5);
        let q = self.conv.to_quat(self.shown_euler());
        super::scene::bunny(draw, q, CENTRE, BUNNY);
        if shared.representation.shows_euler() {
            super::scene::gimbal(draw, CENTRE, 1.55, self.conv, q);
        }
        if shared.representation.shows_expmap() {
            // The rotation vector drawn at 1 unit per half turn.
            let v = RotVec::from_quat(q).0 / std::f64::consts::PI;
            draw.line(CENTRE, CENTRE + v.as_vec3() * 1.4, EXPMAP_WHITE, 4.0);
        }
        if self.wiggle {
            let (k, _) = self.wiggle_offset();
            let axis = self.slider_axis(k).normalize_or_zero().as_vec3();
            draw.line(CENTRE - axis * 1.9, CENTRE + axis * 1.9, SELECTED, 3.0);
        }
    }

    /// Headlines: the middle Euler angle (in its ring's axis colour) and how far apart the
    /// axes of sliders 1 and 3 are (in the locked rings' colour): 90° and 0° is gimbal lock.
    fn readouts(&self) -> Vec<Readout> {
        let (scale, _) = self.unit();
        let unit = if self.degrees { "°" } else { "rad" };
        vec![
            Readout::quantity(
                "euler-middle-angle",
                TEXT.middle_angle.fill(&[("conv", &self.conv)]),
                self.euler.y * scale,
                unit,
            )
            .headline(AXIS_COLORS[self.conv.axes[1] as usize]),
            Readout::quantity(
                "outer-axes-apart",
                TEXT.outer_apart.get(),
                self.slider_axes_angle_deg(),
                "°",
            )
            .headline(SELECTED),
            Readout::quantity(
                "rotation-angle",
                TEXT.rotation_angle.get(),
                self.angle * scale,
                unit,
            ),
        ]
    }

    fn key(&mut self, key: egui::Key) -> bool {
        match key {
            egui::Key::G => {
                let singular = if self.conv.is_proper() {
                    0.0
                } else {
                    std::f64::consts::FRAC_PI_2
                };
                let mut angles = self.euler;
                angles.y = singular;
                self.set_euler(self.conv, angles);
            }
            egui::Key::W => self.set_wiggle(!self.wiggle),
            egui::Key::T => self.show_table = !self.show_table,
            _ => return false,
        }
        true
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_editor_gives_the_same_orientation() {
        let mut p = Playground::new();
        let q = p.orientation();
        // Each editor's state was refreshed from the Euler edit and maps back to it.
        let back = [
            XYZ.to_quat(p.euler),
            p.quat,
            AxisAngle::new(p.axis, p.angle)
                .expect("unit axis")
                .to_quat(),
            RotVec(p.rotvec).to_quat(),
            LogQuat(p.log).to_quat(),
            DQuat::from_mat3(&p.matrix),
        ];
        for b in back {
            assert!(crate::rotation::quat::angle_between(q, b) < 1e-9);
        }
        // A quaternion edit, unnormalised and negative, changes the Euler editor.
        p.set_quat(DQuat::from_xyzw(0.0, 0.0, -2.0, 0.0));
        assert!(
            (p.euler.z.abs() - std::f64::consts::PI).abs() < 1e-9,
            "{}",
            p.euler
        );
        assert!((p.number("rotation-angle").unwrap() - 180.0).abs() < 1e-9);
    }

    #[test]
    fn the_lock_readout_is_zero_at_ninety_degrees_only() {
        let mut p = Playground::new();
        let open = p.number("outer-axes-apart").unwrap();
        // XYZ at middle 60°: the first and third axes are 30° apart.
        assert!((open - 30.0).abs() < 1e-3, "{open}");
        assert!(p.key(egui::Key::G));
        assert!(p.number("outer-axes-apart").unwrap() < 1e-3);
        assert!((p.number("euler-middle-angle").unwrap() - 90.0).abs() < 1e-9);
        // A proper order locks at 0 instead.
        let zxz: EulerConvention = "ZXZ".parse().expect("valid");
        p.set_euler(zxz, DVec3::new(0.3, 0.8, 0.2));
        assert!(p.number("outer-axes-apart").unwrap() > 40.0);
        p.key(egui::Key::G);
        assert!(p.number("outer-axes-apart").unwrap() < 1e-3);
    }

    #[test]
    fn the_translated_rows_are_the_tables_own_words() {
        for (k, row) in TABLE.iter().enumerate() {
            assert_eq!(ROW_NAMES[k].en, row.name);
            assert_eq!(ROW_INTERPOLATION[k].en, row.interpolation);
        }
    }

    #[test]
    fn the_table_has_a_positive_time_for_every_row() {
        let p = Playground::new();
        let m = p.measured();
        assert!(
            m.compose_ns
                .iter()
                .chain(&m.rotate_ns)
                .all(|&ns| ns > 0.0 && ns.is_finite())
        );
    }
}
