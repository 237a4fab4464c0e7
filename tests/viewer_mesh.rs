//! OBJ loading: the bundled bunny, normals, normalisation and error messages.

mod mocap_common;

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
    let Some(path) = mocap_common::data_path("bunny/stanford-bunny-lowres.obj") else {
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
