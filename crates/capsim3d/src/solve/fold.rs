//! The fold of the steady branch in an extensional flow: the largest capillary number Ω_c at
//! which a steady shape exists (beyond it the capsule stretches without end, the paper's
//! "burst"). Ω has a maximum along the branch, so the branch is followed in its half-length
//! ℓ (`steady::Control::HalfLength`, Ω an unknown), which grows through the fold: natural
//! continuation in ℓ with a secant predictor until Ω decreases, then parabolic steps on
//! Ω(ℓ) toward its vertex, each a converged Newton–Krylov solve. The reported Ω_c is the
//! vertex of the parabola through the three solved points nearest the top; it is converged
//! when it lies within `tol` of the largest Ω actually solved. A steady shape exists there (to
//! Newton's tolerance), so Ω_c is at least that Ω; the gap to the vertex bounds the
//! interpolation's error near a quadratic top. Neither includes the discretisation's error
//! (a study in p gives that). An unconverged search reports no Ω_c (NaN).

use crate::capsule::Problem;
use crate::geometry::surface::Surface;
use crate::geometry::vector::Vec3;
use crate::observables::EquivalentEllipsoid;
use crate::solve::steady::{
    half_length, steady_state, steady_state_controlled, Control, SteadyOptions, SteadyResult,
};
use capsim_core::outcome::Status;

/// Options of the fold search.
#[derive(Debug, Clone, Copy)]
pub struct FoldOptions {
    /// The first step in the half-length ℓ (halved, up to four times, when a solve fails).
    pub step: f64,
    /// Most solved points on the branch.
    pub max_points: usize,
    /// Converged when the vertex Ω lies within this of the largest Ω solved.
    pub tol: f64,
    /// The Newton solves' options.
    pub steady: SteadyOptions,
}

impl Default for FoldOptions {
    fn default() -> Self {
        FoldOptions {
            step: 0.1,
            max_points: 80,
            tol: 1e-9,
            steady: SteadyOptions::default(),
        }
    }
}

/// A solved steady point of the branch.
#[derive(Debug, Clone)]
pub struct BranchPoint {
    /// Ω.
    pub ca: f64,
    /// ℓ along the stretching axis.
    pub half_length: f64,
    /// The three semi-axes of the equivalent ellipsoid, largest first.
    pub semi_axes: [f64; 3],
    /// `(a₁ − a₃)/(a₁ + a₃)` of those semi-axes (Taylor's D of the largest section).
    pub deformation: f64,
    /// Newton steps of its solve.
    pub newton_steps: usize,
    /// The volume multiplier μ of its solve (the discretisation's flux error).
    pub volume_multiplier: f64,
    /// The shape.
    pub surface: Surface,
}

/// The outcome of the fold search.
#[derive(Debug, Clone)]
pub struct FoldResult {
    /// `Steady` when the vertex is within `tol` of a solved point (the fold found), else
    /// `Failed` (the reason says why).
    pub status: Status,
    /// What happened.
    pub reason: String,
    /// Ω_c, the vertex of Ω(ℓ) (NaN unless converged).
    pub ca: f64,
    /// The gap `Ω_c − Ω_best` ≥ 0 between the vertex and the best solved point (NaN unless
    /// converged): Ω_best ≤ Ω_c at this resolution, the vertex Ω_best + gap.
    pub error: f64,
    /// The solved points in order of ℓ.
    pub branch: Vec<BranchPoint>,
    /// The index in `branch` of the largest Ω solved (None when nothing was solved).
    pub best: Option<usize>,
    /// Velocity evaluations used.
    pub evaluations: usize,
}

impl FoldResult {
    /// True when the fold was found.
    pub fn converged(&self) -> bool {
        self.status == Status::Steady
    }
}

/// The axis of the strain rate's largest eigenvalue (the direction the capsule stretches), or
/// None when that eigenvalue is repeated (biaxial extension: no single axis) or not positive.
pub fn stretching_axis(capsule: &Problem) -> Option<Vec3> {
    let e = capsule.flow().strain_rate();
    let matrix = faer::Mat::from_fn(3, 3, |i, j| e[i][j]);
    match matrix.self_adjoint_eigen(faer::Side::Lower) {
        Ok(eigen) => {
            let (s, u) = (eigen.S(), eigen.U());
            let scale = s[2].abs().max(s[0].abs());
            if !(s[2] > 0.0 && s[2] - s[1] > 1e-9 * scale) {
                return None;
            }
            let mut axis = [u[(0, 2)], u[(1, 2)], u[(2, 2)]];
            // The sign is a convention: the largest component positive.
            let k = (0..3)
                .max_by(|&a, &b| axis[a].abs().total_cmp(&axis[b].abs()))
                .unwrap_or(0);
            if axis[k] < 0.0 {
                axis = axis.map(|v| -v);
            }
            Some(axis)
        }
        Err(_) => None,
    }
}

fn point(capsule: &Problem, axis: Vec3, result: SteadyResult) -> BranchPoint {
    let surface = result.surface;
    let geometry = surface.geometry(capsule.transform());
    let semi_axes = EquivalentEllipsoid::of(&geometry).semi_axes();
    BranchPoint {
        ca: result.ca,
        half_length: half_length(capsule, &surface, axis),
        deformation: (semi_axes[0] - semi_axes[2]) / (semi_axes[0] + semi_axes[2]),
        semi_axes,
        newton_steps: result.speeds.len() - 1,
        volume_multiplier: result.volume_multiplier,
        surface,
    }
}

/// `a + t (b − a)` coefficient-wise.
fn blend(a: &Surface, b: &Surface, t: f64) -> Surface {
    let mut out = a.clone();
    for (o, (x, y)) in out
        .position
        .iter_mut()
        .zip(a.position.iter().zip(&b.position))
    {
        for (v, (p, q)) in o.cos.iter_mut().zip(x.cos.iter().zip(&y.cos)) {
            *v = p + t * (q - p);
        }
        for (v, (p, q)) in o.sin.iter_mut().zip(x.sin.iter().zip(&y.sin)) {
            *v = p + t * (q - p);
        }
    }
    out
}

/// The vertex (ℓ*, Ω*) of the parabola through three points of Ω(ℓ), or None when they are
/// collinear or open upward (no maximum).
fn vertex(points: [(f64, f64); 3]) -> Option<(f64, f64)> {
    let [(x0, y0), (x1, y1), (x2, y2)] = points;
    let d01 = (y1 - y0) / (x1 - x0);
    let d12 = (y2 - y1) / (x2 - x1);
    let curvature = (d12 - d01) / (x2 - x0);
    if curvature.is_nan() || curvature >= 0.0 {
        return None;
    }
    // y = y1 + d·(x − x1) + c·(x − x1)², d the slope at x1.
    let slope = d01 + curvature * (x1 - x0);
    let x = x1 - slope / (2.0 * curvature);
    Some((x, y1 - slope * slope / (4.0 * curvature)))
}

struct Search<'a> {
    capsule: &'a Problem,
    axis: Vec3,
    options: FoldOptions,
    branch: Vec<BranchPoint>,
    evaluations: usize,
}

impl Search<'_> {
    /// Solves at half-length ℓ from the predictor (`guess`, `omega`); the point is inserted in
    /// ℓ order.
    fn solve(&mut self, value: f64, guess: &Surface, omega: f64) -> Result<usize, String> {
        let control = Control::HalfLength {
            axis: self.axis,
            value,
        };
        let result =
            steady_state_controlled(self.capsule, guess, omega, control, &self.options.steady);
        self.evaluations += result.evaluations;
        if !result.converged() {
            return Err(format!(
                "the solve at ℓ = {value:.6} failed: {}",
                result.reason
            ));
        }
        let p = point(self.capsule, self.axis, result);
        let at = self
            .branch
            .partition_point(|b| b.half_length < p.half_length);
        self.branch.insert(at, p);
        Ok(at)
    }

    /// The predictor at ℓ from the two solved points nearest it (linear in ℓ).
    fn predict(&self, value: f64) -> (Surface, f64) {
        let mut order: Vec<usize> = (0..self.branch.len()).collect();
        order.sort_by(|&a, &b| {
            let da = (self.branch[a].half_length - value).abs();
            let db = (self.branch[b].half_length - value).abs();
            da.total_cmp(&db)
        });
        let near = &self.branch[order[0]];
        let Some(&second) = order.get(1) else {
            return (near.surface.clone(), near.ca);
        };
        let other = &self.branch[second];
        let t = (value - near.half_length) / (other.half_length - near.half_length);
        let omega = near.ca + t * (other.ca - near.ca);
        (blend(&near.surface, &other.surface, t), omega)
    }

    fn best(&self) -> Option<usize> {
        (0..self.branch.len()).max_by(|&a, &b| {
            let (x, y) = (&self.branch[a], &self.branch[b]);
            x.ca.total_cmp(&y.ca)
        })
    }

    /// Marches in ℓ from the last point until Ω decreases (the top is bracketed); the step is
    /// halved after a failed solve (given up below step/16) and doubled back after a success.
    fn bracket(&mut self) -> Result<(), String> {
        let mut step = self.options.step;
        loop {
            let n = self.branch.len();
            if n >= 3 && self.branch[n - 1].ca < self.branch[n - 2].ca {
                return Ok(());
            }
            if n >= self.options.max_points {
                return Err(format!("{n} points without passing the fold"));
            }
            let value = self.branch[n - 1].half_length + step;
            let (guess, omega) = self.predict(value);
            match self.solve(value, &guess, omega) {
                Ok(_) => step = (2.0 * step).min(self.options.step),
                Err(reason) => {
                    step *= 0.5;
                    if step < self.options.step / 16.0 {
                        return Err(reason);
                    }
                }
            }
        }
    }

    /// Parabolic steps toward the vertex of Ω(ℓ): Ok((Ω_c, gap)) when converged, else the
    /// reason.
    fn refine(&mut self) -> Result<(f64, f64, String), String> {
        loop {
            let n = self.branch.len();
            let best = match self.best() {
                Some(b) if b > 0 && b + 1 < n => b,
                _ => {
                    return Err(
                        "the largest Ω is at an end of the branch: the fold is not bracketed"
                            .into(),
                    )
                }
            };
            let triple =
                [best - 1, best, best + 1].map(|k| (self.branch[k].half_length, self.branch[k].ca));
            let top = self.branch[best].ca;
            let Some((value, omega)) = vertex(triple) else {
                return Err("Ω(ℓ) is not concave at its largest solved point".into());
            };
            let gap = omega - top;
            if gap.abs() <= self.options.tol {
                let reason = format!(
                    "Ω_c within {gap:.1e} of a solved steady point (tol {:.1e})",
                    self.options.tol
                );
                return Ok((omega, gap.abs(), reason));
            }
            if n >= self.options.max_points {
                return Err(format!(
                    "{n} points: the vertex is still {gap:.1e} above the best solved Ω"
                ));
            }
            // A vertex on a solved point cannot improve: the parabola is at the solves' noise.
            let spacing = (triple[2].0 - triple[0].0).abs();
            if self
                .branch
                .iter()
                .any(|b| (b.half_length - value).abs() < 1e-9 * spacing.max(1e-300))
            {
                return Err(format!("the vertex repeats a solved point, {gap:.1e} above its Ω: the solves' accuracy limits Ω_c"));
            }
            let (guess, start) = self.predict(value);
            self.solve(value, &guess, start)?;
        }
    }
}

/// The fold of the steady branch of `capsule` (an extensional flow), starting from the
/// steady shape at the capsule's Ω found from `start`.
pub fn fold(capsule: &Problem, start: &Surface, options: &FoldOptions) -> FoldResult {
    let Some(axis) = stretching_axis(capsule) else {
        return FoldResult {
            status: Status::Failed,
            reason: "the flow has no single stretching axis (its largest strain rate is repeated or not positive)".into(),
            ca: f64::NAN,
            error: f64::NAN,
            branch: vec![],
            best: None,
            evaluations: 0,
        };
    };
    let mut search = Search {
        capsule,
        axis,
        options: *options,
        branch: Vec::new(),
        evaluations: 0,
    };
    let first = steady_state(capsule, start, &options.steady);
    search.evaluations += first.evaluations;
    let outcome = if first.converged() {
        search.branch.push(point(capsule, axis, first));
        search.bracket()
    } else {
        Err(format!("the first steady solve failed: {}", first.reason))
    };
    let (status, reason, ca, error) = match outcome.and_then(|()| search.refine()) {
        Ok((omega, gap, reason)) => (Status::Steady, reason, omega, gap),
        Err(reason) => (Status::Failed, reason, f64::NAN, f64::NAN),
    };
    FoldResult {
        status,
        reason,
        ca,
        error,
        best: search.best(),
        evaluations: search.evaluations,
        branch: search.branch,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The vertex of y = 0.3 − 2(x − 1.25)² from three of its points, unevenly spaced.
    #[test]
    fn the_vertex_of_a_parabola() {
        let y = |x: f64| 0.3 - 2.0 * (x - 1.25) * (x - 1.25);
        let (x, top) = vertex([1.0, 1.1, 1.6].map(|x| (x, y(x)))).unwrap();
        assert!(
            (x - 1.25).abs() < 1e-14 && (top - 0.3).abs() < 1e-15,
            "{x} {top}"
        );
        // Open upward: no maximum.
        assert!(vertex([(0.0, 1.0), (1.0, 0.0), (2.0, 1.0)]).is_none());
    }
}
