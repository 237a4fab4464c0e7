//! One frame of every screen of the talk, and of the crowd of 10,000, through the window's own
//! frame function, headless, with the GPU wait (what `kaiten shot --demo ID --frames N --timing`
//! reports as "with the GPU wait"), at two sizes: the frame-rate goals (≥ 30 fps at
//! 1280x720, ≥ 20 fps at 1920x1080, the crowd ≥ 15 fps at 1280x720, on a software rasteriser)
//! as criterion figures. With no GPU this is llvmpipe or lavapipe (`WGPU_BACKEND=gl|vulkan`
//! picks one). Run: `cargo bench --bench frame`.

use criterion::{Criterion, criterion_group, criterion_main};
use kaiten::demos::REGISTRY;
use kaiten::headless::{Headless, STEP_SECS};
use std::time::Duration;

/// Frames drawn before timing: the first ones build pipelines, glyphs and the demo itself.
const WARM_UP_FRAMES: usize = 10;

fn frames(c: &mut Criterion) {
    for size in [[1280, 720], [1920, 1080]] {
        let mut headless =
            Headless::new(size).unwrap_or_else(|e| panic!("no GPU, not even a software one: {e}"));
        let mut g = c.benchmark_group(format!("frame_{}x{}", size[0], size[1]));
        // Every screen as it opens, then the FK-speed demo's crowd of 10,000 (keys C and ]:
        // from its 1,000 to 10,000 characters; goal ≥ 15 fps at 1280x720).
        let cases = REGISTRY
            .iter()
            .map(|e| (e.id.to_string(), e.id, vec![]))
            .chain([(
                "fk-speed-crowd-10000".to_string(),
                "fk-speed",
                vec![egui::Key::C, egui::Key::CloseBracket],
            )]);
        for (name, id, keys) in cases {
            headless
                .viewer()
                .select(id)
                .unwrap_or_else(|e| panic!("{e}"));
            for key in keys {
                headless.press(key);
                headless.frame(STEP_SECS);
            }
            for _ in 0..WARM_UP_FRAMES {
                headless.frame(STEP_SECS);
            }
            headless.wait();
            g.bench_function(name, |b| {
                b.iter(|| {
                    headless.frame(STEP_SECS);
                    headless.wait();
                })
            });
        }
        g.finish();
    }
}

criterion_group! {
    name = benches;
    config = Criterion::default()
        .warm_up_time(Duration::from_millis(300))
        .measurement_time(Duration::from_secs(2))
        .sample_size(10);
    targets = frames
}
criterion_main!(benches);
