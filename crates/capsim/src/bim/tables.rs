//! Interpolation tables: the rows mapping nodal values to the samples of every quadrature set,
//! computed once per discretisation (the double layer's matrix and the linearisation of the
//! single layer apply them).

use crate::bim::discretization::Discretization;
use crate::bim::panel::SampleSet;

/// Rows of the interpolation (or of its label derivative) from the nodal values (axial class,
/// radial class) to every sample of each set, `M` columns each.
#[derive(Debug, Clone)]
pub struct InterpolationTables {
    /// Per set (regular, singular, groups): axial-class and radial-class rows, row-major.
    sets: [[Vec<f64>; 2]; 3],
    nodes: usize,
}

impl InterpolationTables {
    /// The tables of `disc` for the d-th label derivative.
    pub fn new(disc: &Discretization, d: usize) -> Self {
        let nodes = disc.nodes();
        let sets = [SampleSet::Regular, SampleSet::Singular, SampleSet::Groups].map(|set| {
            let labels = disc.sample_labels(set);
            disc.interpolation_rows(&labels, d)
        });
        InterpolationTables { sets, nodes }
    }

    /// Number of nodal values per row, M.
    pub fn nodes(&self) -> usize {
        self.nodes
    }

    /// The products of the rows of a set with nodal values of the axial class (0) or the
    /// radial class (1): the field (or its label derivative) at every sample of the set.
    pub(crate) fn apply(&self, set: SampleSet, class: usize, values: &[f64]) -> Vec<f64> {
        self.sets[set_index(set)][class]
            .chunks_exact(self.nodes)
            .map(|row| crate::bim::spectral::dot(row, values))
            .collect()
    }

    /// [`InterpolationTables::apply`] to two sets of nodal values of the same class, each row
    /// read once ([`crate::bim::spectral::dot_pair`]).
    pub(crate) fn apply_to_pair(
        &self,
        set: SampleSet,
        class: usize,
        values: [&[f64]; 2],
    ) -> (Vec<f64>, Vec<f64>) {
        self.sets[set_index(set)][class]
            .chunks_exact(self.nodes)
            .map(|row| crate::bim::spectral::dot_pair(row, values))
            .unzip()
    }

    /// The row of sample q of a set, axial class (0) or radial class (1).
    pub(crate) fn row(&self, set: SampleSet, class: usize, q: usize) -> &[f64] {
        &self.sets[set_index(set)][class][q * self.nodes..(q + 1) * self.nodes]
    }
}

fn set_index(set: SampleSet) -> usize {
    match set {
        SampleSet::Regular => 0,
        SampleSet::Singular => 1,
        SampleSet::Groups => 2,
    }
}
