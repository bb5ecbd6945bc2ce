//! Figures 2–13: what each caption and §5 say, recomputed and plotted.

use crate::compute::Traced;
use crate::plot::{closed_profile, line_chart, to_scale, Curve, Frame};
use crate::Study;
use anyhow::Result;
use capsim::solve::continuation::BranchPoint;

/// A rendered figure.
pub struct Figure {
    /// File name (`fig02.svg`).
    pub file: String,
    /// SVG text.
    pub svg: String,
    /// The paper's caption (quoted) and what we plotted.
    pub caption: String,
}

fn figure(
    number: usize,
    frame: Frame,
    curves: &[Curve],
    paper: &str,
    ours: &str,
) -> Result<Figure> {
    Ok(Figure {
        file: format!("fig{number:02}.svg"),
        svg: line_chart(&frame, curves)?,
        caption: format!("Figure {number}. Paper: “{paper}” — capsim: {ours}"),
    })
}

/// Stable part solid, unstable part (past the fold) dashed, of a quantity that vanishes at
/// rest (D, σ_ss) against Ω; the stable part starts from the reference state (0, 0).
fn branch_curves(t: &Traced, i: usize, pick: fn(&BranchPoint) -> f64) -> Vec<Curve> {
    let pts = |s: &[BranchPoint]| s.iter().map(|p| (p.ca, pick(p))).collect::<Vec<_>>();
    let mut stable = vec![(0.0, 0.0)];
    stable.extend(pts(t.stable()));
    vec![
        Curve::new(t.case.label.clone(), stable, i),
        Curve::new("", pts(t.unstable()), i).dashed(),
    ]
}

fn versus_ca(study: &Study, keys: &[&str], pick: fn(&BranchPoint) -> f64) -> Vec<Curve> {
    keys.iter()
        .enumerate()
        .flat_map(|(i, k)| branch_curves(study.traced(k), i, pick))
        .collect()
}

fn deformation(p: &BranchPoint) -> f64 {
    p.deformation
}

fn equator_tension(p: &BranchPoint) -> f64 {
    p.equator_tension
}

const OMEGA: &str = "capillary number Ω = μGd/E_s";
const DEFORMATION: &str = "deformation D = (a/A − b/B)/(a/A + b/B)";
const UNSTABLE: &str = "solid: stable steady branch; dashed: unstable branch past the fold Ω_c";

/// Figure 2: drop D vs Ω with Taylor's small-deformation line.
pub fn fig2(study: &Study) -> Result<Figure> {
    let t = study.traced("drop");
    let mut curves = branch_curves(t, 0, deformation);
    let top = t.critical().unwrap_or(0.06) * 1.05;
    curves.push(
        Curve::new(
            "Taylor D = (105/32) Ca",
            vec![(0.0, 0.0), (top, 105.0 / 32.0 * top)],
            1,
        )
        .dashed(),
    );
    let frame = Frame::fitted(
        "Drop, λ = 1: D against Ca",
        "capillary number Ca = μGd/γ",
        DEFORMATION,
        &curves,
    );
    figure(2, frame, &curves, "Deformation D of a liquid droplet as a function of capillary number Ω. Comparison between the results obtained by E. J. Hinch (private communication) and by the present model.", &format!("steady branch of the drop by continuation ({UNSTABLE}) with Taylor's small-deformation slope; Hinch's unpublished results are not available, so Taylor's theory is the independent comparison. Ca_c = {:.5}.", t.critical().unwrap_or(f64::NAN)))
}

/// Figure 3: σ_ss at the equator against time, below and above Ω_c.
pub fn fig3(study: &Study) -> Result<Figure> {
    let curves: Vec<Curve> = study
        .fig3
        .iter()
        .enumerate()
        .map(|(i, j)| {
            Curve::new(
                format!("Ω = {:.3} ({})", j.ca, j.status.name()),
                j.history.iter().map(|h| (h.t, h.equator_tension)).collect(),
                i,
            )
        })
        .collect();
    let frame = Frame::fitted(
        "Sphere: σ_ss at x = 0 against time",
        "time t (units 1/G)",
        "meridional tension σ_ss at x = 0 (units E_s)",
        &curves,
    );
    figure(3, frame, &curves, "Meridional elastic tension σ_ss at the centre of the membrane (x = 0) as a function of time t. For values of capillary number Ω lower than Ω_c, a steady state is reached, whereas when Ω > Ω_c, the tension grows without bound until burst occurs, due to membrane mechanical failure.", &format!("transient runs of the neo-Hookean sphere from rest (Ω_c = {:.5}); the run above Ω_c stops when max λ_s passes 4.", study.traced("sphere_1.00").critical().unwrap_or(f64::NAN)))
}

/// Successive steady profiles of one capsule (reference and four Ω up to the fold).
fn profiles(t: &Traced) -> Vec<Curve> {
    let stable = t.stable();
    let top = stable.last().map(|p| p.ca).unwrap_or(0.0);
    let mut curves = vec![];
    curves.push(
        Curve::new(
            "reference",
            closed_profile(&t.problem.meridian_curve(t.problem.reference_meridian(), 96)),
            5,
        )
        .dashed(),
    );
    for (i, f) in [0.25, 0.5, 0.75, 1.0].iter().enumerate() {
        let target = f * top;
        if let Some(p) = t.nearest(target) {
            curves.push(Curve::new(
                format!("Ω = {:.4}", p.ca),
                closed_profile(&t.problem.meridian_curve(&p.meridian, 96)),
                i,
            ));
        }
    }
    curves
}

/// Figure 4 (a) and (b): successive steady profiles.
pub fn fig4(study: &Study) -> Result<[Figure; 2]> {
    let paper = "Successive steady deformed profiles of a capsule for increasing values of the capillary number Ω. (a) Prolate ellipsoid A = 1.00, B = 0.75. (b) Disk A = 0.75, B = 1.00. The oblate profile is deformed into a prolate one by flow.";
    let mut out = vec![];
    for (part, key) in [("a", "spheroid_1.33"), ("b", "disk_0.75")] {
        let t = study.traced(key);
        let curves = profiles(t);
        let frame = to_scale(
            &format!("({part}) {}: steady profiles", t.case.label),
            &curves,
        );
        let mut f = figure(4, frame, &curves, paper, &format!("({part}) {} (isovolumic, the caption's A/B; lengths in units of d, the radius of the sphere of equal volume); reference shape dashed, the last profile is the fold.", t.case.label))?;
        f.file = format!("fig04{part}.svg");
        out.push(f);
    }
    let b = out.pop().expect("two");
    let a = out.pop().expect("two");
    Ok([a, b])
}

/// Figure 5: D vs Ω, oblate 0.75.
pub fn fig5(study: &Study) -> Result<Figure> {
    let curves = versus_ca(study, &["spheroid_0.75"], deformation);
    let frame = Frame::fitted(
        "Oblate spheroid A/B = 0.75: D against Ω",
        OMEGA,
        DEFORMATION,
        &curves,
    );
    let t = study.traced("spheroid_0.75");
    figure(5, frame, &curves, "Deformation D of an oblate ellipsoid (A = 0.75, B = 1.00), as a function of capillary number Ω. For values of the capillary number higher than Ω_c, no steady deformation can be obtained.", &format!("{UNSTABLE}; Ω_c = {:.5}, D(Ω_c) = {:.3}.", t.critical().unwrap_or(f64::NAN), t.branch.fold.as_ref().map(|f| f.deformation).unwrap_or(f64::NAN)))
}

/// Figure 6: σ_ss and σ_φφ along S for the oblate 0.75 at D = 0.4 and 0.8.
pub fn fig6(study: &Study) -> Result<Figure> {
    let t = study.traced("spheroid_0.75");
    let mut curves = vec![];
    for (i, key) in ["oblate_d0.4", "oblate_d0.8"].iter().enumerate() {
        let s = study.state(key);
        curves.push(Curve::new(
            format!("σ_ss, D = {:.2} (Ω = {:.4})", s.deformation, s.ca),
            s.along_s(&t.problem, 2),
            i,
        ));
        curves.push(
            Curve::new(
                format!("σ_φφ, D = {:.2}", s.deformation),
                s.along_s(&t.problem, 3),
                i,
            )
            .dashed(),
        );
    }
    let frame = Frame::fitted(
        "Oblate spheroid A/B = 0.75: tensions along the meridian",
        "initial arclength S from x = 0 (units d)",
        "elastic tension (units E_s)",
        &curves,
    );
    figure(6, frame, &curves, "Meridional and transverse elastic tensions σ_ss, σ_φφ, in the membrane, as functions of the initial arclength S for an oblate ellipsoid (A/B = 0.75). The capillary number is subcritical.", "steady shapes at D = 0.4 and D = 0.8 (§5.3), S = 0 at x = 0 and S at the pole on the right.")
}

/// Figure 7: σ_ss at x = 0 vs Ω for several shapes.
pub fn fig7(study: &Study) -> Result<Figure> {
    let keys = [
        "spheroid_0.75",
        "sphere_1.00",
        "spheroid_1.33",
        "spheroid_2.00",
        "slug_1.33",
        "disk_0.75",
    ];
    let curves = versus_ca(study, &keys, equator_tension);
    let frame = Frame::fitted(
        "σ_ss at x = 0 against Ω",
        OMEGA,
        "steady σ_ss at x = 0 (units E_s)",
        &curves,
    );
    figure(7, frame, &curves, "Values of the final steady meridional elastic tension σ_ss at x = 0, as a function of capillary number Ω, for capsules with different initial shapes.", &format!("steady branches, isovolumic neo-Hookean capsules; {UNSTABLE}."))
}

/// Figure 8: D vs Ω, same A/B, different shapes.
pub fn fig8(study: &Study) -> Result<Figure> {
    let keys = ["spheroid_1.33", "slug_1.33", "spheroid_0.75", "disk_0.75"];
    let curves = versus_ca(study, &keys, deformation);
    let frame = Frame::fitted("Same A/B, different shapes", OMEGA, DEFORMATION, &curves);
    figure(8, frame, &curves, "Deformation curves of isovolumic capsules. Capsules having the same initial aspect ratio A/B but different shapes behave differently.", &format!("A/B = 1.33 (spheroid, slug) and 0.75 (spheroid, disk); {UNSTABLE}."))
}

/// Figure 9: D vs Ω, same K_s.
pub fn fig9(study: &Study) -> Result<Figure> {
    let keys = ["spheroid_1.33", "slug_1.29", "spheroid_0.75", "disk_0.71"];
    let curves = versus_ca(study, &keys, deformation);
    let frame = Frame::fitted(
        "Same sphericity index K_s, different shapes",
        OMEGA,
        DEFORMATION,
        &curves,
    );
    figure(9, frame, &curves, "Deformation curves of isovolumic capsules. For the same value of the sphericity index K_s, the deformation curves are almost superimposed except near burst.", &format!("K_s = 0.986 (spheroid 1.33, slug 1.29) and K_s = 0.985 (spheroid 0.75, disk 0.71); {UNSTABLE}."))
}

/// Capillary numbers of Figure 10.
pub const FIG10_CA: [f64; 3] = [0.01, 0.03, 0.05];

/// Keys of the Table 3 capsules.
pub const TABLE3_KEYS: [&str; 11] = [
    "spheroid_0.75",
    "spheroid_0.78",
    "sphere_1.00",
    "spheroid_1.33",
    "spheroid_2.00",
    "spheroid_4.00",
    "slug_1.29",
    "slug_1.33",
    "slug_1.92",
    "disk_0.71",
    "disk_0.75",
];

/// (K_s, D) at Ω for the prolate (or oblate, with the sphere in both) capsules of Table 3.
pub fn deformation_vs_sphericity(study: &Study, ca: f64, prolate: bool) -> Vec<(f64, f64)> {
    let mut pts: Vec<(f64, f64)> = TABLE3_KEYS
        .iter()
        .map(|k| study.traced(k))
        .filter(|t| {
            let a = t.case.shape.aspect();
            a == 1.0 || (a > 1.0) == prolate
        })
        .filter_map(|t| Some((t.case.shape.sphericity_index(), t.at_ca(ca, deformation)?)))
        .collect();
    pts.sort_by(|a, b| a.0.total_cmp(&b.0));
    pts
}

/// Figure 10: D vs K_s at three Ω.
pub fn fig10(study: &Study) -> Result<Figure> {
    let mut curves = vec![];
    for (i, &ca) in FIG10_CA.iter().enumerate() {
        curves.push(
            Curve::new(
                format!("prolate, Ω = {ca}"),
                deformation_vs_sphericity(study, ca, true),
                i,
            )
            .with_markers(),
        );
        curves.push(
            Curve::new(
                format!("oblate, Ω = {ca}"),
                deformation_vs_sphericity(study, ca, false),
                i,
            )
            .dashed()
            .with_markers(),
        );
    }
    let frame = Frame::fitted(
        "D against the sphericity index K_s",
        "sphericity index K_s",
        DEFORMATION,
        &curves,
    );
    figure(10, frame, &curves, "Effect of the sphericity index K_s on the deformation D for three different values of capillary number Ω. For oblate capsules (A/B < 1), a small variation in K_s creates a large change in D.", "all capsules of Table 3 (points; lines join capsules of one family for the eye: solid prolate, dashed oblate, the sphere in both); a capsule is missing at an Ω above its Ω_c.")
}

/// Mooney ψ' values of Figures 11 and 13.
pub const PSI_VALUES: [f64; 3] = [0.0, 0.5, 1.0];

/// Legend labels ψ' = … for the curve pairs (stable, unstable) of the ψ' values.
fn label_by_psi(curves: &mut [Curve]) {
    for (k, c) in curves
        .iter_mut()
        .filter(|c| !c.label.is_empty())
        .enumerate()
    {
        c.label = match PSI_VALUES[k] {
            0.0 => "ψ' = 0 (neo-Hookean)".into(),
            p => format!("ψ' = {p}"),
        };
    }
}

/// Figure 11: effect of ψ' on D, prolate 1.33.
pub fn fig11(study: &Study) -> Result<Figure> {
    let keys = [
        "spheroid_1.33",
        "spheroid_1.33_psi0.5",
        "spheroid_1.33_psi1",
    ];
    let mut curves = versus_ca(study, &keys, deformation);
    label_by_psi(&mut curves);
    let frame = Frame::fitted(
        "Prolate spheroid A/B = 1.33: effect of ψ'",
        OMEGA,
        DEFORMATION,
        &curves,
    );
    figure(11, frame, &curves, "Influence of the membrane material properties on the deformation D of a prolate ellipsoid with aspect ratio A/B = 1.33. ψ' = 0 corresponds to a neo-Hookean material. As the nonlinearity of the material behaviour increases, the capsule deforms more readily, and burst occurs at lower values of Ω.", &format!("Mooney membranes ψ' = 0, 0.5, 1 (the paper does not give its values); {UNSTABLE}."))
}

/// λ_sλ_φ along S of the steady states `(branch key, state key)`, labelled by the branch
/// (and its Ω when `with_ca`).
fn dilatation_curves(study: &Study, keys: &[(&str, &str)], with_ca: bool) -> Vec<Curve> {
    keys.iter()
        .enumerate()
        .map(|(i, (case, state))| {
            let t = study.traced(case);
            let s = study.state(state);
            let label = if with_ca {
                format!("{} (Ω = {:.4})", t.case.label, s.ca)
            } else {
                t.case.label.clone()
            };
            Curve::new(label, s.along_s(&t.problem, 4), i)
        })
        .collect()
}

/// Figure 12: λ_sλ_φ along S at D = 0.6.
pub fn fig12(study: &Study) -> Result<Figure> {
    let keys = [
        ("sphere_1.00", "sphere_d0.6"),
        ("spheroid_1.33", "spheroid_1.33_d0.6"),
        ("slug_1.33", "slug_1.33_d0.6"),
        ("spheroid_0.75", "oblate_d0.6"),
        ("disk_0.75", "disk_0.75_d0.6"),
    ];
    let curves = dilatation_curves(study, &keys, false);
    let frame = Frame::fitted(
        "Local area dilatation at D = 0.6",
        "initial arclength S from x = 0 (units d)",
        "area dilatation λ_s λ_φ",
        &curves,
    );
    figure(12, frame, &curves, "Evolution of the local area dilatation (λ_s λ_φ) along the capsule profile, as a function of the initial arclength S of the capsule meridian. The area change is less important for an initially oblate capsule (A/B < 1).", "steady shapes with D = 0.6, neo-Hookean membranes.")
}

/// Figure 13: effect of ψ' on λ_sλ_φ, oblate 0.75.
pub fn fig13(study: &Study) -> Result<Figure> {
    let keys = [
        ("spheroid_0.75", "oblate_d0.6"),
        ("spheroid_0.75_psi1", "oblate_psi1_d0.6"),
    ];
    let mut curves = dilatation_curves(study, &keys, true);
    for (c, psi) in curves.iter_mut().zip(["0 (neo-Hookean)", "1"]) {
        let ca = c.label.rsplit_once('(').map(|p| p.1).unwrap_or(")");
        c.label = format!("ψ' = {psi} ({ca}");
    }
    let frame = Frame::fitted(
        "Oblate spheroid A/B = 0.75: effect of ψ' on λ_s λ_φ",
        "initial arclength S from x = 0 (units d)",
        "area dilatation λ_s λ_φ",
        &curves,
    );
    figure(13, frame, &curves, "Influence of the membrane properties on the local area change for an oblate ellipsoidal capsule with aspect ratio A/B = 0.75. λ_s λ_φ measures the local area dilatation and S is the initial arclength on the meridian of the capsule.", "steady shapes with D = 0.6 (the value of the paper's figure 12), ψ' = 0 and 1.")
}

/// Figure 14 (beyond the paper): the drop's Ca_c and D at the fold against λ.
pub fn fig14(study: &Study) -> Result<Figure> {
    Ok(Figure {
        file: "fig14.svg".into(),
        svg: crate::viscosity::fold_figure(&study.drops)?,
        caption: format!(
            "Figure 14 (beyond the paper, which has λ = 1 only). capsim: the drop's critical capillary number Ca_c (×10) and its deformation D at the fold against the viscosity ratio λ, each from a mesh study at N = {:?} (Table 4).",
            study.res.study_nodes
        ),
    })
}

/// Figure 15 (beyond the paper): D(t) of the neo-Hookean sphere for λ = 0.2, 1, 5.
pub fn fig15(study: &Study) -> Result<Figure> {
    Ok(Figure {
        file: "fig15.svg".into(),
        svg: crate::viscosity::history_figure(&study.capsules)?,
        caption: format!(
            "Figure 15 (beyond the paper). capsim: D(t) of the neo-Hookean sphere at Ω = {} from rest for λ = 0.2, 1, 5 (N = {}): the same steady D, reached later at larger λ (Table 5).",
            crate::viscosity::CAPSULE_CA,
            study.res.nodes
        ),
    })
}
