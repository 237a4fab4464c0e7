//! The bottom panels: on stage compression's and smoothing's show one plot at a time across
//! the panel's width (a row of small plots cannot be read from the back of a hall), P stepping
//! through every plot the panel shows off stage and back to the first; compression's
//! rate–distortion plot is at least 28 % of the window's height there; and at every size no text in a
//! bottom panel is cut by its edge.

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

/// Compression's headline errors are read against its rate–distortion plot: on stage it is
/// large, the bottom panel taking what the 3D view can give up (at 40 % of the height, as the
/// other panels are, it was 204 px of 1080 in Japanese).
#[test]
fn on_stage_the_rate_distortion_plot_is_large() {
    let mut headless = Headless::new(SIZE).expect("a GPU adapter (llvmpipe is enough)");
    headless.set_deterministic(true);
    headless.viewer().set_record_layout(true);
    headless
        .viewer()
        .select("compression")
        .expect("a registered demo");
    for lang in [Lang::Ja, Lang::En] {
        headless.viewer().set_look(Look {
            lang,
            stage: true,
            ui_scale: 1.0,
        });
        for _ in 0..4 {
            headless.lay_out(SIZE);
        }
        let layout = headless.layout("compression");
        let plot = layout
            .plots
            .iter()
            .find(|p| p.id == "rate-distortion")
            .expect("the rate-distortion plot is the first on stage");
        let height = plot.frame[3];
        assert!(
            height >= 0.28 * SIZE[1] as f32,
            "{lang:?}: the plot is {height} px tall of {}",
            SIZE[1]
        );
        // The 3D view keeps more than half the height, its figures as tall as before.
        assert!(
            layout.view.rect[3] > 0.5 * SIZE[1] as f32,
            "{:?}",
            layout.view
        );
    }
}

/// The texts of `layout` drawn in the bottom panel (under the 3D view, across its width) and
/// cut by the panel's edge or their scroll area's.
fn cut_under_the_view(layout: &kaiten::headless::Layout) -> Vec<String> {
    let [vx, vy, vw, vh] = layout.view.rect;
    layout
        .texts
        .iter()
        .filter(|t| {
            let [x, y, w, _] = t.rect;
            t.cut && y >= vy + vh && x + w > vx && x < vx + vw
        })
        .map(|t| t.lines.join(" / "))
        .collect()
}

/// Every line under a bottom panel's plots (compression's ACL note, the F-curves' notes) is
/// on screen whole at the sizes a talk is given at, in both languages, and at the goldens'
/// 960x540: a plot leaves room for the rows its note wraps to, rather than the panel cutting
/// the last one.
#[test]
fn no_text_in_a_bottom_panel_is_cut_by_its_edge() {
    let mut problems = Vec::new();
    let look = Look {
        lang: Lang::En,
        stage: false,
        ui_scale: 1.0,
    };
    let golden = [("en 960x540".to_string(), super::layouts(look, [960, 540]))];
    let cases = golden
        .iter()
        .map(|(name, layouts)| (name.as_str(), layouts.as_slice()))
        .chain(
            super::shown()
                .iter()
                .map(|s| (s.name.as_str(), s.layouts.as_slice())),
        );
    let mut texts = 0;
    for (name, layouts) in cases {
        for layout in layouts {
            let [vx, vy, vw, vh] = layout.view.rect;
            texts += layout
                .texts
                .iter()
                .filter(|t| t.rect[1] >= vy + vh && t.rect[0] < vx + vw)
                .count();
            for cut in cut_under_the_view(layout) {
                problems.push(format!("{} at {name}: {cut:?} is cut", layout.demo));
            }
        }
    }
    // The check has something to check: the bottom panels hold many texts.
    assert!(texts > 200, "only {texts} texts under the 3D views");
    assert!(
        problems.is_empty(),
        "{} texts cut in a bottom panel:\n{}",
        problems.len(),
        problems.join("\n")
    );
}
