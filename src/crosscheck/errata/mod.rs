//! The errata report: every printed formula the derivation covers, whether it agrees with the
//! derivation, and the numerical evidence from a path independent of the symbolic algebra
//! (reduced-ODE simulation, nalgebra determinants, the vector force balance). One module per
//! group of equations, each keeping the printed formulas next to their check:
//! [`expansion`] (Section 3), [`body_frame`] (eqs 12-17), [`determinants`] and [`table3`]
//! (eq 31, Tables 2-3), [`normal_forces`] (eqs 28-29), [`reversal`] (Section 3.3's reversal
//! statements, by the exact mean acceleration); the rule is in [`verdict`].
//!
//! The verdict takes both into account ([`verdict::verdict`]): `agrees` when printed and derived
//! formulas agree and the numerical evidence backs them; `disagrees` when they differ, the
//! evidence matches the derived value and rejects the printed one; `unresolved` otherwise (the
//! evidence backs neither, or cannot tell them apart). Every sentence of evidence is built from
//! the values just computed.

pub mod body_frame;
pub mod determinants;
pub mod expansion;
mod nelder_mead;
pub mod normal_forces;
pub mod reversal;
pub mod table3;
mod table3_conditions;
pub mod verdict;

pub use determinants::{
    VANISHING, assembled_minor, generated_determinant, matching_minor, numeric_minor,
    removed_indices,
};
pub use expansion::{SERIES_ORDER_SLACK, series_error_ratio};
pub use normal_forces::{section5_comparison, static_balance_residual};
pub use verdict::*;

use crate::scenarios::Section5;

/// The whole report; runs Section 5's sweeps for eq (29).
pub fn report() -> anyhow::Result<Vec<Entry>> {
    report_with_progress(|_, _, _| {})
}

/// [`report`], calling `progress(stage, k, n)` before each of its n stages (Section 5's runs
/// first, then each group of entries).
pub fn report_with_progress(
    mut progress: impl FnMut(&str, usize, usize),
) -> anyhow::Result<Vec<Entry>> {
    let n = GROUPS.len() + 1;
    progress("Section 5's runs", 1, n);
    let s5 = Section5::compute()?;
    let mut entries = vec![];
    for (k, (stage, group)) in GROUPS.iter().enumerate() {
        progress(stage, k + 2, n);
        entries.extend(group());
    }
    Ok(with_section5(entries, &s5))
}

/// A group of entries: its name in the progress line, and the function that checks it.
type Group = (&'static str, fn() -> Vec<Entry>);

/// The groups of entries that do not need Section 5's runs, in the report's order.
const GROUPS: [Group; 6] = [
    ("the expansion", expansion::entries),
    ("the body frame", body_frame::entries),
    ("eq (26)", expansion::eq26_entries),
    ("the reversal conditions", reversal::entries),
    ("the determinants", determinants::entries),
    ("Table 3", table3::entries),
];

/// The whole report, with Section 5's results computed once by the caller.
pub fn report_with(s5: &Section5) -> Vec<Entry> {
    with_section5(independent_entries(), s5)
}

/// Every entry that does not need Section 5's runs, in the report's order.
pub fn independent_entries() -> Vec<Entry> {
    GROUPS.iter().flat_map(|(_, group)| group()).collect()
}

/// The report: `independent` ([`independent_entries`]) and the entries from Section 5's runs.
pub fn with_section5(mut independent: Vec<Entry>, s5: &Section5) -> Vec<Entry> {
    independent.push(normal_forces::eq29_entry(s5));
    independent
}
