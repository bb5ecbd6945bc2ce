//! Complete elliptic integrals K and E for the ring kernels, in terms of the complementary
//! parameter `m₁ = 1 − m = k′²`, which the kernels compute directly (never as 1 − m).
//!
//! Convention: `K(m) = ∫₀^{π/2} (1 − m sin²φ)^{−1/2} dφ`, `E(m) = ∫₀^{π/2} (1 − m sin²φ)^{1/2} dφ`,
//! parameter `m = k²` (the `ellip` crate's convention; DLMF 19.2.8 uses the modulus k).

use crate::bim::dual::Scalar;
use std::f64::consts::PI;

/// Below this complementary parameter the expansions about m₁ = 0 are summed.
const NEAR_SINGULAR_M1: f64 = 0.1;

/// `(K, E)` at parameter `m = 1 − m1`, given `m1 ∈ (0, 1]` directly.
///
/// Near the logarithmic singularity (`m1 < 0.1`) sums the expansions about m₁ = 0
/// ([`near_singular`]), otherwise uses `ellip::ellipke(1 − m1)` (piecewise polynomials there:
/// no cancellation). For `m1 < 1e-100` (only reached at coincident points, which the quadrature
/// never samples) the asymptotic forms `K ≈ ln(4/√m1)`, `E ≈ 1` are returned.
pub fn complete_elliptic_from_m1(m1: f64) -> (f64, f64) {
    complete_elliptic_on_branch(m1, m1 < NEAR_SINGULAR_M1)
}

/// [`complete_elliptic_from_m1`] with the branch chosen by the caller (`near`: the expansions
/// about m₁ = 0, else `ellipke`), both accurate on either side of the switch: a difference
/// stencil that straddles the switch stays on one branch.
pub fn complete_elliptic_on_branch(m1: f64, near: bool) -> (f64, f64) {
    if m1 < 1e-100 {
        return ((4.0 / m1.sqrt()).ln(), 1.0);
    }
    if near && m1 < SERIES_MAX_M1 {
        near_singular(m1)
    } else if near {
        // A caller holding a stencil on this branch past the series' range (or asking for
        // it anywhere): the Bulirsch routines, accurate for every m₁.
        let kc = m1.sqrt();
        let k = ellip::cel1(kc).unwrap_or(f64::NAN);
        let e = ellip::cel2(kc, 1.0, m1).unwrap_or(f64::NAN);
        (k, e)
    } else {
        ellipke_or_nan(1.0 - m1)
    }
}

fn ellipke_or_nan(m: f64) -> (f64, f64) {
    ellip::ellipke(m).unwrap_or((f64::NAN, f64::NAN))
}

/// Terms kept of the expansions about m₁ = 0: for m₁ < [`SERIES_MAX_M1`] the first neglected
/// term is below 0.02 · 0.125¹⁶ · 2.5 ≈ 2e-16 (relative to K ≥ 2.3: 8e-17), all terms positive.
const SERIES_TERMS: usize = 16;

/// Largest m₁ at which the near branch sums the series (a little above the switch
/// [`NEAR_SINGULAR_M1`], for difference stencils that stay on the near branch); beyond it the
/// near branch takes the Bulirsch routines.
const SERIES_MAX_M1: f64 = 0.125;

/// Coefficients of the expansions about m₁ = 0 (DLMF 19.12.1–19.12.2), with
/// `L = ln(1/√m₁)`, `d_n = ψ(1 + n) − ψ(½ + n)` (`d_0 = 2 ln 2`, `d_n = d_{n−1} − 1/(n(2n − 1))`):
///
/// ```text
/// K = Σ c_n m₁ⁿ (L + d_n),                          c_n = [(½)_n / n!]²
/// E = 1 + m₁ Σ e_n m₁ⁿ (L + d_n − 1/((2n+1)(2n+2))),  e_n = ½ (½)_n (3/2)_n / (n! (n+1)!)
/// ```
///
/// Per n: `[c_n, c_n d_n, e_n, e_n (d_n − 1/((2n+1)(2n+2)))]`.
pub(crate) const SERIES: [[f64; 4]; SERIES_TERMS] = series_coefficients();

const fn series_coefficients() -> [[f64; 4]; SERIES_TERMS] {
    let mut out = [[0.0; 4]; SERIES_TERMS];
    let (mut c, mut e, mut d) = (1.0, 0.5, 2.0 * std::f64::consts::LN_2);
    let mut n = 0;
    while n < SERIES_TERMS {
        let nf = n as f64;
        if n > 0 {
            let ratio = (2.0 * nf - 1.0) / (2.0 * nf);
            c *= ratio * ratio;
            e *= (4.0 * nf * nf - 1.0) / (4.0 * nf * (nf + 1.0));
            d -= 1.0 / (nf * (2.0 * nf - 1.0));
        }
        out[n] = [
            c,
            c * d,
            e,
            e * (d - 1.0 / ((2.0 * nf + 1.0) * (2.0 * nf + 2.0))),
        ];
        n += 1;
    }
    out
}

/// The four series of [`SERIES`] at m₁ by Horner's rule: `[Σ c_n m₁ⁿ, Σ c_n d_n m₁ⁿ, …]`.
fn series_sums(m1: f64) -> [f64; 4] {
    let mut acc = [0.0; 4];
    for row in SERIES.iter().rev() {
        for (a, c) in acc.iter_mut().zip(row) {
            *a = *a * m1 + c;
        }
    }
    acc
}

/// `(K, E)` at `m = 1 − m1` for `0 < m1 < 0.125` from the expansions about m₁ = 0 (DLMF 19.12): a fixed
/// number of multiply-adds and one logarithm (the Bulirsch iterations `cel1`, `cel2` cost
/// several square roots and divisions each).
pub fn near_singular(m1: f64) -> (f64, f64) {
    let [ck, dk, ce, de] = series_sums(m1);
    let l = -0.5 * m1.ln();
    (dk + l * ck, 1.0 + m1 * (de + l * ce))
}

/// `((K, E), (c_K, c_E))` at `m = 1 − m1` for `0 < m1 < NEAR_SINGULAR_M1`: [`near_singular`]
/// and [`log_coefficients`] from one summation of the series (each equal to its own
/// function bitwise).
pub fn near_singular_with_log_coefficients(m1: f64) -> ((f64, f64), (f64, f64)) {
    debug_assert!(m1 > 1e-100 && m1 < NEAR_SINGULAR_M1);
    let [ck, dk, ce, de] = series_sums(m1);
    let l = -0.5 * m1.ln();
    ((dk + l * ck, 1.0 + m1 * (de + l * ce)), (ck, m1 * ce))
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
    if m1 < NEAR_SINGULAR_M1 {
        // The same series: (2/π)K(m₁) = Σ c_n m₁ⁿ, (2/π)[K(m₁) − E(m₁)] = m₁ Σ e_n m₁ⁿ.
        let [ck, _, ce, _] = series_sums(m1);
        return (ck, m1 * ce);
    }
    let (k1, e1) = ellipke_or_nan(m1);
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
    let (k1, e1) = ellipke_or_nan(z);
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
    fn series_about_the_singularity_agrees_with_bulirsch_and_ellipke() {
        // The expansions (DLMF 19.12) against the Bulirsch routines cel1, cel2 (an independent
        // algorithm: Landen/AGM iterations in k_c = √m₁), and their log coefficients against
        // ellipke(m₁) ((2/π)K(m₁), (2/π)[K(m₁) − E(m₁)]).
        let (mut worst, mut log_worst): (f64, f64) = (0.0, 0.0);
        for j in 0..=400 {
            let m1 = SERIES_MAX_M1 * 10f64.powf(-12.0 * j as f64 / 400.0) * (1.0 - 1e-9);
            let (k, e) = near_singular(m1);
            let kc = m1.sqrt();
            let (kb, eb) = (ellip::cel1(kc).unwrap(), ellip::cel2(kc, 1.0, m1).unwrap());
            worst = worst.max(((k - kb) / kb).abs()).max(((e - eb) / eb).abs());
            let (ck, ce) = log_coefficients(m1);
            let (k1, e1) = ellip::ellipke(m1).unwrap();
            // Absolute: ellipke's K − E cancels (K(0.1) − E(0.1) ≈ 0.08).
            log_worst = log_worst
                .max((ck - 2.0 / PI * k1).abs())
                .max((ce - 2.0 / PI * (k1 - e1)).abs());
        }
        assert!(worst < 2e-15, "{worst:e}");
        assert!(log_worst < 2e-15, "{log_worst:e}");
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
