//! A capsule on the axis of a channel (viscosity ratio λ = 1): the velocity of its membrane
//! from its shape.
//!
//! The membrane's load q (the force per area it exerts on the fluids, [`crate::mechanics`],
//! tensions by E_s, lengths by R) drives the flow beside the channel's own:
//!
//! ```text
//! u(x₀) = u_channel(x₀; f_wall, p_in) + (1/(8π Ca)) ∫_membrane M(x₀, y)·q(y) dl(y),
//! Ca = μV/E_s
//! ```
//!
//! (velocities by V, the mean velocity of the reference section). The wall's traction and p_in
//! solve the wall's equations with the membrane's velocity at the wall nodes as a known source:
//! the wall's matrix does not depend on the capsule and is factorised once. The membrane is
//! the whole meridian, front and rear free to differ ([`crate::bim::full_meridian`]); its
//! integral is [`crate::bim::known`]'s. At a viscosity ratio λ ≠ 1 the membrane's double layer
//! joins ([`super::viscosity`]); the steady states do not depend on λ, and their equations take
//! the velocity at λ = 1 ([`CapsuleInTube::velocity_at`]).

use super::outer::{Outer, UNIT_RATE};
use super::system::{matrix, rhs, rows};
use crate::bim::full_meridian::{cos_sum, sin_sum, FullMeridian};
use crate::bim::kernels::Stokeslet;
use crate::bim::known::{KnownCurve, KnownSource};
use crate::geometry::curve::CurvePoint;
use crate::geometry::Geometry;
use crate::mechanics::{MembraneState, ReferenceNodes};
use crate::membrane::MembraneLaw;
use faer::prelude::*;
use faer::Mat;
use rayon::prelude::*;
use std::f64::consts::PI;

/// Gauss points per part of the membrane (the parts run between its nodes).
const MEMBRANE_POINTS: usize = 8;

/// The capsule's problem in a fixed channel.
pub struct CapsuleInTube {
    /// The membrane's discretisation.
    pub disc: FullMeridian,
    /// The reference (rest) configuration at the nodes.
    pub reference: ReferenceNodes,
    law: Box<dyn MembraneLaw>,
    /// The capillary number Ca = μV/E_s.
    pub ca: f64,
    /// The viscosity ratio λ of the inner fluid to the outer (1 unless set).
    lambda: f64,
    /// The channel's boundary.
    pub outer: Outer,
    pub(super) wall: faer::linalg::solvers::PartialPivLu<f64>,
    wall_rows: Vec<super::system::Row>,
    /// The particle-free solution of the unit flow (wall traction, p_in).
    unit: Vec<f64>,
}

/// The membrane's velocity with what produced it.
#[derive(Debug, Clone)]
pub struct MembraneFlow {
    /// The velocity (u_x, u_r) at the nodes, units V.
    pub velocity: Vec<[f64; 2]>,
    /// The geometry at the nodes.
    pub geometry: Geometry,
    /// Stretches, tensions and load at the nodes.
    pub membrane: MembraneState,
    /// The inlet pressure p_in (p_out = 0), units μV/R.
    pub inlet_pressure: f64,
}

/// The membrane as a known curve: the series of its shape and of its load over Ca.
struct Membrane {
    x: Vec<f64>,
    r: Vec<f64>,
    qx: Vec<f64>,
    qr: Vec<f64>,
}

impl KnownCurve for Membrane {
    fn at(&self, tau: f64) -> (CurvePoint, [f64; 2]) {
        let ((x, dx), (r, dr)) = (cos_sum(&self.x, tau), sin_sum(&self.r, tau));
        let point = CurvePoint { x, r, dx, dr };
        (point, [cos_sum(&self.qx, tau).0, sin_sum(&self.qr, tau).0])
    }
}

impl CapsuleInTube {
    /// The capsule of `reference` (rest shape at the nodes of `disc`), `law` and `ca` in the
    /// channel bounded by `outer`.
    pub fn new(
        disc: FullMeridian,
        reference: ReferenceNodes,
        law: Box<dyn MembraneLaw>,
        ca: f64,
        outer: Outer,
    ) -> Self {
        let wall_rows = rows(&outer, None);
        let wall = matrix(&wall_rows, None, false).partial_piv_lu();
        let unit = solve_with(&wall, &rhs(&wall_rows, 1.0, None, outer.inlet[1]));
        CapsuleInTube {
            disc,
            reference,
            law,
            ca,
            lambda: 1.0,
            outer,
            wall,
            wall_rows,
            unit,
        }
    }

    /// The wall's single-layer blocks and the sections' terms at a target off the wall: what
    /// the channel's velocity there is made of, for any wall solution.
    pub(super) fn channel_row(&self, target: (f64, f64)) -> ChannelRow {
        ChannelRow {
            wall: self.outer.wall_row(target, None),
            terms: self.outer.section_terms(target),
        }
    }

    /// The channel's part of the velocity at a target off the wall (all but the membrane's
    /// own integral), for the wall solution z at mean velocity `mean`.
    fn channel_velocity(&self, target: (f64, f64), z: &[f64], mean: f64) -> [f64; 2] {
        channel_velocity_with(&self.channel_row(target), z, mean)
    }

    /// The particle-free unit flow's pressure drop, and its velocity at the nodes (x_j, r_j).
    pub fn particle_free(&self, x: &[f64], r: &[f64]) -> (f64, Vec<[f64; 2]>) {
        let nw = self.outer.wall.nodes().len();
        let u = (0..x.len())
            .into_par_iter()
            .map(|j| self.channel_velocity((x[j], r[j]), &self.unit, 1.0))
            .collect();
        (self.unit[2 * nw], u)
    }

    /// The breaks of the membrane's parts: the poles and the node labels.
    fn breaks(&self) -> Vec<f64> {
        let mut b = vec![0.0];
        b.extend_from_slice(self.disc.labels());
        b.push(PI);
        b
    }

    /// The membrane's velocity at the nodes (x_j, r_j) in the flow of mean velocity `mean`, at
    /// the problem's viscosity ratio.
    pub fn velocity(&self, x: &[f64], r: &[f64], mean: f64) -> MembraneFlow {
        self.evaluate(x, r, mean, self.ca, self.lambda)
    }

    /// The membrane's velocity at λ = 1 and the capillary number `ca` instead of the
    /// problem's: the steady states' equations (a steady membrane moves rigidly, whatever λ).
    pub fn velocity_at(&self, x: &[f64], r: &[f64], mean: f64, ca: f64) -> MembraneFlow {
        self.evaluate(x, r, mean, ca, 1.0)
    }

    fn evaluate(&self, x: &[f64], r: &[f64], mean: f64, ca: f64, lambda: f64) -> MembraneFlow {
        let geometry = Geometry::new(&self.disc, x, r);
        let membrane =
            MembraneState::new(&self.disc, &geometry, &self.reference, self.law.as_ref());
        let over = |q: &[f64]| q.iter().map(|v| v / ca).collect::<Vec<f64>>();
        let curve = Membrane {
            x: self.disc.cos_series(x),
            r: self.disc.sin_series(r),
            qx: self.disc.cos_series(&over(&membrane.load_x)),
            qr: self.disc.sin_series(&over(&membrane.load_r)),
        };
        let source = KnownSource::new(&curve, self.breaks(), MEMBRANE_POINTS);
        let scale = 1.0 / (8.0 * PI);
        let (z, nw) = self.wall_solution(&source, mean);
        let rows: Vec<ChannelRow> = (0..x.len())
            .into_par_iter()
            .map(|i| self.channel_row((x[i], r[i])))
            .collect();
        let mut velocity: Vec<[f64; 2]> = (0..x.len())
            .into_par_iter()
            .map(|i| {
                let own = source.integral(&Stokeslet, (x[i], r[i]), Some(i + 1));
                let channel = channel_velocity_with(&rows[i], &z, mean);
                [channel[0] + scale * own[0], channel[1] + scale * own[1]]
            })
            .collect();
        let mut inlet_pressure = z[2 * nw];
        if lambda != 1.0 {
            let dl = self.double_layer(&source, (x, r), (&geometry, &rows), lambda);
            match self.at_viscosity_ratio(&dl, lambda, &velocity) {
                Some((u, dp)) => {
                    velocity = u;
                    inlet_pressure += dp;
                }
                None => {
                    velocity.iter_mut().for_each(|v| *v = [f64::NAN; 2]);
                    inlet_pressure = f64::NAN;
                }
            }
        }
        MembraneFlow {
            velocity,
            geometry,
            membrane,
            inlet_pressure,
        }
    }

    /// The wall's traction and p_in with the membrane's velocity at the wall nodes and the
    /// inlet's centre as a source.
    fn wall_solution(&self, source: &KnownSource, mean: f64) -> (Vec<f64>, usize) {
        let nw = self.outer.wall.nodes().len();
        let mut b = rhs(&self.wall_rows, mean, None, self.outer.inlet[1]);
        let scale = 1.0 / (8.0 * PI);
        let targets: Vec<(f64, f64)> = self
            .outer
            .wall
            .nodes()
            .iter()
            .map(|n| (n.x, n.r))
            .chain(std::iter::once((self.outer.inlet[0], 0.0)))
            .collect();
        let induced: Vec<[f64; 2]> = targets
            .par_iter()
            .map(|&t| source.integral(&Stokeslet, t, None))
            .collect();
        for (i, u) in induced[..nw].iter().enumerate() {
            b[2 * i] -= scale * u[0];
            b[2 * i + 1] -= scale * u[1];
        }
        // The inlet's centre carries the free term ½: its equation is u_x/2 = V_in there.
        b[2 * nw] -= scale * induced[nw][0];
        (solve_with(&self.wall, &b), nw)
    }

    /// Stretches, tensions and load of the membrane through the nodes (x_j, r_j).
    pub fn membrane_state(&self, x: &[f64], r: &[f64]) -> MembraneState {
        let geometry = Geometry::new(&self.disc, x, r);
        MembraneState::new(&self.disc, &geometry, &self.reference, self.law.as_ref())
    }

    /// The rest radius a, the reference sphere's metric dS/dτ.
    pub fn rest_radius(&self) -> f64 {
        self.reference.metric[0]
    }

    /// The viscosity ratio λ of the motions ([`CapsuleInTube::velocity`]).
    pub fn viscosity_ratio(&self) -> f64 {
        self.lambda
    }

    /// Sets the viscosity ratio λ > 0 of the motions (the caller checks the range).
    pub fn set_viscosity_ratio(&mut self, lambda: f64) {
        self.lambda = lambda;
    }

    /// Replaces the membrane law (a continuation in a law's parameter, e.g. the prestress).
    pub fn set_law(&mut self, law: Box<dyn MembraneLaw>) {
        self.law = law;
    }

    /// The flow rate of the unit flow (V = 1).
    pub fn unit_rate(&self) -> f64 {
        UNIT_RATE
    }
}

/// The channel's blocks at one target ([`CapsuleInTube::channel_row`]).
pub(super) struct ChannelRow {
    /// The wall's single-layer blocks, one per wall node.
    pub(super) wall: Vec<crate::bim::kernels::Block>,
    /// The sections' terms.
    pub(super) terms: super::outer::SectionTerms,
}

/// The channel's velocity from its blocks at a target, for the wall solution z (tractions,
/// then p_in) at mean velocity `mean`.
fn channel_velocity_with(row: &ChannelRow, z: &[f64], mean: f64) -> [f64; 2] {
    let nw = row.wall.len();
    let scale = 1.0 / (8.0 * PI);
    [0, 1].map(|c| {
        let w: f64 = row
            .wall
            .iter()
            .enumerate()
            .map(|(j, b)| b[c][0] * z[2 * j] + b[c][1] * z[2 * j + 1])
            .sum();
        -scale * w + row.terms.per_pressure[c] * z[2 * nw] + mean * row.terms.known[c]
    })
}

/// `z` of `A z = b` from A's LU factors.
fn solve_with(lu: &faer::linalg::solvers::PartialPivLu<f64>, b: &[f64]) -> Vec<f64> {
    let rhs = Mat::<f64>::from_fn(b.len(), 1, |i, _| b[i]);
    let z = lu.solve(&rhs);
    (0..b.len()).map(|k| z[(k, 0)]).collect()
}
