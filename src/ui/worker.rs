//! One background job at a time for a demo: [`Worker`] runs the heavy library calls (a
//! smoothing run, a PCA fit, a rate–distortion sweep, the FK benchmark) off the UI thread and
//! shows a spinner line while they run.
//!
//! Why: a smoothing run of a CMU clip or a PCA fit takes 20–90 ms in release and a sweep or the
//! benchmark several times that, too long for a frame. A demo hands the call to its worker,
//! keeps drawing what it has and polls for the answer in `update`. Only the demo on show is
//! updated, so a demo that is never opened never computes.

use crate::ui::palette;
use std::sync::Arc;
use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};
use std::sync::mpsc::{Receiver, TryRecvError, channel};
use std::thread::JoinHandle;

/// How far a background job has got: `done` of `total` steps, and whether it was cancelled.
#[derive(Debug, Default)]
pub struct Progress {
    done: AtomicUsize,
    total: AtomicUsize,
    cancelled: AtomicBool,
}

/// What a cancelled job's thread unwinds with (quietly: no panic message).
struct Cancelled;

impl Progress {
    /// Sets the number of steps the job will take.
    pub fn set_total(&self, total: usize) {
        self.total.store(total, Ordering::Relaxed);
    }

    /// One more step done. In a cancelled job it ends the job instead, as [`Progress::check`].
    pub fn step(&self) {
        self.check();
        self.done.fetch_add(1, Ordering::Relaxed);
    }

    /// Ends a cancelled job: the thread unwinds from here, whatever library call it is inside,
    /// and its result is never made. For the loops of jobs that count no steps (the FK
    /// benchmark's samples).
    pub fn check(&self) {
        if self.cancelled.load(Ordering::Relaxed) {
            std::panic::resume_unwind(Box::new(Cancelled));
        }
    }

    /// (done, total).
    pub fn get(&self) -> (usize, usize) {
        (
            self.done.load(Ordering::Relaxed),
            self.total.load(Ordering::Relaxed),
        )
    }
}

/// A job for a [`Worker`]: what it computes, reporting progress.
type Job<T> = Box<dyn FnOnce(&Progress) -> T + Send>;

/// A running job: where its result comes, its progress, its label and its thread.
type Running<T> = (Receiver<T>, Arc<Progress>, String, JoinHandle<()>);

/// One background job at a time, latest request wins: a request while a job runs (or while a
/// cancelled one is still stopping) waits as the pending one (replacing any older pending one),
/// so dragging a slider never piles up threads on a two-core machine. Results come back through
/// [`Worker::poll`], called from `update`.
pub struct Worker<T> {
    running: Option<Running<T>>,
    pending: Option<(String, Job<T>)>,
    /// The thread of a cancelled job, until it has ended.
    stopping: Option<JoinHandle<()>>,
    error: Option<String>,
}

impl<T: Send + 'static> Default for Worker<T> {
    fn default() -> Self {
        Self {
            running: None,
            pending: None,
            stopping: None,
            error: None,
        }
    }
}

impl<T: Send + 'static> Worker<T> {
    /// Runs `job` on a worker thread now, or after the running one (`label` names it in the
    /// "computing…" line).
    pub fn request(
        &mut self,
        label: impl Into<String>,
        job: impl FnOnce(&Progress) -> T + Send + 'static,
    ) {
        let (label, job): (String, Job<T>) = (label.into(), Box::new(job));
        if self.running.is_some() || self.stopping() {
            self.pending = Some((label, job));
        } else {
            self.start(label, job);
        }
    }

    fn start(&mut self, label: String, job: Job<T>) {
        let (tx, rx) = channel();
        let progress = Arc::new(Progress::default());
        let shared = progress.clone();
        let spawned = std::thread::Builder::new()
            .name("kaiten-worker".into())
            // A failed send means the demo is gone; nobody wants the result.
            .spawn(move || drop(tx.send(job(&shared))));
        match spawned {
            Ok(thread) => self.running = Some((rx, progress, label, thread)),
            Err(e) => {
                let text = super::widgets::TEXT.worker_no_thread;
                self.error = Some(text.fill(&[("label", &label), ("error", &e)]));
            }
        }
    }

    /// The finished job's result, if one finished since the last call; starts the pending job
    /// (once a cancelled one has stopped). A job that panicked gives `None` and leaves its
    /// message in [`Worker::error`].
    pub fn poll(&mut self) -> Option<T> {
        if self.running.is_none() && !self.stopping() {
            if let Some((label, job)) = self.pending.take() {
                self.start(label, job);
            }
            return None;
        }
        let (rx, _, label, _) = self.running.as_ref()?;
        let result = match rx.try_recv() {
            Ok(value) => Some(value),
            Err(TryRecvError::Empty) => return None,
            Err(TryRecvError::Disconnected) => {
                let text = super::widgets::TEXT.worker_failed;
                self.error = Some(text.fill(&[("label", label)]));
                None
            }
        };
        self.running = None;
        if let Some((label, job)) = self.pending.take() {
            self.start(label, job);
        }
        result
    }

    /// Whether the thread of a cancelled job still runs: it ends at the job's next step (or
    /// [`Progress::check`]), and a new job waits for it.
    pub fn stopping(&self) -> bool {
        self.stopping.as_ref().is_some_and(|t| !t.is_finished())
    }

    /// Cancels the running job (it stops at its next step) and the waiting one; what the demo
    /// shows stays as it was. True if there was a job.
    pub fn cancel(&mut self) -> bool {
        self.pending = None;
        let Some((_, progress, _, thread)) = self.running.take() else {
            return false;
        };
        progress.cancelled.store(true, Ordering::Relaxed);
        self.stopping = Some(thread);
        true
    }

    /// Whether a job is running (or waiting).
    pub fn busy(&self) -> bool {
        self.running.is_some() || self.pending.is_some()
    }

    /// Why the last job gave no result, if it did not.
    pub fn error(&self) -> Option<&str> {
        self.error.as_deref()
    }

    /// A spinner and "label… done/total" while a job runs, or the last error; the line wraps
    /// in a narrow panel (a long label in a row of its own would widen the panel past the
    /// window while the job runs).
    pub fn status_ui(&self, ui: &mut egui::Ui) {
        if let Some((_, progress, label, _)) = &self.running {
            ui.horizontal_wrapped(|ui| {
                ui.spinner();
                match progress.get() {
                    (done, total) if total > 1 => {
                        crate::ui::wrap::rich(ui, format!("{label}… {done}/{total}"))
                    }
                    _ => crate::ui::wrap::rich(ui, format!("{label}…")),
                };
            });
        } else if let Some(error) = &self.error {
            crate::ui::wrap::colored(ui, palette::ERROR_RED, error);
        }
    }
}
