//! The orbit camera and screen rays for picking.

use glam::{Mat4, Vec2, Vec3};

/// A camera orbiting a target point: yaw about world +Y, pitch above the ground plane.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct OrbitCamera {
    /// The point looked at and orbited around.
    pub target: Vec3,
    /// Angle about +Y in radians (0 looks from +Z towards -Z).
    pub yaw: f32,
    /// Elevation in radians, kept inside ±89° so the view never flips over the pole.
    pub pitch: f32,
    /// Distance from the target.
    pub distance: f32,
    /// Vertical field of view in radians.
    pub fov_y: f32,
}

/// Radians of orbit per pixel dragged.
const ORBIT_PER_PX: f32 = 0.008;
/// How much farther back than touching the view's edges [`OrbitCamera::frame`] stands.
pub const FRAME_MARGIN: f32 = 1.1;
/// Pitch limit (89°) that keeps `look_at` well defined.
const PITCH_LIMIT: f32 = 1.553;

impl Default for OrbitCamera {
    fn default() -> Self {
        Self {
            target: Vec3::ZERO,
            yaw: 0.6,
            pitch: 0.35,
            distance: 4.0,
            fov_y: 40f32.to_radians(),
        }
    }
}

impl OrbitCamera {
    /// The camera position.
    pub fn eye(&self) -> Vec3 {
        let (sy, cy) = self.yaw.sin_cos();
        let (sp, cp) = self.pitch.sin_cos();
        self.target + self.distance * Vec3::new(cp * sy, sp, cp * cy)
    }

    /// View matrix (world to camera, right-handed, looking down -Z).
    pub fn view_from_world(&self) -> Mat4 {
        glam::camera::rh::view::look_at_mat4(self.eye(), self.target, Vec3::Y)
    }

    /// Projection times view, with wgpu's 0..1 depth; near and far scale with the distance so
    /// a skeleton in centimetres and a unit bunny both keep depth precision.
    pub fn clip_from_world(&self, aspect: f32) -> Mat4 {
        let near = self.distance * 0.01;
        let far = self.distance * 100.0;
        // wgpu clip space: z in 0..1, y up, which glam calls the DirectX convention.
        glam::camera::rh::proj::directx::perspective(self.fov_y, aspect.max(1e-3), near, far)
            * self.view_from_world()
    }

    /// Orbits by a mouse drag of `delta_px` pixels.
    pub fn orbit(&mut self, delta_px: Vec2) {
        self.yaw -= delta_px.x * ORBIT_PER_PX;
        self.pitch = (self.pitch + delta_px.y * ORBIT_PER_PX).clamp(-PITCH_LIMIT, PITCH_LIMIT);
    }

    /// Zooms by a wheel delta in points (positive = closer), exponentially so that zooming
    /// feels the same at every distance.
    pub fn zoom(&mut self, wheel: f32) {
        self.distance = (self.distance * (-wheel * 0.002).exp()).clamp(1e-3, 1e6);
    }

    /// Pans the target by a drag of `delta_px` in a view `viewport_height_px` tall, so the point
    /// under the cursor stays under it.
    pub fn pan(&mut self, delta_px: Vec2, viewport_height_px: f32) {
        let world_per_px =
            2.0 * self.distance * (self.fov_y * 0.5).tan() / viewport_height_px.max(1.0);
        let view = self.view_from_world();
        let right = view.row(0).truncate();
        let up = view.row(1).truncate();
        self.target += (-right * delta_px.x + up * delta_px.y) * world_per_px;
    }

    /// Aims at a sphere and backs off until it fits a view of `aspect` (width / height) with
    /// [`FRAME_MARGIN`] to spare on its narrower side, so nothing inside the sphere is cut off,
    /// and until `across` either side of the centre fits the view's width with that margin (a
    /// line-up side by side, wider than the sphere around one figure).
    pub fn frame(&mut self, centre: Vec3, radius: f32, across: f32, aspect: f32) {
        let half_y = self.fov_y * 0.5;
        let half_x = (half_y.tan() * aspect.max(1e-3)).atan();
        self.target = centre;
        let sphere = radius.max(1e-3) / half_y.min(half_x).sin();
        self.distance = sphere.max(across / half_x.tan()) * FRAME_MARGIN;
    }

    /// The ground direction to the right of the view as a camera first looks ([`Default`]):
    /// where a line-up stands side by side, each figure beside the next on screen.
    pub fn first_right() -> Vec3 {
        let yaw = Self::default().yaw;
        Vec3::new(yaw.cos(), 0.0, -yaw.sin())
    }

    /// The ray from the eye through `ndc` (x right, y up, both in -1..1) of a view of `aspect`.
    pub fn ray(&self, ndc: Vec2, aspect: f32) -> Ray {
        let inverse = self.clip_from_world(aspect).inverse();
        let near = inverse.project_point3(ndc.extend(0.0));
        let far = inverse.project_point3(ndc.extend(1.0));
        Ray {
            origin: near,
            dir: (far - near).normalize_or(Vec3::NEG_Z),
        }
    }
}

/// A half-line from `origin` along unit `dir`, for picking.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Ray {
    /// Start (on the near plane).
    pub origin: Vec3,
    /// Unit direction.
    pub dir: Vec3,
}

impl Ray {
    /// Distance along the ray to the first hit of a sphere, `None` if it misses or lies behind.
    pub fn hit_sphere(&self, centre: Vec3, radius: f32) -> Option<f32> {
        let oc = self.origin - centre;
        let b = oc.dot(self.dir);
        let c = oc.length_squared() - radius * radius;
        let disc = b * b - c;
        if disc < 0.0 {
            return None;
        }
        let sqrt = disc.sqrt();
        [-b - sqrt, -b + sqrt].into_iter().find(|&t| t >= 0.0)
    }

    /// Where the ray meets the plane through `point` with `normal`; `None` when parallel
    /// (|dir·normal| < 1e-6) or behind the origin. Dragging handles moves them in such a plane.
    pub fn hit_plane(&self, point: Vec3, normal: Vec3) -> Option<Vec3> {
        let denom = self.dir.dot(normal);
        if denom.abs() < 1e-6 {
            return None;
        }
        let t = (point - self.origin).dot(normal) / denom;
        (t >= 0.0).then(|| self.origin + self.dir * t)
    }

    /// Index of the nearest sphere the ray hits among `centres`, all of `radius`.
    pub fn pick_nearest(&self, centres: &[Vec3], radius: f32) -> Option<usize> {
        centres
            .iter()
            .enumerate()
            .filter_map(|(i, &c)| self.hit_sphere(c, radius).map(|t| (i, t)))
            .min_by(|a, b| a.1.total_cmp(&b.1))
            .map(|(i, _)| i)
    }
}
