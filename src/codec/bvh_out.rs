//! A decoded clip written back as BVH in its file's own channel layout: each joint keeps the
//! CHANNELS it was read with (order and position channels), rotations are written as that
//! joint's Euler angles ([`crate::mocap::Skeleton::joint_convention`]) unwrapped over time, degrees with 6
//! decimals computed in f64 (under 1e-8 rad of rounding an angle), translations with the
//! shortest text that reads back to the same f32.

use crate::mocap::bvh::{self, WriteError};
use crate::mocap::{Channel, ChannelOrder, Motion};
use crate::rotation::unwrap_sequence;
use glam::DVec3;
use std::fmt::Write as _;

/// BVH text of `motion` with every joint's own channels. A skeleton read from ASF/AMC has no
/// BVH channel layout of its own; it is written by [`bvh::write`] in intrinsic ZYX.
pub fn write_bvh(motion: &Motion) -> Result<String, WriteError> {
    let skel = &motion.skeleton;
    if skel.channel_order != ChannelOrder::Intrinsic {
        let zyx = "ZYX"
            .parse()
            .unwrap_or_else(|_| unreachable!("ZYX is a convention"));
        return bvh::write(motion, zyx);
    }
    let clip = &motion.clip;
    let (frames, joints) = (clip.frame_count(), skel.joint_count());
    let mut out = bvh::hierarchy(skel, |i| {
        let names: Vec<&str> = skel.joints[i]
            .channels
            .iter()
            .map(|c| c.bvh_name())
            .collect();
        format!("{} {}", names.len(), names.join(" "))
    })?;
    let _ = write!(
        out,
        "MOTION\nFrames: {}\nFrame Time: {}\n",
        frames,
        clip.frame_time_secs()
    );
    // Per joint, the angles of its own convention over the whole clip, unwrapped, in degrees,
    // and which angle each rotation channel holds.
    let conventions = skel.joint_conventions();
    let mut degrees: Vec<Vec<[f64; 3]>> = Vec::with_capacity(joints);
    let mut angle_of: Vec<Vec<usize>> = Vec::with_capacity(joints);
    for (j, joint) in skel.joints.iter().enumerate() {
        let conv = conventions[j];
        let mut seq: Vec<DVec3> = (0..frames)
            .map(|f| conv.extract(clip.frame(f).rotations[j].as_dquat()).angles)
            .collect();
        unwrap_sequence(conv, &mut seq);
        degrees.push(
            seq.iter()
                .map(|a| a.to_array().map(f64::to_degrees))
                .collect(),
        );
        let rotation_axes = joint.channels.iter().filter_map(|ch| match *ch {
            Channel::Rotation(a) => Some(a),
            Channel::Position(_) => None,
        });
        angle_of.push(
            rotation_axes
                .enumerate()
                .map(|(m, a)| match conv.axes.iter().position(|&b| b == a) {
                    Some(i) if !conv.is_proper() => i,
                    _ => m.min(2),
                })
                .collect(),
        );
    }
    for (f, pose) in (0..frames).map(|f| (f, clip.frame(f))) {
        let mut line = String::new();
        for (j, joint) in skel.joints.iter().enumerate() {
            let mut angles = angle_of[j].iter();
            for ch in &joint.channels {
                match *ch {
                    Channel::Position(a) => {
                        let _ = write!(line, "{} ", pose.translations[j][a.index()]);
                    }
                    Channel::Rotation(_) => {
                        let i = angles.next().copied().unwrap_or(0);
                        let _ = write!(line, "{:.6} ", degrees[j][f][i]);
                    }
                }
            }
        }
        out.push_str(line.trim_end());
        out.push('\n');
    }
    Ok(out)
}
