//! The spherical-harmonic transform against independent truths: exact round trips of
//! band-limited functions, polynomials in (x, y, z) evaluated off the grid, the derivatives of
//! `exp(x)` in closed form with exponential convergence in p, and its integral `4π sinh 1`.

use capsim3d::sht::{triangle_index, Coefficients, SphericalTransform};

/// A deterministic pseudo-random sequence in (−1, 1) (no dependency for a test).
fn pseudo_random(seed: u64) -> impl FnMut() -> f64 {
    let mut state = seed;
    move || {
        state = state
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        ((state >> 11) as f64 / (1u64 << 53) as f64) * 2.0 - 1.0
    }
}

#[test]
fn random_band_limited_coefficients_round_trip_to_round_off() {
    for p in [1, 4, 12, 31] {
        let transform = SphericalTransform::new(p);
        let mut random = pseudo_random(p as u64);
        let mut c = Coefficients::zeros(p);
        for n in 0..=p {
            for m in 0..=n {
                let k = triangle_index(n, m);
                c.cos[k] = random();
                c.sin[k] = if m == 0 { 0.0 } else { random() };
            }
        }
        let back = transform.analyse(&transform.synthesise(&c));
        let worst = c
            .cos
            .iter()
            .zip(&back.cos)
            .chain(c.sin.iter().zip(&back.sin))
            .map(|(a, b)| (a - b).abs())
            .fold(0.0, f64::max);
        assert!(worst < 1e-13, "p = {p}: round trip off by {worst:e}");
    }
}

#[test]
fn a_cubic_polynomial_is_represented_exactly_off_the_grid() {
    let f = |x: f64, y: f64, z: f64| x * x * y - 3.0 * z * z * z + x * z + 0.5;
    let on_sphere = |t: f64, p: f64| f(t.sin() * p.cos(), t.sin() * p.sin(), t.cos());
    let transform = SphericalTransform::new(3);
    let c = transform.analyse(&transform.grid().sample(on_sphere));
    let mut random = pseudo_random(7);
    for _ in 0..20 {
        let (t, p) = (1.5 * (random() + 1.0), 3.2 * random());
        let error = (c.evaluate(t, p) - on_sphere(t, p)).abs();
        assert!(error < 2e-15 * 8.0, "f({t}, {p}) off by {error:e}");
    }
}

/// `f = exp(x)`, `x = sin θ cos φ`, and its labelled derivatives in closed form.
fn exp_x_and_derivatives(t: f64, p: f64) -> [f64; 6] {
    let (st, ct, sp, cp) = (t.sin(), t.cos(), p.sin(), p.cos());
    let f = (st * cp).exp();
    [
        f,
        ct * cp * f,
        -st * sp * f,
        (-st * cp + ct * ct * cp * cp) * f,
        (-ct * sp - ct * cp * st * sp) * f,
        (-st * cp + st * st * sp * sp) * f,
    ]
}

fn worst_derivative_error(p: usize) -> f64 {
    let transform = SphericalTransform::new(p);
    let grid = transform.grid();
    let c = transform.analyse(&grid.sample(|t, p| exp_x_and_derivatives(t, p)[0]));
    let d = transform.derivatives(&c);
    let fields = [
        &d.value,
        &d.d_theta,
        &d.d_phi,
        &d.d_theta_theta,
        &d.d_theta_phi,
        &d.d_phi_phi,
    ];
    let mut worst: f64 = 0.0;
    for k in 0..grid.len() {
        let (t, ph) = grid.angles(k);
        let exact = exp_x_and_derivatives(t, ph);
        for (field, truth) in fields.iter().zip(exact) {
            worst = worst.max((field[k] - truth).abs());
        }
    }
    worst
}

#[test]
fn derivatives_of_exp_x_converge_exponentially() {
    // The coefficients of exp(x) fall like 1/(2ⁿ n!). Measured worst error over the six
    // fields: p = 4 1.8e-2, 8 1.4e-6, 12 1.2e-11, 16 7.6e-13 (round-off of the second
    // derivatives, which carry n² and 1/sin²θ near the poles).
    let errors: Vec<f64> = [8, 12, 16]
        .iter()
        .map(|&p| worst_derivative_error(p))
        .collect();
    assert!(
        errors[0] < 1e-5 && errors[0] > 1e-7,
        "p = 8: {:e}",
        errors[0]
    );
    assert!(errors[1] < 1e-10, "p = 12: {:e}", errors[1]);
    assert!(errors[2] < 5e-12, "p = 16: {:e}", errors[2]);
}

#[test]
fn the_integral_of_exp_x_over_the_sphere_is_4_pi_sinh_1() {
    let transform = SphericalTransform::new(12);
    let values = transform.grid().sample(|t, p| (t.sin() * p.cos()).exp());
    let error = transform.integrate(&values) - 4.0 * std::f64::consts::PI * 1f64.sinh();
    assert!(error.abs() < 1e-13, "{error:e}");
}

#[test]
fn resizing_pads_and_truncates_the_same_function() {
    let transform = SphericalTransform::new(6);
    let values = transform
        .grid()
        .sample(|t, p| (t.sin() * p.cos()).powi(3) + t.cos());
    let c = transform.analyse(&values);
    let padded = c.resized(10);
    let (t, p) = (0.3, 2.0);
    assert!((padded.evaluate(t, p) - c.evaluate(t, p)).abs() < 1e-15);
    // x³ + z has degree 3: truncation to 3 keeps it, to 2 loses the cubic.
    let exact = (t.sin() * p.cos()).powi(3) + t.cos();
    assert!((c.resized(3).evaluate(t, p) - exact).abs() < 1e-14);
    assert!((c.resized(2).evaluate(t, p) - exact).abs() > 1e-3);
}
