//! Files as a desktop app's users expect: Ctrl+O opens the file dialog (and Escape closes it),
//! a recent file opens with one click, and what was opened becomes the first recent file.

use crate::common;

use kaiten::headless::Headless;
use kaiten::settings::Settings;

#[test]
fn ctrl_o_opens_the_file_dialog_and_escape_closes_it() {
    let mut headless = Headless::new([960, 540]).expect("a GPU adapter");
    headless.viewer().select("quiz").expect("quiz");
    headless.frame(0.0);
    assert!(!headless.viewer().dialog_visible());
    headless.press_with(egui::Key::O, egui::Modifiers::COMMAND);
    headless.frame(0.0);
    headless.frame(0.0);
    assert!(
        headless.viewer().dialog_visible(),
        "Ctrl+O shows the dialog"
    );
    // While it is open, the presenter keys do not switch demos behind it.
    headless.press(egui::Key::ArrowRight);
    headless.frame(0.0);
    assert_eq!(headless.viewer().current_id(), "quiz");
    headless.press(egui::Key::Escape);
    headless.frame(0.0);
    headless.frame(0.0);
    assert!(!headless.viewer().dialog_visible(), "Escape closes it");
    assert!(
        !headless.viewer().overview_open(),
        "the dialog's Escape is its own, not the overview's"
    );
}

#[test]
fn a_recent_file_opens_with_one_click_and_opening_puts_a_file_first() {
    let (Some(bvh), Some(jumps)) = (
        common::data::data_path("mocap/cmu_05_06_dance.bvh"),
        common::data::data_path("mocap/cmu_01_01_jumps.bvh"),
    ) else {
        return;
    };
    let mut headless = Headless::new([1280, 720]).expect("a GPU adapter");
    headless.viewer().set_settings(Settings {
        recent: vec![bvh.clone()],
        ..Settings::default()
    });
    // The demo list (with the recent files) is beside the demos, not on the talk's slides.
    headless.viewer().select("quiz").expect("quiz");
    headless.frame(0.0);
    let placed = headless.lay_out([1280, 720]);
    let button = placed
        .iter()
        .find(|p| p.what == "recent: cmu_05_06_dance.bvh")
        .unwrap_or_else(|| panic!("no recent-file button in {placed:?}"));
    headless.click(button.rect.center());
    headless.frame(0.0);
    headless.frame(0.0);
    assert_eq!(headless.viewer().error(), None);
    // The dance went to the demos that show motions; the view moved to one of them.
    assert_ne!(headless.viewer().current_id(), "quiz");

    headless.open(std::slice::from_ref(&jumps)).expect("opens");
    let settings = headless.viewer().settings();
    assert_eq!(settings.recent, vec![jumps.clone(), bvh]);
    assert_eq!(settings.last_folder.as_deref(), jumps.parent());
}

/// A file that fails to open shows its error in the language on show: in Japanese with the
/// file and line and no English sentence (the readers' messages are in the string table too),
/// and F2 switches the banner with everything else.
#[test]
fn the_error_banner_speaks_the_language_on_show() {
    use kaiten::shell::Look;
    use kaiten::text::Lang;
    let dir = std::path::PathBuf::from(env!("CARGO_TARGET_TMPDIR"));
    let bvh = dir.join("banner.bvh");
    std::fs::write(&bvh, "HIERARCHY\nROOT Hips\n{\n  OFFSET 0 zero 0\n").expect("a temp file");
    let obj = dir.join("banner.obj");
    std::fs::write(&obj, "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n").expect("a temp file");
    let mut headless = Headless::new([960, 540]).expect("a GPU adapter");
    headless.viewer().set_look(Look {
        lang: Lang::Ja,
        stage: false,
        ui_scale: 1.0,
    });
    for (path, line) in [(&bvh, 4), (&obj, 4)] {
        assert!(headless.open(std::slice::from_ref(path)).is_err());
        headless.frame(0.0);
        let banner = headless.viewer().error().expect("a banner");
        assert!(banner.starts_with("開けませんでした: "), "{banner}");
        let at = format!("{} の {line} 行目: ", path.display());
        assert!(banner.contains(&at), "{banner:?} lacks {at:?}");
        assert_eq!(common::data::english_run(&banner), None, "{banner}");
    }
    headless.press(egui::Key::F2);
    headless.frame(0.0);
    let banner = headless.viewer().error().expect("a banner");
    let at = format!("Could not open: {}:4: expected ", obj.display());
    assert!(banner.starts_with(&at), "{banner:?} lacks {at:?}");
    assert!(common::data::english_run(&banner).is_some(), "{banner}");
}
