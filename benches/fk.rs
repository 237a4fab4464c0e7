//! FK layouts (µs per 20 frames) and reader throughput, criterion.
//!
//! Workloads: the built-in 31-joint skeleton's dance and, where the data dir exists, the CMU
//! jumps file; both as 20-frame FK passes in each layout (the talk's table), SoA once per width
//! (`soa_scalar`, `soa_sse2` (128-bit), `soa_avx2` (256-bit), `soa_avx512` (512-bit); a width
//! this CPU lacks is skipped with a note on stderr), plus BVH, ASF/AMC and OBJ parse throughput in
//! bytes per second. Run: `cargo bench --bench fk`.

use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use kaiten::anim::fk::{Isa, Workload};
use kaiten::mocap::{Motion, asf_amc, bvh, procedural};
use std::hint::black_box;
use std::path::{Path, PathBuf};
use std::time::Duration;

fn mocap_dir() -> Option<PathBuf> {
    let root = std::env::var_os("KAITEN_DATA_DIR")
        .map(PathBuf::from)
        .unwrap_or_else(|| PathBuf::from(concat!(env!("CARGO_MANIFEST_DIR"), "/../shared/data")));
    let dir = root.join("mocap");
    dir.is_dir().then_some(dir)
}

fn fk_layouts(c: &mut Criterion) {
    let mut motions: Vec<(&str, Motion)> = vec![("builtin", procedural::dance())];
    if let Some(dir) = mocap_dir() {
        let m = bvh::load(&dir.join("cmu_01_01_jumps.bvh")).unwrap_or_else(|e| panic!("{e}"));
        motions.push(("cmu_01_01", m));
    }
    for (name, m) in &motions {
        let work = Workload::new(&m.skeleton, &m.clip, 0, 20);
        let (mut mat, mut vq, _) = work.buffers();
        let mut g = c.benchmark_group(format!("fk_20_frames/{name}"));
        g.throughput(Throughput::Elements((work.joints() * work.frames) as u64));
        g.bench_function("mat4", |b| b.iter(|| work.run_mat4(black_box(&mut mat))));
        g.bench_function("vec3_quat", |b| {
            b.iter(|| work.run_vec_quat(black_box(&mut vq)))
        });
        for &isa in Isa::ALL {
            if !isa.available() {
                eprintln!(
                    "skipping fk_20_frames/{name}/soa_{}: this CPU has no {isa}",
                    isa.id()
                );
                continue;
            }
            let work = Workload::with_isa(&m.skeleton, &m.clip, 0, 20, isa);
            let (_, _, mut soa) = work.buffers();
            g.bench_function(format!("soa_{}", isa.id()), |b| {
                b.iter(|| work.run_soa(black_box(&mut soa)))
            });
        }
        g.finish();
    }
}

fn parse_throughput(c: &mut Criterion) {
    let Some(dir) = mocap_dir() else {
        eprintln!("skipping parse benchmarks: no mocap data dir");
        return;
    };
    let mut g = c.benchmark_group("parse");
    let jumps = std::fs::read(dir.join("cmu_01_01_jumps.bvh")).unwrap_or_else(|e| panic!("{e}"));
    g.throughput(Throughput::Bytes(jumps.len() as u64));
    g.bench_function("bvh_cmu_01_01_jumps", |b| {
        b.iter(|| bvh::parse(black_box(&jumps), Path::new("jumps.bvh")))
    });
    let asf_bytes = std::fs::read(dir.join("cmu_01.asf")).unwrap_or_else(|e| panic!("{e}"));
    let amc = std::fs::read(dir.join("cmu_01_01.amc")).unwrap_or_else(|e| panic!("{e}"));
    let asf =
        asf_amc::parse_asf(&asf_bytes, Path::new("cmu_01.asf")).unwrap_or_else(|e| panic!("{e}"));
    g.throughput(Throughput::Bytes(amc.len() as u64));
    g.bench_function("amc_cmu_01_01", |b| {
        b.iter(|| asf_amc::parse_amc(&asf, black_box(&amc), Path::new("cmu_01_01.amc")))
    });
    let bunny = dir.join("../bunny/stanford-bunny.obj");
    let obj = std::fs::read(&bunny).unwrap_or_else(|e| panic!("{}: {e}", bunny.display()));
    g.throughput(Throughput::Bytes(obj.len() as u64));
    g.bench_function("obj_stanford_bunny", |b| {
        b.iter(|| kaiten::mesh::parse_obj_bytes(black_box(&obj), "stanford-bunny.obj"))
    });
    g.finish();
}

criterion_group! {
    name = benches;
    config = Criterion::default()
        .warm_up_time(Duration::from_millis(500))
        .measurement_time(Duration::from_secs(2))
        .sample_size(30);
    targets = fk_layouts, parse_throughput
}
criterion_main!(benches);
