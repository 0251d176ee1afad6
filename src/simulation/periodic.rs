//! Steady periodic motion of the hybrid model (Section 5) and frequency sweeps.
//!
//! The run from rest stops when the body-frame velocities (v_x, v_y, theta') and the skid
//! state at t and t + t_p agree to [`PERIODIC_TOLERANCE`]; the last period is then measured:
//! the fraction of t_p in each skid state, Delta theta = theta_max - theta_min, the
//! displacement per cycle S = (c1(t + t_p) - c1(t)) . e_bar (e_bar along the period's mean
//! heading), v = S / t_p, the input work per cycle W = int tau phi' dt, the cost of transport
//! W / |S|, psi = l1 omega^2 / (mu g), and the half-period antisymmetry f(t + t_p/2) = -f(t) of
//! theta', lambda_i, sigma_i.

use super::hybrid::{
    HybridError, HybridModel, HybridRun, MODE_NAMES, Record, Recording, mode_index, simulate_from,
};
use super::integrator::Tolerances;
use super::state::{DISSIPATION, WORK};
use crate::model::dynamics;

pub const PERIODIC_TOLERANCE: f64 = 1e-7;
pub const MAX_PERIODS: usize = 400;
pub const SAMPLES_PER_PERIOD: usize = 512;
/// The periodic runs' tolerances: the paper's runs' ([`super::integrator::RUN_TOLERANCES`]).
pub const TOLERANCES: Tolerances = super::integrator::RUN_TOLERANCES;

#[derive(Clone, Copy, Debug, serde::Serialize)]
pub struct Fractions {
    pub no_skid: f64,
    pub rear_skid: f64,
    pub front_skid: f64,
    pub both_skid: f64,
}

impl Fractions {
    /// The fractions in the order of `MODE_NAMES` (no skid, rear, front, both).
    pub fn values(&self) -> [f64; 4] {
        [
            self.no_skid,
            self.rear_skid,
            self.front_skid,
            self.both_skid,
        ]
    }
}

#[derive(Clone, Debug, serde::Serialize)]
pub struct PeriodicReport {
    /// rad/s
    pub omega: f64,
    pub psi: f64,
    pub fraction: Fractions,
    pub delta_theta_deg: f64,
    /// m
    #[serde(rename = "S")]
    pub distance_per_cycle: f64,
    /// m/s
    #[serde(rename = "v")]
    pub mean_speed: f64,
    /// J per cycle
    #[serde(rename = "W")]
    pub work_per_cycle: f64,
    /// J/m
    pub cot: f64,
    /// Periods from rest until the motion repeated; `None` when it did not within
    /// [`MAX_PERIODS`] (the numbers then describe the last period run, not a steady state).
    pub periods_to_converge: Option<usize>,
    pub converged: bool,
    /// |W - dT - D| over the whole run, relative to the largest of |W|, |dT|, D.
    pub energy_residual: f64,
    /// max |f(t + t_p/2) + f(t)| in the last period over f = theta', lambda_i, sigma_i, each
    /// relative to the largest |theta'|, |lambda_i|, |sigma_i| respectively.
    pub antisymmetry_residual: f64,
    /// Fraction of the period with a rear wheel's normal force negative (lifted, flat model).
    pub lifted_fraction: f64,
    /// Frictional dissipation per cycle, J.
    pub dissipation: f64,
    /// Skid-state switches over the whole run.
    pub events: usize,
    /// The largest |lambda_i| / (mu N_i) while axle i (rear, front) sticks in the measured
    /// period, at its grid samples (SAMPLES_PER_PERIOD; a local maximum refined by the parabola
    /// through its neighbours), step ends, located events and the event search's refined minima
    /// (None: the axle never sticks there). The audit stops a run where
    /// it exceeds 1 + FRICTION_BOUND_SLACK.
    pub friction_ratio: [Option<f64>; 2],
}

fn kinetic(model: &HybridModel, r: &Record) -> f64 {
    let (q, qd, _) = model.vehicle.q_qd(r.t, &r.y);
    dynamics::kinetic_energy(&q, &qd, &model.vehicle.p)
}

/// Measures the last recorded period of a run.
pub fn analyze(model: &HybridModel, run: &HybridRun) -> PeriodicReport {
    let tp = model.vehicle.steering.period();
    let k = run.period_states.len() - 1;
    let (a, b) = (&run.period_states[k - 1], &run.period_states[k]);
    let last: Vec<&Record> = run
        .samples
        .iter()
        .filter(|r| r.t >= a.t - 1e-9 * tp && r.t <= b.t + 1e-9 * tp)
        .collect();
    let thetas: Vec<f64> = last.iter().map(|r| r.y[2]).collect();
    let (tmin, tmax) = thetas
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), &x| {
            (lo.min(x), hi.max(x))
        });
    let mean_theta = thetas.iter().sum::<f64>() / thetas.len() as f64;
    let s = (b.y[0] - a.y[0]) * mean_theta.cos() + (b.y[1] - a.y[1]) * mean_theta.sin();
    let w = b.y[WORK] - a.y[WORK];
    let times = &run.mode_time[k - 1];
    let f = |i: usize| times[i] / tp;
    let first = run.period_states.first().unwrap();
    let (work, dt_kin, diss) = (
        b.y[WORK] - first.y[WORK],
        kinetic(model, b) - kinetic(model, first),
        b.y[DISSIPATION] - first.y[DISSIPATION],
    );
    let energy_residual =
        (work - dt_kin - diss).abs() / work.abs().max(dt_kin.abs()).max(diss).max(1e-300);
    let fr = &model.friction;
    PeriodicReport {
        omega: model.vehicle.steering.omega,
        psi: model.vehicle.p.l1 * model.vehicle.steering.omega.powi(2) / (fr.mu * fr.gravity),
        fraction: Fractions {
            no_skid: f(0),
            rear_skid: f(1),
            front_skid: f(2),
            both_skid: f(3),
        },
        delta_theta_deg: (tmax - tmin).to_degrees(),
        distance_per_cycle: s,
        mean_speed: s / tp,
        work_per_cycle: w,
        cot: w / s.abs(),
        periods_to_converge: run.converged_at,
        converged: run.converged_at.is_some(),
        energy_residual,
        antisymmetry_residual: antisymmetry(model, &last),
        lifted_fraction: run.lifted_fraction,
        dissipation: b.y[DISSIPATION] - a.y[DISSIPATION],
        events: run.events,
        friction_ratio: run.friction_ratio.get(k - 1).copied().unwrap_or([None; 2]),
    }
}

fn antisymmetry(model: &HybridModel, last: &[&Record]) -> f64 {
    let half = SAMPLES_PER_PERIOD / 2;
    if last.len() < SAMPLES_PER_PERIOD {
        return f64::NAN;
    }
    let values: Vec<[f64; 5]> = last
        .iter()
        .map(|r| {
            let e = model
                .evaluate(r.t, &r.y, r.mode)
                .expect("recorded state evaluates");
            [
                r.y[5],
                e.acc.lambda[0],
                e.acc.lambda[1],
                e.sigma[0],
                e.sigma[1],
            ]
        })
        .collect();
    // quantities of one kind share a scale (a sticking axle's sigma is residual noise)
    let groups: [&[usize]; 3] = [&[0], &[1, 2], &[3, 4]];
    let values = &values;
    groups
        .iter()
        .map(|group| {
            let scale = values
                .iter()
                .flat_map(|v| group.iter().map(move |&c| v[c].abs()))
                .fold(1e-300f64, f64::max);
            let worst = group
                .iter()
                .flat_map(|&c| (0..half).map(move |j| (values[j][c] + values[j + half][c]).abs()))
                .fold(0.0, f64::max);
            worst / scale
        })
        .fold(0.0, f64::max)
}

/// From rest to the steady periodic motion (or MAX_PERIODS periods), measured over the period
/// after the motion was found periodic; the run keeps the samples of that period only.
pub fn periodic(
    model: &HybridModel,
    tol: Tolerances,
) -> Result<(PeriodicReport, HybridRun), HybridError> {
    periodic_recorded(model, tol, Recording::SteadyPeriod)
}

/// As [`periodic`], with the samples `recording` asks for (every one for time plots).
pub fn periodic_recorded(
    model: &HybridModel,
    tol: Tolerances,
    recording: Recording,
) -> Result<(PeriodicReport, HybridRun), HybridError> {
    periodic_from(model, model.vehicle.initial_state(), tol, recording)
}

/// As [`periodic_recorded`], from the state y0 at t = 0.
pub fn periodic_from(
    model: &HybridModel,
    y0: [f64; crate::simulation::state::N],
    tol: Tolerances,
    recording: Recording,
) -> Result<(PeriodicReport, HybridRun), HybridError> {
    let tp = model.vehicle.steering.period();
    let run = simulate_from(
        model,
        y0,
        MAX_PERIODS as f64 * tp,
        tp / SAMPLES_PER_PERIOD as f64,
        tol,
        Some(PERIODIC_TOLERANCE),
        recording,
    )?;
    Ok((analyze(model, &run), run))
}

/// The skid states of the measured period in the order visited, from its start (a state
/// entered twice in a row with opposite slip directions counts once).
pub fn skid_sequence(run: &HybridRun) -> Vec<&'static str> {
    let k = run.period_states.len() - 1;
    let (a, b) = (run.period_states[k - 1].t, run.period_states[k].t);
    let mut sequence = vec![MODE_NAMES[mode_index(run.period_states[k - 1].mode)]];
    for switch in &run.switches {
        let name = MODE_NAMES[mode_index(switch.to)];
        if switch.t > a && switch.t < b && sequence.last() != Some(&name) {
            sequence.push(name);
        }
    }
    sequence
}
