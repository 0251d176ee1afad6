//! The options of the simulation commands: simulate, periodic, sweep.

use super::*;

/// `twistcar steady`.
pub struct SteadyOptions {
    pub vehicle: Vehicle,
    pub conversion_note: Option<String>,
    pub csv: Option<PathBuf>,
    pub json: bool,
}

impl TryFrom<&SteadyArgs> for SteadyOptions {
    type Error = OptionError;
    fn try_from(a: &SteadyArgs) -> Result<Self> {
        let mut vehicle = vehicle(&a.params, &a.input, None)?;
        vehicle.rolling = rolling(&a.rolling)?;
        if vehicle.rolling.is_none() {
            return Err(invalid(
                "rolling",
                "K1,K2 with K1 + K2 > 0 is needed: without resistance there is no steady motion (the vehicle accelerates; `meanacc` gives the rate)",
            ));
        }
        Ok(Self {
            vehicle,
            conversion_note: conversion_note(&a.params.spec())?,
            csv: a
                .csv
                .as_deref()
                .map(|p| output_file(p, "csv"))
                .transpose()?,
            json: a.json,
        })
    }
}

/// `twistcar simulate`.
pub struct SimulateOptions {
    pub request: RunRequest,
    pub conversion_note: Option<String>,
    pub csv: Option<PathBuf>,
    pub plot: Option<PathBuf>,
    pub json: bool,
}

impl TryFrom<&SimulateArgs> for SimulateOptions {
    type Error = OptionError;
    fn try_from(a: &SimulateArgs) -> Result<Self> {
        let (mut vehicle, friction) = match a.model {
            ModelArg::Noskid => (vehicle(&a.params, &a.input, None)?, None),
            ModelArg::Hybrid => {
                let (v, f) = vehicle_and_friction(&a.params, &a.input, None, &a.friction)?;
                (v, Some(f))
            }
        };
        vehicle.rolling = rolling(&a.rolling)?;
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
        Ok(Self {
            request: RunRequest {
                vehicle,
                friction,
                t_end,
                dt,
                tolerances: tolerances(&a.tolerances)?,
            },
            conversion_note: conversion_note(&a.params.spec())?,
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
    pub request: PeriodicRequest,
    pub conversion_note: Option<String>,
    pub json: bool,
}

/// The integrator's tolerances: `--rtol` in [1e-14, 1), `--atol` in (0, 1) (default
/// `--rtol` times [`ATOL_PER_RTOL`]).
pub(super) fn tolerances(a: &ToleranceArgs) -> Result<Tolerances> {
    let rtol = bounded(
        "rtol",
        a.rtol,
        "[1e-14, 1)",
        a.rtol >= 1e-14 && a.rtol < 1.0,
    )?;
    let atol = match a.atol {
        Some(atol) => bounded("atol", atol, "(0, 1)", atol > 0.0 && atol < 1.0)?,
        None => rtol * ATOL_PER_RTOL,
    };
    Ok(Tolerances { rtol, atol })
}

/// At most this many seeded starts per frequency.
pub const MAX_STARTS: usize = 10_000;

pub(super) fn starts(n: usize) -> Result<usize> {
    if n > MAX_STARTS {
        return Err(invalid("starts", format!("{n} is more than {MAX_STARTS}")));
    }
    Ok(n)
}

impl TryFrom<&PeriodicArgs> for PeriodicOptions {
    type Error = OptionError;
    fn try_from(a: &PeriodicArgs) -> Result<Self> {
        let (mut vehicle, friction) = vehicle_and_friction(&a.params, &a.input, None, &a.friction)?;
        vehicle.rolling = rolling(&a.rolling)?;
        Ok(Self {
            request: PeriodicRequest {
                vehicle,
                friction,
                starts: starts(a.starts)?,
                tolerances: tolerances(&a.tolerances)?,
            },
            conversion_note: conversion_note(&a.params.spec())?,
            json: a.json,
        })
    }
}

/// `twistcar continue`.
pub struct ContinueOptions {
    pub request: BranchRequest,
    pub conversion_note: Option<String>,
    pub csv: PathBuf,
    pub plot: Option<PathBuf>,
    pub json: bool,
}

impl TryFrom<&ContinueArgs> for ContinueOptions {
    type Error = OptionError;
    fn try_from(a: &ContinueArgs) -> Result<Self> {
        use crate::results::branch::Parameter;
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
            None => default("from", crate::results::SECTION5_SWEEP.0)?,
        };
        let to = match a.to {
            Some(x) => x,
            None => default("to", crate::results::SECTION5_SWEEP.1)?,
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
            request: BranchRequest {
                vehicle,
                friction,
                parameter,
                from,
                to,
            },
            conversion_note: conversion_note(&a.params.spec())?,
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

/// `twistcar merge`.
pub struct MergeOptions {
    pub shards: Vec<PathBuf>,
    pub csv: PathBuf,
    pub summary: Option<PathBuf>,
    pub picture: Option<PathBuf>,
    pub missing: bool,
}

impl MergeOptions {
    pub fn new(
        shards: &[PathBuf],
        out: &Path,
        summary: Option<&Path>,
        picture: Option<&Path>,
        missing: bool,
    ) -> Result<Self> {
        for s in shards {
            if !s.is_file() {
                return Err(invalid(
                    "shards",
                    format!("lists `{}`, which is not a file", s.display()),
                ));
            }
        }
        let csv = output_file(out, "out")?;
        Ok(Self {
            shards: shards.to_vec(),
            csv,
            summary: summary.map(|p| output_file(p, "summary")).transpose()?,
            picture: picture.map(|p| picture_file(p, "picture")).transpose()?,
            missing,
        })
    }
}

#[cfg(test)]
mod shard_tests {
    use super::*;

    fn slurm(vars: &[(&str, &str)]) -> Result<(Shard, ShardSource)> {
        let vars: Vec<(String, String)> = vars
            .iter()
            .map(|(k, v)| (k.to_string(), v.to_string()))
            .collect();
        Shard::resolve(None, move |name| {
            vars.iter().find(|(k, _)| k == name).map(|(_, v)| v.clone())
        })
    }

    #[test]
    fn a_slurm_array_task_is_the_shard_of_its_index_in_the_array() {
        let (s, source) = slurm(&[
            ("SLURM_ARRAY_TASK_ID", "7"),
            ("SLURM_ARRAY_TASK_MIN", "5"),
            ("SLURM_ARRAY_TASK_MAX", "8"),
            ("SLURM_ARRAY_TASK_COUNT", "4"),
            ("SLURM_ARRAY_TASK_STEP", "1"),
        ])
        .unwrap();
        assert_eq!((s.k, s.n), (3, 4));
        assert_eq!(
            source,
            ShardSource::Slurm {
                task_id: 7,
                task_min: 5
            }
        );
        let (s, source) = slurm(&[]).unwrap();
        assert_eq!((s.k, s.n, source), (1, 1, ShardSource::Whole));
        // the flag wins over the environment
        let (s, source) = Shard::resolve(Some("2/3"), |_| Some("9".to_string())).unwrap();
        assert_eq!((s.k, s.n, source), (2, 3, ShardSource::Flag));
    }

    #[test]
    fn arrays_whose_tasks_would_not_tile_the_grid_are_refused() {
        let refused = |vars: &[(&str, &str)], why: &str| {
            let e = slurm(vars).unwrap_err().to_string();
            assert!(e.contains("--shard") && e.contains(why), "{e}");
        };
        let base = [("SLURM_ARRAY_TASK_ID", "3"), ("SLURM_ARRAY_TASK_MIN", "1")];
        refused(
            &[
                base[0],
                base[1],
                ("SLURM_ARRAY_TASK_COUNT", "4"),
                ("SLURM_ARRAY_TASK_STEP", "2"),
                ("SLURM_ARRAY_TASK_MAX", "7"),
            ],
            "step 2",
        );
        refused(
            &[
                base[0],
                base[1],
                ("SLURM_ARRAY_TASK_COUNT", "3"),
                ("SLURM_ARRAY_TASK_MAX", "7"),
            ],
            "do not fill its range 1-7",
        );
        refused(&[base[0], base[1]], "without SLURM_ARRAY_TASK_COUNT");
        refused(
            &[
                ("SLURM_ARRAY_TASK_ID", "x"),
                base[1],
                ("SLURM_ARRAY_TASK_COUNT", "3"),
            ],
            "not a whole number",
        );
        refused(
            &[
                ("SLURM_ARRAY_TASK_ID", "9"),
                base[1],
                ("SLURM_ARRAY_TASK_COUNT", "3"),
            ],
            "outside the array",
        );
    }

    #[test]
    fn shards_tile_the_grid_in_order() {
        let all: Vec<usize> = (0..11).collect();
        let joined: Vec<usize> = (1..=4)
            .flat_map(|k| Shard { k, n: 4 }.of(&all).to_vec())
            .collect();
        assert_eq!(joined, all);
    }
}
