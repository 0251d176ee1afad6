//! One file per subcommand. Each takes its typed options from [`super::options`] and does the
//! work, writing its files only after everything it reports was computed.

mod coeffs;
mod continuation;
mod curve;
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
mod terminal;
mod verify;

use super::args::{Cli, Command};
use super::options;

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
    Figures {
        out: std::path::PathBuf,
        formats: crate::figures::render::Formats,
    },
}

/// Plans the command, refuses colliding paths (nothing computed or written), then runs it.
/// Every command's files appear together when it ends, or none do
/// ([`crate::output::files::all_or_none`]).
pub fn run(cli: Cli, argv: &[String]) -> anyhow::Result<()> {
    let planned = plan(cli, argv)?;
    planned.files().check()?;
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
            only,
            json,
        } => Planned::Coeffs(options::CoeffsOptions::new(
            &params,
            phi0,
            order,
            (latex, only),
            json,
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
    /// Every file the command will write or read. `figures` writes fixed names into its folder:
    /// it takes no file path.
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
            Planned::Figures { out, formats } => figures::run(&out, formats),
        }
    }
}
