//! `simulate`'s report, rendered from [`crate::results::run::RunReport`].

use crate::results::run::{MeanMotion, Prediction, RunReport, RunRequest};
use std::fmt::Write;

pub fn run_text(report: &RunReport, request: &RunRequest) -> String {
    let mut out = super::run_header(
        &request.vehicle,
        request.friction.as_ref(),
        Some(request.tolerances),
    );
    let last = report.last();
    let w = &mut out;
    let _ = writeln!(
        w,
        "direction of travel: moves {} ({})",
        report.direction.words(),
        match report.mean {
            MeanMotion::Accelerating { .. } => "the sign of v1's mean acceleration",
            MeanMotion::Resisted { .. } => "the sign of v1's mean over the last whole period",
            MeanMotion::TooShort =>
                "the sign of the rear axle's travel along e1, the integral of v1",
        }
    );
    let _ = writeln!(
        w,
        "simulated {} samples to t = {} s",
        report.run.samples.len(),
        last.t
    );
    let _ = writeln!(
        w,
        "final: c1 (link 1's centre of mass) at ({:.6}, {:.6}) m, theta = {:.6} rad, v1 = {:.6} m/s, residual = {:.2e} m/s",
        last.x, last.y, last.theta, last.v1, last.residual
    );
    match report.required_friction {
        None => {}
        Some(None) => {
            let _ = writeln!(
                w,
                "friction needed: undefined, an axle's static normal force is not positive at some sample (the vehicle would tip)"
            );
        }
        Some(Some(f)) => {
            let _ = writeln!(
                w,
                "friction needed: mu = {:.4} (largest |lambda_i|/N_i, axle {} at t = {:.4} s; static normal forces, g = {} m/s^2)",
                f.mu, f.axle, f.t, f.gravity
            );
            let _ = if request.vehicle.rolling.is_none() {
                writeln!(
                    w,
                    "  the ideal no-skid vehicle speeds up without bound, and its constraint forces with it: the friction it needs grows with the run's length (this is the largest up to t = {} s)",
                    super::human(request.t_end)
                )
            } else {
                writeln!(
                    w,
                    "  with rolling resistance the motion settles to its steady one, whose friction need is bounded: a longer run needs no more once it has settled"
                )
            };
            if f.mu > 1.0 {
                let _ = writeln!(
                    w,
                    "  exceeds 1: no real wheel holds this motion without skidding; the friction model (`--model hybrid`) says what happens instead"
                );
            }
        }
    }
    match &report.mean {
        MeanMotion::Resisted {
            last_period_mean_v1,
            exact,
        } => {
            if let Some(mean) = last_period_mean_v1 {
                let _ = writeln!(w, "mean v1 over the last whole period: {mean:.9} m/s");
            }
            match exact {
                None => {
                    let _ = writeln!(
                        w,
                        "  (no exact steady motion: the quadrature is for the no-skid model)"
                    );
                }
                Some(Ok(r)) => {
                    let _ = writeln!(
                        w,
                        "  exact steady motion (twistcar steady): <v1> = {:.9} m/s; a deviation shrinks by {:.6e} per period, by 1e-6 in {:.3} s",
                        r.mean_v1_si, r.motion.multiplier, r.settle_time_s
                    );
                }
                Some(Err(e)) => {
                    let _ = writeln!(w, "  the exact steady motion failed: {e}");
                }
            }
        }
        MeanMotion::Accelerating {
            mean_acceleration,
            prediction,
        } => {
            let _ = writeln!(
                w,
                "mean acceleration of v1: {mean_acceleration:.6e} m/s^2 ({})",
                crate::results::MEAN_ACCELERATION
            );
            prediction_text(w, prediction);
        }
        MeanMotion::TooShort => {}
    }
    out
}

fn prediction_text(w: &mut String, prediction: &Prediction) {
    let _ = match prediction {
        Prediction::NotForHybrid => writeln!(
            w,
            "  (no prediction: the exact formula and the series are for the no-skid model)"
        ),
        Prediction::OffExpansionPoint { phi0 } => writeln!(
            w,
            "  (no prediction: the series and the exact formula are about phi0 = 0 or pi, this run's is {phi0})"
        ),
        Prediction::Computed {
            exact,
            series,
            beyond_radius,
        } => {
            let _ = match exact {
                Ok(e) => writeln!(
                    w,
                    "  predicted: exact {e:.6e} m/s^2 (asymptotics::exact), series to eps^6 {series:.6e} m/s^2"
                ),
                Err(e) => writeln!(
                    w,
                    "  predicted: series to eps^6 {series:.6e} m/s^2; the exact formula failed: {e}"
                ),
            };
            if *beyond_radius {
                writeln!(
                    w,
                    "  (eps lies beyond the series' radius of convergence: the series value is meaningless)"
                )
            } else {
                Ok(())
            }
        }
    };
}
