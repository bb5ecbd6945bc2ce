//! A capsule's membrane velocity in a channel at a viscosity ratio λ ≠ 1 (the inner fluid's
//! viscosity λμ).
//!
//! The boundary integral over the membrane gains the double layer of its velocity u
//! (Pozrikidis 1992, §5.3 and §6.2, with the channel's wall as one more boundary): at a node,
//!
//! ```text
//! (1 + λ)/2 · u − (1 − λ) · (DL[u] + C Z u) = u₁,     DL[u](x₀) = (1/8π) PV∫ Q(x₀, y)·u·n dl
//! ```
//!
//! with u₁ the velocity at λ = 1 ([`CapsuleInTube::velocity_at`]), n the membrane's outward
//! normal, and `C Z u` the channel's answer to the double layer: the wall's traction and the
//! inlet pressure that keep the wall at rest against `(1 − λ) DL[u]` seen at the wall nodes
//! (Z, one solve with the wall's factorised matrix), and their velocity at the membrane (C).
//! The inlet pressure gains `(1 − λ) (Z u)_p`.
//!
//! The operator's eigenvalue on the membrane's flux mode is λ (`∫ n·DL[u] dS = ½ ∫ n·u dS`;
//! the channel's answer is a flow regular inside the membrane, without flux through it), on the
//! translation along the axis 1 (`DL[e_x] = −½ e_x` on the membrane, 0 outside it). Wielandt's
//! deflation, as for the free capsule ([`crate::bim::double_layer`]), replaces `DL[u]` by
//! `DL[u] − ½ n ∫ u·n dS / S` and moves the first to (1 + λ)/2: the system stays well
//! conditioned for λ → 0, and for λ → ∞ as long as the translation is its only rigid mode (on
//! the axis it is). The membrane's own part (dense, 2N × 2N) is factorised and preconditions a
//! restarted GMRES solve of the whole (the channel's answer applied as products: one solve with
//! the wall's factors each), to a relative residual of 1e-13.
//!
//! A steady membrane moves rigidly, `u = U e_x`, and then `u₁ = U e_x` too: the steady states
//! do not depend on λ.

use super::capsule::{CapsuleInTube, ChannelRow};
use crate::bim::kernels::Stresslet;
use crate::bim::known::KnownSource;
use crate::geometry::Geometry;
use capsim_core::newton::gmres::gmres;
use capsim_core::quadrature::GaussRule;
use faer::prelude::*;
use faer::Mat;
use rayon::prelude::*;
use std::f64::consts::PI;

/// The double layer's parts at one shape (module docs).
pub struct DoubleLayer {
    /// The membrane's own part `(1 + λ)/2 I − (1 − λ)(DL − deflation)`, factorised: the
    /// preconditioner of the whole.
    own: faer::linalg::solvers::PartialPivLu<f64>,
    /// The wall equations' right side from the double layer, `−DL[u]` at the wall nodes and the
    /// inlet's axial component (2N_w + 1 rows, 2N columns).
    seen: Mat<f64>,
    /// The channel's velocity at the membrane's nodes from a wall solution (2N rows).
    channel: Mat<f64>,
}

/// Targets `(x₀, r₀)` with the break each sits on, if any.
type Targets = [((f64, f64), Option<usize>)];

/// The double layer's rows (two per target, α = x, r) on the nodal velocities.
type RowsAt<'a> = dyn Fn(&Targets) -> Mat<f64> + Sync + 'a;

/// The relative residual of the coupled system's GMRES solve.
const TOLERANCE: f64 = 1e-13;

impl CapsuleInTube {
    /// The double layer's parts at λ for the membrane of `source` through the nodes (x, r)
    /// with its `geometry` and the channel's blocks at its nodes (module docs).
    pub(super) fn double_layer(
        &self,
        source: &KnownSource,
        (x, r): (&[f64], &[f64]),
        (geometry, channel): (&Geometry, &[ChannelRow]),
        lambda: f64,
    ) -> DoubleLayer {
        let n = x.len();
        let scale = 1.0 / (8.0 * PI);
        let basis = |tau: f64, e: &mut [f64]| self.disc.basis(tau, e);
        // Rows on the coefficients, then on the nodal values in one product.
        let rows_at = |targets: &Targets| -> Mat<f64> {
            let rows: Vec<[Vec<f64>; 2]> = targets
                .par_iter()
                .map(|&(t, on)| source.basis_rows(&Stresslet, t, on, n, &basis))
                .collect();
            let coefficients = Mat::from_fn(2 * rows.len(), 2 * n, |row, col| {
                scale * rows[row / 2][row % 2][col]
            });
            self.disc.nodal_rows(&coefficients)
        };
        let targets: Vec<_> = (0..n).map(|i| ((x[i], r[i]), Some(i + 1))).collect();
        let own = rows_at(&targets);
        let (flux, area) = self.flux_weights(x, r, geometry);
        let normal = |row: usize| {
            let (nx, nr) = geometry.normal[row % n];
            if row < n {
                nx
            } else {
                nr
            }
        };
        let own = Mat::from_fn(2 * n, 2 * n, |row, col| {
            let identity = if row == col {
                0.5 * (1.0 + lambda)
            } else {
                0.0
            };
            let deflated =
                own[(2 * (row % n) + row / n, col)] - 0.5 * normal(row) * flux[col] / area;
            identity - (1.0 - lambda) * deflated
        });
        DoubleLayer {
            own: own.partial_piv_lu(),
            seen: self.seen_by_wall(&rows_at),
            channel: channel_matrix(channel, self.outer.wall.nodes().len()),
        }
    }

    /// The wall equations' right side from the double layer's rows (`rows_at`: two rows per
    /// target, α = x, r) seen at the wall nodes and the inlet's centre (its axial component
    /// only), as the wall's own source enters them.
    fn seen_by_wall(&self, rows_at: &RowsAt) -> Mat<f64> {
        let nodes = self.outer.wall.nodes();
        let targets: Vec<_> = nodes
            .iter()
            .map(|p| ((p.x, p.r), None))
            .chain(std::iter::once(((self.outer.inlet[0], 0.0), None)))
            .collect();
        let seen = rows_at(&targets);
        // Rows 0..2N_w are the wall's (x, r) pairs in order; the inlet's axial row is next.
        Mat::from_fn(2 * nodes.len() + 1, seen.ncols(), |row, col| {
            -seen[(row, col)]
        })
    }

    /// The flux weights `c` with `∫ u·n dS = c · [u_x; u_r]` (the series of u integrated with
    /// the membrane's Gauss rule) and the area `c · n` that the deflation divides by.
    fn flux_weights(&self, x: &[f64], r: &[f64], geometry: &Geometry) -> (Vec<f64>, f64) {
        let n = x.len();
        let (a, b) = (self.disc.cos_series(x), self.disc.sin_series(r));
        let rule = GaussRule::shared(4 * n);
        let mut row = vec![0.0; 2 * n];
        let mut e = vec![0.0; 2 * n];
        for (&v, &w) in rule.nodes.iter().zip(&rule.weights) {
            let tau = PI * v;
            let ((_, xt), (rv, rt)) = (
                crate::bim::full_meridian::cos_sum(&a, tau),
                crate::bim::full_meridian::sin_sum(&b, tau),
            );
            self.disc.basis(tau, &mut e);
            let dw = PI * w * 2.0 * PI * rv;
            for k in 0..n {
                row[k] += dw * rt * e[k];
                row[n + k] -= dw * xt * e[n + k];
            }
        }
        let flux = self.disc.nodal_rows(&Mat::from_fn(1, 2 * n, |_, k| row[k]));
        let flux: Vec<f64> = (0..2 * n).map(|k| flux[(0, k)]).collect();
        let area = (0..n)
            .map(|j| flux[j] * geometry.normal[j].0 + flux[n + j] * geometry.normal[j].1)
            .sum();
        (flux, area)
    }

    /// The velocity u at λ from the velocity u₁ at λ = 1 (module docs), and the inlet
    /// pressure's change; `None` when the coupled solve does not reach its tolerance.
    pub(super) fn at_viscosity_ratio(
        &self,
        dl: &DoubleLayer,
        lambda: f64,
        u1: &[[f64; 2]],
    ) -> Option<(Vec<[f64; 2]>, f64)> {
        let n = u1.len();
        let precondition = |v: &[f64]| -> Vec<f64> {
            let b = Mat::from_fn(v.len(), 1, |row, _| v[row]);
            let y = dl.own.solve(&b);
            (0..v.len()).map(|k| y[(k, 0)]).collect()
        };
        let answer = |w: &[f64]| -> Mat<f64> {
            let b = &dl.seen * Mat::from_fn(w.len(), 1, |row, _| w[row]);
            self.wall.solve(&b)
        };
        let b: Vec<f64> = (0..2 * n).map(|row| u1[row % n][row / n]).collect();
        let mut apply = |w: &[f64]| -> Vec<f64> {
            let c = &dl.channel * answer(w);
            let v: Vec<f64> = (0..w.len()).map(|k| c[(k, 0)]).collect();
            let p = precondition(&v);
            w.iter()
                .zip(p)
                .map(|(a, b)| a - (1.0 - lambda) * b)
                .collect()
        };
        let result = gmres(&mut apply, &precondition(&b), TOLERANCE, 30, 60);
        if result.relative_residual > TOLERANCE {
            return None;
        }
        let u = result.solution;
        let z = answer(&u);
        let dp = (1.0 - lambda) * z[(z.nrows() - 1, 0)];
        Some(((0..n).map(|j| [u[j], u[n + j]]).collect(), dp))
    }
}

/// The channel's velocity at the membrane's nodes, from its blocks there, as a matrix on the
/// wall solution `[f_wall; p_in]` (the channel velocity without its known part).
fn channel_matrix(rows: &[ChannelRow], nw: usize) -> Mat<f64> {
    let n = rows.len();
    let scale = 1.0 / (8.0 * PI);
    Mat::from_fn(2 * n, 2 * nw + 1, |row, col| {
        let (i, c) = (row % n, row / n);
        if col == 2 * nw {
            rows[i].terms.per_pressure[c]
        } else {
            -scale * rows[i].wall[col / 2][c][col % 2]
        }
    })
}
