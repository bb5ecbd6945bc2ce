//! Validation: a capsule on the axis of a straight tube.
//!
//! - A membrane without load is carried by Poiseuille's flow unchanged: every node moves at
//!   `2V(1 − r²/R²)` (the exact solution; the wall's response at the membrane is the only
//!   computed part), and the centroid at the volume average `2V(1 − (2/5)(a/R)²)`.
//! - A stiff capsule moves as the rigid sphere of the same radius (the independent panel
//!   solver of the rigid particle): its U/V and Δp⁺ approach the rigid values quadratically in
//!   Ca (Stokes reversibility: the mirror image of a shape moves alike in Poiseuille's
//!   symmetric flow, and the first-order shape change is fore–aft antisymmetric).
//! - At a steady state the two extra pressure drops (end pressures, reciprocal theorem) agree,
//!   the volume multiplier vanishes and U/V converges geometrically in the number of nodes.
//! - The transient from rest ends on the Newton steady state, at the viscosity ratios 0.2, 1
//!   and 5 (the steady state does not depend on λ; the transient's path does).
//!
//! An inflated capsule (prestress α = 0.05) keeps its membrane in tension; without prestress
//! the rear of a capsule in a tube goes into compression at small Ca (both tensions negative
//! there, growing like Ca), where a membrane without bending is ill-posed.

use capsim::geometry::channel::{StraightTube, Truncation};
use capsim::problem::LawSpec;
use capsim::solve::newton::NewtonOptions;
use capsim::tube::capsule::CapsuleInTube;
use capsim::tube::rigid::{solve_rigid, Motion, Spheroid};
use capsim::tube::spec::{Route, TubeSpec};
use capsim::tube::steady::{capsule_in_straight_tube, TubeSteady};
use capsim::tube::transient::TubeMotion;
use capsim::tube::TubeResolution;
use capsim_core::budget::Deadline;
use capsim_core::rkc::IntegratorOptions;

fn capsule(k: f64, alpha: f64, ca: f64, n: usize) -> (CapsuleInTube, Vec<f64>, Vec<f64>) {
    let law = LawSpec::NeoHookean.law_with_prestress(alpha).unwrap();
    capsule_in_straight_tube(k, law, ca, n, &TubeResolution::default()).unwrap()
}

fn steady(k: f64, alpha: f64, ca: f64, n: usize) -> (CapsuleInTube, TubeSteady) {
    let (mut p, x, r) = capsule(k, alpha, ca, n);
    let branch = p
        .steady_by_continuation((&x, &r), &NewtonOptions::default(), &mut |_, _, _| {})
        .unwrap();
    let s = branch.into_iter().last().unwrap().1;
    (p, s)
}

#[test]
fn a_membrane_without_load_moves_with_poiseuille_flow() {
    for k in [0.5, 0.9] {
        let (p, x, r) = capsule(k, 0.0, 0.05, 16);
        let flow = p.velocity(&x, &r, 1.0);
        let mut worst = 0.0f64;
        for (j, u) in flow.velocity.iter().enumerate() {
            worst = worst
                .max((u[0] - 2.0 * (1.0 - r[j] * r[j])).abs())
                .max(u[1].abs());
        }
        let uc = p.centroid_velocity(&x, &r, &flow.velocity);
        let average = 2.0 * (1.0 - 0.4 * k * k);
        println!("a/R = {k}: |u − Poiseuille| ≤ {worst:.1e}, centroid {uc:.14} ({average})");
        assert!(worst < 1e-10 && (uc - average).abs() < 1e-10);
    }
}

#[test]
fn a_stiff_capsule_moves_as_the_rigid_sphere() {
    let k = 0.5;
    let sphere = Spheroid {
        centre: 0.0,
        axial: k,
        radius: k,
    };
    let cut = Truncation {
        inlet: 6.0,
        outlet: 6.0,
    };
    let rigid = solve_rigid(
        &StraightTube,
        &sphere,
        (1.0, Motion::Free),
        cut,
        &TubeResolution::default(),
    )
    .unwrap();
    let gap = |ca: f64| {
        let (p, s) = steady(k, 0.0, ca, 24);
        let (dp, _) = p.extra_pressure_drop(&s.x, &s.r, &s.flow, 1.0);
        (s.velocity - rigid.velocity, dp - rigid.extra_pressure_drop)
    };
    let (a, b) = (gap(1e-3), gap(5e-4));
    println!(
        "rigid U/V = {:.10}, Δp⁺ = {:.10}; capsule − rigid at Ca = 1e-3: {a:?}, 5e-4: {b:?}",
        rigid.velocity, rigid.extra_pressure_drop
    );
    // Quadratic in Ca: the limit (4b − a)/3 is the rigid sphere's, to the resolution.
    let limit = ((4.0 * b.0 - a.0) / 3.0, (4.0 * b.1 - a.1) / 3.0);
    println!("extrapolated to Ca = 0: {limit:?}");
    assert!(limit.0.abs() < 1e-9 && limit.1.abs() < 1e-7 * rigid.extra_pressure_drop);
}

#[test]
fn a_steady_state_converges_in_the_nodes() {
    let runs: Vec<(CapsuleInTube, TubeSteady)> = [12, 16, 24]
        .iter()
        .map(|&n| steady(0.5, 0.05, 0.05, n))
        .collect();
    let u: Vec<f64> = runs.iter().map(|(_, s)| s.velocity).collect();
    for (p, s) in &runs {
        let (ends, reciprocal) = p.extra_pressure_drop(&s.x, &s.r, &s.flow, 1.0);
        println!(
            "N = {}: U/V = {:.12}, μ = {:.1e}, Δp⁺ = {ends:.10} (ends), {reciprocal:.10} (reciprocal)",
            p.disc.nodes(),
            s.velocity,
            s.multiplier
        );
    }
    let (e12, e16) = ((u[0] - u[2]).abs(), (u[1] - u[2]).abs());
    assert!(e16 < 0.3 * e12 && e16 < 1e-5, "{u:?}");
    let (p, s) = &runs[2];
    let (ends, reciprocal) = p.extra_pressure_drop(&s.x, &s.r, &s.flow, 1.0);
    assert!((ends - reciprocal).abs() < 1e-6 * ends.abs() && s.multiplier.abs() < 1e-9);
}

#[test]
#[ignore = "three transients of one to five minutes: cargo test --release -p capsim --test tube_capsule -- --ignored"]
fn the_transient_ends_on_the_newton_steady_state_at_any_viscosity_ratio() {
    // N = 24: the discrete velocity of the steady shape is rigid to 1e-10 (at N = 16 only to
    // 3e-8, and the transient cannot settle below that).
    for lambda in [1.0, 0.2, 5.0] {
        let (mut p, x, r) = capsule(0.5, 0.05, 0.02, 24);
        p.set_viscosity_ratio(lambda);
        let mut motion = TubeMotion::new(&p, 1e-9, 40.0);
        let options = IntegratorOptions {
            t_max: 40.0,
            atol: 1e-12,
            rtol: 1e-10,
            max_steps: 200_000,
            initial_step: 1e-3,
            deadline: Deadline::none(),
        };
        let end = motion.run(x.iter().chain(&r).copied().collect(), &options);
        let n = x.len();
        let last = *motion.history.last().unwrap();
        let s = p
            .steady(
                (&end.y[..n], &end.y[n..]),
                last.velocity,
                None,
                &NewtonOptions::default(),
            )
            .unwrap();
        let moved =
            s.x.iter()
                .chain(&s.r)
                .zip(&end.y)
                .map(|(a, b)| (a - b).abs())
                .fold(0.0, f64::max);
        let drift = last.volume / motion.history[0].volume - 1.0;
        println!(
            "λ = {lambda}: {:?} at t = {:.2}: U/V {:.12} (Newton {:.12}), nodes moved {moved:.1e}, volume {drift:.1e}",
            end.stop, last.time, last.velocity, s.velocity
        );
        assert_eq!(end.stop.status, capsim_core::outcome::Status::Steady);
        assert!(moved < 3e-9 && (last.velocity - s.velocity).abs() < 1e-9);
        assert!(drift.abs() < 1e-9);
    }
}

/// The signed volume `Σ a·(b × c)/6` of the fan triangles of a mesh's faces.
fn enclosed_volume(m: &capsim_core::mesh::PolygonMesh) -> (f64, bool) {
    let mut total = 0.0;
    let mut outward = true;
    for f in &m.faces {
        let v: f64 = (1..f.len() - 1)
            .map(|k| {
                let (a, b, c) = (m.points[f[0]], m.points[f[k]], m.points[f[k + 1]]);
                let cross = [
                    b[1] * c[2] - b[2] * c[1],
                    b[2] * c[0] - b[0] * c[2],
                    b[0] * c[1] - b[1] * c[0],
                ];
                (a[0] * cross[0] + a[1] * cross[1] + a[2] * cross[2]) / 6.0
            })
            .sum();
        outward &= v > 0.0;
        total += v;
    }
    (total, outward)
}

#[test]
fn the_revolved_membrane_is_closed_and_outward() {
    // The rest sphere of radius 0.5 as an inscribed polyhedron: its volume deficit against
    // (4/3)π a³ falls at second order in the spacing.
    let exact = 4.0 / 3.0 * std::f64::consts::PI * 0.125;
    let deficit = |n: usize, azimuths: usize| {
        let (p, x, r) = capsule(0.5, 0.0, 0.05, n);
        let flow = p.velocity(&x, &r, 1.0);
        let mesh = p.membrane_mesh((&x, &r), &flow.membrane, azimuths);
        let (volume, outward) = enclosed_volume(&mesh);
        assert!(outward);
        for (name, f) in &mesh.fields {
            assert_eq!(f.len(), mesh.points.len(), "{name}");
        }
        exact - volume
    };
    let (coarse, fine) = (deficit(16, 64), deficit(32, 128));
    let order = (coarse / fine).log2();
    println!("volume deficit {coarse:.3e}, {fine:.3e}: order {order:.3}");
    assert!(fine > 0.0 && (order - 2.0).abs() < 0.1);
}

#[test]
fn the_continuation_in_confinement_is_path_independent_and_reaches_past_one() {
    // At Ca_G = 0.05 (α = 0.05, N = 24): a/R = 0.94 reached from 0.9 by continuation in a/R
    // equals a/R = 0.94 reached from rest by continuation in Ca; the branch goes on to 1.05,
    // where no rest shape fits the tube.
    let ca = 0.05 / 3.0;
    let (_, direct) = steady(0.94, 0.05, ca, 24);
    // The problem built at a/R = 0.95 (its truncation leaves room for L/2a = 2 there, for the
    // capsule of 1.05 at L/2a ≈ 1.25), started from the rest radius 0.9.
    let (mut p, _, _) = capsule(0.95, 0.05, ca, 24);
    p.set_rest_radius(0.9);
    let labels = p.disc.labels().to_vec();
    let x: Vec<f64> = labels.iter().map(|t| 0.9 * t.cos()).collect();
    let r: Vec<f64> = labels.iter().map(|t| 0.9 * t.sin()).collect();
    let start = p
        .steady_by_continuation((&x, &r), &NewtonOptions::default(), &mut |_, _, _| {})
        .unwrap()
        .pop()
        .unwrap()
        .1;
    let branch = p
        .steady_in_confinement(start, 1.05, &NewtonOptions::default())
        .unwrap();
    let at = |a: f64| branch.iter().find(|(b, _)| (b - a).abs() < 1e-12).unwrap();
    let (_, via) = at(0.94);
    let (_, last) = at(1.05);
    let o = p.observe(last, 1.05);
    println!(
        "a/R = 0.94: U/V {:.10} (from rest {:.10}); a/R = 1.05: U/V {:.8}, L/2a {:.5}, gap {:.5}, μ {:.1e}",
        via.velocity, direct.velocity, o.velocity, o.length, o.gap, o.volume_multiplier
    );
    assert!((via.velocity - direct.velocity).abs() < 1e-8);
    assert!(o.gap > 0.1 && o.length > 1.2 && o.volume_multiplier.abs() < 1e-4);
    // The specification at a/R = 1.05 takes that route (from its problem built at a/R = 0.9,
    // whose wall is cut 0.09 R nearer), then follows its branch down in Ca.
    let spec = TubeSpec {
        confinement: 1.05,
        law: LawSpec::NeoHookean,
        prestress: 0.05,
        ca,
        nodes: 24,
        resolution: TubeResolution::default(),
        viscosity_ratio: 1.0,
    };
    let b = spec
        .steady_branch(&NewtonOptions::default(), &mut |_| {})
        .unwrap();
    let end = b.points[b.points.len() - 1];
    println!(
        "the route: U/V {:.10} (the path above {:.10}), {} points down to Ca = {:.1e}, {:?}",
        end.velocity,
        o.velocity,
        b.points.len(),
        b.points[0].ca,
        b.route
    );
    assert!(matches!(b.route, Route::InConfinement { .. }));
    assert!((end.velocity - o.velocity).abs() < 1e-8 && (end.ca - ca).abs() < 1e-15);
    assert!(b.points.windows(2).all(|w| w[0].ca < w[1].ca));
}
