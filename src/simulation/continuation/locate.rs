//! Detection and location of the bifurcations between two accepted points of a branch.

use super::corrector::{BranchState, arclength_step};
use super::cycles::{canonical_cycle, mode_cycle};
use crate::simulation::floquet::body_frame::PoincareImage;
use crate::simulation::floquet::shooting::{
    FixedPoint, PeriodicOrbit, ShootingError, shoot, solve,
};
use crate::simulation::hybrid::HybridModel;
use nalgebra::SMatrix;

#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum BifurcationKind {
    /// The skid-state sequence of the period changes: a stick or skid interval is born or dies.
    Grazing,
    /// The branch turns back in the parameter.
    Fold,
    /// A real multiplier crosses the unit circle at -1.
    PeriodDoubling,
    /// A real multiplier crosses at +1.
    MultiplierOne,
    /// A complex pair crosses the unit circle.
    NeimarkSacker,
}

impl BifurcationKind {
    pub fn name(self) -> &'static str {
        match self {
            BifurcationKind::Grazing => "grazing",
            BifurcationKind::Fold => "fold",
            BifurcationKind::PeriodDoubling => "period doubling",
            BifurcationKind::MultiplierOne => "multiplier +1",
            BifurcationKind::NeimarkSacker => "Neimark-Sacker",
        }
    }
}

/// A located bifurcation.
#[derive(Clone, Debug, serde::Serialize)]
pub struct Bifurcation {
    pub kind: BifurcationKind,
    /// The middle of the final bracket.
    pub parameter: f64,
    pub bracket: [f64; 2],
    /// Whether the bracket reached the location tolerance.
    pub located: bool,
    /// The skid-state sequences (canonical cycles) on either side.
    pub sequence_before: String,
    pub sequence_after: String,
    /// The largest multiplier modulus on either side of the final bracket.
    pub largest_modulus: [f64; 2],
    /// The kind of crossing the largest multiplier makes past the bracket: real positive
    /// (multiplier-one), real negative (period-doubling) or complex (neimark-sacker).
    pub crossing: BifurcationKind,
    /// Why the location stopped short, if it did.
    pub note: Option<String>,
}

type Make<'a> = &'a (dyn Fn(f64) -> HybridModel + Sync);

fn cycle_text(image: &PoincareImage, period: f64) -> String {
    canonical_cycle(&mode_cycle(image, period)).join(" > ")
}

/// One side of a bracket in the parameter.
#[derive(Clone)]
struct Side {
    p: f64,
    state: [f64; 3],
    orbit_cycle: String,
    largest: f64,
    /// The kind of crossing the largest multiplier would make.
    crossing: BifurcationKind,
    /// The monodromy in z; from a neighbour where `exact` is false.
    monodromy: SMatrix<f64, 3, 3>,
    exact: bool,
}

impl Side {
    fn of(p: f64, orbit: &PeriodicOrbit) -> Self {
        Side {
            p,
            state: orbit.state,
            orbit_cycle: cycle_text(&orbit.image, std::f64::consts::TAU / orbit.report.omega),
            largest: orbit.stability.largest_modulus,
            crossing: crossing_kind(orbit),
            monodromy: orbit.stability.matrix(),
            exact: true,
        }
    }

    /// A side found by the chord method from `near`, whose stability it keeps for now.
    fn near(p: f64, fixed: &FixedPoint, period: f64, near: &Side) -> Self {
        Side {
            p,
            state: fixed.state,
            orbit_cycle: cycle_text(&fixed.image, period),
            exact: false,
            ..near.clone()
        }
    }
}

/// The side with its own stability (shooting from its state).
fn exact(make: Make, side: Side) -> Result<Side, ShootingError> {
    if side.exact {
        return Ok(side);
    }
    Ok(Side::of(side.p, &shoot(&make(side.p), &side.state)?))
}

/// Bisection in p between two sides that differ (`same_as_lo` says on which side a midpoint
/// falls). Each midpoint is corrected at fixed p from the interpolated state: by the chord
/// method with lo's monodromy where only the skid sequence is compared (`with_stability`
/// false), else by shooting. If a midpoint fails, points at 0.3 and 0.7 of the bracket are
/// tried before giving up. Returns the event and the final bracket's far side.
fn bisect(
    make: Make,
    mut lo: Side,
    mut hi: Side,
    tolerance: f64,
    kind: BifurcationKind,
    with_stability: bool,
    same_as_lo: &dyn Fn(&Side, &Side) -> bool,
) -> (Bifurcation, Side) {
    let mut note = None;
    'bracket: while (hi.p - lo.p).abs() > tolerance {
        let mut failure = String::new();
        for w in [0.5, 0.3, 0.7] {
            let p = lo.p + w * (hi.p - lo.p);
            let model = make(p);
            let guess = [0, 1, 2].map(|i| (1.0 - w) * lo.state[i] + w * hi.state[i]);
            let mid = if with_stability {
                shoot(&model, &guess).map(|orbit| Side::of(p, &orbit))
            } else {
                solve(&model, &guess, Some(&lo.monodromy))
                    .map(|f| Side::near(p, &f, model.vehicle.steering.period(), &lo))
            };
            match mid {
                Ok(mid) => {
                    if same_as_lo(&lo, &mid) {
                        lo = mid;
                    } else {
                        hi = mid;
                    }
                    continue 'bracket;
                }
                Err(e) => failure = format!("at p = {p:.12}: {e}"),
            }
        }
        note = Some(format!(
            "the bracket could not be narrowed further: {failure}"
        ));
        break;
    }
    let refreshed = exact(make, lo.clone()).and_then(|l| Ok((l, exact(make, hi.clone())?)));
    if let Ok((l, h)) = refreshed {
        (lo, hi) = (l, h);
    }
    let event = Bifurcation {
        kind,
        parameter: 0.5 * (lo.p + hi.p),
        bracket: [lo.p.min(hi.p), lo.p.max(hi.p)],
        located: note.is_none() && (hi.p - lo.p).abs() <= tolerance,
        sequence_before: lo.orbit_cycle.clone(),
        sequence_after: hi.orbit_cycle.clone(),
        largest_modulus: [lo.largest, hi.largest],
        crossing: hi.crossing,
        note,
    };
    (event, hi)
}

/// The kind of the largest multiplier's crossing of the unit circle at an orbit.
fn crossing_kind(orbit: &PeriodicOrbit) -> BifurcationKind {
    match orbit.stability.multipliers.first() {
        Some(m) if m.im.abs() > 1e-6 * m.modulus => BifurcationKind::NeimarkSacker,
        Some(m) if m.re < 0.0 => BifurcationKind::PeriodDoubling,
        _ => BifurcationKind::MultiplierOne,
    }
}

/// The bifurcations between the accepted points a and b (b reached from a by a step h along
/// a's tangent).
pub fn between(
    make: Make,
    a: &BranchState,
    b: &BranchState,
    h: f64,
    tolerance: f64,
) -> Vec<Bifurcation> {
    let mut found = vec![];
    let fold = a.tangent_parameter() * b.tangent_parameter() < 0.0;
    if fold {
        found.push(locate_fold(make, a, b, h, tolerance));
    }
    let (first, last) = (
        Side::of(a.parameter, &a.orbit),
        Side::of(b.parameter, &b.orbit),
    );
    // each change of the sequence in turn: bisection finds one, and its far side may still
    // differ from b's (more than one change in the step), and so on
    let mut lo = first.clone();
    while lo.orbit_cycle != last.orbit_cycle {
        // across a fold p is no coordinate of the branch: the step's ends are the bracket
        let width = if fold { f64::INFINITY } else { tolerance };
        let (mut event, far) = bisect(
            make,
            lo,
            last.clone(),
            width,
            BifurcationKind::Grazing,
            false,
            &|lo, mid| lo.orbit_cycle == mid.orbit_cycle,
        );
        if fold {
            event.located = false;
            event.note = Some("a fold lies in the same step: not bisected in p".into());
        }
        found.push(event);
        if fold {
            break;
        }
        lo = far;
    }
    if (first.largest - 1.0) * (last.largest - 1.0) < 0.0 && !fold {
        let outside = |s: &Side| s.largest > 1.0;
        let (mut event, _) = bisect(
            make,
            first,
            last,
            tolerance,
            BifurcationKind::MultiplierOne,
            true,
            &|lo, mid| outside(lo) == outside(mid),
        );
        event.kind = event.crossing;
        found.push(event);
    }
    found
}

/// A fold between a and b: bisection on the arclength from a, on the sign of dp/ds.
fn locate_fold(
    make: Make,
    a: &BranchState,
    b: &BranchState,
    h: f64,
    tolerance: f64,
) -> Bifurcation {
    let sign_a = a.tangent_parameter().signum();
    let (mut lo, mut hi) = (0.0, h);
    let (mut p_lo, mut p_hi) = (a.parameter, b.parameter);
    let mut note = None;
    for _ in 0..60 {
        if (p_hi - p_lo).abs() <= tolerance {
            break;
        }
        let mid = 0.5 * (lo + hi);
        match arclength_step(make, a, mid) {
            Ok(c) => {
                if c.state.tangent_parameter().signum() == sign_a {
                    (lo, p_lo) = (mid, c.state.parameter);
                } else {
                    (hi, p_hi) = (mid, c.state.parameter);
                }
            }
            Err(e) => {
                note = Some(format!("the corrector failed inside the step: {e}"));
                break;
            }
        }
    }
    let cycle = cycle_text(&a.orbit.image, std::f64::consts::TAU / a.orbit.report.omega);
    Bifurcation {
        kind: BifurcationKind::Fold,
        parameter: 0.5 * (p_lo + p_hi),
        bracket: [p_lo.min(p_hi), p_lo.max(p_hi)],
        located: note.is_none() && (p_hi - p_lo).abs() <= tolerance,
        sequence_before: cycle.clone(),
        sequence_after: cycle,
        largest_modulus: [
            a.orbit.stability.largest_modulus,
            b.orbit.stability.largest_modulus,
        ],
        crossing: crossing_kind(&b.orbit),
        note,
    }
}
