//! Opening files (command line, drag and drop): an OBJ becomes the subject mesh, a motion
//! goes to every demo that shows motions. The errors are the readers' own typed ones
//! ([`MocapError`], [`MeshError`]); which reader a file goes to is decided once, here (OBJ or
//! not), and [`mocap::load`] picks BVH or AMC. Files named by a command-line flag
//! (`--mesh`, `--bvh`, `--amc`/`--asf`) go through [`Viewer::open_as`] instead: there the flag
//! decides what the file is meant to be, whatever its extension.

use super::files::{Dialog, Intended, OpenError};
use super::viewer::Viewer;
use crate::mesh;
use crate::mocap::{self, Motion};
use crate::render::Gpu;
use crate::settings::Settings;
use std::path::{Path, PathBuf};

impl Viewer {
    /// Opens files: `.obj` replaces the subject mesh, a motion (`.bvh`, or `.amc` with its `.asf`
    /// given or found next to it) goes to the demos that show motions. On failure the error is
    /// returned and shown in the window, and what was on show stays.
    pub fn open(&mut self, gpu: &Gpu, paths: &[PathBuf]) -> Result<(), OpenError> {
        let result = self.try_open(gpu, paths);
        self.overlay.error = result.as_ref().err().map(OpenError::message);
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
                self.files.settings.opened(path);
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
        self.overlay.error = result.as_ref().err().map(OpenError::message);
        if result.is_ok() {
            self.remember(files.iter().map(|f| match f {
                Intended::Mesh(p) | Intended::Bvh(p) | Intended::Amc { amc: p, .. } => p.as_path(),
            }));
        }
        result
    }

    fn set_mesh(&mut self, gpu: &Gpu, mesh: &mesh::MeshData) {
        self.gfx.renderers.set_subject(gpu, mesh);
        for demo in self.demos.iter_mut() {
            demo.open_mesh(mesh);
        }
        self.files.opened.mesh = Some(mesh.clone());
        self.files.opened.count += 1;
    }

    /// Opens what `other` has opened (its last mesh and motion) where this viewer has not
    /// yet: the presenter's picture of the next screen shows the files the audience window
    /// shows. True if it opened anything.
    pub(super) fn follow_opened(&mut self, gpu: &Gpu, other: &Viewer) -> bool {
        let theirs = &other.files.opened;
        if self.files.opened.count == theirs.count {
            return false;
        }
        if let Some(mesh) = &theirs.mesh {
            self.set_mesh(gpu, mesh);
        }
        if let Some((motion, name)) = &theirs.motion {
            self.offer_motion(motion, name.clone());
        }
        self.files.opened.count = theirs.count;
        true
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
        self.offer_motion(motion, name);
        self.files.opened.count += 1;
    }

    /// `motion`, called `name`, to every demo that shows motions.
    fn offer_motion(&mut self, motion: &Motion, name: String) {
        // Every demo that shows motions gets it. The view stays on the current demo if it is
        // one of them, else goes to the last one (the motion viewer closes the registry).
        self.files.opened.motion = Some((motion.clone(), name.clone()));
        let mut accepted = Vec::new();
        for (i, demo) in self.demos.iter_mut().enumerate() {
            if demo.open_motion(motion, &name) {
                self.views.needs_framing[i] = true;
                accepted.push(i);
            }
        }
        if !accepted.contains(&self.talk.current)
            && let Some(&last) = accepted.last()
        {
            self.talk.current = last;
        }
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
            ..self.files.settings.clone()
        }
    }

    /// Takes the recent files and last folder of `settings` (the window's, from the settings
    /// file; the look is set apart with [`Viewer::set_look`]).
    pub fn set_settings(&mut self, settings: Settings) {
        self.files.settings = settings;
    }

    /// Opens the file dialog (Open… and Ctrl+O) in the last folder, showing .bvh, .amc and
    /// .obj files.
    pub fn open_dialog(&mut self) {
        self.files.dialog = Some(Dialog::new(
            self.files.settings.last_folder.as_deref(),
            &["bvh", "amc", "obj"],
            super::TEXT.dialog_title.get(),
        ));
    }

    /// True while the file dialog is on show.
    pub fn dialog_visible(&self) -> bool {
        self.files
            .dialog
            .as_ref()
            .is_some_and(|d| d.dialog.visible())
    }

    /// Shows the file dialog if one is open. A chosen file is opened in this frame
    /// ([`Viewer::open_chosen`]); an AMC with no ASF beside it asks for one first.
    pub(super) fn dialog_ui(&mut self, ctx: &egui::Context) {
        let Some(d) = &mut self.files.dialog else {
            return;
        };
        let chosen = match d.dialog.show(ctx).state() {
            egui_file::State::Open => return,
            egui_file::State::Selected => d.dialog.path().map(Path::to_path_buf),
            _ => None,
        };
        let amc = d.amc.take();
        self.files.dialog = None;
        let Some(path) = chosen else { return };
        let is_amc = path
            .extension()
            .is_some_and(|e| e.eq_ignore_ascii_case("amc"));
        match amc {
            Some(amc) => self.files.chosen = vec![path, amc],
            None if is_amc && mocap::find_asf(&path).is_err() => {
                let name = path.file_name().unwrap_or_default().to_string_lossy();
                let title = super::TEXT.dialog_asf_title.fill(&[("amc", &name)]);
                let mut asf = Dialog::new(path.parent(), &["asf"], &title);
                asf.amc = Some(path);
                self.files.dialog = Some(asf);
            }
            None => self.files.chosen = vec![path],
        }
    }

    /// The recent files, as buttons that open them.
    pub(super) fn recent_ui(&mut self, ui: &mut egui::Ui) {
        if ui.button(super::TEXT.open_button.get()).clicked() {
            self.open_dialog();
        }
        if self.files.settings.recent.is_empty() {
            return;
        }
        crate::ui::wrap::rich(ui, super::TEXT.recent.get());
        for path in &self.files.settings.recent {
            let name = path.file_name().unwrap_or_default().to_string_lossy();
            let button = egui::Button::new(egui::RichText::new(name.as_ref()).small()).wrap();
            let response = ui.add(button).on_hover_text(path.display().to_string());
            crate::ui::placed::record(ui, format!("recent: {name}"), response.rect);
            if response.clicked() {
                self.files.chosen = vec![path.clone()];
            }
        }
    }

    /// Opens what the dialog or the recent list chose (here, where the GPU is at hand for a
    /// mesh); a failure shows in the window as a dropped file's would.
    pub(super) fn open_chosen(&mut self, gpu: &Gpu) {
        let chosen = std::mem::take(&mut self.files.chosen);
        if !chosen.is_empty() {
            let _ = self.open(gpu, &chosen);
        }
    }
}
