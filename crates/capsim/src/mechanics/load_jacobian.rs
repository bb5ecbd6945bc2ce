//! The exact linearisation of the membrane load (3.10)–(3.11) in the node positions: the
//! 2M × 2M matrix ∂(q_x, q_r)/∂(x, r) at the nodes, for Newton's Jacobian.
//!
//! Every quantity of [`crate::mechanics::MembraneState::new`] is a local function of the
//! nodal positions and their label derivatives, except dσ_ss/dt, a spectral derivative of the
//! tensions. The label derivatives are linear in the positions (the differentiation matrices
//! D¹, D² of the axial and radial classes), so a perturbation of node k changes x_t at node j
//! by D¹[j, k]; the chain rule through the local formulas (below) is exact, and the one
//! non-local step is the product of the even-class derivative matrix with the perturbations of
//! σ_ss, one matrix product for all 2M columns. The law enters by its partial derivatives
//! ∂σ/∂λ at each node, by fourth-order central differences in the stretches (scalar, local:
//! 1e-12 relative).
//!
//! ```text
//! h = |(x_t, r_t)|,  δh = (x_t δx_t + r_t δr_t)/h
//! t = −(x_t, r_t)/h,  n = (r_t, −x_t)/h,  K_s = (x_t r_tt − r_t x_tt)/h³,  K_φ = n_r/r
//! λ_s = h/H,  λ_φ = r/R,  δσ = (∂σ/∂λ_s) δλ_s + (∂σ/∂λ_φ) δλ_φ
//! q_s = −(dσ_ss/dt)/h + (t_r/r)(σ_ss − σ_φφ),  q_n = −(K_s σ_ss + K_φ σ_φφ)
//! q_x = q_s t_x + q_n n_x,  q_r = q_s t_r + q_n n_r
//! ```

use crate::bim::discretization::Discretization;
use crate::geometry::Geometry;
use crate::mechanics::{MembraneState, ReferenceNodes};
use crate::membrane::MembraneLaw;
use faer::linalg::matmul::matmul;
use faer::{Accum, Mat, Par};

/// The relative step of the law's partial derivatives in the stretches.
const STRETCH_STEP: f64 = 1e-3;

/// The label derivatives of the positions at the nodes and the differentiation matrices: the
/// first-order change of the local geometry when one node moves.
struct GeometryVariation<'a> {
    geom: &'a Geometry,
    matrices: [&'a crate::bim::spectral::Matrix; 5],
    xt: Vec<f64>,
    xtt: Vec<f64>,
    rt: Vec<f64>,
    rtt: Vec<f64>,
}

/// The change of the geometry at node j per unit displacement of coordinate k (x_k for k < M,
/// r_{k−M} otherwise).
struct Variation {
    /// δr_j (1 when k is node j's radius).
    radius: f64,
    /// δh, δt, δn, δK_s, δK_φ.
    metric: f64,
    tangent: (f64, f64),
    normal: (f64, f64),
    curvature_s: f64,
    curvature_phi: f64,
}

impl<'a> GeometryVariation<'a> {
    fn new(disc: &'a Discretization, geom: &'a Geometry) -> Self {
        let (xt, xtt) = disc.axial_derivatives(&geom.x);
        let (rt, rtt) = disc.radial_derivatives(&geom.r);
        GeometryVariation {
            geom,
            matrices: disc.differentiation_matrices(),
            xt,
            xtt,
            rt,
            rtt,
        }
    }

    fn nodes(&self) -> usize {
        self.geom.x.len()
    }

    /// δx_t, δr_t only (the metric's change).
    fn rates(&self, j: usize, k: usize) -> (f64, f64) {
        let m = self.nodes();
        let [d1x, _, d1r, _, _] = self.matrices;
        if k < m {
            (d1x.get(j, k), 0.0)
        } else {
            (0.0, d1r.get(j, k - m))
        }
    }

    fn metric(&self, j: usize, k: usize) -> f64 {
        let (dxt, drt) = self.rates(j, k);
        (self.xt[j] * dxt + self.rt[j] * drt) / self.geom.metric[j]
    }

    fn at(&self, j: usize, k: usize) -> Variation {
        let m = self.nodes();
        let [_, d2x, _, d2r, _] = self.matrices;
        let (dxt, drt) = self.rates(j, k);
        let (dxtt, drtt) = if k < m {
            (d2x.get(j, k), 0.0)
        } else {
            (0.0, d2r.get(j, k - m))
        };
        let (xt, rt, xtt, rtt) = (self.xt[j], self.rt[j], self.xtt[j], self.rtt[j]);
        let g = self.geom;
        let (h, r) = (g.metric[j], g.r[j]);
        let dh = (xt * dxt + rt * drt) / h;
        let dr = if k == m + j { 1.0 } else { 0.0 };
        let normal = (drt / h - rt * dh / (h * h), -dxt / h + xt * dh / (h * h));
        let ks = g.curvature_s[j];
        Variation {
            radius: dr,
            metric: dh,
            tangent: (-dxt / h + xt * dh / (h * h), -drt / h + rt * dh / (h * h)),
            normal,
            curvature_s: (dxt * rtt + xt * drtt - drt * xtt - rt * dxtt) / (h * h * h)
                - 3.0 * ks * dh / h,
            curvature_phi: normal.1 / r - g.normal[j].1 * dr / (r * r),
        }
    }
}

/// ∂(n_x, n_r)/∂(x, r) of the outward unit normal at the nodes (3.6): rows n_x (0..M) then
/// n_r, columns x then r.
pub fn normal_jacobian(disc: &Discretization, geom: &Geometry) -> Mat<f64> {
    let variation = GeometryVariation::new(disc, geom);
    let m = geom.x.len();
    let mut jacobian = Mat::<f64>::zeros(2 * m, 2 * m);
    for k in 0..2 * m {
        for j in 0..m {
            let (nx, nr) = variation.at(j, k).normal;
            jacobian[(j, k)] = nx;
            jacobian[(m + j, k)] = nr;
        }
    }
    jacobian
}

/// ∂(q_x, q_r)/∂(x, r) at the nodes: rows q_x (0..M) then q_r, columns x (0..M) then r, for
/// the geometry `geom` and the membrane state `membrane` computed from it (the paper's
/// tangential load, without the misprinted 1/λ_s² factor).
pub fn load_jacobian(
    disc: &Discretization,
    geom: &Geometry,
    membrane: &MembraneState,
    reference: &ReferenceNodes,
    law: &dyn MembraneLaw,
) -> Mat<f64> {
    let m = geom.x.len();
    let variation = GeometryVariation::new(disc, geom);
    let dts = disc.scalar_derivative(&membrane.tension_s);
    let partials: Vec<[f64; 4]> = (0..m)
        .map(|j| tension_partials(law, membrane.stretch_s[j], membrane.stretch_phi[j]))
        .collect();
    // δσ_ss and δσ_φφ at every node for every column, then δ(dσ_ss/dt) = D · δσ_ss.
    let mut delta_s = Mat::<f64>::zeros(m, 2 * m);
    let mut delta_phi = Mat::<f64>::zeros(m, 2 * m);
    for k in 0..2 * m {
        for j in 0..m {
            let dl_s = variation.metric(j, k) / reference.metric[j];
            let dl_phi = if k == m + j {
                1.0 / reference.r[j]
            } else {
                0.0
            };
            let [ss, sp, ps, pp] = partials[j];
            delta_s[(j, k)] = ss * dl_s + sp * dl_phi;
            delta_phi[(j, k)] = ps * dl_s + pp * dl_phi;
        }
    }
    let d1s = variation.matrices[4];
    let derivative = Mat::from_fn(m, m, |i, j| d1s.get(i, j));
    let mut delta_dts = Mat::<f64>::zeros(m, 2 * m);
    matmul(
        delta_dts.as_mut(),
        Accum::Replace,
        &derivative,
        &delta_s,
        1.0,
        Par::Seq,
    );
    let mut jacobian = Mat::<f64>::zeros(2 * m, 2 * m);
    for k in 0..2 * m {
        for j in 0..m {
            let v = variation.at(j, k);
            let (h, r) = (geom.metric[j], geom.r[j]);
            let (tx, tr) = geom.tangent[j];
            let (nx, nr) = geom.normal[j];
            let (ks, kp) = (geom.curvature_s[j], geom.curvature_phi[j]);
            let (s, p) = (membrane.tension_s[j], membrane.tension_phi[j]);
            let (ds, dp) = (delta_s[(j, k)], delta_phi[(j, k)]);
            let (qs, qn) = (membrane.load_s[j], membrane.load_n[j]);
            let dqs = -delta_dts[(j, k)] / h
                + dts[j] * v.metric / (h * h)
                + (v.tangent.1 / r - tr * v.radius / (r * r)) * (s - p)
                + tr / r * (ds - dp);
            let dqn = -(v.curvature_s * s + ks * ds + v.curvature_phi * p + kp * dp);
            jacobian[(j, k)] = dqs * tx + qs * v.tangent.0 + dqn * nx + qn * v.normal.0;
            jacobian[(m + j, k)] = dqs * tr + qs * v.tangent.1 + dqn * nr + qn * v.normal.1;
        }
    }
    jacobian
}

/// The law's partial derivatives at (λ_s, λ_φ): [∂σ_ss/∂λ_s, ∂σ_ss/∂λ_φ, ∂σ_φφ/∂λ_s,
/// ∂σ_φφ/∂λ_φ], by fourth-order central differences.
fn tension_partials(law: &dyn MembraneLaw, stretch_s: f64, stretch_phi: f64) -> [f64; 4] {
    let along = |ds: f64, dp: f64| {
        let h_s = STRETCH_STEP * stretch_s;
        let h_p = STRETCH_STEP * stretch_phi;
        let at = |c: f64| law.tensions(stretch_s + c * ds * h_s, stretch_phi + c * dp * h_p);
        let ((a1, b1), (a2, b2)) = (at(1.0), at(2.0));
        let ((c1, d1), (c2, d2)) = (at(-1.0), at(-2.0));
        let h = if ds != 0.0 { h_s } else { h_p };
        (
            (8.0 * (a1 - c1) - (a2 - c2)) / (12.0 * h),
            (8.0 * (b1 - d1) - (b2 - d2)) / (12.0 * h),
        )
    };
    let (ss, ps) = along(1.0, 0.0);
    let (sp, pp) = along(0.0, 1.0);
    [ss, sp, ps, pp]
}
