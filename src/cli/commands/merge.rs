//! `twistcar merge`: the shards of a sweep or a map joined into the outputs the whole run writes
//! on one machine, byte for byte: the CSV and sidecar, and a sweep's summary or a map's picture.
//!
//! Each shard's sidecar records the command line that ran it (without its output and shard
//! flags), its shard K/N and where that came from. The merge refuses shards whose commands or
//! inputs differ, names every grid point (a sweep's point, a map's cell) that no shard covers or
//! more than one covers, and the shards K/N that would cover the missing ones. It then parses the
//! command again as the whole run, so the merged sidecar is the whole run's. A sweep's summary
//! is recomputed on the merged rows by the same code, so transitions across shard boundaries are
//! located by bisection. A map's cells are read back from the CSV and drawn.

use super::super::options::{MergeOptions, SweepOptions};
use crate::output::files::{sidecar_path, write_atomic, write_csv_text};
use anyhow::{Context, bail};
use std::path::{Path, PathBuf};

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
fn common(p: &serde_json::Value) -> serde_json::Value {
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
fn reparse(
    command: &[String],
    outputs: &[(&str, &Path)],
) -> anyhow::Result<super::super::args::Command> {
    use clap::Parser;
    let mut argv = vec!["twistcar".to_string()];
    argv.extend(command.iter().cloned());
    argv.extend(["--shard".into(), "1/1".into()]);
    for (flag, path) in outputs {
        argv.extend([flag.to_string(), path.display().to_string()]);
    }
    let cli = super::super::args::Cli::try_parse_from(&argv).with_context(|| {
        format!(
            "the shards' recorded command `{}` does not parse",
            command.join(" ")
        )
    })?;
    Ok(cli.command)
}

/// What a merge joins: the grid's points, each keyed by the numbers its CSV row starts with,
/// grouped in units a shard takes whole (a sweep's point, a map's row).
struct Grid<'a> {
    keys: Vec<Vec<u64>>,
    key_fields: usize,
    per_unit: usize,
    describe: Box<dyn Fn(usize) -> String + 'a>,
}

/// Each grid point's (shard, row) after checking that the shards cover the grid exactly once;
/// None where `--missing` asked only for the shards still to run (printed).
fn join(
    o: &MergeOptions,
    shards: &[ShardFile],
    grid: &Grid,
) -> anyhow::Result<Option<Vec<(usize, usize)>>> {
    let n = shards[0].n;
    let units = grid.keys.len() / grid.per_unit;
    let shard = |k: usize| super::super::options::Shard { k, n };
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
fn merged_csv(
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
fn read_back<T>(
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
                "`{}` ran `{}`, `{}` ran `{}`: not shards of one run",
                first.path.display(),
                join_command(&first.parameters),
                s.path.display(),
                join_command(&s.parameters)
            );
        }
        if common(&s.parameters) != common(&first.parameters) || s.n != first.n {
            bail!(
                "`{}` and `{}` record different inputs (or shard counts {} and {}): not shards of one run",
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
    match command.first().map(String::as_str) {
        Some("sweep") => merge_sweep(&o, &shards, &command),
        Some("map") => merge_map(&o, &shards, &command),
        _ => bail!(
            "the shards ran `{}`: only `sweep` and `map` shards merge",
            command.join(" ")
        ),
    }
}

fn merge_sweep(o: &MergeOptions, shards: &[ShardFile], command: &[String]) -> anyhow::Result<()> {
    let super::super::args::Command::Sweep(args) = reparse(command, &[("--out", &o.csv)])? else {
        unreachable!("a sweep's command");
    };
    let mut options: SweepOptions = (&args).try_into()?;
    options.shard_source = super::super::options::ShardSource::Whole;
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
    let grid = Grid {
        keys: points
            .iter()
            .map(|p| key_of(p).iter().map(|x| x.to_bits()).collect())
            .collect(),
        key_fields: names.len(),
        per_unit: 1,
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
    let csv = merged_csv(shards, &rows, &table.header())?;
    let read: Vec<(usize, crate::results::sweep::SweepPoint)> = points
        .iter()
        .map(|p| p.0)
        .zip(read_back(
            shards,
            &rows,
            &table.header(),
            crate::output::tables::sweep_point,
        )?)
        .collect();
    let summary = match &o.summary {
        Some(_) => {
            super::terminal::progress("merge: locating the skid-state transitions");
            let s = super::sweep::summary_json(&options, &read)?;
            super::terminal::progress_done();
            Some(s)
        }
        None => None,
    };
    write_csv_text(
        &o.csv,
        &table,
        &csv,
        super::sweep::sidecar_inputs(&options, &points),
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

fn merge_map(o: &MergeOptions, shards: &[ShardFile], command: &[String]) -> anyhow::Result<()> {
    use crate::results::cell_centre as centre;
    use crate::results::map::{ExactMap, ReversalMap};
    if o.summary.is_some() {
        bail!("`--summary` is a sweep's; a map's merge writes its CSV, sidecar and picture");
    }
    let picture = o
        .picture
        .clone()
        .unwrap_or_else(|| o.csv.with_extension("png"));
    let super::super::args::Command::Map(args) =
        reparse(command, &[("--csv", &o.csv), ("--out", &picture)])?
    else {
        unreachable!("a map's command");
    };
    let mut options: super::super::options::MapOptions = (&args).try_into()?;
    options.shard_source = super::super::options::ShardSource::Whole;
    options.command = command.to_vec();
    let spec = options.spec.clone();
    let centres = |j: usize, i: usize| {
        (
            centre(spec.x_range, spec.nx, i),
            centre(spec.y_range, spec.ny, j),
        )
    };
    let grid = Grid {
        keys: (0..spec.ny)
            .flat_map(|j| (0..spec.nx).map(move |i| (j, i)))
            .map(|(j, i)| {
                let (x, y) = centres(j, i);
                vec![x.to_bits(), y.to_bits()]
            })
            .collect(),
        key_fields: 2,
        per_unit: spec.nx,
        describe: Box::new(|k| {
            let (x, y) = centres(k / spec.nx, k % spec.nx);
            format!("({} = {x:?}, {} = {y:?})", spec.x.name(), spec.y.name())
        }),
    };
    let Some(rows) = join(o, shards, &grid)? else {
        return Ok(());
    };
    let inputs = super::map::map_inputs(&options, options.exact);
    match options.exact {
        None => {
            let table = crate::output::tables::reversal_map(&spec);
            let csv = merged_csv(shards, &rows, &table.header())?;
            let cells = read_back(shards, &rows, &table.header(), |h, l| {
                crate::output::tables::reversal_cell(&spec, h, l)
            })?;
            let m = ReversalMap {
                spec: spec.clone(),
                cells,
            };
            write_csv_text(&o.csv, &table, &csv, inputs)?;
            super::map::draw_plain(&options, &m)?;
        }
        Some(kind) => {
            let table = crate::output::tables::exact_map(&spec, kind);
            let csv = merged_csv(shards, &rows, &table.header())?;
            let cells = read_back(shards, &rows, &table.header(), |h, l| {
                crate::output::tables::exact_cell(&spec, kind, h, l)
            })?;
            let m = ExactMap {
                spec: spec.clone(),
                kind,
                cells,
            };
            write_csv_text(&o.csv, &table, &csv, inputs)?;
            let shows = super::map::draw_exact(&options, kind, &m)?;
            println!("{shows}");
        }
    }
    println!(
        "merged {} shards of {}: {} x {} cells, every cell once; wrote {}, its sidecar and {}",
        shards.len(),
        shards[0].n,
        spec.nx,
        spec.ny,
        o.csv.display(),
        picture.display()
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
