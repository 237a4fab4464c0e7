//! The claims of the talk's first part (representations): composition, the expmap-addition
//! error, interpolation, blending N orientations, gimbal lock.

use super::ids;
use super::text::TEXT;
use super::{
    ClaimRow, Figure, FigureKind, Series, Sweep, Verdict, count, figure, fill, first_crossing, say,
    shown, threshold,
};
use crate::anim::curves::joint_rotations;
use crate::anim::ik::left_jacobian;
use crate::mocap::{Channel, Motion};
use crate::rotation::average::{
    AverageError, PRESET_CENTRAL, PRESET_CLOSE, PRESET_MODERATE, PRESET_SPREAD, PRESETS,
    karcher_mean, log_space_mean, markley_mean, weighted_nlerp,
};
use crate::rotation::euler::LOCK_WARN_DEG;
use crate::rotation::interpolate::{
    angular_speeds, euler_keys, expmap_add, expmap_add_error, lerp_euler, lerp_expmap,
    max_distance_to_arc,
};
use crate::rotation::quat::{LogQuat, angle_between, nlerp, slerp};
use crate::rotation::{Axis, AxisAngle, EulerConvention, RotVec};
use crate::text::{Message, Tr};
use glam::{DMat3, DQuat, DVec3};
use std::f64::consts::FRAC_PI_2;

/// The composition demo's pair: this many degrees about X, then about Y.
const COMPOSITION_ANGLE_DEG: f64 = 75.0;
/// Order matters when the two orders differ by more than this (degrees).
const ORDER_GAP_MIN_DEG: f64 = 1e-6;
/// Order-free when the two orders differ by at most this (degrees): round-off.
const ORDER_FREE_MAX_DEG: f64 = 1e-9;
/// Points of the expmap-addition sweep over 0°–180° (the composition demo's plot).
const ADD_SWEEP_SAMPLES: usize = 90;
/// The error "vanishes" at 0° when it is at most this (degrees).
const VANISH_MAX_DEG: f64 = 1e-9;
/// The interpolation demo's keys, intrinsic XYZ degrees, and its convention.
const INTERPOLATION_KEYS_XYZ_DEG: [[f64; 3]; 2] = [[-30.0, 40.0, 10.0], [140.0, 0.0, -140.0]];
const XYZ: EulerConvention = EulerConvention::intrinsic([Axis::X, Axis::Y, Axis::Z]);
/// Steps of the speed measurement (the interpolation demo's speed plot).
const SPEED_STEPS: usize = 96;
/// Samples of t where the distance from the arc is measured on the demo's keys (the
/// interpolation demo's readouts) and between two keys of the clip.
const ARC_SAMPLES: usize = 64;
const CLIP_ARC_SAMPLES: usize = 4;
/// Keys this far apart on the clip (seconds): an animator's key every quarter second.
const CLIP_KEY_SECS: f64 = 0.25;
/// Constant speed: (max − min) / mean of the speeds at most this (percent).
const CONSTANT_SPEED_MAX_PCT: f64 = 1e-6;
/// A path leaves the arc when it is farther than this from it (degrees).
const OFF_ARC_MIN_DEG: f64 = 0.01;
/// Two blend errors within this (degrees) are a tie.
const BLEND_TIE_DEG: f64 = 1e-9;
/// Steps of the spread sweep of the widely spread preset.
const SPREAD_SWEEP_STEPS: usize = 40;
/// Frames of the clip blended per joint, as fractions of its length.
const CLIP_BLEND_FRACTIONS: [f64; 4] = [0.0, 0.25, 0.5, 0.75];
/// At gimbal lock the first and third turning axes are at most this far apart (degrees): the
/// finite-difference axes agree to about 1e-5°.
const LOCKED_MAX_DEG: f64 = 1e-3;
/// Expmap keeps full rank when the smallest singular value of its rate map is at least this.
const FULL_RANK_MIN_SIGMA: f64 = 0.1;

/// The rows of the first part, in the talk's order.
pub fn rows(motion: &Motion, each: &mut dyn FnMut(&ClaimRow)) -> Vec<ClaimRow> {
    vec![
        super::seen(each, composition()),
        super::seen(each, expmap_addition()),
        super::seen(each, slerp_speed()),
        super::seen(each, euler_arc(motion)),
        super::seen(each, blend(motion, RoughBlend::Matrix)),
        super::seen(each, blend(motion, RoughBlend::Quaternion)),
        super::seen(each, blend(motion, RoughBlend::ExpmapAboutIdentity)),
        super::seen(each, gimbal_lock(motion)),
    ]
}

/// A figure that depends on the clip's Euler channel order.
fn order_figure(id: &'static str, name: Tr, value: f64, unit: &'static str) -> Figure {
    Figure {
        kind: FigureKind::ChannelOrder,
        ..figure(id, name, value, unit)
    }
}

/// `angle_deg` about `axis`, built as the composition demo builds its rotations.
fn about(axis: DVec3, angle_deg: f64) -> DQuat {
    AxisAngle::from_deg(axis, angle_deg)
        .map(AxisAngle::to_quat)
        .unwrap_or(DQuat::IDENTITY)
}

fn composition() -> ClaimRow {
    let q0 = about(DVec3::X, COMPOSITION_ANGLE_DEG);
    let q1 = about(DVec3::Y, COMPOSITION_ANGLE_DEG);
    let (m0, m1) = (DMat3::from_quat(q0), DMat3::from_quat(q1));
    let matrix_gap =
        angle_between(DQuat::from_mat3(&(m0 * m1)), DQuat::from_mat3(&(m1 * m0))).to_degrees();
    let quat_gap = angle_between(q0 * q1, q1 * q0).to_degrees();
    let sum_gap = angle_between(expmap_add(q0, q1), expmap_add(q1, q0)).to_degrees();
    let holds = matrix_gap > ORDER_GAP_MIN_DEG
        && quat_gap > ORDER_GAP_MIN_DEG
        && sum_gap <= ORDER_FREE_MAX_DEG;
    let values = [("gap", shown(quat_gap)), ("sum_gap", shown(sum_gap))];
    ClaimRow {
        id: ids::COMPOSITION_ORDER,
        claim: TEXT.composition_claim,
        input: TEXT.composition_input.get().to_string(),
        figures: vec![
            figure("matrix-order-gap", TEXT.matrix_order_gap, matrix_gap, "°"),
            figure("quat-order-gap", TEXT.quat_order_gap, quat_gap, "°"),
            figure("sum-order-gap", TEXT.sum_order_gap, sum_gap, "°"),
        ],
        thresholds: vec![
            threshold(TEXT.order_matters_above, ORDER_GAP_MIN_DEG, "°"),
            threshold(TEXT.order_free_below, ORDER_FREE_MAX_DEG, "°"),
        ],
        verdict: if holds {
            Verdict::Holds
        } else {
            Verdict::DoesNotHold
        },
        why: if holds {
            say(TEXT.composition_why_holds, &values)
        } else {
            say(TEXT.composition_why_not, &values)
        },
        sweep: None,
    }
}

/// The expmap-addition error (degrees) with both rotations of the composition pair at
/// `angle_deg`.
fn addition_error_deg(angle_deg: f64) -> f64 {
    expmap_add_error(about(DVec3::X, angle_deg), about(DVec3::Y, angle_deg)).to_degrees()
}

fn expmap_addition() -> ClaimRow {
    let points: Vec<[f64; 2]> = (0..=ADD_SWEEP_SAMPLES)
        .map(|i| {
            let x = 180.0 * i as f64 / ADD_SWEEP_SAMPLES as f64;
            [x, addition_error_deg(x)]
        })
        .collect();
    // The last angle up to which every step increases the error.
    let grows_up_to = points
        .windows(2)
        .find(|w| w[1][1] <= w[0][1])
        .map_or(180.0, |w| w[0][0]);
    let (at0, at1, at2) = (
        addition_error_deg(0.0),
        addition_error_deg(1.0),
        addition_error_deg(2.0),
    );
    let at75 = addition_error_deg(COMPOSITION_ANGLE_DEG);
    let exponent = (at2 / at1).log2();
    let vanishes = at0 <= VANISH_MAX_DEG;
    let verdict = match (vanishes, grows_up_to >= 180.0) {
        (true, true) => Verdict::Holds,
        (true, false) => Verdict::Conditional,
        (false, _) => Verdict::DoesNotHold,
    };
    let values = [
        ("exponent", shown(exponent)),
        ("at75", shown(at75)),
        ("up_to", shown(grows_up_to)),
        ("at0", shown(at0)),
    ];
    ClaimRow {
        id: ids::EXPMAP_ADDITION_ERROR,
        claim: TEXT.expmap_add_claim,
        input: TEXT.expmap_add_input.get().to_string(),
        figures: vec![
            figure("error-at-0", TEXT.add_error_at_0, at0, "°"),
            figure("error-at-1", TEXT.add_error_at_1, at1, "°"),
            figure("error-at-75", TEXT.add_error_at_75, at75, "°"),
            figure("growth-exponent", TEXT.add_error_exponent, exponent, ""),
            figure("grows-up-to", TEXT.add_grows_up_to, grows_up_to, "°"),
        ],
        thresholds: vec![
            threshold(TEXT.vanishes_below, VANISH_MAX_DEG, "°"),
            threshold(TEXT.add_grows_up_to, 180.0, "°"),
        ],
        verdict,
        why: match verdict {
            Verdict::Holds => say(TEXT.expmap_add_why_holds, &values),
            Verdict::Conditional => say(TEXT.expmap_add_why_conditional, &values),
            Verdict::DoesNotHold => say(TEXT.expmap_add_why_not, &values),
        },
        sweep: Some(Sweep {
            x: TEXT.add_sweep_x,
            x_unit: "°",
            y_unit: "°",
            series: vec![Series {
                name: TEXT.add_sweep_error,
                points,
            }],
            crossover: None,
        }),
    }
}

/// The interpolation demo's two keys.
fn interpolation_keys() -> [DQuat; 2] {
    INTERPOLATION_KEYS_XYZ_DEG.map(|deg| XYZ.to_quat(DVec3::from_array(deg).map(f64::to_radians)))
}

/// (max − min) / mean of a path's angular speeds, in percent.
fn speed_spread_pct(path: impl Fn(f64) -> DQuat) -> f64 {
    let speeds: Vec<f64> = angular_speeds(path, SPEED_STEPS)
        .iter()
        .map(|p| p[1])
        .collect();
    let max = speeds.iter().copied().fold(f64::MIN, f64::max);
    let min = speeds.iter().copied().fold(f64::MAX, f64::min);
    let mean = speeds.iter().sum::<f64>() / speeds.len() as f64;
    100.0 * (max - min) / mean
}

fn slerp_speed() -> ClaimRow {
    let [a, b] = interpolation_keys();
    let [ea, eb] = euler_keys(XYZ, a, b);
    let slerp_pct = speed_spread_pct(|t| slerp(a, b, t));
    let others = [
        speed_spread_pct(|t| nlerp(a, b, t)),
        speed_spread_pct(|t| lerp_euler(XYZ, ea, eb, t)),
        speed_spread_pct(|t| lerp_expmap(a, b, t)),
    ];
    let least = others.iter().copied().fold(f64::MAX, f64::min);
    let holds = slerp_pct <= CONSTANT_SPEED_MAX_PCT && least > CONSTANT_SPEED_MAX_PCT;
    let values = [("slerp", shown(slerp_pct)), ("least", shown(least))];
    ClaimRow {
        id: ids::SLERP_CONSTANT_SPEED,
        claim: TEXT.slerp_claim,
        input: TEXT.interpolation_input.get().to_string(),
        figures: vec![
            figure(
                "slerp-speed-spread",
                TEXT.speed_spread_slerp,
                slerp_pct,
                "%",
            ),
            figure(
                "nlerp-speed-spread",
                TEXT.speed_spread_nlerp,
                others[0],
                "%",
            ),
            figure(
                "linear-euler-speed-spread",
                TEXT.speed_spread_euler,
                others[1],
                "%",
            ),
            figure(
                "linear-expmap-speed-spread",
                TEXT.speed_spread_expmap,
                others[2],
                "%",
            ),
        ],
        thresholds: vec![threshold(
            TEXT.constant_speed_below,
            CONSTANT_SPEED_MAX_PCT,
            "%",
        )],
        verdict: if holds {
            Verdict::Holds
        } else {
            Verdict::DoesNotHold
        },
        why: if holds {
            say(TEXT.slerp_why_holds, &values)
        } else {
            say(TEXT.slerp_why_not, &values)
        },
        sweep: None,
    }
}

/// Frames between two keys of the clip ([`CLIP_KEY_SECS`]), at least 1.
fn clip_key_step(motion: &Motion) -> usize {
    let dt = f64::from(motion.clip.frame_time_secs());
    ((CLIP_KEY_SECS / dt).round() as usize).max(1)
}

/// The largest distance from the slerp arc (degrees) of linear Euler interpolation between
/// keys [`clip_key_step`] frames apart, over every joint of the clip in its own convention.
fn clip_euler_off_arc_deg(motion: &Motion) -> f64 {
    let step = clip_key_step(motion);
    let n = motion.clip.frame_count();
    let mut worst: f64 = 0.0;
    for j in 0..motion.skeleton.joint_count() {
        let conv = motion.skeleton.joint_convention(j);
        let rotations = joint_rotations(&motion.clip, j);
        for f in (0..n.saturating_sub(step)).step_by(step) {
            let (a, b) = (rotations[f], rotations[f + step]);
            let [ea, eb] = euler_keys(conv, a, b);
            let off = max_distance_to_arc(|t| lerp_euler(conv, ea, eb, t), a, b, CLIP_ARC_SAMPLES);
            worst = worst.max(off);
        }
    }
    worst.to_degrees()
}

fn euler_arc(motion: &Motion) -> ClaimRow {
    let [a, b] = interpolation_keys();
    let [ea, eb] = euler_keys(XYZ, a, b);
    let off =
        |path: &dyn Fn(f64) -> DQuat| max_distance_to_arc(path, a, b, ARC_SAMPLES).to_degrees();
    let euler = off(&|t| lerp_euler(XYZ, ea, eb, t));
    let expmap = off(&|t| lerp_expmap(a, b, t));
    let nlerp_off = off(&|t| nlerp(a, b, t));
    let clip = clip_euler_off_arc_deg(motion);
    let verdict = match (euler > OFF_ARC_MIN_DEG, clip > OFF_ARC_MIN_DEG) {
        (true, true) => Verdict::Holds,
        (true, false) => Verdict::Conditional,
        (false, _) => Verdict::DoesNotHold,
    };
    let values = [("demo", shown(euler)), ("clip", shown(clip))];
    let key_secs = clip_key_step(motion) as f64 * f64::from(motion.clip.frame_time_secs());
    ClaimRow {
        id: ids::EULER_LEAVES_ARC,
        claim: TEXT.euler_arc_claim,
        input: fill(TEXT.euler_arc_input, &[("key_secs", shown(key_secs))]),
        figures: vec![
            figure("linear-euler-off-path", TEXT.euler_off_arc, euler, "°"),
            figure("linear-expmap-off-path", TEXT.expmap_off_arc, expmap, "°"),
            figure("nlerp-off-path", TEXT.nlerp_off_arc, nlerp_off, "°"),
            order_figure(
                "clip-linear-euler-off-path",
                TEXT.clip_euler_off_arc,
                clip,
                "°",
            ),
        ],
        thresholds: vec![threshold(TEXT.leaves_arc_above, OFF_ARC_MIN_DEG, "°")],
        verdict,
        why: match verdict {
            Verdict::Holds => say(TEXT.euler_arc_why_holds, &values),
            Verdict::Conditional => say(TEXT.euler_arc_why_conditional, &values),
            Verdict::DoesNotHold => say(TEXT.euler_arc_why_not, &values),
        },
        sweep: None,
    }
}

/// The rough blends the talk names beside its own.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum RoughBlend {
    /// Σ wᵢRᵢ projected to the nearest rotation: the chordal L2 mean, which Markley's
    /// eigenvector gives ([`markley_mean`]; a test checks it against the SVD projection).
    Matrix,
    /// Σ wᵢqᵢ over aligned hemispheres, normalised ([`weighted_nlerp`]).
    Quaternion,
    /// exp(Σ wᵢ log qᵢ), i.e. the log-space form about the identity.
    ExpmapAboutIdentity,
}

impl RoughBlend {
    fn blend(self, qs: &[DQuat], w: &[f64]) -> Result<DQuat, AverageError> {
        match self {
            RoughBlend::Matrix => markley_mean(qs, w),
            RoughBlend::Quaternion => weighted_nlerp(qs, w),
            RoughBlend::ExpmapAboutIdentity => log_space_mean(DQuat::IDENTITY, qs, w),
        }
    }
}

/// Errors (degrees) from the Karcher mean of the talk's blend about the first key and of the
/// rough blend.
fn blend_errors(rough: RoughBlend, qs: &[DQuat], w: &[f64]) -> Result<(f64, f64), AverageError> {
    let karcher = karcher_mean(qs, w)?.mean;
    let talk = log_space_mean(qs[0], qs, w)?;
    let other = rough.blend(qs, w)?;
    Ok((
        angle_between(talk, karcher).to_degrees(),
        angle_between(other, karcher).to_degrees(),
    ))
}

/// The frames of the clip each joint blends ([`CLIP_BLEND_FRACTIONS`] of its length).
fn clip_blend_frames(motion: &Motion) -> Vec<usize> {
    let n = motion.clip.frame_count();
    let mut frames: Vec<usize> = CLIP_BLEND_FRACTIONS
        .iter()
        .map(|f| ((f * n as f64) as usize).min(n - 1))
        .collect();
    frames.dedup();
    frames
}

/// Per joint of the clip whose keys differ, the two errors of [`blend_errors`].
fn clip_blend_errors(motion: &Motion, rough: RoughBlend) -> Vec<(f64, f64)> {
    let frames = clip_blend_frames(motion);
    let w = vec![1.0; frames.len()];
    (0..motion.skeleton.joint_count())
        .filter_map(|j| {
            let all = joint_rotations(&motion.clip, j);
            let qs: Vec<DQuat> = frames.iter().map(|&f| all[f]).collect();
            let moves = qs.iter().any(|q| angle_between(*q, qs[0]) > 1e-9);
            moves.then(|| blend_errors(rough, &qs, &w).ok()).flatten()
        })
        .collect()
}

fn blend(motion: &Motion, rough: RoughBlend) -> ClaimRow {
    let (id, claim) = match rough {
        RoughBlend::Matrix => (ids::BLEND_VS_MATRIX_SUM, TEXT.blend_matrix_claim),
        RoughBlend::Quaternion => (ids::BLEND_VS_QUATERNION_SUM, TEXT.blend_quat_claim),
        RoughBlend::ExpmapAboutIdentity => (ids::BLEND_VS_EXPMAP_SUM, TEXT.blend_expmap_claim),
    };
    let preset = |i: usize| {
        let (qs, w) = PRESETS[i].keys_and_weights();
        blend_errors(rough, &qs, &w).unwrap_or((f64::NAN, f64::NAN))
    };
    let (central, moderate, close, spread) = (
        preset(PRESET_CENTRAL),
        preset(PRESET_MODERATE),
        preset(PRESET_CLOSE),
        preset(PRESET_SPREAD),
    );
    let joints = clip_blend_errors(motion, rough);
    let talk_wins = joints
        .iter()
        .filter(|(t, r)| *t < r - BLEND_TIE_DEG)
        .count();
    let rough_wins = joints
        .iter()
        .filter(|(t, r)| *r < t - BLEND_TIE_DEG)
        .count();
    let worst = |pick: fn(&(f64, f64)) -> f64| joints.iter().map(pick).fold(0.0, f64::max);
    let (talk_max, rough_max) = (worst(|e| e.0), worst(|e| e.1));

    // The widely spread preset, each key's rotation from key 1 (the identity) scaled by s.
    let (qs, w) = PRESETS[PRESET_SPREAD].keys_and_weights();
    let (mut talk_curve, mut rough_curve) = (Vec::new(), Vec::new());
    for i in 1..=SPREAD_SWEEP_STEPS {
        let s = i as f64 / SPREAD_SWEEP_STEPS as f64;
        let scaled: Vec<DQuat> = qs
            .iter()
            .map(|q| LogQuat(LogQuat::from_orientation(*q).0 * s).to_quat())
            .collect();
        let spread_deg = scaled
            .iter()
            .map(|q| angle_between(scaled[0], *q).to_degrees())
            .fold(0.0, f64::max);
        if let Ok((t, r)) = blend_errors(rough, &scaled, &w) {
            talk_curve.push([spread_deg, t]);
            rough_curve.push([spread_deg, r]);
        }
    }
    let crossover = first_crossing(&talk_curve, &rough_curve, BLEND_TIE_DEG);

    let presets = [
        (central, TEXT.blend_where_central),
        (spread, TEXT.blend_where_spread),
        (moderate, TEXT.blend_where_moderate),
        (close, TEXT.blend_where_close),
    ];
    let presets_talk_better = presets
        .iter()
        .filter(|(e, _)| e.0 < e.1 - BLEND_TIE_DEG)
        .count();
    // Where the rough blend is closer: the presets in one phrase, then the clip's joints.
    let rough_presets: Vec<Message> = presets
        .iter()
        .filter(|(e, _)| e.1 < e.0 - BLEND_TIE_DEG)
        .map(|(_, name)| name.msg())
        .collect();
    let mut rough_better: Vec<Message> = Vec::new();
    if !rough_presets.is_empty() {
        let phrase = if rough_presets.len() == 1 {
            TEXT.blend_where_preset
        } else {
            TEXT.blend_where_presets
        };
        rough_better.push(phrase.msg().with_list("names", rough_presets));
    }
    if rough_wins > 0 {
        rough_better.push(TEXT.blend_where_joints.msg().with("n", rough_wins));
    }
    let verdict = if presets_talk_better == 0 && talk_wins == 0 {
        Verdict::DoesNotHold
    } else if rough_better.is_empty() {
        Verdict::Holds
    } else {
        Verdict::Conditional
    };
    let presets_tie = presets
        .iter()
        .all(|(e, _)| (e.0 - e.1).abs() <= BLEND_TIE_DEG);
    let crossover_text = crossover.map_or(Message::empty(), |a| {
        TEXT.blend_crossover.msg().with("angle", shown(a))
    });
    let values = [
        ("talk_wins", talk_wins.to_string()),
        ("presets", presets_talk_better.to_string()),
    ];
    let note = if presets_tie {
        TEXT.blend_where_equal.msg()
    } else {
        Message::empty()
    };
    let why = |text: Tr| {
        say(text, &values)
            .with_list("where", rough_better.clone())
            .with_msg("crossover", crossover_text.clone())
            .with_msg("note", note.clone())
    };
    let frames: Vec<String> = clip_blend_frames(motion)
        .iter()
        .map(usize::to_string)
        .collect();
    ClaimRow {
        id,
        claim,
        input: fill(TEXT.blend_input, &[("frames", frames.join(", "))]),
        figures: vec![
            figure("talk-central", TEXT.talk_central, central.0, "°"),
            figure("rough-central", TEXT.rough_central, central.1, "°"),
            figure("talk-spread", TEXT.talk_spread, spread.0, "°"),
            figure("rough-spread", TEXT.rough_spread, spread.1, "°"),
            figure("talk-moderate", TEXT.talk_moderate, moderate.0, "°"),
            figure("rough-moderate", TEXT.rough_moderate, moderate.1, "°"),
            figure("talk-clip-max", TEXT.talk_clip_max, talk_max, "°"),
            figure("rough-clip-max", TEXT.rough_clip_max, rough_max, "°"),
            count("talk-closer-joints", TEXT.talk_wins_joints, talk_wins),
            count("rough-closer-joints", TEXT.rough_wins_joints, rough_wins),
        ],
        thresholds: vec![threshold(TEXT.tie_below, BLEND_TIE_DEG, "°")],
        verdict,
        why: match verdict {
            Verdict::Holds => why(TEXT.blend_why_holds),
            Verdict::Conditional => why(TEXT.blend_why_conditional),
            Verdict::DoesNotHold => why(TEXT.blend_why_not),
        },
        sweep: Some(Sweep {
            x: TEXT.blend_sweep_x,
            x_unit: "°",
            y_unit: "°",
            series: vec![
                Series {
                    name: TEXT.blend_sweep_talk,
                    points: talk_curve,
                },
                Series {
                    name: TEXT.blend_sweep_rough,
                    points: rough_curve,
                },
            ],
            crossover,
        }),
    }
}

/// Angles (radians) at the lock of `conv`: the middle angle where the outer axes line up, the
/// outer ones arbitrary.
fn lock_angles(conv: EulerConvention) -> DVec3 {
    let middle = if conv.is_proper() { 0.0 } else { FRAC_PI_2 };
    DVec3::new(0.4, middle, -0.7)
}

/// The smallest singular value of expmap's rate map (the left Jacobian) at `q`.
fn expmap_sigma_min(q: DQuat) -> f64 {
    let m = left_jacobian(RotVec::from_quat(q).0);
    let cols = [m.x_axis, m.y_axis, m.z_axis];
    let n = nalgebra::Matrix3::from_fn(|r, c| cols[c][r]);
    n.singular_values().min()
}

/// Over every joint-frame of the clip with three rotation channels, in its own convention:
/// the smallest angle between the first and third turning axes (degrees), and the percentage
/// below [`LOCK_WARN_DEG`].
fn clip_lock_approach(motion: &Motion) -> (f64, f64) {
    let skel = &motion.skeleton;
    let (mut closest, mut near, mut total) = (90.0f64, 0usize, 0usize);
    for (j, joint) in skel.joints.iter().enumerate() {
        let rotations = joint
            .channels
            .iter()
            .filter(|c| matches!(c, Channel::Rotation(_)))
            .count();
        if rotations != 3 {
            continue;
        }
        let conv = skel.joint_convention(j);
        for q in joint_rotations(&motion.clip, j) {
            let apart = conv.outer_axes_angle_deg(conv.extract(q).angles);
            closest = closest.min(apart);
            near += usize::from(apart < LOCK_WARN_DEG);
            total += 1;
        }
    }
    (closest, 100.0 * near as f64 / total.max(1) as f64)
}

fn gimbal_lock(motion: &Motion) -> ClaimRow {
    let (mut axes_apart, mut sigma): (f64, f64) = (0.0, f64::MAX);
    for conv in EulerConvention::ALL {
        let angles = lock_angles(conv);
        axes_apart = axes_apart.max(conv.outer_axes_angle_deg(angles));
        sigma = sigma.min(expmap_sigma_min(conv.to_quat(angles)));
    }
    let (closest, near_pct) = clip_lock_approach(motion);
    let holds = axes_apart <= LOCKED_MAX_DEG && sigma >= FULL_RANK_MIN_SIGMA;
    let values = [
        ("sigma", shown(sigma)),
        ("closest", shown(closest)),
        ("axes", shown(axes_apart)),
    ];
    ClaimRow {
        id: ids::GIMBAL_LOCK,
        claim: TEXT.gimbal_claim,
        input: TEXT.gimbal_input.get().to_string(),
        figures: vec![
            figure(
                "euler-axes-apart-at-lock",
                TEXT.gimbal_outer_axes,
                axes_apart,
                "°",
            ),
            figure(
                "expmap-smallest-singular-value",
                TEXT.gimbal_expmap_sigma,
                sigma,
                "",
            ),
            order_figure(
                "clip-closest-to-lock",
                TEXT.gimbal_clip_closest,
                closest,
                "°",
            ),
            order_figure("clip-near-lock", TEXT.gimbal_clip_near, near_pct, "%"),
        ],
        thresholds: vec![
            threshold(TEXT.locked_below, LOCKED_MAX_DEG, "°"),
            threshold(TEXT.full_rank_above, FULL_RANK_MIN_SIGMA, ""),
            threshold(TEXT.near_lock_below, LOCK_WARN_DEG, "°"),
        ],
        verdict: if holds {
            Verdict::Holds
        } else {
            Verdict::DoesNotHold
        },
        why: if holds {
            say(TEXT.gimbal_why_holds, &values)
        } else {
            say(TEXT.gimbal_why_not, &values)
        },
        sweep: None,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The matrix row's rough blend is the weighted matrix sum projected to the nearest
    /// rotation (polar decomposition by SVD, computed here independently).
    #[test]
    fn the_matrix_blend_is_the_projected_matrix_sum() {
        for preset in &PRESETS {
            let (qs, w) = preset.keys_and_weights();
            let total: f64 = w.iter().sum();
            let sum = qs
                .iter()
                .zip(&w)
                .fold(nalgebra::Matrix3::zeros(), |acc, (q, w)| {
                    let m = DMat3::from_quat(*q);
                    let cols = [m.x_axis, m.y_axis, m.z_axis];
                    acc + nalgebra::Matrix3::from_fn(|r, c| cols[c][r]) * (*w / total)
                });
            let svd = sum.svd(true, true);
            let (u, v_t) = (svd.u.expect("u"), svd.v_t.expect("v"));
            let mut r = u * v_t;
            if r.determinant() < 0.0 {
                let mut u = u;
                u.column_mut(2).neg_mut();
                r = u * v_t;
            }
            let projected = DQuat::from_mat3(&DMat3::from_cols_array(&[
                r[(0, 0)],
                r[(1, 0)],
                r[(2, 0)],
                r[(0, 1)],
                r[(1, 1)],
                r[(2, 1)],
                r[(0, 2)],
                r[(1, 2)],
                r[(2, 2)],
            ]));
            let blend = RoughBlend::Matrix.blend(&qs, &w).expect("blend");
            assert!(angle_between(blend, projected) < 1e-9, "{}", preset.name);
        }
    }

    /// The expmap-addition error near 0 is the BCH term: |a × b| / 2 for rotation vectors a, b.
    #[test]
    fn the_addition_error_near_zero_is_the_bch_term() {
        let a = 1f64.to_radians();
        let bch = (a * a / 2.0).to_degrees();
        let got = addition_error_deg(1.0);
        assert!((got - bch).abs() < 1e-3 * bch, "{got} vs {bch}");
    }

    #[test]
    fn a_crossing_is_found_between_samples_and_only_above_the_margin() {
        let a = [[0.0, 0.0], [1.0, 1.0], [2.0, 3.0]];
        let b = [[0.0, 1.0], [1.0, 1.0], [2.0, 1.0]];
        assert_eq!(first_crossing(&a, &b, 0.0), Some(1.0));
        assert_eq!(first_crossing(&a, &b, 1.0), Some(1.5));
        assert_eq!(first_crossing(&a, &b, 5.0), None);
    }

    #[test]
    fn text_fills_its_placeholders() {
        assert_eq!(
            fill(TEXT.not_measured, &[("error", "no file".into())]),
            "Not measured here: no file."
        );
        let why = say(TEXT.not_measured, &[("error", "no file".into())]);
        assert_eq!(why.of(crate::text::Lang::En), "Not measured here: no file.");
        assert!(why.of(crate::text::Lang::Ja).contains("no file"));
        assert_ne!(why.of(crate::text::Lang::Ja), why.of(crate::text::Lang::En));
    }
}
