//! Per-frame draw data: what demos push for the renderers, with builders for skeletons, the
//! ground grid, axes and the gimbal gizmo.

use super::skinned::SkinnedPose;
use crate::ui::palette;
use glam::{Mat4, Quat, Vec2, Vec3};
use std::sync::Arc;

/// The meshes the mesh renderer holds.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum MeshKind {
    /// The subject: the bunny, or the OBJ given with `--mesh` (normalised to a unit sphere).
    Subject,
    /// A unit sphere (handles, the translucent spheres paths lie on).
    Sphere,
    /// A unit sphere with a quarter of [`MeshKind::Sphere`]'s triangles, for skeleton joints:
    /// they are a few pixels wide, and a software rasteriser shades vertices on one thread, so
    /// the joints of four skeletons at full detail were most of a 3D pass (docs/frame-time.md).
    Joint,
    /// A unit octahedral bone along +Y.
    Bone,
    /// A unit torus around +Y (gimbal rings).
    Ring,
    /// The cube [−1, 1]³ with flat faces (boxes: scale it by the half-extents).
    Cube,
}

impl MeshKind {
    /// Every kind, in the renderer's storage order.
    pub const ALL: [MeshKind; 6] = [
        MeshKind::Subject,
        MeshKind::Sphere,
        MeshKind::Joint,
        MeshKind::Bone,
        MeshKind::Ring,
        MeshKind::Cube,
    ];
}

/// One mesh drawn once.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MeshInstance {
    /// Which mesh.
    pub mesh: MeshKind,
    /// World from model.
    pub transform: Mat4,
    /// Linear RGBA; alpha below 1 draws it as a see-through ghost after the opaque geometry.
    pub color: [f32; 4],
}

impl MeshInstance {
    /// The centre and radius of the mesh's unit sphere under `transform` (the radius scaled by
    /// its largest axis): what framing and the screen boxes count a mesh as.
    pub fn bounding_sphere(&self) -> (Vec3, f32) {
        let t = &self.transform;
        let r = t
            .x_axis
            .truncate()
            .length()
            .max(t.y_axis.truncate().length())
            .max(t.z_axis.truncate().length());
        (t.w_axis.truncate(), r)
    }
}

/// A thick line segment of constant width on screen.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LineSegment {
    /// Start in world space.
    pub a: Vec3,
    /// End in world space.
    pub b: Vec3,
    /// Linear RGBA.
    pub color: [f32; 4],
    /// Width in pixels.
    pub width_px: f32,
}

/// Many 1-pixel lines between shared points: every point is sent and transformed once, and a
/// line is a pair of indices. This is how the FK crowd is drawn: 10,000 skeletons are 310,000
/// points and 300,000 lines in one indexed draw, against 1.8 million vertices as thick segments.
#[derive(Clone, Debug, PartialEq)]
pub struct LineBatch {
    /// The points, in world space. Shared, so a demo can keep them between frames (and refill
    /// them in place) without a copy into the draw data.
    pub points: Arc<Vec<Vec3>>,
    /// Index pairs into `points`, one pair per line. Shared, because it changes far less often
    /// than the points: the renderer uploads it again only when it is another `Arc`.
    pub pairs: Arc<[u32]>,
    /// Linear RGBA of every line, drawn opaque (give alpha 1).
    pub color: [f32; 4],
}

/// A skinned mesh in one pose, drawn lit and opaque like a [`MeshInstance`]: the GPU skins it
/// ([`super::skin`]). The pose is shared, so a demo keeps it between frames and makes a new one
/// only when the pose changes: the renderer skins again only when it is another `Arc`.
#[derive(Clone)]
pub struct SkinnedDraw {
    /// The mesh, its pose and method, and its outline skinned (in model space).
    pub pose: Arc<SkinnedPose>,
    /// World from model.
    pub transform: Mat4,
    /// Linear RGBA, drawn opaque (give alpha 1).
    pub color: [f32; 4],
}

impl SkinnedDraw {
    /// The outline of the skinned mesh in the world: what framing and the screen boxes count
    /// it as.
    pub fn outline(&self) -> impl Iterator<Item = Vec3> + '_ {
        self.pose
            .outline()
            .iter()
            .map(|&p| self.transform.transform_point3(p))
    }
}

impl std::fmt::Debug for SkinnedDraw {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("SkinnedDraw")
            .field("method", &self.pose.method())
            .field("vertices", &self.pose.mesh().vertices())
            .field("transform", &self.transform)
            .field("color", &self.color)
            .finish()
    }
}

impl PartialEq for SkinnedDraw {
    fn eq(&self, other: &Self) -> bool {
        Arc::ptr_eq(&self.pose, &other.pose)
            && self.transform == other.transform
            && self.color == other.color
    }
}

/// One figure of a line-up, which the layout measures on screen.
#[derive(Clone, Debug, PartialEq)]
pub enum Figure {
    /// A skeleton: its meshes, a range of [`DrawData::meshes`].
    Skeleton(std::ops::Range<usize>),
    /// A skinned body: one of [`DrawData::skinned`].
    Skinned(usize),
}

/// Everything one frame of the 3D view shows; rebuilt every frame.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct DrawData {
    /// Mesh instances.
    pub meshes: Vec<MeshInstance>,
    /// Skinned meshes, each in its pose.
    pub skinned: Vec<SkinnedDraw>,
    /// Line segments.
    pub lines: Vec<LineSegment>,
    /// A batch of thin lines between shared points (the crowd), if any.
    pub line_batch: Option<LineBatch>,
    /// Cell size of the ground grid on y = 0 (20×20 cells), or `None` for no grid. The grid is
    /// not part of [`DrawData::bounds`].
    pub grid_spacing: Option<f32>,
    /// Shift of the ground grid along (x, z), taken modulo one cell so the grid stays centred:
    /// a demo that keeps a walking character in place scrolls the ground under it by minus
    /// the character's travel. Zero for a fixed grid.
    pub grid_offset: Vec2,
    /// Text at points of the scene, which the shell paints over the 3D view after projecting
    /// them with the camera (the renderers draw no text). Not part of [`DrawData::bounds`].
    pub labels: Vec<Label>,
    /// Each skeleton and skinned body drawn as a figure: the layout measures each figure of a
    /// line-up on screen.
    pub figures: Vec<Figure>,
}

/// A text label at a point of the scene.
#[derive(Clone, Debug, PartialEq)]
pub struct Label {
    /// Where it is anchored (the text is centred on the point's projection).
    pub pos: Vec3,
    /// What it says, in the language on show.
    pub text: String,
    /// Linear RGBA, like the scene's colours.
    pub color: [f32; 4],
}

/// The viewer's own colours (selection highlight, axes), from the one palette. The talk's
/// colours (white expmap, red Euler, ...) are not render's: a demo passes them in.
pub use crate::ui::palette::{AXIS_COLORS, SELECTED};

impl DrawData {
    /// Adds a mesh instance.
    pub fn mesh(&mut self, mesh: MeshKind, transform: Mat4, color: [f32; 4]) {
        self.meshes.push(MeshInstance {
            mesh,
            transform,
            color,
        });
    }

    /// Adds a skinned mesh in its pose, placed by `transform`.
    pub fn skinned(&mut self, pose: Arc<SkinnedPose>, transform: Mat4, color: [f32; 4]) {
        self.skinned.push(SkinnedDraw {
            pose,
            transform,
            color,
        });
    }

    /// Adds a skinned mesh as [`DrawData::skinned`] does, as a figure of a line-up.
    pub fn skinned_figure(&mut self, pose: Arc<SkinnedPose>, transform: Mat4, color: [f32; 4]) {
        self.figures.push(Figure::Skinned(self.skinned.len()));
        self.skinned(pose, transform, color);
    }

    /// Adds a label: `text` centred on where `pos` projects, painted over the 3D view.
    pub fn label(&mut self, pos: Vec3, text: impl Into<String>, color: [f32; 4]) {
        self.labels.push(Label {
            pos,
            text: text.into(),
            color,
        });
    }

    /// Adds a segment.
    pub fn line(&mut self, a: Vec3, b: Vec3, color: [f32; 4], width_px: f32) {
        self.lines.push(LineSegment {
            a,
            b,
            color,
            width_px,
        });
    }

    /// Adds a polyline through `points` (nothing for fewer than two).
    pub fn polyline(&mut self, points: &[Vec3], color: [f32; 4], width_px: f32) {
        for w in points.windows(2) {
            self.line(w[0], w[1], color, width_px);
        }
    }

    /// X/Y/Z axes of a frame at `origin` with orientation `rot`, each `length` long.
    pub fn axes(&mut self, origin: Vec3, rot: Quat, length: f32, width_px: f32) {
        for (k, color) in AXIS_COLORS.iter().enumerate() {
            self.line(
                origin,
                origin + rot * (Vec3::AXES[k] * length),
                *color,
                width_px,
            );
        }
    }

    /// A skeleton: an octahedral bone from each joint's parent to it and a sphere per joint, in
    /// `color`; `selected` joint in the highlight colour. `joint_radius` sets the scale (bones
    /// are a little slimmer than joints).
    pub fn skeleton(
        &mut self,
        positions: &[Vec3],
        parents: &[Option<usize>],
        color: [f32; 4],
        joint_radius: f32,
        selected: Option<usize>,
    ) {
        let first = self.meshes.len();
        for (i, (&pos, parent)) in positions.iter().zip(parents).enumerate() {
            let joint_color = if selected == Some(i) { SELECTED } else { color };
            self.mesh(
                MeshKind::Joint,
                Mat4::from_scale_rotation_translation(
                    Vec3::splat(joint_radius),
                    Quat::IDENTITY,
                    pos,
                ),
                joint_color,
            );
            let Some(&from) = parent.and_then(|p| positions.get(p)) else {
                continue;
            };
            let bone = pos - from;
            let length = bone.length();
            if length < 1e-6 {
                continue;
            }
            let rot = Quat::from_rotation_arc(Vec3::Y, bone / length);
            let width = (length * 0.12).min(joint_radius * 0.9);
            self.mesh(
                MeshKind::Bone,
                Mat4::from_scale_rotation_translation(Vec3::new(width, length, width), rot, from),
                color,
            );
        }
        self.figures
            .push(Figure::Skeleton(first..self.meshes.len()));
    }

    /// The three gimbal rings of an intrinsic Euler rotation: ring k turns about `axes[k]` after
    /// the rotations of the rings outside it, so ring 0 is the outermost (largest). Angles in
    /// radians. When the inner ring's axis lines up with the outer one (gimbal lock, |cos| > 0.995,
    /// about 5.7°) both are drawn in the highlight colour. An extrinsic convention is the
    /// intrinsic one with the axes and angles reversed; the caller converts.
    pub fn gimbal(&mut self, centre: Vec3, radius: f32, axes: [Vec3; 3], angles: [f32; 3]) {
        let mut frame = Quat::IDENTITY;
        let mut normals = [Vec3::ZERO; 3];
        let mut frames = [Quat::IDENTITY; 3];
        for k in 0..3 {
            normals[k] = frame * axes[k];
            frames[k] = frame;
            frame *= Quat::from_axis_angle(axes[k], angles[k]);
        }
        let locked = normals[0].dot(normals[2]).abs() > 0.995;
        for k in 0..3 {
            let r = radius * (1.0 - 0.14 * k as f32);
            let rot = Quat::from_rotation_arc(Vec3::Y, normals[k]);
            let axis_index = Vec3::AXES.iter().position(|&a| a == axes[k]).unwrap_or(k);
            let color = if locked && k != 1 {
                SELECTED
            } else {
                AXIS_COLORS[axis_index]
            };
            self.mesh(
                MeshKind::Ring,
                Mat4::from_scale_rotation_translation(Vec3::splat(r), rot, centre),
                color,
            );
            // A short stub on each ring shows its own rotation angle.
            let stub_dir = frames[k]
                * Quat::from_axis_angle(axes[k], angles[k])
                * axes[k].any_orthonormal_vector();
            self.line(
                centre + stub_dir * r,
                centre + stub_dir * r * 1.12,
                color,
                3.0,
            );
        }
    }

    /// A bounding sphere of everything drawn (meshes count as their unit sphere scaled by the
    /// largest axis of their transform, skinned meshes as their outline); `None` when empty.
    /// Used to frame the camera.
    pub fn bounds(&self) -> Option<(Vec3, f32)> {
        let mut lo = Vec3::splat(f32::INFINITY);
        let mut hi = Vec3::splat(f32::NEG_INFINITY);
        for m in &self.meshes {
            let (c, r) = m.bounding_sphere();
            lo = lo.min(c - Vec3::splat(r));
            hi = hi.max(c + Vec3::splat(r));
        }
        for p in self.skinned.iter().flat_map(SkinnedDraw::outline) {
            lo = lo.min(p);
            hi = hi.max(p);
        }
        for l in &self.lines {
            lo = lo.min(l.a).min(l.b);
            hi = hi.max(l.a).max(l.b);
        }
        for &p in self.line_batch.iter().flat_map(|b| b.points.iter()) {
            lo = lo.min(p);
            hi = hi.max(p);
        }
        (lo.x <= hi.x).then(|| ((lo + hi) * 0.5, (hi - lo).length() * 0.5))
    }

    /// True when every transform, point and colour is finite (the smoke test's check).
    pub fn is_finite(&self) -> bool {
        self.meshes
            .iter()
            .all(|m| m.transform.is_finite() && m.color.iter().all(|c| c.is_finite()))
            && self.skinned.iter().all(|d| {
                d.transform.is_finite()
                    && d.color.iter().all(|c| c.is_finite())
                    && d.pose.outline().iter().all(|p| p.is_finite())
            })
            && self
                .lines
                .iter()
                .all(|l| l.a.is_finite() && l.b.is_finite() && l.width_px.is_finite())
            && self.line_batch.iter().all(|b| {
                b.points.iter().all(|p| p.is_finite()) && b.color.iter().all(|c| c.is_finite())
            })
            && self.labels.iter().all(|l| l.pos.is_finite())
    }
}

/// The segments of a ground grid on y = 0 of `2·half_cells` cells of `spacing`, the X axis red
/// and the Z axis blue, shifted by `offset` (x, z) modulo one cell. A shifted grid has no fixed
/// origin to mark, so its axes are drawn like the other lines.
pub(super) fn grid_segments(half_cells: i32, spacing: f32, offset: Vec2) -> Vec<LineSegment> {
    let extent = half_cells as f32 * spacing;
    let shift = Vec3::new(
        offset.x.rem_euclid(spacing),
        0.0,
        offset.y.rem_euclid(spacing),
    );
    let mut lines = Vec::new();
    for i in -half_cells..=half_cells {
        let v = i as f32 * spacing;
        let (color_x, color_z, width_px) = if i == 0 && offset == Vec2::ZERO {
            (palette::GRID_X_AXIS, palette::GRID_Z_AXIS, 2.0)
        } else {
            (palette::GRID_LINE, palette::GRID_LINE, 1.0)
        };
        lines.push(LineSegment {
            a: Vec3::new(-extent, 0.0, v) + shift,
            b: Vec3::new(extent, 0.0, v) + shift,
            color: color_x,
            width_px,
        });
        lines.push(LineSegment {
            a: Vec3::new(v, 0.0, -extent) + shift,
            b: Vec3::new(v, 0.0, extent) + shift,
            color: color_z,
            width_px,
        });
    }
    lines
}
