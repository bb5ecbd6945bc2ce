//! The fold of the steady branch (the critical capillary number): along the pseudo-arclength
//! branch dΩ/ds changes sign at the fold and exactly one eigenvalue of the linearised dynamics
//! crosses zero there; Ω_c does not depend on the continuation step; the drop branch starts on
//! Taylor's slope 105/32; and transient runs (the paper's procedure, an independent algorithm)
//! are steady just below Ω_c and burst just above.

use capsim::continuation::{trace_branch, ContinuationOptions};
use capsim::membrane::law_from_name;
use capsim::model::Problem;
use capsim::shape::Shape;
use capsim::transient::{run_transient, Status, TransientOptions};

fn sphere(law: &str, n: usize, ca: f64) -> Problem {
    Problem::new(
        Shape::unit_sphere(),
        law_from_name(law, 0.0, 1.0).unwrap(),
        ca,
        n,
    )
    .unwrap()
}

#[test]
fn fold_slope_sign_change_and_one_eigenvalue_crosses() {
    let b = trace_branch(
        &sphere("neo-hookean", 16, 0.01),
        &ContinuationOptions::default(),
        &mut |_| {},
    )
    .unwrap();
    let fold = b.fold.expect("a fold");
    println!(
        "Ω_c = {:.8}, D = {:.5}, λ_s = {:.4}",
        fold.ca, fold.deformation, fold.max_stretch
    );
    let before: Vec<_> = b.points.iter().filter(|p| p.ca_slope > 0.0).collect();
    let after: Vec<_> = b.points.iter().filter(|p| p.ca_slope < 0.0).collect();
    assert!(!before.is_empty() && !after.is_empty());
    assert!(
        before.iter().all(|p| p.unstable_modes == 0),
        "stable branch before the fold"
    );
    assert!(
        after.iter().all(|p| p.unstable_modes == 1),
        "one unstable mode after the fold"
    );
    assert!(
        b.points.iter().all(|p| p.ca <= fold.ca + 1e-9),
        "Ω_c is the largest Ω on the branch"
    );
}

#[test]
fn critical_ca_does_not_depend_on_the_step() {
    let base = ContinuationOptions::default();
    let p = sphere("neo-hookean", 12, 0.01);
    let a = trace_branch(&p, &base, &mut |_| {})
        .unwrap()
        .fold
        .unwrap()
        .ca;
    let b = trace_branch(
        &p,
        &ContinuationOptions {
            max_step: 0.03,
            ..base
        },
        &mut |_| {},
    )
    .unwrap()
    .fold
    .unwrap()
    .ca;
    println!("Ω_c = {a:.10} (max step 0.08), {b:.10} (max step 0.03)");
    assert!((a - b).abs() < 1e-8);
}

#[test]
fn drop_branch_starts_on_taylors_slope() {
    let opts = ContinuationOptions {
        ca_start: 0.001,
        ..Default::default()
    };
    let b = trace_branch(&sphere("drop", 16, 0.01), &opts, &mut |_| {}).unwrap();
    let p = &b.points[0];
    let slope = p.deformation / p.ca;
    println!("D/Ca at Ca = {}: {slope:.5} (Taylor 3.28125)", p.ca);
    assert!((slope / (105.0 / 32.0) - 1.0).abs() < 0.01);
}

#[test]
fn transients_bracket_the_fold() {
    let fold = trace_branch(
        &sphere("neo-hookean", 16, 0.01),
        &ContinuationOptions::default(),
        &mut |_| {},
    )
    .unwrap()
    .fold
    .unwrap()
    .ca;
    let opts = TransientOptions::default();
    // N = 24 for the transients: at N = 16 the discrete steady state near the fold is
    // resolution-limited at a speed ~1e-6 (the default tolerance).
    let below = run_transient(&sphere("neo-hookean", 24, fold - 0.002), &opts, &mut |_| {});
    let above = run_transient(&sphere("neo-hookean", 24, fold + 0.002), &opts, &mut |_| {});
    println!(
        "Ω_c = {fold:.6}: at −0.002 {:?}, at +0.002 {:?} ({})",
        below.status, above.status, above.reason
    );
    assert_eq!(below.status, Status::Steady);
    assert_eq!(above.status, Status::Burst);
}

/// The paper's (3.10a) as printed, q_s/λ_s², is a misprint: with it the sphere's branch folds
/// far below the paper's own bounds 0.083 < Ω_c < 0.086 (Table 2), without it just below them.
#[test]
fn printed_tangential_load_contradicts_table_2() {
    let opts = ContinuationOptions::default();
    let fold = |paper: bool| {
        let p = sphere("neo-hookean", 12, 0.01).with_paper_qs_factor(paper);
        trace_branch(&p, &opts, &mut |_| {})
            .unwrap()
            .fold
            .expect("a fold")
            .ca
    };
    let (printed, ours) = (fold(true), fold(false));
    println!("Ω_c with q_s/λ_s²: {printed:.5}; with q_s: {ours:.5}");
    assert!(printed < 0.05, "{printed}");
    assert!((ours - 0.0845).abs() < 0.005, "{ours}");
}
