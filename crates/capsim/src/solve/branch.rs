//! The records of a traced steady branch: its points, why the tracing stopped, the fold.

use crate::geometry::meridian::Meridian;
use crate::solve::equations::SteadyUnknowns;
use capsim_core::outcome::Status;

/// One point of the branch.
#[derive(Debug, Clone)]
pub struct BranchPoint {
    /// Capillary number.
    pub ca: f64,
    /// Deformation D.
    pub deformation: f64,
    /// [`crate::observables::max_stretch`].
    pub max_stretch: f64,
    /// σ_ss at the equator.
    pub equator_tension: f64,
    /// Number of eigenvalues of the linearised dynamics with positive real part (`None` when
    /// the eigenvalue solver failed or [`crate::solve::continuation::ContinuationOptions::stability`] is off).
    pub unstable_modes: Option<usize>,
    /// Volume multiplier (error indicator).
    pub multiplier: f64,
    /// dΩ/ds of the tangent at this point.
    pub ca_slope: f64,
    /// Node positions.
    pub meridian: Meridian,
}

impl BranchPoint {
    /// The steady unknowns of the point.
    pub fn unknowns(&self) -> SteadyUnknowns {
        SteadyUnknowns {
            meridian: self.meridian.clone(),
            multiplier: self.multiplier,
            capillary_number: self.ca,
        }
    }
}

/// Why the tracing stopped.
#[derive(Debug, Clone, PartialEq)]
pub enum BranchEnd {
    /// Followed the unstable branch for this many points past the fold.
    PastFold(usize),
    /// The max stretch passed the limit.
    StretchLimit {
        /// The stretch reached.
        stretch: f64,
        /// The limit.
        limit: f64,
    },
    /// Ω passed `ca_max` without a fold.
    CaMax(f64),
    /// The corrector failed even at a tiny step.
    StepCollapsed,
    /// `max_points` points without a fold.
    TooManyPoints(usize),
}

impl std::fmt::Display for BranchEnd {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            BranchEnd::PastFold(n) => {
                write!(
                    f,
                    "followed the unstable branch for {n} points past the fold"
                )
            }
            BranchEnd::StretchLimit { stretch, limit } => {
                write!(f, "stretch {stretch:.3} passed the limit {limit}")
            }
            BranchEnd::CaMax(c) => {
                write!(f, "Ω passed the largest Ω searched, {c}, without a fold")
            }
            BranchEnd::StepCollapsed => write!(f, "continuation step collapsed"),
            BranchEnd::TooManyPoints(n) => write!(f, "{n} points without a fold"),
        }
    }
}

/// A traced branch.
#[derive(Debug, Clone)]
pub struct Branch {
    /// Points in order along the branch.
    pub points: Vec<BranchPoint>,
    /// The fold, if one was found below `ca_max`.
    pub fold: Option<Fold>,
    /// Why the tracing stopped.
    pub end: BranchEnd,
}

/// The refined fold.
#[derive(Debug, Clone)]
pub struct Fold {
    /// Ω_c.
    pub ca: f64,
    /// The largest Ω(a) the maximisation found (Ω_c by Brent's method alone; `ca` comes from
    /// the extended system when it converged).
    pub maximum: f64,
    /// D at Ω_c.
    pub deformation: f64,
    /// [`crate::observables::max_stretch`] at Ω_c.
    pub max_stretch: f64,
    /// σ_ss at the equator at Ω_c.
    pub equator_tension: f64,
    /// Pole half-length at Ω_c.
    pub pole: f64,
    /// Width of the final bracket in a.
    pub bracket: f64,
    /// Estimated Ω_max − Ω_c from the parabola through the last three points (≥ 0).
    pub ca_gap: f64,
    /// `Steady` when the fold is refined: the maximisation converged (bracket below [`crate::solve::fold::BRACKET_TOLERANCE`] × a) and, where
    /// the linearised-velocity Jacobian exists, the extended system converged to the same fold;
    /// false when a solve failed, the branch points did not bracket a maximum, the steps ran
    /// out, or the extended system failed or disagreed: the fold is then only the best point
    /// found and no mesh study built on it converges.
    pub status: Status,
    /// The extended system's final residual (max |F| and the last Newton step, see
    /// [`crate::solve::fold_system`]) when it gave the fold; None when it was not solved
    /// (N above [`crate::solve::jacobian::MAX_LINEARISED_NODES`], or the maximisation failed).
    pub residual: Option<f64>,
    /// The shape of the fold's null vector φ (the direction in which the steady state leaves
    /// the fold): `δb/δa`, the change of the equatorial radius over that of the pole
    /// half-length along φ (resolution-independent; None without the extended system).
    pub mode: Option<f64>,
    /// What happened, in words (why the fold is not refined, when it is not).
    pub reason: String,
}

impl Fold {
    /// True when the fold is refined ([`Fold::status`] `Steady`).
    pub fn refined(&self) -> bool {
        self.status == Status::Steady
    }

    /// Why the fold is not refined, in words; empty when it is (the results' `failure`).
    pub fn failure(&self) -> &str {
        if self.refined() {
            ""
        } else {
            &self.reason
        }
    }
}
