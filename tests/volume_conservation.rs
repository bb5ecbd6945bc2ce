//! Volume conservation: the single-layer velocity of any load has zero net flux through the
//! surface, so the enclosed volume is an invariant of the transient (exact for the continuous
//! problem). At default settings the relative drift over a whole run must stay below 1e-6, for
//! a capsule and for a drop (whose nodes are also redistributed along the meridian).

use capsim::membrane::law_from_name;
use capsim::model::Problem;
use capsim::shape::{Shape, ShapeKind};
use capsim::transient::{run_transient, Status, TransientOptions};

fn drift(shape: Shape, law: &str, ca: f64) -> f64 {
    let p = Problem::new(shape, law_from_name(law, 0.0, 1.0).unwrap(), ca, 32).unwrap();
    let res = run_transient(&p, &TransientOptions::default(), &mut |_| {});
    assert_eq!(res.status, Status::Steady, "{}", res.reason);
    let v0 = shape.volume();
    let d = (p.volume(&res.x, &res.r) - v0) / v0;
    println!(
        "{law} {:?} Ω = {ca}: D = {:.6}, volume drift {d:.2e}",
        shape.kind,
        p.deformation(&res.x, &res.r)
    );
    d
}

#[test]
fn capsule_volume_is_conserved() {
    assert!(drift(Shape::unit_sphere(), "neo-hookean", 0.05).abs() < 1e-6);
}

#[test]
fn oblate_capsule_volume_is_conserved() {
    let s = Shape::isovolumic(ShapeKind::Spheroid, 0.75).unwrap();
    assert!(drift(s, "neo-hookean", 0.04).abs() < 1e-6);
}

#[test]
fn drop_volume_is_conserved() {
    assert!(drift(Shape::unit_sphere(), "drop", 0.05).abs() < 1e-6);
}
