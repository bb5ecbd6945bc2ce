//! Ring Stokeslet kernel against independent truths: direct azimuthal quadrature of the 3-D
//! Stokeslet at random point pairs, the reference values of `reference/physics.md` §5.1, the
//! exact axis limit, reciprocity σ₀M(x₀,x) = σM(x,x₀)ᵀ, the log coefficient −2, and
//! ∫M·n dl = 0 on a closed meridian (a constant pressure makes no flow).

use capsim::bim::kernels::stokeslet::{ring_stokeslet, ring_stokeslet_log_part};
use capsim::bim::quadrature::GaussRule;
use std::f64::consts::PI;

fn close(a: f64, b: f64, rel: f64) -> bool {
    (a - b).abs() <= rel * (1.0 + b.abs())
}

#[test]
fn matches_direct_azimuthal_quadrature_at_random_pairs() {
    // Pseudo-random well-separated pairs (fixed seed) against the brute-force azimuthal
    // quadrature of the 3-D Stokeslet (8000 Gauss points in ω).
    let worst = capsim::validation::checks::ring_stokeslet_error(40);
    println!("worst relative difference at 40 pairs: {worst:.1e}");
    assert!(worst < 1e-12, "{worst:.2e}");
}

#[test]
fn reference_values_of_physics_md() {
    let cases = [
        (
            (0.3, 0.7, -0.4, 1.3),
            [
                7.257516446232,
                -2.154231846582,
                -0.057008041430,
                0.202608232096,
            ],
        ),
        (
            (0.0, 1.0, 0.5, 0.5),
            [
                3.600506463855,
                -0.063102948290,
                -1.086462233985,
                0.151810917027,
            ],
        ),
        (
            (1.0, 0.2, 1.1, 0.25),
            [
                7.994654077029,
                1.691680553431,
                -0.027731586226,
                0.506883724608,
            ],
        ),
    ];
    for ((x0, s0, x, s), want) in cases {
        let k = ring_stokeslet(x0, s0, x, s);
        let got = [k[0][0], k[0][1], k[1][0], k[1][1]];
        for (g, w) in got.iter().zip(want) {
            assert!((g - w).abs() < 1e-11, "{g} vs {w}");
        }
    }
}

#[test]
fn axis_limit_is_exact_and_continuous() {
    let (x, s) = (0.4, 0.9);
    let on = ring_stokeslet(0.0, 0.0, x, s);
    let r = (x * x + s * s).sqrt();
    assert!(close(
        on[0][0],
        2.0 * PI * s * (1.0 / r + x * x / r.powi(3)),
        1e-15
    ));
    assert!(close(on[0][1], 2.0 * PI * s * s * x / r.powi(3), 1e-15));
    assert_eq!(on[1], [0.0, 0.0]);
    let near = ring_stokeslet(0.0, 1e-7, x, s);
    for a in 0..2 {
        for c in 0..2 {
            assert!((near[a][c] - on[a][c]).abs() < 1e-6, "[{a}{c}]");
        }
    }
}

#[test]
fn reciprocity() {
    for &(x0, s0, x, s) in &[
        (0.3, 0.7, -0.4, 1.3),
        (0.1, 0.05, 0.9, 0.6),
        (1.0, 0.2, 1.1, 0.25),
    ] {
        let a = ring_stokeslet(x0, s0, x, s);
        let b = ring_stokeslet(x, s, x0, s0);
        for i in 0..2 {
            for j in 0..2 {
                assert!(close(s0 * a[i][j], s * b[j][i], 1e-13));
            }
        }
    }
}

#[test]
fn log_coefficient_is_minus_two_at_coincidence() {
    let l = ring_stokeslet_log_part(0.3, 0.7, 0.3 + 1e-6, 0.7 - 1e-6);
    assert!((l[0][0] + 2.0).abs() < 1e-5 && (l[1][1] + 2.0).abs() < 1e-5);
    assert!(l[0][1].abs() < 1e-5 && l[1][0].abs() < 1e-5);
}

#[test]
fn constant_pressure_makes_no_flow() {
    // ∫ M·n dl over an ellipse meridian x = 1.3 cos θ, σ = 0.8 sin θ, θ ∈ [0, π], at targets
    // inside and outside (smooth integrand).
    let (a, b) = (1.3, 0.8);
    let rule = GaussRule::new(20);
    let panels = 200;
    for &(x0, s0) in &[(0.2, 0.3), (2.0, 0.5), (-0.5, 1.5)] {
        let mut acc = [0.0, 0.0];
        for p in 0..panels {
            for j in 0..rule.len() {
                let th = (p as f64 + rule.nodes[j]) * PI / panels as f64;
                let w = rule.weights[j] * PI / panels as f64;
                let (x, s) = (a * th.cos(), b * th.sin());
                let (dx, ds) = (-a * th.sin(), b * th.cos());
                let dl = dx.hypot(ds);
                let n = (ds / dl, -dx / dl);
                let m = ring_stokeslet(x0, s0, x, s);
                acc[0] += w * dl * (m[0][0] * n.0 + m[0][1] * n.1);
                acc[1] += w * dl * (m[1][0] * n.0 + m[1][1] * n.1);
            }
        }
        assert!(acc[0].abs() < 1e-12 && acc[1].abs() < 1e-12, "{acc:?}");
    }
}

/// Sources around the target (0.1, 0.7) in turn at distances ρ from `rho_min` to 0.2
/// (log-uniform) and 0.3 to 0.6 in pseudo-random directions (σ > 0.01), and at axial distances
/// 2 to 4 with σ < 0.35, and how many
/// fall on each branch of the kernel: the azimuthal rule (m < 0.1), the expansions about
/// m₁ = 0 (m₁ < 0.1), the AGM (otherwise).
fn sources_on_every_branch(rho_min: f64) -> (Vec<f64>, Vec<f64>, [usize; 3]) {
    let (x0, s0) = (0.1, 0.7);
    let mut rnd = capsim::validation::uniform_sequence(88);
    let (mut x, mut s, mut branches) = (Vec::new(), Vec::new(), [0; 3]);
    while x.len() < capsim::bim::kernels::stokeslet_batch::BATCH {
        let (xj, sj) = if x.len() % 3 == 2 {
            (x0 + (2.0 + 2.0 * rnd()).copysign(rnd() - 0.5), 0.35 * rnd())
        } else {
            let (low, high) = [(rho_min, 0.2), (0.3, 0.6)][x.len() % 3];
            let rho = low * (high / low).powf(rnd());
            let angle = 2.0 * PI * rnd();
            (x0 + rho * angle.cos(), s0 + rho * angle.sin())
        };
        if sj <= 0.01 {
            continue;
        }
        let den = (xj - x0).powi(2) + (sj + s0).powi(2);
        let (m, m1) = (
            4.0 * sj * s0 / den,
            ((xj - x0).powi(2) + (sj - s0).powi(2)) / den,
        );
        branches[if m < 0.1 {
            0
        } else if m1 < 0.1 {
            1
        } else {
            2
        }] += 1;
        x.push(xj);
        s.push(sj);
    }
    (x, s, branches)
}

#[test]
fn batched_kernel_matches_quadrature_on_every_branch() {
    // The branch-sorted batch (K and E by the AGM away from the singularity) against the
    // brute-force azimuthal quadrature of the 3-D Stokeslet (independent of any elliptic
    // integral), at 64 sources on all three branches. ρ ≥ 0.02 keeps the quadrature resolved.
    // Measured: 5.3e-15.
    use capsim::bim::kernels::stokeslet_batch::ring_stokeslets;
    use capsim::validation::exact::ring_stokeslet_by_quadrature;
    let (x, s, branches) = sources_on_every_branch(0.02);
    assert!(branches.iter().all(|&b| b >= 8), "{branches:?}");
    let mut out = vec![[[0.0; 2]; 2]; x.len()];
    ring_stokeslets(0.1, 0.7, &x, &s, &mut out);
    let mut worst: f64 = 0.0;
    for j in 0..x.len() {
        let truth = ring_stokeslet_by_quadrature(0.1, 0.7, x[j], s[j]);
        for a in 0..2 {
            for b in 0..2 {
                let e = (out[j][a][b] - truth[a][b]).abs() / (1.0 + truth[a][b].abs());
                worst = worst.max(e);
            }
        }
    }
    println!("branches {branches:?}: worst relative difference {worst:.1e}");
    assert!(worst < 5e-14, "{worst:.2e}");
}

#[test]
fn batched_kernel_equals_the_pairwise_kernel_to_rounding() {
    // Down to ρ = 1e-7 from the target (the log singularity), the batch against the kernel
    // pair by pair (ellipke's polynomials on the far branch instead of the AGM), and the batch
    // with log coefficients against the pairwise kernel and log coefficient. Near the target
    // the closed form's terms grow like 1/ρ and cancel, so two roundings of it differ by
    // ≈ ε/ρ: the difference is measured in units of 1 + 1/ρ. Measured: 5.1e-15.
    use capsim::bim::kernels::stokeslet::ring_stokeslet_with_log_part;
    use capsim::bim::kernels::stokeslet_batch::{ring_stokeslets, ring_stokeslets_with_log_part};
    let (x, s, branches) = sources_on_every_branch(1e-7);
    assert!(branches.iter().all(|&b| b >= 8), "{branches:?}");
    let n = x.len();
    let (mut out, mut with_log, mut log) = (
        vec![[[0.0; 2]; 2]; n],
        vec![[[0.0; 2]; 2]; n],
        vec![[[0.0; 2]; 2]; n],
    );
    ring_stokeslets(0.1, 0.7, &x, &s, &mut out);
    ring_stokeslets_with_log_part(0.1, 0.7, &x, &s, &mut with_log, &mut log);
    let mut worst: f64 = 0.0;
    for j in 0..n {
        let (pairwise, pairwise_log) = ring_stokeslet_with_log_part(0.1, 0.7, x[j], s[j]);
        let cancellation = 1.0 + 1.0 / (x[j] - 0.1).hypot(s[j] - 0.7);
        for (got, want) in [
            (out[j], pairwise),
            (with_log[j], pairwise),
            (log[j], pairwise_log),
        ] {
            for a in 0..2 {
                for b in 0..2 {
                    let e =
                        (got[a][b] - want[a][b]).abs() / (1.0 + want[a][b].abs()) / cancellation;
                    worst = worst.max(e);
                }
            }
        }
    }
    println!("branches {branches:?}: worst relative difference {worst:.1e}");
    assert!(worst < 5e-14, "{worst:.2e}");
}
