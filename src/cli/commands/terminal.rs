//! What every command prints beside its result: the note on converted parameters and the
//! progress line on a terminal.

use std::io::IsTerminal;

/// Prints the note on converted parameters: on stdout as the header of text output, on stderr
/// beside JSON (so stdout stays one JSON document).
pub(super) fn print_conversion_note(note: &Option<String>, json: bool) {
    match note {
        Some(note) if json => eprintln!("{note}"),
        Some(note) => println!("{note}"),
        None => {}
    }
}

/// A progress line on a terminal (stderr), nothing otherwise.
pub(super) fn progress(message: &str) {
    if std::io::stderr().is_terminal() {
        eprint!("\r\x1b[2K{message}");
    }
}

pub(super) fn progress_done() {
    if std::io::stderr().is_terminal() {
        eprint!("\r\x1b[2K");
    }
}

/// The result's validity warnings on stderr, one line each (also with `--json`, whose
/// `warnings` holds them too).
pub(super) fn print_warnings(warnings: &[crate::results::validity::Warning]) {
    for w in warnings {
        eprintln!("warning: {}", w.message);
    }
}
