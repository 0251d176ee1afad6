//! Figures and reports written by `twistcar figures`, each with machine-readable data beside it.

use crate::coefficients::Coefficients;
use crate::crosscheck::errata;
use crate::output::write_atomic;
use crate::params::{Phi0, Preset};
use std::path::{Path, PathBuf};

pub fn write_all(out: &Path) -> anyhow::Result<Vec<PathBuf>> {
    let mut written = vec![];
    let report = errata::report();
    let path = out.join("errata.json");
    write_atomic(&path, serde_json::to_string_pretty(&report)?.as_bytes())?;
    written.push(path);
    let path = out.join("errata.txt");
    write_atomic(&path, crate::output::errata_text(&report).as_bytes())?;
    written.push(path);
    written.push(write_preset_coefficients(out)?);
    Ok(written)
}

/// a2 ... v1_a4 of every preset with dimensional values, about both phi0.
fn write_preset_coefficients(out: &Path) -> anyhow::Result<PathBuf> {
    let mut csv =
        String::from("preset,phi0,alpha,beta1,beta2,eta1,eta2,kappa,a2,b2,a4,b4,d4,v1_a2,v1_a4\n");
    for preset in [
        Preset::Robot,
        Preset::RobotHybrid,
        Preset::PointMass,
        Preset::Disc,
    ] {
        let p = preset.physical().unwrap().nondimensional();
        for phi0 in [Phi0::Zero, Phi0::Pi] {
            let c = Coefficients::new(&p, phi0);
            csv += &format!(
                "{},{phi0},{},{},{},{},{},{},{},{},{},{},{},{},{}\n",
                preset.name(),
                p.alpha,
                p.beta1,
                p.beta2,
                p.eta1,
                p.eta2,
                p.kappa,
                c.a2,
                c.b2,
                c.a4,
                c.b4,
                c.d4,
                c.v1_a2,
                c.v1_a4
            );
        }
    }
    let path = out.join("preset_coefficients.csv");
    write_atomic(&path, csv.as_bytes())?;
    Ok(path)
}
