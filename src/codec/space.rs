//! The numbers a rotation track stores in each space, and the f32 conversion back to a
//! quaternion that the encoder's search and the decoder share (so the error the encoder
//! measures is the error of what the decoder produces, bit for bit).
//!
//! The conversion has two forms with the same arithmetic: one rotation at a time
//! ([`coords_to_quat`], the encoder's) and [`LANES`] at a time ([`coords_to_quats`], the
//! decoder's pose path), written without branches so that the compiler runs the square roots,
//! sines and cosines of several joints in SIMD lanes. Their sine and cosine is [`sin_cos`], not
//! the platform's libm, so the bits are the same on every platform as well.

use super::settings::CodecSpace;
use crate::anim::curves::{self, Space};
use crate::rotation::EulerConvention;
use glam::{DQuat, Quat, Vec3};

/// A joint's local rotations over a clip as 3 numbers per frame in `space`: rotation vectors
/// unwrapped over time (radians), quaternion x, y, z with the sign chosen so w ≥ 0 (w is
/// dropped, as ACL does), or Euler angles in the joint's convention, unwrapped or as extracted
/// frame by frame (radians).
pub fn rotation_coords(
    space: CodecSpace,
    conv: EulerConvention,
    rotations: &[Quat],
) -> Vec<[f32; 3]> {
    let three = |v: Vec<f64>| -> Vec<[f32; 3]> {
        v.chunks_exact(3)
            .map(|c| [c[0] as f32, c[1] as f32, c[2] as f32])
            .collect()
    };
    let dq = || {
        rotations
            .iter()
            .map(|q| q.as_dquat())
            .collect::<Vec<DQuat>>()
    };
    match space {
        CodecSpace::Expmap => three(curves::encode(Space::Expmap, conv, &dq())),
        CodecSpace::Euler => three(curves::encode(Space::EulerUnwrapped, conv, &dq())),
        CodecSpace::EulerRaw => three(curves::encode(Space::Euler, conv, &dq())),
        CodecSpace::Quat => rotations
            .iter()
            .map(|q| {
                let q = q.normalize();
                let q = if q.w < 0.0 { -q } else { q };
                [q.x, q.y, q.z]
            })
            .collect(),
    }
}

/// The rotation that 3 stored numbers of `space` stand for, in f32.
#[inline]
pub fn coords_to_quat(space: CodecSpace, layout: EulerLayout, c: [f32; 3]) -> Quat {
    match space {
        CodecSpace::Expmap => expmap_to_quat(Vec3::from_array(c)),
        CodecSpace::Quat => {
            // w = sqrt(1 − |xyz|²) in f64: near w = 0 (a half turn) the f32 cancellation in
            // 1 − |xyz|² alone would cost more than the 0.01 cm budget on a root joint.
            let [x, y, z] = c.map(f64::from);
            let d = x * x + y * y + z * z;
            if d >= 1.0 {
                let n = d.sqrt();
                Quat::from_xyzw((x / n) as f32, (y / n) as f32, (z / n) as f32, 0.0)
            } else {
                Quat::from_xyzw(c[0], c[1], c[2], (1.0 - d).sqrt() as f32)
            }
        }
        CodecSpace::Euler | CodecSpace::EulerRaw => {
            let [a, b, t] = if layout.intrinsic {
                c
            } else {
                [c[2], c[1], c[0]]
            };
            let s = [0.5 * a, 0.5 * b, 0.5 * t].map(sin_cos);
            layout.place(euler_parts(
                layout.sigma,
                layout.proper,
                s.map(|p| p.0),
                s.map(|p| p.1),
            ))
        }
    }
}

/// exp(v/2) in f32, with the Taylor series near zero where sin(θ/2)/θ loses precision.
#[inline]
fn expmap_to_quat(v: Vec3) -> Quat {
    let t2 = v.length_squared();
    if t2 < 1e-8 {
        let k = 0.5 - t2 / 48.0;
        Quat::from_xyzw(v.x * k, v.y * k, v.z * k, 1.0 - t2 / 8.0)
    } else {
        let t = t2.sqrt();
        let (s, c) = sin_cos(0.5 * t);
        let k = s / t;
        Quat::from_xyzw(v.x * k, v.y * k, v.z * k, c)
    }
}

/// An Euler convention as its closed-form quaternion needs it. The rotation is the product
/// q_a q_b q_t of three axis rotations (in the angles' order for an intrinsic convention, the
/// reverse for an extrinsic one); with P = q_a q_b, each component of P q_t is
/// P's component × cos(θ_t/2) plus another of P's (signed) × sin(θ_t/2), which is what
/// glam's general product computes once its products by zero are dropped: the same bits
/// (but for the sign of a zero), in 16 products instead of 32 and no shuffles.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct EulerLayout {
    /// The angles are a, b, t (t the third rotation's axis) in their own order, not reversed.
    intrinsic: bool,
    /// For the quaternion's x, y and z, which of the a, b and d parts (0, 1, 2) it is; d is
    /// the axis neither a nor b.
    parts: [u32; 3],
    /// +1 where e_a × e_b = e_d, else −1.
    sigma: f32,
    /// t = a (a proper Euler convention, zyz) rather than t = d (Tait–Bryan, zyx).
    proper: bool,
}

impl EulerLayout {
    /// The layout of `conv`.
    pub fn new(conv: EulerConvention) -> EulerLayout {
        let axis = |k: usize| conv.axes[if conv.intrinsic { k } else { 2 - k }].index();
        let (a, b) = (axis(0), axis(1));
        let mut parts = [2; 3];
        parts[a] = 0;
        parts[b] = 1;
        EulerLayout {
            intrinsic: conv.intrinsic,
            parts,
            sigma: if (b + 3 - a) % 3 == 1 { 1.0 } else { -1.0 },
            proper: axis(2) == a,
        }
    }

    /// The quaternion whose a, b, d and w components are `r`.
    #[inline(always)]
    fn place(&self, r: [f32; 4]) -> Quat {
        let [x, y, z] = self.parts.map(|p| r[p as usize]);
        Quat::from_xyzw(x, y, z, r[3])
    }
}

/// The layouts of [`LANES`] tracks, field by field, as [`coords_to_quats`] reads them (a
/// register's worth of lanes per load).
#[derive(Clone, Copy, Debug)]
pub struct EulerLanes {
    intrinsic: [bool; LANES],
    /// For the quaternion's x, y and z, all ones where that lane takes the a, b or d part.
    masks: [[[u32; LANES]; 3]; 3],
    sigma: [f32; LANES],
    proper: [bool; LANES],
}

impl EulerLanes {
    /// The lanes of `layouts`.
    pub fn new(layouts: &[EulerLayout; LANES]) -> EulerLanes {
        EulerLanes {
            intrinsic: layouts.map(|l| l.intrinsic),
            masks: std::array::from_fn(|k| {
                std::array::from_fn(|p| {
                    layouts.map(|l| if l.parts[k] == p as u32 { !0 } else { 0 })
                })
            }),
            sigma: layouts.map(|l| l.sigma),
            proper: layouts.map(|l| l.proper),
        }
    }
}

/// The a, b, d and w components of q_a q_b q_t (see [`EulerLayout`]) from the sines and
/// cosines of the half angles of a, b and t, grouped as glam's product rounds them.
#[inline(always)]
fn euler_parts(sigma: f32, proper: bool, s: [f32; 3], c: [f32; 3]) -> [f32; 4] {
    // P = q_a q_b: (sin a cos b) e_a + (cos a sin b) e_b + σ (sin a sin b) e_d + cos a cos b.
    let pa = s[0] * c[1];
    let pb = c[0] * s[1];
    let pd = sigma * (s[0] * s[1]);
    let pw = c[0] * c[1];
    // P q_t: each component is P's × cos t plus the partner below × sin t.
    let ya = if proper { pw } else { sigma * pb };
    let yb = if proper { sigma * pd } else { -(sigma * pa) };
    let yd = if proper { -(sigma * pb) } else { pw };
    let yw = if proper { -pa } else { -pd };
    [
        pa * c[2] + ya * s[2],
        pb * c[2] + yb * s[2],
        pd * c[2] + yd * s[2],
        pw * c[2] + yw * s[2],
    ]
}

/// Rotations converted together by [`coords_to_quats`].
pub const LANES: usize = 16;

/// [`coords_to_quat`] of `LANES` stored triples (of tracks with layouts `lanes`), bit for
/// bit: the rotation vectors' and the Euler angles' square roots, sines and cosines, and the
/// quaternions' w, are computed lane by lane without branches (both sides of a choice computed
/// and one taken), which the compiler vectorises, 8 f32 or 4 f64 lanes wide where the CPU has
/// AVX2 (chosen at run time; without FMA, so every operation rounds as in the scalar form).
pub fn coords_to_quats(
    space: CodecSpace,
    lanes: &EulerLanes,
    c: &[[f32; 3]; LANES],
) -> [Quat; LANES] {
    #[cfg(target_arch = "x86_64")]
    if std::arch::is_x86_feature_detected!("avx2") {
        // SAFETY: the CPU has AVX2, checked just above.
        return unsafe { coords_to_quats_avx2(space, lanes, c) };
    }
    coords_to_quats_lanes(space, lanes, c)
}

/// [`coords_to_quats_lanes`] compiled for AVX2.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
unsafe fn coords_to_quats_avx2(
    space: CodecSpace,
    lanes: &EulerLanes,
    c: &[[f32; 3]; LANES],
) -> [Quat; LANES] {
    coords_to_quats_lanes(space, lanes, c)
}

/// The lane-by-lane body of [`coords_to_quats`].
#[inline(always)]
fn coords_to_quats_lanes(
    space: CodecSpace,
    lanes: &EulerLanes,
    c: &[[f32; 3]; LANES],
) -> [Quat; LANES] {
    // Plain loops into `out`, not `array::from_fn`, whose closures the compiler left as calls
    // outside this AVX2 body (perf: a fifth of an Euler pose decode).
    let mut out = [Quat::IDENTITY; LANES];
    match space {
        CodecSpace::Expmap => {
            let mut t2 = [0.0f32; LANES];
            let mut k = [0.0f32; LANES];
            let mut w = [0.0f32; LANES];
            for i in 0..LANES {
                let [x, y, z] = c[i];
                // Vec3::length_squared's order of operations.
                t2[i] = x * x + y * y + z * z;
            }
            for i in 0..LANES {
                let t = t2[i].sqrt();
                let (s, co) = sin_cos(0.5 * t);
                let small = t2[i] < 1e-8;
                k[i] = if small { 0.5 - t2[i] / 48.0 } else { s / t };
                w[i] = if small { 1.0 - t2[i] / 8.0 } else { co };
            }
            for i in 0..LANES {
                let [x, y, z] = c[i];
                out[i] = Quat::from_xyzw(x * k[i], y * k[i], z * k[i], w[i]);
            }
        }
        CodecSpace::Quat => {
            // coords_to_quat's f64 arithmetic with both of its sides computed and one chosen
            // (4 lanes of f64 per AVX2 register); the side not chosen may be NaN.
            let mut d = [0.0f64; LANES];
            for i in 0..LANES {
                let [x, y, z] = c[i].map(f64::from);
                d[i] = x * x + y * y + z * z;
            }
            let mut inv = [[0.0f32; 3]; LANES];
            let mut w = [0.0f32; LANES];
            for i in 0..LANES {
                let n = d[i].sqrt();
                for a in 0..3 {
                    inv[i][a] = (f64::from(c[i][a]) / n) as f32;
                }
                w[i] = (1.0 - d[i]).sqrt() as f32;
            }
            for i in 0..LANES {
                out[i] = if d[i] >= 1.0 {
                    Quat::from_xyzw(inv[i][0], inv[i][1], inv[i][2], 0.0)
                } else {
                    Quat::from_xyzw(c[i][0], c[i][1], c[i][2], w[i])
                };
            }
        }
        CodecSpace::Euler | CodecSpace::EulerRaw => {
            // Half angles in each lane's product order, then sines, cosines and the closed
            // form, each a loop over the lanes.
            let mut h = [[0.0f32; LANES]; 3];
            for i in 0..LANES {
                let [x, y, z] = c[i];
                let intrinsic = lanes.intrinsic[i];
                h[0][i] = 0.5 * if intrinsic { x } else { z };
                h[1][i] = 0.5 * y;
                h[2][i] = 0.5 * if intrinsic { z } else { x };
            }
            let mut s = [[0.0f32; LANES]; 3];
            let mut co = [[0.0f32; LANES]; 3];
            for k in 0..3 {
                for i in 0..LANES {
                    (s[k][i], co[k][i]) = sin_cos(h[k][i]);
                }
            }
            let mut r = [[0.0f32; LANES]; 4];
            for i in 0..LANES {
                let p = euler_parts(
                    lanes.sigma[i],
                    lanes.proper[i],
                    [s[0][i], s[1][i], s[2][i]],
                    [co[0][i], co[1][i], co[2][i]],
                );
                for k in 0..4 {
                    r[k][i] = p[k];
                }
            }
            // Each lane's parts into x, y and z by bit masks over whole lanes (AND, OR), not
            // by stores at a lane's own indices (whose narrow stores and wide reload stalled:
            // a third of the time) nor by selects (which the compiler made per-lane loads).
            let mut xyz = [[0.0f32; LANES]; 3];
            for (axis, m) in xyz.iter_mut().zip(&lanes.masks) {
                for i in 0..LANES {
                    let bits = (r[0][i].to_bits() & m[0][i])
                        | (r[1][i].to_bits() & m[1][i])
                        | (r[2][i].to_bits() & m[2][i]);
                    axis[i] = f32::from_bits(bits);
                }
            }
            for i in 0..LANES {
                out[i] = Quat::from_xyzw(xyz[0][i], xyz[1][i], xyz[2][i], r[3][i]);
            }
        }
    }
    out
}

/// sin and cos of `x` in f32, by Cephes' `sinf`/`cosf`: `x` reduced to [−π/4, π/4] by a
/// multiple of π/2 subtracted in three parts (exact products), then minimax polynomials of
/// degree 7 and 8; the quadrant's swap and signs are selects, not branches, so that a loop of
/// these runs in SIMD lanes. Within 1e-7 of the true values for |x| < 8192 (tested against f64).
/// A magnitude above 10⁶ radians (no encoder's, only a corrupt stream's) is taken as 10⁶, so
/// the result stays finite.
#[inline(always)]
pub fn sin_cos(x: f32) -> (f32, f32) {
    const FOUR_OVER_PI: f32 = 1.273_239_5;
    const DP1: f32 = 0.785_156_25;
    const DP2: f32 = 2.418_756_5e-4;
    const DP3: f32 = 3.774_895e-8;
    let ax = x.abs().min(1.0e6);
    // The even octant nearest |x| / (π/4), so that z lies in [−π/4, π/4].
    // SAFETY: `ax` is in [0, 10⁶] (`min` of a NaN is 10⁶), so the product is finite and within
    // i32. Not `as i32`, whose saturation the compiler does lane by lane, outside SIMD.
    let j = (unsafe { (ax * FOUR_OVER_PI).to_int_unchecked::<i32>() } + 1) & !1;
    let y = j as f32;
    let z = ((ax - y * DP1) - y * DP2) - y * DP3;
    let zz = z * z;
    let ps = z + z * zz * ((-1.951_529_6e-4 * zz + 8.332_161e-3) * zz - 1.666_665_5e-1);
    let pc =
        1.0 - 0.5 * zz + zz * zz * ((2.443_315_7e-5 * zz - 1.388_731_6e-3) * zz + 4.166_664_6e-2);
    // Quadrant q = j / 2 mod 4: sin is (ps, pc, −ps, −pc), cos is (pc, −ps, −pc, ps).
    let swap = j & 2 != 0;
    let (s, c) = if swap { (pc, ps) } else { (ps, pc) };
    let s = if (j & 4 != 0) != (x < 0.0) { -s } else { s };
    let c = if (j + 2) & 4 != 0 { -c } else { c };
    (s, c)
}
