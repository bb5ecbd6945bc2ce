//! What is shared by the studies of a steady branch in both discretisations: the resolution
//! study's error-bar rule ([`MeshEstimate`]), generic over what is refined (nodes or degree).

mod estimate;

pub use estimate::{MeshEstimate, ACCURACY_FLOOR};
