//! The integrator on problems with closed-form solutions, its event location and resets.
use twistcar::simulation::integrator::{
    Observer, StepOutcome, System, Tolerances, integrate, locate_root,
};

struct Oscillator;
impl System<2> for Oscillator {
    fn rhs(&self, _t: f64, y: &[f64; 2], d: &mut [f64; 2]) {
        d[0] = y[1];
        d[1] = -y[0];
    }
}

struct Decay;
impl System<1> for Decay {
    fn rhs(&self, _t: f64, y: &[f64; 1], d: &mut [f64; 1]) {
        d[0] = -0.7 * y[0];
    }
}

/// Dense samples on a grid, and the zero crossings of y[0] located on the interpolant.
struct Probe<const N: usize> {
    dt: f64,
    samples: Vec<(f64, [f64; N])>,
    crossings: Vec<f64>,
    last: Option<(f64, f64)>,
}

impl<const N: usize> Probe<N> {
    fn new(dt: f64) -> Self {
        Probe {
            dt,
            samples: vec![],
            crossings: vec![],
            last: None,
        }
    }
}

impl<const N: usize> Observer<N> for Probe<N> {
    fn step(
        &mut self,
        t_prev: f64,
        t_curr: f64,
        y: &[f64; N],
        dense: &mut dyn FnMut(f64) -> [f64; N],
    ) -> StepOutcome<N> {
        while (self.samples.len() as f64 + 1.0) * self.dt <= t_curr {
            let t = (self.samples.len() as f64 + 1.0) * self.dt;
            self.samples.push((t, dense(t)));
        }
        if let Some((_, g_prev)) = self.last
            && g_prev * y[0] < 0.0
        {
            let t = locate_root(|t| dense(t)[0], t_prev, t_curr, g_prev, y[0]);
            self.crossings.push(t);
        }
        self.last = Some((t_curr, y[0]));
        StepOutcome::Continue
    }
}

#[test]
fn dense_output_matches_closed_forms() {
    let tol = Tolerances {
        rtol: 1e-12,
        atol: 1e-14,
    };
    let mut probe = Probe::<2>::new(0.01);
    integrate(&Oscillator, 0.0, 20.0, [0.0, 1.0], tol, &mut probe).unwrap();
    for (t, y) in &probe.samples {
        assert!(
            (y[0] - t.sin()).abs() < 1e-10 && (y[1] - t.cos()).abs() < 1e-10,
            "t = {t}: {y:?}"
        );
    }
    let mut probe = Probe::<1>::new(0.05);
    integrate(&Decay, 0.0, 10.0, [2.0], tol, &mut probe).unwrap();
    for (t, y) in &probe.samples {
        let exact = 2.0 * (-0.7 * t).exp();
        assert!((y[0] - exact).abs() < 1e-10 * exact, "t = {t}");
    }
}

#[test]
fn events_are_located_to_1e12_in_time() {
    let mut probe = Probe::<2>::new(1.0);
    integrate(
        &Oscillator,
        0.0,
        20.0,
        [0.0, 1.0],
        Tolerances {
            rtol: 1e-12,
            atol: 1e-14,
        },
        &mut probe,
    )
    .unwrap();
    // y = sin t crosses zero at k pi
    assert_eq!(probe.crossings.len(), 6);
    for (k, t) in probe.crossings.iter().enumerate() {
        let exact = (k + 1) as f64 * std::f64::consts::PI;
        assert!((t - exact).abs() < 1e-12, "crossing {k}: {t} vs {exact}");
    }
}

#[test]
fn root_finder_on_trivial_interpolants() {
    let r = locate_root(|t| t - 0.3, 0.0, 1.0, -0.3, 0.7);
    assert!((r - 0.3).abs() < 1e-15);
    let r = locate_root(|t| t * t * t - 0.2, 0.0, 1.0, -0.2, 0.8);
    assert!((r - 0.2f64.cbrt()).abs() < 1e-14);
    // a root at an end of the bracket
    assert_eq!(locate_root(|t| t - 1.0, 0.0, 1.0, -1.0, 0.0), 1.0);
}

/// A ball bouncing with restitution e: the reset at each impact restarts the integration.
struct Ball;
impl System<2> for Ball {
    fn rhs(&self, _t: f64, y: &[f64; 2], d: &mut [f64; 2]) {
        d[0] = y[1];
        d[1] = -9.81;
    }
}

struct Bounces {
    impacts: Vec<f64>,
}

impl Observer<2> for Bounces {
    fn step(
        &mut self,
        t_prev: f64,
        t_curr: f64,
        y: &[f64; 2],
        dense: &mut dyn FnMut(f64) -> [f64; 2],
    ) -> StepOutcome<2> {
        if y[0] < 0.0 {
            let g_prev = dense(t_prev)[0];
            let t = locate_root(|t| dense(t)[0], t_prev, t_curr, g_prev, y[0]);
            self.impacts.push(t);
            if self.impacts.len() == 4 {
                return StepOutcome::Stop;
            }
            let v = dense(t)[1];
            return StepOutcome::Restart(t, [0.0, -0.5 * v]);
        }
        StepOutcome::Continue
    }
}

#[test]
fn resets_restart_from_the_located_state() {
    let mut b = Bounces { impacts: vec![] };
    let (_, stopped) = integrate(
        &Ball,
        0.0,
        100.0,
        [1.0, 0.0],
        Tolerances {
            rtol: 1e-12,
            atol: 1e-14,
        },
        &mut b,
    )
    .unwrap();
    assert!(stopped);
    // first impact at sqrt(2 h / g); each later flight lasts 2 v / g with v halved
    let g: f64 = 9.81;
    let mut t = (2.0 / g).sqrt();
    let mut v = (2.0 * g).sqrt();
    for &impact in &b.impacts {
        assert!((impact - t).abs() < 1e-12, "{impact} vs {t}");
        v *= 0.5;
        t += 2.0 * v / g;
    }
}

/// The right-hand side stops being defined at t = 2 (as a singular constrained system does):
/// the error must say where the integration stopped.
struct BlowUp;
impl System<1> for BlowUp {
    fn rhs(&self, t: f64, _y: &[f64; 1], d: &mut [f64; 1]) {
        d[0] = if t < 2.0 { 1.0 } else { f64::NAN };
    }
}

#[test]
fn a_failed_integration_reports_where_it_failed() {
    let err = integrate(
        &BlowUp,
        0.0,
        3.0,
        [0.0],
        Tolerances::default(),
        &mut Probe::<1>::new(0.5),
    )
    .expect_err("the solution blows up at t = 2");
    let twistcar::simulation::integrator::IntegrationError::Failed { t, message } = err;
    // the last time with a finite state: the step after it crossed t = 2
    assert!(t.is_finite() && t > 0.0 && t < 2.0, "reported t = {t}");
    assert!(message.contains("non-finite"), "{message}");
}

/// A right-hand side that turns infinite or undefined stops the run at once with that reason,
/// near where it happens, rather than shrinking the step until it falls below its minimum.
#[test]
fn a_non_finite_right_hand_side_stops_the_run_where_it_happens() {
    struct Blows(f64);
    impl System<1> for Blows {
        fn rhs(&self, t: f64, _y: &[f64; 1], d: &mut [f64; 1]) {
            d[0] = if t < 0.5 { 1.0 } else { self.0 };
        }
    }
    let tol = Tolerances {
        rtol: 1e-10,
        atol: 1e-12,
    };
    for value in [f64::INFINITY, f64::NEG_INFINITY, f64::NAN] {
        let mut probe = Probe::<1>::new(0.01);
        let err = integrate(&Blows(value), 0.0, 2.0, [0.0], tol, &mut probe).unwrap_err();
        let twistcar::simulation::integrator::IntegrationError::Failed { t, message } = err;
        assert!(message.contains("non-finite"), "{value}: {message}");
        assert!((0.0..=0.5).contains(&t), "{value}: at t = {t}");
    }
}
