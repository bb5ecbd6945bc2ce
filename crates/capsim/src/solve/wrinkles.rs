//! The short waves of a transient's node positions: the spectral filter that damps them (a
//! stated regularisation, [`crate::solve::transient::SpectralFilter`]) and the roughness that
//! measures them. A membrane without bending stiffness wrinkles under compression at a rate
//! that grows with the wavenumber (see [`crate::solve::transient::MAX_VOLUME_DRIFT`]); the
//! wrinkles live in the upper half of the positions' trigonometric spectrum, where a smooth
//! (analytic) shape has only its exponentially small tail.

use crate::bim::spectral::{coefficient_matrix, filtered_evaluation_matrix, Matrix, Parity};

/// The spectral filter of the node positions: one matrix per class (x: cos odd, r: sin odd),
/// nodal values to filtered nodal values. The modes η = k/M above the cut η_c are damped by
/// exp(−36 ((η − η_c)/(1 − η_c))²) (to round-off at the last mode).
pub(crate) struct PositionFilter {
    axial: Matrix,
    radial: Matrix,
}

impl PositionFilter {
    /// The filter with cut η_c on the material labels of M nodes.
    pub(crate) fn new(labels: &[f64], cut: f64) -> Self {
        let m = labels.len();
        let factor = move |k: usize| {
            let eta = k as f64 / m as f64;
            if eta <= cut {
                1.0
            } else {
                (-36.0 * ((eta - cut) / (1.0 - cut)).powi(2)).exp()
            }
        };
        PositionFilter {
            axial: filtered_evaluation_matrix(Parity::CosOdd, m, labels, 0, &factor),
            radial: filtered_evaluation_matrix(Parity::SinOdd, m, labels, 0, &factor),
        }
    }

    /// Filters the node positions y = (x, r) in place.
    pub(crate) fn apply(&self, y: &mut [f64]) {
        let m = y.len() / 2;
        let x = self.axial.apply(&y[..m]);
        let r = self.radial.apply(&y[m..]);
        y[..m].copy_from_slice(&x);
        y[m..].copy_from_slice(&r);
    }
}

/// The roughness of the node positions: the amplitude of the upper half of their spectrum,
/// `(Σ_{k ≥ M/2} a_k² + b_k²)^{1/2}` with x = Σ a_k cos((2k+1)t) and r = Σ b_k sin((2k+1)t)
/// on the M nodes of the quarter meridian (units of the length scale, the equivalent radius).
/// On the nodes' uniform labels this is the part of the shape the resolution cannot claim to
/// resolve: small on a smooth shape, growing by orders of magnitude when the membrane
/// wrinkles (the values measured: docs/defaults.md, at
/// [`crate::solve::transient::MAX_ROUGHNESS`]).
pub(crate) struct Roughness {
    axial: Matrix,
    radial: Matrix,
}

impl Roughness {
    /// The measure on M nodes.
    pub(crate) fn new(m: usize) -> Self {
        Roughness {
            axial: coefficient_matrix(Parity::CosOdd, m),
            radial: coefficient_matrix(Parity::SinOdd, m),
        }
    }

    /// The roughness of the node positions y = (x, r), and the ratio of its mean square per
    /// mode to that of the band below, k in [M/4, M/2) (root of): a smooth shape's spectrum
    /// decays, so the ratio is below 1 however coarse the resolution (1 for a flat spectrum);
    /// wrinkles grow fastest at the shortest waves and turn the spectrum up (ratio above 1).
    pub(crate) fn of(&self, y: &[f64]) -> (f64, f64) {
        let m = y.len() / 2;
        let a = self.axial.apply(&y[..m]);
        let b = self.radial.apply(&y[m..]);
        let amplitude = |range: std::ops::Range<usize>| {
            a[range.clone()]
                .iter()
                .chain(&b[range])
                .map(|c| c * c)
                .sum::<f64>()
                .sqrt()
        };
        let (upper, below) = (amplitude(m / 2..m), amplitude(m / 4..m / 2));
        let per_mode = ((m / 4) as f64 / (m - m / 2) as f64).sqrt();
        (upper, per_mode * upper / below.max(f64::MIN_POSITIVE))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::bim::spectral::node_labels;

    /// Positions made of one mode k of amplitude ε (x) over the unit circle's x = cos t,
    /// r = sin t: the roughness is ε for k in the upper half and 0 (to round-off) below.
    #[test]
    fn the_roughness_is_the_amplitude_of_the_upper_modes() {
        let m = 16;
        let t = node_labels(m);
        let rough = Roughness::new(m);
        for (k, expected) in [(3usize, 0.0), (8, 1e-3), (15, 1e-3)] {
            let mut y: Vec<f64> = t.iter().map(|t| t.cos()).collect();
            y.extend(t.iter().map(|t| t.sin()));
            for (j, tj) in t.iter().enumerate() {
                y[j] += 1e-3 * ((2 * k + 1) as f64 * tj).cos();
            }
            let got = rough.of(&y).0;
            assert!((got - expected).abs() < 1e-14, "k = {k}: {got:e}");
        }
    }

    /// The filter keeps the modes below the cut and removes the last one to round-off.
    #[test]
    fn the_filter_keeps_low_modes_and_removes_the_last() {
        let m = 16;
        let t = node_labels(m);
        let filter = PositionFilter::new(&t, 0.5);
        let mut y: Vec<f64> = t
            .iter()
            .map(|t| t.cos() + 1e-3 * (31.0 * t).cos())
            .collect();
        y.extend(t.iter().map(|t| t.sin()));
        filter.apply(&mut y);
        for (j, tj) in t.iter().enumerate() {
            assert!((y[j] - tj.cos()).abs() < 1e-14, "{}", y[j] - tj.cos());
            assert!((y[m + j] - tj.sin()).abs() < 1e-14);
        }
    }
}
