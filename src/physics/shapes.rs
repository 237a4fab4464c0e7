//! Closed triangle meshes built in code: the box the tests check against textbook values and the
//! T-handle of the classic Dzhanibekov-flip footage; and [`TriangleMesh::close_holes`], which
//! closes a scanned mesh's holes so that it bounds a volume.

use glam::DVec3;
use std::collections::HashMap;

/// The T-handle as (centre, half-extents) boxes: a bar along x and a stem along +y from its
/// middle, touching but not overlapping. The renderer draws these same boxes.
pub const T_HANDLE_BOXES: [(DVec3, DVec3); 2] = [
    (DVec3::ZERO, DVec3::new(1.0, 0.12, 0.12)),
    (DVec3::new(0.0, 0.62, 0.0), DVec3::new(0.12, 0.5, 0.12)),
];

/// A triangle mesh: positions and outward-wound (counter-clockwise seen from outside) triangles.
/// The shapes built here are closed; a loaded scan may have holes ([`TriangleMesh::close_holes`]).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct TriangleMesh {
    /// Vertex positions.
    pub positions: Vec<DVec3>,
    /// Triangles as indices into `positions`.
    pub triangles: Vec<[u32; 3]>,
}

impl TriangleMesh {
    /// The solid of a render mesh's f32 `positions` and flat triangle `indices` (three per
    /// triangle, as `MeshData` holds them), in f64.
    pub fn from_f32(positions: &[[f32; 3]], indices: &[u32]) -> Self {
        Self {
            positions: positions
                .iter()
                .map(|&[x, y, z]| DVec3::new(f64::from(x), f64::from(y), f64::from(z)))
                .collect(),
            triangles: indices
                .chunks_exact(3)
                .map(|t| [t[0], t[1], t[2]])
                .collect(),
        }
    }

    /// An axis-aligned box centred at `center` with half-extents `half`.
    pub fn cuboid(center: DVec3, half: DVec3) -> Self {
        let positions = (0..8u32)
            .map(|i| {
                let s = |bit: u32| if i & bit != 0 { 1.0 } else { -1.0 };
                center + DVec3::new(s(1), s(2), s(4)) * half
            })
            .collect();
        // Each face as a quad (a, b, c, d), counter-clockwise seen from outside.
        const QUADS: [[u32; 4]; 6] = [
            [0, 2, 3, 1], // −z
            [4, 5, 7, 6], // +z
            [0, 1, 5, 4], // −y
            [2, 6, 7, 3], // +y
            [0, 4, 6, 2], // −x
            [1, 3, 7, 5], // +x
        ];
        let triangles = QUADS
            .iter()
            .flat_map(|&[a, b, c, d]| [[a, b, c], [a, c, d]])
            .collect();
        Self {
            positions,
            triangles,
        }
    }

    /// Appends another closed mesh. Two closed meshes whose interiors do not overlap bound their
    /// union, so the volume integrals of the result are those of the combined solid.
    pub fn append(&mut self, other: &TriangleMesh) {
        let base = self.positions.len() as u32;
        self.positions.extend_from_slice(&other.positions);
        self.triangles
            .extend(other.triangles.iter().map(|t| t.map(|i| i + base)));
    }

    /// A T-handle (a wing nut's shape, as in the space-station footage): the boxes of
    /// [`T_HANDLE_BOXES`]. Its three principal moments are clearly distinct.
    pub fn t_handle() -> Self {
        let mut mesh = Self::default();
        for (center, half) in T_HANDLE_BOXES {
            mesh.append(&Self::cuboid(center, half));
        }
        mesh
    }

    /// Closes every hole: finds the boundary edges (a directed edge a→b whose reverse b→a no
    /// other triangle has), chains them into loops, and fills each loop with a fan of triangles
    /// around a new vertex at the loop's centroid (the mean of its vertices), wound so that each
    /// fan triangle holds the reverse b→a of the boundary edge it closes, as the mesh's own
    /// neighbours would. Returns the number of loops closed (0 for a closed mesh).
    ///
    /// Only edges used once are holes: an edge whose triangles disagree in winding, or that more
    /// than two triangles share, is left alone (the mass properties then still report the mesh
    /// as not closed), and so is a mesh with an out-of-range index. Deterministic: loops are
    /// found in triangle order.
    pub fn close_holes(&mut self) -> usize {
        let count = self.positions.len();
        if self
            .triangles
            .iter()
            .flatten()
            .any(|&v| v as usize >= count)
        {
            return 0;
        }
        // Net direction of each undirected edge: +1 per a→b, −1 per b→a (a < b).
        let mut balance: HashMap<(u32, u32), i32> =
            HashMap::with_capacity(self.triangles.len() * 3);
        let directed = |tri: [u32; 3]| (0..3).map(move |k| (tri[k], tri[(k + 1) % 3]));
        for tri in &self.triangles {
            for (a, b) in directed(*tri) {
                if a != b {
                    let (key, sign) = if a < b { ((a, b), 1) } else { ((b, a), -1) };
                    *balance.entry(key).or_insert(0) += sign;
                }
            }
        }
        // The boundary half-edges, in triangle order; `outgoing` lists them by their start.
        let mut boundary: Vec<(u32, u32)> = Vec::new();
        for tri in &self.triangles {
            for (a, b) in directed(*tri) {
                let (key, sign) = if a < b { ((a, b), 1) } else { ((b, a), -1) };
                if let Some(n) = balance.get_mut(&key).filter(|n| **n == sign) {
                    // Claimed once: a repeated a→b (non-manifold) is not a second hole edge.
                    *n = 0;
                    boundary.push((a, b));
                }
            }
        }
        // Each vertex's outgoing boundary edges in reverse order, so that the first unused
        // one is at the end: used edges are popped as they are passed, and each is passed
        // once, which keeps the walk linear in the boundary's length even where thousands of
        // loops meet at one vertex.
        let mut outgoing: HashMap<u32, Vec<usize>> = HashMap::new();
        for (i, &(a, _)) in boundary.iter().enumerate().rev() {
            outgoing.entry(a).or_default().push(i);
        }
        let mut used = vec![false; boundary.len()];
        let mut holes = 0;
        for start in 0..boundary.len() {
            if used[start] {
                continue;
            }
            // Walk boundary edges head to tail until back at the start vertex.
            let mut ring = Vec::new();
            let mut edge = start;
            let closed = loop {
                used[edge] = true;
                let (a, b) = boundary[edge];
                ring.push(a);
                if b == boundary[start].0 {
                    break true;
                }
                let first_unused = outgoing.get_mut(&b).and_then(|next| {
                    while next.last().is_some_and(|&i| used[i]) {
                        next.pop();
                    }
                    next.last().copied()
                });
                match first_unused {
                    Some(next) => edge = next,
                    None => break false,
                }
            };
            if !closed || ring.len() < 3 {
                continue;
            }
            let centroid = ring
                .iter()
                .map(|&v| self.positions[v as usize])
                .sum::<DVec3>()
                / ring.len() as f64;
            let c = self.positions.len() as u32;
            self.positions.push(centroid);
            for (i, &a) in ring.iter().enumerate() {
                let b = ring[(i + 1) % ring.len()];
                self.triangles.push([c, b, a]);
            }
            holes += 1;
        }
        holes
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::physics::mass::{MassError, MassProperties};

    /// A box off the origin and turned, so no coordinate is special.
    fn turned_box() -> TriangleMesh {
        let mut mesh = TriangleMesh::cuboid(DVec3::new(0.3, -1.2, 2.0), DVec3::new(0.5, 0.8, 1.3));
        let turn = glam::DQuat::from_scaled_axis(DVec3::new(0.4, -0.7, 0.2));
        for p in &mut mesh.positions {
            *p = turn * *p;
        }
        mesh
    }

    fn assert_same_solid(a: &MassProperties, b: &MassProperties) {
        let scale = b.principal_moments.max_element();
        assert!(
            (a.volume / b.volume - 1.0).abs() < 1e-12,
            "{} vs {}",
            a.volume,
            b.volume
        );
        assert!((a.center_of_mass - b.center_of_mass).length() < 1e-12);
        let diff = (a.inertia_about_com - b.inertia_about_com).to_cols_array();
        assert!(diff.iter().all(|d| d.abs() < 1e-12 * scale), "{diff:?}");
    }

    #[test]
    fn a_closed_mesh_has_no_holes_and_is_left_alone() {
        let mut mesh = TriangleMesh::t_handle();
        let before = mesh.clone();
        assert_eq!(mesh.close_holes(), 0);
        assert_eq!(mesh, before);
    }

    #[test]
    fn closing_a_box_with_one_face_removed_restores_its_volume_and_inertia() {
        let full = turned_box();
        let exact = MassProperties::from_mesh(&full.positions, &full.triangles, 1000.0).unwrap();
        // Each face in turn: its two triangles are 2k and 2k + 1.
        for face in 0..6 {
            let mut open = full.clone();
            open.triangles.drain(2 * face..2 * face + 2);
            assert_eq!(
                MassProperties::from_mesh(&open.positions, &open.triangles, 1000.0),
                Err(MassError::NotClosed { open_edges: 4 })
            );
            assert_eq!(open.close_holes(), 1, "face {face}");
            // A fan of four triangles around the face's centre, one new vertex.
            assert_eq!(open.positions.len(), 9);
            assert_eq!(open.triangles.len(), 10 + 4);
            let closed = MassProperties::from_mesh(&open.positions, &open.triangles, 1000.0)
                .unwrap_or_else(|e| panic!("face {face}: {e}"));
            assert_same_solid(&closed, &exact);
            // Closed now: nothing more to do.
            assert_eq!(open.close_holes(), 0);
        }
    }

    #[test]
    fn holes_in_an_inward_wound_mesh_are_closed_inward_too() {
        let mut full = turned_box();
        for t in &mut full.triangles {
            t.swap(1, 2);
        }
        let exact = MassProperties::from_mesh(&full.positions, &full.triangles, 1.0).unwrap();
        let mut open = full.clone();
        // Two opposite faces (−z and +z): two separate loops.
        open.triangles.drain(0..4);
        assert_eq!(open.close_holes(), 2);
        let closed = MassProperties::from_mesh(&open.positions, &open.triangles, 1.0).unwrap();
        assert_same_solid(&closed, &exact);
    }

    #[test]
    fn inconsistent_winding_is_not_taken_for_a_hole() {
        let mut mesh = turned_box();
        mesh.triangles[0].swap(1, 2);
        let before = mesh.clone();
        // Every edge of the flipped triangle is used twice in one direction: not a hole edge.
        assert_eq!(mesh.close_holes(), 0);
        assert_eq!(mesh, before);
        assert!(matches!(
            MassProperties::from_mesh(&mesh.positions, &mesh.triangles, 1.0),
            Err(MassError::NotClosed { .. })
        ));
    }
}
