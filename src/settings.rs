//! What the window keeps between runs: language, stage mode, UI scale, the last folder a file
//! came from and the recent files, as JSON in the platform's config directory
//! (`directories`: ~/.config/kaiten/settings.json on Linux), or in `$KAITEN_CONFIG_DIR` when
//! that is set (the tests). A missing file is the defaults; a bad or old one is ignored with a
//! one-line warning, never a crash; `kaiten --reset-settings` removes it.
//!
//! `kaiten shot` never reads it: a headless shot depends on its flags only.

use crate::text::Lang;
use std::path::{Path, PathBuf};

/// Most recent files kept.
pub const MAX_RECENT: usize = 8;

/// The settings file's name in its directory.
const FILE_NAME: &str = "settings.json";

/// Largest settings file read (a settings file is a few hundred bytes; anything bigger is not
/// one of ours).
const MAX_BYTES: u64 = 64 * 1024;

/// The settings.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct Settings {
    /// The language; `None` follows the locale.
    pub lang: Option<Lang>,
    /// Stage mode.
    pub stage: bool,
    /// The UI scale outside stage mode.
    pub ui_scale: f32,
    /// The folder the file dialog opens in.
    pub last_folder: Option<PathBuf>,
    /// Files opened, most recent first (an AMC's ASF is found next to it again).
    pub recent: Vec<PathBuf>,
}

impl Default for Settings {
    fn default() -> Self {
        Self {
            lang: None,
            stage: false,
            ui_scale: 1.0,
            last_folder: None,
            recent: Vec::new(),
        }
    }
}

impl Settings {
    /// The settings file: in `$KAITEN_CONFIG_DIR` if set, else the platform's config directory
    /// for kaiten; `None` where there is no home directory.
    pub fn path() -> Option<PathBuf> {
        match std::env::var_os("KAITEN_CONFIG_DIR") {
            Some(dir) if !dir.is_empty() => Some(PathBuf::from(dir).join(FILE_NAME)),
            _ => directories::ProjectDirs::from("", "", "kaiten")
                .map(|d| d.config_dir().join(FILE_NAME)),
        }
    }

    /// The settings in `path`, and a one-line warning when the file exists but cannot be used
    /// (unreadable, too big, not JSON, unknown fields, a scale out of range): then the defaults.
    pub fn load(path: &Path) -> (Settings, Option<String>) {
        let warn = |why: String| {
            (
                Settings::default(),
                Some(format!(
                    "{}: ignored ({why}); using the default settings",
                    path.display()
                )),
            )
        };
        // A regular file of at most MAX_BYTES read, whatever size it reports: a FIFO or a
        // symlink to a device is refused before it is read (it could block or never end).
        match crate::mocap::read_limited(path, MAX_BYTES) {
            Err(e) if e.kind() == std::io::ErrorKind::NotFound => (Settings::default(), None),
            Err(e) => warn(e.to_string()),
            Ok(bytes) => Settings::from_bytes(&bytes, path),
        }
    }

    /// The settings in `bytes`, the content of the settings file `path` (which only labels the
    /// warning): as [`Settings::load`] once the file is read.
    pub fn from_bytes(bytes: &[u8], path: &Path) -> (Settings, Option<String>) {
        let warn = |why: String| {
            (
                Settings::default(),
                Some(format!(
                    "{}: ignored ({why}); using the default settings",
                    path.display()
                )),
            )
        };
        let Ok(text) = std::str::from_utf8(bytes) else {
            return warn("not UTF-8 text".to_string());
        };
        // A byte-order mark (an editor's) is not part of the JSON.
        match serde_json::from_str::<Settings>(text.trim_start_matches('\u{feff}')) {
            Ok(s) if !(0.5..=4.0).contains(&s.ui_scale) => {
                warn(format!("UI scale {} is not from 0.5 to 4", s.ui_scale))
            }
            Ok(s) => (s, None),
            Err(e) => warn(e.to_string()),
        }
    }

    /// Writes the settings to `path` (its directory made if need be), through a temporary
    /// file renamed into place so that a crash never leaves half a file.
    pub fn save(&self, path: &Path) -> std::io::Result<()> {
        if let Some(dir) = path.parent() {
            std::fs::create_dir_all(dir)?;
        }
        let json = serde_json::to_string_pretty(self).map_err(std::io::Error::other)?;
        crate::files::write_whole(path, (json + "\n").as_bytes())
    }

    /// Puts `file` first in the recent files (once), keeping [`MAX_RECENT`], and remembers
    /// its folder.
    pub fn opened(&mut self, file: &Path) {
        self.recent.retain(|p| p != file);
        self.recent.insert(0, file.to_path_buf());
        self.recent.truncate(MAX_RECENT);
        if let Some(dir) = file.parent().filter(|d| !d.as_os_str().is_empty()) {
            self.last_folder = Some(dir.to_path_buf());
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn temp_dir(name: &str) -> PathBuf {
        let dir =
            std::env::temp_dir().join(format!("kaiten-settings-{name}-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        dir
    }

    #[test]
    fn settings_round_trip_and_a_missing_file_is_the_defaults() {
        let path = temp_dir("round-trip").join(FILE_NAME);
        assert_eq!(Settings::load(&path), (Settings::default(), None));
        let mut s = Settings {
            lang: Some(Lang::Ja),
            stage: true,
            ui_scale: 1.5,
            ..Settings::default()
        };
        s.opened(Path::new("/data/walk.bvh"));
        s.save(&path).expect("saves");
        assert_eq!(Settings::load(&path), (s, None));
    }

    #[test]
    fn a_bad_or_old_file_is_ignored_with_one_line() {
        let dir = temp_dir("bad");
        std::fs::create_dir_all(&dir).expect("dir");
        let path = dir.join(FILE_NAME);
        for bad in [
            "not json",
            r#"{"lang": "fr"}"#,
            r#"{"ui_scale": 40}"#,
            r#"{"colour": "red"}"#,
            "[1, 2]",
        ] {
            std::fs::write(&path, bad).expect("writes");
            let (s, warning) = Settings::load(&path);
            assert_eq!(s, Settings::default(), "{bad}");
            let warning = warning.unwrap_or_else(|| panic!("{bad}: no warning"));
            assert!(
                warning.contains("settings.json") && !warning.contains('\n'),
                "{warning}"
            );
        }
    }

    #[test]
    fn a_byte_order_mark_is_not_an_error() {
        let dir = temp_dir("bom");
        std::fs::create_dir_all(&dir).expect("dir");
        let path = dir.join(FILE_NAME);
        std::fs::write(&path, "\u{feff}{\"stage\": true}").expect("writes");
        let (s, warning) = Settings::load(&path);
        assert!(s.stage && warning.is_none(), "{warning:?}");
    }

    #[test]
    fn recent_files_are_most_recent_first_without_repeats() {
        let mut s = Settings::default();
        for i in 0..12 {
            s.opened(Path::new(&format!("/m/{i}.bvh")));
        }
        s.opened(Path::new("/m/5.bvh"));
        assert_eq!(s.recent.len(), MAX_RECENT);
        assert_eq!(s.recent[0], Path::new("/m/5.bvh"));
        assert_eq!(s.recent.iter().filter(|p| p.ends_with("5.bvh")).count(), 1);
        assert_eq!(s.last_folder.as_deref(), Some(Path::new("/m")));
    }
}
