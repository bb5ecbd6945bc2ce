//! Complete elliptic integrals K and E for the ring kernels, in terms of the complementary
//! parameter `m₁ = 1 − m = k′²`, which the kernels compute directly (never as 1 − m).
//!
//! Convention: `K(m) = ∫₀^{π/2} (1 − m sin²φ)^{−1/2} dφ`, `E(m) = ∫₀^{π/2} (1 − m sin²φ)^{1/2} dφ`,
//! parameter `m = k²` (the `ellip` crate's convention; DLMF 19.2.8 uses the modulus k).

use crate::bim::dual::Scalar;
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

/// [`complete_elliptic_on_branch`] for an m1 carrying derivatives: by the chain rule with
/// `dK/dm = (E − m₁K)/(2m m₁)`, `dE/dm = (E − K)/(2m)` (DLMF 19.4.1), `dm = −dm₁`. Used on the
/// closed-form branch only, where m ≥ 0.1 (the form in m₁ keeps its digits as m₁ → 0).
pub fn complete_elliptic_scalar<T: Scalar>(m1: T, near: bool) -> (T, T) {
    let z = m1.value();
    let (k, e) = complete_elliptic_on_branch(z, near);
    if !T::DERIVATIVES {
        return (T::constant(k), T::constant(e));
    }
    let (dk_dm, de_dm) = elliptic_derivatives(1.0 - z, z, k, e);
    (m1.chain(k, -dk_dm), m1.chain(e, -de_dm))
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

/// Below this parameter the derivatives of K and E come from their power series (the closed
/// forms cancel like 1/m).
const SERIES_M: f64 = 0.01;

/// `(dK/dm, dE/dm)` at the parameter m ∈ [0, 1) (DLMF 19.4.1; for m < [`SERIES_M`] the
/// derivatives of the series `K = (π/2) Σ c_n mⁿ`, `E = (π/2) Σ c_n mⁿ/(1 − 2n)`,
/// `c_n = c_{n−1} ((2n − 1)/(2n))²`, DLMF 19.5.1–19.5.2, twelve terms: error below 1e-24).
/// `m1` is 1 − m, given separately so that it keeps its digits as m → 1.
fn elliptic_derivatives(m: f64, m1: f64, k: f64, e: f64) -> (f64, f64) {
    if m >= SERIES_M {
        return ((e - m1 * k) / (2.0 * m * m1), (e - k) / (2.0 * m));
    }
    let (mut c, mut power, mut dk, mut de) = (1.0, 1.0, 0.0, 0.0);
    for n in 1..=12 {
        let nf = n as f64;
        c *= ((2.0 * nf - 1.0) / (2.0 * nf)).powi(2);
        dk += nf * c * power;
        de += nf * c * power / (1.0 - 2.0 * nf);
        power *= m;
    }
    (PI / 2.0 * dk, PI / 2.0 * de)
}

/// [`log_coefficients`] for an m1 carrying derivatives.
pub fn log_coefficients_scalar<T: Scalar>(m1: T) -> (T, T) {
    let z = m1.value();
    let (k1, e1) = ellip::ellipke(z).unwrap_or((f64::NAN, f64::NAN));
    let (dk, de) = elliptic_derivatives(z, 1.0 - z, k1, e1);
    (
        m1.chain(2.0 / PI * k1, 2.0 / PI * dk),
        m1.chain(2.0 / PI * (k1 - e1), 2.0 / PI * (dk - de)),
    )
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
    fn derivatives_agree_with_the_series_at_the_switch_and_with_differences() {
        // Both sides of SERIES_M, and a central difference of ellipke away from it.
        let at = |m: f64| {
            let (k, e) = ellip::ellipke(m).unwrap();
            elliptic_derivatives(m, 1.0 - m, k, e)
        };
        let (a, b) = (at(SERIES_M * (1.0 - 1e-12)), at(SERIES_M));
        assert!(
            (a.0 - b.0).abs() < 1e-12 && (a.1 - b.1).abs() < 1e-12,
            "{a:?} {b:?}"
        );
        // dK/dm = π/8, dE/dm = −π/8 at m = 0.
        let z = at(0.0);
        assert!((z.0 - PI / 8.0).abs() < 1e-16 && (z.1 + PI / 8.0).abs() < 1e-16);
        // Fourth-order central differences with h = 2e-3 (1 − m) (truncation ≈ h⁴ f⁽⁵⁾/30,
        // f⁽⁵⁾ ∝ (1 − m)⁻⁵ near m = 1).
        for m in [0.05, 0.3, 0.7, 0.9, 0.99] {
            let h = 2e-3 * (1.0 - m);
            let f = |d: f64| ellip::ellipke(m + d).unwrap();
            let diff = |g: fn((f64, f64)) -> f64| {
                (8.0 * (g(f(h)) - g(f(-h))) - (g(f(2.0 * h)) - g(f(-2.0 * h)))) / (12.0 * h)
            };
            let d = at(m);
            let (dk, de) = (diff(|p| p.0), diff(|p| p.1));
            assert!((d.0 - dk).abs() < 1e-10 * d.0.abs(), "K' at {m}");
            assert!((d.1 - de).abs() < 1e-10 * d.1.abs(), "E' at {m}");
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
