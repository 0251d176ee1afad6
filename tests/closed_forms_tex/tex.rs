//! The LaTeX reader, written here independently of the build step's renderer: tokens, a
//! recursive-descent parser that evaluates as it reads, and the formulas of a document with
//! the emitted function each `% eval:` comment names.

use std::collections::HashMap;

/// A LaTeX formula's tokens: numbers, names (`\alpha`, `\beta_{1}`, `t`, `\dot\theta`), `\frac`, the trig
/// functions, brackets of every size as `(`/`)`, `^{k}` as a power, `+`, `-`; spacing dropped.
#[derive(Clone, Debug, PartialEq)]
pub(crate) enum Token {
    Number(f64),
    Name(String),
    Frac,
    Trig(&'static str),
    Open,
    Close,
    BraceOpen,
    BraceClose,
    Power(i32),
    Plus,
    Minus,
}

pub(crate) fn tokens(text: &str) -> Vec<Token> {
    let mut out = vec![];
    let s: Vec<char> = text.chars().collect();
    let mut i = 0;
    let word = |i: &mut usize| {
        let start = *i;
        while *i < s.len() && s[*i].is_ascii_alphabetic() {
            *i += 1;
        }
        s[start..*i].iter().collect::<String>()
    };
    while i < s.len() {
        let c = s[i];
        match c {
            ' ' | '&' | '\n' => i += 1,
            '0'..='9' | '.' => {
                let start = i;
                while i < s.len() && (s[i].is_ascii_digit() || s[i] == '.') {
                    i += 1;
                }
                out.push(Token::Number(
                    s[start..i].iter().collect::<String>().parse().unwrap(),
                ));
            }
            '+' => (out.push(Token::Plus), i += 1).1,
            '-' => (out.push(Token::Minus), i += 1).1,
            '(' | '[' => (out.push(Token::Open), i += 1).1,
            ')' | ']' => (out.push(Token::Close), i += 1).1,
            '{' if s.get(i + 1) == Some(&'}') => i += 2,
            '{' => (out.push(Token::BraceOpen), i += 1).1,
            '}' => (out.push(Token::BraceClose), i += 1).1,
            '^' => {
                assert_eq!(s[i + 1], '{', "a power in braces at {i} of {text}");
                let close = i + s[i..].iter().position(|&c| c == '}').unwrap();
                let k: String = s[i + 2..close].iter().collect();
                out.push(Token::Power(
                    k.parse()
                        .unwrap_or_else(|_| panic!("integer exponent `{k}` in {text}")),
                ));
                i = close + 1;
            }
            't' => (out.push(Token::Name("t".into())), i += 1).1,
            '\\' => {
                i += 1;
                if matches!(s[i], ',' | '\\') {
                    i += 1;
                    continue;
                }
                let name = word(&mut i);
                match name.as_str() {
                    "frac" => out.push(Token::Frac),
                    "cos" => out.push(Token::Trig("cos")),
                    "sin" => out.push(Token::Trig("sin")),
                    "left" | "right" | "bigl" | "bigr" | "quad" => {}
                    // a velocity, `\dot\theta`: the name `thetad`
                    "dot" => {
                        assert_eq!(s[i], '\\', "a name after \\dot in {text}");
                        i += 1;
                        out.push(Token::Name(format!("{}d", word(&mut i))));
                    }
                    "alpha" | "beta" | "eta" | "kappa" | "phi" | "rho" | "delta" | "theta" => {
                        let mut full = name.clone();
                        if s.get(i) == Some(&'_') {
                            let close = i + s[i..].iter().position(|&c| c == '}').unwrap();
                            full += &s[i + 2..close].iter().collect::<String>();
                            i = close + 1;
                        }
                        out.push(Token::Name(full));
                    }
                    other => panic!("unexpected command \\{other} in {text}"),
                }
            }
            other => panic!("unexpected `{other}` in {text}"),
        }
    }
    out
}

/// A recursive-descent evaluator over [`tokens`]: sum of terms, a term a product of
/// juxtaposed factors, a factor a primary with an optional power.
pub(crate) struct Reader<'a> {
    tokens: Vec<Token>,
    at: usize,
    values: &'a HashMap<String, f64>,
}

impl Reader<'_> {
    fn peek(&self) -> Option<&Token> {
        self.tokens.get(self.at)
    }
    fn next(&mut self) -> Token {
        self.at += 1;
        self.tokens[self.at - 1].clone()
    }
    fn expect(&mut self, t: Token) {
        let got = self.next();
        assert_eq!(got, t, "at token {}", self.at);
    }
    fn sum(&mut self) -> f64 {
        let mut total = 0.0;
        let mut sign = 1.0;
        if self.peek() == Some(&Token::Minus) {
            self.next();
            sign = -1.0;
        }
        loop {
            total += sign * self.product();
            match self.peek() {
                Some(Token::Plus) => sign = 1.0,
                Some(Token::Minus) => sign = -1.0,
                _ => return total,
            }
            self.next();
        }
    }
    fn product(&mut self) -> f64 {
        let mut p = self.factor();
        while matches!(
            self.peek(),
            Some(Token::Number(_) | Token::Name(_) | Token::Frac | Token::Trig(_) | Token::Open)
        ) {
            p *= self.factor();
        }
        p
    }
    fn factor(&mut self) -> f64 {
        let base = self.primary();
        if let Some(&Token::Power(k)) = self.peek() {
            self.next();
            return base.powi(k);
        }
        base
    }
    fn braced(&mut self) -> f64 {
        self.expect(Token::BraceOpen);
        let v = self.sum();
        self.expect(Token::BraceClose);
        v
    }
    fn primary(&mut self) -> f64 {
        match self.next() {
            Token::Number(x) => x,
            Token::Name(n) => *self
                .values
                .get(&n)
                .unwrap_or_else(|| panic!("no value for `{n}`")),
            Token::Frac => self.braced() / self.braced(),
            Token::Open => {
                let v = self.sum();
                self.expect(Token::Close);
                v
            }
            Token::Trig(f) => {
                let k = match self.peek() {
                    Some(&Token::Power(k)) => {
                        self.next();
                        k
                    }
                    _ => 1,
                };
                let x = self.primary();
                let y = if f == "cos" { x.cos() } else { x.sin() };
                y.powi(k)
            }
            other => panic!("unexpected {other:?} at token {}", self.at),
        }
    }
}

pub(crate) fn evaluate(text: &str, values: &HashMap<String, f64>) -> f64 {
    let mut reader = Reader {
        tokens: tokens(text),
        at: 0,
        values,
    };
    let v = reader.sum();
    assert_eq!(reader.at, reader.tokens.len(), "trailing tokens in {text}");
    v
}

/// One formula of an `align*`/`aligned` block: its left side, the right side's lines joined,
/// and the `% eval:` label above it (if any).
pub(crate) struct Formula {
    pub(crate) eval: String,
    pub(crate) lhs: String,
    pub(crate) rhs: String,
}

/// The right side of `lhs ={}& line \\ &\quad {}line ...`, without the alignment marks.
pub(crate) fn formula(eval: &str, body: &str) -> Formula {
    let lines: Vec<&str> = body.lines().map(|l| l.trim_end_matches(" \\\\")).collect();
    let (lhs, first) = lines[0]
        .split_once(" ={}& ")
        .expect("`lhs ={}& ` starts a formula");
    let mut rhs = first.to_string();
    for l in &lines[1..] {
        rhs += " ";
        rhs += l
            .strip_prefix("&\\quad {}")
            .expect("continuation `&\\quad {}`");
    }
    Formula {
        eval: eval.to_string(),
        lhs: lhs.to_string(),
        rhs,
    }
}

pub(crate) fn tex_formulas(tex: &str) -> Vec<Formula> {
    let mut out = vec![];
    for block in tex.split("% eval: ").skip(1) {
        let (eval, rest) = block.split_once('\n').unwrap();
        let body = rest
            .strip_prefix("\\begin{align*}\n")
            .and_then(|b| b.split_once("\n\\end{align*}"))
            .expect("an align* after each eval comment")
            .0;
        out.push(formula(eval, body));
    }
    out
}
