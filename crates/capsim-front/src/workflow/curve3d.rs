//! The model curve D(Ω) of a fit to data from a flow that the axisymmetric solver does not
//! model (simple shear, planar extension): the 3D solver's steady states on an equally spaced
//! grid Ω_k = k·Ω_max/n, k = 1…n, each from the rest shape as `capsim run3d` computes it: in
//! shear the transient to its steady tank-treading shape, in an extensional flow the transient
//! to the Newton hand-over, then Newton–Krylov. Each point starts from rest, not from its
//! neighbour's shape: where the membrane is compressed a membrane without bending has more
//! than one discrete steady state, and a path through the neighbours reached another one
//! (planar extension, Ω = 0.0125, p = 12: D12 0.16043 from the neighbour, 0.16766 from rest),
//! which made the curve depend on its grid. The curve ends
//! at Ω_max ([`CurveEnd::Limit`]: steady states go on beyond it, so a fit that needs them is
//! refused); a point without a steady state stops the curve with that point's reason.

use super::run3d::newton_with_handovers;
use crate::records::run3d::compressed;
use crate::CapsimError;
use capsim::fit::curve::{CurveEnd, SteadyCurve};
use capsim::observables::DeformationMeasure;
use capsim3d::capsule::Problem;
use capsim3d::observables::{Profile, Section};
use capsim3d::problem::ProblemSpec;
use capsim3d::steady::{SteadyOptions, TRANSIENT_HANDOVER};
use capsim3d::surface::Surface;
use capsim3d::transient::{observe_state, run_transient, HistoryPoint, Status, TransientOptions};
use capsim_core::budget::Deadline;

/// Grid points of the curve above Ω = 0 (its interpolation error: docs/guide/commands.md).
pub const CURVE_POINTS: usize = 8;

/// The largest shape spread over the stopping window (D12, θ/π, semi-axes) accepted at t_max
/// for a point of a shear curve: far below a measurement's scatter, and recorded per point.
pub const CURVE_SPREAD: f64 = 1e-3;

/// One solved point of the curve.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct CurvePoint {
    /// Ω.
    pub ca: f64,
    /// The measure's value at the steady shape.
    pub deformation: f64,
    /// How the point was solved and ended (the solver's reason).
    pub reason: String,
    /// Whether its membrane is compressed ([`crate::records::run3d::compressed`]).
    pub compressed: bool,
    /// A shear point's shape spread over the transient's last window (its error bar).
    pub spread: Option<f64>,
}

/// The curve and its points.
pub struct Curve3d {
    /// D(Ω), 0 ≤ Ω ≤ Ω_max.
    pub curve: SteadyCurve,
    /// The solved points, Ω increasing (the rest shape not among them).
    pub points: Vec<CurvePoint>,
}

impl Curve3d {
    /// What the reader of a fit should know about the curve: the points whose membrane is
    /// compressed (there a membrane without bending stiffness has more than one discrete
    /// steady state, so D(Ω) is not a smooth function at the grid's resolution), and the
    /// largest shape spread of a shear point.
    pub fn notes(&self) -> Vec<String> {
        let mut notes: Vec<String> = self.compression_note().into_iter().collect();
        let worst = self
            .points
            .iter()
            .filter_map(|p| p.spread)
            .fold(0.0, f64::max);
        if worst > 0.0 {
            notes.push(format!(
                "the model's shear points carry the spread of their shape over the transient's last window (their error bar), at most {worst:.1e}; a point still varying at t_max is taken up to {CURVE_SPREAD:.0e} (a compressed membrane creeps)"
            ));
        }
        notes
    }

    /// The note on compressed points, if any.
    fn compression_note(&self) -> Option<String> {
        let compressed: Vec<&CurvePoint> = self.points.iter().filter(|p| p.compressed).collect();
        let last = compressed.last()?;
        Some(format!(
            "the model's membrane is compressed at {} of its {} points (up to Ω = {:.5}): without bending stiffness its steady states there are not unique (planar extension at p = 12: D12 of two steady states at one Ω differ by up to 7e-3), so the curve carries that uncertainty there",
            compressed.len(),
            self.points.len(),
            last.ca
        ))
    }
}

/// The measure of the capsule's shape `surface` as the data's camera sees it along z:
/// D12 of the ellipsoid of second moments in the plane z = 0, Taylor's D of the section
/// z = 0, 1 − its circularity, or its longest radius over the rest radius (L/2a).
pub fn measure_of(capsule: &Problem, surface: &Surface, measure: DeformationMeasure) -> f64 {
    measured(&observe_state(capsule, surface, 0.0), surface, measure)
}

/// The measure of `surface`, whose observation is `state`.
fn measured(state: &HistoryPoint, surface: &Surface, measure: DeformationMeasure) -> f64 {
    match measure {
        DeformationMeasure::Ellipsoid => state.deformation,
        DeformationMeasure::Taylor => Profile::of(surface).deformation(),
        DeformationMeasure::Circularity => 1.0 - Section::of(surface).circularity(),
        // The longest radius of the section over the rest radius (1): L/2a.
        DeformationMeasure::Length => Profile::of(surface).longest,
    }
}

/// The steady shape of `capsule` from its rest shape, as `capsim run3d` at this Ω: in shear
/// the transient to its stopping rule, in an extensional flow the transient to the hand-over,
/// then Newton–Krylov (from tighter hand-overs when it stagnates,
/// [`super::run3d::newton_with_handovers`]); the shape and how it was found, or the reason
/// there is none. A shear transient still varying at t_max by at most [`CURVE_SPREAD`] over
/// its window is taken with that spread as the point's error bar (a compressed membrane
/// creeps: Ca_G = 0.117, p = 12, 5.2e-5 at t = 30).
fn steady_shape(
    capsule: &Problem,
    extensional: bool,
    deadline: Deadline,
) -> Result<(Surface, String, Option<f64>), String> {
    let d = TransientOptions::default();
    let tol = if extensional {
        TRANSIENT_HANDOVER
    } else {
        d.tol
    };
    let transient = TransientOptions { tol, deadline, ..d };
    let run = run_transient(capsule, &transient, &mut |_| {});
    let spread = run.shape_spread.unwrap_or(f64::INFINITY);
    let held = run.status == Status::Unfinished && !extensional && spread <= CURVE_SPREAD;
    if run.status != Status::Steady && !held {
        return Err(format!("the transient: {}", run.reason));
    }
    if !extensional {
        return Ok((run.surface, run.reason, run.shape_spread));
    }
    let options = SteadyOptions {
        deadline,
        ..SteadyOptions::default()
    };
    let (_, solved, _) = newton_with_handovers(capsule, (&transient, run), &options, &mut |_| {});
    if solved.converged() {
        Ok((
            solved.surface,
            format!("Newton–Krylov: {}", solved.reason),
            None,
        ))
    } else {
        Err(format!("Newton–Krylov: {}", solved.reason))
    }
}

/// The curve of `spec` (its Ω unused) in `measure` at `n` points up to `ca_max`
/// ([`CURVE_POINTS`] in a fit); `progress` sees each point.
pub fn curve3d(
    spec: &ProblemSpec,
    measure: DeformationMeasure,
    (n, ca_max): (usize, f64),
    deadline: Deadline,
    progress: &mut dyn FnMut(&CurvePoint),
) -> Result<Curve3d, CapsimError> {
    let extensional = spec.is_extensional()?;
    let at = |ca: f64| {
        ProblemSpec {
            capillary_number: ca,
            ..spec.clone()
        }
        .build()
    };
    let rest = at(ca_max / n.max(1) as f64)?;
    let (mut ca, mut d) = (vec![0.0], vec![measure_of(&rest, &rest.start(), measure)]);
    let mut points = Vec::new();
    for k in 1..=n {
        let target = ca_max * k as f64 / n as f64;
        deadline.check("the fit's curve in 3D")?;
        let capsule = at(target)?;
        let (shape, reason, spread) =
            steady_shape(&capsule, extensional, deadline).map_err(|cause| {
                CapsimError::NoSteadyState {
                    parameter: "Ω",
                    target,
                    reached: *ca.last().unwrap_or(&0.0),
                    cause: format!("{cause}; a smaller ca_max keeps the curve below it"),
                }
            })?;
        let state = observe_state(&capsule, &shape, 0.0);
        let point = CurvePoint {
            ca: target,
            deformation: measured(&state, &shape, measure),
            reason,
            compressed: compressed(&state),
            spread,
        };
        progress(&point);
        ca.push(point.ca);
        d.push(point.deformation);
        points.push(point);
    }
    Ok(Curve3d {
        curve: SteadyCurve::from_points(ca, d, CurveEnd::Limit)?,
        points,
    })
}
