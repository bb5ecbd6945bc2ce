//! A capsule (or drop) problem: reference shape, membrane law, imposed flow and capillary
//! number on a discretisation; evaluation of the boundary velocity (λ = 1, eq. 3.2):
//!
//! ```text
//! v(x) = v∞(x) + (1/(8πΩ)) ∫ M(x, y)·q(y) dl(y)
//! ```
//! (the paper's kernel J = −M; the sign is fixed by physics: a tensed membrane pulls the fluid
//! inwards, and a drop in extension stretches along x).

use crate::discretization::{Discretization, LoadSymmetry, DEFAULT_GAUSS_POINTS};
use crate::error::CapsimError;
use crate::flow::{Elongational, ImposedFlow};
use crate::geometry::Geometry;
use crate::load::{MembraneState, ReferenceNodes};
use crate::membrane::MembraneLaw;
use crate::shape::Shape;
use crate::single_layer::single_layer_velocity;
use std::f64::consts::PI;

/// Fewest material points accepted on the quarter meridian.
pub const MIN_NODES: usize = 4;
/// Most material points accepted on the quarter meridian.
pub const MAX_NODES: usize = 1024;

/// Everything that defines a run except the numerics of time stepping.
#[derive(Debug)]
pub struct Problem {
    /// Spectral and quadrature operators.
    pub disc: Discretization,
    /// Reference shape.
    pub shape: Shape,
    /// Reference radius and metric at the nodes.
    pub reference: ReferenceNodes,
    /// Reference arclength S at the nodes, from the equator (S = 0) to the pole.
    pub reference_arclength: Vec<f64>,
    /// Membrane law.
    pub law: Box<dyn MembraneLaw>,
    /// Imposed flow.
    pub flow: Box<dyn ImposedFlow>,
    /// Capillary number Ω = μGd/E_s (for a drop μGd/γ).
    pub capillary_number: f64,
    /// Use the paper's misprinted tangential load q_s/λ_s² (3.10a) instead of q_s (default
    /// false; see [`crate::load`]).
    pub paper_qs_factor: bool,
}

/// Boundary state evaluated at the nodes.
#[derive(Debug, Clone)]
pub struct Evaluation {
    /// Geometry.
    pub geometry: Geometry,
    /// Stretches, tensions and load.
    pub membrane: MembraneState,
    /// Surface velocity (v_x, v_r).
    pub velocity: (Vec<f64>, Vec<f64>),
}

impl Problem {
    /// A problem in the elongational flow (3.1).
    pub fn new(
        shape: Shape,
        law: Box<dyn MembraneLaw>,
        capillary_number: f64,
        nodes: usize,
    ) -> Result<Self, CapsimError> {
        Self::with_flow(shape, law, Box::new(Elongational), capillary_number, nodes)
    }

    /// A problem in any imposed flow.
    pub fn with_flow(
        shape: Shape,
        law: Box<dyn MembraneLaw>,
        flow: Box<dyn ImposedFlow>,
        capillary_number: f64,
        nodes: usize,
    ) -> Result<Self, CapsimError> {
        if !(capillary_number.is_finite() && capillary_number > 0.0) {
            return Err(CapsimError::invalid(
                "ca",
                capillary_number,
                "a finite number > 0",
            ));
        }
        if !(MIN_NODES..=MAX_NODES).contains(&nodes) {
            return Err(CapsimError::invalid(
                "nodes",
                nodes,
                &format!("an integer in [{MIN_NODES}, {MAX_NODES}]"),
            ));
        }
        let disc = Discretization::new(nodes, DEFAULT_GAUSS_POINTS);
        // The reference metric comes from the same spectral derivative as the deformed one, so
        // the discrete reference state is exactly stress-free.
        let (x0, r0) = shape.node_positions(&disc.labels);
        let reference_geometry = Geometry::new(&disc, &x0, &r0);
        let reference = ReferenceNodes {
            r: r0,
            metric: reference_geometry.metric,
        };
        let reference_arclength = disc
            .labels
            .iter()
            .map(|&t| arclength_to_equator(&shape, t))
            .collect();
        Ok(Problem {
            disc,
            shape,
            reference,
            reference_arclength,
            law,
            flow,
            capillary_number,
            paper_qs_factor: false,
        })
    }

    /// The same problem with the paper's printed (3.10a), `q_s/λ_s²`.
    pub fn with_paper_qs_factor(mut self, on: bool) -> Self {
        self.paper_qs_factor = on;
        self
    }

    /// The same problem at another capillary number.
    pub fn at_ca(&self, capillary_number: f64) -> Problem {
        Problem {
            disc: self.disc.clone(),
            shape: self.shape,
            reference: self.reference.clone(),
            reference_arclength: self.reference_arclength.clone(),
            law: self.law.clone_box(),
            flow: self.flow.clone_box(),
            capillary_number,
            paper_qs_factor: self.paper_qs_factor,
        }
    }

    /// Volume enclosed by the discrete reference meridian (equal to the exact shape volume to
    /// spectral accuracy for smooth shapes; to algebraic accuracy for the C¹ slug and disk).
    /// The transient conserves it, and the Newton solver imposes it.
    pub fn reference_volume(&self) -> f64 {
        let (x0, r0) = self.reference_positions();
        self.volume(&x0, &r0)
    }

    /// Number of material points on the quarter meridian.
    pub fn nodes(&self) -> usize {
        self.disc.nodes
    }

    /// Reference node positions (X_j, R_j).
    pub fn reference_positions(&self) -> (Vec<f64>, Vec<f64>) {
        self.shape.node_positions(&self.disc.labels)
    }

    /// Geometry and membrane mechanics of the meridian through (x, r).
    pub fn mechanics(&self, x: &[f64], r: &[f64]) -> (Geometry, MembraneState) {
        let geometry = Geometry::new(&self.disc, x, r);
        let mut membrane = MembraneState::new(&self.disc, &geometry, &self.reference, &*self.law);
        if self.paper_qs_factor {
            membrane.apply_paper_qs_factor(&geometry);
        }
        (geometry, membrane)
    }

    /// Full evaluation: mechanics and surface velocity.
    pub fn evaluate(&self, x: &[f64], r: &[f64]) -> Evaluation {
        let (geometry, membrane) = self.mechanics(x, r);
        let inv = 1.0 / self.capillary_number;
        let gx: Vec<f64> = membrane.load_x.iter().map(|q| q * inv).collect();
        let gr: Vec<f64> = membrane.load_r.iter().map(|q| q * inv).collect();
        let (mut vx, mut vr) = single_layer_velocity(&self.disc, x, r, &gx, &gr);
        for j in 0..x.len() {
            let (ux, ur) = self.flow.velocity(x[j], r[j]);
            vx[j] += ux;
            vr[j] += ur;
        }
        Evaluation {
            geometry,
            membrane,
            velocity: (vx, vr),
        }
    }

    /// Surface velocity at capillary number `ca` (instead of the problem's own) together with
    /// the mechanics: `v = v∞ + S[q]/Ω`; also returns the membrane part `S[q]` at Ω = 1, which
    /// gives `∂v/∂Ω = −S[q]/Ω²` for continuation in Ω.
    pub fn velocity_at_ca(
        &self,
        x: &[f64],
        r: &[f64],
        ca: f64,
    ) -> (Evaluation, (Vec<f64>, Vec<f64>)) {
        let (geometry, membrane) = self.mechanics(x, r);
        let (sx, sr) = single_layer_velocity(&self.disc, x, r, &membrane.load_x, &membrane.load_r);
        let mut vx = vec![0.0; x.len()];
        let mut vr = vec![0.0; x.len()];
        for j in 0..x.len() {
            let (ux, ur) = self.flow.velocity(x[j], r[j]);
            vx[j] = ux + sx[j] / ca;
            vr[j] = ur + sr[j] / ca;
        }
        let ev = Evaluation {
            geometry,
            membrane,
            velocity: (vx, vr),
        };
        (ev, (sx, sr))
    }

    /// Enclosed volume `π ∫₀^π r² (−x_t) dt` and surface area
    /// `2π ∫₀^π r |x_t| dt`, of the meridian through the nodes, by the panel quadrature.
    pub fn volume_and_area(&self, x: &[f64], r: &[f64]) -> (f64, f64) {
        let zeros = vec![0.0; x.len()];
        let s = self
            .disc
            .regular_samples([x, r, &zeros, &zeros], LoadSymmetry::ForeAft);
        let w = &self.disc.quad_weights;
        let (mut v, mut a) = (0.0, 0.0);
        for q in 0..s.x.len() {
            a += w[q] * s.r[q] * s.metric[q];
            v += w[q] * s.r[q] * s.r[q] * s.axial_rate[q];
        }
        (-PI * v, 2.0 * PI * a)
    }

    /// Enclosed volume.
    pub fn volume(&self, x: &[f64], r: &[f64]) -> f64 {
        self.volume_and_area(x, r).0
    }

    /// The meridian through the nodes sampled at `n + 1` labels evenly spaced on [0, π] (pole to
    /// pole, r ≥ 0), by the spectral interpolant; for plots.
    pub fn meridian_curve(&self, x: &[f64], r: &[f64], n: usize) -> Vec<(f64, f64)> {
        use crate::spectral::Parity;
        let a = self.disc.coefficients(Parity::CosOdd, x);
        let b = self.disc.coefficients(Parity::SinOdd, r);
        (0..=n)
            .map(|i| {
                let t = PI * i as f64 / n as f64;
                let xv = (0..a.len())
                    .map(|k| a[k] * Parity::CosOdd.basis(k, t, 0))
                    .sum();
                let rv = (0..b.len())
                    .map(|k| b[k] * Parity::SinOdd.basis(k, t, 0))
                    .sum();
                (xv, rv)
            })
            .collect()
    }

    /// Deformed semi-axes (a, b): pole half-length and equatorial radius.
    pub fn semi_axes(&self, x: &[f64], r: &[f64]) -> (f64, f64) {
        self.disc.semi_axes(x, r)
    }

    /// Deformation `D = (a/A − b/B)/(a/A + b/B)`, §5.1.
    pub fn deformation(&self, x: &[f64], r: &[f64]) -> f64 {
        let (a, b) = self.semi_axes(x, r);
        let (p, q) = (a / self.shape.a, b / self.shape.b);
        (p - q) / (p + q)
    }

    /// Largest meridional stretch λ_s, including the pole and the equator.
    pub fn max_stretch(&self, m: &MembraneState) -> f64 {
        let (pole, eq) = self.disc.scalar_at_ends(&m.stretch_s);
        m.stretch_s.iter().copied().fold(pole.max(eq), f64::max)
    }

    /// Meridional tension σ_ss at the equator (x = 0), interpolated.
    pub fn equator_tension(&self, m: &MembraneState) -> f64 {
        self.disc.scalar_at_ends(&m.tension_s).1
    }
}

/// Reference arclength from the equator to the point of label t (quarter meridian).
fn arclength_to_equator(shape: &Shape, t: f64) -> f64 {
    let rule = crate::quadrature::GaussRule::new(24);
    let panels = 16;
    let h = (PI / 2.0 - t) / panels as f64;
    (0..panels)
        .flat_map(|p| (0..rule.len()).map(move |j| (p, j)))
        .map(|(p, j)| {
            let s = t + (p as f64 + rule.nodes[j]) * h;
            h * rule.weights[j] * shape.point(s).metric()
        })
        .sum()
}
