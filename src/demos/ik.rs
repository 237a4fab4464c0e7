//! `ik`: Jacobian IK live. Grab a target handle (a green sphere) and drag it in the camera
//! plane, or nudge it with keys; every frame four solvers start from the same pose (the clip's
//! current frame, the rest pose, or the gimbal-trap preset) and solve toward the same targets:
//! white = expmap, red = Euler, both on show from the start (the slide's comparison); blue
//! (key B) = incremental quaternion·exp(δ) and violet (key A) = axis-angle, the talk's
//! "optimise in axis-angle, then convert to quaternion", optional. Readouts per solver
//! (residual, iterations, µs), a plot of residual against iteration of the last solve, and the
//! F-curves (the global E switch: Euler, expmap or both) of a chosen joint's solved parameters
//! over the recent frames.
//!
//! The solve is [`Solver::solve`] with [`Settings::for_skeleton`], as `kaiten ik` runs it, so the
//! readouts agree with `kaiten ik FILE --frame N --root ROOT --target ... --param P`
//! ([`IkDemo::cli_args`] spells that command out; a test runs it).

use super::demo::{Demo, DemoKey, Entry, Kind, Shared};
use super::script::{Act, Script, at};
use crate::anim::fk;
use crate::anim::ik::{
    self, Chain, Effector, GimbalTrap, Param, Reach, Settings, Solution, Solver, millimetre,
    pose_ref,
};
use crate::claims::ids;
use crate::mocap::procedural::Builtin;
use crate::mocap::{Motion, Pose, Skeleton, procedural};
use crate::readout::Readout;
use crate::render::draw::MeshKind;
use crate::render::{DrawData, Ray};
use crate::text::Message;
use crate::text::Tr;
use crate::ui::axes::Readable;
use crate::ui::fcurves::ShowRecorded;
use crate::ui::fcurves::{Channels, ParamTrack, caption_keyed, track_plots};
use crate::ui::palette::{
    self, AXIS_ANGLE_VIOLET, EULER_RED, EXPMAP_WHITE, HANDLE_GREEN, INCREMENTAL_BLUE, SELECTED,
    UNREACHABLE_RED, egui_color,
};
use crate::ui::{Timeline, placed};
use egui_plot::{Line, Plot, PlotPoints, Points};
use glam::{DVec3, Mat4, Quat, Vec3};
use std::collections::VecDeque;

crate::text::table! {
    /// The `ik` demo's strings (crate::text).
    pub(crate) TEXT: Strings {
        title: "Jacobian IK: Euler vs expmap", "ヤコビアン IK: オイラー角 対 expmap";
        claim: "Jacobian IK, white in expmap and red in Euler angles: at gimbal lock Euler stalls while expmap converges; far from the lock (R) both reach the target.",
            "ヤコビアン IK、白が expmap、赤がオイラー角: ジンバルロックではオイラー角が止まり、expmap は収束する。ロックから遠い目標 (R) には両方届く。";
        speaker_notes: "It opens in the gimbal trap: point at the residuals in the headline, red (Euler) stuck far off, white (expmap) on the target. Then R: the clip's frame, far from the lock, where both reach their targets; drag a target and red lags only as it nears the lock. T comes back to the trap.",
            "ジンバルロックの罠から始まる: 見出しの残差を示す。赤 (オイラー角) は遠くで止まり、白 (expmap) はターゲットに届く。次に R: ロックから遠いクリップのフレームで、両方がターゲットに届く。ターゲットをドラッグすると、赤はロックに近づいたときだけ遅れる。T で罠に戻る。";
        key_x: "nudge the handle along x", "ハンドルを x 方向に動かす";
        key_y: "nudge the handle along y", "ハンドルを y 方向に動かす";
        key_z: "nudge the handle along z", "ハンドルを z 方向に動かす";
        key_next_handle: "next handle", "次のハンドル";
        key_trap: "back to the gimbal trap (the opening)", "ジンバルロックの罠に戻る (最初の状態)";
        key_reset: "the clip's frame, far from the lock, targets reset", "ロックから遠いクリップのフレーム、ターゲットをリセット";
        key_blue: "blue: incremental q·exp(δ)", "青: 逐次更新 q·exp(δ)";
        key_violet: "violet: axis-angle, then quaternion", "紫: 軸角で最適化してクォータニオンへ";
        heading: "Jacobian IK", "ヤコビアン IK";
        formula: "small pose change = J⁻¹ × small effector move", "姿勢の微小変化 = J⁻¹ × エフェクタの微小移動";
        builtin_dance: "dance (built-in)", "ダンス (内蔵)";
        start: "start:", "開始姿勢:";
        start_clip: "clip frame {frame}", "クリップのフレーム {frame}";
        start_rest: "rest pose", "レストポーズ";
        start_trap: "gimbal trap (T)", "ジンバルロックの罠 (T)";
        trap_explanation: "Shoulder Euler middle angle at 90°: its first and third axes coincide, so no Euler angle can swing the arm toward this target; expmap has no such axis.",
            "肩のオイラー角の中央の角が 90°: 1 番目と 3 番目の軸が重なるため、どのオイラー角を動かしても腕をこのターゲットへ振れません。expmap にはそのような軸はありません。";
        show_blue: "blue: incremental q·exp(δ) (B)", "青: 逐次更新 q·exp(δ) (B)";
        show_violet: "violet: axis-angle, then quaternion (A)", "紫: 軸角で最適化してクォータニオンへ (A)";
        skeletons: "white: expmap · red: Euler", "白: expmap · 赤: オイラー角";
        no_trap: "the gimbal trap needs joints named LeftArm and LeftHand", "ジンバルロックの罠には LeftArm と LeftHand という名前の関節が必要です";
        solve_failed: "a solve failed: {error}", "求解に失敗しました: {error}";
        units: "residuals in mm of a 1.7 m person (1 unit = {mm} mm)", "残差は身長 1.7 m の人に換算した mm (1 単位 = {mm} mm)";
        residual_plot: "last solve: log₁₀ residual (mm) per iteration", "直近の求解: 反復ごとの log₁₀ 残差 (mm)";
        fcurve_joint: "F-curve joint", "F カーブの関節";
        curves_title: "{joint} · solved parameters, last {n} solves (Euler angles jump; expmap stays smooth)",
            "{joint} · 解いたパラメータ、直近 {n} 回の求解 (オイラー角は跳ぶ、expmap は滑らか)";
        euler_track: "red: Euler {conv} angles (°)", "赤: オイラー角 {conv} (°)";
        expmap_track: "white: expmap rotation vector (°)", "白: expmap 回転ベクトル (°)";
        lane_incremental: "incremental", "逐次更新";
        lane_axis_angle: "axis-angle", "軸角";
        lane_euler: "Euler", "オイラー角";
        lane_expmap: "expmap", "expmap";
        start_frame: "start frame", "開始フレーム";
        residual: "{solver} residual", "残差 ({solver})";
        iterations: "{solver} iterations", "反復回数 ({solver})";
        solve_time: "{solver} solve", "求解時間 ({solver})";
        out_of_reach: "target beyond reach by", "ターゲットが届く範囲の外 (差)";
        unreachable: "The target (red) is out of the chain's reach (red circles): the solvers aim at the nearest point it can reach.",
            "ターゲット (赤) はチェーンの届く範囲 (赤い円) の外: ソルバーは届く範囲で最も近い点を目指す。";
    }
}

/// The ik demo in the talk's registry.
pub const ENTRY: Entry = Entry {
    id: "ik",
    title: TEXT.title,
    kind: Kind::Demo { claim: TEXT.claim },
    notes: TEXT.speaker_notes,
    minutes: 4.0,
    claims: &[ids::IK_GIMBAL_TRAP],
    clip: Builtin::Dance,
    keys: KEYS,
    script: SCRIPT,
    build: || Box::new(IkDemo::opening()),
    strings: || TEXT.entries(),
};
/// The trap part, in nudges (I/K ±y, O/U ±z, 2 cm each of a 1.7 m person): the hand target
/// walked along the circle the lost axis turns it on (the built-in dance's trap: the lost
/// axis is −x), 60° on from the trap's target, back to 20° short of it and home, never more
/// than 15 mm off the arm's reach. The point the solvers aim at stays on that circle, where
/// no Euler angle moves the hand: red stays stuck while white follows. Keys, not a drag: the
/// stall needs the target in the plane of that circle to the last bit (a target a ten-
/// millionth off, a drag's rounding, lets Euler slide off the lock in 10 iterations), and a
/// nudge along y or z leaves its x as it was.
const TRAP_WALK: &[egui::Key] = {
    use egui::Key::{I, K, O, U};
    &[
        K, O, K, O, K, O, O, K, O, K, O, K, O, O, K, O, O, K, O, O, O, K, O, O, O, O, O, K, O, O,
        O, O, O, O, O, O, U, U, U, U, U, U, U, U, U, U, I, U, U, U, U, I, U, U, I, U, U, I, U, U,
        I, U, I, U, U, I, U, I, U, I, U, I, I, U, I, U, I, I, U, I, I, U, I, I, U, K, O, K, K, O,
        K, K, O, K, O, K, O, K,
    ]
};

/// A small circle, a full turn: the target stirred on the clip's frame, far from the lock.
fn stir(u: f32) -> Vec3 {
    super::script::arc(u, 0.12, 1.0)
}

/// The performance: the demo opens in the gimbal trap and the hand target is walked through it
/// ([`TRAP_WALK`]: white follows, red stays stuck), then R goes to the clip's frame far from
/// the lock, where the target is stirred and both follow.
const SCRIPT: Script = Script {
    secs: 18.0,
    steps: &[
        at(
            1.5,
            Act::Keys {
                keys: TRAP_WALK,
                secs: 7.0,
            },
        ),
        at(10.0, Act::Key(egui::Key::R)),
        at(
            11.5,
            Act::Drag {
                handle: 0,
                secs: 5.0,
                path: stir,
            },
        ),
    ],
};

/// The keys this demo takes.
const KEYS: &[DemoKey] = &[
    DemoKey::new(&[egui::Key::J, egui::Key::L], TEXT.key_x),
    DemoKey::new(&[egui::Key::K, egui::Key::I], TEXT.key_y),
    DemoKey::new(&[egui::Key::U, egui::Key::O], TEXT.key_z),
    DemoKey::new(&[egui::Key::N], TEXT.key_next_handle),
    DemoKey::new(&[egui::Key::T], TEXT.key_trap),
    DemoKey::new(&[egui::Key::R], TEXT.key_reset),
    DemoKey::new(&[egui::Key::B], TEXT.key_blue),
    DemoKey::new(&[egui::Key::A], TEXT.key_violet),
];

/// The solvers, in drawing order (a later skeleton covers an earlier one where they coincide,
/// so white lies on top and red shows where Euler went elsewhere): parameterisation, readout id
/// prefix (never translated), name on screen, colour.
const LANES: [(Param, &str, Tr, [f32; 4]); 4] = [
    (
        Param::Incremental,
        "incremental",
        TEXT.lane_incremental,
        INCREMENTAL_BLUE,
    ),
    (
        Param::AxisAngle,
        "axis-angle",
        TEXT.lane_axis_angle,
        AXIS_ANGLE_VIOLET,
    ),
    (Param::Euler, "euler", TEXT.lane_euler, EULER_RED),
    (Param::ExpMap, "expmap", TEXT.lane_expmap, EXPMAP_WHITE),
];

/// How many recent solves the F-curves keep (4 s at 60 Hz).
const CURVE_SAMPLES: usize = 240;

/// Effectors of the clip and rest starts, when the skeleton has them (CMU names).
const HAND_NAMES: [&str; 2] = ["LeftHand", "RightHand"];

/// Root of the chain of the clip and rest starts (spine and arms move, legs stay).
const CHAIN_ROOT: &str = "LowerBack";

/// Where each solve starts.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Start {
    /// The clip's frame under the playhead.
    ClipFrame,
    /// Every joint at its offset, no rotation.
    Rest,
    /// [`ik::gimbal_trap`]'s pose, chain and target.
    Trap,
}

/// One solver and what it produced this frame.
struct Lane {
    param: Param,
    /// Readout id prefix.
    id: &'static str,
    name: Tr,
    color: [f32; 4],
    solver: Solver,
    solution: Option<Solution>,
    positions: Vec<Vec3>,
    /// The reached point of each effector.
    reached: Vec<Vec3>,
    /// (sample time, the selected joint's parameters in degrees) of recent solves.
    curve: VecDeque<(f64, [f64; 3])>,
}

/// An active drag: the plane through the handle facing the ray it was grabbed along.
#[derive(Clone, Copy, Debug)]
struct Drag {
    handle: usize,
    normal: Vec3,
    /// Handle centre minus the grabbed point, kept so the handle does not jump to the cursor.
    offset: Vec3,
}

/// What went wrong, shown in the panel (in the language of the frame that shows it).
#[derive(Clone, Debug, PartialEq)]
enum IkError {
    /// The gimbal trap was asked for on a skeleton without its joints.
    NoTrap,
    /// A solver refused (the solver's own message).
    Solve(Message),
}

impl IkError {
    fn text(&self) -> String {
        match self {
            IkError::NoTrap => TEXT.no_trap.get().to_string(),
            IkError::Solve(e) => TEXT.solve_failed.fill(&[("error", &e.get())]),
        }
    }
}

/// The IK demo.
pub struct IkDemo {
    motion: Motion,
    /// The opened file's name; `None` for the built-in dance.
    name: Option<String>,
    parents: Vec<Option<usize>>,
    joint_radius: f32,
    timeline: Timeline,
    start: Start,
    trap: Option<GimbalTrap>,
    chain_root: usize,
    /// The joints the solvers may rotate.
    chain: Chain,
    /// Joints the solvers may rotate (the F-curve joint list).
    active_joints: Vec<usize>,
    effectors: Vec<Effector>,
    /// Each effector's reach from this frame's start pose.
    reaches: Vec<Option<Reach>>,
    /// The effectors as solved for: each target moved to the nearest point of its reach.
    aimed: Vec<Effector>,
    active_handle: usize,
    drag: Option<Drag>,
    lanes: Vec<Lane>,
    show_blue: bool,
    show_violet: bool,
    /// The box the clip's skeleton stays in over every frame ([`Demo::extent`]).
    clip_box: Option<(Vec3, Vec3)>,
    selected_joint: usize,
    clock_secs: f64,
    error: Option<IkError>,
}

impl Default for IkDemo {
    fn default() -> Self {
        Self::new()
    }
}

impl IkDemo {
    /// The bottom panel's content: the selected joint's curves of each solver on show.
    fn curves_ui(&self, ui: &mut egui::Ui, shared: &Shared) {
        let skel = &self.motion.skeleton;
        let joint = self.selected_joint;
        crate::ui::fcurves::caption(
            ui,
            &TEXT
                .curves_title
                .fill(&[("joint", &skel.joints[joint].name), ("n", &CURVE_SAMPLES)]),
        );
        let conv = skel.joint_convention(joint);
        let tracks: Vec<ParamTrack> = self
            .lanes
            .iter()
            .filter(|l| match l.param {
                Param::Euler => shared.representation.shows_euler(),
                Param::ExpMap => shared.representation.shows_expmap(),
                _ => false,
            })
            .map(|l| {
                let samples = l.curve.iter().copied().collect();
                match l.param {
                    Param::Euler => ParamTrack::new(
                        TEXT.euler_track.fill(&[("conv", &conv)]),
                        Channels::Euler(conv),
                        samples,
                    ),
                    _ => ParamTrack::new(TEXT.expmap_track.get(), Channels::RotVec, samples)
                        .unwrapped(),
                }
            })
            .collect();
        track_plots(ui, &tracks, None);
    }

    /// The built-in dance, paused at frame 300 (5 s), targets a little away from the hands.
    pub fn new() -> Self {
        let mut demo = Self::with_motion(procedural::dance(), None);
        demo.set_frame(300);
        demo.reset_targets();
        demo
    }

    /// What the talk opens with: [`IkDemo::new`] in the gimbal trap, where the claim shows at
    /// once (red stuck far off, white on the target); R goes to the clip frame far from the
    /// lock, where both reach their targets.
    pub fn opening() -> Self {
        let mut demo = Self::new();
        demo.set_start(Start::Trap);
        demo
    }

    fn with_motion(motion: Motion, name: Option<String>) -> Self {
        let mut timeline = Timeline::new(motion.clip.duration_secs());
        timeline.playing = false;
        let chain = Chain::whole_body(&motion.skeleton, &[]);
        let mut demo = Self {
            motion,
            name,
            parents: Vec::new(),
            joint_radius: 1.0,
            timeline,
            start: Start::ClipFrame,
            trap: None,
            chain_root: 0,
            chain,
            active_joints: Vec::new(),
            effectors: Vec::new(),
            reaches: Vec::new(),
            aimed: Vec::new(),
            active_handle: 0,
            drag: None,
            lanes: Vec::new(),
            show_blue: false,
            show_violet: false,
            clip_box: None,
            selected_joint: 0,
            clock_secs: 0.0,
            error: None,
        };
        demo.load_skeleton();
        demo
    }

    /// Recomputes what depends on the skeleton, back at the clip's first frame.
    fn load_skeleton(&mut self) {
        let skel = &self.motion.skeleton;
        self.parents = skel.point_parents();
        self.joint_radius = skel.body_height() * palette::JOINT_RADIUS_FACTOR;
        self.clip_box = fk::clip_box(skel, &self.motion.clip, false);
        self.trap = ik::gimbal_trap(skel);
        self.chain_root = skel.find(CHAIN_ROOT).unwrap_or(0);
        self.selected_joint = skel.find("LeftArm").unwrap_or(0);
        self.timeline = Timeline::new(self.motion.clip.duration_secs());
        self.timeline.playing = false;
        self.set_start(Start::ClipFrame);
    }

    /// The effector joints of the clip and rest starts: the hands, or the first End Site's
    /// joint on a skeleton without CMU names.
    fn hand_joints(skel: &Skeleton) -> Vec<usize> {
        let hands: Vec<usize> = HAND_NAMES.iter().filter_map(|n| skel.find(n)).collect();
        if hands.is_empty() {
            let fallback = skel
                .end_sites
                .first()
                .map_or(skel.joint_count() - 1, |e| e.parent);
            return vec![fallback];
        }
        hands
    }

    /// Switches the start and rebuilds the solvers for its chain; targets are reset.
    fn set_start(&mut self, start: Start) {
        let start = if start == Start::Trap && self.trap.is_none() {
            self.error = Some(IkError::NoTrap);
            self.start
        } else {
            start
        };
        self.start = start;
        let skel = &self.motion.skeleton;
        let chain = match (&self.trap, start) {
            (Some(trap), Start::Trap) => Ok(trap.chain.clone()),
            _ => Chain::from_root(skel, self.chain_root, &Self::hand_joints(skel)),
        }
        .unwrap_or_else(|_| Chain::whole_body(skel, &[]));
        self.active_joints = chain.active_joints();
        self.chain = chain.clone();
        self.lanes = LANES
            .iter()
            .filter_map(|&(param, id, name, color)| {
                let solver =
                    Solver::new(skel, chain.clone(), Settings::for_skeleton(skel, param)).ok()?;
                Some(Lane {
                    param,
                    id,
                    name,
                    color,
                    solver,
                    solution: None,
                    positions: Vec::new(),
                    reached: Vec::new(),
                    curve: VecDeque::new(),
                })
            })
            .collect();
        self.reset_targets();
    }

    /// Targets back to their start: the trap's target, or each hand moved up and forward by a
    /// twentieth of body height so the first picture already shows a solve.
    fn reset_targets(&mut self) {
        self.drag = None;
        self.active_handle = 0;
        if let (Start::Trap, Some(trap)) = (self.start, &self.trap) {
            self.effectors = vec![trap.effector];
        } else {
            let skel = &self.motion.skeleton;
            let start = self.start_pose();
            let world = fk::world_transforms(skel, pose_ref(&start));
            let lift = f64::from(skel.body_height()) / 20.0;
            self.effectors = Self::hand_joints(skel)
                .into_iter()
                .map(|j| {
                    let p = world[j].transform_point(Vec3::ZERO).as_dvec3();
                    Effector::at_joint(j, p + DVec3::new(0.0, lift, lift))
                })
                .collect();
        }
        for lane in &mut self.lanes {
            lane.curve.clear();
        }
        self.update(0.0);
    }

    /// The pose every solver starts from this frame.
    fn start_pose(&self) -> Pose {
        match (self.start, &self.trap) {
            (Start::Trap, Some(trap)) => trap.start.clone(),
            (Start::ClipFrame, _) => self.motion.clip.frame(self.frame_index()).to_pose(),
            _ => ik::rest_pose(&self.motion.skeleton),
        }
    }

    /// The clip frame under the playhead (nearest frame), what `kaiten ik --frame` takes.
    pub fn frame_index(&self) -> usize {
        let clip = &self.motion.clip;
        let f = (self.timeline.time_secs / clip.frame_time_secs()).round();
        (f.max(0.0) as usize).min(clip.frame_count().saturating_sub(1))
    }

    /// Puts the playhead on frame `frame` (clamped to the clip).
    pub fn set_frame(&mut self, frame: usize) {
        let clip = &self.motion.clip;
        let frame = frame.min(clip.frame_count().saturating_sub(1));
        self.timeline.time_secs = frame as f32 * clip.frame_time_secs();
        self.update(0.0);
    }

    /// The effectors' joint (or End Site) names and targets now.
    pub fn targets(&self) -> Vec<(String, DVec3)> {
        let skel = &self.motion.skeleton;
        self.effectors
            .iter()
            .map(|e| (skel.joints[e.joint].name.clone(), e.target))
            .collect()
    }

    /// Moves the target of handle `handle` (ignored if there is no such handle or `target` is
    /// not finite).
    pub fn set_target(&mut self, handle: usize, target: DVec3) {
        if let Some(e) = self.effectors.get_mut(handle)
            && target.is_finite()
        {
            e.target = target;
        }
    }

    /// The arguments of the `kaiten ik` run that reproduces this frame's solve with `param`
    /// (after the source: `--builtin dance` or the file). `None` for the rest start, which the
    /// command line has no flag for.
    pub fn cli_args(&self, param: Param) -> Option<Vec<String>> {
        let mut args = vec!["--param".to_string(), param.name().to_string()];
        match self.start {
            Start::Trap => args.push("--trap".into()),
            Start::Rest => return None,
            Start::ClipFrame => {
                args.extend([
                    "--frame".into(),
                    self.frame_index().to_string(),
                    "--root".into(),
                    self.motion.skeleton.joints[self.chain_root].name.clone(),
                ]);
                // The targets as solved for (moved into reach).
                let skel = &self.motion.skeleton;
                for (name, t) in self
                    .aimed
                    .iter()
                    .map(|e| (&skel.joints[e.joint].name, e.target))
                {
                    // `{:?}` prints the shortest text that parses back to the same f64.
                    args.extend([
                        "--target".into(),
                        format!("{name}={:?},{:?},{:?}", t.x, t.y, t.z),
                    ]);
                }
            }
        }
        Some(args)
    }

    /// The last solve of the solver for `param`, if it has one.
    pub fn solution(&self, param: Param) -> Option<&Solution> {
        self.lanes
            .iter()
            .find(|l| l.param == param)
            .and_then(|l| l.solution.as_ref())
    }

    /// The F-curve samples of the solver for `param`: (sample time, the selected joint's
    /// parameters in degrees), oldest first. Empty if that solver does not exist.
    pub fn curve(&self, param: Param) -> Vec<(f64, [f64; 3])> {
        self.lanes
            .iter()
            .find(|l| l.param == param)
            .map(|l| l.curve.iter().copied().collect())
            .unwrap_or_default()
    }

    /// Runs every solver from this frame's start pose toward the targets, each moved to the
    /// nearest point of its reach: a target out of reach is shown as such, not chased with a
    /// contorted chain.
    fn solve(&mut self) {
        let skel = &self.motion.skeleton;
        let start = self.start_pose();
        let selected = self.selected_joint;
        self.reaches = self
            .effectors
            .iter()
            .map(|e| Reach::of(skel, &self.chain, pose_ref(&start), e))
            .collect();
        self.aimed = self
            .effectors
            .iter()
            .zip(&self.reaches)
            .map(|(e, r)| Effector {
                target: r.map_or(e.target, |r| r.nearest(e.target)),
                ..*e
            })
            .collect();
        for lane in &mut self.lanes {
            let solution = match lane.solver.solve(pose_ref(&start), &self.aimed) {
                Ok(s) => s,
                Err(e) => {
                    self.error = Some(IkError::Solve(e.message()));
                    continue;
                }
            };
            let world = fk::world_transforms(skel, pose_ref(&solution.pose));
            lane.positions = fk::world_positions(skel, pose_ref(&solution.pose));
            lane.reached = self
                .aimed
                .iter()
                .map(|e| world[e.joint].transform_point(e.point.as_vec3()))
                .collect();
            if let Some(&[a, b, c, ..]) = solution.joint_params.get(selected).map(Vec::as_slice) {
                if lane.curve.len() == CURVE_SAMPLES {
                    lane.curve.pop_front();
                }
                lane.curve
                    .push_back((self.clock_secs, [a, b, c].map(f64::to_degrees)));
            }
            lane.solution = Some(solution);
        }
    }

    /// Whether lane `param`'s skeleton is on show: white and red always (the slide's
    /// comparison), blue and violet when switched on.
    fn visible(&self, param: Param) -> bool {
        match param {
            Param::Incremental => self.show_blue,
            Param::AxisAngle => self.show_violet,
            Param::Euler | Param::ExpMap => true,
        }
    }

    fn handle_radius(&self) -> f32 {
        self.joint_radius * 1.8
    }

    /// How far handle `i`'s target lies outside its reach (0 within it), skeleton units.
    fn beyond_reach(&self, i: usize) -> f64 {
        match (self.effectors.get(i), self.aimed.get(i)) {
            (Some(e), Some(a)) => (e.target - a.target).length(),
            _ => 0.0,
        }
    }

    /// Whether handle `i`'s target is out of reach: the handle, drawn around it, no longer
    /// touches the reach.
    pub fn out_of_reach(&self, i: usize) -> bool {
        self.beyond_reach(i) > f64::from(self.handle_radius())
    }

    /// Whether the trap shows, and the panel says why: in the trap start, Euler short of the
    /// target by more than 1 mm while expmap is on it.
    pub fn trapped(&self) -> bool {
        let mm = millimetre(&self.motion.skeleton);
        let residual = |param: Param| self.solution(param).map(Solution::max_residual);
        self.start == Start::Trap
            && residual(Param::Euler).is_some_and(|r| r > mm)
            && residual(Param::ExpMap).is_some_and(|r| r <= mm)
    }

    fn nudge(&mut self, axis: usize, sign: f64) {
        // 2 cm of a 1.7 m person per press.
        let step = 20.0 * millimetre(&self.motion.skeleton);
        let handle = self.active_handle;
        if let Some(e) = self.effectors.get(handle) {
            let mut t = e.target;
            t[axis] += sign * step;
            self.set_target(handle, t);
        }
    }

    /// The residual against iteration plot of the last solves (log scale: DLS converges
    /// geometrically, so a straight line is the healthy case and a flat one a stall).
    fn residual_plot(&self, ui: &mut egui::Ui) {
        let mm = millimetre(&self.motion.skeleton);
        // In the scrolled controls: as high as a share of the panel's width, so that it grows
        // with the panel and stays short enough to leave the rest in view.
        let width = ui.available_width();
        let height = (width * 0.55).clamp(60.0, 320.0);
        placed::scope(ui, "plot: ik residuals", |ui| {
            let keys: Vec<(&str, egui::Color32)> = self
                .lanes
                .iter()
                .filter(|l| self.visible(l.param))
                .map(|l| (l.name.get(), egui_color(l.color)))
                .collect();
            caption_keyed(ui, TEXT.residual_plot.get(), &keys);
            Plot::new("ik residuals")
                .width(width)
                .height(height)
                .readable_axes(ui, "", "")
                .allow_scroll(false)
                .allow_drag(false)
                .show_as(ui, "ik residuals", TEXT.residual_plot.get(), |plot| {
                    for lane in self.lanes.iter().filter(|l| self.visible(l.param)) {
                        let Some(sol) = &lane.solution else { continue };
                        let points: Vec<[f64; 2]> = sol
                            .history
                            .iter()
                            .enumerate()
                            .map(|(i, r)| [i as f64, (r / mm).max(1e-6).log10()])
                            .collect();
                        // Markers too: a stalled solve (0 iterations) is a single point.
                        let name = lane.name.get();
                        plot.points(
                            Points::new(name, PlotPoints::from(points.clone()))
                                .color(egui_color(lane.color))
                                .radius(3.0),
                        );
                        plot.line(
                            Line::new(name, PlotPoints::from(points))
                                .color(egui_color(lane.color))
                                .width(2.0),
                        );
                    }
                });
        });
    }
}

/// A reach drawn as three circles of its far sphere (about x, y and z), and of its near one
/// where that is a distinct, smaller sphere.
fn draw_reach(draw: &mut DrawData, reach: &Reach) {
    const SEGMENTS: usize = 64;
    let centre = reach.centre.as_vec3();
    let radii = [reach.far, reach.near];
    for &r in radii
        .iter()
        .take(if reach.near > 0.0 && reach.near < reach.far {
            2
        } else {
            1
        })
    {
        let r = r as f32;
        for axis in 0..3 {
            let point = |k: usize| {
                let a = k as f32 / SEGMENTS as f32 * std::f32::consts::TAU;
                let (sin, cos) = a.sin_cos();
                let mut p = [0.0; 3];
                p[(axis + 1) % 3] = r * cos;
                p[(axis + 2) % 3] = r * sin;
                centre + Vec3::from(p)
            };
            for k in 0..SEGMENTS {
                draw.line(point(k), point(k + 1), UNREACHABLE_RED, 1.5);
            }
        }
    }
}

impl Demo for IkDemo {
    fn update(&mut self, dt_secs: f32) {
        self.timeline.advance(dt_secs);
        if dt_secs.is_finite() {
            self.clock_secs += f64::from(dt_secs.max(0.0));
        }
        self.solve();
    }

    fn ui(&mut self, ui: &mut egui::Ui, _shared: &Shared) {
        crate::ui::wrap::heading(ui, TEXT.heading.get());
        crate::ui::wrap::rich(ui, TEXT.formula.get());
        let source = self.name.as_deref().unwrap_or(TEXT.builtin_dance.get());
        crate::ui::wrap::rich(ui, format!("{source} · {}", TEXT.skeletons.get()));
        ui.horizontal_wrapped(|ui| {
            crate::ui::wrap::rich(ui, TEXT.start.get());
            let frame = self.frame_index();
            for (start, label) in [
                (Start::ClipFrame, TEXT.start_clip.fill(&[("frame", &frame)])),
                (Start::Rest, TEXT.start_rest.get().to_string()),
                (Start::Trap, TEXT.start_trap.get().to_string()),
            ] {
                if ui.selectable_label(self.start == start, label).clicked() {
                    self.set_start(start);
                }
            }
        });
        if self.trapped() {
            crate::ui::wrap::colored(ui, palette::WARNING_AMBER, TEXT.trap_explanation.get());
        }
        if (0..self.effectors.len()).any(|i| self.out_of_reach(i)) {
            crate::ui::wrap::colored(ui, palette::ERROR_RED, TEXT.unreachable.get());
        }
        ui.checkbox(&mut self.show_blue, TEXT.show_blue.get());
        ui.checkbox(&mut self.show_violet, TEXT.show_violet.get());
        if let Some(e) = &self.error {
            crate::ui::wrap::colored(ui, palette::ERROR_RED, e.text());
        }
        let skel = &self.motion.skeleton;
        crate::ui::wrap::rich(
            ui,
            TEXT.units
                .fill(&[("mm", &crate::readout::format_number(1.0 / millimetre(skel)))]),
        );
        self.residual_plot(ui);
        // Beside the label where the rest of the row holds it, else under it; never wider than the
        // panel, and at most twice egui's usual width.
        let full = ui.available_width();
        ui.horizontal_wrapped(|ui| {
            crate::ui::wrap::rich(ui, TEXT.fcurve_joint.get());
            let (rest, least) = (ui.available_width(), ui.spacing().combo_width);
            let width = if rest >= least { rest } else { full }.min(least * 2.0);
            egui::ComboBox::from_id_salt("ik fcurve joint")
                .selected_text(&skel.joints[self.selected_joint].name)
                .width(width)
                .truncate()
                .show_ui(ui, |ui| {
                    for &j in &self.active_joints {
                        ui.selectable_value(&mut self.selected_joint, j, &skel.joints[j].name);
                    }
                });
        });
    }

    fn bottom_ui(&mut self, ui: &mut egui::Ui, shared: &Shared) {
        crate::ui::placed::vertical_scroll(ui, "ik curves", |ui| self.curves_ui(ui, shared));
    }

    fn scene(&self, draw: &mut DrawData, _shared: &Shared) {
        draw.grid_spacing = Some(self.motion.skeleton.body_height() / 4.0);
        for lane in self.lanes.iter().filter(|l| self.visible(l.param)) {
            let selected = (lane.param != Param::Euler).then_some(self.selected_joint);
            draw.skeleton(
                &lane.positions,
                &self.parents,
                lane.color,
                self.joint_radius,
                selected,
            );
            // The gap each effector has left to the point it aimed at.
            for (reached, e) in lane.reached.iter().zip(&self.aimed) {
                draw.line(*reached, e.target.as_vec3(), lane.color, 2.0);
            }
        }
        for (i, e) in self.effectors.iter().enumerate() {
            let color = if self.out_of_reach(i) {
                // Red, with the reach and the point the solvers aim at instead.
                if let (Some(reach), Some(aim)) = (self.reaches[i], self.aimed.get(i)) {
                    draw_reach(draw, &reach);
                    draw.line(
                        e.target.as_vec3(),
                        aim.target.as_vec3(),
                        UNREACHABLE_RED,
                        2.0,
                    );
                }
                UNREACHABLE_RED
            } else if i == self.active_handle {
                SELECTED
            } else {
                HANDLE_GREEN
            };
            draw.mesh(
                MeshKind::Sphere,
                Mat4::from_scale_rotation_translation(
                    Vec3::splat(self.handle_radius()),
                    Quat::IDENTITY,
                    e.target.as_vec3(),
                ),
                color,
            );
        }
    }

    fn readouts(&self) -> Vec<Readout> {
        let mm = millimetre(&self.motion.skeleton);
        let lane = |param: Param| {
            self.lanes
                .iter()
                .find(|l| l.param == param)
                .and_then(|l| Some((l, l.solution.as_ref()?)))
        };
        let residual = |(l, sol): (&Lane, &Solution)| {
            Readout::quantity(
                format!("{}-residual", l.id),
                TEXT.residual.fill(&[("solver", &l.name.get())]),
                sol.max_residual() / mm,
                "mm",
            )
        };
        let iterations = |(l, sol): (&Lane, &Solution)| {
            Readout::count(
                format!("{}-iterations", l.id),
                TEXT.iterations.fill(&[("solver", &l.name.get())]),
                sol.iterations,
            )
        };
        // The slide's figures first: where each solver got to (the trap: Euler stuck far off,
        // expmap there) and how fast expmap converged.
        let mut out = Vec::new();
        let (expmap, euler) = (lane(Param::ExpMap), lane(Param::Euler));
        out.extend(expmap.map(|l| residual(l).headline(EXPMAP_WHITE)));
        out.extend(euler.map(|l| residual(l).headline(EULER_RED)));
        out.extend(expmap.map(|l| iterations(l).headline(EXPMAP_WHITE)));
        if let Some(gap) = (0..self.effectors.len())
            .filter(|&i| self.out_of_reach(i))
            .map(|i| self.beyond_reach(i))
            .reduce(f64::max)
        {
            out.push(Readout::quantity(
                "out-of-reach",
                TEXT.out_of_reach.get(),
                gap / mm,
                "mm",
            ));
        }
        if self.start == Start::ClipFrame {
            out.push(Readout::count(
                "start-frame",
                TEXT.start_frame.get(),
                self.frame_index(),
            ));
        }
        // White first, as the talk presents them.
        for l in self.lanes.iter().rev() {
            let Some(sol) = &l.solution else { continue };
            if l.param != Param::ExpMap && l.param != Param::Euler {
                out.push(residual((l, sol)));
            }
            if l.param != Param::ExpMap {
                out.push(iterations((l, sol)));
            }
            out.push(Readout::timing(
                format!("{}-solve", l.id),
                TEXT.solve_time.fill(&[("solver", &l.name.get())]),
                sol.elapsed_secs * 1e6,
                "µs",
            ));
        }
        out
    }

    fn timeline(&mut self) -> Option<&mut Timeline> {
        Some(&mut self.timeline)
    }

    /// The clip's skeleton over every frame and the target handles.
    fn extent(&self) -> Option<(Vec3, f32)> {
        let (lo, hi) = self.clip_box?;
        let (lo, hi) = self.effectors.iter().fold((lo, hi), |(lo, hi), e| {
            let t = e.target.as_vec3();
            (lo.min(t), hi.max(t))
        });
        Some(super::scene::sphere_around((lo, hi), self.handle_radius()))
    }

    fn key(&mut self, key: egui::Key) -> bool {
        use egui::Key;
        match key {
            Key::J => self.nudge(0, -1.0),
            Key::L => self.nudge(0, 1.0),
            Key::K => self.nudge(1, -1.0),
            Key::I => self.nudge(1, 1.0),
            Key::U => self.nudge(2, -1.0),
            Key::O => self.nudge(2, 1.0),
            Key::N => self.active_handle = (self.active_handle + 1) % self.effectors.len().max(1),
            Key::T => self.set_start(Start::Trap),
            Key::R => self.set_start(Start::ClipFrame),
            Key::B => self.show_blue = !self.show_blue,
            Key::A => self.show_violet = !self.show_violet,
            _ => return false,
        }
        true
    }

    fn pointer_pressed(&mut self, ray: Ray) -> bool {
        let handles: Vec<Vec3> = self.effectors.iter().map(|e| e.target.as_vec3()).collect();
        if let Some(i) = ray.pick_nearest(&handles, self.handle_radius() * 1.3) {
            let hit = ray.hit_plane(handles[i], ray.dir).unwrap_or(handles[i]);
            self.active_handle = i;
            self.drag = Some(Drag {
                handle: i,
                normal: ray.dir,
                offset: handles[i] - hit,
            });
            return true;
        }
        self.drag = None;
        // Otherwise a click picks the joint whose F-curves are shown (on the expmap skeleton).
        let joints = self.motion.skeleton.joint_count();
        if let Some(lane) = self.lanes.last()
            && let Some(j) = ray.pick_nearest(
                &lane.positions[..joints.min(lane.positions.len())],
                self.joint_radius * 1.8,
            )
            && j != self.selected_joint
        {
            self.selected_joint = j;
            for lane in &mut self.lanes {
                lane.curve.clear();
            }
        }
        false
    }

    fn pointer_dragged(&mut self, ray: Ray) {
        let Some(drag) = self.drag else { return };
        let Some(e) = self.effectors.get(drag.handle) else {
            return;
        };
        if let Some(hit) = ray.hit_plane(e.target.as_vec3(), drag.normal) {
            self.set_target(drag.handle, (hit + drag.offset).as_dvec3());
        }
    }

    fn open_motion(&mut self, motion: &Motion, name: &str) -> bool {
        *self = Self::with_motion(motion.clone(), Some(name.to_string()));
        true
    }

    fn handles(&self) -> Vec<Vec3> {
        self.effectors.iter().map(|e| e.target.as_vec3()).collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The panel shows the trap's explanation from the table (both languages); `kaiten ik
    /// --trap` prints the library's: they must say the same in English.
    #[test]
    fn the_trap_explanation_in_the_table_is_the_library_one() {
        let trap = ik::gimbal_trap(&procedural::dance().skeleton).expect("CMU names");
        assert_eq!(TEXT.trap_explanation.en, trap.explanation);
    }
}
