//! Opening files (command line, drag and drop): an OBJ becomes the subject mesh, a motion
//! goes to every demo that shows motions. The errors are the readers' own typed ones
//! ([`MocapError`], [`MeshError`]); which reader a file goes to is decided once, here (OBJ or
//! not), and [`mocap::load`] picks BVH or AMC.

use super::Viewer;
use crate::mesh::{self, MeshError};
use crate::mocap::{self, MocapError, Motion};
use crate::render::Gpu;
use std::path::{Path, PathBuf};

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

impl Viewer {
    /// Opens files: `.obj` replaces the subject mesh, a motion (`.bvh`, or `.amc` with its `.asf`
    /// given or found next to it) goes to the demos that show motions. On failure the error is
    /// returned and shown in the window, and what was on show stays.
    pub fn open(&mut self, gpu: &Gpu, paths: &[PathBuf]) -> Result<(), OpenError> {
        let result = self.try_open(gpu, paths);
        self.error = result.as_ref().err().map(ToString::to_string);
        result
    }

    fn try_open(&mut self, gpu: &Gpu, paths: &[PathBuf]) -> Result<(), OpenError> {
        let is = |p: &Path, ext: &str| p.extension().is_some_and(|e| e.eq_ignore_ascii_case(ext));
        let asf = paths.iter().find(|p| is(p, "asf"));
        let has_amc = paths.iter().any(|p| is(p, "amc"));
        for path in paths {
            if is(path, "obj") {
                let mesh = mesh::load_obj(path)?;
                self.renderers.set_subject(gpu, &mesh);
                for demo in &mut self.demos {
                    demo.open_mesh(&mesh);
                }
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
