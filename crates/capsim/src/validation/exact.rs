//! Exact solutions used as independent truths (`reference/physics.md` §4).

/// Traction coefficients (T₁, T₂) of a rigid prolate spheroid (semi-axis a along the flow
/// axis, b < a... or a sphere) held fixed in `v∞ = G(2x, −r)`, μ = G = 1, p∞ = 0: the fluid
/// traction on the body is `f = T·n` with `T = diag(T₁, T₂, T₂)`, i.e. `f_x = T₁ n_x`,
/// `f_r = T₂ n_r`.
///
/// ```text
/// e = √(1 − b²/a²),  Λ = ln((1+e)/(1−e))
/// X^M = (8/15) e⁵ / [(3 − e²)Λ − 6e]            (Kim & Karrila 1991, Table 3.4)
/// N₁ = (1 − e²)/(2e³) (Λ − 2e)
/// T₁ = 15 X^M (a/b)² (1 − N₁),   T₂ = −15 X^M (a/b)² N₁
/// ```
/// Sphere: T₁ = 10, T₂ = −5 (f = 5μE·n). Returns `None` for an oblate body (a < b).
pub fn rigid_prolate_traction(a: f64, b: f64) -> Option<(f64, f64)> {
    if a < b {
        return None;
    }
    if (a - b).abs() < 1e-9 * b {
        return Some((10.0, -5.0));
    }
    let e = (1.0 - b * b / (a * a)).sqrt();
    let lam = ((1.0 + e) / (1.0 - e)).ln();
    let xm = 8.0 / 15.0 * e.powi(5) / ((3.0 - e * e) * lam - 6.0 * e);
    let n1 = (1.0 - e * e) / (2.0 * e.powi(3)) * (lam - 2.0 * e);
    let c = 15.0 * xm * (a / b).powi(2);
    Some((c * (1.0 - n1), -c * n1))
}

/// Uniform traction exerted on the fluid by a sphere of radius a translating with velocity U
/// along x (μ = 1): `g = (3U/2a) e_x`; its single layer gives exactly U on the surface.
pub fn translating_sphere_load(u: f64, a: f64) -> f64 {
    1.5 * u / a
}

/// The ring Stokeslet by brute force, independent of any elliptic integral:
/// `M = σ ∫₀^{2π} G(x − y(ω))·e(ω) dω` with `G = I/ρ + dd/ρ³`, by composite Gauss–Legendre in ω
/// (400 panels of 20 points). Target basis e_x, e_r; source basis e_x, e_σ(ω).
pub fn ring_stokeslet_by_quadrature(x0: f64, s0: f64, x: f64, s: f64) -> [[f64; 2]; 2] {
    use std::f64::consts::PI;
    let rule = crate::bim::quadrature::GaussRule::new(20);
    let panels = 400;
    let mut m = [[0.0; 2]; 2];
    for p in 0..panels {
        for j in 0..rule.len() {
            let w = (p as f64 + rule.nodes[j]) * 2.0 * PI / panels as f64;
            let wt = rule.weights[j] * 2.0 * PI / panels as f64 * s;
            let d = [x - x0, s * w.cos() - s0, s * w.sin()];
            let r2: f64 = d.iter().map(|v| v * v).sum();
            let r = r2.sqrt();
            let g =
                |i: usize, k: usize| (if i == k { 1.0 / r } else { 0.0 }) + d[i] * d[k] / (r2 * r);
            let es = [0.0, w.cos(), w.sin()];
            m[0][0] += wt * g(0, 0);
            m[0][1] += wt * (0..3).map(|k| g(0, k) * es[k]).sum::<f64>();
            m[1][0] += wt * g(1, 0);
            m[1][1] += wt * (0..3).map(|k| g(1, k) * es[k]).sum::<f64>();
        }
    }
    m
}

/// First-order small-deformation slope D/Ω of an initially spherical capsule at λ = 1 in the
/// flow G(2x, −r) (Barthès-Biesel & Rallison 1981; `reference/physics.md` §1): 75/4 for the
/// Mooney law at any ψ' (neo-Hookean included), `(45/4)(2+3C)/(1+2C)` for Skalak (Ω = μGd/E_s,
/// E_s = 3G_s); for a drop Taylor's `3(19λ+16)/(16λ+16) = 105/32` at λ = 1 (§3).
pub fn small_deformation_slope(law: &crate::problem::LawSpec) -> f64 {
    use crate::problem::LawSpec;
    match *law {
        LawSpec::NeoHookean | LawSpec::Mooney { .. } => 75.0 / 4.0,
        LawSpec::Skalak { c } => 45.0 / 4.0 * (2.0 + 3.0 * c) / (1.0 + 2.0 * c),
        LawSpec::Drop => 105.0 / 32.0,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn prolate_reference_values() {
        // reference/physics.md §4.1 table.
        let (t1, t2) = rigid_prolate_traction(4.0, 1.0).unwrap();
        assert!((t1 - 37.270969825).abs() < 1e-8 && (t2 + 3.039717807).abs() < 1e-8);
        let (t1, t2) = rigid_prolate_traction(2.0, 1.0).unwrap();
        assert!((t1 - 17.643935022).abs() < 1e-8 && (t2 + 3.705491878).abs() < 1e-8);
    }
}
