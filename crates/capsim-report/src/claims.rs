//! Every quantitative claim of the paper's §4–6, with capsim's number and a verdict.

use crate::compute::Traced;
use crate::figures::{deformation_vs_sphericity, FIG10_CA, PSI_VALUES};
use crate::tables::{table2, table3};
use crate::Study;
use serde::Serialize;

/// One claim checked.
#[derive(Debug, Serialize)]
pub struct Claim {
    /// Where the paper makes it.
    pub section: String,
    /// The claim, quoted or paraphrased closely.
    pub claim: String,
    /// capsim's number(s).
    pub capsim: String,
    /// `agrees`, `agrees in order of magnitude`, `differs` or `not checkable`.
    pub verdict: String,
    /// For a difference: the reason as far as it is known.
    pub reason: String,
}

fn claim(section: &str, text: &str, capsim: String, verdict: &str, reason: &str) -> Claim {
    Claim {
        section: section.into(),
        claim: text.into(),
        capsim,
        verdict: verdict.into(),
        reason: reason.into(),
    }
}

fn agrees(ok: bool) -> &'static str {
    if ok {
        "agrees"
    } else {
        "differs"
    }
}

fn fold_value(t: &Traced, pick: fn(&capsim::solve::fold::Fold) -> f64) -> f64 {
    t.branch.fold.as_ref().map(pick).unwrap_or(f64::NAN)
}

fn range(v: &[f64]) -> (f64, f64) {
    v.iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &x| {
            (a.min(x), b.max(x))
        })
}

/// Largest value of λ_sλ_φ − 1 along the meridian of a state.
fn max_dilatation(study: &Study, case: &str, state: &str) -> f64 {
    let t = study.traced(case);
    study
        .state(state)
        .along_s(&t.problem, 4)
        .iter()
        .map(|p| p.1 - 1.0)
        .fold(f64::NEG_INFINITY, f64::max)
}

/// All claims, in the order of the paper.
pub fn claims(study: &Study) -> Vec<Claim> {
    let mut out = vec![];
    section4(study, &mut out);
    section5_burst(study, &mut out);
    section5_shapes(study, &mut out);
    section5_area(study, &mut out);
    out
}

fn section4(study: &Study, out: &mut Vec<Claim>) {
    let t1 = &study.table1;
    let (present, ra) = t1.replica_max;
    let ours = t1.capsim_max.last().map(|p| p.1).unwrap_or(f64::NAN);
    out.push(claim(
        "§4, Table 1",
        "with the present treatment of the singularity the velocity on the rigid 4:1 spheroid is everywhere below 0.01 % of its undisturbed value, about 1 % with the Rallison–Acrivos treatment (31 evenly spaced points)",
        format!("replica of the paper's Simpson scheme, 31 points: max {present:.1e} (subtraction) vs {ra:.1e} (Rallison–Acrivos), ratio {:.0}; capsim spectral N = 32: {ours:.1e}", ra / present),
        if present < 1e-3 && ra > 10.0 * present { "agrees in order of magnitude" } else { "differs" },
        "our replica of the subtraction scheme reaches 1e-5–1e-4 at most points but a few 1e-4 at the pole, where the integrand has an O(1) variation over the last interval (the paper's own remark on point N − 1); the paper's normalisation of the table is not stated (we divide by max |v∞|)",
    ));
    let sphere = study.traced("sphere_1.00");
    let l03 = sphere.max_stretch_at(0.03).unwrap_or(f64::NAN);
    out.push(claim(
        "§4",
        "without smoothing the scheme converges up to Ω ≈ 0.03, for which the maximum λ_s is 1.2",
        format!("max λ_s = {l03:.3} at Ω = 0.03 (sphere)"),
        agrees((l03 - 1.2).abs() < 0.05),
        "our steady shape at Ω = 0.03 is stretched more than the paper says; the paper's number may be rounded or refer to its smoothed-free runs that had not converged",
    ));
    let printed = study.traced("sphere_1.00_paperqs");
    out.push(claim(
        "§3, eq. (3.10a)",
        "the tangential load carries a factor 1/λ_s²: q_s = (1/λ_s²)[dσ_ss/ds + …]",
        format!("with the factor as printed the sphere's fold moves to Ω_c = {:.4} (D = {:.3}, λ_s = {:.2}); without it Ω_c = {:.4}", printed.critical().unwrap_or(f64::NAN), fold_value(printed, |f| f.deformation), fold_value(printed, |f| f.max_stretch), sphere.critical().unwrap_or(f64::NAN)),
        "differs",
        "a misprint: the factor is absent from the membrane equilibrium equations (Green & Adkins 1960), and with it the paper's own Table 2 (0.083 < Ω_c < 0.086 for the sphere) could not hold; capsim omits it (`--paper-qs-factor` runs it)",
    ));
    let lc = fold_value(sphere, |f| f.max_stretch);
    let paper_test = study.bounds[1].paper().stretch.unwrap_or(f64::NAN);
    out.push(claim(
        "§4",
        "near burst λ_s is roughly 2.8 (sphere, N = 48)",
        format!("max λ_s = {lc:.2} at the fold Ω_c; {paper_test:.2} on the last shape accepted by the paper's 2.5 % test"),
        "differs",
        "the paper's 2.5 % convergence test accepts shapes that are still creeping towards burst just above Ω_c; at the true fold the stretch is higher",
    ));
    let ratios: Vec<String> = [0.002, 0.005, 0.01]
        .iter()
        .map(|&ca| {
            let d = sphere
                .steady_at(ca)
                .map(|s| s.deformation)
                .unwrap_or(f64::NAN);
            format!(
                "Ω = {ca}: D = {d:.4}, D/((75/4)Ω) = {:.3}",
                d / (75.0 / 4.0 * ca)
            )
        })
        .collect();
    out.push(claim(
        "§5.2",
        "agreement within 10 % with the O(Ω²) small-deformation theory of Barthès-Biesel & Chhim (1981) for the Mooney sphere as long as Ω < 0.01 and D < 10 %",
        format!("against the first-order theory D = (75/4)Ω: {}", ratios.join("; ")),
        "not checkable",
        "the second-order coefficient of the theory is not available to us; capsim agrees with the first-order slope 75/4 as Ω → 0 to 1e-3 (`capsim validate`), and its D falls below the first-order line by 10 % near Ω = 0.004",
    ));
    let drop = study.traced("drop");
    let slope = drop.at_ca(0.005, |p| p.deformation).unwrap_or(f64::NAN) / 0.005;
    out.push(claim(
        "§5.2, Figure 2",
        "very good agreement with E. J. Hinch's drop results",
        format!(
            "D/Ca at Ca = 0.005: {slope:.3} (Taylor 105/32 = {:.3}); Ca_c = {:.5}",
            105.0 / 32.0,
            drop.critical().unwrap_or(f64::NAN)
        ),
        "not checkable",
        "Hinch's results are unpublished; capsim is compared with Taylor's theory instead (agrees)",
    ));
}

fn section5_burst(study: &Study, out: &mut Vec<Claim>) {
    burst_figure3(study, out);
    let stretches = burst_table2(study, out);
    burst_shapes(study, out);
    burst_tensions(study, &stretches, out);
}

/// §5.3, Figure 3: σ_ss below and above Ω_c.
fn burst_figure3(study: &Study, out: &mut Vec<Claim>) {
    let below = &study.fig3[0];
    let above = &study.fig3[1];
    let last = |j: &crate::compute::Judged| {
        j.history
            .last()
            .map(|h| h.equator_tension)
            .unwrap_or(f64::NAN)
    };
    out.push(claim(
        "§5.3, Figure 3",
        "below Ω_c σ_ss at x = 0 reaches a finite steady value; above Ω_c it grows without bound",
        format!(
            "Ω = {}: {} with σ_ss = {:.3}; Ω = {}: {} with σ_ss = {:.3} when λ_s passed 4",
            below.ca,
            below.status.name(),
            last(below),
            above.ca,
            above.status.name(),
            last(above)
        ),
        agrees(below.strict_steady && above.status == capsim::solve::transient::Status::Burst),
        "",
    ));
}

/// §5.3, Table 2: the bounds of Ω_c and the stretch near burst; returns the max λ_s at each
/// fold.
fn burst_table2(study: &Study, out: &mut Vec<Claim>) -> Vec<f64> {
    let rows = table2(&study.table2_traced(), &study.bounds);
    let inside = rows.iter().filter(|r| r.critical_in_paper_bounds).count();
    let excess = range(
        &rows
            .iter()
            .filter_map(|r| Some(r.paper_lower / r.ca_critical? - 1.0))
            .collect::<Vec<_>>(),
    );
    let names: Vec<String> = rows
        .iter()
        .filter(|r| !r.critical_in_paper_bounds)
        .map(|r| {
            format!(
                "{} {:.2}: {:.4}",
                r.shape,
                r.aspect,
                r.ca_critical.unwrap_or(f64::NAN)
            )
        })
        .collect();
    out.push(claim(
        "§5.3, Table 2",
        "Ω_c lies between the printed lower bound (last steady profile) and upper bound (continuous deformation)",
        format!("{inside} of 8 folds inside the paper's bounds; outside: {}", names.join("; ")),
        agrees(inside == 8),
        &format!("the bounds come from transient runs judged steady by the 2.5 % test: shapes creeping slowly just above the fold pass it, so the printed lower bounds lie mostly above the fold, from {:+.1} % to {:+.1} % of it (our replica of the procedure reproduces this, Table 2)", 100.0 * excess.0, 100.0 * excess.1),
    ));
    let steps_off = |r: &crate::tables::Table2Row| {
        r.paper_test_lower
            .map(|l| ((l - r.paper_lower) / (r.paper_upper - r.paper_lower)).round() as i64)
    };
    let same = rows.iter().filter(|r| steps_off(r) == Some(0)).count();
    let within_one = rows
        .iter()
        .all(|r| steps_off(r).is_some_and(|k| k.abs() <= 1));
    out.push(claim(
        "§5.3, Table 2",
        "lower and upper bounds of Ω_c on the paper's grid of Ω",
        format!("transient runs on the same grid judged by the paper's 2.5 % test give the printed bounds for {same} of 8 shapes{}; with a strict test the bounds bracket the fold", if within_one { ", the others one grid step off" } else { "" }),
        if same == 8 { "agrees" } else if within_one { "agrees to one grid step" } else { "differs" },
        "where the replica differs, by one grid step: resolution (N = 48 smoothed in the paper) and the exact moment the test is met",
    ));
    let ls: Vec<f64> = rows
        .iter()
        .filter_map(|r| r.max_stretch_at_critical)
        .collect();
    let lp: Vec<f64> = rows.iter().filter_map(|r| r.paper_test_stretch).collect();
    let (a, b) = range(&ls);
    let (c, d) = range(&lp);
    out.push(claim(
        "§5.3, Table 2",
        "near burst λ_s is of order 2.5 (λ_c = 2.3–2.8), much less than the failure stretch of an elastomer (≈ 4)",
        format!("max λ_s at the fold: {a:.2}–{b:.2}; on the last shape accepted by the paper's test: {c:.2}–{d:.2}"),
        "differs",
        "the printed λ_c is the stretch of a shape accepted by the 2.5 % test, not of the fold; the fold itself is reached at λ_s 3.1–3.7, still below 4, so the conclusion (burst by loss of equilibrium before material failure) stands",
    ));
    ls
}

/// §5.4, Figures 4 and 5: the shapes just before burst.
fn burst_shapes(study: &Study, out: &mut Vec<Claim>) {
    let oblate = study.traced("spheroid_0.75");
    let dc = fold_value(oblate, |f| f.deformation);
    out.push(claim(
        "§5.4, Figure 5",
        "just before burst the oblate ellipsoid (A/B = 0.75) reaches D of the order of 0.8",
        format!(
            "D = {dc:.3} at Ω_c = {:.5}",
            oblate.critical().unwrap_or(f64::NAN)
        ),
        agrees((0.7..0.9).contains(&dc)),
        "",
    ));
    let tp = study.traced("disk_0.75");
    let (ad, bd) = tp
        .stable()
        .last()
        .map(|p| tp.problem.semi_axes(&p.meridian))
        .unwrap_or((f64::NAN, f64::NAN));
    let pr = study.traced("spheroid_1.33");
    let (ap, bp) = pr
        .stable()
        .last()
        .map(|p| pr.problem.semi_axes(&p.meridian))
        .unwrap_or((f64::NAN, f64::NAN));
    out.push(claim(
        "§5.4, Figure 4",
        "the disk is deformed into a prolate profile, and at high flow strengths the final profiles of the disk and of the prolate ellipsoid are quite similar",
        format!("at the fold: disk a = {ad:.3}, b = {bd:.3}; prolate spheroid a = {ap:.3}, b = {bp:.3}"),
        agrees(ad > bd && (ad - ap).abs() < 0.15 * ap && (bd - bp).abs() < 0.15 * bp),
        "",
    ));
}

/// §5.3, Figures 6 and 7: the tensions at the fold and along the oblate spheroid; `ls` the
/// max λ_s at each fold.
fn burst_tensions(study: &Study, ls: &[f64], out: &mut Vec<Claim>) {
    let oblate = study.traced("spheroid_0.75");
    let fold_s: Vec<f64> = study
        .table2_traced()
        .iter()
        .map(|t| fold_value(t, |f| f.equator_tension))
        .collect();
    let (smin, smax) = range(&fold_s);
    let (lmin, _) = range(ls);
    out.push(claim(
        "§5.3, Figure 7",
        "burst occurs when the slope of σ_ss(Ω) increases sharply, for σ_ss > 1.5 and λ_s > 2.5",
        format!("at the fold σ_ss(x = 0) = {smin:.2}–{smax:.2}, max λ_s ≥ {lmin:.2} (8 shapes); dσ_ss/dΩ → ∞ there (fold)"),
        agrees(smin > 1.5 && lmin > 2.5),
        "",
    ));
    for (key, d) in [("oblate_d0.4", 0.4), ("oblate_d0.8", 0.8)] {
        let s = study.state(key);
        let sig = s.along_s(&oblate.problem, 2);
        let phi = s.along_s(&oblate.problem, 3);
        let decreasing = sig.windows(2).all(|w| w[1].1 <= w[0].1 + 1e-9);
        let positive = sig.iter().all(|p| p.1 > 0.0);
        let (p0, p1) = (phi[0].1, phi[phi.len() - 1].1);
        out.push(claim(
            "§5.3, Figure 6",
            &format!("D = {d}: σ_ss is a decreasing function of S and always positive; σ_φφ is negative near the centre (x = 0) and positive near the extremity"),
            format!("σ_ss from {:.3} (x = 0) to {:.3} (pole), {}; σ_φφ = {p0:.3} at x = 0, {p1:.3} at the pole", sig[0].1, sig[sig.len() - 1].1, if decreasing { "monotone" } else { "not monotone" }),
            agrees(decreasing && positive && p0 < 0.0 && p1 > 0.0),
            "",
        ));
    }
    let s = study.state("oblate_d0.8");
    let (eq, pole) = (s.ends[2].1 / s.ends[3].1, s.ends[2].0 / s.ends[3].0);
    out.push(claim(
        "§5.3, Figure 6",
        "for D = 0.8, σ_ss/σ_φφ is of order 10 near the centre and of order unity near the axis",
        format!("σ_ss/σ_φφ = {eq:.1} at x = 0 and {pole:.2} at the pole"),
        agrees(eq.abs() > 3.0 && eq.abs() < 30.0 && (pole - 1.0).abs() < 0.5),
        "",
    ));
}

fn section5_shapes(study: &Study, out: &mut Vec<Claim>) {
    let ca = 0.03;
    shapes_sphericity(study, ca, out);
    shapes_superimposed(study, out);
    shapes_sensitivity(study, out);
    shapes_mooney(study, ca, out);
}

/// D of the traced branch `key` at Ω = `ca` (interpolated).
fn deformation_at(study: &Study, key: &str, ca: f64) -> f64 {
    study
        .traced(key)
        .at_ca(ca, |p| p.deformation)
        .unwrap_or(f64::NAN)
}

/// §5.4, Figures 8 and 10: D against K_s at Ω = `ca`, at equal A/B and across the capsules.
fn shapes_sphericity(study: &Study, ca: f64, out: &mut Vec<Claim>) {
    let exact = |key: &str, ca: f64| {
        study
            .traced(key)
            .steady_at(ca)
            .map(|s| s.deformation)
            .unwrap_or(f64::NAN)
    };
    let (sp, sl, ob, di) = (
        exact("spheroid_1.33", ca),
        exact("slug_1.33", ca),
        exact("spheroid_0.75", ca),
        exact("disk_0.75", ca),
    );
    out.push(claim(
        "§5.4, Figure 8",
        "away from Ω_c, D increases with K_s for prolate capsules and decreases with K_s for oblate ones — read as a comparison at equal A/B (the capsules of figure 8)",
        format!("Ω = {ca}: spheroid 1.33 (K_s 0.986) D = {sp:.4} vs slug 1.33 (K_s 0.983) {sl:.4}; spheroid 0.75 (K_s 0.985) {ob:.4} vs disk 0.75 (K_s 0.989) {di:.4}"),
        agrees(sp > sl && ob > di),
        "at equal A/B the slug deforms more than the spheroid although its K_s is lower, and the disk more than the oblate spheroid although its K_s is higher: the opposite of the claim in both families, by 1–3 %; converged in N (the same holds at N = 12 and 24). The trend across all capsules (next row) is the robust statement",
    ));
    let monotone = |pts: &[(f64, f64)], increasing: bool| {
        pts.windows(2)
            .all(|w| (w[1].1 > w[0].1) == increasing || w[1].0 == w[0].0)
    };
    let pro = deformation_vs_sphericity(study, ca, true);
    let obl = deformation_vs_sphericity(study, ca, false);
    let fmt = |pts: &[(f64, f64)]| {
        pts.iter()
            .map(|p| format!("({:.3}, {:.3})", p.0, p.1))
            .collect::<Vec<_>>()
            .join(" ")
    };
    out.push(claim(
        "§5.4, Figures 8 and 10",
        "D is an increasing function of K_s for prolate capsules and a decreasing function for oblate ones — read across all capsules of Table 3",
        format!("Ω = {ca}, (K_s, D) in order of K_s: prolate {}; oblate {}", fmt(&pro), fmt(&obl)),
        agrees(monotone(&pro, true) && monotone(&obl, false)),
        "not monotone where two capsules of different shape have nearly equal K_s: K_s alone does not order D (see the row above)",
    ));
}

/// §5.4, Figure 9: capsules of the same K_s.
fn shapes_superimposed(study: &Study, out: &mut Vec<Claim>) {
    let d = |key: &str, ca: f64| deformation_at(study, key, ca);
    for (a, b, why) in [
        ("spheroid_1.33", "slug_1.29", "the prolate pair differs by a few per cent: close to superimposed"),
        ("spheroid_0.75", "disk_0.71", "the oblate pair is not superimposed: the disk deforms markedly more than the spheroid of equal K_s at moderate Ω, while their Ω_c nearly coincide — the reverse of the paper's picture"),
    ] {
        let (ta, tb) = (study.traced(a), study.traced(b));
        let top = 0.6 * ta.critical().unwrap_or(0.05).min(tb.critical().unwrap_or(0.05));
        let grid: Vec<f64> = (1..=12).map(|k| top * k as f64 / 12.0).collect();
        let worst = grid
            .iter()
            .map(|&c| ((d(a, c) - d(b, c)) / d(a, c)).abs())
            .fold(0.0, f64::max);
        let worst_abs = grid
            .iter()
            .map(|&c| (d(a, c) - d(b, c)).abs())
            .fold(0.0, f64::max);
        out.push(claim(
            "§5.4, Figure 9",
            "capsules of the same K_s have almost superimposed deformation curves except near burst, where their Ω_c differ",
            format!("{} vs {}: D differs by at most {:.1} % (|ΔD| ≤ {worst_abs:.3}) for Ω ≤ {top:.3}; Ω_c = {:.4} vs {:.4}", ta.case.label, tb.case.label, 100.0 * worst, ta.critical().unwrap_or(f64::NAN), tb.critical().unwrap_or(f64::NAN)),
            agrees(worst < 0.1),
            why,
        ));
    }
}

/// §5.4, Figure 10: the sensitivity of D to K_s.
fn shapes_sensitivity(study: &Study, out: &mut Vec<Claim>) {
    let spread = |pts: &[(f64, f64)]| {
        let (k0, k1) = range(&pts.iter().map(|p| p.0).collect::<Vec<_>>());
        let (d0, d1) = range(&pts.iter().map(|p| p.1).collect::<Vec<_>>());
        ((k1 - k0) / k1, d1 / d0 - 1.0)
    };
    let spreads: Vec<(f64, f64, f64, f64, f64)> = FIG10_CA
        .iter()
        .map(|&c| {
            let (ko, dob) = spread(&deformation_vs_sphericity(study, c, false));
            let (kp, dp) = spread(&deformation_vs_sphericity(study, c, true));
            (c, ko, dob, kp, dp)
        })
        .collect();
    let text: Vec<String> = spreads
        .iter()
        .map(|(c, ko, dob, kp, dp)| format!("Ω = {c}: oblate capsules and sphere span K_s by {:.1} % and D by {:.1} % (ratio {:.0}), prolate ones K_s by {:.1} % and D by {:.1} % (ratio {:.0})", 100.0 * ko, 100.0 * dob, dob / ko, 100.0 * kp, 100.0 * dp, dp / kp))
        .collect();
    // Sensitivity: relative spread of D per relative spread of K_s.
    let sharper = |s: &(f64, f64, f64, f64, f64)| s.2 / s.1 > s.4 / s.3;
    let strong = spreads
        .iter()
        .any(|s| s.1 < 0.02 && s.2 > 0.3 && sharper(s));
    let near = spreads
        .iter()
        .any(|s| s.1 < 0.02 && s.2 > 0.2 && sharper(s));
    out.push(claim(
        "§5.4, Figure 10",
        "for oblate capsules a variation of K_s under 2 % changes D by more than 30 %; prolate capsules are not very sensitive to K_s",
        text.join("; "),
        if strong { "agrees" } else if near { "agrees in order of magnitude" } else { "differs" },
        "the spread of D among the oblate capsules exceeds 30 % at small Ω and falls below it as Ω grows; D is not a function of K_s alone (rows above)",
    ));
}

/// §5.5, Figure 11: the Mooney parameter ψ'.
fn shapes_mooney(study: &Study, ca: f64, out: &mut Vec<Claim>) {
    let d = |key: &str, ca: f64| deformation_at(study, key, ca);
    let keys = [
        "spheroid_1.33",
        "spheroid_1.33_psi0.5",
        "spheroid_1.33_psi1",
    ];
    let ds: Vec<f64> = keys.iter().map(|k| d(k, ca)).collect();
    let cs: Vec<f64> = keys
        .iter()
        .map(|k| study.traced(k).critical().unwrap_or(f64::NAN))
        .collect();
    out.push(claim(
        "§5.5, Figure 11",
        "D increases with ψ' at given Ω, and Ω_c decreases with ψ'",
        format!(
            "ψ' = {:?}: D(Ω = {ca}) = {:.4}, {:.4}, {:.4}; Ω_c = {:.4}, {:.4}, {:.4}",
            PSI_VALUES, ds[0], ds[1], ds[2], cs[0], cs[1], cs[2]
        ),
        agrees(ds[0] < ds[1] && ds[1] < ds[2] && cs[0] > cs[1] && cs[1] > cs[2]),
        "",
    ));
}

fn section5_area(study: &Study, out: &mut Vec<Claim>) {
    let ob = area_dilatation(study, out);
    area_tension_and_mooney(study, ob, out);
    area_table3_and_burst(study, out);
}

/// §5.6, Figure 12: the area dilatation λ_sλ_φ; returns max(λ_sλ_φ − 1) of the oblate
/// spheroid 0.75 at D = 0.6.
fn area_dilatation(study: &Study, out: &mut Vec<Claim>) -> f64 {
    let states = [
        ("sphere_1.00", "sphere_d0.6"),
        ("spheroid_1.33", "spheroid_1.33_d0.6"),
        ("slug_1.33", "slug_1.33_d0.6"),
        ("spheroid_0.75", "oblate_d0.6"),
        ("disk_0.75", "disk_0.75_d0.6"),
    ];
    let min = states
        .iter()
        .flat_map(|(c, s)| study.state(s).along_s(&study.traced(c).problem, 4))
        .map(|p| p.1)
        .fold(f64::INFINITY, f64::min);
    out.push(claim(
        "§5.6, Figure 12",
        "λ_sλ_φ is always greater than unity (D = 0.6)",
        format!("min λ_sλ_φ over five shapes at D = 0.6: {min:.4}"),
        agrees(min > 1.0),
        "",
    ));
    let (s4, s6) = (
        max_dilatation(study, "sphere_1.00", "sphere_d0.4"),
        max_dilatation(study, "sphere_1.00", "sphere_d0.6"),
    );
    out.push(claim(
        "§5.6",
        "λ_sλ_φ increases with D",
        format!("sphere: max(λ_sλ_φ − 1) = {s4:.3} at D = 0.4, {s6:.3} at D = 0.6"),
        agrees(s6 > s4),
        "",
    ));
    let ob = max_dilatation(study, "spheroid_0.75", "oblate_d0.6");
    let centre = |case: &str, state: &str| {
        study.state(state).along_s(&study.traced(case).problem, 4)[0].1 - 1.0
    };
    let (c_ob, c_sp) = (
        centre("spheroid_0.75", "oblate_d0.6"),
        centre("sphere_1.00", "sphere_d0.6"),
    );
    out.push(claim(
        "§5.6, Figure 12",
        "for the same deformation, (λ_sλ_φ − 1) of the oblate ellipsoid (0.75) is roughly half that of the sphere",
        format!("D = 0.6: max(λ_sλ_φ − 1) = {ob:.3} (oblate) vs {s6:.3} (sphere), ratio {:.2}; at x = 0: {c_ob:.3} vs {c_sp:.3}, ratio {:.2}", ob / s6, c_ob / c_sp),
        match ((0.35..0.65).contains(&(ob / s6)), (0.35..0.65).contains(&(c_ob / c_sp))) {
            (true, _) => "agrees",
            (false, true) => "partly agrees",
            (false, false) => "differs",
        },
        "the oblate capsule dilates less than the sphere everywhere, as the paper says; the ratio depends on where it is read: near one half at x = 0, much closer to one for the maxima along the meridian. The paper does not say which it used",
    ));
    ob
}

/// §5.6, Figures 7, 8 and 13: the oblate spheroid's tension and D against the sphere's, and
/// ψ' = 1 against `ob`, the oblate spheroid's max(λ_sλ_φ − 1) at ψ' = 0.
fn area_tension_and_mooney(study: &Study, ob: f64, out: &mut Vec<Claim>) {
    let ca = 0.05;
    let (t_ob, t_sp) = (study.traced("spheroid_0.75"), study.traced("sphere_1.00"));
    let sig = |t: &Traced| t.at_ca(ca, |p| p.equator_tension).unwrap_or(f64::NAN);
    let dd = |t: &Traced| t.at_ca(ca, |p| p.deformation).unwrap_or(f64::NAN);
    out.push(claim(
        "§5.6, Figures 7 and 8",
        "at the same Ω the oblate ellipsoid (0.75) has lower σ_ss but larger D than the sphere",
        format!(
            "Ω = {ca}: σ_ss(x = 0) = {:.3} vs {:.3}, D = {:.3} vs {:.3}",
            sig(t_ob),
            sig(t_sp),
            dd(t_ob),
            dd(t_sp)
        ),
        agrees(sig(t_ob) < sig(t_sp) && dd(t_ob) > dd(t_sp)),
        "",
    ));
    let p1 = max_dilatation(study, "spheroid_0.75_psi1", "oblate_psi1_d0.6");
    out.push(claim(
        "§5.6, Figure 13",
        "ψ' = 1 has a favourable influence (less area dilatation) on the oblate ellipsoid",
        format!("D = 0.6: max(λ_sλ_φ − 1) = {p1:.3} (ψ' = 1) vs {ob:.3} (ψ' = 0)"),
        agrees(p1 < ob),
        "",
    ));
}

/// §5.4, Table 3 and §6: the sphericity indices and the cause of burst.
fn area_table3_and_burst(study: &Study, out: &mut Vec<Claim>) {
    let t3 = table3().unwrap_or_default();
    let bad: Vec<String> = t3
        .iter()
        .filter(|r| !r.agrees)
        .map(|r| {
            format!(
                "{} {:.2}: K_s = {:.3} (printed {:.3})",
                r.shape, r.aspect, r.sphericity_index, r.paper_sphericity_index
            )
        })
        .collect();
    out.push(claim(
        "§5.4, Table 3",
        "sphericity index K_s and isovolumic semi-axes of the 11 shapes",
        format!("{} of 11 rows agree to the printed digits; {}", 11 - bad.len(), if bad.is_empty() { "none differs".into() } else { bad.join("; ") }),
        agrees(bad.is_empty()),
        "K_s of the 4:1 spheroid: the exact value is 0.782 (closed form for the spheroid area); 0.881 looks like a transposition of digits",
    ));
    let folds = study
        .table2_traced()
        .iter()
        .filter(|t| t.critical().is_some())
        .count();
    out.push(claim(
        "§6",
        "burst is due to the non-existence of a steady equilibrium state (Mooney–Rivlin membrane), not to material failure",
        format!("a fold of the steady branch (no steady state beyond it) is found for {folds} of 8 shapes, with max λ_s < 4 there"),
        agrees(folds == 8 && study.table2_traced().iter().all(|t| fold_value(t, |f| f.max_stretch) < 4.0)),
        "",
    ));
}
