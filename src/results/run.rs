//! One run from rest (`twistcar simulate`): the no-skid DAE of Section 2 or the hybrid friction
//! model of Section 4, with what the run says about the vehicle's mean motion and what theory
//! predicts for it.
//!
//! ```
//! use twistcar::params::{Physical, Rolling};
//! use twistcar::results::run::{MeanMotion, Prediction, RunRequest, simulate};
//! use twistcar::results::{Phase, Steering, Tolerances, Vehicle};
//!
//! let p = Physical { l1: 0.3, l2: 0.2, b1: 0.15, b2: 0.1, m1: 1.0, m2: 1.0, j1: 0.01, j2: 0.01 };
//! let steering = Steering { phi0: std::f64::consts::PI, eps: 0.5, omega: 6.0, phase: Phase::Sin };
//! let vehicle = Vehicle { p, steering, rolling: Rolling::NONE };
//! let request =
//!     RunRequest { vehicle, friction: None, t_end: 6.0, dt: 0.05, tolerances: Tolerances::default() };
//! let report = simulate(&request).unwrap();
//! // the ideal vehicle accelerates: its mean acceleration beside the exact formula's
//! let MeanMotion::Accelerating { mean_acceleration, prediction } = report.mean else { panic!() };
//! let Prediction::Computed { exact: Ok(exact), .. } = prediction else { panic!() };
//! assert!((mean_acceleration - exact).abs() < 1e-6 * exact.abs());
//! ```

use super::direction::Direction;
use super::rolling::{SteadyReport, steady_report};
use crate::asymptotics::coefficients::Coefficients;
use crate::asymptotics::exact;
use crate::asymptotics::reversal::Velocity;
use crate::params::Phi0;
use crate::simulation::hybrid::{self, Friction, HybridModel, MODE_NAMES, mode_index};
use crate::simulation::integrator::Tolerances;
use crate::simulation::noskid::{self, RequiredFriction, Sample, Vehicle};
use crate::simulation::state::{INT_V1, within_end};

/// What to simulate: the vehicle with its input and rolling resistance, the friction contact
/// (`None`: the wheels never skid), the end time and output step (s), the integrator's
/// tolerances.
#[derive(Clone, Copy, Debug)]
pub struct RunRequest {
    pub vehicle: Vehicle,
    pub friction: Option<Friction>,
    pub t_end: f64,
    pub dt: f64,
    pub tolerances: Tolerances,
}

/// A hybrid run's sample with what the contact model adds to it.
#[derive(Clone, Copy, Debug, serde::Serialize)]
pub struct HybridSample {
    pub sample: Sample,
    pub mode: &'static str,
    /// Axle totals (N1a + N1b, N2), N.
    pub normals: [f64; 2],
    /// The steering torque, N m.
    pub tau: f64,
}

/// What only the hybrid model records.
#[derive(Clone, Debug, serde::Serialize)]
pub struct HybridRecord {
    pub samples: Vec<HybridSample>,
    /// Switches of the skid state over the whole run.
    pub switches: usize,
    /// Fraction of the period with a rear wheel's normal force negative (flat model).
    pub lifted_fraction: f64,
}

/// The exact mean acceleration of v1 and its series to eps^6, in m/s^2 (l1 omega^2 times the
/// nondimensional ones).
#[derive(Clone, Debug, serde::Serialize)]
pub enum Prediction {
    /// The exact formula and the series are for the no-skid model.
    NotForHybrid,
    /// They are about phi0 = 0 or pi; this run's phi0 (rad) is neither.
    OffExpansionPoint { phi0: f64 },
    Computed {
        /// The exact mean acceleration, or why it failed.
        exact: Result<f64, String>,
        series: f64,
        /// eps lies at or beyond the series' radius of convergence: the series is meaningless.
        beyond_radius: bool,
    },
}

/// What the run says about the mean motion.
#[derive(Clone, Debug, serde::Serialize)]
pub enum MeanMotion {
    /// Without rolling resistance: the slope of v1's per-period means (m/s^2) from three or
    /// more whole periods.
    Accelerating {
        mean_acceleration: f64,
        prediction: Prediction,
    },
    /// With rolling resistance: the mean v1 over the last whole period (m/s) and, for the
    /// no-skid model, the exact steady motion it settles to (or why that failed).
    Resisted {
        last_period_mean_v1: Option<f64>,
        exact: Option<Result<Box<SteadyReport>, String>>,
    },
    /// Fewer than three whole periods and no resistance: no mean acceleration.
    TooShort,
}

/// The run, with what it needs and what it says.
pub struct RunReport {
    pub run: noskid::Run,
    /// `Some` for the hybrid model.
    pub hybrid: Option<HybridRecord>,
    /// For the no-skid model, the friction its motion asks of real wheels (`Some(None)`: an
    /// axle's static normal force is not positive at some sample).
    pub required_friction: Option<Option<RequiredFriction>>,
    pub mean: MeanMotion,
    /// Which way the vehicle went: the sign of v1's mean acceleration, of its mean over the
    /// last whole period with rolling resistance, or of the rear axle's travel along e1 (the
    /// integral of v1) in a run of fewer than three periods.
    pub direction: Direction,
    /// Where the run leaves the model's validity ([`super::validity`]).
    pub warnings: Vec<super::validity::Warning>,
}

/// `simulate --json`: the final state with the friction the run needs.
#[derive(serde::Serialize)]
pub struct RunSummary {
    pub direction: Direction,
    #[serde(flatten)]
    pub last: Sample,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub required_friction: Option<Option<RequiredFriction>>,
    pub warnings: Vec<super::validity::Warning>,
}

impl RunReport {
    pub fn last(&self) -> &Sample {
        self.run.samples.last().expect("a run has samples")
    }

    pub fn summary(&self) -> RunSummary {
        RunSummary {
            direction: self.direction,
            last: *self.last(),
            required_friction: self.required_friction,
            warnings: self.warnings.clone(),
        }
    }
}

pub fn simulate(request: &RunRequest) -> anyhow::Result<RunReport> {
    let vehicle = &request.vehicle;
    let (run, hybrid) = match request.friction {
        None => (
            noskid::simulate(vehicle, request.t_end, request.dt, request.tolerances)?,
            None,
        ),
        Some(friction) => {
            let (run, record) = hybrid_run(request, friction)?;
            (run, Some(record))
        }
    };
    anyhow::ensure!(!run.samples.is_empty(), "no samples");
    let required_friction = request
        .friction
        .is_none()
        .then(|| noskid::required_friction(&run, &vehicle.p, crate::params::STANDARD_GRAVITY));
    let mean = if !vehicle.rolling.is_none() {
        MeanMotion::Resisted {
            last_period_mean_v1: run.last_period_mean_v1(vehicle.steering.period()),
            exact: request.friction.is_none().then(|| {
                steady_report(vehicle)
                    .map(Box::new)
                    .map_err(|e| e.to_string())
            }),
        }
    } else if run.v1_integral_at_periods.len() >= 3 {
        MeanMotion::Accelerating {
            mean_acceleration: crate::simulation::reduced::mean_acceleration(
                &run.v1_integral_at_periods,
                vehicle.steering.period(),
            ),
            prediction: prediction(request),
        }
    } else {
        MeanMotion::TooShort
    };
    let direction = match &mean {
        MeanMotion::Accelerating {
            mean_acceleration, ..
        } => Direction::of_forward(*mean_acceleration, 0.0),
        MeanMotion::Resisted {
            last_period_mean_v1: Some(mean),
            ..
        } => Direction::of_forward(*mean, 0.0),
        _ => run
            .v1_integral_at_periods
            .last()
            .map_or(Direction::Undecided, |&travel| {
                Direction::of_forward(travel, 0.0)
            }),
    };
    Ok(RunReport {
        run,
        hybrid,
        required_friction,
        mean,
        direction,
        warnings: super::validity::of_steering(&vehicle.steering),
    })
}

fn prediction(request: &RunRequest) -> Prediction {
    if request.friction.is_some() {
        return Prediction::NotForHybrid;
    }
    let s = &request.vehicle.steering;
    let Some(phi0) = Phi0::expansion_point(s.phi0) else {
        return Prediction::OffExpansionPoint { phi0: s.phi0 };
    };
    let p = request.vehicle.p.nondimensional();
    let scale = request.vehicle.p.l1 * s.omega * s.omega;
    let series = scale * Coefficients::new(&p, phi0).series(Velocity::V1, s.eps, 6);
    Prediction::Computed {
        exact: exact::mean_acceleration(&p, phi0, s.eps, Velocity::V1)
            .map(|e| scale * e.value)
            .map_err(|e| e.to_string()),
        series,
        beyond_radius: s.eps >= exact::convergence_radius(&p, phi0),
    }
}

/// The hybrid run, with the skid state, normal forces and steering torque beside each sample.
fn hybrid_run(
    request: &RunRequest,
    friction: Friction,
) -> anyhow::Result<(noskid::Run, HybridRecord)> {
    let model = HybridModel::new(request.vehicle, friction);
    let h = hybrid::simulate(
        &model,
        request.t_end,
        request.dt,
        request.tolerances,
        None,
        hybrid::Recording::Everything,
    )?;
    let records: Vec<_> = h
        .samples
        .iter()
        .copied()
        .filter(|r| within_end(r.t, request.t_end))
        .collect();
    let samples: Vec<HybridSample> = hybrid::contact_samples(&model, &records)?
        .into_iter()
        .map(|c| HybridSample {
            sample: c.sample,
            mode: MODE_NAMES[mode_index(c.record.mode)],
            normals: c.contact.normals,
            tau: c.contact.acc.tau,
        })
        .collect();
    let run = noskid::Run {
        samples: samples.iter().map(|s| s.sample).collect(),
        v1_integral_at_periods: h.period_states.iter().map(|r| r.y[INT_V1]).collect(),
        evaluations: 0,
    };
    let record = HybridRecord {
        samples,
        switches: h.events,
        lifted_fraction: h.lifted_fraction,
    };
    Ok((run, record))
}
