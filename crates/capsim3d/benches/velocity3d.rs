//! Benchmarks (divan): one velocity evaluation of a deformed neo-Hookean capsule in simple
//! shear (membrane load on the dealiasing grid + the single layer with its rotated singular
//! quadrature) at degree p = 8, 12, 16, 24, and the membrane load alone.
//!
//! Run: `cargo bench -p capsim3d --bench velocity3d` (`RAYON_NUM_THREADS=1` for one core).

use capsim::membrane::Mooney;
use capsim3d::capsule::{Problem, ReferenceShape, Resolution};
use capsim3d::flow::LinearFlow;
use capsim3d::surface::{rotation, Surface};

fn main() {
    divan::main();
}

/// The capsule at degree p and a deformed state: the turned isovolumic 1.5 : 1 : 0.8 ellipsoid.
fn deformed(p: usize) -> (Problem, Surface) {
    let law = Box::new(Mooney::new(0.0).unwrap());
    let capsule = Problem::new(
        ReferenceShape::Sphere,
        law,
        LinearFlow::simple_shear(),
        0.1,
        Resolution::new(p),
    )
    .unwrap();
    let c = 1.0 / (1.5 * 0.8f64);
    let surface = Surface::ellipsoid(
        capsule.transform(),
        [1.5, 0.8, c],
        &rotation([0.0, 0.0, 1.0], 0.5),
    );
    (capsule, surface)
}

#[divan::bench(args = [8, 12, 16, 24])]
fn velocity(bencher: divan::Bencher, p: usize) {
    let (capsule, surface) = deformed(p);
    bencher.bench(|| capsule.velocity(divan::black_box(&surface)));
}

#[divan::bench(args = [8, 16, 24])]
fn membrane_load(bencher: divan::Bencher, p: usize) {
    let (capsule, surface) = deformed(p);
    bencher.bench(|| capsule.membrane().state(divan::black_box(&surface)));
}
