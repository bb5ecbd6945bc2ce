//! Beyond the paper: the capsule in three dimensions (`capsim3d`), the section added by
//! `capsim reproduce --with-3d`. Table 6: D₁₂ and θ/π of the neo-Hookean and the Skalak
//! (C = 1) spheres in simple shear against Ca_G = μγ̇a/G_s = 3Ω, each a transient from rest
//! to its steady tank-treading shape; Table 7: the 3D steady shape in uniaxial extension
//! (Newton–Krylov) against the axisymmetric solver's at the same Ω. Figure 16: D₁₂(Ca_G) and
//! θ/π(Ca_G) with the small-deformation limits D₁₂ = (25/12) Ca_G (both laws: Skalak's
//! (5/4)(2 + 3C)/(1 + 2C) is 25/12 at C = 1) and θ/π = 1/4.

use crate::plot::{line_chart, Curve, Frame};
use anyhow::{anyhow, Result};
use capsim::geometry::shape::Shape;
use capsim::membrane::{MembraneLaw, Mooney, Skalak};
use capsim::problem::{LawSpec, ProblemSpec};
use capsim::solve::newton::NewtonOptions;
use capsim::solve::workflow::solve_steady;
use capsim3d::capsule::{Clustering, Problem, ReferenceShape, Resolution};
use capsim3d::flow::LinearFlow;
use capsim3d::observables::axial_semi_axes;
use capsim3d::steady::{steady_state, SteadyOptions};
use capsim3d::transient::{run_transient, TransientOptions};
use rayon::prelude::*;
use serde::Serialize;

/// The file of Figure 16.
pub const FIGURE: &str = "fig16_shear_3d.svg";

/// The 3D study's settings.
#[derive(Debug, Clone, Copy)]
pub struct Settings3d {
    /// Spherical-harmonic degree p of every run.
    pub degree: usize,
    /// Ca_G of the shear runs.
    pub shear_ca_g: &'static [f64],
    /// Ω of the uniaxial comparison.
    pub uniaxial_ca: &'static [f64],
    /// Final time of the shear runs (1/γ̇).
    pub t_max: f64,
    /// Nodes of the axisymmetric reference solutions.
    pub axisymmetric_nodes: usize,
}

impl Settings3d {
    /// Quick (p = 8, two shear points) or default (p = 12) settings.
    pub fn new(quick: bool) -> Self {
        if quick {
            Settings3d {
                degree: 8,
                shear_ca_g: &[0.15, 0.3],
                uniaxial_ca: &[0.02],
                t_max: 30.0,
                axisymmetric_nodes: 24,
            }
        } else {
            Settings3d {
                degree: 12,
                shear_ca_g: &[0.05, 0.15, 0.3, 0.45, 0.6],
                uniaxial_ca: &[0.02, 0.05],
                t_max: 40.0,
                axisymmetric_nodes: 32,
            }
        }
    }
}

/// A row of Table 6.
#[derive(Debug, Clone, Serialize)]
pub struct ShearRow {
    pub law: String,
    pub ca_g: f64,
    pub degree: usize,
    pub status: String,
    pub d12: f64,
    pub inclination_over_pi: f64,
    /// The spread of D₁₂, θ/π and the semi-axes over the last window (the stopping rule's
    /// measure; an error bar of the steady values from the time integration).
    pub shape_spread: Option<f64>,
    pub tank_treading_period: Option<f64>,
    pub volume_drift: f64,
    pub time: f64,
}

/// A row of Table 7.
#[derive(Debug, Clone, Serialize)]
pub struct UniaxialRow {
    pub ca: f64,
    pub degree: usize,
    pub label_clustering: f64,
    pub converged: bool,
    pub d_3d: f64,
    pub d_axisymmetric: f64,
    pub difference: f64,
    pub axisymmetric_nodes: usize,
}

/// Everything computed for the 3D section.
#[derive(Debug, Clone)]
pub struct Study3d {
    pub settings: Settings3d,
    pub shear: Vec<ShearRow>,
    pub uniaxial: Vec<UniaxialRow>,
}

/// The membrane laws of Table 6: name and constructor.
const SHEAR_LAWS: [&str; 2] = ["neo-Hookean", "Skalak C = 1"];

fn law(name: &str) -> Result<Box<dyn MembraneLaw>> {
    Ok(match name {
        "neo-Hookean" => Box::new(Mooney::new(0.0)?),
        _ => Box::new(Skalak::new(1.0)?),
    })
}

fn shear_row(name: &str, ca_g: f64, s: &Settings3d) -> Result<ShearRow> {
    let flow = LinearFlow::simple_shear();
    let resolution = Resolution::new(s.degree);
    let capsule = Problem::new(
        ReferenceShape::Sphere,
        law(name)?,
        flow,
        ca_g / 3.0,
        resolution,
    )
    .map_err(|e| anyhow!("{e}"))?;
    let options = TransientOptions {
        t_max: s.t_max,
        // The tank-treading period needs one turn of the tracer (about 4π/γ̇).
        full_turn: true,
        ..TransientOptions::default()
    };
    let result = run_transient(&capsule, &options, &mut |_| {});
    let last = result
        .history
        .last()
        .ok_or_else(|| anyhow!("a run has its start"))?;
    Ok(ShearRow {
        law: name.into(),
        ca_g,
        degree: s.degree,
        status: result.status.name().into(),
        d12: last.deformation,
        inclination_over_pi: last.inclination / std::f64::consts::PI,
        shape_spread: result.shape_spread,
        tank_treading_period: result.tank_treading_period(),
        volume_drift: last.volume_drift,
        time: last.t,
    })
}

/// Label clustering of the uniaxial runs toward the flow's axis (the study of the label map: α = 0.3
/// resolves the tips ~5× better at p = 12–16).
const UNIAXIAL_CLUSTERING: f64 = 0.3;

fn uniaxial_row(ca: f64, s: &Settings3d) -> Result<UniaxialRow> {
    let mut resolution = Resolution::new(s.degree);
    resolution.clustering = Some(Clustering {
        axis: [1.0, 0.0, 0.0],
        alpha: UNIAXIAL_CLUSTERING,
    });
    let flow = LinearFlow::uniaxial_extension();
    let capsule = Problem::new(
        ReferenceShape::Sphere,
        law("neo-Hookean")?,
        flow,
        ca,
        resolution,
    )
    .map_err(|e| anyhow!("{e}"))?;
    let start = run_transient(
        &capsule,
        &TransientOptions {
            tol: 1e-2,
            ..TransientOptions::default()
        },
        &mut |_| {},
    );
    let steady = steady_state(&capsule, &start.surface, &SteadyOptions::default());
    let (a, b) = axial_semi_axes(&steady.surface, [1.0, 0.0, 0.0]);
    let problem = ProblemSpec::new(Shape::unit_sphere(), LawSpec::NeoHookean, ca)
        .with_nodes(s.axisymmetric_nodes)
        .build()?;
    let axisymmetric = solve_steady(
        &problem,
        problem.reference_meridian(),
        &NewtonOptions::default(),
    )?;
    let d_axisymmetric = capsim::observables::deformation(&problem, axisymmetric.meridian());
    let d_3d = (a - b) / (a + b);
    Ok(UniaxialRow {
        ca,
        degree: s.degree,
        label_clustering: UNIAXIAL_CLUSTERING,
        converged: steady.converged(),
        d_3d,
        d_axisymmetric,
        difference: d_3d - d_axisymmetric,
        axisymmetric_nodes: s.axisymmetric_nodes,
    })
}

impl Study3d {
    /// Computes Tables 6 and 7 (the runs in parallel).
    pub fn compute(settings: Settings3d) -> Result<Self> {
        let cases: Vec<(&str, f64)> = SHEAR_LAWS
            .iter()
            .flat_map(|&l| settings.shear_ca_g.iter().map(move |&c| (l, c)))
            .collect();
        let shear = cases
            .par_iter()
            .map(|&(l, c)| shear_row(l, c, &settings))
            .collect::<Result<Vec<_>>>()?;
        let uniaxial = settings
            .uniaxial_ca
            .par_iter()
            .map(|&c| uniaxial_row(c, &settings))
            .collect::<Result<Vec<_>>>()?;
        Ok(Study3d {
            settings,
            shear,
            uniaxial,
        })
    }

    /// Figure 16: D₁₂ and θ/π against Ca_G of the steady runs, with the small-deformation
    /// limits (runs not steady at t_max are in Table 6 only).
    pub fn shear_figure(&self) -> Result<String> {
        let mut curves = Vec::new();
        for (i, name) in SHEAR_LAWS.iter().enumerate() {
            let rows: Vec<&ShearRow> = self
                .shear
                .iter()
                .filter(|r| r.law == *name && r.status == "steady")
                .collect();
            let d = rows.iter().map(|r| (r.ca_g, r.d12)).collect();
            let t = rows
                .iter()
                .map(|r| (r.ca_g, r.inclination_over_pi))
                .collect();
            curves.push(Curve::new(format!("D₁₂, {name}"), d, 2 * i).with_markers());
            curves.push(Curve::new(format!("θ/π, {name}"), t, 2 * i + 1).with_markers());
        }
        let top = self.settings.shear_ca_g.iter().copied().fold(0.0, f64::max);
        let slope = (0..=10)
            .map(|k| {
                let c = 0.02 * top * k as f64;
                (c, 25.0 / 12.0 * c)
            })
            .collect();
        curves.push(Curve::new("D₁₂ = (25/12) Ca_G (small deformation)", slope, 4).dashed());
        curves.push(Curve::new("θ/π = 1/4", vec![(0.0, 0.25), (top, 0.25)], 5).dashed());
        let frame = Frame::fitted(
            &format!("Spheres in simple shear (3D, p = {})", self.settings.degree),
            "Ca_G = μγ̇a/G_s",
            "D₁₂ = (L − B)/(L + B);  θ/π",
            &curves,
        );
        line_chart(&frame, &curves)
    }
}

fn e(v: f64) -> String {
    format!("{v:.1e}")
}

/// The report's section: Tables 6 and 7 and Figure 16.
pub(crate) fn section(doc: &mut crate::doc::Doc, study: &Study3d, figure: &str) {
    let s = &study.settings;
    doc.heading(
        2,
        "Beyond the paper: capsules in three dimensions (Tables 6 and 7, Figure 16)",
    );
    doc.para(&format!("The paper's integral equation \"may be used to describe the flow around any three-dimensional capsule in any shear flow\". capsim3d solves it on a surface expanded in spherical harmonics of degree p = {} (Gauss–Legendre × uniform grid, products dealiased at 2p), the singular single layer by rotating each target to the pole (Graham & Sloan 2002), the membrane laws the axisymmetric solver's. Table 6: spheres in simple shear u∞ = γ̇(y, 0, 0) from rest to t = {} / γ̇, steady when D₁₂, θ/π and the semi-axes vary less than 1e-5 over 2 / γ̇ (the spread is the time integration's error bar); Ca_G = μγ̇a/G_s = 3Ω (G_s = E_s/3). D₁₂ and θ from the ellipsoid of the capsule's inertia; the tank-treading period from a material point's return. Small deformation (Barthès-Biesel 1980): D₁₂ → (25/12) Ca_G for both laws, θ → π/4.", s.degree, s.t_max));
    let rows: Vec<Vec<String>> = study
        .shear
        .iter()
        .map(|r| {
            vec![
                r.law.clone(),
                format!("{}", r.ca_g),
                r.status.clone(),
                format!("{:.5}", r.d12),
                format!("{:.5}", r.inclination_over_pi),
                r.shape_spread.map(e).unwrap_or_else(|| "–".into()),
                r.tank_treading_period
                    .map(|t| format!("{t:.3}"))
                    .unwrap_or_else(|| "–".into()),
                e(r.volume_drift),
            ]
        })
        .collect();
    doc.table(
        &[
            "law",
            "Ca_G",
            "status",
            "D₁₂",
            "θ/π",
            "spread",
            "tank-treading period (1/γ̇)",
            "volume drift",
        ],
        &rows,
    );
    doc.para(&format!("Table 7: the neo-Hookean sphere in uniaxial extension u∞ = G(2x, −y, −z), the 3D steady shape by Newton–Krylov (labels clustered toward the axis by α = {UNIAXIAL_CLUSTERING}, p = {}) against the axisymmetric solver's steady shape (N = {}), D = (a − b)/(a + b) from the material points on the axis and the labels' equator. The difference is the 3D discretisation's error (it falls ~4× per 4 degrees: `cargo test -p capsim3d --test steady_extension -- --ignored`).", s.degree, s.axisymmetric_nodes));
    let rows: Vec<Vec<String>> = study
        .uniaxial
        .iter()
        .map(|r| {
            vec![
                format!("{}", r.ca),
                if r.converged { "yes" } else { "no" }.into(),
                format!("{:.7}", r.d_3d),
                format!("{:.7}", r.d_axisymmetric),
                e(r.difference),
            ]
        })
        .collect();
    doc.table(
        &[
            "Ω",
            "Newton converged",
            "D (3D)",
            "D (axisymmetric)",
            "3D − axisymmetric",
        ],
        &rows,
    );
    doc.para(&format!(
        "Figure 16 ({figure}): D₁₂ and θ/π of Table 6 against Ca_G."
    ));
}
