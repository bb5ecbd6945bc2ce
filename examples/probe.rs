use capsim::discretization::Discretization;
use capsim::exact::rigid_prolate_traction;
use capsim::flow::{Elongational, ImposedFlow};
use capsim::geometry::Geometry;
use capsim::shape::{Shape, ShapeKind};
use capsim::single_layer::single_layer_velocity;
fn main() {
    let args: Vec<usize> = std::env::args().skip(1).map(|a| a.parse().unwrap()).collect();
    let (m, ng) = (args[0], args[1]);
    let shape = Shape::isovolumic(ShapeKind::Spheroid, 4.0).unwrap();
    let disc = Discretization::new(m, ng);
    let (x, r): (Vec<f64>, Vec<f64>) = disc.labels.iter().map(|&t| { let p = shape.point(t); (p.x, p.r) }).unzip();
    let geom = Geometry::new(&disc, &x, &r);
    let (t1, t2) = rigid_prolate_traction(shape.a, shape.b).unwrap();
    let gx: Vec<f64> = geom.normal.iter().map(|n| -t1 * n.0).collect();
    let gr: Vec<f64> = geom.normal.iter().map(|n| -t2 * n.1).collect();
    let (vx, vr) = single_layer_velocity(&disc, &x, &r, &gx, &gr);
    for j in 0..m { let (ux, ur) = Elongational.velocity(x[j], r[j]); println!("{j} x={:.4} r={:.4} ex={:.2e} er={:.2e}", x[j], r[j], vx[j]+ux, vr[j]+ur); }
}
