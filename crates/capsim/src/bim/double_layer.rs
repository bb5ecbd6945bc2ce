//! The double layer as a matrix on the nodal velocities, and the boundary velocity at a
//! viscosity ratio λ ≠ 1.
//!
//! For a fore-aft symmetric velocity (u_x of the axial class, u_r of the radial class, like the
//! load), `DL[u](x_i) = (1/8π) PV∫_C Q_αβγ(x_i, y) u_β(y) n_γ(y) dl(y)` is linear in the nodal
//! values: the panel integrator's traversal ([`crate::bim::panel`]) gives every quadrature
//! contribution `w · Q·n` at a sample, and the interpolation from the nodes to that sample is a
//! fixed row of the spectral evaluation matrix. The matrix costs one pass of the kernel, like
//! one single-layer evaluation, plus O(M² · samples) multiply-adds.
//!
//! The boundary velocity at λ (Pozrikidis 1992, §6.2; the project's reference notes §5.2,
//! multiplied by (1 + λ)/2), with the right-hand side the λ = 1 velocity `v∞ + S[q]/Ω`:
//!
//! ```text
//! (1 + λ)/2 · u − (1 − λ) · DL[u] = v∞ + (1/8πΩ) ∫ M·q dl
//! ```
//!
//! For λ → 0 the operator has the eigenvalue λ on the flux mode (left eigenvector the normal,
//! weighted by the surface element: `∫ n·DL[u] dS = ½∫ n·u dS`). Wielandt's deflation replaces
//! `DL[u]` by `DL[u] − ½ n ∫ u·n dS / S` (S the area), which moves that eigenvalue of the
//! operator from λ to (1 + λ)/2 and leaves the others, and every velocity without flux
//! (`∫ u·n dS = 0`, as for any incompressible interior), unchanged (Pozrikidis 1992, §4.6).
//! Fore-aft symmetric fields have no rigid-body modes, so λ ≫ 1 needs no deflation.

use crate::bim::discretization::{Discretization, LoadSymmetry};
use crate::bim::kernels::{Block, Stresslet};
use crate::bim::panel::{visit, AllSamples, SampleSet, Sink};
use crate::bim::tables::InterpolationTables;
use faer::prelude::*;
use faer::Mat;
use rayon::prelude::*;
use std::f64::consts::PI;

/// The sink that accumulates the two rows (α = x, r) of target i.
struct Rows<'a> {
    tables: &'a InterpolationTables,
    s: &'a AllSamples,
    rows: [Vec<f64>; 2],
    arch: pulp::Arch,
}

impl Sink for Rows<'_> {
    fn add(&mut self, set: SampleSet, q: usize, weight: f64, block: &Block) {
        let metric = match set {
            SampleSet::Regular => self.s.regular.metric[q],
            SampleSet::Singular => self.s.singular.metric[q],
            SampleSet::Groups => self.s.groups.metric[q],
        };
        let w = weight * metric;
        self.arch.dispatch(RowUpdate {
            rows: &mut self.rows,
            interpolation: [self.tables.row(set, 0, q), self.tables.row(set, 1, q)],
            block: block.map(|row| row.map(|b| w * b)),
        });
    }
}

/// `rows[α][β-th half] += block[α][β] · interpolation[β]`: the four multiply-adds over the
/// nodes of one contribution, compiled for the CPU's vector width (pulp's dispatch).
struct RowUpdate<'a> {
    rows: &'a mut [Vec<f64>; 2],
    interpolation: [&'a [f64]; 2],
    block: Block,
}

impl pulp::WithSimd for RowUpdate<'_> {
    type Output = ();

    #[inline(always)]
    fn with_simd<S: pulp::Simd>(self, _simd: S) {
        let m = self.interpolation[0].len();
        for (alpha, row) in self.rows.iter_mut().enumerate() {
            for (beta, e) in self.interpolation.iter().enumerate() {
                let c = self.block[alpha][beta];
                for (r, ej) in row[beta * m..(beta + 1) * m].iter_mut().zip(*e) {
                    *r += c * ej;
                }
            }
        }
    }
}

/// The 2M × 2M matrix of `DL[u]` on the nodal velocities `[u_x; u_r]` of the meridian through
/// the nodes (x, r) (see the module docs). Rows in parallel over the targets.
pub fn double_layer_matrix(disc: &Discretization, x: &[f64], r: &[f64]) -> Mat<f64> {
    let m = disc.nodes();
    let zeros = vec![0.0; m];
    let samples = AllSamples::of(disc, [x, r, &zeros, &zeros], LoadSymmetry::ForeAft);
    let tables = disc.interpolation_tables(0);
    let rows: Vec<[Vec<f64>; 2]> = (0..m)
        .into_par_iter()
        .map(|i| {
            let mut sink = Rows {
                tables,
                s: &samples,
                rows: [vec![0.0; 2 * m], vec![0.0; 2 * m]],
                arch: pulp::Arch::new(),
            };
            visit(&Stresslet, disc, &samples, x, r, i, &mut sink);
            sink.rows
        })
        .collect();
    Mat::from_fn(2 * m, 2 * m, |row, col| {
        let (alpha, i) = (row / m, row % m);
        rows[i][alpha][col] / (8.0 * PI)
    })
}

/// The meridian's frame at the nodes that the deflation needs (the geometry layer computes it:
/// `Geometry::frame`).
#[derive(Debug, Clone, Copy)]
pub struct NodalFrame<'a> {
    /// The outward unit normal `(n_x, n_r)` at each node.
    pub normal: &'a [(f64, f64)],
    /// The metric `|x_t|` at each node.
    pub metric: &'a [f64],
}

/// The flux weights `c_j` with `∫ u·n dS = Σ_j c_j · u` over the whole surface (2M values on
/// `[u_x; u_r]`: `4π w_j σ_j |x_t|_j n_j`, w_j the quarter-meridian weights of the radial class)
/// and the area `Σ_j c_j · n_j`.
fn flux_weights(disc: &Discretization, r: &[f64], geometry: NodalFrame) -> (Vec<f64>, f64) {
    let m = disc.nodes();
    let w = disc.radial_class_weights();
    let mut flux = vec![0.0; 2 * m];
    for j in 0..m {
        let c = 4.0 * PI * w[j] * r[j] * geometry.metric[j];
        flux[j] = c * geometry.normal[j].0;
        flux[m + j] = c * geometry.normal[j].1;
    }
    let area = (0..m)
        .map(|j| flux[j] * geometry.normal[j].0 + flux[m + j] * geometry.normal[j].1)
        .sum();
    (flux, area)
}

fn normal_component(geometry: NodalFrame, row: usize) -> f64 {
    let m = geometry.normal.len();
    if row < m {
        geometry.normal[row].0
    } else {
        geometry.normal[row - m].1
    }
}

/// Wielandt's deflation term `½ n ∫ u·n dS / S` at the nodes for the nodal velocity u (see the
/// module docs).
pub fn deflation(disc: &Discretization, r: &[f64], geometry: NodalFrame, u: &[f64]) -> Vec<f64> {
    let (flux, area) = flux_weights(disc, r, geometry);
    let outflow: f64 = flux.iter().zip(u).map(|(c, v)| c * v).sum();
    (0..u.len())
        .map(|row| 0.5 * normal_component(geometry, row) * outflow / area)
        .collect()
}

/// The matrix `A = (1+λ)/2 I − (1−λ)(DL − ½ n ∫·n dS/S)` of the boundary velocity at λ on the
/// meridian through the nodes (x, r) with its geometry (see the module docs), 2M × 2M.
pub fn viscosity_ratio_operator(
    disc: &Discretization,
    x: &[f64],
    r: &[f64],
    geometry: NodalFrame,
    lambda: f64,
) -> Mat<f64> {
    let m = disc.nodes();
    let k = double_layer_matrix(disc, x, r);
    let (flux, area) = flux_weights(disc, r, geometry);
    Mat::from_fn(2 * m, 2 * m, |row, col| {
        let identity = if row == col {
            0.5 * (1.0 + lambda)
        } else {
            0.0
        };
        let deflated = k[(row, col)] - 0.5 * normal_component(geometry, row) * flux[col] / area;
        identity - (1.0 - lambda) * deflated
    })
}

/// The velocities u solving `(1+λ)/2 u − (1−λ)(DL[u] − ½ n ∫u·n dS/S) = b` for each right-hand
/// side b (nodal `[b_x; b_r]`, 2M values) on the meridian through the nodes (x, r) with its
/// geometry (see the module docs), by one LU factorisation.
pub fn viscosity_ratio_solve(
    disc: &Discretization,
    x: &[f64],
    r: &[f64],
    geometry: NodalFrame,
    lambda: f64,
    rhs: &[Vec<f64>],
) -> Vec<Vec<f64>> {
    let m = disc.nodes();
    let a = viscosity_ratio_operator(disc, x, r, geometry, lambda);
    let b = Mat::from_fn(2 * m, rhs.len(), |row, c| rhs[c][row]);
    let u = a.partial_piv_lu().solve(&b);
    (0..rhs.len())
        .map(|c| (0..2 * m).map(|row| u[(row, c)]).collect())
        .collect()
}
