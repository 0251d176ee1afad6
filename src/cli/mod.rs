//! The `twistcar` command line: clap arguments -> typed options (once) -> run -> output.

mod args;
mod commands;
mod options;

pub use args::Cli;
use clap::Parser;

/// Parses the arguments and runs the command. Usage errors are reported in one line naming the
/// flag; `--help` and `--version` print as usual.
pub fn run(args: impl IntoIterator<Item = std::ffi::OsString>) -> anyhow::Result<()> {
    let cli = match Cli::try_parse_from(args) {
        Ok(cli) => cli,
        Err(e)
            if matches!(
                e.kind(),
                clap::error::ErrorKind::DisplayHelp | clap::error::ErrorKind::DisplayVersion
            ) =>
        {
            e.print()?;
            return Ok(());
        }
        Err(e) => {
            let text = e.to_string();
            let first = text
                .lines()
                .next()
                .unwrap_or("invalid arguments")
                .trim_start_matches("error: ");
            anyhow::bail!("{first}");
        }
    };
    commands::run(cli)
}
