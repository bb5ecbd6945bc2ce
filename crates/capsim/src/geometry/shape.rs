//! Reference (unstressed) shapes of the capsule, SPEC §2 and the paper's Table 3.
//!
//! Each shape is an axisymmetric, fore-aft symmetric meridian with half-length A (along the
//! axis x) and equatorial radius B. A shape places the material labels `t ∈ [0, π/2]` (pole to
//! equator, see [`crate::bim::spectral`]) on its meridian through a smooth clustering map
//! `g(t) = t − (α/2) sin 2t`, which puts `1/(1 − α)` times more points at the poles than a
//! uniform map (α = 0.75: 4×).

use crate::error::CapsimError;
use std::f64::consts::PI;

/// Clustering strength α of the label map `g(t) = t − (α/2) sin 2t`.
pub const DEFAULT_CLUSTERING: f64 = 0.75;

/// Position and label derivative of a reference material point.
#[derive(Debug, Clone, Copy)]
pub struct ReferencePoint {
    /// Axial coordinate X.
    pub x: f64,
    /// Radial coordinate R.
    pub r: f64,
    /// dX/dt.
    pub dx: f64,
    /// dR/dt.
    pub dr: f64,
}

impl ReferencePoint {
    /// Reference metric dS/dt = |d(X, R)/dt|.
    pub fn metric(&self) -> f64 {
        self.dx.hypot(self.dr)
    }
}

/// The label map g(t) and its derivative.
pub fn clustering_map(alpha: f64, t: f64) -> (f64, f64) {
    (
        t - 0.5 * alpha * (2.0 * t).sin(),
        1.0 - alpha * (2.0 * t).cos(),
    )
}

/// Kind of reference shape.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub enum ShapeKind {
    /// Sphere of radius B = A.
    Sphere,
    /// Spheroid (ellipse meridian), semi-axes A along x, B radial.
    Spheroid,
    /// Cylinder of radius B closed by two hemispheres; total half-length A ≥ B.
    Slug,
    /// Two plates at x = ±A closed by a half torus of tube radius A; outer radius B ≥ A.
    Disk,
}

impl ShapeKind {
    /// Name of the kind in the outputs.
    pub fn name(self) -> &'static str {
        match self {
            ShapeKind::Sphere => "sphere",
            ShapeKind::Spheroid => "spheroid",
            ShapeKind::Slug => "slug",
            ShapeKind::Disk => "disk",
        }
    }

    /// The kind of a name (`sphere`, `spheroid` or `ellipsoid`, `slug`, `disk`).
    pub fn parse(s: &str) -> Result<Self, CapsimError> {
        match s {
            "sphere" => Ok(ShapeKind::Sphere),
            "spheroid" | "ellipsoid" => Ok(ShapeKind::Spheroid),
            "slug" => Ok(ShapeKind::Slug),
            "disk" => Ok(ShapeKind::Disk),
            _ => Err(CapsimError::invalid(
                "shape",
                s,
                "one of sphere, spheroid, slug, disk",
            )),
        }
    }
}

/// Accepted reference semi-axes A, B (units d, the radius of the sphere of equal volume: an
/// isovolumic shape has them of order 1).
pub const SEMI_AXIS_RANGE: std::ops::RangeInclusive<f64> = 1e-2..=1e2;

/// Accepted aspect ratios A/B: beyond 10:1 (or 1:10) the default resolution no longer resolves
/// the ends and the transient becomes too stiff to be useful.
pub const ASPECT_RANGE: std::ops::RangeInclusive<f64> = 0.1..=10.0;

/// Checks an aspect ratio A/B against [`ASPECT_RANGE`], blaming `field`.
fn check_aspect(field: &str, aspect: f64) -> Result<(), CapsimError> {
    if ASPECT_RANGE.contains(&aspect) {
        Ok(())
    } else {
        Err(CapsimError::invalid(
            field,
            aspect,
            "a number in [0.1, 10] (A/B, the axial over the equatorial semi-axis)",
        ))
    }
}

/// A reference shape with its semi-axes.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct Shape {
    /// Kind of meridian.
    pub kind: ShapeKind,
    /// Half-length along the axis.
    pub a: f64,
    /// Equatorial radius.
    pub b: f64,
    /// Clustering α of the label map.
    pub clustering: f64,
}

impl Shape {
    /// A shape with explicit semi-axes, checked for the kind's constraints.
    pub fn with_semi_axes(kind: ShapeKind, a: f64, b: f64) -> Result<Self, CapsimError> {
        let shape = Shape {
            kind,
            a,
            b,
            clustering: DEFAULT_CLUSTERING,
        };
        shape.validate()?;
        Ok(shape)
    }

    /// Checks the semi-axes (in [`SEMI_AXIS_RANGE`], A/B in [`ASPECT_RANGE`], and the kind's
    /// constraints) and the clustering α of the label map (in [0, 1)).
    pub fn validate(&self) -> Result<(), CapsimError> {
        let (a, b) = (self.a, self.b);
        let (lo, hi) = (*SEMI_AXIS_RANGE.start(), *SEMI_AXIS_RANGE.end());
        if !(SEMI_AXIS_RANGE.contains(&a) && SEMI_AXIS_RANGE.contains(&b)) {
            return Err(CapsimError::invalid(
                "semi_axes",
                format!("{a},{b}"),
                format!("two numbers in [{lo:e}, {hi:e}] (lengths in units of d)"),
            ));
        }
        check_aspect("semi_axes (A/B)", a / b)?;
        match self.kind {
            ShapeKind::Sphere if (a - b).abs() > 1e-12 * b => {
                return Err(CapsimError::invalid(
                    "semi_axes",
                    format!("{a},{b}"),
                    "A = B for a sphere (a spheroid otherwise)",
                ))
            }
            ShapeKind::Slug if a < b => {
                return Err(CapsimError::invalid("aspect", a / b, "A/B ≥ 1 for a slug"))
            }
            ShapeKind::Disk if a > b => {
                return Err(CapsimError::invalid("aspect", a / b, "A/B ≤ 1 for a disk"))
            }
            _ => {}
        }
        if !(0.0..1.0).contains(&self.clustering) {
            return Err(CapsimError::invalid(
                "clustering",
                self.clustering,
                "a number in [0, 1)",
            ));
        }
        Ok(())
    }

    /// The isovolumic shape (volume 4π/3) of the given aspect ratio A/B.
    pub fn isovolumic(kind: ShapeKind, aspect: f64) -> Result<Self, CapsimError> {
        check_aspect("aspect", aspect)?;
        if kind == ShapeKind::Sphere && (aspect - 1.0).abs() > 1e-12 {
            return Err(CapsimError::invalid(
                "aspect",
                aspect,
                "1 for a sphere (a spheroid otherwise)",
            ));
        }
        let unit = Shape::with_semi_axes(kind, aspect, 1.0)?;
        let scale = (4.0 * PI / 3.0 / unit.volume()).cbrt();
        Shape::with_semi_axes(kind, aspect * scale, scale)
    }

    /// The unit sphere.
    pub fn unit_sphere() -> Self {
        Shape {
            kind: ShapeKind::Sphere,
            a: 1.0,
            b: 1.0,
            clustering: DEFAULT_CLUSTERING,
        }
    }

    /// Aspect ratio A/B.
    pub fn aspect(&self) -> f64 {
        self.a / self.b
    }

    /// Enclosed volume (exact).
    pub fn volume(&self) -> f64 {
        let (a, b) = (self.a, self.b);
        match self.kind {
            ShapeKind::Sphere | ShapeKind::Spheroid => 4.0 / 3.0 * PI * a * b * b,
            ShapeKind::Slug => PI * b * b * 2.0 * (a - b) + 4.0 / 3.0 * PI * b.powi(3),
            ShapeKind::Disk => {
                let c = b - a;
                2.0 * PI * a * c * c + PI * PI * a * a * c + 4.0 / 3.0 * PI * a.powi(3)
            }
        }
    }

    /// Surface area (exact).
    pub fn area(&self) -> f64 {
        let (a, b) = (self.a, self.b);
        match self.kind {
            ShapeKind::Sphere => 4.0 * PI * a * a,
            ShapeKind::Spheroid => spheroid_area(a, b),
            ShapeKind::Slug => 4.0 * PI * b * b + 4.0 * PI * b * (a - b),
            ShapeKind::Disk => {
                let c = b - a;
                2.0 * PI * c * c + 2.0 * PI * PI * a * c + 4.0 * PI * a * a
            }
        }
    }

    /// Sphericity index K_s = (area of the sphere of equal volume)/(area), §5.4.
    pub fn sphericity_index(&self) -> f64 {
        let r = (3.0 * self.volume() / (4.0 * PI)).cbrt();
        4.0 * PI * r * r / self.area()
    }

    /// Length of the quarter meridian (pole to equator).
    pub fn quarter_length(&self) -> f64 {
        let (a, b) = (self.a, self.b);
        match self.kind {
            ShapeKind::Sphere => PI / 2.0 * a,
            ShapeKind::Spheroid => {
                // Gauss–Legendre on the smooth integrand √(a² sin²θ + b² cos²θ).
                let rule = crate::bim::quadrature::GaussRule::new(40);
                (0..rule.len())
                    .map(|j| {
                        let th = rule.nodes[j] * PI / 2.0;
                        rule.weights[j] * PI / 2.0
                            * (a * a * th.sin().powi(2) + b * b * th.cos().powi(2)).sqrt()
                    })
                    .sum()
            }
            ShapeKind::Slug => PI / 2.0 * b + (a - b),
            ShapeKind::Disk => (b - a) + PI / 2.0 * a,
        }
    }

    /// Reference node positions (X_j, R_j) at the labels.
    pub fn node_positions(&self, labels: &[f64]) -> (Vec<f64>, Vec<f64>) {
        labels
            .iter()
            .map(|&t| {
                let p = self.point(t);
                (p.x, p.r)
            })
            .unzip()
    }

    /// The reference material point of label t (t = 0 pole, t = π/2 equator; valid on [0, π]).
    pub fn point(&self, t: f64) -> ReferencePoint {
        let (g, dg) = clustering_map(self.clustering, t);
        let (a, b) = (self.a, self.b);
        match self.kind {
            ShapeKind::Sphere | ShapeKind::Spheroid => ReferencePoint {
                x: a * g.cos(),
                r: b * g.sin(),
                dx: -a * g.sin() * dg,
                dr: b * g.cos() * dg,
            },
            ShapeKind::Slug | ShapeKind::Disk => {
                // Arclength from the pole, s = L·(2/π)·g(t), mapped on [0, 2L] for t ∈ [0, π].
                let l = self.quarter_length();
                let s = l * 2.0 / PI * g;
                let ds = l * 2.0 / PI * dg;
                let (x, r, tx, tr) = self.by_arclength(s);
                ReferencePoint {
                    x,
                    r,
                    dx: tx * ds,
                    dr: tr * ds,
                }
            }
        }
    }

    /// Point and unit tangent (d/ds) at arclength s from the pole, s ∈ [0, 2L], for slug/disk.
    fn by_arclength(&self, s: f64) -> (f64, f64, f64, f64) {
        let l = self.quarter_length();
        if s > l {
            // Mirror half (x < 0): fore-aft symmetry.
            let (x, r, tx, tr) = self.by_arclength(2.0 * l - s);
            return (-x, r, tx, -tr);
        }
        let (a, b) = (self.a, self.b);
        match self.kind {
            ShapeKind::Slug => {
                let cap = PI / 2.0 * b;
                if s <= cap {
                    let th = s / b; // angle from the axis, centre at x = a − b
                    (a - b + b * th.cos(), b * th.sin(), -th.sin(), th.cos())
                } else {
                    (a - b - (s - cap), b, -1.0, 0.0)
                }
            }
            ShapeKind::Disk => {
                let flat = b - a;
                if s <= flat {
                    (a, s, 0.0, 1.0)
                } else {
                    let th = (s - flat) / a; // tube angle from the plate, centre (0, b − a)
                    (a * th.cos(), flat + a * th.sin(), -th.sin(), th.cos())
                }
            }
            _ => unreachable!("by_arclength is only used for slug and disk"),
        }
    }
}

/// Surface area of a spheroid with semi-axis a along the symmetry axis, b equatorial.
fn spheroid_area(a: f64, b: f64) -> f64 {
    if (a - b).abs() < 1e-12 * b {
        return 4.0 * PI * b * b;
    }
    if a > b {
        let e = (1.0 - b * b / (a * a)).sqrt();
        2.0 * PI * b * b * (1.0 + a / (b * e) * e.asin())
    } else {
        let e = (1.0 - a * a / (b * b)).sqrt();
        2.0 * PI * b * b * (1.0 + (1.0 - e * e) / e * e.atanh())
    }
}

/// One row of the paper's Table 3 as printed: (kind, A/B, K_s, A, B).
pub type Table3Row = (ShapeKind, f64, f64, f64, f64);

/// The paper's Table 3 as printed (isovolumic semi-axes for V = 4π/3).
pub const TABLE3_PRINTED: [Table3Row; 11] = [
    (ShapeKind::Spheroid, 0.75, 0.985, 0.83, 1.10),
    (ShapeKind::Spheroid, 0.78, 0.989, 0.85, 1.09),
    (ShapeKind::Spheroid, 1.00, 1.000, 1.00, 1.00),
    (ShapeKind::Spheroid, 1.33, 0.986, 1.21, 0.91),
    (ShapeKind::Spheroid, 2.00, 0.929, 1.59, 0.79),
    (ShapeKind::Spheroid, 4.00, 0.881, 2.52, 0.63),
    (ShapeKind::Slug, 1.29, 0.986, 1.14, 0.89),
    (ShapeKind::Slug, 1.33, 0.983, 1.16, 0.87),
    (ShapeKind::Slug, 1.92, 0.929, 1.44, 0.75),
    (ShapeKind::Disk, 0.71, 0.985, 0.77, 1.08),
    (ShapeKind::Disk, 0.75, 0.989, 0.80, 1.07),
];

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn isovolumic_shapes_have_unit_sphere_volume() {
        for kind in [ShapeKind::Spheroid, ShapeKind::Slug, ShapeKind::Disk] {
            let aspect = if kind == ShapeKind::Disk { 0.7 } else { 1.4 };
            let s = Shape::isovolumic(kind, aspect).unwrap();
            assert!((s.volume() - 4.0 * PI / 3.0).abs() < 1e-13);
        }
    }

    #[test]
    fn reference_metric_matches_quarter_length() {
        // ∫₀^{π/2} dS/dt dt = quarter meridian length, for every kind.
        let rule = crate::bim::quadrature::GaussRule::new(20);
        for (kind, aspect) in [
            (ShapeKind::Spheroid, 2.0),
            (ShapeKind::Slug, 1.5),
            (ShapeKind::Disk, 0.6),
        ] {
            let s = Shape::isovolumic(kind, aspect).unwrap();
            let panels = 64;
            let h = PI / 2.0 / panels as f64;
            let mut len = 0.0;
            for p in 0..panels {
                for j in 0..rule.len() {
                    let t = (p as f64 + rule.nodes[j]) * h;
                    len += h * rule.weights[j] * s.point(t).metric();
                }
            }
            assert!((len - s.quarter_length()).abs() < 1e-10, "{kind:?}");
        }
    }
}
