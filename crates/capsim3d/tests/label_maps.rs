//! The label maps against closed forms: clustering toward an axis's ends or toward a plane
//! moves labels on the unit sphere only (the reference surface keeps the sphere's area 4π and
//! volume 4π/3), keeps the fixed sets (the axis's ends; the plane's great circle and the
//! normal's ends) and refines them by the stated factors, 1/(1 − α) at the ends and 1/(1 − β)
//! across the plane, from g(θ) = θ ∓ (a/2) sin 2θ.

use capsim::membrane::Mooney;
use capsim3d::capsule::{Clustering, Problem, ReferenceShape, Resolution};
use capsim3d::flow::LinearFlow;
use capsim3d::sht::SphericalTransform;
use std::f64::consts::PI;

fn unit(v: [f64; 3]) -> [f64; 3] {
    let n = (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt();
    v.map(|c| c / n)
}

fn distance(a: [f64; 3], b: [f64; 3]) -> f64 {
    ((a[0] - b[0]).powi(2) + (a[1] - b[1]).powi(2) + (a[2] - b[2]).powi(2)).sqrt()
}

#[test]
fn the_plane_clustering_keeps_its_circle_and_refines_across_it() {
    let beta = 0.4;
    let c = Clustering {
        axis: [0.0, 2.0, 0.0],
        alpha: beta,
    };
    // The plane y = 0's great circle and the normal's ends stay where they are.
    for k in 0..12 {
        let phi = 2.0 * PI * k as f64 / 12.0;
        let on_circle = [phi.cos(), 0.0, phi.sin()];
        assert!(distance(c.map_toward_plane(on_circle), on_circle) < 1e-15);
    }
    for end in [[0.0, 1.0, 0.0], [0.0, -1.0, 0.0]] {
        assert!(distance(c.map_toward_plane(end), end) < 1e-15);
    }
    // A label at latitude δ above the plane lands at latitude δ − (β/2) sin 2δ ≈ (1 − β)δ,
    // on the sphere and at the same azimuth about the normal.
    for delta in [1e-4_f64, 0.3, 1.2] {
        let label = [delta.cos(), delta.sin(), 0.0];
        let image = c.map_toward_plane(label);
        let expected = delta - 0.5 * beta * (2.0 * delta).sin();
        assert!((image[1].asin() - expected).abs() < 1e-14, "δ = {delta}");
        assert!(image[2].abs() < 1e-15 && image[0] > 0.0);
        assert!((distance(image, [0.0; 3]) - 1.0).abs() < 1e-15);
    }
    // The clustering toward the ends of the same axis is the inverse direction of the map.
    let end_map = Clustering {
        axis: [0.0, 1.0, 0.0],
        alpha: beta,
    };
    let label = unit([0.3, 0.9, 0.2]);
    let theta = label[1].acos();
    let image = end_map.map(label);
    assert!((image[1].acos() - (theta - 0.5 * beta * (2.0 * theta).sin())).abs() < 1e-14);
}

#[test]
fn clustered_labels_describe_the_unit_sphere() {
    // Both maps at once, the plane's normal lying across the ends' axis (planar extension's
    // labels): the reference surface, expanded at the dealiasing degree, is still the unit
    // sphere. The maps are analytic, not band-limited: measured at p = 12 (expanded at
    // degree 24), area −4.1e-14, volume −1.2e-14 (the quadrature integrates the truncation's
    // error away), the radius off by up to 2.4e-10 between the grid points.
    let mut resolution = Resolution::new(12);
    resolution.clustering = Some(Clustering {
        axis: [1.0, 0.0, 0.0],
        alpha: 0.3,
    });
    resolution.plane_clustering = Some(Clustering {
        axis: [0.0, 1.0, 0.0],
        alpha: 0.5,
    });
    let capsule = Problem::new(
        ReferenceShape::Sphere,
        Box::new(Mooney::new(1.0).unwrap()),
        LinearFlow::planar_extension(),
        0.05,
        resolution,
    )
    .unwrap();
    // Sampled on a finer grid than the expansion's (degree 36 against 24).
    let geometry = capsule.reference().geometry(&SphericalTransform::new(36));
    let (area, volume) = (geometry.area(), geometry.volume());
    let off_sphere = geometry
        .points
        .iter()
        .map(|p| (distance(p.position, [0.0; 3]) - 1.0).abs())
        .fold(0.0, f64::max);
    eprintln!(
        "area − 4π = {:e}, volume − 4π/3 = {:e}, max ||X| − 1| = {off_sphere:e}",
        area - 4.0 * PI,
        volume - 4.0 * PI / 3.0
    );
    assert!((area - 4.0 * PI).abs() < 5e-13);
    assert!((volume - 4.0 * PI / 3.0).abs() < 5e-13);
    assert!(off_sphere < 2.5e-9);
}
