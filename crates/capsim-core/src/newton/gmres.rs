//! Restarted GMRES (Saad & Schultz 1986) over a closure `w ↦ A w`: modified Gram–Schmidt
//! Arnoldi, Givens rotations, the least-squares update at each restart. Generic: nothing
//! here knows the capsule.

/// The outcome of a GMRES solve.
#[derive(Debug, Clone)]
pub struct GmresResult {
    /// The approximate solution x of `A x = b` (from x₀ = 0).
    pub solution: Vec<f64>,
    /// `|b − A x| / |b|` reached.
    pub relative_residual: f64,
    /// Products with A used.
    pub products: usize,
}

fn norm(v: &[f64]) -> f64 {
    v.iter().map(|a| a * a).sum::<f64>().sqrt()
}

/// Solves `A x = b` to `|b − A x| ≤ tol·|b|` or until `max_products`, restarting every
/// `restart` products.
pub fn gmres(
    apply: &mut dyn FnMut(&[f64]) -> Vec<f64>,
    b: &[f64],
    tol: f64,
    restart: usize,
    max_products: usize,
) -> GmresResult {
    let n = b.len();
    let b_norm = norm(b);
    let mut x = vec![0.0; n];
    let mut products = 0;
    if b_norm == 0.0 {
        return GmresResult {
            solution: x,
            relative_residual: 0.0,
            products,
        };
    }
    let mut residual = b.to_vec();
    loop {
        let beta = norm(&residual);
        if beta <= tol * b_norm || products >= max_products {
            return GmresResult {
                solution: x,
                relative_residual: beta / b_norm,
                products,
            };
        }
        let mut basis: Vec<Vec<f64>> = vec![residual.iter().map(|r| r / beta).collect()];
        let mut hessenberg: Vec<Vec<f64>> = Vec::new();
        let (mut cs, mut sn): (Vec<f64>, Vec<f64>) = (Vec::new(), Vec::new());
        let mut g = vec![beta];
        for j in 0..restart.min(max_products - products) {
            let mut w = apply(&basis[j]);
            products += 1;
            let mut h = vec![0.0; j + 2];
            for (i, v) in basis.iter().enumerate() {
                h[i] = w.iter().zip(v).map(|(a, b)| a * b).sum();
                w.iter_mut().zip(v).for_each(|(a, b)| *a -= h[i] * b);
            }
            h[j + 1] = norm(&w);
            for i in 0..j {
                let t = cs[i] * h[i] + sn[i] * h[i + 1];
                h[i + 1] = -sn[i] * h[i] + cs[i] * h[i + 1];
                h[i] = t;
            }
            let r = h[j].hypot(h[j + 1]);
            let (c, s) = if r == 0.0 {
                (1.0, 0.0)
            } else {
                (h[j] / r, h[j + 1] / r)
            };
            cs.push(c);
            sn.push(s);
            h[j] = r;
            let next_norm = h[j + 1];
            h[j + 1] = 0.0;
            g.push(-s * g[j]);
            g[j] *= c;
            hessenberg.push(h);
            let breakdown = next_norm <= 1e-14 * beta;
            if !breakdown {
                basis.push(w.iter().map(|a| a / next_norm).collect());
            }
            if g[j + 1].abs() <= tol * b_norm || breakdown {
                break;
            }
        }
        let y = back_substitute(&hessenberg, &g);
        for (yi, v) in y.iter().zip(&basis) {
            x.iter_mut().zip(v).for_each(|(a, b)| *a += yi * b);
        }
        let ax = apply(&x);
        products += 1;
        residual = b.iter().zip(&ax).map(|(a, b)| a - b).collect();
    }
}

/// The coefficients y of the Krylov basis: `R y = g` by back substitution, R the rotated
/// Hessenberg matrix stored by columns (a zero pivot gives a zero coefficient).
fn back_substitute(hessenberg: &[Vec<f64>], g: &[f64]) -> Vec<f64> {
    let k = hessenberg.len();
    let mut y = vec![0.0; k];
    for i in (0..k).rev() {
        let s: f64 = (i + 1..k).map(|l| hessenberg[l][i] * y[l]).sum();
        y[i] = if hessenberg[i][i] != 0.0 {
            (g[i] - s) / hessenberg[i][i]
        } else {
            0.0
        };
    }
    y
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A nonsymmetric, diagonally dominant tridiagonal system with a known solution.
    #[test]
    fn solves_a_nonsymmetric_system() {
        let n = 50;
        let exact: Vec<f64> = (0..n).map(|i| (i as f64 * 0.3).sin()).collect();
        let apply = |v: &[f64]| -> Vec<f64> {
            (0..n)
                .map(|i| {
                    let left = if i > 0 { v[i - 1] } else { 0.0 };
                    let right = if i + 1 < n { v[i + 1] } else { 0.0 };
                    4.0 * v[i] - 1.5 * left + 0.5 * right
                })
                .collect()
        };
        let b = apply(&exact);
        let result = gmres(&mut |v| apply(v), &b, 1e-12, 20, 500);
        let error = result
            .solution
            .iter()
            .zip(&exact)
            .map(|(a, b)| (a - b).abs())
            .fold(0.0, f64::max);
        assert!(
            result.relative_residual < 1e-12 && error < 1e-11,
            "{error:e}, {}",
            result.relative_residual
        );
    }
}
