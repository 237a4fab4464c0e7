//! The skeleton: joints stored parents-first, each with a name, a rest offset from its parent and
//! the channel layout it had in its file, plus End Sites as named leaf points.

use crate::rotation::euler::{Axis, EulerConvention};
use glam::Vec3;

/// One column of a joint's raw channel data, as named in the file.
///
/// BVH names them `Xposition` … `Zrotation`; ASF/AMC names them `tx` … `rz`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Channel {
    /// A translation along an axis, in the file's length unit.
    Position(Axis),
    /// A rotation about an axis, in degrees.
    Rotation(Axis),
}

impl Channel {
    /// The BVH spelling (`Xposition`, `Zrotation`, …), used by the writer and by plot labels.
    pub fn bvh_name(self) -> &'static str {
        match self {
            Channel::Position(Axis::X) => "Xposition",
            Channel::Position(Axis::Y) => "Yposition",
            Channel::Position(Axis::Z) => "Zposition",
            Channel::Rotation(Axis::X) => "Xrotation",
            Channel::Rotation(Axis::Y) => "Yrotation",
            Channel::Rotation(Axis::Z) => "Zrotation",
        }
    }

    /// Parses a BVH channel name; BVH files in the wild differ only in case, so case is ignored.
    pub fn from_bvh_name(name: &str) -> Option<Channel> {
        let lower = name.to_ascii_lowercase();
        let (axis, kind) = lower.split_at_checked(1)?;
        let axis = Axis::from_letter(axis.chars().next()?)?;
        match kind {
            "position" => Some(Channel::Position(axis)),
            "rotation" => Some(Channel::Rotation(axis)),
            _ => None,
        }
    }
}

/// How a joint's rotation channels compose into its local rotation.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ChannelOrder {
    /// BVH: intrinsic in channel order, `Zrotation Xrotation Yrotation` gives R = Rz·Rx·Ry.
    Intrinsic,
    /// ASF/AMC: extrinsic in dof order (`rx ry rz` gives M = Rz·Ry·Rx), then conjugated by the
    /// bone's `axis` rotation: R = C·M·C⁻¹ (see [`crate::mocap::asf_amc`]).
    AsfAxis,
}

/// A joint: a rigid bone's pivot, placed at `offset` from its parent in the parent's frame.
#[derive(Clone, Debug, PartialEq)]
pub struct Joint {
    /// Name as in the file (`Hips`, `LeftUpLeg`, `lfemur`, …).
    pub name: String,
    /// Index of the parent joint; always smaller than this joint's index. `None` for a root.
    pub parent: Option<usize>,
    /// Rest translation from the parent, in the parent's frame (BVH `OFFSET`).
    pub offset: Vec3,
    /// Channel layout of this joint in the file, in file order: one column each in
    /// [`crate::mocap::Clip::channels`].
    pub channels: Vec<Channel>,
}

/// A named leaf point (BVH `End Site`, or the tip of an ASF leaf bone): drawn and measured as a
/// bone tip, never rotated itself.
#[derive(Clone, Debug, PartialEq)]
pub struct EndSite {
    /// `PARENT_end`, e.g. `Head_end`.
    pub name: String,
    /// The joint it hangs from.
    pub parent: usize,
    /// Translation from the parent joint, in the parent's frame.
    pub offset: Vec3,
}

/// A skeleton: joints parents-first (so FK is one forward loop) and End Sites.
#[derive(Clone, Debug, PartialEq)]
pub struct Skeleton {
    /// Joints, every parent before its children.
    pub joints: Vec<Joint>,
    /// End Sites, in file order.
    pub end_sites: Vec<EndSite>,
    /// How rotation channels compose (BVH or ASF style); needed only to rebuild rotations from
    /// raw channels.
    pub channel_order: ChannelOrder,
}

impl Skeleton {
    /// The Euler convention joint `joint`'s rotation is written in: the one rule every demo and
    /// tool (F-curves, smoothing, compression, IK, the motion viewer) reads a joint's angles by.
    ///
    /// The file's own rotation channels, in file order, composed as the reader composes them:
    /// intrinsic for BVH ([`ChannelOrder::Intrinsic`]: `Zrotation Xrotation Yrotation` is
    /// intrinsic `ZXY`, R = Rz·Rx·Ry), extrinsic for ASF/AMC DOF order ([`ChannelOrder::AsfAxis`]:
    /// `rx ry rz` is extrinsic `xyz`, M = Rz·Ry·Rx). So `to_quat` of a frame's channel values
    /// (radians) rebuilds the reader's rotation exactly: the BVH joint's local rotation, and the
    /// ASF bone's DOF rotation M, of which the stored local rotation is C·M·C⁻¹ (C the bone's
    /// `axis`, [`crate::mocap::asf_amc::Asf::axis`]; the skeleton does not keep C, so for a bone
    /// with a non-zero `axis` the angles of the stored rotation are not the AMC numbers).
    ///
    /// Joints with fewer rotation channels are completed so that the channels present keep
    /// their values and the added angles read 0 (`extract` of such a rotation gives the file's
    /// values, mod 360°, and exact zeros elsewhere):
    /// - two channels `a b`: the missing axis goes in the *middle* (`a m b`), so the middle
    ///   angle is always 0, never near gimbal lock, and extraction is unique;
    /// - one channel `a`: `a` first, then the other two axes in cyclic order (X → `XYZ`,
    ///   Y → `YZX`, Z → `ZXY`): the last two angles are 0;
    /// - no rotation channels (the joint never rotates in its file): intrinsic `ZYX`, the CMU
    ///   files' order, for both formats. Only tools that pose such a joint themselves (IK with
    ///   Euler parameters) see this choice; it is a plain Tait–Bryan order, so it is singular
    ///   only at a middle angle of ±90°.
    ///
    /// A list that is no Euler order (the same axis twice in a row, or more than three rotation
    /// channels) is reduced to its distinct axes in file order and completed as above; such a
    /// joint's channels cannot be read back one by one (repeated axes add up).
    ///
    /// With three channels whose middle angle lies outside [−90°, 90°] (Tait–Bryan) the file
    /// chose the other of the two triples of that orientation
    /// ([`EulerConvention::second_solution`]); extraction returns the principal one.
    pub fn joint_convention(&self, joint: usize) -> EulerConvention {
        use Axis::{X, Y, Z};
        let zyx = EulerConvention::intrinsic([Z, Y, X]);
        let Some(j) = self.joints.get(joint) else {
            return zyx;
        };
        let listed: Vec<Axis> = j
            .channels
            .iter()
            .filter_map(|ch| match *ch {
                Channel::Rotation(a) => Some(a),
                Channel::Position(_) => None,
            })
            .collect();
        let axes = match listed[..] {
            [a, b, c] if a != b && b != c => [a, b, c],
            _ => {
                let mut distinct: Vec<Axis> = Vec::with_capacity(3);
                for a in listed {
                    if !distinct.contains(&a) {
                        distinct.push(a);
                    }
                }
                let next = |a: Axis| [Y, Z, X][a.index()];
                match distinct[..] {
                    [] => return zyx,
                    [a] => [a, next(a), next(next(a))],
                    [a, b] => [a, [X, Y, Z][3 - a.index() - b.index()], b],
                    [a, b, c, ..] => [a, b, c],
                }
            }
        };
        match self.channel_order {
            ChannelOrder::Intrinsic => EulerConvention::intrinsic(axes),
            ChannelOrder::AsfAxis => EulerConvention::extrinsic(axes),
        }
    }

    /// [`Skeleton::joint_convention`] of every joint, in joint order.
    pub fn joint_conventions(&self) -> Vec<EulerConvention> {
        (0..self.joints.len())
            .map(|j| self.joint_convention(j))
            .collect()
    }

    /// Number of joints (End Sites not counted).
    pub fn joint_count(&self) -> usize {
        self.joints.len()
    }

    /// Total number of channels over all joints: the width of one frame of raw data.
    pub fn channel_count(&self) -> usize {
        self.joints.iter().map(|j| j.channels.len()).sum()
    }

    /// Index of the first channel of each joint within a frame of raw data.
    pub fn channel_starts(&self) -> Vec<usize> {
        let mut start = 0;
        self.joints
            .iter()
            .map(|j| {
                let s = start;
                start += j.channels.len();
                s
            })
            .collect()
    }

    /// Parent of each joint, `u32::MAX` for roots: the flat array FK loops over.
    pub fn parent_indices(&self) -> Vec<u32> {
        self.joints
            .iter()
            .map(|j| j.parent.map_or(u32::MAX, |p| p as u32))
            .collect()
    }

    /// Index of the joint with this exact name.
    pub fn find(&self, name: &str) -> Option<usize> {
        self.joints.iter().position(|j| j.name == name)
    }

    /// Names of all points FK reports: joints first, then End Sites (the order of
    /// [`crate::anim::fk`] outputs and of `kaiten fk`).
    pub fn point_names(&self) -> Vec<&str> {
        let joints = self.joints.iter().map(|j| j.name.as_str());
        joints
            .chain(self.end_sites.iter().map(|e| e.name.as_str()))
            .collect()
    }

    /// Parent of each point of [`Skeleton::point_names`] (joints, then End Sites): the bones a
    /// viewer draws between FK's output points.
    pub fn point_parents(&self) -> Vec<Option<usize>> {
        self.joints
            .iter()
            .map(|j| j.parent)
            .chain(self.end_sites.iter().map(|e| Some(e.parent)))
            .collect()
    }

    /// Rest-pose positions of joints then End Sites (all rotations identity, offsets only).
    pub fn rest_positions(&self) -> Vec<Vec3> {
        let mut pos: Vec<Vec3> = Vec::with_capacity(self.joints.len() + self.end_sites.len());
        for j in &self.joints {
            let base = j.parent.map_or(Vec3::ZERO, |p| pos[p]);
            pos.push(base + j.offset);
        }
        for e in &self.end_sites {
            pos.push(pos[e.parent] + e.offset);
        }
        pos
    }

    /// A size scale for tolerances: the largest side of the rest pose's bounding box (the height
    /// of a standing rest pose, the arm span of a T-pose). Never below `f32::MIN_POSITIVE`.
    pub fn body_height(&self) -> f32 {
        let pos = self.rest_positions();
        let lo = pos
            .iter()
            .fold(Vec3::splat(f32::INFINITY), |a, &p| a.min(p));
        let hi = pos
            .iter()
            .fold(Vec3::splat(f32::NEG_INFINITY), |a, &p| a.max(p));
        (hi - lo).max_element().max(f32::MIN_POSITIVE)
    }
}
