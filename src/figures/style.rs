//! One style for every figure: the bundled font, the Okabe-Ito palette, line patterns that stay
//! apart in grey print, line widths, and tick labels.
//!
//! Okabe and Ito's eight colours are told apart by readers with any of the common colour-vision
//! deficiencies; each series also gets its own dash pattern ([`Stroke`]) so that a grey print
//! keeps them apart too.

use plotters::style::{FontStyle, RGBColor};

/// The family every text is set in. The font file is bundled (`DejaVuSans.ttf`, licence beside
/// it): plotters measures text with it and the PNG is rasterised with it, so a fresh machine
/// renders the same glyphs. The SVG names the family; a viewer without it falls back to its
/// sans-serif.
pub const FONT: &str = "DejaVu Sans";
pub const FONT_DATA: &[u8] = include_bytes!("DejaVuSans.ttf");

/// SVG user units per pixel of the figure's nominal size. plotters places everything on whole
/// units, so drawing at 4 units per pixel keeps curves smooth (a quarter-pixel grid) where one
/// unit per pixel would show steps. Every length below is in pixels and passes through [`px`].
pub const UNIT: i32 = 4;

/// `n` pixels in SVG units.
pub const fn px(n: i32) -> i32 {
    n * UNIT
}

/// Font sizes, SVG units.
pub const TITLE_SIZE: f64 = 20.0 * UNIT as f64;
pub const SUBTITLE_SIZE: f64 = 15.0 * UNIT as f64;
pub const AXIS_SIZE: f64 = 17.0 * UNIT as f64;
pub const TICK_SIZE: f64 = 15.0 * UNIT as f64;
pub const LEGEND_SIZE: f64 = 15.0 * UNIT as f64;

/// Data lines, SVG units (2 px).
pub const LINE_WIDTH: u32 = 2 * UNIT as u32;

/// Okabe-Ito without yellow (too light on white): blue, vermillion, bluish green, reddish purple,
/// orange, sky blue, black.
pub const PALETTE: [RGBColor; 7] = [
    RGBColor(0, 114, 178),
    RGBColor(213, 94, 0),
    RGBColor(0, 158, 115),
    RGBColor(204, 121, 167),
    RGBColor(230, 159, 0),
    RGBColor(86, 180, 233),
    RGBColor(0, 0, 0),
];

pub const BLACK: RGBColor = RGBColor(0, 0, 0);
/// Reference lines and annotations.
pub const GREY: RGBColor = RGBColor(100, 100, 100);

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Stroke {
    Solid,
    Dashed,
    Dotted,
    LongDash,
}

impl Stroke {
    /// (dash, gap) in SVG units; `None` for a solid line.
    pub fn pattern(self) -> Option<(u32, u32)> {
        let (dash, gap) = match self {
            Stroke::Solid => return None,
            Stroke::Dashed => (8, 5),
            Stroke::Dotted => (2, 4),
            Stroke::LongDash => (16, 5),
        };
        Some((px(dash) as u32, px(gap) as u32))
    }
}

pub fn register_font() {
    static ONCE: std::sync::Once = std::sync::Once::new();
    ONCE.call_once(|| {
        plotters::style::register_font(FONT, FontStyle::Normal, FONT_DATA)
            .unwrap_or_else(|_| panic!("bundled font is valid"));
    });
}

/// Tick positions and their labels: a 1-2-2.5-5 step, the fewest decimals that tell the labels
/// apart, no "-0", and a power of ten (`1.5×10⁻⁴`) where the largest tick is below 0.01 or from 1e5.
#[derive(Clone, Debug)]
pub struct Ticks {
    pub values: Vec<f64>,
    decimals: usize,
    exponent: i32,
}

impl Ticks {
    /// About `target` ticks (at least two) within [lo, hi].
    pub fn new(lo: f64, hi: f64, target: usize) -> Ticks {
        let span = (hi - lo).abs().max(f64::MIN_POSITIVE);
        let raw = span / target.max(1) as f64;
        let magnitude = 10f64.powf(raw.log10().floor());
        let mantissa = [1.0, 2.0, 2.5, 5.0, 10.0]
            .into_iter()
            .find(|m| m * magnitude >= raw * (1.0 - 1e-9))
            .unwrap_or(10.0);
        let step = mantissa * magnitude;
        let first = (lo / step - 1e-9).ceil() as i64;
        let last = (hi / step + 1e-9).floor() as i64;
        // k step, not accumulated: 0.3 is 3 * 0.1, never 0.30000000000000004
        let values: Vec<f64> = (first..=last).map(|k| k as f64 * step).collect();
        let largest = values.iter().fold(0f64, |m, v| m.max(v.abs()));
        let exponent = if largest > 0.0 && !(1e-2..1e5).contains(&largest) {
            largest.log10().floor() as i32
        } else {
            0
        };
        let scaled_step = step / 10f64.powi(exponent);
        let mut decimals = (-(scaled_step.log10() + 1e-9).floor()).max(0.0) as usize;
        if mantissa == 2.5 {
            decimals += 1;
        }
        Ticks {
            values,
            decimals,
            exponent,
        }
    }

    pub fn label(&self, v: f64) -> String {
        let scaled = v / 10f64.powi(self.exponent);
        let text = format!("{scaled:.*}", self.decimals);
        if text
            .trim_start_matches('-')
            .chars()
            .all(|c| c == '0' || c == '.')
        {
            return "0".into();
        }
        let text = text.replace('-', "\u{2212}");
        if self.exponent == 0 {
            text
        } else {
            format!("{text}×10{}", superscript(self.exponent))
        }
    }
}

/// An integer in superscript digits: -4 as ⁻⁴.
pub fn superscript(n: i32) -> String {
    const DIGITS: [char; 10] = ['⁰', '¹', '²', '³', '⁴', '⁵', '⁶', '⁷', '⁸', '⁹'];
    let digits = n
        .unsigned_abs()
        .to_string()
        .chars()
        .map(|c| DIGITS[c.to_digit(10).unwrap() as usize])
        .collect::<String>();
    if n < 0 {
        format!("⁻{digits}")
    } else {
        digits
    }
}

/// `v` to `digits` significant digits for a subtitle or an annotation, trailing zeros dropped,
/// with a power of ten below 1e-3 or from 1e5: 0.0006919166 is 6.919×10⁻⁴.
pub fn significant(v: f64, digits: usize) -> String {
    if v == 0.0 || !v.is_finite() {
        return if v == 0.0 { "0".into() } else { v.to_string() };
    }
    let e = v.abs().log10().floor() as i32;
    let trim = |t: String| {
        if t.contains('.') {
            t.trim_end_matches('0').trim_end_matches('.').to_string()
        } else {
            t
        }
    };
    if (-3..5).contains(&e) {
        let decimals = (digits as i32 - 1 - e).max(0) as usize;
        trim(format!("{v:.decimals$}")).replace('-', "\u{2212}")
    } else {
        let mantissa = trim(format!("{:.*}", digits - 1, v / 10f64.powi(e)));
        format!("{}×10{}", mantissa.replace('-', "\u{2212}"), superscript(e))
    }
}

/// A nondimensional parameter's symbol (eq 10) for labels.
pub fn parameter_symbol(name: &str) -> &str {
    match name {
        "alpha" => "α",
        "beta1" => "β₁",
        "beta2" => "β₂",
        "eta1" => "η₁",
        "eta2" => "η₂",
        "kappa" => "κ",
        other => other,
    }
}

/// Greek and named symbols, by their ASCII names.
const SYMBOLS: [(&str, &str); 17] = [
    ("alpha", "α"),
    ("beta", "β"),
    ("eta", "η"),
    ("kappa", "κ"),
    ("eps", "ε"),
    ("epsilon", "ε"),
    ("phi", "φ"),
    ("theta", "θ"),
    ("omega", "ω"),
    ("mu", "μ"),
    ("pi", "π"),
    ("lambda", "λ"),
    ("sigma", "σ"),
    ("zeta", "ζ"),
    ("Delta", "Δ"),
    ("a_bar", "ā"),
    ("log", "log"),
];

fn subscript(text: &str) -> Option<String> {
    text.chars()
        .map(|c| match c {
            '0'..='9' => {
                Some(['₀', '₁', '₂', '₃', '₄', '₅', '₆', '₇', '₈', '₉'][c as usize - '0' as usize])
            }
            'i' => Some('ᵢ'),
            'k' => Some('ₖ'),
            'v' => Some('ᵥ'),
            _ => None,
        })
        .collect()
}

/// One word of ASCII math in Unicode: `eps0` ε₀, `lambda_i` λᵢ, `a_2k` a₂ₖ, `m^2` m², `v1` v₁.
fn math_word(word: &str) -> String {
    let (base, power) = match word.split_once('^') {
        Some((b, e)) if !b.is_empty() && e.chars().all(|c| c.is_ascii_digit() || c == '-') => {
            let e: String = e
                .chars()
                .map(|c| {
                    if c == '-' {
                        '⁻'
                    } else {
                        superscript(c.to_digit(10).unwrap() as i32)
                            .chars()
                            .next()
                            .unwrap()
                    }
                })
                .collect();
            (b, e)
        }
        _ => (word, String::new()),
    };
    let symbol = |name: &str| SYMBOLS.iter().find(|s| s.0 == name).map(|s| s.1);
    if let Some(s) = symbol(base) {
        return format!("{s}{power}");
    }
    // a letter or a symbol's name, then a subscript (optionally after '_')
    let split = base
        .char_indices()
        .find(|(_, c)| c.is_ascii_digit() || *c == '_')
        .map(|(i, _)| i);
    if let Some(i) = split {
        let (head, tail) = base.split_at(i);
        let head_symbol = symbol(head).map(str::to_string).or_else(|| {
            (head.len() == 1 && head.chars().all(|c| c.is_ascii_alphabetic()))
                .then(|| head.to_string())
        });
        let sub = tail.trim_start_matches('_');
        if let (Some(h), Some(sub), false) = (head_symbol, subscript(sub), sub.is_empty()) {
            return format!("{h}{sub}{power}");
        }
    }
    if power.is_empty() {
        word.to_string()
    } else {
        format!("{base}{power}")
    }
}

/// A label's ASCII math in Unicode, word by word (a word: letters, digits, '_' and '^'), so
/// that every figure's text is set the same way: "a_bar(v1) / eps^2" is "ā(v₁) / ε²".
pub fn math(text: &str) -> String {
    let text = text.replace("Delta theta", "Δθ").replace("sqrt(", "√(");
    let mut out = String::with_capacity(text.len());
    let mut word = String::new();
    let is_word = |c: char| c.is_ascii_alphanumeric() || c == '_' || c == '^' || (c == '-');
    for c in text.chars() {
        // '-' belongs to a word only as an exponent's sign
        if is_word(c) && (c != '-' || word.ends_with('^')) {
            word.push(c);
            continue;
        }
        if !word.is_empty() {
            out += &math_word(&word);
            word.clear();
        }
        out.push(c);
    }
    out += &math_word(&word);
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ascii_math_becomes_unicode() {
        assert_eq!(math("a_bar(v1) / eps^2"), "ā(v₁) / ε²");
        assert_eq!(math("lambda_i / (mu N_i)"), "λᵢ / (μ Nᵢ)");
        assert_eq!(math("phi0 = pi, eps0 = 0.833"), "φ₀ = π, ε₀ = 0.833");
        assert_eq!(math("log10 |a_2k|, J1 [kg m^2]"), "log₁₀ |a₂ₖ|, J₁ [kg m²]");
        assert_eq!(math("Delta theta [deg], s^-1"), "Δθ [deg], s⁻¹");
        // words that are not math stay as they are
        assert_eq!(
            math("fig5a case1 order 2k 1e-4 x-axis"),
            "fig5a case1 order 2k 1e-4 x-axis"
        );
    }

    fn labels(lo: f64, hi: f64, n: usize) -> Vec<String> {
        let t = Ticks::new(lo, hi, n);
        t.values.iter().map(|&v| t.label(v)).collect()
    }

    #[test]
    fn ticks_have_the_fewest_decimals_that_tell_them_apart() {
        assert_eq!(
            labels(0.0, 1.0, 5),
            ["0", "0.2", "0.4", "0.6", "0.8", "1.0"]
        );
        assert_eq!(labels(0.0, 80.0, 5), ["0", "20", "40", "60", "80"]);
        assert_eq!(labels(-1.0, 1.0, 4), ["−1.0", "−0.5", "0", "0.5", "1.0"]);
        assert_eq!(labels(0.0, 1.0, 4), ["0", "0.25", "0.50", "0.75", "1.00"]);
    }

    #[test]
    fn no_tick_reads_minus_zero() {
        for (lo, hi) in [(-0.3, 0.1), (-1e-17, 1.0), (-2.0, 2.0), (-3e-4, 1e-4)] {
            for l in labels(lo, hi, 6) {
                assert!(
                    !l.starts_with("−0") || l.contains('.') && l != "−0.0",
                    "{l}"
                );
                assert!(l != "−0" && !l.starts_with("−0×") && l != "-0.0", "{l}");
            }
        }
    }

    #[test]
    fn small_values_get_a_power_of_ten() {
        assert_eq!(
            labels(-3e-4, 1e-4, 4),
            ["−3×10⁻⁴", "−2×10⁻⁴", "−1×10⁻⁴", "0", "1×10⁻⁴"]
        );
        // fig 5c's zoom: ticks up to 1.25e-3 read 1.25×10⁻³, not 0.00125
        for l in labels(-2e-4, 1.4e-3, 6) {
            assert!(l == "0" || l.contains("×10⁻"), "{l}");
        }
        assert_eq!(superscript(-12), "⁻¹²");
        assert_eq!(significant(0.0006919166667, 4), "6.919×10⁻⁴");
        assert_eq!(significant(0.02500756333, 4), "0.02501");
        assert_eq!(significant(8.500000000000002, 4), "8.5");
        assert_eq!(significant(-2.5, 4), "−2.5");
    }
}
