//! Mass properties of a closed triangle mesh (volume integrals by the divergence theorem).
//!
//! Eberly, "Polyhedral Mass Properties (Revisited)" (2002), which reduces Mirtich's 1996 method to
//! one pass over the triangles: each triangle contributes exact polynomial integrals of
//! 1, x, y, z, x², y², z², xy, yz, zx over the enclosed solid. The result is exact for the polyhedron
//! (up to rounding), so a box gives its textbook values to ~1e-15.

use glam::{DMat3, DVec3};
use nalgebra::{Matrix3, SymmetricEigen};
use std::collections::HashMap;

/// Mass properties of a uniform-density solid.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MassProperties {
    /// Volume of the solid (mesh units cubed).
    pub volume: f64,
    /// Mass = density × volume.
    pub mass: f64,
    /// Centre of mass, in the mesh's coordinates.
    pub center_of_mass: DVec3,
    /// Inertia tensor about the centre of mass, in the mesh's axes.
    pub inertia_about_com: DMat3,
    /// Principal moments, ascending (I1 ≤ I2 ≤ I3).
    pub principal_moments: DVec3,
    /// Principal axes as the columns of a proper rotation (det = +1), matching `principal_moments`:
    /// `inertia_about_com = axes · diag(moments) · axesᵀ`.
    pub principal_axes: DMat3,
}

crate::text::table! {
    /// Why a mesh has no mass properties, in both languages.
    pub TEXT: Strings {
        bad_index: "triangle {triangle} uses vertex {vertex}, but the mesh has {count} vertices",
            "三角形 {triangle} が頂点 {vertex} を使っていますが、メッシュの頂点は {count} 個です";
        not_closed: "the mesh is not closed: {open_edges} edges are not matched by an opposite edge of another triangle",
            "メッシュが閉じていません: {open_edges} 本の辺に、別の三角形の逆向きの辺がありません";
        zero_volume: "the mesh encloses no volume ({volume})", "メッシュが体積を囲んでいません ({volume})";
        bad_density: "density must be positive and finite, got {density}", "密度は正の有限値でなければなりませんが、{density} でした";
    }
}

/// Why a mesh has no well-defined mass properties.
#[derive(Debug, PartialEq)]
pub enum MassError {
    /// A triangle names a vertex that does not exist.
    BadIndex {
        triangle: usize,
        vertex: u32,
        count: usize,
    },
    /// Some edges are not shared by exactly two triangles of opposite winding: the mesh has holes
    /// or inconsistent winding, so it encloses no well-defined volume.
    NotClosed { open_edges: usize },
    /// The enclosed volume is (numerically) zero.
    ZeroVolume { volume: f64 },
    /// Density must be positive and finite.
    BadDensity(f64),
}

impl MassError {
    /// What went wrong, in either language.
    pub fn message(&self) -> crate::text::Message {
        match self {
            MassError::BadIndex {
                triangle,
                vertex,
                count,
            } => TEXT
                .bad_index
                .msg()
                .with("triangle", triangle)
                .with("vertex", vertex)
                .with("count", count),
            MassError::NotClosed { open_edges } => {
                TEXT.not_closed.msg().with("open_edges", open_edges)
            }
            MassError::ZeroVolume { volume } => {
                TEXT.zero_volume.msg().with("volume", format!("{volume:e}"))
            }
            MassError::BadDensity(density) => TEXT.bad_density.msg().with("density", density),
        }
    }
}

crate::text::error!(MassError);

impl MassProperties {
    /// Computes the mass properties of the solid bounded by a closed, consistently wound triangle
    /// mesh. Inward winding (negative volume) is accepted: every integral just changes sign.
    pub fn from_mesh(
        positions: &[DVec3],
        triangles: &[[u32; 3]],
        density: f64,
    ) -> Result<Self, MassError> {
        if !(density.is_finite() && density > 0.0) {
            return Err(MassError::BadDensity(density));
        }
        check_closed(positions.len(), triangles)?;

        // Eberly's ten integrals: 1, x, y, z, x², y², z², xy, yz, zx.
        let mut sums = [0.0f64; 10];
        for tri in triangles {
            let [p0, p1, p2] = tri.map(|i| positions[i as usize]);
            let d = (p1 - p0).cross(p2 - p0);
            let (f1x, f2x, f3x, g0x, g1x, g2x) = subexpressions(p0.x, p1.x, p2.x);
            let (_, f2y, f3y, g0y, g1y, g2y) = subexpressions(p0.y, p1.y, p2.y);
            let (_, f2z, f3z, g0z, g1z, g2z) = subexpressions(p0.z, p1.z, p2.z);
            sums[0] += d.x * f1x;
            sums[1] += d.x * f2x;
            sums[2] += d.y * f2y;
            sums[3] += d.z * f2z;
            sums[4] += d.x * f3x;
            sums[5] += d.y * f3y;
            sums[6] += d.z * f3z;
            sums[7] += d.x * (p0.y * g0x + p1.y * g1x + p2.y * g2x);
            sums[8] += d.y * (p0.z * g0y + p1.z * g1y + p2.z * g2y);
            sums[9] += d.z * (p0.x * g0z + p1.x * g1z + p2.x * g2z);
        }
        const SCALE: [f64; 10] = [
            1.0 / 6.0,
            1.0 / 24.0,
            1.0 / 24.0,
            1.0 / 24.0,
            1.0 / 60.0,
            1.0 / 60.0,
            1.0 / 60.0,
            1.0 / 120.0,
            1.0 / 120.0,
            1.0 / 120.0,
        ];
        for (s, k) in sums.iter_mut().zip(SCALE) {
            *s *= k;
        }
        let mut volume = sums[0];
        let extent = bounding_extent(positions);
        if volume.abs() <= 1e-12 * extent.powi(3) {
            return Err(MassError::ZeroVolume { volume });
        }
        if volume < 0.0 {
            for s in &mut sums {
                *s = -*s;
            }
            volume = -volume;
        }
        let com = DVec3::new(sums[1], sums[2], sums[3]) / volume;
        // Second moments about the centre of mass (parallel-axis theorem), per unit density.
        let xx = sums[4] - volume * com.x * com.x;
        let yy = sums[5] - volume * com.y * com.y;
        let zz = sums[6] - volume * com.z * com.z;
        let xy = sums[7] - volume * com.x * com.y;
        let yz = sums[8] - volume * com.y * com.z;
        let zx = sums[9] - volume * com.z * com.x;
        let inertia = DMat3::from_cols(
            DVec3::new(yy + zz, -xy, -zx),
            DVec3::new(-xy, zz + xx, -yz),
            DVec3::new(-zx, -yz, xx + yy),
        ) * density;
        let (principal_moments, principal_axes) = principal_frame(inertia);
        Ok(Self {
            volume,
            mass: volume * density,
            center_of_mass: com,
            inertia_about_com: inertia,
            principal_moments,
            principal_axes,
        })
    }
}

/// Eberly's per-axis subexpressions f1, f2, f3, g0, g1, g2 of one coordinate of a triangle.
fn subexpressions(w0: f64, w1: f64, w2: f64) -> (f64, f64, f64, f64, f64, f64) {
    let temp0 = w0 + w1;
    let f1 = temp0 + w2;
    let temp1 = w0 * w0;
    let temp2 = temp1 + w1 * temp0;
    let f2 = temp2 + w2 * f1;
    let f3 = w0 * temp1 + w1 * temp2 + w2 * f2;
    let g0 = f2 + w0 * (f1 + w0);
    let g1 = f2 + w1 * (f1 + w1);
    let g2 = f2 + w2 * (f1 + w2);
    (f1, f2, f3, g0, g1, g2)
}

/// Checks indices and that every directed edge is matched by its reverse exactly once.
fn check_closed(vertex_count: usize, triangles: &[[u32; 3]]) -> Result<(), MassError> {
    let mut balance: HashMap<(u32, u32), i32> = HashMap::with_capacity(triangles.len() * 3);
    for (t, tri) in triangles.iter().enumerate() {
        for &v in tri {
            if v as usize >= vertex_count {
                return Err(MassError::BadIndex {
                    triangle: t,
                    vertex: v,
                    count: vertex_count,
                });
            }
        }
        for k in 0..3 {
            let (a, b) = (tri[k], tri[(k + 1) % 3]);
            // +1 for a→b, −1 for b→a, keyed by the unordered pair: a closed mesh nets to zero.
            let (key, sign) = if a < b { ((a, b), 1) } else { ((b, a), -1) };
            *balance.entry(key).or_insert(0) += sign;
        }
    }
    let open_edges = balance.values().filter(|&&n| n != 0).count();
    if open_edges == 0 {
        Ok(())
    } else {
        Err(MassError::NotClosed { open_edges })
    }
}

/// The largest side of the axis-aligned bounding box (a length scale for tolerances).
fn bounding_extent(positions: &[DVec3]) -> f64 {
    let (lo, hi) = positions.iter().fold(
        (DVec3::splat(f64::INFINITY), DVec3::splat(f64::NEG_INFINITY)),
        |(lo, hi), &p| (lo.min(p), hi.max(p)),
    );
    (hi - lo).max_element().max(0.0)
}

/// Eigen-decomposition of a symmetric inertia tensor: ascending moments and a right-handed frame.
fn principal_frame(inertia: DMat3) -> (DVec3, DMat3) {
    let c = inertia.to_cols_array();
    let m = Matrix3::from_column_slice(&c);
    let eigen = SymmetricEigen::new(m);
    let mut order = [0usize, 1, 2];
    order.sort_by(|&a, &b| eigen.eigenvalues[a].total_cmp(&eigen.eigenvalues[b]));
    let moments = DVec3::from_array(order.map(|i| eigen.eigenvalues[i]));
    let col = |i: usize| {
        let v = eigen.eigenvectors.column(order[i]);
        DVec3::new(v[0], v[1], v[2])
    };
    let (a, b) = (col(0), col(1));
    // Third axis from the first two, so the frame is a proper rotation whatever signs the solver chose.
    (moments, DMat3::from_cols(a, b, a.cross(b)))
}
