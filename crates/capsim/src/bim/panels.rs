//! Gauss–Legendre panels on a piecewise-smooth meridian curve (a tube's wall, a rigid
//! particle): the Nyström discretisation of a density given at the panels' Gauss points, and
//! the quadrature of a ring kernel against it at any target.
//!
//! Each panel carries an n-point Gauss rule in its piece's parameter u; a density is known at
//! the nodes and interpolated on the panel by its Lagrange polynomial (exact for degree < n).
//! Seen from a target, a panel is integrated
//! - by its own nodes when it is far: the distance from the target, and from its image
//!   (x₀, −σ₀) through the axis where the ring kernel's continuation is singular, is at least
//!   [`SEPARATION`] panel lengths (Gauss converges like ρ^{−2n} with ρ ≥ 3.7 there);
//! - by recursive bisection otherwise, each part accepted once it is [`SEPARATION`] of its own
//!   lengths away and integrated with the [`NEAR_POINTS`]-point rule on the interpolated
//!   density: nearly singular targets (a thin gap between a capsule and the wall, a node next
//!   to a panel's end) cost a few levels of bisection, not accuracy;
//! - split at the target when the target is one of its nodes: each side by the product rule
//!   with the logarithmic correction of the kernel's `L ln|u − u₀|` part (the rule of
//!   [`capsim_core::quadrature`], [`SINGULAR_POINTS`] points).
//!
//! Rows are in the convention of the single layer: `u(x₀) = (1/8π) Σ_j B_j g_j` with `B_j` the
//! 2×2 block of node j and g the density (per unit length of the meridian, as the ring kernel
//! holds the ring's circumference).

use crate::bim::kernels::{Block, RingKernel};
use crate::geometry::curve::{CurvePiece, CurvePoint};
use capsim_core::quadrature::GaussRule;

/// A part is integrated by Gauss when the target is at least this many of its lengths away.
pub const SEPARATION: f64 = 1.0;
/// Points of the rule on the parts of a bisected panel.
pub const NEAR_POINTS: usize = 16;
/// Points of the product rule on each side of a target on its own panel.
pub const SINGULAR_POINTS: usize = 24;
/// Deepest bisection of a panel (a part 2⁻⁴⁰ of the panel: the target is on the curve).
const MAX_DEPTH: usize = 40;

/// One panel: the interval `[u0, u1]` of a piece.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Panel {
    /// Index of the piece.
    pub piece: usize,
    /// Start parameter.
    pub u0: f64,
    /// End parameter.
    pub u1: f64,
}

/// A node of a panel curve: a Gauss point with its geometry and quadrature weight.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PanelNode {
    /// Axial position.
    pub x: f64,
    /// Distance from the axis.
    pub r: f64,
    /// Unit normal into the fluid.
    pub normal: (f64, f64),
    /// Arclength weight dl (Gauss weight × panel length in u × metric).
    pub weight: f64,
}

/// Gauss–Legendre panels on a curve of pieces (see the module docs).
#[derive(Debug, Clone)]
pub struct PanelCurve {
    pieces: Vec<CurvePiece>,
    panels: Vec<Panel>,
    rule: GaussRule,
    barycentric: Vec<f64>,
    nodes: Vec<PanelNode>,
}

impl PanelCurve {
    /// Panels of `order` points on `pieces`: each piece bisected in u until every panel's
    /// arclength is at most `size(x, r)` at its midpoint (and at least one panel per piece).
    pub fn new(pieces: Vec<CurvePiece>, order: usize, size: impl Fn(f64, f64) -> f64) -> Self {
        let mut panels = Vec::new();
        for (i, piece) in pieces.iter().enumerate() {
            split(piece, i, 0.0, 1.0, &size, &mut panels, 0);
        }
        Self::from_panels(pieces, panels, order)
    }

    /// The curve with the given panels.
    pub fn from_panels(pieces: Vec<CurvePiece>, panels: Vec<Panel>, order: usize) -> Self {
        let rule = GaussRule::new(order);
        let barycentric = barycentric_weights(&rule.nodes);
        let nodes = panels
            .iter()
            .flat_map(|p| {
                let piece = &pieces[p.piece];
                let h = p.u1 - p.u0;
                rule.nodes.iter().zip(&rule.weights).map(move |(&v, &w)| {
                    let c = piece.at(p.u0 + h * v);
                    PanelNode {
                        x: c.x,
                        r: c.r,
                        normal: c.normal(),
                        weight: w * h * c.speed(),
                    }
                })
            })
            .collect();
        PanelCurve {
            pieces,
            panels,
            rule,
            barycentric,
            nodes,
        }
    }

    /// The nodes, panel by panel.
    pub fn nodes(&self) -> &[PanelNode] {
        &self.nodes
    }

    /// The panels.
    pub fn panels(&self) -> &[Panel] {
        &self.panels
    }

    /// Points per panel.
    pub fn order(&self) -> usize {
        self.rule.len()
    }

    /// The pieces.
    pub fn pieces(&self) -> &[CurvePiece] {
        &self.pieces
    }

    /// `∫ φ 2πr dl` of a nodal field φ (the surface integral over the revolved curve).
    pub fn surface_integral(&self, values: &[f64]) -> f64 {
        let two_pi = 2.0 * std::f64::consts::PI;
        self.nodes
            .iter()
            .zip(values)
            .map(|(n, v)| two_pi * n.r * n.weight * v)
            .sum()
    }

    /// Adds to `out[j]` (one block per node) the quadrature blocks of `kernel` at the target
    /// `(x0, s0)`; `on` is the index of the node that is the target, when it is on this curve.
    pub fn add_row<K: RingKernel>(
        &self,
        kernel: &K,
        (x0, s0): (f64, f64),
        on: Option<usize>,
        out: &mut [Block],
    ) {
        let n = self.order();
        for (p, panel) in self.panels.iter().enumerate() {
            let block = &mut out[p * n..(p + 1) * n];
            match on {
                Some(i) if i / n == p => self.singular(kernel, (x0, s0), panel, i % n, block),
                _ => self.regular(kernel, (x0, s0), p, panel, block),
            }
        }
    }

    /// A panel not holding the target: its own nodes when far, bisection when near.
    fn regular<K: RingKernel>(
        &self,
        kernel: &K,
        target: (f64, f64),
        p: usize,
        panel: &Panel,
        out: &mut [Block],
    ) {
        let n = self.order();
        let nodes = &self.nodes[p * n..(p + 1) * n];
        let length: f64 = nodes.iter().map(|c| c.weight).sum();
        let near = nodes
            .iter()
            .map(|c| distance_squared(target, c.x, c.r))
            .fold(f64::INFINITY, f64::min);
        if near >= (SEPARATION * length).powi(2) {
            let x: Vec<f64> = nodes.iter().map(|c| c.x).collect();
            let r: Vec<f64> = nodes.iter().map(|c| c.r).collect();
            let normals: Vec<(f64, f64)> = nodes.iter().map(|c| c.normal).collect();
            let mut blocks = vec![[[0.0; 2]; 2]; n];
            for start in (0..n).step_by(crate::bim::kernels::stokeslet_batch::BATCH) {
                let end = (start + crate::bim::kernels::stokeslet_batch::BATCH).min(n);
                let chunk = start..end;
                kernel.blocks(
                    target.0,
                    target.1,
                    &x[chunk.clone()],
                    &r[chunk.clone()],
                    &normals[chunk.clone()],
                    &mut blocks[chunk],
                );
            }
            for ((o, c), b) in out.iter_mut().zip(nodes).zip(&blocks) {
                add_scaled(o, b, c.weight);
            }
            return;
        }
        let near_rule = near_rule();
        self.bisect(
            kernel,
            target,
            panel,
            (panel.u0, panel.u1),
            near_rule,
            0,
            out,
        );
    }

    /// The part `[a, b]` of a panel: integrated by `rule` when separated, else halved.
    #[allow(clippy::too_many_arguments)]
    fn bisect<K: RingKernel>(
        &self,
        kernel: &K,
        target: (f64, f64),
        panel: &Panel,
        (a, b): (f64, f64),
        rule: &GaussRule,
        depth: usize,
        out: &mut [Block],
    ) {
        let piece = &self.pieces[panel.piece];
        let points: Vec<(f64, CurvePoint)> = rule
            .nodes
            .iter()
            .map(|&v| {
                let u = a + (b - a) * v;
                (u, piece.at(u))
            })
            .collect();
        let length: f64 = points
            .iter()
            .zip(&rule.weights)
            .map(|((_, c), w)| w * (b - a) * c.speed())
            .sum();
        let near = points
            .iter()
            .map(|(_, c)| distance_squared(target, c.x, c.r))
            .fold(f64::INFINITY, f64::min);
        if near < (SEPARATION * length).powi(2) && depth < MAX_DEPTH {
            let mid = 0.5 * (a + b);
            self.bisect(kernel, target, panel, (a, mid), rule, depth + 1, out);
            self.bisect(kernel, target, panel, (mid, b), rule, depth + 1, out);
            return;
        }
        for ((u, c), w) in points.iter().zip(&rule.weights) {
            let blk = kernel.block(target.0, target.1, c.x, c.r, c.normal());
            self.spread(panel, *u, &blk, w * (b - a) * c.speed(), out);
        }
    }

    /// The panel holding the target at its node `k`: each side of the target by the product
    /// rule of the logarithm.
    fn singular<K: RingKernel>(
        &self,
        kernel: &K,
        target: (f64, f64),
        panel: &Panel,
        k: usize,
        out: &mut [Block],
    ) {
        let rule = singular_rule();
        let piece = &self.pieces[panel.piece];
        let u_t = panel.u0 + (panel.u1 - panel.u0) * self.rule.nodes[k];
        for end in [panel.u0, panel.u1] {
            let h = (end - u_t).abs();
            for ((&v, &w), &c) in rule
                .nodes
                .iter()
                .zip(&rule.weights)
                .zip(&rule.log_correction)
            {
                let u = u_t + (end - u_t) * v;
                let point = piece.at(u);
                let (blk, log) =
                    kernel.block_and_log_part(target.0, target.1, point.x, point.r, point.normal());
                let dl = h * point.speed();
                let mut b = [[0.0; 2]; 2];
                add_scaled(&mut b, &blk, w * dl);
                add_scaled(&mut b, &log, c * dl);
                self.spread(panel, u, &b, 1.0, out);
            }
        }
    }

    /// Adds `weight · block` at parameter u of a panel to its nodes by the Lagrange basis.
    fn spread(&self, panel: &Panel, u: f64, block: &Block, weight: f64, out: &mut [Block]) {
        let v = (u - panel.u0) / (panel.u1 - panel.u0);
        for (o, l) in out
            .iter_mut()
            .zip(lagrange(&self.rule.nodes, &self.barycentric, v))
        {
            add_scaled(o, block, weight * l);
        }
    }
}

/// Integral `∫ K(x₀, y)·g(y) dl(y)` over a whole piece of a density known as a function of the
/// point, by the bisection of [`PanelCurve`]'s near panels from the whole piece (a far target
/// takes one rule; the target must not be on the piece).
pub fn integrate_known<K: RingKernel>(
    kernel: &K,
    target: (f64, f64),
    piece: &CurvePiece,
    density: &dyn Fn(&CurvePoint) -> [f64; 2],
) -> [f64; 2] {
    let mut acc = [0.0; 2];
    known_part(
        kernel,
        target,
        piece,
        density,
        (0.0, 1.0),
        near_rule(),
        0,
        &mut acc,
    );
    acc
}

#[allow(clippy::too_many_arguments)]
fn known_part<K: RingKernel>(
    kernel: &K,
    target: (f64, f64),
    piece: &CurvePiece,
    density: &dyn Fn(&CurvePoint) -> [f64; 2],
    (a, b): (f64, f64),
    rule: &GaussRule,
    depth: usize,
    acc: &mut [f64; 2],
) {
    let points: Vec<CurvePoint> = rule
        .nodes
        .iter()
        .map(|&v| piece.at(a + (b - a) * v))
        .collect();
    let length: f64 = points
        .iter()
        .zip(&rule.weights)
        .map(|(c, w)| w * (b - a) * c.speed())
        .sum();
    let near = points
        .iter()
        .map(|c| distance_squared(target, c.x, c.r))
        .fold(f64::INFINITY, f64::min);
    if near < (SEPARATION * length).powi(2) && depth < MAX_DEPTH {
        let mid = 0.5 * (a + b);
        known_part(
            kernel,
            target,
            piece,
            density,
            (a, mid),
            rule,
            depth + 1,
            acc,
        );
        known_part(
            kernel,
            target,
            piece,
            density,
            (mid, b),
            rule,
            depth + 1,
            acc,
        );
        return;
    }
    for (c, w) in points.iter().zip(&rule.weights) {
        let blk = kernel.block(target.0, target.1, c.x, c.r, c.normal());
        let g = density(c);
        let dl = w * (b - a) * c.speed();
        acc[0] += dl * (blk[0][0] * g[0] + blk[0][1] * g[1]);
        acc[1] += dl * (blk[1][0] * g[0] + blk[1][1] * g[1]);
    }
}

/// The squared distance from the target and from its image through the axis to the point
/// (x, r) (the nearer of the two: `|s0|`).
fn distance_squared((x0, s0): (f64, f64), x: f64, r: f64) -> f64 {
    let (dx, dr) = (x - x0, r - s0.abs());
    dx * dx + dr * dr
}

fn add_scaled(acc: &mut Block, b: &Block, w: f64) {
    for a in 0..2 {
        for c in 0..2 {
            acc[a][c] += w * b[a][c];
        }
    }
}

/// Bisection of a piece's interval until each panel is no longer than `size` at its midpoint.
fn split(
    piece: &CurvePiece,
    index: usize,
    u0: f64,
    u1: f64,
    size: &dyn Fn(f64, f64) -> f64,
    out: &mut Vec<Panel>,
    depth: usize,
) {
    let probe = CurvePiece::length_between(piece, u0, u1);
    let mid = piece.at(0.5 * (u0 + u1));
    if probe > size(mid.x, mid.r) && depth < 30 {
        let m = 0.5 * (u0 + u1);
        split(piece, index, u0, m, size, out, depth + 1);
        split(piece, index, m, u1, size, out, depth + 1);
    } else {
        out.push(Panel {
            piece: index,
            u0,
            u1,
        });
    }
}

/// Barycentric weights `1/Π_{k≠j}(v_j − v_k)` of the nodes.
fn barycentric_weights(nodes: &[f64]) -> Vec<f64> {
    (0..nodes.len())
        .map(|j| {
            1.0 / (0..nodes.len())
                .filter(|&k| k != j)
                .map(|k| nodes[j] - nodes[k])
                .product::<f64>()
        })
        .collect()
}

/// The Lagrange basis of the nodes at v (barycentric form; exact at a node).
fn lagrange(nodes: &[f64], weights: &[f64], v: f64) -> Vec<f64> {
    if let Some(j) = nodes.iter().position(|&t| t == v) {
        let mut e = vec![0.0; nodes.len()];
        e[j] = 1.0;
        return e;
    }
    let terms: Vec<f64> = nodes
        .iter()
        .zip(weights)
        .map(|(&t, &w)| w / (v - t))
        .collect();
    let sum: f64 = terms.iter().sum();
    terms.iter().map(|t| t / sum).collect()
}

/// The rule of the bisected parts ([`NEAR_POINTS`] points), built once.
pub(crate) fn near_rule() -> &'static GaussRule {
    static RULE: std::sync::OnceLock<GaussRule> = std::sync::OnceLock::new();
    RULE.get_or_init(|| GaussRule::new(NEAR_POINTS))
}

/// The product rule at a target ([`SINGULAR_POINTS`] points), built once.
pub(crate) fn singular_rule() -> &'static GaussRule {
    static RULE: std::sync::OnceLock<GaussRule> = std::sync::OnceLock::new();
    RULE.get_or_init(|| GaussRule::new(SINGULAR_POINTS))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn lagrange_interpolates_polynomials_of_the_rule_degree() {
        let rule = GaussRule::new(10);
        let bw = barycentric_weights(&rule.nodes);
        let f = |v: f64| 1.0 + v * (2.0 - v * v * (3.0 + v.powi(5)));
        let values: Vec<f64> = rule.nodes.iter().map(|&v| f(v)).collect();
        for &v in &[0.0, 0.13, 0.5, 0.97, 1.0] {
            let l = lagrange(&rule.nodes, &bw, v);
            let p: f64 = l.iter().zip(&values).map(|(a, b)| a * b).sum();
            assert!((p - f(v)).abs() < 1e-13, "{v}: {p} vs {}", f(v));
        }
    }
}
