//! Finding the first zero of an event function inside one integration step, including zeros that
//! the step's end values do not show: a short excursion below zero and back, a tangent touch, or
//! several crossings within the step.
//!
//! An event function h (positive while the current skid state holds) is known at the step's ends
//! with its time derivative there. A sign change at the ends is not enough: h can dip below zero
//! and come back within one step, and a sticking axle would then carry a force beyond its
//! friction bound unseen. So each step is screened first, cheaply, by the cubic Hermite model of
//! h built from the four end values: where that model, less an error envelope that vanishes at
//! the step's ends (where h is known) and is [`SCREEN_MARGIN`] at its middle, reaches zero, h is
//! sampled on the step's interpolant at [`SAMPLES`] equal subintervals, every local minimum of the samples is refined
//! by Brent's minimisation, and the earliest point where h <= 0 is then located by
//! [`locate_root`]. A refined minimum in (0, touch] is a tangent touch, reported as such.
//!
//! The screen is the only place where a crossing could still hide: it would need the Hermite
//! model, which matches h and h' at both ends, to be wrong by more than its envelope (the
//! envelope has the shape s^2 (1 - s)^2 of the Hermite error bound). The integrator's error control keeps a
//! step far shorter than the time scale of the state, and h is a smooth function of the state and
//! of the prescribed steering, so this needs h to vary on a time scale the step does not resolve.
//! The hybrid runs check that nothing was missed independently: they audit the friction bound
//! at every accepted step end, event and output sample (`hybrid::audit`).
//!
//! Written here rather than taken from a crate: no maintained Rust ODE crate locates roots that
//! do not change sign at the step's ends, and the search must run on our own interpolant.

use crate::simulation::integrator::locate_root;

/// The Hermite model's error allowed at the middle of a step by the screen (in the units of h;
/// the event functions are scaled so that 1 is their natural size). Chosen after a one-off
/// measurement, with every step of Section 5's vector sweep searched: wherever the sampled h
/// came below 0.1, the model was within 4.5e-4 of h.
pub const SCREEN_MARGIN: f64 = 0.01;

/// Equal subintervals at which an opened step samples h.
pub const SAMPLES: usize = 8;

/// A refined minimum is located to this fraction of its bracket (two samples wide): its value
/// is then exact to far below the touch tolerance.
const MIN_LOCATION_TOLERANCE: f64 = 1e-9;
const MAX_MIN_ITERATIONS: usize = 100;

/// What the search found first in (a, b].
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Found {
    /// h falls through zero here (located to 1e-15 relative; h(t) <= 0).
    Crossing(f64),
    /// h touches zero from above here without crossing: a minimum in (0, touch].
    Touch(f64),
}

impl Found {
    pub fn time(self) -> f64 {
        match self {
            Found::Crossing(t) | Found::Touch(t) => t,
        }
    }
}

/// One step's end data for an event function: values and time derivatives at a and b.
#[derive(Clone, Copy, Debug)]
pub struct Ends {
    pub a: f64,
    pub b: f64,
    pub ha: f64,
    pub hb: f64,
    pub da: f64,
    pub db: f64,
}

/// When a step is sampled inside.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Open {
    /// Where [`screen`] says it may hide a zero.
    Screen,
    /// Never: only a sign change at the ends is located (the search of earlier versions, kept
    /// to show what the interior search adds).
    Never,
}

/// The outcome of searching one step.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Search {
    pub found: Option<Found>,
    /// The smallest value of h seen (at the ends, samples and refined minima) and where: where
    /// the step was not opened, the smaller end value.
    pub min: f64,
    pub argmin: f64,
    /// Whether h was sampled inside the step.
    pub opened: bool,
}

/// The smallest value over [0, 1] of the cubic Hermite interpolant with values h0, h1 and slopes
/// m0, m1 (per unit of the normalised time) less the error envelope 16 margin s^2 (1 - s)^2:
/// the shape of the Hermite error bound, zero at the ends where h is known, `margin` at the
/// middle. Sampled at the [`ENVELOPE_POINTS`] - 1 interior points of an even grid (arithmetic
/// only; the end values are known).
pub fn screened_min(h0: f64, h1: f64, m0: f64, m1: f64, margin: f64) -> f64 {
    // H(s) = h0 + m0 s + c2 s^2 + c3 s^3
    let c2 = 3.0 * (h1 - h0) - 2.0 * m0 - m1;
    let c3 = 2.0 * (h0 - h1) + m0 + m1;
    (1..ENVELOPE_POINTS)
        .map(|i| {
            let s = i as f64 / ENVELOPE_POINTS as f64;
            let envelope = 16.0 * margin * (s * (1.0 - s)).powi(2);
            h0 + s * (m0 + s * (c2 + s * c3)) - envelope
        })
        .fold(f64::INFINITY, f64::min)
}

/// Points at which [`screened_min`] evaluates the model.
pub const ENVELOPE_POINTS: usize = 32;

/// Whether the step needs h sampled inside it: a sign change at the ends, or a Hermite model
/// that, less the error envelope of [`SCREEN_MARGIN`], reaches zero.
pub fn screen(e: &Ends) -> bool {
    let width = e.b - e.a;
    let (h0, m0, m1) = (e.ha.max(0.0), e.da * width, e.db * width);
    if e.hb <= 0.0 || !(m0.is_finite() && m1.is_finite()) {
        return true;
    }
    // H(s) = h0 (1 - 3s^2 + 2s^3) + h1 (3s^2 - 2s^3) + m0 s (1-s)^2 - m1 s^2 (1-s): the first
    // two terms weigh h0 and h1 convexly, and s (1-s)^2, s^2 (1-s) <= 4/27, so this bounds H
    // from below without evaluating it (most steps end here)
    let lower = h0.min(e.hb) - 4.0 / 27.0 * ((-m0).max(0.0) + m1.max(0.0));
    lower <= SCREEN_MARGIN && screened_min(h0, e.hb, m0, m1, SCREEN_MARGIN) < 0.0
}

/// The first zero of h in (a, b], with `touch` the largest minimum value that counts as a
/// tangent touch. h(a) is taken as positive (the state holds at the step's start).
pub fn first_event(mut h: impl FnMut(f64) -> f64, e: &Ends, touch: f64, open: Open) -> Search {
    let ha = e.ha.max(f64::MIN_POSITIVE);
    let mut best = if ha <= e.hb { (ha, e.a) } else { (e.hb, e.b) };
    let opened = match open {
        Open::Never => false,
        Open::Screen => screen(e),
    };
    if !opened {
        let found = (e.hb <= 0.0).then(|| Found::Crossing(locate_root(&mut h, e.a, e.b, ha, e.hb)));
        return Search {
            found,
            min: best.0,
            argmin: best.1,
            opened,
        };
    }
    let width = e.b - e.a;
    let t: [f64; SAMPLES + 1] = std::array::from_fn(|i| match i {
        0 => e.a,
        SAMPLES => e.b,
        _ => e.a + width * i as f64 / SAMPLES as f64,
    });
    let mut v = [ha; SAMPLES + 1];
    v[SAMPLES] = e.hb;
    for i in 1..SAMPLES {
        v[i] = h(t[i]);
        if v[i] < best.0 {
            best = (v[i], t[i]);
        }
    }
    let result = |found, best: (f64, f64)| Search {
        found,
        min: best.0,
        argmin: best.1,
        opened,
    };
    // the first sample at or below zero bounds the search for an earlier dip
    let first_nonpositive = (1..=SAMPLES).find(|&i| v[i] <= 0.0);
    let last = first_nonpositive.unwrap_or(SAMPLES + 1);
    // every local minimum of the samples before it (at the ends by the slope there), refined
    // in order: the earliest zero wins
    for i in 0..last {
        let falls_into = if i == 0 { e.da < 0.0 } else { v[i - 1] >= v[i] };
        let rises_out = if i == SAMPLES {
            e.db > 0.0
        } else {
            v[i + 1] >= v[i]
        };
        if !(falls_into && rises_out) {
            continue;
        }
        let (lo, hi) = (t[i.saturating_sub(1)], t[(i + 1).min(SAMPLES)]);
        let (tm, hm) = brent_min(&mut h, lo, hi, |x| x < 0.0);
        if hm < best.0 {
            best = (hm, tm);
        }
        // a minimum of exactly zero touches without crossing
        if hm < 0.0 {
            // every sample before `last` is positive, so h(lo) > 0
            let g_lo = if i == 0 { ha } else { v[i - 1] };
            return result(
                Some(Found::Crossing(locate_root(&mut h, lo, tm, g_lo, hm))),
                best,
            );
        }
        if hm <= touch && tm > e.a + 1e-9 * width && tm < e.b - 1e-9 * width {
            return result(Some(Found::Touch(tm)), best);
        }
    }
    let found = first_nonpositive.map(|i| {
        Found::Crossing(locate_root(
            &mut h,
            t[i - 1],
            t[i],
            v[i - 1].max(f64::MIN_POSITIVE),
            v[i],
        ))
    });
    result(found, best)
}

/// Brent's minimisation (golden section with parabolic steps; Brent 1973, ch. 5) of h on
/// [lo, hi] to [`MIN_LOCATION_TOLERANCE`] of the bracket; stops early once `done(h)` holds.
/// Returns the best point and its value.
fn brent_min(
    h: &mut impl FnMut(f64) -> f64,
    mut lo: f64,
    mut hi: f64,
    done: impl Fn(f64) -> bool,
) -> (f64, f64) {
    const GOLDEN: f64 = 0.381_966_011_250_105_1;
    let tol = MIN_LOCATION_TOLERANCE * (hi - lo);
    let mut x = lo + GOLDEN * (hi - lo);
    let mut fx = h(x);
    let (mut w, mut fw, mut v, mut fv) = (x, fx, x, fx);
    let (mut d, mut e) = (0.0f64, 0.0f64);
    for _ in 0..MAX_MIN_ITERATIONS {
        if done(fx) {
            break;
        }
        let xm = 0.5 * (lo + hi);
        let tol1 = tol + 1e-15 * x.abs();
        let tol2 = 2.0 * tol1;
        if (x - xm).abs() <= tol2 - 0.5 * (hi - lo) {
            break;
        }
        let mut golden = true;
        if e.abs() > tol1 {
            // the parabola through (v, w, x)
            let r = (x - w) * (fx - fv);
            let mut q = (x - v) * (fx - fw);
            let mut p = (x - v) * q - (x - w) * r;
            q = 2.0 * (q - r);
            if q > 0.0 {
                p = -p;
            }
            q = q.abs();
            if p.abs() < (0.5 * q * e).abs() && p > q * (lo - x) && p < q * (hi - x) {
                e = d;
                d = p / q;
                let u = x + d;
                if u - lo < tol2 || hi - u < tol2 {
                    d = tol1.copysign(xm - x);
                }
                golden = false;
            }
        }
        if golden {
            e = if x >= xm { lo - x } else { hi - x };
            d = GOLDEN * e;
        }
        let u = if d.abs() >= tol1 {
            x + d
        } else {
            x + tol1.copysign(d)
        };
        let fu = h(u);
        if fu <= fx {
            if u >= x {
                lo = x;
            } else {
                hi = x;
            }
            (v, fv, w, fw, x, fx) = (w, fw, x, fx, u, fu);
        } else {
            if u < x {
                lo = u;
            } else {
                hi = u;
            }
            if fu <= fw || w == x {
                (v, fv, w, fw) = (w, fw, u, fu);
            } else if fu <= fv || v == x || v == w {
                (v, fv) = (u, fu);
            }
        }
    }
    (x, fx)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn ends(h: &dyn Fn(f64) -> f64, a: f64, b: f64) -> Ends {
        let d = |t: f64| (h(t + 1e-7) - h(t - 1e-7)) / 2e-7;
        Ends {
            a,
            b,
            ha: h(a),
            hb: h(b),
            da: d(a),
            db: d(b),
        }
    }

    #[test]
    fn the_screen_opens_steps_within_the_envelope_of_zero_and_not_those_clear_of_it() {
        // h = (s - 0.4)^2 - 0.01 + 0.1 s^3 on [0, 1]: a cubic, so the model is exact; it dips
        // to -0.0041 at s = 0.3785, where the envelope is 0.0089
        let h = |s: f64| (s - 0.4f64).powi(2) - 0.01 + 0.1 * s.powi(3);
        assert!(screen(&ends(&h, 0.0, 1.0)));
        // lifted by 0.01 it stays above zero, but within the envelope at its minimum
        let lifted = |s: f64| h(s) + 0.01;
        assert!(screen(&ends(&lifted, 0.0, 1.0)));
        // lifted by 0.05 it clears the envelope: not opened
        let clear = |s: f64| h(s) + 0.05;
        assert!(!screen(&ends(&clear, 0.0, 1.0)));
        // a skid just started: h = 0 at the start and rising, never opened
        let rising = |s: f64| 0.3 * s + 0.2 * s * s;
        assert!(!screen(&ends(&rising, 0.0, 1.0)));
    }

    #[test]
    fn a_step_negative_for_a_millionth_of_its_length_is_found() {
        // zero at 0.37 +- 5e-7: negative over 1e-6 of the step, positive at both ends
        let r = 5e-7;
        let h = move |t: f64| (t - 0.37).powi(2) - r * r;
        let e = ends(&h, 0.0, 1.0);
        assert!(e.ha > 0.0 && e.hb > 0.0);
        let s = first_event(h, &e, 0.0, Open::Screen);
        match s.found {
            Some(Found::Crossing(t)) => assert!((t - (0.37 - r)).abs() < 1e-12, "t = {t}"),
            other => panic!("{other:?}"),
        }
        // the end values alone show nothing
        assert_eq!(first_event(h, &e, 0.0, Open::Never).found, None);
    }

    #[test]
    fn a_tangent_touch_is_reported_as_a_touch() {
        let h = |t: f64| 3.0 * (t - 2.3).powi(2);
        let e = ends(&h, 2.0, 2.5);
        match first_event(h, &e, 1e-12, Open::Screen).found {
            Some(Found::Touch(t)) => assert!((t - 2.3).abs() < 1e-6, "t = {t}"),
            other => panic!("{other:?}"),
        }
        // a minimum above the touch tolerance is no event
        let h = |t: f64| 3.0 * (t - 2.3).powi(2) + 1e-6;
        assert_eq!(
            first_event(h, &ends(&h, 2.0, 2.5), 1e-12, Open::Screen).found,
            None
        );
    }

    #[test]
    fn of_two_crossings_in_one_step_the_first_is_found() {
        // negative on (0.3, 0.6), positive at both ends
        let h = |t: f64| (t - 0.3) * (t - 0.6);
        let s = first_event(h, &ends(&h, 0.0, 1.0), 0.0, Open::Screen);
        assert_eq!(s.found.map(|f| (f.time() * 1e12).round() / 1e12), Some(0.3));
        // three crossings, negative at the end: still the first
        let h = |t: f64| -(t - 0.2) * (t - 0.3) * (t - 0.8);
        let s = first_event(h, &ends(&h, 0.0, 1.0), 0.0, Open::Screen);
        assert!(matches!(s.found, Some(Found::Crossing(t)) if (t - 0.2).abs() < 1e-12));
        // a narrow dip before a plain crossing at the end comes first
        let h = |t: f64| (t - 0.05).powi(2) - 1e-8 - 1.2 * t.powi(8);
        let e = ends(&h, 0.0, 1.0);
        assert!(e.hb < 0.0);
        let (mut lo, mut hi) = (0.04, 0.05);
        for _ in 0..100 {
            let mid = 0.5 * (lo + hi);
            if h(mid) > 0.0 { lo = mid } else { hi = mid }
        }
        let s = first_event(h, &e, 0.0, Open::Screen);
        assert!(
            matches!(s.found, Some(Found::Crossing(t)) if (t - lo).abs() < 1e-13),
            "{s:?} vs {lo}"
        );
    }

    #[test]
    fn a_plain_crossing_is_located_as_before() {
        // rises to 0.5 at t = 1, then falls through zero at cos(1 - t) = 1/2, t = 1 + pi/3
        let h = |t: f64| (1.0 - t).cos() - 0.5;
        let e = ends(&h, 0.0, 2.5);
        let root = 1.0 + std::f64::consts::FRAC_PI_3;
        let s = first_event(h, &e, 0.0, Open::Screen);
        assert!(
            matches!(s.found, Some(Found::Crossing(t)) if (t - root).abs() < 1e-13),
            "{s:?}"
        );
        let s = first_event(h, &e, 0.0, Open::Never);
        assert!(matches!(s.found, Some(Found::Crossing(t)) if (t - root).abs() < 1e-13));
    }

    #[test]
    fn a_step_far_from_zero_is_not_opened() {
        let h = |t: f64| 2.0 + t.sin();
        let s = first_event(h, &ends(&h, 0.0, 0.3), 1e-12, Open::Screen);
        assert_eq!(s.found, None);
        assert!(!s.opened);
    }

    /// Brent's parabolic steps converge superlinearly on a smooth minimum: a few evaluations,
    /// where golden section alone would need log(1e-9) / log(0.618) ~ 43 for the same bracket.
    #[test]
    fn brent_reaches_a_smooth_minimum_in_few_evaluations() {
        let at = 0.3 + 1.0 / std::f64::consts::PI / 10.0;
        let mut evaluations = 0;
        let mut h = |s: f64| {
            evaluations += 1;
            (s - at).powi(2) + 0.5 * (s - at).powi(3) + 0.1
        };
        let (x, hx) = brent_min(&mut h, 0.0, 1.0, |_| false);
        assert!((x - at).abs() <= 1e-7, "{x} against {at}");
        assert!((hx - 0.1).abs() <= 1e-14, "{hx}");
        // fewer than half of golden section's
        assert!(evaluations <= 20, "{evaluations} evaluations");
    }
}
