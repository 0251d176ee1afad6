//! Stage 3b: the mean acceleration to eps^6 in closed form, from the exact averaged formula.
//!
//! The runtime's `asymptotics::exact` derives, for the input phi = phi0 + eps sin t and eq (16)'s
//! F = f1 phi'' + f2 phi'^2 + f3 phi' v, the mean acceleration at every amplitude
//!
//! ```text
//!   a_bar(eps) = <e^-G q> <e^G>   (v),     <e^-G q> <c_v e^G>   (v1),
//!   q = f1(phi) phi'' + f2(phi) phi'^2,     G = int_phi0^phi f3 dphi,     <h> = (1/2pi) int h dt,
//! ```
//!
//! with v1 = c_u(phi) u + c_v(phi) v (eq 13). Here the same formula is expanded in eps. With
//! d = eps sin t, f_i(phi0 + d) = sum_k f_ik d^k (the Taylor coefficients at phi0, from the
//! series of the rational functions f_i), so G = sum_k f3k d^(k+1) / (k + 1) needs no time
//! integral; e^(+-G), q and c_v are series in eps whose coefficients are polynomials in sin t and
//! cos t, and <sin^a t cos^b t> = (a-1)!! (b-1)!! / (a+b)!! for even a, b (0 otherwise). The
//! product of the two averaged series gives a2, a4, a6.
//!
//! This path shares nothing with stage 3 (which integrates v2' = F2, v4' = F4 in time) but the
//! reduction, so a2 and a4 from here are required to equal stage 3's: the build fails otherwise.

use super::algebra::{coefficients, int, rational, simplify, substitute};
use super::expansion::{Expander, Expansion, Phi0, Series, series_mul};
use super::reduction::Reduction;
use super::symbols::Symbols;
use symbolica::prelude::*;

/// The highest order in eps of the closed forms (a2, a4, a6).
pub const ORDER: usize = 6;

pub struct Averaged {
    pub phi0: Phi0,
    /// a2, a4, a6 of the mean acceleration of v.
    pub v: [Atom; 3],
    /// The same for the forward speed v1.
    pub v1: [Atom; 3],
}

/// [`series_mul`] with each coefficient brought to one fraction: the coefficients are rational
/// in the parameters, and without the common denominators the products grow quickly.
fn product(a: &Series, b: &Series) -> Series {
    series_mul(a, b).iter().map(simplify).collect()
}

/// exp(sign G) through eps^ORDER for a series G without constant term.
fn exp_series(g: &Series, sign: i64) -> Series {
    let scaled: Series = g.iter().map(|a| a * int(sign)).collect();
    let mut total = vec![int(0); g.len()];
    total[0] = int(1);
    let mut power = total.clone();
    let mut factorial = 1i64;
    for n in 1..g.len() {
        factorial *= n as i64;
        power = product(&power, &scaled);
        for (t, p) in total.iter_mut().zip(&power) {
            *t = simplify(&(&*t + p * rational(1, factorial)));
        }
    }
    total
}

/// (a - 1)!! (b - 1)!! / (a + b)!!, the period average of sin^a t cos^b t, for even a and b.
fn trig_average(a: u32, b: u32) -> Atom {
    if a % 2 == 1 || b % 2 == 1 {
        return int(0);
    }
    let double_factorial = |n: u32| (1..=n).rev().step_by(2).map(i64::from).product::<i64>();
    let (num, den) = (
        double_factorial(a.saturating_sub(1)) * double_factorial(b.saturating_sub(1)),
        double_factorial(a + b),
    );
    rational(num, den)
}

/// The period average of each coefficient (polynomials in sin t, cos t).
fn average(series: &Series, ex: &Expander) -> Series {
    series
        .iter()
        .map(|c| {
            coefficients(c, &[ex.st, ex.ct])
                .into_iter()
                .fold(int(0), |acc, (e, coeff)| {
                    acc + coeff * trig_average(e[0], e[1])
                })
        })
        .collect()
}

pub fn derive(s: &Symbols, red: &Reduction, stage3: &Expansion) -> Averaged {
    let phi0 = stage3.phi0;
    let ex = Expander::new(s, red, phi0, ORDER);
    let (st, ct) = (Atom::var(ex.st), Atom::var(ex.ct));
    let [f1, f2, f3] = red.f123.each_ref().map(|f| ex.rational_series(f));
    // G: the eps^(k+1) coefficient is f3k (sin t)^(k+1) / (k + 1), and f3's eps^k coefficient
    // is f3k (sin t)^k
    let mut g = vec![int(0); ORDER + 1];
    for k in 0..ORDER {
        g[k + 1] = (&f3[k] * &st * rational(1, k as i64 + 1)).expand();
    }
    // q = f1 phi'' + f2 phi'^2 with phi'' = -eps sin t, phi'^2 = eps^2 cos^2 t
    let mut q = vec![int(0); ORDER + 1];
    for k in 0..ORDER {
        q[k + 1] = &q[k + 1] - &f1[k] * &st;
        if k + 2 <= ORDER {
            q[k + 2] = &q[k + 2] + &f2[k] * ct.pow(int(2));
        }
    }
    // c_v, the coefficient of v in v1 (linear in u and v)
    let (u, v) = (Atom::var(red.u), Atom::var(red.v));
    let part = |uu: i64, vv: i64| {
        simplify(&substitute(
            &red.forward_speed_uv,
            &[(u.clone(), int(uu)), (v.clone(), int(vv))],
        ))
    };
    let (c_u, c_v) = (part(1, 0), part(0, 1));
    assert!(
        simplify(&(&red.forward_speed_uv - &c_u * &u - &c_v * &v)).is_zero(),
        "v1 must be linear in (u, v)"
    );
    let c_v = ex.rational_series(&c_v);

    let down = average(&product(&exp_series(&g, -1), &q), &ex);
    let up = exp_series(&g, 1);
    let means = |b: &Series| -> [Atom; 3] {
        let product = product(&down, &average(b, &ex));
        for k in (1..=ORDER).step_by(2) {
            assert!(
                simplify(&product[k]).is_zero(),
                "the mean acceleration must be even in eps: order {k} is {}",
                product[k]
            );
        }
        assert!(
            simplify(&product[0]).is_zero(),
            "no mean acceleration at eps^0"
        );
        [2, 4, 6].map(|k| simplify(&product[k]))
    };
    let averaged = Averaged {
        phi0,
        v: means(&up),
        v1: means(&product(&c_v, &up)),
    };
    for (name, ours, theirs) in [
        ("a2", &averaged.v[0], stage3.a2()),
        ("a4", &averaged.v[1], stage3.a4()),
        ("v1_a2", &averaged.v1[0], stage3.v1_a2()),
        ("v1_a4", &averaged.v1[1], stage3.v1_a4()),
    ] {
        assert!(
            simplify(&(ours - &theirs)).is_zero(),
            "{name} about phi0 = {}: the averaged formula and the time-domain expansion disagree",
            phi0.name()
        );
    }
    averaged
}
