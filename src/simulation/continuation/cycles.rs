//! The skid-state cycle of a period and the scales of the Poincare section's state: what the
//! corrector and the bifurcation location share with the branch.

use crate::simulation::floquet::PiecewiseSmooth;
use crate::simulation::floquet::body_frame::{BodyFrame, PoincareImage};
use crate::simulation::hybrid::{HybridModel, MODE_NAMES, Mode, mode_index};

/// The skid-state sequence of a period, as a cycle of modes from t = 0 (consecutive repeats
/// merged).
pub fn mode_cycle(image: &PoincareImage, period: f64) -> Vec<Mode> {
    let mut cycle = vec![image.start_mode];
    for s in image.run.switches.iter().filter(|s| s.t < period) {
        if cycle.last() != Some(&s.to) {
            cycle.push(s.to);
        }
    }
    if cycle.len() > 1 && cycle.first() == cycle.last() {
        cycle.pop();
    }
    cycle
}

/// The cycle with its smallest rotation first, so that cycles that differ only by where
/// t = 0 falls compare equal.
pub fn canonical_cycle(cycle: &[Mode]) -> Vec<String> {
    let names: Vec<String> = cycle.iter().map(|m| mode_label(*m)).collect();
    (0..names.len())
        .map(|r| {
            let mut rotated = names.clone();
            rotated.rotate_left(r);
            rotated
        })
        .min()
        .unwrap_or_default()
}

/// A mode's name with its slip directions, e.g. "rear_skid(+)".
pub fn mode_label(m: Mode) -> String {
    use crate::simulation::hybrid::Axle;
    let sign = |a: Axle| match a {
        Axle::Skid(s) if s > 0 => "+",
        Axle::Skid(_) => "-",
        Axle::Stick => "",
    };
    let name = MODE_NAMES[mode_index(m)];
    match m {
        [Axle::Stick, Axle::Stick] => name.to_string(),
        [Axle::Skid(_), Axle::Stick] => format!("{name}({})", sign(m[0])),
        [Axle::Stick, Axle::Skid(_)] => format!("{name}({})", sign(m[1])),
        _ => format!("{name}({}{})", sign(m[0]), sign(m[1])),
    }
}

/// The scales of z at a model.
pub(crate) fn scales(model: &HybridModel) -> [f64; 3] {
    BodyFrame { model }.scales()
}
