//! The hot paths of twistcar timed in one run (`cargo bench --bench twistcar`), a developer's
//! tool kept out of the product binary. A speed-up is printed only against a peer measured in
//! the same run: with `--peer-python PATH` the SciPy peers in `benches/peers/` run beside the
//! Rust code (and must arrive at the same final state); without it only absolute times are
//! printed. These machines are noisy: compare ratios measured together, not absolute times
//! across runs. `-- --json` prints the report `benches/last_run.json` holds.

mod peers;
mod timings;

use clap::Parser;
use peers::{dae_peer_seconds, peer_folder, run_peer, sweep_peer_seconds};
use timings::*;
use twistcar::params::Preset;

/// Time the hot paths in one run; with --peer-python, also the SciPy peers, as ratios.
#[derive(Parser)]
#[command(name = "twistcar-bench", bin_name = "cargo bench --bench twistcar --")]
struct Args {
    /// Print the report as JSON (what benches/last_run.json holds).
    #[arg(long)]
    json: bool,
    /// Python with SciPy: run the peer scripts beside the Rust code and print speed-ups.
    #[arg(long, value_name = "PATH")]
    peer_python: Option<std::path::PathBuf>,
    /// Folder of the peer scripts (default: benches/peers of the repository the current
    /// folder is in).
    #[arg(long, value_name = "DIR", requires = "peer_python")]
    peers: Option<std::path::PathBuf>,
    /// Passed by `cargo bench`; ignored.
    #[arg(long, hide = true)]
    bench: bool,
}

/// The machine a bench ran on.
#[derive(serde::Serialize)]
struct Machine {
    cores: usize,
    cpu: String,
}

/// One timed path, with the peer's time measured in the same run if there is one.
#[derive(serde::Serialize)]
struct Benchmark<'a> {
    name: &'a str,
    repeats: usize,
    scipy_seconds_same_run: Option<f64>,
    seconds: f64,
    speedup_vs_scipy: Option<f64>,
}

/// `bench --json`.
#[derive(serde::Serialize)]
struct BenchReport<'a> {
    benchmarks: Vec<Benchmark<'a>>,
    machine: Machine,
    peers_measured: bool,
    sweep_rows_where_the_peer_differs: Option<usize>,
    sweep_rows_without_steady_state: usize,
}

/// The processor model (from /proc/cpuinfo where there is one) and the cores available.
fn machine() -> Machine {
    let cpu = std::fs::read_to_string("/proc/cpuinfo")
        .ok()
        .and_then(|s| {
            s.lines()
                .find(|l| l.starts_with("model name"))
                .and_then(|l| l.split_once(':'))
                .map(|(_, v)| v.trim().to_string())
        })
        .unwrap_or_else(|| "unknown".into());
    let cores = std::thread::available_parallelism().map_or(1, |n| n.get());
    Machine { cpu, cores }
}

/// The peers to run: the interpreter and the folder of scripts.
struct Peers {
    python: std::path::PathBuf,
    dir: std::path::PathBuf,
}

fn main() -> anyhow::Result<()> {
    let args = Args::parse();
    let peers = match args.peer_python {
        Some(python) => Some(Peers {
            python,
            dir: peer_folder(args.peers.as_deref())?,
        }),
        None => None,
    };
    run(args.json, peers)
}

fn run(json: bool, peers: Option<Peers>) -> anyhow::Result<()> {
    let robot = Preset::Robot.physical().expect("the robot is dimensional");
    let p = robot.nondimensional();
    let [f_time, terms_time, solve_time] = micro(&robot);
    let (dae_time, dae_final) = dae();
    let dae_peer = match &peers {
        Some(peer) => {
            let r = run_peer(&peer.python, &peer.dir.join("noskid_dae.py"), DAE_REPEATS)?;
            dae_peer_seconds(&r, dae_final)?
        }
        None => None,
    };
    let verify_time = verify_defaults(&p);
    let m = maps(p);
    let figures_time = figures()?;
    let continuation_time = continuation();
    let periodic_time = periodic();
    let omegas = twistcar::scenarios::section5_frequencies();
    let (sweep_time, sweep_rows, sweep_problems) = sweep(&omegas);
    let (sweep_peer, sweep_mismatches) = match &peers {
        Some(peer) => {
            let r = run_peer(
                &peer.python,
                &peer.dir.join("hybrid_sweep.py"),
                SWEEP_REPEATS,
            )?;
            let (seconds, differ) = sweep_peer_seconds(&r, &sweep_rows)?;
            (seconds, Some(differ))
        }
        None => (None, None),
    };
    let (map_time, exact_map_time, steady_map_time) = (m.map, m.exact_map, m.steady_map);
    let (exact_reversal_small, scanned_reversal_small, exact_reversal_large) = (
        m.exact_reversal_small,
        m.scanned_reversal_small,
        m.exact_reversal_large,
    );
    let rows = [
        ("F evaluation (one call)", f_time, MICRO_REPEATS, None),
        (
            "generated M, B, W, W'q' (one state)",
            terms_time,
            MICRO_REPEATS,
            None,
        ),
        (
            "constrained solve incl. terms (one state)",
            solve_time,
            MICRO_REPEATS,
            None,
        ),
        (
            "no-skid DAE, 200 periods, rtol 1e-10",
            dae_time,
            DAE_REPEATS,
            dae_peer,
        ),
        (
            "verify at the defaults (5 amplitudes, v and v1)",
            verify_time,
            VERIFY_REPEATS,
            None,
        ),
        (
            "reversal map 1000 x 1000 (compute)",
            map_time,
            MAP_REPEATS,
            None,
        ),
        (
            "exact map 1000 x 1000 at eps = 1 (compute, all cores)",
            exact_map_time,
            EXACT_MAP_REPEATS,
            None,
        ),
        (
            "exact steady-speed map 1000 x 1000 at eps = 1, rho = 0.5, 0.5 (compute, all cores)",
            steady_map_time,
            STEADY_MAP_REPEATS,
            None,
        ),
        (
            "exact reversal map 200 x 200 to eps = pi (compute, all cores)",
            exact_reversal_small,
            EXACT_REVERSAL_REPEATS,
            None,
        ),
        (
            "the same map by the quadrature's 64-amplitude scan it replaced",
            scanned_reversal_small,
            SCANNED_REVERSAL_REPEATS,
            None,
        ),
        (
            "exact reversal map 1000 x 1000 to eps = pi (compute, all cores)",
            exact_reversal_large,
            LARGE_EXACT_REVERSAL_REPEATS,
            None,
        ),
        (
            "twistcar figures (svg and png, all cores)",
            figures_time,
            FIGURES_REPEATS,
            None,
        ),
        (
            "periodic from rest at omega = 2.5, 3.5, 6 rad/s (one core)",
            periodic_time,
            PERIODIC_REPEATS,
            None,
        ),
        (
            "continue over omega in [0.3, 8.5], both variants (a thread each)",
            continuation_time,
            CONTINUATION_REPEATS,
            None,
        ),
        (
            "hybrid sweep, 165 frequencies to steady state (all cores)",
            sweep_time,
            SWEEP_REPEATS,
            sweep_peer,
        ),
    ];
    if json {
        let report = BenchReport {
            benchmarks: rows
                .iter()
                .map(|&(name, seconds, repeats, reference)| Benchmark {
                    name,
                    seconds,
                    repeats,
                    scipy_seconds_same_run: reference,
                    speedup_vs_scipy: reference.map(|r| r / seconds),
                })
                .collect(),
            machine: machine(),
            peers_measured: peers.is_some(),
            sweep_rows_where_the_peer_differs: sweep_mismatches,
            sweep_rows_without_steady_state: sweep_problems,
        };
        println!("{}", twistcar::output::json(&report)?);
    } else {
        let m = machine();
        println!("machine: {}, {} cores", m.cpu, m.cores);
        println!(
            "{:<52} {:>14} {:>12}",
            "benchmark (best of repeats)", "time", "vs SciPy"
        );
        for (name, t, _, reference) in rows {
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
        println!(
            "hybrid sweep: {sweep_problems} of {} frequencies without a steady state",
            omegas.len()
        );
        if peers.is_none() {
            println!(
                "no peer was measured, so no speed-up is shown (`--peer-python PATH` runs the SciPy peers of benches/peers/ in this run)"
            );
        } else if let Some(n) = sweep_mismatches {
            println!(
                "hybrid sweep: the SciPy peer (2 processes) reaches another S at {n} of {} frequencies",
                omegas.len()
            );
        }
    }
    Ok(())
}
