//! Problems with known answers and their truths, shared by the tests, benches, `capsim validate`
//! and the report.

pub mod checks;
pub mod exact;
