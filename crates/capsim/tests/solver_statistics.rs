//! The solvers' cost, as snapshots (insta): steps, rejected steps and velocity evaluations of
//! fixed transients, Newton's iterations of fixed steady solves, and their outcome. A change
//! of the integrator, of Newton's method or of the physics that changes the work done shows in
//! review as a changed snapshot (`cargo insta review`). The runs use one thread, so that the
//! sums are taken in one order whatever the machine.
//!
//! Truth: none — these are regression records, not checks of accuracy (the accuracy is checked
//! against exact solutions and published results in the other files).

use capsim::geometry::shape::Shape;
use capsim::problem::{LawSpec, ProblemSpec};
use capsim::solve::newton::NewtonOptions;
use capsim::solve::transient::{run_transient, TransientOptions};
use capsim::solve::workflow::solve_steady;

fn one_thread<T: Send>(f: impl FnOnce() -> T + Send) -> T {
    rayon::ThreadPoolBuilder::new()
        .num_threads(1)
        .build()
        .expect("a one-thread pool")
        .install(f)
}

/// The cost of a transient, its outcome and the final D to 6 digits.
#[derive(Debug)]
#[allow(dead_code)] // read through Debug by the snapshot
struct TransientCost {
    status: &'static str,
    steps: usize,
    rejected: usize,
    evaluations: usize,
    deformation: String,
}

fn transient(spec: ProblemSpec, opts: TransientOptions) -> TransientCost {
    one_thread(|| {
        let problem = spec.build().expect("a valid problem");
        let run = run_transient(&problem, &opts, &mut |_| {});
        let d = run.history.last().expect("a history").deformation;
        TransientCost {
            status: run.status.name(),
            steps: run.steps,
            rejected: run.rejected,
            evaluations: run.evaluations,
            deformation: format!("{d:.6}"),
        }
    })
}

#[test]
fn transient_of_the_neo_hookean_sphere_to_steady() {
    let spec = ProblemSpec::new(Shape::unit_sphere(), LawSpec::NeoHookean, 0.05).with_nodes(16);
    insta::assert_debug_snapshot!(transient(spec, TransientOptions::default()));
}

#[test]
fn transient_of_a_drop_with_its_redistribution() {
    let spec = ProblemSpec::new(Shape::unit_sphere(), LawSpec::Drop, 0.05).with_nodes(16);
    let opts = TransientOptions {
        t_max: 2.0,
        ..TransientOptions::default()
    };
    insta::assert_debug_snapshot!(transient(spec, opts));
}

#[test]
fn newton_for_the_mooney_sphere_from_its_reference_shape() {
    let spec =
        ProblemSpec::new(Shape::unit_sphere(), LawSpec::Mooney { psi: 0.5 }, 0.05).with_nodes(16);
    let iterations = one_thread(|| {
        let problem = spec.build().expect("a valid problem");
        let opts = NewtonOptions::default();
        let state = solve_steady(&problem, problem.reference_meridian(), &opts).expect("steady");
        state.residuals.len() - 1
    });
    insta::assert_debug_snapshot!(iterations);
}
