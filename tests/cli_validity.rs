//! Validity warnings: where the input makes the links pass through each other, every command
//! that takes an amplitude says so on stderr and under `warnings` in its JSON.
mod common;
use common::cli::*;
use std::f64::consts::{PI, TAU};

/// Whether phi0 + eps sin t reaches a multiple of 2 pi over a period, by sampling phi finely
/// (an independent path to the library's closed-form test).
fn passes_zero(phi0: f64, eps: f64) -> bool {
    let n = 200_000;
    let turns = |t: f64| ((phi0 + eps * t.sin()) / TAU).floor();
    let first = turns(0.0);
    (1..=n).any(|i| turns(TAU * i as f64 / n as f64) != first)
        || [phi0 - eps, phi0 + eps]
            .iter()
            .any(|p| (p / TAU).fract() == 0.0)
}

/// The command's JSON and the warning lines on its stderr.
fn warned(args: &[&str]) -> (serde_json::Value, Vec<String>) {
    let out = twistcar(args);
    assert!(
        out.status.success(),
        "{args:?}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    let warnings = String::from_utf8_lossy(&out.stderr)
        .lines()
        .filter(|l| l.starts_with("warning:") && l.contains("links"))
        .map(str::to_string)
        .collect();
    (serde_json::from_slice(&out.stdout).unwrap(), warnings)
}

fn kinds(v: &serde_json::Value) -> Vec<String> {
    v["warnings"]
        .as_array()
        .unwrap_or_else(|| panic!("no `warnings` in {v}"))
        .iter()
        .map(|w| w["kind"].as_str().unwrap().to_string())
        .collect()
}

/// meanacc about pi: the amplitudes beyond pi fold the links, the others do not; the warning
/// counts them and names the smallest.
#[test]
fn meanacc_warns_of_the_amplitudes_that_fold_the_links() {
    let amplitudes = [0.5, 2.0, 3.5, 4.0];
    let folding = amplitudes.iter().filter(|&&e| passes_zero(PI, e)).count();
    assert_eq!(folding, 2, "the sampled check");
    let (v, lines) = warned(&[
        "meanacc",
        "--preset",
        "robot",
        "--phi0",
        "pi",
        "--eps",
        "0.5,2,3.5,4",
        "--json",
    ]);
    assert_eq!(kinds(&v), ["links_fold"]);
    assert_eq!(lines.len(), 1, "{lines:?}");
    assert!(
        lines[0].contains("2 of the 4 amplitudes") && lines[0].contains("eps = 3.5 rad"),
        "{}",
        lines[0]
    );
    assert_eq!(v["warnings"][0]["message"], lines[0]["warning: ".len()..]);
    let (v, lines) = warned(&[
        "meanacc", "--preset", "robot", "--phi0", "pi", "--eps", "0.5,2", "--json",
    ]);
    assert!(kinds(&v).is_empty() && lines.is_empty(), "{lines:?}");
}

/// One amplitude at a time, in every command that takes one, about both expansion points:
/// warned exactly where the sampled phi(t) passes a multiple of 2 pi.
#[test]
fn every_command_with_an_amplitude_warns_where_the_links_fold() {
    for (phi0, phi0_value, eps) in [
        ("pi", PI, "0.5"),
        ("pi", PI, "3.3"),
        ("0", 0.0, "0.5"),
        ("2", 2.0, "1.9"),
        ("2", 2.0, "2.1"),
    ] {
        let expected = passes_zero(phi0_value, eps.parse().unwrap());
        let input = ["--phi0", phi0, "--eps", eps, "--json"];
        let mut commands: Vec<Vec<&str>> = vec![
            vec!["simulate", "--preset", "robot", "--t-end", "2"],
            vec!["periodic", "--preset", "robot-hybrid", "--omega", "2.5"],
        ];
        if phi0 == "pi" || phi0 == "0" {
            commands.push(vec!["meanacc", "--preset", "robot"]);
            commands.push(vec!["steady", "--preset", "robot", "--rolling", "0.5,0.5"]);
        }
        for mut args in commands {
            args.extend(input);
            let (v, lines) = warned(&args);
            let warned_here = kinds(&v) == ["links_fold"];
            assert_eq!(warned_here, expected, "{args:?}: {}", v["warnings"]);
            assert_eq!(lines.len(), usize::from(expected), "{args:?}: {lines:?}");
        }
    }
}

/// The friction a no-skid run needs, with what its length does to it: the ideal vehicle's need
/// grows from a 10 s run to a 60 s one and the text says so; with rolling resistance the text
/// says the need settles, and two runs past the settling need the same.
#[test]
fn the_friction_a_no_skid_run_needs_is_said_with_its_growth() {
    let needed = |extra: &[&str], t_end: &str| {
        let mut args = vec!["simulate", "--preset", "robot", "--t-end", t_end];
        args.extend(extra);
        let out = twistcar(&args);
        assert!(
            out.status.success(),
            "{}",
            String::from_utf8_lossy(&out.stderr)
        );
        let text = String::from_utf8_lossy(&out.stdout).to_string();
        let mu: f64 = text
            .lines()
            .find_map(|l| l.strip_prefix("friction needed: mu = "))
            .and_then(|l| l.split_whitespace().next())
            .unwrap_or_else(|| panic!("{text}"))
            .parse()
            .unwrap();
        (mu, text)
    };
    let (short, text) = needed(&[], "10");
    let (long, _) = needed(&[], "60");
    assert!(long > short, "{short} at 10 s, {long} at 60 s");
    assert!(
        text.contains("grows with the run's length (this is the largest up to t = 10 s)"),
        "{text}"
    );
    let resisted = ["--rolling", "2,2", "--track", "0.05,0.1"];
    let (settled, text) = needed(&resisted, "30");
    let (later, _) = needed(&resisted, "60");
    assert!(text.contains("settles to its steady one"), "{text}");
    assert_eq!(settled, later, "printed to 4 digits, the need has settled");
}
