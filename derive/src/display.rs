//! Rendering of derived expressions for readers (`closed_forms.md`, the errata's plain text), in
//! the paper's layout: a rational function as one fraction with a rational constant, monomial
//! factors and polynomial factors above and below; each polynomial collected by powers of
//! alpha (as Table 1 and eqs 24/26 are) and its factor sign normalised so that its first term
//! is positive (`(1 - alpha)^3`, not `(-1 + alpha)^3` under a minus sign); `\cos^2\phi` for the
//! trig symbols' powers.
//!
//! The plain-text rendering is parsed back by Symbolica and compared with the expression it came
//! from ([`checked_plain`]), so the layout cannot change what a formula says.

use crate::algebra::{natural_number, simplify};
use std::collections::BTreeMap;
use symbolica::prelude::*;

/// Display order of the symbols: alpha first (the collecting variable), then the paper's
/// parameters, then the trig symbols; others alphabetically after them.
const ORDER: [&str; 15] = [
    "alpha", "zeta", "beta1", "beta2", "eta1", "eta2", "kappa", "rho1", "rho2", "delta1", "delta2",
    "cphi", "sphi", "ctheta", "stheta",
];
const COLLECT: &str = "alpha";

fn rank(name: &str) -> (usize, String) {
    let k = ORDER.iter().position(|n| *n == name).unwrap_or(ORDER.len());
    (k, name.to_string())
}

/// A rational number as (negative, numerator, denominator) text.
fn rational(a: AtomView) -> (bool, String, String) {
    let text = format!("{a}");
    let (neg, mag) = match text.strip_prefix('-') {
        Some(m) => (true, m.to_string()),
        None => (false, text),
    };
    match mag.split_once('/') {
        Some((n, d)) => (neg, n.to_string(), d.to_string()),
        None => (neg, mag, "1".to_string()),
    }
}

/// Sort key of a term: degree, then (symbol rank, minus its power) in rank order.
type OrderKey = (i64, Vec<((usize, String), i64)>);

/// One term of an expanded polynomial: sign, rational coefficient, symbols with exponents.
#[derive(Clone)]
struct Term {
    neg: bool,
    num: String,
    den: String,
    /// (name, exponent), sorted by [`rank`].
    vars: Vec<(String, i64)>,
}

impl Term {
    fn of(a: AtomView) -> Term {
        let mut t = Term {
            neg: false,
            num: "1".into(),
            den: "1".into(),
            vars: vec![],
        };
        let mut visit = |f: AtomView| match f {
            AtomView::Num(_) => {
                let (neg, n, d) = rational(f);
                (t.neg, t.num, t.den) = (neg, n, d);
            }
            AtomView::Var(_) => t.vars.push((symbol_name(f), 1)),
            AtomView::Pow(p) => {
                let (b, e) = p.get_base_exp();
                let e = natural_number(e).expect("integer exponent in a polynomial term");
                t.vars.push((symbol_name(b), e));
            }
            other => panic!("not a monomial factor: {other}"),
        };
        match a {
            AtomView::Mul(m) => m.iter().for_each(&mut visit),
            other => visit(other),
        }
        t.vars.sort_by_key(|(n, _)| rank(n));
        t
    }

    fn power_of(&self, name: &str) -> i64 {
        self.vars.iter().find(|(n, _)| n == name).map_or(0, |v| v.1)
    }

    fn without(&self, name: &str) -> Term {
        Term {
            vars: self
                .vars
                .iter()
                .filter(|(n, _)| n != name)
                .cloned()
                .collect(),
            ..self.clone()
        }
    }

    /// Lower degree first; then the term with the earlier-ranked symbol, higher power first.
    fn order_key(&self) -> OrderKey {
        let degree = self.vars.iter().map(|v| v.1).sum();
        (
            degree,
            self.vars.iter().map(|(n, e)| (rank(n), -e)).collect(),
        )
    }
}

fn symbol_name(a: AtomView) -> String {
    a.get_symbol()
        .expect("symbol")
        .get_stripped_name()
        .to_string()
}

#[derive(Clone, Copy, PartialEq)]
pub enum Dialect {
    Latex,
    /// Plain text for reports: `alpha^2`, `3/2`, `*` between factors.
    Plain,
}

/// The renderer: dialect and, for plain text, the names to print for symbols.
pub struct Display<'a> {
    pub dialect: Dialect,
    pub rename: &'a dyn Fn(&str) -> String,
    /// LaTeX for line breaking ([`latex_lines`]): a polynomial factor longer than this many
    /// characters leaves the fraction and follows it as `\bigl(..\bigr)^{e}`, where it can be
    /// broken at its signs; shorter ones stay in the fraction.
    pub long_factor: Option<usize>,
}

impl Display<'_> {
    fn latex(&self) -> bool {
        self.dialect == Dialect::Latex
    }

    fn times(&self) -> &'static str {
        if self.latex() { " " } else { " * " }
    }

    fn power(&self, name: &str, e: i64) -> String {
        if self.latex() {
            let trig = match name {
                "cphi" => Some(("\\cos", "\\phi")),
                "sphi" => Some(("\\sin", "\\phi")),
                "ctheta" => Some(("\\cos", "\\theta")),
                "stheta" => Some(("\\sin", "\\theta")),
                _ => None,
            };
            match (trig, e) {
                (Some((f, x)), 1) => format!("{f}{x}"),
                (Some((f, x)), e) => format!("{f}^{{{e}}}{x}"),
                (None, 1) => latex_name(name),
                (None, e) => format!("{}^{{{e}}}", latex_name(name)),
            }
        } else {
            let n = (self.rename)(name);
            if e == 1 { n } else { format!("{n}^{e}") }
        }
    }

    fn fraction_number(&self, num: &str, den: &str) -> String {
        match (den, self.latex()) {
            ("1", _) => num.to_string(),
            (_, true) => format!("\\frac{{{num}}}{{{den}}}"),
            (_, false) => format!("{num}/{den}"),
        }
    }

    /// A term's magnitude (its sign is printed by the caller).
    fn term(&self, t: &Term) -> String {
        let mut parts = vec![];
        let constant = self.fraction_number(&t.num, &t.den);
        if constant != "1" || t.vars.is_empty() {
            parts.push(constant);
        }
        parts.extend(t.vars.iter().map(|(n, e)| self.power(n, *e)));
        parts.join(self.times())
    }

    /// Signed terms joined: `a - b + c`.
    fn join(&self, items: &[(bool, String)]) -> String {
        let mut out = String::new();
        for (i, (neg, text)) in items.iter().enumerate() {
            out += match (i, neg) {
                (0, false) => "",
                (0, true) => "-",
                (_, false) => " + ",
                (_, true) => " - ",
            };
            out += text;
        }
        out
    }

    fn parenthesised(&self, inner: &str, e: i64) -> String {
        match (e, self.latex()) {
            (1, _) => format!("({inner})"),
            (e, true) => format!("\\left({inner}\\right)^{{{e}}}"),
            (e, false) => format!("({inner})^{e}"),
        }
    }

    /// A polynomial collected by powers of alpha: `c0 + alpha (c1) + alpha^2 c2`.
    fn polynomial(&self, terms: &[Term]) -> String {
        let mut groups: BTreeMap<i64, Vec<Term>> = BTreeMap::new();
        for t in terms {
            groups
                .entry(t.power_of(COLLECT))
                .or_default()
                .push(t.without(COLLECT));
        }
        for g in groups.values_mut() {
            g.sort_by_key(Term::order_key);
        }
        let mut items = vec![];
        for (k, g) in &groups {
            let alpha = (*k > 0).then(|| self.power(COLLECT, *k));
            match (alpha, g.len()) {
                (None, _) => items.extend(g.iter().map(|t| (t.neg, self.term(t)))),
                (Some(a), 1) => {
                    let t = &g[0];
                    let rest = self.term(t);
                    let text = if rest == "1" {
                        a
                    } else if t.vars.is_empty() {
                        format!("{rest}{}{a}", self.times())
                    } else {
                        // the constant stays in front of alpha: `2 alpha cos(phi)`
                        let constant = self.fraction_number(&t.num, &t.den);
                        let vars: Vec<String> =
                            t.vars.iter().map(|(n, e)| self.power(n, *e)).collect();
                        let mut parts = vec![];
                        if constant != "1" {
                            parts.push(constant);
                        }
                        parts.push(a);
                        parts.extend(vars);
                        parts.join(self.times())
                    };
                    items.push((t.neg, text));
                }
                (Some(a), _) => {
                    let flip = g[0].neg;
                    let inner: Vec<(bool, String)> =
                        g.iter().map(|t| (t.neg ^ flip, self.term(t))).collect();
                    items.push((
                        flip,
                        format!(
                            "{a}{}{}",
                            self.times(),
                            self.parenthesised(&self.join(&inner), 1)
                        ),
                    ));
                }
            }
        }
        self.join(&items)
    }

    /// Renders `a` in the layout of the module doc.
    pub fn render(&self, a: &Atom) -> String {
        let mut neg = false;
        let (mut num_c, mut den_c) = ("1".to_string(), "1".to_string());
        // (symbol name or polynomial terms, exponent)
        let mut symbols: Vec<(String, i64)> = vec![];
        let mut polys: Vec<(Vec<Term>, i64)> = vec![];
        let mut factor = |f: AtomView, e: i64| match f {
            AtomView::Var(_) => symbols.push((symbol_name(f), e)),
            AtomView::Add(add) => polys.push((add.iter().map(Term::of).collect(), e)),
            other => panic!("unexpected factor {other}"),
        };
        let mut visit = |f: AtomView, neg: &mut bool| match f {
            AtomView::Num(_) => {
                let (n, p, q) = rational(f);
                *neg ^= n;
                (num_c, den_c) = (p, q);
            }
            AtomView::Pow(p) => {
                let (b, e) = p.get_base_exp();
                factor(b, natural_number(e).expect("integer exponent"));
            }
            other => factor(other, 1),
        };
        match a.as_atom_view() {
            AtomView::Mul(m) => m.iter().for_each(|f| visit(f, &mut neg)),
            other => visit(other, &mut neg),
        }
        // a lone polynomial is printed as it is; a factor of a product gets a positive lead
        let lone = symbols.is_empty() && polys.len() == 1 && polys[0].1 == 1 && num_c == "1";
        if lone && den_c == "1" {
            let mut terms = polys.pop().unwrap().0;
            if neg {
                terms.iter_mut().for_each(|t| t.neg = !t.neg);
            }
            return self.polynomial(&terms);
        }
        let mut polys: Vec<(String, i64)> = polys
            .into_iter()
            .map(|(mut terms, e)| {
                if self.leading_negative(&terms) {
                    terms.iter_mut().for_each(|t| t.neg = !t.neg);
                    if e % 2 != 0 {
                        neg = !neg;
                    }
                }
                (self.polynomial(&terms), e)
            })
            .collect();
        symbols.sort_by_key(|(n, _)| rank(n));
        polys.sort_by_key(|(_, e)| *e < 0);
        // factors too long for one line follow the fraction, where a line break may split them
        let mut trailing = vec![];
        if let Some(limit) = self.long_factor {
            polys.retain(|(text, e)| {
                let keep = text.len() <= limit;
                if !keep {
                    trailing.push(match e {
                        1 => format!("\\bigl({text}\\bigr)"),
                        e => format!("\\bigl({text}\\bigr)^{{{e}}}"),
                    });
                }
                keep
            });
        }
        let mut numerator = vec![];
        let mut denominator = vec![];
        if num_c != "1" {
            numerator.push(num_c);
        }
        if den_c != "1" {
            denominator.push(den_c);
        }
        for (n, e) in &symbols {
            match e.signum() {
                1 => numerator.push(self.power(n, *e)),
                _ => denominator.push(self.power(n, -e)),
            }
        }
        let numerator_factors = polys.iter().filter(|(_, e)| *e > 0).count();
        let denominator_factors = polys.iter().filter(|(_, e)| *e < 0).count();
        for (text, e) in &polys {
            if *e > 0 {
                let alone = numerator.is_empty()
                    && numerator_factors == 1
                    && *e == 1
                    && trailing.is_empty();
                numerator.push(if alone && self.latex() {
                    text.clone()
                } else {
                    self.parenthesised(text, *e)
                });
            } else {
                let alone = denominator.is_empty() && denominator_factors == 1 && *e == -1;
                denominator.push(if alone && self.latex() {
                    text.clone()
                } else {
                    self.parenthesised(text, -e)
                });
            }
        }
        let sign = if neg { "-" } else { "" };
        if numerator.is_empty() && denominator.is_empty() && !trailing.is_empty() {
            return format!("{sign}{}", trailing.join(" "));
        }
        let numerator = if numerator.is_empty() {
            "1".to_string()
        } else {
            numerator.join(self.times())
        };
        let head = match (denominator.is_empty(), self.latex()) {
            (true, _) => format!("{sign}{numerator}"),
            (false, true) => format!("{sign}\\frac{{{numerator}}}{{{}}}", denominator.join(" ")),
            (false, false) => format!("{sign}{numerator} / ({})", denominator.join(" * ")),
        };
        std::iter::once(head)
            .chain(trailing)
            .collect::<Vec<_>>()
            .join(" ")
    }

    /// Whether the first printed term of the polynomial is negative.
    fn leading_negative(&self, terms: &[Term]) -> bool {
        terms
            .iter()
            .min_by_key(|t| (t.power_of(COLLECT), t.without(COLLECT).order_key()))
            .is_some_and(|t| t.neg)
    }
}

fn latex_name(name: &str) -> String {
    let greek = [
        "alpha", "beta", "eta", "kappa", "theta", "phi", "zeta", "rho", "delta",
    ];
    let (stem, index) = name.split_at(name.trim_end_matches(|c: char| c.is_ascii_digit()).len());
    let stem = match stem {
        "eps" => "\\varepsilon".to_string(),
        // a coordinate's velocity symbol (`Coordinate::qd`)
        s if s.strip_suffix('d').is_some_and(|q| greek.contains(&q)) => {
            format!("\\dot\\{}", &s[..s.len() - 1])
        }
        s if greek.contains(&s) => format!("\\{s}"),
        s => s.to_string(),
    };
    if index.is_empty() {
        stem
    } else {
        format!("{stem}_{{{index}}}")
    }
}

/// Plain text of `a` with the symbols' own names, checked: Symbolica parses it back to `a`.
pub fn checked_plain(a: &Atom) -> String {
    let text = Display {
        dialect: Dialect::Plain,
        rename: &|n| n.to_string(),
        long_factor: None,
    }
    .render(a);
    let back = symbolica::try_parse!(text.as_str())
        .unwrap_or_else(|e| panic!("the plain rendering `{text}` does not parse: {e}"));
    assert!(
        simplify(&(back - a)).is_zero(),
        "the plain rendering `{text}` differs from {a}"
    );
    text
}
