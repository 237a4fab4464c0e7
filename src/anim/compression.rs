//! PCA motion compression, the talk's "statistical processing" demo: each frame's joint
//! rotations become one vector in a [`Space`], PCA keeps k principal components, coefficients
//! may be quantised to B bits, and the reconstruction is measured as ACL measures its error.
//!
//! # What is compressed and how it is counted
//! - The frame vector holds every joint's rotation in one space: 3 numbers per joint (Euler
//!   angles in the joint's channel order, unwrapped; or rotation vectors, unwrapped) or 4
//!   (quaternion components, hemispheres continuous). 31 joints: 93 or 124 numbers.
//! - Root translation (and any other position channels) is kept apart, raw, and not counted on
//!   either side of the ratio; [`CompressionReport::translation_bytes`] states its size.
//! - Raw size: the file's rotation channels as f32 (frames × rotation channels × 4 bytes), the
//!   same for every space, so ratios compare across spaces.
//! - Compressed size: basis (k × D f32) + mean (D f32) + coefficients (frames × k, f32 or B bits
//!   each, plus an f32 minimum and maximum per component for the quantiser). The reconstruction
//!   uses exactly these stored values (rounded to f32, quantised), so the error is that of what
//!   is counted.
//!
//! # PCA
//! The basis is the right singular vectors of the centred frames X (F frames × D numbers),
//! r = min(F, D) of them, sorted by singular value, from the eigenvectors of the smaller Gram
//! matrix (D × D when F ≥ D, else F × F after a QR of Xᵀ: see `principal_axes`). Memory
//! grows with F·D, never D²: a file with thousands of joints (D in the thousands, a D × D
//! matrix of gigabytes) fits in a few F·D matrices (measured in docs/smoothing.md).
//! Components past r would span directions the data does not reach: their coefficients are
//! zero, so k > r reconstructs as k = r, while sizes count k as asked.
//!
//! [`Pca::fit`] does the heavy part once per clip and space; changing k or B ([`Pca::compress`])
//! only reconstructs, runs FK and measures, so a slider can call it directly.

use crate::anim::curves::{Space, clip_with_rotations, decode, encode, joint_rotations};
use crate::anim::measure::{ErrorStats, Posed, VIRTUAL_VERTEX_CM};
use crate::mocap::{Channel, Clip, Skeleton};
use crate::rotation::EulerConvention;
use glam::DQuat;
use nalgebra::DMatrix;

/// A compression figure published for another method, shown beside ours for context.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize)]
pub struct PublishedFigure {
    /// What it is, in words: method, data, and how its numbers differ from ours.
    pub label: &'static str,
    /// Compression ratio (raw size / compressed size).
    pub ratio: f64,
    /// Maximum virtual-vertex error (cm).
    pub max_error_cm: f64,
    /// 99th percentile of the virtual-vertex error (cm).
    pub p99_error_cm: f64,
    /// Distance of the virtual vertices from each bone (cm).
    pub virtual_vertex_cm: f64,
}

/// ACL v2.0.0's result on the CMU database (docs/cmu_performance.md of nfrechette/acl): another
/// method on another scale. Its raw size counts 10 f32 per bone and sample (rotation,
/// translation, scale), the clips are resampled to 24 fps, and it compresses per track with
/// variable bit rates to an error threshold of 0.01 cm; ours counts rotations only, at the
/// file's rate, with one PCA per clip.
pub const ACL_CMU: PublishedFigure = PublishedFigure {
    label: "ACL 2.0 on the whole CMU database (2534 clips, 24 fps; raw = 10 f32 per bone: \
            rotation + translation + scale; per-track variable bit rate) - another method on \
            another scale",
    ratio: 19.81,
    max_error_cm: 0.0725,
    p99_error_cm: 0.0089,
    virtual_vertex_cm: 3.0,
};

crate::text::table! {
    /// Why a clip cannot be compressed, in both languages.
    pub TEXT: Strings {
        not_finite: "joint {joint} has a non-finite rotation at frame {frame}",
            "関節 {joint} のフレーム {frame} の回転が有限ではありません";
        too_many: "{asked} components asked, but the {space} space has only {dims} dimensions",
            "主成分を {asked} 個求めましたが、{space} の空間は {dims} 次元しかありません";
        bad_bits: "{bits} bits per coefficient: expected 1 to 31 (or none for f32)",
            "係数あたり {bits} ビット: 1 〜 31 (f32 ならなし) が必要です";
    }
}

/// Why a clip cannot be compressed.
#[derive(Debug, PartialEq, Eq)]
pub enum CompressionError {
    /// A rotation curve holds NaN or infinity (the fit needs finite data).
    NotFinite {
        /// The joint.
        joint: usize,
        /// The frame.
        frame: usize,
    },
    /// More components asked than the space has dimensions.
    TooManyComponents {
        /// Components asked.
        asked: usize,
        /// Dimensions of the frame vector.
        dims: usize,
        /// The space's name.
        space: &'static str,
    },
    /// Quantisation bit widths run from 1 to 31 (32 is plain f32: give no bit width).
    BadBits(u32),
}

impl CompressionError {
    /// What went wrong, in either language.
    pub fn message(&self) -> crate::text::Message {
        match self {
            CompressionError::NotFinite { joint, frame } => TEXT
                .not_finite
                .msg()
                .with("joint", joint)
                .with("frame", frame),
            CompressionError::TooManyComponents { asked, dims, space } => TEXT
                .too_many
                .msg()
                .with("asked", asked)
                .with("dims", dims)
                .with("space", space),
            CompressionError::BadBits(bits) => TEXT.bad_bits.msg().with("bits", bits),
        }
    }
}

crate::text::error!(CompressionError);

/// A PCA of one clip in one space, ready to compress at any k and bit width.
/// Plain data: fit it on a worker thread and send it back if a fit is too slow for a frame.
#[derive(Clone, Debug)]
pub struct Pca {
    skeleton: Skeleton,
    clip: Clip,
    space: Space,
    conventions: Vec<EulerConvention>,
    /// Frames × dims, the centred data.
    centred: DMatrix<f64>,
    mean: Vec<f64>,
    /// Dims × min(frames, dims), columns are the components by decreasing singular value.
    basis: DMatrix<f64>,
    singular_values: Vec<f64>,
    posed: Posed,
    cm_per_unit: f64,
}

/// The numbers of one compression (what `kaiten compress` prints and the plot draws).
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize)]
pub struct CompressionReport {
    /// The space.
    pub space: Space,
    /// Components kept.
    pub components: usize,
    /// Bits per coefficient, `None` for f32.
    pub bits: Option<u32>,
    /// Rotation channels as f32 (bytes).
    pub raw_bytes: usize,
    /// Basis + mean + coefficients (+ quantiser ranges), bytes, rounded up to whole bytes.
    pub compressed_bytes: usize,
    /// `raw_bytes / compressed_bytes`.
    pub ratio: f64,
    /// Translations kept raw as f32, not counted above (bytes).
    pub translation_bytes: usize,
    /// Virtual vertices [`VIRTUAL_VERTEX_CM`] from each joint, ACL's metric (cm).
    pub vertex_error: ErrorStats,
    /// Joint and End Site positions (cm).
    pub joint_error: ErrorStats,
    /// RMS residual in the space's own coordinates (radians, or unit-quaternion components);
    /// the quantity PCA minimises, so it never grows with k.
    pub residual_rms: f64,
}

/// A reconstructed clip and its numbers.
#[derive(Clone, Debug)]
pub struct Compressed {
    /// The reconstruction, ready to play.
    pub clip: Clip,
    /// Its numbers.
    pub report: CompressionReport,
}

/// Rounds to f32 and back: the value as stored.
fn stored(x: f64) -> f64 {
    x as f32 as f64
}

impl Pca {
    /// PCA of `clip`'s joint rotations in `space`. Errors of later compressions are reported
    /// in cm with `cm_per_unit` (see [`crate::anim::measure`]).
    pub fn fit(
        skeleton: &Skeleton,
        clip: &Clip,
        space: Space,
        cm_per_unit: f64,
    ) -> Result<Pca, CompressionError> {
        let conventions = skeleton.joint_conventions();
        let frames = clip.frame_count();
        let dims = space.dims();
        let width = dims * skeleton.joint_count();
        let mut data = DMatrix::<f64>::zeros(frames, width);
        for (j, &conv) in conventions.iter().enumerate() {
            let coords = encode(space, conv, &joint_rotations(clip, j));
            for (f, row) in coords.chunks_exact(dims).enumerate() {
                for (c, &v) in row.iter().enumerate() {
                    if !v.is_finite() {
                        return Err(CompressionError::NotFinite { joint: j, frame: f });
                    }
                    data[(f, j * dims + c)] = v;
                }
            }
        }
        let mean: Vec<f64> = data.column_iter().map(|c| c.mean()).collect();
        for (mut col, &m) in data.column_iter_mut().zip(&mean) {
            col.add_scalar_mut(-m);
        }
        let (basis, singular_values) = principal_axes(&data);
        Ok(Pca {
            posed: Posed::new(skeleton, clip),
            skeleton: skeleton.clone(),
            clip: clip.clone(),
            space,
            conventions,
            centred: data,
            mean,
            basis,
            singular_values,
            cm_per_unit,
        })
    }

    /// The space.
    pub fn space(&self) -> Space {
        self.space
    }

    /// The clip that was fitted (the original of every comparison).
    pub fn original(&self) -> &Clip {
        &self.clip
    }

    /// D, the length of a frame vector: the largest useful k.
    pub fn dims(&self) -> usize {
        self.mean.len()
    }

    /// Singular values of the centred frames, largest first (the spectrum plot): min(frames, D)
    /// of them.
    pub fn singular_values(&self) -> &[f64] {
        &self.singular_values
    }

    /// Reconstruction from `components` principal components with coefficients stored as f32
    /// (`bits = None`) or quantised uniformly to `bits` bits between each component's minimum
    /// and maximum. k = 0 keeps only the mean pose.
    pub fn compress(
        &self,
        components: usize,
        bits: Option<u32>,
    ) -> Result<Compressed, CompressionError> {
        let (per_joint, report) = self.reconstruct(components, bits)?;
        let clip = clip_with_rotations(&self.skeleton, &self.clip, &per_joint);
        Ok(Compressed { clip, report })
    }

    /// The numbers of [`Pca::compress`] without building the clip (its raw channels cost a
    /// Euler extraction per joint and frame): what a rate–distortion sweep needs.
    pub fn report(
        &self,
        components: usize,
        bits: Option<u32>,
    ) -> Result<CompressionReport, CompressionError> {
        self.reconstruct(components, bits).map(|(_, report)| report)
    }

    /// Per-joint rotations of the reconstruction, and its report.
    fn reconstruct(
        &self,
        components: usize,
        bits: Option<u32>,
    ) -> Result<(Vec<Vec<DQuat>>, CompressionReport), CompressionError> {
        let dims = self.dims();
        if components > dims {
            return Err(CompressionError::TooManyComponents {
                asked: components,
                dims,
                space: self.space.name(),
            });
        }
        if let Some(b) = bits
            && !(1..=31).contains(&b)
        {
            return Err(CompressionError::BadBits(b));
        }
        let frames = self.centred.nrows();
        // Past the rank the coefficients are zero: those components change nothing.
        let basis = self
            .basis
            .columns(0, components.min(self.basis.ncols()))
            .map(stored);
        let mut coefficients = &self.centred * &basis;
        match bits {
            None => coefficients.apply(|c| *c = stored(*c)),
            Some(b) => {
                let levels = f64::from((1u32 << b) - 1);
                for mut col in coefficients.column_iter_mut() {
                    let lo = stored(col.min());
                    let hi = stored(col.max());
                    let step = (hi - lo) / levels;
                    if step > 0.0 {
                        col.apply(|c| {
                            *c = lo + ((*c - lo) / step).round().clamp(0.0, levels) * step
                        });
                    } else {
                        col.fill(lo);
                    }
                }
            }
        }
        let mut reconstructed = &coefficients * basis.transpose();
        for (mut col, &m) in reconstructed.column_iter_mut().zip(&self.mean) {
            col.add_scalar_mut(stored(m));
        }
        // The original frames are `centred` plus the exact mean.
        let residual: f64 = (&reconstructed - &self.centred)
            .column_iter()
            .zip(&self.mean)
            .map(|(col, &m)| col.iter().map(|v| (v - m).powi(2)).sum::<f64>())
            .sum();
        let residual_rms = (residual / (frames * dims).max(1) as f64).sqrt();

        let d = self.space.dims();
        let per_joint: Vec<Vec<DQuat>> = self
            .conventions
            .iter()
            .enumerate()
            .map(|(j, &conv)| {
                let coords: Vec<f64> = (0..frames)
                    .flat_map(|f| (0..d).map(move |c| (f, j * d + c)))
                    .map(|ix| reconstructed[ix])
                    .collect();
                decode(self.space, conv, &coords)
            })
            .collect();
        let posed = Posed::with_rotations(&self.skeleton, &self.clip, &per_joint);
        let vertex_error =
            self.posed
                .virtual_vertex_error(&posed, VIRTUAL_VERTEX_CM, self.cm_per_unit);
        let joint_error = self.posed.point_error(&posed, self.cm_per_unit);
        let (raw_bytes, translation_bytes) = self.raw_sizes();
        let coefficient_bits = match bits {
            None => frames * components * 32,
            Some(b) => frames * components * b as usize + components * 2 * 32,
        };
        let compressed_bytes = 4 * (dims * components + dims) + coefficient_bits.div_ceil(8);
        let report = CompressionReport {
            space: self.space,
            components,
            bits,
            raw_bytes,
            compressed_bytes,
            ratio: raw_bytes as f64 / compressed_bytes as f64,
            translation_bytes,
            vertex_error,
            joint_error,
            residual_rms,
        };
        Ok((per_joint, report))
    }

    /// Bytes of the rotation channels and of the position channels, as f32.
    fn raw_sizes(&self) -> (usize, usize) {
        let (mut rot, mut pos) = (0, 0);
        for ch in self.skeleton.joints.iter().flat_map(|j| &j.channels) {
            match ch {
                Channel::Rotation(_) => rot += 1,
                Channel::Position(_) => pos += 1,
            }
        }
        let frames = self.clip.frame_count();
        (frames * rot * 4, frames * pos * 4)
    }

    /// The rate–distortion curve: one report per k in `components` (values above
    /// [`Pca::dims`] are skipped), at bit width `bits`.
    pub fn sweep(
        &self,
        components: &[usize],
        bits: Option<u32>,
    ) -> Result<Vec<CompressionReport>, CompressionError> {
        components
            .iter()
            .filter(|&&k| k <= self.dims())
            .map(|&k| self.report(k, bits))
            .collect()
    }
}

/// The principal axes of the centred frames `x` (F × D): its right singular vectors, r =
/// min(F, D) of them as the columns of a D × r matrix, and its singular values, largest first.
///
/// From the eigenvectors of the smaller Gram matrix, so that memory stays O(F·D + r²): with
/// F ≥ D, of XᵀX (D × D, no larger than X); with F < D, Xᵀ = QR first (Q: D × F orthonormal) and
/// XᵀX = Q (R Rᵀ) Qᵀ, so the axes are Q times the eigenvectors of the F × F matrix R Rᵀ. Both
/// are orthonormal to round-off whatever the spectrum. (Not nalgebra's SVD, which can return
/// wrong singular values on rank-deficient input: dimforge/nalgebra#1172; centred frames with
/// F ≤ D always have a zero singular value.) The singular values are square roots of the
/// eigenvalues, accurate to about 1e-8 of the largest, which does not matter for the basis.
fn principal_axes(x: &DMatrix<f64>) -> (DMatrix<f64>, Vec<f64>) {
    let (frames, width) = x.shape();
    if frames.min(width) == 0 {
        return (DMatrix::zeros(width, 0), Vec::new());
    }
    let (q, gram) = if frames >= width {
        (None, x.tr_mul(x))
    } else {
        let qr = x.transpose().qr();
        let r = qr.r();
        let gram = &r * r.transpose();
        (Some(qr.q()), gram)
    };
    let n = gram.nrows();
    let eigen = gram.symmetric_eigen();
    let mut order: Vec<usize> = (0..n).collect();
    order.sort_by(|&a, &b| eigen.eigenvalues[b].total_cmp(&eigen.eigenvalues[a]));
    let w = DMatrix::from_fn(n, n, |i, c| eigen.eigenvectors[(i, order[c])]);
    let values = order
        .iter()
        .map(|&i| eigen.eigenvalues[i].max(0.0).sqrt())
        .collect();
    let basis = match q {
        Some(q) => q * w,
        None => w,
    };
    (basis, values)
}

/// The compression demo's default number of principal components, which the PCA claim of
/// `kaiten claims` also reports.
pub const DEMO_COMPONENTS: usize = 6;

/// The k values of the demo's rate–distortion plot for frame vectors of length `dims`: dense
/// at small k, where the curve bends, then sparser, ending at full rank.
pub fn sweep_components(dims: usize) -> Vec<usize> {
    let mut ks: Vec<usize> = [
        1, 2, 3, 4, 5, 6, 8, 10, 12, 16, 20, 24, 32, 40, 48, 64, 80, 96,
    ]
    .into_iter()
    .filter(|&k| k < dims)
    .collect();
    ks.push(dims);
    ks
}
