//! Smoothing on the real CMU dance (05_06: cartwheel-like start, pirouettes): expmap (Lee & Shin)
//! against Euler filtering at equal smoothing. Only what the data shows is asserted; the full
//! tables are in docs/smoothing.md (made with `kaiten smooth`).

use crate::common;

use kaiten::anim::curves::Space;
use kaiten::anim::measure::CM_PER_CMU_UNIT;
use kaiten::anim::smoothing::{Filter, Kernel, SmoothingReadout, SmoothingSession};
use kaiten::mocap::bvh;

fn readouts(noise_deg: f64, sigma_frames: f64, seed: u64) -> Option<Vec<SmoothingReadout>> {
    let dir = common::data::mocap_dir()?;
    let m = bvh::load(&dir.join("cmu_05_06_dance.bvh")).expect("the dance file reads");
    let session = SmoothingSession::new(&m.skeleton, &m.clip, noise_deg, seed, CM_PER_CMU_UNIT);
    let filter = Filter {
        kernel: Kernel::Gaussian,
        sigma_frames,
    };
    let out: Vec<SmoothingReadout> = Space::ALL
        .iter()
        .map(|&s| session.run(s, filter).readout)
        .collect();
    for r in &out {
        eprintln!(
            "noise {noise_deg} sigma {sigma_frames} seed {seed} {:<16} RMS {:.3} max {:.2} cm",
            r.space.name(),
            r.error.rms_cm,
            r.error.max_cm
        );
    }
    Some(out)
}

#[test]
fn on_the_dance_expmap_filtering_beats_euler_filtering_at_equal_smoothing() {
    for (noise, sigma, seed) in [(0.0, 2.0, 0), (2.0, 3.0, 1)] {
        let Some(r) = readouts(noise, sigma, seed) else {
            return;
        };
        let [euler, unwrapped, expmap, quat] = [0, 1, 2, 3].map(|i| r[i].error);
        // Measured: raw Euler ~15-19 cm RMS (spins wrap), unwrapped Euler 2.6-3.7 cm, expmap
        // 0.7-2.0 cm, quaternion components within a few per cent of expmap.
        assert!(expmap.rms_cm < 0.2 * euler.rms_cm, "{r:?}");
        assert!(expmap.rms_cm < 0.75 * unwrapped.rms_cm, "{r:?}");
        assert!((quat.rms_cm / expmap.rms_cm - 1.0).abs() < 0.1, "{r:?}");
        if noise > 0.0 {
            assert!(expmap.rms_cm < 0.5 * r[2].noisy_error.rms_cm, "{r:?}");
        }
    }
}

#[test]
fn rebuilt_channels_follow_each_joints_own_order() {
    // The 3ds Max walk mixes ZYX (legs, spine) and ZXY (arms) channel orders.
    let Some(dir) = common::data::mocap_dir() else {
        return;
    };
    let m = bvh::load(&dir.join("cmu_131_01_walk_3dsmax.bvh")).expect("the walk reads");
    let clip = kaiten::anim::curves::clip_frames(&m.skeleton, &m.clip, 0..200);
    let session = SmoothingSession::new(&m.skeleton, &clip, 2.0, 4, CM_PER_CMU_UNIT);
    let out = session
        .run(
            Space::Expmap,
            Filter {
                kernel: Kernel::Box,
                sigma_frames: 2.0,
            },
        )
        .clip;
    let channels: Vec<f64> = out.all_channels().iter().map(|&v| f64::from(v)).collect();
    let rebuilt = kaiten::mocap::Clip::from_channels(&m.skeleton, out.frame_time_secs(), &channels)
        .expect("the file's layout");
    for f in 0..out.frame_count() {
        for (a, b) in out
            .frame(f)
            .rotations
            .iter()
            .zip(rebuilt.frame(f).rotations)
        {
            assert!(a.angle_between(*b) < 1e-3, "frame {f}");
        }
    }
}
