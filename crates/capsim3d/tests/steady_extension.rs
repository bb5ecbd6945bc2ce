//! Steady shapes in extension by Newton–Krylov, against independent truths: the neo-Hookean
//! sphere in uniaxial extension at Ω = 0.02 against capsim's axisymmetric Newton solver
//! (`capsim steady --nodes 48 --ca 0.02`: D = 0.2390687487, a = 1.3885330259,
//! b = 0.8527195719; N = 32 agrees to 3e-11), and in planar extension the small-deformation
//! theory `D₁₂ = (5/4)(3/G_s + 1/K_s)μGa = 12.5 Ω` (`reference/physics.md` §1; D is odd in Ω
//! there, so D/Ω is extrapolated in Ω²). Each solve starts from a transient's shape on its way.

use capsim::membrane::Mooney;
use capsim3d::capsule::{Clustering, Problem, ReferenceShape, Resolution};
use capsim3d::flow::LinearFlow;
use capsim3d::observables::{axial_semi_axes, EquivalentEllipsoid};
use capsim3d::steady::{steady_state, SteadyOptions, SteadyResult};
use capsim3d::transient::{run_transient, TransientOptions};

fn solve(flow: LinearFlow, omega: f64, p: usize, start_speed: f64) -> (Problem, SteadyResult) {
    solve_at(flow, omega, Resolution::new(p), start_speed)
}

fn solve_at(
    flow: LinearFlow,
    omega: f64,
    resolution: Resolution,
    start_speed: f64,
) -> (Problem, SteadyResult) {
    solve_with(0.0, flow, omega, resolution, start_speed)
}

/// The steady state of the Mooney sphere with nonlinearity ψ' (0: neo-Hookean).
fn solve_with(
    psi: f64,
    flow: LinearFlow,
    omega: f64,
    resolution: Resolution,
    start_speed: f64,
) -> (Problem, SteadyResult) {
    let p = resolution.degree;
    let law = Box::new(Mooney::new(psi).unwrap());
    let capsule = Problem::new(ReferenceShape::Sphere, law, flow, omega, resolution).unwrap();
    let start = run_transient(
        &capsule,
        &TransientOptions {
            tol: start_speed,
            ..TransientOptions::default()
        },
        &mut |_| {},
    );
    let steady = steady_state(&capsule, &start.surface, &SteadyOptions::default());
    assert!(
        steady.converged(),
        "Ω = {omega}, p = {p}: {}",
        steady.reason
    );
    (capsule, steady)
}

/// The uniaxial steady state at Ω = 0.02 and its D − D_axisymmetric.
fn uniaxial(p: usize) -> (SteadyResult, f64) {
    let (_, steady) = solve(LinearFlow::uniaxial_extension(), 0.02, p, 1e-2);
    let (a, b) = axial_semi_axes(&steady.surface, [1.0, 0.0, 0.0]);
    let error = (a - b) / (a + b) - 0.2390687486606915;
    (steady, error)
}

#[test]
fn uniaxial_steady_state_against_the_axisymmetric_solver() {
    // Measured D error at p = 8 / 12 / 16 / 20: (a −3.6e-3) / −1.36e-4 / −2.17e-5 / −3.66e-6.
    let (steady, error) = uniaxial(12);
    // Newton converges quadratically: 1.0e-2, 8.1e-6, 8.5e-10 measured.
    let s = &steady.speeds;
    assert!(
        s.len() <= 4 && s[1] < 1e-2 * s[0] && s[2] < 1e-3 * s[1],
        "{s:?}"
    );
    // The volume multiplier measures the flux error of the discretisation: 1.9e-9 at p = 12.
    assert!(
        steady.volume_multiplier.abs() < 2e-8,
        "{}",
        steady.volume_multiplier
    );
    assert!(error.abs() < 1.4e-3 && error < 0.0, "p = 12: {error:e}");
}

#[test]
fn the_hoop_compressed_mooney_sphere_converges_quadratically() {
    // The Mooney ψ' = 1 sphere in uniaxial extension at Ω = 0.02, p = 10: its compressed
    // equator has near-neutral modes that a restarted GMRES (80 products per cycle, at most
    // 400) could not resolve: Newton stagnated at the speed 1e-7 and ended unconverged after
    // 30 steps. Without restarts it converges quadratically: 1.1e-2, 1.3e-5, 3.9e-7, 4e-10
    // measured. Its D against the axisymmetric solver's (`capsim steady --law mooney --psi 1
    // --ca 0.02 --nodes 48`: 0.2551352033, N = 32 agrees to 4e-11): −7.7e-4 at p = 10
    // (−2.3e-4 at p = 12).
    let (_, steady) = solve_with(
        1.0,
        LinearFlow::uniaxial_extension(),
        0.02,
        Resolution::new(10),
        1e-2,
    );
    let s = &steady.speeds;
    println!("speeds {s:?}");
    assert!(s.len() <= 5 && s[s.len() - 1] < 1e-8, "{s:?}");
    assert!(s[1] < 1e-2 * s[0] && s[3] < 1e-2 * s[2], "{s:?}");
    let (a, b) = axial_semi_axes(&steady.surface, [1.0, 0.0, 0.0]);
    let error = (a - b) / (a + b) - 0.2551352032914999;
    println!("D error {error:e}");
    assert!(error.abs() < 1.5e-3, "{error:e}");
}

#[test]
fn uniaxial_steady_state_within_1e_4_of_the_axisymmetric_one_at_p_16() {
    // The target: within 1e-4 at moderate p. Measured −2.17e-5 at p = 16.
    let (_, error) = uniaxial(16);
    assert!(error.abs() < 1e-4, "p = 16: {error:e}");
}

/// The uniaxial steady D at Ω = 0.05 in labels clustered toward the axis (α = 0.3) minus the
/// axisymmetric solver's (`capsim steady --nodes 48 --ca 0.05`: 0.4650834627).
fn clustered_uniaxial_error(p: usize) -> f64 {
    let mut resolution = Resolution::new(p);
    resolution.clustering = Some(Clustering {
        axis: [1.0, 0.0, 0.0],
        alpha: 0.3,
    });
    let (_, steady) = solve_at(LinearFlow::uniaxial_extension(), 0.05, resolution, 1e-2);
    let (a, b) = axial_semi_axes(&steady.surface, [1.0, 0.0, 0.0]);
    (a - b) / (a + b) - 0.465083462680292
}

#[test]
#[ignore = "convergence study in p, about three minutes: cargo test --release -p capsim3d --test steady_extension -- --ignored"]
fn uniaxial_steady_state_converges_to_the_axisymmetric_one() {
    let errors = [12, 16, 20].map(|p| uniaxial(p).1);
    assert!(
        errors[1].abs() < 1e-4 && errors[2].abs() < 4e-5,
        "{errors:?}"
    );
    // Ω = 0.05, labels clustered: measured −1.1e-4 / −3.5e-5 at p = 16 / 20 (README), within
    // the target 1e-4 at p = 20.
    let clustered = [16, 20].map(clustered_uniaxial_error);
    eprintln!("Ω = 0.02: {errors:?}; Ω = 0.05 clustered, p = 16 / 20: {clustered:?}");
    assert!(
        clustered[1].abs() < 1e-4 && clustered[1].abs() < clustered[0].abs() / 2.0,
        "{clustered:?}"
    );
    assert!(
        errors[1].abs() < errors[0].abs() / 3.0 && errors[2].abs() < errors[1].abs() / 3.0,
        "{errors:?}"
    );
}

#[test]
fn planar_extension_small_deformation() {
    // Measured D12/Ω at p = 8: 12.58060 (Ω = 0.004), 12.52094 (0.002), 12.50528 (0.001),
    // 12.50132 (0.0005): D/Ω − 12.5 ∝ Ω²; the Ω² extrapolation of the last two gives
    // 12.499998.
    let ratio = |omega: f64| {
        let (capsule, steady) = solve(LinearFlow::planar_extension(), omega, 8, 1e-3);
        let d = EquivalentEllipsoid::of(&steady.surface.geometry(capsule.transform()))
            .shear_plane()
            .deformation;
        d / omega
    };
    let (r1, r2) = (ratio(0.001), ratio(0.0005));
    let limit = (4.0 * r2 - r1) / 3.0;
    assert!(
        (limit - 12.5).abs() < 3e-5,
        "D12/Ω → {limit} (at Ω = 0.001: {r1}, 0.0005: {r2})"
    );
}

#[test]
fn labels_clustered_toward_the_axis_resolve_the_stretched_tips() {
    // capsim steady --nodes 48 --ca 0.05: D = 0.4650834627. Measured D error at p = 12:
    // uniform labels −1.5e-3, clustered with α = 0.3 −3.6e-4 (p = 16: −6.1e-4 and −1.1e-4;
    // α = 0.5 is worse at p = 12, −1.0e-2: the equator gets too coarse).
    let mut resolution = Resolution::new(12);
    resolution.clustering = Some(Clustering {
        axis: [1.0, 0.0, 0.0],
        alpha: 0.3,
    });
    let (_, steady) = solve_at(LinearFlow::uniaxial_extension(), 0.05, resolution, 1e-2);
    let (a, b) = axial_semi_axes(&steady.surface, [1.0, 0.0, 0.0]);
    let error = (a - b) / (a + b) - 0.465083462680292;
    assert!(
        error.abs() < 5e-4,
        "clustered p = 12: {error:e} (uniform: −1.5e-3)"
    );
}
