//! The first reversal amplitude from the expansion in the angle ([`exact::reversals`], as the
//! exact map and Figure 5d use it) against the quadrature's scan it replaced, on Figure 5d's
//! plane.

use twistcar::asymptotics::exact::{self, MAP_ROOT_TOLERANCE, ROOT_TOLERANCE};
use twistcar::asymptotics::reversal::centre;
use twistcar::scenarios::landshark_map;

const CELLS: usize = 60;
const EPS_MAX: f64 = std::f64::consts::PI;
/// The dense reference: the quadrature at this many amplitudes per cell.
const DENSE: usize = 512;
/// The scan the map used before the expansion.
const SCAN: usize = 64;

/// What one cell gave: the engine's first two sign changes, the dense scan's and the old scan's
/// first (None: that method failed).
struct Cell {
    at: String,
    engine: Option<Vec<f64>>,
    dense: Option<Option<f64>>,
    scan: Option<Option<f64>>,
    expansion: bool,
}

/// On a 60 x 60 grid over Figure 5d's plane (the Landshark's (kappa, alpha) about phi0 = pi, to
/// eps = pi), wherever both resolve: the engine's first reversal is the dense scan's (512
/// amplitudes, each sign change bisected to 1e-12) to 1e-9, and the old 64-amplitude scan's to
/// 1e-9 where that one finds the same sign change; the engine finds every first reversal the
/// dense scan finds, and one that the dense scan does not find only as the first of a pair closer
/// than the dense scan's step (which a scan misses by construction).
#[test]
fn the_engine_finds_the_reversals_a_dense_scan_finds() {
    let spec = landshark_map();
    let rows: Vec<usize> = (0..CELLS).collect();
    let cells: Vec<Cell> = twistcar::parallel::parallel_map(
        &rows,
        |&j| {
            let mut p = spec.base;
            spec.y.set(&mut p, centre(spec.y_range, CELLS, j));
            (0..CELLS)
                .map(|i| {
                    spec.x.set(&mut p, centre(spec.x_range, CELLS, i));
                    let engine = exact::reversals(
                        &p,
                        spec.phi0,
                        spec.velocity,
                        EPS_MAX,
                        MAP_ROOT_TOLERANCE,
                        2,
                        SCAN,
                    )
                    .ok();
                    let first = |scan: usize| {
                        exact::sign_changes(
                            &p,
                            spec.phi0,
                            spec.velocity,
                            EPS_MAX,
                            scan,
                            ROOT_TOLERANCE,
                            1,
                        )
                        .ok()
                        .map(|r| r.first().copied())
                    };
                    Cell {
                        at: format!("cell ({i}, {j}): kappa {}, alpha {}", p.kappa, p.alpha),
                        expansion: engine
                            .as_ref()
                            .is_some_and(|r| r.method.expansion.is_some()),
                        engine: engine.map(|r| r.amplitudes),
                        dense: first(DENSE),
                        scan: first(SCAN),
                    }
                })
                .collect::<Vec<_>>()
        },
        |_, _| {},
    )
    .into_iter()
    .flatten()
    .collect();

    let close = |a: f64, b: f64| (a - b).abs() <= 1e-9 * (1.0 + b);
    let (mut compared, mut pairs, mut by_expansion, mut against_scan) = (0, 0, 0, 0);
    for c in &cells {
        let at = &c.at;
        let (Some(engine), Some(dense)) = (&c.engine, c.dense) else {
            continue;
        };
        compared += 1;
        by_expansion += c.expansion as usize;
        match (engine.first(), dense) {
            (None, None) => {}
            (Some(&a), Some(b)) if close(a, b) => {}
            (Some(&a), d) if d.is_none_or(|b| a < b) => {
                // a pair the dense scan steps over: two sign changes within one of its steps
                let pair = engine
                    .get(1)
                    .is_some_and(|&b| b - a < EPS_MAX / DENSE as f64);
                assert!(
                    pair,
                    "{at}: the engine's {engine:?} against the dense scan's {dense:?}"
                );
                pairs += 1;
            }
            _ => panic!("{at}: the engine's {engine:?} against the dense scan's {dense:?}"),
        }
        if let (Some(&a), Some(Some(b))) = (engine.first(), c.scan)
            && dense.is_some_and(|d| close(d, b))
        {
            assert!(close(a, b), "{at}: {a} against the old scan's {b}");
            against_scan += 1;
        }
    }
    println!(
        "{compared} of {} cells compared ({by_expansion} from the expansion, the others scanned), {against_scan} against the old scan's root, {pairs} pairs the dense scan misses",
        cells.len()
    );
    // the plane's cells all resolve, nearly all by the expansion
    assert_eq!(compared, cells.len());
    assert!(by_expansion * 100 >= 99 * cells.len(), "{by_expansion}");
}
