//! The computations behind the report: steady branches, transient bounds, steady states at a
//! prescribed deformation. Plumbing over the library; no file I/O.

use anyhow::{anyhow, Result};
use capsim::continuation::{trace_branch, Branch, BranchPoint, ContinuationOptions};
use capsim::load::MembraneState;
use capsim::membrane::law_from_name;
use capsim::model::Problem;
use capsim::shape::{Shape, ShapeKind};
use capsim::steady::{solve_steady, SteadyOptions};
use capsim::transient::{run_transient, HistoryPoint, Status, TransientOptions};

/// Resolution of the report.
#[derive(Debug, Clone, Copy)]
pub struct Resolution {
    /// `--quick`.
    pub quick: bool,
    /// Nodes of the reported branches and states.
    pub nodes: usize,
    /// Nodes of the coarser branch that gives the error bar of Ω_c.
    pub coarse_nodes: usize,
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
                coarse_nodes: 10,
                strict_tol: 1e-4,
                t_max: 50.0,
                max_step: 0.08,
            }
        } else {
            Resolution {
                quick,
                nodes: 24,
                coarse_nodes: 16,
                strict_tol: 1e-5,
                t_max: 200.0,
                max_step: 0.04,
            }
        }
    }
}

/// The paper's convergence test (§4): node speed below 2.5 % of the local undisturbed one.
pub const PAPER_CRITERION: f64 = 0.025;

/// A capsule (or drop) studied in the report.
#[derive(Debug, Clone)]
pub struct Case {
    /// Short key (file names).
    pub key: String,
    /// Legend label.
    pub label: String,
    /// Reference shape.
    pub shape: Shape,
    /// Membrane law name (`law_from_name`).
    pub law: &'static str,
    /// Mooney ψ'.
    pub psi: f64,
    /// The paper's printed (3.10a), q_s/λ_s².
    pub paper_qs_factor: bool,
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
        let law = if psi == 0.0 { "neo-hookean" } else { "mooney" };
        if psi != 0.0 {
            label.push_str(&format!(", ψ' = {psi}"));
            key.push_str(&format!("_psi{psi}"));
        }
        Ok(Case {
            key,
            label,
            shape,
            law,
            psi,
            paper_qs_factor: false,
        })
    }

    /// A drop (Laplace law) in the same flow.
    pub fn drop() -> Self {
        Case {
            key: "drop".into(),
            label: "drop, λ = 1".into(),
            shape: Shape::unit_sphere(),
            law: "drop",
            psi: 0.0,
            paper_qs_factor: false,
        }
    }

    /// The same case with the paper's printed tangential load q_s/λ_s² (3.10a).
    pub fn with_paper_qs_factor(mut self) -> Self {
        self.paper_qs_factor = true;
        self.key.push_str("_paperqs");
        self.label.push_str(", q_s/λ_s² as printed");
        self
    }

    /// The problem at Ω on `nodes` nodes.
    pub fn problem(&self, ca: f64, nodes: usize) -> Result<Problem> {
        Ok(Problem::new(
            self.shape,
            law_from_name(self.law, self.psi, 0.0)?,
            ca,
            nodes,
        )?
        .with_paper_qs_factor(self.paper_qs_factor))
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
    /// Ω_c at the coarse resolution (for the error bar), when traced.
    pub coarse_fold: Option<f64>,
}

impl Traced {
    /// Traces the branch of `case` (and at the coarse resolution when `with_error`).
    pub fn new(case: Case, res: &Resolution, with_error: bool) -> Result<Self> {
        let opts = ContinuationOptions {
            max_step: res.max_step,
            ..Default::default()
        };
        let problem = case.problem(opts.ca_start, res.nodes)?;
        let branch = trace_branch(&problem, &opts, &mut |_| {})?;
        let coarse_fold = if with_error {
            let coarse = case.problem(opts.ca_start, res.coarse_nodes)?;
            trace_branch(&coarse, &opts, &mut |_| {})?
                .fold
                .map(|f| f.ca)
        } else {
            None
        };
        Ok(Traced {
            case,
            problem,
            branch,
            coarse_fold,
        })
    }

    /// Ω_c (fold), if found.
    pub fn critical(&self) -> Option<f64> {
        self.branch.fold.as_ref().map(|f| f.ca)
    }

    /// Error bar of Ω_c: change from the coarse resolution.
    pub fn critical_error(&self) -> Option<f64> {
        Some((self.critical()? - self.coarse_fold?).abs())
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
            &self.problem.at_ca(ca),
            &near.x,
            &near.r,
            &SteadyOptions::default(),
        )?;
        Ok(SteadyShape::new(&self.problem, st.x, st.r, ca))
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
        let opts = SteadyOptions::default();
        let mut best = solve_steady(&self.problem.at_ca(ca0), &near.x, &near.r, &opts)?;
        let mut prev = (near.ca, near.deformation);
        for _ in 0..3 {
            let d = self.problem.deformation(&best.x, &best.r);
            if (d - target).abs() < 1e-4 || (d - prev.1).abs() < 1e-14 {
                break;
            }
            let ca = best.ca + (target - d) * (best.ca - prev.0) / (d - prev.1);
            prev = (best.ca, d);
            best = solve_steady(&self.problem.at_ca(ca), &best.x, &best.r, &opts)?;
        }
        Ok(SteadyShape::new(&self.problem, best.x, best.r, best.ca))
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
    fn new(problem: &Problem, x: Vec<f64>, r: Vec<f64>, ca: f64) -> Self {
        let (_, membrane) = problem.mechanics(&x, &r);
        let d = &problem.disc;
        let ends = [
            d.scalar_at_ends(&membrane.stretch_s),
            d.scalar_at_ends(&membrane.stretch_phi),
            d.scalar_at_ends(&membrane.tension_s),
            d.scalar_at_ends(&membrane.tension_phi),
        ];
        SteadyShape {
            ca,
            deformation: problem.deformation(&x, &r),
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
        let s_pole = problem.shape.quarter_length();
        let mut pts = vec![(0.0, end(false))];
        let mut nodes: Vec<(f64, f64)> = (0..m.stretch_s.len())
            .map(|j| (problem.reference_arclength[j], value(j)))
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

/// One transient run judged by both convergence tests.
#[derive(Debug, Clone)]
pub struct Judged {
    /// Capillary number.
    pub ca: f64,
    /// Steady by the strict test (the run's own status).
    pub strict_steady: bool,
    /// The run's status.
    pub status: Status,
    /// The paper's test met at some instant (time, max λ_s then).
    pub paper_steady: Option<(f64, f64)>,
    /// History.
    pub history: Vec<HistoryPoint>,
}

/// A transient run from rest at Ω.
pub fn judged_transient(case: &Case, ca: f64, res: &Resolution) -> Result<Judged> {
    let problem = case.problem(ca, res.nodes)?;
    let opts = TransientOptions {
        tol: res.strict_tol,
        t_max: res.t_max,
        ..Default::default()
    };
    let mut paper = None;
    let out = run_transient(&problem, &opts, &mut |h| {
        if paper.is_none() && h.t > 0.0 && h.max_relative_speed < PAPER_CRITERION {
            paper = Some((h.t, h.max_stretch));
        }
    });
    Ok(Judged {
        ca,
        strict_steady: out.status == Status::Steady,
        status: out.status,
        paper_steady: paper,
        history: out.history,
    })
}

/// Bounds on Ω_c from transient runs on the grid `lower + kΔ` (the paper's spacing).
#[derive(Debug, Clone)]
pub struct TransientBounds {
    /// Runs made, in increasing Ω.
    pub runs: Vec<Judged>,
}

impl TransientBounds {
    /// Runs on the grid around the fold `guess` until neither test accepts a shape.
    pub fn new(case: &Case, lower: f64, step: f64, guess: f64, res: &Resolution) -> Result<Self> {
        let mut k = ((guess - lower) / step).floor() as i64;
        let mut runs: Vec<Judged> = Vec::new();
        let at = |k: i64| lower + k as f64 * step;
        // Down until a strictly steady run (at most 3 steps).
        for _ in 0..4 {
            let j = judged_transient(case, at(k), res)?;
            let ok = j.strict_steady;
            runs.push(j);
            if ok || at(k - 1) <= 0.0 {
                break;
            }
            k -= 1;
        }
        let mut k = runs.iter().map(|j| j.ca).fold(f64::MIN, f64::max);
        // Up until the paper's test fails too (at most 5 steps).
        for _ in 0..5 {
            let last = runs
                .iter()
                .max_by(|a, b| a.ca.total_cmp(&b.ca))
                .expect("one run");
            if last.paper_steady.is_none() && !last.strict_steady {
                break;
            }
            k += step;
            runs.push(judged_transient(case, k, res)?);
        }
        runs.sort_by(|a, b| a.ca.total_cmp(&b.ca));
        Ok(TransientBounds { runs })
    }

    /// (last accepted, first rejected) by the paper's test, with λ_s of the last accepted.
    pub fn paper(&self) -> (Option<f64>, Option<f64>, Option<f64>) {
        self.bounds(
            |j| j.paper_steady.is_some(),
            |j| j.paper_steady.map(|p| p.1),
        )
    }

    /// (last steady, first not steady) by the strict test.
    pub fn strict(&self) -> (Option<f64>, Option<f64>) {
        let (lo, hi, _) = self.bounds(|j| j.strict_steady, |_| None);
        (lo, hi)
    }

    fn bounds(
        &self,
        accepted: fn(&Judged) -> bool,
        stretch: fn(&Judged) -> Option<f64>,
    ) -> (Option<f64>, Option<f64>, Option<f64>) {
        let first_rejected = self.runs.iter().position(|j| !accepted(j));
        let last_ok = match first_rejected {
            Some(0) => None,
            Some(i) => Some(&self.runs[i - 1]),
            None => self.runs.last(),
        };
        (
            last_ok.map(|j| j.ca),
            first_rejected.map(|i| self.runs[i].ca),
            last_ok.and_then(stretch),
        )
    }
}
