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

mod join;
mod map;
mod sweep;

use super::super::options::MergeOptions;
use crate::output::shards::{ShardFile, read_shard};
use anyhow::bail;

pub fn run(o: MergeOptions) -> anyhow::Result<()> {
    let shards: Vec<ShardFile> = o
        .shards
        .iter()
        .map(|p| read_shard(p))
        .collect::<Result<_, _>>()?;
    let first = &shards[0];
    for s in &shards[1..] {
        if s.command() != first.command() {
            bail!(
                "`{}` ran `{}`, `{}` ran `{}`: not shards of one run",
                first.path.display(),
                first.command().join(" "),
                s.path.display(),
                s.command().join(" ")
            );
        }
        if s.common_inputs() != first.common_inputs() || s.n != first.n {
            bail!(
                "`{}` and `{}` record different inputs (or shard counts {} and {}): not shards of one run",
                first.path.display(),
                s.path.display(),
                first.n,
                s.n
            );
        }
    }
    let command = first.command();
    match command.first().map(String::as_str) {
        Some("sweep") => sweep::merge_sweep(&o, &shards, &command),
        Some("map") => map::merge_map(&o, &shards, &command),
        _ => bail!(
            "the shards ran `{}`: only `sweep` and `map` shards merge",
            command.join(" ")
        ),
    }
}
