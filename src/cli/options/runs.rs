//! The options of the simulation commands: simulate, periodic, sweep.

use super::*;

/// `twistcar simulate`.
pub struct SimulateOptions {
    pub vehicle: Vehicle,
    /// `None` for the no-skid model.
    pub friction: Option<Friction>,
    pub conversion_note: Option<String>,
    pub t_end: f64,
    pub dt: f64,
    pub tolerances: Tolerances,
    pub csv: Option<PathBuf>,
    pub plot: Option<PathBuf>,
    pub json: bool,
}

impl TryFrom<&SimulateArgs> for SimulateOptions {
    type Error = OptionError;
    fn try_from(a: &SimulateArgs) -> Result<Self> {
        let (vehicle, friction) = match a.model {
            ModelArg::Noskid => (vehicle(&a.params, &a.input, None)?, None),
            ModelArg::Hybrid => {
                let (v, f) = vehicle_and_friction(&a.params, &a.input, None, &a.friction)?;
                (v, Some(f))
            }
        };
        let t_end = bounded("t-end", a.t_end, "(0, inf) s", a.t_end > 0.0)?;
        let dt = bounded("dt", a.dt, "(0, t-end] s", a.dt > 0.0 && a.dt <= t_end)?;
        if t_end / dt > MAX_SAMPLES {
            return Err(invalid(
                "dt",
                format!(
                    "gives {:.0} samples up to `--t-end`; at most {MAX_SAMPLES:e}",
                    t_end / dt
                ),
            ));
        }
        let rtol = bounded(
            "rtol",
            a.rtol,
            "[1e-14, 1)",
            a.rtol >= 1e-14 && a.rtol < 1.0,
        )?;
        Ok(Self {
            vehicle,
            friction,
            conversion_note: conversion_note(&a.params.spec())?,
            t_end,
            dt,
            tolerances: Tolerances {
                rtol,
                atol: rtol * ATOL_PER_RTOL,
            },
            csv: a
                .out
                .as_deref()
                .map(|p| output_file(p, "out"))
                .transpose()?,
            plot: a
                .plot
                .as_deref()
                .map(|p| picture_file(p, "plot"))
                .transpose()?,
            json: a.json,
        })
    }
}

/// `twistcar periodic`.
pub struct PeriodicOptions {
    pub vehicle: Vehicle,
    pub friction: Friction,
    pub conversion_note: Option<String>,
    /// Seeded starts besides rest.
    pub starts: usize,
    pub json: bool,
}

/// At most this many seeded starts per frequency.
pub const MAX_STARTS: usize = 10_000;

fn starts(n: usize) -> Result<usize> {
    if n > MAX_STARTS {
        return Err(invalid("starts", format!("{n} is more than {MAX_STARTS}")));
    }
    Ok(n)
}

impl TryFrom<&PeriodicArgs> for PeriodicOptions {
    type Error = OptionError;
    fn try_from(a: &PeriodicArgs) -> Result<Self> {
        let (vehicle, friction) = vehicle_and_friction(&a.params, &a.input, None, &a.friction)?;
        Ok(Self {
            vehicle,
            friction,
            conversion_note: conversion_note(&a.params.spec())?,
            starts: starts(a.starts)?,
            json: a.json,
        })
    }
}

/// `twistcar sweep`.
pub struct SweepOptions {
    /// The vehicle at `--omega-min`; each frequency replaces its omega.
    pub vehicle: Vehicle,
    pub friction: Friction,
    pub conversion_note: Option<String>,
    /// The whole sweep's frequencies, and the part this shard runs.
    pub frequencies: Vec<f64>,
    /// Seeded starts besides rest at each frequency.
    pub starts: usize,
    pub shard: Shard,
    pub csv: PathBuf,
    pub summary: Option<PathBuf>,
    /// The sweep's picture, SVG or PNG by its extension.
    pub plot: Option<PathBuf>,
}

/// Shard K of N (1-based): a contiguous block of the frequencies.
#[derive(Clone, Copy, Debug)]
pub struct Shard {
    pub k: usize,
    pub n: usize,
}

impl Shard {
    pub fn parse(text: &str) -> Result<Self> {
        let (k, n) = text
            .split_once('/')
            .ok_or_else(|| invalid("shard", format!("must be K/N, got `{text}`")))?;
        let whole = |s: &str| {
            s.trim()
                .parse::<usize>()
                .map_err(|_| invalid("shard", format!("`{s}` is not a whole number")))
        };
        let (k, n) = (whole(k)?, whole(n)?);
        if n == 0 || !(1..=n).contains(&k) {
            return Err(invalid(
                "shard",
                format!("K/N needs 1 <= K <= N, got {k}/{n}"),
            ));
        }
        Ok(Self { k, n })
    }

    /// This shard's block of `all`.
    pub fn of<T>(self, all: &[T]) -> &[T] {
        &all[(self.k - 1) * all.len() / self.n..self.k * all.len() / self.n]
    }
}

impl TryFrom<&SweepArgs> for SweepOptions {
    type Error = OptionError;
    fn try_from(a: &SweepArgs) -> Result<Self> {
        let omega_min = bounded(
            "omega-min",
            a.omega_min,
            "(0, inf) rad/s",
            a.omega_min > 0.0,
        )?;
        let omega_max = bounded(
            "omega-max",
            a.omega_max,
            "[omega-min, inf) rad/s",
            a.omega_max >= omega_min,
        )?;
        let step = bounded("step", a.step, "(0, inf) rad/s", a.step > 0.0)?;
        let shard = match &a.shard {
            Some(text) => Shard::parse(text)?,
            None => Shard { k: 1, n: 1 },
        };
        // counted before allocating them
        let (count, flag) = match a.count {
            Some(n) => (n as f64, "count"),
            None => (
                crate::simulation::sweep::frequency_count(omega_min, omega_max, step),
                "step",
            ),
        };
        if count > MAX_FREQUENCIES as f64 || count < 1.0 {
            return Err(invalid(
                flag,
                format!("gives {count:.0} frequencies; from 1 to {MAX_FREQUENCIES}"),
            ));
        }
        if a.count.is_some_and(|n| n > 1) && omega_max == omega_min {
            return Err(invalid(
                "count",
                "needs --omega-max above --omega-min for more than one frequency",
            ));
        }
        let frequencies = match a.count {
            Some(n) => crate::simulation::sweep::frequencies_between(omega_min, omega_max, n),
            None => crate::simulation::sweep::frequencies(omega_min, omega_max, step),
        };
        let csv = output_file(&a.out, "out")?;
        let summary = a
            .summary
            .as_deref()
            .map(|p| output_file(p, "summary"))
            .transpose()?;
        if summary.as_deref() == Some(crate::output::files::sidecar_path(&csv).as_path()) {
            return Err(invalid(
                "summary",
                format!(
                    "would overwrite the CSV's sidecar `{}` (the inputs and column units of --out); choose another name",
                    crate::output::files::sidecar_path(&csv).display()
                ),
            ));
        }
        let (vehicle, friction) =
            vehicle_and_friction(&a.params, &a.input, Some(omega_min), &a.friction)?;
        Ok(Self {
            vehicle,
            friction,
            conversion_note: conversion_note(&a.params.spec())?,
            frequencies,
            starts: starts(a.starts)?,
            shard,
            csv,
            summary,
            plot: a
                .plot
                .as_deref()
                .map(|p| picture_file(p, "plot"))
                .transpose()?,
        })
    }
}

/// `twistcar continue`.
pub struct ContinueOptions {
    pub vehicle: Vehicle,
    pub friction: Friction,
    pub conversion_note: Option<String>,
    pub parameter: crate::simulation::continuation::Parameter,
    pub from: f64,
    pub to: f64,
    pub csv: PathBuf,
    pub plot: Option<PathBuf>,
    pub json: bool,
}

impl TryFrom<&ContinueArgs> for ContinueOptions {
    type Error = OptionError;
    fn try_from(a: &ContinueArgs) -> Result<Self> {
        use crate::simulation::continuation::Parameter;
        let parameter = match a.parameter {
            ParameterArg::Omega => Parameter::Omega,
            ParameterArg::Mu => Parameter::Mu,
            ParameterArg::Eps => Parameter::Eps,
            ParameterArg::D => Parameter::D,
        };
        let default = |flag: &'static str, omega_default: f64| match parameter {
            Parameter::Omega => Ok(omega_default),
            _ => Err(invalid(
                flag,
                format!("is required with --parameter {}", parameter.name()),
            )),
        };
        let from = match a.from {
            Some(x) => x,
            None => default("from", crate::scenarios::SECTION5_SWEEP.0)?,
        };
        let to = match a.to {
            Some(x) => x,
            None => default("to", crate::scenarios::SECTION5_SWEEP.1)?,
        };
        // every parameter that can be followed is positive
        let bound = match parameter {
            Parameter::Omega => "(0, inf) rad/s",
            Parameter::Mu => "(0, inf)",
            Parameter::Eps => "(0, inf) rad",
            Parameter::D => "(0, inf) m",
        };
        let from = bounded("from", from, bound, from > 0.0)?;
        let to = bounded("to", to, bound, to > 0.0)?;
        if from == to {
            return Err(invalid("to", format!("must differ from --from ({from})")));
        }
        let omega = (parameter == Parameter::Omega).then_some(from);
        let (vehicle, friction) = vehicle_and_friction(&a.params, &a.input, omega, &a.friction)?;
        Ok(Self {
            vehicle,
            friction,
            conversion_note: conversion_note(&a.params.spec())?,
            parameter,
            from,
            to,
            csv: output_file(&a.out, "out")?,
            plot: a
                .plot
                .as_deref()
                .map(|p| picture_file(p, "plot"))
                .transpose()?,
            json: a.json,
        })
    }
}
