use crate::params::{ParameterSpec, Phi0, parse_angle};
use clap::{Args, Parser, Subcommand};

mod params;
pub use params::ParamArgs;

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
        /// v (eq 13) or the forward speed v1.
        #[arg(long, value_enum, default_value = "v")]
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
        /// v (eq 13) or the forward speed v1.
        #[arg(long, value_enum, default_value = "v")]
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

#[derive(clap::ValueEnum, Clone, Copy, Debug)]
pub enum ModelArg {
    Noskid,
    Hybrid,
}

#[derive(clap::ValueEnum, Clone, Copy, Debug)]
pub enum NormalForcesArg {
    Vector,
    Printed,
}

#[derive(Args, Debug)]
pub struct SimulateArgs {
    #[command(flatten)]
    pub params: ParamArgs,
    /// noskid: the constrained dynamics of Section 2; hybrid: Coulomb friction (Section 4).
    #[arg(long, value_enum, default_value = "noskid")]
    pub model: ModelArg,
    #[command(flatten)]
    pub input: InputArgs,
    #[command(flatten)]
    pub friction: FrictionArgs,
    #[command(flatten)]
    pub rolling: RollingArgs,
    /// End time, s.
    #[arg(long, default_value_t = 100.0, allow_negative_numbers = true)]
    pub t_end: f64,
    /// Output spacing, s.
    #[arg(long, default_value_t = 0.05, allow_negative_numbers = true)]
    pub dt: f64,
    /// Relative tolerance of the integrator.
    #[arg(long, default_value_t = 1e-10)]
    pub rtol: f64,
    /// CSV of every sample.
    #[arg(long)]
    pub out: Option<std::path::PathBuf>,
    /// Time plot of v1, theta and the constraint forces; SVG, PNG or PDF by the extension
    /// (.svg, .png, .pdf).
    #[arg(long)]
    pub plot: Option<std::path::PathBuf>,
    /// Print the final sample as JSON.
    #[arg(long)]
    pub json: bool,
}

#[derive(Args, Debug)]
pub struct SteadyArgs {
    #[command(flatten)]
    pub params: ParamArgs,
    #[command(flatten)]
    pub input: InputArgs,
    #[command(flatten)]
    pub rolling: RollingArgs,
    /// v_p(t) and v1(t) over one period at the quadrature's nodes (CSV, with a JSON sidecar).
    #[arg(long)]
    pub csv: Option<std::path::PathBuf>,
    /// Print one JSON object instead of text.
    #[arg(long)]
    pub json: bool,
}

#[derive(Args, Debug)]
pub struct PeriodicArgs {
    #[command(flatten)]
    pub params: ParamArgs,
    #[command(flatten)]
    pub input: InputArgs,
    #[command(flatten)]
    pub friction: FrictionArgs,
    #[command(flatten)]
    pub rolling: RollingArgs,
    /// Also start from N seeded initial velocities and report each distinct steady motion
    /// (skid-state sequence and S) with the fraction of starts that reach it.
    #[arg(long, default_value_t = 0)]
    pub starts: usize,
    /// Print one JSON object instead of text.
    #[arg(long)]
    pub json: bool,
}

#[derive(Args, Debug)]
pub struct SweepArgs {
    #[command(flatten)]
    pub params: ParamArgs,
    #[command(flatten)]
    pub input: InputArgs,
    #[command(flatten)]
    pub friction: FrictionArgs,
    #[command(flatten)]
    pub rolling: RollingArgs,
    /// Lowest frequency, rad/s (default: Section 5.2's grid).
    #[arg(long, default_value_t = crate::results::SECTION5_SWEEP.0, allow_negative_numbers = true)]
    pub omega_min: f64,
    /// Highest frequency, rad/s.
    #[arg(long, default_value_t = crate::results::SECTION5_SWEEP.1, allow_negative_numbers = true)]
    pub omega_max: f64,
    /// Frequency step, rad/s (the last frequency is --omega-max where the steps reach it, never
    /// beyond it).
    #[arg(long, default_value_t = crate::results::SECTION5_SWEEP.2, allow_negative_numbers = true)]
    pub step: f64,
    /// Instead of --step: this many frequencies from --omega-min to --omega-max, both included.
    #[arg(long, conflicts_with = "step")]
    pub count: Option<usize>,
    /// Also start each frequency from N seeded initial velocities; the CSV's `motions` column
    /// counts the distinct steady motions reached (the other columns stay those from rest).
    #[arg(long, default_value_t = 0)]
    pub starts: usize,
    /// Run only shard K of N (K/N, 1-based): contiguous blocks of the grid whose CSVs
    /// concatenate, in order, to the whole (only shard 1 writes the header); `twistcar merge`
    /// joins them with their summary. Without it, inside a Slurm array task, K and N come from
    /// SLURM_ARRAY_TASK_ID, _MIN and _COUNT.
    #[arg(long)]
    pub shard: Option<String>,
    /// CSV output, one row per frequency.
    #[arg(long, default_value = "sweep.csv")]
    pub out: std::path::PathBuf,
    /// Plot of the sweep (time in each skid state, Delta theta, S and v, W/|S| against omega);
    /// SVG, PNG or PDF by the extension (.svg, .png, .pdf).
    #[arg(long)]
    pub plot: Option<std::path::PathBuf>,
    /// JSON summary: the skid-state transitions located by bisection on omega (to 1e-4 rad/s),
    /// the optimal frequencies in the practical range, and the failed frequencies.
    #[arg(long)]
    pub summary: Option<std::path::PathBuf>,
}

#[derive(Args, Debug)]
pub struct ContinueArgs {
    #[command(flatten)]
    pub params: ParamArgs,
    #[command(flatten)]
    pub input: InputArgs,
    #[command(flatten)]
    pub friction: FrictionArgs,
    /// The parameter to follow the branch in.
    #[arg(long, value_enum, default_value = "omega")]
    pub parameter: ParameterArg,
    /// Where the branch starts (default for omega: Section 5.2's lowest frequency; required
    /// for the others).
    #[arg(long, allow_negative_numbers = true)]
    pub from: Option<f64>,
    /// Where it ends (default for omega: Section 5.2's highest frequency).
    #[arg(long, allow_negative_numbers = true)]
    pub to: Option<f64>,
    /// CSV output, one row per point of the branch.
    #[arg(long, default_value = "continue.csv")]
    pub out: std::path::PathBuf,
    /// Bifurcation diagram (S, Delta theta and the multipliers' moduli against the parameter);
    /// SVG, PNG or PDF by the extension.
    #[arg(long)]
    pub plot: Option<std::path::PathBuf>,
    /// Print one JSON object (the branch with its bifurcations) instead of text.
    #[arg(long)]
    pub json: bool,
}

#[derive(clap::ValueEnum, Clone, Copy, Debug)]
pub enum ParameterArg {
    Omega,
    Mu,
    Eps,
    D,
}

#[derive(clap::ValueEnum, Clone, Copy, Debug)]
pub enum PhaseArg {
    Sin,
    Cos,
}

#[derive(Args, Debug)]
pub struct MapArgs {
    /// The fixed parameters (the two mapped ones are overridden).
    #[command(flatten)]
    pub params: ParamArgs,
    /// Expansion point of the series: 0 (folded) or pi (straight), also `folded`, `straight`,
    /// `180deg`; default: the preset's, required without
    /// a preset.
    #[arg(long)]
    pub phi0: Option<Phi0>,
    /// Parameter on the horizontal axis (alpha, beta1, beta2, eta1, eta2, kappa).
    #[arg(long)]
    pub x: String,
    /// Parameter on the vertical axis.
    #[arg(long)]
    pub y: String,
    /// Range of x as MIN:MAX.
    #[arg(long)]
    pub x_range: String,
    /// Range of y as MIN:MAX.
    #[arg(long)]
    pub y_range: String,
    /// Cells along x.
    #[arg(long, default_value_t = 400)]
    pub nx: usize,
    /// Cells along y.
    #[arg(long, default_value_t = 400)]
    pub ny: usize,
    /// Coefficients of v (eq 13) or of the forward speed v1.
    #[arg(long, value_enum, default_value = "v")]
    pub velocity: VelocityArg,
    /// Marker at X,Y (repeatable).
    #[arg(long, allow_negative_numbers = true)]
    pub marker: Vec<String>,
    /// Beside the 4th-order map, the exact one: with --eps the sign of the exact mean
    /// acceleration at that amplitude, with --reversal the first amplitude where it changes sign.
    #[arg(long)]
    pub exact: bool,
    /// With --exact: the amplitude, rad.
    #[arg(value_parser = parse_angle, allow_hyphen_values = true, long, allow_negative_numbers = true)]
    pub eps: Option<f64>,
    /// With --exact: shade by the first reversal amplitude in (0, --eps-max].
    #[arg(long)]
    pub reversal: bool,
    /// With --exact --eps: rolling resistance RHO1,RHO2 of the rear and front wheel pairs,
    /// nondimensional as the map's parameters are (rho_i = k_i/(m1 omega), each >= 0): the
    /// right panel shows the steady mean speed at --eps, marked where it goes against the
    /// sign of a2.
    #[arg(long, value_delimiter = ',', allow_negative_numbers = true)]
    pub rolling: Option<Vec<f64>>,
    /// With --rolling: half-tracks DELTA1,DELTA2 in units of l1 (delta_i = d_i/l1); default 0,0.
    #[arg(long, value_delimiter = ',', allow_negative_numbers = true)]
    pub track: Option<Vec<f64>>,
    /// With --exact --reversal: the largest amplitude searched, rad.
    #[arg(value_parser = parse_angle, allow_hyphen_values = true, long, default_value_t = std::f64::consts::PI, allow_negative_numbers = true)]
    pub eps_max: f64,
    /// With --exact --reversal: the sign changes come from one expansion in the angle per cell,
    /// bracketed on 512 amplitudes; where that expansion is unresolved (the input passes near a
    /// singular angle), the quadrature scans this many amplitudes of (0, eps-max] instead (sign
    /// changes closer than one step can be missed in pairs).
    #[arg(long, default_value_t = 64)]
    pub scan: usize,
    /// Compute only shard K of N (K/N, 1-based): a contiguous block of rows (y), written as
    /// CSV rows that `twistcar merge` joins and draws; without it, inside a Slurm array task,
    /// the shard comes from the array (see `sweep --shard`).
    #[arg(long)]
    pub shard: Option<String>,
    /// The map's picture; SVG, PNG or PDF by the extension (.svg, .png, .pdf); not drawn by a
    /// shard of several.
    #[arg(long, default_value = "map.png")]
    pub out: std::path::PathBuf,
    /// CSV output (default: the PNG's stem with .csv).
    #[arg(long)]
    pub csv: Option<std::path::PathBuf>,
}

#[derive(clap::ValueEnum, Clone, Copy, Debug)]
pub enum VelocityArg {
    V,
    V1,
}
