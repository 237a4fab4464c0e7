//! Malformed input: every case gives an error naming the file, the line and what was expected,
//! never a panic.

use crate::common;

use kaiten::mocap::{MocapError, asf_amc, bvh};
use kaiten::text::Lang;
use std::path::Path;

/// A small valid BVH; line numbers below refer to it.
const GOOD_BVH: &str = common::data::SMALL_BVH;

const GOOD_ASF: &str = ":version 1.10
:name test
:units
  mass 1.0
  length 0.45
  angle deg
:root
   order TX TY TZ RX RY RZ
   axis XYZ
   position 0 0 0
   orientation 0 0 0
:bonedata
  begin
     id 1
     name lfemur
     direction 0 -1 0
     length 7
     axis 0 0 20 XYZ
    dof rx ry rz
    limits (-160.0 20.0)
           (-70.0 70.0)
           (-60.0 70.0)
  end
:hierarchy
  begin
    root lfemur
  end
";

const GOOD_AMC: &str = "#!OML:ASF test.asf
:FULLY-SPECIFIED
:DEGREES
1
root 0 17 0 0 0 0
lfemur 10 0 0
2
root 0 17 1 0 0 0
lfemur 20 0 0
";

/// `text` with 1-based line `n` replaced by `with` (`None` deletes it).
fn edit(text: &str, n: usize, with: Option<&str>) -> String {
    let mut lines: Vec<&str> = text.lines().collect();
    match with {
        Some(w) => lines[n - 1] = w,
        None => {
            lines.remove(n - 1);
        }
    }
    lines.join("\n") + "\n"
}

fn insert(text: &str, after: usize, line: &str) -> String {
    let mut lines: Vec<&str> = text.lines().collect();
    lines.insert(after, line);
    lines.join("\n") + "\n"
}

fn check(
    name: &str,
    result: Result<impl std::fmt::Debug, MocapError>,
    path: &str,
    line: usize,
    expect: &str,
) {
    let err = match result {
        Ok(v) => panic!("{name}: parsed although malformed: {v:?}"),
        Err(e) => e,
    };
    let shown = err.to_string();
    assert_eq!(err.line(), Some(line), "{name}: {shown}");
    assert!(
        shown.starts_with(&format!("{path}:{line}: ")),
        "{name}: {shown}"
    );
    assert!(shown.contains(expect), "{name}: {shown:?} lacks {expect:?}");
    // The same error in Japanese (the window's banner): the file and line, and no English
    // phrase (tests/viewer/settings.rs shows the check finds the English one).
    let ja = err.message().of(Lang::Ja);
    assert!(
        ja.starts_with(&format!("{path} の {line} 行目: ")),
        "{name}: {ja}"
    );
    assert_eq!(common::data::english_run(&ja), None, "{name}: {ja}");
}

#[test]
fn good_inputs_parse() {
    let m =
        bvh::parse(GOOD_BVH.as_bytes(), Path::new("good.bvh")).unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(m.clip.frame_count(), 2);
    let asf = asf_amc::parse_asf(GOOD_ASF.as_bytes(), Path::new("t.asf"))
        .unwrap_or_else(|e| panic!("{e}"));
    let m = asf_amc::parse_amc(&asf, GOOD_AMC.as_bytes(), Path::new("t.amc"))
        .unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(m.clip.frame_count(), 2);
}

#[test]
fn malformed_bvh_cases() {
    let g = GOOD_BVH;
    let garbage: Vec<u8> = (0u32..600)
        .map(|i| (i.wrapping_mul(2_654_435_761) >> 13) as u8)
        .collect();
    let mut bad_frame = g.as_bytes().to_vec();
    let at = g.find("1 10 0 10").unwrap_or_default();
    bad_frame[at + 2] = 0xff;
    let cases: Vec<(&str, Vec<u8>, usize, &str)> = vec![
        ("empty file", b"".to_vec(), 1, "empty file"),
        ("only blank lines", b"\n \r\n\t\n".to_vec(), 1, "empty file"),
        ("binary garbage", garbage, 1, "expected `HIERARCHY`"),
        (
            "no HIERARCHY",
            edit(g, 1, None).into_bytes(),
            1,
            "expected `HIERARCHY`, found `ROOT`",
        ),
        (
            "missing { after ROOT",
            edit(g, 3, None).into_bytes(),
            3,
            "expected `{`, found `OFFSET`",
        ),
        (
            "missing } of End Site",
            edit(g, 13, None).into_bytes(),
            15,
            "inside joint `Hips`, found `MOTION`",
        ),
        ("extra }", insert(g, 15, "}").into_bytes(), 16, "extra `}`"),
        (
            "OFFSET with two values",
            edit(g, 8, Some("OFFSET 0 5")).into_bytes(),
            9,
            "expected the OFFSET z value, found `CHANNELS`",
        ),
        (
            "OFFSET not a number",
            edit(g, 8, Some("OFFSET 0 five 0")).into_bytes(),
            8,
            "expected the OFFSET y value, found `five`",
        ),
        (
            "unknown channel",
            edit(g, 9, Some("CHANNELS 3 Zrotation Wrotation Yrotation")).into_bytes(),
            9,
            "channel name (Xposition … Zrotation) for joint `Chest`, found `Wrotation`",
        ),
        (
            "absurd channel count",
            edit(g, 9, Some("CHANNELS 99999999999 Zrotation")).into_bytes(),
            9,
            "channel count from 0 to 6",
        ),
        (
            "fewer channel names than declared",
            edit(g, 9, Some("CHANNELS 4 Zrotation Xrotation Yrotation")).into_bytes(),
            10,
            "expected a channel name",
        ),
        (
            "JOINT without a name",
            edit(g, 6, Some("JOINT")).into_bytes(),
            7,
            "expected a name after `JOINT`, found `{`",
        ),
        (
            "CHANNELS in an End Site",
            insert(g, 12, "CHANNELS 1 Xrotation").into_bytes(),
            13,
            "expected `}` closing the End Site",
        ),
        (
            "no channels at all",
            edit(&edit(g, 9, Some("")), 5, Some("")).into_bytes(),
            16,
            "joints with CHANNELS",
        ),
        (
            "hierarchy cut short",
            g.lines()
                .take(8)
                .collect::<Vec<_>>()
                .join("\n")
                .into_bytes(),
            8,
            "found the end of the file",
        ),
        (
            "no MOTION",
            g.lines()
                .take(15)
                .collect::<Vec<_>>()
                .join("\n")
                .into_bytes(),
            15,
            "expected `ROOT` or `MOTION`, found the end of the file",
        ),
        (
            "Frames: without a count",
            edit(g, 17, Some("Frames:")).into_bytes(),
            18,
            "frame count from 1 to 1000000 after `Frames:`, found `Frame`",
        ),
        (
            "negative frame count",
            edit(g, 17, Some("Frames: -3")).into_bytes(),
            17,
            "frame count",
        ),
        (
            "declared frames > data",
            edit(g, 17, Some("Frames: 3")).into_bytes(),
            21,
            "expected 3 frames as `Frames:` declared, found the end of the file after 2",
        ),
        (
            "absurd declared frames",
            edit(g, 17, Some("Frames: 18446744073709551615")).into_bytes(),
            17,
            "found `18446744073709551615` (the frame limit is 1000000)",
        ),
        (
            "declared frames < data",
            edit(g, 17, Some("Frames: 1")).into_bytes(),
            20,
            "expected the end of the file after 1 frames",
        ),
        (
            "zero frame time",
            edit(g, 18, Some("Frame Time: 0")).into_bytes(),
            18,
            "expected a frame time from 0.000001 to 3600 seconds",
        ),
        (
            "frame time not a number",
            edit(g, 18, Some("Frame Time: fast")).into_bytes(),
            18,
            "found `fast`",
        ),
        (
            "too few values on a frame line",
            edit(g, 20, Some("1 10 0 10 20 30 5 5")).into_bytes(),
            20,
            "expected 9 values on a frame line, found 8",
        ),
        (
            "too many values on a frame line",
            edit(g, 19, Some("0 10 0 0 0 0 0 0 0 0")).into_bytes(),
            19,
            "expected 9 values on a frame line, found more",
        ),
        (
            "non-number in frame data",
            edit(g, 20, Some("1 10 0 10 x 30 5 5 5")).into_bytes(),
            20,
            "expected a number in frame data, found `x`",
        ),
        (
            "infinity in frame data",
            edit(g, 20, Some("1 10 0 10 inf 30 5 5 5")).into_bytes(),
            20,
            "found `inf`",
        ),
        (
            "number too large for f32",
            edit(g, 20, Some("1 10 0 10 1e39 30 5 5 5")).into_bytes(),
            20,
            "found `1e39`",
        ),
        (
            "binary byte in frame data",
            bad_frame,
            20,
            "expected a number in frame data, found `\\xff0`",
        ),
    ];
    assert!(cases.len() >= 20);
    for (name, bytes, line, expect) in cases {
        check(
            name,
            bvh::parse(&bytes, Path::new("bad.bvh")),
            "bad.bvh",
            line,
            expect,
        );
    }
}

#[test]
fn malformed_asf_amc_cases() {
    let asf_cases: Vec<(&str, String, usize, &str)> = vec![
        ("empty ASF", String::new(), 1, "empty file"),
        (
            "bone without end",
            edit(GOOD_ASF, 23, None),
            23,
            "expected `end` closing the bone, found `:hierarchy`",
        ),
        (
            "unknown bone in hierarchy",
            edit(GOOD_ASF, 26, Some("root lfemur rfemur")),
            26,
            "found `rfemur`",
        ),
        (
            "unknown DOF",
            edit(GOOD_ASF, 19, Some("dof rx rw")),
            19,
            "expected bone DOFs rx, ry, rz, found `rw`",
        ),
        (
            "direction not a number",
            edit(GOOD_ASF, 16, Some("direction 0 down 0")),
            16,
            "expected the bone direction y, found `down`",
        ),
        (
            "no hierarchy",
            GOOD_ASF.lines().take(23).collect::<Vec<_>>().join("\n"),
            23,
            "expected a `:hierarchy` section",
        ),
        (
            "bone outside the hierarchy",
            edit(GOOD_ASF, 26, Some("")),
            13,
            "bone `lfemur` is not in the :hierarchy",
        ),
        (
            "unknown section",
            edit(GOOD_ASF, 2, Some(":colour red")),
            2,
            "expected an ASF section",
        ),
    ];
    for (name, text, line, expect) in asf_cases {
        check(
            name,
            asf_amc::parse_asf(text.as_bytes(), Path::new("bad.asf")),
            "bad.asf",
            line,
            expect,
        );
    }
    let asf = asf_amc::parse_asf(GOOD_ASF.as_bytes(), Path::new("t.asf"))
        .unwrap_or_else(|e| panic!("{e}"));
    let amc_cases: Vec<(&str, String, usize, &str)> = vec![
        (
            "empty AMC",
            String::new(),
            1,
            "expected AMC frames, found none",
        ),
        (
            "unknown bone",
            edit(GOOD_AMC, 6, Some("rfemur 10 0 0")),
            6,
            "expected a bone of the ASF, found `rfemur`",
        ),
        (
            "too few values",
            edit(GOOD_AMC, 6, Some("lfemur 10 0")),
            6,
            "expected 3 values for bone `lfemur`, found 2",
        ),
        (
            "too many values",
            edit(GOOD_AMC, 6, Some("lfemur 10 0 0 0")),
            6,
            "found more",
        ),
        (
            "non-number",
            edit(GOOD_AMC, 9, Some("lfemur 20 zero 0")),
            9,
            "expected a number for bone `lfemur`, found `zero`",
        ),
        (
            "bone missing from a frame",
            edit(GOOD_AMC, 6, None),
            6,
            "expected a line for bone `lfemur` in frame 1",
        ),
        (
            "bone twice in a frame",
            insert(GOOD_AMC, 6, "lfemur 1 2 3"),
            7,
            "appears twice",
        ),
        (
            "frame numbers skip",
            edit(GOOD_AMC, 7, Some("3")),
            7,
            "expected frame 2, found frame 3",
        ),
        (
            "values before a frame number",
            edit(GOOD_AMC, 4, None),
            4,
            "expected a frame number, found `root`",
        ),
    ];
    for (name, text, line, expect) in amc_cases {
        check(
            name,
            asf_amc::parse_amc(&asf, text.as_bytes(), Path::new("bad.amc")),
            "bad.amc",
            line,
            expect,
        );
    }
}

#[test]
fn missing_file_names_the_path() {
    let err = bvh::load(Path::new("/nonexistent/dir/x.bvh"))
        .err()
        .unwrap_or_else(|| panic!());
    assert!(matches!(err, MocapError::Io { .. }));
    assert!(
        err.to_string().starts_with("/nonexistent/dir/x.bvh: "),
        "{err}"
    );
}

// ---- Files from the wild and hostile input. ----

/// An ASF of `root_section` (or none), `bonedata` bones and `hierarchy` lines.
fn asf_of(root_section: Option<&str>, bonedata: &str, hierarchy: &str) -> String {
    let root = root_section.map_or(String::new(), |r| format!(":root\n{r}\n"));
    format!(
        ":version 1.10\n:units\n  angle deg\n{root}:bonedata\n{bonedata}:hierarchy\n  begin\n{hierarchy}\n  end\n"
    )
}

fn bone(name: &str, dof: &str) -> String {
    format!(
        "  begin\n    name {name}\n    direction 0 1 0\n    length 1\n    axis 0 0 0 XYZ\n{dof}  end\n"
    )
}

#[test]
fn asf_shapes_that_panicked_or_blamed_the_wrong_thing() {
    let lfemur = bone("lfemur", "    dof rx ry rz\n");
    let still = bone("lfemur", "");
    let order = "   order TX TY TZ RX RY RZ\n   axis XYZ";
    // Lines: 1 :version, 2 :units, 3 angle, 4 :root, 5 order, 6 axis, 7 :bonedata, …
    let cases: Vec<(&str, String, usize, &str)> = vec![
        (
            "no :root order and no bone dof (chunk size must be non-zero)",
            asf_of(Some("   axis XYZ"), &still, "    root lfemur"),
            4,
            "expected channels to animate (`order` in :root or `dof` in a bone), found none",
        ),
        (
            "no bones, hierarchy `root root` (index out of bounds)",
            asf_of(Some(order), "", "    root root"),
            10,
            "expected bones under `root`, found `root`: the root has no parent",
        ),
        (
            "root listed as a child",
            asf_of(Some(order), &lfemur, "    root lfemur\n    lfemur root"),
            18,
            "expected bones under `lfemur`, found `root`",
        ),
        (
            "a cycle detached from the root",
            asf_of(
                Some(order),
                &(lfemur.clone() + &bone("a", "    dof rx\n") + &bone("b", "    dof rx\n")),
                "    root lfemur\n    a b\n    b a",
            ),
            33,
            "found `a` in a cycle of parents detached from it (a ← b ← a)",
        ),
        (
            "no :root section",
            asf_of(None, &lfemur, "    root lfemur"),
            15,
            "expected a `:root` section",
        ),
        (
            "a bone named like another's End Site",
            asf_of(
                Some(order),
                &(lfemur.clone() + &bone("lfemur_end", "    dof rx\n")),
                "    root lfemur lfemur_end",
            ),
            8,
            "End Site `lfemur_end`",
        ),
        (
            "a second parent names the first",
            asf_of(
                Some(order),
                &(lfemur.clone() + &bone("a", "    dof rx\n")),
                "    root lfemur a\n    lfemur a",
            ),
            25,
            "bone `a` is given a second parent (the first on line 24)",
        ),
        (
            "offsets near the f32 limit",
            asf_of(
                Some(order),
                &(bone("lfemur", "    dof rx\n").replace("length 1", "length 3e38")
                    + &bone("a", "    dof rx\n").replace("length 1", "length 3e38")),
                "    root lfemur\n    lfemur a",
            ),
            15,
            "expected offsets whose sum stays finite in f32, found End Site `a_end`",
        ),
    ];
    for (name, text, line, expect) in cases {
        check(
            name,
            asf_amc::parse_asf(text.as_bytes(), Path::new("bad.asf")),
            "bad.asf",
            line,
            expect,
        );
    }
}

#[test]
fn amc_frame_numbers_at_the_i64_limit_and_non_finite_fk() {
    let asf = asf_amc::parse_asf(GOOD_ASF.as_bytes(), Path::new("t.asf"))
        .unwrap_or_else(|e| panic!("{e}"));
    let max = i64::MAX;
    let text =
        format!("{max}\nroot 0 0 0 0 0 0\nlfemur 0 0 0\n0\nroot 0 0 0 0 0 0\nlfemur 0 0 0\n");
    check(
        "i64::MAX then 0",
        asf_amc::parse_amc(&asf, text.as_bytes(), Path::new("bad.amc")),
        "bad.amc",
        4,
        &format!("expected no frame after frame {max} (the largest frame number), found frame 0"),
    );
    let huge = edit(GOOD_AMC, 8, Some("root 0 3e38 1 0 0 0"));
    let huge = edit(&huge, 5, Some("root 0 3e38 0 0 0 0"));
    let asf_far = edit(GOOD_ASF, 17, Some("     length 3e38"));
    let asf_far = edit(&asf_far, 16, Some("     direction 0 1 0"));
    let far = asf_amc::parse_asf(asf_far.as_bytes(), Path::new("t.asf"))
        .unwrap_or_else(|e| panic!("{e}"));
    check(
        "root position plus a bone near the f32 limit",
        asf_amc::parse_amc(&far, huge.as_bytes(), Path::new("bad.amc")),
        "bad.amc",
        4,
        "stays finite in f32, found End Site `lfemur_end`",
    );
}

#[test]
fn bvh_shapes_with_misleading_or_missing_errors() {
    let g = GOOD_BVH;
    let cases: Vec<(&str, Vec<u8>, usize, &str)> = vec![
        (
            "tiny positive frame time",
            edit(g, 18, Some("Frame Time: 1e-50")).into_bytes(),
            18,
            "expected a frame time from 0.000001 to 3600 seconds after `Frame Time:`, found `1e-50`",
        ),
        (
            "frame count past u64",
            edit(g, 17, Some("Frames: 18446744073709551616")).into_bytes(),
            17,
            "found `18446744073709551616` (the frame limit is 1000000)",
        ),
        (
            "frame count past the limit",
            edit(g, 17, Some("Frames: 1000001")).into_bytes(),
            17,
            "(the frame limit is 1000000)",
        ),
        (
            "duplicate joint names",
            edit(g, 6, Some("JOINT Hips")).into_bytes(),
            6,
            "expected a joint name used once, found `Hips` again (first on line 2)",
        ),
        (
            "a joint named like an End Site",
            insert(
                g,
                13,
                "JOINT Chest_end\n{\nOFFSET 0 1 0\nCHANNELS 1 Xrotation\n}",
            )
            .into_bytes(),
            12,
            "End Site `Chest_end` and a joint of that name (line 14)",
        ),
        (
            "offsets near the f32 limit",
            edit(
                &edit(g, 8, Some("OFFSET 0 3e38 0")),
                12,
                Some("OFFSET 0 3e38 0"),
            )
            .into_bytes(),
            12,
            "found End Site `Chest_end` at",
        ),
        (
            "a frame whose FK overflows",
            edit(
                &edit(g, 8, Some("OFFSET 0 3e38 0")),
                20,
                Some("1 3e38 0 10 20 30 5 0.5 -5"),
            )
            .into_bytes(),
            20,
            "found joint `Chest` at a non-finite position in frame 2",
        ),
    ];
    for (name, bytes, line, expect) in cases {
        check(
            name,
            bvh::parse(&bytes, Path::new("bad.bvh")),
            "bad.bvh",
            line,
            expect,
        );
    }
}

/// A BVH of `n` joints, nested (`deep`) or all children of the root, each with `channels`.
fn generated_bvh(n: usize, deep: bool, channels: &str) -> String {
    let mut s = String::from(
        "HIERARCHY\nROOT r\n{\nOFFSET 0 0 0\nCHANNELS 3 Xrotation Yrotation Zrotation\n",
    );
    for i in 1..n {
        s.push_str(&format!("JOINT j{i}\n{{\nOFFSET 0 1 0\n{channels}\n"));
        if !deep {
            s.push_str("}\n");
        }
    }
    if deep {
        s.push_str(&"}\n".repeat(n - 1));
    }
    s.push_str("}\nMOTION\nFrames: 1\nFrame Time: 0.01\n");
    s
}

/// The line of `JOINT j{i}` in [`generated_bvh`]: 5 header lines, then 4 (deep) or 5 per joint.
fn joint_line(i: usize, deep: bool) -> usize {
    5 + (i - 1) * if deep { 4 } else { 5 } + 1
}

#[test]
fn bvh_limits_refuse_deep_wide_and_huge_skeletons() {
    use kaiten::mocap::limits::{MAX_CHANNELS, MAX_DEPTH, MAX_JOINTS};
    let none = "CHANNELS 0";
    let cases: Vec<(&str, String, usize, String)> = vec![
        (
            "100,000 nested joints",
            generated_bvh(100_000, true, none),
            joint_line(MAX_DEPTH, true),
            format!(
                "nested at most {MAX_DEPTH} deep (the depth limit), found `j{MAX_DEPTH}` deeper"
            ),
        ),
        (
            "1,000,000 flat joints",
            generated_bvh(1_000_000, false, none),
            joint_line(MAX_JOINTS, false),
            format!(
                "expected at most {MAX_JOINTS} joints (the joint limit), found more at `j{MAX_JOINTS}`"
            ),
        ),
        (
            "just past the joint limit",
            generated_bvh(MAX_JOINTS + 1, false, none),
            joint_line(MAX_JOINTS, false),
            "(the joint limit)".into(),
        ),
        (
            "past the channel limit",
            generated_bvh(
                MAX_JOINTS,
                false,
                "CHANNELS 6 Xposition Yposition Zposition Xrotation Yrotation Zrotation",
            ),
            joint_line(MAX_CHANNELS / 6, false) + 3,
            format!("expected at most {MAX_CHANNELS} channels in all (the channel limit)"),
        ),
    ];
    for (name, text, line, expect) in cases {
        check(
            name,
            bvh::parse(text.as_bytes(), Path::new("big.bvh")),
            "big.bvh",
            line,
            &expect,
        );
    }
    // Frames × channels past the value limit, refused at `Frames:` before reading any frame.
    let wide = generated_bvh(
        1_000,
        false,
        "CHANNELS 6 Xposition Yposition Zposition Xrotation Yrotation Zrotation",
    )
    .replace("Frames: 1", "Frames: 10000");
    let frames_line = wide
        .lines()
        .position(|l| l.starts_with("Frames:"))
        .unwrap_or_default()
        + 1;
    check(
        "frames × channels past the value limit",
        bvh::parse(wide.as_bytes(), Path::new("big.bvh")),
        "big.bvh",
        frames_line,
        "(the value limit), found 10000 frames of 5997 channels declared",
    );
    // Just inside the depth limit still loads (with its one frame of 3 values).
    let ok = generated_bvh(MAX_DEPTH, true, none) + "0 0 0\n";
    let m = bvh::parse(ok.as_bytes(), Path::new("deep.bvh")).unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(m.skeleton.joint_count(), MAX_DEPTH);
}

/// `text` in each encoding and line ending real exporters write.
fn encodings(text: &str) -> Vec<(&'static str, Vec<u8>)> {
    let lf = text.replace("\r\n", "\n");
    let utf16 = |be: bool| {
        let mut v = if be {
            vec![0xFE, 0xFF]
        } else {
            vec![0xFF, 0xFE]
        };
        for u in lf.encode_utf16() {
            v.extend(if be { u.to_be_bytes() } else { u.to_le_bytes() });
        }
        v
    };
    vec![
        ("LF", lf.clone().into_bytes()),
        ("CRLF", lf.replace('\n', "\r\n").into_bytes()),
        ("CR only", lf.replace('\n', "\r").into_bytes()),
        (
            "UTF-8 BOM",
            [&[0xEF, 0xBB, 0xBF][..], lf.as_bytes()].concat(),
        ),
        (
            "UTF-8 BOM + CR",
            [&[0xEF, 0xBB, 0xBF][..], lf.replace('\n', "\r").as_bytes()].concat(),
        ),
        ("UTF-16 LE", utf16(false)),
        ("UTF-16 BE", utf16(true)),
    ]
}

#[test]
fn encodings_and_line_endings_read_alike_and_keep_line_numbers() {
    let want =
        bvh::parse(GOOD_BVH.as_bytes(), Path::new("a.bvh")).unwrap_or_else(|e| panic!("{e}"));
    let asf = asf_amc::parse_asf(GOOD_ASF.as_bytes(), Path::new("a.asf"))
        .unwrap_or_else(|e| panic!("{e}"));
    let amc = asf_amc::parse_amc(&asf, GOOD_AMC.as_bytes(), Path::new("a.amc"))
        .unwrap_or_else(|e| panic!("{e}"));
    // Bytes in memory and a file streamed from disk alike.
    let dir = scratch("encodings");
    for (how, bytes) in encodings(GOOD_BVH) {
        let got = bvh::parse(&bytes, Path::new("a.bvh")).unwrap_or_else(|e| panic!("{how}: {e}"));
        assert_eq!(got, want, "{how}");
        let file = dir.join("a.bvh");
        std::fs::write(&file, &bytes).unwrap_or_else(|e| panic!("{e}"));
        let loaded = bvh::load(&file).unwrap_or_else(|e| panic!("{how}: {e}"));
        assert_eq!(loaded, want, "{how}, from a file");
    }
    for (how, bytes) in encodings(GOOD_ASF) {
        let got =
            asf_amc::parse_asf(&bytes, Path::new("a.asf")).unwrap_or_else(|e| panic!("{how}: {e}"));
        assert_eq!(got, asf, "{how}");
        let owned =
            asf_amc::parse_asf(bytes, Path::new("a.asf")).unwrap_or_else(|e| panic!("{how}: {e}"));
        assert_eq!(owned, asf, "{how}, owned");
    }
    for (how, bytes) in encodings(GOOD_AMC) {
        let got = asf_amc::parse_amc(&asf, &bytes, Path::new("a.amc"))
            .unwrap_or_else(|e| panic!("{how}: {e}"));
        assert_eq!(got, amc, "{how}");
        let owned = asf_amc::parse_amc(&asf, bytes, Path::new("a.amc"))
            .unwrap_or_else(|e| panic!("{how}: {e}"));
        assert_eq!(owned, amc, "{how}, owned");
    }
    // Errors keep their line under every encoding.
    let bad_bvh = edit(GOOD_BVH, 20, Some("1 10 0 10 x 30 5 5 5"));
    for (how, bytes) in encodings(&bad_bvh) {
        check(
            how,
            bvh::parse(&bytes, Path::new("e.bvh")),
            "e.bvh",
            20,
            "found `x`",
        );
        let file = dir.join("e.bvh");
        std::fs::write(&file, &bytes).unwrap_or_else(|e| panic!("{e}"));
        check(
            how,
            bvh::load(&file),
            &file.display().to_string(),
            20,
            "found `x`",
        );
    }
    let bad_amc = edit(GOOD_AMC, 9, Some("lfemur 20 zero 0"));
    for (how, bytes) in encodings(&bad_amc) {
        check(
            how,
            asf_amc::parse_amc(&asf, &bytes, Path::new("e.amc")),
            "e.amc",
            9,
            "found `zero`",
        );
    }
    // UTF-16 that does not decode is an error at its line, not garbage.
    let mut odd = encodings(GOOD_BVH).swap_remove(5).1;
    odd.push(b'1');
    check(
        "odd UTF-16",
        bvh::parse(&odd, Path::new("o.bvh")),
        "o.bvh",
        21,
        "odd number of bytes",
    );
    let mut lone = encodings("HIERARCHY\nROOT").swap_remove(5).1;
    lone.extend([0x00, 0xD8]);
    check(
        "unpaired surrogate",
        bvh::parse(&lone, Path::new("s.bvh")),
        "s.bvh",
        2,
        "unpaired surrogate 0xd800",
    );
}

/// A fresh scratch directory for this test binary.
fn scratch(name: &str) -> std::path::PathBuf {
    let dir = std::env::temp_dir().join(format!("kaiten-malformed-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap_or_else(|e| panic!("{e}"));
    dir
}

/// Runs `f` on a thread and fails the test if it takes more than 10 s (a FIFO can block a
/// reader forever; the stuck thread is left behind).
fn within_10s<T: Send + 'static>(f: impl FnOnce() -> T + Send + 'static) -> T {
    let (tx, rx) = std::sync::mpsc::channel();
    std::thread::spawn(move || {
        let _ = tx.send(f());
    });
    rx.recv_timeout(std::time::Duration::from_secs(10))
        .unwrap_or_else(|_| panic!("the reader did not return within 10 s"))
}

#[test]
fn non_regular_files_and_files_over_the_limit_are_refused() {
    use kaiten::mocap::{limits::MAX_FILE_BYTES, read_limited};
    let dir = scratch("nonregular");
    let mut paths = vec![(dir.clone(), "a directory")];
    for dev in ["/dev/zero", "/dev/urandom"] {
        if Path::new(dev).exists() {
            paths.push((dev.into(), "a character device"));
        }
    }
    let fifo = dir.join("pipe.bvh");
    if std::process::Command::new("mkfifo")
        .arg(&fifo)
        .status()
        .is_ok_and(|s| s.success())
    {
        paths.push((fifo, "a FIFO (named pipe)"));
    }
    for (p, kind) in paths {
        let shown = p.display().to_string();
        let err = within_10s(move || bvh::load(&p).err().map(|e| e.to_string()));
        let err = err.unwrap_or_else(|| panic!("{shown} loaded"));
        assert_eq!(
            err,
            format!("{shown}: expected a regular file, found {kind}")
        );
    }
    // Over the limit: refused from the size alone, and by the capped read.
    let small = dir.join("small.bvh");
    std::fs::write(&small, GOOD_BVH).unwrap_or_else(|e| panic!("{e}"));
    let err = read_limited(&small, 10).err().map(|e| e.to_string());
    assert_eq!(
        err.as_deref(),
        Some("expected a file of at most 10 bytes (the read limit), found a larger one")
    );
    assert_eq!(
        read_limited(&small, GOOD_BVH.len() as u64).ok().as_deref(),
        Some(GOOD_BVH.as_bytes())
    );
    let big = dir.join("big.bvh");
    let file = std::fs::File::create(&big).unwrap_or_else(|e| panic!("{e}"));
    file.set_len(MAX_FILE_BYTES + 1)
        .unwrap_or_else(|e| panic!("{e}")); // sparse: nothing read
    let err = bvh::load(&big)
        .err()
        .map(|e| e.to_string())
        .unwrap_or_default();
    assert!(
        err.contains(&format!("at most {MAX_FILE_BYTES} bytes (the read limit)")),
        "{err}"
    );
    let _ = std::fs::remove_dir_all(&dir);
}

/// A BVH of `joints` one-channel joints under a six-channel root, and `frames` frames: its
/// header and its frames each span more than one of the reader's 64 KiB buffers.
fn wide_bvh(joints: usize, frames: usize) -> String {
    let mut s = String::from("HIERARCHY\nROOT Hips\n{\nOFFSET 0 0 0\n");
    s += "CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\n";
    for j in 0..joints {
        s += &format!("JOINT J{j}\n{{\nOFFSET 0 1 0\nCHANNELS 1 Zrotation\n");
        s += "End Site\n{\nOFFSET 0 1 0\n}\n}\n";
    }
    s += &format!("}}\nMOTION\nFrames: {frames}\nFrame Time: 0.04\n");
    for f in 0..frames {
        let row: Vec<String> = (0..joints + 6)
            .map(|c| format!("{}.5", (f + c) % 90))
            .collect();
        s += &row.join(" ");
        s += "\n";
    }
    s
}

#[test]
fn a_file_read_in_buffers_reads_as_the_same_bytes_in_one_piece() {
    let lf = wide_bvh(1500, 40);
    assert!(
        lf.find("MOTION").is_some_and(|i| i > 64 << 10),
        "the header spans buffers"
    );
    let want = bvh::parse(lf.as_bytes(), Path::new("w.bvh")).unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(want.clip.frame_count(), 40);
    let dir = scratch("buffers");
    // A line ending on the edge of the third buffer after the header's: a CRLF split across two
    // reads, and a lone CR last in one read.
    let edge = (3 << 16) - 1;
    for ending in ["\r\n", "\r"] {
        let mut text = lf.replace('\n', ending);
        let before = text[..edge]
            .rfind(ending)
            .unwrap_or_else(|| panic!("a line ends"));
        text.insert_str(before, &" ".repeat(edge - before));
        assert_eq!(&text[edge..edge + ending.len()], ending);
        let file = dir.join("w.bvh");
        std::fs::write(&file, &text).unwrap_or_else(|e| panic!("{e}"));
        let got = bvh::load(&file).unwrap_or_else(|e| panic!("{ending:?}: {e}"));
        assert_eq!(got, want, "{ending:?}");
        // Lines are counted across the edge: text after the last frame is on the line after it.
        text.push_str("junk");
        std::fs::write(&file, &text).unwrap_or_else(|e| panic!("{e}"));
        let lines = lf.lines().count();
        let shown = file.display().to_string();
        check(ending, bvh::load(&file), &shown, lines + 1, "`junk`");
    }
    // Errors past the first buffers keep their line: a bad value, a short clip whose file ends
    // in blank lines, and text after the last frame.
    let lines: Vec<&str> = lf.lines().collect();
    let last = lines.len();
    let mut bad = lines.clone();
    let row = bad[last - 3].replacen(" 3.5 ", " x ", 1);
    bad[last - 3] = &row;
    let bad = bad.join("\r\n");
    check(
        "bad value",
        bvh::parse(bad.as_bytes(), Path::new("w.bvh")),
        "w.bvh",
        last - 2,
        "found `x`",
    );
    let short = lf.replace("Frames: 40", "Frames: 41") + "\n  \n\n";
    check(
        "short",
        bvh::parse(short.as_bytes(), Path::new("w.bvh")),
        "w.bvh",
        last + 1,
        "41",
    );
    let after = lf.clone() + "\n\nMOTION\n";
    check(
        "after",
        bvh::parse(after.as_bytes(), Path::new("w.bvh")),
        "w.bvh",
        last + 3,
        "MOTION",
    );
}
