use super::args::{Cli, Command, MapArgs, PhaseArg, SimulateArgs, VelocityArg};
use crate::coefficients::{Coefficients, DETERMINANT_NAMES, determinants};
use crate::crosscheck::{errata, verify};
use crate::output::{self, write_atomic};
use crate::params::{ParameterSpec, Phi0};
use crate::reversal::{self, Axis, MapSpec, Velocity};
use crate::simulation::input::{Phase, Steering};
use crate::simulation::integrator::Tolerances;
use crate::simulation::noskid::{self, CSV_HEADER, Vehicle};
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
                    "mean_acceleration": crate::cli_text::MEAN_ACCELERATION,
                });
                println!("{}", serde_json::to_string_pretty(&value)?);
            } else {
                print!("{}", output::coefficient_table(&p, phi0, &c));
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
            let report = errata::report();
            if json {
                println!("{}", serde_json::to_string_pretty(&report)?);
            } else {
                println!("{}", output::errata_text(&report));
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
                print!("{}", output::verify_text(&report));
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
        Command::Bench { json } => crate::bench::run(json)?,
        Command::Figures { out } => {
            std::fs::create_dir_all(&out)
                .with_context(|| format!("cannot create `{}`", out.display()))?;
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

fn simulate(a: SimulateArgs) -> anyhow::Result<()> {
    ensure!(
        a.model == "noskid",
        "`--model` must be noskid, got `{}`",
        a.model
    );
    let spec = a.params.spec();
    let p = match spec.physical()? {
        Some(p) => p,
        None => spec.nondimensional()?.to_physical_unit(),
    };
    let preset_input = spec.preset()?.map(|pr| pr.input());
    let phi0 = phi0_of(a.phi0, &spec)?;
    let eps = a
        .eps
        .or(preset_input.map(|i| i.eps))
        .context("missing parameter `--eps`")?;
    let omega = a
        .omega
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
    let phase = match a.phase {
        PhaseArg::Sin => Phase::Sin,
        PhaseArg::Cos => Phase::Cos,
    };
    let vehicle = Vehicle {
        p,
        steering: Steering {
            phi0: phi0.radians(),
            eps,
            omega,
            phase,
        },
    };
    let run = noskid::simulate(
        &vehicle,
        a.t_end,
        a.dt,
        Tolerances {
            rtol: a.rtol,
            atol: a.rtol * 1e-2,
        },
    )?;
    if let Some(out) = &a.out {
        let mut csv = format!("{CSV_HEADER}\n");
        for s in &run.samples {
            csv += &s.csv_row();
            csv += "\n";
        }
        write_atomic(out, csv.as_bytes())?;
    }
    if let Some(plot) = &a.plot {
        crate::figures::plot_run(plot, &run)?;
    }
    let last = run.samples.last().context("no samples")?;
    if a.json {
        println!("{}", serde_json::to_string_pretty(last)?);
    } else {
        let abar = crate::simulation::reduced::mean_acceleration(
            &run.v1_integral_at_periods,
            vehicle.steering.period(),
        );
        println!(
            "simulated {} samples to t = {} s ({} right-hand-side evaluations)",
            run.samples.len(),
            last.t,
            run.evaluations
        );
        println!(
            "final: x = {:.6} m, y = {:.6} m, theta = {:.6} rad, v1 = {:.6} m/s, residual = {:.2e} m/s",
            last.x, last.y, last.theta, last.v1, last.residual
        );
        if run.v1_integral_at_periods.len() >= 3 {
            println!(
                "mean acceleration of v1: {abar:.6e} m/s^2 ({})",
                crate::cli_text::MEAN_ACCELERATION
            );
        }
    }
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
    ensure!(
        (1..=10_000).contains(&a.nx) && (1..=10_000).contains(&a.ny),
        "`--nx`, `--ny` must lie in [1, 10000]"
    );
    // the fixed parameters: the mapped two are filled from the ranges so they need no flag
    let mut spec_args = a.params.spec();
    spec_args.nondimensional[x.0] = Some(0.5 * (x_range.0 + x_range.1));
    spec_args.nondimensional[y.0] = Some(0.5 * (y_range.0 + y_range.1));
    let base = spec_args.nondimensional()?;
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
