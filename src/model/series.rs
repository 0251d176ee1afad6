//! Fourier polynomials in time, as the expansion emits them.

#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize)]
pub enum Wave {
    Cos,
    Sin,
}

/// coeff * t^t_power * cos|sin(harmonic * t)
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize)]
pub struct FourierTerm {
    pub t_power: u32,
    pub harmonic: u32,
    pub wave: Wave,
    pub coeff: f64,
}

impl FourierTerm {
    pub fn eval(&self, t: f64) -> f64 {
        let h = self.harmonic as f64 * t;
        let wave = match self.wave {
            Wave::Cos => h.cos(),
            Wave::Sin => h.sin(),
        };
        self.coeff * t.powi(self.t_power as i32) * wave
    }
}

pub fn eval(terms: &[FourierTerm], t: f64) -> f64 {
    terms.iter().map(|term| term.eval(t)).sum()
}
