//! LaTeX of the closed forms: one line, or lines of about [`LINE_WIDTH`] source characters for
//! an `aligned` block (`generated/closed_forms.tex`, `coeffs --latex`).

use crate::display::{Dialect, Display, checked_plain};
use symbolica::prelude::*;

/// LaTeX of `a`, laid out as its [`crate::display::checked_plain`] text is.
pub fn latex(a: &Atom) -> String {
    checked_plain(a);
    Display {
        dialect: Dialect::Latex,
        rename: &|n| n.to_string(),
        long_factor: None,
    }
    .render(a)
}

/// Source characters per line of a broken formula: about one column of a two-column page.
pub const LINE_WIDTH: usize = 80;

/// LaTeX of `a` in lines of about [`LINE_WIDTH`] source characters, for an `aligned` or
/// `align*` block: the continuation lines start with their sign (`+ ...`, `- ...`). One line if
/// [`latex`] fits; otherwise the polynomial factors longer than half a line follow the fraction
/// in `\bigl(..\bigr)` (which, unlike `\left(..\right)`, may open and close on different
/// lines) and the text is broken before a sign outside any `{..}` and `\left..\right`.
/// `tests/closed_forms_tex.rs` parses the lines back and evaluates them against the emitted code.
pub fn latex_lines(a: &Atom) -> Vec<String> {
    latex_lines_within(a, LINE_WIDTH)
}

/// [`latex_lines`] for lines of `width` characters (less, where the caller adds to a line).
pub fn latex_lines_within(a: &Atom, width: usize) -> Vec<String> {
    let one = latex(a);
    if one.len() <= width {
        return vec![one];
    }
    let long = Display {
        dialect: Dialect::Latex,
        rename: &|n| n.to_string(),
        long_factor: Some(width / 2),
    }
    .render(a);
    break_lines(&long, width)
}

/// Splits `text` before ` + ` and ` - ` at brace depth 0 and outside `\\left..\\right`, each
/// line within `width` where a break allows: of the breaks in the line's second half, the one
/// at the fewest open parentheses (then the last), so that `(1 + 5 \\kappa)` stays whole.
pub fn break_lines(text: &str, width: usize) -> Vec<String> {
    let bytes = text.as_bytes();
    // (position, open parentheses there)
    let mut breaks = vec![];
    let (mut braces, mut delimiters, mut parentheses) = (0i32, 0i32, 0i32);
    for i in 0..bytes.len() {
        match bytes[i] {
            b'{' => braces += 1,
            b'}' => braces -= 1,
            b'(' => parentheses += 1,
            b')' => parentheses -= 1,
            b'\\' if text[i..].starts_with("\\left") => delimiters += 1,
            b'\\' if text[i..].starts_with("\\right") => delimiters -= 1,
            b' ' if braces == 0
                && delimiters == 0
                && i > 0
                && (text[i..].starts_with(" + ") || text[i..].starts_with(" - ")) =>
            {
                breaks.push((i, parentheses))
            }
            _ => {}
        }
    }
    let mut lines = vec![];
    let mut start = 0;
    while text.len() - start > width {
        let after: Vec<(usize, i32)> = breaks.iter().copied().filter(|b| b.0 > start).collect();
        let Some(&first) = after.first() else { break };
        let fitting = after.iter().filter(|b| b.0 - start <= width);
        let cut = fitting
            .clone()
            .filter(|b| b.0 - start >= width / 2)
            .min_by_key(|b| (b.1, std::cmp::Reverse(b.0)))
            .or_else(|| fitting.clone().next_back())
            .unwrap_or(&first)
            .0;
        lines.push(text[start..cut].to_string());
        start = cut + 1;
    }
    lines.push(text[start..].to_string());
    lines
}
