//! The steady deformation curve D(Ω) of a problem, from its branch up to the fold, as a
//! smooth interpolant: the branch points parametrised by the chord length of the curve
//! (Ω/Ω_scale, D), Ω and D each by the cubic through the four nearest points (fourth order
//! whatever the continuation's step sequence), Ω inverted by bisection. Near the fold D(Ω)
//! has a square-root singularity, which the parametrisation by chord length does not see.

use crate::error::CapsimError;
use crate::observables::DeformationMeasure;
use crate::problem::Problem;
use crate::solve::continuation::{trace_branch, ContinuationOptions};

/// D(Ω) on the stable branch, 0 ≤ Ω ≤ Ω_c.
#[derive(Debug, Clone)]
pub struct SteadyCurve {
    /// The chord-length parameter of each point (0 at the origin).
    chord: Vec<f64>,
    ca: Vec<f64>,
    deformation: Vec<f64>,
    end: CurveEnd,
    even: bool,
}

/// Where a curve ends: at the fold of its branch (no steady state beyond: a fit may put its
/// largest point there), or at the largest Ω it was computed to (steady states go on beyond:
/// a fit that needs them must be refused, not clipped).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum CurveEnd {
    /// Just below the fold Ω_c.
    Fold,
    /// At the largest Ω asked for.
    Limit,
}

/// Ω's scale in the chord length (D ≈ 10 Ω at small deformation: both axes count alike).
const CA_SCALE: f64 = 0.1;

/// The cubic through the points `(s[j], y[j])`, j < 4, and its derivative at `t` (Lagrange).
fn cubic(s: &[f64], y: &[f64], t: f64) -> (f64, f64) {
    let (mut value, mut rate) = (0.0, 0.0);
    for j in 0..4 {
        let (mut basis, mut basis_rate) = (1.0, 0.0);
        for m in (0..4).filter(|&m| m != j) {
            let denominator = s[j] - s[m];
            // (b · (t − s_m)/d)' = b'(t − s_m)/d + b/d.
            basis_rate = (basis_rate * (t - s[m]) + basis) / denominator;
            basis *= (t - s[m]) / denominator;
        }
        value += y[j] * basis;
        rate += y[j] * basis_rate;
    }
    (value, rate)
}

/// Largest arclength step of the branch behind the curve (the continuation's default is
/// 0.08): points close enough for the interpolant to carry D to ~1e-6.
const CURVE_STEP: f64 = 0.01;

/// First Ω of the branch behind the curve (the continuation's default is 0.002): below it D
/// is the quadratic through the origin and the first two points.
const CURVE_START: f64 = 1e-4;

impl SteadyCurve {
    /// The curve of `problem` (its Ω unused) in `measure`: the branch from Ω = 1e-4 to its
    /// fold, traced with arclength steps of at most 0.01, without the stability of its points.
    pub fn of(
        problem: &Problem,
        opts: &ContinuationOptions,
        measure: DeformationMeasure,
    ) -> Result<Self, CapsimError> {
        let opts = ContinuationOptions {
            max_step: opts.max_step.min(CURVE_STEP),
            ca_start: opts.ca_start.min(CURVE_START),
            stability: false,
            points_after_fold: 0,
            ..*opts
        };
        let branch = trace_branch(problem, &opts, &mut |_| {})?;
        if branch.fold.is_none() {
            return Err(CapsimError::NoSteadyState {
                parameter: "Ω",
                target: opts.ca_max,
                reached: branch.points.last().map_or(0.0, |p| p.ca),
                cause: format!("the branch has no fold below ca_max ({})", branch.end),
            });
        }
        // The stable part: up to the largest Ω, from the rest shape at Ω = 0.
        let top = branch
            .points
            .iter()
            .enumerate()
            .max_by(|a, b| a.1.ca.total_cmp(&b.1.ca))
            .map_or(0, |(k, _)| k);
        let points = &branch.points[..=top];
        let ca = std::iter::once(0.0)
            .chain(points.iter().map(|p| p.ca))
            .collect();
        let rest = measure.of(problem, problem.reference_meridian());
        let d = std::iter::once(rest)
            .chain(points.iter().map(|p| measure.of(problem, &p.meridian)))
            .collect();
        SteadyCurve::from_points(ca, d, CurveEnd::Fold)
    }

    /// The curve through the points `(ca[k], deformation[k])` of a stable branch, the first
    /// the rest shape (Ω = 0), Ω increasing, at least three points; `end` says whether the
    /// last is just below a fold.
    pub fn from_points(
        ca: Vec<f64>,
        deformation: Vec<f64>,
        end: CurveEnd,
    ) -> Result<Self, CapsimError> {
        let increasing = ca.windows(2).all(|w| w[1] > w[0]);
        if ca.len() < 3 || ca.len() != deformation.len() || ca[0] != 0.0 || !increasing {
            return Err(CapsimError::invalid(
                "curve",
                format!("{} points, Ω = {ca:?}", ca.len()),
                "at least three points of a branch from the rest shape (Ω = 0), Ω increasing",
            ));
        }
        let chord = std::iter::once(0.0)
            .chain(
                ca.iter()
                    .zip(&deformation)
                    .collect::<Vec<_>>()
                    .windows(2)
                    .scan(0.0, |length, w| {
                        *length += ((w[1].0 - w[0].0) / CA_SCALE).hypot(w[1].1 - w[0].1);
                        Some(*length)
                    }),
            )
            .collect();
        Ok(SteadyCurve {
            chord,
            ca,
            deformation,
            end,
            even: false,
        })
    }

    /// The curve of a measure that is even in Ω (a capsule in a straight tube: the flow
    /// reversed is the shape reflected, whose length, width and silhouette are the same), so
    /// that below its first point it is `D₀ + bΩ² + cΩ⁴` rather than a quadratic.
    pub fn even(self) -> Self {
        SteadyCurve { even: true, ..self }
    }

    /// The curve ending at `end` instead (e.g. a fold where its states stop short).
    pub fn with_end(self, end: CurveEnd) -> Self {
        SteadyCurve { end, ..self }
    }

    /// Where the curve ends.
    pub fn end(&self) -> CurveEnd {
        self.end
    }

    /// The four points around interval [k, k + 1] (fewer at the ends: the nearest four).
    fn stencil(&self, k: usize) -> std::ops::Range<usize> {
        let first = k.saturating_sub(1).min(self.ca.len().saturating_sub(4));
        first..first + 4
    }

    /// Below the branch's first point: the quadratic `D = D₀ + aΩ + bΩ²` through the rest
    /// shape's and the first two points (D is analytic in Ω there, its error O(Ω³)); for a
    /// curve even in Ω, `D₀ + aΩ² + bΩ⁴` (error O(Ω⁶)).
    fn small_deformation(&self, ca: f64) -> (f64, f64) {
        let square = |v: f64| if self.even { v * v } else { v };
        let (x1, x2, x) = (square(self.ca[1]), square(self.ca[2]), square(ca));
        let y0 = self.deformation[0];
        let (y1, y2) = (self.deformation[1] - y0, self.deformation[2] - y0);
        let b = (y2 / x2 - y1 / x1) / (x2 - x1);
        let a = y1 / x1 - b * x1;
        // dD/dΩ = (a + 2bX) dX/dΩ, X = Ω or Ω².
        let dx = if self.even { 2.0 * ca } else { 1.0 };
        (y0 + a * x + b * x * x, (a + 2.0 * b * x) * dx)
    }

    /// The largest Ω of the curve (its last branch point, just below the fold Ω_c).
    pub fn ca_max(&self) -> f64 {
        *self.ca.last().unwrap_or(&0.0)
    }

    /// `(D, dD/dΩ)` at Ω, or None beyond the curve (no stable steady state there).
    pub fn deformation(&self, ca: f64) -> Option<(f64, f64)> {
        if !(0.0..=self.ca_max()).contains(&ca) {
            return None;
        }
        if ca < self.ca[1] {
            return Some(self.small_deformation(ca));
        }
        let last = self.ca.len() - 1;
        let k = self.ca.partition_point(|&v| v <= ca).saturating_sub(1);
        let k = k.min(last - 1);
        // Ω(s_k) ≤ Ω ≤ Ω(s_{k+1}): bisection on the cubic of Ω, then the values there.
        let points = self.stencil(k);
        let (s, omega, d) = (
            &self.chord[points.clone()],
            &self.ca[points.clone()],
            &self.deformation[points],
        );
        let (mut lo, mut hi) = (self.chord[k], self.chord[k + 1]);
        for _ in 0..60 {
            let mid = 0.5 * (lo + hi);
            if cubic(s, omega, mid).0 < ca {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        let t = 0.5 * (lo + hi);
        let (value, dd) = cubic(s, d, t);
        let (_, dca) = cubic(s, omega, t);
        Some((value, if dca > 0.0 { dd / dca } else { f64::INFINITY }))
    }
}
