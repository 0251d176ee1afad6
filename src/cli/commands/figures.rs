//! `twistcar figures`: every figure and report into one folder.

use super::{progress, progress_done};
use anyhow::Context;
use std::path::Path;

pub fn run(out: &Path, formats: crate::figures::render::Formats) -> anyhow::Result<()> {
    std::fs::create_dir_all(out)
        .with_context(|| format!("`--out`: cannot create folder `{}`", out.display()))?;
    let written = crate::figures::write_all(out, formats, &mut |m| {
        progress(&format!("figures: {m} done"))
    })?;
    progress_done();
    for path in written.files {
        println!("wrote {}", path.display());
    }
    Ok(())
}
