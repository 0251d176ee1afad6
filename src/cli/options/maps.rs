//! The options of map and figures: planes and output folders.

use super::*;

/// `twistcar map`.
pub struct MapOptions {
    pub spec: MapSpec,
    /// The exact map beside the 4th-order one, if asked.
    pub exact: Option<ExactMapKind>,
    pub markers: Vec<(f64, f64, String)>,
    /// The picture, SVG or PNG by its extension.
    pub picture: PathBuf,
    pub csv: PathBuf,
    /// The block of rows this run computes; a shard of several writes no picture.
    pub shard: Shard,
    pub shard_source: ShardSource,
    /// The command line without its output and shard flags (recorded in the sidecar); set by
    /// the dispatcher.
    pub command: Vec<String>,
}

/// `MIN:MAX` with MIN < MAX.
fn range(text: &str, flag: &'static str) -> Result<(f64, f64)> {
    let (a, b) = text
        .split_once(':')
        .ok_or_else(|| invalid(flag, format!("must be MIN:MAX, got `{text}`")))?;
    let number = |s: &str| {
        s.trim()
            .parse::<f64>()
            .map_err(|_| invalid(flag, format!("`{s}` is not a number")))
    };
    let (a, b) = (number(a)?, number(b)?);
    if !(a.is_finite() && b.is_finite() && a < b) {
        return Err(invalid(flag, format!("must have MIN < MAX, got {a}:{b}")));
    }
    Ok((a, b))
}

fn marker(text: &str) -> Result<(f64, f64, String)> {
    let bad = || {
        invalid(
            "marker",
            format!("must be two finite numbers X,Y, got `{text}`"),
        )
    };
    let (x, y) = text.split_once(',').ok_or_else(bad)?;
    let (x, y): (f64, f64) = (
        x.trim().parse().map_err(|_| bad())?,
        y.trim().parse().map_err(|_| bad())?,
    );
    if !(x.is_finite() && y.is_finite()) {
        return Err(bad());
    }
    Ok((x, y, format!("({x}, {y})")))
}

impl TryFrom<&MapArgs> for MapOptions {
    type Error = OptionError;
    fn try_from(a: &MapArgs) -> Result<Self> {
        let x = Axis::parse(&a.x).map_err(|e| invalid("x", e))?;
        let y = Axis::parse(&a.y).map_err(|e| invalid("y", e))?;
        if x == y {
            return Err(invalid("y", "must differ from `--x`"));
        }
        let (x_range, y_range) = (range(&a.x_range, "x-range")?, range(&a.y_range, "y-range")?);
        for (flag, n) in [("nx", a.nx), ("ny", a.ny)] {
            if !(1..=MAX_CELLS_PER_AXIS).contains(&n) {
                return Err(invalid(
                    flag,
                    format!("must lie in [1, {MAX_CELLS_PER_AXIS}], got {n}"),
                ));
            }
        }
        // the fixed parameters: the mapped two are filled from the ranges so they need no flag
        let mut spec = a.params.spec();
        spec.nondimensional[x.0] = Some(0.5 * (x_range.0 + x_range.1));
        spec.nondimensional[y.0] = Some(0.5 * (y_range.0 + y_range.1));
        let base = nondimensional(&spec)?;
        // every computed cell centre must lie inside the bounds; the extreme ones suffice
        for (axis, range, n, flag) in [(x, x_range, a.nx, "x-range"), (y, y_range, a.ny, "y-range")]
        {
            for centre in [
                crate::results::cell_centre(range, n, 0),
                crate::results::cell_centre(range, n, n - 1),
            ] {
                let mut p = base;
                axis.set(&mut p, centre);
                p.validate().map_err(|e| {
                    invalid(
                        flag,
                        format!(
                            "{}:{} puts a cell centre at {} = {centre}, outside its bounds ({e})",
                            range.0,
                            range.1,
                            axis.name()
                        ),
                    )
                })?;
            }
        }
        let phi0 = phi0(a.phi0, &spec)?;
        let markers = a.marker.iter().map(|m| marker(m)).collect::<Result<_>>()?;
        warn_angles("eps", a.eps.as_slice(), std::f64::consts::PI, "pi");
        if a.reversal {
            warn_angles("eps-max", &[a.eps_max], std::f64::consts::PI, "pi");
        }
        if !(a.exact && a.eps.is_some()) {
            for (flag, given) in [("rolling", &a.rolling), ("track", &a.track)] {
                if given.is_some() {
                    return Err(invalid(flag, "needs `--exact --eps E`"));
                }
            }
        }
        let exact = match (a.exact, a.eps, a.reversal) {
            (false, None, false) => None,
            (false, _, _) => return Err(invalid("eps", "and `--reversal` need `--exact`")),
            (true, Some(_), true) | (true, None, false) => {
                return Err(invalid("exact", "needs one of `--eps E` and `--reversal`"));
            }
            (true, Some(eps), false) => {
                let eps = bounded("eps", eps, "(0, 100] rad", eps > 0.0 && eps <= 100.0)?;
                // the map's resistance is nondimensional, as its parameters are
                Some(match resistance(&a.rolling, &a.track)? {
                    None => ExactMapKind::SignAt(eps),
                    Some(r) if r.is_none() => {
                        return Err(invalid("rolling", "needs RHO1 + RHO2 > 0"));
                    }
                    Some(r) => ExactMapKind::SteadyAt { eps, resistance: r },
                })
            }
            (true, None, true) => {
                let eps_max = bounded(
                    "eps-max",
                    a.eps_max,
                    "(0, 100] rad",
                    a.eps_max > 0.0 && a.eps_max <= 100.0,
                )?;
                if !(4..=10_000).contains(&a.scan) {
                    return Err(invalid(
                        "scan",
                        format!("must lie in [4, 10000], got {}", a.scan),
                    ));
                }
                Some(ExactMapKind::Reversal {
                    eps_max,
                    scan: a.scan,
                })
            }
        };
        let (shard, shard_source) =
            Shard::resolve(a.shard.as_deref(), |name| std::env::var(name).ok())?;
        let picture = picture_file(&a.out, "out")?;
        let csv = output_file(
            &a.csv.clone().unwrap_or_else(|| a.out.with_extension("csv")),
            "csv",
        )?;
        Ok(Self {
            spec: MapSpec {
                base,
                phi0,
                velocity: velocity_of(a.velocity),
                x,
                y,
                x_range,
                y_range,
                nx: a.nx,
                ny: a.ny,
            },
            exact,
            markers,
            picture,
            csv,
            shard,
            shard_source,
            command: vec![],
        })
    }
}

/// `twistcar figures`: the output folder (created by the command if missing).
pub fn figures_folder(out: &Path) -> Result<PathBuf> {
    if out.exists() && !out.is_dir() {
        return Err(invalid(
            "out",
            format!("{} is a file, not a folder", out.display()),
        ));
    }
    Ok(out.to_path_buf())
}
