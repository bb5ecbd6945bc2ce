//! What a capsule in a tube is measured by: its volume and centroid, length and width, the
//! extra pressure drop it causes (two ways), from the membrane's nodes.

use super::capsule::{CapsuleInTube, MembraneFlow};
use crate::bim::full_meridian::{cos_sum, sin_sum};
use crate::observables::silhouette::{silhouette, Silhouette};
use capsim_core::quadrature::GaussRule;
use std::f64::consts::PI;

/// Points of the Gauss rule over [0, π] for the membrane's integrals, per node.
const POINTS_PER_NODE: usize = 4;

/// Points of the silhouette's polygon per node: at N = 32 the polygon of a circle has its
/// area within 1e-7 and its 1 − circularity within 3e-8 of the circle's.
pub const SILHOUETTE_POINTS: usize = 128;

/// The membrane's shape measures.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct ShapeMeasures {
    /// Enclosed volume `π ∫ r² (−x_τ) dτ`.
    pub volume: f64,
    /// Centroid `(π/V) ∫ x r² (−x_τ) dτ`.
    pub centroid: f64,
    /// Front pole x(0).
    pub front: f64,
    /// Rear pole x(π).
    pub rear: f64,
    /// Largest radius.
    pub width: f64,
    /// The axial semi-axis `L₁ = √(5 ∫(x − x_c)² dV / V)` of the ellipsoid with the body's
    /// second moment along the axis (a sphere's radius; smooth in the shape, unlike the
    /// extent, whose end leaves the axis when the rear turns concave).
    pub axial_semi_axis: f64,
}

impl CapsuleInTube {
    /// The shape measures of the meridian through the nodes (x_j, r_j).
    pub fn measures(&self, x: &[f64], r: &[f64]) -> ShapeMeasures {
        let (a, b) = (self.disc.cos_series(x), self.disc.sin_series(r));
        let rule = GaussRule::shared(POINTS_PER_NODE * x.len());
        let (mut volume, mut moment, mut second) = (0.0, 0.0, 0.0);
        for (&v, &w) in rule.nodes.iter().zip(&rule.weights) {
            let tau = PI * v;
            let ((xv, xt), (rv, _)) = (cos_sum(&a, tau), sin_sum(&b, tau));
            let dv = PI * w * PI * rv * rv * (-xt);
            volume += dv;
            moment += dv * xv;
            second += dv * xv * xv;
        }
        let width = largest(&|tau| sin_sum(&b, tau).0, POINTS_PER_NODE * r.len());
        let centroid = moment / volume;
        ShapeMeasures {
            volume,
            centroid,
            axial_semi_axis: (5.0 * (second / volume - centroid * centroid)).sqrt(),
            front: cos_sum(&a, 0.0).0,
            rear: cos_sum(&a, PI).0,
            width,
        }
    }

    /// The axial extent `[x_min, x_max]` of the meridian through the nodes (x_j, r_j), its
    /// extremes over the whole meridian (a parachute's rear lies off the axis), each refined
    /// from the best of `4N + 1` samples by golden sections.
    pub fn axial_extent(&self, x: &[f64], _r: &[f64]) -> (f64, f64) {
        let a = self.disc.cos_series(x);
        let samples = POINTS_PER_NODE * x.len();
        let hi = largest(&|tau| cos_sum(&a, tau).0, samples);
        let lo = -largest(&|tau| -cos_sum(&a, tau).0, samples);
        (lo, hi)
    }

    /// The meridian's curvature at the front and rear poles (positive where the shape is
    /// convex, 1/a on a sphere of radius a): `−x_ττ/r_τ²` at τ = 0, `x_ττ/r_τ²` at τ = π, from
    /// the series of the nodes' positions. A negative rear curvature is a parachute.
    pub fn pole_curvatures(&self, x: &[f64], r: &[f64]) -> [f64; 2] {
        let (a, b) = (self.disc.cos_series(x), self.disc.sin_series(r));
        let sign = |k: usize, end: usize| if end == 1 && k % 2 == 1 { -1.0 } else { 1.0 };
        [0, 1].map(|end| {
            let xtt: f64 = a
                .iter()
                .enumerate()
                .map(|(k, ak)| -((k * k) as f64) * ak * sign(k, end))
                .sum();
            let rt: f64 = b
                .iter()
                .enumerate()
                .map(|(i, bk)| (i + 1) as f64 * bk * sign(i + 1, end))
                .sum();
            let curvature = xtt / (rt * rt);
            if end == 0 {
                -curvature
            } else {
                curvature
            }
        })
    }

    /// The side view's convex silhouette ([`crate::observables::silhouette`]) of the meridian
    /// through the nodes, sampled at [`SILHOUETTE_POINTS`] × N points from its series.
    pub fn silhouette(&self, x: &[f64], r: &[f64]) -> Silhouette {
        let (a, b) = (self.disc.cos_series(x), self.disc.sin_series(r));
        let m = SILHOUETTE_POINTS * x.len();
        let points: Vec<(f64, f64)> = (0..=m)
            .map(|i| {
                let tau = PI * i as f64 / m as f64;
                (cos_sum(&a, tau).0, sin_sum(&b, tau).0)
            })
            .collect();
        silhouette(&points)
    }

    /// The centroid's velocity `(1/V) ∮ x (u·n) dA` (the rate of `∫ x dV`) of a flow of the
    /// membrane.
    pub fn centroid_velocity(&self, x: &[f64], r: &[f64], u: &[[f64; 2]]) -> f64 {
        let ux: Vec<f64> = u.iter().map(|v| v[0]).collect();
        let ur: Vec<f64> = u.iter().map(|v| v[1]).collect();
        let series = [
            self.disc.cos_series(x),
            self.disc.sin_series(r),
            self.disc.cos_series(&ux),
            self.disc.sin_series(&ur),
        ];
        let rule = GaussRule::shared(POINTS_PER_NODE * x.len());
        let mut flux = 0.0;
        for (&v, &w) in rule.nodes.iter().zip(&rule.weights) {
            let tau = PI * v;
            let ((xv, xt), (rv, rt)) = (cos_sum(&series[0], tau), sin_sum(&series[1], tau));
            let (uxv, urv) = (cos_sum(&series[2], tau).0, sin_sum(&series[3], tau).0);
            flux += PI * w * 2.0 * PI * xv * rv * (uxv * rt - urv * xt);
        }
        flux / self.measures(x, r).volume
    }

    /// The extra pressure drop Δp⁺ (units μV/R) at mean velocity `mean`: from the end
    /// pressures, and by the reciprocal theorem `Δp⁺ Q′ = −∫ u′·q dA / Ca` with u′ the
    /// particle-free flow of rate Q′ (valid at λ = 1 for any motion of the membrane: the
    /// membrane's velocity does no work against u′'s stress, continuous across it).
    pub fn extra_pressure_drop(
        &self,
        x: &[f64],
        r: &[f64],
        flow: &MembraneFlow,
        mean: f64,
    ) -> (f64, f64) {
        let (p0, u0) = self.particle_free(x, r);
        let ends = flow.inlet_pressure - mean * p0;
        let work: Vec<f64> = (0..x.len())
            .map(|j| u0[j][0] * flow.membrane.load_x[j] + u0[j][1] * flow.membrane.load_r[j])
            .collect();
        let integral = self.surface_integral(x, r, &work);
        (ends, -integral / (self.ca * self.unit_rate()))
    }

    /// `∮ φ dA` of a nodal scalar φ even about the axis (a cosine series).
    pub fn surface_integral(&self, x: &[f64], r: &[f64], values: &[f64]) -> f64 {
        let series = [
            self.disc.cos_series(x),
            self.disc.sin_series(r),
            self.disc.cos_series(values),
        ];
        let rule = GaussRule::shared(POINTS_PER_NODE * x.len());
        let mut sum = 0.0;
        for (&v, &w) in rule.nodes.iter().zip(&rule.weights) {
            let tau = PI * v;
            let ((_, xt), (rv, rt)) = (cos_sum(&series[0], tau), sin_sum(&series[1], tau));
            sum += PI * w * 2.0 * PI * rv * xt.hypot(rt) * cos_sum(&series[2], tau).0;
        }
        sum
    }
}

/// The largest value of `f` over [0, π]: the best of `samples + 1` equally spaced samples (the
/// ends included), refined by golden sections over the samples' interval about it down to
/// 1e-13 in τ (a smooth maximum is found to rounding; at an end, the end's value when no
/// larger value lies beside it).
pub(crate) fn largest(f: &dyn Fn(f64) -> f64, samples: usize) -> f64 {
    let m = samples.max(2);
    let tau = |k: usize| PI * k as f64 / m as f64;
    let values: Vec<f64> = (0..=m).map(|k| f(tau(k))).collect();
    let best = (0..=m)
        .max_by(|&i, &j| values[i].total_cmp(&values[j]))
        .unwrap_or(0);
    let (mut lo, mut hi) = (tau(best.saturating_sub(1)), tau((best + 1).min(m)));
    let ratio = (5f64.sqrt() - 1.0) / 2.0;
    let (mut c, mut d) = (hi - ratio * (hi - lo), lo + ratio * (hi - lo));
    let (mut fc, mut fd) = (f(c), f(d));
    while hi - lo > 1e-13 {
        if fc > fd {
            (hi, d, fd) = (d, c, fc);
            c = hi - ratio * (hi - lo);
            fc = f(c);
        } else {
            (lo, c, fc) = (c, d, fd);
            d = lo + ratio * (hi - lo);
            fd = f(d);
        }
    }
    values[best].max(fc).max(fd)
}
