//! `twistcar verify`: the series against simulation, with the error slopes.

use super::super::options::VerifyOptions;
use super::{progress, progress_done};
use anyhow::ensure;

/// How far a measured log-log error slope may lie from the predicted 4 or 6.
pub const SLOPE_TOLERANCE: f64 = 0.3;

pub fn run(o: VerifyOptions) -> anyhow::Result<()> {
    let report = crate::crosscheck::verify::verify(&o.parameters, o.phi0, &o.amplitudes, |k, n| {
        progress(&format!("verify: amplitude {k} of {n}"))
    });
    progress_done();
    if o.json {
        println!("{}", serde_json::to_string_pretty(&report)?);
    } else {
        print!("{}", crate::report::verify_text(&report));
    }
    ensure!(
        report.v.slopes_ok(SLOPE_TOLERANCE) && report.v1.slopes_ok(SLOPE_TOLERANCE),
        "error slopes are off by more than {SLOPE_TOLERANCE} from 4 and 6 (v: {:.3}, {:.3}; v1: {:.3}, {:.3})",
        report.v.slope2,
        report.v.slope4,
        report.v1.slope2,
        report.v1.slope4
    );
    Ok(())
}
