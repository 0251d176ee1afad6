//! A shard's files read back for `twistcar merge`: its CSV's header and rows (fields split as
//! [`crate::csv::fields`] writes them, quotes respected) and its sidecar's inputs, the part of
//! them all shards of one run share, and the merged CSV laid out by the table that wrote it.

use super::files::sidecar_path;
use crate::csv::{Table, fields};
use crate::results::merge::ShardRows;
use anyhow::{Context, bail};
use std::path::{Path, PathBuf};

/// One shard as read: its CSV's rows and its sidecar's `parameters`.
pub struct ShardFile {
    pub path: PathBuf,
    pub header: Option<String>,
    pub rows: Vec<String>,
    pub parameters: serde_json::Value,
    /// K and N of `--shard K/N`.
    pub k: usize,
    pub n: usize,
}

pub fn read_shard(path: &Path) -> anyhow::Result<ShardFile> {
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
        .is_some_and(|l| fields(l)[0].parse::<f64>().is_err())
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

impl ShardFile {
    /// The command line the shard recorded (without its output and shard flags).
    pub fn command(&self) -> Vec<String> {
        self.parameters["command"]
            .as_array()
            .map(|a| {
                a.iter()
                    .map(|x| x.as_str().unwrap_or_default().to_string())
                    .collect()
            })
            .unwrap_or_default()
    }

    /// The inputs that must agree across the shards of one run: all but the shard's own part.
    pub fn common_inputs(&self) -> serde_json::Value {
        let mut p = self.parameters.clone();
        p["steering"]["omega"]
            .as_object_mut()
            .map(|o| o.remove("this_shard"));
        for key in ["shard", "shard_source"] {
            p.as_object_mut().map(|o| o.remove(key));
        }
        p
    }

    /// Its rows as a merge plan sees them: the first `key_fields` numbers of each, bit for bit.
    pub fn keys(&self, key_fields: usize) -> ShardRows {
        let rows = self
            .rows
            .iter()
            .map(|line| {
                fields(line)
                    .iter()
                    .take(key_fields)
                    .map(|x| x.parse::<f64>().ok().map(f64::to_bits))
                    .collect()
            })
            .collect();
        ShardRows { k: self.k, rows }
    }
}

/// The table's header, checked against the one the shards carry (shard 1 writes it).
pub fn checked_header<R>(shards: &[ShardFile], table: &Table<R>) -> anyhow::Result<String> {
    let header = table.header();
    let Some(found) = shards.iter().find_map(|s| s.header.as_ref()) else {
        bail!("no shard has the CSV header (shard 1 writes it)");
    };
    if *found != header {
        bail!("the shards' header is not this version's: merge with the twistcar that ran them");
    }
    Ok(header)
}

/// The merged rows (shard, row) read back by `cell`, the reader of the table that wrote them.
pub fn read_back<T, R>(
    shards: &[ShardFile],
    rows: &[(usize, usize)],
    table: &Table<R>,
    cell: impl Fn(&[String], &str) -> Result<T, String>,
) -> anyhow::Result<Vec<T>> {
    let header = fields(&checked_header(shards, table)?);
    rows.iter()
        .map(|&(i, j)| {
            cell(&header, &shards[i].rows[j])
                .map_err(|e| anyhow::anyhow!("`{}` row {}: {e}", shards[i].path.display(), j + 1))
        })
        .collect()
}

/// The merged CSV of a table whose rows are not read back whole (a sweep's): the header, then
/// the rows in grid order, each checked to have the table's columns.
pub fn merged_csv<R>(
    shards: &[ShardFile],
    rows: &[(usize, usize)],
    table: &Table<R>,
) -> anyhow::Result<String> {
    let header = checked_header(shards, table)?;
    let columns = table.columns().len();
    let mut csv = format!("{header}\n");
    for &(i, j) in rows {
        let row = &shards[i].rows[j];
        if fields(row).len() != columns {
            bail!(
                "`{}` row {} has {} fields; the table has {columns} columns",
                shards[i].path.display(),
                j + 1,
                fields(row).len()
            );
        }
        csv += row;
        csv.push('\n');
    }
    Ok(csv)
}
