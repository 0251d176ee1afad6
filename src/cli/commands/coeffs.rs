//! `twistcar coeffs`: the expansion coefficients of Table 1 and eqs (20)-(21) for one vehicle.

use super::super::options::CoeffsOptions;
use crate::results::series::{CoefficientsResult, SI_MEANING};

pub fn run(o: CoeffsOptions) -> anyhow::Result<()> {
    let r = CoefficientsResult::compute(&o.parameters, o.phi0, o.physical, o.order)?;
    if o.json {
        println!("{}", crate::output::json(&r)?);
        return Ok(());
    }
    if o.latex {
        print!(
            "{}",
            crate::output::latex::coefficient_report(o.phi0, &r, &o.only)
        );
        return Ok(());
    }
    if let Some(v) = &r.parameters_si {
        println!("vehicle: {}", crate::output::text::vehicle_si(v));
    }
    print!("{}", crate::output::text::coefficient_table(o.phi0, &r));
    if let (Some(v), Some(si)) = (&r.parameters_si, &r.si) {
        println!(
            "\nin SI for l1 = {} m ({SI_MEANING}):",
            crate::output::text::human(v.l1)
        );
        for (name, value) in si.list() {
            println!("{name:<10} {value:>21.15e} m");
        }
    }
    if let Some(series) = &r.series {
        println!(
            "series of the exact mean acceleration (Cauchy integral over |eps| = {:.4}):",
            series.circle
        );
        println!(
            "{:>6} {:>24} {:>9} {:>24} {:>9}",
            "order", "of v", "error", "of v1", "error"
        );
        let mark = |t: &crate::results::series::Term| if t.resolved { ' ' } else { '*' };
        for (a, b) in series.v.iter().zip(&series.v1) {
            println!(
                "{:>6} {:>24.15e} {:>9.1e}{} {:>23.15e} {:>9.1e}{}",
                a.order,
                a.a,
                a.error,
                mark(a),
                b.a,
                b.error,
                mark(b)
            );
        }
        if series.v.iter().chain(&series.v1).any(|t| !t.resolved) {
            println!(
                "* unresolved: the error estimate exceeds a tenth of the value (not known to one digit)"
            );
        }
    }
    Ok(())
}
