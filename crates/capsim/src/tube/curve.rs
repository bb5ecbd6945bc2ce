//! The steady states of a capsule in a straight tube at a list of capillary numbers, and the
//! curve of one measure of them over Ca that a fit of the modulus interpolates
//! ([`crate::fit::curve::SteadyCurve`], Ca = μV/E_s in place of the free capsule's Ω).
//!
//! The measures, of the steady shape: the length L/2a (axial extent over the rest diameter),
//! Taylor's D = (L − W)/(L + W) of the meridian (W = 2 r_max the width), and 1 − circularity
//! of the side view's convex silhouette (dclab's `deform`). At Ca = 0 the capsule is its
//! rest sphere: L/2a = 1, D = 0 and the silhouette's value of the discretised sphere. Each is
//! even in Ca: the flow reversed (Ca → −Ca) is the steady shape reflected (x → −x), whose
//! length, width and silhouette are the same; so L/2a − 1 = O(Ca²), the first shape change
//! being fore–aft asymmetric.

use super::capsule::CapsuleInTube;
use super::spec::{TubePoint, TubeSpec};
use crate::fit::curve::{CurveEnd, SteadyCurve};
use crate::observables::DeformationMeasure;
use crate::CapsimError;
use capsim_core::newton::NewtonOptions;

/// Steady states behind a fit's curve: equal steps in Ca up to the largest (the cubic
/// interpolant carries L/2a to 1e-6 with 16 of them up to Ca_G = 0.09 at a/R = 0.9,
/// `tests/tube_fit.rs`).
pub const TUBE_CURVE_POINTS: usize = 48;

/// The curve of a fit with the states it interpolates.
#[derive(Debug, Clone)]
pub struct TubeCurve {
    /// The measure against Ca, from the rest sphere at Ca = 0.
    pub curve: SteadyCurve,
    /// The steady states, in increasing Ca.
    pub points: Vec<TubePoint>,
    /// Why the states stop before the largest Ca asked for, if they do (the curve then ends
    /// at the last state reached, and a fit that needs more is refused).
    pub stopped: Option<String>,
}

/// The value of `measure` for a steady state (refused for D12, which the tube's states do not
/// carry).
pub fn tube_measure(measure: DeformationMeasure, p: &TubePoint) -> Result<f64, CapsimError> {
    match measure {
        DeformationMeasure::Length => Ok(p.length),
        DeformationMeasure::Taylor => Ok((p.length - p.width) / (p.length + p.width)),
        DeformationMeasure::Circularity => Ok(p.deform),
        DeformationMeasure::Ellipsoid => Err(no_d12()),
    }
}

/// The refusal of D12 for a tube's data.
fn no_d12() -> CapsimError {
    CapsimError::refused(
        "measure",
        "d12",
        "a tube's data are measured by length (L/2a), taylor ((L − W)/(L + W) of the \
         profile) or circularity (1 − circularity of the side view's convex silhouette)",
    )
}

impl TubeSpec {
    /// The steady states at the increasing capillary numbers `targets` (> 0): the first at
    /// the end of the specification's branch ([`TubeSpec::steady_branch`], its Ca replaced by
    /// the first target), each next by continuation from the last; `progress` sees each.
    /// Their observables, and why the list stops short, if it does (a first state not reached
    /// stops it at once). Errors on bad input and the time budget.
    pub fn steady_at(
        &self,
        targets: &[f64],
        options: &NewtonOptions,
        progress: &mut dyn FnMut(&TubePoint),
    ) -> Result<(Vec<TubePoint>, Option<String>), CapsimError> {
        let Some(&first) = targets.first() else {
            return Ok((Vec::new(), None));
        };
        let spec = TubeSpec { ca: first, ..*self };
        let mut branch = match spec.steady_branch(options, &mut |_| {}) {
            Ok(b) => b,
            Err(e @ (CapsimError::InvalidParameter { .. } | CapsimError::Refused { .. })) => {
                return Err(e)
            }
            Err(e) if e.is_budget() => return Err(e),
            Err(e) => return Ok((Vec::new(), Some(e.to_string()))),
        };
        let start = *branch.points.last().expect("a branch ends at its Ca");
        progress(&start);
        let problem = &mut branch.problem;
        let (states, stopped) =
            problem.steady_at_each_ca((first, branch.last), &targets[1..], options)?;
        let mut points = vec![start];
        for (ca, s) in &states {
            problem.ca = *ca;
            let p = problem.observe(s, self.confinement);
            progress(&p);
            points.push(p);
        }
        problem.ca = self.ca;
        Ok((points, stopped))
    }

    /// The curve of `measure` over Ca from the rest sphere to `ca_max`, through the steady
    /// states at [`TUBE_CURVE_POINTS`] equal steps ([`TubeSpec::steady_at`]). It ends at
    /// `ca_max` ([`CurveEnd::Limit`]: steady states go on beyond) or at the last state
    /// reached; fewer than two states is an error naming Ca.
    pub fn steady_curve(
        &self,
        measure: DeformationMeasure,
        ca_max: f64,
        options: &NewtonOptions,
        progress: &mut dyn FnMut(&TubePoint),
    ) -> Result<TubeCurve, CapsimError> {
        if !(ca_max.is_finite() && ca_max > 0.0) {
            return Err(CapsimError::invalid("ca_max", ca_max, "a number > 0"));
        }
        if measure == DeformationMeasure::Ellipsoid {
            return Err(no_d12());
        }
        let steps = TUBE_CURVE_POINTS;
        let targets: Vec<f64> = (1..=steps)
            .map(|k| ca_max * k as f64 / steps as f64)
            .collect();
        let (points, stopped) = self.steady_at(&targets, options, progress)?;
        if points.len() < 2 {
            return Err(CapsimError::NoSteadyState {
                parameter: "Ca",
                target: targets[1],
                reached: points.first().map_or(0.0, |p| p.ca),
                cause: stopped.unwrap_or_else(|| "no steady state".into()),
            });
        }
        let (problem, x, r) = self.build()?;
        let mut ca = vec![0.0];
        let mut values = vec![rest_measure(&problem, (&x, &r), self.confinement, measure)?];
        for p in &points {
            ca.push(p.ca);
            values.push(tube_measure(measure, p)?);
        }
        let curve = SteadyCurve::from_points(ca, values, CurveEnd::Limit)?.even();
        Ok(TubeCurve {
            curve,
            points,
            stopped,
        })
    }
}

/// `measure` of the rest sphere through the nodes (x, r) of radius `a`: its length and width
/// are 1, its silhouette the discretised sphere's.
fn rest_measure(
    problem: &CapsuleInTube,
    (x, r): (&[f64], &[f64]),
    a: f64,
    measure: DeformationMeasure,
) -> Result<f64, CapsimError> {
    let (lo, hi) = problem.axial_extent(x, r);
    let length = (hi - lo) / (2.0 * a);
    let width = problem.measures(x, r).width / a;
    match measure {
        DeformationMeasure::Length => Ok(length),
        DeformationMeasure::Taylor => Ok((length - width) / (length + width)),
        DeformationMeasure::Circularity => Ok(problem.silhouette(x, r).deformation),
        DeformationMeasure::Ellipsoid => Err(no_d12()),
    }
}

/// The rate a fit of tube data uses in place of the free capsule's G: V/a, the mean velocity
/// V = Q/πR² (Q the flow rate in m³/s, R the tube's radius in m) over the capsule's radius a
/// (m), so that the fit's Ω = μ(V/a)a/E_s is the tube's Ca = μV/E_s.
pub fn tube_rate(flow_rate: f64, tube_radius: f64, radius: f64) -> f64 {
    flow_rate / (std::f64::consts::PI * tube_radius * tube_radius * radius)
}
