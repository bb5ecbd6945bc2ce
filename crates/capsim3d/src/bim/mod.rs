//! The boundary integrals: the single layer of the Stokes flow on the surface, its singular
//! quadrature by rotated grids.

pub mod single_layer;
