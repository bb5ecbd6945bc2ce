//! The computations behind the report: steady branches, transient bounds, steady states at a
//! prescribed deformation. Plumbing over the library; no file I/O.

use anyhow::{anyhow, Result};
use capsim::geometry::meridian::Meridian;
use capsim::geometry::shape::{Shape, ShapeKind};
use capsim::mechanics::MembraneState;
use capsim::observables::deformation;
use capsim::problem::{LawSpec, Problem, ProblemSpec};
use capsim::solve::continuation::{trace_branch, Branch, BranchPoint, ContinuationOptions};
use capsim::solve::critical::{critical_study, MeshEstimate, CRITICAL_NODES};
use capsim::solve::newton::NewtonOptions;
use capsim::solve::transient::TransientOptions;
use capsim::solve::workflow::solve_steady;

pub use capsim::solve::bounds::{Judged, TransientBounds, PAPER_CRITERION};

/// Resolution of the report.
#[derive(Debug, Clone, Copy)]
pub struct Resolution {
    /// `--quick`.
    pub quick: bool,
    /// Nodes of the reported branches and states.
    pub nodes: usize,
    /// Resolutions of the mesh study that gives Ω_c its error bar (the last is `nodes`).
    pub study_nodes: [usize; 3],
    /// Strict steady tolerance of the transient runs (max |v|, units Gd).
    pub strict_tol: f64,
    /// Final time of the transient runs.
    pub t_max: f64,
    /// Largest continuation step (smaller: more points on the plotted branches).
    pub max_step: f64,
}

impl Resolution {
    /// Default (converged to plotting accuracy) or quick (coarse) settings.
    pub fn new(quick: bool) -> Self {
        if quick {
            Resolution {
                quick,
                nodes: 12,
                study_nodes: [6, 9, 12],
                strict_tol: 1e-4,
                t_max: 50.0,
                max_step: 0.08,
            }
        } else {
            Resolution {
                quick,
                nodes: 24,
                study_nodes: CRITICAL_NODES,
                strict_tol: 1e-5,
                t_max: 200.0,
                max_step: 0.04,
            }
        }
    }
}

/// A capsule (or drop) studied in the report.
#[derive(Debug, Clone)]
pub struct Case {
    /// Short key (file names).
    pub key: String,
    /// Legend label.
    pub label: String,
    /// Reference shape.
    pub shape: Shape,
    /// Membrane law.
    pub law: LawSpec,
    /// The paper's printed (3.10a), q_s/λ_s².
    pub paper_qs_factor: bool,
    /// Viscosity ratio λ (the paper's 1 unless `reproduce --lambda`).
    pub viscosity_ratio: f64,
}

impl Case {
    /// Isovolumic capsule of the paper's Table 3 with a neo-Hookean (or Mooney ψ') membrane.
    pub fn capsule(kind: ShapeKind, aspect: f64, psi: f64) -> Result<Self> {
        let shape = Shape::isovolumic(kind, aspect)?;
        let name = if aspect == 1.0 { "sphere" } else { kind.name() };
        let mut label = if aspect == 1.0 {
            "sphere".to_string()
        } else {
            format!("{name} A/B = {aspect:.2}")
        };
        let mut key = format!("{name}_{aspect:.2}");
        let law = if psi == 0.0 {
            LawSpec::NeoHookean
        } else {
            LawSpec::Mooney { psi }
        };
        if psi != 0.0 {
            label.push_str(&format!(", ψ' = {psi}"));
            key.push_str(&format!("_psi{psi}"));
        }
        Ok(Case {
            key,
            label,
            shape,
            law,
            paper_qs_factor: false,
            viscosity_ratio: 1.0,
        })
    }

    /// A drop (Laplace law) in the same flow.
    pub fn drop() -> Self {
        Case {
            key: "drop".into(),
            label: "drop, λ = 1".into(),
            shape: Shape::unit_sphere(),
            law: LawSpec::Drop,
            paper_qs_factor: false,
            viscosity_ratio: 1.0,
        }
    }

    /// The same case at the viscosity ratio λ (the drop's label says it).
    pub fn with_viscosity_ratio(mut self, lambda: f64) -> Self {
        self.viscosity_ratio = lambda;
        if self.law.is_fluid() {
            self.label = format!("drop, λ = {lambda}");
        }
        self
    }

    /// The same case with the paper's printed tangential load q_s/λ_s² (3.10a).
    pub fn with_paper_qs_factor(mut self) -> Self {
        self.paper_qs_factor = true;
        self.key.push_str("_paperqs");
        self.label.push_str(", q_s/λ_s² as printed");
        self
    }

    /// The specification at Ω.
    pub fn spec(&self, ca: f64) -> ProblemSpec {
        ProblemSpec {
            paper_qs_factor: self.paper_qs_factor,
            viscosity_ratio: self.viscosity_ratio,
            ..ProblemSpec::new(self.shape, self.law, ca)
        }
    }

    /// The problem at Ω on `nodes` nodes.
    pub fn problem(&self, ca: f64, nodes: usize) -> Result<Problem> {
        Ok(self.spec(ca).with_nodes(nodes).build()?)
    }
}

/// A traced branch with its problem.
pub struct Traced {
    /// What was traced.
    pub case: Case,
    /// The problem (its Ω is irrelevant).
    pub problem: Problem,
    /// The branch at the report's resolution.
    pub branch: Branch,
    /// Ω_c with its error bar from the mesh study, when traced with one.
    pub estimate: Option<MeshEstimate>,
}

impl Traced {
    /// Traces the branch of `case` (by the mesh study of `res` when `with_error`).
    pub fn new(case: Case, res: &Resolution, with_error: bool) -> Result<Self> {
        let opts = ContinuationOptions {
            max_step: res.max_step,
            ..Default::default()
        };
        let problem = case.problem(opts.ca_start, res.nodes)?;
        if with_error {
            debug_assert_eq!(res.study_nodes[2], res.nodes);
            let mut study = critical_study(
                &case.spec(opts.ca_start),
                &res.study_nodes,
                &opts,
                &mut |_, _| {},
            )?;
            let branch = study.branches.pop().expect("three branches");
            return Ok(Traced {
                case,
                problem,
                branch,
                estimate: study.estimate,
            });
        }
        let branch = trace_branch(&problem, &opts, &mut |_| {})?;
        Ok(Traced {
            case,
            problem,
            branch,
            estimate: None,
        })
    }

    /// Ω_c (fold), if found.
    pub fn critical(&self) -> Option<f64> {
        self.branch.fold.as_ref().map(|f| f.ca)
    }

    /// Error bar of Ω_c from the mesh study ([`MeshEstimate::from_sequence`]).
    pub fn critical_error(&self) -> Option<f64> {
        self.estimate.as_ref().map(|e| e.error)
    }

    /// Points of the stable part (up to the largest Ω), in order.
    pub fn stable(&self) -> &[BranchPoint] {
        let pts = &self.branch.points;
        let top = pts
            .iter()
            .enumerate()
            .max_by(|a, b| a.1.ca.total_cmp(&b.1.ca))
            .map(|(i, _)| i)
            .unwrap_or(0);
        &pts[..=top.min(pts.len().saturating_sub(1))]
    }

    /// Points past the fold (unstable part).
    pub fn unstable(&self) -> &[BranchPoint] {
        let n = self.stable().len();
        &self.branch.points[n.saturating_sub(1)..]
    }

    /// A quantity of the stable branch interpolated linearly at Ω (None beyond the branch).
    pub fn at_ca(&self, ca: f64, pick: fn(&BranchPoint) -> f64) -> Option<f64> {
        interpolate(self.stable(), |p| p.ca, pick, ca)
    }

    /// The point of the stable branch nearest to Ω.
    pub fn nearest(&self, ca: f64) -> Option<&BranchPoint> {
        self.stable()
            .iter()
            .min_by(|a, b| (a.ca - ca).abs().total_cmp(&(b.ca - ca).abs()))
    }

    /// The steady state at Ω (Newton from the nearest point of the stable branch).
    pub fn steady_at(&self, ca: f64) -> Result<SteadyShape> {
        let near = self
            .nearest(ca)
            .ok_or_else(|| anyhow!("{}: empty branch", self.case.label))?;
        let st = solve_steady(
            &self.problem.with_capillary_number(ca),
            &near.meridian,
            &NewtonOptions::default(),
        )?;
        Ok(SteadyShape::new(&self.problem, st.meridian(), ca))
    }

    /// Largest λ_s of the steady state at Ω.
    pub fn max_stretch_at(&self, ca: f64) -> Result<f64> {
        let s = self.steady_at(ca)?;
        Ok(s.along_s(&self.problem, 0)
            .iter()
            .map(|p| p.1)
            .fold(0.0, f64::max))
    }

    /// The steady state with deformation `target` on the stable branch (secant in Ω on
    /// Newton solves), with its mechanics.
    pub fn state_at_deformation(&self, target: f64) -> Result<SteadyShape> {
        let pts = self.stable();
        let ca0 = interpolate(pts, |p| p.deformation, |p| p.ca, target).ok_or_else(|| {
            anyhow!(
                "{}: D = {target} is not on the stable branch (D_c = {:.3})",
                self.case.label,
                pts.last().map(|p| p.deformation).unwrap_or(0.0)
            )
        })?;
        let near = self.nearest(ca0).expect("non-empty branch");
        let opts = NewtonOptions::default();
        let mut best = solve_steady(
            &self.problem.with_capillary_number(ca0),
            &near.meridian,
            &opts,
        )?;
        let mut prev = (near.ca, near.deformation);
        for _ in 0..3 {
            let d = deformation(&self.problem, best.meridian());
            if (d - target).abs() < 1e-4 || (d - prev.1).abs() < 1e-14 {
                break;
            }
            let best_ca = best.capillary_number();
            let ca = best_ca + (target - d) * (best_ca - prev.0) / (d - prev.1);
            prev = (best_ca, d);
            best = solve_steady(
                &self.problem.with_capillary_number(ca),
                best.meridian(),
                &opts,
            )?;
        }
        Ok(SteadyShape::new(
            &self.problem,
            best.meridian(),
            best.capillary_number(),
        ))
    }
}

/// A steady shape with its mechanics.
pub struct SteadyShape {
    /// Capillary number.
    pub ca: f64,
    /// Deformation.
    pub deformation: f64,
    /// Stretches and tensions.
    pub membrane: MembraneState,
    /// Values at (pole, equator) of λ_s, λ_φ, σ_ss, σ_φφ.
    pub ends: [(f64, f64); 4],
}

impl SteadyShape {
    fn new(problem: &Problem, meridian: &Meridian, ca: f64) -> Self {
        let (_, membrane) = problem.mechanics(meridian);
        let d = problem.discretization();
        let ends = [
            d.scalar_at_ends(&membrane.stretch_s),
            d.scalar_at_ends(&membrane.stretch_phi),
            d.scalar_at_ends(&membrane.tension_s),
            d.scalar_at_ends(&membrane.tension_phi),
        ];
        SteadyShape {
            ca,
            deformation: deformation(problem, meridian),
            membrane,
            ends,
        }
    }

    /// A nodal field along the reference arclength S (equator S = 0 to the pole), ends
    /// included: `field` 0 λ_s, 1 λ_φ, 2 σ_ss, 3 σ_φφ, 4 λ_sλ_φ.
    pub fn along_s(&self, problem: &Problem, field: usize) -> Vec<(f64, f64)> {
        let m = &self.membrane;
        let value = |j: usize| match field {
            0 => m.stretch_s[j],
            1 => m.stretch_phi[j],
            2 => m.tension_s[j],
            3 => m.tension_phi[j],
            _ => m.stretch_s[j] * m.stretch_phi[j],
        };
        let end = |pole: bool| {
            let pick = |k: usize| if pole { self.ends[k].0 } else { self.ends[k].1 };
            if field == 4 {
                pick(0) * pick(1)
            } else {
                pick(field)
            }
        };
        let s_pole = problem.shape().quarter_length();
        let mut pts = vec![(0.0, end(false))];
        let mut nodes: Vec<(f64, f64)> = (0..m.stretch_s.len())
            .map(|j| (problem.reference_arclength()[j], value(j)))
            .collect();
        nodes.sort_by(|a, b| a.0.total_cmp(&b.0));
        pts.extend(nodes);
        pts.push((s_pole, end(true)));
        pts
    }
}

/// Linear interpolation of `value` at `at` of the monotone abscissa `key` along `pts`.
fn interpolate(
    pts: &[BranchPoint],
    key: fn(&BranchPoint) -> f64,
    value: fn(&BranchPoint) -> f64,
    at: f64,
) -> Option<f64> {
    pts.windows(2).find_map(|w| {
        let (k0, k1) = (key(&w[0]), key(&w[1]));
        if (k0 - at) * (k1 - at) <= 0.0 && k1 != k0 {
            let f = (at - k0) / (k1 - k0);
            Some(value(&w[0]) + f * (value(&w[1]) - value(&w[0])))
        } else {
            None
        }
    })
}

/// A transient run of `case` from rest at Ω at the report's resolution, judged by both tests.
pub fn judged_transient(case: &Case, ca: f64, res: &Resolution) -> Result<Judged> {
    let problem = case.problem(ca, res.nodes)?;
    Ok(capsim::solve::bounds::judged_transient(
        &problem,
        &transient_options(res),
    ))
}

/// The transient settings of the report.
pub fn transient_options(res: &Resolution) -> TransientOptions {
    TransientOptions {
        tol: res.strict_tol,
        t_max: res.t_max,
        ..Default::default()
    }
}

/// Bounds on Ω_c of `case` from transient runs on the grid `lower + kΔ` around the fold `guess`.
pub fn transient_bounds(
    case: &Case,
    lower: f64,
    step: f64,
    guess: f64,
    res: &Resolution,
) -> Result<TransientBounds> {
    let problem = case.problem(guess, res.nodes)?;
    Ok(TransientBounds::new(
        &problem,
        lower,
        step,
        guess,
        &transient_options(res),
    )?)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_viscosity_ratio_reaches_every_problem_of_a_case() {
        let capsule = Case::capsule(ShapeKind::Spheroid, 0.75, 0.0)
            .unwrap()
            .with_viscosity_ratio(5.0);
        assert_eq!(capsule.spec(0.05).viscosity_ratio, 5.0);
        assert_eq!(
            capsule.problem(0.05, 8).unwrap().spec().viscosity_ratio,
            5.0
        );
        let drop = Case::drop().with_viscosity_ratio(0.2);
        assert_eq!(drop.spec(0.05).viscosity_ratio, 0.2);
        assert_eq!(drop.label, "drop, λ = 0.2");
        assert_eq!(Case::drop().spec(0.05).viscosity_ratio, 1.0);
    }
}
