//! `motion`: the plain motion viewer. Plays a clip (a built-in one, `kaiten --bvh FILE`,
//! `--amc FILE --asf FILE`, or a file dropped on the window) with the F-curves of the selected
//! joint (click a joint in 3D or pick it from the list).

use super::demo::{Demo, Entry, Kind, Shared};
use super::script::Script;
use crate::anim::fk;
use crate::mocap::procedural::Builtin;
use crate::mocap::{Motion, Wrap, procedural};
use crate::readout::Readout;
use crate::render::{DrawData, Ray};
use crate::rotation::{Axis, EulerConvention};
use crate::ui::palette::{EXPMAP_WHITE, JOINT_RADIUS_FACTOR};
use crate::ui::{FCurvePanel, Timeline};
use glam::{DQuat, Vec3};

crate::text::table! {
    /// The `motion` demo's strings (crate::text).
    pub(crate) TEXT: Strings {
        title: "Motion viewer", "モーションビューア";
        claim: "Mocap playback is FK: joint rotations in, bone positions and orientations out.",
            "モーションキャプチャの再生は FK: 関節の回転から、ボーンの位置と向きへ。";
        speaker_notes: "Open a CMU file (Ctrl+O) or play the built-in dance; click a joint to see its curves. Its Euler convention is the file's own.",
            "CMU のファイルを開く (Ctrl+O) か、内蔵のダンスを再生。関節をクリックするとそのカーブを表示。オイラー角の順序はファイルのもの。";
        heading: "Motion", "モーション";
        dance: "dance (built-in)", "ダンス (内蔵)";
        walk: "walk 1.4 m/s (built-in)", "歩行 1.4 m/s (内蔵)";
        jump: "jump (built-in)", "ジャンプ (内蔵)";
        info: "{joints} joints, {frames} frames at {hz} Hz", "関節 {joints} 個、{frames} フレーム、{hz} Hz";
        open_hint: "Open a .bvh, .amc (with its .asf) or .obj: drop it on the window.",
            ".bvh、.amc (.asf と一緒に)、.obj を開くには、ウィンドウにドロップする。";
        joint_pick: "Joint (or click one in 3D):", "関節 (3D でクリックしても選べる):";
        local_rotation: "{joint} · local rotation", "{joint} · ローカル回転";
        time: "time", "時刻";
        root_x: "root x", "ルート x";
        root_y: "root y", "ルート y";
        root_z: "root z", "ルート z";
    }
}

/// The motion demo in the talk's registry.
pub const ENTRY: Entry = Entry {
    id: "motion",
    title: TEXT.title,
    kind: Kind::Demo { claim: TEXT.claim },
    notes: TEXT.speaker_notes,
    minutes: 1.0,
    claims: &[],
    clip: Builtin::Dance,
    keys: &[],
    script: SCRIPT,
    build: || Box::new(MotionViewer::new()),
    strings: || TEXT.entries(),
};
/// The performance: the clip plays on its own.
const SCRIPT: Script = Script::still(10.0);

/// A built-in clip: its name and constructor.
type BuiltIn = (crate::text::Tr, fn() -> Motion);

/// The built-in clips.
const BUILT_IN: [BuiltIn; 3] = [
    (TEXT.dance, procedural::dance),
    (TEXT.walk, || procedural::walk(1.4, 0.0)),
    (TEXT.jump, procedural::jump),
];

/// The name of the clip on show: a built-in one's (shown in the current language) or a file's.
#[derive(Clone, Debug, PartialEq)]
enum ClipName {
    /// The built-in clip of this name.
    BuiltIn(crate::text::Tr),
    /// A file (or whatever name it was opened with).
    File(String),
}

impl ClipName {
    fn get(&self) -> &str {
        match self {
            ClipName::BuiltIn(tr) => tr.get(),
            ClipName::File(name) => name,
        }
    }
}

/// The motion viewer.
pub struct MotionViewer {
    motion: Motion,
    name: ClipName,
    /// Bumped whenever `motion` changes, so the F-curve cache notices.
    generation: u64,
    parents: Vec<Option<usize>>,
    joint_radius: f32,
    timeline: Timeline,
    curves: FCurvePanel,
    selected: usize,
    positions: Vec<Vec3>,
    /// [`Demo::extent`]: the clip over every frame.
    extent: Option<(Vec3, f32)>,
}

impl Default for MotionViewer {
    fn default() -> Self {
        Self::new()
    }
}

impl MotionViewer {
    /// Shows the built-in dance; files come in through [`Demo::open_motion`].
    pub fn new() -> Self {
        let (name, build) = BUILT_IN[0];
        let (motion, name) = (build(), ClipName::BuiltIn(name));
        // Replaced by the file's own order in `refresh`; CMU files and the built-in skeleton
        // are intrinsic ZYX ("Zrotation Yrotation Xrotation").
        let zyx = EulerConvention::intrinsic([Axis::Z, Axis::Y, Axis::X]);
        let mut viewer = Self {
            motion,
            name,
            generation: 0,
            parents: Vec::new(),
            joint_radius: 1.0,
            timeline: Timeline::new(1.0),
            curves: FCurvePanel::new(zyx, true),
            selected: 0,
            positions: Vec::new(),
            extent: None,
        };
        viewer.refresh();
        viewer
    }

    /// Switches to another motion.
    fn show(&mut self, motion: Motion, name: ClipName) {
        self.motion = motion;
        self.name = name;
        self.refresh();
    }

    /// Recomputes what depends on the motion and restarts playback.
    fn refresh(&mut self) {
        let skeleton = &self.motion.skeleton;
        self.parents = skeleton.point_parents();
        self.joint_radius = skeleton.body_height() * JOINT_RADIUS_FACTOR;
        // The figure over every frame in place (its root moved back over the origin): the
        // camera follows the root ([`Demo::follow`]), so a clip that travels stays as large.
        self.extent = fk::clip_box(skeleton, &self.motion.clip, true)
            .map(|b| super::scene::sphere_within(b, self.joint_radius));
        self.timeline = Timeline::new(self.motion.clip.duration_secs());
        self.select(0);
        self.generation += 1;
        self.update(0.0);
    }

    /// Selects joint `i`; its curves switch to its own convention,
    /// [`crate::mocap::Skeleton::joint_convention`] (joints of one file may differ: the root is
    /// often ZYX and the rest ZXY; ASF DOF orders are extrinsic); the menu can change that
    /// afterwards.
    fn select(&mut self, i: usize) {
        self.selected = i;
        if i < self.motion.skeleton.joint_count() {
            self.curves.convention = self.motion.skeleton.joint_convention(i);
        }
    }

    fn selected_rotations(&self) -> Vec<DQuat> {
        let clip = &self.motion.clip;
        (0..clip.frame_count())
            .map(|f| clip.frame(f).rotations[self.selected].as_dquat())
            .collect()
    }
}

impl Demo for MotionViewer {
    fn update(&mut self, dt_secs: f32) {
        self.timeline.advance(dt_secs);
        let pose = self.motion.clip.sample(self.timeline.time_secs, Wrap::Loop);
        let pose = pose.view();
        self.positions = fk::world_positions(&self.motion.skeleton, pose);
    }

    fn ui(&mut self, ui: &mut egui::Ui, _shared: &Shared) {
        crate::ui::wrap::heading(ui, TEXT.heading.get());
        crate::ui::wrap::rich(ui, self.name.get());
        crate::ui::wrap::rich(
            ui,
            TEXT.info.fill(&[
                ("joints", &self.motion.skeleton.joint_count()),
                ("frames", &self.motion.clip.frame_count()),
                (
                    "hz",
                    &crate::readout::format_number(f64::from(
                        1.0 / self.motion.clip.frame_time_secs(),
                    )),
                ),
            ]),
        );
        ui.horizontal_wrapped(|ui| {
            for (name, build) in BUILT_IN {
                if ui.small_button(name.get()).clicked() {
                    self.show(build(), ClipName::BuiltIn(name));
                }
            }
        });
        crate::ui::wrap::rich(ui, TEXT.open_hint.get());
        ui.separator();
        crate::ui::wrap::rich(ui, TEXT.joint_pick.get());
        let mut clicked = None;
        egui::ScrollArea::vertical()
            .max_height(ui.available_height() * 0.6)
            .show(ui, |ui| {
                for (i, joint) in self.motion.skeleton.joints.iter().enumerate() {
                    if ui
                        .selectable_label(self.selected == i, &joint.name)
                        .clicked()
                    {
                        clicked = Some(i);
                    }
                }
            });
        if let Some(i) = clicked {
            self.select(i);
        }
    }

    fn bottom_ui(&mut self, ui: &mut egui::Ui, shared: &Shared) {
        let title = TEXT
            .local_rotation
            .fill(&[("joint", &self.motion.skeleton.joints[self.selected].name)]);
        let rotations = self.selected_rotations();
        let key = self.generation << 16 | self.selected as u64;
        let dt_secs = f64::from(self.motion.clip.frame_time_secs());
        let (curves, playhead_secs) = (&mut self.curves, f64::from(self.timeline.time_secs));
        crate::ui::placed::vertical_scroll(ui, "motion curves", |ui| {
            curves.ui(
                ui,
                &title,
                shared.representation,
                key,
                dt_secs,
                || rotations,
                playhead_secs,
            );
        });
    }

    fn scene(&self, draw: &mut DrawData, _shared: &Shared) {
        draw.grid_spacing = Some(self.motion.skeleton.body_height() / 4.0);
        draw.skeleton(
            &self.positions,
            &self.parents,
            EXPMAP_WHITE,
            self.joint_radius,
            Some(self.selected),
        );
    }

    fn readouts(&self) -> Vec<Readout> {
        let root = self.positions.first().copied().unwrap_or(Vec3::ZERO);
        vec![
            // The one figure of a plain viewer: where playback is.
            Readout::quantity(
                "time",
                TEXT.time.get(),
                f64::from(self.timeline.time_secs),
                "s",
            )
            .headline(EXPMAP_WHITE),
            Readout::quantity("root-x", TEXT.root_x.get(), f64::from(root.x), ""),
            Readout::quantity("root-y", TEXT.root_y.get(), f64::from(root.y), ""),
            Readout::quantity("root-z", TEXT.root_z.get(), f64::from(root.z), ""),
        ]
    }

    fn timeline(&mut self) -> Option<&mut Timeline> {
        Some(&mut self.timeline)
    }

    fn extent(&self) -> Option<(Vec3, f32)> {
        let (centre, radius) = self.extent?;
        Some((centre + self.follow().unwrap_or(Vec3::ZERO), radius))
    }

    fn follow(&self) -> Option<Vec3> {
        let root = self.positions.first()?;
        Some(Vec3::new(root.x, 0.0, root.z))
    }

    fn pointer_pressed(&mut self, ray: Ray) -> bool {
        let joints =
            &self.positions[..self.motion.skeleton.joint_count().min(self.positions.len())];
        if let Some(i) = ray.pick_nearest(joints, self.joint_radius * 1.8) {
            self.select(i);
        }
        // Selecting never captures the drag: the camera keeps orbiting.
        false
    }

    fn open_motion(&mut self, motion: &Motion, name: &str) -> bool {
        self.show(motion.clone(), ClipName::File(name.to_string()));
        true
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    use crate::mocap::{Channel, ChannelOrder, Clip, Joint, Skeleton};
    use glam::Quat;

    /// A motion of four joints with 3, 2, 1 and no rotation channels, in `order`.
    fn motion(order: ChannelOrder) -> Motion {
        use Channel::{Position as P, Rotation as R};
        let layouts = [
            vec![
                P(Axis::X),
                P(Axis::Y),
                P(Axis::Z),
                R(Axis::Z),
                R(Axis::X),
                R(Axis::Y),
            ],
            vec![R(Axis::Y), R(Axis::Z)],
            vec![R(Axis::X)],
            vec![],
        ];
        let joints: Vec<Joint> = layouts
            .into_iter()
            .enumerate()
            .map(|(i, channels)| Joint {
                name: format!("j{i}"),
                parent: i.checked_sub(1),
                offset: Vec3::Y,
                channels,
            })
            .collect();
        let skeleton = Skeleton {
            joints,
            end_sites: Vec::new(),
            channel_order: order,
        };
        let n = skeleton.joint_count();
        let clip = Clip::from_parts(
            &skeleton,
            1.0 / 30.0,
            vec![Vec3::ZERO; n],
            vec![Quat::IDENTITY; n],
            vec![0.0; skeleton.channel_count()],
        )
        .expect("shapes match");
        Motion { skeleton, clip }
    }

    #[test]
    fn curves_use_the_skeletons_joint_convention_for_bvh_and_asf() {
        for order in [ChannelOrder::Intrinsic, ChannelOrder::AsfAxis] {
            let m = motion(order);
            let skeleton = m.skeleton.clone();
            let mut viewer = MotionViewer::new();
            viewer.show(m, ClipName::File("test".into()));
            for j in 0..skeleton.joint_count() {
                viewer.select(j);
                assert_eq!(
                    viewer.curves.convention,
                    skeleton.joint_convention(j),
                    "{order:?} joint {j}"
                );
            }
            // The root's ZXY channels: intrinsic for BVH, extrinsic for ASF DOF order.
            viewer.select(0);
            let want = if order == ChannelOrder::Intrinsic {
                "ZXY"
            } else {
                "zxy"
            };
            assert_eq!(viewer.curves.convention.to_string(), want);
        }
    }
}
