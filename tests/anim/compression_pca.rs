//! PCA compression on the built-in dance (no data files needed): full rank is exact, the error
//! PCA minimises never grows with k, sizes are counted as documented, translations are kept.

use kaiten::anim::compression::{CompressionError, Pca, sweep_components};
use kaiten::anim::curves::{Space, clip_frames, encode, joint_rotations};
use kaiten::anim::measure::CM_PER_CMU_UNIT;
use kaiten::anim::smoothing::add_rotation_noise;
use kaiten::mocap::{Motion, procedural};

const SPACES: [Space; 3] = [Space::EulerUnwrapped, Space::Expmap, Space::Quat];

/// The first 160 frames of the dance (the first pirouette), to keep the debug build quick, with
/// 1° of rotation noise: the dance alone is authored from a few curves and has low rank, so
/// without noise "full rank" would be reached long before k = D.
fn dance() -> Motion {
    let m = procedural::dance();
    let clip = clip_frames(&m.skeleton, &m.clip, 0..160);
    let clip = add_rotation_noise(&m.skeleton, &clip, 1.0, 7);
    Motion {
        skeleton: m.skeleton,
        clip,
    }
}

fn fit(m: &Motion, space: Space) -> Pca {
    Pca::fit(&m.skeleton, &m.clip, space, CM_PER_CMU_UNIT).expect("finite clip")
}

#[test]
fn full_rank_reconstructs_the_clip() {
    let m = dance();
    for space in SPACES {
        let pca = fit(&m, space);
        assert_eq!(pca.dims(), space.dims() * 31);
        let r = pca.compress(pca.dims(), None).expect("valid k").report;
        // Only f32 storage of basis, mean and coefficients is left: ~1e-4 cm.
        assert!(r.vertex_error.max_cm < 2e-3, "{space:?}: {r:?}");
        assert!(r.joint_error.max_cm < 2e-3, "{space:?}: {r:?}");
        assert!(r.residual_rms < 1e-5, "{space:?}: {r:?}");
        // Every dimension carries noise, so ten components fewer is visibly off (forty for
        // quaternions, whose unit length makes about one number per joint nearly redundant).
        let drop = if space == Space::Quat { 40 } else { 10 };
        let short = pca.report(pca.dims() - drop, None).expect("valid k");
        assert!(short.vertex_error.max_cm > 0.01, "{space:?}: {short:?}");
    }
}

#[test]
fn the_residual_never_grows_with_k_and_the_ratio_falls() {
    let m = dance();
    for space in SPACES {
        let pca = fit(&m, space);
        let ks: Vec<usize> = (0..=pca.dims()).step_by(7).chain([pca.dims()]).collect();
        let reports = pca.sweep(&ks, None).expect("valid ks");
        for w in reports.windows(2) {
            // PCA minimises the squared residual in its own coordinates; f32 storage adds a
            // rounding floor of ~1e-7.
            assert!(
                w[1].residual_rms <= w[0].residual_rms + 1e-7,
                "{space:?}: k {} -> {}: {} -> {}",
                w[0].components,
                w[1].components,
                w[0].residual_rms,
                w[1].residual_rms
            );
            assert!(w[1].ratio < w[0].ratio);
        }
        // The spectrum is sorted and the mean pose alone is far off.
        assert!(pca.singular_values().windows(2).all(|s| s[0] >= s[1]));
        assert!(reports[0].vertex_error.max_cm > 10.0, "{:?}", reports[0]);
    }
}

#[test]
fn sizes_are_counted_as_documented() {
    let m = dance();
    let pca = fit(&m, Space::Expmap);
    let frames: usize = 160;
    let r = pca.compress(5, None).expect("valid").report;
    // 93 rotation channels and 3 root position channels in the CMU layout.
    assert_eq!(r.raw_bytes, frames * 93 * 4);
    assert_eq!(r.translation_bytes, frames * 3 * 4);
    assert_eq!(r.compressed_bytes, 4 * (93 * 5 + 93) + frames * 5 * 4);
    assert!((r.ratio - r.raw_bytes as f64 / r.compressed_bytes as f64).abs() < 1e-12);
    let q = pca.compress(5, Some(10)).expect("valid").report;
    assert_eq!(
        q.compressed_bytes,
        4 * (93 * 5 + 93) + (frames * 5 * 10).div_ceil(8) + 5 * 8
    );
}

#[test]
fn more_bits_give_smaller_errors() {
    let m = dance();
    let pca = fit(&m, Space::Expmap);
    let k = 20;
    let residual = |bits| pca.compress(k, bits).expect("valid").report.residual_rms;
    let (r4, r8, r16, rf) = (
        residual(Some(4)),
        residual(Some(8)),
        residual(Some(16)),
        residual(None),
    );
    assert!(
        r4 > r8 && r8 > r16 && r16 >= rf - 1e-9,
        "{r4} {r8} {r16} {rf}"
    );
}

#[test]
fn translations_are_kept_and_k_zero_is_the_mean_pose() {
    let m = dance();
    let pca = fit(&m, Space::Expmap);
    let c = pca.compress(0, None).expect("valid").clip;
    for f in 0..c.frame_count() {
        assert_eq!(c.frame(f).translations, m.clip.frame(f).translations);
        for (a, b) in c.frame(f).rotations.iter().zip(c.frame(0).rotations) {
            assert!(a.dot(*b).abs() > 1.0 - 1e-6);
        }
    }
}

#[test]
fn bad_requests_are_errors() {
    let m = dance();
    let pca = fit(&m, Space::Quat);
    assert!(matches!(
        pca.compress(125, None),
        Err(CompressionError::TooManyComponents {
            asked: 125,
            dims: 124,
            ..
        })
    ));
    assert_eq!(
        pca.compress(3, Some(0)).err(),
        Some(CompressionError::BadBits(0))
    );
    assert_eq!(
        pca.compress(3, Some(32)).err(),
        Some(CompressionError::BadBits(32))
    );
    assert_eq!(sweep_components(93).last(), Some(&93));
    assert!(sweep_components(93).windows(2).all(|w| w[0] < w[1]));
}

#[test]
fn a_fit_can_run_on_a_worker_thread() {
    // What the demo does when a refit would take longer than a frame: fit in the background,
    // send the result back.
    let m = dance();
    let (tx, rx) = std::sync::mpsc::channel();
    let (skeleton, clip) = (m.skeleton.clone(), m.clip.clone());
    std::thread::spawn(move || {
        let pca = Pca::fit(&skeleton, &clip, Space::Expmap, CM_PER_CMU_UNIT);
        tx.send(pca).expect("receiver alive");
    });
    let pca = rx.recv().expect("worker sends").expect("fits");
    let here = fit(&m, Space::Expmap);
    assert_eq!(
        pca.report(9, Some(8)).expect("valid"),
        here.report(9, Some(8)).expect("valid")
    );
    assert_eq!(
        pca.compress(9, None).expect("valid").clip,
        here.compress(9, None).expect("valid").clip
    );
}

#[test]
fn the_basis_spans_the_scatter_matrix_s_leading_eigenvectors() {
    // With fewer frames than numbers the fit takes Q times the eigenvectors of an F × F matrix
    // (Xᵀ = QR) rather than those of the D × D scatter XᵀX. Same subspaces either way: σᵢ² are
    // XᵀX's eigenvalues, and keeping k components leaves the residual of the best rank-k fit,
    // √(Σ_{i>k} λᵢ / (F·D)) (signs of components may differ, so compare these, not vectors).
    let m = dance();
    // 160 frames: more frames than numbers per frame (F > D); 20 frames: fewer (F < D).
    let short = Motion {
        clip: clip_frames(&m.skeleton, &m.clip, 0..20),
        skeleton: m.skeleton.clone(),
    };
    for (m, space) in [&m, &short]
        .into_iter()
        .flat_map(|m| SPACES.map(|space| (m, space)))
    {
        let pca = fit(m, space);
        let dims = space.dims();
        let frames = m.clip.frame_count();
        let mut x = nalgebra::DMatrix::<f64>::zeros(frames, pca.dims());
        for (j, &conv) in m.skeleton.joint_conventions().iter().enumerate() {
            let coords = encode(space, conv, &joint_rotations(&m.clip, j));
            for (f, row) in coords.chunks_exact(dims).enumerate() {
                for (c, &v) in row.iter().enumerate() {
                    x[(f, j * dims + c)] = v;
                }
            }
        }
        for mut col in x.column_iter_mut() {
            let mean = col.mean();
            col.add_scalar_mut(-mean);
        }
        let mut eigen: Vec<f64> = x
            .tr_mul(&x)
            .symmetric_eigenvalues()
            .iter()
            .copied()
            .collect();
        eigen.sort_by(|a, b| b.total_cmp(a));
        let s = pca.singular_values();
        assert_eq!(s.len(), frames.min(pca.dims()));
        for (i, (&s, &l)) in s.iter().zip(&eigen).enumerate() {
            assert!(
                (s * s - l).abs() < 1e-9 * eigen[0],
                "{space:?} σ{i}² {} vs λ {l}",
                s * s
            );
        }
        let scale = (frames * pca.dims()) as f64;
        for k in [0, 1, 2, 5, 10, 19, 20, 40, pca.dims() - 1] {
            let best = (eigen[k..].iter().map(|l| l.max(0.0)).sum::<f64>() / scale).sqrt();
            let got = pca.report(k, None).expect("valid k").residual_rms;
            // f32 storage of basis, mean and coefficients adds ~1e-7.
            assert!(
                (got - best).abs() < 1e-6,
                "{space:?} k {k}: {got} vs {best}"
            );
        }
    }
}

#[test]
fn one_and_two_frame_clips_fit() {
    // A T-pose file has one frame: fewer frames than numbers, and nothing but the mean.
    let m = dance();
    for frames in [1, 2] {
        let clip = clip_frames(&m.skeleton, &m.clip, 0..frames);
        for space in SPACES {
            let pca = Pca::fit(&m.skeleton, &clip, space, CM_PER_CMU_UNIT).expect("fits");
            assert_eq!(pca.singular_values().len(), frames);
            assert!(pca.singular_values().iter().all(|s| s.is_finite()));
            // Rank F - 1: k = F - 1 is already exact (a 2-frame coefficient is its min or max).
            for k in [frames - 1, frames, pca.dims()] {
                let r = pca.report(k, Some(8)).expect("valid k");
                assert!(
                    r.vertex_error.max_cm < 2e-3,
                    "{frames} {space:?} k {k}: {r:?}"
                );
            }
        }
    }
}
