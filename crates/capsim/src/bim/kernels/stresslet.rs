//! The axisymmetric free-space stresslet ring kernel of the double layer, contracted with the
//! source normal.
//!
//! With target `(x₀, σ₀)`, source `(x, σ)`, `x̂ = x − x₀` and the 3-D stresslet
//! `T_ijk = −6 x̂_i x̂_j x̂_k / r⁵`, the ring kernel projects α on the target's (axial, radial)
//! directions and β (velocity), γ (normal) on the source's, with the factor σ of `dA = σ dω dl`:
//!
//! ```text
//! Q_αβγ(x₀, x) = σ ∫₀^{2π} T_ijk e_i^α(x₀) e_j^β(ω) e_k^γ(ω) dω ,
//! (double layer)_α(x₀) = (1/8π) PV∫_C Q_αβγ u_β n_γ dl
//! ```
//!
//! (n the outward normal of the source). In the frame of the target (at azimuth 0) the
//! projections are `x̂·e_x = x̂`, `x̂·e_σ(x₀) = δ − σu`, `x̂·e_σ(ω) = δ + σ₀u`,
//! `x̂·n(ω) = A + Bu`, with `δ = σ − σ₀`, `u = 1 − cos ω`, `A = x̂ n_x + δ n_σ`, `B = σ₀ n_σ`, and
//! `D = |x̂|² = ρ² + 2σσ₀u` (ρ the distance in the meridian plane). So every block is a
//! combination of the four integrals `H_k = ∫₀^{2π} u^k D^{−5/2} dω`, k = 0…3:
//!
//! ```text
//! Q_xβ n = −6σ x̂ [x̂(A H0 + B H1),  δA H0 + (δB + σ₀A) H1 + σ₀B H2]
//! Q_σβ n = −6σ [x̂(δA H0 + (δB − σA) H1 − σB H2),
//!               δ²A H0 + δ(δB − δA) H1 − (δ²B + σσ₀A) H2 − σσ₀B H3]
//! ```
//!
//! (the same as the `I_5n` forms of Pozrikidis 1992, §2.4, re-derived in the project's reference
//! notes, but without their cancellation: near the target each term here is O(1), whereas the
//! `I_5n` are O(ρ⁻⁴) and cancel to O(1)).
//!
//! With `J_p = ∫₀^{2π} D^{−p/2} dω` and `D = den (1 − m cos²(ω/2))`, `den = x̂² + (σ+σ₀)²`,
//! `m = 4σσ₀/den = 1 − m₁`, `m₁ = ρ²/den`: `J₋₁ = 4 den^{1/2} E`, `J₁ = 4 den^{−1/2} K`,
//! `J₃ = 4 den^{−3/2} E/m₁`, `J₅ = 4 den^{−5/2} [2(1+m₁)E − m₁K]/(3m₁²)` (K = K(m), E = E(m)),
//! and `u = (D − ρ²)/(2σσ₀)` turns each `H_k` into a combination of them. Collected, with
//! `P = 4 den^{−5/2}`:
//!
//! ```text
//! H0 = P [2(1+m₁)E − m₁K] / (3m₁²)
//! H1 = 2P [(1−2m₁)E + m₁K] / (3m₁m)
//! H2 = 4P [(3−m₁)K − (4−2m₁)E] / (3m²)
//! H3 = 8P [(3 + 7m₁ − 2m₁²)E − (9−m₁)m₁K] / (3m³)
//! ```
//!
//! None of them cancels as m₁ → 0 (close pairs: the leading terms are E ≈ 1 and K ≈ ln(4/√m₁)
//! with coefficients of one sign), so near the target they are as accurate as K and E; they
//! cancel as m → 0 (H3 loses a factor ≈ 1/m³), so far pairs (m₁ ≥ [`CLOSED_FORM_M1`], m ≤ 0.3)
//! use the trapezoidal rule in ω, which converges geometrically there.
//!
//! Near the target `Q·n = S + L ln|t − t₀|` along a smooth source curve, S smooth. With
//! `s = sin(ω/2)`, `β² = ρ²/(4σσ₀)`: `H_k = 4·2^k (4σσ₀)^{−5/2} ∫₀¹ s^{2k} (β² + s²)^{−5/2}
//! (1 − s²)^{−1/2} ds`; expanding `(1 − s²)^{−1/2} = Σ_j c_j s^{2j}`, `c_j = (½)_j/j!`, the
//! logarithm comes only from the `s⁻¹` term of each `s^{2n}(β² + s²)^{−5/2}` at large s/β, so the
//! coefficient of `ln β` (and of `ln|t − t₀|`, since `ln β = ln|t − t₀| + smooth`) in `H_k` is
//! `−4·2^k (4σσ₀)^{−5/2} Σ_{j ≥ 2−k} c_j binom(−5/2, k+j−2) β^{2(k+j−2)}`
//! ([`ring_stresslet_log_part`]; the series converges for β < 1).

use super::stokeslet::Block;
use crate::bim::elliptic::complete_elliptic_on_branch;
use std::f64::consts::PI;

/// Below this m₁ the closed forms in K and E give the `H_k` (checked against 40-digit
/// quadratures to 1e-13; H3 loses 5e-14 at m₁ = 0.7, 1e-12 at 0.9), above it the trapezoidal rule.
pub const CLOSED_FORM_M1: f64 = 0.7;
/// Trapezoidal intervals on [0, π] for pairs that are far (m ≤ 0.3): the Fourier coefficients of
/// `D^{−5/2} ∝ (1 − ε cos ω)^{−5/2}`, `ε = m/(2 − m)`, decay like qⁿ with
/// `q = ε/(1 + √(1 − ε²))`, and the rule with n intervals (2n on the period) is exact up to the
/// coefficient 2n − 3 (the u^k factors have degree ≤ 3): n is chosen so that q^{2n−3} < 1e-18
/// at the largest m of its band.
pub(crate) const TRAPEZOID_BANDS: [(f64, usize); 2] = [(0.1, 8), (0.3, 12)];

/// Geometry of a target/source pair with the source normal.
#[derive(Debug, Clone, Copy)]
struct Pair {
    xh: f64,
    s0: f64,
    s: f64,
    /// ρ², the squared distance in the meridian plane.
    rho2: f64,
    /// x̂² + (σ + σ₀)².
    den: f64,
}

impl Pair {
    fn new(x0: f64, s0: f64, x: f64, s: f64) -> Self {
        let xh = x - x0;
        Pair {
            xh,
            s0,
            s,
            rho2: xh * xh + (s - s0) * (s - s0),
            den: xh * xh + (s + s0) * (s + s0),
        }
    }

    /// `[H0, H1, H2, H3]` by a rule given as `(u_j, w_j)`, `u = 1 − cos ω` at its nodes on
    /// [0, π] (×2 for the full period).
    fn integrals_by(&self, rule: &[(f64, f64)]) -> [f64; 4] {
        let ss = 2.0 * self.s * self.s0;
        let mut acc = [0.0; 4];
        for &(u, w) in rule {
            let d = self.rho2 + ss * u;
            let d5 = 2.0 * w / (d * d * d.sqrt());
            acc[0] += d5;
            acc[1] += d5 * u;
            acc[2] += d5 * u * u;
            acc[3] += d5 * u * u * u;
        }
        acc
    }

    /// `[H0, H1, H2, H3]` in closed form (see the module docs), accurate while m₁ ≤
    /// [`CLOSED_FORM_M1`].
    fn integrals_closed(&self, near: bool) -> [f64; 4] {
        let m1 = self.rho2 / self.den;
        let (k, e) = complete_elliptic_on_branch(m1, near);
        let p = 4.0 / (self.den * self.den * self.den.sqrt());
        let m = 1.0 - m1;
        [
            p * (2.0 * (1.0 + m1) * e - m1 * k) / (3.0 * m1 * m1),
            2.0 * p * ((1.0 - 2.0 * m1) * e + m1 * k) / (3.0 * m1 * m),
            4.0 * p * ((3.0 - m1) * k - (4.0 - 2.0 * m1) * e) / (3.0 * m * m),
            8.0 * p * ((3.0 + 7.0 * m1 - 2.0 * m1 * m1) * e - (9.0 - m1) * m1 * k)
                / (3.0 * m * m * m),
        ]
    }

    fn integrals(&self) -> [f64; 4] {
        self.integrals_on(self.branch())
    }

    /// The branch of [`Pair::integrals`]: the closed forms and there the elliptic branch, or
    /// the trapezoidal rule.
    fn branch(&self) -> Branch {
        let m1 = self.rho2 / self.den;
        Branch {
            closed: m1 < CLOSED_FORM_M1,
            near: crate::bim::elliptic::near_branch(m1),
        }
    }

    fn integrals_on(&self, b: Branch) -> [f64; 4] {
        if b.closed {
            return self.integrals_closed(b.near);
        }
        let m = 4.0 * self.s * self.s0 / self.den;
        let band = usize::from(m > TRAPEZOID_BANDS[0].0);
        self.integrals_by(&trapezoid_rules()[band])
    }

    /// The block `Q_αβγ n_γ` from `h = [H0, H1, H2, H3]`.
    fn contract(&self, h: [f64; 4], nx: f64, ns: f64) -> Block {
        let Pair { xh, s0, s, .. } = *self;
        let d = s - s0;
        let a = xh * nx + d * ns;
        let b = s0 * ns;
        let [h0, h1, h2, h3] = h;
        let k = -6.0 * s;
        [
            [
                k * xh * xh * (a * h0 + b * h1),
                k * xh * (d * a * h0 + (d * b + s0 * a) * h1 + s0 * b * h2),
            ],
            [
                k * xh * (d * a * h0 + (d * b - s * a) * h1 - s * b * h2),
                k * (d * d * a * h0 + d * (d * b - d * a) * h1
                    - (d * d * b + s * s0 * a) * h2
                    - s * s0 * b * h3),
            ],
        ]
    }

    /// Coefficients of `ln β` in `[H0, H1, H2, H3]` (see the module docs): the series
    /// `Σ_l a_kl β^{2l}` of [`log_series`] summed until a term falls below 1e-17 of the sum.
    fn log_integrals(&self) -> [f64; 4] {
        let ss4 = 4.0 * self.s * self.s0;
        let beta2 = self.rho2 / ss4;
        let pre = 4.0 / (ss4 * ss4 * ss4.sqrt());
        let mut out = [0.0; 4];
        for (k, (o, coefficients)) in out.iter_mut().zip(log_series()).enumerate() {
            let first = k.saturating_sub(2);
            let mut power = beta2.powi(first as i32);
            let mut sum = 0.0;
            for a in &coefficients[first..] {
                let term = a * power;
                sum += term;
                if term.abs() <= 1e-17 * sum.abs() {
                    break;
                }
                power *= beta2;
            }
            *o = -pre * 2f64.powi(k as i32) * sum;
        }
        out
    }
}

/// Terms of the log coefficients' series kept at most (β < 1; the series of a pair on a
/// panel at the target stops after a few dozen).
const LOG_SERIES_TERMS: usize = 400;

/// The coefficients `a_kl = c_{l+2−k} binom(−5/2, l)` (l ≥ max(0, k − 2), zero below) of the
/// log coefficients' series `Σ_l a_kl β^{2l}` in `H_k` (module docs), computed once.
fn log_series() -> &'static [Vec<f64>; 4] {
    static SERIES: std::sync::OnceLock<[Vec<f64>; 4]> = std::sync::OnceLock::new();
    SERIES.get_or_init(|| {
        std::array::from_fn(|k| {
            let first = k.saturating_sub(2);
            let mut binom = 1.0; // binom(−5/2, l)
            let mut c = c_j(first + 2 - k);
            (0..first + LOG_SERIES_TERMS)
                .map(|l| {
                    let a = if l < first { 0.0 } else { c * binom };
                    if l >= first {
                        let j = (l + 2 - k) as f64;
                        c *= (j + 0.5) / (j + 1.0);
                    }
                    binom *= (-2.5 - l as f64) / (l as f64 + 1.0);
                    a
                })
                .collect()
        })
    })
}

/// `c_j = (½)_j / j!`, the coefficients of `(1 − s²)^{−1/2}`.
fn c_j(j: usize) -> f64 {
    (0..j).fold(1.0, |c, i| c * (i as f64 + 0.5) / (i as f64 + 1.0))
}

/// `(1 − cos ω_j, w_j)` with `1 − cos ω = 2 sin²(ω/2)` (no cancellation at small ω).
fn with_u(omega: f64, w: f64) -> (f64, f64) {
    let half = (0.5 * omega).sin();
    (2.0 * half * half, w)
}

/// The trapezoidal rules on [0, π] of the bands, as `(u_j, w_j)`, computed once.
pub(crate) fn trapezoid_rules() -> &'static [Vec<(f64, f64)>] {
    static RULES: std::sync::OnceLock<Vec<Vec<(f64, f64)>>> = std::sync::OnceLock::new();
    RULES.get_or_init(|| {
        TRAPEZOID_BANDS
            .iter()
            .map(|&(_, n)| {
                let h = PI / n as f64;
                (0..=n)
                    .map(|j| with_u(j as f64 * h, if j == 0 || j == n { 0.5 * h } else { h }))
                    .collect()
            })
            .collect()
    })
}

/// Which formula [`ring_stresslet`] uses at a pair (for difference stencils).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) struct Branch {
    closed: bool,
    near: bool,
}

/// The branch of [`ring_stresslet`] at a pair.
pub(crate) fn branch(x0: f64, s0: f64, x: f64, s: f64) -> Branch {
    Pair::new(x0, s0, x, s).branch()
}

/// [`ring_stresslet`] on the given branch.
pub(crate) fn ring_stresslet_on(
    x0: f64,
    s0: f64,
    x: f64,
    s: f64,
    n: (f64, f64),
    b: Branch,
) -> Block {
    let pair = Pair::new(x0, s0, x, s);
    pair.contract(pair.integrals_on(b), n.0, n.1)
}

/// Ring stresslet contracted with the source normal, `[[Q_xβγ n_γ], [Q_σβγ n_γ]]` (rows α, columns
/// β), at a non-coincident pair with σ₀ > 0; `(nx, ns)` the outward unit normal at the source.
/// On the axis (σ = 0) the kernel vanishes with its factor σ.
pub fn ring_stresslet(x0: f64, s0: f64, x: f64, s: f64, nx: f64, ns: f64) -> Block {
    let pair = Pair::new(x0, s0, x, s);
    pair.contract(pair.integrals(), nx, ns)
}

/// Coefficient block `L` of `ln|t − t₀|` in [`ring_stresslet`] along a smooth source curve through
/// the target: `Q·n = S + L ln|t − t₀|` with S smooth (see the module docs).
pub fn ring_stresslet_log_part(x0: f64, s0: f64, x: f64, s: f64, nx: f64, ns: f64) -> Block {
    let pair = Pair::new(x0, s0, x, s);
    pair.contract(pair.log_integrals(), nx, ns)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_trapezoid_bands_meet_the_closed_forms() {
        let top = TRAPEZOID_BANDS[TRAPEZOID_BANDS.len() - 1].0;
        assert!((top - (1.0 - CLOSED_FORM_M1)).abs() < 1e-15);
    }

    #[test]
    fn each_band_is_as_accurate_as_the_finest_rule() {
        // Pairs at the top of each band, against 256 intervals.
        let fine: Vec<(f64, f64)> = (0..=256)
            .map(|j| {
                let h = PI / 256.0;
                with_u(j as f64 * h, if j == 0 || j == 256 { 0.5 * h } else { h })
            })
            .collect();
        for (band, &(m_top, _)) in TRAPEZOID_BANDS.iter().enumerate() {
            // σ = σ₀ = 1, x̂ from m = 4/(x̂² + 4); the last band ends at m = 1 − CLOSED_FORM_M1.
            let xh = (4.0 / m_top - 4.0).sqrt();
            let pair = Pair::new(0.0, 1.0, xh, 1.0);
            let (a, b) = (
                pair.integrals_by(&trapezoid_rules()[band]),
                pair.integrals_by(&fine),
            );
            for k in 0..4 {
                assert!(
                    (a[k] - b[k]).abs() <= 1e-14 * b[k].abs(),
                    "band {band}, H{k}: {a:?} {b:?}"
                );
            }
        }
    }

    #[test]
    fn integrals_agree_with_high_precision_quadrature() {
        // H_k by adaptive quadrature at 40 digits (mpmath, split at the peak's width × 2^j and
        // at 20 points of [0, π]; equal to the closed forms evaluated at 40 digits to 1e-31), for pairs from m₁ = 1e-12 (closed forms) to 0.82 (trapezoid).
        let cases = [
            (
                (0.0, 1.0, 2e-6, 1.0),
                [
                    8.333_333_333_335_417e22,
                    83_333_333_335.004_4,
                    6.934_235_792_866_873,
                    0.999_999_999_964_578_8,
                ],
            ),
            (
                (0.0, 1.0, 3e-3, 1.0001),
                [
                    16_423_574_526.388_73,
                    36_991.138_402_432_62,
                    3.276_544_831_495_529,
                    0.999_711_456_534_236_6,
                ],
            ),
            (
                (0.1, 0.3, 0.2, 0.38),
                [
                    14_825.504_148_437_726,
                    560.074_463_231_902_5,
                    188.078_143_827_824_74,
                    187.602_635_732_078_5,
                ],
            ),
            (
                (0.0, 0.5, 0.23, 0.5),
                [
                    966.750_209_169_646,
                    54.045_932_341_871_57,
                    23.055_504_390_729_215,
                    24.551_268_392_463_47,
                ],
            ),
            (
                (0.0, 0.7, 0.9, 0.2),
                [
                    3.332_295_882_835_225_4,
                    2.470_188_292_659_310_2,
                    3.353_367_130_733_883,
                    5.329_003_239_291_247,
                ],
            ),
            (
                (0.2, 0.05, -0.3, 0.6),
                [
                    21.856_011_971_236_37,
                    19.185_376_661_929_797,
                    27.557_306_367_989_78,
                    44.964_609_350_664_35,
                ],
            ),
        ];
        for ((x0, s0, x, s), truth) in cases {
            let h = Pair::new(x0, s0, x, s).integrals();
            for k in 0..4 {
                let e = (h[k] - truth[k]).abs() / truth[k];
                assert!(e < 1e-13, "({x0}, {s0}; {x}, {s}) H{k}: {e:e}");
            }
        }
    }

    #[test]
    fn closed_forms_and_quadratures_agree_at_the_switch() {
        // σ = σ₀ = 1: m₁ = x̂²/(x̂² + 4).
        let xh = (4.0 * CLOSED_FORM_M1 / (1.0 - CLOSED_FORM_M1)).sqrt();
        let pair = Pair::new(0.0, 1.0, xh, 1.0);
        let band = TRAPEZOID_BANDS.len() - 1;
        let (a, b) = (
            pair.integrals_closed(true),
            pair.integrals_by(&trapezoid_rules()[band]),
        );
        for k in 0..4 {
            assert!(
                (a[k] - b[k]).abs() < 1e-13 * b[k].abs(),
                "H{k}: {a:?} {b:?}"
            );
        }
    }

    #[test]
    fn the_series_coefficients_are_those_of_the_expansions() {
        assert_eq!(c_j(0), 1.0);
        assert_eq!(c_j(1), 0.5);
        assert_eq!(c_j(2), 0.375);
    }
}
