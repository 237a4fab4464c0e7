//! What the encoder and the decoder must agree on bit for bit: the stream's constants, the
//! quantisers, segment ranges, where a segment's keys sit and how frames between keys are
//! interpolated. Both sides call these same functions, so the error the encoder measures while
//! it chooses bit rates is the error of the decoder's output.

/// Bits of a track's header in each segment: 5 for the bit rate, 3 for the key stride.
pub const SEGMENT_HEADER_BITS: u32 = 8;
/// Bits of a track's range in each segment: a minimum and a maximum of 8 bits per component,
/// as fractions of the clip's range (ACL's segment range reduction).
pub const SEGMENT_RANGE_BITS: u32 = 48;
/// Levels of a segment range bound.
pub const RANGE_LEVELS: f32 = 255.0;
/// Highest bit rate per component; 24 bits of a range are as fine as f32 itself.
pub const MAX_BITS: u32 = 24;
/// Highest key stride code: strides 1, 2, 4, 8 and 16 frames.
pub const MAX_STRIDE_CODE: u32 = 4;

/// How a track is stored for the whole clip (2 bits in the stream).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum TrackKind {
    /// Not stored: the identity rotation, or the skeleton's offset for a translation.
    Default = 0,
    /// One value for every frame (3 f32).
    Constant = 1,
    /// Keys in every segment.
    Animated = 2,
}

impl TrackKind {
    /// The kind of a 2-bit code, `None` for the unused code 3.
    pub fn from_code(code: u32) -> Option<TrackKind> {
        match code {
            0 => Some(TrackKind::Default),
            1 => Some(TrackKind::Constant),
            2 => Some(TrackKind::Animated),
            _ => None,
        }
    }
}

/// The integer of `v` at `bits` bits in [lo, lo + ext] (round to nearest, clamped).
#[inline]
pub fn quantize(v: f32, lo: f32, ext: f32, bits: u32) -> u32 {
    if bits == 0 || ext <= 0.0 {
        return 0;
    }
    let max = ((1u64 << bits) - 1) as f32;
    ((v - lo) / ext * max).round().clamp(0.0, max) as u32
}

/// The (base, step) of [`dequantize`]: value = base + q · step. The decoder keeps them per
/// segment and component, so a key costs a multiply and an add per component.
#[inline]
pub fn dequantize_params(lo: f32, ext: f32, bits: u32) -> (f32, f32) {
    if bits == 0 {
        (lo + ext * 0.5, 0.0)
    } else {
        (lo, ext / ((1u64 << bits) - 1) as f32)
    }
}

/// The value integer `q` of `bits` bits stands for in [lo, lo + ext]; 0 bits give the middle.
#[inline]
pub fn dequantize(q: u32, lo: f32, ext: f32, bits: u32) -> f32 {
    let (base, step) = dequantize_params(lo, ext, bits);
    base + q as f32 * step
}

/// The 8-bit bounds of a segment range holding [kmin, kmax] inside a clip range: the lower
/// rounded down, the upper up.
#[inline]
pub fn segment_range_codes(clip_lo: f32, clip_ext: f32, kmin: f32, kmax: f32) -> [u8; 2] {
    if clip_ext <= 0.0 {
        return [0, 0];
    }
    let lo = ((kmin - clip_lo) / clip_ext * RANGE_LEVELS)
        .floor()
        .clamp(0.0, RANGE_LEVELS);
    let hi = ((kmax - clip_lo) / clip_ext * RANGE_LEVELS)
        .ceil()
        .clamp(lo, RANGE_LEVELS);
    [lo as u8, hi as u8]
}

/// The (minimum, extent) a segment range's two codes stand for.
#[inline]
pub fn segment_range(clip_lo: f32, clip_ext: f32, codes: [u8; 2]) -> (f32, f32) {
    let lo = clip_lo + clip_ext * (f32::from(codes[0]) / RANGE_LEVELS);
    let ext = clip_ext * (f32::from(codes[1].saturating_sub(codes[0])) / RANGE_LEVELS);
    (lo, ext)
}

/// Frames (within a segment of `m` frames) that hold a key at stride `s`: every `s`-th from 0,
/// and, in the clip's last segment, its last frame. Frames after a non-last segment's last key
/// interpolate toward the next segment's first key.
pub fn key_positions(s: usize, m: usize, last: bool) -> Vec<usize> {
    let mut v: Vec<usize> = (0..m).step_by(s.max(1)).collect();
    if last && m > 0 && v.last() != Some(&(m - 1)) {
        v.push(m - 1);
    }
    v
}

/// Number of keys [`key_positions`] gives, without building the list.
#[inline]
pub fn key_count(s: usize, m: usize, last: bool) -> usize {
    if m == 0 {
        return 0;
    }
    let n = (m - 1) / s + 1;
    if last && !(m - 1).is_multiple_of(s) {
        n + 1
    } else {
        n
    }
}

/// Where frame `i` of a segment reads from at stride 2^`shift`: key `k` alone (`None`), or between key `k` and the
/// next key (`Some((w, next_in_next_segment))`, w the weight of the next key).
#[inline]
pub fn key_span(i: usize, shift: u32, m: usize, last: bool) -> (usize, Option<(f32, bool)>) {
    let s = 1usize << shift;
    let k = i >> shift;
    let p0 = k << shift;
    if p0 == i {
        return (k, None);
    }
    let (p1, next_segment) = if last {
        ((p0 + s).min(m - 1), false)
    } else if p0 + s >= m {
        (m, true)
    } else {
        (p0 + s, false)
    };
    let w = (i - p0) as f32 / (p1 - p0) as f32;
    (k, Some((w, next_segment)))
}

/// Bits of each component at precision level `level` (the bits of the widest component): a
/// component whose segment range is 2^s times narrower gets s bits fewer, so every component is
/// quantised with about the same step. Derived from the 8-bit range codes alone, so the
/// decoder needs no more than the level. Without per-component bits (or segment ranges) every
/// component gets `level`.
#[inline]
pub fn component_bits(level: u32, ranges: &[[u8; 2]; 3], per_component: bool) -> [u32; 3] {
    if !per_component {
        return [level; 3];
    }
    let width = ranges.map(|r| u32::from(r[1].saturating_sub(r[0])));
    let widest = width.iter().copied().max().unwrap_or(0);
    if widest == 0 {
        return [0; 3];
    }
    let log2 = |w: u32| 31 - w.leading_zeros();
    width.map(|w| {
        if w == 0 {
            0
        } else {
            level.saturating_sub(log2(widest) - log2(w))
        }
    })
}

/// Linear interpolation of 3 numbers, `w` the weight of `b`.
#[inline]
pub fn lerp3(a: [f32; 3], b: [f32; 3], w: f32) -> [f32; 3] {
    [
        a[0] + (b[0] - a[0]) * w,
        a[1] + (b[1] - a[1]) * w,
        a[2] + (b[2] - a[2]) * w,
    ]
}
