//! The resolution study of a fold, written once for both discretisations: the folds found at
//! increasing resolutions (nodes N of the meridian, degree p of the surface map) give Ω_c with
//! its error bar by the one rule ([`MeshEstimate`]), and D at the fold and the null vector's
//! shape by the same rule where the discretisation reports them; a converged Ω_c whose D or
//! null vector wanders is not one fold ([`FoldStudy::disagreement`]).

use super::estimate::{MeshEstimate, ACCURACY_FLOOR};

/// A fold at one resolution, as the study reads it.
pub trait FoldAtResolution {
    /// Ω_c, when the search found one (refined or not).
    fn ca(&self) -> Option<f64>;
    /// True when the search converged to the fold (its Ω_c is not only the best point found).
    fn refined(&self) -> bool;
    /// D at the fold, when the discretisation pins the fold's position well enough to study it.
    fn deformation(&self) -> Option<f64> {
        None
    }
    /// A resolution-independent shape of the fold's null vector, when known.
    fn mode(&self) -> Option<f64> {
        None
    }
}

/// The study of the folds at increasing resolutions.
#[derive(Debug, Clone, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct FoldStudy {
    /// Ω_c with its error bar, when every resolution has a fold; not converged when a fold is
    /// not refined or the resolutions did not find the same fold.
    pub ca: Option<MeshEstimate>,
    /// D at the fold by the same rule (floor [`POINT_FLOOR`]), when every fold reports it.
    pub deformation: Option<MeshEstimate>,
    /// The null vector's shape by the same rule (floor [`POINT_FLOOR`]), when every fold
    /// reports it.
    pub mode: Option<MeshEstimate>,
    /// Why the resolutions are not the same fold, if they are not.
    pub disagreement: Option<String>,
}

/// The study of `folds` found at the increasing `resolutions`.
pub fn study_folds(resolutions: &[usize], folds: &[&dyn FoldAtResolution]) -> FoldStudy {
    let proper = folds.len() == resolutions.len() && folds.iter().all(|f| f.refined());
    let sequence = |value: &dyn Fn(&dyn FoldAtResolution) -> Option<f64>, floor: f64| {
        let values: Option<Vec<f64>> = folds.iter().map(|f| value(*f)).collect();
        values
            .filter(|v| v.len() == resolutions.len())
            .and_then(|v| MeshEstimate::with_floor(resolutions, &v, proper, floor))
    };
    let mut ca = sequence(&|f| f.ca(), ACCURACY_FLOOR);
    let deformation = sequence(&|f| f.deformation(), POINT_FLOOR);
    let mode = sequence(&|f| f.mode(), POINT_FLOOR);
    let disagreement = same_fold(ca.as_ref(), deformation.as_ref(), mode.as_ref());
    if let (Some(e), Some(_)) = (ca.as_mut(), &disagreement) {
        e.converged = false;
    }
    FoldStudy {
        ca,
        deformation,
        mode,
        disagreement,
    }
}

/// The accuracy floor of D and of the null vector's shape at the fold: the extended system
/// pins the fold's position along the branch to its step tolerance
/// (capsim's `solve::fold_system::STEP_TOLERANCE`, 1e-7), and both are first-order in it
/// (the values measured: docs/defaults.md, "The fold and its study").
pub const POINT_FLOOR: f64 = 1e-6;

/// Largest change of D or of the null vector's shape δb/δa at the fold between the two finest
/// resolutions (relative to max(|value|, 1)) that can still be the same fold when the changes
/// do not shrink. D and the null vector converge more slowly than Ω_c (first order in the
/// fold's position, Ω second order; the changes measured: docs/defaults.md).
pub const SAME_FOLD_TOLERANCE: f64 = 1e-3;

/// Why a converged Ω_c may still not be one fold: D at the fold or the null vector's shape
/// changing by more than [`SAME_FOLD_TOLERANCE`] without converging (two
/// resolutions can agree on Ω at different points of a flat maximum).
fn same_fold(
    ca: Option<&MeshEstimate>,
    deformation: Option<&MeshEstimate>,
    mode: Option<&MeshEstimate>,
) -> Option<String> {
    if !ca.is_some_and(|e| e.converged) {
        return None;
    }
    let check = |name: &str, e: Option<&MeshEstimate>| {
        let apart = |e: &MeshEstimate| e.error > SAME_FOLD_TOLERANCE * e.value.abs().max(1.0);
        e.filter(|e| !e.converged && apart(e)).map(|e| {
            format!(
                "Ω_c converges but {name} at the fold does not (finest {:.6}, last change {:.1e}): \
                 the resolutions may have found different points",
                e.value, e.error
            )
        })
    };
    check("D", deformation).or_else(|| check("the null vector's shape δb/δa", mode))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_fold_whose_d_wanders_is_not_the_same_fold() {
        let nodes = [16, 20, 24];
        let ca = MeshEstimate::from_sequence(&nodes, &[0.0381, 0.038101, 0.0381011], true);
        // D changing in the third digit without converging: different points.
        let wandering = MeshEstimate::with_floor(&nodes, &[0.573, 0.575, 0.572], true, 1e-6);
        let verdict = same_fold(ca.as_ref(), wandering.as_ref(), None);
        assert!(verdict.is_some_and(|v| v.contains("D at the fold")));
        // D still changing slowly, by 1.5e-4 (the oblate spheroid at N ≤ 24): the same fold.
        let slow = MeshEstimate::with_floor(&nodes, &[0.8349, 0.83505, 0.8349], true, 1e-6);
        assert_eq!(same_fold(ca.as_ref(), slow.as_ref(), None), None);
        // Ω_c itself not converged: its own verdict says so.
        let wild = MeshEstimate::from_sequence(&nodes, &[0.03, 0.04, 0.02], true);
        assert_eq!(same_fold(wild.as_ref(), wandering.as_ref(), None), None);
    }
}
