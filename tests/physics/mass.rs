//! Mass properties against analytic values (box, sphere-like mesh) and an independent
//! Monte-Carlo estimate (the bunny).

use crate::common;

use glam::{DMat3, DQuat, DVec3};
use kaiten::physics::mass::{MassError, MassProperties};
use kaiten::physics::shapes::TriangleMesh;
use rand::{RngExt, SeedableRng, rngs::StdRng};

fn box_mesh(half: DVec3) -> (Vec<DVec3>, Vec<[u32; 3]>) {
    let mesh = TriangleMesh::cuboid(DVec3::ZERO, half);
    (mesh.positions, mesh.triangles)
}

/// An icosphere of radius `r`: an icosahedron subdivided `levels` times, vertices on the sphere.
fn icosphere(r: f64, levels: usize) -> (Vec<DVec3>, Vec<[u32; 3]>) {
    let t = (1.0 + 5f64.sqrt()) / 2.0;
    let mut positions: Vec<DVec3> = [
        (-1.0, t, 0.0),
        (1.0, t, 0.0),
        (-1.0, -t, 0.0),
        (1.0, -t, 0.0),
        (0.0, -1.0, t),
        (0.0, 1.0, t),
        (0.0, -1.0, -t),
        (0.0, 1.0, -t),
        (t, 0.0, -1.0),
        (t, 0.0, 1.0),
        (-t, 0.0, -1.0),
        (-t, 0.0, 1.0),
    ]
    .iter()
    .map(|&(x, y, z)| DVec3::new(x, y, z).normalize())
    .collect();
    let mut triangles: Vec<[u32; 3]> = vec![
        [0, 11, 5],
        [0, 5, 1],
        [0, 1, 7],
        [0, 7, 10],
        [0, 10, 11],
        [1, 5, 9],
        [5, 11, 4],
        [11, 10, 2],
        [10, 7, 6],
        [7, 1, 8],
        [3, 9, 4],
        [3, 4, 2],
        [3, 2, 6],
        [3, 6, 8],
        [3, 8, 9],
        [4, 9, 5],
        [2, 4, 11],
        [6, 2, 10],
        [8, 6, 7],
        [9, 8, 1],
    ];
    for _ in 0..levels {
        let mut midpoint = std::collections::HashMap::new();
        let mut mid = |a: u32, b: u32, positions: &mut Vec<DVec3>| -> u32 {
            *midpoint.entry((a.min(b), a.max(b))).or_insert_with(|| {
                positions.push((positions[a as usize] + positions[b as usize]).normalize());
                positions.len() as u32 - 1
            })
        };
        let mut next = Vec::with_capacity(triangles.len() * 4);
        for [a, b, c] in triangles {
            let ab = mid(a, b, &mut positions);
            let bc = mid(b, c, &mut positions);
            let ca = mid(c, a, &mut positions);
            next.extend([[a, ab, ca], [b, bc, ab], [c, ca, bc], [ab, bc, ca]]);
        }
        triangles = next;
    }
    (positions.into_iter().map(|p| p * r).collect(), triangles)
}

fn assert_close(actual: f64, expected: f64, rel: f64, what: &str) {
    let err = (actual - expected).abs() / expected.abs();
    assert!(
        err <= rel,
        "{what}: {actual} vs {expected} (relative error {err:e} > {rel:e})"
    );
}

#[test]
fn box_matches_textbook_values_anywhere_in_space() {
    let half = DVec3::new(0.5, 1.0, 1.5);
    let (positions, triangles) = box_mesh(half);
    let density = 2.5;
    let (a, b, c) = (2.0 * half.x, 2.0 * half.y, 2.0 * half.z);
    let mass = density * a * b * c;
    let expected = DVec3::new(b * b + c * c, a * a + c * c, a * a + b * b) * mass / 12.0;

    // The same box moved and turned: the mass properties must move with it.
    let turn = DQuat::from_scaled_axis(DVec3::new(0.3, -1.1, 0.7));
    let shift = DVec3::new(3.0, -2.0, 5.0);
    let moved: Vec<DVec3> = positions.iter().map(|&p| turn * p + shift).collect();

    for (points, rotation, center) in [
        (&positions, DQuat::IDENTITY, DVec3::ZERO),
        (&moved, turn, shift),
    ] {
        let props = MassProperties::from_mesh(points, &triangles, density).unwrap();
        assert_close(props.mass, mass, 1e-12, "mass");
        assert!((props.center_of_mass - center).length() < 1e-12);
        let r = DMat3::from_quat(rotation);
        let expected_tensor = r * DMat3::from_diagonal(expected) * r.transpose();
        let diff = props.inertia_about_com - expected_tensor;
        let max_abs = diff
            .to_cols_array()
            .iter()
            .fold(0.0f64, |m, v| m.max(v.abs()));
        assert!(
            max_abs < 1e-12 * expected.max_element(),
            "tensor off by {max_abs:e}"
        );
        let mut ascending = expected.to_array();
        ascending.sort_by(f64::total_cmp);
        for (i, moment) in ascending.into_iter().enumerate() {
            assert_close(
                props.principal_moments[i],
                moment,
                1e-12,
                "principal moment",
            );
        }
        assert!((props.principal_axes.determinant() - 1.0).abs() < 1e-12);
    }
}

#[test]
fn icosphere_approaches_the_solid_sphere() {
    // Level 5 has 20,480 faces; the inscribed polyhedron's volume is short of the sphere's by
    // about 0.08%, its moment by about 0.13%: 0.5% leaves room and still fails for a wrong formula.
    let r = 2.0;
    let (positions, triangles) = icosphere(r, 5);
    let props = MassProperties::from_mesh(&positions, &triangles, 1.0).unwrap();
    let volume = 4.0 / 3.0 * std::f64::consts::PI * r.powi(3);
    assert_close(props.volume, volume, 5e-3, "volume");
    assert!(props.center_of_mass.length() < 1e-12);
    let moment = 0.4 * volume * r * r;
    for i in 0..3 {
        assert_close(props.principal_moments[i], moment, 5e-3, "sphere moment");
    }
}

#[test]
fn open_and_broken_meshes_are_rejected() {
    let (positions, mut triangles) = box_mesh(DVec3::ONE);
    triangles.pop();
    assert!(matches!(
        MassProperties::from_mesh(&positions, &triangles, 1.0),
        Err(MassError::NotClosed { open_edges: 3 })
    ));
    let bad = [[0, 1, 99]];
    assert!(matches!(
        MassProperties::from_mesh(&positions, &bad, 1.0),
        Err(MassError::BadIndex { vertex: 99, .. })
    ));
    let (positions, triangles) = box_mesh(DVec3::ONE);
    assert!(MassProperties::from_mesh(&positions, &triangles, -1.0).is_err());
    // Inward winding is the same solid.
    let inward: Vec<[u32; 3]> = triangles.iter().map(|&[a, b, c]| [a, c, b]).collect();
    let out = MassProperties::from_mesh(&positions, &triangles, 1.0).unwrap();
    let inn = MassProperties::from_mesh(&positions, &inward, 1.0).unwrap();
    assert_close(inn.mass, out.mass, 1e-12, "inward mass");
}

/// The Monte-Carlo estimate: jittered-stratified samples of the (x, y) plane, each column's
/// inside intervals found by casting a ray along z through the mesh, integrated exactly in z.
/// It shares nothing with the divergence-theorem code but the mesh.
fn monte_carlo(
    positions: &[DVec3],
    triangles: &[[u32; 3]],
    cells: usize,
    seed: u64,
) -> (f64, DVec3, DMat3) {
    let (lo, hi) = positions.iter().fold(
        (DVec3::splat(f64::INFINITY), DVec3::splat(f64::NEG_INFINITY)),
        |(lo, hi), &p| (lo.min(p), hi.max(p)),
    );
    let size = (hi - lo) / cells as f64;
    // Bin triangles into the grid cells their xy bounding boxes touch.
    let mut bins = vec![Vec::new(); cells * cells];
    let cell_of =
        |v: f64, lo: f64, step: f64| (((v - lo) / step).floor().max(0.0) as usize).min(cells - 1);
    for (t, tri) in triangles.iter().enumerate() {
        let p = tri.map(|i| positions[i as usize]);
        let (x0, x1) = (
            p[0].x.min(p[1].x).min(p[2].x),
            p[0].x.max(p[1].x).max(p[2].x),
        );
        let (y0, y1) = (
            p[0].y.min(p[1].y).min(p[2].y),
            p[0].y.max(p[1].y).max(p[2].y),
        );
        for cy in cell_of(y0, lo.y, size.y)..=cell_of(y1, lo.y, size.y) {
            for cx in cell_of(x0, lo.x, size.x)..=cell_of(x1, lo.x, size.x) {
                bins[cy * cells + cx].push(t);
            }
        }
    }
    let mut rng = StdRng::seed_from_u64(seed);
    let area = size.x * size.y;
    // Integrals of 1, x, y, z, x², y², z², xy, yz, zx over the solid.
    let mut m = [0.0f64; 10];
    let mut crossings: Vec<(f64, f64)> = Vec::new();
    for cy in 0..cells {
        for cx in 0..cells {
            let x = lo.x + (cx as f64 + rng.random::<f64>()) * size.x;
            let y = lo.y + (cy as f64 + rng.random::<f64>()) * size.y;
            crossings.clear();
            for &t in &bins[cy * cells + cx] {
                let [a, b, c] = triangles[t].map(|i| positions[i as usize]);
                // Barycentric coordinates of (x, y) in the projected triangle.
                let det = (b.x - a.x) * (c.y - a.y) - (c.x - a.x) * (b.y - a.y);
                if det == 0.0 {
                    continue;
                }
                let u = ((x - a.x) * (c.y - a.y) - (c.x - a.x) * (y - a.y)) / det;
                let v = ((b.x - a.x) * (y - a.y) - (x - a.x) * (b.y - a.y)) / det;
                if u < 0.0 || v < 0.0 || u + v > 1.0 {
                    continue;
                }
                let z = a.z + u * (b.z - a.z) + v * (c.z - a.z);
                // det > 0: the outward normal points up (+z), so the ray leaves the solid there.
                crossings.push((z, if det > 0.0 { -1.0 } else { 1.0 }));
            }
            crossings.sort_by(|p, q| p.0.total_cmp(&q.0));
            let mut depth = 0.0;
            let mut start = 0.0;
            for &(z, step) in &crossings {
                if depth == 0.0 && step > 0.0 {
                    start = z;
                }
                depth += step;
                if depth == 0.0 {
                    let (z0, z1) = (start, z);
                    let i0 = z1 - z0;
                    let i1 = (z1 * z1 - z0 * z0) / 2.0;
                    let i2 = (z1.powi(3) - z0.powi(3)) / 3.0;
                    for (slot, value) in m.iter_mut().zip([
                        i0,
                        x * i0,
                        y * i0,
                        i1,
                        x * x * i0,
                        y * y * i0,
                        i2,
                        x * y * i0,
                        y * i1,
                        x * i1,
                    ]) {
                        *slot += value * area;
                    }
                }
            }
        }
    }
    let volume = m[0];
    let com = DVec3::new(m[1], m[2], m[3]) / volume;
    let xx = m[4] - volume * com.x * com.x;
    let yy = m[5] - volume * com.y * com.y;
    let zz = m[6] - volume * com.z * com.z;
    let xy = m[7] - volume * com.x * com.y;
    let yz = m[8] - volume * com.y * com.z;
    let zx = m[9] - volume * com.z * com.x;
    let inertia = DMat3::from_cols(
        DVec3::new(yy + zz, -xy, -zx),
        DVec3::new(-xy, zz + xx, -yz),
        DVec3::new(-zx, -yz, xx + yy),
    );
    (volume, com, inertia)
}

#[test]
fn bunny_agrees_with_monte_carlo_within_one_percent() {
    let (positions, triangles) = kaiten_test_bunny();
    let props = MassProperties::from_mesh(&positions, &triangles, 1.0).unwrap();
    let (volume, com, inertia) = monte_carlo(&positions, &triangles, 160, 7);
    eprintln!(
        "bunny: volume {} vs Monte Carlo {volume} ({:+.3}%)",
        props.volume,
        100.0 * (volume / props.volume - 1.0)
    );
    assert_close(props.volume, volume, 0.01, "bunny volume");
    let extent = props.volume.cbrt();
    assert!(
        (props.center_of_mass - com).length() < 0.01 * extent,
        "centre of mass {} vs Monte Carlo {}",
        props.center_of_mass,
        com
    );
    let scale = props.principal_moments.z;
    let diff = props.inertia_about_com - inertia;
    let max_abs = diff
        .to_cols_array()
        .iter()
        .fold(0.0f64, |m, v| m.max(v.abs()));
    assert!(
        max_abs < 0.01 * scale,
        "inertia differs by {max_abs:e} of {scale:e}"
    );
    // The bunny is no sphere: its principal moments differ, or the rigid-body demo would be dull.
    assert!(props.principal_moments.z > 1.1 * props.principal_moments.x);
}

/// The bundled bunny (assets/bunny.obj, from the npm package `bunny`), as kaiten loads it.
fn kaiten_test_bunny() -> (Vec<DVec3>, Vec<[u32; 3]>) {
    let mesh = kaiten::mesh::MeshData::bunny();
    let positions = mesh
        .positions
        .iter()
        .map(|&p| glam::Vec3::from(p).as_dvec3())
        .collect();
    let triangles = mesh
        .indices
        .chunks_exact(3)
        .map(|t| [t[0], t[1], t[2]])
        .collect();
    (positions, triangles)
}

#[test]
fn t_handle_is_closed_and_has_three_distinct_moments() {
    let mesh = TriangleMesh::t_handle();
    let props = MassProperties::from_mesh(&mesh.positions, &mesh.triangles, 1.0).unwrap();
    // Bar 2 × 0.24 × 0.24 plus stem 0.24 × 1.0 × 0.24.
    assert_close(
        props.volume,
        2.0 * 0.24 * 0.24 + 0.24 * 1.0 * 0.24,
        1e-12,
        "T volume",
    );
    let [i1, i2, i3] = props.principal_moments.to_array();
    assert!(i2 > 1.2 * i1 && i3 > 1.1 * i2, "moments {i1} {i2} {i3}");
}

/// The real Stanford scan as kaiten loads it (`None` when the data is absent).
fn stanford_scan() -> Option<TriangleMesh> {
    let path = common::data::data_path("bunny/stanford-bunny.obj")?;
    let mesh = kaiten::mesh::load_obj(&path).expect("the Stanford scan loads");
    Some(TriangleMesh::from_f32(&mesh.positions, &mesh.indices))
}

/// The scan has five holes in its base (Stanford's own description): 223 open edges, so no
/// mass properties, until each hole is closed by a fan.
#[test]
fn the_stanford_scan_is_closed_by_five_fans_and_gets_mass_properties() {
    let Some(mut mesh) = stanford_scan() else {
        return;
    };
    assert_eq!(
        MassProperties::from_mesh(&mesh.positions, &mesh.triangles, 1000.0),
        Err(MassError::NotClosed { open_edges: 223 })
    );
    let triangles_before = mesh.triangles.len();
    assert_eq!(mesh.close_holes(), 5);
    // One fan triangle per boundary edge.
    assert_eq!(mesh.triangles.len(), triangles_before + 223);
    let props = MassProperties::from_mesh(&mesh.positions, &mesh.triangles, 1000.0)
        .expect("closed after the fans");
    let moments = props.principal_moments;
    eprintln!(
        "Stanford scan closed: volume {:.5} m³, mass {:.2} kg, principal moments {:.2} {:.2} {:.2} kg·m²",
        props.volume, props.mass, moments.x, moments.y, moments.z
    );
    assert!(props.mass.is_finite() && props.mass > 0.0);
    assert!(moments.is_finite() && moments.x > 0.0);
    assert!(moments.x < moments.y && moments.y < moments.z);
    // The bundled bunny is a decimation of the same scan, normalised the same way: the two
    // solids agree closely (the fans add a sliver of base, the decimation shaves the surface).
    let (positions, triangles) = kaiten_test_bunny();
    let bundled = MassProperties::from_mesh(&positions, &triangles, 1000.0).unwrap();
    eprintln!(
        "  bundled bunny: volume {:.5} m³ ({:+.2}%), moments {:.2} {:.2} {:.2}",
        bundled.volume,
        100.0 * (bundled.volume / props.volume - 1.0),
        bundled.principal_moments.x,
        bundled.principal_moments.y,
        bundled.principal_moments.z
    );
    assert_close(props.volume, bundled.volume, 0.03, "scan vs bundled volume");
    for i in 0..3 {
        assert_close(
            moments[i],
            bundled.principal_moments[i],
            0.05,
            "scan vs bundled moment",
        );
    }
}
