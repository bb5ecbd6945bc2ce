//! The paper's Table 1 test: the rigid prolate spheroid held in the elongational flow with its
//! exact traction, its surface velocity by the paper's low-order scheme (which should vanish).

use crate::bim::low_order::{single_layer_at, EvenMeridian, SingularTreatment};
use crate::validation::exact::rigid_prolate_traction;

/// The Table 1 test on the rigid prolate spheroid (a, b) held in `v∞ = (2x, −r)` with its
/// exact traction ([`rigid_prolate_traction`]): the surface velocity at the
/// points I = 0 (equator) … n (pole), divided by max |v∞| on the surface. Exactly zero for an
/// exact quadrature. `None` for an oblate body.
pub fn rigid_spheroid_velocity(
    a: f64,
    b: f64,
    n: usize,
    treatment: SingularTreatment,
) -> Option<Vec<(f64, f64)>> {
    let (t1, t2) = rigid_prolate_traction(a, b)?;
    let mer = EvenMeridian::spheroid(a, b, n);
    let g: Vec<(f64, f64)> = mer
        .normal
        .iter()
        .map(|&(nx, nr)| (-t1 * nx, -t2 * nr))
        .collect();
    let scale = (2.0 * a).max(b);
    Some(
        (0..=n)
            .map(|i_paper| {
                let k = n - i_paper;
                let (vx, vr) = single_layer_at(&mer, &g, k, treatment);
                ((vx + 2.0 * mer.x[k]) / scale, (vr - mer.r[k]) / scale)
            })
            .collect(),
    )
}
