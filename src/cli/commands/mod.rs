//! One file per subcommand. Each takes its typed options from [`super::options`] and does the
//! work, writing its files only after everything it reports was computed.

mod bench;
mod coeffs;
mod continuation;
mod dets;
mod errata;
mod figures;
mod map;
mod meanacc;
mod merge;
mod periodic;
mod reversal;
mod shards;
mod simulate;
mod steady;
mod sweep;
mod verify;

use super::args::{Cli, Command};
use super::options;
use std::io::IsTerminal;

/// A command's options, parsed and checked, before it runs.
pub enum Planned {
    Coeffs(options::CoeffsOptions),
    Meanacc(options::MeanaccOptions),
    Reversal(options::ReversalOptions),
    Dets(options::DetsOptions),
    Errata {
        json: bool,
    },
    Simulate(options::SimulateOptions),
    Verify(options::VerifyOptions),
    Map(options::MapOptions),
    Periodic(options::PeriodicOptions),
    Steady(options::SteadyOptions),
    Sweep(options::SweepOptions),
    Merge(options::MergeOptions),
    Continue(options::ContinueOptions),
    Bench {
        json: bool,
        peers: Option<bench::Peers>,
    },
    Figures {
        out: std::path::PathBuf,
        formats: crate::figures::render::Formats,
    },
}

/// Plans the command, refuses colliding paths (nothing computed or written), then runs it.
/// Every command's files appear together when it ends, or none do
/// ([`crate::output::files::all_or_none`]); the bench, which writes and removes a scratch folder
/// of figures, writes through.
pub fn run(cli: Cli, argv: &[String]) -> anyhow::Result<()> {
    let planned = plan(cli, argv)?;
    planned.files().check()?;
    if matches!(planned, Planned::Bench { .. }) {
        return planned.run();
    }
    crate::output::files::all_or_none(|| planned.run())
}

/// The typed options of the parsed command line.
pub fn plan(cli: Cli, argv: &[String]) -> anyhow::Result<Planned> {
    Ok(match cli.command {
        Command::Coeffs {
            params,
            phi0,
            order,
            latex,
            json,
        } => Planned::Coeffs(options::CoeffsOptions::new(
            &params, phi0, order, latex, json,
        )?),
        Command::Meanacc {
            params,
            phi0,
            eps,
            velocity,
            order,
            simulate,
            plot,
            json,
        } => Planned::Meanacc(options::MeanaccOptions::new(
            &params,
            phi0,
            &eps,
            velocity,
            order,
            simulate,
            plot.as_deref(),
            json,
        )?),
        Command::Reversal {
            params,
            phi0,
            velocity,
            eps_max,
            order,
            plot,
            json,
        } => Planned::Reversal(options::ReversalOptions::new(
            &params,
            phi0,
            velocity,
            eps_max,
            order,
            plot.as_deref(),
            json,
        )?),
        Command::Dets { params, phi, json } => {
            Planned::Dets(options::DetsOptions::new(&params, phi, json)?)
        }
        Command::Errata { json } => Planned::Errata { json },
        Command::Simulate(args) => Planned::Simulate((&args).try_into()?),
        Command::Verify {
            params,
            phi0,
            eps,
            json,
        } => Planned::Verify(options::VerifyOptions::new(&params, phi0, &eps, json)?),
        Command::Map(args) => {
            let mut o: options::MapOptions = (&args).try_into()?;
            o.command = shards::recorded_command(&argv[1..]);
            Planned::Map(o)
        }
        Command::Periodic(args) => Planned::Periodic((&args).try_into()?),
        Command::Steady(args) => Planned::Steady((&args).try_into()?),
        Command::Sweep(args) => {
            let mut o: options::SweepOptions = (&args).try_into()?;
            o.command = shards::recorded_command(&argv[1..]);
            Planned::Sweep(o)
        }
        Command::Merge {
            shards,
            out,
            summary,
            picture,
            missing,
        } => Planned::Merge(options::MergeOptions::new(
            &shards,
            &out,
            summary.as_deref(),
            picture.as_deref(),
            missing,
        )?),
        Command::Continue(args) => Planned::Continue((&args).try_into()?),
        Command::Bench {
            json,
            peer_python,
            peers,
        } => {
            let peers = match peer_python {
                Some(python) => Some(bench::Peers {
                    python,
                    dir: options::peer_folder(peers.as_deref())?,
                }),
                None => None,
            };
            Planned::Bench { json, peers }
        }
        Command::Figures { out, format } => Planned::Figures {
            out: options::figures_folder(&out)?,
            formats: crate::figures::render::Formats {
                svg: format.contains(&super::args::FormatArg::Svg),
                png: format.contains(&super::args::FormatArg::Png),
                pdf: format.contains(&super::args::FormatArg::Pdf),
            },
        },
    })
}

impl Planned {
    /// Every file the command will write or read. `figures` writes fixed names into its folder
    /// and the bench a scratch folder of its own: neither takes a file path.
    pub fn files(&self) -> crate::output::plan::FilePlan {
        use crate::output::plan::FilePlan;
        match self {
            Planned::Meanacc(o) => o.files(),
            Planned::Reversal(o) => o.files(),
            Planned::Simulate(o) => o.files(),
            Planned::Map(o) => o.files(),
            Planned::Steady(o) => o.files(),
            Planned::Sweep(o) => o.files(),
            Planned::Merge(o) => o.files(),
            Planned::Continue(o) => o.files(),
            Planned::Coeffs(_)
            | Planned::Dets(_)
            | Planned::Errata { .. }
            | Planned::Verify(_)
            | Planned::Periodic(_)
            | Planned::Bench { .. }
            | Planned::Figures { .. } => FilePlan::new(),
        }
    }

    fn run(self) -> anyhow::Result<()> {
        match self {
            Planned::Coeffs(o) => coeffs::run(o),
            Planned::Meanacc(o) => meanacc::run(o),
            Planned::Reversal(o) => reversal::run(o),
            Planned::Dets(o) => dets::run(o),
            Planned::Errata { json } => errata::run(json),
            Planned::Simulate(o) => simulate::run(o),
            Planned::Verify(o) => verify::run(o),
            Planned::Map(o) => map::run(o),
            Planned::Periodic(o) => periodic::run(o),
            Planned::Steady(o) => steady::run(o),
            Planned::Sweep(o) => sweep::run(o),
            Planned::Merge(o) => merge::run(o),
            Planned::Continue(o) => continuation::run(o),
            Planned::Bench { json, peers } => bench::run(json, peers),
            Planned::Figures { out, formats } => figures::run(&out, formats),
        }
    }
}

/// Prints the note on converted parameters: on stdout as the header of text output, on stderr
/// beside JSON (so stdout stays one JSON document).
fn print_conversion_note(note: &Option<String>, json: bool) {
    match note {
        Some(note) if json => eprintln!("{note}"),
        Some(note) => println!("{note}"),
        None => {}
    }
}

/// A progress line on a terminal (stderr), nothing otherwise.
fn progress(message: &str) {
    if std::io::stderr().is_terminal() {
        eprint!("\r\x1b[2K{message}");
    }
}

fn progress_done() {
    if std::io::stderr().is_terminal() {
        eprint!("\r\x1b[2K");
    }
}

/// `<stem>.csv` beside a picture of `curve`, with its sidecar.
pub fn write_curve(
    picture: &std::path::Path,
    curve: &crate::results::series::MeanAccelerationCurve,
    p: &crate::params::Nondimensional,
    phi0: crate::params::Phi0,
    velocity: crate::asymptotics::reversal::Velocity,
) -> anyhow::Result<()> {
    let rows: Vec<usize> = (0..curve.eps.len()).collect();
    crate::output::files::write_table(
        &picture.with_extension("csv"),
        &crate::output::tables::mean_acceleration_curve(curve),
        &rows,
        crate::output::files::Header::Written,
        serde_json::json!({
            "parameters": p,
            "phi0": phi0.radians(),
            "phi0_label": phi0.to_string(),
            "velocity": velocity,
            "exact": "asymptotics::exact",
            "series": "the Taylor coefficients of the exact mean acceleration (Cauchy integral), summed to each order",
        }),
    )
}
