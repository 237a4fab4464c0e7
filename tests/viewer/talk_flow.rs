//! The talk as a presenter drives it, headless: title cards, reset, blackout, the overview and
//! the presenter's window. (The order of the screens and the no-wrap ends are checked in
//! tests/viewer/smoke.rs and tests/viewer/snapshots.rs.)

use crate::common;

use egui::Key;
use kaiten::demos::REGISTRY;
use kaiten::headless::Headless;
use kaiten::shell::CARD_SECS;

const SIZE: [u32; 2] = [640, 360];

fn headless() -> Headless {
    let mut headless = Headless::new(SIZE).expect("a GPU adapter (llvmpipe is enough)");
    headless.set_deterministic(true);
    headless
}

#[test]
fn a_demo_opens_with_its_claim_which_leaves_after_a_few_seconds_or_on_a_key() {
    let mut h = headless();
    h.viewer().set_title_cards(true);
    h.viewer().select("ik").expect("ik");
    h.frame(1.0 / 30.0);
    let claim = REGISTRY[REGISTRY.index_of("ik").unwrap()].claim().unwrap();
    assert_eq!(h.viewer().title_card(), Some(claim));
    let frames = (CARD_SECS * 30.0) as usize;
    for _ in 0..frames - 2 {
        h.frame(1.0 / 30.0);
    }
    assert!(h.viewer().title_card().is_some(), "up for {CARD_SECS} s");
    for _ in 0..4 {
        h.frame(1.0 / 30.0);
    }
    assert_eq!(h.viewer().title_card(), None, "gone after {CARD_SECS} s");

    // On the quiz, V (its reveal key) only dismisses the card: the view stays hidden.
    h.viewer().select("quiz").expect("quiz");
    h.frame(0.0);
    assert!(h.viewer().title_card().is_some());
    h.press(Key::V);
    h.frame(0.0);
    assert_eq!(h.viewer().title_card(), None);
    h.press(Key::V);
    h.frame(0.0);
    let revealed = h.shot("quiz", 0.0).expect("shot");
    h.press(Key::Backspace);
    let reset = h.shot("quiz", 0.0).expect("shot");
    assert_ne!(revealed, reset, "the reset hides the view again");

    // A screen of the talk has no card; the next demo does.
    h.viewer().select("part2").expect("part2");
    h.frame(0.0);
    assert_eq!(h.viewer().title_card(), None);
    h.press(Key::ArrowRight);
    h.frame(0.0);
    assert_eq!(h.viewer().current_id(), "fk-speed");
    assert!(h.viewer().title_card().is_some());
}

#[test]
fn backspace_puts_the_demo_back_in_its_opening_state() {
    let mut h = headless();
    h.viewer().select("rigid-body").expect("rigid-body");
    let opening = h.viewer().readouts();
    for _ in 0..120 {
        h.frame(1.0 / 60.0);
    }
    let later = h.viewer().readouts();
    assert_ne!(opening, later, "two seconds of the flip change the figures");
    h.press(Key::Backspace);
    h.frame(0.0);
    assert_eq!(
        h.viewer().current_id(),
        "rigid-body",
        "reset stays on the demo"
    );
    assert_eq!(h.viewer().readouts(), opening);
}

#[test]
fn reset_keeps_the_clip_that_was_opened() {
    let Some(bvh) = common::data::data_path("mocap/cmu_01_01_jumps.bvh") else {
        return;
    };
    let mut h = headless();
    h.open(std::slice::from_ref(&bvh)).expect("opens");
    h.viewer().select("motion").expect("motion");
    h.frame(0.0);
    let opening = h.viewer().readouts();
    for _ in 0..60 {
        h.frame(1.0 / 60.0);
    }
    assert_ne!(h.viewer().readouts(), opening, "a second of the clip plays");
    h.press(Key::Backspace);
    h.frame(0.0);
    assert_eq!(
        h.viewer().readouts(),
        opening,
        "back at the start of the opened clip, not of the built-in dance"
    );
}

#[test]
fn blackout_blanks_the_whole_window_and_the_same_key_brings_it_back() {
    let mut h = headless();
    let before = h.shot("title", 0.5).expect("shot");
    assert!(before.chunks(4).any(|p| p[..3] != [0, 0, 0]));
    h.press(Key::Period);
    let black = h.shot("title", 0.5).expect("shot");
    assert!(h.viewer().blacked_out());
    assert!(black.chunks(4).all(|p| p[..3] == [0, 0, 0]), "all black");
    h.press(Key::Period);
    let back = h.shot("title", 0.5).expect("shot");
    assert!(!h.viewer().blacked_out());
    assert!(back.chunks(4).any(|p| p[..3] != [0, 0, 0]));
}

#[test]
fn the_overview_shows_every_screen_and_enter_opens_the_chosen_one() {
    let mut h = headless();
    h.press(Key::Escape);
    let placed = h.lay_out(SIZE);
    assert!(h.viewer().overview_open());
    for entry in REGISTRY {
        let what = format!("overview: {}", entry.id);
        assert!(placed.iter().any(|p| p.what == what), "no {what}");
    }
    h.press(Key::ArrowDown);
    h.press(Key::ArrowRight);
    h.frame(0.0);
    let columns = kaiten::shell::OVERVIEW_COLUMNS;
    assert_eq!(h.viewer().overview_highlight(), columns + 1);
    assert!(h.viewer().overview_open(), "moving does not close it");
    assert_eq!(h.viewer().current_id(), "title", "the screen behind stays");
    h.press(Key::Enter);
    h.frame(0.0);
    assert!(!h.viewer().overview_open());
    assert_eq!(h.viewer().current_id(), REGISTRY[columns + 1].id);
}

#[test]
fn in_the_overview_the_arrows_move_the_highlight_only_and_no_title_card_covers_the_grid() {
    let mut h = headless();
    h.viewer().set_title_cards(true);
    h.viewer().select("ik").expect("ik");
    h.frame(0.0);
    assert!(h.viewer().title_card().is_some(), "ik opens on its card");
    // Esc over the card: the overview, with the card gone.
    h.press(Key::Escape);
    h.frame(0.0);
    assert!(h.viewer().overview_open());
    assert_eq!(h.viewer().title_card(), None, "no card over the grid");
    let ik = REGISTRY.index_of("ik").expect("ik");
    assert_eq!(
        h.viewer().overview_highlight(),
        ik,
        "opens on the screen on show"
    );
    let grid = h.shot("ik", 0.0).expect("shot");
    for key in [Key::ArrowRight, Key::ArrowRight, Key::ArrowLeft] {
        h.press(key);
        h.frame(0.0);
        assert_eq!(h.viewer().current_id(), "ik", "the demo behind stays");
        assert_eq!(h.viewer().title_card(), None, "{key:?}: no card");
    }
    assert_eq!(h.viewer().overview_highlight(), ik + 1);
    // Only the highlight moved: the grid is the same but for its frames.
    let moved = h.shot("ik", 0.0).expect("shot");
    assert_ne!(moved, grid, "the highlight is drawn where it went");
    // Esc closes it on the screen behind, unchanged; Enter would have opened the highlight.
    h.press(Key::Escape);
    h.frame(0.0);
    assert!(!h.viewer().overview_open());
    assert_eq!(h.viewer().current_id(), "ik");
    h.press(Key::Escape);
    h.press(Key::ArrowRight);
    h.press(Key::Enter);
    h.frame(0.0);
    assert_eq!(h.viewer().current_id(), REGISTRY[ik + 1].id);
    assert_eq!(
        h.viewer().title_card(),
        REGISTRY[ik + 1].claim(),
        "the chosen screen opens on its card, once the grid has gone"
    );
}

#[test]
fn the_overview_thumbnails_are_live_but_never_show_the_quizs_hidden_bunny() {
    let mut h = headless();
    h.press(Key::Escape);
    // One thumbnail a frame: every entry has one after as many frames as entries.
    for _ in 0..REGISTRY.len() + 1 {
        h.frame(0.0);
    }
    let placed = h.lay_out(SIZE);
    let rgba = h.shot("title", 0.0).expect("shot");
    // The upper half of a cell (the title is written at its bottom), as distinct colours.
    let colours = |id: &str| {
        let what = format!("overview: {id}");
        let rect = placed.iter().find(|p| p.what == what).expect("cell").rect;
        let mut seen = std::collections::HashSet::new();
        for y in rect.top() as u32 + 4..(rect.top() + rect.height() / 2.0) as u32 {
            for x in rect.left() as u32 + 4..rect.right() as u32 - 4 {
                let i = ((y * SIZE[0] + x) * 4) as usize;
                seen.insert([rgba[i], rgba[i + 1], rgba[i + 2]]);
            }
        }
        seen.len()
    };
    assert!(
        colours("playground") > 30,
        "a rendered 3D view: {}",
        colours("playground")
    );
    assert!(
        colours("quiz") <= 2,
        "the quiz's cell is blank: {}",
        colours("quiz")
    );
}

#[test]
fn the_presenter_window_renders_headless_and_its_keys_drive_the_talk() {
    let mut h = headless();
    let audience = h.shot("ik", 1.0).expect("shot");
    let presenter = h.presenter_shot().expect("presenter shot");
    assert_eq!(presenter.len(), audience.len());
    assert_ne!(presenter, audience);
    let distinct: std::collections::HashSet<&[u8]> = presenter.chunks(4).collect();
    assert!(
        distinct.len() > 50,
        "text and the 3D view, not a blank window"
    );
    // The same state draws the same presenter window (the clock is hidden in this mode).
    assert_eq!(h.presenter_shot().expect("again"), presenter);

    // The presenter's pacing runs on the demo clock from leaving the title.
    let mut h = headless();
    assert_eq!(h.viewer().talk_secs(), None);
    h.press(Key::ArrowRight);
    for _ in 0..60 {
        h.frame(1.0 / 60.0);
    }
    let talk = h.viewer().talk_secs().expect("started");
    assert!((talk - 59.0 / 60.0).abs() < 1e-3, "{talk}");

    // The presenter window's keys drive the talk, and F11 and S from it reach the audience
    // window's host at its next frame.
    let before = h.viewer().current_id();
    let press = |key| egui::Event::Key {
        key,
        physical_key: None,
        pressed: true,
        repeat: false,
        modifiers: egui::Modifiers::NONE,
    };
    // What Presenter::frame does with its window's events.
    h.viewer()
        .press_keys(&[press(Key::ArrowRight), press(Key::S)]);
    assert_ne!(h.viewer().current_id(), before);
    assert!(
        h.frame(0.0).save_png,
        "S from the presenter window saves the audience window"
    );
    assert!(!h.frame(0.0).save_png, "once");
}

#[test]
fn shot_renders_the_presenter_view_from_the_command_line() {
    let out = std::path::PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("presenter.png");
    let status = std::process::Command::new(env!("CARGO_BIN_EXE_kaiten"))
        .args([
            "shot",
            "--demo",
            "quiz",
            "--view",
            "presenter",
            "--size",
            "640x360",
        ])
        .arg("--out")
        .arg(&out)
        .status()
        .expect("runs kaiten");
    assert!(status.success());
    let image = image::open(&out).expect("a PNG");
    assert_eq!((image.width(), image.height()), (640, 360));
}

#[test]
fn the_presenter_window_goes_on_another_monitor_else_beside_the_audience_window_never_over_it() {
    use kaiten::shell::presenter::{PxRect, placement};
    let r = |x, y, w, h| PxRect { x, y, w, h };
    let want = [1280, 800];
    // A laptop (left) and a projector (right): the audience window on the projector, the
    // presenter's centred on the laptop.
    let laptop = r(0, 0, 1920, 1200);
    let projector = r(1920, 0, 1920, 1080);
    let audience = r(1920, 0, 1600, 900);
    let place = placement(&[laptop, projector], audience, want);
    assert_eq!(place.presenter, r(320, 200, 1280, 800));
    assert_eq!(place.audience, None);
    // Both opened at (0, 0) on the laptop: the presenter's goes to the projector, clamped to it.
    let place = placement(&[laptop, r(1920, 0, 1024, 768)], r(0, 0, 1600, 900), want);
    assert_eq!(place.presenter, r(1920, 0, 1024, 768));
    // One wide monitor: beside the audience window, on the side with room.
    let wide = r(0, 0, 3840, 2160);
    let place = placement(&[wide], r(0, 0, 1600, 900), want);
    assert_eq!(place.presenter, r(1600, 0, 1280, 800));
    let place = placement(&[wide], r(2400, 100, 1440, 900), want);
    assert_eq!(place.presenter, r(1120, 100, 1280, 800));
    // One 1920x1080 monitor, the audience window 1600 wide at (0, 0): no room either side, so
    // the audience window narrows and the presenter's takes the right.
    let lone = r(0, 0, 1920, 1080);
    let place = placement(&[lone], r(0, 0, 1600, 900), want);
    let audience = place.audience.expect("the audience window makes room");
    assert!(!audience.overlaps(place.presenter), "{place:?}");
    assert_eq!(audience.x, 0);
    assert_eq!(
        i64::from(place.presenter.x) + i64::from(place.presenter.w),
        1920,
        "the presenter's reaches the monitor's right edge: {place:?}"
    );
    assert!(
        place.presenter.w >= 768,
        "at least 40 % of the width: {place:?}"
    );
    // Every case: never over the audience window (as it is after the move), on a monitor.
    for (monitors, audience) in [
        (vec![lone], r(0, 0, 1920, 1080)),
        (vec![lone], r(300, 50, 1000, 700)),
        (vec![lone], r(-50, -20, 2000, 1200)),
        (vec![r(0, 0, 1280, 800)], r(0, 0, 1280, 800)),
        (vec![], r(0, 0, 1600, 900)),
    ] {
        let place = placement(&monitors, audience, want);
        let audience = place.audience.unwrap_or(audience);
        assert!(
            !audience.overlaps(place.presenter),
            "{monitors:?} {audience:?}: {place:?}"
        );
        assert!(place.presenter.w > 0 && place.presenter.h > 0, "{place:?}");
    }
}

/// `rgba` (`size` pixels) cut to `rect` (pixels) and averaged into a `cells`×`cells` grid of
/// RGB means: pictures drawn at different sizes compare cell by cell.
fn cells(rgba: &[u8], size: [u32; 2], rect: egui::Rect, cells: usize) -> Vec<[f32; 3]> {
    let mut sums = vec![([0.0f32; 3], 0u32); cells * cells];
    let (x0, y0) = (rect.left().ceil() as u32, rect.top().ceil() as u32);
    let (x1, y1) = (rect.right().floor() as u32, rect.bottom().floor() as u32);
    for y in y0..y1.min(size[1]) {
        for x in x0..x1.min(size[0]) {
            let cx = ((x - x0) as usize * cells) / (x1 - x0) as usize;
            let cy = ((y - y0) as usize * cells) / (y1 - y0) as usize;
            let i = ((y * size[0] + x) * 4) as usize;
            let (sum, n) = &mut sums[cy * cells + cx];
            for c in 0..3 {
                sum[c] += f32::from(rgba[i + c]);
            }
            *n += 1;
        }
    }
    sums.into_iter()
        .map(|(sum, n)| sum.map(|v| v / n.max(1) as f32))
        .collect()
}

/// The largest difference of one colour channel of one cell between two [`cells`] grids.
fn worst_cell(a: &[[f32; 3]], b: &[[f32; 3]]) -> f32 {
    a.iter()
        .zip(b)
        .flat_map(|(a, b)| (0..3).map(move |c| (a[c] - b[c]).abs()))
        .fold(0.0, f32::max)
}

#[test]
fn the_presenter_window_shows_the_audience_picture_and_the_next_screen_as_pictures() {
    let mut h = headless();
    let whole = egui::Rect::from_min_size(egui::Pos2::ZERO, egui::vec2(640.0, 360.0));
    // The next screen as the audience will see it (title cards off, as the picture has them).
    let part1 = h.shot("part1", 0.0).expect("shot");
    // The title slide: text over a live bunny, the whole window (no 3D view box alone).
    let title = h.shot("title", 0.0).expect("shot");
    h.open_presenter([1280, 800]);
    let presenter = h.presenter_shot().expect("presenter shot");
    let placed = h.presenter_placed();
    let rect = |what: &str| {
        placed
            .iter()
            .find(|p| p.what == what)
            .unwrap_or_else(|| panic!("no {what} in {placed:?}"))
            .rect
    };
    let (now, next) = (rect("presenter: now"), rect("presenter: next"));
    for r in [now, next] {
        assert!(
            (r.aspect_ratio() - 16.0 / 9.0).abs() < 0.02,
            "the audience window's shape: {r:?}"
        );
    }
    let grid = 12;
    let title_cells = cells(&title, SIZE, whole, grid);
    let shown = cells(&presenter, [1280, 800], now, grid);
    let off = worst_cell(&title_cells, &shown);
    assert!(
        off < 24.0,
        "the current picture is the audience's frame: {off}"
    );
    let next_cells = cells(&presenter, [1280, 800], next, grid);
    let off = worst_cell(&cells(&part1, SIZE, whole, grid), &next_cells);
    assert!(off < 24.0, "the next picture is the next screen: {off}");
    // And they are pictures of two different screens (the check can fail).
    assert!(worst_cell(&title_cells, &next_cells) > 40.0);
    // The current picture follows the audience window: blacked out, it is black.
    h.press(Key::Period);
    let presenter = h.presenter_shot().expect("presenter shot");
    // Its red line above the picture moved the picture down.
    let placed = h.presenter_placed();
    let now = placed
        .iter()
        .find(|p| p.what == "presenter: now")
        .expect("now")
        .rect;
    let black = cells(&presenter, [1280, 800], now, grid);
    assert!(black.iter().flatten().all(|&v| v < 2.0), "{black:?}");
}

#[test]
fn the_next_screen_picture_shows_the_files_opened_and_the_multisampling_of_the_audience_window() {
    // A plate far wider than the bunny, so the picture of part 1 (the subject turning) changes.
    let obj = std::path::PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("next-plate.obj");
    std::fs::write(
        &obj,
        "v -3 -0.1 -1\nv 3 -0.1 -1\nv 3 0.1 -1\nv -3 0.1 -1\n\
         v -3 -0.1 1\nv 3 -0.1 1\nv 3 0.1 1\nv -3 0.1 1\n\
         f 1 2 3 4\nf 5 8 7 6\nf 1 5 6 2\nf 2 6 7 3\nf 3 7 8 4\nf 4 8 5 1\n",
    )
    .expect("write the OBJ");
    let mut h = Headless::with_msaa(SIZE, kaiten::render::Msaa::X4).expect("a GPU adapter");
    h.set_deterministic(true);
    let whole = egui::Rect::from_min_size(egui::Pos2::ZERO, egui::vec2(640.0, 360.0));
    let grid = 12;
    let part1_bunny = cells(&h.shot("part1", 0.0).expect("shot"), SIZE, whole, grid);
    h.viewer().select("title").expect("title");
    h.open_presenter([1280, 800]);
    let next = |h: &mut Headless| {
        let presenter = h.presenter_shot().expect("presenter shot");
        let placed = h.presenter_placed();
        let rect = placed
            .iter()
            .find(|p| p.what == "presenter: next")
            .expect("the next picture")
            .rect;
        cells(&presenter, [1280, 800], rect, grid)
    };
    let before = next(&mut h);
    assert!(
        worst_cell(&before, &part1_bunny) < 24.0,
        "the built-in bunny"
    );
    assert_eq!(
        h.presenter()
            .and_then(|p| p.next_viewer())
            .map(|v| v.msaa_samples()),
        Some(h.viewer().msaa_samples()),
        "multisampled as the audience window is"
    );
    assert_eq!(h.viewer().msaa_samples(), 4);

    h.open_as(&[kaiten::shell::Intended::Mesh(obj)])
        .expect("open the plate");
    assert_eq!(h.viewer().current_id(), "title");
    let after = next(&mut h);
    let part1_plate = cells(&h.shot("part1", 0.0).expect("shot"), SIZE, whole, grid);
    assert!(
        worst_cell(&part1_bunny, &part1_plate) > 40.0,
        "the plate changes part 1's picture (the check can fail)"
    );
    let off = worst_cell(&after, &part1_plate);
    assert!(off < 24.0, "the next picture shows the plate opened: {off}");
}

#[test]
fn the_readme_gives_the_plan_the_presenter_window_counts() {
    use kaiten::shell::presenter::planned_secs;
    let readme = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/README.md"))
        .expect("README.md");
    let tail = " minutes after the title";
    let at = readme.find(tail).expect("README gives the plan's length");
    let minutes: f64 = readme[..at]
        .rsplit(|c: char| !(c.is_ascii_digit() || c == '.'))
        .next()
        .and_then(|n| n.parse().ok())
        .expect("a number of minutes before it");
    // The presenter's window shows the plan as minutes and seconds of the registry's entries.
    assert_eq!(
        minutes * 60.0,
        planned_secs(),
        "README says {minutes} minutes; the registry's entries after the title sum to {} s",
        planned_secs()
    );
    let from_registry: f64 = REGISTRY[1..]
        .iter()
        .map(|e| f64::from(e.minutes) * 60.0)
        .sum();
    assert_eq!(planned_secs(), from_registry);
}

#[test]
fn the_presenters_notes_fit_the_window_or_scroll_on_the_conclusion() {
    use kaiten::text::Lang;
    let size = [1280, 800];
    let window = egui::Rect::from_min_size(egui::Pos2::ZERO, egui::vec2(1280.0, 800.0));
    let mut h = headless();
    for lang in [Lang::Ja, Lang::En] {
        let look = h.viewer().look();
        h.viewer().set_look(kaiten::shell::Look { lang, ..look });
        h.viewer().select("conclusion").expect("conclusion");
        h.open_presenter(size);
        h.presenter_shot().expect("presenter shot");
        let placed = h.presenter_placed();
        let notes = placed
            .iter()
            .find(|p| p.what == "presenter: notes")
            .unwrap_or_else(|| panic!("no notes in {placed:?}"));
        // Shown inside the window: where the notes are longer than their column, the rest is
        // reached with the scroll bar, never cut off by the window's edge.
        assert!(
            window.contains_rect(notes.clip),
            "{lang:?}: the notes' column {:?} leaves the window",
            notes.clip
        );
        assert!(
            notes.clip.contains_rect(notes.rect) || notes.scrolled[1],
            "{lang:?}: notes at {:?} run past their column {:?} with no scroll",
            notes.rect,
            notes.clip
        );
        assert!(notes.rect.height() > 100.0, "{lang:?}: {notes:?}");
    }
}

#[test]
fn the_next_screen_picture_leaves_no_background_work_running() {
    // Compression fits its PCA and sweeps its codec in the background when it is built; its
    // picture, next after smoothing, is drawn before that is done and must not keep it going.
    let mut h = headless();
    h.viewer().select("smoothing").expect("smoothing");
    h.open_presenter([1280, 800]);
    h.presenter_shot().expect("presenter shot");
    let next = h
        .presenter()
        .and_then(|p| p.next_viewer())
        .expect("the next screen's viewer");
    assert_eq!(next.current_id(), "compression");
    assert!(
        !next.busy(),
        "compression's work still runs for the picture"
    );
}
