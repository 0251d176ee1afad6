//! `twistcar errata`: each printed formula the derivation covers, checked.

use super::terminal::{progress, progress_done};

pub fn run(json: bool) -> anyhow::Result<()> {
    let report = crate::results::errata_with_progress(|stage, k, n| {
        progress(&format!("errata: {stage} ({k} of {n})"))
    })?;
    progress_done();
    if json {
        println!("{}", crate::output::json(&report)?);
    } else {
        println!("{}", crate::output::text::errata_text(&report));
    }
    Ok(())
}
