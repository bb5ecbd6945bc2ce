//! Fully normalised associated Legendre functions and their θ-derivatives.
//!
//! `P̄ₙᵐ(x) = √((2n+1)/2 · (n−m)!/(n+m)!) Pₙᵐ(x)`, without the Condon–Shortley phase, so that
//! `∫₋₁¹ P̄ₙᵐ P̄ₙ'ᵐ dx = δₙₙ'`. With `x = cos θ` the real spherical harmonics of this crate are
//! `P̄ₙᵐ(cos θ) cos mφ` and `P̄ₙᵐ(cos θ) sin mφ`.

/// Index of `(n, m)`, `0 ≤ m ≤ n`, in a triangular table: `n(n+1)/2 + m`.
pub fn triangle_index(n: usize, m: usize) -> usize {
    n * (n + 1) / 2 + m
}

/// Length of a triangular table up to degree `p`: `(p+1)(p+2)/2`.
pub fn triangle_len(p: usize) -> usize {
    (p + 1) * (p + 2) / 2
}

/// `P̄ₙᵐ(cos θ)` for `0 ≤ m ≤ n ≤ p` at `x = cos θ`, `s = sin θ ≥ 0`, in [`triangle_index`]
/// order, by the standard stable recurrences:
/// `P̄₀⁰ = 1/√2`, `P̄ₘᵐ = √((2m+1)/(2m)) s P̄ₘ₋₁ᵐ⁻¹`, `P̄ₘ₊₁ᵐ = √(2m+3) x P̄ₘᵐ`,
/// `P̄ₙᵐ = aₙₘ (x P̄ₙ₋₁ᵐ − bₙₘ P̄ₙ₋₂ᵐ)`, `aₙₘ = √((4n²−1)/(n²−m²))`,
/// `bₙₘ = √(((n−1)²−m²)/(4(n−1)²−1))`.
pub fn normalized_legendre(p: usize, x: f64, s: f64) -> Vec<f64> {
    let mut table = vec![0.0; triangle_len(p)];
    fill_normalized_legendre(p, x, s, &mut table);
    table
}

/// [`normalized_legendre`] into a caller's buffer of length [`triangle_len`]`(p)`.
pub fn fill_normalized_legendre(p: usize, x: f64, s: f64, table: &mut [f64]) {
    let mut diagonal = std::f64::consts::FRAC_1_SQRT_2;
    for m in 0..=p {
        if m > 0 {
            let mf = m as f64;
            diagonal *= ((2.0 * mf + 1.0) / (2.0 * mf)).sqrt() * s;
        }
        table[triangle_index(m, m)] = diagonal;
        if m == p {
            break;
        }
        let mut previous = diagonal;
        let mut current = (2.0 * m as f64 + 3.0).sqrt() * x * diagonal;
        table[triangle_index(m + 1, m)] = current;
        for n in m + 2..=p {
            let (nf, mf) = (n as f64, m as f64);
            let a = ((4.0 * nf * nf - 1.0) / (nf * nf - mf * mf)).sqrt();
            let b = (((nf - 1.0).powi(2) - mf * mf) / (4.0 * (nf - 1.0).powi(2) - 1.0)).sqrt();
            let next = a * (x * current - b * previous);
            table[triangle_index(n, m)] = next;
            previous = current;
            current = next;
        }
    }
}

/// First and second θ-derivatives of `P̄ₙᵐ(cos θ)` from the values (`s = sin θ > 0`):
/// `dP̄ₙᵐ/dθ = [n x P̄ₙᵐ − √((2n+1)(n²−m²)/(2n−1)) P̄ₙ₋₁ᵐ] / s` and, from Legendre's equation,
/// `d²P̄ₙᵐ/dθ² = −(x/s) dP̄ₙᵐ/dθ − (n(n+1) − m²/s²) P̄ₙᵐ`.
pub fn legendre_theta_derivatives(
    p: usize,
    x: f64,
    s: f64,
    values: &[f64],
) -> (Vec<f64>, Vec<f64>) {
    let mut first = vec![0.0; triangle_len(p)];
    let mut second = vec![0.0; triangle_len(p)];
    for n in 0..=p {
        for m in 0..=n {
            let (nf, mf) = (n as f64, m as f64);
            let k = triangle_index(n, m);
            let lower = if n > m {
                ((2.0 * nf + 1.0) * (nf * nf - mf * mf) / (2.0 * nf - 1.0)).sqrt()
                    * values[triangle_index(n - 1, m)]
            } else {
                0.0
            };
            first[k] = (nf * x * values[k] - lower) / s;
            second[k] = -(x / s) * first[k] - (nf * (nf + 1.0) - mf * mf / (s * s)) * values[k];
        }
    }
    (first, second)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Closed forms of the unnormalised functions times their normalisation.
    #[test]
    fn low_degrees_match_closed_forms() {
        let theta: f64 = 0.7;
        let (x, s) = (theta.cos(), theta.sin());
        let t = normalized_legendre(3, x, s);
        let norm = |n: f64, ratio: f64| ((2.0 * n + 1.0) / 2.0 * ratio).sqrt();
        let cases = [
            (0, 0, 1.0, norm(0.0, 1.0)),
            (1, 0, x, norm(1.0, 1.0)),
            (1, 1, s, norm(1.0, 0.5)),
            (2, 0, 0.5 * (3.0 * x * x - 1.0), norm(2.0, 1.0)),
            (2, 1, 3.0 * x * s, norm(2.0, 1.0 / 6.0)),
            (2, 2, 3.0 * s * s, norm(2.0, 1.0 / 24.0)),
            (3, 3, 15.0 * s * s * s, norm(3.0, 1.0 / 720.0)),
        ];
        for (n, m, p, c) in cases {
            let got = t[triangle_index(n, m)];
            assert!((got - c * p).abs() < 1e-15, "P̄_{n}^{m}: {got} vs {}", c * p);
        }
    }

    #[test]
    fn derivatives_agree_with_differences() {
        let p = 12;
        let theta: f64 = 1.1;
        let h = 1e-4;
        let at = |t: f64| normalized_legendre(p, t.cos(), t.sin());
        let (first, second) = legendre_theta_derivatives(p, theta.cos(), theta.sin(), &at(theta));
        let (plus, minus, mid) = (at(theta + h), at(theta - h), at(theta));
        let (plus2, minus2) = (at(theta + 2.0 * h), at(theta - 2.0 * h));
        for k in 0..triangle_len(p) {
            let d1 = (8.0 * (plus[k] - minus[k]) - (plus2[k] - minus2[k])) / (12.0 * h);
            let d2 = (-(plus2[k] + minus2[k]) + 16.0 * (plus[k] + minus[k]) - 30.0 * mid[k])
                / (12.0 * h * h);
            assert!((first[k] - d1).abs() < 1e-9, "first derivative {k}");
            assert!((second[k] - d2).abs() < 1e-5, "second derivative {k}");
        }
    }
}
