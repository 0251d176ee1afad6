//! The state layout shared by the no-skid and hybrid simulations, and the recorder that samples
//! a run on its output grid.
//!
//! y = (x, y, theta, x', y', theta', W, D, int v1 dt): q without phi (prescribed), its rates, the
//! input work W = int tau phi' dt, the frictional dissipation D (zero without skidding), and the
//! integral of the forward speed for per-period averages.

use super::integrator::{Observer, StepOutcome};

/// Length of the state vector.
pub const N: usize = 9;
/// Index of the input work W.
pub const WORK: usize = 6;
/// Index of the frictional dissipation D.
pub const DISSIPATION: usize = 7;
/// Index of the integral of the forward speed v1.
pub const INT_V1: usize = 8;

/// The k-th time of a grid of spacing `dt`: k / (1/dt) when 1/dt is a whole number (so that
/// 3 x 0.05 prints as 0.15, the nearest f64 to 3/20, not 0.15000000000000002), else k dt.
pub fn grid_time(k: usize, dt: f64) -> f64 {
    let per_unit = 1.0 / dt;
    let whole = per_unit.round();
    if whole >= 1.0 && (per_unit - whole).abs() <= 1e-9 * whole {
        k as f64 / whole
    } else {
        k as f64 * dt
    }
}

/// Records the state on a uniform output grid and at multiples of the period.
pub struct GridRecorder<const M: usize> {
    pub dt: f64,
    pub period: f64,
    pub samples: Vec<(f64, [f64; M])>,
    pub period_states: Vec<[f64; M]>,
}

impl<const M: usize> GridRecorder<M> {
    pub fn new(dt: f64, period: f64, y0: [f64; M]) -> Self {
        GridRecorder {
            dt,
            period,
            samples: vec![(0.0, y0)],
            period_states: vec![y0],
        }
    }
}

/// Relative slack of time comparisons: a grid time k dt or a period boundary k t_p computed by
/// multiplication may land a rounding error on either side of a step's end or of t_end.
pub const TIME_SLACK: f64 = 1e-12;

/// The absolute slack at time `t`.
pub fn time_slack(t: f64) -> f64 {
    TIME_SLACK * (1.0 + t.abs())
}

/// Whether a sample at `t` belongs to a run that ends at `t_end`.
pub fn within_end(t: f64, t_end: f64) -> bool {
    t <= t_end * (1.0 + TIME_SLACK)
}

/// The period (0, 1, ...) that time `t` lies in.
pub fn period_index(t: f64, period: f64) -> usize {
    (t / period + TIME_SLACK).floor().max(0.0) as usize
}

impl<const M: usize> Observer<M> for GridRecorder<M> {
    fn step(
        &mut self,
        _t_prev: f64,
        t_curr: f64,
        _y: &[f64; M],
        dense: &mut dyn FnMut(f64) -> [f64; M],
    ) -> StepOutcome<M> {
        let slack = time_slack(t_curr);
        loop {
            let t = grid_time(self.samples.len(), self.dt);
            if t > t_curr + slack {
                break;
            }
            self.samples.push((t, dense(t)));
        }
        loop {
            let t = self.period_states.len() as f64 * self.period;
            if t > t_curr + slack {
                break;
            }
            self.period_states.push(dense(t));
        }
        StepOutcome::Continue
    }
}
