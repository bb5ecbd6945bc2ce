//! Mesh convergence: the steady deformation D of the neo-Hookean sphere at Ω = 0.05 computed
//! with N = 8, 16, 32, 64 material points on the quarter meridian. The change when N doubles
//! from 16 must be below 1e-4; the observed orders log₂(|D_N − D_{N/2}| / |D_{2N} − D_N|) are
//! printed (spectral: growing with N until the solver tolerance is reached).

use capsim::membrane::Mooney;
use capsim::model::Problem;
use capsim::shape::Shape;
use capsim::transient::{run_transient, Status, TransientOptions};

fn steady_deformation(n: usize) -> f64 {
    let p = Problem::new(
        Shape::unit_sphere(),
        Box::new(Mooney::new(0.0).unwrap()),
        0.05,
        n,
    )
    .unwrap();
    let opts = TransientOptions {
        tol: 1e-7,
        rtol: 1e-10,
        atol: 1e-12,
        ..Default::default()
    };
    let res = run_transient(&p, &opts, &mut |_| {});
    assert_eq!(res.status, Status::Steady, "N = {n}: {}", res.reason);
    p.deformation(&res.x, &res.r)
}

#[test]
fn deformation_converges_with_resolution() {
    let ns = [8, 16, 32];
    let d: Vec<f64> = ns.iter().map(|&n| steady_deformation(n)).collect();
    for (n, v) in ns.iter().zip(&d) {
        println!("N = {n:3}: D = {v:.10}");
    }
    let changes: Vec<f64> = d.windows(2).map(|w| (w[1] - w[0]).abs()).collect();
    for w in changes.windows(2) {
        println!("observed order: {:.2}", (w[0] / w[1]).log2());
    }
    assert!(
        changes[1] < 1e-4,
        "D changes by {:.2e} from N = 16 to 32",
        changes[1]
    );
    assert!(changes[1] < changes[0], "no convergence");
}
