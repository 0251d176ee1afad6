use super::args::{
    Cli, Command, FrictionArgs, InputArgs, MapArgs, NormalForcesArg, PeriodicArgs, PhaseArg,
    SimulateArgs, SweepArgs, VelocityArg,
};
use crate::asymptotics::coefficients::{Coefficients, DETERMINANT_NAMES, determinants};
use crate::asymptotics::reversal::{self, Axis, MapSpec, Velocity};
use crate::crosscheck::{errata, verify};
use crate::io::write_atomic;
use crate::params::{ParameterSpec, Phi0};
use crate::report;
use crate::simulation::hybrid::{self, Friction, HybridModel, MODE_NAMES, mode_index};
use crate::simulation::input::{Phase, Steering};
use crate::simulation::integrator::Tolerances;
use crate::simulation::normal_forces::Variant;
use crate::simulation::noskid::{self, CSV_HEADER, Vehicle};
use crate::simulation::periodic;
use crate::simulation::sweep::{self, SweepSummary};
use anyhow::{Context, bail, ensure};
use std::io::IsTerminal;
use std::path::Path;

fn phi0_of(phi0: Option<Phi0>, spec: &ParameterSpec) -> anyhow::Result<Phi0> {
    Ok(match (phi0, spec.preset()?) {
        (Some(phi0), _) => phi0,
        (None, Some(preset)) => preset.input().phi0,
        (None, None) => bail!("missing parameter `--phi0` (0 or pi)"),
    })
}

/// A progress line on a terminal (stderr), nothing otherwise.
fn progress(message: &str) {
    if std::io::stderr().is_terminal() {
        eprint!("\r\x1b[2K{message}");
    }
}

fn progress_done() {
    if std::io::stderr().is_terminal() {
        eprint!("\r\x1b[2K");
    }
}

/// The folder of an output path must exist before any work is done.
fn check_writable(path: &Path, flag: &str) -> anyhow::Result<()> {
    let dir = path
        .parent()
        .filter(|d| !d.as_os_str().is_empty())
        .unwrap_or(Path::new("."));
    ensure!(
        dir.is_dir(),
        "`{flag}` {}: folder `{}` does not exist",
        path.display(),
        dir.display()
    );
    ensure!(
        !path.is_dir(),
        "`{flag}` {} is a folder, not a file",
        path.display()
    );
    Ok(())
}

pub fn run(cli: Cli) -> anyhow::Result<()> {
    match cli.command {
        Command::Coeffs { params, phi0, json } => {
            let spec = params.spec();
            let p = spec.nondimensional()?;
            let phi0 = phi0_of(phi0, &spec)?;
            let c = Coefficients::new(&p, phi0);
            if json {
                let value = serde_json::json!({
                    "a2": c.a2, "b2": c.b2, "a4": c.a4, "b4": c.b4, "d4": c.d4,
                    "v1_a2": c.v1_a2, "v1_a4": c.v1_a4,
                    "eps0": c.critical_amplitude(),
                    "phi0": phi0.to_string(),
                    "parameters": p,
                    "velocity": "a2..d4: v, the constraint-free velocity of eq (13); v1_*: rear-axle forward speed v1 = p1'.e1; units of l1 omega (time 1/omega)",
                    "mean_acceleration": crate::asymptotics::MEAN_ACCELERATION,
                });
                println!("{}", serde_json::to_string_pretty(&value)?);
            } else {
                print!("{}", report::coefficient_table(&p, phi0, &c));
            }
        }
        Command::Dets { params, phi, json } => {
            ensure!(
                phi.is_finite(),
                "`--phi` must be a finite angle in rad, got {phi}"
            );
            let p = params.spec().nondimensional()?;
            let d = determinants(phi, &p);
            if json {
                let map: serde_json::Map<String, serde_json::Value> = DETERMINANT_NAMES
                    .iter()
                    .zip(d)
                    .map(|(k, v)| (k.to_string(), v.into()))
                    .collect();
                println!("{}", serde_json::Value::Object(map));
            } else {
                for (k, v) in DETERMINANT_NAMES.iter().zip(d) {
                    println!("{k:>5} = {v:.12e}");
                }
            }
        }
        Command::Errata { json } => {
            let report = errata::report()?;
            if json {
                println!("{}", serde_json::to_string_pretty(&report)?);
            } else {
                println!("{}", report::errata_text(&report));
            }
        }
        Command::Simulate(args) => simulate(args)?,
        Command::Verify {
            params,
            phi0,
            eps,
            json,
        } => {
            let spec = params.spec();
            let p = spec.nondimensional()?;
            let phi0 = phi0_of(phi0, &spec)?;
            ensure!(
                eps.len() >= 2,
                "`--eps` needs at least two amplitudes, got {}",
                eps.len()
            );
            if let Some(bad) = eps.iter().find(|e| !(e.is_finite() && **e > 0.0)) {
                bail!("`--eps` values must lie in (0, inf), got {bad}");
            }
            let report = verify::verify(&p, phi0, &eps, |k, n| {
                progress(&format!("verify: amplitude {k} of {n}"))
            });
            progress_done();
            if json {
                println!("{}", serde_json::to_string_pretty(&report)?);
            } else {
                print!("{}", report::verify_text(&report));
            }
            let ok = report.v.slopes_ok(0.3) && report.v1.slopes_ok(0.3);
            ensure!(
                ok,
                "error slopes are off by more than 0.3 from 4 and 6 (v: {:.3}, {:.3}; v1: {:.3}, {:.3})",
                report.v.slope2,
                report.v.slope4,
                report.v1.slope2,
                report.v1.slope4
            );
        }
        Command::Map(args) => map(args)?,
        Command::Periodic(args) => periodic_cmd(args)?,
        Command::Sweep(args) => sweep_cmd(args)?,
        Command::Bench {
            json,
            peer_python,
            peers,
        } => crate::cli::bench::run(
            json,
            peer_python.map(|python| crate::cli::bench::Peers { python, dir: peers }),
        )?,
        Command::Figures { out } => {
            ensure!(
                !out.exists() || out.is_dir(),
                "`--out` {} is a file, not a folder",
                out.display()
            );
            std::fs::create_dir_all(&out)
                .with_context(|| format!("`--out`: cannot create folder `{}`", out.display()))?;
            let written =
                crate::figures::write_all(&out, &mut |m| progress(&format!("figures: {m} done")))?;
            progress_done();
            for path in written {
                println!("wrote {}", path.display());
            }
        }
    }
    Ok(())
}

/// A header line saying which nondimensional flags were converted onto a dimensional vehicle.
fn conversion_note(params: &super::args::ParamArgs) -> anyhow::Result<Option<String>> {
    let spec = params.spec();
    let flags = spec.converted_flags()?;
    if flags.is_empty() {
        return Ok(None);
    }
    let p = spec.physical()?.context("a dimensional vehicle")?;
    let given: Vec<String> = flags.iter().map(|f| format!("--{f}")).collect();
    Ok(Some(format!(
        "parameters: {} converted by eq (10) keeping l1 = {} m, m1 = {} kg: l2 = {} m, b1 = {} m, b2 = {} m, m2 = {} kg, J1 = {} kg m^2, J2 = {} kg m^2",
        given.join(", "),
        p.l1,
        p.m1,
        p.l2,
        p.b1,
        p.b2,
        p.m2,
        p.j1,
        p.j2
    )))
}

/// Prints the conversion note: on stdout as the header of text output, on stderr beside JSON.
fn print_conversion_note(params: &super::args::ParamArgs, json: bool) -> anyhow::Result<()> {
    if let Some(note) = conversion_note(params)? {
        if json {
            eprintln!("{note}");
        } else {
            println!("{note}");
        }
    }
    Ok(())
}

/// The vehicle and its steering input, from the flags (a nondimensional-only vehicle gets
/// l1 = 1 m, m1 = 1 kg).
fn vehicle_of(
    params: &super::args::ParamArgs,
    input: &InputArgs,
    omega_override: Option<f64>,
) -> anyhow::Result<Vehicle> {
    let spec = params.spec();
    let p = match spec.physical()? {
        Some(p) => p,
        None => spec.nondimensional()?.to_physical_unit(),
    };
    let preset_input = spec.preset()?.map(|pr| pr.input());
    let phi0 = phi0_of(input.phi0, &spec)?;
    let eps = input
        .eps
        .or(preset_input.map(|i| i.eps))
        .context("missing parameter `--eps`")?;
    let omega = omega_override
        .or(input.omega)
        .or(preset_input.map(|i| i.omega))
        .context("missing parameter `--omega`")?;
    ensure!(
        eps.is_finite() && eps >= 0.0,
        "`--eps` must lie in [0, inf) rad, got {eps}"
    );
    ensure!(
        omega.is_finite() && omega > 0.0,
        "`--omega` must lie in (0, inf) rad/s, got {omega}"
    );
    let phase = match (input.phase, preset_input) {
        (Some(PhaseArg::Sin), _) => Phase::Sin,
        (Some(PhaseArg::Cos), _) => Phase::Cos,
        (None, Some(i)) if i.cosine => Phase::Cos,
        (None, _) => Phase::Sin,
    };
    Ok(Vehicle {
        p,
        steering: Steering {
            phi0: phi0.radians(),
            eps,
            omega,
            phase,
        },
    })
}

fn friction_of(params: &super::args::ParamArgs, f: &FrictionArgs) -> anyhow::Result<Friction> {
    let contact = params.spec().preset()?.and_then(|p| p.contact());
    let mu =
        f.mu.or(contact.map(|c| c.mu))
            .context("missing parameter `--mu` (or `--preset robot-hybrid`)")?;
    let d =
        f.d.or(contact.map(|c| c.d))
            .context("missing parameter `--d` (or `--preset robot-hybrid`)")?;
    let g =
        f.g.or(contact.map(|c| c.gravity))
            .unwrap_or(crate::params::STANDARD_GRAVITY);
    ensure!(
        mu.is_finite() && mu > 0.0,
        "`--mu` must lie in (0, inf), got {mu}"
    );
    ensure!(
        d.is_finite() && d > 0.0,
        "`--d` must lie in (0, inf) m, got {d}"
    );
    ensure!(
        g.is_finite() && g > 0.0,
        "`--g` must lie in (0, inf) m/s^2, got {g}"
    );
    let normal_forces = match f.normal_forces {
        NormalForcesArg::Vector => Variant::Vector,
        NormalForcesArg::Printed => Variant::Printed,
    };
    Ok(Friction {
        mu,
        d,
        g,
        normal_forces,
    })
}

fn simulate(a: SimulateArgs) -> anyhow::Result<()> {
    let hybrid = match a.model.as_str() {
        "noskid" => false,
        "hybrid" => true,
        other => bail!("`--model` must be noskid or hybrid, got `{other}`"),
    };
    let vehicle = vehicle_of(&a.params, &a.input, None)?;
    print_conversion_note(&a.params, a.json)?;
    let friction = if hybrid {
        Some(friction_of(&a.params, &a.friction)?)
    } else {
        None
    };
    ensure!(
        a.t_end.is_finite() && a.t_end > 0.0,
        "`--t-end` must lie in (0, inf) s, got {}",
        a.t_end
    );
    ensure!(
        a.dt.is_finite() && a.dt > 0.0 && a.dt <= a.t_end,
        "`--dt` must lie in (0, t-end] s, got {}",
        a.dt
    );
    ensure!(
        a.t_end / a.dt <= 1e7,
        "`--t-end`/`--dt` gives {:.0} samples; at most 1e7",
        a.t_end / a.dt
    );
    ensure!(
        a.rtol.is_finite() && a.rtol >= 1e-14 && a.rtol < 1.0,
        "`--rtol` must lie in [1e-14, 1), got {}",
        a.rtol
    );
    if let Some(out) = &a.out {
        check_writable(out, "--out")?;
    }
    if let Some(plot) = &a.plot {
        check_writable(plot, "--plot")?;
    }
    let tol = Tolerances {
        rtol: a.rtol,
        atol: a.rtol * 1e-2,
    };
    let (run, csv) = match friction {
        None => {
            let run = noskid::simulate(&vehicle, a.t_end, a.dt, tol)?;
            let mut csv = format!("{CSV_HEADER}\n");
            for s in &run.samples {
                csv += &s.csv_row();
                csv += "\n";
            }
            (run, csv)
        }
        Some(friction) => {
            let model = HybridModel::new(vehicle, friction);
            let h = hybrid::simulate(&model, a.t_end, a.dt, tol, None)?;
            let mut csv = format!("{CSV_HEADER},mode,N1,N2,tau\n");
            let mut samples = vec![];
            for r in h.samples.iter().filter(|r| r.t <= a.t_end * (1.0 + 1e-12)) {
                let rows = model.rows(r.t, r.mode).context("singular normal forces")?;
                let s = vehicle.sample(r.t, &r.y, rows);
                let e = model
                    .evaluate(r.t, &r.y, r.mode)
                    .context("singular state")?;
                csv += &format!(
                    "{},{},{},{},{}\n",
                    s.csv_row(),
                    MODE_NAMES[mode_index(r.mode)],
                    e.normals[0],
                    e.normals[1],
                    e.acc.tau
                );
                samples.push(s);
            }
            eprintln!(
                "{} skid-state switches; a rear wheel is lifted (flat model) for {:.1}% of the period",
                h.events,
                100.0 * h.lifted_fraction
            );
            (
                noskid::Run {
                    samples,
                    v1_integral_at_periods: h
                        .period_states
                        .iter()
                        .map(|r| r.y[noskid::INT_V1])
                        .collect(),
                    evaluations: 0,
                },
                csv,
            )
        }
    };
    if let Some(out) = &a.out {
        write_atomic(out, csv.as_bytes())?;
    }
    if let Some(plot) = &a.plot {
        crate::figures::plot_run(plot, &run)?;
    }
    let last = run.samples.last().context("no samples")?;
    if a.json {
        println!("{}", serde_json::to_string_pretty(last)?);
    } else {
        println!(
            "simulated {} samples to t = {} s",
            run.samples.len(),
            last.t
        );
        println!(
            "final: x = {:.6} m, y = {:.6} m, theta = {:.6} rad, v1 = {:.6} m/s, residual = {:.2e} m/s",
            last.x, last.y, last.theta, last.v1, last.residual
        );
        if run.v1_integral_at_periods.len() >= 3 {
            let abar = crate::simulation::reduced::mean_acceleration(
                &run.v1_integral_at_periods,
                vehicle.steering.period(),
            );
            println!(
                "mean acceleration of v1: {abar:.6e} m/s^2 ({})",
                crate::asymptotics::MEAN_ACCELERATION
            );
        }
    }
    Ok(())
}

fn periodic_cmd(a: PeriodicArgs) -> anyhow::Result<()> {
    let vehicle = vehicle_of(&a.params, &a.input, None)?;
    let friction = friction_of(&a.params, &a.friction)?;
    print_conversion_note(&a.params, a.json)?;
    let model = HybridModel::new(vehicle, friction);
    let (report, _) = periodic::periodic(&model, periodic::TOLERANCES)?;
    if a.json {
        println!("{}", serde_json::to_string_pretty(&report)?);
    } else {
        print!("{}", report::periodic_text(&report));
    }
    ensure!(
        report.converged,
        "not periodic after {} periods (tolerance {:e})",
        periodic::MAX_PERIODS,
        periodic::PERIODIC_TOLERANCE
    );
    Ok(())
}

fn parse_shard(text: &str) -> anyhow::Result<(usize, usize)> {
    let (k, n) = text
        .split_once('/')
        .with_context(|| format!("`--shard` must be K/N, got `{text}`"))?;
    let (k, n): (usize, usize) = (
        k.trim()
            .parse()
            .with_context(|| format!("`--shard`: `{k}` is not a whole number"))?,
        n.trim()
            .parse()
            .with_context(|| format!("`--shard`: `{n}` is not a whole number"))?,
    );
    ensure!(
        n >= 1 && (1..=n).contains(&k),
        "`--shard` K/N needs 1 <= K <= N, got {k}/{n}"
    );
    Ok((k, n))
}

fn sweep_cmd(a: SweepArgs) -> anyhow::Result<()> {
    ensure!(
        a.omega_min.is_finite() && a.omega_min > 0.0,
        "`--omega-min` must lie in (0, inf) rad/s, got {}",
        a.omega_min
    );
    ensure!(
        a.omega_max.is_finite() && a.omega_max >= a.omega_min,
        "`--omega-max` must be >= --omega-min, got {}",
        a.omega_max
    );
    ensure!(
        a.step.is_finite() && a.step > 0.0,
        "`--step` must lie in (0, inf) rad/s, got {}",
        a.step
    );
    let (k, n) = a
        .shard
        .as_deref()
        .map(parse_shard)
        .transpose()?
        .unwrap_or((1, 1));
    let all = sweep::frequencies(a.omega_min, a.omega_max, a.step);
    ensure!(
        all.len() <= 100_000,
        "{} frequencies; at most 100000",
        all.len()
    );
    let (lo, hi) = ((k - 1) * all.len() / n, k * all.len() / n);
    let omegas = &all[lo..hi];
    // validate everything once before the long run
    let base = vehicle_of(&a.params, &a.input, Some(a.omega_min))?;
    let friction = friction_of(&a.params, &a.friction)?;
    check_writable(&a.out, "--out")?;
    if let Some(path) = &a.summary {
        check_writable(path, "--summary")?;
    }
    print_conversion_note(&a.params, false)?;
    let make = |omega: f64| {
        let mut vehicle = base;
        vehicle.steering.omega = omega;
        HybridModel::new(vehicle, friction)
    };
    let start = std::time::Instant::now();
    let rows = sweep::sweep(make, omegas, periodic::TOLERANCES, |done, total| {
        progress(&format!("sweep: {done}/{total} frequencies"))
    });
    progress_done();
    let mut csv = if k == 1 {
        format!("{}\n", sweep::CSV_HEADER)
    } else {
        String::new()
    };
    for row in &rows {
        csv += &row.csv();
        csv += "\n";
    }
    let summary = match &a.summary {
        Some(_) => {
            progress("sweep: locating the skid-state transitions");
            let s = SweepSummary::new(make, &rows, periodic::TOLERANCES, friction.normal_forces);
            progress_done();
            Some(s)
        }
        None => None,
    };
    write_atomic(&a.out, csv.as_bytes())?;
    if let (Some(path), Some(s)) = (&a.summary, &summary) {
        write_atomic(path, serde_json::to_string_pretty(&s.to_json())?.as_bytes())?;
    }
    let failed = rows.iter().filter(|r| r.outcome.is_err()).count();
    let unconverged = rows
        .iter()
        .filter(|r| r.outcome.as_ref().is_ok_and(|r| !r.converged))
        .count();
    println!(
        "{} frequencies (shard {k}/{n}) in {:.2} s: {} steady, {failed} failed, {unconverged} not converged; wrote {}{}",
        omegas.len(),
        start.elapsed().as_secs_f64(),
        omegas.len() - failed - unconverged,
        a.out.display(),
        a.summary
            .as_ref()
            .map_or(String::new(), |p| format!(" and {}", p.display()))
    );
    Ok(())
}

fn parse_range(text: &str, flag: &str) -> anyhow::Result<(f64, f64)> {
    let (a, b) = text
        .split_once(':')
        .with_context(|| format!("`{flag}` must be MIN:MAX, got `{text}`"))?;
    let (a, b): (f64, f64) = (
        a.trim()
            .parse()
            .with_context(|| format!("`{flag}`: `{a}` is not a number"))?,
        b.trim()
            .parse()
            .with_context(|| format!("`{flag}`: `{b}` is not a number"))?,
    );
    ensure!(
        a.is_finite() && b.is_finite() && a < b,
        "`{flag}` must have MIN < MAX, got {a}:{b}"
    );
    Ok((a, b))
}

fn map(a: MapArgs) -> anyhow::Result<()> {
    let x = Axis::parse(&a.x).map_err(|e| anyhow::anyhow!("`--x`: {e}"))?;
    let y = Axis::parse(&a.y).map_err(|e| anyhow::anyhow!("`--y`: {e}"))?;
    ensure!(x != y, "`--x` and `--y` must differ");
    let (x_range, y_range) = (
        parse_range(&a.x_range, "--x-range")?,
        parse_range(&a.y_range, "--y-range")?,
    );
    for (flag, n) in [("--nx", a.nx), ("--ny", a.ny)] {
        ensure!(
            (1..=10_000).contains(&n),
            "`{flag}` must lie in [1, 10000], got {n}"
        );
    }
    // the fixed parameters: the mapped two are filled from the ranges so they need no flag
    let mut spec_args = a.params.spec();
    spec_args.nondimensional[x.0] = Some(0.5 * (x_range.0 + x_range.1));
    spec_args.nondimensional[y.0] = Some(0.5 * (y_range.0 + y_range.1));
    let base = spec_args.nondimensional()?;
    // every computed cell centre must lie inside the bounds; the extreme ones suffice
    for (axis, range, n, flag) in [
        (x, x_range, a.nx, "--x-range"),
        (y, y_range, a.ny, "--y-range"),
    ] {
        for centre in [
            reversal::centre(range, n, 0),
            reversal::centre(range, n, n - 1),
        ] {
            let mut p = base;
            axis.set(&mut p, centre);
            p.validate().map_err(|e| {
                anyhow::anyhow!(
                    "`{flag}` {}:{} puts a cell centre at {} = {centre}, outside its bounds ({e})",
                    range.0,
                    range.1,
                    axis.name()
                )
            })?;
        }
    }
    let phi0 = phi0_of(a.phi0, &spec_args)?;
    let mut markers = vec![];
    for m in &a.marker {
        let (mx, my) = m
            .split_once(',')
            .with_context(|| format!("`--marker` must be X,Y, got `{m}`"))?;
        let (mx, my): (f64, f64) = (
            mx.parse().context("`--marker` X is not a number")?,
            my.parse().context("`--marker` Y is not a number")?,
        );
        ensure!(
            mx.is_finite() && my.is_finite(),
            "`--marker` must be two finite numbers X,Y, got `{m}`"
        );
        markers.push((mx, my, format!("({mx}, {my})")));
    }
    check_writable(&a.out, "--out")?;
    let csv_path = a.csv.clone().unwrap_or_else(|| a.out.with_extension("csv"));
    check_writable(&csv_path, "--csv")?;
    let velocity = match a.velocity {
        VelocityArg::V => Velocity::V,
        VelocityArg::V1 => Velocity::V1,
    };
    let spec = MapSpec {
        base,
        phi0,
        velocity,
        x,
        y,
        x_range,
        y_range,
        nx: a.nx,
        ny: a.ny,
    };
    let start = std::time::Instant::now();
    let m = reversal::compute(&spec);
    let compute_time = start.elapsed();
    write_atomic(&csv_path, m.csv().as_bytes())?;
    let title = format!(
        "Signs of a2, a4 of {} about phi0 = {phi0}",
        if velocity == Velocity::V { "v" } else { "v1" }
    );
    crate::figures::map::draw(&a.out, &m, &markers, &title)?;
    println!(
        "{} x {} cells in {:.3} s: a2 a4 < 0 on {:.2}% of the map; wrote {} and {}",
        a.nx,
        a.ny,
        compute_time.as_secs_f64(),
        100.0 * m.reversal_fraction(),
        a.out.display(),
        csv_path.display()
    );
    Ok(())
}
