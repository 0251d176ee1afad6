//! Writing files whole or not at all: each goes to a temporary file beside the target and is
//! then renamed, so an interrupted or failed run never leaves a half-written CSV, JSON or image.
//! Takes a path and the bytes (or a closure that writes the temporary file); gives the file.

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

/// Writes `csv` and its sidecar: the inputs that produced it (`parameters`) and each column's
/// unit, so the CSV header can stay plain for pandas. `columns` are (name, unit) in the CSV's
/// order; a CSV that starts with a header must start with exactly these names.
pub fn write_csv_with_sidecar(
    path: &Path,
    csv: &str,
    parameters: serde_json::Value,
    columns: &[(&str, &str)],
) -> anyhow::Result<()> {
    let names: Vec<&str> = columns.iter().map(|c| c.0).collect();
    let first = csv.lines().next().unwrap_or_default();
    if first.starts_with(names[0]) {
        anyhow::ensure!(
            first == names.join(","),
            "the sidecar's columns {names:?} are not the CSV's header `{first}`"
        );
    }
    let sidecar = serde_json::json!({
        "csv": path.file_name().map(|f| f.to_string_lossy().into_owned()),
        "parameters": parameters,
        "columns": columns
            .iter()
            .map(|(name, unit)| serde_json::json!({"name": name, "unit": unit}))
            .collect::<Vec<_>>(),
    });
    write_atomic(path, csv.as_bytes())?;
    let written = write_atomic(
        &sidecar_path(path),
        serde_json::to_string_pretty(&sidecar)?.as_bytes(),
    );
    if written.is_err() {
        // not a CSV without its sidecar
        let _ = std::fs::remove_file(path);
    }
    written
}
