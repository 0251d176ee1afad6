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
