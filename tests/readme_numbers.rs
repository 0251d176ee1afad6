//! The README quotes only computed numbers: those of `figures/summary.json` (written by
//! `twistcar figures`; `tests/figures.rs` checks it is what the current code computes) and of
//! `benches/last_run.json` (written by `cargo bench --bench twistcar -- --json`, with the machine it ran on), and
//! the first build's times of `benches/first_build.json` (written by `benches/first_build.sh`).
use serde_json::Value;
use std::path::Path;

fn read_json(path: &Path) -> Value {
    serde_json::from_str(&std::fs::read_to_string(path).unwrap()).unwrap()
}

fn root() -> &'static Path {
    Path::new(env!("CARGO_MANIFEST_DIR"))
}

/// A located transition as the README prints it.
fn transition(t: &Value) -> String {
    let omega = t["omega"].as_f64().unwrap();
    if t["located"] == false {
        format!("{omega:.3} rad/s (a run in the bracket failed)")
    } else if t["clean"] == false {
        format!("{omega:.4} rad/s (not a single frequency)")
    } else {
        format!("{omega:.4} rad/s")
    }
}

fn figure_sentences(s: &Value) -> Vec<String> {
    let s5 = &s["section5"];
    let (v, p, paper) = (&s5["vector"], &s5["printed"], &s5["paper"]);
    let f = |x: &Value| x.as_f64().unwrap();
    let fig5a = &s["fig5a"];
    let fig5c = &s["fig5c"];
    assert_eq!(
        v["rear_skids_fig6"], false,
        "the README says the rear never skids at 2.5"
    );
    assert_eq!(
        v["front_always_skids_fig7"], true,
        "the README says the front always skids at 6"
    );
    let e = &s["errata"];
    vec![
        format!(
            "`twistcar errata` checks {} printed formulas and statements: {} disagree, {} unresolved, {} agree.",
            e["entries"], e["disagrees"], e["unresolved"], e["agrees"]
        ),
        format!(
            "| Delta theta at omega = 2.5 / 6 rad/s | {:.1} / {:.1} deg | {:.1} / {:.1} deg | {} / {} deg |",
            f(&v["delta_theta_deg_fig6"]),
            f(&v["delta_theta_deg_fig7"]),
            f(&p["delta_theta_deg_fig6"]),
            f(&p["delta_theta_deg_fig7"]),
            paper["delta_theta_deg_fig6"],
            paper["delta_theta_deg_fig7"],
        ),
        format!(
            "| both axles skid from | {} | {} | about {} rad/s |",
            transition(&v["both_skid_appears"]),
            transition(&p["both_skid_appears"]),
            paper["both_skid_appears"]
        ),
        format!(
            "| no-skid state gone from | {} | {} | about {} rad/s |",
            transition(&v["no_skid_last_disappears"]),
            transition(&p["no_skid_last_disappears"]),
            paper["no_skid_gone"]
        ),
        format!(
            "| rear axle alone skids | from {} to {} | from {} to {} | not mentioned |",
            transition(&v["rear_skid_first_appears"]),
            transition(&v["rear_skid_last_disappears"]),
            transition(&p["rear_skid_first_appears"]),
            transition(&p["rear_skid_last_disappears"]),
        ),
        format!(
            "at both ends of every bracket, the run from rest and {} seeded starts reach at most {} and {} distinct steady motions (vector, printed)",
            v["summary"]["transition_starts"],
            v["max_motions_at_transitions"],
            p["max_motions_at_transitions"]
        ),
        format!(
            "the front skids for {:.0}% of the period",
            f(&v["front_skid_percent_fig6"])
        ),
        {
            let straight = &v["straight_fig6"];
            assert_eq!(
                straight["converged"], true,
                "the README quotes a steady motion"
            );
            let s = f(&straight["distance_per_cycle"]);
            format!(
                "About the straight configuration the same robot at omega = 2.5 rad/s (vector variant) turns through Delta theta = {:.1} deg per period against {:.1} deg about phi = 0, and moves S = {:.3} m per cycle against {:.3} m{}; no axle skids for {:.0}% of its period.",
                f(&straight["delta_theta_deg"]),
                f(&v["delta_theta_deg_fig6"]),
                s,
                f(&v["distance_per_cycle_fig6"]),
                if s < 0.0 { " (backwards)" } else { "" },
                f(&straight["no_skid_percent"])
            )
        },
        format!(
            "negative (the wheel would lift) for {:.0}% (vector) and {:.0}% (printed) of the period",
            f(&v["lifted_percent"]),
            f(&p["lifted_percent"])
        ),
        format!(
            "S < 0 (the vehicle moves backwards) at grid frequencies up to {:.2} rad/s, and up to {:.2} rad/s the body turns a full revolution or more per cycle",
            f(&v["max_omega_with_negative_S"]),
            f(&v["max_omega_with_full_turn"])
        ),
        format!(
            "alpha = {:.3}, eta1 = {:.3}, kappa = {:.3} and reverses for beta1 in about ({:.2}, {:.2})",
            f(&fig5a["disc"]["alpha"]),
            f(&fig5a["disc"]["eta1"]),
            f(&fig5a["disc"]["kappa"]),
            f(&fig5a["disc_reversal_beta1"][0]),
            f(&fig5a["disc_reversal_beta1"][1]),
        ),
        format!(
            "the largest v1_a2 over beta1 is {:.1e}",
            f(&fig5a["text_case_max_v1_a2"])
        ),
        format!(
            "changes sign at eps = {:.3}, the 4th-order series at eps0 = {:.3} (the printed a4 of eq 26 would put it at {:.3})",
            f(&fig5c["simulated_sign_change_eps"]),
            f(&fig5c["series_eps0"]),
            f(&fig5c["printed_eq26_eps0"])
        ),
        {
            let estimate = |order: u64| {
                fig5c["series_estimates"]
                    .as_array()
                    .unwrap()
                    .iter()
                    .find(|e| e[0].as_u64() == Some(order))
                    .map(|e| f(&e[1]))
                    .unwrap()
            };
            format!(
                "The exact mean acceleration (`twistcar reversal`) changes sign at eps = {:.6}; the series truncated at orders 4, 6, 8, 10 put the reversal at {:.4}, {:.4}, {:.4}, {:.4}, and its radius of convergence is {:.3}.",
                f(&fig5c["exact_reversal_eps"]),
                estimate(4),
                estimate(6),
                estimate(8),
                estimate(10),
                f(&fig5c["radius_of_convergence"])
            )
        },
    ]
}

/// The continuation's sentences of the section on stability and continuation.
fn continuation_sentences(s: &Value) -> Vec<String> {
    let s5 = &s["section5"];
    let c = |v: &str| &s5[v]["continuation"];
    let (v, p) = (c("vector"), c("printed"));
    let f = |x: &Value| x.as_f64().unwrap();
    let grazing = |c: &Value| -> Vec<f64> {
        c["bifurcations"]
            .as_array()
            .unwrap()
            .iter()
            .filter(|b| b["kind"] == "grazing" && b["located"] == true)
            .map(|b| f(&b["omega"]))
            .collect()
    };
    let list = |xs: &[f64]| {
        xs.iter()
            .map(|x| format!("{x:.6}"))
            .collect::<Vec<_>>()
            .join(", ")
    };
    // the grazing points that no transition of the sweep is
    let unmatched = |c: &Value| -> Vec<f64> {
        let matched: Vec<f64> = c["matches"]
            .as_array()
            .unwrap()
            .iter()
            .filter_map(|m| m["grazing_omega"].as_f64())
            .collect();
        grazing(c)
            .into_iter()
            .filter(|g| !matched.contains(g))
            .collect()
    };
    for x in [v, p] {
        assert_eq!(
            x["all_stable"], true,
            "the README says every point is stable"
        );
        assert_eq!(
            x["stopped"],
            Value::Null,
            "the README says the branch reaches 8.5"
        );
        let other: Vec<&Value> = x["bifurcations"]
            .as_array()
            .unwrap()
            .iter()
            .filter(|b| b["kind"] != "grazing")
            .collect();
        assert!(
            other.is_empty(),
            "the README names grazing points only: {other:?}"
        );
    }
    vec![
        format!(
            "- every point of both branches is stable: the largest Floquet multiplier modulus along them is {:.3} (vector) and {:.3} (printed), and no fold or multiplier crossing is detected;",
            f(&v["largest_modulus"]),
            f(&p["largest_modulus"])
        ),
        format!(
            "- grazing bifurcations, located to 1e-9 rad/s: vector at {} rad/s; printed at {} rad/s;",
            list(&grazing(v)),
            list(&grazing(p))
        ),
        format!(
            "- each of the {} (vector) and {} (printed) skid-state transitions that the sweep brackets on runs from rest is one of them where the same state appears or disappears: {} and {} matched, the farthest {:.1e} rad/s from the sweep's bracket midpoint (whose bracket is 1e-4 rad/s wide);",
            v["transitions"],
            p["transitions"],
            v["transitions_matched"],
            p["transitions_matched"],
            f(&v["largest_difference"]).max(f(&p["largest_difference"]))
        ),
        format!(
            "- the grazing points no transition matches ({} rad/s, vector; {} rad/s, printed) change the order of the skid states, not which occur: the no-skid interval between the front axle's stop and the rear axle's start closes, and beyond it the front's stop makes the rear skid at once, which a sweep that records which states occur cannot see.",
            list(&unmatched(v)),
            list(&unmatched(p))
        ),
    ]
}

/// The rolling-resistance table's rows: Section 2's robot at each resistance level.
fn rolling_sentences(s: &Value) -> Vec<String> {
    let f = |x: &Value| x.as_f64().unwrap();
    s["rolling"]
        .as_array()
        .unwrap()
        .iter()
        .map(|l| {
            assert_eq!(
                l["failed_amplitudes"], 0,
                "the README shows no failed amplitude"
            );
            format!(
                "| {} N s/m | {:.7} m/s | {:.7} m/s | {:.4e} | {:.1} s | {:.1e} m/s |",
                l["k"],
                f(&l["mean_v1"]),
                f(&l["series_mean_v1"]),
                f(&l["multiplier"]),
                f(&l["settle_time_s"]),
                f(&l["run_minus_exact"])
            )
        })
        .collect()
}

/// The comparison with Bizyaev, Borisov and Mamaev's equations: the largest differences.
fn roller_racer_sentences(s: &Value) -> Vec<String> {
    let r = &s["roller_racer"];
    let e = |key: &str| format!("{:.0e}", r[key].as_f64().unwrap());
    vec![format!(
        "In the run behind `figures/summary.json` (`roller_racer`: {} seeded vehicles each without and with resistance, both labellings, {} periods from rest) the largest differences were {} of the run's largest |v1| in v1(t) and {} of its largest turn in the heading; relative ones of {} in the mean acceleration, {} in C against c and {} in D, {} in the steady <v1> and {} in the Floquet multiplier.",
        r["cases"],
        r["periods_from_rest"].as_f64().unwrap(),
        e("v1_from_rest"),
        e("heading_from_rest"),
        e("mean_acceleration"),
        e("drag_rate"),
        e("drag_phi_term"),
        e("steady_mean_v1"),
        e("multiplier"),
    )]
}

/// The first build's times, from `benches/first_build.json` (written by
/// `benches/first_build.sh`).
fn first_build_sentences(b: &Value) -> Vec<String> {
    let minutes = |key: &str| {
        let s = b[key].as_f64().unwrap().round() as u64;
        format!("{} min {:02} s", s / 60, s % 60)
    };
    assert_eq!(
        b["second_command_rebuilt_library"], false,
        "the README says the second command does not build the crate's library again"
    );
    assert!(
        b["test_binaries_failed"] == 0 && b["test_binaries_passed"].as_u64().unwrap() > 0,
        "the README's times are those of a run whose tests passed"
    );
    vec![format!(
        "On a fresh clone with an empty target folder ({}; `benches/first_build.json`, written by `benches/first_build.sh`) the first command took {} (the build, the derivation's {:.1} s and the figures) and the second {} (the test targets' build and the tests).",
        b["machine"].as_str().unwrap(),
        minutes("first_command_seconds"),
        b["derivation_seconds"].as_f64().unwrap(),
        minutes("second_command_seconds"),
    )]
}

fn bench_sentences(b: &Value) -> Vec<String> {
    let m = &b["machine"];
    let mut out = vec![format!(
        "`cargo bench --bench twistcar -- --peer-python PATH --json` on a {}, {} cores (one run; each time is the best of the runs shown, a peer runs as often as its Rust counterpart; `benches/last_run.json`):",
        m["cpu"].as_str().unwrap(),
        m["cores"]
    )];
    for row in b["benchmarks"].as_array().unwrap() {
        let t = row["seconds"].as_f64().unwrap();
        let runs = match row["repeats"].as_u64().unwrap() {
            1 => "one run".to_string(),
            n => format!("best of {n}"),
        };
        let time = if t < 1e-3 {
            format!("{:.0} ns ({runs})", t * 1e9)
        } else {
            format!("{:.1} ms ({runs})", t * 1e3)
        };
        let peer = match (
            row["scipy_seconds_same_run"].as_f64(),
            row["speedup_vs_scipy"].as_f64(),
        ) {
            (Some(s), Some(r)) => format!("{:.2} s, {r:.0}x", s),
            _ => "no peer".into(),
        };
        out.push(format!(
            "| {} | {time} | {peer} |",
            row["name"].as_str().unwrap()
        ));
    }
    let seconds = |name: &str| {
        b["benchmarks"]
            .as_array()
            .unwrap()
            .iter()
            .find(|r| r["name"] == name)
            .and_then(|r| r["seconds"].as_f64())
            .unwrap_or_else(|| panic!("no bench row `{name}`"))
    };
    out.push(format!(
        "In that run the expansion in the angle computed the 200 x 200 exact reversal map {:.0}x faster than the quadrature's 64-amplitude scan it replaced.",
        seconds("the same map by the quadrature's 64-amplitude scan it replaced")
            / seconds("exact reversal map 200 x 200 to eps = pi (compute, all cores)")
    ));
    out
}

#[test]
fn readme_numbers_are_the_computed_ones() {
    let readme = std::fs::read_to_string(root().join("README.md")).unwrap();
    let committed = read_json(&root().join("figures/summary.json"));
    let bench = read_json(&root().join("benches/last_run.json"));
    let first_build = read_json(&root().join("benches/first_build.json"));
    assert_eq!(
        bench["peers_measured"], true,
        "the README's speed table needs a peer run"
    );
    let missing: Vec<String> = figure_sentences(&committed)
        .into_iter()
        .chain(continuation_sentences(&committed))
        .chain(rolling_sentences(&committed))
        .chain(roller_racer_sentences(&committed))
        .chain(bench_sentences(&bench))
        .chain(first_build_sentences(&first_build))
        .filter(|s| !readme.contains(s.as_str()))
        .collect();
    assert!(missing.is_empty(), "README lacks:\n{}", missing.join("\n"));
}
