//! The fold of the steady branch (the critical capillary number Ω_c) and its mesh study.
//!
//! Refinement: near the detected fold, Ω is maximised over the pole half-length a (a regular
//! parameter through the fold): each Ω(a) is a Newton solve with `x_pole(y) = a`, and
//! successive parabolic interpolation converges to the maximum.
//!
//! Mesh study: the fold at three or more increasing resolutions N₁ < N₂ < N₃, and the one
//! error-bar rule of the project, [`MeshEstimate::from_sequence`].

use crate::error::CapsimError;
use crate::observables::Observables;
use crate::problem::{Problem, ProblemSpec};
use crate::solve::continuation::{trace_branch, Branch, BranchPoint, ContinuationOptions};
use crate::solve::newton::NewtonOptions;
use crate::solve::steady::{newton, SteadyUnknowns};

/// The refined fold.
#[derive(Debug, Clone)]
pub struct Fold {
    /// Ω_c.
    pub ca: f64,
    /// D at Ω_c.
    pub deformation: f64,
    /// [`crate::observables::max_stretch`] at Ω_c.
    pub max_stretch: f64,
    /// σ_ss at the equator at Ω_c.
    pub equator_tension: f64,
    /// Pole half-length at Ω_c.
    pub pole: f64,
    /// True when the parabolic refinement converged (its step fell below 1e-10); false when it
    /// stopped on a failed solve, a degenerate parabola or its iteration limit, and the fold is
    /// then only the best point found.
    pub refined: bool,
}

/// Ω at a given pole half-length a, from the warm start (Newton with `x_pole(y) = a`).
fn ca_at_pole(
    problem: &Problem,
    a: f64,
    start: &SteadyUnknowns,
    opts: &NewtonOptions,
) -> Result<SteadyUnknowns, CapsimError> {
    let m = problem.nodes();
    let disc = problem.discretization();
    let pole = move |w: &[f64]| disc.semi_axes(&w[..m], &w[m..2 * m]).0 - a;
    Ok(newton(problem, start, Some(&pole), opts)?.unknowns)
}

/// Maximises Ω over the pole half-length near the detected fold at index `f` of `points`
/// (successive parabolic interpolation on three bracketing branch points).
pub fn refine_fold(
    problem: &Problem,
    points: &[BranchPoint],
    f: usize,
    opts: &NewtonOptions,
) -> Result<Fold, CapsimError> {
    // The point of largest Ω around the fold and its neighbours.
    let best = (f.saturating_sub(2)..(f + 2).min(points.len()))
        .max_by(|&a, &b| points[a].ca.total_cmp(&points[b].ca))
        .expect("non-empty");
    let lo = best.saturating_sub(1);
    let hi = (best + 1).min(points.len() - 1);
    let mut samples: Vec<(f64, f64, SteadyUnknowns)> = [lo, best, hi]
        .iter()
        .map(|&i| {
            let a = problem.semi_axes(&points[i].meridian).0;
            (a, points[i].ca, points[i].unknowns())
        })
        .collect();
    let mut refined = false;
    for _ in 0..40 {
        samples.sort_by(|p, q| p.0.total_cmp(&q.0));
        let [(a0, f0), (a1, f1), (a2, f2)] = [0, 1, 2].map(|i| (samples[i].0, samples[i].1));
        // Vertex of the parabola through the three points.
        let num = (a1 - a0).powi(2) * (f1 - f2) - (a1 - a2).powi(2) * (f1 - f0);
        let den = (a1 - a0) * (f1 - f2) - (a1 - a2) * (f1 - f0);
        if den == 0.0 {
            break;
        }
        let a_new = (a1 - 0.5 * num / den).clamp(a0, a2);
        let nearest = samples
            .iter()
            .min_by(|p, q| (p.0 - a_new).abs().total_cmp(&(q.0 - a_new).abs()))
            .expect("three samples");
        if (nearest.0 - a_new).abs() < 1e-10 {
            refined = true;
            break;
        }
        let u = match ca_at_pole(problem, a_new, &nearest.2.clone(), opts) {
            Ok(u) => u,
            Err(e) if e.is_budget() => return Err(e),
            Err(_) => break,
        };
        let ca = u.capillary_number;
        // Replace the sample of lowest Ω.
        let worst = (0..3)
            .min_by(|&i, &k| samples[i].1.total_cmp(&samples[k].1))
            .expect("three");
        samples[worst] = (a_new, ca, u);
    }
    let (a, ca, u) = samples
        .iter()
        .max_by(|p, q| p.1.total_cmp(&q.1))
        .cloned()
        .expect("three samples");
    let o = Observables::of(problem, &u.meridian);
    Ok(Fold {
        ca,
        deformation: o.deformation,
        max_stretch: o.max_stretch,
        equator_tension: o.equator_tension,
        pole: a,
        refined,
    })
}

/// A value computed at increasing resolutions, with the error bar of the finest.
#[derive(Debug, Clone, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct MeshEstimate {
    /// The value at the finest resolution.
    pub value: f64,
    /// Error bar of `value`: the larger of the last change and the distance to the Richardson
    /// estimate.
    pub error: f64,
    /// Richardson extrapolation with the observed order (`value` when no order is observed).
    pub richardson: f64,
    /// Observed order of convergence from the last three resolutions, when the changes are
    /// nonzero.
    pub order: Option<f64>,
    /// True when the observed order exceeds 1 (the changes contract faster than first order, so
    /// the last change bounds the error of the finest value) and every value was computed
    /// properly (see [`MeshEstimate::from_sequence`]).
    pub converged: bool,
}

impl MeshEstimate {
    /// The error-bar rule of capsim, used by every mesh study. `nodes` strictly increasing
    /// (at least three), `values` the results there. With the last two changes
    /// `d₁ = |w₂ − w₁|`, `d₂ = |w₃ − w₂|` and ratio ρ = N₃/N₂: order `p = ln(d₁/d₂)/ln ρ`,
    /// Richardson `w₃ + (w₃ − w₂)/(ρᵖ − 1)`, error `max(d₂, |Richardson − w₃|)`. Converged when
    /// `p > 1` and `proper` (e.g. every fold refinement converged): two resolutions agreeing
    /// exactly (no order), changes that do not shrink or shrink only algebraically slowly are
    /// reported as not converged. Returns `None` with fewer than three values or
    /// non-increasing nodes.
    pub fn from_sequence(nodes: &[usize], values: &[f64], proper: bool) -> Option<MeshEstimate> {
        let n = values.len();
        if n < 3 || nodes.len() != n || nodes.windows(2).any(|w| w[1] <= w[0]) {
            return None;
        }
        let (w1, w2, w3) = (values[n - 3], values[n - 2], values[n - 1]);
        let (d1, d2) = ((w2 - w1).abs(), (w3 - w2).abs());
        let ratio = nodes[n - 1] as f64 / nodes[n - 2] as f64;
        let order = (d1 > 0.0 && d2 > 0.0).then(|| (d1 / d2).ln() / ratio.ln());
        let richardson = match order {
            Some(p) if p.is_finite() && p > 0.0 => w3 + (w3 - w2) / (ratio.powf(p) - 1.0),
            _ => w3,
        };
        let finite = values.iter().all(|v| v.is_finite());
        Some(MeshEstimate {
            value: w3,
            error: d2.max((richardson - w3).abs()),
            richardson,
            order,
            converged: finite && proper && order.is_some_and(|p| p > 1.0),
        })
    }
}

/// The default resolutions of the fold's mesh study.
pub const CRITICAL_NODES: [usize; 3] = [16, 20, 24];

/// The resolutions of a mesh study ending at N: N/2, 3N/4, N (N ≥ 8, so that they are
/// distinct and at least [`crate::problem::MIN_NODES`]).
pub fn mesh_study_nodes(finest: usize) -> Result<Vec<usize>, CapsimError> {
    if finest < 8 {
        return Err(CapsimError::invalid(
            "nodes",
            finest,
            "an integer ≥ 8 for a mesh study (resolutions N/2, 3N/4, N)",
        ));
    }
    Ok(vec![finest / 2, (3 * finest) / 4, finest])
}

/// The critical capillary number by a mesh study.
#[derive(Debug, Clone)]
pub struct CriticalStudy {
    /// Resolutions, increasing.
    pub nodes: Vec<usize>,
    /// The branch at each resolution.
    pub branches: Vec<Branch>,
    /// Ω_c with its error bar, when every branch has a fold.
    pub estimate: Option<MeshEstimate>,
}

impl CriticalStudy {
    /// The fold at the finest resolution.
    pub fn finest_fold(&self) -> Option<&Fold> {
        self.branches.last().and_then(|b| b.fold.as_ref())
    }

    /// Ω_c at each resolution.
    pub fn folds(&self) -> Vec<Option<f64>> {
        self.branches
            .iter()
            .map(|b| b.fold.as_ref().map(|f| f.ca))
            .collect()
    }
}

/// Traces the branch of `spec` at each resolution of `nodes` and estimates Ω_c with
/// [`MeshEstimate::from_sequence`]; `observe` sees (N, point) as the branches are traced.
pub fn critical_study(
    spec: &ProblemSpec,
    nodes: &[usize],
    opts: &ContinuationOptions,
    observe: &mut dyn FnMut(usize, &BranchPoint),
) -> Result<CriticalStudy, CapsimError> {
    let mut branches = Vec::new();
    for &n in nodes {
        let problem = ProblemSpec {
            capillary_number: opts.ca_start,
            ..spec.clone()
        }
        .with_nodes(n)
        .build()?;
        branches.push(trace_branch(&problem, opts, &mut |p| observe(n, p))?);
    }
    let folds: Option<Vec<&Fold>> = branches.iter().map(|b| b.fold.as_ref()).collect();
    let estimate = folds.and_then(|f| {
        let values: Vec<f64> = f.iter().map(|f| f.ca).collect();
        MeshEstimate::from_sequence(nodes, &values, f.iter().all(|f| f.refined))
    });
    Ok(CriticalStudy {
        nodes: nodes.to_vec(),
        branches,
        estimate,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn geometric_convergence_gives_a_contracting_estimate() {
        // w(N) = 1 + 2^{−N/4}: changes shrink, the error bar covers the true error.
        let nodes = [16, 20, 24];
        let values: Vec<f64> = nodes
            .iter()
            .map(|&n| 1.0 + 0.5f64.powf(n as f64 / 4.0))
            .collect();
        let e = MeshEstimate::from_sequence(&nodes, &values, true).unwrap();
        assert!(e.converged);
        assert!(e.error >= (e.value - 1.0).abs());
    }

    #[test]
    fn equal_values_or_growing_changes_are_not_converged() {
        let nodes = [16, 20, 24];
        assert!(
            !MeshEstimate::from_sequence(&nodes, &[1.0, 1.0, 1.0], true)
                .unwrap()
                .converged
        );
        assert!(
            !MeshEstimate::from_sequence(&nodes, &[1.0, 1.1, 1.3], true)
                .unwrap()
                .converged
        );
        assert!(
            !MeshEstimate::from_sequence(&nodes, &[1.0, 1.1, 1.15], false)
                .unwrap()
                .converged
        );
        // Changes 0.1 then 0.09: order 0.58 with ρ = 1.2, slower than first order.
        assert!(
            !MeshEstimate::from_sequence(&nodes, &[1.0, 1.1, 1.19], true)
                .unwrap()
                .converged
        );
        assert!(MeshEstimate::from_sequence(&[16, 16, 24], &[1.0, 1.1, 1.15], true).is_none());
    }
}
