//! Problems with known answers and their truths, shared by the tests, benches, `capsim validate`
//! and the report.

pub mod checks;
pub mod exact;
pub mod problems;
pub mod rigid_spheroid;

/// A reproducible pseudo-random sequence uniform on [0, 1) from `seed` (a 64-bit linear
/// congruential generator, Knuth's MMIX constants, its top 53 bits): the fixed "random" points
/// of the checks and tests.
pub fn uniform_sequence(seed: u64) -> impl FnMut() -> f64 {
    let mut state = seed;
    move || {
        state = state
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (state >> 11) as f64 / (1u64 << 53) as f64
    }
}
