//! The compression and smoothing bottom panels on stage: one plot at a time across the
//! panel's width (a row of small plots cannot be read from the back of a hall), P stepping
//! through every plot the panel shows off stage and back to the first.

use kaiten::headless::Headless;
use kaiten::shell::Look;
use kaiten::text::Lang;

const SIZE: [u32; 2] = [1920, 1080];

/// The plots `headless` lays out for `demo` (ids and plotting-area widths) and the 3D view's
/// width, in pixels.
fn plots(headless: &mut Headless, demo: &str) -> (Vec<(String, f32)>, f32) {
    // egui sizes panels and fonts in its first passes; the fourth is settled.
    for _ in 0..4 {
        headless.lay_out(SIZE);
    }
    let layout = headless.layout(demo);
    let plots = layout
        .plots
        .iter()
        .map(|p| (p.id.clone(), p.frame[2]))
        .collect();
    (plots, layout.view.rect[2])
}

#[test]
fn on_stage_the_bottom_panel_shows_one_wide_plot_and_p_steps_through_all() {
    let mut headless = Headless::new(SIZE).expect("a GPU adapter (llvmpipe is enough)");
    headless.set_deterministic(true);
    headless.viewer().set_record_layout(true);
    for demo in ["smoothing", "compression"] {
        headless.viewer().select(demo).expect("a registered demo");
        for lang in [Lang::Ja, Lang::En] {
            let look = |stage| Look {
                lang,
                stage,
                ui_scale: 1.0,
            };
            headless.viewer().set_look(look(false));
            let (all, _) = plots(&mut headless, demo);
            let mut all: Vec<String> = all.into_iter().map(|(id, _)| id).collect();
            assert!(all.len() >= 3, "{demo} off stage shows only {all:?}");
            headless.viewer().set_look(look(true));
            let mut stepped = Vec::new();
            for _ in 0..=all.len() {
                let (shown, view_width) = plots(&mut headless, demo);
                let [(id, width)] = shown.as_slice() else {
                    panic!("{demo} on stage shows {shown:?}, not one plot");
                };
                // The panel is as wide as the 3D view above it; the y axis's labels and title
                // take the rest.
                assert!(
                    *width >= 0.8 * view_width,
                    "{demo}'s {id} is {width} px wide under a {view_width} px view"
                );
                stepped.push(id.clone());
                headless.press(egui::Key::P);
            }
            assert_eq!(
                stepped.first(),
                stepped.last(),
                "{demo}: P comes back round"
            );
            stepped.pop();
            stepped.sort();
            all.sort();
            assert_eq!(
                stepped, all,
                "{demo} in {lang:?}: P steps through every plot"
            );
        }
    }
}
