//! Output files that appear whole or not at all.
//!
//! A [`Replace`] writes into a temporary file beside its target and renames it over the target
//! only when [`Replace::commit`] has flushed and synced every byte, so a run that fails, is
//! killed or is stopped by Ctrl+C leaves what was there before untouched, and a full disk is an
//! error rather than a short file. A target that exists and is not a regular file (`/dev/null`,
//! `/dev/full`, a FIFO) is written directly, since it cannot be renamed over; its write errors
//! are still reported.
//!
//! The temporary files of uncommitted writes are listed so that a signal handler can remove
//! them before the process ends ([`remove_pending`]). This module depends on nothing else in
//! the crate.

use std::io::{self, Write};
use std::path::{Path, PathBuf};
use std::sync::Mutex;

/// Temporary files of writes not yet committed or dropped.
static PENDING: Mutex<Vec<PathBuf>> = Mutex::new(Vec::new());

fn pending() -> std::sync::MutexGuard<'static, Vec<PathBuf>> {
    PENDING
        .lock()
        .unwrap_or_else(|poisoned| poisoned.into_inner())
}

/// Removes the temporary files of every write not yet committed: what a signal handler calls
/// before it ends the process, so that no partial output is left behind.
pub fn remove_pending() {
    for path in pending().drain(..) {
        let _ = std::fs::remove_file(path);
    }
}

/// Where a [`Replace`] writes.
enum Sink {
    /// A temporary file beside the target, renamed over it on commit.
    Temp(tempfile::NamedTempFile),
    /// The target itself, which is not a regular file.
    Direct(std::fs::File),
}

/// A file being written: a temporary file beside `target` until [`Replace::commit`]. Dropped
/// without a commit, the temporary file is removed and the target is left as it was.
pub struct Replace {
    sink: Option<Sink>,
    target: PathBuf,
}

impl Replace {
    /// Starts writing `target`: a temporary file in the target's folder (which must exist), or
    /// the target itself when it exists and is not a regular file.
    pub fn create(target: &Path) -> io::Result<Replace> {
        if let Ok(meta) = std::fs::metadata(target)
            && !meta.is_file()
        {
            if meta.is_dir() {
                return Err(io::Error::new(
                    io::ErrorKind::IsADirectory,
                    "is a directory, expected a file",
                ));
            }
            let file = std::fs::OpenOptions::new().write(true).open(target)?;
            return Ok(Replace {
                sink: Some(Sink::Direct(file)),
                target: target.to_path_buf(),
            });
        }
        let dir = match target.parent() {
            Some(d) if !d.as_os_str().is_empty() => d,
            _ => Path::new("."),
        };
        let name = target
            .file_name()
            .map(|n| n.to_string_lossy().into_owned())
            .unwrap_or_default();
        let temp = tempfile::Builder::new()
            .prefix(&format!(".{name}."))
            .suffix(".part")
            .permissions(std::os::unix::fs::PermissionsExt::from_mode(0o666))
            .tempfile_in(dir)?;
        pending().push(temp.path().to_path_buf());
        Ok(Replace {
            sink: Some(Sink::Temp(temp)),
            target: target.to_path_buf(),
        })
    }

    /// A second handle on the file being written, for an encoder that keeps its writer to
    /// the end: what is written through it is part of this write, and [`Replace::commit`]
    /// syncs it too (flush the encoder's buffer before the commit).
    pub fn handle(&self) -> io::Result<std::fs::File> {
        match &self.sink {
            Some(Sink::Temp(t)) => t.as_file().try_clone(),
            Some(Sink::Direct(f)) => f.try_clone(),
            None => Err(io::Error::other("the write is already committed")),
        }
    }

    /// The file this write will replace.
    pub fn target(&self) -> &Path {
        &self.target
    }

    /// Flushes and syncs what was written and renames the temporary file over the target.
    pub fn commit(mut self) -> io::Result<()> {
        self.flush()?;
        match self.sink.take() {
            None => Ok(()),
            Some(Sink::Direct(file)) => sync_direct(&file),
            Some(Sink::Temp(temp)) => {
                temp.as_file().sync_all()?;
                let path = temp.path().to_path_buf();
                let temp = temp.into_temp_path();
                if let Some(held) = batch().as_mut() {
                    // Whole and synced, its file closed; renamed when the batch commits.
                    held.push((temp, std::mem::take(&mut self.target)));
                    return Ok(());
                }
                let result = temp.persist(&self.target).map_err(|e| e.error);
                unlist(&path);
                result
            }
        }
    }
}

/// Syncs a file written directly; devices and pipes that cannot be synced are not an error.
fn sync_direct(file: &std::fs::File) -> io::Result<()> {
    match file.sync_all() {
        Err(e) if matches!(e.raw_os_error(), Some(libc::EINVAL) | Some(libc::EROFS)) => Ok(()),
        r => r,
    }
}

fn unlist(path: &Path) {
    pending().retain(|p| p != path);
}

impl Drop for Replace {
    fn drop(&mut self) {
        if let Some(Sink::Temp(temp)) = &self.sink {
            unlist(temp.path());
        }
    }
}

impl Write for Replace {
    fn write(&mut self, buf: &[u8]) -> io::Result<usize> {
        match &mut self.sink {
            Some(Sink::Temp(t)) => t.write(buf),
            Some(Sink::Direct(f)) => f.write(buf),
            None => Ok(0),
        }
    }

    fn flush(&mut self) -> io::Result<()> {
        match &mut self.sink {
            Some(Sink::Temp(t)) => t.flush(),
            Some(Sink::Direct(f)) => f.flush(),
            None => Ok(()),
        }
    }
}

/// The writes a [`Batch`] holds: each temporary file, whole and synced, and its target. `None`
/// while no batch is open.
type Held = Option<Vec<(tempfile::TempPath, PathBuf)>>;
static BATCH: Mutex<Held> = Mutex::new(None);

fn batch() -> std::sync::MutexGuard<'static, Held> {
    BATCH
        .lock()
        .unwrap_or_else(|poisoned| poisoned.into_inner())
}

/// A set of output files that replace their targets together: while a batch is open,
/// [`Replace::commit`] flushes and syncs its temporary file and closes it, but renames it only
/// when [`Batch::commit`] is called, after every file of the set is whole. A batch dropped
/// without a commit (a later file of the set failed) removes the temporary files it holds, so
/// the set on disk stays as it was: `kaiten record --all` and `kaiten shot --all`. The renames
/// at the end are one `rename(2)` each; a failure among them (a target made a directory
/// meanwhile) leaves the files before it replaced and the rest as they were, and is reported.
/// Files written directly (a target that is a device or a FIFO) are not held.
pub struct Batch(());

impl Batch {
    /// Opens a batch; at most one is open at a time, in the thread that writes the set.
    pub fn begin() -> Batch {
        *batch() = Some(Vec::new());
        Batch(())
    }

    /// Renames every held file over its target, in the order they were committed.
    pub fn commit(self) -> io::Result<()> {
        let held = batch().take().unwrap_or_default();
        let mut held = held.into_iter();
        for (temp, target) in held.by_ref() {
            let path = temp.to_path_buf();
            let result = temp.persist(&target);
            unlist(&path);
            if let Err(e) = result {
                for (rest, _) in held {
                    unlist(&rest);
                }
                return Err(io::Error::new(
                    e.error.kind(),
                    format!("{}: {}", target.display(), e.error),
                ));
            }
        }
        Ok(())
    }
}

impl Drop for Batch {
    fn drop(&mut self) {
        // Dropping each TempPath removes its file.
        for (temp, _) in batch().take().unwrap_or_default() {
            unlist(&temp);
        }
    }
}

/// Writes one line (`format!` arguments) to standard error, ignoring a failure: where a
/// warning or an error message cannot be shown (standard error a closed pipe or a full disk)
/// there is nowhere left to say so, and `eprintln!`, which panics then, would turn a clean
/// exit status into a crash.
pub fn stderr_line(args: std::fmt::Arguments<'_>) {
    let mut err = io::stderr().lock();
    let _ = err
        .write_fmt(args)
        .and_then(|()| err.write_all(b"\n"))
        .and_then(|()| err.flush());
}

/// Writes `bytes` to `target` through a [`Replace`]: all of them or, on failure, nothing.
pub fn write_whole(target: &Path, bytes: &[u8]) -> io::Result<()> {
    let mut file = Replace::create(target)?;
    file.write_all(bytes)?;
    file.commit()
}

// [`remove_pending`] removes every pending write of the process, so it is tested where it is
// used, in a process of its own: tests/hostile/signals.rs.
#[cfg(test)]
mod tests {
    use super::*;

    fn dir(name: &str) -> PathBuf {
        let d = std::env::temp_dir().join(format!("kaiten-files-{name}-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&d);
        std::fs::create_dir_all(&d).expect("temp dir");
        d
    }

    #[test]
    fn an_uncommitted_write_leaves_the_target_and_no_temporary_file() {
        let d = dir("uncommitted");
        let target = d.join("out.txt");
        std::fs::write(&target, "keep").expect("writes");
        {
            let mut w = Replace::create(&target).expect("creates");
            w.write_all(b"new").expect("writes");
        }
        assert_eq!(std::fs::read_to_string(&target).expect("reads"), "keep");
        assert_eq!(std::fs::read_dir(&d).expect("lists").count(), 1);
        write_whole(&target, b"new").expect("commits");
        assert_eq!(std::fs::read_to_string(&target).expect("reads"), "new");
        assert_eq!(std::fs::read_dir(&d).expect("lists").count(), 1);
    }

    #[test]
    fn a_full_device_is_an_error() {
        let err = write_whole(Path::new("/dev/full"), &[0u8; 1 << 16]).expect_err("full");
        assert_eq!(err.raw_os_error(), Some(libc::ENOSPC), "{err}");
        write_whole(Path::new("/dev/null"), b"x").expect("/dev/null takes anything");
    }
}
