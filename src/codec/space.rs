//! The numbers a rotation track stores in each space, and the f32 conversion back to a
//! quaternion that the encoder's search and the decoder share (so the error the encoder
//! measures is the error of what the decoder produces, bit for bit).

use super::settings::CodecSpace;
use crate::anim::curves::{self, Space};
use crate::rotation::EulerConvention;
use crate::rotation::euler::Axis;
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
pub fn coords_to_quat(space: CodecSpace, conv: EulerConvention, c: [f32; 3]) -> Quat {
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
            let q = |i: usize| axis_quat(conv.axes[i], c[i]);
            if conv.intrinsic {
                q(0) * q(1) * q(2)
            } else {
                q(2) * q(1) * q(0)
            }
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
        let (s, c) = (0.5 * t).sin_cos();
        let k = s / t;
        Quat::from_xyzw(v.x * k, v.y * k, v.z * k, c)
    }
}

#[inline]
fn axis_quat(axis: Axis, angle: f32) -> Quat {
    let (s, c) = (0.5 * angle).sin_cos();
    match axis {
        Axis::X => Quat::from_xyzw(s, 0.0, 0.0, c),
        Axis::Y => Quat::from_xyzw(0.0, s, 0.0, c),
        Axis::Z => Quat::from_xyzw(0.0, 0.0, s, c),
    }
}
