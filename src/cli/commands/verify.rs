//! `twistcar verify`: the series against simulation, with the error slopes.

use super::super::options::VerifyOptions;
use super::{progress, progress_done};
use anyhow::ensure;

/// How far a measured log-log error slope may lie from the predicted one (4, 6, 8, 10).
pub const SLOPE_TOLERANCE: f64 = 0.3;

pub fn run(o: VerifyOptions) -> anyhow::Result<()> {
    let report =
        crate::crosscheck::verify::verify(&o.parameters, o.phi0, &o.amplitudes, |k, n| {
            progress(&format!("verify: amplitude {k} of {n}"))
        })?;
    progress_done();
    if o.json {
        println!("{}", crate::output::json(&report)?);
    } else {
        println!("{}", crate::output::text::parameters_line(&o.parameters));
        print!("{}", crate::output::text::verify_text(&report));
    }
    let off: Vec<String> = [("v", &report.v), ("v1", &report.v1)]
        .iter()
        .flat_map(|(name, c)| {
            // the slopes measured in their asymptotic regime (the table's two-smallest-amplitude
            // slopes are shown, not judged: a correct series can be pre-asymptotic there)
            let mut off = vec![];
            for o in &c.orders {
                for (against, slope) in [
                    ("exact", o.slope_vs_exact),
                    ("simulation", o.slope_vs_simulation),
                ] {
                    if let Some(s) =
                        slope.filter(|s| (s - o.expected_slope).abs() > SLOPE_TOLERANCE)
                    {
                        off.push(format!(
                            "{name} order {} against {against}: {s:.3}",
                            o.order
                        ));
                    }
                }
            }
            off
        })
        .collect();
    ensure!(
        off.is_empty(),
        "error slopes are off by more than {SLOPE_TOLERANCE} from the expected order + 2: {}",
        off.join("; ")
    );
    Ok(())
}
