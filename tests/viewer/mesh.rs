//! OBJ loading: the bundled bunny, normals, normalisation and error messages.

use crate::common;

use kaiten::mesh::{MeshData, MeshError, parse_obj};

#[test]
fn bundled_bunny_has_the_npm_package_counts_and_unit_normals() {
    let bunny = MeshData::bunny();
    // npm `bunny` 1.0.1: 1,839 positions and 3,674 cells (see assets/ATTRIBUTION.md).
    assert_eq!(bunny.positions.len(), 1839);
    assert_eq!(bunny.indices.len(), 3674 * 3);
    assert_eq!(bunny.normals.len(), bunny.positions.len());
    for n in &bunny.normals {
        let len = glam::Vec3::from(*n).length();
        assert!((len - 1.0).abs() < 1e-4, "normal length {len}");
    }
    let radius = bunny
        .positions
        .iter()
        .map(|p| glam::Vec3::from(*p).length())
        .fold(0.0f32, f32::max);
    assert!((radius - 1.0).abs() < 1e-5, "normalised radius {radius}");
}

/// The shared data's copy was converted independently from the same npm package; the geometry
/// must be the same up to our normalisation.
#[test]
fn bundled_bunny_matches_the_shared_data_copy() {
    let Some(path) = common::data::data_path("bunny/stanford-bunny-lowres.obj") else {
        return;
    };
    let shared = kaiten::mesh::load_obj(&path).expect("shared bunny loads");
    let ours = MeshData::bunny();
    assert_eq!(shared.indices, ours.indices);
    for (a, b) in shared.positions.iter().zip(&ours.positions) {
        assert!((glam::Vec3::from(*a) - glam::Vec3::from(*b)).length() < 1e-6);
    }
}

#[test]
fn computed_normals_of_a_tetrahedron_point_outwards() {
    let text = "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n";
    let mesh = parse_obj(text, "tet.obj").expect("parses");
    let centre = mesh
        .positions
        .iter()
        .map(|p| glam::Vec3::from(*p))
        .sum::<glam::Vec3>()
        / 4.0;
    for (p, n) in mesh.positions.iter().zip(&mesh.normals) {
        let outward = glam::Vec3::from(*p) - centre;
        assert!(
            outward.dot(glam::Vec3::from(*n)) > 0.0,
            "normal {n:?} at {p:?} points inwards"
        );
    }
}

#[test]
fn a_bad_vertex_line_is_reported_with_file_and_line() {
    let text = "v 0 0 0\nv 1 0 0\nv 0 one 0\nf 1 2 3\n";
    let err = parse_obj(text, "broken.obj").unwrap_err();
    assert!(matches!(err, MeshError::Parse { line: 3, .. }), "{err:?}");
    assert!(err.to_string().starts_with("broken.obj:3:"), "{err}");
}

#[test]
fn a_face_index_out_of_range_is_reported_with_its_line() {
    let text = "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\nf 1 2 9\n";
    let err = parse_obj(text, "range.obj").unwrap_err();
    assert!(err.to_string().starts_with("range.obj:5:"), "{err}");
}

#[test]
fn a_file_without_faces_or_on_disk_is_a_clear_error() {
    let err = parse_obj("v 0 0 0\n", "points.obj").unwrap_err();
    assert_eq!(
        err,
        MeshError::Empty {
            path: "points.obj".into()
        }
    );
    let err = kaiten::mesh::load_obj(std::path::Path::new("/nonexistent/x.obj")).unwrap_err();
    assert!(
        err.to_string()
            .starts_with("/nonexistent/x.obj: cannot read"),
        "{err}"
    );
}

// ---- Files from the wild and hostile input. ----

const TRIANGLE: &str = "v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nvn 0 0 1\nf 1/1/1 2/1/1 3/1/1\n";

#[test]
fn a_bad_texcoord_or_normal_index_is_reported_with_its_line() {
    let bad_vt = "v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nf 1/1 2/1 3/1\nf 1/1 2/1 3/5\n";
    let err = parse_obj(bad_vt, "vt.obj").unwrap_err();
    assert!(err.to_string().starts_with("vt.obj:6: "), "{err}");
    let bad_vn = "v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 1\nf 1//1 2//1 3//7\n";
    let err = parse_obj(bad_vn, "vn.obj").unwrap_err();
    assert!(err.to_string().starts_with("vn.obj:5: "), "{err}");
    // A corner of four parts: the error names its line, not line 0.
    let four_parts = "v 0 0 0\nf 1/2/3/4 1 1\n";
    let err = parse_obj(four_parts, "four.obj").unwrap_err();
    assert!(err.to_string().starts_with("four.obj:2: "), "{err}");
    // Relative or zero indices past the records: an error with the line, not an overflow in
    // tobj's index arithmetic (a panic in a debug build).
    for (text, line) in [
        (
            "v 0 0 0\nv 0 0 0\nv 0 0 0\nvn 0 0 1\nf -1//-3 -2//1 -3//1\n",
            5,
        ),
        ("v 0 0 0\nv 0 0 0\nv 0 0 0\nvt 0 0\nf 1/0 2/1 3/1\n", 5),
        ("v 0 0 0\nf -2 1 1\nv 0 0 0\n", 2),
    ] {
        let err = parse_obj(text, "rel.obj").unwrap_err();
        assert!(
            err.to_string()
                .starts_with(&format!("rel.obj:{line}: expected v")),
            "{err}"
        );
    }
}

#[test]
fn coordinates_that_would_overflow_are_refused_with_their_line() {
    for (text, line) in [
        ("v 0 0 0\nv 3e38 0 0\nv 0 1 0\nf 1 2 3\n", 2),
        ("v 0 0 0\nv 1 0 0\nv 0 inf 0\nf 1 2 3\n", 3),
        (
            "v 0 0 0\nv 1 0 0\nv 0 1 0\nvn nan 0 1\nf 1//1 2//1 3//1\n",
            4,
        ),
    ] {
        let err = parse_obj(text, "far.obj").unwrap_err();
        assert!(
            err.to_string()
                .starts_with(&format!("far.obj:{line}: expected ")),
            "{err}"
        );
    }
    // Just inside the limit the normalised mesh is finite.
    let mesh = parse_obj(
        "v 1e18 1e18 1e18\nv -1e18 0 0\nv 0 1 0\nf 1 2 3\n",
        "big.obj",
    )
    .unwrap_or_else(|e| panic!("{e}"));
    assert!(mesh.positions.iter().flatten().all(|x| x.is_finite()));
}

#[test]
fn byte_order_marks_utf16_and_cr_line_endings_read_alike() {
    use kaiten::mesh::parse_obj_bytes;
    let want = parse_obj(TRIANGLE, "t.obj").unwrap_or_else(|e| panic!("{e}"));
    let utf16 = |be: bool| {
        let mut v = if be {
            vec![0xFE, 0xFF]
        } else {
            vec![0xFF, 0xFE]
        };
        for u in TRIANGLE.encode_utf16() {
            v.extend(if be { u.to_be_bytes() } else { u.to_le_bytes() });
        }
        v
    };
    let cases: Vec<(&str, Vec<u8>)> = vec![
        ("CRLF", TRIANGLE.replace('\n', "\r\n").into_bytes()),
        ("CR only", TRIANGLE.replace('\n', "\r").into_bytes()),
        ("UTF-8 BOM", [b"\xEF\xBB\xBF", TRIANGLE.as_bytes()].concat()),
        ("UTF-16 LE", utf16(false)),
        ("UTF-16 BE", utf16(true)),
    ];
    let dir = std::env::temp_dir().join(format!("kaiten-viewer-mesh-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap_or_else(|e| panic!("{e}"));
    for (how, bytes) in cases {
        let got = parse_obj_bytes(&bytes, "t.obj").unwrap_or_else(|e| panic!("{how}: {e}"));
        assert_eq!(got, want, "{how}");
        let path = dir.join("t.obj");
        std::fs::write(&path, &bytes).unwrap_or_else(|e| panic!("{e}"));
        let got = kaiten::mesh::load_obj(&path).unwrap_or_else(|e| panic!("{how}: {e}"));
        assert_eq!(got, want, "{how} from a file");
    }
    // Line numbers survive CR-only endings.
    let bad = "v 0 0 0\rv 1 0 0\rv 0 one 0\rf 1 2 3\r";
    let err = parse_obj_bytes(bad.as_bytes(), "cr.obj").unwrap_err();
    assert!(err.to_string().starts_with("cr.obj:3:"), "{err}");
    let err = parse_obj_bytes(b"v 0 0 0\nv \xff 0 0\n", "latin.obj").unwrap_err();
    assert!(
        err.to_string().starts_with("latin.obj:2: expected UTF-8"),
        "{err}"
    );
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn devices_and_directories_are_refused_without_reading() {
    for p in ["/dev/zero", "/dev/urandom", "/"] {
        if !std::path::Path::new(p).exists() {
            continue;
        }
        let err = kaiten::mesh::load_obj(std::path::Path::new(p)).unwrap_err();
        assert!(
            err.to_string()
                .starts_with(&format!("{p}: cannot read: expected a regular file")),
            "{err}"
        );
    }
}
