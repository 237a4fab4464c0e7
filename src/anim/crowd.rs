//! A crowd: N characters playing one clip, each at its own phase, posed every frame with one FK
//! layout, optionally spread over threads (rayon). The FK-speed demo shows it; the criterion
//! bench `benches/crowd.rs` holds its speed goal.
//!
//! A frame has two timed steps. *Gather* copies each character's local pose for its clip frame
//! into the layout's buffer (for SoA it transposes characters into the lanes, as many as the
//! CPU's widest SIMD path has: [`Isa::best`]); it stands for an engine's animation sampling.
//! *FK* is the chain alone, the same kernels ([`fk_mat4`], [`fk_vec_quat`], the SoA chain of
//! [`fk_soa`](super::fk::fk_soa) at the same width) the FK bench times. Characters play whole
//! clip frames (no interpolation) so the gather step stays a copy and the FK figure is not
//! hidden under it.

use super::fk::{
    Isa, Layout, NO_PARENT, SoaBlocks, SoaChain, SoaTransform, Transform, Workload, both_widths,
    each_width, fk_mat4, fk_vec_quat,
};
use crate::mocap::{Clip, Skeleton};
use glam::{Mat4, Vec3};
use rayon::prelude::*;
use std::time::Instant;

/// Characters per rayon task: a multiple of every SoA width ([`Isa::lanes`]: 1, 4, 8, 16) so
/// SoA blocks are never split, and large enough that scheduling costs little next to the work
/// (~2,000 joints per task).
const CHARACTERS_PER_TASK: usize = 64;

/// The crowd's local and world poses in the layout it was last posed with.
enum Poses {
    Mat4 {
        locals: Vec<Mat4>,
        world: Vec<Mat4>,
    },
    VecQuat {
        locals: Vec<Transform>,
        world: Vec<Transform>,
    },
    Soa {
        locals: SoaBlocks,
        world: SoaBlocks,
    },
}

impl Poses {
    fn new(layout: Layout, characters: usize, joints: usize) -> Poses {
        match layout {
            Layout::Mat4 => Poses::Mat4 {
                locals: vec![Mat4::IDENTITY; characters * joints],
                world: vec![Mat4::IDENTITY; characters * joints],
            },
            Layout::VecQuat => Poses::VecQuat {
                locals: vec![Transform::IDENTITY; characters * joints],
                world: vec![Transform::IDENTITY; characters * joints],
            },
            Layout::Soa => {
                let isa = Isa::best();
                let blocks = characters.div_ceil(isa.lanes());
                Poses::Soa {
                    locals: SoaBlocks::identity(isa, blocks * joints),
                    world: SoaBlocks::identity(isa, blocks * joints),
                }
            }
        }
    }

    /// Elements of a pose buffer that hold [`CHARACTERS_PER_TASK`] characters of `j` joints.
    fn task_len(&self, j: usize) -> usize {
        match self {
            Poses::Mat4 { .. } | Poses::VecQuat { .. } => j * CHARACTERS_PER_TASK,
            // One SoA element holds one joint of as many characters as the path has lanes.
            Poses::Soa { locals, .. } => j * CHARACTERS_PER_TASK / locals.isa().lanes(),
        }
    }

    fn layout(&self) -> Layout {
        match self {
            Poses::Mat4 { .. } => Layout::Mat4,
            Poses::VecQuat { .. } => Layout::VecQuat,
            Poses::Soa { .. } => Layout::Soa,
        }
    }
}

/// Seconds spent in the two steps of one crowd frame.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct CrowdTiming {
    /// Copying (SoA: transposing) the local poses into the layout's buffer.
    pub gather_secs: f64,
    /// The FK chain over every character.
    pub fk_secs: f64,
}

/// N characters on one clip; see the module docs.
pub struct Crowd {
    /// Every frame of the clip in every layout: the source of the gather step.
    clip: Workload,
    /// Clip frame offset of each character.
    phases: Vec<usize>,
    poses: Poses,
}

impl Crowd {
    /// `characters` characters on `clip`, character `c` offset by the golden-ratio fraction
    /// `frac(c · 0.618…)` of the clip, so neighbours never move in step. Starts in [`Layout::Mat4`].
    pub fn new(skeleton: &Skeleton, clip: &Clip, characters: usize) -> Crowd {
        let clip = Workload::new(skeleton, clip, 0, clip.frame_count());
        let mut crowd = Crowd {
            poses: Poses::new(Layout::Mat4, 0, clip.joints()),
            clip,
            phases: Vec::new(),
        };
        crowd.set_characters(characters);
        crowd
    }

    /// Changes the number of characters (keeps the layout; poses are stale until the next
    /// [`Crowd::pose`]).
    pub fn set_characters(&mut self, characters: usize) {
        let frames = self.clip.frames;
        self.phases = (0..characters)
            .map(|c| ((c as f64 * 0.618_033_988_749_895).fract() * frames as f64) as usize % frames)
            .collect();
        self.poses = Poses::new(self.poses.layout(), characters, self.joints());
    }

    /// Number of characters.
    pub fn characters(&self) -> usize {
        self.phases.len()
    }

    /// Joints per character.
    pub fn joints(&self) -> usize {
        self.clip.joints()
    }

    /// Frames in the clip.
    pub fn clip_frames(&self) -> usize {
        self.clip.frames
    }

    /// The layout of the last [`Crowd::pose`].
    pub fn layout(&self) -> Layout {
        self.poses.layout()
    }

    /// Clip frame that character `c` shows at crowd frame `frame`.
    pub fn clip_frame(&self, c: usize, frame: usize) -> usize {
        (frame + self.phases[c]) % self.clip.frames
    }

    /// Poses every character at crowd frame `frame` in `layout` (on `pool`'s threads if given,
    /// else on the calling thread) and returns how long each step took.
    pub fn pose(
        &mut self,
        frame: usize,
        layout: Layout,
        pool: Option<&rayon::ThreadPool>,
    ) -> CrowdTiming {
        let start = Instant::now();
        self.gather(frame, layout, pool);
        let gathered = Instant::now();
        self.fk(pool);
        CrowdTiming {
            gather_secs: (gathered - start).as_secs_f64(),
            fk_secs: gathered.elapsed().as_secs_f64(),
        }
    }

    /// The gather step of [`Crowd::pose`] alone (switches the buffers to `layout` if needed).
    pub fn gather(&mut self, frame: usize, layout: Layout, pool: Option<&rayon::ThreadPool>) {
        if self.poses.layout() != layout {
            self.poses = Poses::new(layout, self.characters(), self.joints());
        }
        let j = self.joints();
        let frames: Vec<usize> = (0..self.characters())
            .map(|c| self.clip_frame(c, frame))
            .collect();
        let clip = &self.clip;
        let task = self.poses.task_len(j);
        match &mut self.poses {
            Poses::Mat4 { locals, .. } => for_tasks(pool, locals, task, |first, chunk| {
                copy_frames(chunk, &clip.mat4_locals, &frames[first..], j)
            }),
            Poses::VecQuat { locals, .. } => for_tasks(pool, locals, task, |first, chunk| {
                copy_frames(chunk, &clip.vec_quat_locals, &frames[first..], j)
            }),
            Poses::Soa { locals, .. } => each_width!(locals, locals => {
                for_tasks(pool, locals, task, |first, chunk| {
                    gather_soa(chunk, &clip.vec_quat_locals, &frames, first, j)
                })
            }),
        }
    }

    /// The FK step of [`Crowd::pose`] alone, on the locals of the last gather.
    pub fn fk(&mut self, pool: Option<&rayon::ThreadPool>) {
        let parents = &self.clip.parents;
        let task = self.poses.task_len(parents.len());
        match &mut self.poses {
            Poses::Mat4 { locals, world } => {
                run_chain(pool, parents, (locals, world), task, fk_mat4)
            }
            Poses::VecQuat { locals, world } => {
                run_chain(pool, parents, (locals, world), task, fk_vec_quat)
            }
            Poses::Soa { locals, world } => both_widths!((&*locals, world), (l, w) => {
                run_chain(pool, parents, (l, w), task, SoaChain::chain)
            }),
        }
    }

    /// World position of every joint of every character after the last [`Crowd::pose`], into
    /// `out` (cleared first): character `c`'s joint `j` at `c * joints + j`. One pass per
    /// layout, so drawing 10,000 characters costs about a millisecond.
    pub fn positions(&self, out: &mut Vec<Vec3>) {
        out.clear();
        match &self.poses {
            Poses::Mat4 { world, .. } => out.extend(world.iter().map(|m| m.w_axis.truncate())),
            Poses::VecQuat { world, .. } => {
                out.extend(world.iter().map(|t| Vec3::from(t.translation)))
            }
            Poses::Soa { world, .. } => {
                let n = self.characters();
                out.reserve(n * self.joints());
                each_width!(world, world => soa_positions(world, n, self.joints(), out));
            }
        }
    }

    /// The bones of every character as index pairs (parent, child) into the points of
    /// [`Crowd::positions`]: what the crowd's line batch draws.
    pub fn bone_pairs(&self) -> Vec<u32> {
        let j = self.joints();
        (0..self.characters())
            .flat_map(|c| {
                let base = (c * j) as u32;
                self.clip
                    .parents
                    .iter()
                    .enumerate()
                    .filter(|&(_, &p)| p != NO_PARENT)
                    .flat_map(move |(i, &p)| [base + p, base + i as u32])
            })
            .collect()
    }
}

/// Copies clip frame `frames[i]`'s `j` locals to character `i` of `dst`.
fn copy_frames<T: Copy>(dst: &mut [T], clip: &[T], frames: &[usize], j: usize) {
    for (d, &f) in dst.chunks_exact_mut(j).zip(frames) {
        d.copy_from_slice(&clip[f * j..][..j]);
    }
}

/// Transposes characters `first..` (clip frames `frames[first..]`, `j` joints each) into the
/// lanes of `blocks`; lanes past the last character repeat it, like the bench workload.
fn gather_soa<const L: usize>(
    blocks: &mut [SoaTransform<L>],
    clip: &[Transform],
    frames: &[usize],
    first: usize,
    j: usize,
) {
    for (b, block) in blocks.chunks_exact_mut(j).enumerate() {
        for k in 0..L {
            let c = (first + b * L + k).min(frames.len() - 1);
            let src = &clip[frames[c] * j..][..j];
            for (dst, &x) in block.iter_mut().zip(src) {
                dst.set_lane(k, x);
            }
        }
    }
}

/// Appends the translation of every joint of the first `n` characters in `world` (blocks of
/// `j` joints) to `out`, character by character; lanes past the last character are padding.
fn soa_positions<const L: usize>(
    world: &[SoaTransform<L>],
    n: usize,
    j: usize,
    out: &mut Vec<Vec3>,
) {
    for (b, block) in world.chunks_exact(j).enumerate() {
        for k in 0..L.min(n - b * L) {
            out.extend(
                block
                    .iter()
                    .map(|w| Vec3::new(w.t[0][k], w.t[1][k], w.t[2][k])),
            );
        }
    }
}

/// Calls `body(first_character, chunk)` on `data` split into chunks of `task_len` elements
/// ([`CHARACTERS_PER_TASK`] characters each), in parallel on `pool` if given.
fn for_tasks<T: Send>(
    pool: Option<&rayon::ThreadPool>,
    data: &mut [T],
    task_len: usize,
    body: impl Fn(usize, &mut [T]) + Sync,
) {
    let body = |(i, chunk): (usize, &mut [T])| body(i * CHARACTERS_PER_TASK, chunk);
    match pool {
        Some(pool) => pool.install(|| data.par_chunks_mut(task_len).enumerate().for_each(body)),
        None => data.chunks_mut(task_len).enumerate().for_each(body),
    }
}

/// Runs `kernel` on each character's (or SoA block's) joints, in chunks of `chunk` elements
/// as [`for_tasks`].
fn run_chain<T: Send + Sync>(
    pool: Option<&rayon::ThreadPool>,
    parents: &[u32],
    (locals, world): (&[T], &mut [T]),
    chunk: usize,
    kernel: fn(&[u32], &[T], &mut [T]),
) {
    let j = parents.len();
    let task = |(l, w): (&[T], &mut [T])| {
        for (l, w) in l.chunks_exact(j).zip(w.chunks_exact_mut(j)) {
            kernel(parents, l, w);
        }
    };
    match pool {
        Some(pool) => pool.install(|| {
            locals
                .par_chunks(chunk)
                .zip(world.par_chunks_mut(chunk))
                .for_each(task)
        }),
        None => locals
            .chunks(chunk)
            .zip(world.chunks_mut(chunk))
            .for_each(task),
    }
}
