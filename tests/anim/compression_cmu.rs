//! PCA compression of the real CMU dance (05_06): expmap against Euler (and quaternion) frame
//! vectors at equal k. Only what the data shows is asserted; the full tables are in
//! docs/smoothing.md (made with `kaiten compress --sweep`).

use crate::common;

use kaiten::anim::compression::{CompressionReport, Pca};
use kaiten::anim::curves::Space;
use kaiten::anim::measure::CM_PER_CMU_UNIT;
use kaiten::mocap::bvh;

#[test]
fn on_the_dance_expmap_frames_compress_better_than_euler_at_small_k() {
    let Some(dir) = common::data::mocap_dir() else {
        return;
    };
    let m = bvh::load(&dir.join("cmu_05_06_dance.bvh")).expect("the dance file reads");
    let sweep = |space: Space| -> Vec<CompressionReport> {
        let pca = Pca::fit(&m.skeleton, &m.clip, space, CM_PER_CMU_UNIT).expect("finite");
        pca.sweep(&[1, 2, 16, pca.dims()], None).expect("valid ks")
    };
    let (euler, expmap) = (sweep(Space::EulerUnwrapped), sweep(Space::Expmap));
    for (e, x) in euler.iter().zip(&expmap) {
        eprintln!(
            "k {:>3}: ratio {:.2}:1, vertex RMS/p99/max cm: euler {:.2}/{:.2}/{:.1}, expmap {:.2}/{:.2}/{:.1}",
            e.components,
            e.ratio,
            e.vertex_error.rms_cm,
            e.vertex_error.p99_cm,
            e.vertex_error.max_cm,
            x.vertex_error.rms_cm,
            x.vertex_error.p99_cm,
            x.vertex_error.max_cm
        );
        // Same number of floats per joint, so the same size at equal k.
        assert_eq!(e.compressed_bytes, x.compressed_bytes);
    }
    // Measured at k = 1 and 2: expmap RMS 50 and 39 cm, Euler 72 and 57 cm (p99 131/122 vs
    // 169/149). From k ≈ 4 on the two trade places from one k to the next.
    for i in 0..2 {
        assert!(
            expmap[i].vertex_error.rms_cm < 0.8 * euler[i].vertex_error.rms_cm,
            "k {}: {:?} vs {:?}",
            expmap[i].components,
            expmap[i].vertex_error,
            euler[i].vertex_error
        );
        assert!(expmap[i].vertex_error.p99_cm < euler[i].vertex_error.p99_cm);
    }
    // At k = 16 neither is more than 10 % better in RMS; at full rank both are exact.
    let (e16, x16) = (euler[2].vertex_error.rms_cm, expmap[2].vertex_error.rms_cm);
    assert!((x16 / e16 - 1.0).abs() < 0.1, "{e16} vs {x16}");
    assert!(euler[3].vertex_error.max_cm < 2e-3 && expmap[3].vertex_error.max_cm < 2e-3);
}
