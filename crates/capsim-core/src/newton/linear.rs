//! The linear solve of a Newton step, `J δ = b`, behind one trait ([`LinearSolve`]; the shape
//! of diffsol-la's `linear_solver`): a dense LU with partial pivoting of an assembled Jacobian
//! ([`DenseLu`], faer) or GMRES over Jacobian–vector products ([`Gmres`], matrix-free).

use super::gmres::gmres;
use faer::linalg::solvers::Solve;
use faer::Mat;

/// A solved linear system.
#[derive(Debug, Clone)]
pub struct LinearSolution {
    /// δ.
    pub solution: Vec<f64>,
    /// `|b − J δ| / |b|` when the solver measured it (an iterative one), 0 for a direct solve.
    pub relative_residual: f64,
    /// Products with J used (0 for a direct solve).
    pub products: usize,
}

/// A solver of `J δ = b` for one Jacobian J.
pub trait LinearSolve {
    /// δ for the right-hand side b.
    fn solve(&mut self, b: &[f64]) -> LinearSolution;

    /// The assembled matrix J, if the solver has one (Broyden's update needs it).
    fn into_matrix(self: Box<Self>) -> Option<Mat<f64>> {
        None
    }
}

/// J assembled, solved by LU with partial pivoting.
pub struct DenseLu {
    matrix: Mat<f64>,
}

impl DenseLu {
    /// The solver of the square matrix J.
    pub fn new(matrix: Mat<f64>) -> Self {
        DenseLu { matrix }
    }

    /// δ of `a δ = b` by LU with partial pivoting.
    pub fn solve_with(a: &Mat<f64>, b: &[f64]) -> Vec<f64> {
        let rhs = Mat::<f64>::from_fn(b.len(), 1, |i, _| b[i]);
        let delta = a.partial_piv_lu().solve(&rhs);
        (0..b.len()).map(|k| delta[(k, 0)]).collect()
    }
}

impl LinearSolve for DenseLu {
    fn solve(&mut self, b: &[f64]) -> LinearSolution {
        LinearSolution {
            solution: DenseLu::solve_with(&self.matrix, b),
            relative_residual: 0.0,
            products: 0,
        }
    }

    fn into_matrix(self: Box<Self>) -> Option<Mat<f64>> {
        Some(self.matrix)
    }
}

/// The products `w ↦ J w` of a matrix-free Jacobian.
type Products<'a> = Box<dyn FnMut(&[f64]) -> Vec<f64> + 'a>;

/// J as its products `w ↦ J w`, solved by GMRES from zero to the relative residual `forcing`
/// (inexact Newton), restarted every `restart` products, at most `max_products`.
pub struct Gmres<'a> {
    apply: Products<'a>,
    forcing: f64,
    restart: usize,
    max_products: usize,
}

impl<'a> Gmres<'a> {
    /// The solver over the products `apply`.
    pub fn new(
        apply: impl FnMut(&[f64]) -> Vec<f64> + 'a,
        forcing: f64,
        restart: usize,
        max_products: usize,
    ) -> Self {
        Gmres {
            apply: Box::new(apply),
            forcing,
            restart,
            max_products,
        }
    }
}

impl LinearSolve for Gmres<'_> {
    fn solve(&mut self, b: &[f64]) -> LinearSolution {
        let result = gmres(
            &mut self.apply,
            b,
            self.forcing,
            self.restart,
            self.max_products,
        );
        LinearSolution {
            solution: result.solution,
            relative_residual: result.relative_residual,
            products: result.products,
        }
    }
}
