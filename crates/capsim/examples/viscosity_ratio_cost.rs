//! The cost of one velocity evaluation at λ = 5 against λ = 1 (the double layer's assembly and
//! solve against the single layer alone), on a 1.5:1 spheroid at N = 32 and 64: evaluations at
//! the two λ interleaved, so that the machine's drift cancels in each ratio; the median ratio of
//! 40 pairs is printed with the medians.
//!
//! Run: `cargo run --release --example viscosity_ratio_cost`

use capsim::geometry::meridian::Meridian;
use capsim::geometry::shape::{Shape, ShapeKind};
use capsim::problem::{LawSpec, ProblemSpec};
use std::time::Instant;

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(f64::total_cmp);
    v[v.len() / 2]
}

fn main() -> Result<(), capsim::CapsimError> {
    for n in [32, 64] {
        let build = |lambda: f64| {
            ProblemSpec {
                viscosity_ratio: lambda,
                ..ProblemSpec::new(Shape::unit_sphere(), LawSpec::NeoHookean, 0.05)
            }
            .with_nodes(n)
            .build()
        };
        let (one, five) = (build(1.0)?, build(5.0)?);
        let shape = Shape::isovolumic(ShapeKind::Spheroid, 1.5)?;
        let (x, r) = shape.node_positions(one.discretization().labels());
        let m = Meridian::new(x, r);
        let time = |p: &capsim::problem::Problem| {
            let t = Instant::now();
            std::hint::black_box(p.evaluate(std::hint::black_box(&m)));
            t.elapsed().as_secs_f64()
        };
        // Warm up (the interpolation tables are built on first use).
        time(&one);
        time(&five);
        let (mut t1, mut t5, mut ratio) = (vec![], vec![], vec![]);
        for _ in 0..40 {
            let (a, b) = (time(&one), time(&five));
            t1.push(a);
            t5.push(b);
            ratio.push(b / a);
        }
        println!(
            "N = {n}: λ = 1 {:.3} ms, λ = 5 {:.3} ms (medians); median ratio {:.2}",
            1e3 * median(t1),
            1e3 * median(t5),
            median(ratio)
        );
    }
    Ok(())
}
