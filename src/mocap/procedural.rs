//! Built-in motions, so the app runs with no files: a CMU-like 31-joint skeleton and
//! deterministic clips on it, each chosen to show one of the talk's points.
//!
//! * [`dance`]: two full pirouettes (the root's Y channel runs past 720°) and arm swings whose
//!   middle (Y) ZYX angle crosses ±90°, i.e. through Euler gimbal lock;
//! * [`walk`]: a walk family parameterised by speed and turn rate (the blend-space inputs);
//! * [`jump`]: crouch, take-off, flight, landing.
//!
//! The skeleton copies the layout and MotionBuilder-style names of the cgspeed CMU BVH files
//! (same joint order, zero-length `LHipJoint`/`Neck`/`LeftShoulder`/`LeftFingerBase` joints,
//! ZYX channels, root with `Xposition Yposition Zposition`), in the same length units (CMU ASF
//! units: [`UNIT_METRES`] metres each), Y up, facing +Z, left side at +X, with straight legs so
//! the rest pose stands on y = 0. Motions are written as smooth channel curves (degrees), the
//! way a capture file stores them, then read into a [`Clip`] like any BVH.

use super::Motion;
use super::clip::Clip;
use super::skeleton::{Channel, ChannelOrder, EndSite, Joint, Skeleton};
use crate::rotation::euler::Axis;
use glam::Vec3;
use std::f32::consts::{PI, TAU};

/// Metres per skeleton length unit (CMU ASF units: 1 / 0.45 inch).
pub const UNIT_METRES: f32 = 0.0254 / 0.45;

/// Frames per second of the built-in clips.
pub const FPS: f32 = 60.0;

/// Height of the hips above the floor in the rest pose (units).
pub const HIP_HEIGHT: f32 = 16.8;

/// (name, parent, offset) of the 31 joints, parents first, in the CMU BVH order.
const JOINTS: [(&str, Option<usize>, [f32; 3]); 31] = [
    ("Hips", None, [0.0, HIP_HEIGHT, 0.0]),
    ("LHipJoint", Some(0), [0.0, 0.0, 0.0]),
    ("LeftUpLeg", Some(1), [1.6, -1.8, 0.0]),
    ("LeftLeg", Some(2), [0.0, -7.2, 0.0]),
    ("LeftFoot", Some(3), [0.0, -7.2, 0.0]),
    ("LeftToeBase", Some(4), [0.0, -0.6, 2.2]),
    ("RHipJoint", Some(0), [0.0, 0.0, 0.0]),
    ("RightUpLeg", Some(6), [-1.6, -1.8, 0.0]),
    ("RightLeg", Some(7), [0.0, -7.2, 0.0]),
    ("RightFoot", Some(8), [0.0, -7.2, 0.0]),
    ("RightToeBase", Some(9), [0.0, -0.6, 2.2]),
    ("LowerBack", Some(0), [0.0, 0.0, 0.0]),
    ("Spine", Some(11), [0.0, 2.0, -0.1]),
    ("Spine1", Some(12), [0.0, 2.0, 0.0]),
    ("Neck", Some(13), [0.0, 0.0, 0.0]),
    ("Neck1", Some(14), [0.0, 1.8, 0.1]),
    ("Head", Some(15), [0.0, 1.7, 0.0]),
    ("LeftShoulder", Some(13), [0.0, 0.0, 0.0]),
    ("LeftArm", Some(17), [3.2, 1.3, -0.3]),
    ("LeftForeArm", Some(18), [5.0, 0.0, 0.0]),
    ("LeftHand", Some(19), [3.5, 0.0, 0.0]),
    ("LeftFingerBase", Some(20), [0.0, 0.0, 0.0]),
    ("LFingers", Some(21), [0.7, 0.0, 0.0]),
    ("LThumb", Some(20), [0.0, 0.0, 0.0]),
    ("RightShoulder", Some(13), [0.0, 0.0, 0.0]),
    ("RightArm", Some(24), [-3.2, 1.3, -0.3]),
    ("RightForeArm", Some(25), [-5.0, 0.0, 0.0]),
    ("RightHand", Some(26), [-3.5, 0.0, 0.0]),
    ("RightFingerBase", Some(27), [0.0, 0.0, 0.0]),
    ("RFingers", Some(28), [-0.7, 0.0, 0.0]),
    ("RThumb", Some(27), [0.0, 0.0, 0.0]),
];

/// (parent, offset) of the 7 End Sites, as in the CMU files.
const END_SITES: [(usize, [f32; 3]); 7] = [
    (5, [0.0, 0.0, 1.2]),
    (10, [0.0, 0.0, 1.2]),
    (16, [0.0, 1.8, 0.0]),
    (22, [0.6, 0.0, 0.0]),
    (23, [0.6, 0.0, 0.6]),
    (29, [-0.6, 0.0, 0.0]),
    (30, [-0.6, 0.0, 0.6]),
];

// Joint indices used by the motions.
const HIPS: usize = 0;
const L_UP_LEG: usize = 2;
const L_LEG: usize = 3;
const L_FOOT: usize = 4;
const R_UP_LEG: usize = 7;
const R_LEG: usize = 8;
const R_FOOT: usize = 9;
const LOWER_BACK: usize = 11;
const SPINE: usize = 12;
const SPINE1: usize = 13;
const NECK1: usize = 15;
const HEAD: usize = 16;
const L_ARM: usize = 18;
const L_FORE_ARM: usize = 19;
const R_ARM: usize = 25;
const R_FORE_ARM: usize = 26;

/// The built-in CMU-like skeleton (31 joints, 7 End Sites, 96 channels).
pub fn cmu_skeleton() -> Skeleton {
    use Axis::{X, Y, Z};
    let rot = [
        Channel::Rotation(Z),
        Channel::Rotation(Y),
        Channel::Rotation(X),
    ];
    let joints = JOINTS
        .iter()
        .map(|&(name, parent, offset)| {
            let mut channels = Vec::new();
            if parent.is_none() {
                channels.extend([X, Y, Z].map(Channel::Position));
            }
            channels.extend(rot);
            Joint {
                name: name.to_string(),
                parent,
                offset: Vec3::from_array(offset),
                channels,
            }
        })
        .collect();
    let end_sites = END_SITES
        .iter()
        .map(|&(parent, offset)| EndSite {
            name: format!("{}_end", JOINTS[parent].0),
            parent,
            offset: Vec3::from_array(offset),
        })
        .collect();
    Skeleton {
        joints,
        end_sites,
        channel_order: ChannelOrder::Intrinsic,
    }
}

/// One frame being authored: root position and per-joint ZYX angles in degrees.
struct Frame {
    root: Vec3,
    /// Per joint: [Z, Y, X] degrees, the channel order.
    zyx: [[f32; 3]; 31],
}

impl Frame {
    fn new(root: Vec3) -> Frame {
        Frame {
            root,
            zyx: [[0.0; 3]; 31],
        }
    }
    fn set(&mut self, joint: usize, z: f32, y: f32, x: f32) {
        self.zyx[joint] = [z, y, x];
    }
}

/// A motion from `frames` frames of the closure `pose(t_secs)`, at [`FPS`].
fn author(frames: usize, pose: impl Fn(f32) -> Frame) -> Motion {
    let skeleton = cmu_skeleton();
    let mut channels = Vec::with_capacity(frames * skeleton.channel_count());
    for f in 0..frames {
        let frame = pose(f as f32 / FPS);
        channels.extend(frame.root.to_array().map(f64::from));
        for zyx in frame.zyx {
            channels.extend(zyx.map(f64::from));
        }
    }
    // The channel layout matches `cmu_skeleton` by construction, so this cannot fail.
    let clip = Clip::from_channels(&skeleton, 1.0 / FPS, &channels)
        .unwrap_or_else(|e| unreachable!("built-in clip: {e}"));
    Motion { skeleton, clip }
}

/// Smooth 0 → 1 over [a, b] (cubic smoothstep), 0 before, 1 after.
fn ease(t: f32, a: f32, b: f32) -> f32 {
    let x = ((t - a) / (b - a)).clamp(0.0, 1.0);
    x * x * (3.0 - 2.0 * x)
}

/// Arms hanging at the sides: shoulder Z down, a slight elbow bend.
fn arms_down(f: &mut Frame, swing_deg: f32, elbow_deg: f32) {
    f.set(L_ARM, -72.0, swing_deg, 0.0);
    f.set(R_ARM, 72.0, swing_deg, 0.0);
    f.set(L_FORE_ARM, 0.0, -elbow_deg, 0.0);
    f.set(R_FORE_ARM, 0.0, elbow_deg, 0.0);
}

/// Sets one leg: hip flexion `hip` (degrees, negative: thigh forward), knee `knee` (positive:
/// bent) and an ankle that keeps the foot roughly level. Returns the height of the leg's lowest
/// point (ankle, toe base, toe tip) relative to the hips, given the pelvis pitch `pitch` (the
/// hips' X angle; roll and yaw are ignored, which is within a centimetre here), so callers
/// can put the hips where the feet touch the floor.
fn leg(f: &mut Frame, side_left: bool, hip: f32, knee: f32, pitch: f32) -> f32 {
    let (up, low, foot) = if side_left {
        (L_UP_LEG, L_LEG, L_FOOT)
    } else {
        (R_UP_LEG, R_LEG, R_FOOT)
    };
    let ankle = -(hip + knee) * 0.8;
    f.set(up, 0.0, 0.0, hip);
    f.set(low, 0.0, 0.0, knee);
    f.set(foot, 0.0, 0.0, ankle);
    // Rx(θ) takes (0, y, z) to (0, y·cosθ − z·sinθ, …): heights along the sagittal chain.
    let (p, t, s, g) = [
        pitch,
        pitch + hip,
        pitch + hip + knee,
        pitch + hip + knee + ankle,
    ]
    .map(f32::to_radians)
    .into();
    let ankle_y = -1.8 * p.cos() - 7.2 * t.cos() - 7.2 * s.cos();
    let toe_base = -0.6 * g.cos() - 2.2 * g.sin();
    let toe_tip = toe_base - 1.2 * g.sin();
    ankle_y + toe_base.min(toe_tip).min(0.0)
}

/// A built-in motion by name: what `--builtin` picks and what a demo of the talk opens with.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Builtin {
    /// [`dance`].
    Dance,
    /// [`walk`] at 1.4 m/s, turning 20°/s.
    Walk,
    /// [`jump`].
    Jump,
}

impl Builtin {
    /// Every built-in motion.
    pub const ALL: [Builtin; 3] = [Builtin::Dance, Builtin::Walk, Builtin::Jump];

    /// `dance`, `walk` or `jump`, as `--builtin` takes it.
    pub fn id(self) -> &'static str {
        match self {
            Builtin::Dance => "dance",
            Builtin::Walk => "walk",
            Builtin::Jump => "jump",
        }
    }

    /// The motion.
    pub fn motion(self) -> Motion {
        match self {
            Builtin::Dance => dance(),
            Builtin::Walk => walk(1.4, 20.0),
            Builtin::Jump => jump(),
        }
    }
}

/// Hips height that puts the lower of two legs (heights from [`leg`]) on the floor.
fn grounded(left: f32, right: f32) -> f32 {
    -left.min(right)
}

/// Dance: 8 s. Two eased full turns on the spot (root Y 0 → 720°) with one leg drawn up, then
/// side steps with big arm swings; the arms' Y angle sweeps through ±90° (ZYX gimbal lock) and
/// the root's Y channel runs past 360° twice.
pub fn dance() -> Motion {
    author((8.0 * FPS) as usize, |t| {
        let spin = 720.0 * ease(t, 0.5, 4.0);
        let rise = ease(t, 0.3, 0.8) - ease(t, 3.8, 4.3);
        let step = ease(t, 4.3, 4.8);
        let sway = (TAU * 0.5 * (t - 4.3)).sin() * step;
        // Step-touch after the turns: each knee lifts in turn, the hips shift over the
        // standing leg and roll up on the lifted side.
        let lift_l = sway.max(0.0).powi(2);
        let lift_r = (-sway).max(0.0).powi(2);
        let mut f = Frame::new(Vec3::new(-2.5 * sway, 0.0, 0.0));
        f.set(HIPS, 4.0 * sway, spin, 0.0);
        // Pirouette: right thigh up and knee bent (passé), standing leg straight.
        let l = leg(
            &mut f,
            true,
            -6.0 * step - 35.0 * lift_l,
            10.0 * step + 60.0 * lift_l,
            0.0,
        );
        let r = leg(
            &mut f,
            false,
            -70.0 * rise - 6.0 * step - 35.0 * lift_r,
            100.0 * rise + 10.0 * step + 60.0 * lift_r,
            0.0,
        );
        f.root.y = grounded(l, r);
        f.set(LOWER_BACK, -6.0 * sway, 0.0, 5.0 * step);
        f.set(SPINE, -4.0 * sway, -10.0 * rise, 0.0);
        f.set(SPINE1, 0.0, 0.0, 0.0);
        f.set(NECK1, 0.0, 20.0 * rise * (TAU * t).sin(), 0.0);
        f.set(HEAD, 5.0 * sway, 0.0, -5.0 * step);
        // Arms: rounded in front during the turns, then wide swings through Y = ±90°.
        let swing = (TAU * 0.5 * (t - 4.3)).sin();
        let l_y = -60.0 * rise + step * (-40.0 + 80.0 * swing);
        let r_y = 60.0 * rise + step * (40.0 + 80.0 * swing);
        let lift = 30.0 * rise + 20.0 * step;
        f.set(L_ARM, -72.0 + lift, l_y, 0.0);
        f.set(R_ARM, 72.0 - lift, r_y, 0.0);
        f.set(L_FORE_ARM, 0.0, -30.0 * rise - 15.0, 0.0);
        f.set(R_FORE_ARM, 0.0, 30.0 * rise + 15.0, 0.0);
        f
    })
}

/// Step length (metres) of a walk at `speed_mps`: longer steps when faster, as people do.
fn step_length_m(speed_mps: f32) -> f32 {
    0.35 + 0.3 * speed_mps
}

/// Seconds per gait cycle (two steps) of [`walk`] at `speed_mps` (clamped as there); 2 s at 0.
pub fn walk_cycle_secs(speed_mps: f32) -> f32 {
    let v = clamp_finite(speed_mps, 0.0, 3.0);
    if v < 0.05 {
        2.0
    } else {
        2.0 * step_length_m(v) / v
    }
}

fn clamp_finite(x: f32, lo: f32, hi: f32) -> f32 {
    if x.is_finite() { x.clamp(lo, hi) } else { 0.0 }
}

/// Walk: two gait cycles at `speed_mps` (metres per second, clamped to 0..3; 0 stands and
/// breathes) turning at `turn_rate_deg_per_sec` (positive turns left, i.e. counter-clockwise
/// seen from above; clamped to ±180). Legs and arms swing in opposition, the pelvis bobs twice
/// per cycle and rolls, the root moves along the turning heading.
pub fn walk(speed_mps: f32, turn_rate_deg_per_sec: f32) -> Motion {
    let speed = clamp_finite(speed_mps, 0.0, 3.0);
    let turn = clamp_finite(turn_rate_deg_per_sec, -180.0, 180.0);
    let cycle = walk_cycle_secs(speed);
    let frames = (2.0 * cycle * FPS).round() as usize;
    let gait = (speed / 1.4).min(1.5);
    let speed_units = speed / UNIT_METRES;
    author(frames.max(2), |t| {
        let phase = TAU * t / cycle;
        let heading = turn * t;
        // Constant turn rate: the root runs along a circle arc (or a line with no turn).
        let w = turn.to_radians();
        let (x, z) = if w.abs() < 1e-4 {
            (0.0, speed_units * t)
        } else {
            let r = speed_units / w;
            (r * (1.0 - (w * t).cos()), r * (w * t).sin())
        };
        let hip_amp = 25.0 * gait;
        let breathe = 0.08 * (TAU * t / 4.0).sin() * (1.0 - gait.min(1.0));
        let mut f = Frame::new(Vec3::new(x, 0.0, z));
        let pitch = 3.0 * gait;
        f.set(HIPS, 4.0 * gait * phase.sin(), heading, pitch);
        let [l, r] = [phase, phase + PI].map(|p| {
            let swing = p.cos().max(0.0);
            (-hip_amp * p.sin() - 4.0, 8.0 + 45.0 * gait * swing * swing)
        });
        let l = leg(&mut f, true, l.0, l.1, pitch);
        let r = leg(&mut f, false, r.0, r.1, pitch);
        // The hips ride on the stance leg: highest at mid-stance, lowest at double support.
        f.root.y = grounded(l, r) + breathe;
        f.set(LOWER_BACK, 0.0, -6.0 * gait * phase.sin(), 2.0 + 3.0 * gait);
        f.set(
            SPINE,
            -2.0 * gait * phase.sin(),
            -4.0 * gait * phase.sin(),
            0.0,
        );
        f.set(HEAD, 0.0, 8.0 * gait * phase.sin(), -4.0 * gait);
        arms_down(&mut f, 30.0 * gait * phase.sin(), 15.0 + 15.0 * gait);
        f
    })
}

/// Jump: 2.5 s. Stand, crouch with the arms swung back, take off swinging them forward and up,
/// fly a parabola 0.5 m forward, land and absorb, stand up.
pub fn jump() -> Motion {
    author((2.5 * FPS) as usize, |t| {
        let crouch = ease(t, 0.2, 0.7) - ease(t, 0.7, 0.85);
        let land = ease(t, 1.25, 1.4) - ease(t, 1.5, 2.1);
        let bend = 45.0 * crouch + 35.0 * land;
        // Flight 0.85 s … 1.25 s: parabola peaking 0.35 m above standing hips.
        let flight = ((t - 0.85) / 0.4).clamp(0.0, 1.0);
        let air = if (0.85..1.25).contains(&t) {
            4.0 * flight * (1.0 - flight) * (0.35 / UNIT_METRES)
        } else {
            0.0
        };
        let forward = (0.5 / UNIT_METRES) * ease(t, 0.8, 1.3);
        let mut f = Frame::new(Vec3::new(0.0, 0.0, forward));
        let l = leg(&mut f, true, -bend - 10.0 * air.min(1.0), 2.0 * bend, 0.0);
        let r = leg(&mut f, false, -bend - 10.0 * air.min(1.0), 2.0 * bend, 0.0);
        f.root.y = grounded(l, r) + air;
        f.set(LOWER_BACK, 0.0, 0.0, 0.6 * bend);
        f.set(SPINE, 0.0, 0.0, 0.2 * bend);
        f.set(HEAD, 0.0, 0.0, -0.5 * bend);
        // Arms: back (Y +/-) during the crouch, forward and up at take-off, down on landing.
        let back = 50.0 * crouch;
        let up = 70.0 * (ease(t, 0.7, 0.9) - ease(t, 1.1, 1.6));
        f.set(L_ARM, -72.0 + up, back - 80.0 * up / 70.0, 0.0);
        f.set(R_ARM, 72.0 - up, -back + 80.0 * up / 70.0, 0.0);
        f.set(L_FORE_ARM, 0.0, -20.0, 0.0);
        f.set(R_FORE_ARM, 0.0, 20.0, 0.0);
        f
    })
}
