//! Problems with known answers, shared by the tests, `capsim validate` and `capsim reproduce`.

use crate::bim::discretization::{Discretization, QuadratureOptions};
use crate::bim::panel::single_layer_velocity;
use crate::flow::{Elongational, ImposedFlow};
use crate::geometry::shape::Shape;
use crate::geometry::Geometry;
use crate::validation::exact::rigid_prolate_traction;

/// The paper's Table 1 test with capsim's quadrature: the rigid prolate spheroid `shape` held
/// in `v∞ = (2x, −r)` with its exact traction `f = T·n`; returns the surface velocity
/// `v = v∞ − (1/8π)∫M·f dl` at the `m` nodes divided by max |v∞| over the nodes (zero for an
/// exact quadrature), or `None` for an oblate shape.
pub fn rigid_spheroid_residual(shape: &Shape, m: usize) -> Option<(Vec<f64>, Vec<f64>)> {
    let (t1, t2) = rigid_prolate_traction(shape.a, shape.b)?;
    let disc = Discretization::new(m, &QuadratureOptions::default());
    let (x, r) = shape.node_positions(disc.labels());
    let geom = Geometry::new(&disc, &x, &r);
    // The force on the fluid is −f.
    let gx: Vec<f64> = geom.normal.iter().map(|n| -t1 * n.0).collect();
    let gr: Vec<f64> = geom.normal.iter().map(|n| -t2 * n.1).collect();
    let (mut vx, mut vr) = single_layer_velocity(&disc, &x, &r, &gx, &gr);
    let mut vinf: f64 = 0.0;
    for j in 0..m {
        let (ux, ur) = Elongational.velocity(x[j], r[j]);
        vx[j] += ux;
        vr[j] += ur;
        vinf = vinf.max(ux.hypot(ur));
    }
    vx.iter_mut().chain(vr.iter_mut()).for_each(|v| *v /= vinf);
    Some((vx, vr))
}

/// Largest magnitude of a residual velocity field.
pub fn max_speed(v: &(Vec<f64>, Vec<f64>)) -> f64 {
    v.0.iter()
        .zip(&v.1)
        .map(|(a, b)| a.hypot(*b))
        .fold(0.0, f64::max)
}

/// The traction check that Table 1 cannot make (`reference/physics.md`, note for test writers:
/// a wrong isotropic part of the traction still gives v = 0): solves the first-kind equation
/// `(1/8π)∫M·g dl = −v∞` for the force g on the fluid at the `m` nodes of the rigid prolate
/// spheroid, with the constant-pressure null space (`∫M·n dl = 0`) removed by the constraint
/// `Σ_j n_j·g_j = 0` and a Lagrange multiplier, and returns
/// `max_j |g_j − g*_j| / max_j |g*_j|` with g* the exact `−T·n` projected the same way.
pub fn rigid_spheroid_traction_error(shape: &Shape, m: usize) -> Option<f64> {
    use faer::prelude::*;
    use faer::Mat;
    use rayon::prelude::*;
    let (t1, t2) = rigid_prolate_traction(shape.a, shape.b)?;
    let disc = Discretization::new(m, &QuadratureOptions::default());
    let (x, r) = shape.node_positions(disc.labels());
    let geom = Geometry::new(&disc, &x, &r);
    let n = 2 * m;
    let columns: Vec<(Vec<f64>, Vec<f64>)> = (0..n)
        .into_par_iter()
        .map(|k| {
            let mut gx = vec![0.0; m];
            let mut gr = vec![0.0; m];
            if k < m {
                gx[k] = 1.0;
            } else {
                gr[k - m] = 1.0;
            }
            single_layer_velocity(&disc, &x, &r, &gx, &gr)
        })
        .collect();
    let normal = |i: usize| {
        if i < m {
            geom.normal[i].0
        } else {
            geom.normal[i - m].1
        }
    };
    let a = Mat::<f64>::from_fn(n + 1, n + 1, |i, k| match (i < n, k < n) {
        (true, true) => {
            let (vx, vr) = &columns[k];
            if i < m {
                vx[i]
            } else {
                vr[i - m]
            }
        }
        (true, false) | (false, true) => normal(i.min(k)),
        (false, false) => 0.0,
    });
    let b = Mat::<f64>::from_fn(n + 1, 1, |i, _| {
        if i == n {
            return 0.0;
        }
        let j = i % m;
        let (ux, ur) = Elongational.velocity(x[j], r[j]);
        -(if i < m { ux } else { ur })
    });
    let g = a.partial_piv_lu().solve(&b);
    let exact: Vec<f64> = (0..n)
        .map(|i| {
            if i < m {
                -t1 * normal(i)
            } else {
                -t2 * normal(i)
            }
        })
        .collect();
    let nn: f64 = (0..n).map(|i| normal(i) * normal(i)).sum();
    let p = (0..n).map(|i| normal(i) * exact[i]).sum::<f64>() / nn;
    let scale = exact.iter().fold(0.0f64, |s, v| s.max(v.abs()));
    let err = (0..n)
        .map(|i| (g[(i, 0)] - (exact[i] - p * normal(i))).abs())
        .fold(0.0, f64::max);
    Some(err / scale)
}

/// The translating-sphere check: the Stokes drag `g = (3U/2a) e_x` on the unit sphere through
/// the single layer at `m` nodes; returns `max_j |v_j − U|/U` (zero for exact quadrature).
pub fn translating_sphere_error(m: usize) -> f64 {
    use crate::bim::discretization::LoadSymmetry;
    use crate::bim::panel::single_layer_velocity_with_symmetry;
    use crate::validation::exact::translating_sphere_load;
    let u = 1.0;
    let disc = Discretization::new(m, &QuadratureOptions::default());
    let (x, r) = Shape::unit_sphere().node_positions(disc.labels());
    let gx = vec![translating_sphere_load(u, 1.0); m];
    let (vx, vr) = single_layer_velocity_with_symmetry(
        &disc,
        &x,
        &r,
        &gx,
        &vec![0.0; m],
        LoadSymmetry::Antisymmetric,
    );
    (0..m).map(|j| (vx[j] - u).hypot(vr[j])).fold(0.0, f64::max) / u
}

/// Largest relative difference `|M − M_ref|/(1 + |M_ref|)` between the closed-form ring
/// Stokeslet and the brute-force azimuthal quadrature of the 3-D Stokeslet at `pairs`
/// pseudo-random well-separated point pairs (a fixed seed).
pub fn ring_stokeslet_error(pairs: usize) -> f64 {
    use crate::bim::kernels::stokeslet::ring_stokeslet;
    use crate::validation::exact::ring_stokeslet_by_quadrature;
    let mut rnd = crate::validation::uniform_sequence(2026);
    let mut worst: f64 = 0.0;
    for _ in 0..pairs {
        let (x0, s0, x, s) = (
            2.0 * rnd() - 1.0,
            1.5 * rnd() + 0.01,
            2.0 * rnd() - 1.0,
            1.5 * rnd() + 0.01,
        );
        if (x - x0).hypot(s - s0) < 0.05 {
            continue;
        }
        let (k, b) = (
            ring_stokeslet(x0, s0, x, s),
            ring_stokeslet_by_quadrature(x0, s0, x, s),
        );
        for a in 0..2 {
            for c in 0..2 {
                worst = worst.max((k[a][c] - b[a][c]).abs() / (1.0 + b[a][c].abs()));
            }
        }
    }
    worst
}

/// The small-deformation limit of D/Ω of the unit sphere with `law` on `nodes` nodes: Newton
/// steady states at Ω = h, 2h, 4h and the quadratic extrapolation `(8s₁ − 6s₂ + s₄)/3` to
/// Ω → 0 (error O(h³)), to compare with [`crate::validation::exact::small_deformation_slope`].
pub fn small_deformation_limit(
    law: crate::problem::LawSpec,
    h: f64,
    nodes: usize,
) -> Result<f64, crate::CapsimError> {
    small_deformation_limit_at(law, 1.0, h, nodes)
}

/// [`small_deformation_limit`] at the viscosity ratio λ (which a capsule's steady shape does
/// not depend on, and a drop's does).
pub fn small_deformation_limit_at(
    law: crate::problem::LawSpec,
    lambda: f64,
    h: f64,
    nodes: usize,
) -> Result<f64, crate::CapsimError> {
    use crate::problem::ProblemSpec;
    let spec = ProblemSpec {
        viscosity_ratio: lambda,
        ..ProblemSpec::new(Shape::unit_sphere(), law, h).with_nodes(nodes)
    };
    small_deformation_limit_of(&spec, h)
}

/// The small-deformation limit of D/Ω of `spec` (its Ω replaced): Newton steady states at
/// Ω = h, 2h, 4h and the quadratic extrapolation `(8s₁ − 6s₂ + s₄)/3` to Ω → 0 (error O(h³)).
pub fn small_deformation_limit_of(
    spec: &crate::problem::ProblemSpec,
    h: f64,
) -> Result<f64, crate::CapsimError> {
    use crate::observables::deformation;
    use crate::problem::ProblemSpec;
    use crate::solve::newton::NewtonOptions;
    use crate::solve::workflow::solve_steady;
    // Tighter than the default 1e-10; the finite-difference Jacobian stalls near 1e-11.
    let opts = NewtonOptions {
        tol: 5e-11,
        ..Default::default()
    };
    let mut s = vec![];
    for k in [1.0, 2.0, 4.0] {
        let p = ProblemSpec {
            capillary_number: k * h,
            ..spec.clone()
        }
        .build()?;
        let st = solve_steady(&p, p.reference_meridian(), &opts)?;
        s.push(deformation(&p, st.meridian()) / (k * h));
    }
    Ok((8.0 * s[0] - 6.0 * s[1] + s[2]) / 3.0)
}

/// Largest error of the discrete identity `(1/8π) PV∫ Q_αxγ n_γ dl = −δ_αx/2` (a uniform axial
/// velocity reproduces itself through the double layer) at the nodes of `shape` with M nodes.
pub fn double_layer_identity_error(shape: &Shape, m: usize) -> f64 {
    use crate::bim::discretization::LoadSymmetry;
    use crate::bim::kernels::Stresslet;
    let disc = Discretization::new(m, &QuadratureOptions::default());
    let (x, r) = shape.node_positions(disc.labels());
    let (ones, zeros) = (vec![1.0; m], vec![0.0; m]);
    let (ux, ur) = crate::bim::panel::integrate(
        &Stresslet,
        &disc,
        &x,
        &r,
        &ones,
        &zeros,
        LoadSymmetry::Antisymmetric,
    );
    (0..m).fold(0.0f64, |e, j| e.max((ux[j] + 0.5).abs()).max(ur[j].abs()))
}
