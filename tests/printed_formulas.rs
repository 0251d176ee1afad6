//! The printed formulas the errata report shows are the ones it tests: each text in
//! `crosscheck::paper` is parsed here (an independent reader of the notation: juxtaposition
//! multiplies, `sin^2 phi` is (sin phi)^2, brackets of any kind group) and evaluated against the
//! function typed from it, at random vehicles and angles.
mod common;
use twistcar::crosscheck::paper;
use twistcar::params::Nondimensional;

/// A recursive-descent evaluator of the report's plain-text formulas.
struct Reader<'a> {
    tokens: Vec<&'a str>,
    at: usize,
    value_of: &'a dyn Fn(&str) -> f64,
}

fn tokens(text: &str) -> Vec<&str> {
    let mut out = vec![];
    let mut start = None;
    for (i, c) in text.char_indices() {
        let word = c.is_ascii_alphanumeric() || c == '.' || c == '_';
        match (word, start) {
            (true, None) => start = Some(i),
            (false, Some(s)) => {
                out.push(&text[s..i]);
                start = None;
            }
            _ => {}
        }
        if !word && !c.is_whitespace() {
            out.push(&text[i..i + c.len_utf8()]);
        }
    }
    if let Some(s) = start {
        out.push(&text[s..]);
    }
    out
}

impl Reader<'_> {
    fn peek(&self) -> Option<&str> {
        self.tokens.get(self.at).copied()
    }
    fn next(&mut self) -> &str {
        self.at += 1;
        self.tokens[self.at - 1]
    }
    fn expr(&mut self) -> f64 {
        let mut v = self.term();
        while let Some(op @ ("+" | "-")) = self.peek() {
            let minus = op == "-";
            self.next();
            let t = self.term();
            v = if minus { v - t } else { v + t };
        }
        v
    }
    fn term(&mut self) -> f64 {
        let mut v = self.power();
        loop {
            match self.peek() {
                Some("/") => {
                    self.next();
                    v /= self.power();
                }
                Some("*") => {
                    self.next();
                    v *= self.power();
                }
                Some(")" | "]" | "}" | "+" | "-") | None => return v,
                Some(_) => v *= self.power(),
            }
        }
    }
    fn exponent(&mut self) -> i32 {
        if self.peek() == Some("^") {
            self.next();
            self.next().parse().unwrap()
        } else {
            1
        }
    }
    fn power(&mut self) -> f64 {
        if self.peek() == Some("-") {
            self.next();
            return -self.power();
        }
        let base = self.atom();
        base.powi(self.exponent())
    }
    fn atom(&mut self) -> f64 {
        let t = self.next().to_string();
        match t.as_str() {
            "(" | "[" | "{" => {
                let v = self.expr();
                let close = self.next();
                assert!(matches!(close, ")" | "]" | "}"), "unbalanced at {close}");
                v
            }
            "sin" | "cos" => {
                let n = self.exponent();
                let x = self.atom();
                let f = if t == "sin" { x.sin() } else { x.cos() };
                f.powi(n)
            }
            _ => t.parse().unwrap_or_else(|_| (self.value_of)(&t)),
        }
    }
}

fn evaluate(text: &str, value_of: &dyn Fn(&str) -> f64) -> f64 {
    let mut r = Reader {
        tokens: tokens(text),
        at: 0,
        value_of,
    };
    let v = r.expr();
    assert_eq!(r.at, r.tokens.len(), "trailing tokens in {text}");
    v
}

fn names(p: &Nondimensional, zeta: f64, phi: f64) -> impl Fn(&str) -> f64 {
    let p = *p;
    move |name: &str| match name {
        "alpha" => p.alpha,
        "beta1" => p.beta1,
        "beta2" => p.beta2,
        "eta1" => p.eta1,
        "eta2" => p.eta2,
        "kappa" => p.kappa,
        "zeta" => zeta,
        "phi" => phi,
        "J1" => p.beta1 * p.beta1 + p.eta1,
        "J2" => p.beta2 * p.beta2 + p.eta2,
        other => panic!("unknown name `{other}`"),
    }
}

#[test]
fn every_printed_text_is_the_formula_its_function_evaluates() {
    let mut r = common::rng(29);
    let close = |text: &str, read: f64, typed: f64| {
        assert!(
            (read - typed).abs() <= 1e-12 * typed.abs().max(1e-300),
            "{text}: read {read}, typed {typed}"
        )
    };
    for _ in 0..50 {
        let p = common::random_nondimensional(&mut r);
        let phi: f64 = rand::Rng::random_range(&mut r, -3.0..3.0);
        for zeta in [1.0, -1.0] {
            let value_of = names(&p, zeta, phi);
            for (text, typed) in [
                (paper::TABLE1_A2_TEXT, paper::table1_a2(&p, zeta)),
                (paper::TABLE1_B2_TEXT, paper::table1_b2(&p, zeta)),
                (paper::TABLE1_A4_TEXT, paper::table1_a4(&p, zeta)),
            ] {
                close(text, evaluate(text, &value_of), typed);
            }
        }
        let value_of = names(&p, -1.0, phi);
        let half = Nondimensional { beta2: 0.5, ..p };
        let value_of_half = names(&half, -1.0, phi);
        close(
            paper::EQ24_A2_TEXT,
            evaluate(paper::EQ24_A2_TEXT, &value_of_half),
            paper::eq24_a2(&half),
        );
        close(
            paper::EQ26_A2_TEXT,
            evaluate(paper::EQ26_A2_TEXT, &value_of),
            paper::eq26_a2(p.alpha, p.kappa),
        );
        close(
            paper::EQ26_A4_TEXT,
            evaluate(paper::EQ26_A4_TEXT, &value_of),
            paper::eq26_a4(p.alpha, p.kappa),
        );
        for (text, typed) in paper::TABLE2_TEXT.iter().zip(paper::table2(phi, &p)) {
            close(text, evaluate(text, &value_of), typed);
        }
    }
}

/// The report shows each of them.
#[test]
fn the_errata_report_shows_every_printed_formula() {
    let report = twistcar::crosscheck::errata::independent_entries();
    let printed: Vec<&str> = report.iter().map(|e| e.printed.as_str()).collect();
    let mut texts = vec![
        paper::TABLE1_A2_TEXT,
        paper::TABLE1_B2_TEXT,
        paper::TABLE1_A4_TEXT,
        paper::EQ24_A2_TEXT,
        paper::EQ26_A2_TEXT,
        paper::EQ26_A4_TEXT,
    ];
    texts.extend(paper::TABLE2_TEXT);
    for text in texts {
        assert!(
            printed.iter().any(|p| p.contains(text)),
            "not shown: {text}"
        );
    }
}
