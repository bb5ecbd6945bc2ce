//! Complete elliptic integrals K and E for the ring kernels, in terms of the complementary
//! parameter `m₁ = 1 − m = k′²`, which the kernels compute directly (never as 1 − m).
//!
//! Convention: `K(m) = ∫₀^{π/2} (1 − m sin²φ)^{−1/2} dφ`, `E(m) = ∫₀^{π/2} (1 − m sin²φ)^{1/2} dφ`,
//! parameter `m = k²` (the `ellip` crate's convention; DLMF 19.2.8 uses the modulus k).

use std::f64::consts::PI;

/// Below this complementary parameter the Bulirsch routines (taking `k_c = √m₁`) are used.
const NEAR_SINGULAR_M1: f64 = 0.1;

/// `(K, E)` at parameter `m = 1 − m1`, given `m1 ∈ (0, 1]` directly.
///
/// Near the logarithmic singularity (`m1 < 0.1`) uses `ellip::cel1(√m1)` and
/// `ellip::cel2(√m1, 1, m1)`, otherwise `ellip::ellipke(1 − m1)` (exact there: no cancellation).
/// For `m1 < 1e-100` (only reached at coincident points, which the quadrature never samples)
/// the asymptotic forms `K ≈ ln(4/√m1)`, `E ≈ 1` are returned.
pub fn complete_elliptic_from_m1(m1: f64) -> (f64, f64) {
    complete_elliptic_on_branch(m1, m1 < NEAR_SINGULAR_M1)
}

/// [`complete_elliptic_from_m1`] with the branch chosen by the caller (`near`: the Bulirsch
/// routines, else `ellipke`), both accurate on either side of the switch: a difference stencil
/// that straddles the switch stays on one branch (the two agree to 1e-13, which a step of
/// 1e-5 would turn into 1e-8 in a derivative).
pub fn complete_elliptic_on_branch(m1: f64, near: bool) -> (f64, f64) {
    if m1 < 1e-100 {
        return ((4.0 / m1.sqrt()).ln(), 1.0);
    }
    if near {
        let kc = m1.sqrt();
        let k = ellip::cel1(kc).unwrap_or_else(|_| (4.0 / kc).ln());
        let e = ellip::cel2(kc, 1.0, m1).unwrap_or(1.0);
        (k, e)
    } else {
        ellip::ellipke(1.0 - m1).unwrap_or((f64::NAN, f64::NAN))
    }
}

/// The branch [`complete_elliptic_from_m1`] takes at m1.
pub fn near_branch(m1: f64) -> bool {
    m1 < NEAR_SINGULAR_M1
}

/// Coefficients of `ln(1/√m1)` in the expansions of K and E about `m1 = 0`:
/// `K(m) = (2/π) K(m1) ln(4/√m1) + regular`, `E(m) = (2/π)[K(m1) − E(m1)] ln(4/√m1) + regular`,
/// both regular parts being power series in `m1` (DLMF 19.12.1–19.12.2 summed in closed form:
/// the log coefficients are the hypergeometric series `₂F₁(½,½;1;m1)` and its E counterpart).
pub fn log_coefficients(m1: f64) -> (f64, f64) {
    let (k1, e1) = ellip::ellipke(m1).unwrap_or((f64::NAN, f64::NAN));
    (2.0 / PI * k1, 2.0 / PI * (k1 - e1))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn parameter_convention_is_m() {
        // K(m = 1/2) = 1.854074677301372 (not K(k = 1/2) = 1.685750354812596).
        let (k, e) = complete_elliptic_from_m1(0.5);
        assert!((k - 1.854_074_677_301_372).abs() < 1e-14);
        assert!((e - 1.350_643_881_047_675_5).abs() < 1e-14);
    }

    #[test]
    fn both_branches_agree_at_switch() {
        let m1 = NEAR_SINGULAR_M1 * (1.0 - 1e-12);
        let a = complete_elliptic_from_m1(m1);
        let b = ellip::ellipke(1.0 - m1).unwrap();
        assert!((a.0 - b.0).abs() < 1e-13 && (a.1 - b.1).abs() < 1e-13);
    }

    #[test]
    fn legendre_relation_near_singularity() {
        // E K' + E' K − K K' = π/2 (DLMF 19.7.1) with K' = K(m1) — tests the small-m1 branch.
        for &m1 in &[1e-3, 1e-6, 1e-9, 1e-12] {
            let (k, e) = complete_elliptic_from_m1(m1);
            let (kp, ep) = ellip::ellipke(m1).unwrap();
            let lhs = e * kp + ep * k - k * kp;
            assert!((lhs - PI / 2.0).abs() < 1e-13, "m1 = {m1}: {lhs}");
        }
    }

    #[test]
    fn log_split_leaves_regular_part() {
        // K − (2/π)K(m1) ln(4/√m1) → 0 and E − ... → 1 as m1 → 0 (DLMF 19.12.1).
        let m1: f64 = 1e-10;
        let (k, e) = complete_elliptic_from_m1(m1);
        let (ck, ce) = log_coefficients(m1);
        let l = (4.0 / m1.sqrt()).ln();
        assert!((k - ck * l).abs() < 1e-8);
        assert!((e - ce * l - 1.0).abs() < 1e-8);
    }
}
