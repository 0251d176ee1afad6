//! The one output layer: every result leaves the toolkit through here. [`tables`] holds the
//! column specification of each CSV (header, rows and sidecar units from one list), [`files`]
//! writes files whole or not at all (a CSV always with its sidecar), [`plan`] lists the files a
//! command will touch and refuses colliding paths before it runs, [`inputs`] describes what
//! produced each output, [`shards`] reads a shard's files back for `merge`, [`text`] renders the text reports, [`latex`] the LaTeX one; JSON is each result's `Serialize`.

pub mod files;
pub mod inputs;
pub mod latex;
pub mod plan;
pub mod shards;
pub mod summary;
pub mod tables;
pub mod text;

/// A result as pretty JSON, the one JSON form of every output: a struct's fields in their
/// declared order.
pub fn json(result: &impl serde::Serialize) -> serde_json::Result<String> {
    serde_json::to_string_pretty(result)
}
