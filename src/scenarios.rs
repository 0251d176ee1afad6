//! The paper's scenarios, each built once from its preset and used by the figures, the errata,
//! the tests and the bench.
//!
//! Section 2: the robot of [`Preset::Robot`] and its variants, steered by
//! phi = phi0 + 0.6 sin(t) without skidding ([`section2_vehicle`], [`section2_robot`]).
//!
//! Section 3.3 (Figs 5b, 5c): the Landshark of [`Preset::Landshark`] (eta_i = 1, beta_i = 0)
//! about phi0 = pi, mapped over (kappa, alpha) and simulated at kappa = 1.8 for
//! alpha = 0.5, 0.57 (the vehicle that reverses) and 0.75 ([`landshark`], [`landshark_map`]).
//!
//! Section 5: the robot of [`Preset::RobotHybrid`], steered by phi = 0.6 cos(omega t) about
//! phi0 = 0, with the preset's Coulomb friction and contact geometry, swept over
//! omega = 0.3, 0.35, ..., 8.5 rad/s.

use crate::asymptotics::reversal::{Axis, MapSpec, Velocity};
use crate::params::{Nondimensional, Phi0, Physical, Preset, Rolling};
use crate::simulation::continuation::{
    Branch, Parameter, Settings, TransitionMatch, follow_from_rest, match_transitions,
};
use crate::simulation::hybrid::{
    ContactSample, Friction, HybridError, HybridModel, HybridRun, Recording, contact_samples,
};
use crate::simulation::input::Steering;
use crate::simulation::normal_forces::Variant;
use crate::simulation::noskid::Vehicle;
use crate::simulation::periodic::{self, PeriodicReport, TOLERANCES};
use crate::simulation::sweep::{self, SweepRow, SweepSummary};

/// Section 2's no-skid runs: the vehicle `p` steered as the robot preset is
/// (phi = phi0 + eps sin(omega t), eps = 0.6, omega = 1 rad/s), about `phi0` (rad).
pub fn section2_vehicle(p: Physical, phi0: f64) -> Vehicle {
    let input = Preset::Robot.input();
    Vehicle {
        p,
        steering: Steering {
            phi0,
            ..Steering::from_input(&input, input.omega)
        },
        rolling: Rolling::NONE,
    }
}

/// Section 2's robot as the paper runs it: the preset's vehicle and input (phi0 = pi).
pub fn section2_robot() -> Vehicle {
    let p = Preset::Robot.physical().expect("the robot is dimensional");
    section2_vehicle(p, Preset::Robot.input().phi0.radians())
}

/// Figure 4's three no-skid vehicles: Section 2's robot, the robot with b1 = 0.1 m, and the
/// robot with the added disc.
pub fn section2_figure4_vehicles() -> [(String, Physical); 3] {
    let robot = Preset::Robot.physical().expect("the robot is dimensional");
    let disc = Preset::Disc
        .physical()
        .expect("the disc vehicle is dimensional");
    [
        (format!("robot, b1 = {} m", robot.b1), robot),
        (
            format!("robot, b1 = {} m", disc.b1),
            Physical {
                b1: disc.b1,
                ..robot
            },
        ),
        (
            format!(
                "with disc: m1 = {} kg, J1 = {} kg m^2, b1 = {} m",
                disc.m1, disc.j1, disc.b1
            ),
            disc,
        ),
    ]
}

/// The three vehicles of Section 3.3 (beta2 = 1/2, phi0 = pi). Cases (i), (ii) as the text
/// gives them (alpha = 0.5). Case (iii) is the disc vehicle of Section 2 with its own ratios
/// (its ratios from the preset): the text's alpha = 0.5, eta1 = 1/22, kappa = 0.1 make eq (24)
/// negative for every beta1 (`figures/summary.json`, `fig5a.text_case_max_v1_a2`), so they cannot
/// show the narrow reversal range it describes.
pub fn section3_vehicles() -> [(String, Nondimensional); 3] {
    let base = Nondimensional {
        alpha: 0.5,
        beta1: 0.0,
        beta2: 0.5,
        eta1: 0.0,
        eta2: 0.0,
        kappa: 0.0,
    };
    let disc = Preset::Disc.physical().unwrap().nondimensional();
    [
        ("(i) point mass, alpha = 0.5: eta1 = kappa = 0".into(), base),
        (
            "(ii) alpha = 0.5, eta1 = eta2 = 1/12, kappa = 0.22".into(),
            Nondimensional {
                eta1: 1.0 / 12.0,
                eta2: 1.0 / 12.0,
                kappa: 0.22,
                ..base
            },
        ),
        (
            format!(
                "(iii) disc vehicle: alpha = {:.3}, eta1 = {:.3}, kappa = {:.3}",
                disc.alpha, disc.eta1, disc.kappa
            ),
            disc,
        ),
    ]
}

/// The ratios Section 3.3's text quotes for its reversal example (alpha = 0.5, eta1 = 1/22,
/// kappa = 0.1; eta2 = 1/12, beta2 = 1/2); beta1 is the swept parameter.
pub fn section3_text_vehicle() -> Nondimensional {
    Nondimensional {
        alpha: 0.5,
        beta1: 0.0,
        beta2: 0.5,
        eta1: 1.0 / 22.0,
        eta2: 1.0 / 12.0,
        kappa: 0.1,
    }
}

/// Section 3.3's Landshark: [`Preset::Landshark`]'s fixed ratios with the given alpha, kappa.
pub fn landshark(alpha: f64, kappa: f64) -> Nondimensional {
    let fixed = Preset::Landshark.nondimensional();
    let value = |i: usize| fixed[i].expect("the Landshark preset fixes beta_i and eta_i");
    Nondimensional {
        alpha,
        beta1: value(1),
        beta2: value(2),
        eta1: value(3),
        eta2: value(4),
        kappa,
    }
}

/// The Landshark's steering centre in Section 3.3.
pub const LANDSHARK_PHI0: Phi0 = Phi0::Pi;
/// Figure 5c's mass ratio.
pub const LANDSHARK_KAPPA: f64 = 1.8;
/// Figure 5c's three vehicles (Fig 5b's markers); the second reverses its direction.
pub const LANDSHARK_ALPHAS: [f64; 3] = [0.5, 0.57, 0.75];
/// The vehicle of [`LANDSHARK_ALPHAS`] whose direction of motion reverses with the amplitude.
pub const LANDSHARK_REVERSING: usize = 1;

/// Figure 5b: signs of a2, a4 of v over kappa in (0, 3) and alpha in (0, 1), 400 x 400 cells.
pub fn landshark_map() -> MapSpec {
    MapSpec {
        base: landshark(0.5, 1.0),
        phi0: LANDSHARK_PHI0,
        velocity: Velocity::V,
        x: Axis::KAPPA,
        y: Axis::ALPHA,
        x_range: (0.0, 3.0),
        y_range: (0.0, 1.0),
        nx: 400,
        ny: 400,
    }
}

/// Section 5.2's frequency grid (rad/s): minimum, maximum, step.
pub const SECTION5_SWEEP: (f64, f64, f64) = (0.3, 8.5, 0.05);

/// Section 5's robot at steering frequency `omega` (rad/s) with the given normal-force variant.
pub fn section5_model(omega: f64, normal_forces: Variant) -> HybridModel {
    section5_model_about(omega, normal_forces, Preset::RobotHybrid.input().phi0)
}

/// Section 5's vehicle and contact at `omega`.
pub fn section5_vehicle(omega: f64, normal_forces: Variant) -> (Vehicle, Friction) {
    let model = section5_model(omega, normal_forces);
    (model.vehicle, model.friction)
}

/// Section 5's robot steered about `phi0` instead of the printed phi = 0 (folded).
pub fn section5_model_about(omega: f64, normal_forces: Variant, phi0: Phi0) -> HybridModel {
    let preset = Preset::RobotHybrid;
    let p = preset.physical().expect("robot-hybrid is dimensional");
    let c = preset.contact().expect("robot-hybrid has friction values");
    let input = crate::params::Input {
        phi0,
        ..preset.input()
    };
    HybridModel::new(
        Vehicle {
            p,
            steering: Steering::from_input(&input, omega),
            rolling: Rolling::NONE,
        },
        Friction {
            mu: c.mu,
            d: c.d,
            gravity: c.gravity,
            normal_forces,
        },
    )
}

/// Section 5's robot at the given frequencies: one row per frequency, failures included.
pub fn section5_sweep(omegas: &[f64], normal_forces: Variant) -> Vec<SweepRow> {
    sweep::sweep(
        |w| section5_model(w, normal_forces),
        omegas,
        TOLERANCES,
        0,
        |_, _| {},
    )
}

/// Section 5.2's sweep frequencies.
pub fn section5_frequencies() -> Vec<f64> {
    let (min, max, step) = SECTION5_SWEEP;
    crate::simulation::sweep::frequencies(min, max, step)
}

/// Section 5's results for one normal-force variant: the sweep, its summary, and the steady
/// motions at the two frequencies of Figures 6 and 7.
pub struct Section5Variant {
    pub normal_forces: Variant,
    pub rows: Vec<SweepRow>,
    pub summary: SweepSummary,
    /// Steady motion at omega = 2.5 rad/s (Figure 6) and its run from rest, every sample kept,
    /// each with its contact solved.
    pub at_fig6: PeriodicReport,
    pub run_fig6: HybridRun,
    pub contact_fig6: Vec<ContactSample>,
    /// Steady motion at omega = 6 rad/s (Figure 7), its run and contacts.
    pub at_fig7: PeriodicReport,
    pub run_fig7: HybridRun,
    pub contact_fig7: Vec<ContactSample>,
    /// The steady motion at omega = 2.5 rad/s about the straight configuration phi0 = pi.
    pub at_fig6_straight: PeriodicReport,
    /// The branch through the motion reached from rest at the sweep's lowest frequency,
    /// followed to its highest, and the sweep's transitions against its grazing points.
    pub branch: Result<Branch, String>,
    pub matches: Vec<TransitionMatch>,
}

/// The Section 5 branch of one variant over the sweep's frequencies.
pub fn section5_branch(normal_forces: Variant) -> Result<Branch, String> {
    let make = move |w: f64| section5_model(w, normal_forces);
    let (min, max, _) = SECTION5_SWEEP;
    follow_from_rest(
        &make,
        Parameter::Omega,
        min,
        max,
        Settings::for_span(max - min),
    )
}

/// Steering frequencies of Figures 6 and 7, rad/s.
pub const FIG6_OMEGA: f64 = 2.5;
pub const FIG7_OMEGA: f64 = 6.0;

impl Section5Variant {
    pub fn compute(normal_forces: Variant) -> Result<Self, HybridError> {
        let make = |w: f64| section5_model(w, normal_forces);
        let rows = section5_sweep(&section5_frequencies(), normal_forces);
        let summary = SweepSummary::new(make, &sweep::points(&rows), TOLERANCES, normal_forces);
        let at = |w: f64| periodic::periodic_recorded(&make(w), TOLERANCES, Recording::Everything);
        let (at_fig6, run_fig6) = at(FIG6_OMEGA)?;
        let (at_fig7, run_fig7) = at(FIG7_OMEGA)?;
        let contact_fig6 = contact_samples(&make(FIG6_OMEGA), &run_fig6.samples)?;
        let contact_fig7 = contact_samples(&make(FIG7_OMEGA), &run_fig7.samples)?;
        let (at_fig6_straight, _) = periodic::periodic(
            &section5_model_about(FIG6_OMEGA, normal_forces, Phi0::Pi),
            TOLERANCES,
        )?;
        let branch = section5_branch(normal_forces);
        let matches = branch
            .as_ref()
            .map_or(vec![], |b| match_transitions(&summary.transitions, b));
        Ok(Section5Variant {
            normal_forces,
            rows,
            summary,
            at_fig6,
            run_fig6,
            contact_fig6,
            at_fig7,
            run_fig7,
            contact_fig7,
            at_fig6_straight,
            branch,
            matches,
        })
    }
}

/// Section 5 for both normal-force variants (eq 28 with the true positions, eq 29 as printed).
pub struct Section5 {
    pub vector: Section5Variant,
    pub printed: Section5Variant,
}

impl Section5 {
    /// Both variants at once: each one's branch is followed on one thread.
    pub fn compute() -> Result<Self, HybridError> {
        let (vector, printed) = std::thread::scope(|s| {
            let printed = s.spawn(|| Section5Variant::compute(Variant::Printed));
            let vector = Section5Variant::compute(Variant::Vector);
            (
                vector,
                printed.join().expect("the printed variant's thread"),
            )
        });
        Ok(Section5 {
            vector: vector?,
            printed: printed?,
        })
    }

    pub fn variants(&self) -> [&Section5Variant; 2] {
        [&self.vector, &self.printed]
    }
}
