//! `twistcar figures`: every figure and report into one folder.

use super::terminal::{progress, progress_done};
use anyhow::Context;
use std::path::Path;

pub fn run(out: &Path, formats: crate::figures::render::Formats) -> anyhow::Result<()> {
    // the rule of every command: the folder an output goes into must exist; this output is a
    // folder itself, made if missing
    let parent = out
        .parent()
        .filter(|d| !d.as_os_str().is_empty())
        .unwrap_or(Path::new("."));
    if !parent.is_dir() {
        anyhow::bail!(
            "`--out` {}: folder `{}` does not exist",
            out.display(),
            parent.display()
        );
    }
    if !out.is_dir() {
        std::fs::create_dir(out)
            .with_context(|| format!("`--out`: cannot create folder `{}`", out.display()))?;
    }
    let written = crate::figures::write_all(out, formats, &mut |m| {
        progress(&format!("figures: {m} done"))
    })?;
    progress_done();
    for path in written.files {
        println!("wrote {}", path.display());
    }
    Ok(())
}
