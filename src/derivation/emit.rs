//! Stage 5: emitted code. Rust comes from Symbolica's evaluator ([`straight_line`]); one
//! expression walker ([`Printer`]) renders an atom as LaTeX or plain text for the documents;
//! [`RustFile`] and [`MarkdownFile`] collect items, each with a doc comment that says what it
//! is and where it comes from.

use super::algebra::natural_number;
use symbolica::evaluate::{ExportedInstructions, Instruction, Slot};
use symbolica::prelude::*;

#[derive(Clone, Copy, PartialEq)]
pub enum Dialect {
    Latex,
    /// Plain text for reports: `alpha^2`, `3/2`.
    Plain,
}

fn latex_name(name: &str) -> String {
    let greek = [
        "alpha", "beta", "eta", "kappa", "theta", "phi", "zeta", "eps",
    ];
    let (stem, index) = name.split_at(name.trim_end_matches(|c: char| c.is_ascii_digit()).len());
    let stem = match stem {
        "cphi" => return "\\cos\\phi".into(),
        "sphi" => return "\\sin\\phi".into(),
        "eps" => "\\varepsilon".to_string(),
        s if greek.contains(&s) => format!("\\{s}"),
        s => s.to_string(),
    };
    if index.is_empty() {
        stem
    } else {
        format!("{stem}_{{{index}}}")
    }
}

/// (is_negative, magnitude as text)
fn number(a: AtomView, d: Dialect) -> (bool, String) {
    let text = format!("{a}");
    let (neg, mag) = match text.strip_prefix('-') {
        Some(m) => (true, m.to_string()),
        None => (false, text),
    };
    let out = match (mag.split_once('/'), d) {
        (Some((n, q)), Dialect::Latex) => format!("\\frac{{{n}}}{{{q}}}"),
        (None, Dialect::Latex | Dialect::Plain) => mag,
        (Some((n, q)), Dialect::Plain) => format!("{n}/{q}"),
    };
    (neg, out)
}

pub struct Printer<'a> {
    pub dialect: Dialect,
    pub rename: &'a dyn Fn(&str) -> String,
}

impl Printer<'_> {
    fn var(&self, a: AtomView) -> String {
        let name = a
            .get_symbol()
            .expect("symbol")
            .get_stripped_name()
            .to_string();
        match self.dialect {
            Dialect::Plain => (self.rename)(&name),
            Dialect::Latex => latex_name(&name),
        }
    }

    /// Renders `a`; the bool is true when the text is negative (a leading minus was taken off).
    fn signed(&self, a: AtomView) -> (bool, String) {
        match a {
            AtomView::Num(_) => number(a, self.dialect),
            AtomView::Var(_) => (false, self.var(a)),
            AtomView::Add(_) => (false, format!("({})", self.sum(a))),
            AtomView::Mul(mul) => {
                let mut neg = false;
                let (mut num, mut den): (Vec<String>, Vec<String>) = (vec![], vec![]);
                for factor in mul.iter() {
                    if let AtomView::Num(_) = factor {
                        let (n, text) = number(factor, self.dialect);
                        neg ^= n;
                        if text != "1" {
                            num.insert(0, text);
                        }
                        continue;
                    }
                    match factor {
                        AtomView::Pow(p)
                            if natural_number(p.get_base_exp().1).is_some_and(|e| e < 0) =>
                        {
                            let (b, e) = p.get_base_exp();
                            den.push(self.power(b, -natural_number(e).unwrap()));
                        }
                        _ => num.push(self.signed(factor).1),
                    }
                }
                let sep = if self.dialect == Dialect::Latex {
                    " "
                } else {
                    " * "
                };
                let numerator = if num.is_empty() {
                    self.one()
                } else {
                    num.join(sep)
                };
                if den.is_empty() {
                    return (neg, numerator);
                }
                let text = match self.dialect {
                    Dialect::Plain => format!("{numerator} / ({})", den.join(" * ")),
                    Dialect::Latex => format!("\\frac{{{numerator}}}{{{}}}", den.join(" ")),
                };
                (neg, text)
            }
            AtomView::Pow(p) => {
                let (b, e) = p.get_base_exp();
                let e = natural_number(e).expect("integer exponent");
                if e < 0 {
                    let den = self.power(b, -e);
                    let text = match self.dialect {
                        Dialect::Plain => format!("(1 / {den})"),
                        Dialect::Latex => format!("\\frac{{1}}{{{den}}}"),
                    };
                    (false, text)
                } else {
                    (false, self.power(b, e))
                }
            }
            AtomView::Fun(_) => panic!("no functions are expected in emitted expressions: {a}"),
        }
    }

    /// The terms of a sum joined by their signs, without enclosing parentheses.
    fn sum(&self, a: AtomView) -> String {
        let AtomView::Add(add) = a else {
            return self.signed(a).1;
        };
        let mut out = String::new();
        for (i, term) in add.iter().enumerate() {
            let (neg, text) = self.signed(term);
            out += match (i, neg) {
                (0, false) => "",
                (0, true) => "-",
                (_, false) => " + ",
                (_, true) => " - ",
            };
            out += &text;
        }
        out
    }

    fn one(&self) -> String {
        "1".into()
    }

    fn power(&self, base: AtomView, e: i64) -> String {
        let (neg, b) = self.signed(base);
        let b = if neg { format!("(-{b})") } else { b };
        match (e, self.dialect) {
            (1, _) => b,
            (_, Dialect::Plain) => format!("{b}^{e}"),
            (_, Dialect::Latex) => {
                let b = if b.starts_with('(') {
                    format!("\\left{}\\right)", &b[..b.len() - 1])
                } else {
                    b
                };
                format!("{b}^{{{e}}}")
            }
        }
    }

    pub fn print(&self, a: &Atom) -> String {
        if let AtomView::Add(_) = a.as_atom_view() {
            return self.sum(a.as_atom_view());
        }
        let (neg, text) = self.signed(a.as_atom_view());
        if neg { format!("-{text}") } else { text }
    }
}

/// A Rust source file of generated items.
pub struct RustFile {
    buf: String,
}

impl RustFile {
    pub fn new(summary: &str) -> Self {
        RustFile {
            buf: format!(
                "// @generated by build.rs (src/derivation) with Symbolica. Do not edit by hand:\n\
                 // change the derivation and rebuild with the `derive` feature.\n// {summary}\n\n"
            ),
        }
    }

    pub fn append_raw(&mut self, code: &str) {
        self.buf += code;
        self.buf += "\n";
    }

    /// A function `name(args) -> ret` whose body is `prelude` followed by the expression `body`.
    pub fn append_fn(
        &mut self,
        doc: &str,
        name: &str,
        args: &str,
        ret: &str,
        prelude: &str,
        body: &str,
    ) {
        for line in doc.lines() {
            self.buf += &format!("/// {line}\n")
                .replace("///  ", "/// ")
                .replace("/// \n", "///\n");
        }
        self.buf += &format!(
            "#[allow(unused_variables, clippy::all)]\npub fn {name}({args}) -> {ret} {{\n{prelude}\n{body}\n}}\n\n"
        );
    }

    /// As [`RustFile::append_fn`], with the body computed from `exprs` by [`straight_line`]
    /// and returned as `shape` of the outputs' names.
    #[allow(clippy::too_many_arguments)]
    pub fn append_computed(
        &mut self,
        doc: &str,
        name: &str,
        args: &str,
        ret: &str,
        prelude: &str,
        exprs: &[Atom],
        shape: impl Fn(&[String]) -> String,
    ) {
        let (statements, outputs) = straight_line(exprs);
        let body = format!("{statements}{}", shape(&outputs));
        self.append_fn(doc, name, args, ret, prelude, &body);
    }

    /// Formatted with prettyplease so that long expressions break over lines deterministically.
    pub fn finish(self) -> String {
        let file = syn::parse_file(&self.buf)
            .unwrap_or_else(|e| panic!("emitted Rust does not parse: {e}"));
        let header: String = self
            .buf
            .lines()
            .take_while(|l| l.starts_with("//"))
            .map(|l| format!("{l}\n"))
            .collect();
        format!("{header}\n{}", prettyplease::unparse(&file))
    }
}

/// A Markdown file with LaTeX display math.
#[derive(Default)]
pub struct MarkdownFile {
    pub buf: String,
}

impl MarkdownFile {
    pub fn heading(&mut self, level: usize, text: &str) {
        self.buf += &format!("{} {text}\n\n", "#".repeat(level));
    }
    pub fn paragraph(&mut self, text: &str) {
        self.buf += &format!("{text}\n\n");
    }
    pub fn equation(&mut self, lhs: &str, rhs: &str) {
        self.buf += &format!("$$\n{lhs} = {rhs}\n$$\n\n");
    }
}

/// Iterations of Symbolica's search for a Horner scheme (seeded, so the output is reproducible).
const HORNER_ITERATIONS: usize = 100;

/// Straight-line Rust that evaluates every expression of `exprs` at once: Symbolica's evaluator
/// puts the sums in a Horner scheme over the most frequent variables and eliminates the common
/// subexpressions across all of them; its instruction list is printed as `let` statements
/// (`t*` temporaries, which may be rebound; `o*` outputs). Every free symbol becomes an input of
/// the same name, so the caller's prelude must bind them. Returns the statements and the names
/// holding the outputs, in the order of `exprs`.
pub fn straight_line(exprs: &[Atom]) -> (String, Vec<String>) {
    let mut symbols: Vec<Symbol> = exprs
        .iter()
        .flat_map(|e| e.get_all_symbols(false))
        .collect::<std::collections::HashSet<_>>()
        .into_iter()
        .collect();
    symbols.sort_by_key(|s| s.get_stripped_name().to_string());
    let params: Vec<Atom> = symbols.iter().map(|s| Atom::var(*s)).collect();
    let names: Vec<String> = symbols
        .iter()
        .map(|s| s.get_stripped_name().to_string())
        .collect();
    let evaluator = Atom::evaluator_multiple(exprs, &params)
        .horner_iterations(HORNER_ITERATIONS)
        .cores(1)
        .build()
        .unwrap_or_else(|e| panic!("no evaluator for the emitted expressions: {e:?}"));
    let exported: ExportedInstructions<_> = evaluator.export_instructions();
    let constant = |i: usize| {
        let c = &exported.constants[i];
        assert!(
            c.im.is_zero(),
            "complex constant {c:?} in a real expression"
        );
        let text = format!("{}", c.re);
        let (neg, mag) = match text.strip_prefix('-') {
            Some(m) => (true, m.to_string()),
            None => (false, text),
        };
        let mag = match mag.split_once('/') {
            Some((n, d)) => format!("({n}.0 / {d}.0)"),
            None => format!("{mag}.0"),
        };
        if neg { format!("(-{mag})") } else { mag }
    };
    let slot = |s: &Slot| match *s {
        Slot::Param(i) => names[i].clone(),
        Slot::Const(i) => constant(i),
        Slot::Temp(i) => format!("t{i}"),
        Slot::Out(i) => format!("o{i}"),
    };
    let mut out = String::new();
    for instruction in &exported.instructions {
        let (target, value) = match instruction {
            Instruction::Add(o, args, _) => {
                (o, args.iter().map(slot).collect::<Vec<_>>().join(" + "))
            }
            Instruction::Mul(o, args, _) => {
                // numbers first: `2.0 * alpha`
                let mut factors: Vec<String> = args.iter().map(slot).collect();
                factors.sort_by_key(|f| !f.starts_with(|c: char| c.is_ascii_digit() || c == '('));
                let minus_one = factors.iter().position(|f| f == "(-1.0)");
                match minus_one {
                    Some(k) if factors.len() > 1 => {
                        let rest: Vec<&str> = factors
                            .iter()
                            .enumerate()
                            .filter(|(i, _)| *i != k)
                            .map(|(_, f)| f.as_str())
                            .collect();
                        let product = rest.join(" * ");
                        if rest.len() == 1 {
                            (o, format!("-{product}"))
                        } else {
                            (o, format!("-({product})"))
                        }
                    }
                    _ => (o, factors.join(" * ")),
                }
            }
            Instruction::Pow(o, b, e, _) => {
                let b = slot(b);
                let value = match *e {
                    -1 => format!("1.0 / {b}"),
                    2 => format!("{b} * {b}"),
                    e if e < 0 => format!("1.0 / {b}.powi({})", -e),
                    e => format!("{b}.powi({e})"),
                };
                (o, value)
            }
            Instruction::Assign(o, v) => (o, slot(v)),
            other => panic!("unexpected instruction in an emitted expression: {other}"),
        };
        out += &format!("let {} = {value};\n", slot(target));
    }
    let outputs = (0..exprs.len()).map(|i| format!("o{i}")).collect();
    (out, outputs)
}

/// `[o0, o1, ...]`
pub fn vector_of(outputs: &[String]) -> String {
    format!("[{}]", outputs.join(", "))
}

/// Row-major `[[...], ...]` with `cols` columns.
pub fn matrix_of(outputs: &[String], cols: usize) -> String {
    let rows: Vec<String> = outputs.chunks(cols).map(vector_of).collect();
    format!("[{}]", rows.join(", "))
}
