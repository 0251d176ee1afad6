//! `twistcar continue`: the branch of steady periodic motions followed in a parameter, with
//! its Floquet multipliers and located bifurcations, as text or JSON, a CSV with its sidecar,
//! and optionally the bifurcation diagram.

use super::super::options::ContinueOptions;
use super::{print_conversion_note, progress, progress_done};
use crate::output::files::{Header, write_table};
use crate::simulation::continuation::{Settings, follow_from_rest};
use crate::simulation::floquet::shooting::SHOOTING_TOLERANCES;

pub fn run(o: ContinueOptions) -> anyhow::Result<()> {
    print_conversion_note(&o.conversion_note, o.json);
    let make = |p: f64| o.parameter.model_at(&o.vehicle, &o.friction, p);
    let settings = Settings::for_span((o.to - o.from).abs());
    let start = std::time::Instant::now();
    progress(&format!(
        "continue: following the branch in {} from {} to {}",
        o.parameter.name(),
        o.from,
        o.to
    ));
    let branch =
        follow_from_rest(&make, o.parameter, o.from, o.to, settings).map_err(anyhow::Error::msg)?;
    progress_done();
    let mut inputs =
        crate::output::inputs::run_inputs(&o.vehicle, Some(&o.friction), Some(SHOOTING_TOLERANCES));
    inputs["continuation"] =
        crate::output::inputs::continuation_inputs(o.parameter, o.from, o.to, &branch.settings);
    write_table(
        &o.csv,
        &crate::output::tables::branch(o.parameter),
        &branch.points,
        Header::Written,
        inputs.clone(),
    )?;
    if let Some(path) = &o.plot {
        let drawn = [crate::figures::continuation::Drawn {
            name: o.friction.normal_forces.name(),
            branch: &branch,
            color: crate::figures::plot::PALETTE[0],
        }];
        let panels = crate::figures::continuation::branch_panels(&drawn, o.parameter);
        let subtitle = header(&o, None).lines().collect::<Vec<_>>().join("; ");
        crate::figures::render::write_picture(path, (1000, 1500), &subtitle, |area| {
            crate::figures::plot::draw(area, 3, 1, &panels)
        })?;
    }
    if o.json {
        let mut value = serde_json::to_value(&branch)?;
        value["parameters"] = inputs;
        println!("{}", crate::output::json(&value)?);
    } else {
        print!("{}", header(&o, Some(SHOOTING_TOLERANCES)));
        print!("{}", crate::output::text::branch_text(o.parameter, &branch));
        println!(
            "{} points in {:.2} s; wrote {}{}",
            branch.points.len(),
            start.elapsed().as_secs_f64(),
            o.csv.display(),
            o.plot
                .as_ref()
                .map_or(String::new(), |p| format!(" and {}", p.display()))
        );
    }
    Ok(())
}

fn header(
    o: &ContinueOptions,
    tolerances: Option<crate::simulation::integrator::Tolerances>,
) -> String {
    crate::output::text::continuation_header(
        &o.vehicle,
        &o.friction,
        tolerances,
        o.parameter,
        [o.from, o.to],
    )
}
