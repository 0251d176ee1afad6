use super::args::{Cli, Command};
use crate::coefficients::{Coefficients, DETERMINANT_NAMES, determinants};
use crate::crosscheck::errata;
use crate::output;
use anyhow::Context;

pub fn run(cli: Cli) -> anyhow::Result<()> {
    match cli.command {
        Command::Coeffs { params, phi0, json } => {
            let spec = params.spec();
            let p = spec.nondimensional()?;
            let phi0 = match (phi0, spec.preset()?) {
                (Some(phi0), _) => phi0,
                (None, Some(preset)) => preset.input().phi0,
                (None, None) => anyhow::bail!("missing parameter `--phi0` (0 or pi)"),
            };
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
                println!("{}", output::coefficient_table(&p, phi0, &c));
            }
        }
        Command::Dets { params, phi, json } => {
            anyhow::ensure!(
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
        Command::Figures { out } => {
            std::fs::create_dir_all(&out)
                .with_context(|| format!("cannot create `{}`", out.display()))?;
            let written = crate::figures::write_all(&out)?;
            for path in written {
                println!("wrote {}", path.display());
            }
        }
    }
    Ok(())
}
