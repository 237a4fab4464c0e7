//! Layouts that hold: every demo at 1024×768, 1280×720, 1920×1080 and 3840×2160, at UI scale
//! 1, 1.5 and 2 and in stage mode, in both languages: no panel, plot, table or headline
//! readout laid over another, nothing cut off where no scroll bar reaches it, every headline
//! readout fully visible, and the demo list and the 3D view keep their share of the window.
//! Read from egui's own layout ([`kaiten::ui::placed`]), so no pixels are rendered.

use kaiten::demos::REGISTRY;
use kaiten::headless::Headless;
use kaiten::shell::Look;
use kaiten::text::Lang;
use kaiten::ui::placed::{self, Placed};

const SIZES: [[u32; 2]; 4] = [[1024, 768], [1280, 720], [1920, 1080], [3840, 2160]];
/// UI scales outside stage mode; `None` is stage mode.
const SCALES: [Option<f32>; 4] = [Some(1.0), Some(1.5), Some(2.0), None];

/// What is wrong with every demo's layout in `lang`, one line per problem.
fn problems_in(lang: Lang) -> Vec<String> {
    let mut headless = Headless::new([64, 64]).expect("a GPU adapter (llvmpipe is enough)");
    headless.set_deterministic(true);
    let mut out = Vec::new();
    for scale in SCALES {
        headless.viewer().set_look(Look {
            lang,
            stage: scale.is_none(),
            ui_scale: scale.unwrap_or(1.0),
        });
        for size in SIZES {
            for entry in REGISTRY {
                headless
                    .viewer()
                    .select(entry.id)
                    .expect("a registered demo");
                // egui sizes panels and fonts in its first passes; the fourth is settled.
                for _ in 0..3 {
                    headless.lay_out(size);
                }
                let placed = headless.lay_out(size);
                let case = format!(
                    "{} at {}x{} {} {}",
                    entry.id,
                    size[0],
                    size[1],
                    scale.map_or("stage".to_string(), |s| format!("scale {s}")),
                    lang.code()
                );
                out.extend(
                    placed::problems(&placed)
                        .into_iter()
                        .map(|p| format!("{case}: {p}")),
                );
                out.extend(hidden_headlines(&mut headless, &case));
                out.extend(shares(&placed, &case));
            }
        }
    }
    out
}

/// The headline readouts of the demo on show that were not fully visible.
fn hidden_headlines(headless: &mut Headless, case: &str) -> Vec<String> {
    let viewer = headless.viewer();
    viewer
        .readouts()
        .iter()
        .filter(|r| r.headline.is_some())
        .filter(|r| {
            !viewer
                .readout_visibility()
                .iter()
                .any(|s| s.id == r.id && s.visible)
        })
        .map(|r| format!("{case}: headline {} is not fully visible", r.id))
        .collect()
}

/// The demo list and the 3D view keep their share: the list at least 8% of the width, the
/// view at least a third of the width and half the height. A screen of the talk (a slide) has
/// no demo list: its view is the whole window above the status line.
fn shares(placed: &[Placed], case: &str) -> Vec<String> {
    let find = |what: &str| placed.iter().find(|p| p.what == what).map(|p| p.rect);
    let slide = kaiten::demos::REGISTRY.iter().any(|e| {
        matches!(e.kind, kaiten::demos::Kind::Screen) && case.starts_with(&format!("{} at", e.id))
    });
    let list = find("panel: demos");
    let status = find("panel: status");
    let (Some(view), true) = (find("panel: 3D view"), list.is_some() != slide) else {
        return vec![format!(
            "{case}: a panel is missing (or a slide has the demo list) in {placed:?}"
        )];
    };
    let mut out = Vec::new();
    // The developer's status line shows out of stage mode only (F12 brings it on stage).
    let stage = case.contains(" stage ");
    if status.is_some() == stage {
        out.push(format!(
            "{case}: the status line is {}",
            if stage { "on show on stage" } else { "missing" }
        ));
    }
    let screen = list.map_or(view, |l| l.union(view));
    let screen = status.map_or(screen, |s| screen.union(s));
    if slide {
        if view.width() < screen.width() * 0.99 || view.height() < screen.height() * 0.8 {
            out.push(format!(
                "{case}: the slide's view is {:?} of {:?}",
                view.size(),
                screen.size()
            ));
        }
        return out;
    }
    let list = list.expect("checked above");
    if list.width() < 0.08 * screen.width() {
        out.push(format!(
            "{case}: the demo list is {:.0} pt of {:.0}",
            list.width(),
            screen.width()
        ));
    }
    if view.width() < screen.width() / 3.0 || view.height() < screen.height() / 2.0 {
        out.push(format!(
            "{case}: the 3D view is {:?} of {:?}",
            view.size(),
            screen.size()
        ));
    }
    out
}

fn assert_no_problems(lang: Lang) {
    let problems = problems_in(lang);
    assert!(
        problems.is_empty(),
        "{} layout problems:\n{}",
        problems.len(),
        problems.join("\n")
    );
}

#[test]
fn every_demo_lays_out_in_english_at_every_size_and_scale() {
    assert_no_problems(Lang::En);
}

#[test]
fn every_demo_lays_out_in_japanese_at_every_size_and_scale() {
    assert_no_problems(Lang::Ja);
}

/// The F1 help at every size, scale and language, over the demo with the most keys: the window
/// fits the screen, and its rows (names and descriptions, wrapped) fit the window's width; a
/// list taller than the screen scrolls.
#[test]
fn the_help_fits_the_screen_at_every_size_scale_and_language() {
    let mut headless = Headless::new([64, 64]).expect("a GPU adapter");
    headless.set_deterministic(true);
    let mut out = Vec::new();
    for lang in Lang::ALL {
        for scale in SCALES {
            headless.viewer().set_look(Look {
                lang,
                stage: scale.is_none(),
                ui_scale: scale.unwrap_or(1.0),
            });
            headless.viewer().select("ik").expect("the IK demo");
            for size in SIZES {
                headless.lay_out(size);
                headless.press(egui::Key::F1);
                for _ in 0..3 {
                    headless.lay_out(size);
                }
                let (help, rest): (Vec<Placed>, Vec<Placed>) =
                    headless.lay_out(size).into_iter().partition(|p| {
                        p.what.starts_with("window: help") || p.what.starts_with("help:")
                    });
                let case = format!("{}x{} {scale:?} {}", size[0], size[1], lang.code());
                if help.len() != 2 {
                    out.push(format!("{case}: the help window is not on show: {help:?}"));
                }
                // The window inside the screen (the panels' union): egui does not clip a
                // window to it, so the check is explicit.
                let screen = rest
                    .iter()
                    .filter(|p| p.what.starts_with("panel: "))
                    .fold(egui::Rect::NOTHING, |a, p| a.union(p.rect));
                for w in help.iter().filter(|p| p.what == "window: help") {
                    if !screen.expand(1.5).contains_rect(w.rect) {
                        out.push(format!(
                            "{case}: the help at {:?} leaves the screen {screen:?}",
                            w.rect
                        ));
                    }
                }
                out.extend(
                    placed::problems(&help)
                        .into_iter()
                        .map(|p| format!("{case}: {p}")),
                );
                headless.press(egui::Key::F1);
                headless.lay_out(size);
            }
        }
    }
    assert!(
        out.is_empty(),
        "{} problems:\n{}",
        out.len(),
        out.join("\n")
    );
}

#[test]
fn stage_mode_text_is_readable_from_the_back_of_a_hall_at_1920x1080() {
    let mut headless = Headless::new([64, 64]).expect("a GPU adapter");
    headless.viewer().set_look(Look {
        lang: Lang::Ja,
        stage: true,
        ui_scale: 1.0,
    });
    for _ in 0..3 {
        headless.lay_out([1920, 1080]);
    }
    let ctx = headless.viewer().egui_ctx().clone();
    let px = |style: egui::TextStyle| {
        ctx.global_style().text_styles[&style].size * ctx.pixels_per_point()
    };
    assert!(
        px(egui::TextStyle::Body) >= 20.0,
        "body {} px",
        px(egui::TextStyle::Body)
    );
    assert!(
        px(kaiten::ui::fonts::headline()) >= 28.0,
        "headlines {} px",
        px(kaiten::ui::fonts::headline())
    );
    // Out of stage mode the scale is the user's again.
    headless.viewer().set_look(Look {
        lang: Lang::Ja,
        stage: false,
        ui_scale: 1.0,
    });
    for _ in 0..2 {
        headless.lay_out([1920, 1080]);
    }
    assert_eq!(ctx.pixels_per_point(), 1.0);
}

#[test]
fn f2_switches_the_language_live_and_f3_the_stage_mode() {
    let mut headless = Headless::new([1280, 720]).expect("a GPU adapter");
    headless.viewer().select("quiz").expect("quiz");
    let english: Vec<String> = {
        headless.frame(0.0);
        headless
            .viewer()
            .readouts()
            .iter()
            .map(|r| r.label.clone())
            .collect()
    };
    headless.press(egui::Key::F2);
    headless.frame(0.0);
    assert_eq!(headless.viewer().look().lang, Lang::Ja);
    let japanese: Vec<String> = headless
        .viewer()
        .readouts()
        .iter()
        .map(|r| r.label.clone())
        .collect();
    assert_ne!(
        english, japanese,
        "the quiz's readout labels are translated"
    );
    assert!(
        japanese
            .iter()
            .any(|l| l.chars().any(|c| ('\u{3040}'..='\u{9fff}').contains(&c))),
        "{japanese:?}"
    );
    headless.press(egui::Key::F3);
    headless.frame(0.0);
    headless.frame(0.0);
    assert!(headless.viewer().look().stage);
    assert!(headless.viewer().egui_ctx().zoom_factor() > 1.0);
    headless.press(egui::Key::F2);
    headless.press(egui::Key::F3);
    headless.frame(0.0);
    headless.frame(0.0);
    assert_eq!(headless.viewer().look().lang, Lang::En);
    assert_eq!(headless.viewer().egui_ctx().zoom_factor(), 1.0);
}
