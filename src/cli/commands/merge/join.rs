//! Shards checked against each other and joined over the grid: what merging a sweep and
//! merging a map share. The plan is [`crate::results::merge::plan`]'s; this says what it found.

use super::super::super::options::MergeOptions;
use crate::output::shards::ShardFile;
use crate::results::merge::{Grid, ShardError, plan};
use anyhow::{Context, bail};
use std::path::Path;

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

/// The grid a merge joins, with how a point is named in a message.
pub(super) struct Points<'a> {
    pub(super) grid: Grid,
    /// How many leading numbers of a CSV row are its point's key.
    pub(super) key_fields: usize,
    pub(super) describe: Box<dyn Fn(usize) -> String + 'a>,
}

/// Each grid point's (shard, row) after checking that the shards cover the grid exactly once;
/// None where `--missing` asked only for the shards still to run (printed).
pub(super) fn join(
    o: &MergeOptions,
    shards: &[ShardFile],
    points: &Points,
) -> anyhow::Result<Option<Vec<(usize, usize)>>> {
    let n = shards[0].n;
    let keys: Vec<_> = shards.iter().map(|s| s.keys(points.key_fields)).collect();
    let plan = match plan(&points.grid, n, &keys) {
        Ok(plan) => plan,
        Err(ShardError::RowCount { shard, rows, block }) => bail!(
            "`{}` has {rows} rows; shard {}/{n} of the grid has {block}",
            shards[shard].path.display(),
            shards[shard].k,
        ),
        Err(ShardError::NotOnGrid { shard, row }) => bail!(
            "`{}` row {} is not a point of the grid",
            shards[shard].path.display(),
            row + 1
        ),
    };
    let listed = |at: &[usize]| {
        let shown: Vec<String> = at.iter().take(12).map(|&i| (points.describe)(i)).collect();
        match at.len().saturating_sub(12) {
            0 => shown.join(", "),
            more => format!("{} and {more} more", shown.join(", ")),
        }
    };
    if o.missing {
        let k: Vec<String> = plan.to_run.iter().map(usize::to_string).collect();
        println!("{}", k.join(","));
        return Ok(None);
    }
    if !plan.doubled.is_empty() {
        bail!(
            "{} grid points are covered by more than one shard: {}",
            plan.doubled.len(),
            listed(&plan.doubled)
        );
    }
    if !plan.missing.is_empty() {
        let k: Vec<String> = plan.to_run.iter().map(|k| format!("{k}/{n}")).collect();
        bail!(
            "incomplete: {} of {} grid points have no row: {}; run the shards {} (or `merge --missing` for their numbers)",
            plan.missing.len(),
            plan.cover.len(),
            listed(&plan.missing),
            k.join(", ")
        );
    }
    Ok(plan.complete())
}
