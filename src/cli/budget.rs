//! The work budget of the tools that work on a whole clip (`claims`, `smooth`, `compress`,
//! `ik`), checked before the work: what a run will cost, as a product of what it is given,
//! against a limit, and refused naming both. Limits are for a 2-core x86_64 VM to finish a
//! run within about a minute and 1 GiB at the defaults; each cost model is written beside its
//! limit with what it was set from.

use anyhow::bail;

/// Most memory a tool may plan for (1 GiB).
pub const MAX_BYTES: u64 = 1 << 30;

/// Most joint-frames `kaiten claims` measures: about 0.2 ms a joint-frame in a debug build
/// here (100 joints × 1,200 frames in 24 s), several times less in release, so 1,000,000
/// finish within a minute in release.
pub const MAX_CLAIMS_JOINT_FRAMES: u64 = 1_000_000;

/// Most kernel taps × joint-frames × spaces `kaiten smooth` filters: 13 ns a tap in a debug
/// build here (σ 3 to 30 on 100 joints × 1,200 frames added 1.0 s for 7.8e7 taps).
pub const MAX_SMOOTH_TAPS: u64 = 5_000_000_000;

/// Most multiply-adds the PCA fits of one run may take: per space, frames × D × m for the Gram
/// matrix and m³ for its eigenvectors, D the frame vector's length and m = min(frames, D); a
/// few GFLOP/s in nalgebra's dense kernels makes this well under a minute.
pub const MAX_PCA_FLOPS: u64 = 60_000_000_000;

/// Most iterations × targets × joints one IK solve may take (a Jacobian of 3 rows a target and
/// up to 3 columns a joint is built and solved each iteration).
pub const MAX_IK_WORK: u64 = 200_000_000;

fn refuse(what: &str, product: String, value: u64, limit: u64, hint: &str) -> anyhow::Result<()> {
    if value > limit {
        bail!("{what}: {product} = {value}, more than the limit of {limit}; {hint}");
    }
    Ok(())
}

/// `kaiten claims` of `frames` frames of `joints` joints: its time, and the PCA it fits.
pub fn claims(frames: usize, joints: usize) -> anyhow::Result<()> {
    let jf = frames as u64 * joints as u64;
    refuse(
        "kaiten claims",
        format!("{frames} frames x {joints} joints"),
        jf,
        MAX_CLAIMS_JOINT_FRAMES,
        "pick fewer frames with --frames A:B",
    )?;
    pca("kaiten claims", frames, joints, 1)
}

/// A PCA of `frames` frames of `joints` joints in `spaces` spaces (4 numbers a joint at most):
/// the frame matrix, its copy and its Gram matrix in memory, and the fit's time.
pub fn pca(tool: &str, frames: usize, joints: usize, spaces: usize) -> anyhow::Result<()> {
    let (f, d) = (frames as u64, 4 * joints as u64);
    let bytes = 8 * (2 * f * d + f.min(d) * f.min(d) + d * f.min(d));
    refuse(
        tool,
        format!(
            "PCA memory 8 bytes x (2 x {f} frames x {d} dims + min(frames, dims)^2 + dims x \
             min(frames, dims))"
        ),
        bytes,
        MAX_BYTES,
        "pick fewer frames with --frames A:B (the limit is 1 GiB)",
    )?;
    let m = f.min(d);
    let per_space = f
        .saturating_mul(d)
        .saturating_mul(m)
        .saturating_add(m.saturating_mul(m).saturating_mul(m));
    let flops = (spaces as u64).saturating_mul(per_space);
    refuse(
        tool,
        format!(
            "PCA work {spaces} space(s) x ({f} frames x {d} dims x {m} + {m}^3), m = min(frames, dims)"
        ),
        flops,
        MAX_PCA_FLOPS,
        "pick fewer frames with --frames A:B, or one --space",
    )
}

/// `kaiten smooth` of `frames` × `joints` with a kernel of σ `sigma` frames in `spaces`.
pub fn smooth(frames: usize, joints: usize, sigma: f64, spaces: usize) -> anyhow::Result<()> {
    // A Gaussian cut at 3σ each side; a box of the same deviation is narrower.
    let taps = (6.0 * sigma).ceil() as u64 + 1;
    let work = (frames as u64 * joints as u64)
        .saturating_mul(taps)
        .saturating_mul(spaces as u64);
    refuse(
        "kaiten smooth",
        format!("{frames} frames x {joints} joints x {taps} kernel taps x {spaces} space(s)"),
        work,
        MAX_SMOOTH_TAPS,
        "use a smaller --sigma, fewer --frames or one --space",
    )
}

/// `kaiten ik` of `targets` targets on `joints` joints for at most `iterations` iterations.
pub fn ik(iterations: usize, targets: usize, joints: usize) -> anyhow::Result<()> {
    let work = (iterations as u64)
        .saturating_mul(targets as u64)
        .saturating_mul(joints as u64);
    refuse(
        "kaiten ik",
        format!("{iterations} iterations x {targets} targets x {joints} joints"),
        work,
        MAX_IK_WORK,
        "use fewer --max-iterations or --target, or a chain (--root)",
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_cmu_clip_fits_and_the_products_of_limits_do_not() {
        // A CMU clip: 31 joints, 5,000 frames.
        claims(5_000, 31).expect("fits");
        smooth(5_000, 31, 3.0, 4).expect("fits");
        pca("compress", 5_000, 31, 3).expect("fits");
        ik(100, 4, 31).expect("fits");
        let err = claims(3_000, 1_000).expect_err("too long").to_string();
        assert!(err.contains("3000 frames x 1000 joints = 3000000"), "{err}");
        assert!(smooth(1_000, 10_000, 1000.0, 4).is_err());
        let err = pca("compress", 2_000, 10_000, 1)
            .expect_err("too big")
            .to_string();
        assert!(err.contains("PCA memory"), "{err}");
        let err = pca("compress", 3_000, 1_000, 3)
            .expect_err("too long")
            .to_string();
        assert!(err.contains("PCA work"), "{err}");
        assert!(ik(10_000, 256, 10_000).is_err());
    }
}
