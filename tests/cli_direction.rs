//! The direction of travel that `meanacc` and `reversal` state in words, against the no-skid
//! DAE run of `simulate`: the rear axle's displacement along its heading, the integral of the
//! simulated v1 = p1' . e1, has the stated sign (front-axle first: positive). Section 2's robot
//! about phi0 = pi goes rear-axle first; about 0 it goes front-axle first at small amplitude and
//! rear-axle first beyond its reversal.

#[path = "common/mod.rs"]
mod common;
use common::cli::*;

/// The integral of v1 over a `simulate` run of the robot about `phi0` at `eps` (m).
fn simulated_forward_travel(phi0: &str, eps: f64, name: &str) -> f64 {
    let dir = scratch_dir(name);
    let csv = dir.join("run.csv");
    let eps = eps.to_string();
    let args = [
        "simulate",
        "--preset",
        "robot",
        "--phi0",
        phi0,
        "--eps",
        &eps,
        "--t-end",
        "60",
        "--dt",
        "0.01",
        "--out",
        csv.to_str().unwrap(),
    ];
    let out = twistcar(&args);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let text = std::fs::read_to_string(&csv).unwrap();
    let mut lines = text.lines();
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    let column = header.iter().position(|h| *h == "v1").unwrap();
    let v1: Vec<f64> = lines
        .map(|l| l.split(',').nth(column).unwrap().parse().unwrap())
        .collect();
    // the trapezoid rule at the output spacing
    0.01 * (v1.iter().sum::<f64>() - 0.5 * (v1[0] + v1[v1.len() - 1]))
}

/// `meanacc --json` of the robot about `phi0` at one amplitude (default velocity).
fn meanacc_json(phi0: &str, eps: f64) -> serde_json::Value {
    json(&[
        "meanacc",
        "--preset",
        "robot",
        "--phi0",
        phi0,
        "--eps",
        &eps.to_string(),
        "--json",
    ])
}

fn meanacc_direction(phi0: &str, eps: f64) -> (String, serde_json::Value) {
    let row = meanacc_json(phi0, eps)["rows"][0].clone();
    (row["direction"].as_str().unwrap().to_string(), row)
}

#[test]
fn meanacc_states_the_direction_the_simulated_vehicle_goes() {
    for (phi0, eps, expected) in [
        ("pi", 0.5, "rear_axle_first"),
        ("0", 0.5, "front_axle_first"),
        ("0", 2.0, "rear_axle_first"),
    ] {
        let (direction, row) = meanacc_direction(phi0, eps);
        assert_eq!(direction, expected, "about {phi0} at {eps}: {row}");
        let travel = simulated_forward_travel(phi0, eps, &format!("direction-{phi0}-{eps}"));
        let simulated = if travel > 0.0 {
            "front_axle_first"
        } else {
            "rear_axle_first"
        };
        assert_eq!(
            simulated, expected,
            "about {phi0} at {eps}: travel {travel} m"
        );
        // the default velocity is v1, and v is shown beside it
        let r = meanacc_json(phi0, eps);
        assert_eq!(r["velocity"], "v1");
        assert_eq!(r["rows"][0]["exact"], row["v1"]["exact"]);
        // about pi, v grows the other way (v1_a2 = -(1 + alpha) a2): v is not the direction
        let (v, v1) = (
            row["v"]["exact"].as_f64().unwrap(),
            row["v1"]["exact"].as_f64().unwrap(),
        );
        if phi0 == "pi" {
            assert!(v * v1 < 0.0, "v {v}, v1 {v1}");
        }
    }
}

#[test]
fn the_text_says_the_direction_first_in_words() {
    let out = twistcar(&["meanacc", "--preset", "robot", "--eps", "0.5"]);
    let text = String::from_utf8(out.stdout).unwrap();
    let first = text.lines().nth(1).unwrap();
    assert!(first.contains("eps = 0.5: moves rear-axle first"), "{text}");
}

#[test]
fn reversal_splits_the_amplitudes_by_direction_as_meanacc_finds_them() {
    let r = json(&["reversal", "--preset", "robot", "--phi0", "0", "--json"]);
    assert_eq!(r["velocity"], "v1");
    let over = r["direction"].as_array().unwrap();
    assert_eq!(over.len(), 2, "{over:?}");
    // the boundary is v1's sign change
    assert_eq!(over[0]["eps_to"], r["roots"][0]);
    for d in over {
        let (from, to) = (
            d["eps_from"].as_f64().unwrap(),
            d["eps_to"].as_f64().unwrap(),
        );
        let inside = 0.5 * (from + to);
        let (direction, _) = meanacc_direction("0", inside);
        assert_eq!(d["direction"], direction, "at eps = {inside}");
    }
    let text =
        String::from_utf8(twistcar(&["reversal", "--preset", "robot", "--phi0", "pi"]).stdout)
            .unwrap();
    assert!(
        text.contains(
            "moves rear-axle first for every eps in (0, 3.141592654]: it never reverses there"
        ),
        "{text}"
    );
}

/// `simulate` and `steady` state the direction too: the simulated run's from its own mean
/// acceleration, the steady motion's from its exact <v1>, each against meanacc's (or the run's)
/// independent number.
#[test]
fn simulate_and_steady_state_the_direction() {
    for (phi0, expected) in [("pi", "rear_axle_first"), ("0", "front_axle_first")] {
        let run = json(&[
            "simulate", "--preset", "robot", "--phi0", phi0, "--eps", "0.5", "--t-end", "40",
            "--json",
        ]);
        assert_eq!(run["direction"], expected, "{run}");
        let (direction, _) = meanacc_direction(phi0, 0.5);
        assert_eq!(direction, expected);
        let steady = json(&[
            "steady",
            "--preset",
            "robot",
            "--phi0",
            phi0,
            "--eps",
            "0.5",
            "--rolling",
            "0.5,0.5",
            "--json",
        ]);
        let mean_v1 = steady["mean_v1_si"].as_f64().unwrap();
        assert_eq!(steady["direction"], expected, "<v1> = {mean_v1}");
        let resisted = json(&[
            "simulate",
            "--preset",
            "robot",
            "--phi0",
            phi0,
            "--eps",
            "0.5",
            "--rolling",
            "0.5,0.5",
            "--t-end",
            "60",
            "--json",
        ]);
        assert_eq!(resisted["direction"], expected, "{resisted}");
    }
}

/// `reversal --plot`'s title says what the sign changes found say.
#[test]
fn the_reversal_plot_title_matches_the_outcome() {
    let dir = scratch_dir("reversal-title");
    // as drawn: the names in Unicode
    for (phi0, title) in [
        (
            "pi",
            "the direction of travel (v₁) keeps its sign for ε in (0, 3.141592654]",
        ),
        (
            "0",
            "the direction of travel (v₁) changes sign at ε = 1.4127",
        ),
    ] {
        let svg = dir.join(format!("reversal-{phi0}.svg"));
        let out = twistcar(&[
            "reversal",
            "--preset",
            "robot",
            "--phi0",
            phi0,
            "--plot",
            svg.to_str().unwrap(),
        ]);
        assert!(
            out.status.success(),
            "{}",
            String::from_utf8_lossy(&out.stderr)
        );
        let text = std::fs::read_to_string(&svg).unwrap();
        assert!(
            text.contains(title),
            "about {phi0}: no `{title}` in the picture"
        );
    }
}
