//! The options of the series commands: coeffs, meanacc, reversal, dets, verify.

use super::*;

/// `twistcar coeffs`.
pub struct CoeffsOptions {
    pub parameters: Nondimensional,
    /// The dimensional vehicle, where the flags give one: the coefficients also in SI.
    pub physical: Option<crate::params::Physical>,
    pub phi0: Phi0,
    /// The numeric series to this order, if asked.
    pub order: Option<usize>,
    /// The LaTeX report instead of text.
    pub latex: bool,
    /// The coefficients the LaTeX report shows (empty: all).
    pub only: Vec<String>,
    pub json: bool,
}

impl CoeffsOptions {
    pub fn new(
        params: &ParamArgs,
        phi0_flag: Option<Phi0>,
        order: Option<usize>,
        (latex, only): (bool, Vec<String>),
        json: bool,
    ) -> Result<Self> {
        let spec = params.spec();
        Ok(Self {
            parameters: nondimensional(&spec)?,
            physical: spec.physical()?,
            phi0: phi0(phi0_flag, &spec)?,
            order: order.map(|n| series_order(n, 2)).transpose()?,
            latex,
            only,
            json,
        })
    }
}

/// `twistcar meanacc`.
pub struct MeanaccOptions {
    pub parameters: Nondimensional,
    pub phi0: Phi0,
    pub amplitudes: Vec<f64>,
    pub velocity: Velocity,
    pub order: usize,
    pub simulate: bool,
    /// The picture and its curve's CSV.
    pub plot: Option<PathBuf>,
    pub json: bool,
}

impl MeanaccOptions {
    #[allow(clippy::too_many_arguments)]
    pub fn new(
        params: &ParamArgs,
        phi0_flag: Option<Phi0>,
        eps: &[f64],
        velocity: VelocityArg,
        order: usize,
        simulate: bool,
        plot: Option<&Path>,
        json: bool,
    ) -> Result<Self> {
        let spec = params.spec();
        for &e in eps {
            bounded("eps", e, "[0, inf) rad", e >= 0.0)?;
        }
        warn_angles("eps", eps, std::f64::consts::PI, "pi");
        Ok(Self {
            parameters: nondimensional(&spec)?,
            phi0: phi0(phi0_flag, &spec)?,
            amplitudes: eps.to_vec(),
            velocity: velocity_of(velocity),
            order: series_order(order, 2)?,
            simulate,
            plot: plot.map(plot_with_csv).transpose()?,
            json,
        })
    }
}

/// `twistcar reversal`.
pub struct ReversalOptions {
    pub parameters: Nondimensional,
    pub phi0: Phi0,
    pub velocity: Velocity,
    pub eps_max: f64,
    pub order: usize,
    /// The picture and its curve's CSV.
    pub plot: Option<PathBuf>,
    pub json: bool,
}

impl ReversalOptions {
    pub fn new(
        params: &ParamArgs,
        phi0_flag: Option<Phi0>,
        velocity: VelocityArg,
        eps_max: f64,
        order: usize,
        plot: Option<&Path>,
        json: bool,
    ) -> Result<Self> {
        let spec = params.spec();
        warn_angles("eps-max", &[eps_max], std::f64::consts::PI, "pi");
        Ok(Self {
            parameters: nondimensional(&spec)?,
            phi0: phi0(phi0_flag, &spec)?,
            velocity: velocity_of(velocity),
            eps_max: bounded(
                "eps-max",
                eps_max,
                "(0, 100] rad",
                eps_max > 0.0 && eps_max <= 100.0,
            )?,
            order: series_order(order, 4)?,
            plot: plot.map(plot_with_csv).transpose()?,
            json,
        })
    }
}

/// `twistcar dets`.
pub struct DetsOptions {
    pub parameters: Nondimensional,
    pub phi: f64,
    pub json: bool,
}

impl DetsOptions {
    pub fn new(params: &ParamArgs, phi: f64, json: bool) -> Result<Self> {
        Ok(Self {
            phi: {
                warn_angles("phi", &[phi], 2.0 * std::f64::consts::PI, "2 pi");
                bounded("phi", phi, "(-inf, inf) rad (a finite angle)", true)?
            },
            parameters: nondimensional(&params.spec())?,
            json,
        })
    }
}

/// `twistcar verify`.
pub struct VerifyOptions {
    pub request: VerifyRequest,
    pub json: bool,
}

impl VerifyOptions {
    pub fn new(
        params: &ParamArgs,
        phi0_flag: Option<Phi0>,
        eps: &[f64],
        json: bool,
    ) -> Result<Self> {
        let spec = params.spec();
        let parameters = nondimensional(&spec)?;
        let phi0 = phi0(phi0_flag, &spec)?;
        if eps.len() < 2 {
            return Err(invalid(
                "eps",
                format!("needs at least two amplitudes, got {}", eps.len()),
            ));
        }
        for &e in eps {
            bounded("eps", e, "(0, inf)", e > 0.0)?;
        }
        warn_angles("eps", eps, std::f64::consts::PI, "pi");
        Ok(Self {
            request: VerifyRequest {
                parameters,
                phi0,
                amplitudes: eps.to_vec(),
            },
            json,
        })
    }
}

/// A picture's path whose CSV (same stem) goes beside it: both must be writable.
fn plot_with_csv(path: &Path) -> Result<PathBuf> {
    let picture = picture_file(path, "plot")?;
    output_file(&picture.with_extension("csv"), "plot")?;
    Ok(picture)
}
