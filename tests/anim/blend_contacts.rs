//! Contact detection and alignment on a real capture (CMU 131_01 walk): planted feet, so the
//! walk must yield a regular gait cycle.

use kaiten::anim::blend_space::{Alignment, Sequence};
use kaiten::mocap::{bvh, procedural};

use crate::common;

#[test]
fn a_captured_walk_aligns_by_foot_contacts() {
    let Some(dir) = common::data::mocap_dir() else {
        return;
    };
    let motion = bvh::load(&dir.join("cmu_131_01_walk_3dsmax.bvh")).expect("readable BVH");
    let s = Sequence::new("cmu 131_01", motion, f64::from(procedural::UNIT_METRES));
    let Some(Alignment::FootContacts {
        left_secs,
        right_secs,
        next_left_secs,
    }) = s.gait_cycle
    else {
        panic!("no gait cycle found: {:?}", s.gait_cycle);
    };
    let cycle = next_left_secs - left_secs;
    println!(
        "cmu 131_01: speed {:.2} m/s, turn {:.1}°/s, cycle {left_secs:.3}..{right_secs:.3}..{next_left_secs:.3} s",
        s.features.mean_speed_mps, s.features.turn_rate_deg_per_sec
    );
    // A human gait cycle lasts about 0.9–1.4 s, its halves nearly equal.
    assert!((0.8..1.6).contains(&cycle), "{cycle}");
    let half = (right_secs - left_secs) / cycle;
    assert!((0.4..0.6).contains(&half), "{half}");
}
