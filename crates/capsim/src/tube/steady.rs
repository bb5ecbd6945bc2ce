//! A capsule's steady motion in a straight tube, in the frame moving with it: the membrane at
//! rest there (its velocity the translation U everywhere), by Newton.
//!
//! Unknowns `w = (x_j, r_j, U, μ)`, equations
//!
//! ```text
//! u(x_j) − U e_x − μ n_j = 0,     V(w) = V₀,     x_c(w) = 0
//! ```
//!
//! (the volume multiplier μ, zero at a true steady state, absorbs the discrete flux's error as
//! in the free capsule's steady equations; the centroid condition fixes the position, which a
//! straight tube leaves free, and makes U its partner). At λ = 1 the steady state does not
//! depend on λ (the membrane at rest in the moving frame: the inner fluid translates rigidly).
//! The Jacobian is by differences, its columns in parallel.

use super::capsule::{CapsuleInTube, MembraneFlow};
use super::outer::Outer;
use super::TubeResolution;
use crate::bim::full_meridian::FullMeridian;
use crate::geometry::channel::{build_wall, Channel, StraightTube, Truncation};
use crate::mechanics::ReferenceNodes;
use crate::membrane::MembraneLaw;
use crate::CapsimError;
use capsim_core::newton::{broyden_newton, Broyden, NewtonOptions};
use faer::Mat;
use rayon::prelude::*;

/// The decrease of the residual a Broyden step must reach to be kept. A fresh Jacobian costs
/// 2N + 2 evaluations, so a step that reduces the residual by 10 % is worth keeping: at the
/// default problem this halves the Jacobians taken along the continuation (six to three) and
/// the evaluations (527 to 364), the converged states the same to the Newton tolerance.
pub const BROYDEN_DECREASE: f64 = 0.9;

/// The elongation L/2a up to which the default truncation keeps
/// [`crate::geometry::channel::END_DISTANCE`] beyond the capsule.
pub const ELONGATION_ROOM: f64 = 2.0;

/// The capsule of rest radius `a` (= a/R, the confinement) on N nodes with `law` at `ca` in a
/// straight tube, with its rest meridian (a sphere centred at x = 0).
pub fn capsule_in_straight_tube(
    confinement: f64,
    law: Box<dyn MembraneLaw>,
    ca: f64,
    nodes: usize,
    resolution: &TubeResolution,
) -> Result<(CapsuleInTube, Vec<f64>, Vec<f64>), CapsimError> {
    capsule_in_channel(
        &StraightTube,
        (confinement, law, ca, nodes),
        (0.0, 0.0),
        resolution,
    )
}

/// The capsule of rest radius `a` (= a/R) on N nodes with `law` at `ca` in `channel`, at rest
/// with its centroid at the start of `path` = (start, end), the centroid's axial positions
/// the run will cover: the wall is cut [`crate::geometry::channel::END_DISTANCE`] beyond the
/// path and the channel's feature (with room for an elongation [`ELONGATION_ROOM`]), its
/// panels the near ones all along the path. With its rest meridian.
pub fn capsule_in_channel(
    channel: &dyn Channel,
    (confinement, law, ca, nodes): (f64, Box<dyn MembraneLaw>, f64, usize),
    (start, end): (f64, f64),
    resolution: &TubeResolution,
) -> Result<(CapsuleInTube, Vec<f64>, Vec<f64>), CapsimError> {
    if !(confinement > 0.0 && confinement < channel.end_radii().0) {
        return Err(CapsimError::invalid(
            "confinement",
            confinement,
            "a/R in (0, 1) for a capsule starting from rest (larger needs prestress or continuation in a/R)",
        ));
    }
    if !(ca > 0.0 && ca.is_finite()) {
        return Err(CapsimError::invalid(
            "ca",
            ca,
            "a capillary number μV/E_s > 0",
        ));
    }
    resolution.validate()?;
    let a = confinement;
    let extent = (start - ELONGATION_ROOM * a, end + ELONGATION_ROOM * a);
    let wall = build_wall(channel, Truncation::around(extent, channel))?;
    let feature = channel.feature();
    let outer = Outer::new(&wall, resolution.order, |x, _| {
        resolution.panel_size(x, extent, feature)
    });
    let disc = FullMeridian::new(nodes);
    let (mut x, r, reference) = rest_sphere(&disc, a);
    x.iter_mut().for_each(|v| *v += start);
    Ok((CapsuleInTube::new(disc, reference, law, ca, outer), x, r))
}

/// The rest sphere of radius `a` at the labels τ of `disc`: the nodes' positions
/// `(a cos τ, a sin τ)` and the reference (radius and metric dS/dτ = a).
pub fn rest_sphere(disc: &FullMeridian, a: f64) -> (Vec<f64>, Vec<f64>, ReferenceNodes) {
    let x = disc.labels().iter().map(|t| a * t.cos()).collect();
    let r: Vec<f64> = disc.labels().iter().map(|t| a * t.sin()).collect();
    let metric = vec![a; disc.nodes()];
    (x, r.clone(), ReferenceNodes { r, metric })
}

/// A steady state in the moving frame.
#[derive(Debug, Clone)]
pub struct TubeSteady {
    /// Axial positions of the nodes (centroid at 0).
    pub x: Vec<f64>,
    /// Radial positions.
    pub r: Vec<f64>,
    /// The capsule's velocity U (units V).
    pub velocity: f64,
    /// The volume multiplier μ (zero at a true steady state, to the discretisation's error).
    pub multiplier: f64,
    /// The flow at the steady state.
    pub flow: MembraneFlow,
    /// Newton's iterations.
    pub iterations: usize,
    /// Newton's work (residuals, Jacobians by differences).
    pub statistics: capsim_core::newton::NewtonStatistics,
    /// The Jacobian of the steady equations near the solution (Broyden-updated), to start the
    /// next point of a branch.
    pub jacobian: Option<Mat<f64>>,
}

impl CapsuleInTube {
    /// The steady equations' residual at w (module docs), in the unit flow at `ca`.
    pub fn steady_residual(&self, w: &[f64], volume: f64, ca: f64) -> Vec<f64> {
        let n = self.disc.nodes();
        let (x, r) = (&w[..n], &w[n..2 * n]);
        let (u, mu) = (w[2 * n], w[2 * n + 1]);
        let flow = self.velocity_at(x, r, 1.0, ca);
        let m = self.measures(x, r);
        let mut f = vec![0.0; 2 * n + 2];
        for j in 0..n {
            let (nx, nr) = flow.geometry.normal[j];
            f[j] = flow.velocity[j][0] - u - mu * nx;
            f[n + j] = flow.velocity[j][1] - mu * nr;
        }
        f[2 * n] = m.volume - volume;
        f[2 * n + 1] = m.centroid;
        f
    }

    /// The steady state from the nodes (x, r) and the velocity guess `u0`, for the volume of the
    /// rest shape (the reference's); `jacobian`, when given, starts Broyden's updates (a
    /// neighbouring point's), else Newton differences its own.
    pub fn steady(
        &self,
        (x, r): (&[f64], &[f64]),
        u0: f64,
        jacobian: Option<Mat<f64>>,
        options: &NewtonOptions,
    ) -> Result<TubeSteady, CapsimError> {
        let n = self.disc.nodes();
        let volume = self.reference_volume();
        let residual = |w: &[f64]| self.steady_residual(w, volume, self.ca);
        let differences = |w: &[f64], f: &[f64]| difference_jacobian(&residual, w, f);
        let admissible = |w: &[f64]| w[n..2 * n].iter().all(|&v| v > 0.0);
        let mut w0: Vec<f64> = x.iter().chain(r).copied().collect();
        w0.extend([u0, 0.0]);
        let first = jacobian.unwrap_or_else(|| differences(&w0, &residual(&w0)));
        let first = Broyden {
            jacobian: first,
            decrease: BROYDEN_DECREASE,
        };
        let report = broyden_newton(&residual, &differences, &admissible, &w0, first, options)?;
        let w = report.solution;
        // The free capsule's rule: a root whose volume multiplier is not small is spurious.
        if w[2 * n + 1].abs() > crate::solve::steady::MAX_MULTIPLIER {
            return Err(CapsimError::SpuriousRoot {
                multiplier: w[2 * n + 1],
            });
        }
        let flow = self.velocity_at(&w[..n], &w[n..2 * n], 1.0, self.ca);
        Ok(TubeSteady {
            x: w[..n].to_vec(),
            r: w[n..2 * n].to_vec(),
            velocity: w[2 * n],
            multiplier: w[2 * n + 1],
            flow,
            iterations: report.residuals.len().saturating_sub(1),
            statistics: report.statistics,
            jacobian: report.updated_jacobian,
        })
    }

    /// The volume of the reference shape (the rest sphere at its radius).
    pub fn reference_volume(&self) -> f64 {
        let (x, r, _) = rest_sphere(&self.disc, self.rest_radius());
        self.measures(&x, &r).volume
    }
}

/// The Jacobian of `residual` at w (with F(w) = f) by forward differences, columns in
/// parallel.
pub fn difference_jacobian(
    residual: &(dyn Fn(&[f64]) -> Vec<f64> + Sync),
    w: &[f64],
    f: &[f64],
) -> Mat<f64> {
    let columns: Vec<Vec<f64>> = (0..w.len())
        .into_par_iter()
        .map(|k| {
            let h = 1e-7 * w[k].abs().max(1.0);
            let mut shifted = w.to_vec();
            shifted[k] += h;
            let g = residual(&shifted);
            g.iter().zip(f).map(|(a, b)| (a - b) / h).collect()
        })
        .collect();
    Mat::from_fn(f.len(), w.len(), |i, k| columns[k][i])
}
