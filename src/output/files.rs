//! Writing files whole or not at all: each goes to a temporary file beside the target and is
//! then renamed, so an interrupted or failed run never leaves a half-written CSV, JSON or image.
//! Inside [`all_or_none`] the renames wait until the command has written everything, so a
//! command's outputs (a CSV, its sidecar, its picture) appear together or not at all.
//! Takes a path and the bytes (or a closure that writes the temporary file); gives the file.

use crate::csv::Table;
use anyhow::Context;
use std::path::{Component, Path, PathBuf};
use std::sync::Mutex;

/// The (temporary, target) renames waiting for the end of [`all_or_none`]; None outside it.
/// Process-wide, so that a command's worker threads join its batch: one command per process.
static PENDING: Mutex<Option<Vec<(PathBuf, PathBuf)>>> = Mutex::new(None);

fn pending() -> std::sync::MutexGuard<'static, Option<Vec<(PathBuf, PathBuf)>>> {
    PENDING.lock().unwrap_or_else(|e| e.into_inner())
}

/// Runs `command` holding every file it writes back as a temporary beside its target, then
/// renames them all if it succeeds and removes them if it fails: no target is touched by a
/// command that fails or is interrupted before its end.
pub fn all_or_none<T>(command: impl FnOnce() -> anyhow::Result<T>) -> anyhow::Result<T> {
    *pending() = Some(vec![]);
    let result = command();
    let renames = pending().take().unwrap_or_default();
    match result {
        Ok(value) => {
            for (tmp, path) in &renames {
                std::fs::rename(tmp, path)
                    .with_context(|| format!("cannot write `{}`", path.display()))?;
            }
            Ok(value)
        }
        Err(e) => {
            for (tmp, _) in &renames {
                let _ = std::fs::remove_file(tmp);
            }
            Err(e)
        }
    }
}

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
    let result = make(&tmp).and_then(|()| {
        match pending().as_mut() {
            // the command's FilePlan refused colliding paths before it ran; a second write of
            // one target that slips past it is refused here, not allowed to replace the first
            Some(renames) => {
                let target = identity(path);
                if renames
                    .iter()
                    .any(|(_, t)| identity(t) == target)
                {
                    anyhow::bail!("this command already wrote this file: a second output would replace the first");
                }
                renames.push((tmp.clone(), path.to_path_buf()));
            }
            None => std::fs::rename(&tmp, path)?,
        }
        Ok(())
    });
    if result.is_err() {
        let _ = std::fs::remove_file(&tmp);
    }
    result.with_context(|| format!("cannot write `{}`", path.display()))
}

/// The file a path names: absolute, `.` and `..` resolved, and the longest existing prefix
/// through its symbolic links (a file not yet written has no links of its own).
pub fn identity(path: &Path) -> PathBuf {
    let absolute = std::env::current_dir()
        .map(|d| d.join(path))
        .unwrap_or_else(|_| path.to_path_buf());
    let mut lexical = PathBuf::new();
    for c in absolute.components() {
        match c {
            Component::CurDir => {}
            Component::ParentDir => {
                lexical.pop();
            }
            other => lexical.push(other),
        }
    }
    // resolve links in the part that exists; keep the rest as written
    let mut existing = lexical.as_path();
    let mut rest = vec![];
    while !existing.exists() {
        match (existing.parent(), existing.file_name()) {
            (Some(parent), Some(name)) => {
                rest.push(name.to_os_string());
                existing = parent;
            }
            _ => return lexical,
        }
    }
    let mut resolved = existing
        .canonicalize()
        .unwrap_or_else(|_| existing.to_path_buf());
    resolved.extend(rest.iter().rev());
    resolved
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
    write_csv_text(path, table, &csv, parameters)
}

/// Writes `csv`, text already laid out by `table` (a merge of shards' rows), and its sidecar,
/// as [`write_table`] does.
pub fn write_csv_text<R>(
    path: &Path,
    table: &Table<R>,
    csv: &str,
    parameters: serde_json::Value,
) -> anyhow::Result<()> {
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

#[cfg(test)]
mod all_or_none_tests {
    use super::*;

    /// A command that fails after writing leaves no file, not even a temporary; one that
    /// succeeds leaves all of them; a second write of one target fails the command instead of
    /// replacing the first.
    #[test]
    fn a_commands_files_appear_together_or_not_at_all() {
        let dir = std::env::temp_dir().join(format!("twistcar-all-or-none-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let (a, b) = (dir.join("a.csv"), dir.join("a.png"));
        let failed: anyhow::Result<()> = all_or_none(|| {
            write_atomic(&a, b"rows")?;
            assert!(!a.exists(), "renamed before the command ended");
            write_atomic(&b, b"picture")?;
            anyhow::bail!("interrupted while plotting")
        });
        assert!(failed.is_err());
        assert_eq!(
            std::fs::read_dir(&dir).unwrap().count(),
            0,
            "a file was left"
        );
        let twice = all_or_none(|| {
            write_atomic(&a, b"rows")?;
            write_atomic(&dir.join(".").join("a.csv"), b"sidecar over the rows")
        });
        let e = format!("{:#}", twice.unwrap_err());
        assert!(e.contains("already wrote"), "{e}");
        assert_eq!(
            std::fs::read_dir(&dir).unwrap().count(),
            0,
            "a file was left"
        );
        all_or_none(|| {
            write_atomic(&a, b"rows")?;
            write_atomic(&b, b"picture")
        })
        .unwrap();
        assert_eq!(std::fs::read(&a).unwrap(), b"rows");
        assert_eq!(std::fs::read(&b).unwrap(), b"picture");
        assert_eq!(std::fs::read_dir(&dir).unwrap().count(), 2);
        std::fs::remove_dir_all(dir).unwrap();
    }
}
