//! The claims of the talk's second part (character animation): FK layouts, Jacobian IK,
//! blending sequences, skinning, smoothing, PCA compression, the codec, rigid-body dynamics.

use super::ids;
use super::text::TEXT;
use super::{
    ClaimRow, Figure, FigureKind, Options, Series, Sweep, Verdict, count, figure, fill,
    first_crossing, say, shown, threshold,
};
use crate::anim::blend_space::{BlendSpace, CYCLE_SAMPLES, PoseBlend, WeightScheme, turning_pair};
use crate::anim::compression::{DEMO_COMPONENTS, Pca, sweep_components};
use crate::anim::curves::{Space, encode, joint_rotations};
use crate::anim::fk::{Layout, Workload};
use crate::anim::fk_bench::{DEFAULT_FRAMES, DEFAULT_SAMPLES, bench_layouts};
use crate::anim::ik::{Param, Settings, Solver, gimbal_trap, millimetre, pose_ref};
use crate::anim::measure::{Posed, VIRTUAL_VERTEX_CM};
use crate::anim::skin::Method;
use crate::anim::skin::rig::{self, TwistMeasure};
use crate::anim::smoothing::{DEMO_FILTER, DEMO_NOISE_DEG, DEMO_SEED, SmoothingSession};
use crate::codec::{CodecSpace, Settings as CodecSettings, measure::COMPARED_PRECISION_CM};
use crate::mocap::{Motion, procedural};
use crate::physics::mass::MassProperties;
use crate::physics::rigid_body::{
    DENSITY_KG_PER_M3, DT_SECS, Integrator, RigidBody, SpinPreset, orientation_error,
    step_side_by_side,
};
use crate::physics::shapes::TriangleMesh;
use crate::text::Tr;
use std::f64::consts::PI;

/// Vector3 + quaternion is "smaller" when its bytes per pose are below this share of the
/// matrix's.
const SMALLER_MAX_RATIO: f64 = 1.0;
/// "Faster" when the matrix pass takes more than this many times the vector3 + quaternion pass.
const FASTER_MIN_SPEEDUP: f64 = 1.0;
/// An IK solve has reached its target within this residual (mm of a 1.7 m person): the
/// success criterion of kaiten's IK figures.
const REACHED_MAX_MM: f64 = 1.0;
/// A blend of sequences breaks when a joint is more than this far from the Karcher mean, and is
/// sound below the second figure (degrees).
const BREAKS_MIN_DEG: f64 = 10.0;
const SOUND_MAX_DEG: f64 = 1.0;
/// Raw-Euler smoothing has wrap artefacts when its RMS error is at least this many times the
/// expmap filter's (RMS, not max: a clip's own jumps, such as the T-pose frame the CMU
/// converter put first, dominate every filter's max error).
const ARTEFACT_MIN_RATIO: f64 = 5.0;
/// PCA errors are compared only where one of them is above this (cm): below it both are exact
/// (the compression demo's plot floor).
const PCA_FLOOR_CM: f64 = 1e-3;
/// The codec's spaces are even when expmap's lead over the smallest other space is within this
/// share of that space's bytes (%): on the CMU files the four spaces come within 0.4–3 % of
/// each other at 0.01 cm, the size of a change in the encoder's own choices.
const CODEC_EVEN_PCT: f64 = 5.0;
/// Skinning: the matrix blend "loses" volume when its loss at 180° of twist is above this, and
/// a rotation blend "keeps" it when its largest change over the sweep is at most the second
/// figure (%).
const SKIN_LOSES_MIN_PCT: f64 = 1.0;
const SKIN_KEEPS_MAX_PCT: f64 = 1.0;
/// The rigid-body run: this long, and the thresholds on how far world L turns (degrees).
const RIGID_SECS: f64 = 10.0;
const KEPT_MAX_DEG: f64 = 0.01;
const DRIFTS_MIN_DEG: f64 = 1.0;

/// The rows of the second part, in the talk's order.
pub fn rows(motion: &Motion, options: &Options, each: &mut dyn FnMut(&ClaimRow)) -> Vec<ClaimRow> {
    vec![
        super::seen(each, fk_bytes(motion)),
        super::seen(each, fk_speed(motion, options)),
        super::seen(each, ik_trap(motion)),
        super::seen(each, sequence_blend()),
        super::seen(each, skinning()),
        super::seen(each, smoothing(motion, options)),
        super::seen(each, pca(motion, options)),
        super::seen(each, codec(motion, options)),
        super::seen(each, rigid_body()),
    ]
}

fn kind(kind: FigureKind, figure: Figure) -> Figure {
    Figure { kind, ..figure }
}

fn pick(ok: bool) -> Verdict {
    if ok {
        Verdict::Holds
    } else {
        Verdict::DoesNotHold
    }
}

/// A row that could not be measured on this data: the claim, the input and the reason.
fn unmeasured(id: &'static str, claim: Tr, input: String, error: String) -> ClaimRow {
    ClaimRow {
        id,
        claim,
        input,
        figures: Vec::new(),
        thresholds: Vec::new(),
        verdict: Verdict::Conditional,
        why: say(TEXT.not_measured, &[("error", error)]),
        sweep: None,
    }
}

fn fk_bytes(motion: &Motion) -> ClaimRow {
    let joints = motion.skeleton.joint_count();
    let bytes = |l: Layout| (l.bytes_per_joint() * joints) as f64;
    let (mat4, vq, soa) = (
        bytes(Layout::Mat4),
        bytes(Layout::VecQuat),
        bytes(Layout::Soa),
    );
    let holds = vq < SMALLER_MAX_RATIO * mat4;
    let values = [("vq", shown(vq)), ("mat4", shown(mat4))];
    ClaimRow {
        id: ids::FK_POSE_BYTES,
        claim: TEXT.fk_bytes_claim,
        input: fill(TEXT.fk_input, &[("joints", joints.to_string())]),
        figures: vec![
            figure("mat4-bytes", TEXT.mat4_bytes, mat4, "B"),
            figure("vec-quat-bytes", TEXT.vec_quat_bytes, vq, "B"),
            figure("soa-bytes", TEXT.soa_bytes, soa, "B"),
        ],
        thresholds: vec![threshold(TEXT.smaller_below, SMALLER_MAX_RATIO, "")],
        verdict: pick(holds),
        why: if holds {
            say(TEXT.fk_bytes_why_holds, &values)
        } else {
            say(TEXT.fk_bytes_why_not, &values)
        },
        sweep: None,
    }
}

fn fk_speed(motion: &Motion, options: &Options) -> ClaimRow {
    let profile = if cfg!(debug_assertions) {
        "debug"
    } else {
        "release"
    };
    let input = fill(
        TEXT.fk_speed_input,
        &[
            ("frames", DEFAULT_FRAMES.to_string()),
            ("samples", DEFAULT_SAMPLES.to_string()),
            ("profile", profile.to_string()),
        ],
    );
    let row = ClaimRow {
        id: ids::FK_SPEED,
        claim: TEXT.fk_speed_claim,
        input,
        figures: Vec::new(),
        thresholds: vec![threshold(TEXT.faster_above, FASTER_MIN_SPEEDUP, "")],
        verdict: Verdict::Conditional,
        why: TEXT.fk_speed_why_untimed.msg(),
        sweep: None,
    };
    if !options.timings {
        return row;
    }
    let work = Workload::new(&motion.skeleton, &motion.clip, 0, DEFAULT_FRAMES);
    let report = bench_layouts(&work, DEFAULT_SAMPLES);
    let [mat4, vq, soa] = [0, 1, 2].map(|i| &report.layouts[i]);
    let timing = |id, name, value| kind(FigureKind::Timing, figure(id, name, value, "µs"));
    let speedup = vq.speedup_vs_mat4;
    let values = [
        ("speedup", shown(speedup)),
        ("soa", shown(soa.speedup_vs_mat4)),
    ];
    let (verdict, why) = if report.profile == "debug" {
        (Verdict::Conditional, TEXT.fk_speed_why_debug.msg())
    } else if speedup > FASTER_MIN_SPEEDUP {
        (Verdict::Holds, say(TEXT.fk_speed_why_holds, &values))
    } else {
        (Verdict::DoesNotHold, say(TEXT.fk_speed_why_not, &values))
    };
    ClaimRow {
        figures: vec![
            timing("mat4-us", TEXT.mat4_us, mat4.median_us),
            timing("vec-quat-us", TEXT.vec_quat_us, vq.median_us),
            timing("soa-us", TEXT.soa_us, soa.median_us),
            kind(
                FigureKind::Timing,
                figure("vec-quat-speedup", TEXT.vec_quat_speedup, speedup, "×"),
            ),
        ],
        verdict,
        why,
        ..row
    }
}

fn ik_trap(motion: &Motion) -> ClaimRow {
    let builtin;
    let (skeleton, skeleton_name) = match gimbal_trap(&motion.skeleton) {
        Some(_) => (&motion.skeleton, TEXT.ik_skeleton_clip.get()),
        None => {
            builtin = procedural::cmu_skeleton();
            (&builtin, TEXT.builtin_skeleton.get())
        }
    };
    let input = fill(TEXT.ik_input, &[("skeleton", skeleton_name.to_string())]);
    let Some(trap) = gimbal_trap(skeleton) else {
        return unmeasured(
            ids::IK_GIMBAL_TRAP,
            TEXT.ik_claim,
            input,
            "no gimbal trap".into(),
        );
    };
    let mm = millimetre(skeleton);
    let solve = |param| {
        Solver::new(
            skeleton,
            trap.chain.clone(),
            Settings::for_skeleton(skeleton, param),
        )
        .and_then(|s| s.solve(pose_ref(&trap.start), &[trap.effector]))
        .map(|sol| (sol.max_residual() / mm, sol.iterations))
    };
    let (euler, expmap) = match (solve(Param::Euler), solve(Param::ExpMap)) {
        (Ok(e), Ok(x)) => (e, x),
        (Err(e), _) | (_, Err(e)) => {
            return unmeasured(ids::IK_GIMBAL_TRAP, TEXT.ik_claim, input, e.to_string());
        }
    };
    let holds = euler.0 > REACHED_MAX_MM && expmap.0 <= REACHED_MAX_MM;
    let order = |f| kind(FigureKind::ChannelOrder, f);
    let values = [
        ("euler", shown(euler.0)),
        ("expmap", shown(expmap.0)),
        ("iterations", expmap.1.to_string()),
    ];
    ClaimRow {
        id: ids::IK_GIMBAL_TRAP,
        claim: TEXT.ik_claim,
        input,
        // All of them: the trap itself is built in the skeleton's own Euler order.
        figures: vec![
            order(figure(
                "euler-residual",
                TEXT.ik_euler_residual,
                euler.0,
                "mm",
            )),
            order(count("euler-iterations", TEXT.ik_euler_iterations, euler.1)),
            order(figure(
                "expmap-residual",
                TEXT.ik_expmap_residual,
                expmap.0,
                "mm",
            )),
            order(count(
                "expmap-iterations",
                TEXT.ik_expmap_iterations,
                expmap.1,
            )),
        ],
        thresholds: vec![threshold(TEXT.converged_below, REACHED_MAX_MM, "mm")],
        verdict: pick(holds),
        why: if holds {
            say(TEXT.ik_why_holds, &values)
        } else {
            say(TEXT.ik_why_not, &values)
        },
        sweep: None,
    }
}

fn sequence_blend() -> ClaimRow {
    let input = fill(
        TEXT.sequence_input,
        &[("samples", CYCLE_SAMPLES.to_string())],
    );
    let space = turning_pair()
        .map_err(|e| e.to_string())
        .and_then(|pair| BlendSpace::new(pair).map_err(|e| e.to_string()));
    let space = match space {
        Ok(s) => s,
        Err(e) => return unmeasured(ids::BLEND_RAW_EULER, TEXT.sequence_claim, input, e),
    };
    // Halfway between the two, as the blend-space demo weighs a point there: equal weights.
    let points = space.layout().points();
    let weights = space.weights(WeightScheme::Barycentric, points[0].lerp(points[1], 0.5));
    let deviations = space.cycle_max_deviations(&weights, CYCLE_SAMPLES);
    let of = |m: PoseBlend| {
        deviations
            .iter()
            .find(|d| d.method == m)
            .map_or(f64::NAN, |d| d.max_deg)
    };
    let (naive, log, nlerp) = (
        of(PoseBlend::NaiveEuler),
        of(PoseBlend::LogSpace),
        of(PoseBlend::Nlerp),
    );
    let holds = naive > BREAKS_MIN_DEG && log < SOUND_MAX_DEG;
    let values = [("naive", shown(naive)), ("log", shown(log))];
    ClaimRow {
        id: ids::BLEND_RAW_EULER,
        claim: TEXT.sequence_claim,
        input,
        figures: vec![
            figure("naive-euler-max", TEXT.naive_euler_max, naive, "°"),
            figure("quat-expmap-max", TEXT.log_space_max, log, "°"),
            figure("nlerp-max", TEXT.nlerp_max, nlerp, "°"),
        ],
        thresholds: vec![
            threshold(TEXT.breaks_above, BREAKS_MIN_DEG, "°"),
            threshold(TEXT.sound_below, SOUND_MAX_DEG, "°"),
        ],
        verdict: pick(holds),
        why: if holds {
            say(TEXT.sequence_why_holds, &values)
        } else {
            say(TEXT.sequence_why_not, &values)
        },
        sweep: None,
    }
}

/// What the skinning row measures on the twist rig, once per process (it does not depend on
/// the clip): each method's volume-against-twist sweep, and each bent 90°.
struct SkinFigures {
    vertices: usize,
    sweeps: Vec<(Method, Vec<TwistMeasure>)>,
    bent: Vec<TwistMeasure>,
}

fn skin_figures() -> &'static Result<SkinFigures, String> {
    static FIGURES: std::sync::OnceLock<Result<SkinFigures, String>> = std::sync::OnceLock::new();
    FIGURES.get_or_init(|| {
        let twist_rig = rig::twist_rig(rig::SEGMENTS);
        let rest = rig::volume(&twist_rig.rest, &twist_rig.triangles).map_err(|e| e.to_string())?;
        let mut sweeps = Vec::new();
        let mut bent = Vec::new();
        for m in Method::ALL {
            sweeps.push((
                m,
                rig::twist_sweep(&twist_rig, rest, m, 0.0).map_err(|e| e.to_string())?,
            ));
            bent.push(
                rig::measure_twist(&twist_rig, rest, m, 0.0, 90f64.to_radians())
                    .map_err(|e| e.to_string())?,
            );
        }
        Ok(SkinFigures {
            vertices: twist_rig.rest.len(),
            sweeps,
            bent,
        })
    })
}

fn skinning() -> ClaimRow {
    let figures = match skin_figures() {
        Ok(f) => f,
        Err(e) => {
            let input = fill(TEXT.skin_input, &[("vertices", "?".to_string())]);
            return unmeasured("skinning-volume", TEXT.skin_claim, input, e.clone());
        }
    };
    let input = fill(
        TEXT.skin_input,
        &[("vertices", figures.vertices.to_string())],
    );
    let sweep_of = |m: Method| {
        figures
            .sweeps
            .iter()
            .find(|(k, _)| *k == m)
            .map(|(_, s)| s.as_slice())
            .unwrap_or(&[])
    };
    let bent_of = |m: Method| figures.bent.iter().find(|t| t.method == m);
    // The largest |volume change| in %, over the twist sweep and the 90° bend.
    let worst = |m: Method| {
        sweep_of(m)
            .iter()
            .chain(bent_of(m))
            .map(|t| (t.volume_ratio - 1.0).abs() * 100.0)
            .fold(0.0, f64::max)
    };
    let lbs_180 = sweep_of(Method::Lbs).last();
    let lbs_volume = lbs_180.map_or(f64::NAN, |t| t.volume_ratio * 100.0);
    let lbs_section = lbs_180.map_or(f64::NAN, |t| t.min_section_ratio * 100.0);
    let lbs_bent = bent_of(Method::Lbs).map_or(f64::NAN, |t| t.volume_ratio * 100.0);
    let (dqs, qexp, alexa) = (
        worst(Method::Dqs),
        worst(Method::QExp),
        worst(Method::Alexa),
    );
    let holds = 100.0 - lbs_volume > SKIN_LOSES_MIN_PCT
        && dqs <= SKIN_KEEPS_MAX_PCT
        && qexp <= SKIN_KEEPS_MAX_PCT;
    let values = [
        ("lbs", shown(lbs_volume)),
        ("section", shown(lbs_section)),
        ("dqs", shown(dqs)),
        ("qexp", shown(qexp)),
    ];
    let curve = |m: Method| -> Vec<[f64; 2]> {
        rig::SWEEP_DEG
            .iter()
            .zip(sweep_of(m))
            .map(|(d, t)| [*d, t.volume_ratio * 100.0])
            .collect()
    };
    ClaimRow {
        id: ids::SKINNING_VOLUME,
        claim: TEXT.skin_claim,
        input,
        figures: vec![
            figure(
                "lbs-volume-at-180",
                TEXT.skin_lbs_volume_180,
                lbs_volume,
                "%",
            ),
            figure(
                "lbs-section-at-180",
                TEXT.skin_lbs_section_180,
                lbs_section,
                "%",
            ),
            figure(
                "lbs-volume-bent-90",
                TEXT.skin_lbs_volume_bent,
                lbs_bent,
                "%",
            ),
            figure("dqs-largest-change", TEXT.skin_dqs_change, dqs, "%"),
            figure("qexp-largest-change", TEXT.skin_qexp_change, qexp, "%"),
            figure("alexa-largest-change", TEXT.skin_alexa_change, alexa, "%"),
        ],
        thresholds: vec![
            threshold(TEXT.skin_loses_above, SKIN_LOSES_MIN_PCT, "%"),
            threshold(TEXT.skin_keeps_within, SKIN_KEEPS_MAX_PCT, "%"),
        ],
        verdict: pick(holds),
        why: if holds {
            say(TEXT.skin_why_holds, &values)
        } else {
            say(TEXT.skin_why_not, &values)
        },
        sweep: Some(Sweep {
            x: TEXT.skin_sweep_x,
            x_unit: "°",
            y_unit: "%",
            series: vec![
                Series {
                    name: TEXT.skin_sweep_lbs,
                    points: curve(Method::Lbs),
                },
                Series {
                    name: TEXT.skin_sweep_dqs,
                    points: curve(Method::Dqs),
                },
                Series {
                    name: TEXT.skin_sweep_qexp,
                    points: curve(Method::QExp),
                },
                Series {
                    name: TEXT.skin_sweep_alexa,
                    points: curve(Method::Alexa),
                },
            ],
            crossover: None,
        }),
    }
}

fn smoothing(motion: &Motion, options: &Options) -> ClaimRow {
    let session = SmoothingSession::new(
        &motion.skeleton,
        &motion.clip,
        DEMO_NOISE_DEG,
        DEMO_SEED,
        options.cm_per_unit,
    );
    let run = |space| session.run(space, DEMO_FILTER).readout.error;
    let (raw, unwrapped, expmap) = (
        run(Space::Euler),
        run(Space::EulerUnwrapped),
        run(Space::Expmap),
    );
    let ratio = raw.rms_cm / expmap.rms_cm;
    let holds = ratio >= ARTEFACT_MIN_RATIO;
    let values = [
        ("raw", shown(raw.rms_cm)),
        ("expmap", shown(expmap.rms_cm)),
        ("ratio", shown(ratio)),
    ];
    let order = |f| kind(FigureKind::ChannelOrder, f);
    ClaimRow {
        id: ids::SMOOTHING_WRAPS,
        claim: TEXT.smoothing_claim,
        input: fill(
            TEXT.smoothing_input,
            &[
                ("noise", shown(DEMO_NOISE_DEG)),
                ("seed", DEMO_SEED.to_string()),
                ("sigma", shown(DEMO_FILTER.sigma_frames)),
            ],
        ),
        figures: vec![
            order(figure("euler-max", TEXT.raw_euler_max, raw.max_cm, "cm")),
            order(figure("euler-rms", TEXT.raw_euler_rms, raw.rms_cm, "cm")),
            order(figure(
                "euler-unwrapped-max",
                TEXT.unwrapped_euler_max,
                unwrapped.max_cm,
                "cm",
            )),
            figure("expmap-max", TEXT.expmap_filter_max, expmap.max_cm, "cm"),
            figure("expmap-rms", TEXT.expmap_filter_rms, expmap.rms_cm, "cm"),
        ],
        thresholds: vec![threshold(TEXT.artefact_ratio_above, ARTEFACT_MIN_RATIO, "")],
        verdict: if holds {
            Verdict::Holds
        } else {
            Verdict::Conditional
        },
        why: if holds {
            say(TEXT.smoothing_why_holds, &values)
        } else {
            say(TEXT.smoothing_why_conditional, &values)
        },
        sweep: None,
    }
}

fn pca(motion: &Motion, options: &Options) -> ClaimRow {
    let fit = |space| Pca::fit(&motion.skeleton, &motion.clip, space, options.cm_per_unit);
    let (raw, unwrapped, expmap, quat) = match (
        fit(Space::Euler),
        fit(Space::EulerUnwrapped),
        fit(Space::Expmap),
        fit(Space::Quat),
    ) {
        (Ok(r), Ok(u), Ok(x), Ok(q)) => (r, u, x, q),
        (Err(e), ..) | (_, Err(e), ..) | (_, _, Err(e), _) | (.., Err(e)) => {
            let input = fill(
                TEXT.pca_input,
                &[("dims", "?".into()), ("k", DEMO_COMPONENTS.to_string())],
            );
            return unmeasured(
                ids::PCA_EXPMAP_VS_EULER,
                TEXT.pca_claim,
                input,
                e.to_string(),
            );
        }
    };
    let dims = raw.dims();
    let ks = sweep_components(dims);
    let curve = |pca: &Pca, ks: &[usize]| -> Vec<[f64; 2]> {
        pca.sweep(ks, None)
            .unwrap_or_default()
            .iter()
            .map(|r| [r.components as f64, r.joint_error.rms_cm])
            .collect()
    };
    let (raw_curve, unwrapped_curve, expmap_curve) = (
        curve(&raw, &ks),
        curve(&unwrapped, &ks),
        curve(&expmap, &ks),
    );
    let quat_curve = curve(&quat, &sweep_components(quat.dims()));
    // The values of k (above the floor) where an Euler curve loses less than expmap, and how
    // many where expmap loses less.
    let against = |euler: &[[f64; 2]]| -> (Vec<String>, usize) {
        let compared: Vec<(f64, f64, f64)> = euler
            .iter()
            .zip(&expmap_curve)
            .filter(|(e, x)| e[1].max(x[1]) > PCA_FLOOR_CM)
            .map(|(e, x)| (e[0], e[1], x[1]))
            .collect();
        let euler_ks = compared
            .iter()
            .filter(|(_, e, x)| e < x)
            .map(|(k, _, _)| (*k as usize).to_string())
            .collect();
        (euler_ks, compared.iter().filter(|(_, e, x)| x < e).count())
    };
    let (raw_ks, expmap_wins) = against(&raw_curve);
    let (unwrapped_ks, _) = against(&unwrapped_curve);
    let jumps = stored_euler_jumps(motion);
    // The slide's Euler is the one files store; unwrapping (Blender's Euler filter) is the
    // condition under which the claim can fail.
    let verdict = match (raw_ks.is_empty(), expmap_wins > 0, unwrapped_ks.is_empty()) {
        (true, true, true) => Verdict::Holds,
        (_, true, _) => Verdict::Conditional,
        (_, false, _) => Verdict::DoesNotHold,
    };
    let k = DEMO_COMPONENTS.min(dims);
    let at = |pca: &Pca| pca.report(k, None).ok();
    let (r_k, u_k, x_k) = (at(&raw), at(&unwrapped), at(&expmap));
    let pick_stat =
        |r: &Option<crate::anim::compression::CompressionReport>,
         f: fn(&crate::anim::compression::CompressionReport) -> f64| {
            r.as_ref().map_or(f64::NAN, f)
        };
    let order = |f| kind(FigureKind::ChannelOrder, f);
    let values = [
        ("wins", expmap_wins.to_string()),
        ("raw_ks", raw_ks.join(", ")),
        ("unwrapped_ks", unwrapped_ks.join(", ")),
        ("jumps", jumps.to_string()),
    ];
    let crossover = first_crossing(&expmap_curve, &raw_curve, 0.0);
    ClaimRow {
        id: ids::PCA_EXPMAP_VS_EULER,
        claim: TEXT.pca_claim,
        input: fill(
            TEXT.pca_input,
            &[("dims", dims.to_string()), ("k", k.to_string())],
        ),
        figures: vec![
            order(figure(
                "euler-vertex-p99",
                TEXT.pca_euler_p99,
                pick_stat(&r_k, |r| r.vertex_error.p99_cm),
                "cm",
            )),
            order(figure(
                "unwrapped-euler-vertex-p99",
                TEXT.pca_unwrapped_p99,
                pick_stat(&u_k, |r| r.vertex_error.p99_cm),
                "cm",
            )),
            figure(
                "expmap-vertex-p99",
                TEXT.pca_expmap_p99,
                pick_stat(&x_k, |r| r.vertex_error.p99_cm),
                "cm",
            ),
            order(figure(
                "euler-joint-rms",
                TEXT.pca_euler_rms,
                pick_stat(&r_k, |r| r.joint_error.rms_cm),
                "cm",
            )),
            figure(
                "expmap-joint-rms",
                TEXT.pca_expmap_rms,
                pick_stat(&x_k, |r| r.joint_error.rms_cm),
                "cm",
            ),
            order(count("expmap-wins", TEXT.pca_expmap_wins, expmap_wins)),
            order(count("euler-wins", TEXT.pca_euler_wins, raw_ks.len())),
            order(count(
                "unwrapped-euler-wins",
                TEXT.pca_unwrapped_wins,
                unwrapped_ks.len(),
            )),
            order(count("euler-jumps", TEXT.pca_euler_jumps, jumps)),
        ],
        thresholds: vec![threshold(TEXT.compared_above, PCA_FLOOR_CM, "cm")],
        verdict,
        why: match verdict {
            Verdict::Holds => say(TEXT.pca_why_holds, &values),
            Verdict::Conditional if raw_ks.is_empty() => say(TEXT.pca_why_unwrapped, &values),
            Verdict::Conditional if jumps == 0 => say(TEXT.pca_why_conditional_smooth, &values),
            Verdict::Conditional => say(TEXT.pca_why_conditional, &values),
            Verdict::DoesNotHold if jumps == 0 => say(TEXT.pca_why_not_smooth, &values),
            Verdict::DoesNotHold => say(TEXT.pca_why_not, &values),
        },
        sweep: Some(Sweep {
            x: TEXT.pca_sweep_x,
            x_unit: "",
            y_unit: "cm",
            series: vec![
                Series {
                    name: TEXT.pca_sweep_euler,
                    points: raw_curve,
                },
                Series {
                    name: TEXT.pca_sweep_expmap,
                    points: expmap_curve,
                },
                Series {
                    name: TEXT.pca_sweep_quat,
                    points: quat_curve,
                },
                Series {
                    name: TEXT.pca_sweep_unwrapped,
                    points: unwrapped_curve,
                },
            ],
            crossover,
        }),
    }
}

/// How many times the stored Euler angles of `motion` jump (a joint's angles in one frame
/// further than 180° from the last, on any axis): the steps the unwrapped curves remove, and
/// what PCA of the stored curves spends components on.
fn stored_euler_jumps(motion: &Motion) -> usize {
    let skeleton = &motion.skeleton;
    (0..skeleton.joints.len())
        .map(|j| {
            let conv = skeleton.joint_convention(j);
            let rotations = joint_rotations(&motion.clip, j);
            let stored = encode(Space::Euler, conv, &rotations);
            stored
                .chunks_exact(3)
                .zip(stored.chunks_exact(3).skip(1))
                .filter(|(a, b)| a.iter().zip(*b).any(|(x, y)| (y - x).abs() > PI))
                .count()
        })
        .sum()
}

/// The name of a codec space in a row's `why`, in both languages.
fn codec_space_name(space: CodecSpace) -> Tr {
    match space {
        CodecSpace::Expmap => TEXT.codec_space_expmap,
        CodecSpace::Quat => TEXT.codec_space_quat,
        CodecSpace::Euler => TEXT.codec_space_euler,
        CodecSpace::EulerRaw => TEXT.codec_space_euler_raw,
    }
}

fn codec(motion: &Motion, options: &Options) -> ClaimRow {
    let input = fill(
        TEXT.codec_input,
        &[
            ("cm", shown(COMPARED_PRECISION_CM)),
            ("vv", shown(VIRTUAL_VERTEX_CM)),
        ],
    );
    let (skeleton, clip) = (&motion.skeleton, &motion.clip);
    let raw = Posed::new(skeleton, clip);
    let points: Result<Vec<_>, _> = CodecSpace::ALL
        .iter()
        .map(|&space| {
            let settings = CodecSettings {
                precision_cm: COMPARED_PRECISION_CM,
                ..CodecSettings::new(space, options.cm_per_unit)
            };
            crate::codec::measure(skeleton, clip, &raw, &settings)
        })
        .collect();
    let points = match points {
        Ok(p) => p,
        Err(e) => {
            return unmeasured(
                ids::CODEC_EXPMAP_VS_EULER,
                TEXT.codec_claim,
                input,
                e.to_string(),
            );
        }
    };
    let bytes = |space: CodecSpace| {
        points
            .iter()
            .find(|p| p.space == space)
            .map_or(0, |p| p.bytes)
    };
    let error = |space: CodecSpace| {
        points
            .iter()
            .find(|p| p.space == space)
            .map_or(f64::NAN, |p| p.max_error_cm)
    };
    let expmap = bytes(CodecSpace::Expmap);
    let others = [CodecSpace::Quat, CodecSpace::Euler, CodecSpace::EulerRaw];
    let next = others
        .into_iter()
        .min_by_key(|&s| bytes(s))
        .unwrap_or(CodecSpace::Quat);
    let (smallest, largest) = (
        points.iter().map(|p| p.bytes).min().unwrap_or(0),
        points.iter().map(|p| p.bytes).max().unwrap_or(0),
    );
    let lead = 100.0 * (bytes(next) as f64 - expmap as f64) / bytes(next).max(1) as f64;
    let behind = 100.0 * (expmap as f64 - bytes(next) as f64) / bytes(next).max(1) as f64;
    let spread = 100.0 * (largest as f64 / smallest.max(1) as f64 - 1.0);
    let verdict = if lead >= CODEC_EVEN_PCT {
        Verdict::Holds
    } else if lead <= -CODEC_EVEN_PCT {
        Verdict::DoesNotHold
    } else {
        Verdict::Conditional
    };
    let values = [
        ("expmap", expmap.to_string()),
        ("next_bytes", bytes(next).to_string()),
        ("smallest_bytes", bytes(next).to_string()),
        ("lead", shown(lead)),
        ("behind", shown(behind)),
        ("spread", shown(spread)),
        ("cm", shown(COMPARED_PRECISION_CM)),
    ];
    let name = codec_space_name(next).msg();
    let why = match verdict {
        Verdict::Holds => say(TEXT.codec_why_holds, &values).with_msg("next", name),
        Verdict::Conditional if lead > 0.0 => say(TEXT.codec_why_ahead, &values),
        Verdict::Conditional => say(TEXT.codec_why_behind, &values).with_msg("smallest", name),
        Verdict::DoesNotHold => say(TEXT.codec_why_not, &values).with_msg("smallest", name),
    };
    let order = |f| kind(FigureKind::ChannelOrder, f);
    let b = |id, name, space| count(id, name, bytes(space));
    let e = |id, name, space| figure(id, name, error(space), "cm");
    ClaimRow {
        id: ids::CODEC_EXPMAP_VS_EULER,
        claim: TEXT.codec_claim,
        input,
        figures: vec![
            b("expmap-bytes", TEXT.codec_expmap_bytes, CodecSpace::Expmap),
            b("quat-bytes", TEXT.codec_quat_bytes, CodecSpace::Quat),
            order(b("euler-bytes", TEXT.codec_euler_bytes, CodecSpace::Euler)),
            order(b(
                "euler-raw-bytes",
                TEXT.codec_euler_raw_bytes,
                CodecSpace::EulerRaw,
            )),
            e("expmap-max", TEXT.codec_expmap_max, CodecSpace::Expmap),
            e("quat-max", TEXT.codec_quat_max, CodecSpace::Quat),
            order(e("euler-max", TEXT.codec_euler_max, CodecSpace::Euler)),
            order(e(
                "euler-raw-max",
                TEXT.codec_euler_raw_max,
                CodecSpace::EulerRaw,
            )),
            order(figure("expmap-lead", TEXT.codec_lead, lead, "%")),
            order(figure("spread", TEXT.codec_spread, spread, "%")),
        ],
        thresholds: vec![threshold(TEXT.codec_even_within, CODEC_EVEN_PCT, "%")],
        verdict,
        why,
        sweep: None,
    }
}

/// Index in [`Integrator::ALL`] of `integrator`.
fn slot(integrator: Integrator) -> usize {
    Integrator::ALL
        .iter()
        .position(|&i| i == integrator)
        .unwrap_or(0)
}

fn rigid_body() -> ClaimRow {
    let input = fill(TEXT.rigid_input, &[("secs", shown(RIGID_SECS))]);
    let mut mesh = TriangleMesh::t_handle();
    mesh.close_holes();
    let mass = match MassProperties::from_mesh(&mesh.positions, &mesh.triangles, DENSITY_KG_PER_M3)
    {
        Ok(m) => m,
        Err(e) => {
            return unmeasured(
                ids::RIGID_BODY_MOMENTUM,
                TEXT.rigid_claim,
                input,
                e.to_string(),
            );
        }
    };
    let preset = SpinPreset::GimbalLock;
    let start = preset.start_orientation(mass.principal_axes, mass.principal_moments);
    let body = RigidBody::new(mass.principal_moments, start, preset.omega_in_body());
    let (mut bodies, mut reference) = ([body; 5], body);
    let l0 = body.angular_momentum_in_world();
    let mut turned = [0.0f64; 5];
    for _ in 0..(RIGID_SECS / DT_SECS).round() as usize {
        step_side_by_side(&mut bodies, &mut reference);
        for (t, b) in turned.iter_mut().zip(&bodies) {
            *t = t.max(b.angular_momentum_in_world().angle_between(l0).to_degrees());
        }
    }
    let error = |i: Integrator| {
        orientation_error(bodies[slot(i)].world_from_body, reference.world_from_body).to_degrees()
    };
    let lie = turned[slot(Integrator::LieSplitting)];
    let explicit = turned[slot(Integrator::ExplicitEuler)];
    let rates = turned[slot(Integrator::EulerAngleRates)];
    let verdict = match (
        lie <= KEPT_MAX_DEG && rates > DRIFTS_MIN_DEG,
        explicit <= KEPT_MAX_DEG,
    ) {
        (true, true) => Verdict::Holds,
        (true, false) => Verdict::Conditional,
        (false, _) => Verdict::DoesNotHold,
    };
    let values = [
        ("lie", shown(lie)),
        ("explicit", shown(explicit)),
        ("rates", shown(rates)),
    ];
    ClaimRow {
        id: ids::RIGID_BODY_MOMENTUM,
        claim: TEXT.rigid_claim,
        input,
        figures: vec![
            figure("lie-splitting-l-turn", TEXT.lie_l_drift, lie, "°"),
            figure(
                "explicit-euler-l-turn",
                TEXT.explicit_l_drift,
                explicit,
                "°",
            ),
            figure(
                "euler-angle-rates-l-turn",
                TEXT.euler_rates_l_drift,
                rates,
                "°",
            ),
            figure(
                "lie-splitting-orientation-error",
                TEXT.lie_orientation_error,
                error(Integrator::LieSplitting),
                "°",
            ),
            figure(
                "euler-angle-rates-orientation-error",
                TEXT.euler_rates_orientation_error,
                error(Integrator::EulerAngleRates),
                "°",
            ),
        ],
        thresholds: vec![
            threshold(TEXT.kept_below, KEPT_MAX_DEG, "°"),
            threshold(TEXT.drifts_above, DRIFTS_MIN_DEG, "°"),
        ],
        verdict,
        why: match verdict {
            Verdict::Holds => say(TEXT.rigid_why_holds, &values),
            Verdict::Conditional => say(TEXT.rigid_why_conditional, &values),
            Verdict::DoesNotHold => say(TEXT.rigid_why_not, &values),
        },
        sweep: None,
    }
}
