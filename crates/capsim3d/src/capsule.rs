//! The capsule problem in 3D (λ = 1): the velocity of the material points,
//! `v = u∞(X) + (1/Ω) (1/8π) ∫ G·q dA`, with q the membrane's load (capsim SPEC §4 with the
//! axisymmetric solver's scales: lengths by d, velocities by Gd, tensions by E_s,
//! `Ω = μGd/E_s`).

use crate::bim::single_layer::SingleLayer;
use crate::error::CapsimError;
use crate::flow::LinearFlow;
use crate::geometry::sht::{triangle_len, Coefficients, SphericalTransform};
use crate::geometry::surface::{rotation, Surface, IDENTITY};
use crate::geometry::vector::{add, cross, dot, norm, scale, sub, Vec3};
use crate::mechanics::{Membrane, MembraneState};
use capsim_core::membrane::MembraneLaw;

/// The unstressed shape, isovolumic with the unit sphere (V = 4π/3).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum ReferenceShape {
    /// The unit sphere.
    Sphere,
    /// A spheroid of aspect `a/b` (> 1 prolate, < 1 oblate) whose axis of revolution points
    /// along `axis`; `a b² = 1`.
    Spheroid {
        /// a/b.
        aspect: f64,
        /// Direction of the axis of revolution (need not be unit).
        axis: Vec3,
    },
}

impl ReferenceShape {
    /// The shape's surface at degree p (exact: the maps are of degree 1).
    pub fn surface(&self, transform: &SphericalTransform) -> Result<Surface, CapsimError> {
        match *self {
            ReferenceShape::Sphere => Ok(Surface::sphere(transform, 1.0)),
            ReferenceShape::Spheroid { aspect, axis } => {
                if !(aspect.is_finite() && (0.1..=10.0).contains(&aspect)) {
                    return Err(CapsimError::invalid(
                        "aspect",
                        aspect,
                        "a number in [0.1, 10]",
                    ));
                }
                if !(axis.iter().all(|v| v.is_finite()) && norm(axis) > 0.0) {
                    return Err(CapsimError::invalid(
                        "axis",
                        format!("{axis:?}"),
                        "a finite nonzero vector",
                    ));
                }
                let b = aspect.powf(-1.0 / 3.0);
                // The ellipsoid's local x (semi-axis a) turned onto the axis.
                let unit = scale(1.0 / norm(axis), axis);
                let normal = cross([1.0, 0.0, 0.0], unit);
                let turn = if norm(normal) < 1e-14 {
                    if unit[0] > 0.0 {
                        IDENTITY
                    } else {
                        rotation([0.0, 0.0, 1.0], std::f64::consts::PI)
                    }
                } else {
                    rotation(normal, unit[0].clamp(-1.0, 1.0).acos())
                };
                Ok(Surface::ellipsoid(transform, [aspect * b, b, b], &turn))
            }
        }
    }
}

/// Resolution of the 3D discretisation.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Resolution {
    /// Degree p of the expansions: `(p+1)(2p+2)` material points.
    pub degree: usize,
    /// Degree of the grid on which the membrane's products are formed (dealiasing), ≥ p.
    pub dealiasing_degree: usize,
    /// Degree q ≥ p of the turned rule of the singular quadrature.
    pub quadrature_degree: usize,
    /// Labels clustered toward the two ends of an axis (a sphere only): the label at polar
    /// angle θ' about `axis` sits at θ' − (α/2) sin 2θ' on the reference sphere, so that the
    /// ends are resolved (1 − α)⁻¹ times finer — the axisymmetric solver's map, for shapes
    /// stretched along a known axis (uniaxial extension). None: the sphere's own labels.
    pub clustering: Option<Clustering>,
    /// Labels also clustered toward the plane normal to an axis (a sphere only): the label at
    /// polar angle θ' about that axis sits at θ' + (β/2) sin 2θ', so that the plane's great
    /// circle is resolved (1 − β)⁻¹ times finer and the axis's ends (1 + β) times coarser —
    /// for shapes flattened along the axis, whose rim in the plane is sharp (planar
    /// extension compresses y: its fold shape has semi-axes 2.42, 0.98, 0.42). Applied
    /// before [`Resolution::clustering`], which keeps the plane's circle when its axis lies in
    /// the plane. None: no clustering toward a plane.
    pub plane_clustering: Option<Clustering>,
}

/// Label clustering toward the ends of an axis, or toward the plane normal to it (see
/// [`Resolution::clustering`] and [`Resolution::plane_clustering`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Clustering {
    /// The axis (need not be unit).
    pub axis: Vec3,
    /// The strength, in [0, 0.9].
    pub alpha: f64,
}

impl Clustering {
    /// The reference sphere's point of the label ŷ, clustered toward the axis's ends.
    pub fn map(&self, label: Vec3) -> Vec3 {
        self.polar_map(label, self.alpha)
    }

    /// The reference sphere's point of the label ŷ, clustered toward the plane normal to the
    /// axis.
    pub fn map_toward_plane(&self, label: Vec3) -> Vec3 {
        self.polar_map(label, -self.alpha)
    }

    /// The polar angle θ about the axis turned to θ − (a/2) sin 2θ (a diffeomorphism of the
    /// sphere for |a| < 1, analytic: g is odd about both poles), the azimuth kept.
    fn polar_map(&self, label: Vec3, a: f64) -> Vec3 {
        let e = scale(1.0 / norm(self.axis), self.axis);
        let along = dot(label, e).clamp(-1.0, 1.0);
        let theta = along.acos();
        let g = theta - 0.5 * a * (2.0 * theta).sin();
        let across = sub(label, scale(along, e));
        let width = norm(across);
        let radial = if width > 1e-300 {
            scale(g.sin() / width, across)
        } else {
            [0.0; 3]
        };
        add(scale(g.cos(), e), radial)
    }

    /// The strength and the axis checked: `field` names the input.
    fn check(&self, field: &'static str) -> Result<(), CapsimError> {
        let axis_ok = self.axis.iter().all(|v| v.is_finite()) && norm(self.axis) > 0.0;
        if !(0.0..=0.9).contains(&self.alpha) || !axis_ok {
            return Err(CapsimError::invalid(
                field,
                self.alpha,
                "a strength in [0, 0.9] and a nonzero axis",
            ));
        }
        Ok(())
    }
}

impl Resolution {
    /// Degree p with the defaults: dealiasing on degree 2p, the turned rule of degree p (in
    /// uniaxial extension the error is set by p: the rule of degree 2p changes D by less than
    /// the resolution's error and costs 3.5× as much).
    pub fn new(degree: usize) -> Self {
        Resolution {
            degree,
            dealiasing_degree: 2 * degree,
            quadrature_degree: degree,
            clustering: None,
            plane_clustering: None,
        }
    }

    fn check(&self) -> Result<(), CapsimError> {
        if !(2..=64).contains(&self.degree) {
            return Err(CapsimError::invalid(
                "degree",
                self.degree,
                "an integer in [2, 64]",
            ));
        }
        if self.dealiasing_degree < self.degree || self.dealiasing_degree > 128 {
            return Err(CapsimError::invalid(
                "dealiasing_degree",
                self.dealiasing_degree,
                "an integer in [degree, 128]",
            ));
        }
        if self.quadrature_degree < self.degree || self.quadrature_degree > 128 {
            return Err(CapsimError::invalid(
                "quadrature_degree",
                self.quadrature_degree,
                "an integer in [degree, 128]",
            ));
        }
        Ok(())
    }
}

/// The reference sphere in clustered labels ([`Resolution::plane_clustering`] then
/// [`Resolution::clustering`]); the map is analytic but not band-limited, so it is expanded at
/// the dealiasing degree.
fn clustered_sphere(
    shape: ReferenceShape,
    resolution: &Resolution,
) -> Result<Surface, CapsimError> {
    let (ends, plane) = (resolution.clustering, resolution.plane_clustering);
    let field = if ends.is_some() {
        "label_clustering"
    } else {
        "label_plane_clustering"
    };
    if shape != ReferenceShape::Sphere {
        let alpha = ends.or(plane).map_or(0.0, |c| c.alpha);
        return Err(CapsimError::invalid(
            field,
            alpha,
            "a reference sphere (clustered spheroid labels are not implemented)",
        ));
    }
    if let Some(c) = ends {
        c.check("label_clustering")?;
    }
    if let Some(c) = plane {
        c.check("label_plane_clustering")?;
    }
    let fine = SphericalTransform::new(resolution.dealiasing_degree);
    let points: Vec<Vec3> = (0..fine.grid().len())
        .map(|k| {
            let (t, p) = fine.grid().angles(k);
            let mut label = [t.sin() * p.cos(), t.sin() * p.sin(), t.cos()];
            if let Some(c) = plane {
                label = c.map_toward_plane(label);
            }
            if let Some(c) = ends {
                label = c.map(label);
            }
            label
        })
        .collect();
    Ok(Surface::from_grid(&fine, &points))
}

/// A capsule in a linear flow.
#[derive(Debug)]
pub struct Problem {
    membrane: Membrane,
    layer: SingleLayer,
    flow: LinearFlow,
    capillary_number: f64,
    reference: Surface,
}

/// The velocity of the material points and the membrane's state.
#[derive(Debug, Clone)]
pub struct Velocity {
    /// v at the grid points of degree p.
    pub velocity: Vec<Vec3>,
    /// Stretches, tensions and load there.
    pub membrane: MembraneState,
}

impl Problem {
    /// The capsule with reference shape `shape`, membrane `law`, in `flow` at capillary number
    /// `Ω = μGd/E_s > 0`.
    pub fn new(
        shape: ReferenceShape,
        law: Box<dyn MembraneLaw>,
        flow: LinearFlow,
        capillary_number: f64,
        resolution: Resolution,
    ) -> Result<Self, CapsimError> {
        resolution.check()?;
        if !(capillary_number.is_finite() && capillary_number > 0.0 && capillary_number <= 100.0) {
            return Err(CapsimError::invalid(
                "ca",
                capillary_number,
                "a number in (0, 100]",
            ));
        }
        let layer = SingleLayer::new(resolution.degree, resolution.quadrature_degree);
        let reference = if resolution.clustering.is_none() && resolution.plane_clustering.is_none()
        {
            shape.surface(layer.transform())?
        } else {
            clustered_sphere(shape, &resolution)?
        };
        let membrane = Membrane::new(
            &reference,
            law,
            resolution.degree,
            resolution.dealiasing_degree,
        );
        Ok(Problem {
            membrane,
            layer,
            flow,
            capillary_number,
            reference,
        })
    }

    /// The reference surface (of degree p, or of the dealiasing degree with clustered labels).
    pub fn reference(&self) -> &Surface {
        &self.reference
    }

    /// The reference surface at degree p: the start of a transient.
    pub fn start(&self) -> Surface {
        self.reference.resized(self.transform().degree())
    }

    /// The transform of degree p.
    pub fn transform(&self) -> &SphericalTransform {
        self.layer.transform()
    }

    /// The membrane.
    pub fn membrane(&self) -> &Membrane {
        &self.membrane
    }

    /// The imposed flow.
    pub fn flow(&self) -> &LinearFlow {
        &self.flow
    }

    /// Ω.
    pub fn capillary_number(&self) -> f64 {
        self.capillary_number
    }

    /// `v = u∞(X) + (1/Ω)(1/8π)∫ G·q dA` at the material points.
    pub fn velocity(&self, surface: &Surface) -> Velocity {
        self.velocity_at(surface, self.capillary_number)
    }

    /// The velocity at another capillary number Ω (continuation in Ω).
    pub fn velocity_at(&self, surface: &Surface, capillary_number: f64) -> Velocity {
        let membrane = self.membrane.state(surface);
        let disturbance = self
            .layer
            .velocity_of_sphere_density(surface, &membrane.density);
        let points = self.transform().synthesise_many(&surface.position);
        let velocity = disturbance
            .iter()
            .zip(points)
            .map(|(u, x)| add(self.flow.velocity(x), scale(1.0 / capillary_number, *u)))
            .collect();
        Velocity { velocity, membrane }
    }

    /// The surface's rate of change `dX/dt` as an expansion of degree p.
    pub fn rate(&self, surface: &Surface) -> (Surface, Velocity) {
        let v = self.velocity(surface);
        (Surface::from_grid(self.transform(), &v.velocity), v)
    }

    /// The rate with the volume's discretisation flux removed: `Ẋ − c N`, N the degree-p
    /// expansion of the normal and c such that the quadrature's volume does not change along
    /// it ([`Surface::volume_derivative`]). The single layer has no flux, so c is the
    /// discretisation's flux error (the velocity's truncation to degree p: ~1e-5 Gd at p = 12);
    /// also returned. The velocity returned is corrected too (`v − c n` at the grid points):
    /// what the surface follows, so that its normal speed is the motion's.
    pub fn volume_preserving_rate(&self, surface: &Surface) -> (Surface, Velocity, f64) {
        let transform = self.transform();
        let (mut rate, mut v) = self.rate(surface);
        let geometry = surface.geometry(transform);
        let normals: Vec<Vec3> = geometry.points.iter().map(|p| p.normal).collect();
        let normal = Surface::from_grid(transform, &normals);
        let c = surface.volume_derivative(&rate, transform)
            / surface.volume_derivative(&normal, transform);
        for (u, n) in v.velocity.iter_mut().zip(&normals) {
            *u = sub(*u, scale(c, *n));
        }
        for (r, n) in rate.position.iter_mut().zip(&normal.position) {
            for (a, b) in r.cos.iter_mut().zip(&n.cos) {
                *a -= c * b;
            }
            for (a, b) in r.sin.iter_mut().zip(&n.sin) {
                *a -= c * b;
            }
        }
        (rate, v, c)
    }
}

impl Surface {
    /// The coefficients as one vector: for x, y, z in turn, the cos then the sin table.
    pub fn to_vector(&self) -> Vec<f64> {
        self.position
            .iter()
            .flat_map(|c| c.cos.iter().chain(&c.sin).copied())
            .collect()
    }

    /// The inverse of [`Surface::to_vector`] at degree p.
    pub fn from_vector(degree: usize, v: &[f64]) -> Self {
        let len = triangle_len(degree);
        let component = |c: usize| Coefficients {
            degree,
            cos: v[2 * c * len..(2 * c + 1) * len].to_vec(),
            sin: v[(2 * c + 1) * len..(2 * c + 2) * len].to_vec(),
        };
        Surface {
            position: [component(0), component(1), component(2)],
        }
    }
}
