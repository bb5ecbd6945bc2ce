//! The steady branch by pseudo-arclength continuation in Ω, its stability, and its fold (the
//! critical capillary number Ω_c beyond which no steady shape exists: the paper's burst).
//!
//! Unknowns `w = (y, μ, Ω)` (see [`crate::steady`]); the corrector adds the arclength equation
//! `⟨w − w_pred, τ⟩ = 0` with the secant tangent τ in the metric
//! `⟨a, b⟩ = Σ_y a b / (2M) + θ² a_Ω b_Ω` (θ = 10). The fold is detected when the Ω component of
//! the tangent changes sign and refined by maximising Ω over the pole half-length a (a regular
//! parameter through the fold): each Ω(a) is a Newton solve with `x_pole(y) = a`, and successive
//! parabolic interpolation converges to the maximum.
//!
//! Stability: eigenvalues of the linearised dynamics restricted to volume-preserving
//! perturbations (which removes the neutral mode of the inflated family): for a capsule the
//! velocity Jacobian ∂v/∂y, for a drop ∂(v·n)/∂ξ with ξ the normal displacements.

use crate::error::CapsimError;
use crate::model::Problem;
use crate::steady::{newton, pack, solve_steady, SteadyOptions};
use faer::Mat;

/// Settings of the continuation.
#[derive(Debug, Clone, Copy)]
pub struct ContinuationOptions {
    /// First capillary number of the branch.
    pub ca_start: f64,
    /// Give up looking for a fold beyond this Ω.
    pub ca_max: f64,
    /// Stop once the max stretch (capsule) or a/A (drop) passes this on the unstable branch.
    pub stretch_limit: f64,
    /// Points to follow on the unstable branch after the fold.
    pub points_after_fold: usize,
    /// Largest arclength step.
    pub max_step: f64,
    /// Newton settings of the corrector.
    pub newton: SteadyOptions,
}

impl Default for ContinuationOptions {
    fn default() -> Self {
        ContinuationOptions {
            ca_start: 0.002,
            ca_max: 0.5,
            stretch_limit: 4.0,
            points_after_fold: 4,
            max_step: 0.08,
            newton: SteadyOptions::default(),
        }
    }
}

/// One point of the branch.
#[derive(Debug, Clone)]
pub struct BranchPoint {
    /// Capillary number.
    pub ca: f64,
    /// Deformation D.
    pub deformation: f64,
    /// Max meridional stretch.
    pub max_stretch: f64,
    /// σ_ss at the equator.
    pub equator_tension: f64,
    /// Number of eigenvalues of the linearised dynamics with positive real part.
    pub unstable_modes: usize,
    /// Volume multiplier (error indicator).
    pub multiplier: f64,
    /// dΩ/ds of the tangent at this point.
    pub ca_slope: f64,
    /// Node positions.
    pub x: Vec<f64>,
    /// Node radii.
    pub r: Vec<f64>,
}

/// The refined fold.
#[derive(Debug, Clone)]
pub struct Fold {
    /// Ω_c.
    pub ca: f64,
    /// D at Ω_c.
    pub deformation: f64,
    /// Max stretch at Ω_c.
    pub max_stretch: f64,
    /// σ_ss at the equator at Ω_c.
    pub equator_tension: f64,
    /// Pole half-length at Ω_c.
    pub pole: f64,
}

/// A traced branch.
#[derive(Debug, Clone)]
pub struct Branch {
    /// Points in order along the branch.
    pub points: Vec<BranchPoint>,
    /// The fold, if one was found below `ca_max`.
    pub fold: Option<Fold>,
    /// Why the tracing stopped.
    pub reason: String,
}

const THETA: f64 = 10.0;

fn metric_dot(a: &[f64], b: &[f64], m: usize) -> f64 {
    let ys: f64 = (0..2 * m).map(|k| a[k] * b[k]).sum::<f64>() / (2 * m) as f64;
    ys + THETA * THETA * a[2 * m + 1] * b[2 * m + 1]
}

fn secant(w1: &[f64], w0: &[f64], m: usize) -> (Vec<f64>, f64) {
    let mut d: Vec<f64> = w1.iter().zip(w0).map(|(a, b)| a - b).collect();
    d[2 * m] = 0.0;
    let n = metric_dot(&d, &d, m).sqrt();
    (d.iter().map(|v| v / n).collect(), n)
}

/// Number of unstable eigenvalues of the linearised dynamics at a steady state, from the Newton
/// Jacobian `j` ((2M+1) × (2M+2)) at w.
pub fn unstable_modes(problem: &Problem, w: &[f64], j: &Mat<f64>) -> usize {
    let m = problem.nodes();
    let (x, r) = (&w[..m], &w[m..2 * m]);
    let geom = crate::geometry::Geometry::new(&problem.disc, x, r);
    // Dynamics Jacobian A, volume gradient g and multiplier direction ν in the chosen coordinates.
    let (a, g, nu) = if problem.law.is_fluid() {
        // Normal displacements ξ_j: y = y₀ + ξ_j n_j.
        let a = Mat::<f64>::from_fn(m, m, |i, k| {
            j[(i, k)] * geom.normal[k].0 + j[(i, m + k)] * geom.normal[k].1
        });
        let g: Vec<f64> = (0..m)
            .map(|k| j[(2 * m, k)] * geom.normal[k].0 + j[(2 * m, m + k)] * geom.normal[k].1)
            .collect();
        (a, g, vec![1.0; m])
    } else {
        let a = Mat::<f64>::from_fn(2 * m, 2 * m, |i, k| j[(i, k)]);
        let g: Vec<f64> = (0..2 * m).map(|k| j[(2 * m, k)]).collect();
        let nu: Vec<f64> = (0..2 * m)
            .map(|k| {
                if k < m {
                    geom.normal[k].0
                } else {
                    geom.normal[k - m].1
                }
            })
            .collect();
        (a, g, nu)
    };
    reduced_unstable_count(&a, &g, &nu)
}

/// Eigenvalues of `P A` on the subspace g·u = 0, P = I − ν gᵀ/(g·ν); counts Re λ > 0.
fn reduced_unstable_count(a: &Mat<f64>, g: &[f64], nu: &[f64]) -> usize {
    let n = g.len();
    // Householder reflector H with H g ∝ e₀: its columns 1..n span g^⊥.
    let gn = g.iter().map(|v| v * v).sum::<f64>().sqrt();
    let mut v = g.to_vec();
    v[0] += gn.copysign(g[0]);
    let vn2: f64 = v.iter().map(|x| x * x).sum();
    let h = |i: usize, k: usize| (if i == k { 1.0 } else { 0.0 }) - 2.0 * v[i] * v[k] / vn2;
    let q = Mat::<f64>::from_fn(n, n - 1, |i, k| h(i, k + 1));
    let gnu: f64 = g.iter().zip(nu).map(|(a, b)| a * b).sum();
    let aq = a * &q;
    // P (A Q) = A Q − ν (gᵀ A Q)/(g·ν).
    let mut paq = aq.clone();
    for k in 0..n - 1 {
        let s: f64 = (0..n).map(|i| g[i] * aq[(i, k)]).sum::<f64>() / gnu;
        for i in 0..n {
            paq[(i, k)] -= nu[i] * s;
        }
    }
    let reduced = q.transpose() * &paq;
    let Ok(eig) = reduced.eigenvalues() else {
        return usize::MAX;
    };
    let scale = eig.iter().fold(0.0f64, |s, z| s.max(z.re.abs()));
    eig.iter().filter(|z| z.re > 1e-9 * scale).count()
}

fn point_from(problem: &Problem, w: &[f64], j: &Mat<f64>, slope: f64) -> BranchPoint {
    let m = problem.nodes();
    let (x, r) = (&w[..m], &w[m..2 * m]);
    let (_, membrane) = problem.mechanics(x, r);
    BranchPoint {
        ca: w[2 * m + 1],
        deformation: problem.deformation(x, r),
        max_stretch: stretch(problem, x, r, &membrane),
        equator_tension: problem.equator_tension(&membrane),
        unstable_modes: unstable_modes(problem, w, j),
        multiplier: w[2 * m],
        ca_slope: slope,
        x: x.to_vec(),
        r: r.to_vec(),
    }
}

fn stretch(problem: &Problem, x: &[f64], r: &[f64], m: &crate::load::MembraneState) -> f64 {
    if problem.law.is_fluid() {
        problem.semi_axes(x, r).0 / problem.shape.a
    } else {
        problem.max_stretch(m)
    }
}

/// Traces the steady branch from Ω = `ca_start` through the fold. `observe` sees every point.
pub fn trace_branch(
    problem: &Problem,
    opts: &ContinuationOptions,
    observe: &mut dyn FnMut(&BranchPoint),
) -> Result<Branch, CapsimError> {
    let m = problem.nodes();
    let (x0, r0) = problem.reference_positions();
    // The first two points by the robust steady solver (it falls back on natural continuation
    // when Newton from the reference shape fails, e.g. for disks).
    let first = solve_steady(&problem.at_ca(opts.ca_start), &x0, &r0, &opts.newton)?;
    let second = solve_steady(
        &problem.at_ca(2.0 * opts.ca_start),
        &first.x,
        &first.r,
        &opts.newton,
    )?;
    let (wa, ja) = (first.packed(), first.jacobian);
    let wb = second.packed();
    let (mut tangent, mut step) = secant(&wb, &wa, m);
    let mut points = vec![point_from(problem, &wa, &ja, tangent[2 * m + 1])];
    observe(&points[0]);
    let mut current = wa;
    let mut fold_index: Option<usize> = None;
    let reason;
    loop {
        let predicted: Vec<f64> = current
            .iter()
            .zip(&tangent)
            .map(|(c, t)| c + step * t)
            .collect();
        let t_fixed = tangent.clone();
        let p_fixed = predicted.clone();
        let arclength = move |w: &[f64]| {
            let d: Vec<f64> = w.iter().zip(&p_fixed).map(|(a, b)| a - b).collect();
            metric_dot(&d, &t_fixed, w.len() / 2 - 1)
        };
        let corrected = newton(problem, &predicted, Some(&arclength), &opts.newton);
        let Ok((w, history, j)) = corrected else {
            step *= 0.5;
            if step < 1e-6 {
                reason = "continuation step collapsed".to_string();
                break;
            }
            continue;
        };
        let (new_tangent, _) = secant(&w, &current, m);
        let point = point_from(problem, &w, &j, new_tangent[2 * m + 1]);
        observe(&point);
        let passed_fold =
            fold_index.is_none() && new_tangent[2 * m + 1] < 0.0 && tangent[2 * m + 1] > 0.0;
        points.push(point);
        if passed_fold {
            fold_index = Some(points.len() - 1);
        }
        current = w;
        tangent = new_tangent;
        if history.len() <= 4 {
            step = (step * 1.5).min(opts.max_step);
        }
        let last = points.last().expect("non-empty");
        if let Some(f) = fold_index {
            if points.len() - f >= opts.points_after_fold {
                reason = format!(
                    "followed the unstable branch for {} points past the fold",
                    opts.points_after_fold
                );
                break;
            }
        }
        if last.max_stretch > opts.stretch_limit {
            reason = format!(
                "stretch {:.3} passed the limit {}",
                last.max_stretch, opts.stretch_limit
            );
            break;
        }
        if last.ca > opts.ca_max {
            reason = format!("Ω passed ca-max = {} without a fold", opts.ca_max);
            break;
        }
        if points.len() > 400 {
            reason = "400 points without a fold".to_string();
            break;
        }
    }
    let fold = match fold_index {
        Some(f) => Some(refine_fold(problem, &points, f, &opts.newton)?),
        None => None,
    };
    Ok(Branch {
        points,
        fold,
        reason,
    })
}

/// Ω at a given pole half-length a, from the warm start w0 (Newton with `x_pole(y) = a`).
fn ca_at_pole(
    problem: &Problem,
    a: f64,
    w0: &[f64],
    opts: &SteadyOptions,
) -> Result<Vec<f64>, CapsimError> {
    let m = problem.nodes();
    let pole = move |w: &[f64]| problem.semi_axes(&w[..m], &w[m..2 * m]).0 - a;
    Ok(newton(problem, w0, Some(&pole), opts)?.0)
}

/// Maximises Ω over the pole half-length near the detected fold (successive parabolic
/// interpolation on three bracketing branch points).
fn refine_fold(
    problem: &Problem,
    points: &[BranchPoint],
    f: usize,
    opts: &SteadyOptions,
) -> Result<Fold, CapsimError> {
    let m = problem.nodes();
    let pack_point = |p: &BranchPoint| pack(&p.x, &p.r, p.multiplier, p.ca);
    // The point of largest Ω around the fold and its neighbours.
    let best = (f.saturating_sub(2)..(f + 2).min(points.len()))
        .max_by(|&a, &b| points[a].ca.total_cmp(&points[b].ca))
        .expect("non-empty");
    let lo = best.saturating_sub(1);
    let hi = (best + 1).min(points.len() - 1);
    let mut samples: Vec<(f64, f64, Vec<f64>)> = [lo, best, hi]
        .iter()
        .map(|&i| {
            let w = pack_point(&points[i]);
            let a = problem.semi_axes(&points[i].x, &points[i].r).0;
            (a, points[i].ca, w)
        })
        .collect();
    for _ in 0..40 {
        samples.sort_by(|p, q| p.0.total_cmp(&q.0));
        let [(a0, f0, _), (a1, f1, _), (a2, f2, _)] =
            [&samples[0], &samples[1], &samples[2]].map(|s| (s.0, s.1, ()));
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
            break;
        }
        // A failed refinement solve keeps the best point found so far.
        let Ok(w) = ca_at_pole(problem, a_new, &nearest.2.clone(), opts) else {
            break;
        };
        let ca = w[2 * m + 1];
        // Replace the sample of lowest Ω.
        let worst = (0..3)
            .min_by(|&i, &k| samples[i].1.total_cmp(&samples[k].1))
            .expect("three");
        samples[worst] = (a_new, ca, w);
    }
    let (a, ca, w) = samples
        .iter()
        .max_by(|p, q| p.1.total_cmp(&q.1))
        .cloned()
        .expect("three samples");
    let (x, r) = (&w[..m], &w[m..2 * m]);
    let (_, membrane) = problem.mechanics(x, r);
    Ok(Fold {
        ca,
        deformation: problem.deformation(x, r),
        max_stretch: stretch(problem, x, r, &membrane),
        equator_tension: problem.equator_tension(&membrane),
        pole: a,
    })
}
