//! Independent numerical checks of the closed forms, and the errata report built on them.

pub mod errata;
pub mod mean_acceleration;
pub mod paper;
pub mod roller_racer;
pub mod verify;

/// A reproducible uniform sequence (SplitMix64), so that reports built on pseudo-random points
/// are deterministic.
pub struct Sequence(pub u64);

impl Sequence {
    /// The next number, uniform in [lo, hi).
    pub fn next(&mut self, lo: f64, hi: f64) -> f64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^= z >> 31;
        lo + (hi - lo) * (z >> 11) as f64 / (1u64 << 53) as f64
    }
}
