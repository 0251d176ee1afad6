//! The options layer: clap's arguments turned into typed options once, before any work starts.
//!
//! Takes the parsed [`super::args`]; gives one options struct per subcommand whose fields are
//! the runtime's own types (a [`Vehicle`], a [`Friction`], [`Tolerances`], checked paths), or an
//! [`OptionError`] naming the flag and its bound. A subcommand in [`super::commands`] receives
//! options that are known to be valid, so it never re-checks or unwraps them; a bad flag fails
//! before anything is computed or written.

use super::args::{
    FrictionArgs, InputArgs, MapArgs, ModelArg, NormalForcesArg, ParamArgs, PeriodicArgs, PhaseArg,
    SimulateArgs, SweepArgs, VelocityArg,
};
use crate::asymptotics::exact::ExactMapKind;
use crate::asymptotics::reversal::{self, Axis, MapSpec, Velocity};
use crate::params::{Nondimensional, ParamError, ParameterSpec, Phi0, STANDARD_GRAVITY};
use crate::simulation::hybrid::Friction;
use crate::simulation::input::{Phase, Steering};
use crate::simulation::integrator::Tolerances;
use crate::simulation::normal_forces::Variant;
use crate::simulation::noskid::Vehicle;
use std::path::{Path, PathBuf};

/// Samples `simulate` may write: beyond this a typo in `--dt` would fill the disk.
pub const MAX_SAMPLES: f64 = 1e7;
/// Frequencies one `sweep` may run.
pub const MAX_FREQUENCIES: usize = 100_000;
/// Cells per axis of a `map`.
pub const MAX_CELLS_PER_AXIS: usize = 10_000;
/// The integrator's absolute tolerance as a fraction of `--rtol`.
pub const ATOL_PER_RTOL: f64 = 1e-2;

/// A flag whose value cannot be used; the message names the flag.
#[derive(Debug, thiserror::Error)]
pub enum OptionError {
    #[error(transparent)]
    Parameter(#[from] ParamError),
    #[error(
        "missing {}: {}{hint}",
        if flags.len() == 1 { "parameter" } else { "parameters" },
        flags.iter().map(|f| format!("`--{f}`")).collect::<Vec<_>>().join(", ")
    )]
    Missing {
        flags: Vec<&'static str>,
        hint: &'static str,
    },
    #[error("`--{flag}` must lie in {bound}, got {value}")]
    OutOfRange {
        flag: &'static str,
        bound: &'static str,
        value: f64,
    },
    #[error("`--{flag}` {reason}")]
    Invalid { flag: &'static str, reason: String },
}

type Result<T> = std::result::Result<T, OptionError>;

fn invalid(flag: &'static str, reason: impl Into<String>) -> OptionError {
    OptionError::Invalid {
        flag,
        reason: reason.into(),
    }
}

/// `value` if `ok(value)` and finite, else an error stating `bound` (with its unit).
fn bounded(flag: &'static str, value: f64, bound: &'static str, ok: bool) -> Result<f64> {
    if value.is_finite() && ok {
        Ok(value)
    } else {
        Err(OptionError::OutOfRange { flag, bound, value })
    }
}

/// An output file: its folder must exist and it must not be a folder.
fn output_file(path: &Path, flag: &'static str) -> Result<PathBuf> {
    let dir = path
        .parent()
        .filter(|d| !d.as_os_str().is_empty())
        .unwrap_or(Path::new("."));
    if !dir.is_dir() {
        return Err(invalid(
            flag,
            format!(
                "{}: folder `{}` does not exist",
                path.display(),
                dir.display()
            ),
        ));
    }
    if path.is_dir() {
        return Err(invalid(
            flag,
            format!("{} is a folder, not a file", path.display()),
        ));
    }
    Ok(path.to_path_buf())
}

/// A picture's path: a writable file ending in .svg, .png or .pdf (its format).
fn picture_file(path: &Path, flag: &'static str) -> Result<PathBuf> {
    crate::figures::render::Formats::from_extension(path).map_err(|e| invalid(flag, e))?;
    output_file(path, flag)
}

/// A header line saying which nondimensional flags were converted onto a dimensional vehicle.
fn conversion_note(spec: &ParameterSpec) -> Result<Option<String>> {
    let flags = spec.converted_flags()?;
    let Some(p) = spec.physical()?.filter(|_| !flags.is_empty()) else {
        return Ok(None);
    };
    let given: Vec<String> = flags.iter().map(|f| format!("--{f}")).collect();
    Ok(Some(format!(
        "parameters: {} converted by eq (10) keeping l1 = {} m, m1 = {} kg: l2 = {} m, b1 = {} m, b2 = {} m, m2 = {} kg, J1 = {} kg m^2, J2 = {} kg m^2",
        given.join(", "),
        p.l1,
        p.m1,
        p.l2,
        p.b1,
        p.b2,
        p.m2,
        p.j1,
        p.j2
    )))
}

/// `--phi0`, or the preset's.
pub fn phi0(phi0: Option<Phi0>, spec: &ParameterSpec) -> Result<Phi0> {
    match (phi0, spec.preset()?) {
        (Some(phi0), _) => Ok(phi0),
        (None, Some(preset)) => Ok(preset.input().phi0),
        (None, None) => Err(OptionError::Missing {
            flags: vec!["phi0"],
            hint: " (0 or pi)",
        }),
    }
}

/// The vehicle and its steering input (a nondimensional-only vehicle gets l1 = 1 m, m1 = 1 kg).
/// `omega` overrides `--omega` (a sweep sets it per frequency).
pub fn vehicle(params: &ParamArgs, input: &InputArgs, omega: Option<f64>) -> Result<Vehicle> {
    let spec = params.spec();
    let preset_input = spec.preset()?.map(|pr| pr.input());
    // every missing vehicle and input flag in one error
    let mut missing = vec![];
    let p = match spec
        .physical()
        .and_then(|p| p.map_or_else(|| Ok(spec.nondimensional()?.to_physical_unit()), Ok))
    {
        Ok(p) => Some(p),
        Err(ParamError::Missing { names }) => {
            missing.extend(names);
            None
        }
        Err(e) => return Err(e.into()),
    };
    let mut given = |flag: &'static str, value: Option<f64>| {
        if value.is_none() {
            missing.push(flag);
        }
        value.unwrap_or(f64::NAN)
    };
    let phi0 = given(
        "phi0",
        input.phi0.or(preset_input.map(|i| i.phi0.radians())),
    );
    let eps = given("eps", input.eps.or(preset_input.map(|i| i.eps)));
    let omega = given(
        "omega",
        omega.or(input.omega).or(preset_input.map(|i| i.omega)),
    );
    let Some(p) = p.filter(|_| missing.is_empty()) else {
        return Err(OptionError::Missing {
            flags: missing,
            hint: " (give them, or a `--preset` that sets them)",
        });
    };
    let eps = bounded("eps", eps, "[0, inf) rad", eps >= 0.0)?;
    let omega = bounded("omega", omega, "(0, inf) rad/s", omega > 0.0)?;
    let phase = match (input.phase, preset_input) {
        (Some(PhaseArg::Sin), _) => Phase::Sin,
        (Some(PhaseArg::Cos), _) => Phase::Cos,
        (None, Some(i)) if i.cosine => Phase::Cos,
        (None, _) => Phase::Sin,
    };
    Ok(Vehicle {
        p,
        steering: Steering {
            phi0,
            eps,
            omega,
            phase,
        },
    })
}

/// The vehicle with its input and the friction: every missing flag of both in one error.
pub fn vehicle_and_friction(
    params: &ParamArgs,
    input: &InputArgs,
    omega: Option<f64>,
    f: &FrictionArgs,
) -> Result<(Vehicle, Friction)> {
    match (vehicle(params, input, omega), friction(params, f)) {
        (Ok(v), Ok(f)) => Ok((v, f)),
        (
            Err(OptionError::Missing { mut flags, .. }),
            Err(OptionError::Missing { flags: more, .. }),
        ) => {
            flags.extend(more);
            Err(OptionError::Missing {
                flags,
                hint: " (give them, or a `--preset` that sets them; robot-hybrid is the one that sets mu and d)",
            })
        }
        (Err(e), _) | (_, Err(e)) => Err(e),
    }
}

/// Coulomb friction and contact geometry: the flags, else the preset's contact.
pub fn friction(params: &ParamArgs, f: &FrictionArgs) -> Result<Friction> {
    let contact = params.spec().preset()?.and_then(|p| p.contact());
    const HINT: &str = " (or `--preset robot-hybrid`)";
    let (mu, d) = match (f.mu.or(contact.map(|c| c.mu)), f.d.or(contact.map(|c| c.d))) {
        (Some(mu), Some(d)) => (mu, d),
        (mu, d) => {
            return Err(OptionError::Missing {
                flags: [("mu", mu), ("d", d)]
                    .iter()
                    .filter(|(_, v)| v.is_none())
                    .map(|(f, _)| *f)
                    .collect(),
                hint: HINT,
            });
        }
    };
    let gravity =
        f.g.or(contact.map(|c| c.gravity))
            .unwrap_or(STANDARD_GRAVITY);
    Ok(Friction {
        mu: bounded("mu", mu, "(0, inf)", mu > 0.0)?,
        d: bounded("d", d, "(0, inf) m", d > 0.0)?,
        gravity: bounded("g", gravity, "(0, inf) m/s^2", gravity > 0.0)?,
        normal_forces: match f.normal_forces {
            NormalForcesArg::Vector => Variant::Vector,
            NormalForcesArg::Printed => Variant::Printed,
        },
    })
}

/// The highest series order the runtime computes.
pub const MAX_SERIES_ORDER: usize = 40;

/// An even series order in [lowest, MAX_SERIES_ORDER].
fn series_order(order: usize, lowest: usize) -> Result<usize> {
    if order.is_multiple_of(2) && (lowest..=MAX_SERIES_ORDER).contains(&order) {
        Ok(order)
    } else {
        Err(invalid(
            "order",
            format!("must be even and lie in [{lowest}, {MAX_SERIES_ORDER}], got {order}"),
        ))
    }
}

fn velocity_of(v: VelocityArg) -> Velocity {
    match v {
        VelocityArg::V => Velocity::V,
        VelocityArg::V1 => Velocity::V1,
    }
}

/// `twistcar coeffs`.
pub struct CoeffsOptions {
    pub parameters: Nondimensional,
    /// The dimensional vehicle, where the flags give one: the coefficients also in SI.
    pub physical: Option<crate::params::Physical>,
    pub phi0: Phi0,
    /// The numeric series to this order, if asked.
    pub order: Option<usize>,
    pub json: bool,
}

impl CoeffsOptions {
    pub fn new(
        params: &ParamArgs,
        phi0_flag: Option<Phi0>,
        order: Option<usize>,
        json: bool,
    ) -> Result<Self> {
        let spec = params.spec();
        Ok(Self {
            parameters: spec.nondimensional()?,
            physical: spec.physical()?,
            phi0: phi0(phi0_flag, &spec)?,
            order: order.map(|n| series_order(n, 2)).transpose()?,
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
        json: bool,
    ) -> Result<Self> {
        let spec = params.spec();
        for &e in eps {
            bounded("eps", e, "[0, inf) rad", e >= 0.0)?;
        }
        Ok(Self {
            parameters: spec.nondimensional()?,
            phi0: phi0(phi0_flag, &spec)?,
            amplitudes: eps.to_vec(),
            velocity: velocity_of(velocity),
            order: series_order(order, 2)?,
            simulate,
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
    pub json: bool,
}

impl ReversalOptions {
    pub fn new(
        params: &ParamArgs,
        phi0_flag: Option<Phi0>,
        velocity: VelocityArg,
        eps_max: f64,
        order: usize,
        json: bool,
    ) -> Result<Self> {
        let spec = params.spec();
        Ok(Self {
            parameters: spec.nondimensional()?,
            phi0: phi0(phi0_flag, &spec)?,
            velocity: velocity_of(velocity),
            eps_max: bounded(
                "eps-max",
                eps_max,
                "(0, 100] rad",
                eps_max > 0.0 && eps_max <= 100.0,
            )?,
            order: series_order(order, 4)?,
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
            phi: bounded("phi", phi, "(-inf, inf) rad (a finite angle)", true)?,
            parameters: params.spec().nondimensional()?,
            json,
        })
    }
}

/// `twistcar verify`.
pub struct VerifyOptions {
    pub parameters: Nondimensional,
    pub phi0: Phi0,
    pub amplitudes: Vec<f64>,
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
        let parameters = spec.nondimensional()?;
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
        Ok(Self {
            parameters,
            phi0,
            amplitudes: eps.to_vec(),
            json,
        })
    }
}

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
        // as many as `sweep::frequencies` makes, counted before allocating them
        let count = ((omega_max - omega_min) / step + 0.5).floor() + 1.0;
        if count > MAX_FREQUENCIES as f64 {
            return Err(invalid(
                "step",
                format!("gives {count:.0} frequencies; at most {MAX_FREQUENCIES}"),
            ));
        }
        let csv = output_file(&a.out, "out")?;
        let summary = a
            .summary
            .as_deref()
            .map(|p| output_file(p, "summary"))
            .transpose()?;
        if summary.as_deref() == Some(crate::io::sidecar_path(&csv).as_path()) {
            return Err(invalid(
                "summary",
                format!(
                    "would overwrite the CSV's sidecar `{}` (the inputs and column units of --out); choose another name",
                    crate::io::sidecar_path(&csv).display()
                ),
            ));
        }
        let (vehicle, friction) =
            vehicle_and_friction(&a.params, &a.input, Some(omega_min), &a.friction)?;
        Ok(Self {
            vehicle,
            friction,
            conversion_note: conversion_note(&a.params.spec())?,
            frequencies: crate::simulation::sweep::frequencies(omega_min, omega_max, step),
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

/// `twistcar map`.
pub struct MapOptions {
    pub spec: MapSpec,
    /// The exact map beside the 4th-order one, if asked.
    pub exact: Option<ExactMapKind>,
    pub markers: Vec<(f64, f64, String)>,
    /// The picture, SVG or PNG by its extension.
    pub picture: PathBuf,
    pub csv: PathBuf,
}

/// `MIN:MAX` with MIN < MAX.
fn range(text: &str, flag: &'static str) -> Result<(f64, f64)> {
    let (a, b) = text
        .split_once(':')
        .ok_or_else(|| invalid(flag, format!("must be MIN:MAX, got `{text}`")))?;
    let number = |s: &str| {
        s.trim()
            .parse::<f64>()
            .map_err(|_| invalid(flag, format!("`{s}` is not a number")))
    };
    let (a, b) = (number(a)?, number(b)?);
    if !(a.is_finite() && b.is_finite() && a < b) {
        return Err(invalid(flag, format!("must have MIN < MAX, got {a}:{b}")));
    }
    Ok((a, b))
}

fn marker(text: &str) -> Result<(f64, f64, String)> {
    let bad = || {
        invalid(
            "marker",
            format!("must be two finite numbers X,Y, got `{text}`"),
        )
    };
    let (x, y) = text.split_once(',').ok_or_else(bad)?;
    let (x, y): (f64, f64) = (
        x.trim().parse().map_err(|_| bad())?,
        y.trim().parse().map_err(|_| bad())?,
    );
    if !(x.is_finite() && y.is_finite()) {
        return Err(bad());
    }
    Ok((x, y, format!("({x}, {y})")))
}

impl TryFrom<&MapArgs> for MapOptions {
    type Error = OptionError;
    fn try_from(a: &MapArgs) -> Result<Self> {
        let x = Axis::parse(&a.x).map_err(|e| invalid("x", e))?;
        let y = Axis::parse(&a.y).map_err(|e| invalid("y", e))?;
        if x == y {
            return Err(invalid("y", "must differ from `--x`"));
        }
        let (x_range, y_range) = (range(&a.x_range, "x-range")?, range(&a.y_range, "y-range")?);
        for (flag, n) in [("nx", a.nx), ("ny", a.ny)] {
            if !(1..=MAX_CELLS_PER_AXIS).contains(&n) {
                return Err(invalid(
                    flag,
                    format!("must lie in [1, {MAX_CELLS_PER_AXIS}], got {n}"),
                ));
            }
        }
        // the fixed parameters: the mapped two are filled from the ranges so they need no flag
        let mut spec = a.params.spec();
        spec.nondimensional[x.0] = Some(0.5 * (x_range.0 + x_range.1));
        spec.nondimensional[y.0] = Some(0.5 * (y_range.0 + y_range.1));
        let base = spec.nondimensional()?;
        // every computed cell centre must lie inside the bounds; the extreme ones suffice
        for (axis, range, n, flag) in [(x, x_range, a.nx, "x-range"), (y, y_range, a.ny, "y-range")]
        {
            for centre in [
                reversal::centre(range, n, 0),
                reversal::centre(range, n, n - 1),
            ] {
                let mut p = base;
                axis.set(&mut p, centre);
                p.validate().map_err(|e| {
                    invalid(
                        flag,
                        format!(
                            "{}:{} puts a cell centre at {} = {centre}, outside its bounds ({e})",
                            range.0,
                            range.1,
                            axis.name()
                        ),
                    )
                })?;
            }
        }
        let phi0 = phi0(a.phi0, &spec)?;
        let markers = a.marker.iter().map(|m| marker(m)).collect::<Result<_>>()?;
        let exact = match (a.exact, a.eps, a.reversal) {
            (false, None, false) => None,
            (false, _, _) => return Err(invalid("eps", "and `--reversal` need `--exact`")),
            (true, Some(_), true) | (true, None, false) => {
                return Err(invalid("exact", "needs one of `--eps E` and `--reversal`"));
            }
            (true, Some(eps), false) => Some(ExactMapKind::SignAt(bounded(
                "eps",
                eps,
                "(0, 100] rad",
                eps > 0.0 && eps <= 100.0,
            )?)),
            (true, None, true) => {
                let eps_max = bounded(
                    "eps-max",
                    a.eps_max,
                    "(0, 100] rad",
                    a.eps_max > 0.0 && a.eps_max <= 100.0,
                )?;
                if !(4..=10_000).contains(&a.scan) {
                    return Err(invalid(
                        "scan",
                        format!("must lie in [4, 10000], got {}", a.scan),
                    ));
                }
                Some(ExactMapKind::Reversal {
                    eps_max,
                    scan: a.scan,
                })
            }
        };
        let picture = picture_file(&a.out, "out")?;
        let csv = output_file(
            &a.csv.clone().unwrap_or_else(|| a.out.with_extension("csv")),
            "csv",
        )?;
        Ok(Self {
            spec: MapSpec {
                base,
                phi0,
                velocity: velocity_of(a.velocity),
                x,
                y,
                x_range,
                y_range,
                nx: a.nx,
                ny: a.ny,
            },
            exact,
            markers,
            picture,
            csv,
        })
    }
}

/// `twistcar figures`: the output folder (created by the command if missing).
pub fn figures_folder(out: &Path) -> Result<PathBuf> {
    if out.exists() && !out.is_dir() {
        return Err(invalid(
            "out",
            format!("{} is a file, not a folder", out.display()),
        ));
    }
    Ok(out.to_path_buf())
}

/// The file every peer folder holds (the model the peer scripts share).
const PEER_MARKER: &str = "twistcar_model.py";

/// `twistcar bench --peer-python`: the folder of the SciPy peer scripts, found at run time:
/// `--peers` if given, else `benches/peers` of the repository that holds the current folder
/// (searched upwards), else an error saying how to name it.
pub fn peer_folder(explicit: Option<&Path>) -> Result<PathBuf> {
    if let Some(dir) = explicit {
        if !dir.join(PEER_MARKER).is_file() {
            return Err(invalid(
                "peers",
                format!(
                    "{} holds no {PEER_MARKER}: not the peer scripts' folder",
                    dir.display()
                ),
            ));
        }
        return Ok(dir.to_path_buf());
    }
    let here = std::env::current_dir()
        .map_err(|e| invalid("peers", format!("the current folder is unreadable ({e})")))?;
    here.ancestors()
        .map(|d| d.join("benches/peers"))
        .find(|d| d.join(PEER_MARKER).is_file())
        .ok_or_else(|| {
            invalid(
                "peers",
                format!(
                    "no benches/peers/{PEER_MARKER} in {} or a folder above it: run from the twistcar repository or pass --peers DIR",
                    here.display()
                ),
            )
        })
}
