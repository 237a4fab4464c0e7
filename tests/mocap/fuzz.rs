//! Structured fuzzing of the BVH, ASF/AMC and OBJ readers: proptest generates whole files (a
//! joint tree, channel lists, frames, bones and a hierarchy, vertices and faces) from tokens that
//! are mostly valid and sometimes hostile (huge, tiny, non-finite, non-numbers, duplicate and
//! reserved names, cycles, wrong counts), written with every line ending and encoding the readers
//! accept. Whatever comes out, a reader must not panic; a file it accepts must be usable (unique
//! names, finite FK); a file it refuses must be blamed on a line inside it, saying what was
//! expected. The case budget and the seed are fixed, so `cargo test` runs the same cases each
//! time in a few seconds. Crashes found are kept as regression cases in tests/mocap/malformed.rs
//! and tests/viewer/mesh.rs.

use kaiten::anim::fk::world_positions;
use kaiten::mesh::{MeshError, parse_obj_bytes};
use kaiten::mocap::{MocapError, Motion, asf_amc, bvh, decode_text};
use proptest::prelude::*;
use proptest::sample::select;
use proptest::test_runner::{Config, RngSeed};
use std::collections::HashSet;
use std::path::Path;

/// `cases` cases from a fixed seed; `KAITEN_FUZZ_CASES` and `KAITEN_FUZZ_SEED` override both for
/// a longer hunt (`KAITEN_FUZZ_CASES=20000 cargo test --release --test mocap fuzz::`).
fn config(cases: u32) -> Config {
    let env = |name: &str| std::env::var(name).ok().and_then(|v| v.parse().ok());
    Config {
        cases: env("KAITEN_FUZZ_CASES").map_or(cases, |n: u64| n as u32),
        failure_persistence: None,
        rng_seed: RngSeed::Fixed(env("KAITEN_FUZZ_SEED").unwrap_or(19)),
        ..Config::default()
    }
}

/// A number token: mostly ordinary, sometimes at or past the f32 limits, or no number at all.
fn num() -> impl Strategy<Value = String> {
    prop_oneof![
        8 => (-200.0f32..200.0).prop_map(|v| format!("{v}")),
        2 => select(vec!["0", "-0", "1", "2.5", "-90", "180", "1e3", "5.1072e-06"]).prop_map(String::from),
        1 => select(vec![
            "3e38", "-3e38", "3.4e38", "1e-50", "1e39", "nan", "inf", "x", "", "--1",
            "99999999999999999999", "1.2.3",
        ])
        .prop_map(String::from),
    ]
}

/// Line ending and encoding of a generated text: LF, CRLF, CR, UTF-8 BOM, UTF-16 LE/BE.
fn encode(text: &str, how: u8) -> Vec<u8> {
    let utf16 = |be: bool| {
        let mut v = if be {
            vec![0xFE, 0xFF]
        } else {
            vec![0xFF, 0xFE]
        };
        for u in text.encode_utf16() {
            v.extend(if be { u.to_be_bytes() } else { u.to_le_bytes() });
        }
        v
    };
    match how {
        0 => text.as_bytes().to_vec(),
        1 => text.replace('\n', "\r\n").into_bytes(),
        2 => text.replace('\n', "\r").into_bytes(),
        3 => [&[0xEF, 0xBB, 0xBF][..], text.as_bytes()].concat(),
        4 => utf16(false),
        _ => utf16(true),
    }
}

fn encoding() -> impl Strategy<Value = u8> {
    prop_oneof![4 => Just(0u8), 1 => 1u8..6]
}

/// Lines of the text as the readers see it.
fn line_count(bytes: &[u8]) -> usize {
    let text = decode_text(bytes).map_or(bytes.to_vec(), |t| t.into_owned());
    text.iter().filter(|&&b| b == b'\n').count() + 1
}

/// The reader's verdict is acceptable: a usable motion, or a parse error inside the file.
fn check_motion(result: Result<Motion, MocapError>, bytes: &[u8]) -> Result<(), TestCaseError> {
    match result {
        Ok(m) => {
            let names: HashSet<&str> = m.skeleton.point_names().into_iter().collect();
            prop_assert_eq!(
                names.len(),
                m.skeleton.joint_count() + m.skeleton.end_sites.len()
            );
            prop_assert!(m.clip.frame_count() >= 1);
            for f in 0..m.clip.frame_count() {
                let pos = world_positions(&m.skeleton, m.clip.frame(f));
                prop_assert!(pos.iter().all(|p| p.is_finite()), "frame {f}: {pos:?}");
            }
        }
        Err(MocapError::Parse { line, message, .. }) => {
            let message = message.to_string();
            prop_assert!(
                (1..=line_count(bytes)).contains(&line),
                "line {line}: {message}"
            );
            prop_assert!(
                message.contains("expected")
                    || message.contains("twice")
                    || message.contains("second parent")
                    || message.contains("not in the"),
                "{message}"
            );
        }
        Err(e) => prop_assert!(false, "unexpected error kind: {e}"),
    }
    Ok(())
}

#[derive(Clone, Debug)]
struct BvhJoint {
    parent: usize,
    name: Option<&'static str>,
    offset: [String; 3],
    channels: Vec<&'static str>,
    /// The count written after CHANNELS, when not the list's length.
    count: Option<&'static str>,
    end: bool,
}

fn bvh_joint() -> impl Strategy<Value = BvhJoint> {
    let channel = prop_oneof![
        12 => select(vec!["Xrotation", "Yrotation", "Zrotation", "Xposition", "Yposition", "Zposition"]),
        1 => select(vec!["Wrotation", "xROTATION", "{", "}"]),
    ];
    (
        any::<usize>(),
        prop_oneof![8 => Just(None), 1 => select(vec!["Hips", "Chest", "j1", "j0_end", "{", "}"]).prop_map(Some)],
        [num(), num(), num()],
        prop::collection::vec(channel, 0..7),
        prop_oneof![12 => Just(None), 1 => select(vec!["7", "-1", "99999999999", "two", "0"]).prop_map(Some)],
        any::<bool>(),
    )
        .prop_map(|(parent, name, offset, channels, count, end)| BvhJoint {
            parent,
            name,
            offset,
            channels,
            count,
            end,
        })
}

#[derive(Clone, Debug)]
struct BvhFile {
    joints: Vec<BvhJoint>,
    frames: usize,
    declared: Option<&'static str>,
    frame_time: &'static str,
    values: Vec<String>,
    /// Values to add to (positive) or drop from (negative) the last frame line.
    skew: i8,
    encoding: u8,
}

fn bvh_file() -> impl Strategy<Value = BvhFile> {
    (
        prop::collection::vec(bvh_joint(), 1..7),
        1usize..4,
        prop_oneof![10 => Just(None), 1 => select(vec!["0", "-3", "18446744073709551616", "1000001", "9", "1e3"]).prop_map(Some)],
        prop_oneof![10 => Just("0.0333333"), 1 => select(vec!["1e-50", "0", "3601", "fast", "0.008333", "1e-6"])],
        prop::collection::vec(num(), 1..40),
        prop_oneof![12 => Just(0i8), 1 => -2i8..3],
        encoding(),
    )
        .prop_map(
            |(joints, frames, declared, frame_time, values, skew, encoding)| BvhFile {
                joints,
                frames,
                declared,
                frame_time,
                values,
                skew,
                encoding,
            },
        )
}

impl BvhFile {
    fn text(&self) -> String {
        let n = self.joints.len();
        let mut kids = vec![Vec::new(); n];
        for i in 1..n {
            kids[self.joints[i].parent % i].push(i);
        }
        let mut out = String::from("HIERARCHY\n");
        let mut width = 0;
        self.write_joint(0, 0, &kids, &mut out, &mut width);
        let declared = self
            .declared
            .map_or(self.frames.to_string(), str::to_string);
        out += &format!(
            "MOTION\nFrames: {declared}\nFrame Time: {}\n",
            self.frame_time
        );
        let mut next = self.values.iter().cycle();
        for f in 0..self.frames {
            let mut count = width as i64;
            if f + 1 == self.frames {
                count += i64::from(self.skew);
            }
            let line: Vec<&str> = (0..count.max(0))
                .filter_map(|_| next.next().map(String::as_str))
                .map(|v| if v.is_empty() { "0" } else { v })
                .collect();
            out += &line.join(" ");
            out.push('\n');
        }
        out
    }

    fn write_joint(
        &self,
        i: usize,
        depth: usize,
        kids: &[Vec<usize>],
        out: &mut String,
        width: &mut usize,
    ) {
        let j = &self.joints[i];
        let ind = "\t".repeat(depth);
        let kw = if i == 0 { "ROOT" } else { "JOINT" };
        let name = j.name.map_or(format!("j{i}"), str::to_string);
        let [x, y, z] = &j.offset;
        let count = j.count.map_or(j.channels.len().to_string(), str::to_string);
        *width += j.channels.len();
        *out += &format!(
            "{ind}{kw} {name}\n{ind}{{\n{ind}\tOFFSET {x} {y} {z}\n{ind}\tCHANNELS {count} {}\n",
            j.channels.join(" ")
        );
        for &k in &kids[i] {
            self.write_joint(k, depth + 1, kids, out, width);
        }
        if j.end || kids[i].is_empty() {
            *out += &format!("{ind}\tEnd Site\n{ind}\t{{\n{ind}\t\tOFFSET {x} 1 0\n{ind}\t}}\n");
        }
        *out += &format!("{ind}}}\n");
    }
}

#[derive(Clone, Debug)]
struct AsfBone {
    name: Option<&'static str>,
    parent: usize,
    direction: [String; 3],
    length: String,
    axis: [String; 3],
    dof: Vec<&'static str>,
}

fn asf_bone() -> impl Strategy<Value = AsfBone> {
    (
        prop_oneof![8 => Just(None), 1 => select(vec!["root", "b0", "b1", "b0_end", ""]).prop_map(Some)],
        any::<usize>(),
        [num(), num(), num()],
        num(),
        [num(), num(), num()],
        prop::collection::vec(
            prop_oneof![10 => select(vec!["rx", "ry", "rz"]), 1 => select(vec!["tx", "rw", "l"])],
            0..4,
        ),
    )
        .prop_map(|(name, parent, direction, length, axis, dof)| AsfBone {
            name,
            parent,
            direction,
            length,
            axis,
            dof,
        })
}

#[derive(Clone, Debug)]
struct AsfAmc {
    root: Option<Vec<&'static str>>,
    bones: Vec<AsfBone>,
    /// 0: a tree; 1: `root root`; 2: a cycle b0 ↔ b1; 3: root as a child; 4: no hierarchy lines.
    shape: u8,
    frames: usize,
    first_frame: &'static str,
    values: Vec<String>,
    skew: i8,
    encoding: u8,
}

fn asf_amc_files() -> impl Strategy<Value = AsfAmc> {
    (
        prop_oneof![
            8 => Just(Some(vec!["TX", "TY", "TZ", "RX", "RY", "RZ"])),
            1 => prop::collection::vec(select(vec!["TX", "RY", "RZ", "QX"]), 0..4).prop_map(Some),
            1 => Just(None),
        ],
        prop::collection::vec(asf_bone(), 0..6),
        prop_oneof![12 => Just(0u8), 1 => 1u8..5],
        1usize..4,
        prop_oneof![10 => Just("1"), 1 => select(vec!["0", "9223372036854775807", "99999999999999999999"])],
        prop::collection::vec(num(), 1..30),
        prop_oneof![12 => Just(0i8), 1 => -1i8..2],
        encoding(),
    )
        .prop_map(
            |(root, bones, shape, frames, first_frame, values, skew, encoding)| AsfAmc {
                root,
                bones,
                shape,
                frames,
                first_frame,
                values,
                skew,
                encoding,
            },
        )
}

impl AsfAmc {
    fn name(&self, i: usize) -> String {
        self.bones[i].name.map_or(format!("b{i}"), str::to_string)
    }

    fn asf(&self) -> String {
        let mut s = String::from(":version 1.10\n:name fuzz\n:units\n  length 0.45\n  angle deg\n");
        if let Some(order) = &self.root {
            s += &format!(
                ":root\n  order {}\n  axis XYZ\n  position 0 0 0\n  orientation 0 0 0\n",
                order.join(" ")
            );
        }
        s += ":bonedata\n";
        for (i, b) in self.bones.iter().enumerate() {
            let [dx, dy, dz] = &b.direction;
            let [ax, ay, az] = &b.axis;
            s += &format!(
                "  begin\n    id {}\n    name {}\n    direction {dx} {dy} {dz}\n    length {}\n    axis {ax} {ay} {az} XYZ\n",
                i + 1,
                self.name(i),
                b.length
            );
            if !b.dof.is_empty() {
                s += &format!("    dof {}\n", b.dof.join(" "));
            }
            s += "  end\n";
        }
        s += ":hierarchy\n  begin\n";
        let n = self.bones.len();
        match self.shape {
            0 => {
                let mut kids = vec![Vec::new(); n + 1];
                for i in 0..n {
                    kids[self.bones[i].parent % (i + 1)].push(self.name(i));
                }
                for (p, list) in kids.iter().enumerate().filter(|(_, l)| !l.is_empty()) {
                    let parent = if p == 0 {
                        "root".into()
                    } else {
                        self.name(p - 1)
                    };
                    s += &format!("    {parent} {}\n", list.join(" "));
                }
            }
            1 => s += "    root root\n",
            2 => s += "    root b2\n    b0 b1\n    b1 b0\n",
            3 => s += "    root b0\n    b0 root\n",
            _ => {}
        }
        s += "  end\n";
        s
    }

    /// An AMC for the ASF as generated (bones with DOFs, root first), whatever the ASF became.
    fn amc(&self) -> String {
        let mut s = String::from("#!OML:ASF fuzz.asf\n:FULLY-SPECIFIED\n:DEGREES\n");
        let mut rows: Vec<(String, usize)> = Vec::new();
        if let Some(order) = &self.root {
            rows.push(("root".into(), order.len()));
        }
        for (i, b) in self.bones.iter().enumerate() {
            if !b.dof.is_empty() {
                rows.push((self.name(i), b.dof.len()));
            }
        }
        let first: i128 = self.first_frame.parse().unwrap_or(1);
        let mut next = self.values.iter().cycle();
        for f in 0..self.frames {
            s += &format!("{}\n", first + f as i128);
            for (r, (name, count)) in rows.iter().enumerate() {
                let mut count = *count as i64;
                if f + 1 == self.frames && r + 1 == rows.len() {
                    count += i64::from(self.skew);
                }
                let vals: Vec<&str> = (0..count.max(0))
                    .filter_map(|_| next.next().map(String::as_str))
                    .map(|v| if v.is_empty() { "0" } else { v })
                    .collect();
                s += &format!("{name} {}\n", vals.join(" "));
            }
        }
        s
    }
}

/// A face corner's `v/vt/vn` indices (vt and vn optional).
type Corner = (i64, Option<i64>, Option<i64>);

#[derive(Clone, Debug)]
struct ObjFile {
    v: Vec<[String; 3]>,
    vt: usize,
    vn: Vec<[String; 3]>,
    faces: Vec<Vec<Corner>>,
    junk: Option<&'static str>,
    encoding: u8,
}

fn obj_file() -> impl Strategy<Value = ObjFile> {
    let corner = (
        -6i64..9,
        prop_oneof![2 => Just(None), 1 => (-3i64..5).prop_map(Some)],
        prop_oneof![2 => Just(None), 1 => (-3i64..5).prop_map(Some)],
    );
    (
        prop::collection::vec([num(), num(), num()], 0..8),
        0usize..4,
        prop::collection::vec([num(), num(), num()], 0..4),
        prop::collection::vec(prop::collection::vec(corner, 1..6), 0..5),
        prop_oneof![8 => Just(None), 1 => select(vec!["f", "v", "vt x", "o", "usemtl m", "f 1/2/3/4 1 1", "s off"]).prop_map(Some)],
        encoding(),
    )
        .prop_map(|(v, vt, vn, faces, junk, encoding)| ObjFile {
            v,
            vt,
            vn,
            faces,
            junk,
            encoding,
        })
}

impl ObjFile {
    fn text(&self) -> String {
        let mut s = String::from("# fuzz\n");
        for [x, y, z] in &self.v {
            s += &format!("v {x} {y} {z}\n");
        }
        for i in 0..self.vt {
            s += &format!("vt 0.{i} 0.5\n");
        }
        for [x, y, z] in &self.vn {
            s += &format!("vn {x} {y} {z}\n");
        }
        if let Some(j) = self.junk {
            s += j;
            s.push('\n');
        }
        for f in &self.faces {
            let corners: Vec<String> = f
                .iter()
                .map(|&(v, t, n)| match (t, n) {
                    (None, None) => v.to_string(),
                    (Some(t), None) => format!("{v}/{t}"),
                    (None, Some(n)) => format!("{v}//{n}"),
                    (Some(t), Some(n)) => format!("{v}/{t}/{n}"),
                })
                .collect();
            s += &format!("f {}\n", corners.join(" "));
        }
        s
    }
}

proptest! {
    #![proptest_config(config(256))]

    #[test]
    fn generated_bvh_files_load_or_are_refused_at_a_line(file in bvh_file()) {
        let bytes = encode(&file.text(), file.encoding);
        check_motion(bvh::parse(&bytes, Path::new("fuzz.bvh")), &bytes)?;
    }

    #[test]
    fn generated_asf_amc_files_load_or_are_refused_at_a_line(files in asf_amc_files()) {
        let asf_bytes = encode(&files.asf(), files.encoding);
        let amc_bytes = encode(&files.amc(), files.encoding);
        match asf_amc::parse_asf(&asf_bytes, Path::new("fuzz.asf")) {
            Ok(asf) => check_motion(asf_amc::parse_amc(&asf, &amc_bytes, Path::new("fuzz.amc")), &amc_bytes)?,
            Err(e) => check_motion(Err(e), &asf_bytes)?,
        }
    }

    #[test]
    fn generated_obj_files_load_or_are_refused_at_a_line(file in obj_file()) {
        let bytes = encode(&file.text(), file.encoding);
        match parse_obj_bytes(&bytes, "fuzz.obj") {
            Ok(mesh) => {
                prop_assert!(mesh.positions.iter().flatten().all(|x| x.is_finite()));
                prop_assert!(mesh.normals.iter().flatten().all(|x| x.is_finite()));
                prop_assert_eq!(mesh.normals.len(), mesh.positions.len());
                prop_assert!(mesh.indices.iter().all(|&i| (i as usize) < mesh.positions.len()));
            }
            Err(MeshError::Parse { line, message, .. }) => {
                prop_assert!((1..=line_count(&bytes)).contains(&line), "line {line}: {message}");
            }
            Err(MeshError::Empty { .. }) => {}
            Err(e) => prop_assert!(false, "unexpected error kind: {e}"),
        }
    }
}
