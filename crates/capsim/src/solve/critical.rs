//! The critical capillary number by a mesh study: the branch traced at increasing nodes N,
//! its fold at each, and Ω_c with its error bar by the engine's resolution study
//! ([`capsim_core::continuation::study_folds`]).

use crate::error::CapsimError;
use crate::problem::ProblemSpec;
use crate::solve::branch::{Branch, BranchPoint, Fold};
use crate::solve::continuation::{trace_branch, ContinuationOptions};
use capsim_core::continuation::study_folds;
pub use capsim_core::continuation::MeshEstimate;
use capsim_core::continuation::{FoldAtResolution, FoldStudy};

/// A branch's fold as the resolution study reads it: D at the fold only when the extended
/// system pinned it, the null vector's shape `δb/δa`.
impl FoldAtResolution for Branch {
    fn ca(&self) -> Option<f64> {
        self.fold.as_ref().map(|f| f.ca)
    }

    fn refined(&self) -> bool {
        self.fold.as_ref().is_some_and(|f| f.refined())
    }

    fn deformation(&self) -> Option<f64> {
        self.fold
            .as_ref()
            .and_then(|f| f.residual.map(|_| f.deformation))
    }

    fn mode(&self) -> Option<f64> {
        self.fold.as_ref().and_then(|f| f.mode)
    }
}

/// The default resolutions of the fold's mesh study.
pub const CRITICAL_NODES: [usize; 3] = [16, 20, 24];

/// The resolutions of a mesh study ending at N: N/2, 3N/4, N (N ≥ 8, so that they are
/// distinct and at least [`crate::problem::MIN_NODES`]).
pub fn mesh_study_nodes(finest: usize) -> Result<Vec<usize>, CapsimError> {
    if finest < 8 {
        return Err(CapsimError::invalid(
            "nodes",
            finest,
            "an integer ≥ 8 for a mesh study (resolutions N/2, 3N/4, N)",
        ));
    }
    Ok(vec![finest / 2, (3 * finest) / 4, finest])
}

/// The critical capillary number by a mesh study.
#[derive(Debug, Clone)]
pub struct CriticalStudy {
    /// Resolutions, increasing.
    pub nodes: Vec<usize>,
    /// The branch at each resolution.
    pub branches: Vec<Branch>,
    /// Ω_c with its error bar, when every branch has a fold; not converged when the
    /// resolutions did not find the same fold (see [`CriticalStudy::disagreement`]).
    pub estimate: Option<MeshEstimate>,
    /// D at the fold by the same rule, when every fold came from the extended system.
    pub deformation: Option<MeshEstimate>,
    /// The null vector's shape [`Fold::mode`] by the same rule, when every fold has one.
    pub mode: Option<MeshEstimate>,
    /// Why the resolutions are not the same fold, if they are not: Ω_c converges but D at the
    /// fold or the null vector's shape does not.
    pub disagreement: Option<String>,
}

impl CriticalStudy {
    /// The fold at the finest resolution.
    pub fn finest_fold(&self) -> Option<&Fold> {
        self.branches.last().and_then(|b| b.fold.as_ref())
    }

    /// Ω_c at each resolution.
    pub fn folds(&self) -> Vec<Option<f64>> {
        self.branches
            .iter()
            .map(|b| b.fold.as_ref().map(|f| f.ca))
            .collect()
    }
}

/// Traces the branch of `spec` at each resolution of `nodes` and estimates Ω_c with
/// [`MeshEstimate::from_sequence`]; `observe` sees (N, point) as the branches are traced.
/// The stability of the points is computed only at the finest resolution, and only when
/// `opts.stability` asks for it (the coarser branches serve the error bar).
pub fn critical_study(
    spec: &ProblemSpec,
    nodes: &[usize],
    opts: &ContinuationOptions,
    observe: &mut dyn FnMut(usize, &BranchPoint),
) -> Result<CriticalStudy, CapsimError> {
    let mut branches = Vec::new();
    for &n in nodes {
        let problem = ProblemSpec {
            capillary_number: opts.ca_start,
            ..spec.clone()
        }
        .with_nodes(n)
        .build()?;
        let finest = Some(&n) == nodes.last();
        let opts = ContinuationOptions {
            stability: opts.stability && finest,
            ..*opts
        };
        branches.push(trace_branch(&problem, &opts, &mut |p| observe(n, p))?);
    }
    let folds: Vec<&dyn FoldAtResolution> = branches
        .iter()
        .map(|b| b as &dyn FoldAtResolution)
        .collect();
    let FoldStudy {
        ca: estimate,
        deformation,
        mode,
        disagreement,
    } = study_folds(nodes, &folds);
    Ok(CriticalStudy {
        nodes: nodes.to_vec(),
        branches,
        estimate,
        deformation,
        mode,
        disagreement,
    })
}
