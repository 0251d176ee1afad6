//! The vehicle's parameters as flags: a preset, dimensional SI values (eq 10 converts them) and
//! nondimensional ratios, in that order of precedence.

use super::*;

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
