//! The options layer: clap's arguments turned into typed options once, before any work starts.
//!
//! Takes the parsed [`super::args`]; gives one options struct per subcommand whose fields are
//! the runtime's own types (a [`Vehicle`], a [`Friction`], [`Tolerances`], checked paths), or an
//! [`OptionError`] naming the flag and its bound. A subcommand in [`super::commands`] receives
//! options that are known to be valid, so it never re-checks or unwraps them; a bad flag fails
//! before anything is computed or written.

mod files;
mod maps;
mod runs;
mod series;
mod sweep;

pub use maps::*;
pub use runs::*;
pub use series::*;
pub use sweep::*;

use super::args::{
    ContinueArgs, FrictionArgs, InputArgs, MapArgs, ModelArg, NormalForcesArg, ParamArgs,
    ParameterArg, PeriodicArgs, PhaseArg, RollingArgs, SimulateArgs, SteadyArgs, SweepArgs,
    ToleranceArgs, Values, VelocityArg,
};
use crate::params::{Nondimensional, ParamError, ParameterSpec, Phi0, STANDARD_GRAVITY};
use crate::results::branch::BranchRequest;
use crate::results::periodic::PeriodicRequest;
use crate::results::run::RunRequest;
use crate::results::sweep::SweepRequest;
use crate::results::verification::VerifyRequest;
use crate::results::{
    Axis, ExactMapKind, Friction, MapSpec, Phase, Steering, Tolerances, Variant, Vehicle, Velocity,
};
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

/// The one value of a flag that `sweep` alone takes as a range.
fn one_value(flag: &'static str, v: Values) -> Result<f64> {
    match v {
        Values::One(x) => Ok(x),
        Values::Range { .. } => Err(invalid(
            flag,
            "takes one value here; a range from:to:step is a grid axis of `sweep`",
        )),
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

/// A likely unit mistake, said on stderr in one line that names the flag, once per process
/// (a sweep builds its options per frequency); the run goes on.
fn warn(flag: &str, message: String) {
    use std::sync::Mutex;
    static SAID: Mutex<Vec<String>> = Mutex::new(Vec::new());
    let line = format!("warning: `--{flag}` {message}");
    let mut said = SAID.lock().unwrap_or_else(|e| e.into_inner());
    if !said.contains(&line) {
        eprintln!("{line}");
        said.push(line);
    }
}

/// Ratios J_i/(m_i l_i^2) that real links do not have (a uniform bar has 1/12): below 1e-3 or
/// above 10 they are most likely lengths and inertias in mixed units. Zero (a point mass) is
/// an idealisation, not a mistake.
pub const ETA_PLAUSIBLE: (f64, f64) = (1e-3, 10.0);

fn warn_units(p: &Nondimensional, dimensional: bool) {
    for (flag, eta, given) in [
        ("eta1", p.eta1, "--j1, --m1, --l1"),
        ("eta2", p.eta2, "--j2, --m2, --l2"),
    ] {
        if eta != 0.0 && !(ETA_PLAUSIBLE.0..=ETA_PLAUSIBLE.1).contains(&eta) {
            let source = if dimensional {
                format!(" (from {given})")
            } else {
                String::new()
            };
            warn(
                flag,
                format!(
                    "= {eta:.3e}{source} lies outside [{}, {}], where real links are (a uniform bar has 1/12): check the units (lengths in m, masses in kg, inertias in kg m^2 about the centre of mass)",
                    ETA_PLAUSIBLE.0, ETA_PLAUSIBLE.1
                ),
            );
        }
    }
}

/// Steering amplitudes beyond pi swing past the opposite configuration, and an oscillation
/// centre beyond 2 pi is most likely degrees given without `deg`.
fn warn_angles(flag: &str, values: &[f64], limit: f64, limit_name: &str) {
    if let Some(v) = values.iter().find(|v| v.abs() > limit) {
        warn(
            flag,
            format!("= {v} rad exceeds {limit_name}: if that was meant in degrees, write `{v}deg`"),
        );
    }
}

/// The nondimensional vehicle of `spec`, warning of implausible units.
fn nondimensional(spec: &ParameterSpec) -> Result<Nondimensional> {
    let p = spec.nondimensional()?;
    warn_units(&p, spec.physical().ok().flatten().is_some());
    Ok(p)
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
    let eps = given(
        "eps",
        input
            .eps
            .map(|v| one_value("eps", v))
            .transpose()?
            .or(preset_input.map(|i| i.eps)),
    );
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
    warn_units(
        &p.nondimensional(),
        spec.physical().ok().flatten().is_some(),
    );
    warn_angles("phi0", &[phi0], 2.0 * std::f64::consts::PI, "2 pi");
    warn_angles("eps", &[eps], std::f64::consts::PI, "pi");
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
        rolling: crate::params::Rolling::NONE,
    })
}

/// The four values of `--rolling A,B [--track C,D]` (track 0,0 if not given), or None without
/// `--rolling`; `pair` names the values in the messages (`K1,K2` or `RHO1,RHO2`).
fn rolling_values(
    rolling: &Option<Vec<f64>>,
    track: &Option<Vec<f64>>,
    pair: &str,
) -> Result<Option<[f64; 4]>> {
    let two = |flag: &'static str, v: &[f64]| match v {
        [a, b] => Ok([*a, *b]),
        _ => Err(invalid(
            flag,
            format!(
                "takes two comma-separated values (rear,front), got {}",
                v.len()
            ),
        )),
    };
    let Some(k) = rolling else {
        return match track {
            Some(_) => Err(invalid("track", format!("needs `--rolling {pair}`"))),
            None => Ok(None),
        };
    };
    let [k1, k2] = two("rolling", k)?;
    let [d1, d2] = match track {
        Some(d) => two("track", d)?,
        None => [0.0, 0.0],
    };
    Ok(Some([k1, k2, d1, d2]))
}

/// The rolling resistance of `--rolling K1,K2 [--track D1,D2]` (SI); none without the flag.
pub fn rolling(a: &RollingArgs) -> Result<crate::params::Rolling> {
    let Some([k1, k2, d1, d2]) = rolling_values(&a.rolling, &a.track, "K1,K2")? else {
        return Ok(crate::params::Rolling::NONE);
    };
    let r = crate::params::Rolling { k1, k2, d1, d2 };
    r.validate()?;
    Ok(r)
}

/// The nondimensional resistance of a map's `--rolling RHO1,RHO2 [--track DELTA1,DELTA2]`;
/// None without the flag.
pub fn resistance(
    rolling: &Option<Vec<f64>>,
    track: &Option<Vec<f64>>,
) -> Result<Option<crate::params::Resistance>> {
    let Some([rho1, rho2, delta1, delta2]) = rolling_values(rolling, track, "RHO1,RHO2")? else {
        return Ok(None);
    };
    let r = crate::params::Resistance {
        rho1,
        rho2,
        delta1,
        delta2,
    };
    r.validate()?;
    Ok(Some(r))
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
    let mu = f.mu.map(|v| one_value("mu", v)).transpose()?;
    let d = f.d.map(|v| one_value("d", v)).transpose()?;
    let (mu, d) = match (mu.or(contact.map(|c| c.mu)), d.or(contact.map(|c| c.d))) {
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
