//! The library's computations: for every command and figure one typed request and one
//! function that computes its typed result, each module with a runnable example. The CLI, the
//! figures and a Rust user call these; the faces only parse requests and present results.
//!
//! - [`section2`]: the no-skid runs of Figures 2 and 4.
//! - [`section3`]: Figure 5a's beta1 interval, 5b's sign map, 5c's reversal amplitudes and
//!   estimates.
//! - [`reversal_plane`]: Figure 5d's cell classes and Figure 5e's series coefficients.
//! - [`series`]: the series commands' results (`coeffs`, `meanacc`).
//! - [`reversal`]: where the direction of travel reverses (`reversal`).
//! - [`rolling`]: the steady motion with rolling resistance (`steady`, the rolling figure).
//! - [`curve`]: the exact mean acceleration and its series on a fine grid (`--plot`).
//! - [`branch`]: a branch of steady periodic motions followed in a parameter (`continue`).
//! - [`direction`]: the direction of travel in words, from the sign of v1.
//! - [`determinants`]: eq (31)'s determinant and principal minors at one angle (`dets`).
//! - [`map`]: maps of the coefficients' signs or the exact mean motion over two parameters (`map`).
//! - [`merge`]: which shard's row covers each grid point of a sharded sweep or map (`merge`).
//! - [`presets`]: the closed-form coefficients of every dimensional preset.
//! - [`periodic`]: the hybrid model's steady periodic motion and its stability (`periodic`).
//! - [`run`]: one run from rest, no-skid or hybrid (`simulate`).
//! - [`sweep`]: sweeps of the steady periodic motion over omega (and mu, eps, d) (`sweep`).
//! - [`verification`]: the series against simulation and the exact formula (`verify`).
//! - [`validity`]: where a result leaves the model's validity, as warnings (`meanacc`,
//!   `simulate`, `steady`, `periodic`: stderr, and `warnings` in JSON).
//! - [`roller_racer`]: the agreement with Bizyaev, Borisov and Mamaev's published equations.
//! - [`section5`]: Section 5's sweeps, runs and branches ([`crate::scenarios::Section5`], the
//!   errata use them too), named for the faces.
//! - [`hybrid`]: the names of the hybrid model's skid states and per-sample contacts.
//!
//! [`PaperResults::compute`] runs all of them, Section 5 once.

pub mod branch;
pub mod curve;
pub mod determinants;
pub mod direction;
pub mod hybrid;
pub mod map;
pub mod merge;
pub mod periodic;
pub mod presets;
pub mod reversal;
pub mod reversal_plane;
pub mod roller_racer;
pub mod rolling;
pub mod run;
pub mod section2;
pub mod section3;
pub mod section5;
pub mod series;
pub mod sweep;
pub mod validity;
pub mod verification;

// The types a request is built from, named here so that a face (the CLI, a Rust user, the
// Python module) needs only `params` and `results`.
pub use crate::asymptotics::MEAN_ACCELERATION;
pub use crate::asymptotics::exact::ExactMapKind;
pub use crate::asymptotics::reversal::{
    Axis, COEFFICIENT_UNIT, MapSpec, PARAMETER_UNIT, Velocity, centre as cell_centre,
};
/// Every printed formula the derivation covers, checked (`twistcar errata`).
pub use crate::crosscheck::errata::report as errata;
/// [`errata`], with `progress(stage, k, n)` before each stage.
pub use crate::crosscheck::errata::report_with_progress as errata_with_progress;
pub use crate::scenarios::SECTION5_SWEEP;
pub use crate::simulation::hybrid::Friction;
pub use crate::simulation::input::{Phase, Steering};
pub use crate::simulation::integrator::{RUN_TOLERANCES, Tolerances};
pub use crate::simulation::normal_forces::Variant;
pub use crate::simulation::noskid::Vehicle;

use crate::crosscheck::errata::{self, Entry};
use crate::scenarios::Section5;

/// Everything `twistcar figures` presents.
pub struct PaperResults {
    pub section5: Section5,
    pub errata: Vec<Entry>,
    pub fig2: section2::Fig2,
    pub fig4: section2::Fig4,
    pub fig5a: section3::Fig5a,
    pub fig5b: crate::asymptotics::reversal::ReversalMap,
    pub fig5c: section3::Fig5c,
    pub fig5d: reversal_plane::Fig5d,
    pub rolling: rolling::RollingFigure,
    pub roller_racer: roller_racer::RollerRacerAgreement,
    pub fig5e: reversal_plane::Fig5e,
    pub presets: Vec<presets::PresetCoefficients>,
}

impl PaperResults {
    /// `progress` gets a line per finished result. Section 5 (its two variants on two
    /// threads) runs beside everything that does not need it.
    pub fn compute(progress: &mut dyn FnMut(&str)) -> anyhow::Result<Self> {
        let (section5, independent) = std::thread::scope(|s| {
            let independent = s.spawn(|| -> anyhow::Result<_> {
                let errata = errata::independent_entries();
                let fig2 = section2::Fig2::compute()?;
                let fig4 = section2::Fig4::compute()?;
                let fig5a = section3::Fig5a::compute(&mut |_| {});
                let fig5b =
                    crate::asymptotics::reversal::compute(&crate::scenarios::landshark_map());
                let fig5c = section3::Fig5c::compute(&mut |_| {})?;
                let fig5d = reversal_plane::Fig5d::compute();
                let fig5e = reversal_plane::Fig5e::compute()?;
                let rolling = rolling::RollingFigure::compute()?;
                let roller_racer = roller_racer::RollerRacerAgreement::compute()?;
                Ok((
                    errata,
                    fig2,
                    fig4,
                    fig5a,
                    fig5b,
                    fig5c,
                    fig5d,
                    fig5e,
                    rolling,
                    roller_racer,
                ))
            });
            let section5 = Section5::compute();
            (
                section5,
                independent
                    .join()
                    .expect("the thread of the results beside Section 5"),
            )
        });
        let section5 = section5?;
        let (errata, fig2, fig4, fig5a, fig5b, fig5c, fig5d, fig5e, rolling, roller_racer) =
            independent?;
        progress(
            "Section 5 sweeps and branches (both normal-force variants), and the rest beside them",
        );
        let errata = errata::with_section5(errata, &section5);
        progress("errata");
        Ok(PaperResults {
            section5,
            errata,
            fig2,
            fig4,
            fig5a,
            fig5b,
            fig5c,
            fig5d,
            fig5e,
            rolling,
            roller_racer,
            presets: presets::preset_coefficients(),
        })
    }
}
