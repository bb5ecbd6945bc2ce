//! The loss of a capsule's steady motion in a straight tube: its critical capillary number.
//!
//! The steady branch is parametrised by the capsule's elongation ℓ = L₁/a, the axial semi-axis
//! of the ellipsoid of its second moments over the rest radius (1 at rest; a regular
//! coordinate through a fold of the branch in Ca, smooth where the extent L/2a is not, once
//! the rear turns concave, and growing where the pole distance shrinks as a parachute
//! forms): Ca(ℓ) is the Ca of the steady state of that elongation, by Newton on the steady equations ([`crate::tube::steady`]) with ln Ca one
//! more unknown and `ℓ(w) = ℓ` one more equation. The branch is walked in steps of ℓ from a
//! steady state (each step started along the secant of the last two). The steady state is
//! lost in one of two ways, and the result says which:
//!
//! - **a fold**: Ca(ℓ) has a maximum; its three bracketing points start Brent's maximisation
//!   ([`capsim_core::continuation::brent`]) to a bracket narrower than
//!   [`LENGTH_TOLERANCE`] × ℓ, the same search as the free capsule's fold;
//! - **an unbounded elongation**: Ca(ℓ) still rises when ℓ reaches [`MAX_LENGTH`] (the
//!   elongation the default truncation has room for): ℓ grows without a fold up to there, and the last
//!   Ca is a lower bound of the loss, not its value.
//!
//! A walk whose step cannot be shortened further stops there (stalled), with its last Ca.

use super::capsule::CapsuleInTube;
use super::steady::BROYDEN_DECREASE;
use super::steady::{difference_jacobian, TubeSteady, ELONGATION_ROOM};
use crate::CapsimError;
use capsim_core::continuation::brent::{self, parabola_gap};
use capsim_core::continuation::FoldAtResolution;
use capsim_core::newton::{broyden_newton, Broyden, NewtonOptions};
use faer::Mat;

/// The walk's first step in ℓ = L₁/a.
pub const LENGTH_STEP: f64 = 0.02;
/// The shortest step before the walk is reported stalled.
pub const MIN_LENGTH_STEP: f64 = LENGTH_STEP / 32.0;
/// The relative width in ℓ of Brent's final bracket: the best Ca then lies within
/// `|d²Ca/dℓ²| (w ℓ)²/8` of the maximum, far below the resolution's error.
pub const LENGTH_TOLERANCE: f64 = 4e-5;
/// The longest capsule the walk goes to (the room of the default truncation, whose fine
/// panels reach ±[`ELONGATION_ROOM`]·a around the centroid).
pub const MAX_LENGTH: f64 = ELONGATION_ROOM;
/// Most steps of the walk, and of Brent's search.
const MAX_STEPS: usize = 400;
const MAX_BRENT_STEPS: usize = 60;

/// A steady state of a given elongation.
#[derive(Debug, Clone)]
pub struct LengthPoint {
    /// ℓ = L₁/a.
    pub length: f64,
    /// Its capillary number Ca = μV/E_s.
    pub ca: f64,
    /// The steady state.
    pub state: TubeSteady,
    /// The unknowns (x, r, U, μ, ln Ca).
    unknowns: Vec<f64>,
    /// The extended system's Jacobian there (Broyden-updated).
    jacobian: Mat<f64>,
}

/// How the steady state was lost.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(rename_all = "kebab-case"))]
pub enum LossKind {
    /// A fold: Ca(ℓ) has a maximum, the critical Ca.
    Fold,
    /// ℓ reached [`MAX_LENGTH`] with Ca still rising: the loss lies beyond the last Ca.
    UnboundedLength,
    /// The walk could not go on (its step at [`MIN_LENGTH_STEP`]).
    Stalled,
}

/// The loss of a steady state along the branch.
#[derive(Debug, Clone)]
pub struct SteadyLoss {
    /// How it was lost.
    pub kind: LossKind,
    /// The critical Ca of a fold; else the largest Ca reached (a lower bound).
    pub ca: f64,
    /// ℓ = L₁/a there.
    pub length: f64,
    /// True when Brent's bracket converged (a fold only).
    pub refined: bool,
    /// The bracket's width in ℓ (a fold only, else NaN).
    pub bracket: f64,
    /// Ca_max − Ca(best) from the parabola through the last three points (a fold only).
    pub ca_gap: f64,
    /// The walk's (ℓ, Ca) in order, the refinement's points after.
    pub walk: Vec<[f64; 2]>,
    /// The steady state there.
    pub state: TubeSteady,
    /// What happened, in words.
    pub reason: String,
}

impl FoldAtResolution for SteadyLoss {
    fn ca(&self) -> Option<f64> {
        (self.kind == LossKind::Fold).then_some(self.ca)
    }
    fn refined(&self) -> bool {
        self.kind == LossKind::Fold && self.refined
    }
    /// ℓ = L₁/a at the fold.
    fn deformation(&self) -> Option<f64> {
        (self.kind == LossKind::Fold).then_some(self.length)
    }
}

impl CapsuleInTube {
    /// ℓ = L₁/a, the second-moment semi-axis of the nodes' shape over the rest radius
    /// ([`crate::tube::observe::ShapeMeasures::axial_semi_axis`]; 1 at rest).
    pub fn elongation(&self, x: &[f64], r: &[f64]) -> f64 {
        self.measures(x, r).axial_semi_axis / self.rest_radius()
    }

    /// The steady state of elongation `length` from the unknowns `w0` = (x, r, U, μ, ln Ca)
    /// and the extended system's Jacobian `near` (differenced when none).
    fn steady_at_length(
        &self,
        length: f64,
        w0: &[f64],
        near: Option<Mat<f64>>,
        options: &NewtonOptions,
    ) -> Result<LengthPoint, CapsimError> {
        let n = self.disc.nodes();
        let volume = self.reference_volume();
        let residual = |w: &[f64]| {
            let mut f = self.steady_residual(&w[..2 * n + 2], volume, w[2 * n + 2].exp());
            f.push(self.elongation(&w[..n], &w[n..2 * n]) - length);
            f
        };
        let differences = |w: &[f64], f: &[f64]| difference_jacobian(&residual, w, f);
        let admissible = |w: &[f64]| w[n..2 * n].iter().all(|&v| v > 0.0);
        let first = Broyden {
            jacobian: near.unwrap_or_else(|| differences(w0, &residual(w0))),
            decrease: BROYDEN_DECREASE,
        };
        let report = broyden_newton(&residual, &differences, &admissible, w0, first, options)?;
        let w = report.solution;
        let ca = w[2 * n + 2].exp();
        if w[2 * n + 1].abs() > crate::solve::steady::MAX_MULTIPLIER {
            return Err(CapsimError::SpuriousRoot {
                multiplier: w[2 * n + 1],
            });
        }
        let state = TubeSteady {
            x: w[..n].to_vec(),
            r: w[n..2 * n].to_vec(),
            velocity: w[2 * n],
            multiplier: w[2 * n + 1],
            flow: self.velocity_at(&w[..n], &w[n..2 * n], 1.0, ca),
            iterations: report.residuals.len().saturating_sub(1),
            statistics: report.statistics,
            jacobian: None,
        };
        let jacobian = report
            .updated_jacobian
            .unwrap_or_else(|| differences(&w, &residual(&w)));
        Ok(LengthPoint {
            length,
            ca,
            state,
            unknowns: w,
            jacobian,
        })
    }

    /// The loss of the steady state along the branch through `from` (a steady state at the
    /// problem's Ca): the walk in ℓ and, at a fold, Brent's maximisation (module docs).
    /// `progress` sees every point solved. Errors only on the time budget or when `from`
    /// cannot be put on the extended system.
    pub fn loss_of_steady_state(
        &self,
        from: &TubeSteady,
        options: &NewtonOptions,
        progress: &mut dyn FnMut(&LengthPoint),
    ) -> Result<SteadyLoss, CapsimError> {
        let mut w: Vec<f64> = from.x.iter().chain(&from.r).copied().collect();
        w.extend([from.velocity, from.multiplier, self.ca.ln()]);
        let first = self.steady_at_length(self.elongation(&from.x, &from.r), &w, None, options)?;
        progress(&first);
        let mut points = vec![first];
        let mut step = LENGTH_STEP;
        for _ in 0..MAX_STEPS {
            let last = &points[points.len() - 1];
            if last.length + step > MAX_LENGTH {
                return Ok(unbounded(points));
            }
            let target = last.length + step;
            let start = secant(&points, target);
            match self.steady_at_length(target, &start, Some(last.jacobian.clone()), options) {
                Ok(p) => {
                    progress(&p);
                    points.push(p);
                    let k = points.len();
                    if k == 2 && points[1].ca < points[0].ca {
                        let why = "Ca falls from the walk's start: the start lies past the fold \
                                   (start from a smaller Ca)";
                        return Ok(stalled(points, &why));
                    }
                    if k >= 3 && points[k - 1].ca < points[k - 2].ca {
                        return self.refine_fold(points.split_off(k - 3), points, options);
                    }
                    step = (step * 1.5).min(LENGTH_STEP);
                }
                Err(e) if e.is_budget() => return Err(e),
                Err(_) if step > MIN_LENGTH_STEP => step *= 0.5,
                Err(e) => return Ok(stalled(points, &e)),
            }
        }
        Ok(stalled(points, &"too many steps"))
    }

    /// Brent's maximisation of Ca(ℓ) from the bracket `three` (the walk before them in
    /// `walk`).
    fn refine_fold(
        &self,
        mut solved: Vec<LengthPoint>,
        walk: Vec<LengthPoint>,
        options: &NewtonOptions,
    ) -> Result<SteadyLoss, CapsimError> {
        let mut values: Vec<(f64, f64)> = solved.iter().map(|p| (p.length, p.ca)).collect();
        let end = brent::maximise(&mut values, LENGTH_TOLERANCE, MAX_BRENT_STEPS, &mut |l| {
            let near = solved
                .iter()
                .min_by(|p, q| (p.length - l).abs().total_cmp(&(q.length - l).abs()))
                .expect("seeded with the bracket");
            let (w, j) = (near.unknowns.clone(), near.jacobian.clone());
            match self.steady_at_length(l, &w, Some(j), options) {
                Ok(p) => {
                    let ca = p.ca;
                    solved.push(p);
                    Ok(Some(ca))
                }
                Err(e) if e.is_budget() => Err(e),
                Err(_) => Ok(None),
            }
        })?;
        let gap = parabola_gap(values[end.x], values[end.w], values[end.v]);
        let mut trace: Vec<[f64; 2]> = walk.iter().map(|p| [p.length, p.ca]).collect();
        trace.extend(values.iter().map(|&(l, c)| [l, c]));
        let best = solved.swap_remove(end.x);
        let reason = if end.refined {
            format!(
                "a fold of the branch: Ca(ℓ) has its maximum at ℓ = L₁/a = {:.6}",
                best.length
            )
        } else {
            "a fold of the branch, not refined: a solve inside the bracket failed".to_string()
        };
        Ok(SteadyLoss {
            kind: LossKind::Fold,
            ca: best.ca,
            length: best.length,
            refined: end.refined,
            bracket: end.hi - end.lo,
            ca_gap: gap,
            walk: trace,
            state: best.state,
            reason,
        })
    }
}

/// The start for ℓ = `target` along the secant of the last two points (the last point when
/// there is one).
fn secant(points: &[LengthPoint], target: f64) -> Vec<f64> {
    let last = &points[points.len() - 1];
    if points.len() < 2 {
        return last.unknowns.clone();
    }
    let prev = &points[points.len() - 2];
    let t = (target - last.length) / (last.length - prev.length);
    last.unknowns
        .iter()
        .zip(&prev.unknowns)
        .map(|(a, b)| a + t * (a - b))
        .collect()
}

/// The walk ended at [`MAX_LENGTH`] with Ca still rising.
fn unbounded(points: Vec<LengthPoint>) -> SteadyLoss {
    ended(points, LossKind::UnboundedLength, &|l, ca| {
        format!(
            "the elongation L₁/a reached {l:.3} with Ca still rising: no fold up to there, the \
             steady state is lost beyond Ca = {ca:.6e} (a lower bound)"
        )
    })
}

/// The walk stopped: its step could not be shortened further.
fn stalled(points: Vec<LengthPoint>, cause: &dyn std::fmt::Display) -> SteadyLoss {
    ended(points, LossKind::Stalled, &|l, ca| {
        format!("the walk in the elongation stalled at L₁/a = {l:.6}, Ca = {ca:.6e}: {cause}")
    })
}

/// The loss of `kind` at the walk's last point, `reason` in words of its (ℓ, Ca).
fn ended(
    mut points: Vec<LengthPoint>,
    kind: LossKind,
    reason: &dyn Fn(f64, f64) -> String,
) -> SteadyLoss {
    let walk = points.iter().map(|p| [p.length, p.ca]).collect();
    let last = points.pop().expect("the walk's first point");
    SteadyLoss {
        kind,
        ca: last.ca,
        length: last.length,
        refined: false,
        bracket: f64::NAN,
        ca_gap: f64::NAN,
        walk,
        reason: reason(last.length, last.ca),
        state: last.state,
    }
}
