use capsim::membrane::Mooney;
use capsim::model::Problem;
use capsim::shape::{Shape, ShapeKind};
fn main() {
    let n: usize = std::env::args().nth(1).unwrap().parse().unwrap();
    let problem = Problem::new(
        Shape::unit_sphere(),
        Box::new(Mooney::new(0.0).unwrap()),
        0.05,
        n,
    )
    .unwrap();
    let s = Shape::isovolumic(ShapeKind::Spheroid, 1.5).unwrap();
    let (x, r): (Vec<f64>, Vec<f64>) = problem
        .disc
        .labels
        .iter()
        .map(|&t| {
            let p = s.point(t);
            (p.x, p.r)
        })
        .unzip();
    let t0 = std::time::Instant::now();
    let reps = 20;
    for _ in 0..reps {
        std::hint::black_box(problem.evaluate(&x, &r));
    }
    println!(
        "{:.3} ms per eval",
        t0.elapsed().as_secs_f64() * 1e3 / reps as f64
    );
}
