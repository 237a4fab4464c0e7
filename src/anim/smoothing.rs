//! Motion smoothing, the talk's "Euler vs expmap vs original" filter demo: add seeded noise to a
//! clip's joint rotations, filter it in one of four spaces ([`Space`]), and measure the result
//! against the clean clip in centimetres.
//!
//! # One linear filter, written in displacement form
//! A linear filter y_n = Σ_{k=−m..m} a_k·x_{n+k} (Σ a_k = 1) can be rewritten in terms of the
//! frame-to-frame displacements d_n = x_{n+1} − x_n as y_n = x_n + Σ_{k=−m..m−1} b_k·d_{n+k},
//! with b_k = Σ_{i>k} a_i for k ≥ 0 and b_k = −Σ_{i≤k} a_i for k < 0. Lee & Shin (2002,
//! "General construction of time-domain filters for orientation data") carry exactly this form
//! to rotations: d_n becomes the log of the displacement, ω_n = log(q_n⁻¹·q_{n+1}), and the sum
//! is applied with exp: y_n = q_n·exp(Σ b_k·ω_{n+k}). The result is a unit quaternion by
//! construction, does not depend on coordinates (it commutes with a fixed rotation on either
//! side), and a constant-velocity rotation (all ω equal, Σ b_k·ω = 0 for a symmetric kernel) is
//! left unchanged. This is the "integrate back" step done without drift: each output frame starts
//! from its own input frame rather than from the previous output.
//!
//! Every space uses the same b_k and the same ends: displacements outside the clip repeat the
//! first or last one (constant-velocity extrapolation), so on a linear signal every space is the
//! identity and any difference between spaces is the space's doing.
//!
//! Root translation and other position channels are neither noised nor filtered.

use crate::anim::curves::{Space, clip_with_rotations, decode, encode, joint_rotations};
use crate::anim::measure::{ErrorStats, Posed, jitter_deg_per_sec2};
use crate::mocap::{Clip, Skeleton};
use crate::rotation::{EulerConvention, LogQuat, RotVec};
use glam::{DQuat, DVec3};
use rand::rngs::StdRng;
use rand::{RngExt, SeedableRng};
use std::ops::{Add, Mul};

/// The shape of the filter kernel.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum Kernel {
    /// Gaussian weights, cut at 3σ.
    Gaussian,
    /// Equal weights over 2r + 1 frames, r chosen so the box's standard deviation is nearest σ.
    Box,
}

/// A smoothing filter: a kernel and its width.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize)]
pub struct Filter {
    /// Kernel shape.
    pub kernel: Kernel,
    /// Standard deviation of the kernel, in frames (0 = no filtering). Frames rather than
    /// seconds because the filter works on samples; at 120 fps, 1 frame is 8.3 ms.
    pub sigma_frames: f64,
}

impl Filter {
    /// The kernel weights a_k for k = −m..=m (sum 1). A σ that is not a positive finite number
    /// gives the identity kernel `[1]`. The Gaussian is cut at m = ⌈3σ⌉ (the weight there is
    /// e^−4.5 ≈ 1 % of the centre's); the box has r = round((√(1 + 12σ²) − 1)/2), whose
    /// variance r(r+1)/3 is nearest σ².
    pub fn weights(&self) -> Vec<f64> {
        let s = self.sigma_frames;
        if !(s.is_finite() && s > 0.0) {
            return vec![1.0];
        }
        let w: Vec<f64> = match self.kernel {
            Kernel::Gaussian => {
                let m = (3.0 * s).ceil() as i64;
                (-m..=m)
                    .map(|k| (-(k * k) as f64 / (2.0 * s * s)).exp())
                    .collect()
            }
            Kernel::Box => {
                let r = (((1.0 + 12.0 * s * s).sqrt() - 1.0) / 2.0).round() as usize;
                vec![1.0; 2 * r + 1]
            }
        };
        let total: f64 = w.iter().sum();
        w.into_iter().map(|x| x / total).collect()
    }

    /// The displacement weights b_k for k = −m..m−1 (see the module docs), 2m of them.
    pub fn displacement_weights(&self) -> Vec<f64> {
        let a = self.weights();
        let m = a.len() / 2;
        (0..2 * m)
            .map(|i| {
                if i >= m {
                    // k = i − m ≥ 0: the weights beyond k.
                    a[i + 1..].iter().sum()
                } else {
                    // k = i − m < 0: minus the weights up to and including k.
                    -a[..=i].iter().sum::<f64>()
                }
            })
            .collect()
    }
}

/// Σ b_k·d_{n+k}, displacements outside `d` repeating its first or last (see the module docs).
fn displacement_sum<T>(b: &[f64], d: &[T], n: usize, zero: T) -> T
where
    T: Copy + Add<Output = T> + Mul<f64, Output = T>,
{
    let m = b.len() / 2;
    if d.is_empty() {
        return zero;
    }
    b.iter().enumerate().fold(zero, |acc, (i, &w)| {
        let at = (n + i).saturating_sub(m).min(d.len() - 1);
        acc + d[at] * w
    })
}

/// One curve filtered component by component (stride `dims`, frame-major), in displacement form.
fn filter_components(b: &[f64], coords: &[f64], dims: usize) -> Vec<f64> {
    let frames = coords.len() / dims;
    let mut out = coords.to_vec();
    for c in 0..dims {
        let d: Vec<f64> = (1..frames)
            .map(|n| coords[n * dims + c] - coords[(n - 1) * dims + c])
            .collect();
        for n in 0..frames {
            out[n * dims + c] += displacement_sum(b, &d, n, 0.0);
        }
    }
    out
}

/// The Lee & Shin orientation filter: q_n·exp(Σ b_k·ω_{n+k}) with ω_n = log(q_n⁻¹·q_{n+1})
/// (the talk's half-angle log, taken on the short arc). Unit quaternions in, unit out.
pub fn lee_shin(filter: &Filter, rotations: &[DQuat]) -> Vec<DQuat> {
    let b = filter.displacement_weights();
    let omega: Vec<DVec3> = rotations
        .windows(2)
        .map(|w| LogQuat::from_orientation(w[0].inverse() * w[1]).0)
        .collect();
    rotations
        .iter()
        .enumerate()
        .map(|(n, &q)| {
            (q * LogQuat(displacement_sum(&b, &omega, n, DVec3::ZERO)).to_quat()).normalize()
        })
        .collect()
}

/// One joint's rotation curve filtered in `space` (`conv` is its Euler convention, used by the
/// Euler spaces). Euler and quaternion spaces filter their components and convert back
/// (quaternions renormalised); [`Space::Expmap`] is [`lee_shin`].
pub fn filter_rotations(
    space: Space,
    conv: EulerConvention,
    filter: &Filter,
    rotations: &[DQuat],
) -> Vec<DQuat> {
    if space == Space::Expmap {
        return lee_shin(filter, rotations);
    }
    let coords = encode(space, conv, rotations);
    let filtered = filter_components(&filter.displacement_weights(), &coords, space.dims());
    decode(space, conv, &filtered)
}

/// Every joint's rotations of `clip` filtered in `space`; translations unchanged.
pub fn smooth_clip(skeleton: &Skeleton, clip: &Clip, space: Space, filter: &Filter) -> Clip {
    let per_joint: Vec<Vec<DQuat>> = skeleton
        .joint_conventions()
        .into_iter()
        .enumerate()
        .map(|(j, conv)| filter_rotations(space, conv, filter, &joint_rotations(clip, j)))
        .collect();
    clip_with_rotations(skeleton, clip, &per_joint)
}

/// A standard normal number (Box–Muller on two uniform numbers in (0, 1]).
fn standard_normal(rng: &mut StdRng) -> f64 {
    let u1 = 1.0 - rng.random::<f64>();
    let u2: f64 = rng.random();
    (-2.0 * u1.ln()).sqrt() * (std::f64::consts::TAU * u2).cos()
}

/// `clip` with Gaussian noise on every joint's local rotation: q·exp(n/2) with n a rotation
/// vector whose three components are independent N(0, σ²), σ = `sigma_deg` (so the noise angle
/// has RMS √3·σ). The same seed gives the same noise; σ ≤ 0 (or not finite) returns the clip
/// unchanged. Translations are untouched.
pub fn add_rotation_noise(skeleton: &Skeleton, clip: &Clip, sigma_deg: f64, seed: u64) -> Clip {
    if !(sigma_deg.is_finite() && sigma_deg > 0.0) {
        return clip.clone();
    }
    let sigma = sigma_deg.to_radians();
    let mut rng = StdRng::seed_from_u64(seed);
    let joints = clip.joint_count();
    let mut per_joint: Vec<Vec<DQuat>> = vec![Vec::with_capacity(clip.frame_count()); joints];
    for f in 0..clip.frame_count() {
        for (j, q) in clip.frame(f).rotations.iter().enumerate() {
            let n = DVec3::new(
                standard_normal(&mut rng),
                standard_normal(&mut rng),
                standard_normal(&mut rng),
            ) * sigma;
            per_joint[j].push(q.as_dquat() * RotVec(n).to_quat());
        }
    }
    clip_with_rotations(skeleton, clip, &per_joint)
}

/// The smoothing demo's default noise (degrees), seed and filter, which the smoothing claim of
/// `kaiten claims` also uses.
pub const DEMO_NOISE_DEG: f64 = 1.0;
/// See [`DEMO_NOISE_DEG`].
pub const DEMO_SEED: u64 = 1;
/// See [`DEMO_NOISE_DEG`].
pub const DEMO_FILTER: Filter = Filter {
    kernel: Kernel::Gaussian,
    sigma_frames: 4.0,
};

/// What the smoothing demo shows beside the skeletons (and `kaiten smooth` prints).
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize)]
pub struct SmoothingReadout {
    /// The space the filter ran in.
    pub space: Space,
    /// The filter.
    pub filter: Filter,
    /// Joint and End Site positions of the filtered clip against the clean one (cm).
    pub error: ErrorStats,
    /// The same for the noisy clip before filtering (the bar to beat).
    pub noisy_error: ErrorStats,
    /// Jitter of the clean clip (deg/s²).
    pub clean_jitter_deg_per_sec2: f64,
    /// Jitter of the noisy clip (deg/s²).
    pub noisy_jitter_deg_per_sec2: f64,
    /// Jitter of the filtered clip (deg/s²).
    pub jitter_deg_per_sec2: f64,
}

/// A smoothing session: the clean clip, its noisy copy and what stays fixed while sliders move
/// (clean positions, jitters), so that each [`SmoothingSession::run`] only filters, runs FK and
/// compares. Plain data: it can be moved to a worker thread.
#[derive(Clone, Debug)]
pub struct SmoothingSession {
    skeleton: Skeleton,
    clean: Clip,
    noisy: Clip,
    cm_per_unit: f64,
    clean_posed: Posed,
    noisy_error: ErrorStats,
    clean_jitter: f64,
    noisy_jitter: f64,
}

/// A filtered clip and its readout.
#[derive(Clone, Debug)]
pub struct Smoothed {
    /// The filtered clip, ready to play.
    pub clip: Clip,
    /// Its numbers.
    pub readout: SmoothingReadout,
}

impl SmoothingSession {
    /// A session on `clean` with noise of `noise_deg` (see [`add_rotation_noise`]; 0 filters the
    /// clip's own jitter) from `seed`; errors are reported in cm with `cm_per_unit` (see
    /// [`crate::anim::measure`]).
    pub fn new(
        skeleton: &Skeleton,
        clean: &Clip,
        noise_deg: f64,
        seed: u64,
        cm_per_unit: f64,
    ) -> SmoothingSession {
        let noisy = add_rotation_noise(skeleton, clean, noise_deg, seed);
        let clean_posed = Posed::new(skeleton, clean);
        let noisy_error = clean_posed.point_error(&Posed::new(skeleton, &noisy), cm_per_unit);
        SmoothingSession {
            skeleton: skeleton.clone(),
            clean_jitter: jitter_deg_per_sec2(clean),
            noisy_jitter: jitter_deg_per_sec2(&noisy),
            clean: clean.clone(),
            noisy,
            cm_per_unit,
            clean_posed,
            noisy_error,
        }
    }

    /// The clean clip.
    pub fn clean(&self) -> &Clip {
        &self.clean
    }

    /// The noisy clip (the clean one when the noise is 0).
    pub fn noisy(&self) -> &Clip {
        &self.noisy
    }

    /// The noisy clip filtered in `space`, with its readout.
    pub fn run(&self, space: Space, filter: Filter) -> Smoothed {
        let clip = smooth_clip(&self.skeleton, &self.noisy, space, &filter);
        let error = self
            .clean_posed
            .point_error(&Posed::new(&self.skeleton, &clip), self.cm_per_unit);
        let readout = SmoothingReadout {
            space,
            filter,
            error,
            noisy_error: self.noisy_error,
            clean_jitter_deg_per_sec2: self.clean_jitter,
            noisy_jitter_deg_per_sec2: self.noisy_jitter,
            jitter_deg_per_sec2: jitter_deg_per_sec2(&clip),
        };
        Smoothed { clip, readout }
    }
}
