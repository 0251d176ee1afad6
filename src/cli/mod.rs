//! The `twistcar` command line: clap arguments -> typed options (once) -> run -> output.

mod args;
mod commands;
mod options;

pub use args::Cli;
use clap::Parser;

/// Parses the arguments and runs the command. Usage errors are reported in one line naming the
/// flag; `--help` and `--version` print as usual.
pub fn run(args: impl IntoIterator<Item = std::ffi::OsString>) -> anyhow::Result<()> {
    match parse(args)? {
        Some((cli, argv)) => commands::run(cli, &argv),
        None => Ok(()),
    }
}

/// Every file the command line would write or read, planned as the command plans it (nothing
/// runs, nothing is checked beyond the options); `None` for `--help` and `--version`.
pub fn file_plan(
    args: impl IntoIterator<Item = std::ffi::OsString>,
) -> anyhow::Result<Option<crate::output::plan::FilePlan>> {
    Ok(match parse(args)? {
        Some((cli, argv)) => Some(commands::plan(cli, &argv)?.files()),
        None => None,
    })
}

/// clap's parse with its errors in one line naming the flag; `None` once `--help` or
/// `--version` has been printed.
fn parse(
    args: impl IntoIterator<Item = std::ffi::OsString>,
) -> anyhow::Result<Option<(Cli, Vec<String>)>> {
    let args: Vec<std::ffi::OsString> = args.into_iter().collect();
    let argv: Vec<String> = args
        .iter()
        .map(|a| a.to_string_lossy().into_owned())
        .collect();
    let cli = match Cli::try_parse_from(&args) {
        Ok(cli) => cli,
        Err(e)
            if matches!(
                e.kind(),
                clap::error::ErrorKind::DisplayHelp | clap::error::ErrorKind::DisplayVersion
            ) =>
        {
            e.print()?;
            return Ok(None);
        }
        Err(e) => {
            // one line: clap's message, the valid values of a refused one, its tips (a
            // mistyped flag's nearest match) and the pointer to --help
            let text = e.to_string();
            let first = text
                .lines()
                .next()
                .unwrap_or("invalid arguments")
                .trim_start_matches("error: ");
            let valid = text
                .lines()
                .filter_map(|l| l.trim().strip_prefix("[possible values: "))
                .map(|l| format!(" (valid: {})", l.trim_end_matches(']')))
                .next()
                .unwrap_or_default();
            // a message that ends in a colon lists what it means on the lines below
            let listed: Vec<&str> = if first.ends_with(':') {
                text.lines()
                    .skip(1)
                    .map(str::trim)
                    .take_while(|l| !l.is_empty() && !l.starts_with("Usage:"))
                    .collect()
            } else {
                vec![]
            };
            let first = if listed.is_empty() {
                format!("{first}{valid}")
            } else {
                format!("{first} {}{valid}", listed.join(", "))
            };
            let tips: Vec<&str> = text
                .lines()
                .filter_map(|l| l.trim().strip_prefix("tip: "))
                .collect();
            let tips = if tips.is_empty() {
                String::new()
            } else {
                format!(" (tip: {})", tips.join("; "))
            };
            anyhow::bail!("{first}{tips}; try '--help'");
        }
    };
    Ok(Some((cli, argv)))
}

/// Every flag of every subcommand that has no help line, as `subcommand --flag` (empty when all
/// are documented; a test keeps it so).
pub fn undocumented_flags() -> Vec<String> {
    use clap::CommandFactory;
    let cli = Cli::command();
    let mut missing = vec![];
    for sub in cli.get_subcommands() {
        for arg in sub.get_arguments() {
            let builtin = matches!(arg.get_id().as_str(), "help" | "version");
            if !builtin && arg.get_help().is_none() && arg.get_long_help().is_none() {
                missing.push(format!("{} --{}", sub.get_name(), arg.get_id()));
            }
        }
    }
    missing
}
