//! The convergence study of the neo-Hookean sphere in simple shear: D₁₂ and
//! θ/π of the steady tank-treading shape at Ca_G = μγ̇a/G_s = 0.15, 0.3, 0.6 in the degree p
//! and in the time step (the RKC step's absolute tolerance), a truth by self-convergence:
//! the finer values must agree with each other better than the coarser, and the coarsest
//! within the stated bounds. About 21 minutes on two cores (p = 20 takes 3–6 minutes a run):
//! `cargo test --release -p capsim3d --test shear_convergence -- --ignored --nocapture`.

use capsim::membrane::Mooney;
use capsim3d::capsule::{Problem, ReferenceShape, Resolution};
use capsim3d::flow::LinearFlow;
use capsim3d::transient::{run_transient, shape_spread, Status, TransientOptions};

/// (D₁₂, θ/π, volume drift) at the end of a run from rest to the steady tank-treading shape;
/// a run still breathing at t = 60 (Ca_G = 0.6 at p = 12: the shape varies by ~1e-5–1e-4 with
/// the tank-treading, above the stopping rule's 1e-5) is accepted when its spread over the
/// last window is below 2e-4, the bound of the comparison.
fn steady(ca_g: f64, p: usize, atol: f64) -> (f64, f64, f64) {
    let law = Box::new(Mooney::new(0.0).unwrap());
    let flow = LinearFlow::simple_shear();
    let capsule = Problem::new(
        ReferenceShape::Sphere,
        law,
        flow,
        ca_g / 3.0,
        Resolution::new(p),
    )
    .unwrap();
    let options = TransientOptions {
        t_max: 60.0,
        atol,
        ..TransientOptions::default()
    };
    let result = run_transient(&capsule, &options, &mut |_| {});
    let spread = shape_spread(&result.history, options.window).unwrap_or(f64::INFINITY);
    assert!(
        result.status == Status::Steady || spread < 2e-4,
        "Ca_G = {ca_g}, p = {p}: {} (spread {spread:e})",
        result.reason
    );
    let last = result.history.last().unwrap();
    let row = (
        last.deformation,
        last.inclination / std::f64::consts::PI,
        last.volume_drift,
    );
    eprintln!(
        "Ca_G = {ca_g}, p = {p}, atol = {atol:e}: D12, θ/π, drift = {row:?}, t = {:.2}, {}, spread {spread:.1e}",
        last.t,
        result.status.name()
    );
    row
}

#[test]
#[ignore = "convergence study, about 21 minutes: cargo test --release -p capsim3d --test shear_convergence -- --ignored --nocapture"]
fn d12_and_the_inclination_converge_in_the_degree_and_the_time_step() {
    for (ca_g, bound) in [(0.15, 2e-4), (0.3, 2e-4), (0.6, 1e-3)] {
        let coarse = steady(ca_g, 12, 1e-8);
        let fine = steady(ca_g, 16, 1e-8);
        let (dd, dt) = ((coarse.0 - fine.0).abs(), (coarse.1 - fine.1).abs());
        assert!(
            dd < bound && dt < bound,
            "Ca_G = {ca_g}: p 12 → 16 moves D12 {dd:e}, θ/π {dt:e}"
        );
        assert!(
            fine.2.abs() < 1e-6,
            "Ca_G = {ca_g}, p = 16: volume drift {:e}",
            fine.2
        );
        // p = 20 (measured with `capsim run3d --ca-g C --degree 20 --t-max 60`, the same
        // options): at Ca_G = 0.3 and 0.6 the changes contract (D12 −2.1e-5 → −3e-6 and
        // −5.2e-5 → −1.5e-5, θ/π 2.8e-5 → 3e-6 and 1.4e-4 → 2.8e-5); at 0.15 they are at the
        // stopping rule's level (1e-6 then −1.5e-5), so only bounded.
        let finest = steady(ca_g, 20, 1e-8);
        let (ed, et) = ((finest.0 - fine.0).abs(), (finest.1 - fine.1).abs());
        if ca_g > 0.2 {
            assert!(
                ed < dd && et < dt,
                "Ca_G = {ca_g}: p 16 → 20 moves D12 {ed:e}, θ/π {et:e} (12 → 16: {dd:e}, {dt:e})"
            );
        } else {
            assert!(ed < 5e-5 && et < 5e-5, "Ca_G = {ca_g}: {ed:e}, {et:e}");
        }
    }
    // The time step at p = 12, Ca_G = 0.3: atol 1e-8 → 1e-9 moves D12 and θ/π by less than the
    // stopping rule's 1e-5 (the shape's spread over the window).
    let (a, b) = (steady(0.3, 12, 1e-8), steady(0.3, 12, 1e-9));
    assert!(
        (a.0 - b.0).abs() < 1e-5 && (a.1 - b.1).abs() < 1e-5,
        "{a:?} {b:?}"
    );
}
