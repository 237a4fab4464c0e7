//! BVH (Biovision hierarchy) reader and writer.
//!
//! The reader follows what real files do rather than the letter of the 1990s spec: any rotation
//! channel order per joint, position channels in any order on any joint (they replace the OFFSET
//! components they name, as Blender and MotionBuilder read them), End Sites, LF / CRLF / CR /
//! mixed line endings, a UTF-8 byte-order mark, UTF-16 with one, tabs, trailing spaces,
//! scientific notation, `-0`, and tabs after `Frames:` and `Frame Time:`. Channel names are
//! matched without regard to case. Joint names are one token and must be unique. It never
//! allocates from a declared count (`Frames:`, `CHANNELS n`) before seeing the data, and refuses
//! what goes past [`super::limits`].

use super::clip::Clip;
use super::limits::{
    MAX_CHANNELS, MAX_DEPTH, MAX_FILE_BYTES, MAX_FRAME_TIME_SECS, MAX_FRAMES, MAX_JOINTS,
    MAX_VALUES, MIN_FRAME_TIME_SECS,
};
use super::skeleton::{Channel, ChannelOrder, EndSite, Joint, Skeleton};
use super::text::TEXT as T;
use super::{
    Lexer, MocapError, Motion, SkeletonLines, check_skeleton, decode, expected, expected_token,
    first_non_finite, number_at, open_limited, parse_number, quoted,
};
use crate::rotation::euler::{EulerConvention, unwrap_sequence};
use crate::text::Message;
use glam::{DVec3, Vec3};
use std::fmt::Write as _;
use std::io::Read;
use std::path::Path;

/// Most channels a BVH joint may declare (3 positions + 3 rotations).
const MAX_CHANNELS_PER_JOINT: usize = 6;

/// Reads a BVH file: the HIERARCHY and the MOTION header from its first bytes, then the frames
/// a chunk at a time, so the file's text is never held beside the clip it becomes.
pub fn load(path: &Path) -> Result<Motion, MocapError> {
    let (file, _) = open_limited(path, MAX_FILE_BYTES).map_err(|reason| io(path, reason))?;
    read(file, path)
}

/// Parses BVH bytes; `path` only labels errors. As [`load`] reads them: UTF-8 (with or without a
/// byte-order mark) or UTF-16 with one, with LF, CRLF or CR line endings
/// ([`super::decode_text`]), within [`super::limits`].
pub fn parse(bytes: &[u8], path: &Path) -> Result<Motion, MocapError> {
    read(bytes, path)
}

/// Bytes read at first for the header; doubled until the header fits.
const HEAD_BYTES: usize = 64 << 10;

fn io(path: &Path, reason: std::io::Error) -> MocapError {
    MocapError::Io {
        path: path.to_path_buf(),
        reason,
    }
}

/// Reads up to `n` more bytes of `input` onto `buf`; true at the end of the input.
fn read_more(input: &mut impl Read, buf: &mut Vec<u8>, n: usize) -> std::io::Result<bool> {
    let want = n as u64;
    let got = input.by_ref().take(want).read_to_end(buf)?;
    Ok((got as u64) < want)
}

/// Where the complete lines of `raw` end: after its last LF, or after its last CR that a next
/// byte shows is no CRLF's.
fn lines_end(raw: &[u8]) -> usize {
    let lf = raw.iter().rposition(|&b| b == b'\n');
    let cr = raw[..raw.len().saturating_sub(1)]
        .iter()
        .rposition(|&b| b == b'\r');
    lf.max(cr).map_or(0, |i| i + 1)
}

fn read(mut input: impl Read, path: &Path) -> Result<Motion, MocapError> {
    let mut raw = Vec::new();
    let mut end = read_more(&mut input, &mut raw, HEAD_BYTES).map_err(|e| io(path, e))?;
    if raw.starts_with(&[0xFF, 0xFE]) || raw.starts_with(&[0xFE, 0xFF]) {
        // UTF-16 (rare: a few Windows exporters) is decoded whole, then read as UTF-8.
        input.read_to_end(&mut raw).map_err(|e| io(path, e))?;
        let text = decode(raw, path)?;
        return read(&*text, path);
    }
    // The header is parsed from the complete lines read so far; where it runs past them, twice
    // as many are read and it is parsed again.
    let (skeleton, head, tail, line) = loop {
        let cut = if end { raw.len() } else { lines_end(&raw) };
        let parsed = {
            let text = decode(&raw[..cut], path)?;
            let mut p = Parser {
                lex: Lexer::new(&text),
                path,
                lines: SkeletonLines::default(),
                channels: 0,
            };
            match p
                .hierarchy()
                .and_then(|s| p.motion_head(&s).map(|h| (s, h)))
            {
                Ok((skeleton, head)) => {
                    let mut tail = p.lex.rest().to_vec();
                    tail.extend_from_slice(&raw[cut..]);
                    Some((skeleton, head, tail, p.lex.line()))
                }
                Err(e) if end || !p.lex.at_end() => return Err(e),
                Err(_) => None,
            }
        };
        match parsed {
            Some(parsed) => break parsed,
            None => {
                let n = raw.len();
                end = read_more(&mut input, &mut raw, n).map_err(|e| io(path, e))?;
            }
        }
    };
    drop(raw);
    let clip = frames(&skeleton, &head, tail, input, line, path)?;
    Ok(Motion { skeleton, clip })
}

/// Bytes read at a time for the frames (more while one line is longer).
const CHUNK_BYTES: usize = 1 << 20;

/// What the MOTION section declares before its frames.
struct MotionHead {
    frames: u64,
    frame_time: f32,
}

/// Reads the frames after the MOTION header: `buf` (read with the header; its first line is
/// line `line`), then the rest of `input` a chunk at a time. Each chunk's complete lines are
/// scanned where they lie, every number parsed as its token is found, straight into the clip's
/// f32 channel values: the text is never held whole nor copied line by line, and no pose is
/// built ([`Clip::frame`] builds them when a consumer asks).
fn frames(
    skeleton: &Skeleton,
    head: &MotionHead,
    mut buf: Vec<u8>,
    mut input: impl Read,
    mut line: usize,
    path: &Path,
) -> Result<Clip, MocapError> {
    let err = |line, message: Message| MocapError::parse(path, line, message);
    let declared = head.frames;
    let width = skeleton.channel_count();
    // The declared count is bounded by the limits (motion_head), so it sizes the values.
    let mut channels: Vec<f32> = Vec::with_capacity(declared as usize * width);
    let mut frame_lines: Vec<usize> = Vec::new();
    let mut frames: u64 = 0;
    // The first of the blank lines since the last frame: where a short clip is said to end.
    let mut blank_from: Option<usize> = None;
    // The largest magnitude of any value, for fk_surely_finite.
    let mut largest = 0.0f32;
    let mut end_of_input = false;
    loop {
        let end = if end_of_input {
            buf.len()
        } else {
            lines_end(&buf)
        };
        let text = &buf[..end];
        let mut i = 0;
        while i < text.len() {
            let this = line;
            line += 1;
            let first = channels.len();
            loop {
                while i < text.len() && matches!(text[i], b' ' | b'\t' | b'\x0C') {
                    i += 1;
                }
                let Some(&b) = text.get(i) else { break };
                if b == b'\n' || b == b'\r' {
                    i += 1 + usize::from(b == b'\r' && text.get(i + 1) == Some(&b'\n'));
                    break;
                }
                let start = i;
                if frames == declared {
                    let what = T.after_frames.msg().with("declared", declared);
                    number_at(text, &mut i);
                    return Err(err(this, expected_token(what, &text[start..i])));
                }
                if channels.len() - first == width {
                    return Err(err(this, T.values_more.msg().with("width", width)));
                }
                let v = number_at(text, &mut i)
                    .ok_or_else(|| err(this, expected_token(T.frame_number, &text[start..i])))?;
                largest = largest.max(v.abs());
                channels.push(v);
            }
            match channels.len() - first {
                0 => {
                    blank_from.get_or_insert(this);
                }
                n if n == width => {
                    frames += 1;
                    frame_lines.push(this);
                    blank_from = None;
                }
                n => {
                    return Err(err(
                        this,
                        T.values_fewer.msg().with("width", width).with("n", n),
                    ));
                }
            }
        }
        if end_of_input {
            break;
        }
        buf.drain(..end);
        // At least as much again as is held, so one long line is read in linear time.
        let more = CHUNK_BYTES.max(buf.len());
        end_of_input = read_more(&mut input, &mut buf, more).map_err(|e| io(path, e))?;
    }
    if frames < declared {
        let message = T.frames_short.msg().with("declared", declared);
        let at = blank_from.unwrap_or(line);
        return Err(err(at, message.with("frames", frames)));
    }
    let clip = Clip::from_f32_channels(skeleton, head.frame_time, channels)
        .map_err(|e| err(line, e.message()))?;
    if !fk_surely_finite(skeleton, largest)
        && let Some((f, point)) = first_non_finite(skeleton, &clip)
    {
        return Err(err(
            frame_lines.get(f).copied().unwrap_or(1),
            T.fk_not_finite
                .msg()
                .with_msg("point", point)
                .with("frame", f + 1),
        ));
    }
    Ok(clip)
}

/// True when no frame's forward kinematics can leave f32's range: rotations keep lengths, so a
/// world position is at most the sum of every translation's length, and a translation at most
/// its OFFSET's plus √3 × `largest` (the largest magnitude of any channel value) where position
/// channels replace components. Only where that sum is not far inside the range is FK run on
/// every frame ([`first_non_finite`]).
fn fk_surely_finite(skeleton: &Skeleton, largest: f32) -> bool {
    let joints: f32 = skeleton
        .joints
        .iter()
        .map(|j| {
            let positions = j.channels.iter().any(|c| matches!(c, Channel::Position(_)));
            j.offset.length()
                + if positions {
                    3f32.sqrt() * largest
                } else {
                    0.0
                }
        })
        .sum();
    let ends: f32 = skeleton.end_sites.iter().map(|e| e.offset.length()).sum();
    joints + ends < 1e30
}

struct Parser<'a, 'p> {
    lex: Lexer<'a>,
    path: &'p Path,
    /// Where each joint and End Site was read.
    lines: SkeletonLines,
    /// Channels declared so far.
    channels: usize,
}

/// What the hierarchy parser is inside of.
enum Open {
    Joint(usize),
    EndSite,
}

impl<'a> Parser<'a, '_> {
    fn err(&self, line: usize, message: impl Into<Message>) -> MocapError {
        MocapError::parse(self.path, line, message)
    }

    fn token(&mut self, what: impl Into<Message>) -> Result<(&'a [u8], usize), MocapError> {
        let what = what.into();
        self.lex
            .next_token()
            .ok_or_else(|| self.err(self.lex.line(), expected(what, T.end_of_file)))
    }

    fn keyword(&mut self, word: &str) -> Result<usize, MocapError> {
        let (tok, line) = self.token(quoted(word))?;
        if tok.eq_ignore_ascii_case(word.as_bytes()) {
            Ok(line)
        } else {
            Err(self.err(line, expected_token(quoted(word), tok)))
        }
    }

    fn number(&mut self, what: crate::text::Tr) -> Result<f32, MocapError> {
        let (tok, line) = self.token(what)?;
        parse_number(tok)
            .map(|v| v as f32)
            .ok_or_else(|| self.err(line, expected_token(what, tok)))
    }

    /// `OFFSET x y z` and its line.
    fn offset(&mut self) -> Result<(Vec3, usize), MocapError> {
        let line = self.keyword("OFFSET")?;
        Ok(Vec3::new(
            self.number(T.offset_x)?,
            self.number(T.offset_y)?,
            self.number(T.offset_z)?,
        ))
        .map(|v| (v, line))
    }

    /// A joint name and its line.
    fn name(&mut self, after: &str) -> Result<(String, usize), MocapError> {
        let what = || T.name_after.msg().with("after", after);
        let (tok, line) = self.token(what())?;
        match std::str::from_utf8(tok) {
            Ok(s) if s != "{" && s != "}" => Ok((s.to_string(), line)),
            _ => Err(self.err(line, expected_token(what(), tok))),
        }
    }

    fn channels(&mut self, joint: &str) -> Result<Vec<Channel>, MocapError> {
        let (tok, line) = self.token(T.channel_count)?;
        let count = std::str::from_utf8(tok)
            .ok()
            .and_then(|s| s.parse::<usize>().ok())
            .filter(|&n| n <= MAX_CHANNELS_PER_JOINT)
            .ok_or_else(|| {
                let what = T
                    .channel_count_for
                    .msg()
                    .with("max", MAX_CHANNELS_PER_JOINT)
                    .with("joint", joint);
                self.err(line, expected_token(what, tok))
            })?;
        self.channels += count;
        if self.channels > MAX_CHANNELS {
            return Err(self.err(
                line,
                T.channel_limit
                    .msg()
                    .with("max", MAX_CHANNELS)
                    .with("joint", joint),
            ));
        }
        let mut channels = Vec::with_capacity(count);
        for _ in 0..count {
            let (tok, line) = self.token(T.channel_name)?;
            let ch = std::str::from_utf8(tok)
                .ok()
                .and_then(Channel::from_bvh_name)
                .ok_or_else(|| {
                    let what = T.channel_name_for.msg().with("joint", joint);
                    self.err(line, expected_token(what, tok))
                })?;
            channels.push(ch);
        }
        Ok(channels)
    }

    /// `{`, `OFFSET x y z`, and for joints an optional `CHANNELS n …`.
    fn joint_head(
        &mut self,
        (name, name_line): (String, usize),
        parent: Option<usize>,
        depth: usize,
        joints: &mut Vec<Joint>,
    ) -> Result<usize, MocapError> {
        if joints.len() == MAX_JOINTS {
            return Err(self.err(
                name_line,
                T.joint_limit_at
                    .msg()
                    .with("max", MAX_JOINTS)
                    .with("name", &name),
            ));
        }
        if depth > MAX_DEPTH {
            return Err(self.err(
                name_line,
                T.depth_limit
                    .msg()
                    .with("max", MAX_DEPTH)
                    .with("name", &name),
            ));
        }
        self.keyword("{")?;
        let (offset, offset_line) = self.offset()?;
        self.lines.joint_name.push(name_line);
        self.lines.joint_offset.push(offset_line);
        let mut lookahead = self.lex.clone();
        let channels = match lookahead.next_token() {
            Some((tok, _)) if tok.eq_ignore_ascii_case(b"CHANNELS") => {
                self.token(quoted("CHANNELS"))?;
                self.channels(&name)?
            }
            _ => Vec::new(),
        };
        joints.push(Joint {
            name,
            parent,
            offset,
            channels,
        });
        Ok(joints.len() - 1)
    }

    fn hierarchy(&mut self) -> Result<Skeleton, MocapError> {
        if self.lex.at_end() {
            return Err(self.err(1, T.empty_bvh));
        }
        self.keyword("HIERARCHY")?;
        let mut joints: Vec<Joint> = Vec::new();
        let mut end_sites = Vec::new();
        let mut end_counts: std::collections::HashMap<usize, usize> = Default::default();
        let mut stack: Vec<Open> = Vec::new();
        loop {
            let (tok, line) = self.token(if stack.is_empty() {
                T.root_motion
            } else {
                T.joint_end_site
            })?;
            let word = tok.to_ascii_uppercase();
            match (stack.last(), word.as_slice()) {
                (None, b"ROOT") => {
                    let name = self.name("ROOT")?;
                    let j = self.joint_head(name, None, 1, &mut joints)?;
                    stack.push(Open::Joint(j));
                }
                (None, b"MOTION") => {
                    if joints.is_empty() {
                        return Err(self.err(line, T.root_before_motion));
                    }
                    break;
                }
                (Some(Open::Joint(parent)), b"JOINT") => {
                    let parent = *parent;
                    let name = self.name("JOINT")?;
                    let j = self.joint_head(name, Some(parent), stack.len() + 1, &mut joints)?;
                    stack.push(Open::Joint(j));
                }
                (Some(Open::Joint(parent)), b"END") => {
                    let parent = *parent;
                    self.keyword("Site")?;
                    self.keyword("{")?;
                    let (offset, offset_line) = self.offset()?;
                    self.lines.end_offset.push(offset_line);
                    // A second End Site of one joint is PARENT_end2, a third PARENT_end3:
                    // every point keeps a name of its own.
                    let count = end_counts.entry(parent).or_insert(0usize);
                    *count += 1;
                    let suffix = if *count == 1 {
                        String::new()
                    } else {
                        count.to_string()
                    };
                    end_sites.push(EndSite {
                        name: format!("{}_end{suffix}", joints[parent].name),
                        parent,
                        offset,
                    });
                    stack.push(Open::EndSite);
                }
                (Some(_), b"}") => {
                    stack.pop();
                }
                (Some(Open::EndSite), _) => {
                    return Err(self.err(line, expected_token(T.end_site_close, tok)));
                }
                (Some(Open::Joint(j)), _) => {
                    let what = T.inside_joint.msg().with("joint", &joints[*j].name);
                    return Err(self.err(line, expected_token(what, tok)));
                }
                (None, _) => {
                    return Err(self.err(line, expected_token(T.root_or_motion, tok)));
                }
            }
        }
        let skeleton = Skeleton {
            joints,
            end_sites,
            channel_order: ChannelOrder::Intrinsic,
        };
        if skeleton.channel_count() == 0 {
            return Err(self.err(self.lex.line(), T.no_channels));
        }
        check_skeleton(&skeleton, &self.lines, self.path)?;
        Ok(skeleton)
    }

    /// `Frames: n` and `Frame Time: t`, checked against the limits before any frame is read.
    fn motion_head(&mut self, skeleton: &Skeleton) -> Result<MotionHead, MocapError> {
        let (tok, line) = self.token(quoted("Frames:"))?;
        if !tok.eq_ignore_ascii_case(b"Frames:") {
            return Err(self.err(line, expected_token(quoted("Frames:"), tok)));
        }
        let (tok, line) = self.token(T.frame_count)?;
        let digits = !tok.is_empty() && tok.iter().all(u8::is_ascii_digit);
        let declared = std::str::from_utf8(tok)
            .ok()
            .and_then(|s| s.parse::<u64>().ok())
            .filter(|&n| (1..=MAX_FRAMES).contains(&n))
            .ok_or_else(|| {
                let what = T.frame_count_range.msg().with("max", MAX_FRAMES);
                let message = expected_token(what, tok);
                self.err(
                    line,
                    if digits {
                        T.frame_limit
                            .msg()
                            .with_msg("message", message)
                            .with("max", MAX_FRAMES)
                    } else {
                        message
                    },
                )
            })?;
        let width = skeleton.channel_count();
        if declared.saturating_mul(width as u64) > MAX_VALUES as u64 {
            return Err(self.err(
                line,
                T.value_limit
                    .msg()
                    .with("max", MAX_VALUES)
                    .with("declared", declared)
                    .with("width", width),
            ));
        }
        let bytes = super::limits::clip_bytes(declared, skeleton.joint_count(), width, 0);
        if bytes > super::limits::MAX_CLIP_BYTES {
            return Err(self.err(
                line,
                super::clip_limit_message(declared, skeleton.joint_count(), width, bytes),
            ));
        }
        self.keyword("Frame")?;
        self.keyword("Time:")?;
        let (tok, line) = self.token(T.frame_time)?;
        let frame_time = parse_number(tok)
            .filter(|t| (MIN_FRAME_TIME_SECS..=MAX_FRAME_TIME_SECS).contains(t))
            .map(|t| t as f32)
            .ok_or_else(|| {
                let what = T
                    .frame_time_range
                    .msg()
                    .with("min", MIN_FRAME_TIME_SECS)
                    .with("max", MAX_FRAME_TIME_SECS);
                self.err(line, expected_token(what, tok))
            })?;
        let rest = self.lex.rest_of_line();
        if !rest.iter().all(u8::is_ascii_whitespace) {
            return Err(self.err(line, expected_token(T.frame_time_end, rest.trim_ascii())));
        }
        Ok(MotionHead {
            frames: declared,
            frame_time,
        })
    }
}

/// The HIERARCHY section of `skel` (End Sites included), each joint's CHANNELS line after the
/// keyword from `channels(joint)` ("3 Zrotation Xrotation Yrotation"). Joints must be
/// depth-first: BVH nests children inside their parent, so subtrees must be contiguous.
pub fn hierarchy(
    skel: &Skeleton,
    channels: impl Fn(usize) -> String,
) -> Result<String, WriteError> {
    let mut out = String::from("HIERARCHY\n");
    let mut depth_of = vec![0usize; skel.joint_count()];
    // Joints are parents-first but a subtree's end is where the next joint's depth drops.
    let mut open: Vec<usize> = Vec::new();
    let close_to = |out: &mut String, open: &mut Vec<usize>, depth: usize| {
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
        close_to(&mut out, &mut open, depth);
        if open.last().copied() != j.parent {
            return Err(WriteError::NotDepthFirst(j.name.clone()));
        }
        let ind = "\t".repeat(depth);
        let kw = if j.parent.is_none() { "ROOT" } else { "JOINT" };
        let _ = write!(
            out,
            "{ind}{kw} {}\n{ind}{{\n{ind}\tOFFSET {} {} {}\n{ind}\tCHANNELS {}\n",
            j.name,
            j.offset.x,
            j.offset.y,
            j.offset.z,
            channels(i)
        );
        open.push(i);
    }
    close_to(&mut out, &mut open, 0);
    Ok(out)
}

/// Writes a motion as BVH text, every joint's rotation in `order` (an intrinsic convention,
/// e.g. `"ZYX".parse()`; extrinsic ones are rejected because BVH channels compose intrinsically).
///
/// Joints that had position channels (and every root) get `Xposition Yposition Zposition`;
/// translations are written with the shortest text that reads back to the same `f32`, angles
/// (degrees) with 6 decimals from f64, so read → write → read reproduces positions to f32
/// rounding (about 1e-7 of body height). Angles are unwrapped frame to frame
/// so the F-curves stay continuous.
pub fn write(motion: &Motion, order: EulerConvention) -> Result<String, WriteError> {
    if !order.intrinsic {
        return Err(WriteError::ExtrinsicOrder(order.to_string()));
    }
    let skel = &motion.skeleton;
    let clip = &motion.clip;
    let has_pos: Vec<bool> = skel
        .joints
        .iter()
        .map(|j| j.parent.is_none() || j.channels.iter().any(|c| matches!(c, Channel::Position(_))))
        .collect();
    let rot_names: Vec<&str> = order
        .axes
        .iter()
        .map(|&a| Channel::Rotation(a).bvh_name())
        .collect();
    let mut out = hierarchy(skel, |i| {
        let pos = if has_pos[i] {
            "6 Xposition Yposition Zposition "
        } else {
            "3 "
        };
        format!("{pos}{}", rot_names.join(" "))
    })?;
    let _ = write!(
        out,
        "MOTION\nFrames: {}\nFrame Time: {}\n",
        clip.frame_count(),
        clip.frame_time_secs()
    );
    // Per joint, the whole curve is extracted then unwrapped (the rotation module's Euler
    // filter), so spins past 180° stay continuous instead of jumping by 360°.
    let (frames, joints) = (clip.frame_count(), skel.joint_count());
    let mut degrees = vec![[0.0f64; 3]; frames * joints];
    for j in 0..joints {
        let mut seq: Vec<DVec3> = (0..frames)
            .map(|f| order.extract(clip.frame(f).rotations[j].as_dquat()).angles)
            .collect();
        unwrap_sequence(order, &mut seq);
        for (f, a) in seq.iter().enumerate() {
            degrees[f * joints + j] = a.to_array().map(f64::to_degrees);
        }
    }
    for (pose, deg) in (0..frames)
        .map(|f| clip.frame(f))
        .zip(degrees.chunks_exact(joints))
    {
        let mut line = String::new();
        for (j, (t, d)) in pose.translations.iter().zip(deg).enumerate() {
            if has_pos[j] {
                let _ = write!(line, "{} {} {} ", t.x, t.y, t.z);
            }
            let _ = write!(line, "{:.6} {:.6} {:.6} ", d[0], d[1], d[2]);
        }
        out.push_str(line.trim_end());
        out.push('\n');
    }
    Ok(out)
}

/// Why a motion could not be written.
#[derive(Debug, thiserror::Error, PartialEq, Eq)]
pub enum WriteError {
    /// BVH rotation channels compose intrinsically.
    #[error("BVH rotation channels are intrinsic: give an upper-case order such as ZYX, not {0}")]
    ExtrinsicOrder(String),
    /// The skeleton's joints are parents-first but not depth-first (every reader and the
    /// built-in skeleton give depth-first order).
    #[error(
        "joint `{0}` does not follow its parent's subtree: BVH needs joints in depth-first order"
    )]
    NotDepthFirst(String),
}
