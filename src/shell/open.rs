//! Opening files (command line, drag and drop): an OBJ becomes the subject mesh, a motion
//! goes to every demo that shows motions. The errors are the readers' own typed ones
//! ([`MocapError`], [`MeshError`]); which reader a file goes to is decided once, here (OBJ or
//! not), and [`mocap::load`] picks BVH or AMC. Files named by a command-line flag
//! (`--mesh`, `--bvh`, `--amc`/`--asf`) go through [`Viewer::open_as`] instead: there the flag
//! decides what the file is meant to be, whatever its extension.

use super::Viewer;
use crate::mesh::{self, MeshError};
use crate::mocap::{self, MocapError, Motion};
use crate::render::Gpu;
use crate::settings::Settings;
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

impl Viewer {
    /// Opens files: `.obj` replaces the subject mesh, a motion (`.bvh`, or `.amc` with its `.asf`
    /// given or found next to it) goes to the demos that show motions. On failure the error is
    /// returned and shown in the window, and what was on show stays.
    pub fn open(&mut self, gpu: &Gpu, paths: &[PathBuf]) -> Result<(), OpenError> {
        let result = self.try_open(gpu, paths);
        self.error = result.as_ref().err().map(OpenError::message);
        if result.is_ok() {
            self.remember(paths.iter().map(PathBuf::as_path));
        }
        result
    }

    /// Puts what was opened in the recent files (an AMC, not its ASF: it is found again).
    fn remember<'a>(&mut self, paths: impl Iterator<Item = &'a Path>) {
        for path in paths {
            if !path
                .extension()
                .is_some_and(|e| e.eq_ignore_ascii_case("asf"))
            {
                self.settings.opened(path);
            }
        }
    }

    /// Opens files whose kind a flag gave ([`Intended`]), in order; errors as [`Viewer::open`].
    pub fn open_as(&mut self, gpu: &Gpu, files: &[Intended]) -> Result<(), OpenError> {
        let result = files.iter().try_for_each(|file| {
            match file {
                Intended::Mesh(path) => self.set_mesh(gpu, &mesh::load_obj(path)?),
                Intended::Bvh(path) => self.show_motion(&mocap::bvh::load(path)?, path),
                Intended::Amc { amc, asf } => {
                    self.show_motion(&mocap::asf_amc::load(asf, amc)?, amc)
                }
            }
            Ok::<(), OpenError>(())
        });
        self.error = result.as_ref().err().map(OpenError::message);
        if result.is_ok() {
            self.remember(files.iter().map(|f| match f {
                Intended::Mesh(p) | Intended::Bvh(p) | Intended::Amc { amc: p, .. } => p.as_path(),
            }));
        }
        result
    }

    fn set_mesh(&mut self, gpu: &Gpu, mesh: &mesh::MeshData) {
        self.renderers.set_subject(gpu, mesh);
        for demo in self.demos.iter_mut() {
            demo.open_mesh(mesh);
        }
        self.opened.mesh = Some(mesh.clone());
    }

    fn try_open(&mut self, gpu: &Gpu, paths: &[PathBuf]) -> Result<(), OpenError> {
        let is = |p: &Path, ext: &str| p.extension().is_some_and(|e| e.eq_ignore_ascii_case(ext));
        let asf = paths.iter().find(|p| is(p, "asf"));
        let has_amc = paths.iter().any(|p| is(p, "amc"));
        for path in paths {
            if is(path, "obj") {
                self.set_mesh(gpu, &mesh::load_obj(path)?);
            } else if is(path, "asf") && has_amc {
                // The skeleton of the AMC beside it, read with it.
            } else {
                let skeleton = match asf {
                    Some(a) if is(path, "amc") => Some(a.clone()),
                    None if is(path, "amc") => Some(mocap::find_asf(path)?),
                    _ => None,
                };
                let motion = mocap::load(path, skeleton.as_deref())?;
                self.show_motion(&motion, path);
            }
        }
        Ok(())
    }

    fn show_motion(&mut self, motion: &Motion, path: &Path) {
        let name = path.file_name().map_or_else(
            || path.display().to_string(),
            |n| n.to_string_lossy().into_owned(),
        );
        // Every demo that shows motions gets it. The view stays on the current demo if it is
        // one of them, else goes to the last one (the motion viewer closes the registry).
        self.opened.motion = Some((motion.clone(), name.clone()));
        let mut accepted = Vec::new();
        for (i, demo) in self.demos.iter_mut().enumerate() {
            if demo.open_motion(motion, &name) {
                self.needs_framing[i] = true;
                accepted.push(i);
            }
        }
        if !accepted.contains(&self.current)
            && let Some(&last) = accepted.last()
        {
            self.current = last;
        }
    }
}

/// The file dialog on show: for any file kaiten opens, or for the skeleton of an AMC whose ASF
/// was not found next to it.
pub(super) struct Dialog {
    dialog: egui_file::FileDialog,
    /// The AMC waiting for this dialog's ASF.
    amc: Option<PathBuf>,
}

impl Dialog {
    /// A dialog in `folder` showing the files whose extension is one of `extensions` (and
    /// folders), titled `title`, its buttons in the current language.
    fn new(folder: Option<&Path>, extensions: &'static [&'static str], title: &str) -> Self {
        let t = &super::TEXT;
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

impl Viewer {
    /// What the window keeps between runs ([`Settings`]): the recent files and last folder as
    /// they are now, with the language, stage mode and UI scale of [`Viewer::look`].
    pub fn settings(&self) -> Settings {
        let look = self.look();
        Settings {
            lang: Some(look.lang),
            stage: look.stage,
            ui_scale: look.ui_scale,
            ..self.settings.clone()
        }
    }

    /// Takes the recent files and last folder of `settings` (the window's, from the settings
    /// file; the look is set apart with [`Viewer::set_look`]).
    pub fn set_settings(&mut self, settings: Settings) {
        self.settings = settings;
    }

    /// Opens the file dialog (Open… and Ctrl+O) in the last folder, showing .bvh, .amc and
    /// .obj files.
    pub fn open_dialog(&mut self) {
        self.dialog = Some(Dialog::new(
            self.settings.last_folder.as_deref(),
            &["bvh", "amc", "obj"],
            super::TEXT.dialog_title.get(),
        ));
    }

    /// True while the file dialog is on show.
    pub fn dialog_visible(&self) -> bool {
        self.dialog.as_ref().is_some_and(|d| d.dialog.visible())
    }

    /// Shows the file dialog if one is open. A chosen file is opened in this frame
    /// ([`Viewer::open_chosen`]); an AMC with no ASF beside it asks for one first.
    pub(super) fn dialog_ui(&mut self, ctx: &egui::Context) {
        let Some(d) = &mut self.dialog else { return };
        let chosen = match d.dialog.show(ctx).state() {
            egui_file::State::Open => return,
            egui_file::State::Selected => d.dialog.path().map(Path::to_path_buf),
            _ => None,
        };
        let amc = d.amc.take();
        self.dialog = None;
        let Some(path) = chosen else { return };
        let is_amc = path
            .extension()
            .is_some_and(|e| e.eq_ignore_ascii_case("amc"));
        match amc {
            Some(amc) => self.chosen = vec![path, amc],
            None if is_amc && mocap::find_asf(&path).is_err() => {
                let name = path.file_name().unwrap_or_default().to_string_lossy();
                let title = super::TEXT.dialog_asf_title.fill(&[("amc", &name)]);
                let mut asf = Dialog::new(path.parent(), &["asf"], &title);
                asf.amc = Some(path);
                self.dialog = Some(asf);
            }
            None => self.chosen = vec![path],
        }
    }

    /// The recent files, as buttons that open them.
    pub(super) fn recent_ui(&mut self, ui: &mut egui::Ui) {
        if ui.button(super::TEXT.open_button.get()).clicked() {
            self.open_dialog();
        }
        if self.settings.recent.is_empty() {
            return;
        }
        ui.label(super::TEXT.recent.get());
        for path in &self.settings.recent {
            let name = path.file_name().unwrap_or_default().to_string_lossy();
            let button = egui::Button::new(egui::RichText::new(name.as_ref()).small()).wrap();
            let response = ui.add(button).on_hover_text(path.display().to_string());
            crate::ui::placed::record(ui, format!("recent: {name}"), response.rect);
            if response.clicked() {
                self.chosen = vec![path.clone()];
            }
        }
    }

    /// Opens what the dialog or the recent list chose (here, where the GPU is at hand for a
    /// mesh); a failure shows in the window as a dropped file's would.
    pub(super) fn open_chosen(&mut self, gpu: &Gpu) {
        let chosen = std::mem::take(&mut self.chosen);
        if !chosen.is_empty() {
            let _ = self.open(gpu, &chosen);
        }
    }
}
