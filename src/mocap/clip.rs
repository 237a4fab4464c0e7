//! A clip: per-frame local poses (translation + rotation per joint) of one skeleton, plus the
//! raw channel values exactly as read, for the F-curve plots.

use super::skeleton::{Channel, ChannelOrder, Skeleton};
use super::text::TEXT as T;
use crate::text::{Message, Tr};
use glam::{DQuat, Quat, Vec3};
use std::sync::OnceLock;

/// What sampling does outside the clip's time range.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Wrap {
    /// Before the first frame: the first frame; after the last: the last.
    Clamp,
    /// Time wraps with period `frame_count × frame_time`; the span after the last frame blends
    /// back into frame 0.
    Loop,
}

/// Where time `t_secs` falls in a clip of `frames` frames (at least one) `frame_time` seconds
/// apart: the frame before it, the frame after it and the weight of the second (0 exactly on a
/// frame, or clamped past an end). A non-finite time reads as 0. [`Clip::sample`] and the
/// codec's decoder both sample through it, [`interpolate_translation`] and
/// [`interpolate_rotation`], so a decoded clip is sampled
/// exactly as the raw one.
#[inline]
pub fn frame_span(t_secs: f32, frame_time: f32, frames: usize, wrap: Wrap) -> (usize, usize, f32) {
    let n = frames;
    let f = if t_secs.is_finite() {
        t_secs / frame_time
    } else {
        0.0
    };
    match wrap {
        Wrap::Clamp => {
            let f = f.clamp(0.0, (n - 1) as f32);
            let a = (f.floor() as usize).min(n - 1);
            (a, (a + 1).min(n - 1), f - a as f32)
        }
        Wrap::Loop => {
            let f = f.rem_euclid(n as f32);
            let a = (f.floor() as usize).min(n - 1);
            (a, (a + 1) % n, f - a as f32)
        }
    }
}

/// A joint's local translation between two frames, `w` the weight of the second: lerped, as
/// [`Clip::sample`] interpolates.
#[inline]
pub fn interpolate_translation(a: Vec3, b: Vec3, w: f32) -> Vec3 {
    a.lerp(b, w)
}

/// A joint's local rotation between two frames, `w` the weight of the second: slerped, as
/// [`Clip::sample`] interpolates.
#[inline]
pub fn interpolate_rotation(a: Quat, b: Quat, w: f32) -> Quat {
    a.slerp(b, w)
}

/// One pose of a skeleton in local terms: per joint, the translation from its parent and the
/// rotation relative to its parent (both in the parent's frame).
#[derive(Clone, Debug, PartialEq, Default)]
pub struct Pose {
    /// Local translation per joint (the OFFSET, or the position channels where the joint has them).
    pub translations: Vec<Vec3>,
    /// Local rotation per joint, unit quaternions.
    pub rotations: Vec<Quat>,
}

impl Pose {
    /// This pose as the borrowed view FK and the measures take.
    pub fn view(&self) -> PoseRef<'_> {
        PoseRef {
            translations: &self.translations,
            rotations: &self.rotations,
        }
    }
}

/// A borrowed view of one stored frame.
#[derive(Clone, Copy, Debug)]
pub struct PoseRef<'a> {
    /// Local translation per joint.
    pub translations: &'a [Vec3],
    /// Local rotation per joint.
    pub rotations: &'a [Quat],
}

impl PoseRef<'_> {
    /// An owned copy.
    pub fn to_pose(self) -> Pose {
        Pose {
            translations: self.translations.to_vec(),
            rotations: self.rotations.to_vec(),
        }
    }
}

/// Why clip parts do not fit together; [`ClipError::message`] says it in either language.
#[derive(Debug, PartialEq, Eq)]
pub enum ClipError {
    /// The clip must hold at least one frame.
    NoFrames,
    /// Frame time must be finite and positive.
    BadFrameTime,
    /// Array lengths disagree with the skeleton (what disagrees).
    Shape(Tr),
}

impl ClipError {
    /// What went wrong.
    pub fn message(&self) -> Message {
        match self {
            ClipError::NoFrames => T.no_frames.msg(),
            ClipError::BadFrameTime => T.bad_frame_time.msg(),
            ClipError::Shape(what) => T.shape.msg().with_msg("what", what.msg()),
        }
    }
}

crate::text::error!(ClipError);

/// Frames of local poses of one skeleton (frames × joints, row-major by frame), and the raw
/// channel values they came from. A clip read from a file keeps only the channel values
/// (f32) until a consumer asks for poses: [`Clip::frame`] then builds every frame's pose once,
/// [`Clip::pose`] builds one; so reading a file never pays for rotations it does not use.
#[derive(Clone, Debug)]
pub struct Clip {
    frame_time_secs: f32,
    frame_count: usize,
    joint_count: usize,
    channel_count: usize,
    channels: Vec<f32>,
    /// Per joint, its OFFSET and channels: what turns a frame's channel values into its pose.
    /// Empty where the poses were given ([`Clip::from_parts`]).
    layout: Vec<(Vec3, Vec<Channel>)>,
    /// frames × joints local poses: given, or built from the channels on first use.
    poses: OnceLock<Poses>,
}

/// A clip's local poses, frames × joints.
#[derive(Clone, Debug, PartialEq)]
struct Poses {
    translations: Vec<Vec3>,
    rotations: Vec<Quat>,
}

impl PartialEq for Clip {
    /// Same frame time, channels and poses (however each clip came by its poses).
    fn eq(&self, other: &Clip) -> bool {
        self.frame_time_secs == other.frame_time_secs
            && self.frame_count == other.frame_count
            && self.joint_count == other.joint_count
            && self.channel_count == other.channel_count
            && self.channels == other.channels
            && self.poses() == other.poses()
    }
}

impl Clip {
    /// A clip from already-built local poses and the raw channels they came from.
    /// `translations` and `rotations` are frames × joints; `channels` is frames × channels.
    pub fn from_parts(
        skeleton: &Skeleton,
        frame_time_secs: f32,
        translations: Vec<Vec3>,
        rotations: Vec<Quat>,
        channels: Vec<f32>,
    ) -> Result<Clip, ClipError> {
        let joint_count = skeleton.joint_count();
        let channel_count = skeleton.channel_count();
        if !(frame_time_secs.is_finite() && frame_time_secs > 0.0) {
            return Err(ClipError::BadFrameTime);
        }
        if joint_count == 0 || !translations.len().is_multiple_of(joint_count) {
            return Err(ClipError::Shape(T.translations_shape));
        }
        let frame_count = translations.len() / joint_count;
        if frame_count == 0 {
            return Err(ClipError::NoFrames);
        }
        if rotations.len() != translations.len() {
            return Err(ClipError::Shape(T.rotations_shape));
        }
        if channels.len() != frame_count * channel_count {
            return Err(ClipError::Shape(T.channels_shape));
        }
        Ok(Clip {
            frame_time_secs,
            frame_count,
            joint_count,
            channel_count,
            channels,
            layout: Vec::new(),
            poses: OnceLock::from(Poses {
                translations,
                rotations,
            }),
        })
    }

    /// A clip from raw channel values (frames × channels, degrees for rotations) of a skeleton
    /// whose rotation channels compose BVH-style ([`ChannelOrder::Intrinsic`]). The values are
    /// f64 so rotations are built before any f32 rounding; the clip keeps f32 copies.
    pub fn from_channels(
        skeleton: &Skeleton,
        frame_time_secs: f32,
        channels: &[f64],
    ) -> Result<Clip, ClipError> {
        let width = intrinsic_width(skeleton)?;
        if !channels.len().is_multiple_of(width) {
            return Err(ClipError::Shape(T.channels_shape));
        }
        let joints = skeleton.joint_count();
        let frames = channels.len() / width;
        let mut translations = Vec::with_capacity(frames * joints);
        let mut rotations = Vec::with_capacity(frames * joints);
        for frame in channels.chunks_exact(width) {
            let mut values = frame.iter().copied();
            for joint in &skeleton.joints {
                let (t, q) = local_from_channels(joint.offset, &joint.channels, &mut values);
                translations.push(t);
                rotations.push(q);
            }
        }
        let channels = channels.iter().map(|&v| v as f32).collect();
        Clip::from_parts(skeleton, frame_time_secs, translations, rotations, channels)
    }

    /// A clip that keeps `channels` (frames × channels, degrees for rotations, BVH-style
    /// channels as in [`Clip::from_channels`]) and builds poses from them only when asked:
    /// what the BVH reader returns.
    pub(crate) fn from_f32_channels(
        skeleton: &Skeleton,
        frame_time_secs: f32,
        channels: Vec<f32>,
    ) -> Result<Clip, ClipError> {
        let width = intrinsic_width(skeleton)?;
        if !(frame_time_secs.is_finite() && frame_time_secs > 0.0) {
            return Err(ClipError::BadFrameTime);
        }
        if !channels.len().is_multiple_of(width) {
            return Err(ClipError::Shape(T.channels_shape));
        }
        let frame_count = channels.len() / width;
        if frame_count == 0 {
            return Err(ClipError::NoFrames);
        }
        Ok(Clip {
            frame_time_secs,
            frame_count,
            joint_count: skeleton.joint_count(),
            channel_count: width,
            channels,
            layout: skeleton
                .joints
                .iter()
                .map(|j| (j.offset, j.channels.clone()))
                .collect(),
            poses: OnceLock::new(),
        })
    }

    /// Every frame's pose, built from the channels on the first call.
    fn poses(&self) -> &Poses {
        self.poses.get_or_init(|| {
            let n = self.frame_count * self.joint_count;
            let mut poses = Poses {
                translations: Vec::with_capacity(n),
                rotations: Vec::with_capacity(n),
            };
            for f in 0..self.frame_count {
                self.build_pose(f, &mut poses.translations, &mut poses.rotations);
            }
            poses
        })
    }

    /// Appends frame `frame`'s local poses, built from its channel values through `layout`.
    fn build_pose(&self, frame: usize, translations: &mut Vec<Vec3>, rotations: &mut Vec<Quat>) {
        let mut values = self.channels(frame).iter().map(|&v| f64::from(v));
        for (offset, channels) in &self.layout {
            let (t, q) = local_from_channels(*offset, channels, &mut values);
            translations.push(t);
            rotations.push(q);
        }
    }

    /// Seconds between frames.
    pub fn frame_time_secs(&self) -> f32 {
        self.frame_time_secs
    }

    /// Number of frames (at least 1).
    pub fn frame_count(&self) -> usize {
        self.frame_count
    }

    /// Number of joints per frame.
    pub fn joint_count(&self) -> usize {
        self.joint_count
    }

    /// Time of the last frame: `(frame_count − 1) × frame_time`.
    pub fn duration_secs(&self) -> f32 {
        (self.frame_count() - 1) as f32 * self.frame_time_secs
    }

    /// Stored frame `frame` (panics if `frame >= frame_count()`, like slice indexing).
    /// Builds every frame's pose on the first call ([`Clip::pose`] builds one).
    pub fn frame(&self, frame: usize) -> PoseRef<'_> {
        let r = frame * self.joint_count..(frame + 1) * self.joint_count;
        let poses = self.poses();
        PoseRef {
            translations: &poses.translations[r.clone()],
            rotations: &poses.rotations[r],
        }
    }

    /// Stored frame `frame` as an owned pose, built alone where the clip has not built every
    /// frame's ([`Clip::frame`]): for one pass over the frames, as `kaiten fk` makes, without
    /// holding all of them. The same numbers as [`Clip::frame`] (panics likewise).
    pub fn pose(&self, frame: usize) -> Pose {
        if let Some(poses) = self.poses.get() {
            let r = frame * self.joint_count..(frame + 1) * self.joint_count;
            return Pose {
                translations: poses.translations[r.clone()].to_vec(),
                rotations: poses.rotations[r].to_vec(),
            };
        }
        let mut pose = Pose {
            translations: Vec::with_capacity(self.joint_count),
            rotations: Vec::with_capacity(self.joint_count),
        };
        self.build_pose(frame, &mut pose.translations, &mut pose.rotations);
        pose
    }

    /// Local translation of joint 0 (the root) at `frame`.
    pub fn root_translation(&self, frame: usize) -> Vec3 {
        self.frame(frame).translations[0]
    }

    /// Raw channel values of `frame` as read from the file (degrees for rotations), in the
    /// skeleton's channel layout.
    pub fn channels(&self, frame: usize) -> &[f32] {
        &self.channels[frame * self.channel_count..(frame + 1) * self.channel_count]
    }

    /// All raw channel values, frames × channels.
    pub fn all_channels(&self) -> &[f32] {
        &self.channels
    }

    /// Number of raw channels per frame.
    pub fn channel_count(&self) -> usize {
        self.channel_count
    }

    /// The pose at time `t_secs` (frame 0 at t = 0): translations lerped and rotations slerped
    /// (shortest arc) between the two nearest frames. On a frame time, or clamped past an end, it
    /// is that stored frame exactly. A non-finite `t_secs` gives frame 0.
    pub fn sample(&self, t_secs: f32, wrap: Wrap) -> Pose {
        let (a, b, w) = frame_span(t_secs, self.frame_time_secs, self.frame_count(), wrap);
        let (pa, pb) = (self.frame(a), self.frame(b));
        if w == 0.0 {
            // Exactly on a frame (or clamped past an end): the stored frame, bit for bit.
            return pa.to_pose();
        }
        Pose {
            translations: pa
                .translations
                .iter()
                .zip(pb.translations)
                .map(|(x, y)| interpolate_translation(*x, *y, w))
                .collect(),
            rotations: pa
                .rotations
                .iter()
                .zip(pb.rotations)
                .map(|(x, y)| interpolate_rotation(*x, *y, w))
                .collect(),
        }
    }
}

/// The channel count of `skeleton`, whose rotation channels must compose BVH-style.
fn intrinsic_width(skeleton: &Skeleton) -> Result<usize, ClipError> {
    match skeleton.channel_count() {
        0 => Err(ClipError::Shape(T.no_channel)),
        _ if skeleton.channel_order != ChannelOrder::Intrinsic => {
            Err(ClipError::Shape(T.intrinsic_channels))
        }
        width => Ok(width),
    }
}

/// One joint's local translation and rotation from its BVH-style channels: position channels
/// replace the OFFSET components they name; rotation channels (degrees) compose intrinsically in
/// channel order, in f64. Consumes exactly `channels.len()` values; missing values read as 0.
fn local_from_channels(
    offset: Vec3,
    channels: &[Channel],
    values: &mut impl Iterator<Item = f64>,
) -> (Vec3, Quat) {
    let mut t = offset;
    let mut q = DQuat::IDENTITY;
    for ch in channels {
        let v = values.next().unwrap_or(0.0);
        match *ch {
            Channel::Position(axis) => t[axis.index()] = v as f32,
            Channel::Rotation(axis) => q *= DQuat::from_axis_angle(axis.unit(), v.to_radians()),
        }
    }
    (t, q.normalize().as_quat())
}
