//! Finding the first zero of an event function inside one integration step, including zeros that
//! the step's end values do not show: a short excursion below zero and back, a tangent touch, or
//! several crossings within the step.
//!
//! An event function h (positive while the current skid state holds) is known at the step's ends
//! with its time derivative there. A sign change at the ends is not enough: h can dip below zero
//! and come back within one step, and a sticking axle would then carry a force beyond its
//! friction bound unseen. So each step is screened first, cheaply, by the cubic Hermite model of
//! h built from the four end values; where that model comes within [`SCREEN_MARGIN`] of zero, or
//! h' changes sign from negative to positive (an interior minimum), h is sampled on the step's
//! interpolant at [`SAMPLES`] equal subintervals, every local minimum of the samples is refined
//! by golden-section search, and the earliest point where h <= 0 is then located by
//! [`locate_root`]. A refined minimum in (0, touch] is a tangent touch, reported as such.
//!
//! The screen is the only place where a crossing could still hide: it would need h to fall from
//! above the margin to below zero and back within one step while its Hermite model, which
//! matches h and h' at both ends, stays above the margin. The integrator's error control keeps a
//! step far shorter than the time scale of the state, and h is a smooth function of the state and
//! of the prescribed steering, so this needs h to vary on a time scale the step does not resolve.
//! The hybrid runs check that nothing was missed independently: they audit the friction bound
//! at every accepted step end, event and output sample (`hybrid::audit`).
//!
//! Written here rather than taken from a crate: no maintained Rust ODE crate locates roots that
//! do not change sign at the step's ends, and the search must run on our own interpolant.

use crate::simulation::integrator::locate_root;

/// The screen opens when the Hermite model of h comes within this margin of zero (in the units
/// of h; the event functions are scaled so that 1 is their natural size).
pub const SCREEN_MARGIN: f64 = 0.05;

/// Equal subintervals at which an opened step samples h.
pub const SAMPLES: usize = 8;

/// Golden-section iterations for a local minimum: the bracket shrinks to 0.618^60 ~ 3e-13 of
/// its width.
const GOLDEN_ITERATIONS: usize = 60;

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
    /// Always: the minimum found is then h's minimum over the step.
    Always,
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

/// The minimum over [0, 1] of the cubic Hermite interpolant with values h0, h1 and slopes m0, m1
/// (per unit of the normalised time).
pub fn hermite_min(h0: f64, h1: f64, m0: f64, m1: f64) -> f64 {
    // H(s) = h0 + m0 s + c2 s^2 + c3 s^3
    let c2 = 3.0 * (h1 - h0) - 2.0 * m0 - m1;
    let c3 = 2.0 * (h0 - h1) + m0 + m1;
    let at = |s: f64| h0 + s * (m0 + s * (c2 + s * c3));
    let mut min = h0.min(h1);
    // H'(s) = m0 + 2 c2 s + 3 c3 s^2
    let (qa, qb, qc) = (3.0 * c3, 2.0 * c2, m0);
    let mut consider = |s: f64| {
        if s > 0.0 && s < 1.0 {
            min = min.min(at(s));
        }
    };
    if qa.abs() < 1e-300 {
        if qb.abs() > 1e-300 {
            consider(-qc / qb);
        }
    } else {
        let disc = qb * qb - 4.0 * qa * qc;
        if disc >= 0.0 {
            let r = disc.sqrt();
            consider((-qb + r) / (2.0 * qa));
            consider((-qb - r) / (2.0 * qa));
        }
    }
    min
}

/// Whether the step needs h sampled inside it: a sign change at the ends, an interior minimum
/// (h' from negative to positive), or a Hermite model that comes within [`SCREEN_MARGIN`].
pub fn screen(e: &Ends) -> bool {
    let width = e.b - e.a;
    e.hb <= 0.0
        || (e.da < 0.0 && e.db > 0.0)
        || hermite_min(e.ha, e.hb, e.da * width, e.db * width) <= SCREEN_MARGIN
}

/// The first zero of h in (a, b], with `touch` the largest minimum value that counts as a
/// tangent touch. h(a) is taken as positive (the state holds at the step's start).
pub fn first_event(mut h: impl FnMut(f64) -> f64, e: &Ends, touch: f64, open: Open) -> Search {
    let ha = e.ha.max(f64::MIN_POSITIVE);
    let mut best = if ha <= e.hb { (ha, e.a) } else { (e.hb, e.b) };
    let opened = match open {
        Open::Never => false,
        Open::Always => true,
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
    for i in 0..last.min(SAMPLES + 1) {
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
        let (tm, hm) = golden_min(&mut h, lo, hi, |x| x <= 0.0);
        if hm < best.0 {
            best = (hm, tm);
        }
        if hm <= 0.0 {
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

/// Golden-section search for the minimum of h on [lo, hi]; stops early once `done(h)` holds.
/// Returns the best point and its value.
fn golden_min(
    h: &mut impl FnMut(f64) -> f64,
    mut lo: f64,
    mut hi: f64,
    done: impl Fn(f64) -> bool,
) -> (f64, f64) {
    const R: f64 = 0.618_033_988_749_894_8;
    let mut x1 = hi - R * (hi - lo);
    let mut x2 = lo + R * (hi - lo);
    let (mut f1, mut f2) = (h(x1), h(x2));
    let mut best = if f1 <= f2 { (x1, f1) } else { (x2, f2) };
    for _ in 0..GOLDEN_ITERATIONS {
        if done(best.1) || hi - lo <= 1e-15 * (1.0 + lo.abs().max(hi.abs())) {
            break;
        }
        if f1 <= f2 {
            (hi, x2, f2) = (x2, x1, f1);
            x1 = hi - R * (hi - lo);
            f1 = h(x1);
        } else {
            (lo, x1, f1) = (x1, x2, f2);
            x2 = lo + R * (hi - lo);
            f2 = h(x2);
        }
        for (x, f) in [(x1, f1), (x2, f2)] {
            if f < best.1 {
                best = (x, f);
            }
        }
    }
    best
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
    fn hermite_min_is_exact_for_cubics() {
        // h = (s - 0.4)^2 - 0.01 + 0.1 s^3 on [0, 1]
        let h = |s: f64| (s - 0.4f64).powi(2) - 0.01 + 0.1 * s.powi(3);
        let dh = |s: f64| 2.0 * (s - 0.4) + 0.3 * s * s;
        let brute = (0..=100_000)
            .map(|i| h(i as f64 / 100_000.0))
            .fold(f64::INFINITY, f64::min);
        let m = hermite_min(h(0.0), h(1.0), dh(0.0), dh(1.0));
        assert!((m - brute).abs() < 1e-9, "{m} vs {brute}");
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
        let h = |t: f64| (1.0 - t).cos() - 0.5;
        let e = ends(&h, 0.0, 2.5);
        let root = 1.0 - (0.5f64).acos();
        let root = if root > 0.0 {
            root
        } else {
            1.0 + 0.5f64.acos()
        };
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
}
