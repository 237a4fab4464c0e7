//! Crowd FK: 10,000 characters of the built-in 31-joint skeleton, each at its own phase of the
//! dance, per layout, on one core (the FK-speed demo's crowd mode; goal: FK ≤ 8 ms per frame in
//! release), plus the gather step, the FK on all cores (rayon's default pool) for scale, and
//! the CPU side of drawing it: reading every joint's position out for the line batch.
//! Run: `cargo bench --bench crowd`.

use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use kaiten::anim::crowd::Crowd;
use kaiten::anim::fk::Layout;
use kaiten::mocap::procedural;
use std::time::Duration;

const CHARACTERS: usize = 10_000;

fn crowd(c: &mut Criterion) {
    let dance = procedural::dance();
    let mut crowd = Crowd::new(&dance.skeleton, &dance.clip, CHARACTERS);
    let pool = rayon::ThreadPoolBuilder::new()
        .build()
        .unwrap_or_else(|e| panic!("rayon pool: {e}"));
    let mut g = c.benchmark_group(format!("crowd_{CHARACTERS}"));
    g.throughput(Throughput::Elements((CHARACTERS * crowd.joints()) as u64));
    for layout in Layout::ALL {
        let name = layout.name();
        crowd.gather(0, layout, None);
        g.bench_function(format!("fk_1_thread/{name}"), |b| b.iter(|| crowd.fk(None)));
        let threads = pool.current_num_threads();
        g.bench_function(format!("fk_{threads}_threads/{name}"), |b| {
            b.iter(|| crowd.fk(Some(&pool)))
        });
        let mut points = Vec::new();
        g.bench_function(format!("positions_1_thread/{name}"), |b| {
            b.iter(|| crowd.positions(&mut points))
        });
        let mut frame = 0;
        g.bench_function(format!("gather_1_thread/{name}"), |b| {
            b.iter(|| {
                frame += 1;
                crowd.gather(frame, layout, None)
            })
        });
    }
    g.finish();
}

criterion_group! {
    name = benches;
    config = Criterion::default()
        .warm_up_time(Duration::from_millis(500))
        .measurement_time(Duration::from_secs(2))
        .sample_size(20);
    targets = crowd
}
criterion_main!(benches);
