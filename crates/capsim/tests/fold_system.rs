//! The fold as an extended system (`solve::fold_system`): from the branch point nearest the
//! fold, Newton on [F; g] converges (quadratically until the Jacobian's accuracy), to the
//! maximum of Ω along the branch found by Brent's method on Ω(a) (an independent route: the
//! same discrete equations, no second derivatives), and the branch reports that fold.

use capsim::geometry::shape::Shape;
use capsim::problem::{LawSpec, ProblemSpec};
use capsim::solve::continuation::{trace_branch, ContinuationOptions};
use capsim::solve::fold_system::solve_fold_system;

#[test]
fn the_extended_system_converges_to_the_maximum_of_the_branch() {
    let opts = ContinuationOptions {
        stability: false,
        ..ContinuationOptions::default()
    };
    // Snapshot: the Newton iterations to convergence from the branch's largest-Ω point.
    for (law, lambda, nodes, iterations) in [
        (LawSpec::Drop, 1.0, 16, 4),
        (LawSpec::NeoHookean, 1.0, 16, 4),
        (LawSpec::Mooney { psi: 1.0 }, 1.0, 16, 3),
        (LawSpec::Drop, 5.0, 24, 4),
    ] {
        let p = ProblemSpec {
            viscosity_ratio: lambda,
            ..ProblemSpec::new(Shape::unit_sphere(), law, opts.ca_start)
        }
        .with_nodes(nodes)
        .build()
        .unwrap();
        let b = trace_branch(&p, &opts, &mut |_| {}).unwrap();
        let fold = b.fold.expect("a fold");
        let nearest = b
            .points
            .iter()
            .max_by(|q, r| q.ca.total_cmp(&r.ca))
            .expect("points");
        let s = solve_fold_system(&p, &nearest.unknowns());
        let s = s.unwrap();
        let ca = s.unknowns.capillary_number;
        println!(
            "{} λ = {lambda} N = {nodes}: Ω_c {ca:.14} (Brent {:.14}, difference {:.1e}), \
             residuals {:?}",
            law.name(),
            fold.maximum,
            ca - fold.maximum,
            s.residuals
        );
        assert_eq!(s.residuals.len(), iterations, "{:?}", s.residuals);
        // Reached: 3e-13 … 3.4e-12 (Brent's best point lies below the maximum by κ δa²/2).
        assert!(
            (ca - fold.maximum).abs() < 3e-11,
            "{ca} vs {}",
            fold.maximum
        );
        // The branch's fold is the extended system's, from Brent's best point.
        assert!((ca - fold.ca).abs() < 1e-14, "{ca} vs {}", fold.ca);
        assert!(fold.refined() && fold.residual.is_some(), "{fold:?}");
    }
}
