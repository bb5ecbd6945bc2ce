//! The stresslet ring kernel of the double layer against independent truths:
//! - its definition, the 3-D stresslet `T_ijk = −6 x̂_i x̂_j x̂_k / r⁵` integrated over the source
//!   ring by brute force (trapezoidal rule in ω, 20,000 points), at pairs covering both the
//!   closed-form and the azimuthal-quadrature branch;
//! - its split `Q·n = S + L ln|t − t₀|` near the target: with L the product-integration rule
//!   converges spectrally on a panel touching the target, plain Gauss only algebraically;
//! - the identity `∫_C Q_αxγ n_γ dl = −4π δ_αx` on the contour (a uniform axial velocity
//!   reproduces itself), through the panel integrator shared with the single layer.

use capsim::bim::kernels::stresslet::{ring_stresslet, ring_stresslet_log_part};
use capsim::bim::quadrature::GaussRule;
use std::f64::consts::PI;

/// `Q_αβγ n_γ` from the definition, by the trapezoidal rule over the ring.
fn brute_force(x0: f64, s0: f64, x: f64, s: f64, nx: f64, ns: f64) -> [[f64; 2]; 2] {
    let n = 20_000;
    let mut q = [[0.0; 2]; 2];
    for j in 0..n {
        let w = 2.0 * PI * j as f64 / n as f64;
        let (sw, cw) = w.sin_cos();
        let xh = [x - x0, s * cw - s0, s * sw];
        let r2 = xh[0] * xh[0] + xh[1] * xh[1] + xh[2] * xh[2];
        let r5 = r2 * r2 * r2.sqrt();
        let target = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0]];
        let source = [[1.0, 0.0, 0.0], [0.0, cw, sw]];
        let normal = [nx, ns * cw, ns * sw];
        let dot = |a: &[f64; 3]| xh[0] * a[0] + xh[1] * a[1] + xh[2] * a[2];
        for a in 0..2 {
            for b in 0..2 {
                q[a][b] += -6.0 * dot(&target[a]) * dot(&source[b]) * dot(&normal) / r5;
            }
        }
    }
    let h = 2.0 * PI / n as f64;
    q.map(|row| row.map(|v| v * s * h))
}

#[test]
fn the_closed_forms_are_the_ring_integral_of_the_stresslet() {
    let pairs = [
        (0.3, 0.7, -0.4, 1.3, 0.6, 0.8),   // closed form
        (0.0, 1.0, 0.5, 0.5, 0.8, -0.6),   // closed form
        (1.0, 0.2, 1.1, 0.25, 0.28, 0.96), // close pair
        (0.0, 0.1, 2.0, 0.2, 1.0, 0.0),    // small m: quadrature
        (0.5, 1.0, -0.5, 0.05, -0.6, 0.8), // source near the axis
    ];
    let mut worst: f64 = 0.0;
    for (x0, s0, x, s, nx, ns) in pairs {
        let (nx, ns) = (nx / f64::hypot(nx, ns), ns / f64::hypot(nx, ns));
        let exact = brute_force(x0, s0, x, s, nx, ns);
        let q = ring_stresslet(x0, s0, x, s, nx, ns);
        let scale = exact.iter().flatten().fold(0.0f64, |a, v| a.max(v.abs()));
        for a in 0..2 {
            for b in 0..2 {
                worst = worst.max((q[a][b] - exact[a][b]).abs() / scale);
            }
        }
    }
    println!("largest relative difference from the brute-force ring integral: {worst:.1e}");
    // Reached: 3e-14.
    assert!(worst < 1e-12);
}

/// Point t on the ellipse (a cos t, b sin t) with its outward normal.
fn ellipse(t: f64) -> (f64, f64, f64, f64) {
    let (a, b) = (1.3, 0.8);
    let (st, ct) = t.sin_cos();
    let (nx, ns) = (b * ct, a * st);
    let n = nx.hypot(ns);
    (a * ct, b * st, nx / n, ns / n)
}

/// Kernel block times the arclength rate at label t for the target at t0.
fn integrand(t0: f64, t: f64, log: bool) -> [[f64; 2]; 2] {
    let (x0, s0, _, _) = ellipse(t0);
    let (x, s, nx, ns) = ellipse(t);
    let rate = (1.3 * t.sin()).hypot(0.8 * t.cos());
    let q = if log {
        ring_stresslet_log_part(x0, s0, x, s, nx, ns)
    } else {
        ring_stresslet(x0, s0, x, s, nx, ns)
    };
    q.map(|row| row.map(|v| v * rate))
}

/// The integral over [t0, t0 + h] by n-point Gauss, with or without the log correction.
fn panel(t0: f64, h: f64, n: usize, corrected: bool) -> [[f64; 2]; 2] {
    let rule = GaussRule::new(n);
    let mut acc = [[0.0; 2]; 2];
    for j in 0..rule.len() {
        let u = h * rule.nodes[j];
        let f = integrand(t0, t0 + u, false);
        let l = integrand(t0, t0 + u, true);
        for a in 0..2 {
            for b in 0..2 {
                acc[a][b] += h * rule.weights[j] * f[a][b];
                if corrected {
                    acc[a][b] += h * rule.log_correction[j] * l[a][b];
                }
            }
        }
    }
    acc
}

fn difference(p: &[[f64; 2]; 2], q: &[[f64; 2]; 2]) -> f64 {
    (0..4).fold(0.0f64, |e, k| {
        e.max((p[k / 2][k % 2] - q[k / 2][k % 2]).abs())
    })
}

#[test]
fn the_log_split_makes_panels_at_the_target_converge_spectrally() {
    let (t0, h) = (1.1, 0.2);
    let corrected = [12, 24, 36].map(|n| panel(t0, h, n, true));
    let plain = [12, 24, 36].map(|n| panel(t0, h, n, false));
    let c = [
        difference(&corrected[0], &corrected[2]),
        difference(&corrected[1], &corrected[2]),
    ];
    let p = [
        difference(&plain[0], &plain[2]),
        difference(&plain[1], &plain[2]),
    ];
    // A coarse check by geometric grading down to 1e-6 (below, the double-precision geometry
    // cannot resolve x̂·n = O(ρ²)): the piece left out holds |Q·n| ≈ 10 over 7.6e-7.
    let fine = GaussRule::new(20);
    let mut graded = [[0.0; 2]; 2];
    for k in 0..18 {
        let (lo, hi) = (h * 0.5f64.powi(k + 1), h * 0.5f64.powi(k));
        for j in 0..fine.len() {
            let f = integrand(t0, t0 + lo + (hi - lo) * fine.nodes[j], false);
            for a in 0..2 {
                for b in 0..2 {
                    graded[a][b] += (hi - lo) * fine.weights[j] * f[a][b];
                }
            }
        }
    }
    let g = difference(&graded, &corrected[2]);
    println!("log-corrected 12, 24 points vs 36: {c:?}; plain: {p:?}; graded reference: {g:.1e}");
    // Reached: corrected 1.7e-12, 2.3e-12 (the floor of x̂·n = O(ρ²) from double-precision
    // positions at the closest nodes); plain 3.2e-6, 1.8e-7 (algebraic); graded 7e-6 (the
    // piece left out).
    assert!(c[0] < 2e-11 && c[1] < 2e-11);
    assert!(p[0] > 1e-7, "the split must matter");
    assert!(g < 2e-5);
}

/// The discrete identity `(1/8π) PV∫ Q_αxγ n_γ dl = −δ_αx/2` on the contour (a uniform axial
/// velocity reproduces itself), for a sphere and a 2:1 spheroid, converging with N.
#[test]
fn a_uniform_axial_velocity_reproduces_itself() {
    use capsim::geometry::shape::{Shape, ShapeKind};
    use capsim::validation::checks::double_layer_identity_error;
    for shape in [
        Shape::unit_sphere(),
        Shape::isovolumic(ShapeKind::Spheroid, 2.0).unwrap(),
    ] {
        let errors = [8, 16, 32].map(|n| double_layer_identity_error(&shape, n));
        println!(
            "A/B = {}: max error at N = 8, 16, 32: {errors:?}",
            shape.aspect()
        );
        // Reached: 8e-13, 4e-12, 2e-11 (a rounding floor that grows as the closest quadrature
        // nodes approach the target, where x̂·n = O(ρ²) comes from O(1) positions).
        assert!(errors.iter().all(|&e| e < 2e-10), "{errors:?}");
    }
}

/// The reciprocal identity of the linear flow u∞ = (2x, −σ), whose stress is 2E
/// (E = diag(2, −1, −1)): `DL(u∞) − 2 SL(E·n) = −u∞/2` on the contour, with
/// `DL = (1/8π)PV∫Q·u·n dl` and `SL(g) = (1/8π)∫M·g dl` (physics.md §5.2's equation for a drop
/// through which the imposed flow passes undisturbed, Δf = 2(1 − λ)E·n). It checks the radial
/// column of Q, which the uniform-velocity identity does not.
#[test]
fn a_linear_flow_reproduces_itself() {
    use capsim::bim::discretization::LoadSymmetry;
    use capsim::bim::kernels::Stresslet;
    use capsim::bim::panel::{integrate, single_layer_velocity};
    use capsim::geometry::meridian::Geometry;
    use capsim::geometry::shape::{Shape, ShapeKind};
    use capsim::problem::{LawSpec, ProblemSpec};
    let shapes = [
        Shape::unit_sphere(),
        Shape::isovolumic(ShapeKind::Spheroid, 2.0).unwrap(),
        Shape::isovolumic(ShapeKind::Spheroid, 0.5).unwrap(),
    ];
    for shape in shapes {
        let mut errors = Vec::new();
        for nodes in [8, 16, 32] {
            let p = ProblemSpec::new(shape, LawSpec::NeoHookean, 0.05)
                .with_nodes(nodes)
                .build()
                .unwrap();
            let m = p.reference_meridian();
            let disc = p.discretization();
            let g = Geometry::new(disc, &m.x, &m.r);
            let ux: Vec<f64> = m.x.iter().map(|x| 2.0 * x).collect();
            let ur: Vec<f64> = m.r.iter().map(|r| -r).collect();
            let ex: Vec<f64> = g.normal.iter().map(|n| 2.0 * n.0).collect();
            let er: Vec<f64> = g.normal.iter().map(|n| -n.1).collect();
            let (dx, dr) = integrate(
                &Stresslet,
                disc,
                &m.x,
                &m.r,
                &ux,
                &ur,
                LoadSymmetry::ForeAft,
            );
            let (sx, sr) = single_layer_velocity(disc, &m.x, &m.r, &ex, &er);
            let e = (0..nodes).fold(0.0f64, |e, j| {
                e.max((dx[j] - 2.0 * sx[j] + 0.5 * ux[j]).abs())
                    .max((dr[j] - 2.0 * sr[j] + 0.5 * ur[j]).abs())
            });
            errors.push(e);
        }
        println!(
            "A/B = {:.2}: max error at N = 8, 16, 32: {errors:?}",
            shape.aspect()
        );
        // Reached: sphere 1e-11 at every N; 2:1 spheroid 1.6e-7, 2e-11, 7e-11 (the rounding
        // floor of the kernel); 1:2 spheroid 6e-5, 1.4e-7, 2.4e-10 (the discretisation error of
        // the flatter geometry, converging).
        assert!(errors[2] < 3e-9, "{errors:?}");
        assert!(errors[1] < 2e-6 && errors[0] < 7e-4, "{errors:?}");
        assert!(
            errors[2] < 1e-10 || errors[2] < errors[1] * 1e-2,
            "{errors:?}"
        );
    }
}

/// The assembled matrix of the double layer applies the same linear map as the panel
/// integrator (one pass of the kernel instead of 2M): to round-off on a deformed meridian.
#[test]
fn the_double_layer_matrix_is_the_integrator() {
    use capsim::bim::discretization::LoadSymmetry;
    use capsim::bim::double_layer::double_layer_matrix;
    use capsim::bim::kernels::Stresslet;
    use capsim::bim::panel::integrate;
    use capsim::geometry::shape::{Shape, ShapeKind};
    use capsim::problem::{LawSpec, ProblemSpec};
    let nodes = 16;
    let shape = Shape::isovolumic(ShapeKind::Spheroid, 1.5).unwrap();
    let p = ProblemSpec::new(shape, LawSpec::NeoHookean, 0.05)
        .with_nodes(nodes)
        .build()
        .unwrap();
    let m = p.reference_meridian();
    let ux: Vec<f64> = m.x.iter().map(|x| x * (1.0 + x * x)).collect();
    let ur: Vec<f64> = m.r.iter().map(|r| -0.5 * r * (1.0 + r)).collect();
    let (dx, dr) = integrate(
        &Stresslet,
        p.discretization(),
        &m.x,
        &m.r,
        &ux,
        &ur,
        LoadSymmetry::ForeAft,
    );
    let k = double_layer_matrix(p.discretization(), &m.x, &m.r);
    let u: Vec<f64> = ux.iter().chain(&ur).copied().collect();
    let mut worst: f64 = 0.0;
    for row in 0..2 * nodes {
        let ku: f64 = (0..2 * nodes).map(|c| k[(row, c)] * u[c]).sum();
        let direct = if row < nodes {
            dx[row]
        } else {
            dr[row - nodes]
        };
        worst = worst.max((ku - direct).abs());
    }
    println!("matrix vs integrator: {worst:.1e}");
    assert!(worst < 1e-13);
}

/// A source point (x, σ) with its unit normal.
type Source = (f64, f64, (f64, f64));

/// 256 sources around the target (0.1, 0.7) with pseudo-random unit normals, in turn at
/// distances ρ from `rho_min` to 0.2 (log-uniform) and 0.5 to 1 in pseudo-random directions
/// (σ > 0.01), at axial distances 3 to 5 with σ < 0.3 and 2 to 3 with σ in [0.3, 0.8], and how many fall on
/// each branch of the kernel: the closed forms near the singularity (m₁ < 0.1) and with the
/// AGM (m₁ < 0.7), the trapezoidal rule for m ≤ 0.1 and for m > 0.1.
fn sources_on_every_branch(rho_min: f64) -> (Vec<Source>, [usize; 4]) {
    let (x0, s0) = (0.1, 0.7);
    let mut rnd = capsim::validation::uniform_sequence(4242);
    let (mut sources, mut branches) = (Vec::new(), [0; 4]);
    while sources.len() < 256 {
        let (angle, normal) = (2.0 * PI * rnd(), 2.0 * PI * rnd());
        let side = (rnd() - 0.5).signum();
        let (x, s) = match sources.len() % 4 {
            0 => {
                let rho = rho_min * (0.2 / rho_min).powf(rnd());
                (x0 + rho * angle.cos(), s0 + rho * angle.sin())
            }
            1 => {
                let rho = 0.5 + 0.5 * rnd();
                (x0 + rho * angle.cos(), s0 + rho * angle.sin())
            }
            2 => (x0 + side * (3.0 + 2.0 * rnd()), 0.3 * rnd()),
            _ => (x0 + side * (2.0 + rnd()), 0.3 + 0.5 * rnd()),
        };
        if s <= 0.01 {
            continue;
        }
        let den = (x - x0).powi(2) + (s + s0).powi(2);
        let rho2 = (x - x0).powi(2) + (s - s0).powi(2);
        let (m, m1) = (4.0 * s * s0 / den, rho2 / den);
        let branch = match (m1 < 0.1, m1 < 0.7, m <= 0.1) {
            (true, _, _) => 0,
            (false, true, _) => 1,
            (false, false, true) => 2,
            (false, false, false) => 3,
        };
        branches[branch] += 1;
        sources.push((x, s, (normal.cos(), normal.sin())));
    }
    (sources, branches)
}

/// The batched kernel at the sources, 64 at a time.
fn batched(sources: &[Source]) -> Vec<[[f64; 2]; 2]> {
    use capsim::bim::kernels::stresslet_batch::ring_stresslets;
    let mut out = vec![[[0.0; 2]; 2]; sources.len()];
    for (run, o) in sources.chunks(64).zip(out.chunks_mut(64)) {
        let x: Vec<f64> = run.iter().map(|p| p.0).collect();
        let s: Vec<f64> = run.iter().map(|p| p.1).collect();
        let n: Vec<(f64, f64)> = run.iter().map(|p| p.2).collect();
        ring_stresslets(0.1, 0.7, &x, &s, &n, o);
    }
    out
}

#[test]
fn the_batched_kernel_is_the_ring_integral_on_every_branch() {
    // The branch-sorted batch (K and E by the AGM away from the singularity) against the
    // brute-force ring integral of the stresslet, at sources on all four branches (ρ ≥ 0.05
    // keeps the brute force resolved). Measured: 1.5e-14.
    let (sources, branches) = sources_on_every_branch(0.05);
    assert!(branches.iter().all(|&b| b >= 10), "{branches:?}");
    let out = batched(&sources);
    let mut worst: f64 = 0.0;
    for (q, &(x, s, (nx, ns))) in out.iter().zip(&sources) {
        let exact = brute_force(0.1, 0.7, x, s, nx, ns);
        let scale = exact.iter().flatten().fold(0.0f64, |a, v| a.max(v.abs()));
        for a in 0..2 {
            for b in 0..2 {
                worst = worst.max((q[a][b] - exact[a][b]).abs() / scale);
            }
        }
    }
    println!("branches {branches:?}: largest relative difference {worst:.1e}");
    assert!(worst < 2e-13, "{worst:.2e}");
}

#[test]
fn the_batched_kernel_equals_the_pairwise_kernel_to_rounding() {
    // Down to ρ = 1e-6 (the log singularity), the batch against the kernel pair by pair
    // (ellipke's polynomials instead of the AGM), relative to the block's largest entry.
    // Measured: 1.1e-14.
    let (sources, branches) = sources_on_every_branch(1e-6);
    assert!(branches.iter().all(|&b| b >= 10), "{branches:?}");
    let out = batched(&sources);
    let mut worst: f64 = 0.0;
    for (q, &(x, s, (nx, ns))) in out.iter().zip(&sources) {
        let pairwise = ring_stresslet(0.1, 0.7, x, s, nx, ns);
        let scale = pairwise
            .iter()
            .flatten()
            .fold(0.0f64, |a, v| a.max(v.abs()));
        for a in 0..2 {
            for b in 0..2 {
                worst = worst.max((q[a][b] - pairwise[a][b]).abs() / scale);
            }
        }
    }
    println!("branches {branches:?}: largest relative difference {worst:.1e}");
    assert!(worst < 1e-13, "{worst:.2e}");
}
