//! The one way the subcommands write: standard output through [`Stdout`], files through
//! [`kaiten::files::Replace`].
//!
//! Every write to standard output is checked and the buffer is flushed before a command says it
//! succeeded, so a full disk or a closed terminal is an error with a non-zero exit. A closed
//! pipe (`kaiten fk FILE | head -1`) is not: the command ends quietly with exit status 0, as
//! `ls | head` does ([`is_broken_pipe`], read by `main`).

use std::io::{self, BufWriter, StdoutLock, Write};

/// Why writing to standard output failed; carried inside the `io::Error` the writer returns
/// so that `main` can tell a closed pipe on standard output from one elsewhere.
#[derive(Debug, thiserror::Error)]
#[error("cannot write to standard output ({0})")]
pub struct StdoutFailed(io::Error);

/// Standard output, buffered; every error names standard output.
pub struct Stdout(BufWriter<StdoutLock<'static>>);

/// Standard output for one command's whole output. Call [`Stdout::finish`] at the end.
pub fn stdout() -> Stdout {
    Stdout(BufWriter::with_capacity(1 << 16, io::stdout().lock()))
}

fn wrap(e: io::Error) -> io::Error {
    io::Error::new(e.kind(), StdoutFailed(e))
}

impl Stdout {
    /// Flushes what is buffered, reporting any error.
    pub fn finish(mut self) -> io::Result<()> {
        self.flush()
    }
}

impl Write for Stdout {
    fn write(&mut self, buf: &[u8]) -> io::Result<usize> {
        self.0.write(buf).map_err(wrap)
    }

    fn flush(&mut self) -> io::Result<()> {
        self.0.flush().map_err(wrap)
    }
}

/// Whether `err` is standard output closed by its reader (EPIPE): a quiet end, exit status 0.
pub fn is_broken_pipe(err: &anyhow::Error) -> bool {
    err.chain().any(|e| {
        e.downcast_ref::<io::Error>()
            .and_then(|io| io.get_ref())
            .and_then(|inner| inner.downcast_ref::<StdoutFailed>())
            .is_some_and(|s| s.0.kind() == io::ErrorKind::BrokenPipe)
    })
}

/// Writes one line (`format!` arguments) to standard output and flushes it at once: for the
/// few lines a long command prints as it goes (paths written, progress).
pub fn line(args: std::fmt::Arguments<'_>) -> io::Result<()> {
    let mut out = io::stdout().lock();
    out.write_fmt(args)
        .and_then(|()| out.write_all(b"\n"))
        .and_then(|()| out.flush())
        .map_err(wrap)
}

/// A progress bar of `total` steps counted in `unit`s on standard error, drawn only when that
/// is a terminal: a long command shows it is working, and a pipe or a log gets nothing.
pub fn progress(total: usize, unit: &str) -> indicatif::ProgressBar {
    use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};
    use std::io::IsTerminal as _;
    let target = if io::stderr().is_terminal() {
        ProgressDrawTarget::stderr()
    } else {
        ProgressDrawTarget::hidden()
    };
    let bar = ProgressBar::with_draw_target(Some(total as u64), target);
    let template =
        format!("{{msg:>14}} [{{bar:30}}] {{pos}}/{{len}} {unit}, {{elapsed}} (eta {{eta}})");
    if let Ok(style) = ProgressStyle::with_template(&template) {
        bar.set_style(style.progress_chars("=> "));
    }
    bar
}

/// A name from a file, as printed in a terminal or a message: control characters (ANSI escape
/// sequences among them) and other invisible characters escaped as Rust does (`\u{1b}`), the
/// rest as it is.
pub fn shown(name: &str) -> std::borrow::Cow<'_, str> {
    if !name.chars().any(char::is_control) {
        return name.into();
    }
    name.chars()
        .map(|c| {
            if c.is_control() {
                c.escape_default().to_string()
            } else {
                c.to_string()
            }
        })
        .collect::<String>()
        .into()
}

/// A CSV field per RFC 4180: quoted, with quotes doubled, when it holds a comma, a quote or a
/// line break; control characters escaped as [`shown`] does.
pub fn csv_field(field: &str) -> std::borrow::Cow<'_, str> {
    let field = shown(field);
    if field.contains([',', '"', '\n', '\r']) {
        format!("\"{}\"", field.replace('"', "\"\"")).into()
    } else {
        field
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_are_escaped_and_csv_fields_quoted() {
        assert_eq!(shown("Hips"), "Hips");
        assert_eq!(shown("a\u{1b}[31mb"), "a\\u{1b}[31mb");
        assert_eq!(csv_field("Che,st"), "\"Che,st\"");
        assert_eq!(csv_field("say \"hi\""), "\"say \"\"hi\"\"\"");
        assert_eq!(csv_field("plain"), "plain");
    }
}
