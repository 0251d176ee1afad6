//! `twistcar errata`: each printed formula the derivation covers, checked.

pub fn run(json: bool) -> anyhow::Result<()> {
    let report = crate::results::errata()?;
    if json {
        println!("{}", crate::output::json(&report)?);
    } else {
        println!("{}", crate::output::text::errata_text(&report));
    }
    Ok(())
}
