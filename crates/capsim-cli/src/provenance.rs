//! Where a result comes from: the front door's record (`capsim_front::records::provenance`).

pub use capsim_front::records::provenance::Provenance;
