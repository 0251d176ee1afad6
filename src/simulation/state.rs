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

impl<const M: usize> Observer<M> for GridRecorder<M> {
    fn step(
        &mut self,
        _t_prev: f64,
        t_curr: f64,
        _y: &[f64; M],
        dense: &mut dyn FnMut(f64) -> [f64; M],
    ) -> StepOutcome<M> {
        let slack = 1e-12 * (1.0 + t_curr.abs());
        loop {
            let t = self.samples.len() as f64 * self.dt;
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
