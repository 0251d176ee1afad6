use std::process::ExitCode;

fn main() -> ExitCode {
    // `twistcar ... | head` ends quietly, as other Unix tools do, instead of panicking on the
    // closed pipe (Rust ignores SIGPIPE by default)
    #[cfg(unix)]
    // SAFETY: restoring the default disposition of one signal before any thread starts.
    unsafe {
        libc::signal(libc::SIGPIPE, libc::SIG_DFL);
    }
    match twistcar::cli::run(std::env::args_os()) {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("error: {e:#}");
            ExitCode::from(2)
        }
    }
}
