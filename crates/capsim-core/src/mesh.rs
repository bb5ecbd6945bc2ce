//! A polygon mesh with named point fields: what a visualisation program draws (ParaView,
//! through `capsim-io`'s VTK files), built by either discretisation (the revolved meridian,
//! the triangulated spherical-harmonic surface).

/// A polygon mesh with named point fields.
#[derive(Debug, Clone, PartialEq)]
pub struct PolygonMesh {
    /// Point coordinates (x along the axis of symmetry of an axisymmetric shape).
    pub points: Vec<[f64; 3]>,
    /// Faces as lists of point indices, counter-clockwise seen from outside.
    pub faces: Vec<Vec<usize>>,
    /// Point fields: name (with its symbol and convention) and one value per point.
    pub fields: Vec<(&'static str, Vec<f64>)>,
}
