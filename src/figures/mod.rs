//! Figures and reports written by `twistcar figures`, each with machine-readable data beside it.

pub mod hybrid_figures;
pub mod map;
pub mod paper_figures;
pub mod plot;
pub mod summary;

use crate::asymptotics::coefficients::Coefficients;
use crate::crosscheck::errata;
use crate::io::write_atomic;
use crate::params::{Phi0, Preset};
use crate::scenarios::Section5;
use std::path::{Path, PathBuf};

/// Writes every figure and report; `progress` gets a line per finished item.
pub fn write_all(out: &Path, progress: &mut dyn FnMut(&str)) -> anyhow::Result<Vec<PathBuf>> {
    let mut written = vec![];
    let s5 = Section5::compute()?;
    progress("Section 5 sweeps (both normal-force variants)");
    let report = errata::report_with(&s5);
    let path = out.join("errata.json");
    write_atomic(&path, serde_json::to_string_pretty(&report)?.as_bytes())?;
    written.push(path);
    let path = out.join("errata.txt");
    write_atomic(&path, crate::report::errata_text(&report).as_bytes())?;
    written.push(path);
    written.push(write_preset_coefficients(out)?);
    progress("errata and coefficients");
    written.extend(paper_figures::fig2(out)?);
    progress("fig2");
    written.extend(paper_figures::fig4(out)?);
    progress("fig4");
    written.extend(paper_figures::fig5a(out, progress)?);
    written.extend(paper_figures::fig5b(out)?);
    progress("fig5b");
    let (files, fig5c) = paper_figures::fig5c(out, progress)?;
    written.extend(files);
    let (files, fig5d) = paper_figures::fig5d(out)?;
    written.extend(files);
    progress("fig5d");
    written.extend(paper_figures::fig5e(out)?);
    progress("fig5e");
    written.extend(hybrid_figures::fig6(out)?);
    progress("fig6");
    written.extend(hybrid_figures::fig7(out)?);
    progress("fig7");
    written.extend(hybrid_figures::fig8_fig9(
        out,
        &s5.vector.rows,
        &s5.vector.summary,
    )?);
    for v in s5.variants() {
        let path = out.join(format!("sweep_summary_{}.json", v.normal_forces.name()));
        write_atomic(
            &path,
            serde_json::to_string_pretty(&v.summary.to_json())?.as_bytes(),
        )?;
        written.push(path);
    }
    progress("fig8, fig9");
    let path = out.join("summary.json");
    let summary = summary::summary(&s5, &fig5c, &fig5d, &report);
    write_atomic(&path, serde_json::to_string_pretty(&summary)?.as_bytes())?;
    written.push(path);
    Ok(written)
}

/// The time plot of `twistcar simulate --plot`: v1, theta, and the constraint forces.
pub fn plot_run(path: &Path, run: &crate::simulation::noskid::Run) -> anyhow::Result<()> {
    use plot::{PALETTE, Panel, Series, Stroke};
    let s = &run.samples;
    let mut a = Panel::new("forward speed", "t (s)", "v1 (m/s)");
    a.series.push(Series::new(
        "v1",
        s.iter().map(|x| (x.t, x.v1)).collect(),
        PALETTE[0],
        Stroke::Solid,
    ));
    let mut b = Panel::new("orientation", "t (s)", "theta (rad)");
    b.series.push(Series::new(
        "theta",
        s.iter().map(|x| (x.t, x.theta)).collect(),
        PALETTE[1],
        Stroke::Solid,
    ));
    let mut c = Panel::new("constraint forces", "t (s)", "lambda_i (N)");
    for i in 0..2 {
        c.series.push(Series::new(
            format!("lambda{}", i + 1),
            s.iter().map(|x| (x.t, x.lambda[i])).collect(),
            PALETTE[2 + i],
            Stroke::Solid,
        ));
    }
    plot::render_atomic(path, |tmp| plot::draw(tmp, (1000, 1100), 3, 1, &[a, b, c]))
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
                "{}\n",
                crate::csv_row!(
                    preset.name(),
                    phi0,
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
                )
            );
        }
    }
    let path = out.join("preset_coefficients.csv");
    write_atomic(&path, csv.as_bytes())?;
    Ok(path)
}
