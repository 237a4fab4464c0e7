//! Each limit holds alone and so does their product: frames × joints (channels or none),
//! names × rows, triangles, pixels × samples, joint-frames × samples, each refused up front
//! with the limit and the product named.

use super::*;
use kaiten::mocap::asf_amc::{parse_amc, parse_asf};
use std::fmt::Write as _;

#[test]
fn channelless_joints_times_frames_are_refused_naming_the_clip_limit() {
    // 10,000 joints without channels × 100,000 frames: about 1 MB of text and 28 GB of poses.
    let text = channelless_bvh(9_999, 100_000);
    assert!(text.len() < 2 << 20, "{} bytes", text.len());
    let err = kaiten::mocap::bvh::parse(text.as_bytes(), Path::new("wide.bvh"))
        .expect_err("over the clip limit");
    let msg = err.to_string();
    assert!(msg.contains("clip limit"), "{msg}");
    assert!(
        msg.contains("100000 frames") && msg.contains("10000 joints"),
        "{msg}"
    );
    // The line of `Frames:`.
    assert_eq!(err.line(), Some(5 + 9_999 * 5 + 3), "{msg}");
    // Within the limit it loads: 100 frames.
    let small = channelless_bvh(9_999, 100);
    kaiten::mocap::bvh::parse(small.as_bytes(), Path::new("small.bvh")).expect("loads");
}

#[test]
fn asf_bones_without_dof_times_amc_frames_are_refused() {
    let mut bonedata = String::new();
    let mut hierarchy = String::from("    root");
    for b in 0..9_999 {
        let _ = write!(
            bonedata,
            "  begin\n    name b{b}\n    direction 0 1 0\n    length 1\n    axis 0 0 0 XYZ\n  end\n"
        );
        let _ = write!(hierarchy, " b{b}");
    }
    let asf = format!(
        ":version 1.10\n:units\n  angle deg\n:root\n   order TX TY TZ RX RY RZ\n   axis XYZ\n   \
         position 0 0 0\n   orientation 0 0 0\n:bonedata\n{bonedata}:hierarchy\n  begin\n\
         {hierarchy}\n  end\n"
    );
    let asf = parse_asf(asf.as_bytes(), Path::new("wide.asf")).expect("the skeleton reads");
    let mut amc = String::from(":FULLY-SPECIFIED\n:DEGREES\n");
    for f in 1..=10_000 {
        let _ = write!(amc, "{f}\nroot 0 0 0 0 0 0\n");
    }
    let err = parse_amc(&asf, amc.as_bytes(), Path::new("wide.amc")).expect_err("too big");
    let msg = err.to_string();
    assert!(
        msg.contains("clip limit") && msg.contains("10000 joints"),
        "{msg}"
    );
    assert!(msg.starts_with("wide.amc:"), "{msg}");
}

#[test]
fn a_joint_name_past_the_name_limit_is_refused_at_its_line() {
    let long = "N".repeat(100_000);
    let text = format!(
        "HIERARCHY\nROOT Hips\n{{\nOFFSET 0 0 0\nCHANNELS 3 Zrotation Xrotation Yrotation\n\
         JOINT {long}\n{{\nOFFSET 0 1 0\n}}\n}}\nMOTION\nFrames: 1\nFrame Time: 0.01\n0 0 0\n"
    );
    let err = kaiten::mocap::bvh::parse(text.as_bytes(), Path::new("long.bvh")).expect_err("long");
    assert_eq!(err.line(), Some(6), "{err}");
    let msg = err.to_string();
    assert!(
        msg.contains("name limit") && msg.contains("100000 bytes"),
        "{msg}"
    );
    assert!(
        msg.len() < 1_000,
        "the message quotes the start only: {} bytes",
        msg.len()
    );
}

#[test]
fn two_end_sites_of_one_joint_get_names_of_their_own() {
    let text = "HIERARCHY\nROOT Hips\n{\nOFFSET 0 0 0\nCHANNELS 3 Zrotation Xrotation Yrotation\n\
        End Site\n{\nOFFSET 0 1 0\n}\nEnd Site\n{\nOFFSET 0 -1 0\n}\n}\n\
        MOTION\nFrames: 1\nFrame Time: 0.01\n0 0 0\n";
    let motion = kaiten::mocap::bvh::parse(text.as_bytes(), Path::new("ends.bvh")).expect("reads");
    assert_eq!(
        motion.skeleton.point_names(),
        ["Hips", "Hips_end", "Hips_end2"]
    );
}

#[test]
fn an_amc_unit_keyword_after_a_frame_is_refused_at_its_line() {
    let asf = ":version 1.10\n:units\n  angle deg\n:root\n   order TX TY TZ RX RY RZ\n   axis XYZ\n   \
               position 0 0 0\n   orientation 0 0 0\n:bonedata\n:hierarchy\n  begin\n  end\n";
    let asf = parse_asf(asf.as_bytes(), Path::new("t.asf")).expect("reads");
    let amc = ":FULLY-SPECIFIED\n:DEGREES\n1\nroot 0 0 0 90 0 0\n2\nroot 0 0 0 90 0 0\n:RADIANS\n";
    let err = parse_amc(&asf, amc.as_bytes(), Path::new("t.amc")).expect_err("late :RADIANS");
    assert_eq!(err.line(), Some(7), "{err}");
    assert!(err.to_string().contains("before the first frame"), "{err}");
    // Before the frames it is the unit of every frame.
    let amc = ":FULLY-SPECIFIED\n:RADIANS\n1\nroot 0 0 0 0 0 0\n";
    parse_amc(&asf, amc.as_bytes(), Path::new("t.amc")).expect("reads");
}

#[test]
fn obj_weights_and_triangle_counts_are_checked_before_the_mesh_is_built() {
    for w in ["nan", "inf", "-inf"] {
        let text = format!("v 0 0 0\nv 1 0 0 {w}\nv 0 1 0\nf 1 2 3\n");
        let err = kaiten::mesh::parse_obj(&text, "w.obj").expect_err("a weight that is not finite");
        let msg = err.to_string();
        assert!(
            msg.starts_with("w.obj:2:") && msg.contains("weight"),
            "{w}: {msg}"
        );
    }
    let mut text = String::from("v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\n");
    // Quads: two triangles a line, so the limit passes on line 4 + MAX/2 + 1.
    let quads = kaiten::mesh::MAX_TRIANGLES / 2 + 1;
    text.push_str(&"f 1 2 4 3\n".repeat(quads));
    let err = kaiten::mesh::parse_obj(&text, "many.obj").expect_err("over the triangle limit");
    let msg = err.to_string();
    assert!(msg.contains("triangle limit"), "{msg}");
    assert!(
        msg.starts_with(&format!("many.obj:{}:", 4 + quads)),
        "{msg}"
    );
}

#[test]
fn an_obj_error_never_names_line_0() {
    // tobj refuses a face of one corner; where no line can be blamed the file is named alone.
    for text in ["v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1\n", "v 0 0 0\nf 1 1\n"] {
        if let Err(err) = kaiten::mesh::parse_obj(text, "bad.obj") {
            let msg = err.to_string();
            assert!(!msg.starts_with("bad.obj:0:"), "{msg}");
        }
    }
}

#[test]
fn closing_the_holes_of_many_loops_through_one_vertex_is_linear() {
    // 200,000 separate triangles sharing vertex 0, each a hole loop that passes through it.
    let n = 200_000u32;
    let mut positions = vec![glam::DVec3::ZERO];
    let mut triangles = Vec::new();
    for k in 0..n {
        let a = positions.len() as u32;
        let t = f64::from(k);
        positions.push(glam::DVec3::new(t.cos(), t.sin(), 1.0));
        positions.push(glam::DVec3::new(t.cos(), t.sin(), 2.0));
        triangles.push([a, a + 1, 0]);
    }
    let holes = within(Duration::from_secs(120), move || {
        let mut mesh = kaiten::physics::shapes::TriangleMesh {
            positions,
            triangles,
        };
        mesh.close_holes()
    });
    assert_eq!(holes, n as usize);
}

#[test]
fn bench_fk_frames_times_joints_is_refused_up_front() {
    let dir = scratch("bench-wide");
    let wide = dir.join("wide.bvh");
    let mut text = String::from(
        "HIERARCHY\nROOT Hips\n{\nOFFSET 0 0 0\nCHANNELS 3 Zrotation Xrotation Yrotation\n",
    );
    for j in 0..999 {
        let _ = writeln!(text, "JOINT J{j}\n{{\nOFFSET 0 1 0\nCHANNELS 0\n}}");
    }
    text.push_str("}\nMOTION\nFrames: 1\nFrame Time: 0.01\n0 0 0\n");
    std::fs::write(&wide, text).expect("writes");
    let out = kaiten_capped(&["bench", "fk", arg(&wide), "--frames", "100000"]);
    assert_eq!(
        out.status.code(),
        Some(1),
        "{:?} {}",
        out.status,
        stderr(&out)
    );
    let err = stderr(&out);
    assert!(
        err.contains("1 GiB") && err.contains("100000000 joint-frames"),
        "{err}"
    );
}

#[test]
fn shot_pixels_times_samples_are_refused_before_any_frame() {
    for (size, msaa, hint) in [
        ("8192x8192", "1", "smaller --size"),
        ("6000x6000", "4", "--msaa 1"),
    ] {
        let out = kaiten(&[
            "shot",
            "--demo",
            "title",
            "--size",
            size,
            "--msaa",
            msaa,
            "--out",
            "/dev/null",
        ]);
        assert_eq!(out.status.code(), Some(1), "{size}: {}", stderr(&out));
        let err = stderr(&out);
        assert!(err.contains("1 GiB") && err.contains(hint), "{size}: {err}");
    }
}

#[test]
fn a_length_unit_whose_figures_overflow_is_refused() {
    let out = kaiten_capped(&["smooth", "--builtin", "jump", "--cm-per-unit", "1e308"]);
    assert_eq!(out.status.code(), Some(1));
    assert!(stderr(&out).contains("at most 1e6"), "{}", stderr(&out));
}

#[test]
fn claims_and_smooth_are_refused_by_their_work_before_it_starts() {
    let dir = scratch("work-budget");
    let claims_file = dir.join("claims.bvh");
    std::fs::write(&claims_file, channelless_bvh(999, 3_000)).expect("writes");
    let smooth_file = dir.join("smooth.bvh");
    std::fs::write(&smooth_file, channelless_bvh(9_999, 100)).expect("writes");
    let cases: Vec<(Vec<String>, &str)> = vec![
        (
            vec![
                "claims".into(),
                arg(&claims_file).into(),
                "--no-timing".into(),
            ],
            "3000 frames x 1000 joints = 3000000",
        ),
        (
            vec![
                "smooth".into(),
                arg(&smooth_file).into(),
                "--sigma".into(),
                "1000".into(),
            ],
            "100 frames x 10000 joints x 6001 kernel taps x 4 space(s)",
        ),
        (
            vec![
                "compress".into(),
                arg(&claims_file).into(),
                "--components".into(),
                "4".into(),
            ],
            "PCA work 3 space(s) x (3000 frames x 4000 dims x 3000 + 3000^3)",
        ),
    ];
    for (args, product) in cases {
        let shown = format!("{args:?}");
        let out = within(Duration::from_secs(120), move || {
            let args: Vec<&str> = args.iter().map(String::as_str).collect();
            kaiten_capped(&args)
        });
        assert_eq!(out.status.code(), Some(1), "{shown}: {:?}", out.status);
        let err = stderr(&out);
        assert!(
            err.contains(product) && err.contains("limit"),
            "{shown}: {err}"
        );
    }
}

#[test]
fn a_mesh_whose_overdraw_is_past_the_limit_is_refused_before_any_frame() {
    // 375,000 copies of one triangle (a 3 MB OBJ): each covers half the mesh's box, so every
    // frame would shade each pixel it covers 187,500 times.
    let dir = scratch("overdraw");
    let obj = dir.join("stack.obj");
    let mut text = String::from("v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\n");
    text.push_str(&"f 1 2 3\n".repeat(375_000));
    std::fs::write(&obj, text).expect("writes");
    let out = within(Duration::from_secs(120), {
        let obj = arg(&obj).to_string();
        move || {
            kaiten(&[
                "shot",
                "--demo",
                "title",
                "--mesh",
                &obj,
                "--size",
                "64x64",
                "--out",
                "/dev/null",
            ])
        }
    });
    assert_eq!(out.status.code(), Some(1), "{}", stderr(&out));
    let err = stderr(&out);
    assert!(
        err.contains("stack.obj") && err.contains("overdraw limit is 32") && err.contains("187500"),
        "{err}"
    );
}

#[test]
fn closed_scans_are_far_inside_the_overdraw_limit() {
    let bunny = kaiten::mesh::parse_obj(kaiten::mesh::BUNNY_OBJ, "bunny.obj").expect("the bunny");
    let d = bunny.overdraw();
    // A closed surface seen along any axis is covered about twice (front and back); the
    // largest face of the box is at least the largest silhouette, so the figure is a few.
    assert!((1.5..4.0).contains(&d), "bunny overdraw {d}");
    let square = kaiten::mesh::parse_obj("v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3 4\n", "sq")
        .expect("a square");
    assert!(
        (square.overdraw() - 1.0).abs() < 1e-6,
        "{}",
        square.overdraw()
    );
}

#[test]
fn ik_iterations_times_targets_times_joints_is_refused_up_front() {
    // 10,000 joints (a root and 9,999 children, 30,000 channels: every limit kept), 256
    // targets, 10,000 iterations: 2.56·10¹⁰ joint-iterations of Jacobians.
    let dir = scratch("ik-wide");
    let wide = dir.join("wide.bvh");
    let mut text = String::from(
        "HIERARCHY\nROOT Hips\n{\nOFFSET 0 0 0\nCHANNELS 3 Zrotation Xrotation Yrotation\n",
    );
    for j in 0..9_999 {
        let _ = writeln!(
            text,
            "JOINT J{j}\n{{\nOFFSET 0 1 0\nCHANNELS 3 Zrotation Xrotation Yrotation\n}}"
        );
    }
    text.push_str("}\nMOTION\nFrames: 1\nFrame Time: 0.01\n");
    text.push_str(&"0 ".repeat(30_000));
    text.push('\n');
    std::fs::write(&wide, text).expect("writes");
    let targets: Vec<String> = (0..256).map(|j| format!("J{j}=1,2,3")).collect();
    let mut args = vec!["ik", arg(&wide), "--max-iterations", "10000"];
    for t in &targets {
        args.extend(["--target", t.as_str()]);
    }
    let start = Instant::now();
    let mut child = Command::new(env!("CARGO_BIN_EXE_kaiten"))
        .args(&args)
        .stdout(Stdio::null())
        .stderr(Stdio::piped())
        .spawn()
        .expect("kaiten runs");
    let status = loop {
        if let Some(status) = child.try_wait().expect("waits") {
            break status;
        }
        if start.elapsed() > Duration::from_secs(60) {
            let _ = child.kill();
            panic!("kaiten ik still solving after 60 s: the budget was not checked first");
        }
        std::thread::sleep(Duration::from_millis(20));
    };
    let mut err = String::new();
    std::io::Read::read_to_string(&mut child.stderr.take().expect("piped"), &mut err)
        .expect("reads");
    assert_eq!(status.code(), Some(1), "{status:?} {err}");
    assert!(
        err.contains("10000 iterations x 256 targets x") && err.contains("limit"),
        "{err}"
    );
}

#[test]
fn a_file_of_exactly_the_value_limit_is_refused_by_the_clip_limit_at_its_frames_line() {
    // 6 joints of 6 channels × 932,067 frames: 33,554,412 values, just inside the 32 Mi value
    // limit and the frame limit, but 290.8 MB of clip (6 × 28 + 36 × 4 bytes a frame) past the
    // 256 MiB clip limit. The frames are never written: the refusal comes at `Frames:`, before
    // any frame is read.
    let channels = "CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation";
    let mut text = format!("HIERARCHY\nROOT Hips\n{{\nOFFSET 0 0 0\n{channels}\n");
    for j in 0..5 {
        let _ = write!(text, "JOINT J{j}\n{{\nOFFSET 0 1 0\n{channels}\n");
    }
    text.push_str("End Site\n{\nOFFSET 0 1 0\n}\n");
    text.push_str(&"}\n".repeat(6));
    text.push_str("MOTION\nFrames: 932067\n");
    let frames_line = text.lines().count();
    text.push_str("Frame Time: 0.01\n");
    text.push_str(&"0 ".repeat(36));
    text.push('\n');
    let dir = scratch("value-limit");
    let file = dir.join("values.bvh");
    std::fs::write(&file, text).expect("writes");
    for args in [
        &["claims"][..],
        &["smooth"],
        &["compress", "--components", "2"],
        &["fk"],
    ] {
        let tool = args[0];
        let out = kaiten_capped(&[args, &[arg(&file)]].concat());
        let err = stderr(&out);
        assert_eq!(out.status.code(), Some(1), "{tool}: {:?} {err}", out.status);
        assert!(
            err.contains(&format!("values.bvh:{frames_line}:")) && err.contains("clip limit"),
            "{tool}: {err}"
        );
    }
}
