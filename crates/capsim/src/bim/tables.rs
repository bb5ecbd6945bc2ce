//! Interpolation tables: the rows mapping nodal values to the samples of every quadrature set,
//! computed once per discretisation (the double layer's matrix and the linearisation of the
//! single layer apply them).

use crate::bim::discretization::{Derived, Discretization, SampleSet, Samples};
use crate::bim::spectral::Parity;
use faer::linalg::matmul::matmul;
use faer::{Accum, Mat, Par};

/// Rows of the interpolation (or of its label derivative) from the nodal values (axial class,
/// radial class) to every sample of each set, `M` columns each.
#[derive(Debug, Clone)]
pub struct InterpolationTables {
    /// Per set (regular, singular, groups): axial-class and radial-class rows, row-major.
    sets: [[Vec<f64>; 2]; 3],
    nodes: usize,
}

impl InterpolationTables {
    /// The tables of `disc` for the d-th label derivative (d = 0 or 1): from the tabulated
    /// odd bases (the crate-private `SampleBasis`) by one matrix product per class up to
    /// [`crate::bim::panel::TABULATED_NODES`] nodes, from the bases' closed forms beyond.
    pub fn new(disc: &Discretization, d: usize) -> Self {
        let nodes = disc.nodes();
        let sets = [SampleSet::Regular, SampleSet::Singular, SampleSet::Groups].map(|set| {
            if nodes <= crate::bim::panel::TABULATED_NODES && d <= 1 {
                disc.sample_basis().interpolation_rows(disc, set, d)
            } else {
                disc.interpolation_rows(&disc.sample_labels(set), d)
            }
        });
        InterpolationTables { sets, nodes }
    }

    /// Number of nodal values per row, M.
    pub fn nodes(&self) -> usize {
        self.nodes
    }

    /// The row of sample q of a set, axial class (0) or radial class (1).
    pub(crate) fn row(&self, set: SampleSet, class: usize, q: usize) -> &[f64] {
        &self.sets[set_index(set)][class][q * self.nodes..(q + 1) * self.nodes]
    }
}

impl Discretization {
    /// The interpolation tables to every sample of the values (d = 0) or of the label
    /// derivatives (d = 1), computed once.
    pub(crate) fn interpolation_tables(&self, d: usize) -> &InterpolationTables {
        let slot = if d == 0 {
            Derived::ValueTables
        } else {
            Derived::RateTables
        };
        self.derived(slot, || InterpolationTables::new(self, d))
    }

    /// The odd-frequency bases at every sample, computed once.
    pub(crate) fn sample_basis(&self) -> &SampleBasis {
        self.derived(Derived::SampleBasis, || SampleBasis::new(self))
    }
}

fn set_index(set: SampleSet) -> usize {
    match set {
        SampleSet::Regular => 0,
        SampleSet::Singular => 1,
        SampleSet::Groups => 2,
    }
}

/// The odd-frequency bases `cos((2k+1)t)` and `sin((2k+1)t)`, k = 0..M−1, at every sample of
/// each set, computed once: a fore-aft symmetric field's samples (and label derivatives) are
/// these matrices applied to its spectral coefficients, one matrix product per basis (faer's,
/// vectorised for the machine at run time). Half the memory of the nodal
/// [`InterpolationTables`] of values and rates.
#[derive(Debug, Clone)]
pub(crate) struct SampleBasis {
    /// Per set (regular, singular, groups): the cosines and the sines, samples × M.
    sets: [[Mat<f64>; 2]; 3],
}

impl SampleBasis {
    /// The bases at the samples of `disc`.
    pub(crate) fn new(disc: &Discretization) -> Self {
        let m = disc.nodes();
        let sets = [SampleSet::Regular, SampleSet::Singular, SampleSet::Groups].map(|set| {
            let labels = disc.sample_labels(set);
            let basis = |f: fn(f64) -> f64| {
                Mat::from_fn(labels.len(), m, |q, k| f((2 * k + 1) as f64 * labels[q]))
            };
            [basis(f64::cos), basis(f64::sin)]
        });
        SampleBasis { sets }
    }

    /// The rows of the interpolation (d = 0) or of its label derivative (d = 1) from the nodal
    /// values to the samples of a set, axial class (CosOdd) and radial class (SinOdd),
    /// row-major: `Φ C`, Φ the basis (or its derivative, `−(2k+1) sin` and `(2k+1) cos`) and C
    /// the nodal-values-to-coefficients map.
    pub(crate) fn interpolation_rows(
        &self,
        disc: &Discretization,
        set: SampleSet,
        d: usize,
    ) -> [Vec<f64>; 2] {
        let [cos, sin] = &self.sets[set_index(set)];
        let m = disc.nodes();
        let rows = |basis: &Mat<f64>, parity: Parity, sign: f64| {
            let c = disc.coefficient_map(parity);
            let scale = |k: usize| {
                if d == 0 {
                    1.0
                } else {
                    sign * (2 * k + 1) as f64
                }
            };
            let coefficients = Mat::from_fn(m, m, |k, j| scale(k) * c.get(k, j));
            let mut out = Mat::<f64>::zeros(basis.nrows(), m);
            matmul(
                out.as_mut(),
                Accum::Replace,
                basis,
                &coefficients,
                1.0,
                Par::Seq,
            );
            (0..basis.nrows())
                .flat_map(|q| (0..m).map(move |j| (q, j)))
                .map(|(q, j)| out[(q, j)])
                .collect::<Vec<f64>>()
        };
        if d == 0 {
            [
                rows(cos, Parity::CosOdd, 1.0),
                rows(sin, Parity::SinOdd, 1.0),
            ]
        } else {
            [
                rows(sin, Parity::CosOdd, -1.0),
                rows(cos, Parity::SinOdd, 1.0),
            ]
        }
    }

    /// The samples of a set of the meridian and density whose coefficients are `a` (x, CosOdd),
    /// `b` (r, SinOdd), `ga` (g_x, CosOdd) and `gb` (g_r, SinOdd): `x = Σ a_k cos`,
    /// `x_t = −Σ (2k+1) a_k sin`, `r = Σ b_k sin`, `r_t = Σ (2k+1) b_k cos`, the density
    /// times the metric |x_t|.
    pub(crate) fn samples(&self, set: SampleSet, coefficients: [&[f64]; 4]) -> Samples {
        let [a, b, ga, gb] = coefficients;
        let m = a.len();
        let rate = |k: usize| (2 * k + 1) as f64;
        // Columns: x, r_t, g_x against the cosines; −x_t, r, g_r against the sines.
        let on_cos = Mat::from_fn(m, 3, |k, j| [a[k], rate(k) * b[k], ga[k]][j]);
        let on_sin = Mat::from_fn(m, 3, |k, j| [rate(k) * a[k], b[k], gb[k]][j]);
        let [cos, sin] = &self.sets[set_index(set)];
        let product = |basis: &Mat<f64>, rhs: &Mat<f64>| {
            let mut out = Mat::<f64>::zeros(basis.nrows(), 3);
            matmul(out.as_mut(), Accum::Replace, basis, rhs, 1.0, Par::Seq);
            out
        };
        let (c, s) = (product(cos, &on_cos), product(sin, &on_sin));
        let column = |p: &Mat<f64>, j: usize| p.col(j).iter().copied().collect::<Vec<f64>>();
        let axial_rate: Vec<f64> = s.col(0).iter().map(|v| -v).collect();
        let radial_rate = column(&c, 1);
        let metric: Vec<f64> = axial_rate
            .iter()
            .zip(&radial_rate)
            .map(|(a, b)| (a * a + b * b).sqrt())
            .collect();
        let scaled = |g: Vec<f64>| g.iter().zip(&metric).map(|(g, l)| g * l).collect();
        Samples {
            x: column(&c, 0),
            r: column(&s, 1),
            fx: scaled(column(&c, 2)),
            fr: scaled(column(&s, 2)),
            metric,
            axial_rate,
            radial_rate,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::bim::discretization::QuadratureOptions;

    /// The tables from the tabulated bases equal the rows from the bases' closed forms
    /// (`spectral::evaluation_matrix`), values and label derivatives, to round-off.
    #[test]
    fn the_tables_from_the_bases_are_the_closed_form_rows() {
        for m in [8, 32, 64] {
            let disc = Discretization::new(m, &QuadratureOptions::default());
            for d in [0, 1] {
                for set in [SampleSet::Regular, SampleSet::Singular, SampleSet::Groups] {
                    let fast = disc.sample_basis().interpolation_rows(&disc, set, d);
                    let closed = disc.interpolation_rows(&disc.sample_labels(set), d);
                    for class in 0..2 {
                        let scale = closed[class].iter().fold(0.0f64, |a, b| a.max(b.abs()));
                        let worst = fast[class]
                            .iter()
                            .zip(&closed[class])
                            .fold(0.0f64, |a, (x, y)| a.max((x - y).abs()));
                        // Reached: 5.1e-15 of the largest entry (M = 64, d = 1).
                        assert!(
                            worst < 5e-14 * scale,
                            "M = {m}, d = {d}, {set:?}, class {class}: {worst:e} of {scale}"
                        );
                    }
                }
            }
        }
    }
}
