//! The second-order Runge–Kutta–Chebyshev method (RKC; Sommeijer, Shampine & Verwer 1998,
//! *J. Comput. Appl. Math.* 88, 315–326) over a closure `f(y) = dy/dt`: the s-stage step with
//! damping ε = 2/13, whose real stability interval grows like 0.653 s², the number of stages
//! for a step and a spectral radius, and the spectral radius of ∂f/∂y by nonlinear power
//! iteration. Generic: nothing here knows the capsule.

/// Spectral radius of the Jacobian of `f` at `y` by a nonlinear power iteration,
/// `ρ ≈ |f(y + v) − f(y)| / |v|`, starting from `guess`; returns the estimate (×1.2 safety), the
/// last direction and the number of evaluations used.
pub fn spectral_radius(
    f: &dyn Fn(&[f64]) -> Vec<f64>,
    y: &[f64],
    fy: &[f64],
    guess: &[f64],
) -> (f64, Vec<f64>, usize) {
    let norm = |v: &[f64]| v.iter().map(|a| a * a).sum::<f64>().sqrt();
    let ynorm = norm(y).max(1.0);
    let delta = 1e-7 * ynorm;
    let mut v: Vec<f64> = guess.to_vec();
    let mut rho = 0.0;
    let mut evals = 0;
    for _ in 0..30 {
        let nv = norm(&v);
        if nv == 0.0 || !nv.is_finite() {
            break;
        }
        let yp: Vec<f64> = y.iter().zip(&v).map(|(a, b)| a + b * delta / nv).collect();
        let fp = f(&yp);
        evals += 1;
        let diff: Vec<f64> = fp.iter().zip(fy).map(|(a, b)| a - b).collect();
        let new_rho = norm(&diff) / delta;
        v = diff;
        let converged = (new_rho - rho).abs() <= 0.01 * new_rho;
        rho = new_rho;
        if converged {
            break;
        }
    }
    (1.2 * rho.max(1e-6), v, evals)
}

/// One RKC step of size h with s stages from y (F0 = f(y)); damping ε = 2/13.
pub fn rkc_step(
    f: &dyn Fn(&[f64]) -> Vec<f64>,
    y: &[f64],
    f0: &[f64],
    h: f64,
    s: usize,
) -> Vec<f64> {
    let w0 = 1.0 + 2.0 / (13.0 * (s * s) as f64);
    // Chebyshev T_j(w0) and derivatives.
    let mut t = vec![0.0; s + 1];
    let mut dt = vec![0.0; s + 1];
    let mut ddt = vec![0.0; s + 1];
    t[0] = 1.0;
    t[1] = w0;
    dt[1] = 1.0;
    for j in 2..=s {
        t[j] = 2.0 * w0 * t[j - 1] - t[j - 2];
        dt[j] = 2.0 * t[j - 1] + 2.0 * w0 * dt[j - 1] - dt[j - 2];
        ddt[j] = 4.0 * dt[j - 1] + 2.0 * w0 * ddt[j - 1] - ddt[j - 2];
    }
    let w1 = dt[s] / ddt[s];
    let mut b = vec![0.0; s + 1];
    for j in 2..=s {
        b[j] = ddt[j] / (dt[j] * dt[j]);
    }
    b[0] = b[2];
    b[1] = b[2];
    let a = |j: usize| 1.0 - b[j] * t[j];
    let mut y_prev2 = y.to_vec();
    let mut y_prev: Vec<f64> = y
        .iter()
        .zip(f0)
        .map(|(a, f)| a + b[1] * w1 * h * f)
        .collect();
    for j in 2..=s {
        let fj = f(&y_prev);
        let mu = 2.0 * b[j] * w0 / b[j - 1];
        let nu = -b[j] / b[j - 2];
        let mu_t = 2.0 * b[j] * w1 / b[j - 1];
        let gamma_t = -a(j - 1) * mu_t;
        let next: Vec<f64> = (0..y.len())
            .map(|i| {
                (1.0 - mu - nu) * y[i]
                    + mu * y_prev[i]
                    + nu * y_prev2[i]
                    + mu_t * h * fj[i]
                    + gamma_t * h * f0[i]
            })
            .collect();
        y_prev2 = std::mem::replace(&mut y_prev, next);
    }
    y_prev
}

/// RKC's local error estimate of the step y → y_{n+1} (Sommeijer, Shampine & Verwer 1998),
/// `(1/15)[12(yₙ − yₙ₊₁) + 6h(Fₙ + Fₙ₊₁)]`, each component over its `scale(i)`, max norm: the
/// step is accepted when this is ≤ 1.
pub fn local_error(
    y: &[f64],
    y_next: &[f64],
    f0: &[f64],
    f_next: &[f64],
    h: f64,
    scale: impl Fn(usize) -> f64,
) -> f64 {
    (0..y.len())
        .map(|i| {
            let e = (12.0 * (y[i] - y_next[i]) + 6.0 * h * (f0[i] + f_next[i])) / 15.0;
            (e / scale(i)).abs()
        })
        .fold(0.0, f64::max)
}

/// The factor on h after a step with [`local_error`] `err`: rejected (`err > 1` or not finite),
/// `0.8 err^(−1/3)` in [0.1, 0.9] (0.1 when not finite); accepted, `0.8 err^(−1/3)` in [0.1, 5].
pub fn step_factor(err: f64) -> f64 {
    if !err.is_finite() {
        0.1
    } else if err > 1.0 {
        (0.8 * err.powf(-1.0 / 3.0)).clamp(0.1, 0.9)
    } else {
        (0.8 * err.max(1e-8).powf(-1.0 / 3.0)).clamp(0.1, 5.0)
    }
}

/// Stages needed for stability at step h and spectral radius ρ: β(s) ≈ 0.653 s² ≥ hρ.
pub fn stages_for(h: f64, rho: f64) -> usize {
    (1.0 + (1.0 + 1.54 * h * rho).sqrt()).ceil() as usize
}

/// Most RKC stages per step (bounds the step to about 0.65·MAX_STAGES²/ρ).
pub const MAX_STAGES: usize = 200;
