//! What several demos draw the same way: the subject bunny at the centre, spheres, the gimbal
//! gizmo, and the sphere that frames a clip.

use crate::render::{DrawData, MeshKind};
use crate::rotation::EulerConvention;
use glam::{DQuat, DVec3, Mat4, Vec3};

/// Where the bunny demos put their subject (above the grid).
pub const CENTRE: Vec3 = Vec3::new(0.0, 1.2, 0.0);
/// The tip of the bunny's nose in its model space (the bundled mesh, normalised to a unit
/// sphere, faces −X): the point whose path the interpolation and averaging demos trace.
pub const NOSE_IN_MODEL: DVec3 = DVec3::new(-0.746, 0.140, 0.212);

/// Draws the subject at `pos` with orientation `q` in `color` (alpha < 1: a ghost).
pub fn bunny(draw: &mut DrawData, q: DQuat, pos: Vec3, color: [f32; 4]) {
    draw.mesh(
        MeshKind::Subject,
        Mat4::from_rotation_translation(q.as_quat(), pos),
        color,
    );
}

/// The sphere around the box `(lo, hi)` grown by `pad` (a joint's radius), for [`super::demo::Demo::extent`].
pub fn sphere_around((lo, hi): (Vec3, Vec3), pad: f32) -> (Vec3, f32) {
    ((lo + hi) * 0.5, (hi - lo).length() * 0.5 + pad)
}

/// The sphere as wide as the largest side of the box `(lo, hi)` grown by `pad`: framed, a
/// figure's box fills the view's height (the sphere around the box, [`sphere_around`], left a
/// dancer's in-place box at half of it); a corner of the box (a kick, a reach) may pass the
/// framing's margin.
pub fn sphere_within((lo, hi): (Vec3, Vec3), pad: f32) -> (Vec3, f32) {
    ((lo + hi) * 0.5, (hi - lo).max_element() * 0.5 + pad)
}

/// The gimbal gizmo of `q` in `conv`. [`DrawData::gimbal`] wants intrinsic axes; an extrinsic
/// convention is the intrinsic one with axes and angles reversed, so it is converted here.
pub fn gimbal(draw: &mut DrawData, centre: Vec3, radius: f32, conv: EulerConvention, q: DQuat) {
    let angles = conv.extract(q).angles.as_vec3();
    let (axes, angles) = if conv.intrinsic {
        (conv.axes, angles.to_array())
    } else {
        let [a, b, c] = conv.axes;
        ([c, b, a], [angles.z, angles.y, angles.x])
    };
    draw.gimbal(centre, radius, axes.map(|a| a.unit().as_vec3()), angles);
}

/// A sphere of `radius` at `centre` (handles, nose dots, the translucent sphere paths lie on).
pub fn sphere(draw: &mut DrawData, centre: Vec3, radius: f32, color: [f32; 4]) {
    draw.mesh(
        MeshKind::Sphere,
        Mat4::from_scale_rotation_translation(Vec3::splat(radius), glam::Quat::IDENTITY, centre),
        color,
    );
}

/// The translucent sphere the nose paths and dots of a demo lie on.
pub fn nose_sphere(draw: &mut DrawData, radius: f32) {
    sphere(draw, CENTRE, radius, crate::ui::palette::NOSE_SPHERE);
}
