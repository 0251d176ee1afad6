//! The Chebyshev machinery of the expansion in the angle: the moments' coefficient tables of
//! each degree, the DCT-I, Chebyshev coefficients and values, the tails and the evaluation.

use crate::asymptotics::exact::*;
use std::sync::OnceLock;

/// The first degree of the expansion in the angle.
pub const START_DEGREE: usize = 16;
/// The largest degree before the vehicle counts as unresolved.
pub const MAX_DEGREE: usize = 1024;

/// The moments' coefficient tables of one degree n: row j holds the coefficients of T_j(t) of
/// each moment, k = 0..=n.
#[derive(Debug)]
pub(super) struct Moments {
    /// nu_k (odd k) or mu_k (even k), (n/2 + 1) x (n + 1).
    pub(super) first: Vec<f64>,
    /// lambda_k for even k = 2i, (n/2 + 1) x (n/2 + 1).
    pub(super) second: Vec<f64>,
}

pub(super) const DEGREES: usize = (MAX_DEGREE / START_DEGREE).trailing_zeros() as usize + 1;

pub(super) fn index(n: usize) -> usize {
    (n / START_DEGREE).trailing_zeros() as usize
}

/// cos(k pi / n) for k = 0..=n/2.
pub(super) fn chebyshev_nodes(n: usize) -> &'static [f64] {
    static NODES: [OnceLock<Vec<f64>>; DEGREES] = [const { OnceLock::new() }; DEGREES];
    NODES[index(n)].get_or_init(|| {
        (0..=n / 2)
            .map(|k| (std::f64::consts::PI * k as f64 / n as f64).cos())
            .collect()
    })
}

pub(super) fn moments(n: usize) -> &'static Moments {
    static TABLES: [OnceLock<Moments>; DEGREES] = [const { OnceLock::new() }; DEGREES];
    TABLES[index(n)].get_or_init(|| moment_tables(n))
}

pub(super) fn moment_tables(n: usize) -> Moments {
    use std::f64::consts::PI;
    let d = n / 2;
    // Gauss-Chebyshev: (1/pi) int_0^pi F(cos th) dth = mean of F at th_j = (j + 1/2) pi / m,
    // exact for F of degree < 2m (the integrands have degree <= n + 2). They are even in
    // cos th, so the m/2 nodes with cos th > 0 suffice; LANES of them at once.
    let m = (n + 4).next_multiple_of(2 * LANES);
    let gauss: Vec<f64> = (0..m / 2)
        .map(|j| ((j as f64 + 0.5) * PI / m as f64).cos())
        .collect();
    // one row of values per Lobatto node in t = 2 r^2 - 1, t_i = cos(i pi / d); the rows are
    // independent and the largest tables take a noticeable time, so they share the cores
    let row = |&i: &usize| {
        let r = ((1.0 + (i as f64 * PI / d as f64).cos()) / 2.0)
            .max(0.0)
            .sqrt();
        // per-lane partial sums over the Gauss nodes, summed across the lanes at the end
        let mut first = vec![[0.0; LANES]; n + 1];
        let mut second = vec![[0.0; LANES]; n + 1];
        for c in gauss.chunks_exact(LANES) {
            let x: [f64; LANES] = std::array::from_fn(|l| r * c[l]);
            let even: [f64; LANES] = std::array::from_fn(|l| 1.0 - c[l] * c[l]);
            let odd: [f64; LANES] = std::array::from_fn(|l| if r > 0.0 { c[l] / r } else { 0.0 });
            let (mut previous, mut t) = ([1.0; LANES], x);
            for l in 0..LANES {
                first[0][l] += even[l];
                second[0][l] += 1.0;
            }
            for k in 1..=n {
                if k > 1 {
                    let next: [f64; LANES] =
                        std::array::from_fn(|l| 2.0 * x[l] * t[l] - previous[l]);
                    (previous, t) = (t, next);
                }
                let weight = if k % 2 == 0 { &even } else { &odd };
                for l in 0..LANES {
                    first[k][l] += t[l] * weight[l];
                }
                if k % 2 == 0 {
                    for l in 0..LANES {
                        second[k][l] += t[l];
                    }
                }
            }
        }
        let mean = |lanes: &[f64; LANES]| lanes.iter().sum::<f64>() / (m / 2) as f64;
        let mut first: Vec<f64> = first.iter().map(mean).collect();
        let second: Vec<f64> = second.iter().map(mean).collect();
        if r == 0.0 {
            // nu_k(0) = T_k'(0) / 2 = k (-1)^((k-1)/2) / 2
            for (k, f) in first.iter_mut().enumerate().skip(1).step_by(2) {
                *f = k as f64 * if (k / 2) % 2 == 0 { 0.5 } else { -0.5 };
            }
        }
        (first, second)
    };
    let rows = crate::parallel::parallel_map(&(0..=d).collect::<Vec<_>>(), row, |_, _| {});
    let (firsts, seconds): (Vec<Vec<f64>>, Vec<Vec<f64>>) = rows.into_iter().unzip();
    let flatten = |rows: Vec<Vec<f64>>| -> Vec<Complex64> {
        rows.into_iter()
            .flatten()
            .map(|v| Complex64::new(v, 0.0))
            .collect()
    };
    let (values_first, values_second) = (flatten(firsts), flatten(seconds));
    // values at the d + 1 nodes -> coefficients in T_j(t), column by column
    let to_coefficients = |values: &[Complex64], columns: &mut dyn Iterator<Item = usize>| {
        // (the caller holds the thread's plans)
        let mut plans = Plans::new();
        let mut out = vec![0.0; (d + 1) * (n + 1)];
        for k in columns {
            let column: Vec<Complex64> = (0..=d).map(|i| values[i * (n + 1) + k]).collect();
            for (j, c) in chebyshev_coefficients(&column, &mut plans)
                .into_iter()
                .enumerate()
            {
                out[j * (n + 1) + k] = c.re;
            }
        }
        out
    };
    let second = to_coefficients(&values_second, &mut (0..=n).step_by(2));
    Moments {
        first: to_coefficients(&values_first, &mut (0..=n)),
        second: (0..=d)
            .flat_map(|j| (0..=d).map(move |i| (j, 2 * i)))
            .map(|(j, k)| second[j * (n + 1) + k])
            .collect(),
    }
}

/// sum_k a_k b_k with independent partial sums (a plain fold is one serial chain of adds).
pub(super) fn dot(a: &[f64], b: &[f64]) -> f64 {
    let mut lanes = [0.0; LANES];
    let (a_chunks, b_chunks) = (a.chunks_exact(LANES), b.chunks_exact(LANES));
    let tail: f64 = a_chunks
        .remainder()
        .iter()
        .zip(b_chunks.remainder())
        .map(|(x, y)| x * y)
        .sum();
    for (x, y) in a_chunks.zip(b_chunks) {
        for l in 0..LANES {
            lanes[l] += x[l] * y[l];
        }
    }
    lanes.iter().sum::<f64>() + tail
}

/// Y_j = x_0 + (-1)^j x_n + 2 sum_{0<k<n} x_k cos(pi j k / n), j = 0..=n, by an FFT of size 2n
/// (real and imaginary parts are two independent series).
pub(super) fn dct1(x: &[Complex64], plans: &mut Plans) -> Vec<Complex64> {
    let n = x.len() - 1;
    let mut e = Vec::with_capacity(2 * n);
    e.extend_from_slice(x);
    e.extend(x[1..n].iter().rev());
    plans.get(2 * n).0.process(&mut e);
    e.truncate(n + 1);
    e
}

/// Chebyshev coefficients of the values at x_k = cos(k pi / n).
pub(super) fn chebyshev_coefficients(values: &[Complex64], plans: &mut Plans) -> Vec<Complex64> {
    let n = values.len() - 1;
    let mut c = dct1(values, plans);
    for (j, cj) in c.iter_mut().enumerate() {
        *cj /= if j == 0 || j == n {
            2.0 * n as f64
        } else {
            n as f64
        };
    }
    c
}

/// The values at x_k = cos(k pi / n) of a Chebyshev series of degree n.
pub(super) fn chebyshev_values(c: &[Complex64], plans: &mut Plans) -> Vec<Complex64> {
    let n = c.len() - 1;
    let mut scaled = c.to_vec();
    scaled[0] *= 2.0;
    scaled[n] *= 2.0;
    dct1(&scaled, plans).into_iter().map(|y| y / 2.0).collect()
}

/// The largest of the last three of the n + 1 coefficients, in magnitude.
pub(super) fn tail_of(c: impl Iterator<Item = f64>, n: usize) -> f64 {
    c.skip(n - 2).fold(0.0f64, |m, x| m.max(x.abs()))
}

pub(super) fn largest(c: impl Iterator<Item = f64>) -> f64 {
    c.fold(0.0f64, |m, x| m.max(x.abs()))
}

/// The series without its trailing coefficients below a thousandth of the error `bound`, their
/// sum added to `rounding`.
pub(super) fn chop(mut c: Vec<f64>, rounding: f64, bound: f64) -> (Vec<f64>, f64) {
    let mut dropped = 0.0;
    while c.len() > 1 && dropped + c[c.len() - 1].abs() <= 1e-3 * bound {
        dropped += c.pop().unwrap().abs();
    }
    (c, rounding + dropped)
}

/// Clenshaw at `LANES` points at once (independent chains, for the vector units).
pub(super) fn evaluate_lanes(c: &[f64], t: &[f64; LANES]) -> [f64; LANES] {
    let (mut b1, mut b2) = ([0.0; LANES], [0.0; LANES]);
    for &ck in c.iter().skip(1).rev() {
        for l in 0..LANES {
            (b1[l], b2[l]) = (2.0 * t[l] * b1[l] - b2[l] + ck, b1[l]);
        }
    }
    std::array::from_fn(|l| t[l] * b1[l] - b2[l] + c[0])
}

pub(super) const LANES: usize = 8;

/// Clenshaw: sum_j c_j T_j(t).
pub(super) fn evaluate(c: &[f64], t: f64) -> f64 {
    let (mut b1, mut b2) = (0.0, 0.0);
    for &ck in c.iter().skip(1).rev() {
        (b1, b2) = (2.0 * t * b1 - b2 + ck, b1);
    }
    t * b1 - b2 + c[0]
}

/// The model's values at the nodes of one degree: f1, f2, f3, c.
pub(super) struct NodeValues {
    pub(super) f: [Vec<f64>; 4],
}

/// The Chebyshev series of f3 at the nodes and H = eps_max int_0 f3 dx at the nodes (the
/// exponent of the integrating factor); None where e^H overflows.
pub(super) fn exponent(
    f3: &[f64],
    n: usize,
    eps_max: f64,
    plans: &mut Plans,
) -> Option<(Vec<Complex64>, Vec<Complex64>)> {
    let f3_series = chebyshev_coefficients(
        &f3.iter()
            .map(|&v| Complex64::new(v, 0.0))
            .collect::<Vec<_>>(),
        plans,
    );
    // H = eps_max int f3 dx: int T_0 = T_1, int T_1 = T_2 / 4, int T_k = (T_{k+1}/(k+1) -
    // T_{k-1}/(k-1)) / 2; the last term (degree n + 1) is below the tail
    let at = |k: usize| if k <= n { f3_series[k].re } else { 0.0 };
    let mut h = vec![Complex64::new(0.0, 0.0); n + 1];
    for (k, hk) in h.iter_mut().enumerate().skip(1) {
        let coefficient = if k == 1 {
            at(0) - at(2) / 2.0
        } else {
            (at(k - 1) - at(k + 1)) / (2.0 * k as f64)
        };
        *hk = Complex64::new(eps_max * coefficient, 0.0);
    }
    // H(phi0) = 0: T_k(0) = (-1)^(k/2) for even k, 0 for odd
    h[0].re = -(2..=n)
        .step_by(2)
        .map(|k| if (k / 2) % 2 == 0 { h[k].re } else { -h[k].re })
        .sum::<f64>();
    let big_h = chebyshev_values(&h, plans);
    if big_h
        .iter()
        .any(|g| g.re.abs().is_nan() || g.re.abs() >= 600.0)
    {
        return None;
    }
    Some((f3_series, big_h))
}

/// The moment sums of the kept weights `w` (of the first factor) and even coefficients `even_l`
/// (of the second): T_j(t) enters the moments of T_k only for k >= 2j - 1; lambda_k only for
/// even k.
pub(super) fn moment_sums(
    tables: &Moments,
    n: usize,
    w: &[f64],
    even_l: &[f64],
) -> (Vec<f64>, Vec<f64>) {
    let (used, used_l, d) = (w.len(), even_l.len(), n / 2);
    let first: Vec<f64> = (0..=used / 2)
        .map(|j| {
            let from = (2 * j).saturating_sub(1);
            dot(
                &tables.first[j * (n + 1) + from..j * (n + 1) + used],
                &w[from..used],
            )
        })
        .collect();
    let second: Vec<f64> = (0..used_l)
        .map(|j| {
            dot(
                &tables.second[j * (d + 1) + j..j * (d + 1) + used_l],
                &even_l[j..used_l],
            )
        })
        .collect();
    (first, second)
}
