//! Text reports of computed results, as `twistcar` prints them and `figures/` stores them:
//! the coefficient table (asymptotics), the verify and errata reports (cross-checks) and the
//! periodic-motion report (simulation). Takes the result structs; gives plain text.

mod branch;
mod direction;
mod periodic;
mod run;
pub use branch::{branch_text, continuation_header};
pub use direction::{direction_intervals, directions, reversal_title};
pub use periodic::{grid_lines, motions_text, periodic_text, stability_text};
pub use run::run_text;

use crate::crosscheck::errata::{Entry, Status};
use crate::params::{Nondimensional, Phi0};

/// `x` to `digits` decimals, without the minus sign of a number that rounds to zero (no
/// "-0.000").
pub fn fixed(x: f64, digits: usize) -> String {
    let text = format!("{x:.digits$}");
    match text.strip_prefix('-') {
        Some(magnitude) if magnitude.chars().all(|c| c == '0' || c == '.') => magnitude.to_string(),
        _ => text,
    }
}

/// As [`fixed`], with a sign always (`+0.000` for a number that rounds to zero).
pub fn fixed_signed(x: f64, digits: usize) -> String {
    let text = fixed(x, digits);
    if text.starts_with('-') {
        text
    } else {
        format!("+{text}")
    }
}

/// `verify`'s last line: passed or failed, with what was measured.
pub fn verify_verdict(
    off: &[String],
    (measured, unresolved): (usize, usize),
    tolerance: f64,
) -> String {
    let counted = format!("{measured} slopes measured, {unresolved} not resolved");
    if measured == 0 {
        format!("verdict: undecided: no error slope could be measured ({counted})")
    } else if off.is_empty() {
        format!(
            "verdict: passed: every measured error slope is within {tolerance} of its predicted order + 2 ({counted})"
        )
    } else {
        format!(
            "verdict: FAILED: {} of the slopes are off by more than {tolerance} ({counted}): {}",
            off.len(),
            off.join("; ")
        )
    }
}

/// The nondimensional parameters of eq (10) in one line, rounded for people ([`human`]).
pub fn parameters_line(p: &Nondimensional) -> String {
    crate::params::Nondimensional::NAMES
        .iter()
        .zip(p.values())
        .map(|(name, v)| format!("{name} = {}", human(v)))
        .collect::<Vec<_>>()
        .join(", ")
}

pub fn coefficient_table(phi0: Phi0, r: &crate::results::series::CoefficientsResult) -> String {
    let (p, c) = (&r.parameters, &r.coefficients);
    let mut s = format!(
        "Twistcar expansion about phi0 = {phi0}, phi = phi0 + eps sin t from rest\n\
         {}\n\n\
         {:<8} {:>22}  meaning\n",
        parameters_line(p),
        "name",
        "value"
    );
    let rows = [
        (
            "a2",
            c.a2,
            "v2 = a2 t + b2 sin 2t: mean acceleration of v at eps^2",
        ),
        ("b2", c.b2, "sin(2t) coefficient of v2"),
        ("a4", c.a4, "mean acceleration of v at eps^4"),
        ("b4", c.b4, "sin(2t) coefficient of v4"),
        ("d4", c.d4, "t cos(2t) coefficient of v4"),
        (
            "v1_a2",
            c.v1_a2,
            "mean acceleration of the forward speed v1 at eps^2",
        ),
        (
            "v1_a4",
            c.v1_a4,
            "mean acceleration of the forward speed v1 at eps^4",
        ),
        ("a6", c.a6, "mean acceleration of v at eps^6"),
        (
            "v1_a6",
            c.v1_a6,
            "mean acceleration of the forward speed v1 at eps^6",
        ),
    ];
    for (name, value, meaning) in rows {
        s += &format!("{name:<8} {value:>22.15e}  {meaning}\n");
    }
    s += "\n";
    for (name, eps0, caveat) in [
        ("v", r.eps0, &r.eps0_caveat),
        ("v1", r.v1_eps0, &r.v1_eps0_caveat),
    ] {
        let prefix = if name == "v" { "" } else { "v1_" };
        s += &match (eps0, caveat) {
            (Some(e0), None) => format!(
                "{prefix}a2 {prefix}a4 < 0: by the 4th-order series the direction of {name} reverses at eps0 = sqrt(|{prefix}a2/{prefix}a4|) = {e0:.6}\n"
            ),
            (Some(e0), Some(why)) => format!(
                "{prefix}a2 {prefix}a4 < 0: the 4th-order series of {name} changes sign at eps0 = {e0:.6}: MEANINGLESS, {why}; the exact sign changes: `twistcar reversal`\n"
            ),
            (None, _) => format!(
                "{prefix}a2 {prefix}a4 >= 0: no amplitude-dependent reversal of {name} by the 4th-order series\n"
            ),
        };
    }
    s += &format!(
        "(the series' radius of convergence in eps: {:.6})\n",
        r.radius_of_convergence
    );
    s += "\nv: constraint-free velocity of eq (13); units of l1 omega, time in 1/omega.\n";
    s += crate::asymptotics::MEAN_ACCELERATION;
    s += "\n";
    s
}

pub fn errata_text(entries: &[Entry]) -> String {
    let mut s = String::from(
        "Errata report: printed formulas of the Twistcar paper against the derivation\n",
    );
    let count = |status: Status| entries.iter().filter(|e| e.status == status).count();
    s += &format!(
        "{} formulas checked: {} disagree, {} unresolved, {} agree\n",
        entries.len(),
        count(Status::Disagrees),
        count(Status::Unresolved),
        count(Status::Agrees)
    );
    for e in entries {
        let word = match e.status {
            Status::Agrees => "agrees",
            Status::Disagrees => "DISAGREES",
            Status::Unresolved => "UNRESOLVED (the numerical evidence does not settle it)",
        };
        s += &format!(
            "\n[{}] {word}\n  printed:  {}\n  derived:  {}\n  evidence: {}\n",
            e.id, e.printed, e.derived, e.evidence
        );
    }
    s
}

pub fn verify_text(r: &crate::crosscheck::verify::VerifyReport) -> String {
    let mut s = format!(
        "Series against simulation about phi0 = {} ({})\n",
        r.phi0_label, r.definition
    );
    for (name, c) in [
        ("v (constraint-free velocity, eq 13)", &r.v),
        ("v1 (rear-axle forward speed)", &r.v1),
    ] {
        s += &format!(
            "\n{name}\n{:>8} {:>16} {:>16} {:>12} {:>12}\n",
            "eps", "a_bar (sim)", "a2e2+a4e4", "err2", "err4"
        );
        for i in 0..c.eps.len() {
            s += &format!(
                "{:>8} {:>16.9e} {:>16.9e} {:>12.3e} {:>12.3e}\n",
                c.eps[i], c.abar[i], c.series4[i], c.err2[i], c.err4[i]
            );
        }
        s += &format!(
            "log-log slopes at the two smallest amplitudes: err2 {:.3} (expected 4), err4 {:.3} (expected 6); shown, the check below judges\n",
            c.slope2, c.slope4
        );
        s += &format!(
            "\nthe series truncated at order 2k against the exact formula (exact - series):\n{:>8} {:>16}",
            "eps", "a_bar (exact)"
        );
        for o in &c.orders {
            s += &format!(" {:>12}", format!("order {}", o.order));
        }
        s += "\n";
        for i in 0..c.eps.len() {
            s += &format!("{:>8} {:>16.9e}", c.eps[i], c.exact[i]);
            for o in &c.orders {
                s += &format!(" {:>12.3e}", o.error_vs_exact[i]);
            }
            s += "\n";
        }
        let shown =
            |slope: Option<f64>| slope.map_or("not resolved".to_string(), |x| format!("{x:.3}"));
        for o in &c.orders {
            s += &format!(
                "order {}: slope against exact {}, against simulation {} (expected {}; a{} by {})\n",
                o.order,
                shown(o.slope_vs_exact),
                shown(o.slope_vs_simulation),
                o.expected_slope,
                o.order,
                o.coefficient_source
            );
        }
    }
    s += &format!(
        "\nfriction the no-skid motion needs over the simulated periods, mu = K l1 omega^2 / g (full DAE): {}\n",
        r.v.eps
            .iter()
            .zip(&r.friction_per_l1_omega2_over_g)
            .map(|(e, k)| format!(
                "K = {} at eps = {e}",
                k.map_or(
                    "undefined (an axle would tip or the run failed)".to_string(),
                    |k| format!("{k:.3e}")
                )
            ))
            .collect::<Vec<_>>()
            .join(", ")
    );
    s += &format!(
        "(a slope uses the two smallest amplitudes whose error is {} times the reference's own error and in its asymptotic regime, |a_(n+4)| eps^2 <= {} |a_(n+2)|; 'not resolved' where fewer than two are)\n",
        crate::crosscheck::verify::RESOLUTION,
        crate::crosscheck::verify::REGIME
    );
    s
}

/// The steering centre for people: `0`, `pi`, or the angle rounded (rad).
pub fn phi0_label(phi0: f64) -> String {
    if phi0 == std::f64::consts::PI {
        "pi".into()
    } else {
        human(phi0)
    }
}

/// A number for people: rounded to 10 significant digits, then in its shortest form
/// (`0.375`, not `0.37499999999999994`). JSON keeps the exact value.
pub fn human(x: f64) -> String {
    format!("{x:.9e}")
        .parse::<f64>()
        .map_or_else(|_| x.to_string(), |r| r.to_string())
}

/// The short text header of a run: the vehicle (SI and eq 10), the input, the contact model and
/// the tolerances, rounded for people.
pub const LINKS_FOLD: &str = "phi(t) passes 0 (mod 2 pi), where the links lie over each other (the front axle back along the rear link; phi = pi is straight); the model has no contact between the links and lets them pass";

/// A dimensional vehicle in one line, rounded for people ([`human`]).
pub fn vehicle_si(p: &crate::params::Physical) -> String {
    vehicle_with(p, human, &[])
}

/// A dimensional vehicle in one line, each value through `number`, the `omitted` ones left out.
pub fn vehicle_with(
    p: &crate::params::Physical,
    number: impl Fn(f64) -> String,
    omitted: &[&str],
) -> String {
    [
        ("l1", p.l1, "m"),
        ("l2", p.l2, "m"),
        ("b1", p.b1, "m"),
        ("b2", p.b2, "m"),
        ("m1", p.m1, "kg"),
        ("m2", p.m2, "kg"),
        ("J1", p.j1, "kg m^2"),
        ("J2", p.j2, "kg m^2"),
    ]
    .iter()
    .filter(|(name, _, _)| !omitted.contains(name))
    .map(|(name, v, unit)| format!("{name} = {} {unit}", number(*v)))
    .collect::<Vec<_>>()
    .join(", ")
}

/// The rolling resistance, SI and nondimensional, as one line.
pub fn rolling_line(r: &crate::params::Rolling, p: &crate::params::Physical, omega: f64) -> String {
    let n = r.nondimensional(p, omega);
    let h = human;
    format!(
        "rolling resistance: k1 = {} N s/m, k2 = {} N s/m, half-tracks d1 = {} m, d2 = {} m (rho1 = {}, rho2 = {}, delta1 = {}, delta2 = {})\n",
        h(r.k1),
        h(r.k2),
        h(r.d1),
        h(r.d2),
        h(n.rho1),
        h(n.rho2),
        h(n.delta1),
        h(n.delta2)
    )
}

pub fn run_header(
    vehicle: &crate::simulation::noskid::Vehicle,
    friction: Option<&crate::simulation::hybrid::Friction>,
    tolerances: Option<crate::simulation::integrator::Tolerances>,
) -> String {
    let (p, n, s) = (&vehicle.p, vehicle.p.nondimensional(), &vehicle.steering);
    let h = human;
    let mut text = format!(
        "vehicle: {}\n\
         eq (10): alpha = {}, beta1 = {}, beta2 = {}, eta1 = {}, eta2 = {}, kappa = {}\n\
         input: phi = {} + {} {}({} t) rad, omega = {} rad/s\n",
        vehicle_si(p),
        h(n.alpha),
        h(n.beta1),
        h(n.beta2),
        h(n.eta1),
        h(n.eta2),
        h(n.kappa),
        phi0_label(s.phi0),
        h(s.eps),
        match s.phase {
            crate::simulation::input::Phase::Sin => "sin",
            crate::simulation::input::Phase::Cos => "cos",
        },
        h(s.omega),
        h(s.omega),
    );
    if s.links_fold() {
        text += &format!("  note: {LINKS_FOLD}\n");
    }
    if !vehicle.rolling.is_none() {
        text += &rolling_line(&vehicle.rolling, p, s.omega);
    }
    if let Some(f) = friction {
        text += &format!(
            "contact: mu = {}, d = {} m, g = {} m/s^2, normal forces: {}\n",
            h(f.mu),
            h(f.d),
            h(f.gravity),
            f.normal_forces.name()
        );
    }
    if let Some(t) = tolerances {
        text += &format!("tolerances: rtol = {:e}, atol = {:e}\n", t.rtol, t.atol);
    }
    text
}

/// The steering input's line with omega left open (a sweep or a continuation sets it).
pub fn input_without_omega(s: &crate::simulation::input::Steering) -> String {
    format!(
        "input: phi = {} + {} {}(omega t) rad",
        phi0_label(s.phi0),
        human(s.eps),
        match s.phase {
            crate::simulation::input::Phase::Sin => "sin",
            crate::simulation::input::Phase::Cos => "cos",
        }
    )
}

/// `twistcar steady`'s report.
pub fn steady_text(r: &crate::results::rolling::SteadyReport) -> String {
    let m = &r.motion;
    let mut text = format!(
        "direction of travel: moves {} (the sign of the steady <v1>)\n\
         steady motion (exact: one quadrature per period, {} nodes, error estimate {:.1e} of l1 omega)\n\
         mean forward speed <v1> = {:.9} m/s ({:.9} l1 omega); <v> = {:.9} l1 omega\n\
         Floquet multiplier per period exp(-int c dt) = {:.9e} (mean drag rate <c> = {:.9} omega)\n\
         settles (a deviation shrinks by {:.0e}) in {:.6} s = {:.3} periods\n",
        r.direction.words(),
        m.nodes,
        m.error,
        r.mean_v1_si,
        m.mean_v1,
        m.mean_v,
        m.multiplier,
        m.mean_drag,
        crate::asymptotics::steady::SETTLE_FACTOR,
        r.settle_time_s,
        r.settle_periods,
    );
    match &r.series {
        Some(s) => {
            text += &format!(
                "series about phi0 = {}: <v1> = V2 eps^2 + O(eps^4), V2 = {:.9} (of v: {:.9}), V2 eps^2 = {:.9} m/s\n",
                s.phi0, s.v1_v2, s.v2, s.mean_v1_si
            )
        }
        None => text += "series: only about phi0 = 0 or pi\n",
    }
    text
}

#[cfg(test)]
mod tests {
    #[test]
    fn a_number_that_rounds_to_zero_has_no_minus_sign() {
        assert_eq!(super::fixed(-1e-12, 9), "0.000000000");
        assert_eq!(super::fixed(-0.0, 3), "0.000");
        assert_eq!(super::fixed(-0.25, 2), "-0.25");
        assert_eq!(super::fixed_signed(-1e-12, 3), "+0.000");
        assert_eq!(super::fixed_signed(0.5, 1), "+0.5");
        assert_eq!(super::fixed_signed(-0.5, 1), "-0.5");
    }

    use super::*;

    #[test]
    fn an_unresolved_entry_is_printed_as_unresolved() {
        let entry = |id, status| Entry {
            id,
            status,
            printed: String::new(),
            derived: String::new(),
            evidence: String::new(),
        };
        let text = errata_text(&[
            entry("a", Status::Unresolved),
            entry("b", Status::Disagrees),
            entry("c", Status::Agrees),
        ]);
        assert!(text.contains("3 formulas checked: 1 disagree, 1 unresolved, 1 agree"));
        assert!(text.contains("[a] UNRESOLVED"));
        assert!(text.contains("[b] DISAGREES") && text.contains("[c] agrees"));
    }
}
