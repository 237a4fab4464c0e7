//! A decoded clip written back as BVH in its file's own channel layout: each joint keeps the
//! CHANNELS it was read with (order and position channels), rotations are written as that
//! joint's Euler angles ([`Skeleton::joint_convention`]) unwrapped over time, degrees with 6
//! decimals computed in f64 (under 1e-8 rad of rounding an angle), translations with the
//! shortest text that reads back to the same f32.

use crate::mocap::bvh::{self, WriteError};
use crate::mocap::{Channel, ChannelOrder, Motion, Skeleton};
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
    let mut out = String::from("HIERARCHY\n");
    let mut depth_of = vec![0usize; joints];
    let mut open: Vec<usize> = Vec::new();
    let close_to = |out: &mut String, open: &mut Vec<usize>, depth: usize, skel: &Skeleton| {
        while open.len() > depth {
            let Some(j) = open.pop() else { break };
            let ind = "\t".repeat(open.len() + 1);
            for e in skel.end_sites.iter().filter(|e| e.parent == j) {
                let _ = write!(
                    out,
                    "{ind}End Site\n{ind}{{\n{ind}\tOFFSET {} {} {}\n{ind}}}\n",
                    e.offset.x, e.offset.y, e.offset.z
                );
            }
            let _ = writeln!(out, "{}}}", "\t".repeat(open.len()));
        }
    };
    for (i, j) in skel.joints.iter().enumerate() {
        let depth = j.parent.map_or(0, |p| depth_of[p] + 1);
        depth_of[i] = depth;
        close_to(&mut out, &mut open, depth, skel);
        if open.last().copied() != j.parent {
            return Err(WriteError::NotDepthFirst(j.name.clone()));
        }
        let ind = "\t".repeat(depth);
        let kw = if j.parent.is_none() { "ROOT" } else { "JOINT" };
        let names: Vec<&str> = j.channels.iter().map(|c| c.bvh_name()).collect();
        let _ = write!(
            out,
            "{ind}{kw} {}\n{ind}{{\n{ind}\tOFFSET {} {} {}\n{ind}\tCHANNELS {} {}\n",
            j.name,
            j.offset.x,
            j.offset.y,
            j.offset.z,
            names.len(),
            names.join(" ")
        );
        open.push(i);
    }
    close_to(&mut out, &mut open, 0, skel);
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
