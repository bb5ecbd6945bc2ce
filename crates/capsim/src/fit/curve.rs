//! The steady deformation curve D(Ω) of a problem, from its branch up to the fold, as a
//! smooth interpolant: the branch points parametrised by their index, Ω and D each by a
//! monotone cubic (Fritsch–Carlson), inverted for Ω. Near the fold D(Ω) has a square-root
//! singularity, which the parametrisation by index does not see.

use crate::error::CapsimError;
use crate::problem::Problem;
use crate::solve::continuation::{trace_branch, ContinuationOptions};

/// D(Ω) on the stable branch, 0 ≤ Ω ≤ Ω_c.
#[derive(Debug, Clone)]
pub struct SteadyCurve {
    ca: Monotone,
    deformation: Monotone,
}

/// A monotone cubic Hermite interpolant of values at the integers 0, 1, …, n − 1.
#[derive(Debug, Clone)]
struct Monotone {
    values: Vec<f64>,
    slopes: Vec<f64>,
}

impl Monotone {
    /// Fritsch–Carlson slopes: the harmonic mean of the neighbouring secants where they have
    /// the same sign, 0 at a local extremum, one-sided at the ends.
    fn new(values: Vec<f64>) -> Self {
        let n = values.len();
        let secant: Vec<f64> = values.windows(2).map(|w| w[1] - w[0]).collect();
        let slopes = (0..n)
            .map(
                |k| match (k.checked_sub(1).map(|j| secant[j]), secant.get(k)) {
                    (None, Some(&s)) | (Some(s), None) => s,
                    (Some(a), Some(&b)) if a * b > 0.0 => 2.0 * a * b / (a + b),
                    _ => 0.0,
                },
            )
            .collect();
        Monotone { values, slopes }
    }

    /// The value and the derivative at the parameter t ∈ [0, n − 1].
    fn at(&self, t: f64) -> (f64, f64) {
        let last = self.values.len() - 1;
        let k = (t.floor() as usize).min(last - 1);
        let u = t - k as f64;
        let (y0, y1) = (self.values[k], self.values[k + 1]);
        let (m0, m1) = (self.slopes[k], self.slopes[k + 1]);
        let (u2, u3) = (u * u, u * u * u);
        let value = (2.0 * u3 - 3.0 * u2 + 1.0) * y0
            + (u3 - 2.0 * u2 + u) * m0
            + (-2.0 * u3 + 3.0 * u2) * y1
            + (u3 - u2) * m1;
        let rate = (6.0 * u2 - 6.0 * u) * y0
            + (3.0 * u2 - 4.0 * u + 1.0) * m0
            + (-6.0 * u2 + 6.0 * u) * y1
            + (3.0 * u2 - 2.0 * u) * m1;
        (value, rate)
    }
}

/// Largest arclength step of the branch behind the curve (the continuation's default is
/// 0.08): points close enough for the interpolant to carry D to ~1e-6.
const CURVE_STEP: f64 = 0.01;

/// First Ω of the branch behind the curve (the continuation's default is 0.002): below it D
/// is the quadratic through the origin and the first two points.
const CURVE_START: f64 = 1e-4;

impl SteadyCurve {
    /// The curve of `problem` (its Ω unused): the branch from Ω = 1e-4 to its fold, traced
    /// with arclength steps of at most 0.01, without the stability of its points.
    pub fn of(problem: &Problem, opts: &ContinuationOptions) -> Result<Self, CapsimError> {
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
                target: opts.ca_max,
                reached: branch.points.last().map_or(0.0, |p| p.ca),
                cause: format!("the branch has no fold below ca_max ({})", branch.end),
            });
        }
        // The stable part: up to the largest Ω, from the origin (D = 0 at Ω = 0).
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
        let d = std::iter::once(0.0)
            .chain(points.iter().map(|p| p.deformation))
            .collect();
        Ok(SteadyCurve {
            ca: Monotone::new(ca),
            deformation: Monotone::new(d),
        })
    }

    /// Below the branch's first point: the quadratic `D = aΩ + bΩ²` through the origin and
    /// the first two points (D is analytic in Ω there, its error O(Ω³)).
    fn small_deformation(&self, ca: f64) -> (f64, f64) {
        let (x1, x2) = (self.ca.values[1], self.ca.values[2]);
        let (y1, y2) = (self.deformation.values[1], self.deformation.values[2]);
        let b = (y2 / x2 - y1 / x1) / (x2 - x1);
        let a = y1 / x1 - b * x1;
        (a * ca + b * ca * ca, a + 2.0 * b * ca)
    }

    /// The largest Ω of the curve (its last branch point, just below the fold Ω_c).
    pub fn ca_max(&self) -> f64 {
        *self.ca.values.last().unwrap_or(&0.0)
    }

    /// `(D, dD/dΩ)` at Ω, or None beyond the curve (no stable steady state there).
    pub fn deformation(&self, ca: f64) -> Option<(f64, f64)> {
        if !(0.0..=self.ca_max()).contains(&ca) {
            return None;
        }
        if ca < self.ca.values[1] {
            return Some(self.small_deformation(ca));
        }
        let k = self
            .ca
            .values
            .partition_point(|&v| v <= ca)
            .saturating_sub(1);
        let last = self.ca.values.len() - 1;
        let k = k.min(last - 1);
        // Ω(t) is monotone on [k, k + 1]: bisection, then the values there.
        let (mut lo, mut hi) = (k as f64, k as f64 + 1.0);
        for _ in 0..60 {
            let mid = 0.5 * (lo + hi);
            if self.ca.at(mid).0 < ca {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        let t = 0.5 * (lo + hi);
        let (d, dd) = self.deformation.at(t);
        let (_, dca) = self.ca.at(t);
        Some((d, if dca > 0.0 { dd / dca } else { f64::INFINITY }))
    }
}
