//! The pipeline's layering, read from the source.
//!
//! - The stage order is `lib.rs`'s numbered module list (its crate docs), the utilities the
//!   modules its "utilities" sentence names; every `pub mod` of `lib.rs` is in one of them.
//! - Each stage refers only to the stages before it and to the utilities.
//! - The faces (`cli`, `figures`) refer only to `params`, `results`, `output` and the utilities:
//!   they parse, draw and print; they compute nothing.
//! - No file refers to itself through a chain of others, inside a stage too.
//!
//! A reference is any module path in the code outside comments, strings and the `#[cfg(test)]`
//! module: `crate::a::b`, `super::..`, `self::..`, a child module's name, each with its
//! grouped `{..}` branches, inside functions too. A parent's `mod child;` and `pub use
//! child::..` are containment, not references; any other use of a child is one. The tests at
//! the end plant each kind of violation in a small made-up crate and see it reported.

mod analysis;

use analysis::{Crate, cycles, sibling_cycles, stage_order, violations};
use std::collections::BTreeSet;

fn lib_rs() -> String {
    std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/src/lib.rs")).unwrap()
}

#[test]
fn every_module_of_lib_rs_is_a_stage_or_a_utility() {
    let lib = lib_rs();
    let (stages, utilities) = stage_order(&lib);
    let declared: BTreeSet<String> = lib
        .lines()
        .filter_map(|l| l.strip_prefix("pub mod "))
        .map(|l| l.trim_end_matches(';').to_string())
        .collect();
    let listed: BTreeSet<String> = stages.iter().chain(&utilities).cloned().collect();
    assert!(stages.len() >= 10, "stages read from lib.rs: {stages:?}");
    assert_eq!(declared, listed, "lib.rs's modules against its stage list");
}

#[test]
fn each_stage_refers_only_to_earlier_stages_and_the_faces_to_params_results_output() {
    let (stages, utilities) = stage_order(&lib_rs());
    let wrong = violations(&Crate::read(), &stages, &utilities);
    assert!(
        wrong.is_empty(),
        "references against the layering:\n{}",
        wrong.join("\n")
    );
}

#[test]
fn no_file_refers_to_itself_through_others() {
    let krate = Crate::read();
    let found: Vec<String> = cycles(&krate)
        .into_iter()
        .chain(sibling_cycles(&krate))
        .map(|c| c.join(", "))
        .collect();
    assert!(
        found.is_empty(),
        "files or sibling modules that refer to each other:\n{}",
        found.join("\n")
    );
}

/// A made-up crate: (module path, source).
fn planted(files: &[(&str, &str)]) -> Crate {
    Crate::from_sources(
        files
            .iter()
            .map(|(m, s)| {
                let path = m
                    .split("::")
                    .filter(|x| !x.is_empty())
                    .map(String::from)
                    .collect();
                (path, s.to_string())
            })
            .collect(),
    )
}

const PLANTED_LIB: &str = "//! 1. [`params`]: a\n//! 2. [`simulation`]: b\n//! 3. [`results`]: c\n//! 4. [`output`]: d\n//! 5. [`cli`]: e\n//!\n//! The utilities: [`csv`].\n";

fn planted_violations(files: &[(&str, &str)]) -> Vec<String> {
    let (stages, utilities) = stage_order(PLANTED_LIB);
    assert_eq!(stages, ["params", "simulation", "results", "output", "cli"]);
    assert_eq!(utilities, ["csv"]);
    violations(&planted(files), &stages, &utilities)
}

#[test]
fn a_planted_backward_reference_is_reported_however_it_is_written() {
    for code in [
        "use crate::results::Run;",
        "use crate::{csv, results::{Run, Other}};",
        "fn f() { use crate::results; }",
        "fn f() -> f64 { crate::results::value() }",
        "#[cfg(test)]\nmod tests { }\nfn after() { crate::results::value(); }",
        "fn f() { super::super::results::value(); }",
        "fn f() { let r#type = 1; crate::results::value(); }",
        "#[cfg(test)]\nmod tests;\nfn after() { crate::results::value(); }",
    ] {
        let found = planted_violations(&[
            ("params::a", code),
            ("params", "mod a;"),
            ("results", ""),
            ("csv", ""),
        ]);
        assert_eq!(found, ["params::a -> results"], "{code}");
    }
}

#[test]
fn a_path_in_a_string_or_comment_or_test_module_is_no_reference() {
    let code = "// crate::results::x\nfn f() { println!(\"crate::results\"); let c = '\"'; let r#type = r#\"crate::results\"#; }\n#[cfg(test)]\nmod tests { use crate::results; }";
    let found = planted_violations(&[("params", code), ("results", "")]);
    assert!(found.is_empty(), "{found:?}");
}

#[test]
fn a_face_that_computes_is_reported() {
    let found = planted_violations(&[
        (
            "cli",
            "use crate::{results::Request, output::text, simulation::run};",
        ),
        ("results", "use crate::simulation::run;"),
        ("output", ""),
        ("simulation", ""),
    ]);
    assert_eq!(found, ["cli -> simulation"]);
}

#[test]
fn a_planted_cycle_is_found_inside_a_stage_and_through_a_parent() {
    let inside = planted(&[
        ("simulation", "mod a; mod b;"),
        ("simulation::a", "use super::b::f;"),
        ("simulation::b", "fn g() { crate::simulation::a::h(); }"),
    ]);
    assert_eq!(cycles(&inside).len(), 1);
    // a parent that uses its child (beyond declaring and re-exporting it) and the child that
    // uses the parent
    let parent = planted(&[
        ("simulation", "mod a; pub use a::f; fn g() { a::h(); }"),
        ("simulation::a", "use super::g;"),
    ]);
    assert_eq!(cycles(&parent).len(), 1);
    let contained = planted(&[
        ("simulation", "mod a; pub use a::{f, h}; pub fn g() {}"),
        ("simulation::a", "use super::g;"),
    ]);
    assert!(cycles(&contained).is_empty());
    // two siblings, one through its child
    let siblings = planted(&[
        ("asymptotics", "mod exact; mod steady;"),
        (
            "asymptotics::exact",
            "mod map; pub use map::*; pub fn nodes() {}",
        ),
        (
            "asymptotics::exact::map",
            "use crate::asymptotics::steady::f;",
        ),
        ("asymptotics::steady", "fn f() { super::exact::nodes(); }"),
    ]);
    assert!(cycles(&siblings).is_empty());
    assert_eq!(
        sibling_cycles(&siblings),
        BTreeSet::from([vec![
            "asymptotics::exact".to_string(),
            "asymptotics::steady".to_string()
        ]])
    );
}
