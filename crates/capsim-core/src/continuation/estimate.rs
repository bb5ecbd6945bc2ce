//! The one error-bar rule of capsim: a value computed at increasing resolutions (nodes N of the
//! axisymmetric meridian, degree p of the spherical-harmonic surface), its observed order,
//! Richardson estimate and error bar, and whether the study converged.

/// A value computed at increasing resolutions, with the error bar of the finest.
#[derive(Debug, Clone, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct MeshEstimate {
    /// The value at the finest resolution.
    pub value: f64,
    /// Error bar of `value`: the larger of the last change and the distance to the Richardson
    /// estimate.
    pub error: f64,
    /// Richardson extrapolation with the observed order (`value` when no order is observed).
    pub richardson: f64,
    /// Observed order of convergence from the last three resolutions, when the changes are
    /// nonzero.
    pub order: Option<f64>,
    /// True when every value was computed properly (see [`MeshEstimate::from_sequence`]) and
    /// either the observed order exceeds 1 (the changes contract faster than first order, so
    /// the last change bounds the error of the finest value) or the values agree within the
    /// accuracy floor ([`MeshEstimate::at_floor`]).
    pub converged: bool,
    /// True when the last two changes are both below [`ACCURACY_FLOOR`] × |value|: the values
    /// have converged in N to the accuracy of one computation, where their changes are noise
    /// and no order can be observed; the error bar is then at least the floor.
    pub at_floor: bool,
}

/// The relative accuracy of one computed value independent of the resolution (Newton's
/// tolerance 1e-10, finite-difference Jacobians, Gauss order 8 per panel: docs/defaults.md).
/// Three resolutions agreeing within it
/// have converged to it; their error bar is never below it.
pub const ACCURACY_FLOOR: f64 = 1e-8;

impl MeshEstimate {
    /// The error-bar rule of capsim, used by every mesh study. `nodes` strictly increasing
    /// (at least three), `values` the results there. With the last two changes
    /// `d₁ = |w₂ − w₁|`, `d₂ = |w₃ − w₂|` and ratio ρ = N₃/N₂: order `p = ln(d₁/d₂)/ln ρ`,
    /// Richardson `w₃ + (w₃ − w₂)/(ρᵖ − 1)`, error `max(d₂, |Richardson − w₃|)`. Converged when
    /// `proper` (e.g. every fold refinement converged) and `p > 1`: two resolutions agreeing
    /// exactly (no order), changes that do not shrink or shrink only algebraically slowly are
    /// reported as not converged — unless both changes are below the accuracy floor
    /// `F = ACCURACY_FLOOR·|w₃|`: then converged at the floor, no extrapolation (Richardson =
    /// w₃) and error `max(d₁, d₂, F)`. Returns `None` with fewer than three values or
    /// non-increasing nodes.
    pub fn from_sequence(nodes: &[usize], values: &[f64], proper: bool) -> Option<MeshEstimate> {
        Self::with_floor(nodes, values, proper, ACCURACY_FLOOR)
    }

    /// [`MeshEstimate::from_sequence`] with the accuracy floor `floor` (relative) instead of
    /// [`ACCURACY_FLOOR`], for a quantity computed less accurately than Ω_c.
    pub fn with_floor(
        nodes: &[usize],
        values: &[f64],
        proper: bool,
        floor: f64,
    ) -> Option<MeshEstimate> {
        let n = values.len();
        if n < 3 || nodes.len() != n || nodes.windows(2).any(|w| w[1] <= w[0]) {
            return None;
        }
        let (w1, w2, w3) = (values[n - 3], values[n - 2], values[n - 1]);
        let (d1, d2) = ((w2 - w1).abs(), (w3 - w2).abs());
        let ratio = nodes[n - 1] as f64 / nodes[n - 2] as f64;
        let order = (d1 > 0.0 && d2 > 0.0).then(|| (d1 / d2).ln() / ratio.ln());
        let finite = values.iter().all(|v| v.is_finite());
        let floor = floor * w3.abs();
        if finite && d1 <= floor && d2 <= floor {
            return Some(MeshEstimate {
                value: w3,
                error: d1.max(d2).max(floor),
                richardson: w3,
                order,
                converged: proper,
                at_floor: true,
            });
        }
        let richardson = match order {
            Some(p) if p.is_finite() && p > 0.0 => w3 + (w3 - w2) / (ratio.powf(p) - 1.0),
            _ => w3,
        };
        Some(MeshEstimate {
            value: w3,
            error: d2.max((richardson - w3).abs()),
            richardson,
            order,
            converged: finite && proper && order.is_some_and(|p| p > 1.0),
            at_floor: false,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn geometric_convergence_gives_a_contracting_estimate() {
        // w(N) = 1 + 2^{−N/4}: changes shrink, the error bar covers the true error.
        let nodes = [16, 20, 24];
        let values: Vec<f64> = nodes
            .iter()
            .map(|&n| 1.0 + 0.5f64.powf(n as f64 / 4.0))
            .collect();
        let e = MeshEstimate::from_sequence(&nodes, &values, true).unwrap();
        assert!(e.converged);
        assert!(e.error >= (e.value - 1.0).abs());
    }

    #[test]
    fn growing_changes_are_not_converged_and_equal_values_carry_the_floor() {
        let nodes = [16, 20, 24];
        // Three resolutions agreeing exactly: at the floor, never a zero error bar.
        let equal = MeshEstimate::from_sequence(&nodes, &[1.0, 1.0, 1.0], true).unwrap();
        assert!(equal.at_floor && equal.error == ACCURACY_FLOOR);
        assert!(
            !MeshEstimate::from_sequence(&nodes, &[1.0, 1.1, 1.3], true)
                .unwrap()
                .converged
        );
        assert!(
            !MeshEstimate::from_sequence(&nodes, &[1.0, 1.1, 1.15], false)
                .unwrap()
                .converged
        );
        // Changes 0.1 then 0.09: order 0.58 with ρ = 1.2, slower than first order.
        assert!(
            !MeshEstimate::from_sequence(&nodes, &[1.0, 1.1, 1.19], true)
                .unwrap()
                .converged
        );
        assert!(MeshEstimate::from_sequence(&[16, 16, 24], &[1.0, 1.1, 1.15], true).is_none());
    }

    #[test]
    fn values_agreeing_within_the_floor_are_converged_with_the_floor_as_error() {
        let nodes = [16, 20, 24];
        // Changes 5e-10 then 5e-10 (noise) on a value of 0.06: the floor is 6e-10.
        let e = MeshEstimate::from_sequence(&nodes, &[0.06, 0.0600000005, 0.06], true).unwrap();
        assert!(e.converged && e.at_floor);
        assert_eq!(e.richardson, 0.06);
        assert!((e.error - 6e-10).abs() < 1e-20);
        // Changes above the floor that do not shrink are still not converged.
        let e = MeshEstimate::from_sequence(&nodes, &[0.06, 0.06000001, 0.06], true).unwrap();
        assert!(!e.converged && !e.at_floor);
        // Nor is a study with an improper value.
        let e = MeshEstimate::from_sequence(&nodes, &[0.06, 0.06, 0.06], false).unwrap();
        assert!(!e.converged && e.at_floor);
    }
}
