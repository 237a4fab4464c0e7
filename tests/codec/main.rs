//! The codec (kaiten::codec): round trips within the error budget on every shared clip and the
//! built-in motions, measured by an FK of our own in f64 over the decoded clip (not by the
//! encoder's estimate); the same bytes on every run; random access equal to sampling the
//! decoded clip; the .kac file refusing every truncation and bit flip it cannot decode within
//! budget; the BVH written from a decoded clip; proptests of the bit packing.

#[path = "../common/mod.rs"]
mod common;

mod bits;
mod cli;
mod file;

use glam::{DQuat, DVec3};
use kaiten::anim::measure::CM_PER_CMU_UNIT;
use kaiten::codec::{CodecSpace, Decoder, Settings, encode};
use kaiten::mocap::{self, Clip, Motion, Skeleton, Wrap, procedural};

/// Per frame and joint, the three virtual vertices `shell` (file units) along the joint's world
/// axes, by a plain f64 FK written here: world rotation = parent rotation · local rotation,
/// world position = parent position + parent rotation · local translation.
pub fn vertices(skeleton: &Skeleton, clip: &Clip, shell: f64) -> Vec<[DVec3; 3]> {
    let n = skeleton.joint_count();
    let mut out = Vec::with_capacity(clip.frame_count() * n);
    for f in 0..clip.frame_count() {
        let pose = clip.frame(f);
        let mut rot = vec![DQuat::IDENTITY; n];
        let mut pos = vec![DVec3::ZERO; n];
        for (j, joint) in skeleton.joints.iter().enumerate() {
            let q = pose.rotations[j].as_dquat().normalize();
            let t = pose.translations[j].as_dvec3();
            (rot[j], pos[j]) = match joint.parent {
                None => (q, t),
                Some(p) => (rot[p] * q, pos[p] + rot[p] * t),
            };
            out.push([DVec3::X, DVec3::Y, DVec3::Z].map(|a| pos[j] + rot[j] * (a * shell)));
        }
    }
    out
}

/// ACL's error (cm) of `decoded` against `raw`: the largest distance of corresponding vertices.
pub fn max_vertex_error_cm(
    skeleton: &Skeleton,
    raw: &Clip,
    decoded: &Clip,
    shell_cm: f64,
    cm_per_unit: f64,
) -> f64 {
    let shell = shell_cm / cm_per_unit;
    let a = vertices(skeleton, raw, shell);
    let b = vertices(skeleton, decoded, shell);
    assert_eq!(a.len(), b.len());
    a.iter()
        .zip(&b)
        .flat_map(|(x, y)| (0..3).map(move |k| x[k].distance(y[k])))
        .fold(0.0, f64::max)
        * cm_per_unit
}

/// Encodes, decodes and measures; returns (bytes, max error cm).
pub fn round_trip(m: &Motion, space: CodecSpace, cm_per_unit: f64) -> (usize, f64) {
    let settings = Settings::new(space, cm_per_unit);
    let enc = encode(&m.skeleton, &m.clip, &settings).expect("the clip encodes");
    let dec = Decoder::new(&enc.bytes, &m.skeleton).expect("its own stream decodes");
    assert_eq!(dec.frame_count(), m.clip.frame_count());
    let clip = dec.to_clip(&m.skeleton).expect("decodes to a clip");
    let err = max_vertex_error_cm(&m.skeleton, &m.clip, &clip, settings.shell_cm, cm_per_unit);
    (enc.bytes.len(), err)
}

/// The budget a space meets: 0.01 cm; quaternions with w dropped are allowed a measured
/// bound of 0.02 cm, because where a joint turns near 180° (w near 0) rebuilding w from
/// f32 x, y, z loses more than the budget whatever the bit rate (the encoder reports it).
fn allowed_cm(space: CodecSpace) -> f64 {
    if space == CodecSpace::Quat {
        0.02
    } else {
        0.01
    }
}

fn builtins() -> Vec<(&'static str, Motion)> {
    vec![
        ("dance", procedural::dance()),
        ("walk", procedural::walk(1.4, 20.0)),
        ("jump", procedural::jump()),
    ]
}

#[test]
fn built_in_motions_round_trip_within_budget_in_every_space() {
    for (name, m) in builtins() {
        for space in CodecSpace::ALL {
            let (bytes, err) = round_trip(&m, space, CM_PER_CMU_UNIT);
            eprintln!("{name} {}: {bytes} bytes, max {err:.5} cm", space.name());
            assert!(
                err <= allowed_cm(space),
                "{name} {}: {err} cm",
                space.name()
            );
        }
    }
}

/// Every clip in the shared mocap folder, with its length unit.
fn shared_clips() -> Vec<(&'static str, Motion, f64)> {
    let Some(dir) = common::data::mocap_dir() else {
        return Vec::new();
    };
    let bvh = |f: &str| mocap::bvh::load(&dir.join(f)).expect("the shared BVH reads");
    let amc = |a: &str, m: &str| {
        mocap::asf_amc::load(&dir.join(a), &dir.join(m)).expect("the shared AMC reads")
    };
    vec![
        ("05_06", bvh("cmu_05_06_dance.bvh"), CM_PER_CMU_UNIT),
        ("01_01", bvh("cmu_01_01_jumps.bvh"), CM_PER_CMU_UNIT),
        ("60_05", bvh("cmu_60_05_salsa_daz_scaled.bvh"), 100.0),
        ("131_01", bvh("cmu_131_01_walk_3dsmax.bvh"), CM_PER_CMU_UNIT),
        ("bandai", bvh("bandai_dataset-1_walk_normal_001.bvh"), 1.0),
        (
            "01_01.amc",
            amc("cmu_01.asf", "cmu_01_01.amc"),
            CM_PER_CMU_UNIT,
        ),
        (
            "11_01.amc",
            amc("cmu_11.asf", "cmu_11_01.amc"),
            CM_PER_CMU_UNIT,
        ),
    ]
}

#[test]
fn every_shared_clip_round_trips_within_budget_in_every_space() {
    for (name, m, cm) in shared_clips() {
        for space in CodecSpace::ALL {
            let (bytes, err) = round_trip(&m, space, cm);
            eprintln!("{name} {}: {bytes} bytes, max {err:.5} cm", space.name());
            assert!(
                err <= allowed_cm(space),
                "{name} {}: {err} cm",
                space.name()
            );
        }
    }
}

#[test]
fn the_dance_round_trips_in_all_four_spaces_and_beats_acl() {
    let Some(dir) = common::data::mocap_dir() else {
        return;
    };
    let m = mocap::bvh::load(&dir.join("cmu_05_06_dance.bvh")).expect("reads");
    let acl = kaiten::codec::acl_figure("cmu_05_06_dance.bvh").expect("ACL measured this file");
    let mut best = usize::MAX;
    for space in CodecSpace::ALL {
        let (bytes, err) = round_trip(&m, space, CM_PER_CMU_UNIT);
        eprintln!("05_06 {}: {bytes} bytes, max {err:.5} cm", space.name());
        assert!(err <= allowed_cm(space), "{}: {err} cm", space.name());
        best = best.min(bytes);
    }
    assert!(
        best <= acl.compressed_bytes,
        "{best} bytes against ACL's {}",
        acl.compressed_bytes
    );
}

#[test]
fn the_same_clip_gives_the_same_bytes_every_time() {
    let m = procedural::dance();
    for space in CodecSpace::ALL {
        let s = Settings::new(space, CM_PER_CMU_UNIT);
        let a = encode(&m.skeleton, &m.clip, &s).expect("encodes").bytes;
        let b = encode(&m.skeleton, &m.clip, &s).expect("encodes").bytes;
        assert_eq!(a, b, "{}", space.name());
    }
}

#[test]
fn a_tighter_budget_costs_more_bytes_and_stays_within_it() {
    let m = procedural::walk(1.4, 20.0);
    let mut previous = 0;
    for precision_cm in [0.1, 0.01, 0.001] {
        let mut s = Settings::new(CodecSpace::Expmap, CM_PER_CMU_UNIT);
        s.precision_cm = precision_cm;
        let enc = encode(&m.skeleton, &m.clip, &s).expect("encodes");
        let clip = Decoder::new(&enc.bytes, &m.skeleton)
            .and_then(|d| d.to_clip(&m.skeleton))
            .expect("decodes");
        let err = max_vertex_error_cm(&m.skeleton, &m.clip, &clip, 3.0, CM_PER_CMU_UNIT);
        assert!(
            err <= precision_cm,
            "{precision_cm} cm asked, {err} measured"
        );
        assert!(
            enc.bytes.len() > previous,
            "{precision_cm} cm: {} bytes",
            enc.bytes.len()
        );
        previous = enc.bytes.len();
    }
}

#[test]
fn a_pose_at_any_time_is_the_decoded_clip_sampled_there() {
    let m = procedural::jump();
    let enc = encode(
        &m.skeleton,
        &m.clip,
        &Settings::new(CodecSpace::Expmap, CM_PER_CMU_UNIT),
    )
    .expect("encodes");
    let dec = Decoder::new(&enc.bytes, &m.skeleton).expect("decodes");
    let clip = dec.to_clip(&m.skeleton).expect("clip");
    let d = clip.duration_secs();
    for k in 0..500 {
        let t = (k as f32 * 0.618_034).fract() * d * 1.2 - 0.1 * d;
        for wrap in [Wrap::Clamp, Wrap::Loop] {
            let a = dec.sample(t, wrap);
            let b = clip.sample(t, wrap);
            assert_eq!(a.translations, b.translations, "t {t}");
            for (x, y) in a.rotations.iter().zip(&b.rotations) {
                assert!(x.abs_diff_eq(*y, 1e-6), "t {t}: {x} vs {y}");
            }
        }
    }
}

#[test]
fn bad_settings_and_non_finite_clips_are_refused() {
    let m = procedural::jump();
    for (what, f) in [
        (
            "precision",
            Box::new(|s: &mut Settings| s.precision_cm = 0.0) as Box<dyn Fn(&mut Settings)>,
        ),
        (
            "nan precision",
            Box::new(|s: &mut Settings| s.precision_cm = f64::NAN),
        ),
        ("shell", Box::new(|s: &mut Settings| s.shell_cm = -1.0)),
        ("unit", Box::new(|s: &mut Settings| s.cm_per_unit = 0.0)),
        (
            "segments",
            Box::new(|s: &mut Settings| s.parts.segment_frames = 0),
        ),
    ] {
        let mut s = Settings::new(CodecSpace::Expmap, CM_PER_CMU_UNIT);
        f(&mut s);
        assert!(encode(&m.skeleton, &m.clip, &s).is_err(), "{what}");
    }
    let mut tr: Vec<glam::Vec3> = (0..m.clip.frame_count())
        .flat_map(|f| m.clip.frame(f).translations.to_vec())
        .collect();
    let rot: Vec<glam::Quat> = (0..m.clip.frame_count())
        .flat_map(|f| m.clip.frame(f).rotations.to_vec())
        .collect();
    tr[5].x = f32::NAN;
    let bad = Clip::from_parts(
        &m.skeleton,
        m.clip.frame_time_secs(),
        tr,
        rot,
        m.clip.all_channels().to_vec(),
    )
    .expect("shapes");
    let err = encode(
        &m.skeleton,
        &bad,
        &Settings::new(CodecSpace::Expmap, CM_PER_CMU_UNIT),
    )
    .expect_err("NaN refused");
    assert!(err.to_string().contains("non-finite"), "{err}");
}

#[test]
fn the_decoded_bvh_reads_back_within_a_ten_thousandth_of_a_cm() {
    let mut clips: Vec<(&str, Motion, f64)> = builtins()
        .into_iter()
        .map(|(n, m)| (n, m, CM_PER_CMU_UNIT))
        .collect();
    if let Some(dir) = common::data::mocap_dir() {
        // Mixed rotation orders (root ZYX, the rest ZXY): each joint keeps its own channels.
        let m = mocap::bvh::load(&dir.join("cmu_60_05_salsa_daz_scaled.bvh")).expect("reads");
        let m = Motion {
            clip: kaiten::anim::curves::clip_frames(&m.skeleton, &m.clip, 0..200),
            skeleton: m.skeleton,
        };
        clips.push(("60_05", m, 100.0));
    }
    for (name, m, cm) in clips {
        let enc =
            encode(&m.skeleton, &m.clip, &Settings::new(CodecSpace::Expmap, cm)).expect("encodes");
        let decoded = Decoder::new(&enc.bytes, &m.skeleton)
            .and_then(|d| d.to_clip(&m.skeleton))
            .expect("decodes");
        let text = kaiten::codec::bvh_out::write_bvh(&Motion {
            skeleton: m.skeleton.clone(),
            clip: decoded.clone(),
        })
        .expect("writes");
        let back = mocap::bvh::parse(text.as_bytes(), std::path::Path::new("decoded.bvh"))
            .expect("reads back");
        for (a, b) in m.skeleton.joints.iter().zip(&back.skeleton.joints) {
            assert_eq!(a.channels, b.channels, "{name}: {}", a.name);
        }
        let err = max_vertex_error_cm(&m.skeleton, &decoded, &back.clip, 3.0, cm);
        assert!(err < 1e-4, "{name}: writing moved a vertex {err} cm");
    }
}

#[test]
fn the_sweep_measures_what_an_f64_fk_of_the_decoded_clip_measures() {
    // The points the compression demo plots and the claims row compares: their bytes are the
    // encoder's, their max error agrees with this file's own f64 FK of the decoded clip (to
    // f32 rounding), and every space meets its budget at every precision swept.
    use kaiten::anim::measure::Posed;
    use kaiten::codec::measure::SWEEP_PRECISIONS_CM;
    let m = procedural::jump();
    let raw = Posed::new(&m.skeleton, &m.clip);
    for space in CodecSpace::ALL {
        let mut steps = 0;
        let points = kaiten::codec::sweep(
            &m.skeleton,
            &m.clip,
            &raw,
            space,
            CM_PER_CMU_UNIT,
            &SWEEP_PRECISIONS_CM,
            || steps += 1,
        )
        .expect("sweeps");
        assert_eq!(steps, SWEEP_PRECISIONS_CM.len());
        assert_eq!(points.len(), SWEEP_PRECISIONS_CM.len());
        for p in &points {
            let settings = Settings {
                precision_cm: p.precision_cm,
                ..Settings::new(space, CM_PER_CMU_UNIT)
            };
            let enc = encode(&m.skeleton, &m.clip, &settings).expect("encodes");
            assert_eq!(
                p.bytes,
                enc.bytes.len(),
                "{} {}",
                space.name(),
                p.precision_cm
            );
            let clip = Decoder::new(&enc.bytes, &m.skeleton)
                .and_then(|d| d.to_clip(&m.skeleton))
                .expect("decodes");
            let ours = max_vertex_error_cm(&m.skeleton, &m.clip, &clip, 3.0, CM_PER_CMU_UNIT);
            assert!(
                (p.max_error_cm - ours).abs() <= 1e-4,
                "{} at {} cm: sweep {} cm, f64 FK {ours} cm",
                space.name(),
                p.precision_cm,
                p.max_error_cm
            );
            let allowed = p.precision_cm * allowed_cm(space) / 0.01;
            assert!(
                ours <= allowed,
                "{} at {} cm asked: {ours} cm",
                space.name(),
                p.precision_cm
            );
            assert!(p.p99_error_cm <= p.max_error_cm);
        }
        // A looser budget never costs more bytes across the sweep's ends.
        assert!(
            points[0].bytes > points[points.len() - 1].bytes,
            "{}: {:?}",
            space.name(),
            points
        );
    }
}

#[test]
fn the_codecs_sine_and_cosine_are_within_1e_7_of_f64() {
    // The rotation conversions of encoder and decoder share this sin_cos; the oracle is f64's.
    let mut worst = 0.0f64;
    let xs = (-400_000..=400_000)
        .map(|k| k as f32 * 1.9e-4) // −76 … 76 rad: every octant, many turns
        .chain([
            0.0,
            -0.0,
            1e-30,
            f32::MIN_POSITIVE,
            std::f32::consts::PI,
            -std::f32::consts::FRAC_PI_2,
            1000.0,
        ]);
    for x in xs {
        let (s, c) = kaiten::codec::space::sin_cos(x);
        let (ts, tc) = f64::from(x).sin_cos();
        worst = worst
            .max((f64::from(s) - ts).abs())
            .max((f64::from(c) - tc).abs());
    }
    assert!(worst <= 1e-7, "worst {worst:e}");
}

#[test]
fn rotations_converted_in_lanes_are_those_converted_one_at_a_time_bit_for_bit() {
    use kaiten::codec::space::{EulerLanes, EulerLayout, LANES, coords_to_quat, coords_to_quats};
    use kaiten::rotation::EulerConvention;
    let conventions: Vec<EulerLayout> = ["XYZ", "zyx", "ZXY", "yxz", "XZY", "zyz"]
        .iter()
        .map(|n| EulerLayout::new(n.parse::<EulerConvention>().expect("a convention")))
        .collect();
    let mut seed = 0x9e37_79b9_u32;
    let mut next = || {
        seed ^= seed << 13;
        seed ^= seed >> 17;
        seed ^= seed << 5;
        seed as f32 / u32::MAX as f32
    };
    for space in CodecSpace::ALL {
        for round in 0..200 {
            // Small, ordinary and large rotations (the small-angle form, every quadrant).
            let scale = [1e-5f32, 1.0, 9.0][round % 3];
            let coords: [[f32; 3]; LANES] = std::array::from_fn(|_| {
                let mut c = [0.0; 3].map(|_: f32| (next() * 2.0 - 1.0) * scale);
                if space == CodecSpace::Quat {
                    // Inside the unit ball but for the largest round, which crosses |xyz| = 1
                    // (a corrupt stream's or a rounded half turn's: w = 0, xyz normalised).
                    c = c.map(|v| v / 9.0 * 0.7);
                }
                c
            });
            let convs: [EulerLayout; LANES] =
                std::array::from_fn(|i| conventions[(i + round) % conventions.len()]);
            let lanes = coords_to_quats(space, &EulerLanes::new(&convs), &coords);
            for i in 0..LANES {
                let one = coords_to_quat(space, convs[i], coords[i]);
                assert_eq!(
                    lanes[i].to_array().map(f32::to_bits),
                    one.to_array().map(f32::to_bits),
                    "{} {:?}",
                    space.name(),
                    coords[i]
                );
            }
        }
    }
}

#[test]
fn an_euler_triples_closed_form_is_the_product_of_its_axis_rotations_bit_for_bit() {
    // The closed form drops the general product's products by zero; the stored bytes (the
    // encoder measures its error through this conversion) stay those of the product.
    use kaiten::codec::space::{EulerLayout, coords_to_quat, sin_cos};
    use kaiten::rotation::Axis;
    use kaiten::rotation::EulerConvention;
    let axis_quat = |axis: Axis, angle: f32| {
        let (s, c) = sin_cos(0.5 * angle);
        let mut v = [0.0, 0.0, 0.0, c];
        v[axis.index()] = s;
        glam::Quat::from_array(v)
    };
    let mut seed = 0x2545_f491_u32;
    let mut next = || {
        seed ^= seed << 13;
        seed ^= seed >> 17;
        seed ^= seed << 5;
        (seed as f32 / u32::MAX as f32 * 2.0 - 1.0) * 7.0
    };
    let mut conventions = 0;
    for a in "XYZ".chars() {
        for b in "XYZ".chars() {
            for c in "XYZ".chars() {
                if a == b || b == c {
                    continue;
                }
                for name in [format!("{a}{b}{c}"), format!("{a}{b}{c}").to_lowercase()] {
                    let conv: EulerConvention = name.parse().expect("a convention");
                    conventions += 1;
                    for _ in 0..2000 {
                        let t = [next(), next(), next()];
                        let q = |i: usize| axis_quat(conv.axes[i], t[i]);
                        let product = if conv.intrinsic {
                            q(0) * q(1) * q(2)
                        } else {
                            q(2) * q(1) * q(0)
                        };
                        let closed = coords_to_quat(CodecSpace::Euler, EulerLayout::new(conv), t);
                        // f32 equality: the same bits but for the sign of a zero.
                        assert_eq!(closed.to_array(), product.to_array(), "{name} {t:?}");
                    }
                }
            }
        }
    }
    assert_eq!(conventions, 24);
}

#[test]
fn the_acl_table_in_the_code_is_the_csv_in_the_data_folder() {
    // The demo, the CLI and the claims read ACL's three measured points from codec::ACL_21 (so
    // they work without the data folder); this checks the copy against its source.
    let Some(dir) = common::data::mocap_dir() else {
        return;
    };
    let csv = dir.join("../compression/acl-2.1-on-these-clips.csv");
    let text = std::fs::read_to_string(&csv).expect("the ACL CSV");
    let rows: Vec<Vec<&str>> = text
        .lines()
        .filter(|l| !l.starts_with('#') && !l.starts_with("file,") && !l.trim().is_empty())
        .map(|l| l.split(',').collect())
        .collect();
    assert_eq!(rows.len(), kaiten::codec::ACL_21.len());
    for r in rows {
        let a = kaiten::codec::acl_figure(r[0]).unwrap_or_else(|| panic!("{} in ACL_21", r[0]));
        let num = |i: usize| r[i].parse::<f64>().expect("a number");
        assert_eq!(a.cm_per_unit, num(1), "{}", r[0]);
        assert_eq!(a.frames as f64, num(2), "{}", r[0]);
        assert_eq!(a.joints as f64, num(3), "{}", r[0]);
        assert_eq!(a.acl_raw_bytes as f64, num(5), "{}", r[0]);
        assert_eq!(a.compressed_bytes as f64, num(6), "{}", r[0]);
        assert_eq!(a.max_error_cm, num(8), "{}", r[0]);
        assert_eq!(a.p99_error_cm, num(9), "{}", r[0]);
    }
}
