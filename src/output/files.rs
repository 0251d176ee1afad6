//! Writing files whole or not at all: each goes to a temporary file beside the target and is
//! then renamed, so an interrupted or failed run never leaves a half-written CSV, JSON or image.
//! Takes a path and the bytes (or a closure that writes the temporary file); gives the file.

use crate::csv::Table;
use anyhow::Context;
use std::path::Path;

pub fn write_atomic(path: &Path, contents: &[u8]) -> anyhow::Result<()> {
    with_temporary(path, |tmp| Ok(std::fs::write(tmp, contents)?))
}

/// Lets `make` write a temporary file beside `path` (same extension), then renames it to
/// `path`; on failure the temporary file is removed and `path` is untouched.
pub fn with_temporary(
    path: &Path,
    make: impl FnOnce(&Path) -> anyhow::Result<()>,
) -> anyhow::Result<()> {
    let dir = path
        .parent()
        .filter(|d| !d.as_os_str().is_empty())
        .unwrap_or(Path::new("."));
    let name = path
        .file_name()
        .with_context(|| format!("`{}` is not a file path", path.display()))?;
    let ext = path
        .extension()
        .map(|e| format!(".{}", e.to_string_lossy()))
        .unwrap_or_default();
    let tmp = dir.join(format!(
        ".{}.{}.tmp{ext}",
        name.to_string_lossy(),
        std::process::id()
    ));
    let result = make(&tmp).and_then(|()| Ok(std::fs::rename(&tmp, path)?));
    if result.is_err() {
        let _ = std::fs::remove_file(&tmp);
    }
    result.with_context(|| format!("cannot write `{}`", path.display()))
}

/// The sidecar of a CSV: `<stem>.json` beside it.
pub fn sidecar_path(csv: &Path) -> std::path::PathBuf {
    csv.with_extension("json")
}

/// Whether a CSV starts with its header (shards after the first leave it out so that the
/// shards' files concatenate).
#[derive(Clone, Copy, PartialEq, Eq)]
pub enum Header {
    Written,
    Omitted,
}

/// Writes the rows as CSV by `table` and its sidecar `<stem>.json`: the inputs that produced it
/// (`parameters`) and each column's unit, so the CSV header can stay plain for pandas. Both
/// files or neither.
pub fn write_table<'r, R: 'r>(
    path: &Path,
    table: &Table<R>,
    rows: impl IntoIterator<Item = &'r R>,
    header: Header,
    parameters: serde_json::Value,
) -> anyhow::Result<()> {
    let csv = match header {
        Header::Written => table.csv(rows),
        Header::Omitted => table.body(rows),
    };
    let sidecar = Sidecar {
        csv: path.file_name().map(|f| f.to_string_lossy().into_owned()),
        parameters,
        columns: table
            .columns()
            .iter()
            .map(|c| ColumnUnit {
                name: &c.name,
                unit: &c.unit,
            })
            .collect(),
    };
    write_atomic(path, csv.as_bytes())?;
    let written = write_atomic(&sidecar_path(path), super::json(&sidecar)?.as_bytes());
    if written.is_err() {
        // not a CSV without its sidecar
        let _ = std::fs::remove_file(path);
    }
    written
}

#[derive(serde::Serialize)]
struct Sidecar<'a> {
    columns: Vec<ColumnUnit<'a>>,
    csv: Option<String>,
    parameters: serde_json::Value,
}

#[derive(serde::Serialize)]
struct ColumnUnit<'a> {
    name: &'a str,
    unit: &'a str,
}
