//! Shards read, checked against each other, and joined over the grid: what merging a sweep and
//! merging a map share.

use super::super::super::options::MergeOptions;
use crate::output::files::sidecar_path;
use anyhow::{Context, bail};
use std::path::{Path, PathBuf};

/// One shard as read: its CSV lines and sidecar.
pub(super) struct ShardFile {
    pub(super) path: PathBuf,
    pub(super) header: Option<String>,
    pub(super) rows: Vec<String>,
    pub(super) parameters: serde_json::Value,
    /// K and N of `--shard K/N`.
    pub(super) k: usize,
    pub(super) n: usize,
}

pub(super) fn read_shard(path: &Path) -> anyhow::Result<ShardFile> {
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
    let shard = parameters["shard"]
        .as_str()
        .and_then(|s| s.split_once('/'))
        .and_then(|(k, n)| Some((k.parse().ok()?, n.parse().ok()?)));
    let (Some((k, n)), Some(_)) = (shard, parameters["command"].as_array()) else {
        bail!(
            "`{}` is not a shard: its sidecar has no shard and command (written by `twistcar sweep` or `twistcar map`)",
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
pub(super) fn common(p: &serde_json::Value) -> serde_json::Value {
    let mut p = p.clone();
    p["steering"]["omega"]
        .as_object_mut()
        .map(|o| o.remove("this_shard"));
    for key in ["shard", "shard_source"] {
        p.as_object_mut().map(|o| o.remove(key));
    }
    p
}

/// The command line a shard recorded, parsed again as the whole run (shard 1/1) writing
/// `outputs` (flag, path) pairs.
pub(super) fn reparse(
    command: &[String],
    outputs: &[(&str, &Path)],
) -> anyhow::Result<super::super::super::args::Command> {
    use clap::Parser;
    let mut argv = vec!["twistcar".to_string()];
    argv.extend(command.iter().cloned());
    argv.extend(["--shard".into(), "1/1".into()]);
    for (flag, path) in outputs {
        argv.extend([flag.to_string(), path.display().to_string()]);
    }
    let cli = super::super::super::args::Cli::try_parse_from(&argv).with_context(|| {
        format!(
            "the shards' recorded command `{}` does not parse",
            command.join(" ")
        )
    })?;
    Ok(cli.command)
}

/// What a merge joins: the grid's points, each keyed by the numbers its CSV row starts with,
/// grouped in units a shard takes whole (a sweep's point, a map's row).
pub(super) struct Grid<'a> {
    pub(super) keys: Vec<Vec<u64>>,
    pub(super) key_fields: usize,
    pub(super) per_unit: usize,
    pub(super) describe: Box<dyn Fn(usize) -> String + 'a>,
}

/// Each grid point's (shard, row) after checking that the shards cover the grid exactly once;
/// None where `--missing` asked only for the shards still to run (printed).
pub(super) fn join(
    o: &MergeOptions,
    shards: &[ShardFile],
    grid: &Grid,
) -> anyhow::Result<Option<Vec<(usize, usize)>>> {
    let n = shards[0].n;
    let units = grid.keys.len() / grid.per_unit;
    let shard = |k: usize| super::super::super::options::Shard { k, n };
    let index: std::collections::HashMap<&[u64], usize> = grid
        .keys
        .iter()
        .enumerate()
        .map(|(i, k)| (k.as_slice(), i))
        .collect();
    let mut cover: Vec<Vec<(usize, usize)>> = vec![vec![]; grid.keys.len()];
    for (i, s) in shards.iter().enumerate() {
        let block = shard(s.k).range(units).len() * grid.per_unit;
        if s.rows.len() != block {
            bail!(
                "`{}` has {} rows; shard {}/{n} of the grid has {block}",
                s.path.display(),
                s.rows.len(),
                s.k,
            );
        }
        for (j, line) in s.rows.iter().enumerate() {
            let key: Option<Vec<u64>> = crate::csv::fields(line)
                .iter()
                .take(grid.key_fields)
                .map(|x| x.parse::<f64>().ok().map(f64::to_bits))
                .collect();
            let Some(&at) = key.as_deref().and_then(|k| index.get(k)) else {
                bail!(
                    "`{}` row {} is not a point of the grid",
                    s.path.display(),
                    j + 1
                );
            };
            cover[at].push((i, j));
        }
    }
    let missing: Vec<usize> = (0..cover.len()).filter(|&i| cover[i].is_empty()).collect();
    let doubled: Vec<usize> = (0..cover.len()).filter(|&i| cover[i].len() > 1).collect();
    let listed = |points: &[usize]| {
        let shown: Vec<String> = points
            .iter()
            .take(12)
            .map(|&i| (grid.describe)(i))
            .collect();
        match points.len().saturating_sub(12) {
            0 => shown.join(", "),
            more => format!("{} and {more} more", shown.join(", ")),
        }
    };
    // the shards whose blocks hold a missing point
    let shard_of = |i: usize| {
        (1..=n)
            .find(|&k| shard(k).range(units).contains(&(i / grid.per_unit)))
            .expect("in the grid")
    };
    let mut to_run: Vec<usize> = missing.iter().map(|&i| shard_of(i)).collect();
    to_run.dedup();
    if o.missing {
        let k: Vec<String> = to_run.iter().map(usize::to_string).collect();
        println!("{}", k.join(","));
        return Ok(None);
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
            cover.len(),
            listed(&missing),
            k.join(", ")
        );
    }
    Ok(Some(cover.into_iter().map(|c| c[0]).collect()))
}

/// The merged CSV's text (header, then the rows in grid order) after checking the header.
pub(super) fn merged_csv(
    shards: &[ShardFile],
    rows: &[(usize, usize)],
    header: &str,
) -> anyhow::Result<String> {
    let Some(found) = shards.iter().find_map(|s| s.header.clone()) else {
        bail!("no shard has the CSV header (shard 1 writes it)");
    };
    if found != header {
        bail!("the shards' header is not this version's: merge with the twistcar that ran them");
    }
    let mut csv = format!("{header}\n");
    for &(i, j) in rows {
        csv += &shards[i].rows[j];
        csv.push('\n');
    }
    Ok(csv)
}

/// The merged rows (shard, row) read back by `cell`, the reader of the table that wrote them.
pub(super) fn read_back<T>(
    shards: &[ShardFile],
    rows: &[(usize, usize)],
    header: &str,
    cell: impl Fn(&[String], &str) -> Result<T, String>,
) -> anyhow::Result<Vec<T>> {
    let header: Vec<String> = header.split(',').map(String::from).collect();
    rows.iter()
        .map(|&(i, j)| {
            cell(&header, &shards[i].rows[j])
                .map_err(|e| anyhow::anyhow!("`{}` row {}: {e}", shards[i].path.display(), j + 1))
        })
        .collect()
}

pub(super) fn join_command(p: &serde_json::Value) -> String {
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
