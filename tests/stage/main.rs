//! The stage as an audience sees it, read from what each frame laid out
//! ([`kaiten::headless::Layout`], `kaiten shot --layout`): Japanese rows break between BudouX
//! phrases, the developer's status line stays off the stage, and `kaiten shot --layout`
//! prints that layout as JSON.

mod bottom;
#[path = "../common/mod.rs"]
mod common;
mod english;
mod glossary;
mod layout_cli;
mod numbers;
mod plots;
mod subject;

use kaiten::demos::REGISTRY;
use kaiten::headless::{BUSY_TIMEOUT_SECS, Headless, Layout};
use kaiten::shell::Look;
use kaiten::text::Lang;
use kaiten::text::breaks::{break_points, is_japanese};
use std::sync::OnceLock;
use std::time::{Duration, Instant};

/// The window sizes a talk is given at: a projector and a small one.
const STAGE: [(u32, u32, bool); 2] = [(1920, 1080, true), (1024, 768, false)];

/// The layout of every screen of the talk in `look` at `size`, texts and plots recorded.
fn layouts(look: Look, size: [u32; 2]) -> Vec<Layout> {
    let mut headless = Headless::new([64, 64]).expect("a GPU adapter (llvmpipe is enough)");
    headless.set_deterministic(true);
    headless.viewer().set_look(look);
    headless.viewer().set_record_layout(true);
    REGISTRY
        .iter()
        .map(|entry| {
            headless
                .viewer()
                .select(entry.id)
                .expect("a registered demo");
            // Background work (smoothing's filter, the claims a card shows) finishes first,
            // as a shot waits for it, so the layout does not depend on the machine's speed.
            let start = Instant::now();
            while headless.viewer().busy() && start.elapsed().as_secs_f32() < BUSY_TIMEOUT_SECS {
                std::thread::sleep(Duration::from_millis(20));
                headless.lay_out(size);
            }
            // egui sizes panels and fonts in its first passes; the fourth is settled.
            for _ in 0..4 {
                headless.lay_out(size);
            }
            let mut layout = headless.layout(entry.id);
            layout.size = size;
            layout
        })
        .collect()
}

/// One look of the talk at one size: its name for messages and every screen's layout.
pub struct Shown {
    /// "ja 1920x1080 stage" and the like.
    pub name: String,
    /// The language.
    pub lang: Lang,
    /// The layout of every screen, in talk order.
    pub layouts: Vec<Layout>,
}

/// Every screen laid out in both languages at both [`STAGE`] sizes (stage mode at the large
/// one), made once for the crate's tests.
pub fn shown() -> &'static [Shown] {
    static SHOWN: OnceLock<Vec<Shown>> = OnceLock::new();
    SHOWN.get_or_init(|| {
        let mut out = Vec::new();
        for lang in [Lang::Ja, Lang::En] {
            for (w, h, stage) in STAGE {
                let look = Look {
                    lang,
                    stage,
                    ui_scale: 1.0,
                };
                out.push(Shown {
                    name: format!(
                        "{} {w}x{h}{}",
                        if lang == Lang::Ja { "ja" } else { "en" },
                        if stage { " stage" } else { "" }
                    ),
                    lang,
                    layouts: layouts(look, [w, h]),
                });
            }
        }
        out
    })
}

/// Where a row of `lines` ends inside a Japanese phrase: each boundary between two rows must
/// be a break point of their text ([`break_points`]: a BudouX phrase boundary with kinsoku, or
/// after a space), unless the row before holds part of one
/// phrase only (a phrase wider than the row, which can only be cut).
fn bad_breaks(lines: &[String]) -> Vec<String> {
    let full = lines.concat();
    let points = break_points(&full);
    let mut out = Vec::new();
    let mut at = 0;
    for pair in lines.windows(2) {
        let start = at;
        at += pair[0].len();
        let japanese = pair[0].chars().last().is_some_and(is_japanese)
            || pair[1].chars().next().is_some_and(is_japanese);
        let one_phrase = !points.iter().any(|&p| start < p && p < at);
        if japanese && !points.contains(&at) && !one_phrase {
            out.push(format!("「{}/{}」", pair[0], pair[1]));
        }
    }
    out
}

#[test]
fn japanese_rows_break_between_budoux_phrases_on_every_screen() {
    let mut problems = Vec::new();
    let mut wrapped = 0;
    for shown in shown().iter().filter(|s| s.lang == Lang::Ja) {
        for layout in &shown.layouts {
            for text in &layout.texts {
                if text.lines.len() > 1 && text.text.chars().any(is_japanese) {
                    wrapped += 1;
                }
                for bad in bad_breaks(&text.lines) {
                    problems.push(format!(
                        "{} at {}: {bad} in {:?}",
                        layout.demo, shown.name, text.text
                    ));
                }
            }
        }
    }
    // The check has something to check: the talk's Japanese wraps in many places.
    assert!(wrapped > 20, "only {wrapped} Japanese texts wrapped");
    assert!(
        problems.is_empty(),
        "{} rows break inside a phrase:\n{}",
        problems.len(),
        problems.join("\n")
    );
}

#[test]
fn a_row_split_inside_a_phrase_is_found() {
    let lines = ["回転をオイ".to_string(), "ラー角で表す".to_string()];
    assert_eq!(bad_breaks(&lines).len(), 1);
    let lines = ["オイラー角は".to_string(), "回転を表す".to_string()];
    assert!(bad_breaks(&lines).is_empty());
}

#[test]
fn the_status_line_is_off_the_stage_until_f12_and_on_elsewhere() {
    let mut headless = Headless::new([64, 64]).expect("a GPU adapter");
    headless.set_deterministic(true);
    for entry in REGISTRY {
        headless
            .viewer()
            .select(entry.id)
            .expect("a registered demo");
        for stage in [true, false] {
            headless.viewer().set_look(Look {
                lang: Lang::Ja,
                stage,
                ui_scale: 1.0,
            });
            for _ in 0..2 {
                headless.lay_out([1920, 1080]);
            }
            assert_eq!(
                headless.layout(entry.id).status_line.visible,
                !stage,
                "{} in stage mode {stage}",
                entry.id
            );
        }
    }
    headless.viewer().set_look(Look {
        lang: Lang::En,
        stage: true,
        ui_scale: 1.0,
    });
    headless.press(egui::Key::F12);
    for _ in 0..2 {
        headless.lay_out([1920, 1080]);
    }
    assert!(headless.layout("title").status_line.visible, "F12 shows it");
}

/// The title cards with their verdicts in (each claim's condition under the talk's sentence,
/// the longest Japanese a card shows) break between BudouX phrases at both sizes.
#[test]
fn title_cards_with_their_conditions_break_between_phrases() {
    let (mut problems, mut conditions) = (Vec::new(), 0);
    for (w, h, stage) in STAGE {
        // Cards are paced by drawn frames, so these are drawn at the window's size.
        let mut headless = Headless::new([w, h]).expect("a GPU adapter (llvmpipe is enough)");
        headless.set_deterministic(true);
        headless.viewer().set_record_layout(true);
        headless.viewer().set_title_cards(true);
        headless.viewer().set_look(Look {
            lang: Lang::Ja,
            stage,
            ui_scale: 1.0,
        });
        let demos = REGISTRY
            .iter()
            .filter(|e| e.claim().is_some() && !e.claims.is_empty());
        for entry in demos {
            headless
                .viewer()
                .select(entry.id)
                .expect("a registered demo");
            for _ in 0..4 {
                headless.frame(0.0);
            }
            let measured = headless.viewer().claims().clone();
            let layout = headless.layout(entry.id);
            for condition in kaiten::demos::talk::shown(entry, &measured)
                .iter()
                .filter_map(|c| c.condition(Lang::Ja))
            {
                let Some(text) = layout
                    .texts
                    .iter()
                    .find(|t| t.text.replace('\n', "") == condition)
                else {
                    problems.push(format!(
                        "{}: the card does not show {condition:?}",
                        entry.id
                    ));
                    continue;
                };
                conditions += 1;
                for bad in bad_breaks(&text.lines) {
                    problems.push(format!("{} at {w}x{h}: {bad}", entry.id));
                }
            }
        }
    }
    assert!(problems.is_empty(), "{}", problems.join("\n"));
    assert!(conditions >= 6, "only {conditions} conditions on the cards");
}
