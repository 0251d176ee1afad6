//! `twistcar bench`: the hot paths timed in one run, reported as times and ratios (these machines
//! are noisy: compare ratios measured together, not absolute times across runs).

use crate::crosscheck::verify::{DEFAULT_EPS, verify};
use crate::model::reduced;
use crate::params::{Phi0, Preset};
use crate::reversal::{self, Axis, MapSpec, Velocity};
use crate::simulation::dynamics::{AxleRow, solve_mode};
use crate::simulation::input::{Phase, Steering};
use crate::simulation::integrator::Tolerances;
use crate::simulation::noskid::{self, Vehicle};
use std::hint::black_box;
use std::time::Instant;

/// Reference timings quoted in the issues for comparable SciPy runs on these machines (s).
pub const SCIPY_DAE_200_PERIODS: f64 = 3.4;
pub const SCIPY_SWEEP_165: f64 = 55.0;

fn time<T>(mut f: impl FnMut() -> T, repeats: usize) -> f64 {
    let mut best = f64::INFINITY;
    for _ in 0..repeats {
        let start = Instant::now();
        black_box(f());
        best = best.min(start.elapsed().as_secs_f64());
    }
    best
}

pub fn run(json: bool) -> anyhow::Result<()> {
    let robot = Preset::Robot.physical().unwrap();
    let p = robot.nondimensional();
    const F_CALLS: usize = 1_000_000;
    let f_time = time(
        || {
            let mut acc = 0.0;
            for i in 0..F_CALLS {
                let x = i as f64 * 1e-6;
                acc += reduced::reduced_f(black_box(0.1 + x), black_box(3.0 + x), 0.4, -0.2, &p);
            }
            acc
        },
        3,
    ) / F_CALLS as f64;
    let (q, qd) = ([0.1, 0.2, 0.3, 3.0], [0.2, -0.1, 0.3, 0.5]);
    let terms_time = time(
        || {
            (0..F_CALLS)
                .map(|i| {
                    crate::model::dynamics::constrained_terms(
                        black_box(&q),
                        black_box(&[qd[0] + i as f64 * 1e-9, qd[1], qd[2], qd[3]]),
                        &robot,
                    )
                    .forward_speed
                })
                .sum::<f64>()
        },
        3,
    ) / F_CALLS as f64;
    let solve_time = time(
        || {
            (0..F_CALLS)
                .map(|i| {
                    solve_mode(
                        black_box(&q),
                        black_box(&[qd[0] + i as f64 * 1e-9, qd[1], qd[2], qd[3]]),
                        0.1,
                        [AxleRow::Sticking; 2],
                        &robot,
                    )
                    .unwrap()
                    .tau
                })
                .sum::<f64>()
        },
        3,
    ) / F_CALLS as f64;
    let vehicle = Vehicle {
        p: robot,
        steering: Steering {
            phi0: std::f64::consts::PI,
            eps: 0.6,
            omega: 1.0,
            phase: Phase::Sin,
        },
    };
    let t_end = 200.0 * vehicle.steering.period();
    let dae_time = time(
        || {
            noskid::simulate(
                &vehicle,
                t_end,
                t_end / 200.0,
                Tolerances {
                    rtol: 1e-10,
                    atol: 1e-12,
                },
            )
            .unwrap()
        },
        3,
    );
    let verify_time = time(|| verify(&p, Phi0::Pi, &DEFAULT_EPS, |_, _| {}), 1);
    let spec = MapSpec {
        base: p,
        phi0: Phi0::Pi,
        velocity: Velocity::V,
        x: Axis::parse("kappa").unwrap(),
        y: Axis::parse("alpha").unwrap(),
        x_range: (0.0, 3.0),
        y_range: (0.01, 0.99),
        nx: 1000,
        ny: 1000,
    };
    let map_time = time(|| reversal::compute(&spec).cells.len(), 3);
    let omegas = crate::simulation::periodic::frequencies(0.3, 8.5, 0.05);
    let sweep_time = time(
        || crate::figures::hybrid_figures::section5_sweep_at(&omegas).len(),
        1,
    );
    let rows = [
        ("F evaluation (one call)", f_time, None),
        ("generated M, B, W, W'q' (one state)", terms_time, None),
        (
            "constrained solve incl. terms (one state)",
            solve_time,
            None,
        ),
        (
            "no-skid DAE, 200 periods, rtol 1e-10",
            dae_time,
            Some(SCIPY_DAE_200_PERIODS),
        ),
        (
            "verify at the defaults (5 amplitudes, v and v1)",
            verify_time,
            None,
        ),
        ("reversal map 1000 x 1000 (compute)", map_time, None),
        (
            "hybrid sweep, 165 frequencies to steady state (all cores)",
            sweep_time,
            Some(SCIPY_SWEEP_165),
        ),
    ];
    if json {
        let v: Vec<_> = rows
            .iter()
            .map(|(name, t, reference)| serde_json::json!({"name": name, "seconds": t, "scipy_seconds": reference, "speedup_vs_scipy": reference.map(|r| r / t)}))
            .collect();
        println!("{}", serde_json::to_string_pretty(&v)?);
    } else {
        println!(
            "{:<52} {:>14} {:>12}",
            "benchmark (best of repeats)", "time", "vs SciPy"
        );
        for (name, t, reference) in rows {
            let shown = if t < 1e-3 {
                format!("{:.1} ns", t * 1e9)
            } else {
                format!("{:.3} ms", t * 1e3)
            };
            let ratio = reference
                .map(|r| format!("{:.0}x", r / t))
                .unwrap_or_default();
            println!("{name:<52} {shown:>14} {ratio:>12}");
        }
    }
    Ok(())
}
