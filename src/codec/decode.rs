//! The decoder: parses a stream once into an index (per segment and track: bit rate, stride,
//! range, where its keys start), then decodes any frame, or a whole pose at any time t, by
//! reading only the keys around it.

use super::bits::{BitReader, read_bits_at};
use super::settings::{CodecError, CodecSpace};
use super::space::{EulerLanes, EulerLayout, LANES, coords_to_quat, coords_to_quats};
use super::stream::{
    MAX_BITS, MAX_STRIDE_CODE, TrackKind, component_bits, dequantize_params, key_count, key_span,
    lerp3, segment_range,
};
use crate::anim::curves::clip_with_rotations;
use crate::mocap::clip::{frame_span, interpolate_rotation, interpolate_translation};
use crate::mocap::{Clip, Pose, Skeleton, Wrap};
use glam::{DQuat, Quat, Vec3};

fn rd(r: &mut BitReader, bits: u32, what: &'static str) -> Result<u32, CodecError> {
    let bit = r.position();
    r.read(bits).ok_or(CodecError::Truncated { what, bit })
}

fn read3(r: &mut BitReader, what: &'static str) -> Result<[f32; 3], CodecError> {
    let mut c = [0.0f32; 3];
    for v in &mut c {
        *v = f32::from_bits(rd(r, 32, what)?);
        if !v.is_finite() {
            return Err(CodecError::Corrupt(format!("non-finite {what}")));
        }
    }
    Ok(c)
}

/// Where one track's keys of one segment are and how to read them.
#[derive(Clone, Copy, Debug)]
struct SegTrack {
    offset: usize,
    bits: [u32; 3],
    key_bits: u32,
    shift: u32,
    base: [f32; 3],
    step: [f32; 3],
}

/// Where a frame sits: its segment's first index row, its index in the segment, the segment's
/// length and whether it is the last.
#[derive(Clone, Copy)]
struct FrameAt {
    row: usize,
    i: usize,
    m: usize,
    last: bool,
}

/// Up to [`LANES`] rotation tracks that the pose path converts together.
#[derive(Clone, Debug)]
struct RotationChunk {
    /// (track index, joint) per lane; lanes past `used` repeat the first and are unused.
    lanes: [(usize, usize); LANES],
    used: usize,
    /// The lanes' joints' Euler conventions.
    layouts: EulerLanes,
}

/// A compressed clip ready for random access.
#[derive(Clone, Debug)]
pub struct Decoder {
    space: CodecSpace,
    /// Each joint's Euler convention.
    layouts: Vec<EulerLayout>,
    frames: usize,
    frame_time: f32,
    seg_frames: usize,
    segments: usize,
    fixed_t: Vec<Vec3>,
    fixed_q: Vec<Quat>,
    tracks: Vec<(usize, bool)>,
    /// The rotation tracks in chunks of [`LANES`].
    rotation_chunks: Vec<RotationChunk>,
    /// The translation tracks: (track index, joint).
    translation_tracks: Vec<(usize, usize)>,
    index: Vec<SegTrack>,
    data: Vec<u8>,
    stream_len: usize,
}

impl Decoder {
    /// Parses a stream written by [`super::encode`] for `skeleton`. Every count, code and value is
    /// checked, and nothing is read past the end: a stream cut short or holding values no encoder
    /// writes is refused.
    pub fn new(stream: &[u8], skeleton: &Skeleton) -> Result<Decoder, CodecError> {
        let mut r = BitReader::new(stream);
        let corrupt = |s: String| Err(CodecError::Corrupt(s));
        let space_code = rd(&mut r, 8, "the space")?;
        let Some(space) = CodecSpace::from_code(space_code) else {
            return corrupt(format!("space code {space_code}"));
        };
        let flags = rd(&mut r, 8, "the flags")?;
        if flags > 3 || flags == 2 {
            return corrupt(format!("flags {flags:#x}"));
        }
        let segment_ranges = flags & 1 == 1;
        let per_component = flags & 2 == 2;
        let seg_frames = rd(&mut r, 8, "the segment length")? as usize;
        if seg_frames == 0 {
            return corrupt("segments of 0 frames".into());
        }
        let frames = rd(&mut r, 32, "the frame count")? as usize;
        if frames == 0 || frames as u64 > crate::mocap::limits::MAX_FRAMES {
            return corrupt(format!("{frames} frames"));
        }
        let frame_time = f32::from_bits(rd(&mut r, 32, "the frame time")?);
        if !(frame_time.is_finite() && frame_time > 0.0) {
            return corrupt(format!("frame time {frame_time}"));
        }
        let joints = rd(&mut r, 16, "the joint count")? as usize;
        if joints != skeleton.joint_count() {
            return Err(CodecError::SkeletonMismatch {
                stream: joints,
                skeleton: skeleton.joint_count(),
            });
        }
        if frames.saturating_mul(joints) > crate::mocap::limits::MAX_VALUES {
            return corrupt(format!(
                "{frames} frames of {joints} joints: more than a clip may hold"
            ));
        }
        let mut kinds = Vec::with_capacity(joints);
        for _ in 0..joints {
            let rk = rd(&mut r, 2, "a track kind")?;
            let tk = rd(&mut r, 2, "a track kind")?;
            match (TrackKind::from_code(rk), TrackKind::from_code(tk)) {
                (Some(a), Some(b)) => kinds.push((a, b)),
                _ => return corrupt("track kind code 3".into()),
            }
        }
        let layouts: Vec<EulerLayout> = skeleton
            .joint_conventions()
            .into_iter()
            .map(EulerLayout::new)
            .collect();
        let mut fixed_t: Vec<Vec3> = skeleton.joints.iter().map(|j| j.offset).collect();
        let mut fixed_q = vec![Quat::IDENTITY; joints];
        let mut tracks = Vec::new();
        for (j, &(rk, tk)) in kinds.iter().enumerate() {
            if rk == TrackKind::Constant {
                fixed_q[j] =
                    coords_to_quat(space, layouts[j], read3(&mut r, "a constant rotation")?);
            }
            if tk == TrackKind::Constant {
                fixed_t[j] = Vec3::from_array(read3(&mut r, "a constant translation")?);
            }
            if rk == TrackKind::Animated {
                tracks.push((j, true));
            }
            if tk == TrackKind::Animated {
                tracks.push((j, false));
            }
        }
        let mut ranges = Vec::with_capacity(tracks.len());
        for _ in &tracks {
            let mut lo = [0.0f32; 3];
            let mut ext = [0.0f32; 3];
            for k in 0..3 {
                lo[k] = f32::from_bits(rd(&mut r, 32, "a clip range")?);
                ext[k] = f32::from_bits(rd(&mut r, 32, "a clip range")?);
                if !(lo[k].is_finite() && ext[k].is_finite() && ext[k] >= 0.0) {
                    return corrupt(format!("clip range {} + {}", lo[k], ext[k]));
                }
            }
            ranges.push((lo, ext));
        }
        let segments = frames.div_ceil(seg_frames);
        let mut index = Vec::new();
        for seg in 0..segments {
            let m = seg_frames.min(frames - seg * seg_frames);
            let last = seg + 1 == segments;
            for &(clip_lo, clip_ext) in &ranges {
                let bits = rd(&mut r, 5, "a bit rate")?;
                let code = rd(&mut r, 3, "a key stride")?;
                if bits > MAX_BITS || code > MAX_STRIDE_CODE {
                    return corrupt(format!(
                        "bit rate {bits} or stride code {code} in segment {seg}"
                    ));
                }
                let (mut lo, mut ext) = (clip_lo, clip_ext);
                let mut codes = [[0u8; 2]; 3];
                if segment_ranges {
                    for k in 0..3 {
                        let a = rd(&mut r, 8, "a segment range")? as u8;
                        let b = rd(&mut r, 8, "a segment range")? as u8;
                        if b < a {
                            return corrupt(format!("segment range {a}..{b} in segment {seg}"));
                        }
                        codes[k] = [a, b];
                        (lo[k], ext[k]) = segment_range(clip_lo[k], clip_ext[k], [a, b]);
                    }
                }
                let b = component_bits(bits, &codes, per_component);
                let key_bits = b[0] + b[1] + b[2];
                let offset = r.position();
                let keys = key_count(1 << code, m, last);
                let bit = r.position();
                r.skip(keys * key_bits as usize)
                    .ok_or(CodecError::Truncated { what: "keys", bit })?;
                let params: [(f32, f32); 3] =
                    std::array::from_fn(|k| dequantize_params(lo[k], ext[k], b[k]));
                index.push(SegTrack {
                    offset,
                    bits: b,
                    key_bits,
                    shift: code,
                    base: params.map(|p| p.0),
                    step: params.map(|p| p.1),
                });
            }
        }
        if r.remaining() >= 8 {
            return corrupt(format!(
                "{} bytes after the last segment",
                r.remaining() / 8
            ));
        }
        let mut data = stream.to_vec();
        data.extend_from_slice(&[0u8; 8]);
        let rotations: Vec<(usize, usize)> = tracks
            .iter()
            .enumerate()
            .filter(|(_, t)| t.1)
            .map(|(ti, t)| (ti, t.0))
            .collect();
        let translation_tracks = tracks
            .iter()
            .enumerate()
            .filter(|(_, t)| !t.1)
            .map(|(ti, t)| (ti, t.0))
            .collect();
        let rotation_chunks = rotations
            .chunks(LANES)
            .map(|chunk| {
                let mut lanes = [chunk[0]; LANES];
                lanes[..chunk.len()].copy_from_slice(chunk);
                RotationChunk {
                    lanes,
                    used: chunk.len(),
                    layouts: EulerLanes::new(&lanes.map(|(_, j)| layouts[j])),
                }
            })
            .collect();
        Ok(Decoder {
            rotation_chunks,
            translation_tracks,
            space,
            layouts,
            frames,
            frame_time,
            seg_frames,
            segments,
            fixed_t,
            fixed_q,
            tracks,
            index,
            data,
            stream_len: stream.len(),
        })
    }

    /// The space rotations are stored in.
    pub fn space(&self) -> CodecSpace {
        self.space
    }

    /// Frames in the clip.
    pub fn frame_count(&self) -> usize {
        self.frames
    }

    /// Seconds between frames.
    pub fn frame_time_secs(&self) -> f32 {
        self.frame_time
    }

    /// Joints per pose.
    pub fn joint_count(&self) -> usize {
        self.fixed_q.len()
    }

    /// Bytes of the stream.
    pub fn stream_bytes(&self) -> usize {
        self.stream_len
    }

    /// Key `k` of a track's segment, dequantised. A key within one 64-bit word of its first
    /// byte (keys of up to 57 bits always are) is read with one load and split by shifts.
    #[inline(always)]
    fn key(&self, st: &SegTrack, k: usize) -> [f32; 3] {
        let [b0, b1, b2] = st.bits;
        let at = st.offset + k * st.key_bits as usize;
        let word = self
            .data
            .get(at >> 3..(at >> 3) + 8)
            .filter(|_| (at & 7) as u32 + st.key_bits <= 64)
            .map(|b| u64::from_le_bytes([b[0], b[1], b[2], b[3], b[4], b[5], b[6], b[7]]));
        let (q0, q1, q2) = match word {
            Some(w) => {
                let w = w >> (at & 7);
                let mask = |b: u32| (1u64 << b) - 1;
                (
                    (w & mask(b0)) as u32,
                    ((w >> b0) & mask(b1)) as u32,
                    ((w >> (b0 + b1)) & mask(b2)) as u32,
                )
            }
            None => (
                read_bits_at(&self.data, at, b0),
                read_bits_at(&self.data, at + b0 as usize, b1),
                read_bits_at(&self.data, at + (b0 + b1) as usize, b2),
            ),
        };
        [
            st.base[0] + q0 as f32 * st.step[0],
            st.base[1] + q1 as f32 * st.step[1],
            st.base[2] + q2 as f32 * st.step[2],
        ]
    }

    #[inline]
    fn frame_at(&self, frame: usize) -> FrameAt {
        let f = frame.min(self.frames - 1);
        let seg = f / self.seg_frames;
        let a = seg * self.seg_frames;
        FrameAt {
            row: seg * self.tracks.len(),
            i: f - a,
            m: self.seg_frames.min(self.frames - a),
            last: seg + 1 == self.segments,
        }
    }

    /// Track `ti`'s 3 numbers at a frame.
    #[inline(always)]
    fn coords(&self, at: FrameAt, ti: usize) -> [f32; 3] {
        let st = &self.index[at.row + ti];
        let (k, span) = key_span(at.i, st.shift, at.m, at.last);
        match span {
            None => self.key(st, k),
            Some((w, true)) => lerp3(
                self.key(st, k),
                self.key(&self.index[at.row + self.tracks.len() + ti], 0),
                w,
            ),
            Some((w, false)) => lerp3(self.key(st, k), self.key(st, k + 1), w),
        }
    }

    /// Stored frame `frame` (clamped to the last) into `translations` and `rotations` (one per
    /// joint).
    pub fn decode_frame(&self, frame: usize, translations: &mut [Vec3], rotations: &mut [Quat]) {
        translations.copy_from_slice(&self.fixed_t);
        rotations.copy_from_slice(&self.fixed_q);
        let at = self.frame_at(frame);
        for (ti, &(j, rot)) in self.tracks.iter().enumerate() {
            let c = self.coords(at, ti);
            if rot {
                rotations[j] = coords_to_quat(self.space, self.layouts[j], c);
            } else {
                translations[j] = Vec3::from_array(c);
            }
        }
    }

    /// The pose at time `t_secs`, interpolated between the two nearest decoded frames as
    /// [`Clip::sample`] interpolates the raw clip (translations lerped, rotations slerped; on a
    /// frame time or clamped past an end, that frame).
    pub fn sample(&self, t_secs: f32, wrap: Wrap) -> Pose {
        let n = self.joint_count();
        let mut out = Pose {
            translations: vec![Vec3::ZERO; n],
            rotations: vec![Quat::IDENTITY; n],
        };
        self.sample_into(t_secs, wrap, &mut out);
        out
    }

    /// [`Decoder::sample`] into `out`, which must hold one translation and one rotation per
    /// joint. Both frames of each track are read in one pass.
    pub fn sample_into(&self, t_secs: f32, wrap: Wrap, out: &mut Pose) {
        let (a, b, w) = frame_span(t_secs, self.frame_time, self.frames, wrap);
        if w == 0.0 {
            self.decode_frame(a, &mut out.translations, &mut out.rotations);
            return;
        }
        // Fixed translations lerped with themselves, as the raw clip's sampling does.
        for (o, t) in out.translations.iter_mut().zip(&self.fixed_t) {
            *o = interpolate_translation(*t, *t, w);
        }
        out.rotations.copy_from_slice(&self.fixed_q);
        let (at_a, at_b) = (self.frame_at(a), self.frame_at(b));
        for &(ti, j) in &self.translation_tracks {
            let (ca, cb) = (self.coords(at_a, ti), self.coords(at_b, ti));
            out.translations[j] =
                interpolate_translation(Vec3::from_array(ca), Vec3::from_array(cb), w);
        }
        // Rotations LANES tracks at a time: both frames' keys read, converted together (SIMD
        // lanes, the same bits as one at a time), then slerped as the raw clip is.
        for chunk in &self.rotation_chunks {
            let lanes = &chunk.lanes[..chunk.used];
            let mut ca = [[0.0f32; 3]; LANES];
            let mut cb = [[0.0f32; 3]; LANES];
            for (i, &(ti, _)) in lanes.iter().enumerate() {
                ca[i] = self.coords(at_a, ti);
                cb[i] = self.coords(at_b, ti);
            }
            let qa = coords_to_quats(self.space, &chunk.layouts, &ca);
            let qb = coords_to_quats(self.space, &chunk.layouts, &cb);
            for (i, &(_, j)) in lanes.iter().enumerate() {
                out.rotations[j] = interpolate_rotation(qa[i], qb[i], w);
            }
        }
    }

    /// Every frame decoded, as a clip of `skeleton` (the one the stream was made for); its raw
    /// channels are rebuilt from the decoded rotations in each joint's own convention.
    pub fn to_clip(&self, skeleton: &Skeleton) -> Result<Clip, CodecError> {
        let joints = self.joint_count();
        if skeleton.joint_count() != joints {
            return Err(CodecError::SkeletonMismatch {
                stream: joints,
                skeleton: skeleton.joint_count(),
            });
        }
        let mut translations = vec![Vec3::ZERO; self.frames * joints];
        let mut rotations = vec![Quat::IDENTITY; self.frames * joints];
        for f in 0..self.frames {
            let r = f * joints..(f + 1) * joints;
            self.decode_frame(f, &mut translations[r.clone()], &mut rotations[r]);
        }
        let shape = |e: crate::mocap::ClipError| CodecError::Corrupt(e.to_string());
        let channels = vec![0.0; self.frames * skeleton.channel_count()];
        let template = Clip::from_parts(
            skeleton,
            self.frame_time,
            translations.clone(),
            rotations.clone(),
            channels,
        )
        .map_err(shape)?;
        let per_joint: Vec<Vec<DQuat>> = (0..joints)
            .map(|j| {
                (0..self.frames)
                    .map(|f| rotations[f * joints + j].as_dquat())
                    .collect()
            })
            .collect();
        let rebuilt = clip_with_rotations(skeleton, &template, &per_joint);
        Clip::from_parts(
            skeleton,
            self.frame_time,
            translations,
            rotations,
            rebuilt.all_channels().to_vec(),
        )
        .map_err(shape)
    }
}
