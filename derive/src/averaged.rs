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
//! integral. Every factor but phi'^2 = eps^2 cos^2 t is a function of x = d = eps sin t alone,
//! so the products are taken as power series in x with parameter coefficients, without trig
//! symbols:
//!
//! ```text
//!   e^-G q = -eps sin t P(x) + eps^2 cos^2 t R(x),    P = e^-G f1,  R = e^-G f2,
//!   <e^-G q>_k = -P_(k-1) <sin^k t> + R_(k-2) <sin^(k-2) t cos^2 t>,    <h(x)>_k = h_k <sin^k t>,
//! ```
//!
//! with <sin^a t cos^b t> = (a-1)!! (b-1)!! / (a+b)!! for even a, b (0 otherwise). The product
//! of the two averaged series gives a2, a4, a6.
//!
//! Every coefficient is kept as one fraction and never expanded: an expanded fraction is a sum
//! of terms over the same denominator, which the rational-function arithmetic then combines
//! term by term (that made this stage most of the derivation's time).
//!
//! This path shares nothing with stage 3 (which integrates v2' = F2, v4' = F4 in time) but the
//! reduction, so a2 and a4 from here are required to equal stage 3's: the build fails otherwise.

use crate::algebra::{int, rational, simplify, substitute};
use crate::expansion::{Expander, Expansion, Phi0, Series};
use crate::reduction::Reduction;
use crate::symbols::Symbols;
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

/// The product of two series, each coefficient brought to one fraction (the coefficients are
/// rational in the parameters; without common denominators the products grow quickly).
fn product(a: &Series, b: &Series) -> Series {
    (0..a.len())
        .map(|k| simplify(&(0..=k).fold(int(0), |acc, j| acc + &a[j] * &b[k - j])))
        .collect()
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

/// The series in x = eps sin t of a function of phi: the eps^k coefficient of `series` is
/// f_k sin^k t (the input enters only through d = eps sin t), and the result's x^k one is f_k.
fn in_x(series: &Series, ex: &Expander) -> Series {
    let at = |c: &Atom, st: i64| simplify(&substitute(c, &[(Atom::var(ex.st), int(st))]));
    series
        .iter()
        .enumerate()
        .map(|(k, c)| {
            let f = at(c, 1);
            assert!(
                simplify(&(at(c, 2) - &f * int(1 << k))).is_zero(),
                "a function of phi must be a series in eps sin t"
            );
            f
        })
        .collect()
}

/// <h(x)> for x = eps sin t: the eps^k coefficient is h_k <sin^k t>.
fn average_in_x(h: &Series) -> Series {
    h.iter()
        .enumerate()
        .map(|(k, c)| c * trig_average(k as u32, 0))
        .collect()
}

pub fn derive(s: &Symbols, red: &Reduction, stage3: &Expansion) -> Averaged {
    let phi0 = stage3.phi0;
    let ex = Expander::new(s, red, phi0, ORDER);
    let [f1, f2, f3] = red
        .f123
        .each_ref()
        .map(|f| in_x(&ex.rational_series(f), &ex));
    // G(x) = int_0^x f3: the x^(k+1) coefficient is f3_k / (k + 1)
    let mut g = vec![int(0); ORDER + 1];
    for k in 0..ORDER {
        g[k + 1] = &f3[k] * rational(1, k as i64 + 1);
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
    let c_v = in_x(&ex.rational_series(&c_v), &ex);

    let down_factor = exp_series(&g, -1);
    let (p, r) = (product(&down_factor, &f1), product(&down_factor, &f2));
    let mut down = vec![int(0); ORDER + 1];
    for k in 1..=ORDER {
        down[k] = -&p[k - 1] * trig_average(k as u32, 0);
        if k >= 2 {
            down[k] = &down[k] + &r[k - 2] * trig_average(k as u32 - 2, 2);
        }
    }
    let up = exp_series(&g, 1);
    let means = |b: &Series| -> [Atom; 3] {
        let product = product(&down, &average_in_x(b));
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
