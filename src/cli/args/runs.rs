//! The arguments of the commands that simulate or map: simulate, steady, periodic, sweep,
//! continue, map, and their choices.

use super::*;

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

/// The integrator's tolerances, the same default for every command that integrates.
#[derive(Args, Debug)]
pub struct ToleranceArgs {
    /// Relative tolerance of the integrator (the error of each step against the state's size).
    #[arg(long, default_value_t = crate::results::RUN_TOLERANCES.rtol, allow_negative_numbers = true)]
    pub rtol: f64,
    /// Absolute tolerance of the integrator, in the state's units [default: rtol / 100].
    #[arg(long, allow_negative_numbers = true)]
    pub atol: Option<f64>,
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
    #[command(flatten)]
    pub tolerances: ToleranceArgs,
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
    #[command(flatten)]
    pub tolerances: ToleranceArgs,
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
    #[command(flatten)]
    pub tolerances: ToleranceArgs,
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
    /// Coefficients of the forward speed v1 (its sign is the direction of travel) or of v,
    /// eq (13)'s velocity coordinate (not the direction).
    #[arg(long, value_enum, default_value = "v1")]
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
