//! The timed paths: each the best wall time of its repeats.

use std::hint::black_box;
use std::time::Instant;
use twistcar::asymptotics::reversal::{self, Axis, MapSpec, Velocity};
use twistcar::crosscheck::verify::{DEFAULT_EPS, verify};
use twistcar::model::reduced;
use twistcar::params::{Nondimensional, Phi0, Physical};
use twistcar::simulation::dynamics::{AxleRow, solve_mode};
use twistcar::simulation::noskid;
use twistcar::simulation::sweep::SweepRow;

/// Runs per benchmark, each reported as the best of them. A peer runs as often as its Rust
/// counterpart, so both sides of a ratio are the best of the same number of runs.
pub const MICRO_REPEATS: usize = 3;
pub const DAE_REPEATS: usize = 5;
pub const VERIFY_REPEATS: usize = 1;
pub const MAP_REPEATS: usize = 3;
pub const EXACT_MAP_REPEATS: usize = 1;
pub const EXACT_REVERSAL_REPEATS: usize = 3;
pub const SCANNED_REVERSAL_REPEATS: usize = 1;
pub const STEADY_MAP_REPEATS: usize = 2;
pub const LARGE_EXACT_REVERSAL_REPEATS: usize = 1;
pub const FIGURES_REPEATS: usize = 1;
pub const SWEEP_REPEATS: usize = 1;
pub const PERIODIC_REPEATS: usize = 3;
pub const CONTINUATION_REPEATS: usize = 1;

/// The frequencies of the periodic benchmark: Figures 6 and 7's, and one where the rear axle
/// alone skids too.
pub const PERIODIC_OMEGAS: [f64; 3] = [2.5, 3.5, 6.0];

/// The best wall time of `repeats` calls of `f`, s.
pub fn time<T>(mut f: impl FnMut() -> T, repeats: usize) -> f64 {
    let mut best = f64::INFINITY;
    for _ in 0..repeats {
        let start = Instant::now();
        black_box(f());
        best = best.min(start.elapsed().as_secs_f64());
    }
    best
}

/// F, the generated terms and the constrained solve, per call (s).
pub fn micro(robot: &Physical) -> [f64; 3] {
    let p = robot.nondimensional();
    const F_CALLS: usize = 1_000_000;
    let f_time = time(
        || {
            let mut acc = 0.0;
            for i in 0..F_CALLS {
                let x = i as f64 * 1e-6;
                // every input through black_box: nothing (not even the parameters' part) is
                // hoisted out of the loop now that the generated functions inline
                acc += reduced::reduced_f(
                    black_box(0.1 + x),
                    black_box(3.0 + x),
                    black_box(0.4),
                    black_box(-0.2),
                    black_box(&p),
                );
            }
            acc
        },
        MICRO_REPEATS,
    ) / F_CALLS as f64;
    let (q, qd) = ([0.1, 0.2, 0.3, 3.0], [0.2, -0.1, 0.3, 0.5]);
    let terms_time = time(
        || {
            // every output kept (black_box), and the angles varied so that no trig is hoisted
            for i in 0..F_CALLS {
                let x = i as f64 * 1e-6;
                black_box(twistcar::model::dynamics::constrained_terms(
                    black_box(&[q[0], q[1], q[2] + x, q[3] + x]),
                    black_box(&qd),
                    black_box(robot),
                ));
            }
        },
        MICRO_REPEATS,
    ) / F_CALLS as f64;
    let solve_time = time(
        || {
            for i in 0..F_CALLS {
                let x = i as f64 * 1e-6;
                black_box(solve_mode(
                    black_box(&[q[0], q[1], q[2] + x, q[3] + x]),
                    black_box(&qd),
                    black_box(0.1),
                    [AxleRow::Sticking; 2],
                    black_box(robot),
                ));
            }
        },
        MICRO_REPEATS,
    ) / F_CALLS as f64;
    [f_time, terms_time, solve_time]
}

/// The robot's no-skid run over 200 periods: its best time and final (x, y, theta).
pub fn dae() -> (f64, [f64; 3]) {
    let vehicle = twistcar::scenarios::section2_robot();
    let t_end = 200.0 * vehicle.steering.period();
    let mut dae_final = [0.0; 3];
    let dae_time = time(
        || {
            let run = noskid::simulate(
                &vehicle,
                t_end,
                t_end / 200.0,
                twistcar::results::section2::NO_SKID_TOLERANCES,
            )
            .expect("the robot's no-skid run integrates");
            let last = run.samples.last().expect("samples");
            dae_final = [last.x, last.y, last.theta];
        },
        DAE_REPEATS,
    );
    (dae_time, dae_final)
}

pub fn verify_defaults(p: &Nondimensional) -> f64 {
    time(
        || verify(p, Phi0::Pi, &DEFAULT_EPS, |_, _| {}),
        VERIFY_REPEATS,
    )
}

/// The map benchmarks' times (s), in the report's order.
pub struct MapTimes {
    pub map: f64,
    pub exact_map: f64,
    pub steady_map: f64,
    pub exact_reversal_small: f64,
    pub scanned_reversal_small: f64,
    pub exact_reversal_large: f64,
}

pub fn maps(p: Nondimensional) -> MapTimes {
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
    let map_time = time(|| reversal::compute(&spec).cells.len(), MAP_REPEATS);
    let exact_map_time = time(
        || {
            twistcar::asymptotics::exact::compute_map(
                &spec,
                twistcar::asymptotics::exact::ExactMapKind::SignAt(1.0),
                |_, _| {},
            )
            .failed()
        },
        EXACT_MAP_REPEATS,
    );
    // the same plane and amplitude with rolling resistance, as `map --exact --eps 1 --rolling 0.5,0.5`
    let steady_map_time = time(
        || {
            twistcar::asymptotics::exact::compute_map(
                &spec,
                twistcar::asymptotics::exact::ExactMapKind::SteadyAt {
                    eps: 1.0,
                    resistance: twistcar::params::Resistance {
                        rho1: 0.5,
                        rho2: 0.5,
                        delta1: 0.0,
                        delta2: 0.0,
                    },
                },
                |_, _| {},
            )
            .failed()
        },
        STEADY_MAP_REPEATS,
    );
    // the plane above (the robot's kappa and alpha about pi) to eps = pi, as `map --exact --reversal`
    let reversal_spec = |cells: usize| MapSpec {
        y_range: (0.01, 0.99),
        nx: cells,
        ny: cells,
        ..spec.clone()
    };
    let reversal_kind = twistcar::asymptotics::exact::ExactMapKind::Reversal {
        eps_max: std::f64::consts::PI,
        scan: 64,
    };
    let exact_reversal_time = |cells: usize, repeats: usize| {
        time(
            || {
                twistcar::asymptotics::exact::compute_map(
                    &reversal_spec(cells),
                    reversal_kind,
                    |_, _| {},
                )
                .failed()
            },
            repeats,
        )
    };
    let exact_reversal_small = exact_reversal_time(200, EXACT_REVERSAL_REPEATS);
    // the method the expansion replaced, on the same map: the quadrature at 64 amplitudes per
    // cell, each sign change bisected to the map's tolerance
    let scanned_reversal_small = time(
        || {
            let spec = reversal_spec(200);
            let rows: Vec<usize> = (0..spec.ny).collect();
            twistcar::parallel::parallel_map(
                &rows,
                |&j| {
                    let mut p = spec.base;
                    spec.y
                        .set(&mut p, reversal::centre(spec.y_range, spec.ny, j));
                    (0..spec.nx)
                        .filter(|&i| {
                            spec.x
                                .set(&mut p, reversal::centre(spec.x_range, spec.nx, i));
                            twistcar::asymptotics::exact::sign_changes(
                                &p,
                                spec.phi0,
                                spec.velocity,
                                std::f64::consts::PI,
                                64,
                                twistcar::asymptotics::exact::MAP_ROOT_TOLERANCE,
                                1,
                            )
                            .is_err()
                        })
                        .count()
                },
                |_, _| {},
            )
        },
        SCANNED_REVERSAL_REPEATS,
    );
    let exact_reversal_large = exact_reversal_time(1000, LARGE_EXACT_REVERSAL_REPEATS);
    MapTimes {
        map: map_time,
        exact_map: exact_map_time,
        steady_map: steady_map_time,
        exact_reversal_small,
        scanned_reversal_small,
        exact_reversal_large,
    }
}

/// `twistcar figures` into a scratch folder, removed after.
pub fn figures() -> anyhow::Result<f64> {
    let figures_dir =
        std::env::temp_dir().join(format!("twistcar-bench-figures-{}", std::process::id()));
    let mut figures_outcome = Ok(0);
    let figures_time = time(
        || {
            figures_outcome = std::fs::create_dir_all(&figures_dir)
                .map_err(anyhow::Error::from)
                .and_then(|_| {
                    twistcar::figures::write_all(
                        &figures_dir,
                        twistcar::figures::render::Formats {
                            svg: true,
                            png: true,
                            pdf: false,
                        },
                        &mut |_| {},
                    )
                })
                .map(|written| written.files.len());
        },
        FIGURES_REPEATS,
    );
    std::fs::remove_dir_all(&figures_dir)?;
    anyhow::Context::context(figures_outcome, "the figures benchmark")?;
    Ok(figures_time)
}

pub fn continuation() -> f64 {
    // both variants' branches, one thread each, as `figures` follows them
    time(
        || {
            use twistcar::simulation::normal_forces::Variant;
            std::thread::scope(|s| {
                let printed = s.spawn(|| twistcar::scenarios::section5_branch(Variant::Printed));
                let vector = twistcar::scenarios::section5_branch(Variant::Vector);
                let printed = printed.join().expect("the printed branch's thread");
                black_box((
                    vector.expect("the vector branch is followed"),
                    printed.expect("the printed branch is followed"),
                ))
            })
        },
        CONTINUATION_REPEATS,
    )
}

pub fn periodic() -> f64 {
    time(
        || {
            for omega in PERIODIC_OMEGAS {
                let model = twistcar::scenarios::section5_model(
                    black_box(omega),
                    twistcar::simulation::normal_forces::Variant::Vector,
                );
                black_box(
                    twistcar::simulation::periodic::periodic(
                        &model,
                        twistcar::simulation::periodic::TOLERANCES,
                    )
                    .expect("Section 5's periodic runs succeed"),
                );
            }
        },
        PERIODIC_REPEATS,
    )
}

/// Section 5's sweep: its best time, its rows and how many have no steady state.
pub fn sweep(omegas: &[f64]) -> (f64, Vec<SweepRow>, usize) {
    let mut sweep_problems = 0;
    let mut sweep_rows = vec![];
    let sweep_time = time(
        || {
            sweep_rows = twistcar::scenarios::section5_sweep(
                omegas,
                twistcar::simulation::normal_forces::Variant::Vector,
            );
            sweep_problems = sweep_rows.iter().filter(|r| r.problem().is_some()).count();
        },
        SWEEP_REPEATS,
    );
    (sweep_time, sweep_rows, sweep_problems)
}
