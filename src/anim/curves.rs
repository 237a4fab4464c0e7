//! Rotation curves: one joint's local rotations over a clip written in one coordinate space, and
//! back. Smoothing ([`crate::anim::smoothing`]) and PCA compression
//! ([`crate::anim::compression`]) both work on these curves, so that "Euler", "expmap" and
//! "quaternion" mean exactly the same thing in both demos.
//!
//! Why a file of its own: this file (and [`crate::anim::measure`]) holds what the smoothing and
//! compression modules share.

use crate::mocap::{Channel, Clip, Skeleton};
use crate::rotation::quat::unwrap_hemispheres;
use crate::rotation::rotvec::unwrap_rotvecs;
use crate::rotation::{EulerConvention, RotVec, unwrap_sequence};
use glam::{DQuat, DVec3, Quat};
use std::ops::Range;

/// The coordinate space a rotation curve is written in.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, serde::Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum Space {
    /// Euler angles in the joint's own convention ([`Skeleton::joint_convention`], the file's
    /// channel order), each frame extracted on its own (first and
    /// third angle in [−180°, 180°], middle one in [−90°, 90°]): what a per-frame exporter
    /// writes. A spin past ±180° (or a middle angle past ±90°) jumps here.
    Euler,
    /// The same Euler angles made continuous with [`unwrap_sequence`] (Blender's Euler filter):
    /// no jumps, but still coordinates that depend on the axis order.
    EulerUnwrapped,
    /// Rotation vectors (axis·angle, radians; [`RotVec`]) made continuous with
    /// [`unwrap_rotvecs`], so a 720° spin is a straight line out to 4π. In smoothing this space
    /// means the Lee & Shin orientation filter, which works on frame-to-frame displacements.
    Expmap,
    /// Quaternion components (x, y, z, w), hemispheres made continuous with
    /// [`unwrap_hemispheres`] (without that, sign flips make component filtering meaningless).
    Quat,
}

impl Space {
    /// Every space, in the order tables list them.
    pub const ALL: [Space; 4] = [
        Space::Euler,
        Space::EulerUnwrapped,
        Space::Expmap,
        Space::Quat,
    ];

    /// The name the CLI and the JSON output use (`euler`, `euler-unwrapped`, `expmap`, `quat`).
    pub fn name(self) -> &'static str {
        match self {
            Space::Euler => "euler",
            Space::EulerUnwrapped => "euler-unwrapped",
            Space::Expmap => "expmap",
            Space::Quat => "quat",
        }
    }

    /// Numbers per joint and frame: 3, or 4 for quaternions.
    pub fn dims(self) -> usize {
        if self == Space::Quat { 4 } else { 3 }
    }
}

/// Joint `joint`'s local rotation in every frame, in f64.
pub fn joint_rotations(clip: &Clip, joint: usize) -> Vec<DQuat> {
    (0..clip.frame_count())
        .map(|f| clip.frame(f).rotations[joint].as_dquat())
        .collect()
}

/// A rotation curve written in `space`: frames × [`Space::dims`] numbers, frame-major.
/// Radians for the Euler and expmap spaces; `conv` is used by the Euler spaces only.
pub fn encode(space: Space, conv: EulerConvention, rotations: &[DQuat]) -> Vec<f64> {
    match space {
        Space::Euler | Space::EulerUnwrapped => {
            let mut angles: Vec<DVec3> =
                rotations.iter().map(|&q| conv.extract(q).angles).collect();
            if space == Space::EulerUnwrapped {
                unwrap_sequence(conv, &mut angles);
            }
            angles.iter().flat_map(|a| a.to_array()).collect()
        }
        Space::Expmap => {
            let mut vs: Vec<RotVec> = rotations.iter().map(|&q| RotVec::from_quat(q)).collect();
            unwrap_rotvecs(&mut vs);
            vs.iter().flat_map(|v| v.0.to_array()).collect()
        }
        Space::Quat => {
            let mut qs = rotations.to_vec();
            unwrap_hemispheres(&mut qs);
            qs.iter().flat_map(|q| q.to_array()).collect()
        }
    }
}

/// Below this length a 4-vector is not turned back into a rotation (it has no direction); such
/// a frame decodes to the identity. Filtered or reconstructed unit quaternions come nowhere near
/// it unless the curve averages opposite hemispheres.
pub const MIN_QUAT_NORM: f64 = 1e-9;

/// The rotations of a curve written by [`encode`] (or filtered or reconstructed in its space).
/// Any numbers are accepted: Euler angles and rotation vectors of any size are rotations, and
/// quaternion components are normalised ([`MIN_QUAT_NORM`] for the degenerate case).
pub fn decode(space: Space, conv: EulerConvention, coords: &[f64]) -> Vec<DQuat> {
    let dims = space.dims();
    coords
        .chunks_exact(dims)
        .map(|c| match space {
            Space::Euler | Space::EulerUnwrapped => conv.to_quat(DVec3::new(c[0], c[1], c[2])),
            Space::Expmap => RotVec(DVec3::new(c[0], c[1], c[2])).to_quat(),
            Space::Quat => {
                let q = DQuat::from_xyzw(c[0], c[1], c[2], c[3]);
                let n = q.length();
                if n < MIN_QUAT_NORM {
                    DQuat::IDENTITY
                } else {
                    q / n
                }
            }
        })
        .collect()
}

/// A clip like `template` (same skeleton, frame time and translations) with new local
/// rotations, given joint by joint (`per_joint[j][frame]`). Its raw channels are rebuilt from
/// the rotations: position channels from the translations, rotation channels (degrees) from
/// the joint's [`Skeleton::joint_convention`] angles, unwrapped over time as `bvh::write` does,
/// so the F-curves of a result clip read like a file's (for ASF bones with a non-zero `axis`
/// they are the angles of the local rotation C·M·C⁻¹, not of the file's M: the skeleton does
/// not keep C). A rotation channel takes the angle of its own axis (for proper orders, whose
/// first and third axes agree, the angle at its position).
pub fn clip_with_rotations(skeleton: &Skeleton, template: &Clip, per_joint: &[Vec<DQuat>]) -> Clip {
    let frames = template.frame_count();
    let joints = skeleton.joint_count();
    let conventions = skeleton.joint_conventions();
    let curves: Vec<Vec<f64>> = per_joint
        .iter()
        .zip(&conventions)
        .map(|(qs, &conv)| encode(Space::EulerUnwrapped, conv, qs))
        .collect();
    // Per joint, which of its three angles each rotation channel holds.
    let angle_of: Vec<Vec<usize>> = skeleton
        .joints
        .iter()
        .zip(&conventions)
        .map(|(joint, conv)| {
            let rotation_axes = joint.channels.iter().filter_map(|ch| match *ch {
                Channel::Rotation(a) => Some(a),
                Channel::Position(_) => None,
            });
            rotation_axes
                .enumerate()
                .map(|(m, a)| match conv.axes.iter().position(|&b| b == a) {
                    Some(i) if !conv.is_proper() => i,
                    _ => m.min(2),
                })
                .collect()
        })
        .collect();
    let mut translations = Vec::with_capacity(frames * joints);
    let mut rotations = Vec::with_capacity(frames * joints);
    let mut channels = Vec::with_capacity(frames * skeleton.channel_count());
    for f in 0..frames {
        let pose = template.frame(f);
        translations.extend_from_slice(pose.translations);
        for (j, joint) in skeleton.joints.iter().enumerate() {
            rotations.push(per_joint[j][f].as_quat().normalize());
            let mut angles = angle_of[j].iter();
            for ch in &joint.channels {
                channels.push(match *ch {
                    Channel::Position(a) => pose.translations[j][a.index()],
                    Channel::Rotation(_) => {
                        let i = angles.next().copied().unwrap_or(0);
                        curves[j][3 * f + i].to_degrees() as f32
                    }
                });
            }
        }
    }
    // The shapes come from `template` and `skeleton` themselves, so this cannot fail.
    Clip::from_parts(
        skeleton,
        template.frame_time_secs(),
        translations,
        rotations,
        channels,
    )
    .unwrap_or_else(|e| unreachable!("clip rebuilt from its own shapes: {e}"))
}

/// Frames `range` of `clip` as a clip of their own (a frame range of a big file keeps tests and
/// sliders fast). `range` must lie within the clip and hold at least one frame.
pub fn clip_frames(skeleton: &Skeleton, clip: &Clip, range: Range<usize>) -> Clip {
    let mut translations = Vec::new();
    let mut rotations: Vec<Quat> = Vec::new();
    let mut channels = Vec::new();
    for f in range {
        let pose = clip.frame(f);
        translations.extend_from_slice(pose.translations);
        rotations.extend_from_slice(pose.rotations);
        channels.extend_from_slice(clip.channels(f));
    }
    Clip::from_parts(
        skeleton,
        clip.frame_time_secs(),
        translations,
        rotations,
        channels,
    )
    .unwrap_or_else(|e| panic!("clip_frames: the range must hold at least one frame ({e})"))
}
