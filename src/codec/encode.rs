//! The encoder: track classification, clip ranges, then segment by segment (last to first, so a
//! segment's final frames can interpolate toward the next segment's decoded first key) a set of
//! candidate encodings per track, a shared error scale that picks one per track, and a greedy
//! pass that lowers each track's cost while the error measured through the hierarchy stays in
//! budget.

use super::bits::BitWriter;
use super::settings::{CodecError, CodecSpace, Settings};
use super::space::{
    EulerLanes, EulerLayout, LANES, coords_to_quat, coords_to_quats, rotation_coords,
};
use super::stream::{
    MAX_BITS, MAX_STRIDE_CODE, SEGMENT_HEADER_BITS, SEGMENT_RANGE_BITS, TrackKind, component_bits,
    dequantize, key_count, key_positions, key_span, lerp3, quantize, segment_range,
    segment_range_codes,
};
use crate::anim::fk::{NO_PARENT, Transform, fk_vec_quat};
use crate::mocap::{Clip, Skeleton};
use crate::rotation::EulerConvention;
use glam::{Mat3, Quat, Vec3, Vec3A};
use rayon::prelude::*;

/// A clip encoded: the stream, and where its bytes went.
#[derive(Clone, Debug, PartialEq)]
pub struct Encoded {
    /// The compressed stream: everything needed to decode the motion given its skeleton.
    pub bytes: Vec<u8>,
    /// Where the bytes went.
    pub breakdown: Breakdown,
    /// The largest error the encoder measured on its own decoded candidates (cm), beside the
    /// error measured from the decoded clip by another FK; above the budget where no candidate
    /// reaches it (a quaternion with w dropped near a half turn).
    pub encoder_max_cm: f64,
}

/// Where an encoded clip's bytes went, and what its tracks became.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, serde::Serialize)]
pub struct Breakdown {
    /// Bits before the first segment: clip header, track kinds, constants, clip ranges.
    pub header_bits: usize,
    /// Bits of the per-segment track headers (bit rate and stride).
    pub segment_header_bits: usize,
    /// Bits of the per-segment ranges.
    pub segment_range_bits: usize,
    /// Bits of the keys.
    pub key_bits: usize,
    /// Segments.
    pub segments: usize,
    /// Rotation tracks that are animated, constant, default.
    pub rotations: [usize; 3],
    /// Translation tracks that are animated, constant, default.
    pub translations: [usize; 3],
    /// Keys stored over all animated tracks and segments.
    pub keys: usize,
    /// Frames × animated tracks: the keys there would be without key reduction.
    pub samples: usize,
}

/// Smallest and largest scale of the per-track error targets the search tries: a track's
/// target is `alpha × budget / leverage`.
const ALPHA_MIN: f32 = 1.0 / 256.0;
const ALPHA_MAX: f32 = 8.0;
/// Halvings of the scale between `ALPHA_MIN` and `ALPHA_MAX` (log scale).
const ALPHA_STEPS: usize = 10;
/// The encoder aims this fraction of the budget, so that the f32 FK of another measurer (which
/// rounds differently) still finds the clip within it.
const BUDGET_MARGIN: f64 = 0.995;
/// Constant and default tracks may use this fraction of the budget each.
const CONSTANT_SHARE: f32 = 0.02;

struct Track {
    joint: usize,
    rot: bool,
    coords: Vec<[f32; 3]>,
    raw: Vec<[f32; 4]>,
    lo: [f32; 3],
    ext: [f32; 3],
}

#[derive(Clone)]
struct Candidate {
    code: u8,
    bits: u8,
    ranges: [[u8; 2]; 3],
    keys: Vec<[u32; 3]>,
    cost: u32,
    err: f32,
    vals: Vec<[f32; 4]>,
    key0: [f32; 3],
}

struct Choice {
    code: u8,
    bits: u8,
    ranges: [[u8; 2]; 3],
    keys: Vec<[u32; 3]>,
}

/// Encodes `clip` (of `skeleton`) under `settings`.
pub fn encode(
    skeleton: &Skeleton,
    clip: &Clip,
    settings: &Settings,
) -> Result<Encoded, CodecError> {
    check_settings(settings)?;
    let joints = skeleton.joint_count();
    if clip.joint_count() != joints {
        return Err(CodecError::SkeletonMismatch {
            stream: clip.joint_count(),
            skeleton: joints,
        });
    }
    if joints > u16::MAX as usize {
        return Err(CodecError::BadSetting(format!(
            "{joints} joints: at most 65535"
        )));
    }
    let frames = clip.frame_count();
    if frames > u32::MAX as usize {
        return Err(CodecError::BadSetting(format!("{frames} frames: too many")));
    }
    let space = settings.space;
    let parts = settings.parts;
    let convs = skeleton.joint_conventions();
    let parents = skeleton.parent_indices();
    let eps = (settings.precision_cm / settings.cm_per_unit * BUDGET_MARGIN) as f32;
    let shell = (settings.shell_cm / settings.cm_per_unit) as f32;

    for f in 0..frames {
        let pose = clip.frame(f);
        for j in 0..joints {
            if !(pose.translations[j].is_finite() && pose.rotations[j].is_finite()) {
                return Err(CodecError::NotFinite { joint: j, frame: f });
            }
        }
    }

    // FK of the raw clip, once.
    let mut raw_world = vec![Transform::IDENTITY; frames * joints];
    let mut locals = Vec::with_capacity(joints);
    for f in 0..frames {
        let pose = clip.frame(f);
        locals.clear();
        locals.extend(
            (0..joints)
                .map(|j| Transform::new(pose.translations[j], pose.rotations[j].normalize())),
        );
        fk_vec_quat(
            &parents,
            &locals,
            &mut raw_world[f * joints..(f + 1) * joints],
        );
    }
    let subtree = subtrees(&parents);
    let leverage_clip = leverage(&raw_world, &subtree, joints, 0..frames, shell);

    // Track kinds and the values of fixed tracks.
    let mut rot_kind = vec![TrackKind::Animated; joints];
    let mut trans_kind = vec![TrackKind::Animated; joints];
    let mut fixed = Vec::with_capacity(joints);
    let mut constants: Vec<[f32; 3]> = Vec::new();
    let mut tracks: Vec<Track> = Vec::new();
    let mut breakdown = Breakdown::default();
    for j in 0..joints {
        let rotations: Vec<Quat> = (0..frames)
            .map(|f| clip.frame(f).rotations[j].normalize())
            .collect();
        let translations: Vec<Vec3> = (0..frames).map(|f| clip.frame(f).translations[j]).collect();
        let tol_rot = CONSTANT_SHARE * eps / leverage_clip[j];
        let tol_trans = CONSTANT_SHARE * eps;
        let offset = skeleton.joints[j].offset;
        let mut local = Transform::new(offset, Quat::IDENTITY);

        let max_angle = |r: Quat| {
            rotations
                .iter()
                .map(|&q| angle_gap(q, r))
                .fold(0.0, f32::max)
        };
        rot_kind[j] = if parts.constant_tracks && max_angle(Quat::IDENTITY) <= tol_rot {
            TrackKind::Default
        } else if parts.constant_tracks && max_angle(rotations[0]) <= tol_rot {
            TrackKind::Constant
        } else {
            TrackKind::Animated
        };
        let max_dist = |r: Vec3| {
            translations
                .iter()
                .map(|&t| t.distance(r))
                .fold(0.0, f32::max)
        };
        trans_kind[j] = if translations.iter().all(|&t| t == offset)
            || (parts.constant_tracks && max_dist(offset) <= tol_trans)
        {
            TrackKind::Default
        } else if parts.constant_tracks && max_dist(translations[0]) <= tol_trans {
            TrackKind::Constant
        } else {
            TrackKind::Animated
        };
        match rot_kind[j] {
            TrackKind::Default => {}
            TrackKind::Constant => {
                let c = rotation_coords(space, convs[j], &rotations[..1])[0];
                local.rotation = coords_to_quat(space, EulerLayout::new(convs[j]), c);
                constants.push(c);
            }
            TrackKind::Animated => {
                let coords = rotation_coords(space, convs[j], &rotations);
                let raw = rotations.iter().map(|q| q.to_array()).collect();
                tracks.push(Track::new(j, true, coords, raw)?);
            }
        }
        match trans_kind[j] {
            TrackKind::Default => {}
            TrackKind::Constant => {
                local.translation = translations[0].into();
                constants.push(translations[0].to_array());
            }
            TrackKind::Animated => {
                let coords: Vec<[f32; 3]> = translations.iter().map(|t| t.to_array()).collect();
                let raw = translations.iter().map(|t| [t.x, t.y, t.z, 0.0]).collect();
                tracks.push(Track::new(j, false, coords, raw)?);
            }
        }
        fixed.push(local);
        let count = |k: TrackKind, n: &mut [usize; 3]| match k {
            TrackKind::Animated => n[0] += 1,
            TrackKind::Constant => n[1] += 1,
            TrackKind::Default => n[2] += 1,
        };
        count(rot_kind[j], &mut breakdown.rotations);
        count(trans_kind[j], &mut breakdown.translations);
    }

    // Segments, last to first.
    let seg_frames = parts.segment_frames;
    let segments = frames.div_ceil(seg_frames);
    let mut choices: Vec<Vec<Choice>> = Vec::with_capacity(segments);
    let mut next_key0: Vec<[f32; 3]> = vec![[0.0; 3]; tracks.len()];
    let mut encoder_max = 0.0f32;
    let ctx = Context {
        space,
        convs: &convs,
        settings,
    };
    for seg in (0..segments).rev() {
        let a = seg * seg_frames;
        let m = seg_frames.min(frames - a);
        let last = seg + 1 == segments;
        let lev = leverage(&raw_world, &subtree, joints, a..a + m, shell);
        let base: Vec<f32> = tracks
            .iter()
            .map(|t| if t.rot { eps / lev[t.joint] } else { eps })
            .collect();
        // Tracks are independent here; rayon keeps the order, so the bytes do not depend on
        // the thread count.
        let cands: Vec<Vec<Candidate>> = tracks
            .par_iter()
            .zip(&base)
            .zip(&next_key0)
            .map(|((t, &b), &n0)| ctx.candidates(t, a, m, last, n0, b))
            .collect();
        let mut ev = SegEval::new(&parents, &subtree, &raw_world, a, m, shell, &fixed);
        let select = |alpha: f32| -> Vec<usize> {
            cands
                .iter()
                .zip(&base)
                .map(|(c, &b)| {
                    c.iter()
                        .position(|x| x.err <= alpha * b)
                        .unwrap_or(c.len() - 1)
                })
                .collect()
        };
        let apply = |ev: &mut SegEval, sel: &[usize]| -> f32 {
            for (ti, &ci) in sel.iter().enumerate() {
                ev.set_local(tracks[ti].joint, tracks[ti].rot, &cands[ti][ci].vals);
            }
            ev.full()
        };
        let mut sel = select(ALPHA_MAX);
        if apply(&mut ev, &sel) > eps {
            let (mut lo, mut hi) = (ALPHA_MIN, ALPHA_MAX);
            sel = select(lo);
            for _ in 0..ALPHA_STEPS {
                let mid = (lo * hi).sqrt();
                let s = select(mid);
                if apply(&mut ev, &s) <= eps {
                    lo = mid;
                    sel = s;
                } else {
                    hi = mid;
                }
            }
            apply(&mut ev, &sel);
        }
        if parts.refine {
            let mut order: Vec<usize> = (0..tracks.len()).collect();
            order.sort_by_key(|&ti| std::cmp::Reverse(cands[ti][sel[ti]].cost));
            for ti in order {
                let (j, rot) = (tracks[ti].joint, tracks[ti].rot);
                while sel[ti] > 0 {
                    let c = &cands[ti][sel[ti] - 1];
                    if ev.try_local(j, rot, &c.vals) <= eps {
                        ev.commit(j, rot, &c.vals);
                        sel[ti] -= 1;
                    } else {
                        break;
                    }
                }
            }
        }
        encoder_max = encoder_max.max(ev.max_err());
        let mut seg_choices = Vec::with_capacity(tracks.len());
        for (ti, &ci) in sel.iter().enumerate() {
            let c = &cands[ti][ci];
            next_key0[ti] = c.key0;
            seg_choices.push(Choice {
                code: c.code,
                bits: c.bits,
                ranges: c.ranges,
                keys: c.keys.clone(),
            });
        }
        choices.push(seg_choices);
    }
    choices.reverse();

    // The stream.
    let mut w = BitWriter::new();
    w.write(space.code(), 8);
    w.write(
        u32::from(parts.segment_ranges)
            | u32::from(parts.segment_ranges && parts.component_bits) << 1,
        8,
    );
    w.write(seg_frames as u32, 8);
    w.write(frames as u32, 32);
    w.write_f32(clip.frame_time_secs());
    w.write(joints as u32, 16);
    for j in 0..joints {
        w.write(rot_kind[j] as u32, 2);
        w.write(trans_kind[j] as u32, 2);
    }
    for c in &constants {
        for &v in c {
            w.write_f32(v);
        }
    }
    for t in &tracks {
        for k in 0..3 {
            w.write_f32(t.lo[k]);
            w.write_f32(t.ext[k]);
        }
    }
    breakdown.header_bits = w.bit_len();
    breakdown.segments = segments;
    for seg in &choices {
        for c in seg {
            let before = w.bit_len();
            w.write(u32::from(c.bits), 5);
            w.write(u32::from(c.code), 3);
            breakdown.segment_header_bits += w.bit_len() - before;
            if parts.segment_ranges {
                for r in &c.ranges {
                    w.write(u32::from(r[0]), 8);
                    w.write(u32::from(r[1]), 8);
                }
                breakdown.segment_range_bits += SEGMENT_RANGE_BITS as usize;
            }
            let b = component_bits(
                u32::from(c.bits),
                &c.ranges,
                parts.segment_ranges && parts.component_bits,
            );
            for k in &c.keys {
                for (&q, &bk) in k.iter().zip(&b) {
                    w.write(q, bk);
                }
            }
            breakdown.key_bits += c.keys.len() * (b[0] + b[1] + b[2]) as usize;
            breakdown.keys += c.keys.len();
        }
    }
    breakdown.samples = frames * tracks.len();
    Ok(Encoded {
        bytes: w.finish(),
        breakdown,
        encoder_max_cm: f64::from(encoder_max) * settings.cm_per_unit,
    })
}

fn check_settings(s: &Settings) -> Result<(), CodecError> {
    let bad = |what: String| Err(CodecError::BadSetting(what));
    if !(s.precision_cm.is_finite() && s.precision_cm > 0.0) {
        return bad(format!(
            "precision {} cm: expected a positive number",
            s.precision_cm
        ));
    }
    if !(s.shell_cm.is_finite() && s.shell_cm >= 0.0) {
        return bad(format!("shell {} cm: expected a number >= 0", s.shell_cm));
    }
    if !(s.cm_per_unit.is_finite() && s.cm_per_unit > 0.0) {
        return bad(format!(
            "{} cm per unit: expected a positive number",
            s.cm_per_unit
        ));
    }
    if !(1..=255).contains(&s.parts.segment_frames) {
        return bad(format!(
            "{} frames per segment: expected 1 to 255",
            s.parts.segment_frames
        ));
    }
    Ok(())
}

impl Track {
    fn new(
        joint: usize,
        rot: bool,
        coords: Vec<[f32; 3]>,
        raw: Vec<[f32; 4]>,
    ) -> Result<Track, CodecError> {
        let mut lo = [f32::INFINITY; 3];
        let mut hi = [f32::NEG_INFINITY; 3];
        for (f, c) in coords.iter().enumerate() {
            for k in 0..3 {
                if !c[k].is_finite() {
                    return Err(CodecError::NotFinite { joint, frame: f });
                }
                lo[k] = lo[k].min(c[k]);
                hi[k] = hi[k].max(c[k]);
            }
        }
        let ext = [hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]];
        Ok(Track {
            joint,
            rot,
            coords,
            raw,
            lo,
            ext,
        })
    }
}

/// Angle (radians, small-angle form 2·|Δq|) between two unit quaternions, either sign.
#[inline]
fn angle_gap(a: Quat, b: Quat) -> f32 {
    let b = if a.dot(b) < 0.0 { -b } else { b };
    2.0 * (a - b).length()
}

/// Each joint's descendants (itself first), parents-first.
fn subtrees(parents: &[u32]) -> Vec<Vec<usize>> {
    let n = parents.len();
    let mut out: Vec<Vec<usize>> = (0..n).map(|j| vec![j]).collect();
    for (j, sub) in out.iter_mut().enumerate() {
        let mut inside = vec![false; n];
        inside[j] = true;
        for d in j + 1..n {
            let p = parents[d];
            if p != NO_PARENT && inside[p as usize] {
                inside[d] = true;
                sub.push(d);
            }
        }
    }
    out
}

/// Per joint, the farthest a rotation error at the joint can move a virtual vertex per radian:
/// the largest distance from the joint to a descendant joint, plus the shell, over `frames`.
fn leverage(
    world: &[Transform],
    subtree: &[Vec<usize>],
    joints: usize,
    frames: std::ops::Range<usize>,
    shell: f32,
) -> Vec<f32> {
    let mut out = vec![0.0f32; joints];
    for f in frames {
        let w = &world[f * joints..(f + 1) * joints];
        for (j, sub) in subtree.iter().enumerate() {
            let p = w[j].translation;
            let far = sub
                .iter()
                .map(|&d| (w[d].translation - p).length())
                .fold(0.0, f32::max);
            out[j] = out[j].max(far);
        }
    }
    out.iter()
        .map(|&r| (r + shell).max(f32::MIN_POSITIVE))
        .collect()
}

struct Context<'a> {
    space: CodecSpace,
    convs: &'a [EulerConvention],
    settings: &'a Settings,
}

impl Context<'_> {
    /// Decoded locals of a segment from its decoded keys, and their largest error.
    fn decode_keys(
        &self,
        t: &Track,
        keys: &[[f32; 3]],
        (a, m, last, s): (usize, usize, bool, usize),
        next0: [f32; 3],
        vals: &mut Vec<[f32; 4]>,
    ) -> f32 {
        vals.clear();
        let mut err = 0.0f32;
        let coords = |i: usize| {
            let (k, span) = key_span(i, s.trailing_zeros(), m, last);
            match span {
                None => keys[k],
                Some((w, true)) => lerp3(keys[k], next0, w),
                Some((w, false)) => lerp3(keys[k], keys[k + 1], w),
            }
        };
        // Rotations LANES frames at a time, as the decoder converts them (the same bits).
        let lanes = EulerLanes::new(&[EulerLayout::new(self.convs[t.joint]); LANES]);
        for chunk in (0..m).step_by(LANES) {
            let n = LANES.min(m - chunk);
            let c: [[f32; 3]; LANES] = std::array::from_fn(|i| coords(chunk + i.min(n - 1)));
            if t.rot {
                let q = coords_to_quats(self.space, &lanes, &c);
                vals.extend(q[..n].iter().map(|q| q.to_array()));
            } else {
                vals.extend(c[..n].iter().map(|c| [c[0], c[1], c[2], 0.0]));
            }
        }
        for (i, &v) in vals.iter().enumerate() {
            let r = t.raw[a + i];
            let e = if t.rot {
                angle_gap(Quat::from_array(v), Quat::from_array(r))
            } else {
                Vec3::new(v[0] - r[0], v[1] - r[1], v[2] - r[2]).length()
            };
            err = err.max(e);
        }
        err
    }

    /// Candidate encodings of one track in one segment, the Pareto front of (cost, error),
    /// cheapest first.
    fn candidates(
        &self,
        t: &Track,
        a: usize,
        m: usize,
        last: bool,
        next0: [f32; 3],
        base: f32,
    ) -> Vec<Candidate> {
        let parts = self.settings.parts;
        let max_code = if parts.key_reduction {
            MAX_STRIDE_CODE
        } else {
            0
        };
        let mut all: Vec<Candidate> = Vec::new();
        let mut previous: Vec<usize> = Vec::new();
        let mut vals = Vec::with_capacity(m);
        for code in 0..=max_code {
            let s = 1usize << code;
            let pos = key_positions(s, m, last);
            if code > 0 && pos == previous {
                continue;
            }
            previous.clone_from(&pos);
            let shape = (a, m, last, s);
            let exact: Vec<[f32; 3]> = pos.iter().map(|&p| t.coords[a + p]).collect();
            let floor = self.decode_keys(t, &exact, shape, next0, &mut vals);
            if code > 0 && floor > base * ALPHA_MAX {
                continue;
            }
            let mut ranges = [[0u8; 2]; 3];
            let mut lo = t.lo;
            let mut ext = t.ext;
            if parts.segment_ranges {
                for k in 0..3 {
                    let kmin = exact.iter().map(|c| c[k]).fold(f32::INFINITY, f32::min);
                    let kmax = exact.iter().map(|c| c[k]).fold(f32::NEG_INFINITY, f32::max);
                    ranges[k] = segment_range_codes(t.lo[k], t.ext[k], kmin, kmax);
                    (lo[k], ext[k]) = segment_range(t.lo[k], t.ext[k], ranges[k]);
                }
            }
            let fixed_bits = SEGMENT_HEADER_BITS
                + if parts.segment_ranges {
                    SEGMENT_RANGE_BITS
                } else {
                    0
                };
            debug_assert_eq!(pos.len(), key_count(s, m, last));
            let per_component = parts.segment_ranges && parts.component_bits;
            // Rates whose quantisation step alone (about ext / 2^bits, an angle of up to a few
            // times that) is over the loosest target no scale can take; start 3 bits below.
            let widest = ext.iter().copied().fold(0.0f32, f32::max);
            let start = if widest > 0.0 {
                ((widest / (base * ALPHA_MAX)).log2().ceil() as i64 - 3)
                    .clamp(0, i64::from(MAX_BITS)) as u32
            } else {
                0
            };
            for bits in start..=MAX_BITS {
                let b = component_bits(bits, &ranges, per_component);
                let q: Vec<[u32; 3]> = exact
                    .iter()
                    .map(|c| std::array::from_fn(|k| quantize(c[k], lo[k], ext[k], b[k])))
                    .collect();
                let keys: Vec<[f32; 3]> = q
                    .iter()
                    .map(|v| std::array::from_fn(|k| dequantize(v[k], lo[k], ext[k], b[k])))
                    .collect();
                let err = self.decode_keys(t, &keys, shape, next0, &mut vals);
                all.push(Candidate {
                    code: code as u8,
                    bits: bits as u8,
                    ranges,
                    cost: fixed_bits + pos.len() as u32 * (b[0] + b[1] + b[2]),
                    err,
                    vals: vals.clone(),
                    key0: keys[0],
                    keys: q,
                });
                if err <= base * ALPHA_MIN || (bits >= 4 && err <= floor * 1.05) {
                    break;
                }
            }
        }
        all.sort_by(|x, y| x.cost.cmp(&y.cost).then(x.err.total_cmp(&y.err)));
        let mut front: Vec<Candidate> = Vec::new();
        for c in all {
            if front.last().is_none_or(|b| c.err < b.err) {
                front.push(c);
            }
        }
        front
    }
}

/// The error of one segment's decoded locals, measured through the hierarchy: FK of the
/// candidate against FK of the raw clip, three virtual vertices per joint.
struct SegEval<'a> {
    joints: usize,
    m: usize,
    parents: &'a [u32],
    subtree: &'a [Vec<usize>],
    raw_t: Vec<Vec3>,
    raw_ax: Vec<[Vec3; 3]>,
    shell: f32,
    locals: Vec<Transform>,
    world: Vec<Transform>,
    err: Vec<f32>,
    scratch_world: Vec<Transform>,
    scratch_err: Vec<f32>,
}

impl<'a> SegEval<'a> {
    fn new(
        parents: &'a [u32],
        subtree: &'a [Vec<usize>],
        raw_world: &[Transform],
        a: usize,
        m: usize,
        shell: f32,
        fixed: &[Transform],
    ) -> SegEval<'a> {
        let joints = parents.len();
        let raw = &raw_world[a * joints..(a + m) * joints];
        let raw_t = raw.iter().map(|w| Vec3::from(w.translation)).collect();
        let raw_ax = raw
            .iter()
            .map(|w| {
                let r = Mat3::from_quat(w.rotation);
                [r.x_axis * shell, r.y_axis * shell, r.z_axis * shell]
            })
            .collect();
        let locals: Vec<Transform> = (0..m).flat_map(|_| fixed.iter().copied()).collect();
        SegEval {
            joints,
            m,
            parents,
            subtree,
            raw_t,
            raw_ax,
            shell,
            world: locals.clone(),
            scratch_world: locals.clone(),
            locals,
            err: vec![0.0; joints],
            scratch_err: vec![0.0; joints],
        }
    }

    #[inline]
    fn vertex_err(&self, w: &Transform, i: usize) -> f32 {
        let r = Mat3::from_quat(w.rotation);
        let dt = Vec3::from(w.translation) - self.raw_t[i];
        let ax = &self.raw_ax[i];
        let e = |col: Vec3, raw: Vec3| (dt + col * self.shell - raw).length_squared();
        e(r.x_axis, ax[0])
            .max(e(r.y_axis, ax[1]))
            .max(e(r.z_axis, ax[2]))
            .sqrt()
    }

    fn set_local(&mut self, joint: usize, rot: bool, vals: &[[f32; 4]]) {
        for (f, v) in vals.iter().enumerate() {
            let l = &mut self.locals[f * self.joints + joint];
            if rot {
                l.rotation = Quat::from_array(*v);
            } else {
                l.translation = Vec3A::new(v[0], v[1], v[2]);
            }
        }
    }

    /// FK and errors of every frame and joint; the largest error.
    fn full(&mut self) -> f32 {
        let n = self.joints;
        self.err.fill(0.0);
        for f in 0..self.m {
            let r = f * n..(f + 1) * n;
            fk_vec_quat(self.parents, &self.locals[r.clone()], &mut self.world[r]);
            for j in 0..n {
                let e = self.vertex_err(&self.world[f * n + j], f * n + j);
                self.err[j] = self.err[j].max(e);
            }
        }
        self.err.iter().copied().fold(0.0, f32::max)
    }

    /// The largest error if joint `joint`'s rotation (or translation) took `vals`; only its
    /// subtree is posed again. [`SegEval::commit`] keeps the result.
    fn try_local(&mut self, joint: usize, rot: bool, vals: &[[f32; 4]]) -> f32 {
        let n = self.joints;
        self.scratch_world.copy_from_slice(&self.world);
        self.scratch_err.copy_from_slice(&self.err);
        let sub = &self.subtree[joint];
        for &d in sub {
            self.scratch_err[d] = 0.0;
        }
        for (f, &v) in vals.iter().enumerate().take(self.m) {
            for &d in sub {
                let i = f * n + d;
                let mut local = self.locals[i];
                if d == joint {
                    if rot {
                        local.rotation = Quat::from_array(v);
                    } else {
                        local.translation = Vec3A::new(v[0], v[1], v[2]);
                    }
                }
                let p = self.parents[d];
                let w = if p == NO_PARENT {
                    local
                } else {
                    self.scratch_world[f * n + p as usize].mul_transform(local)
                };
                self.scratch_world[i] = w;
                let e = self.vertex_err(&w, i);
                self.scratch_err[d] = self.scratch_err[d].max(e);
            }
        }
        self.scratch_err.iter().copied().fold(0.0, f32::max)
    }

    /// The largest error of the current locals.
    fn max_err(&self) -> f32 {
        self.err.iter().copied().fold(0.0, f32::max)
    }

    /// Keeps what the last [`SegEval::try_local`] computed.
    fn commit(&mut self, joint: usize, rot: bool, vals: &[[f32; 4]]) {
        self.set_local(joint, rot, vals);
        std::mem::swap(&mut self.world, &mut self.scratch_world);
        std::mem::swap(&mut self.err, &mut self.scratch_err);
    }
}
