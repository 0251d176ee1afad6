//! Figures and reports written by `twistcar figures`, each with machine-readable data beside it.

pub mod hybrid_figures;
pub mod map;
pub mod paper_figures;
pub mod plot;
pub mod render;
pub mod style;
pub mod summary;

use crate::asymptotics::coefficients::Coefficients;
use crate::crosscheck::errata;
use crate::params::{Input, Phi0, Physical, Preset};
use crate::scenarios::Section5;
use render::{Formats, Output};
use std::path::Path;
use style::significant;

/// Writes every figure and report; `progress` gets a line per finished item.
pub fn write_all(
    dir: &Path,
    formats: Formats,
    progress: &mut dyn FnMut(&str),
) -> anyhow::Result<Output> {
    let mut out = Output::new(dir, formats);
    let s5 = Section5::compute()?;
    progress("Section 5 sweeps (both normal-force variants)");
    let report = errata::report_with(&s5);
    out.text("errata.json", &serde_json::to_string_pretty(&report)?)?;
    out.text("errata.txt", &crate::report::errata_text(&report))?;
    let (csv, inputs, columns) = preset_coefficients();
    out.csv("preset_coefficients.csv", &csv, inputs, &columns)?;
    progress("errata and coefficients");
    paper_figures::fig2(&mut out)?;
    progress("fig2");
    paper_figures::fig4(&mut out)?;
    progress("fig4");
    paper_figures::fig5a(&mut out, progress)?;
    paper_figures::fig5b(&mut out)?;
    progress("fig5b");
    let fig5c = paper_figures::fig5c(&mut out, progress)?;
    let fig5d = paper_figures::fig5d(&mut out)?;
    progress("fig5d");
    paper_figures::fig5e(&mut out)?;
    progress("fig5e");
    hybrid_figures::fig6(&mut out)?;
    progress("fig6");
    hybrid_figures::fig7(&mut out)?;
    progress("fig7");
    hybrid_figures::fig8_fig9(&mut out, &s5.vector.rows, &s5.vector.summary)?;
    for v in s5.variants() {
        out.text(
            &format!("sweep_summary_{}.json", v.normal_forces.name()),
            &serde_json::to_string_pretty(&v.summary.to_json())?,
        )?;
    }
    progress("fig8, fig9");
    let summary = summary::summary(&s5, &fig5c, &fig5d, &report, &out.figures);
    out.text("summary.json", &serde_json::to_string_pretty(&summary)?)?;
    Ok(out)
}

/// A vehicle's SI parameters for a subtitle, leaving out the `varied` ones.
pub fn vehicle_line(p: &Physical, varied: &[&str]) -> String {
    crate::report::vehicle_with(p, |v| significant(v, 4), varied)
}

/// A steering input for a subtitle: phi = phi0 + eps cos(omega t) (or sin).
pub fn input_line(phi0: &str, input: &Input) -> String {
    format!(
        "phi = {}{} {}(omega t), omega = {} rad/s",
        if phi0 == "0" {
            String::new()
        } else {
            format!("{phi0} + ")
        },
        significant(input.eps, 4),
        if input.cosine { "cos" } else { "sin" },
        significant(input.omega, 4)
    )
}

/// The time plot of `twistcar simulate --plot` (SVG or PNG by the extension): v1, theta, and
/// the constraint forces, the run's inputs as subtitle.
pub fn plot_run(
    path: &Path,
    run: &crate::simulation::noskid::Run,
    subtitle: &str,
) -> anyhow::Result<render::FigureLayout> {
    use plot::{PALETTE, Panel, Series};
    use style::Stroke;
    let s = &run.samples;
    let mut a = Panel::new("forward speed", "t [s]", "v1 [m/s]");
    a.series.push(Series::new(
        "v1",
        s.iter().map(|x| (x.t, x.v1)).collect(),
        PALETTE[0],
        Stroke::Solid,
    ));
    let mut b = Panel::new("orientation", "t [s]", "theta [rad]");
    b.series.push(Series::new(
        "theta",
        s.iter().map(|x| (x.t, x.theta)).collect(),
        PALETTE[1],
        Stroke::Solid,
    ));
    let mut c = Panel::new("constraint forces", "t [s]", "lambda_i [N]");
    for (i, stroke) in [Stroke::Solid, Stroke::Dashed].into_iter().enumerate() {
        c.series.push(Series::new(
            format!("lambda{}", i + 1),
            s.iter().map(|x| (x.t, x.lambda[i])).collect(),
            PALETTE[2 + i],
            stroke,
        ));
    }
    render::write_picture(path, (1000, 1150), subtitle, |area| {
        plot::draw(area, 3, 1, &[a, b, c])
    })
}

/// a2 ... v1_a4 of every preset with dimensional values, about both phi0: the CSV, its inputs
/// and its columns' units.
fn preset_coefficients() -> (String, serde_json::Value, Vec<(&'static str, &'static str)>) {
    use crate::asymptotics::reversal::{COEFFICIENT_UNIT, PARAMETER_UNIT};
    const VELOCITY_UNIT: &str = "l1 omega (nondimensional velocity coefficient)";
    let columns = vec![
        ("preset", "name"),
        ("phi0", "0 or pi (expansion point)"),
        ("alpha", PARAMETER_UNIT),
        ("beta1", PARAMETER_UNIT),
        ("beta2", PARAMETER_UNIT),
        ("eta1", PARAMETER_UNIT),
        ("eta2", PARAMETER_UNIT),
        ("kappa", PARAMETER_UNIT),
        ("a2", COEFFICIENT_UNIT),
        ("b2", VELOCITY_UNIT),
        ("a4", COEFFICIENT_UNIT),
        ("b4", VELOCITY_UNIT),
        ("d4", VELOCITY_UNIT),
        ("v1_a2", COEFFICIENT_UNIT),
        ("v1_a4", COEFFICIENT_UNIT),
    ];
    let mut vehicles = serde_json::Map::new();
    let mut csv =
        String::from("preset,phi0,alpha,beta1,beta2,eta1,eta2,kappa,a2,b2,a4,b4,d4,v1_a2,v1_a4\n");
    for preset in [
        Preset::Robot,
        Preset::RobotHybrid,
        Preset::PointMass,
        Preset::Disc,
    ] {
        let physical = preset.physical().unwrap();
        vehicles.insert(preset.name().into(), serde_json::json!(physical));
        let p = physical.nondimensional();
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
    let inputs = serde_json::json!({
        "vehicles_si": vehicles,
        "input": "phi = phi0 + eps sin t, from rest (the expansion's input)",
    });
    (csv, inputs, columns)
}
