//! The codec (criterion): a whole 31-joint pose decoded at a time t between frames, beside
//! sampling the raw clip at the same times (the goal: within 2×), and a whole clip
//! encoded (the goal: at least 10 MB/s of ACL-counted raw size, 10 f32 per joint per frame).
//!
//! The clip is CMU 05_06 (885 frames, 31 joints) from `KAITEN_DATA_DIR`; without the data, the
//! built-in dance (480 frames, 31 joints).
//!
//! The pose decodes are timed in the thread's CPU time, not the wall clock: on a machine that
//! other builds share, the time slices given to them would count against whichever of the raw
//! sample and the decodes (measured one after another) ran while the load was higher.

use criterion::measurement::{Measurement, ValueFormatter};
use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use kaiten::anim::measure::CM_PER_CMU_UNIT;
use kaiten::codec::{CodecSpace, Decoder, Settings, acl_raw_bytes, encode};
use kaiten::mocap::{Motion, Pose, Wrap, bvh, procedural};
use std::hint::black_box;
use std::path::PathBuf;
use std::time::Duration;

fn motion() -> Motion {
    let root = std::env::var_os("KAITEN_DATA_DIR")
        .map(PathBuf::from)
        .unwrap_or_else(|| PathBuf::from(concat!(env!("CARGO_MANIFEST_DIR"), "/../shared/data")));
    let path = root.join("mocap/cmu_05_06_dance.bvh");
    bvh::load(&path).unwrap_or_else(|e| {
        eprintln!("{e}: using the built-in dance");
        procedural::dance()
    })
}

/// The time the calling thread has run (CLOCK_THREAD_CPUTIME_ID), in nanoseconds.
struct ThreadCpuTime;

fn thread_cpu_ns() -> u64 {
    let mut t = libc::timespec {
        tv_sec: 0,
        tv_nsec: 0,
    };
    // SAFETY: `t` is a valid timespec to write; the clock exists on every Linux.
    let rc = unsafe { libc::clock_gettime(libc::CLOCK_THREAD_CPUTIME_ID, &mut t) };
    assert_eq!(rc, 0, "CLOCK_THREAD_CPUTIME_ID");
    t.tv_sec as u64 * 1_000_000_000 + t.tv_nsec as u64
}

impl Measurement for ThreadCpuTime {
    type Intermediate = u64;
    type Value = u64;
    fn start(&self) -> u64 {
        thread_cpu_ns()
    }
    fn end(&self, start: u64) -> u64 {
        thread_cpu_ns() - start
    }
    fn add(&self, a: &u64, b: &u64) -> u64 {
        a + b
    }
    fn zero(&self) -> u64 {
        0
    }
    fn to_f64(&self, ns: &u64) -> f64 {
        *ns as f64
    }
    fn formatter(&self) -> &dyn ValueFormatter {
        &CpuTimeFormatter
    }
}

/// Nanoseconds shown in ns, µs or ms, as criterion shows wall time.
struct CpuTimeFormatter;

impl ValueFormatter for CpuTimeFormatter {
    fn scale_values(&self, typical_ns: f64, values: &mut [f64]) -> &'static str {
        let (factor, unit) = match typical_ns {
            t if t < 1e3 => (1.0, "ns"),
            t if t < 1e6 => (1e-3, "µs"),
            _ => (1e-6, "ms"),
        };
        values.iter_mut().for_each(|v| *v *= factor);
        unit
    }
    fn scale_throughputs(
        &self,
        _: f64,
        throughput: &Throughput,
        values: &mut [f64],
    ) -> &'static str {
        let (count, unit) = match *throughput {
            Throughput::Bits(n) => (n, "bit/s"),
            Throughput::Bytes(n) | Throughput::BytesDecimal(n) => (n, "B/s"),
            Throughput::Elements(n) | Throughput::ElementsAndBytes { elements: n, .. } => {
                (n, "elem/s")
            }
        };
        values.iter_mut().for_each(|v| *v = count as f64 * 1e9 / *v);
        unit
    }
    fn scale_for_machines(&self, _: &mut [f64]) -> &'static str {
        "ns"
    }
}

/// 1024 times over the clip, none on a frame (golden-ratio steps).
fn times(duration: f32) -> Vec<f32> {
    (0..1024)
        .map(|k| ((k as f64 * 0.618_033_988_75).fract() as f32) * duration)
        .collect()
}

fn pose_decode(c: &mut Criterion<ThreadCpuTime>) {
    let m = motion();
    let ts = times(m.clip.duration_secs());
    let mut g = c.benchmark_group("pose_31_joints");
    g.measurement_time(Duration::from_secs(3));
    g.warm_up_time(Duration::from_millis(500));
    let mut k = 0usize;
    g.bench_function("raw_clip_sample", |b| {
        b.iter(|| {
            k = (k + 1) & 1023;
            black_box(m.clip.sample(black_box(ts[k]), Wrap::Clamp))
        })
    });
    for space in [CodecSpace::Expmap, CodecSpace::Quat, CodecSpace::Euler] {
        let enc =
            encode(&m.skeleton, &m.clip, &Settings::new(space, CM_PER_CMU_UNIT)).expect("encodes");
        let dec = Decoder::new(&enc.bytes, &m.skeleton).expect("decodes");
        g.bench_function(format!("codec_{}_sample", space.name()), |b| {
            b.iter(|| {
                k = (k + 1) & 1023;
                black_box(dec.sample(black_box(ts[k]), Wrap::Clamp))
            })
        });
        let n = m.skeleton.joint_count();
        let mut out = Pose {
            translations: vec![glam::Vec3::ZERO; n],
            rotations: vec![glam::Quat::IDENTITY; n],
        };
        g.bench_function(format!("codec_{}_sample_into", space.name()), |b| {
            b.iter(|| {
                k = (k + 1) & 1023;
                dec.sample_into(black_box(ts[k]), Wrap::Clamp, &mut out);
                black_box(&out);
            })
        });
    }
    g.finish();
}

fn clip_encode(c: &mut Criterion) {
    let m = motion();
    let mut g = c.benchmark_group("encode_clip");
    g.sample_size(10);
    g.measurement_time(Duration::from_secs(8));
    g.throughput(Throughput::Bytes(
        acl_raw_bytes(m.clip.frame_count(), m.clip.joint_count()) as u64,
    ));
    for space in CodecSpace::ALL {
        let s = Settings::new(space, CM_PER_CMU_UNIT);
        g.bench_function(space.name(), |b| {
            b.iter(|| encode(black_box(&m.skeleton), black_box(&m.clip), &s).expect("encodes"))
        });
    }
    g.finish();
}

criterion_group! {
    name = poses;
    config = Criterion::default().with_measurement(ThreadCpuTime);
    targets = pose_decode
}
criterion_group!(encodes, clip_encode);
criterion_main!(poses, encodes);
