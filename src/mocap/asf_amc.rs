//! ASF/AMC (Acclaim, CMU's own format) reader: the ASF holds the skeleton, the AMC the frames.
//!
//! ASF: `:units` (`length` is a scale note, `angle` is `deg` or `rad`), `:root` (`order` of the
//! root's channels, `axis` order and `orientation`, `position`), `:bonedata` (per bone `name`,
//! `direction` in world rest coordinates, `length`, `axis a b c ORDER`, `dof`), `:hierarchy`.
//! AMC: `#` comments, `:` keywords, then per frame its number and one line per bone with DOFs.
//!
//! How it maps onto [`Skeleton`]: one joint per bone, placed at the bone's start (its parent's
//! tip), so a joint's offset is the parent bone's `direction × length` (zero under the root), and
//! each leaf bone's tip is an End Site `bone_end`. A bone's local rotation is `C·M·C⁻¹`, where C
//! is its `axis` rotation and M is the AMC motion composed extrinsically in DOF order
//! (`rx ry rz` gives M = Rz·Ry·Rx), as the Acclaim spec and CMU's own viewer do. Lengths stay in
//! the file's units (CMU: metres = value × (1 / 0.45) × 0.0254; the cgspeed BVH conversions use
//! the file's units unchanged). AMC files carry no frame rate: CMU's is 120 Hz, assumed here.

use super::clip::Clip;
use super::limits::{MAX_DEPTH, MAX_FRAMES, MAX_VALUES};
use super::skeleton::{Channel, ChannelOrder, EndSite, Joint, Skeleton};
use super::text::TEXT as T;
use super::{
    MocapError, Motion, SkeletonLines, check_skeleton, decode, expected, expected_token,
    first_non_finite, parse_number, read_file, show_token,
};
use crate::rotation::euler::Axis;
use crate::text::{Message, Tr};
use glam::{DQuat, Quat, Vec3};
use std::collections::HashMap;
use std::path::Path;

/// Frame time assumed for AMC files, which do not store one (CMU captures at 120 Hz).
pub const AMC_FRAME_TIME_SECS: f32 = 1.0 / 120.0;

/// Reads an ASF skeleton and an AMC motion on it.
pub fn load(asf_path: &Path, amc_path: &Path) -> Result<Motion, MocapError> {
    let asf = parse_asf(read_file(asf_path)?, asf_path)?;
    parse_amc(&asf, read_file(amc_path)?, amc_path)
}

/// A parsed ASF: the skeleton plus what AMC frames need to become rotations.
#[derive(Clone, Debug, PartialEq)]
pub struct Asf {
    /// The skeleton (joint 0 is `root`).
    pub skeleton: Skeleton,
    /// Per joint, the `axis` rotation C (the root's from its `orientation`).
    pub axis: Vec<Quat>,
    /// The `:units length` value (0.45 for CMU), kept as information only.
    pub length_unit: f32,
    /// Whether angles (axis, orientation, AMC values) are degrees.
    pub degrees: bool,
}

/// Lines of a file, 1-based numbers, whitespace-trimmed, as text.
struct Lines<'a> {
    bytes: &'a [u8],
    pos: usize,
    path: &'a Path,
    /// Number of the last line read.
    last: usize,
}

impl<'a> Lines<'a> {
    fn new(bytes: &'a [u8], path: &'a Path) -> Self {
        Lines {
            bytes,
            pos: 0,
            path,
            last: 0,
        }
    }

    fn err(&self, line: usize, message: impl Into<Message>) -> MocapError {
        MocapError::parse(self.path, line, message)
    }

    /// Next non-blank line as (number, text); `None` at the end.
    fn next(&mut self) -> Result<Option<(usize, &'a str)>, MocapError> {
        while self.pos < self.bytes.len() {
            let rest = &self.bytes[self.pos..];
            let len = rest.iter().position(|&b| b == b'\n').unwrap_or(rest.len());
            let raw = &rest[..len];
            self.pos += len + 1;
            self.last += 1;
            let text = std::str::from_utf8(raw.trim_ascii()).map_err(|_| {
                self.err(self.last, T.not_text.msg().with("bytes", show_token(raw)))
            })?;
            if !text.is_empty() {
                return Ok(Some((self.last, text)));
            }
        }
        Ok(None)
    }
}

fn number(
    lines: &Lines,
    line: usize,
    tok: Option<&str>,
    what: impl Into<Message>,
) -> Result<f32, MocapError> {
    let what = what.into();
    match tok {
        Some(t) => parse_number(t.as_bytes())
            .map(|v| v as f32)
            .ok_or_else(|| lines.err(line, expected_token(what, t.as_bytes()))),
        None => Err(lines.err(line, expected(what, T.end_of_line))),
    }
}

fn vec3(
    lines: &Lines,
    line: usize,
    toks: &mut std::str::SplitAsciiWhitespace,
    what: Tr,
) -> Result<Vec3, MocapError> {
    let part = |axis: &str| {
        T.component
            .msg()
            .with_msg("what", what.msg())
            .with("axis", axis)
    };
    Ok(Vec3::new(
        number(lines, line, toks.next(), part("x"))?,
        number(lines, line, toks.next(), part("y"))?,
        number(lines, line, toks.next(), part("z"))?,
    ))
}

/// Rotation of three angles given with their axis letters (`axis a b c XYZ`), composed
/// extrinsically in letter order: XYZ gives Rz(c)·Ry(b)·Rx(a).
fn axis_rotation(angles: [f32; 3], order: &str, degrees: bool) -> Option<DQuat> {
    let mut q = DQuat::IDENTITY;
    let mut letters = order.chars();
    for a in angles {
        let axis = Axis::from_letter(letters.next()?)?;
        let rad = if degrees {
            (a as f64).to_radians()
        } else {
            a as f64
        };
        q = DQuat::from_axis_angle(axis.unit(), rad) * q;
    }
    letters.next().is_none().then_some(q)
}

struct Bone {
    name: String,
    line: usize,
    direction: Vec3,
    length: f32,
    /// Angles, order letters and the line they were on.
    axis: Option<([f32; 3], String, usize)>,
    dof: Vec<Channel>,
}

/// Parses an ASF file's bytes; `path` labels errors. Encodings and line endings as for BVH
/// ([`super::decode_text`]); limits as in [`super::limits`].
pub fn parse_asf<'b>(
    bytes: impl Into<std::borrow::Cow<'b, [u8]>>,
    path: &Path,
) -> Result<Asf, MocapError> {
    let text = decode(bytes, path)?;
    let mut lines = Lines::new(&text, path);
    let mut degrees = true;
    let mut length_unit = 1.0;
    let mut root = Root {
        channels: Vec::new(),
        axis_order: String::from("XYZ"),
        axis_line: 1,
        orientation: [0.0; 3],
        position: Vec3::ZERO,
    };
    let mut bones: Vec<Bone> = Vec::new();
    let mut children: Vec<(usize, String, Vec<String>)> = Vec::new();
    let mut section = String::new();
    let mut current: Option<Bone> = None;
    let mut seen_hierarchy = false;
    let mut root_line: Option<usize> = None;
    let mut any_line = false;
    while let Some((n, text)) = lines.next()? {
        any_line = true;
        if text.starts_with('#') {
            continue;
        }
        let mut toks = text.split_ascii_whitespace();
        let first = toks.next().unwrap_or_default();
        if let Some(kw) = first.strip_prefix(':') {
            if current.is_some() {
                let found = super::quoted(&format!(":{kw}"));
                return Err(lines.err(n, expected(T.end_closing_bone, found)));
            }
            section = kw.to_ascii_lowercase();
            match section.as_str() {
                "version" | "name" | "units" | "documentation" | "bonedata" => {}
                "root" => root_line = Some(n),
                "hierarchy" => seen_hierarchy = true,
                _ => return Err(lines.err(n, expected_token(T.asf_section, first.as_bytes()))),
            }
            continue;
        }
        let key = first.to_ascii_lowercase();
        match section.as_str() {
            "units" => match key.as_str() {
                "length" => length_unit = number(&lines, n, toks.next(), T.length_unit)?,
                "angle" => {
                    degrees = match toks.next().map(str::to_ascii_lowercase).as_deref() {
                        Some("deg") => true,
                        Some("rad") => false,
                        _ => return Err(lines.err(n, T.angle_unit)),
                    }
                }
                _ => {}
            },
            "root" => match key.as_str() {
                "order" => {
                    root.channels.clear();
                    for t in toks {
                        root.channels.push(dof_channel(t, true).ok_or_else(|| {
                            lines.err(n, expected_token(T.root_channels, t.as_bytes()))
                        })?);
                    }
                }
                "axis" => {
                    root.axis_order = toks.next().unwrap_or_default().to_string();
                    root.axis_line = n;
                }
                "position" => root.position = vec3(&lines, n, &mut toks, T.root_position)?,
                "orientation" => {
                    root.orientation = vec3(&lines, n, &mut toks, T.root_orientation)?.to_array()
                }
                _ => {
                    return Err(lines.err(n, expected_token(T.root_field, first.as_bytes())));
                }
            },
            "bonedata" => {
                if key == "begin" {
                    if current.is_some() {
                        return Err(lines.err(n, T.end_before_begin));
                    }
                    current = Some(Bone {
                        name: String::new(),
                        line: n,
                        direction: Vec3::ZERO,
                        length: 0.0,
                        axis: None,
                        dof: Vec::new(),
                    });
                    continue;
                }
                let Some(bone) = current.as_mut() else {
                    return Err(lines.err(n, expected_token(T.bone_begin, first.as_bytes())));
                };
                match key.as_str() {
                    "end" => {
                        let bone = current.take().unwrap_or_else(|| unreachable!());
                        if bone.name.is_empty() {
                            return Err(lines.err(n, T.bone_no_name));
                        }
                        if bones.iter().any(|b| b.name == bone.name) || bone.name == "root" {
                            return Err(lines.err(n, T.bone_twice.msg().with("name", &bone.name)));
                        }
                        bones.push(bone);
                    }
                    "id" => {}
                    "name" => {
                        bone.name = toks.next().unwrap_or_default().to_string();
                    }
                    "direction" => bone.direction = vec3(&lines, n, &mut toks, T.bone_direction)?,
                    "length" => bone.length = number(&lines, n, toks.next(), T.bone_length)?,
                    "axis" => {
                        let v = vec3(&lines, n, &mut toks, T.bone_axis)?;
                        let order = toks.next().unwrap_or("XYZ").to_string();
                        bone.axis = Some((v.to_array(), order, n));
                    }
                    "dof" => {
                        for t in toks {
                            bone.dof.push(dof_channel(t, false).ok_or_else(|| {
                                lines.err(n, expected_token(T.bone_dofs, t.as_bytes()))
                            })?);
                        }
                    }
                    // Limit lines (`limits (a b)` then more `(a b)` lines) do not affect FK.
                    _ if key == "limits" || key.starts_with('(') => {}
                    _ => return Err(lines.err(n, expected_token(T.bone_field, first.as_bytes()))),
                }
            }
            "hierarchy" => match key.as_str() {
                "begin" | "end" => {}
                _ => children.push((n, first.to_string(), toks.map(String::from).collect())),
            },
            _ => {} // :version, :name, :documentation, or text before any section.
        }
    }
    if !any_line {
        return Err(lines.err(1, T.empty_asf));
    }
    if let Some(b) = current {
        return Err(lines.err(
            lines.last,
            T.bone_unclosed
                .msg()
                .with("name", &b.name)
                .with("line", b.line),
        ));
    }
    if !seen_hierarchy {
        return Err(lines.err(lines.last, T.no_hierarchy));
    }
    let Some(root_line) = root_line else {
        return Err(lines.err(lines.last, T.no_root));
    };
    let asf = build(
        &lines,
        bones,
        children,
        root,
        root_line,
        length_unit,
        degrees,
    )?;
    if asf.skeleton.channel_count() == 0 {
        return Err(lines.err(root_line, T.no_dofs));
    }
    Ok(asf)
}

fn dof_channel(tok: &str, root: bool) -> Option<Channel> {
    let lower = tok.to_ascii_lowercase();
    let mut c = lower.chars();
    let kind = c.next()?;
    let axis = Axis::from_letter(c.next()?)?;
    if c.next().is_some() {
        return None;
    }
    match kind {
        'r' => Some(Channel::Rotation(axis)),
        't' if root => Some(Channel::Position(axis)),
        _ => None,
    }
}

/// The `:root` section.
struct Root {
    channels: Vec<Channel>,
    axis_order: String,
    /// Line of `axis` (for errors).
    axis_line: usize,
    orientation: [f32; 3],
    position: Vec3,
}

/// Joints (depth-first from the root, in hierarchy order), axes and End Sites from the parsed
/// sections.
fn build(
    lines: &Lines,
    bones: Vec<Bone>,
    children: Vec<(usize, String, Vec<String>)>,
    root: Root,
    root_line: usize,
    length_unit: f32,
    degrees: bool,
) -> Result<Asf, MocapError> {
    let index: HashMap<&str, usize> = bones
        .iter()
        .enumerate()
        .map(|(i, b)| (b.name.as_str(), i + 1))
        .collect();
    let lookup = |name: &str, line: usize| -> Result<usize, MocapError> {
        if name == "root" {
            Ok(0)
        } else {
            index
                .get(name)
                .copied()
                .ok_or_else(|| lines.err(line, T.unknown_bone.msg().with("name", name)))
        }
    };
    // kids[i]: children of node i (0 = root, i = bones[i - 1]), in hierarchy order.
    let mut kids: Vec<Vec<usize>> = vec![Vec::new(); bones.len() + 1];
    // parent_of[c]: the node given as c's parent, and the hierarchy line that did so.
    let mut parent_of: Vec<Option<(usize, usize)>> = vec![None; bones.len() + 1];
    for (line, parent, list) in &children {
        let p = lookup(parent, *line)?;
        for c in list {
            let c = lookup(c, *line)?;
            if c == 0 {
                return Err(lines.err(*line, T.root_as_child.msg().with("parent", parent)));
            }
            if let Some((_, first)) = parent_of[c] {
                return Err(lines.err(
                    *line,
                    T.second_parent
                        .msg()
                        .with("name", &bones[c - 1].name)
                        .with("first", first),
                ));
            }
            parent_of[c] = Some((p, *line));
            kids[p].push(c);
        }
    }
    let root_c = axis_rotation(root.orientation, &root.axis_order, degrees).ok_or_else(|| {
        lines.err(
            root.axis_line,
            T.root_axis_order.msg().with("order", &root.axis_order),
        )
    })?;
    let mut joints = vec![Joint {
        name: "root".into(),
        parent: None,
        offset: root.position,
        channels: root.channels,
    }];
    let mut axis = vec![root_c.as_quat()];
    let mut end_sites = Vec::new();
    let mut at = SkeletonLines {
        joint_name: vec![root_line],
        joint_offset: vec![root_line],
        end_offset: Vec::new(),
    };
    let mut reached = vec![false; bones.len() + 1];
    // Depth-first in hierarchy order, so joints come parents-first as in the BVH conversions.
    // Stack entries: (node, parent joint, parent node, depth).
    let mut stack: Vec<(usize, usize, usize, usize)> =
        kids[0].iter().rev().map(|&c| (c, 0, 0, 2)).collect();
    while let Some((node, parent_joint, parent_node, depth)) = stack.pop() {
        let bone = &bones[node - 1];
        reached[node] = true;
        if depth > MAX_DEPTH {
            return Err(lines.err(
                bone.line,
                T.bone_depth_limit
                    .msg()
                    .with("max", MAX_DEPTH)
                    .with("name", &bone.name),
            ));
        }
        at.joint_name.push(bone.line);
        at.joint_offset.push(if parent_node == 0 {
            root_line
        } else {
            bones[parent_node - 1].line
        });
        let offset = match parent_node {
            0 => Vec3::ZERO,
            p => bones[p - 1].direction * bones[p - 1].length,
        };
        let c = match &bone.axis {
            None => DQuat::IDENTITY,
            Some((angles, order, line)) => {
                axis_rotation(*angles, order, degrees).ok_or_else(|| {
                    lines.err(
                        *line,
                        T.bone_axis_order
                            .msg()
                            .with("name", &bone.name)
                            .with("order", order),
                    )
                })?
            }
        };
        joints.push(Joint {
            name: bone.name.clone(),
            parent: Some(parent_joint),
            offset,
            channels: bone.dof.clone(),
        });
        axis.push(c.as_quat());
        let me = joints.len() - 1;
        if kids[node].is_empty() {
            at.end_offset.push(bone.line);
            end_sites.push(EndSite {
                name: format!("{}_end", bone.name),
                parent: me,
                offset: bone.direction * bone.length,
            });
        }
        stack.extend(kids[node].iter().rev().map(|&c| (c, me, node, depth + 1)));
    }
    if let Some(orphan) = (1..=bones.len()).find(|&i| parent_of[i].is_none()) {
        let b = &bones[orphan - 1];
        return Err(lines.err(b.line, T.orphan.msg().with("name", &b.name)));
    }
    if let Some(lost) = (1..=bones.len()).find(|&i| !reached[i]) {
        // Every bone has a parent, so following parents from `lost` never reaches the root
        // and must come back round: name the cycle.
        let mut chain = vec![lost];
        let mut node = lost;
        while let Some((p, _)) = parent_of[node] {
            if p == 0 || chain.contains(&p) {
                chain.push(p);
                break;
            }
            chain.push(p);
            node = p;
        }
        let names: Vec<&str> = chain
            .iter()
            .map(|&n| {
                if n == 0 {
                    "root"
                } else {
                    bones[n - 1].name.as_str()
                }
            })
            .collect();
        let line = parent_of[lost].map_or(bones[lost - 1].line, |(_, l)| l);
        return Err(lines.err(
            line,
            T.cycle
                .msg()
                .with("name", &bones[lost - 1].name)
                .with("chain", names.join(" ← ")),
        ));
    }
    let skeleton = Skeleton {
        joints,
        end_sites,
        channel_order: ChannelOrder::AsfAxis,
    };
    check_skeleton(&skeleton, &at, lines.path)?;
    Ok(Asf {
        skeleton,
        axis,
        length_unit,
        degrees,
    })
}

/// Error unless every joint with channels had a line in frame `num`.
fn check_frame_complete(
    skel: &Skeleton,
    seen: &[bool],
    num: i64,
    lines: &Lines,
    at: usize,
) -> Result<(), MocapError> {
    match skel
        .joints
        .iter()
        .zip(seen)
        .find(|(j, s)| !j.channels.is_empty() && !**s)
    {
        Some((j, _)) => Err(lines.err(
            at,
            T.bone_missing
                .msg()
                .with("name", &j.name)
                .with("frame", num),
        )),
        None => Ok(()),
    }
}

/// Parses AMC bytes on a parsed ASF; `path` labels errors.
pub fn parse_amc<'b>(
    asf: &Asf,
    bytes: impl Into<std::borrow::Cow<'b, [u8]>>,
    path: &Path,
) -> Result<Motion, MocapError> {
    let skel = &asf.skeleton;
    let text = decode(bytes, path)?;
    let mut lines = Lines::new(&text, path);
    let mut degrees = asf.degrees;
    let index: HashMap<&str, usize> = skel
        .joints
        .iter()
        .enumerate()
        .map(|(i, j)| (j.name.as_str(), i))
        .collect();
    let starts = skel.channel_starts();
    let width = skel.channel_count();
    if width == 0 {
        return Err(lines.err(1, T.asf_without_dofs));
    }
    let mut frame_lines: Vec<usize> = Vec::new();
    let mut channels: Vec<f64> = Vec::new();
    let mut frame_number: Option<i64> = None;
    let mut seen = vec![false; skel.joint_count()];
    let mut frames = 0usize;
    while let Some((n, text)) = lines.next()? {
        if text.starts_with('#') {
            continue;
        }
        if let Some(kw) = text.strip_prefix(':') {
            let kw = kw.trim().to_ascii_uppercase();
            if matches!(kw.as_str(), "DEGREES" | "RADIANS")
                && let Some(frame) = frame_number
            {
                let message = T
                    .units_after_frames
                    .msg()
                    .with("keyword", &kw)
                    .with("frame", frame);
                return Err(lines.err(n, message));
            }
            match kw.as_str() {
                "DEGREES" => degrees = true,
                "RADIANS" => degrees = false,
                _ => {}
            }
            continue;
        }
        let mut toks = text.split_ascii_whitespace();
        let first = toks.next().unwrap_or_default();
        if first.bytes().all(|b| b.is_ascii_digit()) {
            let num: i64 = first
                .parse()
                .map_err(|_| lines.err(n, expected_token(T.frame_number_amc, first.as_bytes())))?;
            if toks.next().is_some() {
                return Err(lines.err(n, T.frame_number_alone));
            }
            if let Some(prev) = frame_number {
                check_frame_complete(skel, &seen, prev, &lines, n)?;
                match prev.checked_add(1) {
                    Some(want) if want == num => {}
                    Some(want) => {
                        return Err(
                            lines.err(n, T.frame_order.msg().with("want", want).with("num", num))
                        );
                    }
                    None => {
                        return Err(lines.err(
                            n,
                            T.frame_overflow.msg().with("prev", prev).with("num", num),
                        ));
                    }
                }
            }
            if frames as u64 >= MAX_FRAMES {
                return Err(lines.err(n, T.amc_frame_limit.msg().with("max", MAX_FRAMES)));
            }
            // The values are held as f64 (8 bytes) until the clip is built.
            let bytes = super::limits::clip_bytes(frames as u64 + 1, skel.joint_count(), width, 8);
            if bytes > super::limits::MAX_CLIP_BYTES {
                let message =
                    super::clip_limit_message(frames as u64 + 1, skel.joint_count(), width, bytes);
                return Err(lines.err(n, message));
            }
            if (frames + 1).saturating_mul(width) > MAX_VALUES {
                return Err(lines.err(
                    n,
                    T.amc_value_limit
                        .msg()
                        .with("max", MAX_VALUES)
                        .with("frame", num),
                ));
            }
            frame_lines.push(n);
            seen.fill(false);
            frame_number = Some(num);
            channels.resize(channels.len() + width, 0.0);
            frames += 1;
            continue;
        }
        let Some(num) = frame_number else {
            return Err(lines.err(n, expected_token(T.frame_number_amc, first.as_bytes())));
        };
        let j = *index
            .get(first)
            .ok_or_else(|| lines.err(n, expected_token(T.asf_bone, first.as_bytes())))?;
        if seen[j] {
            let message = T
                .bone_twice_in_frame
                .msg()
                .with("name", first)
                .with("frame", num);
            return Err(lines.err(n, message));
        }
        seen[j] = true;
        let want = skel.joints[j].channels.len();
        let base = (frames - 1) * width + starts[j];
        let mut got = 0;
        for t in toks {
            if got == want {
                return Err(lines.err(
                    n,
                    T.bone_values_more
                        .msg()
                        .with("want", want)
                        .with("name", first),
                ));
            }
            channels[base + got] = parse_number(t.as_bytes()).ok_or_else(|| {
                let what = T.bone_number.msg().with("name", first);
                lines.err(n, expected_token(what, t.as_bytes()))
            })?;
            got += 1;
        }
        if got != want {
            return Err(lines.err(
                n,
                T.bone_values_fewer
                    .msg()
                    .with("want", want)
                    .with("name", first)
                    .with("got", got),
            ));
        }
    }
    if frames == 0 {
        return Err(lines.err(lines.last.max(1), T.no_amc_frames));
    }
    if let Some(last) = frame_number {
        check_frame_complete(skel, &seen, last, &lines, lines.last)?;
    }
    let joints = skel.joint_count();
    let mut translations = Vec::with_capacity(frames * joints);
    let mut rotations = Vec::with_capacity(frames * joints);
    for frame in channels.chunks_exact(width) {
        for (j, joint) in skel.joints.iter().enumerate() {
            let mut t = joint.offset;
            let mut m = DQuat::IDENTITY;
            for (c, &v) in joint.channels.iter().zip(&frame[starts[j]..]) {
                match *c {
                    Channel::Position(a) => t[a.index()] = v as f32,
                    Channel::Rotation(a) => {
                        let rad = if degrees { v.to_radians() } else { v };
                        m = DQuat::from_axis_angle(a.unit(), rad) * m;
                    }
                }
            }
            let c = asf.axis[j].as_dquat();
            translations.push(t);
            rotations.push((c * m * c.inverse()).normalize().as_quat());
        }
    }
    let channels = channels.iter().map(|&v| v as f32).collect();
    let clip = Clip::from_parts(skel, AMC_FRAME_TIME_SECS, translations, rotations, channels)
        .map_err(|e| lines.err(lines.last, e.message()))?;
    if let Some((f, point)) = first_non_finite(skel, &clip) {
        return Err(lines.err(
            frame_lines.get(f).copied().unwrap_or(1),
            T.amc_fk_not_finite.msg().with_msg("point", point),
        ));
    }
    Ok(Motion {
        skeleton: skel.clone(),
        clip,
    })
}
