//! A merge plan: which shard's row covers each point of a grid (`twistcar merge`), with the
//! points no shard covers, those more than one covers, and the shards that would cover the
//! missing ones.
//!
//! A run split in N shards gives shard K (1-based) the contiguous block [`block`] of the grid's
//! units (a sweep's point, a map's row); a point is known by the numbers its CSV row starts with,
//! compared bit for bit (the CSVs write numbers in the shortest form that reads back exactly).
//!
//! ```
//! use twistcar::results::merge::{Grid, ShardRows, block, plan};
//!
//! // four points, in two shards of two
//! let keys: Vec<Vec<u64>> = (0..4).map(|i| vec![(i as f64).to_bits()]).collect();
//! let grid = Grid { keys: keys.clone(), per_unit: 1 };
//! assert_eq!((block(1, 2, 4), block(2, 2, 4)), (0..2, 2..4));
//! let shard = |k: usize| ShardRows { k, rows: keys[block(k, 2, 4)].iter().cloned().map(Some).collect() };
//! // shard 2 alone: points 0 and 1 are missing, and shard 1 covers them
//! let only_second = plan(&grid, 2, &[shard(2)]).unwrap();
//! assert_eq!((only_second.missing.as_slice(), only_second.to_run.as_slice()), (&[0, 1][..], &[1][..]));
//! // both: every point once, shard 2's first row is point 2
//! let both = plan(&grid, 2, &[shard(1), shard(2)]).unwrap();
//! assert!(both.missing.is_empty() && both.doubled.is_empty());
//! assert_eq!(both.complete().unwrap()[2], (1, 0));
//! ```

use serde::Serialize;

/// The indices of shard `k`'s block (1-based, of `n`) of `len` units.
pub fn block(k: usize, n: usize, len: usize) -> std::ops::Range<usize> {
    (k - 1) * len / n..k * len / n
}

/// The grid being merged: each point's key, in grid order, and how many points make a unit a
/// shard takes whole.
#[derive(Clone, Debug)]
pub struct Grid {
    pub keys: Vec<Vec<u64>>,
    pub per_unit: usize,
}

/// One shard's rows as keys (None: a row whose leading fields are not numbers).
#[derive(Clone, Debug)]
pub struct ShardRows {
    /// K of the shard's K/N.
    pub k: usize,
    pub rows: Vec<Option<Vec<u64>>>,
}

/// A shard that is not a block of the grid (its index in the list given to [`plan`]).
#[derive(Clone, Debug, PartialEq, Serialize)]
pub enum ShardError {
    /// It has `rows` rows where its block has `block`.
    RowCount {
        shard: usize,
        rows: usize,
        block: usize,
    },
    /// Its row `row` (0-based) is no point of the grid.
    NotOnGrid { shard: usize, row: usize },
}

/// Each grid point's rows, as (shard, row) pairs, and what is wrong with the cover.
#[derive(Clone, Debug, Serialize)]
pub struct MergePlan {
    pub cover: Vec<Vec<(usize, usize)>>,
    /// Points no shard covers, and points more than one covers.
    pub missing: Vec<usize>,
    pub doubled: Vec<usize>,
    /// The shards K whose blocks hold a missing point, in order.
    pub to_run: Vec<usize>,
}

impl MergePlan {
    /// Each point's one (shard, row) if every point is covered exactly once.
    pub fn complete(&self) -> Option<Vec<(usize, usize)>> {
        (self.missing.is_empty() && self.doubled.is_empty())
            .then(|| self.cover.iter().map(|c| c[0]).collect())
    }
}

/// The plan of merging `shards` of a run in `n` shards over `grid`.
pub fn plan(grid: &Grid, n: usize, shards: &[ShardRows]) -> Result<MergePlan, ShardError> {
    let units = grid.keys.len() / grid.per_unit;
    let index: std::collections::HashMap<&[u64], usize> = grid
        .keys
        .iter()
        .enumerate()
        .map(|(i, k)| (k.as_slice(), i))
        .collect();
    let mut cover: Vec<Vec<(usize, usize)>> = vec![vec![]; grid.keys.len()];
    for (i, s) in shards.iter().enumerate() {
        let expected = block(s.k, n, units).len() * grid.per_unit;
        if s.rows.len() != expected {
            return Err(ShardError::RowCount {
                shard: i,
                rows: s.rows.len(),
                block: expected,
            });
        }
        for (j, key) in s.rows.iter().enumerate() {
            let Some(&at) = key.as_deref().and_then(|k| index.get(k)) else {
                return Err(ShardError::NotOnGrid { shard: i, row: j });
            };
            cover[at].push((i, j));
        }
    }
    let missing: Vec<usize> = (0..cover.len()).filter(|&i| cover[i].is_empty()).collect();
    let doubled: Vec<usize> = (0..cover.len()).filter(|&i| cover[i].len() > 1).collect();
    let shard_of = |i: usize| {
        (1..=n)
            .find(|&k| block(k, n, units).contains(&(i / grid.per_unit)))
            .expect("in the grid")
    };
    let mut to_run: Vec<usize> = missing.iter().map(|&i| shard_of(i)).collect();
    to_run.dedup();
    Ok(MergePlan {
        cover,
        missing,
        doubled,
        to_run,
    })
}
