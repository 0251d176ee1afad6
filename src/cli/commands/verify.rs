//! `twistcar verify`: the series against simulation, with the error slopes.

use super::super::options::VerifyOptions;
use super::terminal::{progress, progress_done};
use crate::results::verification::{SLOPE_TOLERANCE, verify};
use anyhow::ensure;

pub fn run(o: VerifyOptions) -> anyhow::Result<()> {
    let report = verify(&o.request, |k, n| {
        progress(&format!("verify: amplitude {k} of {n}"))
    })?;
    progress_done();
    if o.json {
        println!("{}", crate::output::json(&report)?);
    } else {
        println!(
            "{}",
            crate::output::text::parameters_line(&o.request.parameters)
        );
        print!("{}", crate::output::text::verify_text(&report));
    }
    let off = report.slopes_off();
    if !o.json {
        println!(
            "{}",
            crate::output::text::verify_verdict(&off, report.slope_counts(), SLOPE_TOLERANCE)
        );
    }
    ensure!(
        off.is_empty(),
        "error slopes are off by more than {SLOPE_TOLERANCE} from the expected order + 2: {}",
        off.join("; ")
    );
    Ok(())
}
