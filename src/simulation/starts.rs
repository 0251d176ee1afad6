//! Coexisting steady motions: the periodic run from rest and from seeded initial velocities,
//! grouped into the distinct steady motions they reach.
//!
//! Start 0 is rest (the paper's start); start i >= 1 has its body-frame velocities (v_x, v_y,
//! theta') drawn uniformly from [-V, V]^2 x [-eps omega, eps omega] with V = l1 eps omega (the
//! speed the steering drives), by a generator seeded with [`STARTS_SEED`], so a run is
//! repeatable. An axle whose initial skid velocity is not zero starts skidding. Two converged
//! runs reach the same motion when their measured periods visit the same skid states in the
//! same order and their displacements per cycle S agree to [`SAME_MOTION_TOLERANCE`] (relative
//! to the larger |S|, plus 1e-9 m); "coexisting motions" at a frequency means that this finds
//! more than one.

use super::hybrid::{HybridError, HybridModel, HybridRun, Recording};
use super::integrator::Tolerances;
use super::periodic::{PeriodicReport, periodic_from, skid_sequence};
use super::state::N;
use rand::rngs::StdRng;
use rand::{Rng, SeedableRng};

/// Seed of the initial velocities of starts 1, 2, ...
pub const STARTS_SEED: u64 = 20_261_217;

/// Relative agreement of S at which two runs with the same skid sequence reach one motion.
pub const SAME_MOTION_TOLERANCE: f64 = 1e-6;

/// One distinct steady motion and the starts that reach it.
#[derive(Clone, Debug, serde::Serialize)]
pub struct SteadyMotion {
    /// The skid states of its steady period in order, from the period's start.
    pub sequence: Vec<&'static str>,
    /// m
    #[serde(rename = "S")]
    pub distance_per_cycle: f64,
    /// The starts (0: rest) that reach it.
    pub starts: Vec<usize>,
    /// Their fraction of all starts.
    pub fraction: f64,
    /// The report of the first start that reaches it.
    pub report: PeriodicReport,
}

/// All starts at one frequency.
#[derive(Clone, Debug, serde::Serialize)]
pub struct Motions {
    pub omega: f64,
    /// Starts run (rest and the seeded ones).
    pub starts: usize,
    pub seed: u64,
    pub motions: Vec<SteadyMotion>,
    /// Starts whose run did not converge within the period limit.
    pub not_converged: Vec<usize>,
    /// Starts whose run failed, with the error.
    pub failed: Vec<(usize, String)>,
    /// The run from rest (start 0) as `periodic` reports it, converged or not.
    #[serde(skip)]
    pub from_rest: Result<PeriodicReport, String>,
}

/// The initial states of `seeded` starts after rest: the body velocity's components uniform in
/// +-l1 |eps omega| (the speed scale the input drives) and theta' in +-|eps omega|.
pub fn initial_states(model: &HybridModel, seeded: usize) -> Vec<[f64; N]> {
    let mut rng = StdRng::seed_from_u64(STARTS_SEED);
    let s = &model.vehicle.steering;
    let rate = (s.eps * s.omega).abs();
    let speed = model.vehicle.p.l1 * rate;
    let mut states = vec![model.vehicle.initial_state()];
    for _ in 0..seeded {
        let mut y = [0.0; N];
        // theta = 0: body and inertial frames coincide
        y[3] = rng.random_range(-speed..=speed);
        y[4] = rng.random_range(-speed..=speed);
        y[5] = rng.random_range(-rate..=rate);
        states.push(y);
    }
    states
}

/// Runs rest and `seeded` seeded starts to their steady motions and groups them.
pub fn steady_motions(model: &HybridModel, tol: Tolerances, seeded: usize) -> Motions {
    steady_motions_and_rest(model, tol, seeded).0
}

/// The run from rest (start 0) and its outcome, as [`periodic_from`] gives it.
pub type RestRun = Result<(PeriodicReport, HybridRun), HybridError>;

/// As [`steady_motions`], also returning the run from rest itself.
pub fn steady_motions_and_rest(
    model: &HybridModel,
    tol: Tolerances,
    seeded: usize,
) -> (Motions, RestRun) {
    let starts = initial_states(model, seeded);
    let mut out = Motions {
        omega: model.vehicle.steering.omega,
        starts: starts.len(),
        seed: STARTS_SEED,
        motions: vec![],
        not_converged: vec![],
        failed: vec![],
        from_rest: Err(String::new()),
    };
    let mut rest = None;
    for (i, y0) in starts.iter().enumerate() {
        let outcome = periodic_from(model, *y0, tol, Recording::SteadyPeriod);
        if i == 0 {
            out.from_rest = outcome
                .as_ref()
                .map(|(r, _)| r.clone())
                .map_err(|e| e.to_string());
        }
        match &outcome {
            Err(e) => out.failed.push((i, e.to_string())),
            Ok((report, _)) if !report.converged => out.not_converged.push(i),
            Ok((report, run)) => {
                let sequence = skid_sequence(run);
                let s = report.distance_per_cycle;
                let same = |m: &SteadyMotion| {
                    m.sequence == sequence
                        && (m.distance_per_cycle - s).abs()
                            <= SAME_MOTION_TOLERANCE * m.distance_per_cycle.abs().max(s.abs())
                                + 1e-9
                };
                match out.motions.iter_mut().find(|m| same(m)) {
                    Some(m) => m.starts.push(i),
                    None => out.motions.push(SteadyMotion {
                        sequence,
                        distance_per_cycle: s,
                        starts: vec![i],
                        fraction: 0.0,
                        report: report.clone(),
                    }),
                }
            }
        }
        if i == 0 {
            rest = Some(outcome);
        }
    }
    let n = out.starts as f64;
    for m in &mut out.motions {
        m.fraction = m.starts.len() as f64 / n;
    }
    (out, rest.expect("start 0 is rest"))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Rest first, then starts that spread over the stated ranges and stay within them.
    #[test]
    fn the_seeded_starts_spread_over_the_input_speed_scale() {
        let model = crate::scenarios::section5_model(
            2.5,
            crate::simulation::normal_forces::Variant::Vector,
        );
        let s = &model.vehicle.steering;
        let rate = (s.eps * s.omega).abs();
        let speed = model.vehicle.p.l1 * rate;
        let states = initial_states(&model, 200);
        assert_eq!(states[0], model.vehicle.initial_state());
        for (k, bound) in [(3, speed), (4, speed), (5, rate)] {
            let largest = states[1..].iter().map(|y| y[k].abs()).fold(0.0, f64::max);
            assert!(
                largest <= bound && largest > 0.9 * bound,
                "component {k}: {largest} against {bound}"
            );
        }
    }
}
