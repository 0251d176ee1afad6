//! `map`: the reversal maps (series and exact), their pictures, CSVs and sidecars.
mod common;
use common::cli::*;

#[test]
fn map_writes_png_and_csv() {
    let dir = scratch_dir("map");
    let png = dir.join("m.png");
    let r = twistcar(&[
        "map",
        "--preset",
        "landshark",
        "--phi0",
        "pi",
        "--x",
        "kappa",
        "--y",
        "alpha",
        "--x-range",
        "0:3",
        "--y-range",
        "0.01:0.99",
        "--nx",
        "60",
        "--ny",
        "40",
        "--marker",
        "1.8,0.57",
        "--marker",
        "4,0.5",
        "--out",
        png.to_str().unwrap(),
    ]);
    assert!(r.status.success(), "{}", String::from_utf8_lossy(&r.stderr));
    assert!(
        String::from_utf8_lossy(&r.stdout).contains(
            "coefficients of v1 about phi0 = pi over kappa in [0, 3] and alpha in [0.01, 0.99], 60 x 40 cells; fixed: beta1 = 0, beta2 = 0, eta1 = 1, eta2 = 1"
        ),
        "{}",
        String::from_utf8_lossy(&r.stdout)
    );
    // a marker beyond the plotted range is reported, not drawn at the edge
    let err = String::from_utf8_lossy(&r.stderr);
    assert!(
        err.contains("warning: marker at (4, 0.5) lies outside the plotted range"),
        "{err}"
    );
    assert!(!err.contains("(1.8, 0.57)"), "{err}");
    let csv = std::fs::read_to_string(dir.join("m.csv")).unwrap();
    assert_eq!(csv.lines().count(), 1 + 60 * 40);
    assert!(
        csv.lines().skip(1).any(|l| l.ends_with(",1")),
        "no reversal cell on the Landshark map"
    );
    let bad = twistcar(&[
        "map",
        "--preset",
        "landshark",
        "--phi0",
        "pi",
        "--x",
        "kappa",
        "--y",
        "nope",
        "--x-range",
        "0:3",
        "--y-range",
        "0:1",
        "--out",
        png.to_str().unwrap(),
    ]);
    assert!(!bad.status.success() && String::from_utf8_lossy(&bad.stderr).contains("--y"));
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn exact_maps_write_png_and_csv_beside_the_series_map() {
    let dir = scratch_dir("exact-map");
    let base = [
        "map",
        "--preset",
        "landshark",
        "--phi0",
        "pi",
        "--x",
        "kappa",
        "--y",
        "alpha",
        "--x-range",
        "0:3",
        "--y-range",
        "0.01:0.99",
        "--nx",
        "12",
        "--ny",
        "10",
        "--exact",
    ];
    for (extra, column) in [
        (&["--eps", "1"][..], "exact_mean_acceleration"),
        (&["--reversal", "--scan", "16"][..], "exact_reversal_eps"),
    ] {
        let png = dir.join(format!("{column}.png"));
        let args: Vec<&str> = base
            .iter()
            .copied()
            .chain(extra.iter().copied())
            .chain(["--out", png.to_str().unwrap()])
            .collect();
        let r = twistcar(&args);
        assert!(r.status.success(), "{}", String::from_utf8_lossy(&r.stderr));
        let csv = std::fs::read_to_string(png.with_extension("csv")).unwrap();
        let header = csv.lines().next().unwrap();
        assert_eq!(
            header,
            format!("kappa,alpha,a2,a4,series_reverses,{column},status")
        );
        assert_eq!(csv.lines().count(), 1 + 12 * 10);
        assert!(std::fs::metadata(&png).unwrap().len() > 1000);
    }
    let plane = [
        "map",
        "--preset",
        "landshark",
        "--x",
        "kappa",
        "--y",
        "alpha",
        "--x-range",
        "0:3",
        "--y-range",
        "0.1:0.9",
    ];
    for (extra, flag) in [
        (&["--exact"][..], "--exact"),
        (&["--eps", "1"][..], "--exact"),
        (&["--exact", "--eps", "-1"][..], "--eps"),
    ] {
        assert_refused(&[&plane[..], extra].concat(), flag);
    }
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn map_and_exact_map_csvs_have_sidecars_matching_their_headers() {
    let dir = scratch_dir("mapsidecar");
    for extra in [&[][..], &["--exact", "--eps", "1"][..]] {
        let png = dir.join("m.png");
        let mut args = vec![
            "map",
            "--preset",
            "landshark",
            "--alpha",
            "0.5",
            "--kappa",
            "1",
            "--x",
            "kappa",
            "--y",
            "alpha",
            "--x-range",
            "0:3",
            "--y-range",
            "0.1:0.9",
            "--nx",
            "8",
            "--ny",
            "6",
            "--out",
            png.to_str().unwrap(),
        ];
        args.extend_from_slice(extra);
        let r = twistcar(&args);
        assert!(r.status.success(), "{}", String::from_utf8_lossy(&r.stderr));
        let header = std::fs::read_to_string(dir.join("m.csv")).unwrap();
        let header = header.lines().next().unwrap();
        let (sidecar, names) = read_sidecar(&dir.join("m.json"));
        assert_eq!(names, header, "{extra:?}");
        assert_eq!(sidecar["parameters"]["x"]["cells"], 8);
        assert_eq!(sidecar["parameters"]["phi0_label"], "pi");
    }
    std::fs::remove_dir_all(&dir).unwrap();
}
