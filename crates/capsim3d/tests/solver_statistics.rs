//! The 3D solvers' cost, as snapshots (insta): steps, rejected steps and velocity evaluations
//! of a fixed run, Newton's steps and residual evaluations (GMRES products included) of a
//! fixed steady solve, and their outcome. A change of the integrator, of Newton's method or of
//! the physics that changes the work done shows in review as a changed snapshot
//! (`cargo insta review`). The runs use one thread, so that the sums are taken in one order
//! whatever the machine.
//!
//! Truth: none — these are regression records, not checks of accuracy (see the other files).

use capsim3d::capsule::{Problem, ReferenceShape, Resolution};
use capsim3d::flow::LinearFlow;
use capsim3d::steady::{steady_state, SteadyOptions};
use capsim3d::transient::{run_transient, TransientOptions};
use capsim_core::membrane::Mooney;

fn one_thread<T: Send>(f: impl FnOnce() -> T + Send) -> T {
    rayon::ThreadPoolBuilder::new()
        .num_threads(1)
        .build()
        .expect("a one-thread pool")
        .install(f)
}

fn capsule(flow: LinearFlow, omega: f64, degree: usize) -> Problem {
    let law = Box::new(Mooney::new(0.0).expect("ψ' = 0"));
    Problem::new(
        ReferenceShape::Sphere,
        law,
        flow,
        omega,
        Resolution::new(degree),
    )
    .expect("a valid capsule")
}

/// The cost of a run and its outcome.
#[derive(Debug)]
#[allow(dead_code)] // read through Debug by the snapshot
struct RunCost {
    status: &'static str,
    steps: usize,
    rejected: usize,
    evaluations: usize,
    deformation: String,
}

#[test]
fn shear_run_of_the_neo_hookean_sphere() {
    let cost = one_thread(|| {
        let capsule = capsule(LinearFlow::simple_shear(), 0.05, 6);
        let options = TransientOptions {
            t_max: 1.0,
            ..TransientOptions::default()
        };
        let result = run_transient(&capsule, &options, &mut |_| {});
        let d = result.history.last().expect("a history").deformation;
        RunCost {
            status: result.status.name(),
            steps: result.steps,
            rejected: result.rejected,
            evaluations: result.evaluations,
            deformation: format!("{d:.6}"),
        }
    });
    insta::assert_debug_snapshot!(cost);
}

/// Newton's steps and evaluations of a steady solve, and whether it converged.
#[derive(Debug)]
#[allow(dead_code)] // read through Debug by the snapshot
struct NewtonCost {
    converged: bool,
    steps: usize,
    evaluations: usize,
}

#[test]
fn newton_krylov_in_uniaxial_extension_from_a_transient() {
    let cost = one_thread(|| {
        let capsule = capsule(LinearFlow::uniaxial_extension(), 0.02, 6);
        let options = TransientOptions {
            tol: 1e-2,
            ..TransientOptions::default()
        };
        let start = run_transient(&capsule, &options, &mut |_| {});
        let steady = steady_state(&capsule, &start.surface, &SteadyOptions::default());
        NewtonCost {
            converged: steady.converged(),
            steps: steady.speeds.len() - 1,
            evaluations: steady.evaluations,
        }
    });
    insta::assert_debug_snapshot!(cost);
}
