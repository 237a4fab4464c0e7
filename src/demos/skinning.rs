//! `skinning`: the talk's lesson where game developers meet it. A mesh carried by its joints
//! must blend their rotations; blending them as matrices (LBS) collapses a twisted limb into the
//! "candy wrapper" and pinches a bent one, blending them as rotations (dual quaternions, the
//! talk's quaternion + expmap, Alexa's log-matrix combination) keeps its volume.
//!
//! Four cells, one per method (`skin::Method::ALL`, in `palette::SKIN_METHOD_COLORS`), two by
//! two: the bunny with its neck twisted and bent, and beside it the twist rig's cylinder (drawn
//! coarser than it is measured), with a dark stripe that shows how far each ring turned. The figures
//! are the twist rig's (`skin::rig`, the cylinder `kaiten skin --rig twist` measures: 25,666
//! vertices): each method's volume against the rest pose and the smallest section at the
//! twisted joint, in the labels under the cells and as readouts, the LBS pair and the talk's
//! blend's volume as headlines; the largest move of a ring vertex from 179° to 181° of twist
//! (at the current bend), about two radii for every rotation blend, which jumps at the half
//! turn (Alexa's logarithm is not unique there), and 2·sin 1° for LBS, which does not; and the volume against the twist from 0 to 180° at the current bend, per
//! method, with LBS's closed form (11 + cos θ)/12 where the bend is 0. The bunny is not a
//! closed surface (the scan has holes), so its volume is not measured.
//!
//! The measurements run on a [`Worker`] (the f64 reference on the measured rig); the drawn
//! meshes are skinned on the GPU ([`crate::render::skin`]) when the pose changes, the stripe on
//! the CPU (its vertices and their neighbours, the f64 reference).

use super::demo::{Demo, DemoKey, Entry, Kind, Shared};
use super::script::{Act, Script, at};
use crate::anim::skin::bind;
use crate::anim::skin::body::{self, Body};
use crate::anim::skin::rig::{self, Rig, TwistMeasure};
use crate::anim::skin::{Influences, JointXform, Method, SkinPose};
use crate::claims::ids;
use crate::mesh::MeshData;
use crate::mocap::Motion;
use crate::mocap::clip::Wrap;
use crate::mocap::procedural::Builtin;
use crate::readout::Readout;
use crate::render::DrawData;
use crate::render::skinned::{SkinnedMesh, SkinnedPose};
use crate::ui::fcurves::ShowRecorded;
use crate::ui::palette::{self, SKIN_METHOD_COLORS, egui_color};
use crate::ui::placed;
use crate::ui::widgets::fitted_slider;
use crate::ui::worker::Worker;
use egui_plot::{Line, LineStyle, Plot, PlotPoints, Points};
use glam::{DQuat, DVec3, Mat4, Quat, Vec3};
use std::sync::{Arc, OnceLock};

crate::text::table! {
    /// The `skinning` demo's strings (crate::text).
    pub(crate) TEXT: Strings {
        title: "Skinning", "スキニング";
        claim: "Blending joint rotations as matrices loses volume; blending them as rotations keeps it.",
            "関節の回転を行列として混ぜると体積が失われ、回転として混ぜると保たれる。";
        speaker_notes: "Four cells, one per way of blending a vertex's joints: matrix blend (LBS, orange), dual quaternions (green), the talk's quaternion + expmap blend (white), Alexa's log-matrix blend (violet). Drag the twist to 180° or press C: LBS's neck and cylinder collapse to the axis (the candy wrapper), 83 % of the volume is left, the others keep it. B bends 90° without twist: LBS pinches (96 %). J steps across the half turn (179° / 181°): every rotation blend's middle jumps the other way round (a vertex moves by 2 radii, the readout), Alexa's because its logarithm is not unique at a half turn, the others by their hemisphere tests; LBS moves by 3.5 % of the radius, because its middle is already gone.",
            "頂点の関節の混ぜ方ごとに 1 つずつ: 行列ブレンド (LBS、オレンジ)、デュアルクォータニオン (緑)、講演のクォータニオン＋expmap のブレンド (白)、Alexa の行列対数ブレンド (紫)。ねじれを 180° にする (C キー) と、LBS の首と円柱は軸までつぶれ (キャンディの包み紙)、体積は 83 % になるが、ほかは保たれる。B はねじらずに 90° 曲げる: LBS はくびれる (96 %)。J は半回転をまたぐ (179° と 181°): 回転のブレンドはどれも中央が逆回りに跳ぶ (頂点が半径の 2 倍動く。数値を参照)。Alexa の場合は半回転で対数が一意でないため、ほかは半球の判定のため。LBS は中央がすでに消えているので半径の 3.5 % しか動かない。";
        heading: "Skinning: four ways to blend joints", "スキニング: 関節の 4 つの混ぜ方";
        intro: "Each vertex follows up to four joints by weight. The bunny's neck and the cylinder's upper joint are twisted and bent, one method each; under each: volume / smallest section, % of the rest pose (measured on the cylinder).",
            "各頂点は最大 4 つの関節に重みで従う。バニーの首と円柱の上の関節をねじって曲げ、混ぜ方ごとに並べる。下の数字は体積 / 最小断面で、レストポーズに対する % (円柱で測定)。";
        twist: "twist", "ねじれ";
        bend: "bend", "曲げ";
        lbs: "matrix blend (LBS)", "行列ブレンド（LBS）";
        dqs: "dual quaternions", "デュアルクォータニオン";
        qexp: "talk's blend (quaternion + expmap)", "講演のブレンド（クォータニオン＋expmap）";
        alexa: "Alexa's log-matrix blend", "Alexa の行列対数ブレンド";
        short_lbs: "LBS", "LBS";
        short_dqs: "DQS", "DQS";
        short_qexp: "talk's blend", "講演のブレンド";
        short_alexa: "Alexa", "Alexa";
        volume: "{method}: volume", "{method}: 体積";
        section: "{method}: smallest section", "{method}: 最小断面";
        jump: "{method}: largest move from 179° to 181° of twist", "{method}: ねじれ 179° から 181° での最大移動";
        figures: "{volume} % / {section} %", "{volume} % / {section} %";
        plot_title: "volume (% of rest) against twist, at this bend", "ねじれに対する体積 (レストポーズに対する %)、現在の曲げで";
        x_axis: "twist (°)", "ねじれ (°)";
        y_axis: "volume (%)", "体積 (%)";
        closed_form: "LBS closed form (11 + cos θ)/12", "LBS の閉形式 (11 + cos θ)/12";
        now: "now", "現在";
        measuring: "measuring the cylinder", "円柱を測定中";
        sweeping: "volume against twist", "ねじれに対する体積";
        vertices: "vertices measured (cylinder)", "測定した頂点数 (円柱)";
        key_candy: "candy wrapper: 180° of twist", "キャンディの包み紙: 180° ねじる";
        key_jump: "across the half turn: 179° / 181° (Alexa's jump)", "半回転をまたぐ: 179° / 181° (Alexa の跳び)";
        key_bend: "bent 90°, no twist", "ねじらずに 90° 曲げる";
        key_dancer: "the built-in dance, skinned four ways (or the bunny and the cylinder again)", "内蔵のダンスを 4 通りにスキニング (もう一度押すとバニーと円柱に戻る)";
        key_crowd: "a crowd of 1,000 dancers skinned by dual quaternions, with its frame time (or back)", "デュアルクォータニオンでスキニングした 1,000 人の群衆とそのフレーム時間 (もう一度押すと戻る)";
        crowd: "dancers in the crowd", "群衆の人数";
        crowd_pose: "crowd: posing per frame on the CPU (all cores)", "群衆: 1 フレームの CPU でのポーズ準備 (全コア)";
        crowd_frame: "crowd: frame time", "群衆: フレーム時間";
        crowd_note: "{n} dancers, {vertices} vertices each, skinned by dual quaternions on the GPU every frame; posing them takes {pose} ms of a {frame} ms frame on the CPU.",
            "{n} 人、1 人 {vertices} 頂点を毎フレーム GPU でデュアルクォータニオンでスキニング。ポーズの準備は CPU でフレーム {frame} ms のうち {pose} ms。";
        dancer: "The built-in dance on a body built round its skeleton (capsules per bone, meshed from their distance field), {vertices} vertices, skinned four ways on the GPU every frame.",
            "内蔵のダンスを、スケルトンのボーンごとのカプセルの距離場から作った体 (頂点 {vertices} 個) で、毎フレーム GPU で 4 通りにスキニングして再生する。";
    }
}

/// The skinning demo in the talk's registry.
pub const ENTRY: Entry = Entry {
    id: "skinning",
    title: TEXT.title,
    kind: Kind::Demo { claim: TEXT.claim },
    notes: TEXT.speaker_notes,
    minutes: 3.0,
    claims: &[ids::SKINNING_VOLUME],
    clip: Builtin::Dance,
    keys: KEYS,
    script: SCRIPT,
    build: || Box::new(Skinning::new()),
    strings: || TEXT.entries(),
};

/// The performance: the twist swept to the candy wrapper, then across the half turn and back,
/// then the bent elbow, then the dancer.
const SCRIPT: Script = Script {
    secs: 19.0,
    steps: &[
        at(
            1.0,
            Act::Sweep {
                control: "twist",
                from: 0.0,
                to: 180.0,
                secs: 6.0,
            },
        ),
        at(8.5, Act::Key(egui::Key::J)),
        at(10.0, Act::Key(egui::Key::J)),
        at(11.5, Act::Key(egui::Key::J)),
        at(13.0, Act::Key(egui::Key::B)),
        at(15.0, Act::Key(egui::Key::D)),
    ],
};

/// The keys this demo takes.
const KEYS: &[DemoKey] = &[
    DemoKey::new(&[egui::Key::C], TEXT.key_candy),
    DemoKey::new(&[egui::Key::J], TEXT.key_jump),
    DemoKey::new(&[egui::Key::B], TEXT.key_bend),
    DemoKey::new(&[egui::Key::D], TEXT.key_dancer),
    DemoKey::new(&[egui::Key::K], TEXT.key_crowd),
];

/// The twist slider's range (degrees): past the half turn, where the rotation blends jump.
const TWIST_MAX_DEG: f64 = 360.0;
/// The bend slider's range (degrees).
const BEND_MAX_DEG: f64 = 120.0;
/// Twist of the opening pose (degrees): well into the candy wrapper.
const OPENING_TWIST_DEG: f64 = 150.0;
/// The two sides of the half turn J steps between (degrees).
const JUMP_SIDES_DEG: [f64; 2] = [179.0, 181.0];
/// The drawn cylinder: vertices around a ring and rings per unit of length (the measured one
/// has 64 and 100).
const DRAWN_SEGMENTS: usize = 48;
const DRAWN_RINGS_PER_UNIT: usize = 20;
/// The four cells, two by two (LBS and DQS above, the talk's blend and Alexa's below): the
/// distance between their centres across and up the view.
const CELL_ACROSS: f32 = 3.2;
const CELL_UP: f32 = 2.8;
/// Within a cell (units of the view, across and up from the cell's base): the bunny's centre
/// and scale, the cylinder's base and scale, the name above and the figures below.
const BUNNY_AT: [f32; 2] = [-0.7, 0.85];
const BUNNY_SCALE: f32 = 0.82;
const LIMB_AT: [f32; 2] = [0.65, 0.05];
const LIMB_SCALE: f32 = 0.3;
const NAME_UP: f32 = 1.85;
const FIGURES_UP: f32 = -0.3;
/// The dancers, in one row in the cells' order, framed on their own (D frames the view again):
/// their height (units), each one's share of the row's width, and the room above the highest
/// head for the names, in body heights. The share is narrower than a line-up's
/// (`lineup::SPACING`, 0.8 body heights): this demo's view on stage is about as tall as it is
/// wide (its plot is in the side panel, not under the view), and four shares of 0.55 leave each
/// dancer over two fifths of its height; the dance is wider than that in some frames (its
/// skeleton up to 0.63 body heights across the row, arms out), where hands reach into the
/// neighbour's share.
const DANCER_HEIGHT: f32 = 2.0;
const DANCER_SPACING: f32 = DANCER_HEIGHT * 0.55;
const DANCER_NAME_ROOM: f32 = 0.12;
/// The camera's default yaw (`OrbitCamera::default`): the cells are laid out across the view
/// and turned to face it, so that none hides another.
const FACING_YAW: f32 = 0.6;

/// A method's name on the panel and the plot, and in the 3D view.
fn names(m: Method) -> (&'static str, &'static str) {
    match m {
        Method::Lbs => (TEXT.lbs.get(), TEXT.short_lbs.get()),
        Method::Dqs => (TEXT.dqs.get(), TEXT.short_dqs.get()),
        Method::QExp => (TEXT.qexp.get(), TEXT.short_qexp.get()),
        Method::Alexa => (TEXT.alexa.get(), TEXT.short_alexa.get()),
    }
}

/// The slot of `m` in [`Method::ALL`] (and in the colours).
fn slot(m: Method) -> usize {
    Method::ALL.iter().position(|&k| k == m).unwrap_or(0)
}

/// The twist rig the figures are measured on, and its rest volume (checked closed), built once
/// by the first measurement that needs it.
fn measured_rig() -> &'static Result<(Rig, f64), String> {
    static RIG: OnceLock<Result<(Rig, f64), String>> = OnceLock::new();
    RIG.get_or_init(|| {
        let r = rig::twist_rig(rig::SEGMENTS);
        let volume = rig::volume(&r.rest, &r.triangles).map_err(|e| e.to_string())?;
        Ok((r, volume))
    })
}

/// What each method does to the twist rig in one pose.
#[derive(Clone, Debug, PartialEq)]
pub struct Figures {
    /// The pose measured: twist and bend in degrees.
    pub pose_deg: (f64, f64),
    /// Volume and smallest section per method, in [`Method::ALL`] order.
    pub measures: [TwistMeasure; 4],
    /// The measured rig's vertex count.
    pub vertices: usize,
}

/// Measures every method on the twist rig at `twist_deg`, `bend_deg`.
pub fn measure(twist_deg: f64, bend_deg: f64) -> Result<Figures, String> {
    let (r, rest_volume) = measured_rig().as_ref().map_err(|e| e.clone())?;
    let (twist, bend) = (twist_deg.to_radians(), bend_deg.to_radians());
    let mut measures = Vec::with_capacity(4);
    for m in Method::ALL {
        measures
            .push(rig::measure_twist(r, *rest_volume, m, twist, bend).map_err(|e| e.to_string())?);
    }
    let measures: [TwistMeasure; 4] = measures
        .try_into()
        .map_err(|_| "four methods, four measures".to_string())?;
    Ok(Figures {
        pose_deg: (twist_deg, bend_deg),
        measures,
        vertices: r.rest.len(),
    })
}

/// What each method does across the twists at one bend.
#[derive(Clone, Debug, PartialEq)]
pub struct Sweep {
    /// The bend (degrees).
    pub bend_deg: f64,
    /// Per method in [`Method::ALL`] order, the measures at each twist of [`rig::SWEEP_DEG`].
    pub curves: [Vec<TwistMeasure>; 4],
    /// Per method, the largest distance a ring vertex moves between the two sides of the half
    /// turn (`JUMP_SIDES_DEG`: 179° and 181° of twist), over the rest radius.
    pub jumps: [f64; 4],
}

/// [`rig::twist_sweep`] of every method at `bend_deg`, and the jump across the half turn.
pub fn sweep(bend_deg: f64) -> Result<Sweep, String> {
    let (r, rest_volume) = measured_rig().as_ref().map_err(|e| e.clone())?;
    let bend = bend_deg.to_radians();
    let mut curves: [Vec<TwistMeasure>; 4] = Default::default();
    let mut jumps = [0.0; 4];
    for (k, m) in Method::ALL.into_iter().enumerate() {
        curves[k] = rig::twist_sweep(r, *rest_volume, m, bend).map_err(|e| e.to_string())?;
        let skin = |deg: f64| {
            SkinPose::new(&rig::twist_pose(deg.to_radians(), bend))
                .and_then(|p| p.skin(m, &r.rest, &r.influences))
                .map_err(|e| e.to_string())
        };
        let (before, after) = (skin(JUMP_SIDES_DEG[0])?, skin(JUMP_SIDES_DEG[1])?);
        jumps[k] = before[r.ring_vertices.clone()]
            .iter()
            .zip(&after[r.ring_vertices.clone()])
            .map(|(a, b)| a.distance(*b))
            .fold(0.0, f64::max)
            / r.radius;
    }
    Ok(Sweep {
        bend_deg,
        curves,
        jumps,
    })
}

/// The bunny's joint transforms with its neck twisted about the neck bone by `twist` and then
/// bent by `bend` (radians) about the bunny's left–right axis (the nose goes down); the head and
/// ears follow.
pub fn bunny_pose(twist: f64, bend: f64) -> Vec<JointXform> {
    let bones = bind::bunny_bones();
    let axis = (bones[1].tail - bones[1].head).normalize();
    let side = DVec3::Y.cross(axis).normalize();
    let neck = DQuat::from_axis_angle(side, bend) * DQuat::from_axis_angle(axis, twist);
    let local = [DQuat::IDENTITY, neck, DQuat::IDENTITY, DQuat::IDENTITY];
    bind::chain_pose(&bind::BUNNY_PARENTS, &bones.map(|b| b.head), &local)
}

/// A mesh bound for the GPU, posed by each method.
struct Skinned {
    mesh: Arc<SkinnedMesh>,
}

impl Skinned {
    fn new(
        rest: &[DVec3],
        influences: &[Influences],
        joints: usize,
        triangles: &[[u32; 3]],
    ) -> Result<Skinned, String> {
        let mesh =
            SkinnedMesh::new(rest, influences, joints, triangles).map_err(|e| e.to_string())?;
        Ok(Skinned {
            mesh: Arc::new(mesh),
        })
    }

    fn bunny() -> Result<Skinned, String> {
        let mesh = MeshData::bunny();
        let rest: Vec<DVec3> = mesh
            .positions
            .iter()
            .map(|p| glam::Vec3::from(*p).as_dvec3())
            .collect();
        let bones = bind::bunny_bones();
        let influences = bind::bone_weights(&rest, &bones, bind::BUNNY_SIGMA);
        let triangles: Vec<[u32; 3]> = mesh
            .indices
            .chunks_exact(3)
            .map(|t| [t[0], t[1], t[2]])
            .collect();
        Skinned::new(&rest, &influences, bones.len(), &triangles)
    }

    /// The mesh in `pose` by `m`, for the GPU; `None` if the pose cannot be used.
    fn pose(&self, pose: &[JointXform], m: Method) -> Option<Arc<SkinnedPose>> {
        let pose = SkinPose::new(pose).ok()?;
        SkinnedPose::new(self.mesh.clone(), &pose, m)
            .ok()
            .map(Arc::new)
    }
}

/// The dark stripe along one line of the drawn cylinder's surface: its vertices and their
/// neighbours, skinned on the CPU (the f64 reference) with the normals of the triangles round
/// them, so that the stripe lies just off the surface the GPU draws.
struct Stripe {
    /// The vertices the stripe's normals need (its own and their neighbours), rest and
    /// influences.
    rest: Vec<DVec3>,
    influences: Vec<Influences>,
    /// The triangles round the stripe's vertices, in indices into `rest`.
    triangles: Vec<[usize; 3]>,
    /// The stripe's vertices, in indices into `rest`, in order along the cylinder.
    line: Vec<usize>,
}

impl Stripe {
    /// The line through `line` (vertex indices of `rig`, in order).
    fn new(rig: &Rig, line: &[usize]) -> Stripe {
        let on_line = |i: u32| line.contains(&(i as usize));
        let around: Vec<[u32; 3]> = rig
            .triangles
            .iter()
            .filter(|t| t.iter().any(|&i| on_line(i)))
            .copied()
            .collect();
        let mut used: Vec<u32> = around.iter().flatten().copied().collect();
        used.extend(line.iter().map(|&i| i as u32));
        used.sort_unstable();
        used.dedup();
        let local = |i: u32| used.binary_search(&i).unwrap_or(0);
        Stripe {
            rest: used.iter().map(|&i| rig.rest[i as usize]).collect(),
            influences: used.iter().map(|&i| rig.influences[i as usize]).collect(),
            triangles: around.iter().map(|t| t.map(local)).collect(),
            line: line.iter().map(|&i| local(i as u32)).collect(),
        }
    }

    /// The stripe in `pose` by `m`: each point a little off the surface along its normal, so
    /// that the depth test keeps it on top.
    fn pose(&self, pose: &[JointXform], m: Method) -> Vec<Vec3> {
        let Ok(moved) = SkinPose::new(pose).and_then(|p| p.skin(m, &self.rest, &self.influences))
        else {
            return Vec::new();
        };
        let mut normals = vec![DVec3::ZERO; moved.len()];
        for &[a, b, c] in &self.triangles {
            let n = (moved[b] - moved[a]).cross(moved[c] - moved[a]);
            for i in [a, b, c] {
                normals[i] += n;
            }
        }
        self.line
            .iter()
            .map(|&i| (moved[i] + normals[i].try_normalize().unwrap_or(DVec3::Y) * 0.04).as_vec3())
            .collect()
    }
}

/// What is drawn for one pose: per method, the bunny, the cylinder and its stripe.
struct Drawn {
    pose_deg: (f64, f64),
    bunnies: Vec<Arc<SkinnedPose>>,
    limbs: Vec<Arc<SkinnedPose>>,
    stripes: Vec<Vec<Vec3>>,
}

/// The built-in dance on its body, posed by every method at the demo's clock.
struct Dancer {
    motion: Motion,
    body: Arc<Body>,
    skinned: Skinned,
    /// The box one dancer stays in over the clip, its root over the origin (body units).
    clip_box: (Vec3, Vec3),
    /// Seconds into the clip.
    time_secs: f32,
    /// Per method, the body at `time_secs`, and how far its root is from over the origin.
    poses: Vec<(Arc<SkinnedPose>, Vec3)>,
}

impl Dancer {
    fn new() -> Result<Dancer, String> {
        let motion = crate::mocap::procedural::dance();
        let body = Body::cached(&motion.skeleton);
        let skinned = Skinned::new(
            &body.rest,
            &body.influences,
            motion.skeleton.joint_count(),
            &body.triangles,
        )?;
        let clip_box = crate::anim::fk::clip_box(&motion.skeleton, &motion.clip, true)
            .ok_or("the built-in dance has no frames")?;
        let mut dancer = Dancer {
            motion,
            body,
            skinned,
            clip_box,
            time_secs: 0.0,
            poses: Vec::new(),
        };
        dancer.pose();
        Ok(dancer)
    }

    /// The body at `time_secs` into the clip posed for `m`, and its root's place on the
    /// ground (what moves it back over the origin); `None` if the pose cannot be used.
    fn posed(&self, time_secs: f32, m: Method) -> Option<(Arc<SkinnedPose>, Vec3)> {
        let pose = self.motion.clip.sample(time_secs, Wrap::Loop);
        let xforms = body::pose_transforms(&self.motion.skeleton, pose.view());
        let root = xforms.first().map_or(DVec3::ZERO, |x| x.posed_center);
        let pose = self.skinned.pose(&xforms, m)?;
        Some((pose, Vec3::new(root.x as f32, 0.0, root.z as f32)))
    }

    /// Poses the body at `time_secs` for every method.
    fn pose(&mut self) {
        self.poses = Method::ALL
            .into_iter()
            .filter_map(|m| self.posed(self.time_secs, m))
            .collect();
    }

    /// The box one dancer stays in over the clip, at [`DANCER_HEIGHT`], standing over the
    /// origin.
    fn clip_box(&self) -> (Vec3, Vec3) {
        let scale = DANCER_HEIGHT / self.body.height as f32;
        (self.clip_box.0 * scale, self.clip_box.1 * scale)
    }

    /// The transform that stands a body posed by [`Dancer::posed`] at `base`, scaled to
    /// `height`.
    fn place(&self, shift: Vec3, base: Vec3, height: f32) -> Mat4 {
        let scale = height / self.body.height as f32;
        Mat4::from_scale_rotation_translation(Vec3::splat(scale), Quat::IDENTITY, base)
            * Mat4::from_translation(-shift)
    }
}

/// A crowd of [`CROWD_SIZE`] dancers, each at its own time in the clip, skinned every frame by
/// dual quaternions (what an engine would pick: rigid, no candy wrapper, the cheapest after LBS)
/// on the GPU, drawn on a square grid. `benches/skin.rs` times [`Crowd::pose`], the CPU's part
/// of a frame (sampling the clip and preparing each pose).
pub struct Crowd {
    dancer: Dancer,
    /// Per dancer, the body this frame and its root's place on the ground.
    poses: Vec<(Arc<SkinnedPose>, Vec3)>,
    /// Seconds the last frame's posing took on the CPU, and the whole frame (update to
    /// update).
    pose_secs: f64,
    frame_secs: Option<f64>,
    last_update: Option<std::time::Instant>,
}

impl Crowd {
    /// The crowd at the start of the clip, posed once.
    pub fn new() -> Result<Crowd, String> {
        let mut crowd = Crowd {
            dancer: Dancer::new()?,
            poses: Vec::new(),
            pose_secs: 0.0,
            frame_secs: None,
            last_update: None,
        };
        crowd.pose(0.0);
        Ok(crowd)
    }

    /// Moves the clock on by `dt_secs` and poses every dancer (its joints for the GPU and its
    /// outline), timing it.
    pub fn pose(&mut self, dt_secs: f32) {
        use rayon::prelude::*;
        let now = std::time::Instant::now();
        if let Some(before) = self.last_update {
            self.frame_secs = Some((now - before).as_secs_f64());
        }
        self.last_update = Some(now);
        let d = &mut self.dancer;
        let duration = d.motion.clip.duration_secs().max(1e-3);
        d.time_secs = (d.time_secs + dt_secs).rem_euclid(duration);
        let (d, t) = (&self.dancer, self.dancer.time_secs);
        self.poses = (0..CROWD_SIZE)
            .into_par_iter()
            .filter_map(|i| {
                // Phases spread by the golden ratio, so that neighbours do not move together.
                let phase = (i as f32 * 0.618_034).fract() * duration;
                d.posed(t + phase, Method::Dqs)
            })
            .collect();
        self.pose_secs = now.elapsed().as_secs_f64();
    }

    /// How many dancers were posed in the last frame.
    pub fn dancers(&self) -> usize {
        self.poses.len()
    }

    /// Where dancer `i` stands: a square grid on the ground, centred on the origin.
    fn at(i: usize) -> Vec3 {
        let side = (CROWD_SIZE as f32).sqrt().ceil() as usize;
        let (row, column) = ((i / side) as f32, (i % side) as f32);
        let middle = (side as f32 - 1.0) * 0.5;
        Vec3::new(column - middle, 0.0, row - middle) * CROWD_SPACING
    }
}

/// The crowd (K): how many dancers, their height and the distance between them (units).
pub const CROWD_SIZE: usize = 1_000;
const CROWD_HEIGHT: f32 = 1.0;
const CROWD_SPACING: f32 = 0.8;

/// The skinning demo.
pub struct Skinning {
    twist_deg: f64,
    bend_deg: f64,
    bunny: Skinned,
    limb: Skinned,
    /// The drawn cylinder's stripe, along segment 0 of each ring.
    stripe: Stripe,
    drawn: Drawn,
    figures: Option<Figures>,
    sweep: Option<Sweep>,
    figures_worker: Worker<Result<Figures, String>>,
    sweep_worker: Worker<Result<Sweep, String>>,
    /// The pose and the bend last asked of the workers.
    requested: Option<(f64, f64)>,
    requested_bend: Option<f64>,
    error: Option<String>,
    /// The dancer, while it is on show (D).
    dancer: Option<Dancer>,
    /// The crowd, while it is on show (K).
    crowd: Option<Crowd>,
    /// The dancer or the crowd came or went: the view frames its content again.
    reframe: bool,
}

impl Default for Skinning {
    fn default() -> Self {
        Self::new()
    }
}

impl Skinning {
    /// Twisted 150°, not bent; the figures are measured at the first update.
    pub fn new() -> Self {
        let drawn_rig = rig::twist_rig_with(DRAWN_SEGMENTS, DRAWN_RINGS_PER_UNIT);
        let rings = drawn_rig.ring_vertices.len() / DRAWN_SEGMENTS;
        // The bundled bunny and the rig are tested (tests/anim/skin): failing here would be a
        // build defect.
        let bunny = Skinned::bunny().expect("the bundled bunny binds");
        let limb = Skinned::new(
            &drawn_rig.rest,
            &drawn_rig.influences,
            2,
            &drawn_rig.triangles,
        )
        .expect("the twist rig binds");
        let line: Vec<usize> = (0..rings).map(|k| k * DRAWN_SEGMENTS).collect();
        let stripe = Stripe::new(&drawn_rig, &line);
        let mut demo = Self {
            twist_deg: OPENING_TWIST_DEG,
            bend_deg: 0.0,
            bunny,
            limb,
            stripe,
            drawn: Drawn {
                pose_deg: (f64::NAN, f64::NAN),
                bunnies: Vec::new(),
                limbs: Vec::new(),
                stripes: Vec::new(),
            },
            figures: None,
            sweep: None,
            figures_worker: Worker::default(),
            sweep_worker: Worker::default(),
            requested: None,
            requested_bend: None,
            error: None,
            dancer: None,
            crowd: None,
            reframe: false,
        };
        demo.pose_drawn();
        demo
    }

    /// Sets the twist and bend (degrees), as the sliders do.
    pub fn set_pose(&mut self, twist_deg: f64, bend_deg: f64) {
        self.twist_deg = twist_deg.clamp(0.0, TWIST_MAX_DEG);
        self.bend_deg = bend_deg.clamp(0.0, BEND_MAX_DEG);
    }

    /// The figures last measured, if any.
    pub fn figures(&self) -> Option<&Figures> {
        self.figures.as_ref()
    }

    /// Whether the dancer is on show, and its body's vertex count.
    pub fn dancer_vertices(&self) -> Option<usize> {
        self.dancer.as_ref().map(|d| d.body.rest.len())
    }

    /// The crowd's dancers posed in the last frame, while it is on show.
    pub fn crowd_dancers(&self) -> Option<usize> {
        self.crowd.as_ref().map(Crowd::dancers)
    }

    /// The volume-against-twist curves last measured, if any.
    pub fn sweep(&self) -> Option<&Sweep> {
        self.sweep.as_ref()
    }

    /// Poses the drawn meshes again if the pose changed.
    fn pose_drawn(&mut self) {
        let pose_deg = (self.twist_deg, self.bend_deg);
        if self.drawn.pose_deg == pose_deg {
            return;
        }
        let (twist, bend) = (self.twist_deg.to_radians(), self.bend_deg.to_radians());
        let bunny_pose = bunny_pose(twist, bend);
        let limb_pose = rig::twist_pose(twist, bend);
        let mut drawn = Drawn {
            pose_deg,
            bunnies: Vec::new(),
            limbs: Vec::new(),
            stripes: Vec::new(),
        };
        for m in Method::ALL {
            drawn.bunnies.extend(self.bunny.pose(&bunny_pose, m));
            drawn.limbs.extend(self.limb.pose(&limb_pose, m));
            drawn.stripes.push(self.stripe.pose(&limb_pose, m));
        }
        self.drawn = drawn;
    }

    /// Asks the workers for what the pose and bend need and takes what they have finished.
    fn measure_in_background(&mut self) {
        if let Some(result) = self.figures_worker.poll() {
            match result {
                Ok(f) => self.figures = Some(f),
                Err(e) => self.error = Some(e),
            }
        }
        if let Some(result) = self.sweep_worker.poll() {
            match result {
                Ok(s) => self.sweep = Some(s),
                Err(e) => self.error = Some(e),
            }
        }
        let pose = (self.twist_deg, self.bend_deg);
        if self.requested != Some(pose) {
            self.requested = Some(pose);
            self.figures_worker
                .request(TEXT.measuring.get(), move |_| measure(pose.0, pose.1));
        }
        if self.requested_bend != Some(self.bend_deg) {
            let bend = self.bend_deg;
            self.requested_bend = Some(bend);
            self.sweep_worker
                .request(TEXT.sweeping.get(), move |_| sweep(bend));
        }
    }

    /// The point `[across, up]` of cell `k` (0 and 1 above, 2 and 3 below), from the base of
    /// the cell, in the scene.
    fn in_cell(k: usize, [x, y]: [f32; 2]) -> Vec3 {
        let across = Quat::from_rotation_y(FACING_YAW) * Vec3::X;
        let column = (k % 2) as f32 - 0.5;
        let row = (1 - k / 2) as f32;
        across * (CELL_ACROSS * column + x) + Vec3::Y * (CELL_UP * row + y)
    }

    /// Where dancer `k` stands: in one row across the view as a camera first looks, each in
    /// its share of the width.
    fn dancer_at(k: usize) -> Vec3 {
        let middle = (Method::ALL.len() as f32 - 1.0) * 0.5;
        crate::render::OrbitCamera::first_right() * DANCER_SPACING * (k as f32 - middle)
    }

    fn plot_ui(&self, ui: &mut egui::Ui) {
        let width = ui.available_width();
        let now_x = self.twist_deg;
        Plot::new("skinning volume")
            .width(width)
            .height((width * 0.7).clamp(80.0, 360.0))
            .x_axis_label(TEXT.x_axis.get())
            .y_axis_label(TEXT.y_axis.get())
            .include_x(0.0)
            .include_x(180.0)
            .include_y(80.0)
            .include_y(101.0)
            .allow_scroll(false)
            .show_as(ui, "skinning volume", "", |plot| {
                if let Some(s) = &self.sweep {
                    for (k, m) in Method::ALL.into_iter().enumerate() {
                        let points: Vec<[f64; 2]> = rig::SWEEP_DEG
                            .iter()
                            .zip(&s.curves[k])
                            .map(|(d, t)| [*d, t.volume_ratio * 100.0])
                            .collect();
                        plot.line(
                            Line::new(names(m).0, PlotPoints::from(points))
                                .color(egui_color(SKIN_METHOD_COLORS[k]))
                                .width(if m == Method::Lbs { 2.0 } else { 1.5 }),
                        );
                    }
                    if s.bend_deg == 0.0 {
                        let closed: Vec<[f64; 2]> = (0..=90)
                            .map(|i| {
                                let d = 2.0 * i as f64;
                                [d, (11.0 + d.to_radians().cos()) / 12.0 * 100.0]
                            })
                            .collect();
                        plot.line(
                            Line::new(TEXT.closed_form.get(), PlotPoints::from(closed))
                                .color(palette::egui_color(palette::ORIGINAL_GREY))
                                .style(LineStyle::dashed_loose())
                                .width(1.0),
                        );
                    }
                }
                if let Some(f) = &self.figures {
                    let marks: Vec<[f64; 2]> = f
                        .measures
                        .iter()
                        .map(|t| [now_x, t.volume_ratio * 100.0])
                        .collect();
                    plot.points(
                        Points::new(TEXT.now.get(), PlotPoints::from(marks))
                            .radius(4.0)
                            .color(egui::Color32::WHITE),
                    );
                }
            });
    }
}

impl Demo for Skinning {
    fn update(&mut self, dt_secs: f32) {
        self.pose_drawn();
        self.measure_in_background();
        if let Some(d) = &mut self.dancer {
            let duration = d.motion.clip.duration_secs().max(1e-3);
            d.time_secs = (d.time_secs + dt_secs).rem_euclid(duration);
            d.pose();
        }
        if let Some(c) = &mut self.crowd {
            c.pose(dt_secs);
        }
    }

    fn ui(&mut self, ui: &mut egui::Ui, _shared: &Shared) {
        crate::ui::wrap::heading(ui, TEXT.heading.get());
        crate::ui::wrap::rich(ui, TEXT.intro.get());
        let (mut twist, mut bend) = (self.twist_deg, self.bend_deg);
        fitted_slider(
            ui,
            egui::Slider::new(&mut twist, 0.0..=TWIST_MAX_DEG).suffix("°"),
            TEXT.twist.get(),
            "360.0°",
        );
        fitted_slider(
            ui,
            egui::Slider::new(&mut bend, 0.0..=BEND_MAX_DEG).suffix("°"),
            TEXT.bend.get(),
            "120.0°",
        );
        self.set_pose(twist, bend);
        for m in Method::ALL {
            crate::ui::widgets::legend_row(ui, SKIN_METHOD_COLORS[slot(m)], names(m).0);
        }
        crate::ui::widgets::legend_row(ui, palette::ORIGINAL_GREY, TEXT.closed_form.get());
        if let Some(d) = &self.dancer {
            let n = d.body.rest.len();
            crate::ui::wrap::rich(ui, TEXT.dancer.fill(&[("vertices", &n)]));
        }
        if let Some(c) = &self.crowd {
            let ms = |s: f64| crate::readout::format_number(s * 1e3);
            let frame = c.frame_secs.map_or("–".to_string(), ms);
            crate::ui::wrap::rich(
                ui,
                TEXT.crowd_note.fill(&[
                    ("n", &c.dancers()),
                    ("vertices", &c.dancer.body.rest.len()),
                    ("pose", &ms(c.pose_secs)),
                    ("frame", &frame),
                ]),
            );
        }
        self.figures_worker.status_ui(ui);
        self.sweep_worker.status_ui(ui);
        if let Some(e) = &self.error {
            crate::ui::wrap::colored(ui, palette::ERROR_RED, e.as_str());
        }
        ui.separator();
        placed::scope(ui, "plot: skinning volume", |ui| {
            crate::ui::wrap::strong(ui, TEXT.plot_title.get());
            self.plot_ui(ui);
        });
    }

    fn scene(&self, draw: &mut DrawData, _shared: &Shared) {
        draw.grid_spacing = Some(0.5);
        let facing = Quat::from_rotation_y(FACING_YAW);
        // The cylinder bends toward +Z; a quarter turn more puts the bend across the view.
        let limb_turn = facing * Quat::from_rotation_y(std::f32::consts::FRAC_PI_2);
        if let Some(c) = &self.crowd {
            let color = SKIN_METHOD_COLORS[slot(Method::Dqs)];
            for (i, (pose, shift)) in c.poses.iter().enumerate() {
                let at = c.dancer.place(*shift, Crowd::at(i), CROWD_HEIGHT);
                draw.skinned(pose.clone(), at, color);
            }
            return;
        }
        if let Some(d) = &self.dancer {
            for (k, (pose, shift)) in d.poses.iter().enumerate() {
                let color = SKIN_METHOD_COLORS[k];
                let base = Self::dancer_at(k);
                let name_up = d.clip_box().1.y + DANCER_NAME_ROOM * DANCER_HEIGHT;
                draw.label(base + Vec3::Y * name_up, names(Method::ALL[k]).1, color);
                draw.skinned_figure(pose.clone(), d.place(*shift, base, DANCER_HEIGHT), color);
            }
            return;
        }
        for (k, m) in Method::ALL.into_iter().enumerate() {
            let color = SKIN_METHOD_COLORS[k];
            let bunny_at = Mat4::from_scale_rotation_translation(
                Vec3::splat(BUNNY_SCALE),
                facing,
                Self::in_cell(k, BUNNY_AT),
            );
            let limb_at = Mat4::from_scale_rotation_translation(
                Vec3::splat(LIMB_SCALE),
                limb_turn,
                Self::in_cell(k, LIMB_AT),
            );
            draw.label(Self::in_cell(k, [0.0, NAME_UP]), names(m).1, color);
            if let Some(pose) = self.drawn.bunnies.get(k) {
                draw.skinned(pose.clone(), bunny_at, color);
            }
            if let Some(pose) = self.drawn.limbs.get(k) {
                draw.skinned(pose.clone(), limb_at, color);
            }
            if let Some(stripe) = self.drawn.stripes.get(k) {
                let points: Vec<Vec3> = stripe
                    .iter()
                    .map(|&p| limb_at.transform_point3(p))
                    .collect();
                draw.polyline(&points, palette::SKIN_STRIPE, 2.5);
            }
            if let Some(f) = &self.figures {
                let t = &f.measures[k];
                // Rounding noise of a section that is 0 in exact arithmetic (6e-15 %) shows as 0,
                // as its readout does.
                let shown =
                    |x: f64| crate::readout::format_number(if x.abs() < 1e-9 { 0.0 } else { x });
                let volume = shown(t.volume_ratio * 100.0);
                let section = shown(t.min_section_ratio * 100.0);
                let text = TEXT
                    .figures
                    .fill(&[("volume", &volume), ("section", &section)]);
                draw.label(Self::in_cell(k, [0.0, FIGURES_UP]), text, color);
            }
        }
    }

    fn readouts(&self) -> Vec<Readout> {
        let mut out = Vec::new();
        let label = |text: crate::text::Tr, m: Method| text.fill(&[("method", &names(m).0)]);
        if let Some(f) = &self.figures {
            for (k, m) in Method::ALL.into_iter().enumerate() {
                let t = &f.measures[k];
                let volume = Readout::quantity(
                    format!("{}-volume", m.id()),
                    label(TEXT.volume, m),
                    t.volume_ratio * 100.0,
                    "%",
                );
                let section = Readout::quantity(
                    format!("{}-min-section", m.id()),
                    label(TEXT.section, m),
                    t.min_section_ratio * 100.0,
                    "%",
                )
                .resolution(1e-9);
                // Headlines: what LBS loses, and what the talk's blend keeps.
                let (volume, section) = match m {
                    Method::Lbs => (
                        volume.headline(SKIN_METHOD_COLORS[k]),
                        section.headline(SKIN_METHOD_COLORS[k]),
                    ),
                    Method::QExp => (volume.headline(SKIN_METHOD_COLORS[k]), section),
                    _ => (volume, section),
                };
                out.push(volume);
                out.push(section);
            }
            out.push(Readout::count("vertices", TEXT.vertices.get(), f.vertices));
        }
        if let Some(sw) = &self.sweep {
            for (k, m) in Method::ALL.into_iter().enumerate() {
                out.push(Readout::quantity(
                    format!("{}-jump", m.id()),
                    label(TEXT.jump, m),
                    sw.jumps[k] * 100.0,
                    "%",
                ));
            }
        }
        if let Some(c) = &self.crowd {
            out.push(Readout::count("crowd", TEXT.crowd.get(), c.dancers()));
            out.push(Readout::timing(
                "crowd-pose-ms",
                TEXT.crowd_pose.get(),
                c.pose_secs * 1e3,
                "ms",
            ));
            if let Some(f) = c.frame_secs {
                out.push(
                    Readout::timing("crowd-frame-ms", TEXT.crowd_frame.get(), f * 1e3, "ms")
                        .headline(SKIN_METHOD_COLORS[slot(Method::Dqs)]),
                );
            }
        }
        out.push(Readout::quantity(
            "twist",
            TEXT.twist.get(),
            self.twist_deg,
            "°",
        ));
        out.push(Readout::quantity(
            "bend",
            TEXT.bend.get(),
            self.bend_deg,
            "°",
        ));
        out
    }

    fn key(&mut self, key: egui::Key) -> bool {
        match key {
            egui::Key::C => self.set_pose(180.0, 0.0),
            egui::Key::J => {
                let next = if self.twist_deg == JUMP_SIDES_DEG[0] {
                    JUMP_SIDES_DEG[1]
                } else {
                    JUMP_SIDES_DEG[0]
                };
                self.set_pose(next, 0.0);
            }
            egui::Key::B => self.set_pose(0.0, 90.0),
            egui::Key::K => {
                self.reframe = true;
                self.crowd = match self.crowd.take() {
                    Some(_) => None,
                    None => match Crowd::new() {
                        Ok(c) => Some(c),
                        Err(e) => {
                            self.error = Some(e);
                            None
                        }
                    },
                };
            }
            egui::Key::D => {
                self.reframe = true;
                self.dancer = match self.dancer.take() {
                    Some(_) => None,
                    None => match Dancer::new() {
                        Ok(d) => Some(d),
                        Err(e) => {
                            self.error = Some(e);
                            None
                        }
                    },
                };
            }
            _ => return false,
        }
        true
    }

    fn cancel(&mut self) {
        self.figures_worker.cancel();
        self.sweep_worker.cancel();
    }

    fn stopping(&self) -> bool {
        self.figures_worker.stopping() || self.sweep_worker.stopping()
    }

    fn busy(&self) -> bool {
        self.figures_worker.busy()
            || self.sweep_worker.busy()
            || self.requested != Some((self.twist_deg, self.bend_deg))
            || self.requested_bend != Some(self.bend_deg)
    }

    fn take_reframe(&mut self) -> bool {
        std::mem::take(&mut self.reframe)
    }

    fn extent(&self) -> Option<(Vec3, f32)> {
        if self.crowd.is_some() {
            let half = Crowd::at(0).abs().max_element() + CROWD_SPACING;
            return Some((
                Vec3::Y * CROWD_HEIGHT * 0.5,
                half * std::f32::consts::SQRT_2,
            ));
        }
        if let Some(d) = &self.dancer {
            // One dancer over the clip, in the row's middle; `across` holds the rest of it.
            let (lo, hi) = d.clip_box();
            // The names above the heads fit in the room the view has above the row.
            let pad = body::RADIUS_PER_HEIGHT as f32 * DANCER_HEIGHT;
            return Some(super::scene::sphere_within((lo, hi), pad));
        }
        // The cells with their labels lie in a plane facing the view: across ±(CELL_ACROSS/2 +
        // 1.3), up from the lower figures to the upper names. The larger half of the two is
        // what must fit the view's narrower side.
        let (lo, hi) = (FIGURES_UP, CELL_UP + NAME_UP);
        let half_across = CELL_ACROSS * 0.5 + 1.3;
        let half_up = (hi - lo) * 0.5;
        Some((Vec3::Y * (lo + hi) * 0.5, half_across.max(half_up)))
    }

    fn across(&self) -> f32 {
        match self.dancer {
            Some(_) => DANCER_SPACING * Method::ALL.len() as f32 * 0.5,
            None => 0.0,
        }
    }

    fn set_control(&mut self, id: &str, value: f64) -> bool {
        match id {
            "twist" => self.set_pose(value, self.bend_deg),
            "bend" => self.set_pose(self.twist_deg, value),
            _ => return false,
        }
        true
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The bunny's neck turns the head and ears with it and leaves the haunches where they are.
    #[test]
    fn the_neck_pose_moves_the_head_and_not_the_body() {
        let pose = bunny_pose(1.0, 0.5);
        assert_eq!(pose[0].rotation, DQuat::IDENTITY);
        assert_eq!(pose[0].posed_center, pose[0].rest_center);
        let bones = bind::bunny_bones();
        // The head joint sits on the neck bone: it moves with the neck's rotation about the
        // neck joint, which a twist about that very bone leaves fixed and a bend does not.
        let twisted = bunny_pose(1.0, 0.0);
        assert!((twisted[2].posed_center - bones[2].head).length() < 1e-12);
        assert!((pose[2].posed_center - bones[2].head).length() > 0.05);
        assert!(pose[3].rotation.dot(pose[1].rotation).abs() > 1.0 - 1e-12);
    }
}
