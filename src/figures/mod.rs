//! Figures and reports written by `twistcar figures`, each with machine-readable data beside it.

pub mod captions;
pub mod continuation;
pub mod hybrid_figures;
pub mod map;
pub mod paper_figures;
pub mod plot;
pub mod render;
pub mod rolling;
pub mod style;
pub mod vehicle;

use crate::params::{Phi0, Preset};
use crate::results::PaperResults;
use crate::results::presets::PresetCoefficients;
use render::{Formats, Output};
use std::path::Path;

/// Computes every result ([`PaperResults`]) and writes every figure and report of it;
/// `progress` gets a line per finished item.
pub fn write_all(
    dir: &Path,
    formats: Formats,
    progress: &mut dyn FnMut(&str),
) -> anyhow::Result<Output> {
    let results = PaperResults::compute(progress)?;
    // the paper's figures and Section 5's, drawn on two threads, listed in this order
    let (out, hybrid) = std::thread::scope(|scope| {
        let hybrid = scope.spawn(|| -> anyhow::Result<Output> {
            let mut out = Output::new(dir, formats);
            let s5 = &results.section5;
            hybrid_figures::fig6(&mut out, &s5.vector)?;
            hybrid_figures::fig7(&mut out, &s5.vector)?;
            hybrid_figures::fig8_fig9(&mut out, &s5.vector.rows, &s5.vector.summary)?;
            continuation::section5_bifurcation(&mut out, s5)?;
            for v in s5.variants() {
                out.json(
                    &format!("sweep_summary_{}.json", v.normal_forces.name()),
                    &v.summary,
                )?;
            }
            Ok(out)
        });
        let paper = (|| -> anyhow::Result<Output> {
            let mut out = Output::new(dir, formats);
            let robot = Preset::Robot.physical().expect("the robot is dimensional");
            let half_track = Preset::RobotHybrid
                .contact()
                .expect("robot-hybrid has its contact")
                .d;
            vehicle::vehicle_drawing(&mut out, &robot, half_track)?;
            out.json("errata.json", &results.errata)?;
            out.text(
                "errata.txt",
                &crate::output::text::errata_text(&results.errata),
            )?;
            preset_coefficients(&mut out, &results.presets)?;
            paper_figures::fig2(&mut out, &results.fig2)?;
            paper_figures::fig4(&mut out, &results.fig4)?;
            paper_figures::fig5a(&mut out, &results.fig5a)?;
            paper_figures::fig5b(&mut out, &results.fig5b)?;
            paper_figures::fig5c(&mut out, &results.fig5c)?;
            paper_figures::fig5d(&mut out, &results.fig5d)?;
            paper_figures::fig5e(&mut out, &results.fig5e)?;
            rolling::fig_rolling(&mut out, &results.rolling)?;
            Ok(out)
        })();
        (
            paper,
            hybrid
                .join()
                .expect("the thread drawing Section 5's figures"),
        )
    });
    let mut out = out?;
    let hybrid = hybrid?;
    out.files.extend(hybrid.files);
    out.figures.extend(hybrid.figures);
    progress("figures drawn");
    let summary = crate::output::summary::summary(&results, &out.figures);
    out.json("summary.json", &summary)?;
    Ok(out)
}

/// The time plot of `twistcar simulate --plot` (SVG or PNG by the extension): v1, theta, and
/// the constraint forces, the run's inputs as subtitle.
pub fn plot_run(
    path: &Path,
    run: &crate::results::section2::Run,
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

/// a2 ... v1_a4 of every preset with dimensional values, about both phi0, with the presets'
/// SI values in the sidecar.
fn preset_coefficients(out: &mut Output, rows: &[PresetCoefficients]) -> anyhow::Result<()> {
    let table = crate::output::tables::figures::preset_coefficients();
    let inputs = crate::output::inputs::preset_inputs(rows)?;
    out.table("preset_coefficients.csv", &table, rows, inputs)
}

/// `meanacc --plot` and `reversal --plot` (SVG, PNG or PDF by the extension): the exact mean
/// acceleration against eps, the series truncated at each order (drawn where within three times
/// the exact curve's range: beyond the radius of convergence they diverge), the simulated
/// points, and the marked amplitudes; the series and strokes of Figure 5c.
pub fn plot_mean_acceleration(
    path: &Path,
    curve: &crate::results::curve::MeanAccelerationCurve,
    simulated: &[(f64, f64)],
    marks: &[(f64, String)],
    title: &str,
    (p, phi0): (&crate::params::Nondimensional, Phi0),
) -> anyhow::Result<render::FigureLayout> {
    let subtitle = format!(
        "{}; about phi0 = {phi0}; exact: asymptotics::exact",
        crate::output::text::parameters_line(p)
    );
    use plot::{PALETTE, Panel, Series};
    use style::Stroke;
    let mut panel = Panel::new(title, "eps [rad]", "a_bar [l1 omega^2]");
    let pair = |values: &[f64]| -> Vec<(f64, f64)> {
        curve
            .eps
            .iter()
            .copied()
            .zip(values.iter().copied())
            .collect()
    };
    panel.series.push(Series::new(
        "exact",
        pair(&curve.exact),
        PALETTE[0],
        Stroke::Solid,
    ));
    let range = curve.exact.iter().fold(0.0f64, |m, v| m.max(v.abs()));
    let strokes = [Stroke::LongDash, Stroke::Dashed, Stroke::Dotted];
    for (k, (order, values)) in curve.series.iter().enumerate() {
        let clipped: Vec<f64> = values
            .iter()
            .map(|&v| if v.abs() <= 3.0 * range { v } else { f64::NAN })
            .collect();
        panel.series.push(Series::new(
            format!("series to eps^{order}"),
            pair(&clipped),
            PALETTE[1 + k % (PALETTE.len() - 2)],
            strokes[k % strokes.len()],
        ));
    }
    if !simulated.is_empty() {
        panel.series.push(Series::new(
            "simulated (reduced ODE)",
            simulated.to_vec(),
            PALETTE[PALETTE.len() - 1],
            Stroke::Dotted,
        ));
    }
    let eps_max = curve.eps.last().copied().unwrap_or(1.0);
    panel.series.push(Series::new(
        "",
        vec![(0.0, 0.0), (eps_max, 0.0)],
        plotters::style::RGBColor(0, 0, 0),
        Stroke::Solid,
    ));
    for (eps, label) in marks {
        if *eps <= eps_max {
            panel.mark(*eps, label.clone());
        }
    }
    render::write_picture(path, (1000, 700), &subtitle, |area| {
        plot::draw(area, 1, 1, &[panel])
    })
}
