use crate::params::{ParameterSpec, Phi0, parse_angle};
use clap::{Args, Parser, Subcommand};

mod params;
mod runs;
pub use params::ParamArgs;
pub use runs::*;

/// Symbolic-numeric toolkit for the Twistcar vehicle: closed-form coefficients, determinants,
/// the paper's errata, simulation and figures.
#[derive(Parser, Debug)]
#[command(name = "twistcar", version, about, long_about = None)]
pub struct Cli {
    #[command(subcommand)]
    pub command: Command,
}

#[derive(Subcommand, Debug)]
pub enum Command {
    /// Expansion coefficients a2, b2, a4, b4, d4, a6 (of v, eq 13) and v1_a2, v1_a4, v1_a6 (of
    /// the forward speed v1) about phi0 = 0 or pi, all closed forms.
    Coeffs {
        #[command(flatten)]
        params: ParamArgs,
        /// Expansion point of the series: 0 (folded) or pi (straight), also `folded`, `straight`,
        /// `180deg` (the expansion and the exact formula are
        /// about these); default: the preset's, required without a preset.
        #[arg(long)]
        phi0: Option<Phi0>,
        /// Also the mean acceleration's Taylor coefficients a2 .. aN of v and v1, computed
        /// from the exact formula (even N, 2..40).
        #[arg(long)]
        order: Option<usize>,
        /// Print a2, a4, a6 of v and v1 as LaTeX instead: each the derived closed form in an
        /// `aligned` block of ~80-character lines, then its value at this vehicle.
        #[arg(long, conflicts_with_all = ["json", "order"])]
        latex: bool,
        /// With --latex: only these coefficients, comma-separated (of v: a2, a4, a6; of v1:
        /// v1_a2, v1_a4, v1_a6).
        #[arg(long, requires = "latex", value_delimiter = ',',
              value_parser = clap::builder::PossibleValuesParser::new(crate::output::latex::COEFFICIENT_NAMES))]
        only: Vec<String>,
        /// Print one JSON object instead of text.
        #[arg(long)]
        json: bool,
    },
    /// The exact mean acceleration at each amplitude (one quadrature per period, any eps),
    /// beside its series truncated at each even order and, with --simulate, the simulation.
    Meanacc {
        #[command(flatten)]
        params: ParamArgs,
        /// Expansion point of the series: 0 (folded) or pi (straight), also `folded`, `straight`,
        /// `180deg` (the expansion and the exact formula are
        /// about these); default: the preset's, required without a preset.
        #[arg(long)]
        phi0: Option<Phi0>,
        /// Amplitudes, rad, comma-separated.
        #[arg(
            value_parser = parse_angle,
            allow_hyphen_values = true,
            long,
            value_delimiter = ',',
            required = true,
            allow_negative_numbers = true
        )]
        eps: Vec<f64>,
        /// The forward speed v1 (its sign is the direction of travel) or v, eq (13)'s velocity
        /// coordinate (not the direction: about phi0 = pi it grows the other way).
        #[arg(long, value_enum, default_value = "v1")]
        velocity: VelocityArg,
        /// Highest series order shown (even, 2..40).
        #[arg(long, default_value_t = 10)]
        order: usize,
        /// Also simulate the reduced ODE from rest (10 periods) at each amplitude.
        #[arg(long)]
        simulate: bool,
        /// A picture of the exact mean acceleration, the series at each order and the simulated
        /// points against eps up to the largest amplitude (SVG, PNG or PDF by the extension),
        /// with the curve's CSV beside it.
        #[arg(long)]
        plot: Option<std::path::PathBuf>,
        /// Print one JSON object instead of text.
        #[arg(long)]
        json: bool,
    },
    /// Where the direction of motion reverses: every sign change of the exact mean
    /// acceleration in (0, eps-max], the truncated series' estimates and the series' radius of
    /// convergence.
    Reversal {
        #[command(flatten)]
        params: ParamArgs,
        /// Expansion point of the series: 0 (folded) or pi (straight), also `folded`, `straight`,
        /// `180deg` (the expansion and the exact formula are
        /// about these); default: the preset's, required without a preset.
        #[arg(long)]
        phi0: Option<Phi0>,
        /// The forward speed v1 (its sign is the direction of travel) or v, eq (13)'s velocity
        /// coordinate (not the direction: about phi0 = pi it grows the other way).
        #[arg(long, value_enum, default_value = "v1")]
        velocity: VelocityArg,
        /// Largest amplitude searched, rad.
        #[arg(value_parser = parse_angle, allow_hyphen_values = true, long, default_value_t = std::f64::consts::PI, allow_negative_numbers = true)]
        eps_max: f64,
        /// Highest series order of the estimates (even, 4..40).
        #[arg(long, default_value_t = 10)]
        order: usize,
        /// A picture of the exact mean acceleration over (0, eps-max] with its sign changes, the
        /// series' roots and the radius of convergence marked (SVG, PNG or PDF by the
        /// extension), with the curve's CSV beside it.
        #[arg(long)]
        plot: Option<std::path::PathBuf>,
        /// Print one JSON object instead of text.
        #[arg(long)]
        json: bool,
    },
    /// Determinant Delta of eq (31)'s matrix A and its principal minors (Table 2).
    Dets {
        #[command(flatten)]
        params: ParamArgs,
        /// Steering angle phi, rad.
        #[arg(value_parser = parse_angle, allow_hyphen_values = true, long, allow_negative_numbers = true)]
        phi: f64,
        /// Print one JSON object instead of text.
        #[arg(long)]
        json: bool,
    },
    /// The errata report: each printed formula the derivation covers, checked.
    Errata {
        /// Print one JSON object instead of text.
        #[arg(long)]
        json: bool,
    },
    /// Simulate the vehicle from rest (dimensional; a nondimensional-only vehicle gets l1 = 1 m,
    /// m1 = 1 kg).
    Simulate(SimulateArgs),
    /// Series against simulation and the exact formula: the mean acceleration at several
    /// amplitudes, the errors of the series truncated at orders 2, 4, 6, 8 and their log-log
    /// slopes (expected 4, 6, 8, 10).
    Verify {
        #[command(flatten)]
        params: ParamArgs,
        /// Expansion point of the series: 0 (folded) or pi (straight), also `folded`, `straight`,
        /// `180deg` (the expansion and the exact formula are
        /// about these); default: the preset's, required without a preset.
        #[arg(long)]
        phi0: Option<Phi0>,
        /// Amplitudes, comma-separated (at least two, all > 0).
        #[arg(value_parser = parse_angle, allow_hyphen_values = true, long, value_delimiter = ',', default_values_t = crate::results::verification::DEFAULT_EPS, allow_negative_numbers = true)]
        eps: Vec<f64>,
        /// Print one JSON object instead of text.
        #[arg(long)]
        json: bool,
    },
    /// Reversal-region map over two nondimensional parameters: signs of a2, a4 and the region
    /// a2 a4 < 0 where the direction of motion reverses with the amplitude. A picture (SVG, PNG
    /// or PDF) and a CSV.
    Map(MapArgs),
    /// Steady periodic motion of the hybrid (friction) model from rest: skid-state fractions,
    /// Delta theta, S, v, W, cost of transport, psi.
    Periodic(PeriodicArgs),
    /// The steady motion with rolling resistance, exactly (one quadrature per period): its mean
    /// speeds, the Floquet multiplier a run from rest settles by, the settling time and the
    /// order-eps^2 series.
    Steady(SteadyArgs),
    /// Frequency sweep of the steady periodic motion, in parallel; one CSV row per frequency, and
    /// with --plot a picture of it.
    Sweep(SweepArgs),
    /// Join the CSVs of a sharded sweep or map (`--shard K/N` or a Slurm array) into the CSV,
    /// sidecar and summary (a sweep's) or picture (a map's) the whole run writes on one machine,
    /// after checking that every shard ran with the same inputs and that the rows cover the
    /// grid exactly once.
    Merge {
        /// The shards' CSVs (each with its sidecar `<stem>.json` beside it), in any order.
        #[arg(required = true)]
        shards: Vec<std::path::PathBuf>,
        /// The merged CSV (its sidecar is written beside it).
        #[arg(long, default_value = "sweep.csv")]
        out: std::path::PathBuf,
        /// Also the summary `sweep --summary` writes, recomputed on the merged rows
        /// (transitions across shard boundaries located by bisection).
        #[arg(long)]
        summary: Option<std::path::PathBuf>,
        /// For map shards: the picture to draw (SVG, PNG or PDF by the extension; default: --out
        /// with .png).
        #[arg(long)]
        picture: Option<std::path::PathBuf>,
        /// Write nothing; print the shard numbers K still to run, comma-separated (for
        /// `sbatch --array=...`), or nothing if the grid is complete.
        #[arg(long)]
        missing: bool,
    },
    /// Follow the branch of steady periodic motions of the hybrid model in a parameter
    /// (pseudo-arclength continuation from the motion reached from rest): Floquet multipliers
    /// along it, and its grazing bifurcations, folds and multiplier crossings located.
    Continue(ContinueArgs),
    /// Write every figure and report this version can make into a folder.
    Figures {
        /// Output folder.
        #[arg(long, default_value = "figures")]
        out: std::path::PathBuf,
        /// Picture formats, comma-separated: svg (vector, drawn first), png (rasterised from the
        /// SVG at twice its pixels), pdf (converted from the SVG, fonts embedded).
        #[arg(long, value_delimiter = ',', default_value = "svg,png")]
        format: Vec<FormatArg>,
    },
}

#[derive(clap::ValueEnum, Clone, Copy, Debug, PartialEq, Eq)]
pub enum FormatArg {
    Svg,
    Png,
    Pdf,
}

/// A flag's value: one number, or a range `from:to:step` (the grid axes of `sweep`).
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Values {
    One(f64),
    Range { from: f64, to: f64, step: f64 },
}

fn values_with(text: &str, one: impl Fn(&str) -> Result<f64, String>) -> Result<Values, String> {
    match text.split(':').collect::<Vec<_>>().as_slice() {
        [x] => Ok(Values::One(one(x)?)),
        [from, to, step] => Ok(Values::Range {
            from: one(from)?,
            to: one(to)?,
            step: one(step)?,
        }),
        _ => Err(format!(
            "`{text}` is neither one value nor a range from:to:step"
        )),
    }
}

/// A number or a range of numbers.
pub fn parse_values(text: &str) -> Result<Values, String> {
    values_with(text, |x| {
        x.trim()
            .parse::<f64>()
            .map_err(|_| format!("`{x}` is not a number"))
    })
}

/// An angle or a range of angles ([`parse_angle`] for each end and the step).
pub fn parse_angle_values(text: &str) -> Result<Values, String> {
    values_with(text, parse_angle)
}

#[derive(Args, Debug, Clone)]
pub struct InputArgs {
    /// Centre of the steering oscillation, rad: any angle (a number, pi, -pi, pi/N, N*pi, 30deg,
    /// folded = 0 or straight = pi; a
    /// simulation needs no expansion point); default: the preset's, required without a preset.
    #[arg(long, value_parser = parse_angle, allow_hyphen_values = true, allow_negative_numbers = true)]
    pub phi0: Option<f64>,
    /// Steering amplitude, rad; default: the preset's, required without a preset. `sweep` also
    /// takes a range from:to:step (a grid axis).
    #[arg(value_parser = parse_angle_values, allow_hyphen_values = true, long, allow_negative_numbers = true)]
    pub eps: Option<Values>,
    /// Steering frequency, rad/s; default: the preset's, required without a preset.
    #[arg(long, allow_negative_numbers = true)]
    pub omega: Option<f64>,
    /// phi = phi0 + eps sin(omega t) (sin) or eps cos(omega t) (cos; robot-hybrid's default).
    #[arg(long, value_enum)]
    pub phase: Option<PhaseArg>,
}

/// Coulomb friction and the flat vehicle's contact geometry (Section 4).
#[derive(Args, Debug, Clone)]
pub struct FrictionArgs {
    /// Friction coefficient, > 0. `sweep` also takes a range from:to:step (a grid axis).
    #[arg(long, value_parser = parse_values, allow_hyphen_values = true, allow_negative_numbers = true)]
    pub mu: Option<Values>,
    /// Half the rear axle's track, m, > 0. `sweep` also takes a range from:to:step.
    #[arg(long, value_parser = parse_values, allow_hyphen_values = true, allow_negative_numbers = true)]
    pub d: Option<Values>,
    /// Gravity, m/s^2, > 0.
    #[arg(long, allow_negative_numbers = true)]
    pub g: Option<f64>,
    /// vector: eq (28) with the true positions; printed: eq (29) as printed.
    #[arg(long, value_enum, default_value = "vector")]
    pub normal_forces: NormalForcesArg,
}

/// Viscous rolling resistance of the wheel pairs (README, "Rolling resistance").
#[derive(Args, Debug, Clone, Default)]
pub struct RollingArgs {
    /// Rolling resistance K1,K2 of the rear and front wheel pairs, N s/m, each >= 0: a force
    /// k_i u_i against axle i's rolling speed u_i and a torque k_i d_i^2 omega_i against its
    /// turning. Default: none (the paper's ideal model).
    #[arg(long, value_delimiter = ',', allow_negative_numbers = true)]
    pub rolling: Option<Vec<f64>>,
    /// Half-tracks D1,D2 of the rear and front wheel pairs, m, each >= 0 (the lever of their
    /// turning resistance); needs --rolling. Default: 0,0.
    #[arg(long, value_delimiter = ',', allow_negative_numbers = true)]
    pub track: Option<Vec<f64>>,
}
