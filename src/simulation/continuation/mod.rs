//! Branches of periodic motions of the hybrid model followed in a scalar parameter (omega, mu,
//! eps or d) by pseudo-arclength continuation, with the bifurcations along them located.
//!
//! A point of a branch is X = (zeta, p) with zeta = z / s(p) the body-frame state at t = 0 in
//! units of its scales s = (l1 eps omega, l1 eps omega, eps omega) ([`BodyFrame`]): in these
//! units a sticking axle's constraint at the section does not depend on omega, eps, mu or d, so
//! the section is the same affine plane along a branch while the skid state at t = 0 stays.
//! From a point X_0 with unit tangent T_0 the predictor is X_0 + h T_0, and the chord method
//! (Newton's iteration with X_0's Jacobian held fixed, recomputed only where the skid state at
//! t = 0 changes) corrects it on
//!
//! ```text
//!   B^T (P(zeta, p) - zeta) = 0,    T_0 . (X - X_pred) = 0
//! ```
//!
//! (B the section's free directions, P the Poincare map in scaled units), with the Jacobian
//! [B^T M B - I, B^T dP/dp] from the monodromy M ([`crate::simulation::floquet`]) and a forward
//! difference in p. Each iteration costs one period; the monodromy is computed once per
//! accepted point (for its stability and tangent). The step h grows after an easy correction,
//! shrinks after a hard or failed one, and shrinks where the branch turns (the angle between
//! successive tangents).
//!
//! Between two accepted points the branch is checked for ([`locate`]):
//! - a change of the skid-state sequence of the period (a grazing or sliding bifurcation: a
//!   stick or skid interval is born or dies where a sticking axle's friction margin or a
//!   skidding axle's slip touches zero), located by bisection in p on which sequence the
//!   corrected orbit has;
//! - a fold: the tangent's p component changes sign;
//! - a multiplier crossing the unit circle, located by bisection on the largest modulus, and
//!   named by where it crosses: -1 (period doubling), +1, or a complex pair (Neimark-Sacker).

mod corrector;
mod cycles;
mod locate;

pub use corrector::{BranchState, Corrected};
pub use cycles::{canonical_cycle, mode_cycle, mode_label};
pub use locate::{Bifurcation, BifurcationKind};

use crate::simulation::floquet::body_frame::{Stability, Verdict};
use crate::simulation::floquet::shooting::{PeriodicOrbit, ShootingError, shoot};
use crate::simulation::hybrid::HybridModel;
use crate::simulation::periodic::Fractions;

/// How a branch is followed.
#[derive(Clone, Copy, Debug, serde::Serialize)]
pub struct Settings {
    /// First step in p.
    pub initial_step: f64,
    pub min_step: f64,
    pub max_step: f64,
    /// A bifurcation is located to this width in p.
    pub location_tolerance: f64,
    /// At most this many points per branch.
    pub max_points: usize,
}

impl Settings {
    /// Steps for a parameter interval of width `span`.
    pub fn for_span(span: f64) -> Self {
        Settings {
            initial_step: span / 100.0,
            min_step: span * 1e-7,
            max_step: span / 25.0,
            location_tolerance: 1e-9,
            max_points: 2000,
        }
    }
}

/// One point of a branch.
#[derive(Clone, Debug, serde::Serialize)]
pub struct BranchPoint {
    pub parameter: f64,
    /// (v_x, v_y, theta') at t = 0.
    pub state: [f64; 3],
    /// The skid states of the period in order from t = 0, with slip directions.
    pub sequence: String,
    pub fraction: Fractions,
    pub delta_theta_deg: f64,
    #[serde(rename = "S")]
    pub distance_per_cycle: f64,
    pub stability: Stability,
    pub residual: f64,
}

/// A followed branch.
#[derive(Clone, Debug, serde::Serialize)]
pub struct Branch {
    /// Where the branch was started, and how (e.g. "run from rest").
    pub seed: String,
    pub points: Vec<BranchPoint>,
    pub bifurcations: Vec<Bifurcation>,
    /// Why the branch stopped before the end of the interval, if it did.
    pub stopped: Option<String>,
    /// How it was followed.
    pub settings: Settings,
}

impl BranchPoint {
    pub fn of(parameter: f64, orbit: &PeriodicOrbit) -> Self {
        let r = &orbit.report;
        let period = std::f64::consts::TAU / r.omega;
        BranchPoint {
            parameter,
            state: orbit.state,
            sequence: mode_cycle(&orbit.image, period)
                .iter()
                .map(|m| mode_label(*m))
                .collect::<Vec<_>>()
                .join(" > "),
            fraction: r.fraction,
            delta_theta_deg: r.delta_theta_deg,
            distance_per_cycle: r.distance_per_cycle,
            stability: orbit.stability.clone(),
            residual: orbit.residual,
        }
    }

    pub fn stable(&self) -> bool {
        self.stability.verdict == Verdict::Stable
    }
}

/// Follows the branch through the orbit that shooting finds from `guess` at p = `from`, to
/// p = `to` (either direction), with `make(p)` the model at p (p's natural size is |from|).
pub fn follow(
    make: &(dyn Fn(f64) -> HybridModel + Sync),
    from: f64,
    to: f64,
    guess: &[f64; 3],
    seed: String,
    settings: Settings,
) -> Result<Branch, ShootingError> {
    let model = make(from);
    let orbit = shoot(&model, guess)?;
    let direction = (to - from).signum();
    let mut current = BranchState::new(from, orbit, &model, direction, make)?;
    let mut branch = Branch {
        seed,
        points: vec![BranchPoint::of(from, &current.orbit)],
        bifurcations: vec![],
        stopped: None,
        settings,
    };
    let mut h = settings.initial_step;
    while branch.points.len() < settings.max_points {
        let remaining = (to - current.parameter) * direction;
        if remaining <= settings.location_tolerance {
            break;
        }
        // the last step ends on `to` exactly, at fixed p
        let last = current.tangent_parameter() * direction > 0.0
            && h * current.tangent_parameter().abs() * current.parameter_scale >= remaining;
        let next = if last {
            corrector::at_parameter(make, &current, to)
        } else {
            corrector::arclength_step(make, &current, h)
        };
        let next = match next {
            Ok(c) => c,
            Err(e) => {
                h *= 0.5;
                if h < settings.min_step {
                    branch.stopped = Some(format!(
                        "at p = {:.9}: the corrector failed with the step at its minimum {:e} ({e})",
                        current.parameter, settings.min_step
                    ));
                    break;
                }
                continue;
            }
        };
        let turn = current.tangent_angle(&next.state);

        if turn > MAX_TURN && h > settings.min_step && !last {
            h *= 0.5;
            continue;
        }
        branch.bifurcations.extend(locate::between(
            make,
            &current,
            &next.state,
            h,
            settings.location_tolerance,
        ));
        // the corrector's chord iterations converge at a rate that grows with the step: four or
        // fewer on a nearly straight branch let the step grow
        h = if next.corrector_steps <= 4 && turn < MAX_TURN / 4.0 {
            (h * 1.5).min(settings.max_step)
        } else if next.corrector_steps >= 7 {
            (h * 0.5).max(settings.min_step)
        } else {
            h
        };
        current = next.state;
        branch
            .points
            .push(BranchPoint::of(current.parameter, &current.orbit));
    }
    let remaining = (to - current.parameter) * direction;
    if branch.stopped.is_none() && remaining > settings.location_tolerance {
        branch.stopped = Some(format!(
            "at p = {:.9}: the branch reached its limit of {} points",
            current.parameter, settings.max_points
        ));
    }
    Ok(branch)
}

/// The largest angle (rad, in the scaled coordinates) between successive tangents of an
/// accepted step.
pub const MAX_TURN: f64 = 0.2;

/// The parameters a branch can be followed in.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Parameter {
    /// The steering frequency, rad/s.
    Omega,
    /// The Coulomb coefficient.
    Mu,
    /// The steering amplitude, rad.
    Eps,
    /// Half the rear axle's track, m.
    D,
}

impl Parameter {
    pub fn name(self) -> &'static str {
        match self {
            Parameter::Omega => "omega",
            Parameter::Mu => "mu",
            Parameter::Eps => "eps",
            Parameter::D => "d",
        }
    }

    pub fn unit(self) -> &'static str {
        match self {
            Parameter::Omega => "rad/s",
            Parameter::Mu => "1",
            Parameter::Eps => "rad",
            Parameter::D => "m",
        }
    }

    /// The hybrid model of `vehicle` and `friction` with this parameter set to `value`.
    pub fn model_at(
        self,
        vehicle: &crate::simulation::noskid::Vehicle,
        friction: &crate::simulation::hybrid::Friction,
        value: f64,
    ) -> HybridModel {
        let (mut vehicle, mut friction) = (*vehicle, *friction);
        match self {
            Parameter::Omega => vehicle.steering.omega = value,
            Parameter::Mu => friction.mu = value,
            Parameter::Eps => vehicle.steering.eps = value,
            Parameter::D => friction.d = value,
        }
        HybridModel::new(vehicle, friction)
    }
}

/// A branch followed from the steady motion that a run from rest reaches at p = `from`.
pub fn follow_from_rest(
    make: &(dyn Fn(f64) -> HybridModel + Sync),
    parameter: Parameter,
    from: f64,
    to: f64,
    settings: Settings,
) -> Result<Branch, String> {
    use crate::simulation::periodic::{TOLERANCES, periodic};
    let (report, run) = periodic(&make(from), TOLERANCES).map_err(|e| e.to_string())?;
    let Some(k) = report.periods_to_converge else {
        return Err(format!(
            "the run from rest at {} = {from} did not become periodic: no branch to follow",
            parameter.name()
        ));
    };
    let guess = crate::simulation::hybrid::body_velocity(&run.period_states[k].y);
    let seed = format!(
        "the steady motion reached from rest at {} = {from}",
        parameter.name()
    );
    follow(make, from, to, &guess, seed, settings).map_err(|e| e.to_string())
}

/// A skid-state transition of a sweep (bisected on runs from rest) against the branch's
/// grazing bifurcations.
#[derive(Clone, Debug, serde::Serialize)]
pub struct TransitionMatch {
    pub state: &'static str,
    pub change: crate::simulation::sweep::Change,
    /// Where the sweep's bisection put it, rad/s (to its bracket of 1e-4).
    pub sweep_omega: f64,
    /// The nearest grazing point of the branch at which the state appears or disappears in
    /// the same way, if any.
    pub grazing_omega: Option<f64>,
    /// |grazing - sweep|, rad/s.
    pub difference: Option<f64>,
    /// Within the sweep's bracket tolerance.
    pub matched: bool,
}

/// Each transition of a sweep matched to the branch's grazing bifurcations: the skid state
/// must be absent from the cycle on one side and present on the other, as the sweep says.
pub fn match_transitions(
    transitions: &[crate::simulation::sweep::Transition],
    branch: &Branch,
) -> Vec<TransitionMatch> {
    use crate::simulation::sweep::{Change, TRANSITION_TOLERANCE};
    transitions
        .iter()
        .map(|t| {
            let nearest = branch
                .bifurcations
                .iter()
                .filter(|g| g.kind == BifurcationKind::Grazing)
                .filter(|g| {
                    let (before, after) = (
                        g.sequence_before.contains(t.state),
                        g.sequence_after.contains(t.state),
                    );
                    match t.change {
                        Change::Appears => !before && after,
                        Change::Disappears => before && !after,
                    }
                })
                .min_by(|a, b| {
                    (a.parameter - t.omega)
                        .abs()
                        .total_cmp(&(b.parameter - t.omega).abs())
                });
            let difference = nearest.map(|g| (g.parameter - t.omega).abs());
            TransitionMatch {
                state: t.state,
                change: t.change,
                sweep_omega: t.omega,
                grazing_omega: nearest.map(|g| g.parameter),
                difference,
                matched: difference.is_some_and(|d| d <= TRANSITION_TOLERANCE),
            }
        })
        .collect()
}
