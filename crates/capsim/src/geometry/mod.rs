//! Geometry of the meridian: reference shapes, differential geometry at the material points,
//! and the redistribution of drop nodes.

pub mod meridian;
pub mod redistribute;
pub mod shape;

pub use meridian::Geometry;
