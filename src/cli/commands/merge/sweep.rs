//! A sweep's shards merged: the CSV, its sidecar and the summary recomputed on the merged rows.

use super::super::super::options::{MergeOptions, SweepOptions};
use super::join::{Points, join, reparse};
use crate::output::files::{write_atomic, write_csv_text};
use crate::output::shards::{ShardFile, merged_csv, read_back};
use crate::results::merge::Grid;

pub(super) fn merge_sweep(
    o: &MergeOptions,
    shards: &[ShardFile],
    command: &[String],
) -> anyhow::Result<()> {
    let super::super::super::args::Command::Sweep(args) = reparse(command, &[("--out", &o.csv)])?
    else {
        unreachable!("a sweep's command");
    };
    let mut options: SweepOptions = (&args).try_into()?;
    options.shard_source = super::super::super::options::ShardSource::Whole;
    options.command = command.to_vec();
    let points = options.request.points();
    let names: Vec<&str> = options
        .request
        .axes
        .iter()
        .map(|a| a.name)
        .chain(["omega"])
        .collect();
    // a point as its CSV row starts: the other axes' values, then omega
    let key_of = |&(line, omega): &(usize, f64)| {
        let mut at = options.request.lines[line].clone();
        at.push(omega);
        at
    };
    let grid = Points {
        grid: Grid {
            keys: points
                .iter()
                .map(|p| key_of(p).iter().map(|x| x.to_bits()).collect())
                .collect(),
            per_unit: 1,
        },
        key_fields: names.len(),
        describe: Box::new(|i| {
            let at: Vec<String> = names
                .iter()
                .zip(key_of(&points[i]))
                .map(|(n, v)| format!("{n} = {v:?}"))
                .collect();
            if names.len() == 1 {
                at.join(", ")
            } else {
                format!("({})", at.join(", "))
            }
        }),
    };
    let Some(rows) = join(o, shards, &grid)? else {
        return Ok(());
    };
    let table = crate::output::tables::sweep_on(&options.request.axes);
    let csv = merged_csv(shards, &rows, &table)?;
    let read: Vec<(usize, crate::results::sweep::SweepPoint)> = points
        .iter()
        .map(|p| p.0)
        .zip(read_back(
            shards,
            &rows,
            &table,
            crate::output::tables::sweep_point,
        )?)
        .collect();
    let summary = match &o.summary {
        Some(_) => {
            super::super::terminal::progress("merge: locating the skid-state transitions");
            let s = super::super::sweep::summary_json(&options, &read)?;
            super::super::terminal::progress_done();
            Some(s)
        }
        None => None,
    };
    write_csv_text(
        &o.csv,
        &table,
        &csv,
        super::super::sweep::sidecar_inputs(&options, &points),
    )?;
    if let (Some(path), Some(s)) = (&o.summary, &summary) {
        write_atomic(path, s.as_bytes())?;
    }
    println!(
        "merged {} shards of {}: {} rows, every grid point once; wrote {}{}",
        shards.len(),
        shards[0].n,
        points.len(),
        o.csv.display(),
        o.summary
            .as_ref()
            .map_or(String::new(), |p| format!(" and {}", p.display()))
    );
    Ok(())
}
