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
//! `I_5n` are O(ρ⁻⁴) and cancel to O(1)). The `H_k` are computed by the trapezoidal rule in ω
//! (geometric convergence) when the pair is not close (`m₁ = ρ²/(x̂² + (σ+σ₀)²)` ≥ [`CLOSE_M1`]),
//! and by a tanh-sinh rule that resolves the peak of width ρ/σ₀ at ω = 0 otherwise.
//!
//! Near the target `Q·n = S + L ln|t − t₀|` along a smooth source curve, S smooth. With
//! `s = sin(ω/2)`, `β² = ρ²/(4σσ₀)`: `H_k = 4·2^k (4σσ₀)^{−5/2} ∫₀¹ s^{2k} (β² + s²)^{−5/2}
//! (1 − s²)^{−1/2} ds`; expanding `(1 − s²)^{−1/2} = Σ_j c_j s^{2j}`, `c_j = (½)_j/j!`, the
//! logarithm comes only from the `s⁻¹` term of each `s^{2n}(β² + s²)^{−5/2}` at large s/β, so the
//! coefficient of `ln β` (and of `ln|t − t₀|`, since `ln β = ln|t − t₀| + smooth`) in `H_k` is
//! `−4·2^k (4σσ₀)^{−5/2} Σ_{j ≥ 2−k} c_j binom(−5/2, k+j−2) β^{2(k+j−2)}`
//! ([`ring_stresslet_log_part`]; the series converges for β < 1).

use super::stokeslet::Block;
use std::f64::consts::PI;

/// Below this m₁ a pair is close: the tanh-sinh rule replaces the trapezoidal one.
pub const CLOSE_M1: f64 = 0.05;
/// Trapezoidal intervals on [0, π] for pairs that are not close, by the parameter m: the Fourier
/// coefficients of `D^{−5/2} ∝ (1 − ε cos ω)^{−5/2}`, `ε = m/(2 − m)`, decay like qⁿ with
/// `q = ε/(1 + √(1 − ε²))`, and the rule with n intervals (2n on the period) is exact up to the
/// coefficient 2n − 3 (the u^k factors have degree ≤ 3): n is chosen so that q^{2n−3} < 1e-18
/// at the largest m of its band (m ≤ 0.95 when m₁ ≥ [`CLOSE_M1`]).
const TRAPEZOID_BANDS: [(f64, usize); 6] = [
    (0.1, 8),
    (0.3, 12),
    (0.6, 20),
    (0.8, 32),
    (0.9, 36),
    (1.0, 50),
];
/// tanh-sinh rules on [0, π] for close pairs, by m₁: (largest m₁ of the band, step in the
/// transformed variable). Half-width 3.2 reaches ω ≈ 1e-16. (Checked against half the step at
/// the top and the bottom of each band to 2e-12; a step of 1/16 leaves 1e-7 at m₁ = 1e-7, a step
/// of 1/12 leaves 1.7e-9 at m₁ = 3e-3. Most close pairs have m₁ in (1e-2, 0.05]: 91 points
/// instead of 155 with one step of 1/24 down to 1e-4.)
/// Pairs closer than m₁ = 1e-10 (a sample within 1e-5 of the target) do not occur below N = 512.
const TANH_SINH_BANDS: [(f64, f64); 6] = [
    (1e-10, 1.0 / 128.0),
    (1e-8, 1.0 / 64.0),
    (1e-4, 1.0 / 40.0),
    (3e-3, 1.0 / 24.0),
    (1e-2, 1.0 / 16.0),
    (1.0, 1.0 / 14.0),
];
const TANH_SINH_HALF_WIDTH: f64 = 3.2;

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

    fn integrals(&self) -> [f64; 4] {
        if self.rho2 / self.den >= CLOSE_M1 {
            let m = 4.0 * self.s * self.s0 / self.den;
            let last = TRAPEZOID_BANDS.len() - 1;
            let band = TRAPEZOID_BANDS
                .iter()
                .position(|b| m <= b.0)
                .unwrap_or(last);
            self.integrals_by(&trapezoid_rules()[band])
        } else {
            let m1 = self.rho2 / self.den;
            let band = TANH_SINH_BANDS.len() - 1;
            let band = TANH_SINH_BANDS
                .iter()
                .position(|b| m1 <= b.0)
                .unwrap_or(band);
            self.integrals_by(&tanh_sinh_rules()[band])
        }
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

    /// Coefficients of `ln β` in `[H0, H1, H2, H3]` (see the module docs).
    fn log_integrals(&self) -> [f64; 4] {
        let ss4 = 4.0 * self.s * self.s0;
        let beta2 = self.rho2 / ss4;
        let pre = 4.0 / (ss4 * ss4 * ss4.sqrt());
        let mut out = [0.0; 4];
        for (k, o) in out.iter_mut().enumerate() {
            // Σ_{l ≥ max(0, k−2)} c_{l+2−k} binom(−5/2, l) β^{2l}, c_j advanced with l.
            let first = k.saturating_sub(2);
            let (mut binom, mut power) = (1.0, 1.0); // binom(−5/2, l), β^{2l}
            for l in 0..first {
                binom *= (-2.5 - l as f64) / (l as f64 + 1.0);
                power *= beta2;
            }
            let mut c = c_j(first + 2 - k);
            let mut sum = 0.0;
            for l in first..first + 400 {
                let term = c * binom * power;
                sum += term;
                if term.abs() <= 1e-17 * sum.abs() {
                    break;
                }
                let j = (l + 2 - k) as f64;
                c *= (j + 0.5) / (j + 1.0);
                binom *= (-2.5 - l as f64) / (l as f64 + 1.0);
                power *= beta2;
            }
            *o = -pre * 2f64.powi(k as i32) * sum;
        }
        out
    }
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
fn trapezoid_rules() -> &'static [Vec<(f64, f64)>] {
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

/// The tanh-sinh rule on [0, π] with the given step, as `(u_j, w_j)`.
fn tanh_sinh(step: f64) -> Vec<(f64, f64)> {
    let n = (TANH_SINH_HALF_WIDTH / step).ceil() as i64;
    (-n..=n)
        .map(|i| {
            let t = i as f64 * step;
            let arg = 0.5 * PI * t.sinh();
            // ω = (π/2)(1 + tanh(arg)) = π/(1 + e^{−2 arg}), without cancellation near 0.
            let omega = PI / (1.0 + (-2.0 * arg).exp());
            let sech = 1.0 / arg.cosh();
            with_u(omega, step * 0.25 * PI * PI * t.cosh() * sech * sech)
        })
        .collect()
}

/// The tanh-sinh rules of the bands, computed once.
fn tanh_sinh_rules() -> &'static [Vec<(f64, f64)>] {
    static RULES: std::sync::OnceLock<Vec<Vec<(f64, f64)>>> = std::sync::OnceLock::new();
    RULES.get_or_init(|| TANH_SINH_BANDS.iter().map(|&(_, h)| tanh_sinh(h)).collect())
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
    fn both_rules_agree_at_the_switch() {
        for (x0, s0, x, s) in [(0.0, 0.5, 0.23, 0.5), (0.1, 0.3, 0.2, 0.38)] {
            let pair = Pair::new(x0, s0, x, s);
            let m1 = pair.rho2 / pair.den;
            let trapezoid = pair.integrals_by(&trapezoid_rules()[TRAPEZOID_BANDS.len() - 1]);
            let tanh_sinh = pair.integrals_by(&tanh_sinh_rules()[2]);
            println!("m1 = {m1:.3}: {trapezoid:?} vs {tanh_sinh:?}");
            for k in 0..4 {
                assert!(
                    (trapezoid[k] - tanh_sinh[k]).abs() < 1e-13 * trapezoid[k].abs(),
                    "H{k}"
                );
            }
        }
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
            // σ = σ₀ = 1, x̂ from m = 4/(x̂² + 4) (capped at m₁ = CLOSE_M1 for the last band).
            let m = if band == TRAPEZOID_BANDS.len() - 1 {
                4.0 / (4.0 + 4.0 * CLOSE_M1 / (1.0 - CLOSE_M1))
            } else {
                m_top
            };
            let xh = (4.0 / m - 4.0).sqrt();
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
    fn each_close_band_is_as_accurate_as_the_finest_rule() {
        for (band, &(m1_top, step)) in TANH_SINH_BANDS.iter().enumerate() {
            let fine = tanh_sinh(0.5 * step);
            // At the top and the bottom of the band (band 0 is open below; pairs that close do
            // not occur at N ≤ 256).
            let bottom = if band == 0 {
                m1_top
            } else {
                TANH_SINH_BANDS[band - 1].0
            };
            for m1 in [m1_top.min(CLOSE_M1), bottom] {
                // σ = σ₀ = 1: m₁ = x̂²/(x̂² + 4).
                let xh = (4.0 * m1 / (1.0 - m1)).sqrt();
                let pair = Pair::new(0.0, 1.0, xh, 1.0);
                let a = pair.integrals_by(&tanh_sinh_rules()[band]);
                let b = pair.integrals_by(&fine);
                for k in 0..4 {
                    let e = (a[k] - b[k]).abs() / b[k].abs();
                    assert!(e <= 2e-12, "band {band}, m1 {m1:e}, H{k}: {e:e}");
                }
            }
        }
    }

    #[test]
    fn the_series_coefficients_are_those_of_the_expansions() {
        assert_eq!(c_j(0), 1.0);
        assert_eq!(c_j(1), 0.5);
        assert_eq!(c_j(2), 0.375);
    }
}
