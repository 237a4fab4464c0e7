//! The files part of the viewer: what a command-line flag says a file is ([`Intended`]), the
//! readers' typed errors ([`OpenError`]), the file dialog, and what was opened last.

use crate::mesh::MeshError;
use crate::mocap::MocapError;
use std::path::{Path, PathBuf};

/// A file with what it is meant to be, as a command-line flag says: the reader is the flag's,
/// not the extension's (`--mesh walk.bvh` is read as an OBJ and fails as one).
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Intended {
    /// `--mesh`: an OBJ mesh.
    Mesh(PathBuf),
    /// `--bvh`: a BVH motion.
    Bvh(PathBuf),
    /// `--amc` with its `--asf` skeleton.
    Amc {
        /// The AMC motion.
        amc: PathBuf,
        /// Its ASF skeleton.
        asf: PathBuf,
    },
}

/// Why files could not be opened: a reader's error, naming the file (and line).
#[derive(Debug, thiserror::Error)]
pub enum OpenError {
    /// A motion file (or its skeleton).
    #[error(transparent)]
    Mocap(#[from] MocapError),
    /// A mesh.
    #[error(transparent)]
    Mesh(#[from] MeshError),
}

impl OpenError {
    /// The reader's message, in either language.
    pub fn message(&self) -> crate::text::Message {
        match self {
            OpenError::Mocap(e) => e.message(),
            OpenError::Mesh(e) => e.message(),
        }
    }
}

/// Files: kept settings, the dialog, what was opened.
#[derive(Default)]
pub(super) struct Files {
    /// The recent files and the last folder (the window keeps them in the settings file).
    pub(super) settings: crate::settings::Settings,
    /// The file dialog, while one is on show.
    pub(super) dialog: Option<Dialog>,
    /// Files the dialog or the recent list chose this frame.
    pub(super) chosen: Vec<std::path::PathBuf>,
    /// What was opened last, offered again to a demo put back in its opening state.
    pub(super) opened: Opened,
}

/// The last mesh and the last motion (with its name) opened: what every demo shows now.
#[derive(Default)]
pub(super) struct Opened {
    pub(super) mesh: Option<crate::mesh::MeshData>,
    pub(super) motion: Option<(crate::mocap::Motion, String)>,
    /// How many files have been opened: another viewer showing the same files
    /// ([`super::viewer::Viewer::follow_opened`]) compares it with its own.
    pub(super) count: u64,
}

/// The file dialog on show: for any file kaiten opens, or for the skeleton of an AMC whose ASF
/// was not found next to it.
pub(super) struct Dialog {
    pub(super) dialog: egui_file::FileDialog,
    /// The AMC waiting for this dialog's ASF.
    pub(super) amc: Option<PathBuf>,
}

impl Dialog {
    /// A dialog in `folder` showing the files whose extension is one of `extensions` (and
    /// folders), titled `title`, its buttons in the current language.
    pub(super) fn new(
        folder: Option<&Path>,
        extensions: &'static [&'static str],
        title: &str,
    ) -> Self {
        let t = &super::text::TEXT;
        let filter = Box::new(move |p: &Path| {
            p.extension()
                .and_then(|e| e.to_str())
                .is_some_and(|e| extensions.iter().any(|x| e.eq_ignore_ascii_case(x)))
        });
        let mut dialog = egui_file::FileDialog::open_file()
            .title(title)
            .show_files_filter(filter)
            .show_rename(false)
            .show_new_folder(false)
            .open_button_text(t.dialog_open.get().into())
            .cancel_button_text(t.dialog_cancel.get().into())
            .file_label_text(t.dialog_file.get().into())
            .show_hidden_checkbox_text(t.dialog_hidden.get().into())
            .parent_folder_button_hover_text(t.dialog_parent.get().into())
            .refresh_button_hover_text(t.dialog_refresh.get().into())
            .default_size([640.0, 420.0]);
        if let Some(folder) = folder {
            dialog = dialog.initial_path(folder);
        }
        dialog.open();
        Self { dialog, amc: None }
    }
}
