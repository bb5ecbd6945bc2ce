//! Newton's Jacobian from the linearised velocity, at the cost of a few velocity evaluations.
//!
//! The boundary velocity at λ = 1 is `v(y) = v∞(y) + S_y[q(y)]/Ω` (positions y = [X; R] of the
//! nodes). Its Jacobian is
//!
//! ```text
//! ∂v/∂y = ∂v∞/∂y + (G + S ∂q/∂y)/Ω
//! ```
//!
//! with `(G, S)` the linearised single layer ([`crate::bim::linearisation`]: one traversal of
//! the panels) and `∂q/∂y` the Jacobian of the membrane load at the nodes, a local and spectral
//! function of the positions, linearised exactly ([`crate::mechanics::load_jacobian`]: the chain rule
//! through the differentiation matrices, one matrix product; by fourth-order central
//! differences, 4 × 2M mechanics evaluations, with the paper's misprinted tangential load);
//! `∂v∞/∂y` by central differences (exact for the linear imposed flows). The steady equations are a cheap,
//! local function of (y, v) ([`crate::solve::steady`]): their Jacobian is their difference
//! quotient at fixed v plus their (linear) v-part applied to ∂v/∂y.
//!
//! At λ ≠ 1 the velocity solves `A(y) v = b(y)` with `b = v∞ + S[q]/Ω` and
//! `A = (1+λ)/2 − (1−λ)(DL − P)` ([`crate::bim::double_layer`], P Wielandt's deflation), so
//! `∂v/∂y = A⁻¹ [∂b/∂y + (1−λ)(∂DL[v]/∂y − ∂(P v)/∂y)]` at fixed nodal v: the double layer's
//! linearisation is the same traversal with the stresslet ([`crate::bim::linearisation`]), the
//! deflation's by central differences (it is local).
//!
//! Not covered (the difference Jacobian serves it): N > [`MAX_LINEARISED_NODES`] (the
//! interpolation tables grow like N² × samples).

use crate::bim::double_layer::{deflation, viscosity_ratio_operator};
use crate::bim::linearisation::{double_layer_linearisation, single_layer_linearisation};
use crate::geometry::meridian::Meridian;
use crate::geometry::Geometry;
use crate::mechanics::load_jacobian::normal_jacobian;
use crate::problem::{Evaluation, Problem};
use crate::solve::budget::Deadline;
use crate::solve::equations::{
    difference_jacobian, equations, equations_velocity_part, multiplier_and_ca_columns,
    SteadyUnknowns,
};
use faer::prelude::*;
use faer::Mat;
use rayon::prelude::*;

/// Largest resolution with the linearised velocity (its tables take about 4 · N · samples ·
/// 8 bytes, 30 MB at N = 256).
pub const MAX_LINEARISED_NODES: usize = 256;

/// Step of the differences of the local functions, relative to max(|y_k|, 0.1) and divided by
/// M (a node displacement acts on the scale of the node spacing, ∝ 1/M), fourth-order central
/// differences: the velocity Jacobian then agrees with the differences of whole evaluations to
/// 4e-11 … 3e-10 of its largest entry (h·M = 2e-3: 1e-7 … 2e-7, truncation; 2e-6: 3e-10 …
/// 2e-9, round-off; second-order differences at 1e-7 left 1e-9, which moved the fold's point
/// along the flat branch of the Mooney sphere by 1e-6 in D).
const LOCAL_STEP: f64 = 2e-4;

/// Columns `k = 0..2M` of the fourth-order central differences of `f` in the node positions y.
fn position_differences(
    y: &Meridian,
    rows: usize,
    f: impl Fn(&Meridian) -> Vec<f64> + Sync,
) -> Mat<f64> {
    let m = y.len();
    let base = y.to_vector();
    let columns: Vec<Vec<f64>> = (0..2 * m)
        .into_par_iter()
        .map(|k| {
            let h = LOCAL_STEP * base[k].abs().max(0.1) / m as f64;
            let at = |d: f64| {
                let mut v = base.clone();
                v[k] += d;
                f(&Meridian::from_vector(&v, m))
            };
            let (p1, n1, p2, n2) = (at(h), at(-h), at(2.0 * h), at(-2.0 * h));
            (0..p1.len())
                .map(|i| (8.0 * (p1[i] - n1[i]) - (p2[i] - n2[i])) / (12.0 * h))
                .collect()
        })
        .collect();
    Mat::from_fn(rows, 2 * m, |i, k| columns[k][i])
}

/// ∂v/∂y at the nodes y and capillary number `ca`, 2M × 2M on `[X; R]` (see the module docs),
/// or `None` where the linearisation does not apply (N > [`MAX_LINEARISED_NODES`]).
pub fn velocity_jacobian(problem: &Problem, y: &Meridian, ca: f64) -> Option<Mat<f64>> {
    if problem.nodes() > MAX_LINEARISED_NODES {
        return None;
    }
    Some(linearised_velocity(
        problem,
        y,
        ca,
        &problem.evaluate_at(y, ca),
    ))
}

/// [`velocity_jacobian`] with the evaluation `ev` at (y, ca) already done.
fn linearised_velocity(problem: &Problem, y: &Meridian, ca: f64, ev: &Evaluation) -> Mat<f64> {
    let m = problem.nodes();
    let right_hand_side = right_hand_side_jacobian(problem, y, ca, ev);
    let lambda = problem.spec().viscosity_ratio;
    if lambda == 1.0 {
        return right_hand_side;
    }
    let disc = problem.discretization();
    let v = ev.velocity();
    let (double_layer, _) =
        double_layer_linearisation(disc, &y.x, &y.r, &ev.velocity_x, &ev.velocity_r);
    let deflated = position_differences(y, 2 * m, |z| {
        deflation(disc, &z.r, Geometry::new(disc, &z.x, &z.r).frame(), &v)
    });
    let a = viscosity_ratio_operator(disc, &y.x, &y.r, ev.geometry.frame(), lambda);
    let rhs = right_hand_side + (double_layer - deflated) * faer::Scale(1.0 - lambda);
    a.partial_piv_lu().solve(&rhs)
}

/// ∂b/∂y of the λ = 1 velocity `b = v∞ + S[q]/Ω` (see the module docs).
fn right_hand_side_jacobian(problem: &Problem, y: &Meridian, ca: f64, ev: &Evaluation) -> Mat<f64> {
    let m = problem.nodes();
    let disc = problem.discretization();
    let (geometric, operator) =
        single_layer_linearisation(disc, &y.x, &y.r, &ev.membrane.load_x, &ev.membrane.load_r);
    let load = problem
        .load_jacobian(&ev.geometry, &ev.membrane)
        .unwrap_or_else(|| {
            position_differences(y, 2 * m, |z| {
                let (_, q) = problem.mechanics(z);
                q.load_x.into_iter().chain(q.load_r).collect()
            })
        });
    let mut j = (geometric + operator * load) * faer::Scale(1.0 / ca);
    let flow = problem.flow();
    for i in 0..m {
        let (x, r) = (y.x[i], y.r[i]);
        let (hx, hr) = (1e-6 * x.abs().max(0.1), 1e-6 * r.abs().max(0.1));
        let ((px, pr), (nx, nr)) = (flow.velocity(x + hx, r), flow.velocity(x - hx, r));
        j[(i, i)] += (px - nx) / (2.0 * hx);
        j[(m + i, i)] += (pr - nr) / (2.0 * hx);
        let ((px, pr), (nx, nr)) = (flow.velocity(x, r + hr), flow.velocity(x, r - hr));
        j[(i, m + i)] += (px - nx) / (2.0 * hr);
        j[(m + i, m + i)] += (pr - nr) / (2.0 * hr);
    }
    j
}

/// The steady Jacobian (2M+1) × (2M+2) at w from [`velocity_jacobian`], or `None` where it does
/// not apply. `dca` is the Ω-derivative of the residual at w.
pub(crate) fn steady_jacobian(problem: &Problem, w: &[f64], dca: &[f64]) -> Option<Mat<f64>> {
    let m = problem.nodes();
    let u = SteadyUnknowns::from_vector(w, m);
    if m > MAX_LINEARISED_NODES {
        return None;
    }
    let ev = problem.evaluate_at(&u.meridian, u.capillary_number);
    let dv = linearised_velocity(problem, &u.meridian, u.capillary_number, &ev);
    let velocity = ev.velocity();
    let disc = problem.discretization();
    // The local part at fixed velocity, then the velocity part through ∂v/∂y.
    let local = if problem.is_fluid() {
        position_differences(&u.meridian, 2 * m + 1, |z| {
            let geometry = Geometry::new(disc, &z.x, &z.r);
            equations(problem, z, &geometry, u.multiplier, &velocity)
        })
    } else {
        // A capsule's equations v + μ n: at fixed v, μ ∂n/∂y (exact; the volume row below).
        let normal = normal_jacobian(disc, &ev.geometry);
        Mat::from_fn(2 * m + 1, 2 * m, |i, k| {
            if i < 2 * m {
                u.multiplier * normal[(i, k)]
            } else {
                0.0
            }
        })
    };
    let mut j = Mat::<f64>::zeros(2 * m + 1, 2 * m + 2);
    for k in 0..2 * m {
        let column: Vec<f64> = (0..2 * m).map(|i| dv[(i, k)]).collect();
        let through_v = equations_velocity_part(problem, &ev.geometry, &column);
        for i in 0..2 * m + 1 {
            j[(i, k)] = local[(i, k)] + through_v[i];
        }
    }
    // The volume row: exact.
    let gradient = disc.volume_gradient(&u.meridian.x, &u.meridian.r);
    let v0 = problem.reference_volume();
    for (k, g) in gradient.iter().enumerate() {
        j[(2 * m, k)] = g / v0;
    }
    multiplier_and_ca_columns(problem, w, dca, &mut j);
    Some(j)
}

/// Jacobian of the steady equations w.r.t. (y, μ, Ω): (2M+1) × (2M+2), from the linearised
/// velocity where the problem has one ([`crate::solve::jacobian`]), by forward differences of
/// the whole residual otherwise. Once `deadline` has passed the remaining columns of the
/// differences are NaN (Newton then stops on the deadline).
pub fn jacobian(
    problem: &Problem,
    w: &[f64],
    res: &[f64],
    dca: &[f64],
    deadline: &Deadline,
) -> Mat<f64> {
    match steady_jacobian(problem, w, dca) {
        Some(j) => j,
        None => difference_jacobian(problem, w, res, dca, deadline),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::shape::Shape;
    use crate::problem::{LawSpec, ProblemSpec};
    use crate::solve::budget::Deadline;
    use crate::solve::equations::residual;

    #[test]
    fn steady_jacobian_matches_the_difference_jacobian() {
        for law in [LawSpec::NeoHookean, LawSpec::Drop] {
            let p = ProblemSpec::new(Shape::unit_sphere(), law, 0.05)
                .with_nodes(32)
                .build()
                .unwrap();
            let shape =
                Shape::isovolumic(crate::geometry::shape::ShapeKind::Spheroid, 1.4).unwrap();
            let (x, r) = shape.node_positions(p.discretization().labels());
            let u = SteadyUnknowns {
                meridian: Meridian::new(x, r),
                multiplier: 0.01,
                capillary_number: 0.05,
            };
            let w = u.to_vector();
            let (res, dca) = residual(&p, &w);
            let a = steady_jacobian(&p, &w, &dca).unwrap();
            let b = difference_jacobian(&p, &w, &res, &dca, &Deadline::none());
            // Forward differences (the truth here: the steady equations' own difference
            // Jacobian) carry a few 1e-6 of the largest entry.
            let scale = (0..b.nrows())
                .flat_map(|i| (0..b.ncols()).map(move |k| (i, k)))
                .fold(0.0f64, |s, (i, k)| s.max(b[(i, k)].abs()));
            for i in 0..a.nrows() {
                for k in 0..a.ncols() {
                    let d = (a[(i, k)] - b[(i, k)]).abs();
                    assert!(
                        d < 1e-5 * scale,
                        "{law:?} ({i}, {k}): {} vs {}",
                        a[(i, k)],
                        b[(i, k)]
                    );
                }
            }
        }
    }
}
