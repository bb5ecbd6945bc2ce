//! A display mesh of the surface (for ParaView, as capsim's revolved meridian) and its planar
//! sections (for figures).

use crate::geometry::sht::SphericalTransform;
use crate::geometry::surface::Surface;
use crate::geometry::vector::Vec3;

/// The grid points of `transform` (degree ≥ p samples finely) plus the two label poles, quads
/// between latitudes and triangle fans at the poles, outward-oriented; `fields` are values at
/// the grid points, each extended to a pole by the mean of its nearest latitude.
pub fn surface_mesh(
    surface: &Surface,
    transform: &SphericalTransform,
    fields: Vec<(&'static str, Vec<f64>)>,
) -> capsim_core::mesh::PolygonMesh {
    let grid = transform.grid();
    let (n_theta, n_phi) = (grid.n_theta(), grid.n_phi());
    let mut points = transform.synthesise_many(&surface.position);
    let north = points.len();
    points.push(surface.point(0.0, 0.0));
    points.push(surface.point(std::f64::consts::PI, 0.0));
    let south = north + 1;
    let at = |i: usize, j: usize| i * n_phi + j % n_phi;
    let mut faces = Vec::with_capacity(n_theta * n_phi + n_phi);
    for j in 0..n_phi {
        faces.push(vec![north, at(0, j), at(0, j + 1)]);
        faces.push(vec![south, at(n_theta - 1, j + 1), at(n_theta - 1, j)]);
        for i in 0..n_theta - 1 {
            faces.push(vec![at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1)]);
        }
    }
    let fields = fields
        .into_iter()
        .map(|(name, mut values)| {
            let ring =
                |i: usize| values[i * n_phi..(i + 1) * n_phi].iter().sum::<f64>() / n_phi as f64;
            let (top, bottom) = (ring(0), ring(n_theta - 1));
            values.extend([top, bottom]);
            (name, values)
        })
        .collect();
    capsim_core::mesh::PolygonMesh {
        points,
        faces,
        fields,
    }
}

/// The section of a mesh by the plane `x_axis = 0` (axis 0, 1 or 2): the crossings of its
/// edges, ordered by angle about their centroid (a star-shaped section), closed, as 2D points
/// in the two remaining coordinates (in order).
pub fn section(mesh: &capsim_core::mesh::PolygonMesh, axis: usize) -> Vec<(f64, f64)> {
    let (u, v) = match axis {
        0 => (1, 2),
        1 => (0, 2),
        _ => (0, 1),
    };
    let mut crossings: Vec<Vec3> = Vec::new();
    for face in &mesh.faces {
        for k in 0..face.len() {
            let (a, b) = (
                mesh.points[face[k]],
                mesh.points[face[(k + 1) % face.len()]],
            );
            if (a[axis] < 0.0) != (b[axis] < 0.0) {
                let f = a[axis] / (a[axis] - b[axis]);
                crossings.push([0, 1, 2].map(|c| a[c] + f * (b[c] - a[c])));
            }
        }
    }
    if crossings.is_empty() {
        return vec![];
    }
    let n = crossings.len() as f64;
    let (cu, cv) = (
        crossings.iter().map(|p| p[u]).sum::<f64>() / n,
        crossings.iter().map(|p| p[v]).sum::<f64>() / n,
    );
    let mut points: Vec<(f64, f64)> = crossings.iter().map(|p| (p[u], p[v])).collect();
    points.sort_by(|a, b| {
        (a.1 - cv)
            .atan2(a.0 - cu)
            .total_cmp(&(b.1 - cv).atan2(b.0 - cu))
    });
    points.dedup_by(|a, b| (a.0 - b.0).abs() < 1e-12 && (a.1 - b.1).abs() < 1e-12);
    points.push(points[0]);
    points
}
