//! Forward kinematics: local poses → world transforms, in the three layouts the talk compares.
//!
//! * [`fk_mat4`]: a 4×4 matrix per joint (16 floats, like `D3DXMATRIX`), world = parent · local.
//! * [`fk_vec_quat`]: a translation + rotation per joint (7 floats, stored as 8: see
//!   [`Transform`]), world rotation = parent rotation · local rotation, world translation =
//!   parent translation + parent rotation · local translation.
//! * [`fk_soa`]: the Vec3 + Quat chain on several frames at once, one `[f32; L]` array per
//!   component ("frames in SIMD lanes"), `L` the lanes of the widest registers the CPU has
//!   ([`Isa`]: 16 with AVX-512F, 8 with AVX2 + FMA, else 4 in the baseline SSE2 / NEON; 1 for the
//!   scalar reference). The chain is written once in plain Rust over the lanes and compiled
//!   once per width with that width's `#[target_feature]`s; [`Isa::best`] picks at run time, so
//!   the binary stays portable (no `target-cpu`). No SIMD crate is needed: the compiler
//!   vectorises the lane loops, and `mul_add` becomes an FMA where FMA is enabled.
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

/// Items compiled on x86 only: the AVX2 and AVX-512 paths of the SoA chain.
macro_rules! x86 {
    ($($item:item)*) => { $(#[cfg(any(target_arch = "x86", target_arch = "x86_64"))] $item)* };
}

/// The instruction sets the SoA chain is compiled for, one lane width each. The binary is built
/// for the target's baseline (SSE2 on x86-64); the wider paths are compiled with
/// `#[target_feature]` and chosen at run time ([`Isa::best`]) where the CPU has them, so one
/// binary runs everywhere and uses the widest registers the CPU offers.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Isa {
    /// One frame at a time in plain f32 arithmetic: the reference every wider path is tested
    /// against.
    Scalar,
    /// 4 lanes in the target's baseline 128-bit SIMD (SSE2 on x86-64, NEON on aarch64), no FMA.
    Simd128,
    /// 8 lanes in 256-bit AVX2 registers, with fused multiply-adds (FMA3).
    #[cfg(any(target_arch = "x86", target_arch = "x86_64"))]
    Avx2,
    /// 16 lanes in 512-bit AVX-512F registers, with fused multiply-adds (every AVX-512F CPU
    /// has FMA3; [`Isa::available`] checks both).
    #[cfg(any(target_arch = "x86", target_arch = "x86_64"))]
    Avx512,
}

impl Isa {
    /// Every path compiled into this binary, narrowest first.
    pub const ALL: &[Isa] = &[
        Isa::Scalar,
        Isa::Simd128,
        #[cfg(any(target_arch = "x86", target_arch = "x86_64"))]
        Isa::Avx2,
        #[cfg(any(target_arch = "x86", target_arch = "x86_64"))]
        Isa::Avx512,
    ];

    /// Frames per SoA block: the f32 lanes of one register.
    pub fn lanes(self) -> usize {
        match self {
            Isa::Scalar => 1,
            Isa::Simd128 => 4,
            #[cfg(any(target_arch = "x86", target_arch = "x86_64"))]
            Isa::Avx2 => 8,
            #[cfg(any(target_arch = "x86", target_arch = "x86_64"))]
            Isa::Avx512 => 16,
        }
    }

    /// The instruction set as people name it: `scalar`, `SSE2` (`NEON` on aarch64),
    /// `AVX2+FMA`, `AVX-512F`.
    pub fn name(self) -> &'static str {
        match self {
            Isa::Scalar => "scalar",
            Isa::Simd128 if cfg!(any(target_arch = "x86", target_arch = "x86_64")) => "SSE2",
            Isa::Simd128 if cfg!(target_arch = "aarch64") => "NEON",
            Isa::Simd128 => "128-bit baseline",
            #[cfg(any(target_arch = "x86", target_arch = "x86_64"))]
            Isa::Avx2 => "AVX2+FMA",
            #[cfg(any(target_arch = "x86", target_arch = "x86_64"))]
            Isa::Avx512 => "AVX-512F",
        }
    }

    /// Short lower-case id (`kaiten bench fk --isa`, criterion bench names): `scalar`, `sse2`
    /// (`neon`, `simd128` elsewhere), `avx2`, `avx512`.
    pub fn id(self) -> &'static str {
        match self {
            Isa::Scalar => "scalar",
            Isa::Simd128 if cfg!(any(target_arch = "x86", target_arch = "x86_64")) => "sse2",
            Isa::Simd128 if cfg!(target_arch = "aarch64") => "neon",
            Isa::Simd128 => "simd128",
            #[cfg(any(target_arch = "x86", target_arch = "x86_64"))]
            Isa::Avx2 => "avx2",
            #[cfg(any(target_arch = "x86", target_arch = "x86_64"))]
            Isa::Avx512 => "avx512",
        }
    }

    /// The path whose [`Isa::id`] is `id`, if this binary has one.
    pub fn from_id(id: &str) -> Option<Isa> {
        Isa::ALL.iter().copied().find(|i| i.id() == id)
    }

    /// Whether this CPU (and its OS, which must save the wide registers) can run this path.
    /// Scalar and the baseline always can.
    pub fn available(self) -> bool {
        match self {
            Isa::Scalar | Isa::Simd128 => true,
            #[cfg(any(target_arch = "x86", target_arch = "x86_64"))]
            Isa::Avx2 => is_x86_feature_detected!("avx2") && is_x86_feature_detected!("fma"),
            #[cfg(any(target_arch = "x86", target_arch = "x86_64"))]
            Isa::Avx512 => is_x86_feature_detected!("avx512f") && is_x86_feature_detected!("fma"),
        }
    }

    /// Every path this CPU can run, narrowest first.
    pub fn available_all() -> Vec<Isa> {
        Isa::ALL.iter().copied().filter(|i| i.available()).collect()
    }

    /// The widest path this CPU can run: what [`Layout::Soa`] uses.
    pub fn best() -> Isa {
        Isa::ALL
            .iter()
            .rev()
            .copied()
            .find(|i| i.available())
            .unwrap_or(Isa::Scalar)
    }

    /// Bytes one joint takes in this path's [`SoaTransform`]: 8 floats a lane (7 and a padding
    /// row), padded to its 64-byte alignment, over the lanes: 64 scalar, 32 for 4, 8 and 16.
    pub fn bytes_per_joint(self) -> usize {
        match self {
            Isa::Scalar => std::mem::size_of::<SoaTransform<1>>(),
            Isa::Simd128 => std::mem::size_of::<SoaTransform<4>>() / 4,
            #[cfg(any(target_arch = "x86", target_arch = "x86_64"))]
            Isa::Avx2 => std::mem::size_of::<SoaTransform<8>>() / 8,
            #[cfg(any(target_arch = "x86", target_arch = "x86_64"))]
            Isa::Avx512 => std::mem::size_of::<SoaTransform<16>>() / 16,
        }
    }
}

impl std::fmt::Display for Isa {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
    }
}

/// One joint's transform on `L` frames, component by component: each row is one register of
/// the path whose width is `L` ([`Isa::lanes`]).
///
/// Aligned to 64 bytes, a cache line, so that no row of a 16-lane block straddles two lines.
/// With its padding row a joint takes 32 bytes a lane at every width from 4 (as a
/// [`Transform`]): the bytes a pose takes, and the figures and golden readouts that quote
/// them, do not depend on the CPU the SoA path picks.
#[derive(Clone, Copy, Debug, PartialEq)]
#[repr(C, align(64))]
pub struct SoaTransform<const L: usize> {
    /// Translation x, y, z, each over the lanes.
    pub t: [[f32; L]; 3],
    /// Rotation x, y, z, w, each over the lanes.
    pub q: [[f32; L]; 4],
    /// Unused: the eighth row (see above).
    pad: [f32; L],
}

impl<const L: usize> SoaTransform<L> {
    /// Identity in every lane.
    pub const IDENTITY: SoaTransform<L> = SoaTransform {
        t: [[0.0; L]; 3],
        q: [[0.0; L], [0.0; L], [0.0; L], [1.0; L]],
        pad: [0.0; L],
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

/// The SoA chain at one width: implemented by the [`SoaTransform`] of each [`Isa`], so code
/// generic over the width (the crowd's threading, the bench) calls the right path.
pub trait SoaChain: Copy + Send + Sync {
    /// `world[j] = world[parent[j]] · local[j]` in every lane, on one block (one joint list);
    /// see [`fk_soa`].
    fn chain(parents: &[u32], locals: &[Self], world: &mut [Self]);
}

impl SoaChain for SoaTransform<1> {
    fn chain(parents: &[u32], locals: &[Self], world: &mut [Self]) {
        soa_chain::<1, false>(parents, locals, world);
    }
}

impl SoaChain for SoaTransform<4> {
    fn chain(parents: &[u32], locals: &[Self], world: &mut [Self]) {
        soa_chain::<4, false>(parents, locals, world);
    }
}

x86! {
    impl SoaChain for SoaTransform<8> {
        /// # Panics
        ///
        /// If the CPU lacks AVX2 or FMA (a block of this width is only made for
        /// [`Isa::Avx2`], which [`SoaBlocks::identity`] checks is available).
        fn chain(parents: &[u32], locals: &[Self], world: &mut [Self]) {
            assert!(Isa::Avx2.available(), "FK: this CPU has no AVX2+FMA");
            // SAFETY: the CPU has AVX2 and FMA, checked just above.
            unsafe { soa_chain_avx2(parents, locals, world) }
        }
    }

    impl SoaChain for SoaTransform<16> {
        /// # Panics
        ///
        /// If the CPU lacks AVX-512F (see the 8-lane impl).
        fn chain(parents: &[u32], locals: &[Self], world: &mut [Self]) {
            assert!(Isa::Avx512.available(), "FK: this CPU has no AVX-512F");
            // SAFETY: the CPU has AVX-512F, checked just above.
            unsafe { soa_chain_avx512(parents, locals, world) }
        }
    }

    /// The 8-lane chain compiled for AVX2 + FMA, whatever the binary's target.
    #[target_feature(enable = "avx2,fma")]
    fn soa_chain_avx2(parents: &[u32], locals: &[SoaTransform<8>], world: &mut [SoaTransform<8>]) {
        soa_chain::<8, true>(parents, locals, world);
    }

    /// The 16-lane chain compiled for AVX-512F (which includes FMA).
    #[target_feature(enable = "avx512f,fma")]
    fn soa_chain_avx512(
        parents: &[u32],
        locals: &[SoaTransform<16>],
        world: &mut [SoaTransform<16>],
    ) {
        soa_chain::<16, true>(parents, locals, world);
    }
}

/// `a·b + c`, fused (one rounding, one FMA instruction) when `FUSED`. Only instantiated
/// fused inside functions compiled with FMA, where `mul_add` is one instruction rather than a
/// call to the C library's `fmaf`.
#[inline(always)]
fn madd<const FUSED: bool>(a: f32, b: f32, c: f32) -> f32 {
    if FUSED { a.mul_add(b, c) } else { a * b + c }
}

/// `a·b − c`, fused when `FUSED` (see [`madd`]).
#[inline(always)]
fn msub<const FUSED: bool>(a: f32, b: f32, c: f32) -> f32 {
    if FUSED { a.mul_add(b, -c) } else { a * b - c }
}

/// The SoA chain, once for every width: plain arithmetic over `L` lanes, which the compiler
/// turns into one register operation per line in the function it is inlined into (compiled
/// with that width's target features). Same arithmetic as [`Transform::mul_transform`],
/// grouped as multiply-adds so the fused paths need 40 instructions for the 61 flops
/// ([`FLOPS_PER_JOINT_FRAME`]); the parent's translation is added last, so its rounding is the
/// same in every path.
#[inline(always)]
fn soa_chain<const L: usize, const FUSED: bool>(
    parents: &[u32],
    locals: &[SoaTransform<L>],
    world: &mut [SoaTransform<L>],
) {
    debug_check_chain(parents, locals.len(), world.len());
    let (ma, ms) = (madd::<FUSED>, msub::<FUSED>);
    for (j, (&p, l)) in parents.iter().zip(locals).enumerate() {
        if p == NO_PARENT {
            world[j] = *l;
            continue;
        }
        let pw = world[p as usize];
        // Written in place, field by field: no whole-struct copy that would store its padding.
        let out = &mut world[j];
        for k in 0..L {
            let (px, py, pz, pq) = (pw.q[0][k], pw.q[1][k], pw.q[2][k], pw.q[3][k]);
            let (lx, ly, lz, lw) = (l.q[0][k], l.q[1][k], l.q[2][k], l.q[3][k]);
            out.q[0][k] = ma(pq, lx, ma(px, lw, ms(py, lz, pz * ly)));
            out.q[1][k] = ma(pq, ly, ma(py, lw, ms(pz, lx, px * lz)));
            out.q[2][k] = ma(pq, lz, ma(pz, lw, ms(px, ly, py * lx)));
            out.q[3][k] = ms(pq, lw, ma(px, lx, ma(py, ly, pz * lz)));
            let (vx, vy, vz) = (l.t[0][k], l.t[1][k], l.t[2][k]);
            // t = 2·(q × v); rotated v = v + w·t + q × t.
            let tx = 2.0 * ms(py, vz, pz * vy);
            let ty = 2.0 * ms(pz, vx, px * vz);
            let tz = 2.0 * ms(px, vy, py * vx);
            out.t[0][k] = pw.t[0][k] + ma(pq, tx, vx + ms(py, tz, pz * ty));
            out.t[1][k] = pw.t[1][k] + ma(pq, ty, vy + ms(pz, tx, px * tz));
            out.t[2][k] = pw.t[2][k] + ma(pq, tz, vz + ms(px, ty, py * tx));
        }
    }
}

/// SoA blocks (blocks × joints [`SoaTransform`]s) in the width of one [`Isa`].
#[derive(Clone, Debug, PartialEq)]
pub enum SoaBlocks {
    /// [`Isa::Scalar`]: 1 lane.
    Scalar(Vec<SoaTransform<1>>),
    /// [`Isa::Simd128`]: 4 lanes.
    Simd128(Vec<SoaTransform<4>>),
    /// [`Isa::Avx2`]: 8 lanes.
    #[cfg(any(target_arch = "x86", target_arch = "x86_64"))]
    Avx2(Vec<SoaTransform<8>>),
    /// [`Isa::Avx512`]: 16 lanes.
    #[cfg(any(target_arch = "x86", target_arch = "x86_64"))]
    Avx512(Vec<SoaTransform<16>>),
}

/// `$body` with `$v` bound to the `Vec` of [`SoaTransform`]s that `$blocks` (a [`SoaBlocks`], or
/// a reference to one) holds, whatever its width: the body is compiled once per width.
macro_rules! each_width {
    ($blocks:expr, $v:ident => $body:expr) => {
        match $blocks {
            $crate::anim::fk::SoaBlocks::Scalar($v) => $body,
            $crate::anim::fk::SoaBlocks::Simd128($v) => $body,
            #[cfg(any(target_arch = "x86", target_arch = "x86_64"))]
            $crate::anim::fk::SoaBlocks::Avx2($v) => $body,
            #[cfg(any(target_arch = "x86", target_arch = "x86_64"))]
            $crate::anim::fk::SoaBlocks::Avx512($v) => $body,
        }
    };
}

/// `$body` with `$l`, `$w` bound to the `Vec`s of two [`SoaBlocks`] of the same width.
///
/// Panics if the widths differ.
macro_rules! both_widths {
    (($locals:expr, $world:expr), ($l:ident, $w:ident) => $body:expr) => {{
        use $crate::anim::fk::SoaBlocks as B;
        match ($locals, $world) {
            (B::Scalar($l), B::Scalar($w)) => $body,
            (B::Simd128($l), B::Simd128($w)) => $body,
            #[cfg(any(target_arch = "x86", target_arch = "x86_64"))]
            (B::Avx2($l), B::Avx2($w)) => $body,
            #[cfg(any(target_arch = "x86", target_arch = "x86_64"))]
            (B::Avx512($l), B::Avx512($w)) => $body,
            (l, w) => panic!("FK: {} locals with {} world blocks", l.isa(), w.isa()),
        }
    }};
}
pub(crate) use {both_widths, each_width};

impl SoaBlocks {
    /// `blocks` identity blocks in `isa`'s width.
    ///
    /// # Panics
    ///
    /// If this CPU cannot run `isa` ([`Isa::available`]): its blocks could not be posed.
    pub fn identity(isa: Isa, blocks: usize) -> SoaBlocks {
        assert!(isa.available(), "FK: this CPU cannot run the {isa} path");
        match isa {
            Isa::Scalar => SoaBlocks::Scalar(vec![SoaTransform::IDENTITY; blocks]),
            Isa::Simd128 => SoaBlocks::Simd128(vec![SoaTransform::IDENTITY; blocks]),
            #[cfg(any(target_arch = "x86", target_arch = "x86_64"))]
            Isa::Avx2 => SoaBlocks::Avx2(vec![SoaTransform::IDENTITY; blocks]),
            #[cfg(any(target_arch = "x86", target_arch = "x86_64"))]
            Isa::Avx512 => SoaBlocks::Avx512(vec![SoaTransform::IDENTITY; blocks]),
        }
    }

    /// The path these blocks are laid out for.
    pub fn isa(&self) -> Isa {
        match self {
            SoaBlocks::Scalar(_) => Isa::Scalar,
            SoaBlocks::Simd128(_) => Isa::Simd128,
            #[cfg(any(target_arch = "x86", target_arch = "x86_64"))]
            SoaBlocks::Avx2(_) => Isa::Avx2,
            #[cfg(any(target_arch = "x86", target_arch = "x86_64"))]
            SoaBlocks::Avx512(_) => Isa::Avx512,
        }
    }

    /// Number of [`SoaTransform`]s (blocks × joints).
    pub fn len(&self) -> usize {
        each_width!(self, v => v.len())
    }

    /// True when there are none.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// Lane `k` of element `i` as a [`Transform`].
    pub fn lane(&self, i: usize, k: usize) -> Transform {
        each_width!(self, v => v[i].lane(k))
    }

    /// Sets lane `k` of element `i`.
    pub fn set_lane(&mut self, i: usize, k: usize, x: Transform) {
        each_width!(self, v => v[i].set_lane(k, x))
    }
}

/// SoA chain: `world[j] = world[parent[j]] · local[j]` in every lane of every block, `locals`
/// and `world` being blocks × joints, in the width of their [`Isa`]. Parents must come first.
///
/// # Panics
///
/// If `locals` and `world` differ in width; in debug builds, if they are not whole blocks of
/// `parents.len()` joints, or a joint's parent does not come before it ([`debug_check_chain`]).
pub fn fk_soa(parents: &[u32], locals: &SoaBlocks, world: &mut SoaBlocks) {
    both_widths!((locals, world), (l, w) => each_block(parents, l, w, SoaChain::chain));
}

/// Runs `chain` on each block of `parents.len()` joints of `locals` into the matching slice of
/// `world`.
#[inline]
fn each_block<T>(
    parents: &[u32],
    locals: &[T],
    world: &mut [T],
    chain: impl Fn(&[u32], &[T], &mut [T]),
) {
    let j = parents.len();
    debug_assert!(
        j > 0 && locals.len().is_multiple_of(j) && locals.len() == world.len(),
        "FK: {} locals, {} world entries for {j} joints",
        locals.len(),
        world.len()
    );
    for (l, w) in locals.chunks_exact(j).zip(world.chunks_exact_mut(j)) {
        chain(parents, l, w);
    }
}

/// The three layouts, in the order every table and chart shows them.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Layout {
    /// A 4×4 matrix per joint ([`fk_mat4`]).
    Mat4,
    /// A translation + rotation per joint ([`fk_vec_quat`]).
    VecQuat,
    /// Vec3 + Quat over several poses at once, one per SIMD lane, at the CPU's widest
    /// [`Isa::best`] ([`fk_soa`]).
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
    /// aligns `Quat` to 16 bytes, so the 7 floats are padded to 8); for SoA that of the path
    /// [`Isa::best`] picks on this CPU ([`Isa::bytes_per_joint`]: 32 at every SIMD width).
    pub fn bytes_per_joint(self) -> usize {
        match self {
            Layout::Mat4 => std::mem::size_of::<Mat4>(),
            Layout::VecQuat => std::mem::size_of::<Transform>(),
            Layout::Soa => Isa::best().bytes_per_joint(),
        }
    }
}

/// Floating-point operations of one joint-frame in [`fk_soa`] (and in the Vec3 + Quat chain):
/// quaternion product 16 mul + 12 add; rotating a vector as v + w·t + q×t with t = 2·q×v:
/// 18 mul + 12 add; adding the parent translation: 3 add. Used for the arithmetic-limit figure.
pub const FLOPS_PER_JOINT_FRAME: usize = 61;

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
    /// blocks × joints SoA locals in the width of the workload's [`Isa`]; the last block repeats
    /// the last frame in unused lanes.
    pub soa_locals: SoaBlocks,
    end_sites: Vec<(usize, Vec3)>,
}

impl Workload {
    /// `frames` frames of `clip` starting at `first` (wrapping), in all three layouts, SoA in
    /// the widest path this CPU runs ([`Isa::best`]).
    pub fn new(skeleton: &Skeleton, clip: &Clip, first: usize, frames: usize) -> Workload {
        Workload::with_isa(skeleton, clip, first, frames, Isa::best())
    }

    /// As [`Workload::new`], with SoA laid out for `isa` (to test or time a narrower path).
    ///
    /// # Panics
    ///
    /// If this CPU cannot run `isa` ([`Isa::available`]).
    pub fn with_isa(
        skeleton: &Skeleton,
        clip: &Clip,
        first: usize,
        frames: usize,
        isa: Isa,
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
        let lanes = isa.lanes();
        let blocks = frames.div_ceil(lanes);
        let mut soa_locals = SoaBlocks::identity(isa, blocks * joints);
        for b in 0..blocks {
            for k in 0..lanes {
                let f = (b * lanes + k).min(frames.saturating_sub(1));
                for j in 0..joints {
                    soa_locals.set_lane(b * joints + j, k, vec_quat_locals[f * joints + j]);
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

    /// The path the SoA locals are laid out for.
    pub fn isa(&self) -> Isa {
        self.soa_locals.isa()
    }

    /// Runs the Mat4 chain on every frame into `world` (frames × joints).
    pub fn run_mat4(&self, world: &mut [Mat4]) {
        each_block(&self.parents, &self.mat4_locals, world, fk_mat4);
    }

    /// Runs the Vec3 + Quat chain on every frame into `world` (frames × joints).
    pub fn run_vec_quat(&self, world: &mut [Transform]) {
        each_block(&self.parents, &self.vec_quat_locals, world, fk_vec_quat);
    }

    /// Runs the SoA chain on every block into `world` (blocks × joints, of the same width).
    pub fn run_soa(&self, world: &mut SoaBlocks) {
        fk_soa(&self.parents, &self.soa_locals, world);
    }

    /// Output buffers sized for the three runs.
    pub fn buffers(&self) -> (Vec<Mat4>, Vec<Transform>, SoaBlocks) {
        (
            vec![Mat4::IDENTITY; self.mat4_locals.len()],
            vec![Transform::IDENTITY; self.vec_quat_locals.len()],
            SoaBlocks::identity(self.isa(), self.soa_locals.len()),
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
        let lanes = self.isa().lanes();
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
                s.lane((f / lanes) * j + i, f % lanes).transform_point(p)
            }));
        }
        out
    }
}

#[cfg(all(test, debug_assertions))]
mod tests {
    use super::*;

    #[test]
    fn a_joint_takes_32_bytes_at_every_simd_width_whatever_the_cpu_runs() {
        // Sizes, not runs: the AVX-512 layout is checked on a CPU without AVX-512 too.
        for isa in Isa::ALL.iter().filter(|i| **i != Isa::Scalar) {
            assert_eq!(isa.bytes_per_joint(), 32, "{isa}");
        }
        assert_eq!(Isa::Scalar.bytes_per_joint(), 64);
    }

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
