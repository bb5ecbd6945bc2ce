//! The surface and its representation: spherical harmonics (`sht`), the surface map from the
//! labels to the positions with its differential geometry (`surface`), 3-vectors (`vector`),
//! the polygon mesh for pictures (`mesh`).

pub mod mesh;
pub mod sht;
pub mod surface;
pub mod vector;
