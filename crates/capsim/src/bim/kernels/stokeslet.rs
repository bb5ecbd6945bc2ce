//! The axisymmetric free-space Stokeslet ring kernel (single layer).
//!
//! With field (target) point `(x₀, σ₀)` and source point `(x, σ)` in the meridian half-plane,
//! `x̂ = x − x₀`, the kernel is the 3-D Stokeslet `G_ij = δ_ij/|r| + r_i r_j/|r|³` integrated over
//! the source ring, including the factor σ of `dA = σ dω dl`, projected on (axial, radial) at the
//! target (α) and at the source (β):
//!
//! ```text
//! M_αβ(x₀, x) = σ ∫₀^{2π} [δ/r + r r/r³]_αβ dω ,     u_α(x₀) = (1/8πμ) ∫_C M_αβ g_β dl
//! ```
//!
//! (g the force per unit area exerted on the fluid). Closed forms (Pozrikidis 1992, *Boundary
//! Integral and Singularity Methods*, §2.4; re-derived in `reference/physics.md` §5.1), with
//! `k² = m = 4σσ₀/(x̂² + (σ+σ₀)²)` (parameter convention m = k²), `m₁ = r̂²/(x̂² + (σ+σ₀)²)`,
//! `r̂² = x̂² + (σ−σ₀)²`, `F = K(m)`, `E = E(m)`:
//!
//! ```text
//! M_xx = 2k (σ/σ₀)^{1/2} [F + x̂² E / r̂²]
//! M_xσ = k x̂ (σσ₀)^{−1/2} [F − (x̂² + σ₀² − σ²) E / r̂²]
//! M_σx = −k x̂ σ^{1/2} σ₀^{−3/2} [F − (x̂² + σ² − σ₀²) E / r̂²]
//! M_σσ = k σ^{−1/2} σ₀^{−3/2} [(2x̂² + σ₀² + σ²) F − (2x̂⁴ + 3x̂²(σ₀²+σ²) + (σ₀²−σ²)²) E / r̂²]
//! ```
//!
//! The closed forms cancel badly when m is small (far pairs, targets near the axis); there the
//! azimuthal integrals `I_mn = ∫₀^{2π} cos^n ω / D^{m/2} dω`, `D = x̂² + σ² + σ₀² − 2σσ₀ cos ω`,
//! are summed by the trapezoidal rule, which converges geometrically (ratio ≈ m/4 per term).
//! On the axis (σ₀ = 0) the exact limit `M_xx = 2πσ(1/r̂ + x̂²/r̂³)`, `M_xσ = 2πσ²x̂/r̂³`,
//! `M_σx = M_σσ = 0` holds.
//!
//! Near the singularity `M = S + L ln(m₁)/(-2)·…` splits into a regular part and a part
//! proportional to the logarithm; [`ring_stokeslet_log_part`] gives the coefficient matrix of
//! `ln|t − t₀|` in a parametrisation where `m₁ ∝ (t − t₀)²`.

use crate::bim::dual::{Dual3, Scalar};
use crate::bim::elliptic::{
    complete_elliptic_scalar, log_coefficients, log_coefficients_scalar, near_branch,
    near_singular_with_log_coefficients,
};
use std::f64::consts::PI;

/// A 2×2 kernel block, `[[M_xx, M_xσ], [M_σx, M_σσ]]`.
pub type Block = [[f64; 2]; 2];

/// Below this parameter m the azimuthal trapezoidal rule replaces the closed forms.
pub(crate) const SMALL_M: f64 = 0.1;
/// Trapezoidal intervals on [0, π] for small m: the integrands' Fourier coefficients decay like
/// qⁿ with q = ε/(1 + √(1 − ε²)), ε = m/(2 − m) < 0.053, so the error is ≈ q^{16} < 1e-25.
pub(crate) const AZIMUTHAL_INTERVALS: usize = 8;

/// Trapezoidal weights and cos ω at ω_j = jπ/n, j = 0..=n.
pub(crate) const AZIMUTHAL_RULE: [(f64, f64); AZIMUTHAL_INTERVALS + 1] = [
    (0.5, 1.0),
    (1.0, 0.923_879_532_511_286_7),
    (1.0, std::f64::consts::FRAC_1_SQRT_2),
    (1.0, 0.382_683_432_365_089_8),
    (1.0, 0.0),
    (1.0, -0.382_683_432_365_089_8),
    (1.0, -std::f64::consts::FRAC_1_SQRT_2),
    (1.0, -0.923_879_532_511_286_7),
    (0.5, -1.0),
];

/// Geometric invariants of a target/source pair (values, or values with derivatives).
struct Pair<T> {
    xh: T,
    s0: T,
    s: T,
    rh2: T,
    den: T,
}

impl<T: Scalar> Pair<T> {
    /// The pair at x̂ = x − x₀, σ₀, σ.
    fn from_offset(xh: T, s0: T, s: T) -> Self {
        let rh2 = xh * xh + (s - s0) * (s - s0);
        let den = xh * xh + (s + s0) * (s + s0);
        Pair {
            xh,
            s0,
            s,
            rh2,
            den,
        }
    }

    /// Coefficient matrices (A_F, A_E) with M = A_F F + A_E E.
    fn coefficients(&self) -> ([[T; 2]; 2], [[T; 2]; 2]) {
        let Pair {
            xh,
            s0,
            s,
            rh2,
            den,
        } = *self;
        let sq = den.sqrt();
        let xh2 = xh * xh;
        let (s02, s2) = (s0 * s0, s * s);
        let cxx = (s * 4.0) / sq; // 2k (σ/σ₀)^{1/2}
        let cxs = T::constant(2.0) / sq * xh; // k x̂ (σσ₀)^{-1/2}
        let csx = (s * -2.0) / (s0 * sq) * xh; // −k x̂ σ^{1/2} σ₀^{-3/2}
        let css = T::constant(2.0) / (s0 * sq); // k σ^{-1/2} σ₀^{-3/2}
        let af = [[cxx, cxs], [csx, css * (xh2 * 2.0 + s02 + s2)]];
        let d = s02 - s2;
        let ae = [
            [cxx * xh2 / rh2, -cxs * (xh2 + s02 - s2) / rh2],
            [
                -csx * (xh2 + s2 - s02) / rh2,
                -css * ((xh2 * 2.0) * xh2 + (xh2 * 3.0) * (s02 + s2) + d * d) / rh2,
            ],
        ];
        (af, ae)
    }

    /// Kernel from the azimuthal integrals I_mn summed by the trapezoidal rule.
    fn by_azimuthal_quadrature(&self) -> [[T; 2]; 2] {
        let Pair { xh, s0, s, .. } = *self;
        let p = xh * xh + s * s + s0 * s0;
        let zero = T::constant(0.0);
        let (mut i10, mut i11, mut i30, mut i31, mut i32) = (zero, zero, zero, zero, zero);
        let n = AZIMUTHAL_INTERVALS;
        for &(w, c) in &AZIMUTHAL_RULE {
            let d = p - s * 2.0 * s0 * c;
            let d1 = T::constant(1.0) / d.sqrt();
            let d3 = d1 / d;
            i10 = i10 + d1 * w;
            i11 = i11 + d1 * (w * c);
            i30 = i30 + d3 * w;
            i31 = i31 + d3 * (w * c);
            i32 = i32 + d3 * (w * c * c);
        }
        // ∫₀^{2π} = 2 ∫₀^π, trapezoid step π/n.
        let h = 2.0 * PI / n as f64;
        let (i10, i11, i30, i31, i32) = (i10 * h, i11 * h, i30 * h, i31 * h, i32 * h);
        [
            [s * (i10 + xh * xh * i30), s * xh * (s * i30 - s0 * i31)],
            [
                s * xh * (s * i31 - s0 * i30),
                s * (i11 + (s * s + s0 * s0) * i31 - s * s0 * (i30 + i32)),
            ],
        ]
    }

    /// The closed form (σ, σ₀ > 0) with the elliptic integrals on the branch `near`.
    fn closed_form(&self, near: bool) -> [[T; 2]; 2] {
        let (f, e) = complete_elliptic_scalar(self.rh2 / self.den, near);
        let (af, ae) = self.coefficients();
        combine(&af, &ae, f, e)
    }
}

impl Pair<f64> {
    fn new(x0: f64, s0: f64, x: f64, s: f64) -> Self {
        Pair::from_offset(x - x0, s0, s)
    }
}

fn combine<T: Scalar>(af: &[[T; 2]; 2], ae: &[[T; 2]; 2], f: T, e: T) -> [[T; 2]; 2] {
    let mut m = [[T::constant(0.0); 2]; 2];
    for a in 0..2 {
        for b in 0..2 {
            m[a][b] = af[a][b] * f + ae[a][b] * e;
        }
    }
    m
}

/// `[∂/∂x̂, ∂/∂σ₀, ∂/∂σ]` of the ring Stokeslet `M(x₀ = 0, σ₀; x̂, σ)` at a pair with σ, σ₀ > 0
/// (of its log coefficient [`ring_stokeslet_log_part`] when `log`), by forward-mode
/// differentiation of the same formulas ([`crate::bim::dual`]).
pub(crate) fn ring_stokeslet_gradient(log: bool, xh: f64, s0: f64, s: f64) -> [Block; 3] {
    let pair = Pair::from_offset(
        Dual3::variable(xh, 0),
        Dual3::variable(s0, 1),
        Dual3::variable(s, 2),
    );
    let m = if log {
        let (ck, ce) = log_coefficients_scalar(pair.rh2 / pair.den);
        let (af, ae) = pair.coefficients();
        combine(&af, &ae, -ck, -ce)
    } else if (s * s0 * 4.0) / pair.den.v < SMALL_M {
        pair.by_azimuthal_quadrature()
    } else {
        pair.closed_form(near_branch(pair.rh2.v / pair.den.v))
    };
    let mut out = [[[0.0; 2]; 2]; 3];
    for (k, o) in out.iter_mut().enumerate() {
        for a in 0..2 {
            for b in 0..2 {
                o[a][b] = m[a][b].d[k];
            }
        }
    }
    out
}

/// Ring Stokeslet `M_αβ(x₀, σ₀; x, σ)` (see the module docs), for any pair with `σ ≥ 0`,
/// `σ₀ ≥ 0` that is not coincident. Exact axis limit when `σ₀ = 0`.
pub fn ring_stokeslet(x0: f64, s0: f64, x: f64, s: f64) -> Block {
    let pair = Pair::new(x0, s0, x, s);
    if s0 == 0.0 || s == 0.0 {
        let r = pair.rh2.sqrt();
        let r3 = r * pair.rh2;
        let xh = pair.xh;
        let axial = if s0 == 0.0 {
            [
                2.0 * PI * s * (1.0 / r + xh * xh / r3),
                2.0 * PI * s * s * xh / r3,
            ]
        } else {
            [0.0, 0.0]
        };
        return [axial, [0.0, 0.0]];
    }
    let m = 4.0 * s * s0 / pair.den;
    if m < SMALL_M {
        return pair.by_azimuthal_quadrature();
    }
    pair.closed_form(near_branch(pair.rh2 / pair.den))
}

/// Coefficient block `L` of `ln|t − t₀|` in `M` along a smooth parametrised source curve
/// through the target (`m₁ ∝ (t − t₀)²` there): `M = S + L ln|t − t₀|` with S smooth.
///
/// From `K = (2/π)K(m₁) ln(4/√m₁) + …`, `E = (2/π)[K(m₁) − E(m₁)] ln(4/√m₁) + …` and
/// `ln(4/√m₁) = −ln|t − t₀| + smooth`: `L = −A_F (2/π)K(m₁) − A_E (2/π)[K(m₁) − E(m₁)]`.
/// At coincidence `L_xx = L_σσ = −2`, `L_xσ = L_σx = 0`.
pub fn ring_stokeslet_log_part(x0: f64, s0: f64, x: f64, s: f64) -> Block {
    let pair = Pair::new(x0, s0, x, s);
    let m1 = pair.rh2 / pair.den;
    let (ck, ce) = log_coefficients(m1);
    let (af, ae) = pair.coefficients();
    combine(&af, &ae, -ck, -ce)
}

/// [`ring_stokeslet`] and [`ring_stokeslet_log_part`] at the same pair: the pair's invariants,
/// the coefficient matrices and, on the branch near the singularity, the series of the
/// elliptic integrals computed once for both (each block equal to its own function's bitwise).
pub fn ring_stokeslet_with_log_part(x0: f64, s0: f64, x: f64, s: f64) -> (Block, Block) {
    let pair = Pair::new(x0, s0, x, s);
    let m1 = pair.rh2 / pair.den;
    let near = near_branch(m1) && m1 > 1e-100;
    if s0 == 0.0 || s == 0.0 || 4.0 * s * s0 / pair.den < SMALL_M || !near {
        return (
            ring_stokeslet(x0, s0, x, s),
            ring_stokeslet_log_part(x0, s0, x, s),
        );
    }
    let ((f, e), (ck, ce)) = near_singular_with_log_coefficients(m1);
    let (af, ae) = pair.coefficients();
    (combine(&af, &ae, f, e), combine(&af, &ae, -ck, -ce))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn azimuthal_rule_table_is_cos_of_nodes() {
        for (j, &(_, c)) in AZIMUTHAL_RULE.iter().enumerate() {
            assert!((c - (PI * j as f64 / AZIMUTHAL_INTERVALS as f64).cos()).abs() < 1e-15);
        }
    }

    /// The forward-mode gradient against fourth-order central differences of the kernel (and
    /// of its log coefficient) at pairs on each branch: the azimuthal quadrature (m < 0.1), the
    /// closed form far (m₁ ≥ 0.1) and near (m₁ < 0.1) the singularity (reached 1.3e-11).
    #[test]
    fn gradient_agrees_with_differences_of_the_kernel() {
        let pairs = [
            (0.0, 0.2, 1.2, 0.3, false),   // m = 0.1: quadrature side
            (0.0, 0.8, 0.5, 0.6, false),   // closed form, m₁ = 0.13
            (0.0, 0.8, 0.05, 0.78, false), // near the singularity, m₁ = 1.4e-3
            (0.0, 0.8, 0.05, 0.78, true),  // the log coefficient there
            (0.0, 0.1, 0.3, 0.9, true),
        ];
        for (x0, s0, x, s, log) in pairs {
            let k = |xh: f64, s0: f64, s: f64| {
                if log {
                    ring_stokeslet_log_part(0.0, s0, xh, s)
                } else {
                    ring_stokeslet(0.0, s0, xh, s)
                }
            };
            let g = ring_stokeslet_gradient(log, x - x0, s0, s);
            let at = [x - x0, s0, s];
            let rho = (x - x0).hypot(s - s0);
            for (d, gd) in g.iter().enumerate() {
                let h = 1e-3 * rho.min(s0).min(s);
                let shifted = |t: f64| {
                    let mut p = at;
                    p[d] += t;
                    k(p[0], p[1], p[2])
                };
                let (p1, n1, p2, n2) =
                    (shifted(h), shifted(-h), shifted(2.0 * h), shifted(-2.0 * h));
                for a in 0..2 {
                    for b in 0..2 {
                        let fd = (8.0 * (p1[a][b] - n1[a][b]) - (p2[a][b] - n2[a][b])) / (12.0 * h);
                        let scale = 1.0 + gd[a][b].abs();
                        assert!(
                            (gd[a][b] - fd).abs() < 1e-10 * scale,
                            "pair ({x0}, {s0}, {x}, {s}) log {log}, d{d}, [{a}][{b}]: {} vs {fd}",
                            gd[a][b]
                        );
                    }
                }
            }
        }
    }

    #[test]
    fn switch_between_closed_form_and_quadrature_is_seamless() {
        // A pair with m just above the switch, evaluated both ways.
        let pair = Pair::new(0.0, 0.2, 1.2, 0.3);
        let m = 4.0 * pair.s * pair.s0 / pair.den;
        assert!(m > SMALL_M && m < 0.2, "m = {m}");
        let q = pair.by_azimuthal_quadrature();
        let c = ring_stokeslet(0.0, 0.2, 1.2, 0.3);
        for a in 0..2 {
            for b in 0..2 {
                assert!((q[a][b] - c[a][b]).abs() < 1e-13 * (1.0 + c[a][b].abs()));
            }
        }
    }
}
