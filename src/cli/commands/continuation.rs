//! `twistcar continue`: the branch of steady periodic motions followed in a parameter, with
//! its Floquet multipliers and located bifurcations, as text or JSON, a CSV with its sidecar,
//! and optionally the bifurcation diagram.

use super::super::options::ContinueOptions;
use super::terminal::{print_conversion_note, progress, progress_done};
use crate::output::files::{Header, write_table};
use crate::results::Tolerances;
use crate::results::branch::{SHOOTING_TOLERANCES, follow};

pub fn run(o: ContinueOptions) -> anyhow::Result<()> {
    print_conversion_note(&o.conversion_note, o.json);
    let r = o.request;
    let start = std::time::Instant::now();
    progress(&format!(
        "continue: following the branch in {} from {} to {}",
        o.request.parameter.name(),
        o.request.from,
        o.request.to
    ));
    let branch = follow(&r).map_err(anyhow::Error::msg)?;
    progress_done();
    let inputs = crate::output::inputs::branch_inputs(&r, &branch.settings);
    write_table(
        &o.csv,
        &crate::output::tables::branch(o.request.parameter),
        &branch.points,
        Header::Written,
        inputs.clone(),
    )?;
    if let Some(path) = &o.plot {
        let drawn = [crate::figures::continuation::Drawn {
            name: o.request.friction.normal_forces.name(),
            branch: &branch,
            color: crate::figures::plot::PALETTE[0],
        }];
        let panels = crate::figures::continuation::branch_panels(&drawn, o.request.parameter);
        let subtitle = header(&o, None).lines().collect::<Vec<_>>().join("; ");
        crate::figures::render::write_picture(path, (1000, 1500), &subtitle, |area| {
            crate::figures::plot::draw(area, 3, 1, &panels)
        })?;
    }
    if o.json {
        let value = crate::output::inputs::WithParameters {
            result: &branch,
            parameters: inputs,
        };
        println!("{}", crate::output::json(&value)?);
    } else {
        print!("{}", header(&o, Some(SHOOTING_TOLERANCES)));
        print!(
            "{}",
            crate::output::text::branch_text(o.request.parameter, &branch)
        );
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

fn header(o: &ContinueOptions, tolerances: Option<Tolerances>) -> String {
    crate::output::text::continuation_header(
        &o.request.vehicle,
        &o.request.friction,
        tolerances,
        o.request.parameter,
        [o.request.from, o.request.to],
    )
}
