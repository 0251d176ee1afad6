//! `twistcar merge`: the shards of a sweep joined into the CSV, sidecar and summary the whole
//! sweep writes on one machine, byte for byte.
//!
//! Each shard's sidecar records the command line that ran it (without its output and shard
//! flags), the whole grid and its own part. The merge refuses shards whose commands or inputs
//! differ, names every grid frequency no shard covers or more than one covers (and the shards
//! K/N that would cover the missing ones), then parses the command again to rebuild the sweep's
//! options: the merged sidecar is the whole sweep's, and the summary is recomputed on the merged
//! rows by the same code, so transitions across shard boundaries are located by bisection.

use super::super::options::{MergeOptions, SweepOptions};
use crate::output::files::{sidecar_path, write_atomic, write_csv_text};
use anyhow::{Context, bail};
use std::path::{Path, PathBuf};

/// Flags that name outputs or the shard: a shard's command line without them is the sweep's.
const NOT_RECORDED: [&str; 4] = ["--out", "--plot", "--summary", "--shard"];

/// `args` (after the program name) without [`NOT_RECORDED`] and their values.
pub(super) fn recorded_command(args: &[String]) -> Vec<String> {
    let mut out = vec![];
    let mut skip_value = false;
    for a in args {
        if skip_value {
            skip_value = false;
        } else if NOT_RECORDED.contains(&a.as_str()) {
            skip_value = true;
        } else if !NOT_RECORDED.iter().any(|f| a.starts_with(&format!("{f}="))) {
            out.push(a.clone());
        }
    }
    out
}

/// One shard as read: its CSV lines and sidecar.
struct ShardFile {
    path: PathBuf,
    header: Option<String>,
    rows: Vec<String>,
    parameters: serde_json::Value,
    /// K and N of `--shard K/N`.
    k: usize,
    n: usize,
}

fn read_shard(path: &Path) -> anyhow::Result<ShardFile> {
    let text = std::fs::read_to_string(path)
        .with_context(|| format!("cannot read `{}`", path.display()))?;
    let sidecar = sidecar_path(path);
    let json: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&sidecar).with_context(|| {
            format!(
                "`{}` has no sidecar `{}`",
                path.display(),
                sidecar.display()
            )
        })?)
        .with_context(|| format!("`{}` is not JSON", sidecar.display()))?;
    let parameters = json["parameters"].clone();
    let shard = parameters["steering"]["omega"]["shard"]
        .as_str()
        .and_then(|s| s.split_once('/'))
        .and_then(|(k, n)| Some((k.parse().ok()?, n.parse().ok()?)));
    let (Some((k, n)), Some(_)) = (shard, parameters["command"].as_array()) else {
        bail!(
            "`{}` is not a sweep shard: its sidecar has no shard and command (written by `twistcar sweep`)",
            sidecar.display()
        );
    };
    let mut lines: Vec<String> = text.lines().map(String::from).collect();
    // the header is the line whose first field is a name, not a number
    let header = lines
        .first()
        .is_some_and(|l| {
            l.split(',')
                .next()
                .is_some_and(|f| f.parse::<f64>().is_err())
        })
        .then(|| lines.remove(0));
    Ok(ShardFile {
        path: path.to_path_buf(),
        header,
        rows: lines,
        parameters,
        k,
        n,
    })
}

/// The parameters that must agree across shards: all but the shard's own part.
fn common(p: &serde_json::Value) -> serde_json::Value {
    let mut p = p.clone();
    for key in ["this_shard", "shard"] {
        p["steering"]["omega"]
            .as_object_mut()
            .map(|o| o.remove(key));
    }
    for key in ["shard_source", "slurm_array_task_min"] {
        p.as_object_mut().map(|o| o.remove(key));
    }
    p
}

/// The sweep's options from a shard's recorded command, as the whole run (shard 1/1).
fn sweep_options(command: &[String], csv: &Path) -> anyhow::Result<SweepOptions> {
    use clap::Parser;
    let mut argv = vec!["twistcar".to_string()];
    argv.extend(command.iter().cloned());
    argv.extend(["--shard".into(), "1/1".into()]);
    argv.extend(["--out".into(), csv.display().to_string()]);
    let cli = super::super::args::Cli::try_parse_from(&argv).with_context(|| {
        format!(
            "the shards' recorded command `{}` does not parse",
            command.join(" ")
        )
    })?;
    let super::super::args::Command::Sweep(args) = cli.command else {
        bail!(
            "the shards' recorded command `{}` is not a sweep",
            command.join(" ")
        );
    };
    let mut o: SweepOptions = (&args).try_into()?;
    o.shard_source = super::super::options::ShardSource::Whole;
    o.command = command.to_vec();
    Ok(o)
}

pub fn run(o: MergeOptions) -> anyhow::Result<()> {
    let shards: Vec<ShardFile> = o
        .shards
        .iter()
        .map(|p| read_shard(p))
        .collect::<Result<_, _>>()?;
    let first = &shards[0];
    for s in &shards[1..] {
        if s.parameters["command"] != first.parameters["command"] {
            bail!(
                "`{}` ran `{}`, `{}` ran `{}`: not shards of one sweep",
                first.path.display(),
                join_command(&first.parameters),
                s.path.display(),
                join_command(&s.parameters)
            );
        }
        if common(&s.parameters) != common(&first.parameters) || s.n != first.n {
            bail!(
                "`{}` and `{}` record different inputs (or shard counts {} and {}): not shards of one sweep",
                first.path.display(),
                s.path.display(),
                first.n,
                s.n
            );
        }
    }
    let command: Vec<String> = first.parameters["command"]
        .as_array()
        .expect("checked")
        .iter()
        .map(|a| a.as_str().unwrap_or_default().to_string())
        .collect();
    let options = sweep_options(&command, &o.csv)?;
    let grid = super::sweep::grid_points(&options);
    let axes = options.axes.len();
    // a point as its CSV row starts: the other axes' values, then omega
    let key_of = |&(line, omega): &(usize, f64)| {
        let mut at = options.lines[line].clone();
        at.push(omega);
        at
    };
    let index: std::collections::HashMap<Vec<u64>, usize> = grid
        .iter()
        .enumerate()
        .map(|(i, p)| (key_of(p).iter().map(|x| x.to_bits()).collect(), i))
        .collect();
    let names: Vec<&str> = options
        .axes
        .iter()
        .map(|a| a.name)
        .chain(["omega"])
        .collect();
    let describe = |i: usize| {
        let at: Vec<String> = names
            .iter()
            .zip(key_of(&grid[i]))
            .map(|(n, v)| format!("{n} = {v:?}"))
            .collect();
        if axes == 0 {
            at.join(", ")
        } else {
            format!("({})", at.join(", "))
        }
    };
    let n = first.n;
    // which shard and row covers each grid point
    let mut cover: Vec<Vec<(usize, usize)>> = vec![vec![]; grid.len()];
    for (i, s) in shards.iter().enumerate() {
        let block = super::super::options::Shard { k: s.k, n }.of(&grid);
        if s.rows.len() != block.len() {
            bail!(
                "`{}` has {} rows; shard {}/{n} of the grid has {} points",
                s.path.display(),
                s.rows.len(),
                s.k,
                block.len()
            );
        }
        for (j, line) in s.rows.iter().enumerate() {
            let key: Option<Vec<u64>> = crate::csv::fields(line)
                .iter()
                .take(axes + 1)
                .map(|x| x.parse::<f64>().ok().map(f64::to_bits))
                .collect();
            let Some(&at) = key.as_ref().and_then(|k| index.get(k)) else {
                bail!(
                    "`{}` row {} is not a point of the sweep's grid",
                    s.path.display(),
                    j + 1
                );
            };
            cover[at].push((i, j));
        }
    }
    let missing: Vec<usize> = (0..grid.len()).filter(|&i| cover[i].is_empty()).collect();
    let doubled: Vec<usize> = (0..grid.len()).filter(|&i| cover[i].len() > 1).collect();
    let listed = |points: &[usize]| {
        let shown: Vec<String> = points.iter().take(12).map(|&i| describe(i)).collect();
        match points.len().saturating_sub(12) {
            0 => shown.join(", "),
            more => format!("{} and {more} more", shown.join(", ")),
        }
    };
    // the shards whose blocks hold a missing point
    let shard_of = |i: usize| {
        (1..=n)
            .find(|&k| i < k * grid.len() / n)
            .expect("in the grid")
    };
    let mut to_run: Vec<usize> = missing.iter().map(|&i| shard_of(i)).collect();
    to_run.dedup();
    if o.missing {
        let k: Vec<String> = to_run.iter().map(usize::to_string).collect();
        println!("{}", k.join(","));
        return Ok(());
    }
    if !doubled.is_empty() {
        bail!(
            "{} grid points are covered by more than one shard: {}",
            doubled.len(),
            listed(&doubled)
        );
    }
    if !missing.is_empty() {
        let k: Vec<String> = to_run.iter().map(|k| format!("{k}/{n}")).collect();
        bail!(
            "incomplete: {} of {} grid points have no row: {}; run the shards {} (or `merge --missing` for their numbers)",
            missing.len(),
            grid.len(),
            listed(&missing),
            k.join(", ")
        );
    }
    let Some(header) = shards.iter().find_map(|s| s.header.clone()) else {
        bail!("no shard has the CSV header (shard 1 writes it)");
    };
    let table = crate::output::tables::sweep_on(&options.axes);
    if header != table.header() {
        bail!(
            "the shards' header is not this version's sweep header: merge with the twistcar that ran them"
        );
    }
    let header_fields: Vec<String> = header.split(',').map(String::from).collect();
    let mut csv = format!("{header}\n");
    let mut points = vec![];
    for (c, p) in cover.iter().zip(&grid) {
        let (i, j) = c[0];
        let line = &shards[i].rows[j];
        let point = crate::output::tables::sweep_point(&header_fields, line)
            .map_err(|e| anyhow::anyhow!("`{}` row {}: {e}", shards[i].path.display(), j + 1))?;
        points.push((p.0, point));
        csv += line;
        csv.push('\n');
    }
    let summary = match &o.summary {
        Some(_) => {
            super::progress("merge: locating the skid-state transitions");
            let s = super::sweep::summary_json(&options, &points)?;
            super::progress_done();
            Some(s)
        }
        None => None,
    };
    write_csv_text(
        &o.csv,
        &table,
        &csv,
        super::sweep::sidecar_inputs(&options, &grid),
    )?;
    if let (Some(path), Some(s)) = (&o.summary, &summary) {
        write_atomic(path, s.as_bytes())?;
    }
    println!(
        "merged {} shards of {n}: {} rows, every grid point once; wrote {}{}",
        shards.len(),
        grid.len(),
        o.csv.display(),
        o.summary
            .as_ref()
            .map_or(String::new(), |p| format!(" and {}", p.display()))
    );
    Ok(())
}

fn join_command(p: &serde_json::Value) -> String {
    p["command"]
        .as_array()
        .map(|a| {
            a.iter()
                .filter_map(|x| x.as_str())
                .collect::<Vec<_>>()
                .join(" ")
        })
        .unwrap_or_default()
}
