use crate::params::{ParameterSpec, Phi0};
use clap::{Args, Parser, Subcommand};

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
    /// Expansion coefficients a2, b2, a4, b4, d4 (of v, eq 13) and v1_a2, v1_a4 (of the forward
    /// speed v1) about phi0 = 0 or pi.
    Coeffs {
        #[command(flatten)]
        params: ParamArgs,
        /// Centre of the steering oscillation: 0 or pi.
        #[arg(long)]
        phi0: Option<Phi0>,
        /// Print one JSON object.
        #[arg(long)]
        json: bool,
    },
    /// Determinant Delta of eq (31)'s matrix A and its principal minors (Table 2).
    Dets {
        #[command(flatten)]
        params: ParamArgs,
        /// Steering angle phi, rad.
        #[arg(long, allow_negative_numbers = true)]
        phi: f64,
        #[arg(long)]
        json: bool,
    },
    /// The errata report: each printed formula the derivation covers, checked.
    Errata {
        #[arg(long)]
        json: bool,
    },
    /// Write every figure and report this version can make into a folder.
    Figures {
        /// Output folder.
        #[arg(long, default_value = "figures")]
        out: std::path::PathBuf,
    },
}

/// Vehicle parameters: a preset, dimensional flags (SI units, converted by eq 10) and
/// nondimensional flags; later ones override earlier ones.
#[derive(Args, Debug, Clone, Default)]
pub struct ParamArgs {
    /// robot (Section 2), robot-hybrid (Section 5), landshark (needs --alpha, --kappa),
    /// point-mass (Section 1.2.1), disc (Section 2 with the added disc).
    #[arg(long)]
    pub preset: Option<String>,
    /// l2/l1, in (0, 1).
    #[arg(long, allow_negative_numbers = true)]
    pub alpha: Option<f64>,
    /// b1/l1, in [0, 1].
    #[arg(long, allow_negative_numbers = true)]
    pub beta1: Option<f64>,
    /// b2/l2, in [0, 1].
    #[arg(long, allow_negative_numbers = true)]
    pub beta2: Option<f64>,
    /// J1/(m1 l1^2), >= 0.
    #[arg(long, allow_negative_numbers = true)]
    pub eta1: Option<f64>,
    /// J2/(m2 l2^2), >= 0.
    #[arg(long, allow_negative_numbers = true)]
    pub eta2: Option<f64>,
    /// m2/m1, >= 0.
    #[arg(long, allow_negative_numbers = true)]
    pub kappa: Option<f64>,
    /// Length of link 1, m.
    #[arg(long, allow_negative_numbers = true)]
    pub l1: Option<f64>,
    /// Length of link 2, m.
    #[arg(long, allow_negative_numbers = true)]
    pub l2: Option<f64>,
    /// Rear axle to COM 1, m.
    #[arg(long, allow_negative_numbers = true)]
    pub b1: Option<f64>,
    /// Front axle to COM 2, m.
    #[arg(long, allow_negative_numbers = true)]
    pub b2: Option<f64>,
    /// Mass of link 1, kg.
    #[arg(long, allow_negative_numbers = true)]
    pub m1: Option<f64>,
    /// Mass of link 2, kg.
    #[arg(long, allow_negative_numbers = true)]
    pub m2: Option<f64>,
    /// Moment of inertia of link 1 about its COM, kg m^2.
    #[arg(long, allow_negative_numbers = true)]
    pub j1: Option<f64>,
    /// Moment of inertia of link 2 about its COM, kg m^2.
    #[arg(long, allow_negative_numbers = true)]
    pub j2: Option<f64>,
}

impl ParamArgs {
    pub fn spec(&self) -> ParameterSpec {
        ParameterSpec {
            preset: self.preset.clone(),
            physical: [
                self.l1, self.l2, self.b1, self.b2, self.m1, self.m2, self.j1, self.j2,
            ],
            nondimensional: [
                self.alpha, self.beta1, self.beta2, self.eta1, self.eta2, self.kappa,
            ],
        }
    }
}
