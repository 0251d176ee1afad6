//! Every figure `twistcar figures` writes: valid SVG with Unicode math labels set in glyphs the
//! bundled font has, a PNG of the stated size, legends that cover no plotted point, the same
//! bytes on a second run, and a place in the README's gallery; and every committed
//! file under `figures/` (the README's numbers in `summary.json` among them) is what a fresh
//! run writes, byte for byte.

mod common;
use serde_json::Value;
use std::path::{Path, PathBuf};

fn figures_into(dir: &Path) -> Value {
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_twistcar"))
        .args(["figures", "--out", dir.to_str().unwrap()])
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    serde_json::from_str(&std::fs::read_to_string(dir.join("summary.json")).unwrap()).unwrap()
}

/// Equal up to rounding: numbers to 1e-9 relative, everything else exactly.
fn same(a: &Value, b: &Value, at: &str) {
    match (a, b) {
        (Value::Number(x), Value::Number(y)) => {
            let (x, y) = (x.as_f64().unwrap(), y.as_f64().unwrap());
            assert!(
                (x - y).abs() <= 1e-9 * x.abs().max(y.abs()),
                "{at}: {x} vs {y}"
            );
        }
        (Value::Object(x), Value::Object(y)) => {
            assert_eq!(x.len(), y.len(), "{at}: keys differ");
            for (k, v) in x {
                same(v, &y[k], &format!("{at}.{k}"));
            }
        }
        (Value::Array(x), Value::Array(y)) => {
            assert_eq!(x.len(), y.len(), "{at}: lengths differ");
            for (i, (v, w)) in x.iter().zip(y).enumerate() {
                same(v, w, &format!("{at}[{i}]"));
            }
        }
        _ => assert_eq!(a, b, "{at}"),
    }
}

fn temp(name: &str) -> PathBuf {
    std::env::temp_dir().join(format!("twistcar-figures-{name}-{}", std::process::id()))
}

/// The text of every `<text>` element.
fn texts(svg: &str) -> Vec<String> {
    svg.split("<text")
        .skip(1)
        .filter_map(|t| {
            let body = &t[t.find('>')? + 1..];
            Some(body[..body.find("</text>")?].trim().to_string())
        })
        .collect()
}

/// (width, height) from a PNG's IHDR chunk.
fn png_size(bytes: &[u8]) -> (u32, u32) {
    assert_eq!(&bytes[..8], b"\x89PNG\r\n\x1a\n", "not a PNG");
    assert_eq!(&bytes[12..16], b"IHDR");
    let be = |i: usize| u32::from_be_bytes(bytes[i..i + 4].try_into().unwrap());
    (be(16), be(20))
}

/// ASCII names that must appear as symbols in a figure (`style::math` sets them).
const ASCII_MATH: [&str; 14] = [
    "eps", "eps0", "alpha", "beta1", "beta2", "eta1", "kappa", "theta", "omega", "lambda_i",
    "sigma_i", "phi0", "mu", "Delta",
];

/// The files of `fresh` and `committed` are the same set with the same bytes.
fn same_files_as_committed(fresh: &Path, committed: &Path) {
    let names = |dir: &Path| {
        let mut v: Vec<String> = std::fs::read_dir(dir)
            .unwrap()
            .map(|e| e.unwrap().file_name().into_string().unwrap())
            .collect();
        v.sort();
        v
    };
    let (a, b) = (names(fresh), names(committed));
    assert_eq!(a, b, "a fresh run writes other files than figures/ holds");
    let differ: Vec<&String> = a
        .iter()
        .filter(|n| {
            std::fs::read(fresh.join(n)).unwrap() != std::fs::read(committed.join(n)).unwrap()
        })
        .collect();
    assert!(
        differ.is_empty(),
        "committed figures/ differs from a fresh run in {differ:?}: run `cargo run --release -- figures` and commit"
    );
}

/// Two fresh runs: each figure checked, the runs byte-identical, every committed file under
/// figures/ byte-identical to the first run (and its summary equal up to 1e-9 relative in
/// numbers, which names the key that moved), every CSV with its sidecar.
#[test]
fn every_figure_is_valid_svg_and_png_with_unicode_labels_and_clear_legends() {
    let (a, b) = (temp("a"), temp("b"));
    let summary = figures_into(&a);
    let second = figures_into(&b);
    assert_eq!(summary["figures"], second["figures"]);
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let committed: Value =
        serde_json::from_str(&std::fs::read_to_string(root.join("figures/summary.json")).unwrap())
            .unwrap();
    same(&summary, &committed, "summary");
    same_files_as_committed(&a, &root.join("figures"));
    let font = ttf_parser::Face::parse(include_bytes!("../src/figures/DejaVuSans.ttf"), 0).unwrap();
    let figures = summary["figures"].as_array().unwrap();
    assert!(figures.len() >= 11, "{} figures", figures.len());
    let mut all_text = String::new();
    for f in figures {
        let stem = f["stem"].as_str().unwrap();
        let svg = std::fs::read_to_string(a.join(format!("{stem}.svg"))).unwrap();
        // deterministic: a second run writes the same bytes
        assert!(
            svg == std::fs::read_to_string(b.join(format!("{stem}.svg"))).unwrap(),
            "{stem}.svg differs between two runs"
        );
        let tree = twistcar::figures::render::parse_svg(&svg).unwrap();
        let size = (
            f["svg_size"][0].as_f64().unwrap(),
            f["svg_size"][1].as_f64().unwrap(),
        );
        assert_eq!(
            (tree.size().width() as f64, tree.size().height() as f64),
            size,
            "{stem}.svg"
        );
        let png = std::fs::read(a.join(format!("{stem}.png"))).unwrap();
        let expected = (
            f["png_size"][0].as_u64().unwrap() as u32,
            f["png_size"][1].as_u64().unwrap() as u32,
        );
        assert_eq!(png_size(&png), expected, "{stem}.png");
        assert_eq!(expected.0, 2 * size.0 as u32, "{stem}: print resolution");
        for text in texts(&svg) {
            for c in text.chars() {
                assert!(
                    c.is_whitespace() || font.glyph_index(c).is_some(),
                    "{stem}: no glyph for {c:?} in `{text}`"
                );
            }
            for word in text.split(|c: char| !(c.is_ascii_alphanumeric() || c == '_')) {
                assert!(
                    !ASCII_MATH.contains(&word),
                    "{stem}: `{word}` left in ASCII in `{text}`"
                );
            }
            all_text += &text;
            all_text.push('\n');
        }
        for p in f["panels"].as_array().unwrap() {
            assert_eq!(p["covered"], 0, "{stem}: legend over data in {p}");
            assert!(p["data_pixels"].as_u64().unwrap() > 0, "{stem}: {p}");
            assert!(
                p["markers_outside"].as_array().unwrap().is_empty(),
                "{stem}"
            );
        }
    }
    for symbol in [
        "φ₀", "ε", "κ", "α", "θ", "λᵢ", "σᵢ", "ω", "Δθ", "v₁", "ā", "kg m²",
    ] {
        assert!(all_text.contains(symbol), "no figure shows {symbol}");
    }
    for dir in [a, b] {
        std::fs::remove_dir_all(dir).unwrap();
    }
}

/// The committed `figures/` holds every figure as SVG and PNG, and the README shows each PNG
/// linked to its SVG.
#[test]
fn the_readme_gallery_shows_every_committed_figure() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let readme = std::fs::read_to_string(root.join("README.md")).unwrap();
    let summary: Value =
        serde_json::from_str(&std::fs::read_to_string(root.join("figures/summary.json")).unwrap())
            .unwrap();
    for f in summary["figures"].as_array().unwrap() {
        let stem = f["stem"].as_str().unwrap();
        for ext in ["svg", "png"] {
            assert!(
                root.join(format!("figures/{stem}.{ext}")).is_file(),
                "{stem}.{ext}"
            );
        }
        let entry = format!("[![{stem}](figures/{stem}.png)](figures/{stem}.svg)");
        assert!(readme.contains(&entry), "README lacks `{entry}`");
    }
}

/// The vehicle drawing's points are the model's: moved with q' (finite differences of the
/// drawing's own positions, c1 at (x, y)), they give the generated kinetic energy, no-skid rows
/// and forward speed.
#[test]
fn the_vehicle_drawing_shows_the_models_geometry() {
    use rand::Rng;
    use twistcar::figures::vehicle::points;
    use twistcar::model::dynamics::{constraint_rows, forward_speed, kinetic_energy};
    let mut r = common::rng(7);
    for _ in 0..20 {
        let p = common::random_physical(&mut r);
        let (m1, m2) = (p.m1, p.m2);
        let q: [f64; 4] = std::array::from_fn(|_| r.random_range(-2.0..2.0));
        let qd: [f64; 4] = std::array::from_fn(|_| r.random_range(-2.0..2.0));
        // the drawing's points at time s along q + s q', translated so that c1 = (x, y)
        let at = |s: f64| {
            let v = points(&p, q[2] + s * qd[2], q[3] + s * qd[3]);
            let shift = [q[0] + s * qd[0] - v.c1[0], q[1] + s * qd[1] - v.c1[1]];
            let moved = |a: [f64; 2]| [a[0] + shift[0], a[1] + shift[1]];
            (
                moved(v.p1),
                moved(v.c1),
                moved(v.c2),
                moved(v.p2),
                v.e1,
                v.e2,
            )
        };
        let h = 1e-6;
        let (a, b) = (at(h), at(-h));
        let rate =
            |x: [f64; 2], y: [f64; 2]| [(x[0] - y[0]) / (2.0 * h), (x[1] - y[1]) / (2.0 * h)];
        let (p1d, c1d, c2d, p2d) = (
            rate(a.0, b.0),
            rate(a.1, b.1),
            rate(a.2, b.2),
            rate(a.3, b.3),
        );
        let (e1, e2) = (at(0.0).4, at(0.0).5);
        let sq = |v: [f64; 2]| v[0] * v[0] + v[1] * v[1];
        let t = 0.5
            * (m1 * sq(c1d) + m2 * sq(c2d) + p.j1 * qd[2].powi(2) + p.j2 * (qd[2] + qd[3]).powi(2));
        let close = |x: f64, y: f64, what: &str| {
            assert!(
                (x - y).abs() <= 1e-7 * (1.0 + y.abs()),
                "{what}: drawing {x}, model {y}"
            )
        };
        close(t, kinetic_energy(&q, &qd, &p), "kinetic energy");
        let w = constraint_rows(&q, &p);
        let row = |k: usize| (0..4).map(|j| w[k][j] * qd[j]).sum::<f64>();
        close(
            -p1d[0] * e1[1] + p1d[1] * e1[0],
            row(0),
            "rear axle's sideways speed",
        );
        close(
            -p2d[0] * e2[1] + p2d[1] * e2[0],
            row(1),
            "front axle's sideways speed",
        );
        close(
            p1d[0] * e1[0] + p1d[1] * e1[1],
            forward_speed(&q, &qd, &p),
            "v1",
        );
    }
}
