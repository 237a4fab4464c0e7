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

impl Viewer {
    /// Opens files: `.obj` replaces the subject mesh, a motion (`.bvh`, or `.amc` with its `.asf`
    /// given or found next to it) goes to the demos that show motions. On failure the error is
    /// returned and shown in the window, and what was on show stays.
    pub fn open(&mut self, gpu: &Gpu, paths: &[PathBuf]) -> Result<(), OpenError> {
        let result = self.try_open(gpu, paths);
        self.error = result.as_ref().err().map(ToString::to_string);
        result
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
        self.error = result.as_ref().err().map(ToString::to_string);
        result
    }

    fn set_mesh(&mut self, gpu: &Gpu, mesh: &mesh::MeshData) {
        self.renderers.set_subject(gpu, mesh);
        for demo in &mut self.demos {
            demo.open_mesh(mesh);
        }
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
