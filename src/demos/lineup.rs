//! What the smoothing and compression demos share: the clip they work on ([`WorkingClip`]: the
//! built-in dance, a file from the command line or one dropped on the window) and the line-up
//! of skeletons ([`Lineup`]): the original in grey, the Euler result in red, the expmap result
//! in blue (quaternion components in green when asked), side by side or overlaid. Their heavy
//! library calls run on a [`crate::ui::worker::Worker`].

use crate::anim::curves::Space;
use crate::anim::fk;
use crate::anim::measure::CM_PER_CMU_UNIT;
use crate::mocap::{Clip, Motion, Skeleton, Wrap, procedural};
use crate::render::{DrawData, OrbitCamera, Ray};
use crate::ui::Timeline;
use crate::ui::palette;
use glam::Vec3;
use std::sync::Arc;

crate::text::table! {
    /// What the smoothing and compression demos share: the working clip's panel, the line-up's
    /// switches, the F-curves' title.
    pub(crate) TEXT: Strings {
        builtin_dance_name: "dance (built-in)", "ダンス (内蔵)";
        clip_info: "{name}: {joints} joints, {frames} frames, {hz} Hz",
            "{name}: 関節 {joints} 個、{frames} フレーム、{hz} Hz";
        builtin_dance: "built-in dance", "内蔵のダンス";
        or_drop: "or drop a .bvh / .amc", "または .bvh / .amc をドロップ";
        cm_per_unit: "cm per unit", "単位あたりの cm";
        cm_per_unit_hover: "CMU files and the built-in clips: 2.54/0.45 = 5.644 cm (ASF units); a file in cm: 1; in metres: 100",
            "CMU のファイルと内蔵クリップ: 2.54/0.45 = 5.644 cm (ASF の単位)。cm のファイル: 1、メートルのファイル: 100";
        unit_cmu: "CMU", "CMU";
        unit_cm: "cm", "cm";
        unit_m: "m", "m";
        side_by_side: "side by side", "横に並べる";
        overlaid: "overlaid", "重ねる";
        joint_hover: "joint of the F-curves: pick one, or click it in 3D",
            "F カーブを表示する関節: ここで選ぶか、3D でクリック";
        local_rotation: "{joint} · local rotation", "{joint} · ローカル回転";
        original: "original", "元の動き";
        key_next_plot: "next plot (on stage, one at a time)", "次のグラフ (ステージでは 1 つずつ表示)";
        plot_of: "plot {i} of {n} (P: next)", "グラフ {i}/{n} (P で次へ)";
    }
}

/// The key that steps a [`PlotStep`].
pub const NEXT_PLOT: super::demo::DemoKey =
    super::demo::DemoKey::new(&[egui::Key::P], TEXT.key_next_plot);

/// Which of a bottom panel's plots shows on stage, where the panel shows one at a time across
/// its width: a row of small plots cannot be read from the back of a hall. [`NEXT_PLOT`]
/// steps it; off stage every plot shows.
#[derive(Clone, Copy, Debug, Default)]
pub struct PlotStep(usize);

impl PlotStep {
    /// The next plot (after the last, the first).
    pub fn step(&mut self) {
        self.0 = self.0.wrapping_add(1);
    }

    /// On stage, which of `n` plots to show, its place written above it; off stage `None`.
    pub fn shown(
        &self,
        ui: &mut egui::Ui,
        shared: &super::demo::Shared,
        n: usize,
    ) -> Option<usize> {
        if !shared.stage || n == 0 {
            return None;
        }
        let i = self.0 % n;
        crate::ui::wrap::small(ui, TEXT.plot_of.fill(&[("i", &(i + 1)), ("n", &n)]));
        Some(i)
    }
}

/// The clip a demo works on and the length unit its errors are reported in.
#[derive(Clone, Debug)]
pub struct WorkingClip {
    /// Skeleton and clip, shared with worker threads.
    pub motion: Arc<Motion>,
    /// File name; `None` for the built-in dance (its name is shown in the current language).
    pub name: Option<String>,
    /// Centimetres per file length unit (see [`crate::anim::measure`]).
    pub cm_per_unit: f64,
    /// Bumped whenever the clip changes, so results of an old clip are recognised.
    pub generation: u64,
}

impl WorkingClip {
    /// The built-in dance (it spins past ±180°, which is what makes raw Euler filtering fail),
    /// in CMU units.
    pub fn builtin() -> Self {
        Self {
            motion: Arc::new(procedural::dance()),
            name: None,
            cm_per_unit: CM_PER_CMU_UNIT,
            generation: 0,
        }
    }

    /// Switches to `motion`; the length unit stays what it was (CMU by default).
    pub fn replace(&mut self, motion: &Motion, name: &str) {
        self.motion = Arc::new(motion.clone());
        self.name = Some(name.to_string());
        self.generation += 1;
    }

    /// The clip's name as shown.
    pub fn display_name(&self) -> &str {
        self.name
            .as_deref()
            .unwrap_or_else(|| TEXT.builtin_dance_name.get())
    }

    /// The clip's name and size, the length unit (editable: CMU, cm, m or any factor) and a
    /// way back to the built-in dance.
    /// Returns true when the clip changed (the built-in dance was picked), so the demo resets
    /// what it computed from the old one.
    pub fn ui(&mut self, ui: &mut egui::Ui) -> bool {
        let generation = self.generation;
        let clip = &self.motion.clip;
        crate::ui::wrap::rich(
            ui,
            TEXT.clip_info.fill(&[
                ("name", &self.display_name()),
                ("joints", &self.motion.skeleton.joint_count()),
                ("frames", &clip.frame_count()),
                (
                    "hz",
                    &crate::readout::format_number(f64::from(1.0 / clip.frame_time_secs())),
                ),
            ]),
        );
        ui.horizontal_wrapped(|ui| {
            if ui.small_button(TEXT.builtin_dance.get()).clicked() {
                let builtin = WorkingClip::builtin();
                self.motion = builtin.motion;
                self.name = None;
                self.generation += 1;
            }
            crate::ui::wrap::rich(ui, TEXT.or_drop.get());
        });
        ui.horizontal_wrapped(|ui| {
            crate::ui::wrap::rich(ui, TEXT.cm_per_unit.get());
            ui.add(
                egui::DragValue::new(&mut self.cm_per_unit)
                    .custom_formatter(crate::ui::widgets::typeset)
                    .range(1e-3..=1e4)
                    .speed(0.01)
                    .max_decimals(4),
            )
            .on_hover_text(TEXT.cm_per_unit_hover.get());
            for (label, cm) in [
                (TEXT.unit_cmu, CM_PER_CMU_UNIT),
                (TEXT.unit_cm, 1.0),
                (TEXT.unit_m, 100.0),
            ] {
                if ui.small_button(label.get()).clicked() {
                    self.cm_per_unit = cm;
                }
            }
        });
        self.generation != generation
    }
}

/// The line-up's colour of a result in `space`: red raw Euler, pink unwrapped Euler, blue
/// expmap, green quaternion.
pub fn space_color(space: Space) -> [f32; 4] {
    match space {
        Space::Euler => palette::EULER_RED,
        Space::EulerUnwrapped => palette::EULER_UNWRAPPED_PINK,
        Space::Expmap => palette::EXPMAP_FILTERED_BLUE,
        Space::Quat => palette::QUAT_GREEN,
    }
}

/// Side by side (the default) or on top of each other.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum Layout {
    /// Each skeleton in its own slot along x, a body height apart.
    #[default]
    SideBySide,
    /// All at the same place: the original thin and grey, the results translucent around it.
    Overlaid,
}

/// The width of each figure's share of a line-up side by side, in body heights: a dancer with
/// arms out fits it, and four shares across a 16:9 view leave each figure over two fifths of
/// the view's height.
const SPACING: f32 = 0.8;

/// Alpha of a result drawn over the original, and of a placeholder while computing.
const OVERLAY_ALPHA: f32 = 0.5;
const PLACEHOLDER_ALPHA: f32 = 0.18;

/// Skeletons posed from several clips of one motion's skeleton, placed side by side or
/// overlaid, with their common playback and the joint whose F-curves are shown.
#[derive(Clone, Debug)]
pub struct Lineup {
    parents: Vec<Option<usize>>,
    joints: usize,
    joint_radius: f32,
    spacing: f32,
    /// Side by side or overlaid.
    pub layout: Layout,
    /// Playback of every clip in the line-up.
    pub timeline: Timeline,
    /// The joint of the F-curves (highlighted in 3D).
    pub selected: usize,
    figures: Vec<(Vec<Vec3>, [f32; 4])>,
    /// The box the original stays in over every frame in place, its root moved back over the
    /// origin ([`Lineup::extent`]).
    clip_box: Option<(Vec3, Vec3)>,
    /// Where the original's root is now, on the ground ([`Lineup::follow`]).
    root: Vec3,
}

impl Lineup {
    /// A line-up for `motion`, side by side, playing from 0, hips selected.
    pub fn new(motion: &Motion) -> Self {
        let skeleton = &motion.skeleton;
        let height = skeleton.body_height();
        let clip_box = fk::clip_box(skeleton, &motion.clip, true);
        Self {
            timeline: Timeline::new(motion.clip.duration_secs()),
            selected: 0,
            parents: skeleton.point_parents(),
            joints: skeleton.joint_count(),
            joint_radius: height * palette::JOINT_RADIUS_FACTOR,
            spacing: height * SPACING,
            layout: Layout::default(),
            figures: Vec::new(),
            clip_box,
            root: Vec3::ZERO,
        }
    }

    /// A line-up for a new motion, in the same layout.
    pub fn reset(&mut self, motion: &Motion) {
        *self = Self {
            layout: self.layout,
            ..Self::new(motion)
        };
    }

    /// Advances playback by `dt_secs` and poses every clip there (looping): slot i gets
    /// `clips[i]` in its colour, or, for `None` (a result still being computed), `placeholder`
    /// as a faint ghost.
    pub fn advance_and_pose(
        &mut self,
        dt_secs: f32,
        skeleton: &Skeleton,
        clips: &[(Option<&Clip>, [f32; 4])],
        placeholder: &Clip,
    ) {
        self.timeline.advance(dt_secs);
        let time_secs = self.timeline.time_secs;
        let n = clips.len();
        let (layout, spacing) = (self.layout, self.spacing);
        let slot = move |i: usize| match layout {
            Layout::SideBySide => {
                OrbitCamera::first_right() * spacing * (i as f32 - (n as f32 - 1.0) / 2.0)
            }
            Layout::Overlaid => Vec3::ZERO,
        };
        self.figures = clips
            .iter()
            .enumerate()
            .map(|(i, &(clip, color))| {
                let (clip, color) = match clip {
                    Some(c) => (c, color),
                    None => (
                        placeholder,
                        [color[0], color[1], color[2], PLACEHOLDER_ALPHA],
                    ),
                };
                let pose = clip.sample(time_secs, Wrap::Loop);
                let pose = pose.view();
                let offset = slot(i);
                let positions = fk::world_positions(skeleton, pose)
                    .into_iter()
                    .map(|p| p + offset)
                    .collect();
                (positions, color)
            })
            .collect();
        let root = self
            .figures
            .first()
            .and_then(|(p, _)| p.first())
            .map_or(Vec3::ZERO, |r| *r - slot(0));
        self.root = Vec3::new(root.x, 0.0, root.z);
    }

    /// [`crate::demos::Demo::follow`]: the original's root, on the ground (every figure
    /// travels with it).
    pub fn follow(&self) -> Option<Vec3> {
        self.clip_box.map(|_| self.root)
    }

    /// Draws the posed skeletons, the selected joint highlighted, with a ground grid.
    pub fn draw(&self, draw: &mut DrawData) {
        let selected = Some(self.selected);
        draw.grid_spacing = Some(self.spacing / 3.0);
        for (i, (positions, color)) in self.figures.iter().enumerate() {
            let overlaid = self.layout == Layout::Overlaid;
            let (color, radius) = match (overlaid, i) {
                (true, 0) => (*color, self.joint_radius * 0.6),
                (true, _) => (
                    [color[0], color[1], color[2], color[3].min(OVERLAY_ALPHA)],
                    self.joint_radius,
                ),
                (false, _) => (*color, self.joint_radius),
            };
            draw.skeleton(positions, &self.parents, color, radius, selected);
        }
    }

    /// [`crate::demos::Demo::extent`]: one skeleton over every frame in place, in the line-up's
    /// middle where it is now; [`Lineup::across`] holds the rest of the line.
    pub fn extent(&self) -> Option<(Vec3, f32)> {
        let (lo, hi) = self.clip_box?;
        Some(super::scene::sphere_within(
            (lo + self.root, hi + self.root),
            self.joint_radius,
        ))
    }

    /// [`crate::demos::Demo::across`]: half the line-up's width, each figure given a share of
    /// `SPACING` (overlaid, the sphere alone frames it).
    pub fn across(&self) -> f32 {
        match self.layout {
            Layout::SideBySide if self.clip_box.is_some() => {
                self.spacing * self.figures.len() as f32 / 2.0
            }
            _ => 0.0,
        }
    }

    /// Selects the joint (of any skeleton) under `ray`, if there is one.
    pub fn select_at(&mut self, ray: Ray) {
        let joints: Vec<Vec3> = self
            .figures
            .iter()
            .flat_map(|(p, _)| p[..self.joints.min(p.len())].iter().copied())
            .collect();
        if let Some(i) = ray.pick_nearest(&joints, self.joint_radius * 1.8) {
            self.selected = i % self.joints.max(1);
        }
    }

    /// The selected joint, within `skeleton`.
    pub fn joint(&self, skeleton: &Skeleton) -> usize {
        self.selected.min(skeleton.joint_count().saturating_sub(1))
    }

    /// The layout switch and the joint whose F-curves are shown, in one row.
    pub fn ui(&mut self, ui: &mut egui::Ui, skeleton: &Skeleton) {
        let selected = &mut self.selected;
        ui.horizontal_wrapped(|ui| {
            ui.selectable_value(
                &mut self.layout,
                Layout::SideBySide,
                TEXT.side_by_side.get(),
            );
            ui.selectable_value(&mut self.layout, Layout::Overlaid, TEXT.overlaid.get());
            ui.separator();
            joint_list(ui, skeleton, selected);
        })
        .response
        .on_hover_text(TEXT.joint_hover.get());
    }
}

/// The joint list: pick one to show its F-curves (or click it in 3D).
fn joint_list(ui: &mut egui::Ui, skeleton: &Skeleton, selected: &mut usize) {
    egui::ComboBox::from_id_salt("joint")
        .selected_text(
            skeleton
                .joints
                .get(*selected)
                .map_or("", |j| j.name.as_str()),
        )
        .height(400.0)
        .show_ui(ui, |ui| {
            for (i, joint) in skeleton.joints.iter().enumerate() {
                ui.selectable_value(selected, i, &joint.name);
            }
        });
}

/// A slider row that fits the width it is given at any UI scale and language: `label` first,
/// then the slider beside it, or on the next line where the row is too narrow; its track as
/// wide as the row leaves beside a value box of about `value_width` points.
pub fn slider_row(
    ui: &mut egui::Ui,
    label: &str,
    value_width: f32,
    slider: impl FnOnce(&mut egui::Ui) -> egui::Response,
) -> egui::Response {
    ui.horizontal_wrapped(|ui| {
        crate::ui::wrap::rich(ui, label);
        let spacing = ui.spacing().item_spacing.x;
        let track = |available: f32| available - value_width - 2.0 * spacing;
        // What is left of this row (a wrapping layout's available width is a whole row's).
        let mut width = track(ui.available_size_before_wrap().x);
        if width < 80.0 {
            ui.end_row();
            width = track(ui.available_size_before_wrap().x);
        }
        ui.spacing_mut().slider_width = width.clamp(40.0, 240.0);
        slider(ui)
    })
    .inner
}
