//! Beyond the paper: capsules in a tube (`capsim::tube`), the section added by
//! `capsim reproduce --with-tube`. Table 8: the steady motion of neo-Hookean and Skalak
//! (C = 1) capsules inflated by α = 0.05 on the axis of a tube at a/R = 0.75, 0.85, 0.95 (0.75
//! and 0.85 with --quick), each the branch by continuation in Ca_G up to its largest value or
//! to where the branch stops; Figures 17–19: U/V, Δp⁺ R/μV and L/2a against Ca_G; Figure 20:
//! the membranes at each branch's last Ca_G in the tube.

use crate::plot::{line_chart, to_scale, Curve, Frame};
use anyhow::Result;
use capsim::problem::LawSpec;
use capsim::solve::newton::NewtonOptions;
use capsim::tube::spec::{TubePoint, TubeSpec};
use capsim::tube::TubeResolution;
use rayon::prelude::*;
use serde::Serialize;

/// The figures' files and captions' subjects.
pub const FIGURES: [&str; 4] = [
    "fig17_tube_velocity.svg",
    "fig18_tube_pressure.svg",
    "fig19_tube_length.svg",
    "fig20_tube_profiles.svg",
];

/// Ca_G over Ca (G_s = E_s/3).
const CA_G_PER_CA: f64 = 3.0;
/// The capsules' inflation ratio.
const PRESTRESS: f64 = 0.05;

/// The tube study's settings.
#[derive(Debug, Clone, Copy)]
pub struct SettingsTube {
    /// Nodes on the meridian.
    pub nodes: usize,
    /// The confinements a/R.
    pub confinements: &'static [f64],
    /// The largest Ca_G of each branch.
    pub ca_g_max: f64,
}

impl SettingsTube {
    /// Quick (N = 16, a/R = 0.75 and 0.85, Ca_G ≤ 0.05) or default (N = 32, Ca_G ≤ 0.1; at
    /// a/R = 0.95 the film between capsule and wall needs it).
    pub fn new(quick: bool) -> Self {
        if quick {
            SettingsTube {
                nodes: 16,
                confinements: &[0.75, 0.85],
                ca_g_max: 0.05,
            }
        } else {
            SettingsTube {
                nodes: 32,
                confinements: &[0.75, 0.85, 0.95],
                ca_g_max: 0.1,
            }
        }
    }
}

/// A row of Table 8: one steady state of a branch.
#[derive(Debug, Clone, Serialize)]
pub struct TubeRow {
    pub law: String,
    pub confinement: f64,
    pub ca_g: f64,
    pub velocity: f64,
    pub extra_pressure_drop: f64,
    pub extra_pressure_drop_reciprocal: f64,
    pub length: f64,
    pub deform: f64,
    pub parachute: bool,
    pub min_tension_azimuthal: f64,
}

/// One branch: its law, confinement, points, where it stopped, and its last membrane.
#[derive(Debug, Clone)]
pub struct TubeBranchResult {
    pub law: &'static str,
    pub confinement: f64,
    pub points: Vec<TubePoint>,
    pub stopped: Option<String>,
    pub membrane: (Vec<f64>, Vec<f64>),
}

/// The study: every branch.
#[derive(Debug, Clone)]
pub struct StudyTube {
    pub settings: SettingsTube,
    pub branches: Vec<TubeBranchResult>,
}

/// The laws of the study.
const LAWS: [(&str, LawSpec); 2] = [
    ("neo-Hookean", LawSpec::NeoHookean),
    ("Skalak C = 1", LawSpec::Skalak { c: 1.0 }),
];

impl StudyTube {
    /// Computes every branch (in parallel).
    pub fn compute(settings: SettingsTube) -> Result<Self> {
        let cases: Vec<(&'static str, LawSpec, f64)> = LAWS
            .iter()
            .flat_map(|&(name, law)| settings.confinements.iter().map(move |&a| (name, law, a)))
            .collect();
        let branches = cases
            .par_iter()
            .map(|&(name, law, a)| branch(settings, name, law, a))
            .collect::<Result<Vec<_>>>()?;
        Ok(StudyTube { settings, branches })
    }

    /// Table 8's rows.
    pub fn rows(&self) -> Vec<TubeRow> {
        self.branches
            .iter()
            .flat_map(|b| {
                b.points.iter().map(|p| TubeRow {
                    law: b.law.into(),
                    confinement: b.confinement,
                    ca_g: CA_G_PER_CA * p.ca,
                    velocity: p.velocity,
                    extra_pressure_drop: p.extra_pressure_drop,
                    extra_pressure_drop_reciprocal: p.extra_pressure_drop_reciprocal,
                    length: p.length,
                    deform: p.deform,
                    parachute: p.parachute,
                    min_tension_azimuthal: p.min_tensions[1],
                })
            })
            .collect()
    }

    /// Figures 17–19: `quantity` of every branch against Ca_G.
    pub fn figure(
        &self,
        title: &str,
        label: &str,
        quantity: fn(&TubePoint) -> f64,
    ) -> Result<String> {
        let curves: Vec<Curve> = self
            .branches
            .iter()
            .enumerate()
            .map(|(i, b)| {
                let points = b
                    .points
                    .iter()
                    .map(|p| (CA_G_PER_CA * p.ca, quantity(p)))
                    .collect();
                Curve::new(format!("{}, a/R = {}", b.law, b.confinement), points, i).with_markers()
            })
            .collect();
        line_chart(
            &Frame::fitted(title, "Ca_G = μV/G_s", label, &curves),
            &curves,
        )
    }

    /// Figure 20: each branch's last membrane in the tube (r = ±1 the wall), to scale, each
    /// shifted along x by 2.5 R from the last.
    pub fn profiles(&self) -> Result<String> {
        let mut curves = Vec::new();
        let n = self.branches.len() as f64;
        for (i, b) in self.branches.iter().enumerate() {
            let shift = 2.5 * (i as f64 - 0.5 * (n - 1.0));
            let (x, r) = &b.membrane;
            let mut closed: Vec<(f64, f64)> =
                x.iter().zip(r).map(|(x, r)| (x + shift, *r)).collect();
            closed.extend(x.iter().zip(r).rev().map(|(x, r)| (x + shift, -r)));
            if let Some(&first) = closed.first() {
                closed.push(first);
            }
            let ca_g = b.points.last().map_or(0.0, |p| CA_G_PER_CA * p.ca);
            let label = format!("{}, a/R = {}, Ca_G = {ca_g:.3}", b.law, b.confinement);
            curves.push(Curve::new(label, closed, i));
        }
        let reach = 2.5 * 0.5 * n + 1.5;
        curves.push(Curve::new("wall", vec![(-reach, 1.0), (reach, 1.0)], 5).dashed());
        curves.push(Curve::new("", vec![(-reach, -1.0), (reach, -1.0)], 5).dashed());
        let mut frame = to_scale(
            "Steady capsules in a tube at each branch's last Ca_G (flow to the right)",
            &curves,
        );
        frame.x_label = "x / R (each capsule shifted)".into();
        frame.y_label = "r / R".into();
        line_chart(&frame, &curves)
    }
}

/// The branch of `law` at a/R = `a`.
fn branch(s: SettingsTube, name: &'static str, law: LawSpec, a: f64) -> Result<TubeBranchResult> {
    let spec = TubeSpec {
        confinement: a,
        law,
        prestress: PRESTRESS,
        ca: s.ca_g_max / CA_G_PER_CA,
        nodes: s.nodes,
        resolution: TubeResolution::default(),
        viscosity_ratio: 1.0,
    };
    let mut seen = Vec::new();
    let solved = spec.steady_branch(&NewtonOptions::default(), &mut |p| seen.push(*p));
    let (points, stopped, membrane) = match solved {
        Ok(b) => (b.points, None, (b.last.x, b.last.r)),
        Err(e) if e.is_budget() => return Err(e.into()),
        Err(e) => {
            seen.sort_by(|p, q| p.ca.total_cmp(&q.ca));
            (seen, Some(e.to_string()), (Vec::new(), Vec::new()))
        }
    };
    Ok(TubeBranchResult {
        law: name,
        confinement: a,
        points,
        stopped,
        membrane,
    })
}

/// The report's section: Table 8 and Figures 17–20.
pub(crate) fn section(doc: &mut crate::doc::Doc, study: &StudyTube) {
    let s = &study.settings;
    doc.heading(
        2,
        "Beyond the paper: capsules in a tube (Table 8, Figures 17–20)",
    );
    doc.para(&format!("A capsule on the axis of a circular tube of radius R in Poiseuille flow of mean velocity V (`capsim tube`): the wall and the membrane as axisymmetric boundaries, the steady state in the frame moving with the capsule at U by Newton, continued in Ca from 10⁻³ (N = {} nodes on the whole meridian). Neo-Hookean and Skalak (C = 1) membranes inflated by α = {PRESTRESS} (an uninflated rear is compressed at small Ca); a the inflated radius; Ca_G = μV/G_s = 3 Ca. Δp⁺ is the extra pressure drop caused by the capsule, by the end pressures and by the reciprocal theorem (the two agree to the digits shown). Table 8 gives each branch's last steady state (`table8.csv` every steady state); a branch that stops before Ca_G = {} says why (a fold, or the continuation's failure).", s.nodes, s.ca_g_max));
    let rows: Vec<Vec<String>> = study
        .branches
        .iter()
        .map(|b| {
            let last = b.points.last();
            let f = |v: Option<f64>, d: usize| v.map_or("–".into(), |v| format!("{v:.d$}"));
            vec![
                b.law.into(),
                format!("{}", b.confinement),
                f(last.map(|p| CA_G_PER_CA * p.ca), 4),
                f(last.map(|p| p.velocity), 6),
                f(last.map(|p| p.extra_pressure_drop), 4),
                f(last.map(|p| p.length), 4),
                f(last.map(|p| p.deform), 4),
                last.map_or("–", |p| if p.parachute { "yes" } else { "no" })
                    .into(),
                b.stopped.clone().unwrap_or_else(|| "–".into()),
            ]
        })
        .collect();
    doc.table(
        &[
            "law",
            "a/R",
            "Ca_G",
            "U/V",
            "Δp⁺ R/μV",
            "L/2a",
            "deform",
            "parachute",
            "stopped",
        ],
        &rows,
    );
    doc.para("Figures 17–19: U/V, Δp⁺ and L/2a along the branches; Figure 20: the membranes at each branch's last Ca_G. deform is 1 − circularity of the convex side view, as real-time deformability cytometry measures it.");
}
