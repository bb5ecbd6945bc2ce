//! `capsim reproduce`: the paper's Tables 1–3 and Figures 2–13 recomputed, with every
//! quantitative claim of §5 checked, as `report.md` and a self-contained `report.html`.

mod claims;
pub mod compute;
mod doc;
mod figures;
mod report;
pub mod tables;

use super::args::ReproduceArgs;
use super::output::{csv_text, write_atomic};
use anyhow::{anyhow, Result};
use capsim::shape::ShapeKind;
use compute::{judged_transient, Case, Judged, Resolution, SteadyShape, Traced, TransientBounds};
use indicatif::{ProgressBar, ProgressStyle};
use rayon::prelude::*;
use std::collections::HashMap;
use std::io::IsTerminal;
use std::time::Instant;

/// Everything computed for the report.
pub struct Study {
    /// Resolution used.
    pub res: Resolution,
    /// Table 1.
    pub table1: tables::Table1,
    /// Traced branches by key.
    traced: Vec<Traced>,
    /// Transient bounds of the Table 2 shapes, in Table 2 order.
    pub bounds: Vec<TransientBounds>,
    /// Figure 3 runs (below, above Ω_c).
    pub fig3: Vec<Judged>,
    /// Steady states at a prescribed D, by key.
    states: HashMap<String, SteadyShape>,
    /// Wall time of each computed item (label, seconds).
    pub timings: Vec<(String, f64)>,
}

impl Study {
    /// The branch of `key` (a programming error if absent).
    pub fn traced(&self, key: &str) -> &Traced {
        self.traced
            .iter()
            .find(|t| t.case.key == key)
            .unwrap_or_else(|| panic!("branch {key} is computed by Study::compute"))
    }

    /// The steady state of `key`.
    pub fn state(&self, key: &str) -> &SteadyShape {
        &self.states[key]
    }

    /// Runs every computation, reporting progress on `pb`.
    pub fn compute(res: Resolution, pb: &ProgressBar) -> Result<Self> {
        let mut timings: Vec<(String, f64)> = vec![];
        let wanted = vec![
            ("oblate_d0.4", "spheroid_0.75", 0.4),
            ("oblate_d0.8", "spheroid_0.75", 0.8),
            ("oblate_d0.6", "spheroid_0.75", 0.6),
            ("sphere_d0.6", "sphere_1.00", 0.6),
            ("sphere_d0.4", "sphere_1.00", 0.4),
            ("spheroid_1.33_d0.6", "spheroid_1.33", 0.6),
            ("slug_1.33_d0.6", "slug_1.33", 0.6),
            ("disk_0.75_d0.6", "disk_0.75", 0.6),
            ("oblate_psi1_d0.6", "spheroid_0.75_psi1", 0.6),
        ];
        let table2_cases: Vec<Case> = tables::TABLE2_PRINTED
            .iter()
            .map(|&(kind, aspect, ..)| Case::capsule(kind, aspect, 0.0))
            .collect::<Result<_>>()?;
        let mut jobs: Vec<(Case, bool)> = table2_cases.iter().map(|c| (c.clone(), true)).collect();
        jobs.push((Case::drop(), false));
        for (kind, aspect, psi) in [
            (ShapeKind::Spheroid, 0.78, 0.0),
            (ShapeKind::Spheroid, 4.0, 0.0),
            (ShapeKind::Slug, 1.92, 0.0),
            (ShapeKind::Spheroid, 1.33, figures::PSI_VALUES[1]),
            (ShapeKind::Spheroid, 1.33, figures::PSI_VALUES[2]),
            (ShapeKind::Spheroid, 0.75, 1.0),
        ] {
            jobs.push((Case::capsule(kind, aspect, psi)?, false));
        }
        jobs.push((table2_cases[1].clone().with_paper_qs_factor(), false));
        // Items: Table 1, the branches, the transient bounds, 2 transients, the steady shapes.
        pb.set_length((1 + jobs.len() + table2_cases.len() + 2 + wanted.len()) as u64);
        let table1 = timed(
            pb,
            &mut timings,
            vec![("Table 1: rigid spheroid".into(), ())],
            |_| tables::table1(&res),
        )?
        .remove(0);
        let jobs = jobs
            .into_iter()
            .map(|(case, with_error)| {
                let what = if with_error {
                    "branch with error bar"
                } else {
                    "branch"
                };
                (format!("{what}: {}", case.label), (case, with_error))
            })
            .collect();
        let traced = timed(pb, &mut timings, jobs, |(case, with_error)| {
            Traced::new(case, &res, with_error)
        })?;
        let mut study = Study {
            res,
            table1,
            traced,
            bounds: vec![],
            fig3: vec![],
            states: HashMap::new(),
            timings: vec![],
        };
        let bound_jobs = table2_cases
            .iter()
            .zip(&tables::TABLE2_PRINTED)
            .map(|(c, &(_, _, _, _, lo, hi, _))| {
                let label = format!("transient bounds: {}", c.label);
                (
                    label,
                    (c.clone(), lo, hi - lo, study.traced(&c.key).critical()),
                )
            })
            .collect();
        study.bounds = timed(pb, &mut timings, bound_jobs, |(case, lo, step, guess)| {
            guess
                .ok_or_else(|| anyhow!("{}: no fold found", case.label))
                .and_then(|g| TransientBounds::new(&case, lo, step, g, &res))
        })?;
        let sphere = study.traced("sphere_1.00").case.clone();
        let runs = [0.075, 0.085]
            .map(|ca| (format!("Figure 3: transient of the sphere at Ω = {ca}"), ca))
            .to_vec();
        study.fig3 = timed(pb, &mut timings, runs, |ca| {
            judged_transient(&sphere, ca, &res)
        })?;
        let state_jobs = wanted
            .iter()
            .map(|&(_, case, d)| (format!("steady shape at D = {d}: {case}"), (case, d)))
            .collect();
        let states = timed(pb, &mut timings, state_jobs, |(case, d)| {
            study.traced(case).state_at_deformation(d)
        })?;
        for ((key, ..), s) in wanted.into_iter().zip(states) {
            study.states.insert(key.into(), s);
        }
        study.timings = timings;
        Ok(study)
    }
}

/// Runs the independent labelled `jobs` in parallel (the machine's cores); the progress bar
/// names the items being computed; records the wall time of each.
fn timed<J: Send, T: Send>(
    pb: &ProgressBar,
    timings: &mut Vec<(String, f64)>,
    jobs: Vec<(String, J)>,
    work: impl Fn(J) -> Result<T> + Sync,
) -> Result<Vec<T>> {
    let running = std::sync::Mutex::new(Vec::<String>::new());
    let show = |update: &dyn Fn(&mut Vec<String>)| {
        if let Ok(mut r) = running.lock() {
            update(&mut r);
            pb.set_message(r.join(" | "));
        }
    };
    let done: Vec<(String, f64, Result<T>)> = jobs
        .into_par_iter()
        .map(|(label, job)| {
            show(&|r| r.push(label.clone()));
            let clock = Instant::now();
            let result = work(job);
            let t = clock.elapsed().as_secs_f64();
            show(&|r| r.retain(|l| l != &label));
            pb.inc(1);
            (label, t, result)
        })
        .collect();
    done.into_iter()
        .map(|(label, t, result)| {
            timings.push((label, t));
            result
        })
        .collect()
}

fn progress(hidden: bool) -> ProgressBar {
    if hidden || !std::io::stderr().is_terminal() {
        return ProgressBar::hidden();
    }
    let pb = ProgressBar::new(0);
    pb.set_style(
        ProgressStyle::with_template("{elapsed_precise} [{bar:30}] {pos}/{len} {msg}")
            .expect("valid template")
            .progress_chars("=> "),
    );
    pb
}

/// Runs the command.
pub fn reproduce(args: &ReproduceArgs) -> Result<()> {
    let start = Instant::now();
    // Refuse an unusable output directory before a minute of computing.
    std::fs::create_dir_all(&args.out).map_err(|e| {
        super::InputError(format!(
            "invalid out = {}: cannot create the directory ({e})",
            args.out.display()
        ))
    })?;
    let res = Resolution::new(args.quick);
    let pb = progress(false);
    let study = Study::compute(res, &pb)?;
    pb.set_message("figures and report");
    let figs = figures_of(&study)?;
    let out = &args.out;
    let t1 = csv_text(&study.table1.rows)?;
    let t2 = csv_text(&tables::table2(&study.table2_traced(), &study.bounds))?;
    let t3 = csv_text(&tables::table3()?)?;
    let claims = claims::claims(&study);
    let claims_csv = csv_text(&claims)?;
    let wall = start.elapsed().as_secs_f64();
    let doc = report::report(&study, &figs, &claims, wall)?;
    for f in &figs {
        write_atomic(out, &f.file, f.svg.as_bytes())?;
    }
    write_atomic(out, "table1.csv", &t1)?;
    write_atomic(out, "table2.csv", &t2)?;
    write_atomic(out, "table3.csv", &t3)?;
    write_atomic(out, "claims.csv", &claims_csv)?;
    write_atomic(
        out,
        "report.html",
        doc.html_page("capsim: Li, Barthès-Biesel & Helmy (1988) reproduced")
            .as_bytes(),
    )?;
    let md = write_atomic(out, "report.md", doc.markdown.as_bytes())?;
    pb.finish_and_clear();
    let mut verdicts: Vec<(&str, usize)> = vec![];
    for c in &claims {
        match verdicts.iter_mut().find(|v| v.0 == c.verdict) {
            Some(v) => v.1 += 1,
            None => verdicts.push((&c.verdict, 1)),
        }
    }
    let tally: Vec<String> = verdicts.iter().map(|(v, n)| format!("{n} {v}")).collect();
    println!(
        "capsim reproduce{}: {} figures, 3 tables, {} claims of the paper ({}) in {:.0} s",
        if args.quick { " --quick" } else { "" },
        figs.len(),
        claims.len(),
        tally.join(", "),
        wall
    );
    println!("  report: {}", md.display());
    Ok(())
}

impl Study {
    /// The Table 2 branches in Table 2 order.
    pub fn table2_traced(&self) -> Vec<&Traced> {
        self.traced[..tables::TABLE2_PRINTED.len()].iter().collect()
    }
}

fn figures_of(study: &Study) -> Result<Vec<figures::Figure>> {
    let [f4a, f4b] = figures::fig4(study)?;
    Ok(vec![
        figures::fig2(study)?,
        figures::fig3(study)?,
        f4a,
        f4b,
        figures::fig5(study)?,
        figures::fig6(study)?,
        figures::fig7(study)?,
        figures::fig8(study)?,
        figures::fig9(study)?,
        figures::fig10(study)?,
        figures::fig11(study)?,
        figures::fig12(study)?,
        figures::fig13(study)?,
    ])
}
