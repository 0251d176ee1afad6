//! A map's shards merged: the CSV, its sidecar and the picture drawn from the cells read back.

use super::super::super::options::MergeOptions;
use super::join::{Points, join, reparse};
use crate::output::files::{Header, write_table};
use crate::output::shards::{ShardFile, read_back};
use crate::results::merge::Grid;
use anyhow::bail;

pub(super) fn merge_map(
    o: &MergeOptions,
    shards: &[ShardFile],
    command: &[String],
) -> anyhow::Result<()> {
    use crate::results::cell_centre as centre;
    use crate::results::map::{ExactMap, ReversalMap};
    if o.summary.is_some() {
        bail!("`--summary` is a sweep's; a map's merge writes its CSV, sidecar and picture");
    }
    let picture = o
        .picture
        .clone()
        .unwrap_or_else(|| o.csv.with_extension("png"));
    let super::super::super::args::Command::Map(args) =
        reparse(command, &[("--csv", &o.csv), ("--out", &picture)])?
    else {
        unreachable!("a map's command");
    };
    let mut options: super::super::super::options::MapOptions = (&args).try_into()?;
    options.shard_source = super::super::super::options::ShardSource::Whole;
    options.command = command.to_vec();
    let spec = options.spec.clone();
    let centres = |j: usize, i: usize| {
        (
            centre(spec.x_range, spec.nx, i),
            centre(spec.y_range, spec.ny, j),
        )
    };
    let grid = Points {
        grid: Grid {
            keys: (0..spec.ny)
                .flat_map(|j| (0..spec.nx).map(move |i| (j, i)))
                .map(|(j, i)| {
                    let (x, y) = centres(j, i);
                    vec![x.to_bits(), y.to_bits()]
                })
                .collect(),
            per_unit: spec.nx,
        },
        key_fields: 2,
        describe: Box::new(|k| {
            let (x, y) = centres(k / spec.nx, k % spec.nx);
            format!("({} = {x:?}, {} = {y:?})", spec.x.name(), spec.y.name())
        }),
    };
    let Some(rows) = join(o, shards, &grid)? else {
        return Ok(());
    };
    let inputs = super::super::map::map_inputs(&options, options.exact);
    match options.exact {
        None => {
            // the cells read back through the table are written by it again
            let table = crate::output::tables::reversal_map(&spec);
            let cells = read_back(shards, &rows, &table, |h, l| {
                crate::output::tables::reversal_cell(&spec, h, l)
            })?;
            let m = ReversalMap {
                spec: spec.clone(),
                cells,
            };
            write_table(&o.csv, &table, &m.cells, Header::Written, inputs)?;
            super::super::map::draw_plain(&options, &m)?;
        }
        Some(kind) => {
            let table = crate::output::tables::exact_map(&spec, kind);
            let cells = read_back(shards, &rows, &table, |h, l| {
                crate::output::tables::exact_cell(&spec, kind, h, l)
            })?;
            let m = ExactMap {
                spec: spec.clone(),
                kind,
                cells,
            };
            write_table(&o.csv, &table, &m.cells, Header::Written, inputs)?;
            let shows = super::super::map::draw_exact(&options, kind, &m)?;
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
