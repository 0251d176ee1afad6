//! The hybrid model's steady periodic motion as text: the periodic report, its stability and
//! the seeded starts' motions (`twistcar periodic`).

pub fn periodic_text(r: &crate::simulation::periodic::PeriodicReport) -> String {
    let f = &r.fraction;
    format!(
        "Steady periodic motion at omega = {} rad/s (psi = l1 omega^2/(mu g) = {:.4}){}\n\
         skid states (fraction of the period): no skid {:.4}, rear skids {:.4}, front skids {:.4}, both skid {:.4}\n\
         Delta theta = {:.3} deg\n\
         displacement per cycle S = {:.6} m, mean speed v = S/t_p = {:.6} m/s\n\
         input work per cycle W = {:.6} J, dissipation {:.6} J, cost of transport W/|S| = {:.6} J/m\n\
         periods to converge {}, skid-state switches {}, rear wheel lifted {:.1}% of the period (flat model: a negative normal force, which depends on phi only, so the same at every omega)\n\
         friction bound, largest |lambda|/(mu N) while sticking in the steady period: rear {}, front {}\n\
         checks: energy residual {:.2e}, half-period antisymmetry residual {:.2e}\n",
        r.omega,
        r.psi,
        if r.converged { "" } else { " (NOT converged)" },
        f.no_skid,
        f.rear_skid,
        f.front_skid,
        f.both_skid,
        r.delta_theta_deg,
        r.distance_per_cycle,
        r.mean_speed,
        r.work_per_cycle,
        r.dissipation,
        r.cot,
        r.periods_to_converge
            .map_or("none (not converged)".to_string(), |k| k.to_string()),
        r.events,
        100.0 * r.lifted_fraction,
        friction_ratio_text(r.friction_ratio[0]),
        friction_ratio_text(r.friction_ratio[1]),
        r.energy_residual,
        r.antisymmetry_residual
    )
}

fn friction_ratio_text(ratio: Option<f64>) -> String {
    ratio.map_or("never sticks".into(), |x| format!("{x:.9}"))
}

/// The distinct steady motions of `periodic --starts`.
pub fn motions_text(m: &crate::simulation::starts::Motions) -> String {
    let mut out = format!(
        "Starts: rest and {} seeded initial velocities (seed {}): {} distinct steady motion{}\n",
        m.starts - 1,
        m.seed,
        m.motions.len(),
        if m.motions.len() == 1 { "" } else { "s" }
    );
    for (i, motion) in m.motions.iter().enumerate() {
        out += &format!(
            "  motion {}: {} of {} starts{}: S = {:.9} m, skid states in order {}\n",
            i + 1,
            motion.starts.len(),
            m.starts,
            if motion.starts.contains(&0) {
                " (rest among them)"
            } else {
                ""
            },
            motion.distance_per_cycle,
            motion.sequence.join(" -> ")
        );
    }
    if !m.not_converged.is_empty() {
        out += &format!("  not converged: starts {:?}\n", m.not_converged);
    }
    for (i, e) in &m.failed {
        out += &format!("  start {i} failed: {e}\n");
    }
    out
}

/// The stability block of `periodic`: the orbit found by shooting and its Floquet multipliers.
pub fn stability_text(orbit: &crate::simulation::floquet::shooting::OrbitOutcome) -> String {
    use crate::simulation::floquet::body_frame::Verdict;
    use crate::simulation::floquet::shooting::OrbitOutcome;
    let o = match orbit {
        OrbitOutcome::Found(o) => o,
        OrbitOutcome::Failed { error } => return format!("stability: not computed ({error})\n"),
    };
    let s = &o.stability;
    let mut out = format!(
        "stability (Floquet multipliers of the map (v_x, v_y, theta') at t = 0 -> t = t_p; the SE(2) directions are factored out and the forced system has no time-direction multiplier):\n\
         \x20 periodic orbit by shooting: {} Newton steps, residual {:.1e} (relative), (v_x, v_y, theta') = ({:.9}, {:.9}, {:.9})\n",
        o.newton_steps, o.residual, o.state[0], o.state[1], o.state[2]
    );
    for (i, m) in s.multipliers.iter().enumerate() {
        out += &format!(
            "  multiplier {} = {} {}i, modulus {:.9}\n",
            i + 1,
            super::fixed(m.re, 9),
            super::fixed_signed(m.im, 9),
            m.modulus
        );
    }
    if s.collapsed > 0 {
        out += &format!(
            "  {} direction(s) collapsed (multiplier 0): the skid state at t = 0 is {}, and a perturbation across a sticking axle's constraint is stopped at once\n",
            s.collapsed, s.section_mode
        );
    }
    let smallest = s
        .crossings
        .iter()
        .map(|c| c.transversality.abs())
        .fold(f64::INFINITY, f64::min);
    out += &format!(
        "  {} switches per period{}\n",
        s.crossings.len(),
        if s.crossings.is_empty() {
            String::new()
        } else {
            format!(", smallest transversality |dg/dt|/omega = {smallest:.3e}")
        }
    );
    out += &match s.verdict {
        Verdict::Stable => format!(
            "  verdict: stable, largest multiplier modulus = {:.6} (perturbations shrink by that factor per period, rate {:.4} 1/s)\n",
            s.largest_modulus, s.growth_rate
        ),
        Verdict::Unstable => format!(
            "  verdict: unstable, largest multiplier modulus = {:.6} (perturbations grow by that factor per period, rate {:.4} 1/s)\n",
            s.largest_modulus, s.growth_rate
        ),
        Verdict::Neutral => format!(
            "  verdict: undecided, largest |mu| = {:.9} is within {:e} of 1\n",
            s.largest_modulus,
            crate::simulation::floquet::body_frame::NEUTRAL_BAND
        ),
    };
    out
}

/// One line per ranged axis of a sweep's grid: its range, and which of its values the rows of
/// `points` (a shard's, or all) hold, since the header's vehicle and contact lines show only
/// the grid's first.
pub fn grid_lines(
    request: &crate::results::sweep::SweepRequest,
    points: &[(usize, f64)],
) -> String {
    let mut text = String::new();
    for (i, axis) in request.axes.iter().enumerate() {
        let mut here: Vec<f64> = points.iter().map(|p| request.lines[p.0][i]).collect();
        here.dedup();
        let first = super::human(axis.values[0]);
        let held = if here.len() == axis.values.len() {
            "all in these rows".to_string()
        } else {
            let values: Vec<String> = here.iter().map(|&v| super::human(v)).collect();
            format!(
                "this shard's rows hold {} = {}",
                axis.name,
                values.join(", ")
            )
        };
        text += &format!(
            "grid: {} = {} .. {} ({} values, {held}; the lines above show {} = {first}, the grid's first)\n",
            axis.name,
            first,
            super::human(*axis.values.last().expect("an axis has values")),
            axis.values.len(),
            axis.name,
        );
    }
    text
}
