//! The options of `twistcar sweep` and of its shards.

use super::runs::{starts, tolerances};
use super::*;

/// `twistcar sweep`.
pub struct SweepOptions {
    /// The vehicle at `--omega-min` (each frequency replaces its omega), the friction, the whole
    /// sweep's frequencies, the ranged ones of --mu, --eps, --d and their lines, the starts.
    pub request: SweepRequest,
    pub conversion_note: Option<String>,
    pub shard: Shard,
    pub shard_source: ShardSource,
    /// The command line that gave these options, without its output and shard flags (the
    /// sidecar records it; `merge` parses it again); set by the dispatcher.
    pub command: Vec<String>,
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

/// Where a run's shard came from: `--shard`, a Slurm array task, or neither (the whole).
#[derive(Clone, Debug, PartialEq)]
pub enum ShardSource {
    Flag,
    /// `SLURM_ARRAY_TASK_ID` and the array's first index (`SLURM_ARRAY_TASK_MIN`).
    Slurm {
        task_id: usize,
        task_min: usize,
    },
    Whole,
}

impl ShardSource {
    pub fn text(&self) -> String {
        match self {
            ShardSource::Flag => "--shard".into(),
            ShardSource::Slurm { task_id, task_min } => format!(
                "Slurm array task {task_id} (SLURM_ARRAY_TASK_ID; the array starts at {task_min})"
            ),
            ShardSource::Whole => "none (the whole grid)".into(),
        }
    }
}

impl Shard {
    /// `--shard` if given; else, inside a Slurm array task, shard ID - MIN + 1 of COUNT; else
    /// the whole. An array with a step, or whose count is not MAX - MIN + 1 (`--array=1,3,7`),
    /// is refused: its tasks would not tile the grid. `env` reads a variable (the process's
    /// environment in the CLI).
    pub fn resolve(
        flag: Option<&str>,
        env: impl Fn(&str) -> Option<String>,
    ) -> Result<(Self, ShardSource)> {
        if let Some(text) = flag {
            return Ok((Self::parse(text)?, ShardSource::Flag));
        }
        let variable = |name: &str| -> Result<Option<usize>> {
            env(name)
                .map(|v| {
                    v.trim().parse::<usize>().map_err(|_| {
                        invalid(
                            "shard",
                            format!("is absent and {name} = `{v}` is not a whole number"),
                        )
                    })
                })
                .transpose()
        };
        let Some(id) = variable("SLURM_ARRAY_TASK_ID")? else {
            return Ok((Self { k: 1, n: 1 }, ShardSource::Whole));
        };
        let needed = |name: &str| {
            variable(name)?.ok_or_else(|| {
                invalid(
                    "shard",
                    format!(
                        "is absent and SLURM_ARRAY_TASK_ID is set without {name}: give --shard K/N"
                    ),
                )
            })
        };
        let (min, count) = (
            needed("SLURM_ARRAY_TASK_MIN")?,
            needed("SLURM_ARRAY_TASK_COUNT")?,
        );
        if let Some(step) = variable("SLURM_ARRAY_TASK_STEP")?.filter(|&s| s != 1) {
            return Err(invalid(
                "shard",
                format!(
                    "is absent and the Slurm array has step {step}: its tasks would skip shards; submit --array=MIN-MAX without a step, or give --shard K/N"
                ),
            ));
        }
        if let Some(max) = variable("SLURM_ARRAY_TASK_MAX")?
            && max + 1 != min + count
        {
            return Err(invalid(
                "shard",
                format!(
                    "is absent and the Slurm array's {count} tasks do not fill its range {min}-{max}: submit a contiguous --array=MIN-MAX, or give --shard K/N"
                ),
            ));
        }
        if count == 0 || id < min || id - min >= count {
            return Err(invalid(
                "shard",
                format!(
                    "is absent and SLURM_ARRAY_TASK_ID = {id} lies outside the array {min}..{min}+{count}"
                ),
            ));
        }
        Ok((
            Self {
                k: id - min + 1,
                n: count,
            },
            ShardSource::Slurm {
                task_id: id,
                task_min: min,
            },
        ))
    }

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

    /// The indices of this shard's block of `len` items.
    pub fn range(self, len: usize) -> std::ops::Range<usize> {
        crate::results::merge::block(self.k, self.n, len)
    }

    /// This shard's block of `all`.
    pub fn of<T>(self, all: &[T]) -> &[T] {
        &all[self.range(all.len())]
    }

    /// Shards after the first omit the CSV header so that the shards' CSVs concatenate.
    pub fn csv_header(self) -> crate::output::files::Header {
        if self.k == 1 {
            crate::output::files::Header::Written
        } else {
            crate::output::files::Header::Omitted
        }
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
        let (shard, shard_source) =
            Shard::resolve(a.shard.as_deref(), |name| std::env::var(name).ok())?;
        // counted before allocating them
        let (count, flag) = match a.count {
            Some(n) => (n as f64, "count"),
            None => (
                crate::results::sweep::frequency_count(omega_min, omega_max, step),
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
            Some(n) => crate::results::sweep::frequencies_between(omega_min, omega_max, n),
            None => crate::results::sweep::frequencies(omega_min, omega_max, step),
        };
        let csv = output_file(&a.out, "out")?;
        let summary = a
            .summary
            .as_deref()
            .map(|p| output_file(p, "summary"))
            .transpose()?;
        // the ranged axes; the vehicle and friction are built at each axis's first value
        let (mut input, mut friction_args) = (a.input.clone(), a.friction.clone());
        let mut axes = vec![];
        for (name, unit) in crate::results::sweep::GRID_AXES {
            let slot = match name {
                "mu" => &mut friction_args.mu,
                "eps" => &mut input.eps,
                _ => &mut friction_args.d,
            };
            // the axis's name is its flag's
            if let Some(Values::Range { from, to, step }) = *slot {
                let flag = name;
                if !(step > 0.0
                    && step.is_finite()
                    && to >= from
                    && from.is_finite()
                    && to.is_finite())
                {
                    return Err(invalid(
                        flag,
                        format!("range {from}:{to}:{step} needs from <= to and a step > 0"),
                    ));
                }
                let count = crate::results::sweep::frequency_count(from, to, step);
                if count > MAX_FREQUENCIES as f64 {
                    return Err(invalid(
                        flag,
                        format!("range gives {count:.0} values; at most {MAX_FREQUENCIES}"),
                    ));
                }
                let values = crate::results::sweep::frequencies(from, to, step);
                for &v in &values {
                    match name {
                        "eps" => bounded(flag, v, "[0, inf) rad", v >= 0.0)?,
                        "mu" => bounded(flag, v, "(0, inf)", v > 0.0)?,
                        _ => bounded(flag, v, "(0, inf) m", v > 0.0)?,
                    };
                }
                *slot = Some(Values::One(values[0]));
                axes.push(crate::results::sweep::GridAxis { name, unit, values });
            }
        }
        let (mut vehicle, friction) =
            vehicle_and_friction(&a.params, &input, Some(omega_min), &friction_args)?;
        vehicle.rolling = rolling(&a.rolling)?;
        let lines = crate::results::sweep::grid_lines(&axes);
        if (lines.len() * frequencies.len()) as f64 > MAX_FREQUENCIES as f64 {
            // only a grid with a ranged axis can pass the frequencies' own limit
            return Err(invalid(
                axes[0].name,
                format!(
                    "the grid has {} x {} points; at most {MAX_FREQUENCIES}",
                    lines.len(),
                    frequencies.len()
                ),
            ));
        }
        if !axes.is_empty() && a.plot.is_some() {
            return Err(invalid(
                "plot",
                format!(
                    "draws one sweep in omega; this grid has {} (ranged {}): plot the CSV's lines, or sweep one value at a time",
                    lines.len(),
                    axes.iter()
                        .map(|x| format!("--{}", x.name))
                        .collect::<Vec<_>>()
                        .join(", ")
                ),
            ));
        }
        Ok(Self {
            request: SweepRequest {
                vehicle,
                friction,
                frequencies,
                axes,
                lines,
                starts: starts(a.starts)?,
                tolerances: tolerances(&a.tolerances)?,
            },
            conversion_note: conversion_note(&a.params.spec())?,
            shard,
            shard_source,
            command: vec![],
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
