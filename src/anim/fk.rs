//! Forward kinematics: local poses → world transforms, in the three layouts the talk compares.
//!
//! * [`fk_mat4`]: a 4×4 matrix per joint (16 floats, like `D3DXMATRIX`), world = parent · local.
//! * [`fk_vec_quat`]: a translation + rotation per joint (7 floats, stored as 8: see
//!   [`Transform`]), world rotation = parent rotation · local rotation, world translation =
//!   parent translation + parent rotation · local translation.
//! * [`fk_soa`]: the Vec3 + Quat chain on [`LANES`] frames at once, one `[f32; LANES]` array per
//!   component ("frames in SIMD lanes"). The arrays are plain Rust and the compiler vectorises
//!   the lane loops; no SIMD crate is needed for that.
//!
//! All three take joints parents-first (a parent index array, [`NO_PARENT`] for roots), so FK is
//! one forward loop. [`world_positions`] is the everyday entry point (viewer, `kaiten fk`).

use crate::mocap::{Clip, PoseRef, Skeleton};
use glam::{Mat4, Quat, Vec3, Vec3A};

/// Parent index of a root joint in the flat parent arrays.
pub const NO_PARENT: u32 = u32::MAX;

/// A rigid transform: rotation then translation (no scale; bones are rigid).
///
/// The translation is a [`Vec3A`] (x, y, z plus a fourth lane glam keeps equal to a real value),
/// not a [`Vec3`] followed by 4 bytes of padding. Both take 32 bytes with the 16-byte aligned
/// `Quat`, but padding is undefined memory, and LLVM loads it as the fourth SIMD lane of
/// `rotation * translation`: whatever the allocator left there is computed on. A denormal left
/// there made the chain 7× slower (5.1 → 38 µs per 20 frames), which is why the FK-speed demo's
/// Vec3+Quat time once differed from `kaiten bench fk` on the same file (docs/fk-speed.md).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Transform {
    /// Translation (the fourth lane is not part of it).
    pub translation: Vec3A,
    /// Unit rotation.
    pub rotation: Quat,
}

impl Transform {
    /// The identity transform.
    pub const IDENTITY: Transform = Transform {
        translation: Vec3A::ZERO,
        rotation: Quat::IDENTITY,
    };

    /// The transform that rotates by `rotation`, then moves by `translation`.
    #[inline]
    pub fn new(translation: Vec3, rotation: Quat) -> Transform {
        Transform {
            translation: translation.into(),
            rotation,
        }
    }

    /// `self · rhs`: `rhs` expressed in this transform's frame.
    #[inline]
    pub fn mul_transform(self, rhs: Transform) -> Transform {
        Transform {
            translation: self.translation + self.rotation * rhs.translation,
            rotation: self.rotation * rhs.rotation,
        }
    }

    /// Where point `p` (in this transform's local frame) lands.
    #[inline]
    pub fn transform_point(self, p: Vec3) -> Vec3 {
        (self.translation + self.rotation * Vec3A::from(p)).into()
    }
}

/// World transform of every joint of `pose` (Vec3 + Quat chain).
///
/// # Panics
///
/// In debug builds, if the pose does not have one translation and one rotation per joint.
pub fn world_transforms(skeleton: &Skeleton, pose: PoseRef<'_>) -> Vec<Transform> {
    debug_assert_eq!(
        pose.translations.len(),
        pose.rotations.len(),
        "FK: translations and rotations per joint"
    );
    let locals: Vec<Transform> = pose
        .translations
        .iter()
        .zip(pose.rotations)
        .map(|(&translation, &rotation)| Transform::new(translation, rotation))
        .collect();
    let mut world = vec![Transform::IDENTITY; locals.len()];
    fk_vec_quat(&skeleton.parent_indices(), &locals, &mut world);
    world
}

/// World positions of every joint, then every End Site, of `pose`, in the skeleton's units
/// (the order of [`Skeleton::point_names`]).
pub fn world_positions(skeleton: &Skeleton, pose: PoseRef<'_>) -> Vec<Vec3> {
    let world = world_transforms(skeleton, pose);
    let mut out: Vec<Vec3> = world.iter().map(|t| t.translation.into()).collect();
    out.extend(
        skeleton
            .end_sites
            .iter()
            .map(|e| world[e.parent].transform_point(e.offset)),
    );
    out
}

/// The box (min, max) that every joint and End Site of `clip` stays in over all its frames,
/// so a view framed on it never cuts the motion off; `None` for a clip without frames. With
/// `in_place` each frame's root is first moved back over the origin horizontally, as a demo
/// that plays a travelling clip on the spot draws it.
pub fn clip_box(skeleton: &Skeleton, clip: &Clip, in_place: bool) -> Option<(Vec3, Vec3)> {
    let (mut lo, mut hi) = (Vec3::INFINITY, Vec3::NEG_INFINITY);
    for f in 0..clip.frame_count() {
        let points = world_positions(skeleton, clip.frame(f));
        let root = points.first().copied().unwrap_or(Vec3::ZERO);
        let shift = if in_place {
            -Vec3::new(root.x, 0.0, root.z)
        } else {
            Vec3::ZERO
        };
        for p in points {
            lo = lo.min(p + shift);
            hi = hi.max(p + shift);
        }
    }
    (lo.x <= hi.x).then_some((lo, hi))
}

/// Checks (debug builds only) what every FK chain assumes: one local and one world entry per
/// joint, and each joint's parent earlier in the list (or [`NO_PARENT`]), so one forward loop
/// sees every parent finished.
#[inline]
pub fn debug_check_chain(parents: &[u32], locals: usize, world: usize) {
    debug_assert!(
        locals == parents.len() && world == parents.len(),
        "FK: {} parents, {locals} locals, {world} world entries",
        parents.len()
    );
    debug_assert!(
        parents
            .iter()
            .enumerate()
            .all(|(j, &p)| p == NO_PARENT || (p as usize) < j),
        "FK: a joint's parent must come before it"
    );
}

/// Mat4 chain: `world[j] = world[parent[j]] · local[j]`. Parents must come first.
///
/// # Panics
///
/// In debug builds, if `locals` or `world` is not as long as `parents`, or a joint's parent
/// does not come before it ([`debug_check_chain`]); release builds trust the caller (the
/// skeleton readers guarantee both).
pub fn fk_mat4(parents: &[u32], locals: &[Mat4], world: &mut [Mat4]) {
    debug_check_chain(parents, locals.len(), world.len());
    for (j, (&p, local)) in parents.iter().zip(locals).enumerate() {
        world[j] = if p == NO_PARENT {
            *local
        } else {
            world[p as usize] * *local
        };
    }
}

/// Vec3 + Quat chain: `world[j] = world[parent[j]] · local[j]`. Parents must come first.
///
/// # Panics
///
/// In debug builds, if `locals` or `world` is not as long as `parents`, or a joint's parent
/// does not come before it ([`debug_check_chain`]); release builds trust the caller (the
/// skeleton readers guarantee both).
pub fn fk_vec_quat(parents: &[u32], locals: &[Transform], world: &mut [Transform]) {
    debug_check_chain(parents, locals.len(), world.len());
    for (j, (&p, local)) in parents.iter().zip(locals).enumerate() {
        world[j] = if p == NO_PARENT {
            *local
        } else {
            world[p as usize].mul_transform(*local)
        };
    }
}

/// Frames per SoA block: one SIMD register of f32 per component. 4 on the default x86-64
/// target (SSE2); 8 where AVX is enabled (e.g. `-C target-cpu=native`). Measured: on SSE2, 4
/// lanes beat 8 and 16; with AVX, 8 lanes are about 1.6× faster than 4 (measured on the 2-core
/// VM when the lane count was chosen).
#[cfg(not(target_feature = "avx"))]
pub const LANES: usize = 4;
/// Frames per SoA block (AVX build: 8 f32 lanes per register).
#[cfg(target_feature = "avx")]
pub const LANES: usize = 8;

/// One joint's transform on [`LANES`] frames, component by component.
#[derive(Clone, Copy, Debug, PartialEq)]
#[repr(C, align(32))]
pub struct SoaTransform {
    /// Translation x, y, z, each over the lanes.
    pub t: [[f32; LANES]; 3],
    /// Rotation x, y, z, w, each over the lanes.
    pub q: [[f32; LANES]; 4],
}

impl SoaTransform {
    /// Identity in every lane.
    pub const IDENTITY: SoaTransform = SoaTransform {
        t: [[0.0; LANES]; 3],
        q: [[0.0; LANES], [0.0; LANES], [0.0; LANES], [1.0; LANES]],
    };

    /// Lane `k` as a [`Transform`].
    pub fn lane(&self, k: usize) -> Transform {
        Transform {
            translation: Vec3A::new(self.t[0][k], self.t[1][k], self.t[2][k]),
            rotation: Quat::from_xyzw(self.q[0][k], self.q[1][k], self.q[2][k], self.q[3][k]),
        }
    }

    /// Sets lane `k`.
    pub fn set_lane(&mut self, k: usize, x: Transform) {
        for (c, v) in x.translation.to_array().into_iter().enumerate() {
            self.t[c][k] = v;
        }
        for (c, v) in x.rotation.to_array().into_iter().enumerate() {
            self.q[c][k] = v;
        }
    }
}

/// The three layouts, in the order every table and chart shows them.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Layout {
    /// A 4×4 matrix per joint ([`fk_mat4`]).
    Mat4,
    /// A translation + rotation per joint ([`fk_vec_quat`]).
    VecQuat,
    /// Vec3 + Quat over [`LANES`] poses at once ([`fk_soa`]).
    Soa,
}

impl Layout {
    /// Every layout, Mat4 first (the baseline of the speed-ups).
    pub const ALL: [Layout; 3] = [Layout::Mat4, Layout::VecQuat, Layout::Soa];

    /// `Mat4`, `Vec3+Quat` or `SoA`.
    pub fn name(self) -> &'static str {
        match self {
            Layout::Mat4 => "Mat4",
            Layout::VecQuat => "Vec3+Quat",
            Layout::Soa => "SoA",
        }
    }

    /// Floats that describe one joint's pose: the talk's 16 (matrix) vs 7 (vector + quaternion).
    pub fn floats_per_joint(self) -> usize {
        match self {
            Layout::Mat4 => 16,
            Layout::VecQuat | Layout::Soa => 7,
        }
    }

    /// Bytes one joint's pose takes as stored: 64 for [`Mat4`]; 32 for [`Transform`] (glam
    /// aligns `Quat` to 16 bytes, so the 7 floats are padded to 8); for [`SoaTransform`] its size
    /// over [`LANES`]: 7 floats per lane plus whatever its 32-byte alignment pads on (none for 8
    /// lanes; with 4 lanes 112 bytes round up to 128, i.e. 32 bytes per joint).
    pub fn bytes_per_joint(self) -> usize {
        match self {
            Layout::Mat4 => std::mem::size_of::<Mat4>(),
            Layout::VecQuat => std::mem::size_of::<Transform>(),
            Layout::Soa => std::mem::size_of::<SoaTransform>() / LANES,
        }
    }
}

/// Floating-point operations of one joint-frame in [`fk_soa`] (and in the Vec3 + Quat chain):
/// quaternion product 16 mul + 12 add; rotating a vector as v + w·t + q×t with t = 2·q×v:
/// 18 mul + 12 add; adding the parent translation: 3 add. Used for the arithmetic-limit figure.
pub const FLOPS_PER_JOINT_FRAME: usize = 61;

/// SoA chain on one block of [`LANES`] frames: `world[j] = world[parent[j]] · local[j]` in every
/// lane. Same arithmetic as [`Transform::mul_transform`], written over lanes so it vectorises.
///
/// # Panics
///
/// In debug builds, if `locals` or `world` is not as long as `parents`, or a joint's parent
/// does not come before it ([`debug_check_chain`]); release builds trust the caller (the
/// skeleton readers guarantee both).
pub fn fk_soa(parents: &[u32], locals: &[SoaTransform], world: &mut [SoaTransform]) {
    debug_check_chain(parents, locals.len(), world.len());
    for (j, (&p, l)) in parents.iter().zip(locals).enumerate() {
        if p == NO_PARENT {
            world[j] = *l;
            continue;
        }
        let pw = world[p as usize];
        let mut out = SoaTransform::IDENTITY;
        for k in 0..LANES {
            let (px, py, pz, pq) = (pw.q[0][k], pw.q[1][k], pw.q[2][k], pw.q[3][k]);
            let (lx, ly, lz, lw) = (l.q[0][k], l.q[1][k], l.q[2][k], l.q[3][k]);
            out.q[0][k] = pq * lx + px * lw + py * lz - pz * ly;
            out.q[1][k] = pq * ly - px * lz + py * lw + pz * lx;
            out.q[2][k] = pq * lz + px * ly - py * lx + pz * lw;
            out.q[3][k] = pq * lw - px * lx - py * ly - pz * lz;
            let (vx, vy, vz) = (l.t[0][k], l.t[1][k], l.t[2][k]);
            let tx = 2.0 * (py * vz - pz * vy);
            let ty = 2.0 * (pz * vx - px * vz);
            let tz = 2.0 * (px * vy - py * vx);
            out.t[0][k] = pw.t[0][k] + vx + pq * tx + (py * tz - pz * ty);
            out.t[1][k] = pw.t[1][k] + vy + pq * ty + (pz * tx - px * tz);
            out.t[2][k] = pw.t[2][k] + vz + pq * tz + (px * ty - py * tx);
        }
        world[j] = out;
    }
}

/// The same frames of one clip prepared in all three layouts, so each FK run measures the chain
/// alone. Frames are taken from the clip in order, wrapping if it is shorter than asked.
pub struct Workload {
    /// Parent index per joint ([`NO_PARENT`] for roots).
    pub parents: Vec<u32>,
    /// Number of frames in the workload.
    pub frames: usize,
    /// frames × joints local matrices.
    pub mat4_locals: Vec<Mat4>,
    /// frames × joints local transforms.
    pub vec_quat_locals: Vec<Transform>,
    /// blocks × joints SoA locals; the last block repeats the last frame in unused lanes.
    pub soa_locals: Vec<SoaTransform>,
    end_sites: Vec<(usize, Vec3)>,
}

impl Workload {
    /// `frames` frames of `clip` starting at `first` (wrapping), in all three layouts.
    pub fn new(
        skeleton: &Skeleton,
        clip: &crate::mocap::Clip,
        first: usize,
        frames: usize,
    ) -> Workload {
        let joints = skeleton.joint_count();
        let n = clip.frame_count();
        let mut vec_quat_locals = Vec::with_capacity(frames * joints);
        for f in 0..frames {
            let pose = clip.frame((first + f) % n);
            vec_quat_locals.extend(
                pose.translations
                    .iter()
                    .zip(pose.rotations)
                    .map(|(&translation, &rotation)| Transform::new(translation, rotation)),
            );
        }
        let mat4_locals = vec_quat_locals
            .iter()
            .map(|t| Mat4::from_rotation_translation(t.rotation, t.translation.into()))
            .collect();
        let blocks = frames.div_ceil(LANES);
        let mut soa_locals = vec![SoaTransform::IDENTITY; blocks * joints];
        for b in 0..blocks {
            for k in 0..LANES {
                let f = (b * LANES + k).min(frames.saturating_sub(1));
                for j in 0..joints {
                    soa_locals[b * joints + j].set_lane(k, vec_quat_locals[f * joints + j]);
                }
            }
        }
        Workload {
            parents: skeleton.parent_indices(),
            frames,
            mat4_locals,
            vec_quat_locals,
            soa_locals,
            end_sites: skeleton
                .end_sites
                .iter()
                .map(|e| (e.parent, e.offset))
                .collect(),
        }
    }

    /// Joints per frame.
    pub fn joints(&self) -> usize {
        self.parents.len()
    }

    /// Runs `chain` on each frame (or SoA block) of `locals` into the matching slice of `world`.
    #[inline]
    fn each_frame<T>(&self, locals: &[T], world: &mut [T], chain: impl Fn(&[u32], &[T], &mut [T])) {
        let j = self.joints();
        for (l, w) in locals.chunks_exact(j).zip(world.chunks_exact_mut(j)) {
            chain(&self.parents, l, w);
        }
    }

    /// Runs the Mat4 chain on every frame into `world` (frames × joints).
    pub fn run_mat4(&self, world: &mut [Mat4]) {
        self.each_frame(&self.mat4_locals, world, fk_mat4);
    }

    /// Runs the Vec3 + Quat chain on every frame into `world` (frames × joints).
    pub fn run_vec_quat(&self, world: &mut [Transform]) {
        self.each_frame(&self.vec_quat_locals, world, fk_vec_quat);
    }

    /// Runs the SoA chain on every block into `world` (blocks × joints).
    pub fn run_soa(&self, world: &mut [SoaTransform]) {
        self.each_frame(&self.soa_locals, world, fk_soa);
    }

    /// Output buffers sized for the three runs.
    pub fn buffers(&self) -> (Vec<Mat4>, Vec<Transform>, Vec<SoaTransform>) {
        (
            vec![Mat4::IDENTITY; self.mat4_locals.len()],
            vec![Transform::IDENTITY; self.vec_quat_locals.len()],
            vec![SoaTransform::IDENTITY; self.soa_locals.len()],
        )
    }

    /// World positions (frames × (joints + End Sites)) from each layout: Mat4, Vec3 + Quat, SoA.
    /// The FK tests compare these.
    pub fn positions(&self) -> [Vec<Vec3>; 3] {
        let (mut m, mut v, mut s) = self.buffers();
        self.run_mat4(&mut m);
        self.run_vec_quat(&mut v);
        self.run_soa(&mut s);
        let j = self.joints();
        // `point(i, p)`: where point p of joint i's frame lands in the world.
        let per_frame = |point: &dyn Fn(usize, Vec3) -> Vec3| -> Vec<Vec3> {
            (0..j)
                .map(|i| point(i, Vec3::ZERO))
                .chain(self.end_sites.iter().map(|&(p, o)| point(p, o)))
                .collect()
        };
        let mut out = [Vec::new(), Vec::new(), Vec::new()];
        for f in 0..self.frames {
            out[0].extend(per_frame(&|i, p| m[f * j + i].transform_point3(p)));
            out[1].extend(per_frame(&|i, p| v[f * j + i].transform_point(p)));
            out[2].extend(per_frame(&|i, p| {
                s[(f / LANES) * j + i].lane(f % LANES).transform_point(p)
            }));
        }
        out
    }
}

#[cfg(all(test, debug_assertions))]
mod tests {
    use super::*;

    #[test]
    #[should_panic(expected = "parents, 1 locals")]
    fn a_short_locals_list_is_caught() {
        let mut world = [Mat4::IDENTITY; 2];
        fk_mat4(&[NO_PARENT, 0], &[Mat4::IDENTITY], &mut world);
    }

    #[test]
    #[should_panic(expected = "parent must come before")]
    fn a_child_before_its_parent_is_caught() {
        let mut world = [Transform::IDENTITY; 2];
        fk_vec_quat(&[1, NO_PARENT], &[Transform::IDENTITY; 2], &mut world);
    }
}
