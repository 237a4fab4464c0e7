//! Autoplay in the window: F5 plays the current demo's script live, through the same viewer
//! the window drives; any other key or a mouse button hands control back at that state.

use kaiten::headless::Headless;

/// The current demo's readouts, as text (they compare whole).
fn readouts(headless: &mut Headless) -> String {
    format!("{:?}", headless.viewer().readouts())
}

/// Frames of `dt` seconds for `secs` seconds, as the window draws them.
fn run(headless: &mut Headless, secs: f32, dt: f32) {
    for _ in 0..(secs / dt).round() as usize {
        headless.frame(dt);
    }
}

#[test]
fn f5_plays_the_script_live_and_a_key_hands_control_back_where_it_was() {
    let mut headless = Headless::new([640, 360]).expect("a GPU adapter");
    headless.set_deterministic(true);
    // The composition demo stands still until its angle moves: only the script moves it.
    headless.viewer().select("composition").expect("demo");
    run(&mut headless, 0.5, 0.1);
    let before = readouts(&mut headless);
    run(&mut headless, 1.0, 0.1);
    assert_eq!(readouts(&mut headless), before, "standing still");
    headless.press(egui::Key::F5);
    run(&mut headless, 4.0, 0.1);
    assert!(headless.viewer().script_playing());
    let playing = readouts(&mut headless);
    assert_ne!(playing, before, "F5 played nothing");
    run(&mut headless, 1.0, 0.1);
    assert_ne!(
        readouts(&mut headless),
        playing,
        "the script stopped by itself"
    );
    // H (hide the panels) is the presenter's: the script stops and the state stays.
    headless.press(egui::Key::H);
    headless.frame(0.1);
    assert!(
        !headless.viewer().script_playing(),
        "a key did not hand back"
    );
    let handed = readouts(&mut headless);
    run(&mut headless, 2.0, 0.1);
    assert_eq!(readouts(&mut headless), handed, "the script went on");
    // F5 again plays it from the start; a click on the view hands back too.
    headless.press(egui::Key::F5);
    run(&mut headless, 3.0, 0.1);
    assert!(headless.viewer().script_playing());
    let centre = headless.viewer().view_rect().center();
    headless.click(centre);
    headless.frame(0.1);
    assert!(
        !headless.viewer().script_playing(),
        "a click did not hand back"
    );
}

#[test]
fn f5_is_in_the_help_in_both_languages() {
    let f5 = kaiten::shell::KEYS
        .iter()
        .find(|(name, _)| name.en == "F5")
        .expect("F5 listed in the shell's keys (F1)");
    assert!(f5.1.en.contains("by itself"), "{}", f5.1.en);
    assert!(f5.1.ja.contains("自動"), "{}", f5.1.ja);
    assert!(kaiten::shell::is_shell_key(egui::Key::F5));
}
