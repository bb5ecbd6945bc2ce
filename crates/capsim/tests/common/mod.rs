//! Shared set-up of the validation tests: problems built from the specification.
#![allow(dead_code)]

use capsim::geometry::shape::Shape;
use capsim::problem::{LawSpec, Problem, ProblemSpec};

/// The problem of `shape` with `law` at Ω = `ca` on `nodes` nodes (other settings default).
pub fn problem(shape: Shape, law: LawSpec, ca: f64, nodes: usize) -> Problem {
    ProblemSpec::new(shape, law, ca)
        .with_nodes(nodes)
        .build()
        .expect("a valid problem")
}

/// The unit sphere with `law` at Ω = `ca` on `nodes` nodes.
pub fn sphere(law: LawSpec, ca: f64, nodes: usize) -> Problem {
    problem(Shape::unit_sphere(), law, ca, nodes)
}
