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

/// SplitMix64 and Box–Muller: reproducible standard normal deviates.
pub struct Normal(pub u64);

impl Normal {
    fn uniform(&mut self) -> f64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        ((z ^ (z >> 31)) >> 11) as f64 / (1u64 << 53) as f64
    }

    /// The next standard normal deviate.
    pub fn next(&mut self) -> f64 {
        let (u, v) = (self.uniform().max(1e-300), self.uniform());
        (-2.0 * u.ln()).sqrt() * (2.0 * std::f64::consts::PI * v).cos()
    }
}
