//! The membrane modulus from measured deformations: given points (shear rate G in 1/s,
//! deformation D, optionally its standard uncertainty), the outer viscosity μ (Pa·s) and the
//! capsule radius d (m), the surface modulus E_s (N/m) whose steady curve
//! D(Ω), Ω = μGd/E_s, fits them best in weighted least squares, with its standard error and a
//! 95 % confidence interval.
//!
//! The model is the steady branch of the problem ([`curve::SteadyCurve`]); the fit is a
//! one-parameter minimisation of χ²(E_s) = Σ wᵢ (Dᵢ − D(μGᵢd/E_s))² (wᵢ = 1/σᵢ², or 1
//! without uncertainties) over log E_s: a scan, then golden sections. The standard error is
//! the Gauss–Newton one, `se² = s² / Σ wᵢ Jᵢ²`, `Jᵢ = ∂D/∂E_s = −D'(Ωᵢ) Ωᵢ/E_s`, with
//! `s² = χ²/(n − 1)` without uncertainties (the scatter estimates them) and `s² = 1` with them
//! (then χ²/(n − 1) ≈ 1 says they are consistent); the interval is `E_s ± t · se` with
//! Student's t quantile at 97.5 % and n − 1 degrees of freedom (the normal 1.96 with known
//! uncertainties). "Shear rate" is the paper's G: the elongational flow `v∞ = G(2x, −r)`.
//! The deformation is the one the data measure ([`crate::observables::DeformationMeasure`]:
//! Taylor's D of the profile, D12 of the ellipsoid of second moments, or 1 − circularity).

pub mod curve;
pub mod law_parameter;

use crate::error::CapsimError;
use crate::observables::DeformationMeasure;
use curve::{CurveEnd, SteadyCurve};

/// One measured point.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Measurement {
    /// The flow's strain rate G (1/s).
    pub shear_rate: f64,
    /// The measured deformation, in the fit's [`crate::observables::DeformationMeasure`].
    pub deformation: f64,
    /// Its standard uncertainty, if known.
    pub uncertainty: Option<f64>,
}

/// The fluid and the capsule: outer viscosity μ (Pa·s) and radius d (m) of the sphere of equal
/// volume.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Experiment {
    /// μ, Pa·s.
    pub viscosity: f64,
    /// d, m.
    pub radius: f64,
}

/// The fitted modulus.
#[derive(Debug, Clone, PartialEq)]
pub struct ModulusFit {
    /// E_s, N/m.
    pub modulus: f64,
    /// Its standard error, N/m.
    pub standard_error: f64,
    /// The 95 % confidence interval of E_s, N/m.
    pub interval: (f64, f64),
    /// χ² at the optimum (weighted when uncertainties are given).
    pub chi_square: f64,
    /// n − 1.
    pub degrees_of_freedom: usize,
    /// Whether the uncertainties of the data weighted the fit.
    pub weighted: bool,
    /// Ω of each point at the fitted modulus.
    pub capillary_numbers: Vec<f64>,
    /// The model's D at each point.
    pub model: Vec<f64>,
    /// Dᵢ − D(Ωᵢ) at each point.
    pub residuals: Vec<f64>,
}

/// Checks the data: at least two points, G > 0, D finite and ≥ 0 (its measure's range:
/// [`check_measure`]), uncertainties all given (> 0) or none, μ and d > 0.
pub fn check(data: &[Measurement], experiment: &Experiment) -> Result<(), CapsimError> {
    let positive = |v: f64| v.is_finite() && v > 0.0;
    if !positive(experiment.viscosity) {
        return Err(CapsimError::invalid(
            "viscosity",
            experiment.viscosity,
            "a finite number of Pa·s > 0",
        ));
    }
    if !positive(experiment.radius) {
        return Err(CapsimError::invalid(
            "radius",
            experiment.radius,
            "a finite number of metres > 0",
        ));
    }
    if data.len() < 2 {
        return Err(CapsimError::invalid(
            "data",
            format!("{} point(s)", data.len()),
            "at least two measured points",
        ));
    }
    for (i, m) in data.iter().enumerate() {
        let row = i + 1;
        if !positive(m.shear_rate) {
            return Err(CapsimError::invalid(
                "shear_rate",
                format!("{} (point {row})", m.shear_rate),
                "a finite rate in 1/s > 0",
            ));
        }
        if !(m.deformation.is_finite() && m.deformation >= 0.0) {
            return Err(CapsimError::invalid(
                "deformation",
                format!("{} (point {row})", m.deformation),
                "a finite number ≥ 0",
            ));
        }
        match m.uncertainty {
            Some(u) if !positive(u) => {
                return Err(CapsimError::invalid(
                    "uncertainty",
                    format!("{u} (point {row})"),
                    "a finite number > 0",
                ))
            }
            _ if m.uncertainty.is_some() != data[0].uncertainty.is_some() => {
                return Err(CapsimError::invalid(
                    "uncertainty",
                    format!("(missing at some points, point {row})"),
                    "an uncertainty at every point or at none",
                ))
            }
            _ => {}
        }
    }
    Ok(())
}

/// Checks that each deformation lies in the range of `measure`: [0, 1) for Taylor's D, D12
/// and 1 − circularity, (0, 10] for the length L/2a.
pub fn check_measure(data: &[Measurement], measure: DeformationMeasure) -> Result<(), CapsimError> {
    let (inside, range): (fn(f64) -> bool, &str) = match measure {
        DeformationMeasure::Length => (|d| d > 0.0 && d <= 10.0, "a length L/2a in (0, 10]"),
        _ => (|d| (0.0..1.0).contains(&d), "a number in [0, 1)"),
    };
    match data.iter().position(|m| !inside(m.deformation)) {
        Some(i) => Err(CapsimError::invalid(
            "deformation",
            format!("{} (point {})", data[i].deformation, i + 1),
            format!("{range} ({} data)", measure.name()),
        )),
        None => Ok(()),
    }
}

/// Student's t quantile at 97.5 % with ν degrees of freedom (ν ≥ 1): tabulated to ν = 30
/// (Abramowitz & Stegun, Table 26.10), beyond by the Cornish–Fisher expansion about the normal
/// quantile 1.959964 (error below 2e-4 at ν = 31).
pub fn t_quantile_975(nu: usize) -> f64 {
    const TABLE: [f64; 30] = [
        12.706, 4.303, 3.182, 2.776, 2.571, 2.447, 2.365, 2.306, 2.262, 2.228, 2.201, 2.179, 2.160,
        2.145, 2.131, 2.120, 2.110, 2.101, 2.093, 2.086, 2.080, 2.074, 2.069, 2.064, 2.060, 2.056,
        2.052, 2.048, 2.045, 2.042,
    ];
    if (1..=30).contains(&nu) {
        return TABLE[nu - 1];
    }
    let (z, v): (f64, f64) = (1.959_964, nu.max(1) as f64);
    z + (z.powi(3) + z) / (4.0 * v)
        + (5.0 * z.powi(5) + 16.0 * z.powi(3) + 3.0 * z) / (96.0 * v * v)
}

/// Ω of a point at the modulus E_s.
pub(crate) fn capillary_number(m: &Measurement, e: &Experiment, modulus: f64) -> f64 {
    e.viscosity * m.shear_rate * e.radius / modulus
}

/// Refuses a fit by a curve that ends at its largest Ω ([`CurveEnd::Limit`]) whose best
/// modulus puts the largest shear rate at that end: the data need steady states beyond it.
fn refuse_clipped(
    curve: &SteadyCurve,
    data: &[Measurement],
    e: &Experiment,
    modulus: f64,
) -> Result<(), CapsimError> {
    let reach = data
        .iter()
        .map(|m| capillary_number(m, e, modulus))
        .fold(0.0, f64::max);
    if curve.end() == CurveEnd::Limit && reach >= curve.ca_max() * (1.0 - 1e-6) {
        return Err(CapsimError::refused(
            "ca_max",
            curve.ca_max(),
            "the best fit within the curve puts the largest shear rate at its end: the data need steady states beyond it (raise ca_max)",
        ));
    }
    Ok(())
}

pub(crate) fn weight(m: &Measurement) -> f64 {
    m.uncertainty.map_or(1.0, |u| 1.0 / (u * u))
}

/// χ²(E_s), +∞ when a point lies beyond the curve (no steady state there).
fn chi_square(curve: &SteadyCurve, data: &[Measurement], e: &Experiment, modulus: f64) -> f64 {
    data.iter()
        .map(
            |m| match curve.deformation(capillary_number(m, e, modulus)) {
                Some((d, _)) => weight(m) * (m.deformation - d).powi(2),
                None => f64::INFINITY,
            },
        )
        .sum()
}

/// Moduli spanned by the search: from the smallest with every point on the curve (the largest
/// G at Ω just below the fold) up 10⁶ times.
const SEARCH_DECADES: f64 = 6.0;

/// The modulus of the best fit of `data` by `curve` (see the module docs).
pub fn fit_modulus(
    curve: &SteadyCurve,
    data: &[Measurement],
    experiment: &Experiment,
) -> Result<ModulusFit, CapsimError> {
    check(data, experiment)?;
    let g_max = data.iter().map(|m| m.shear_rate).fold(0.0, f64::max);
    let lowest = experiment.viscosity * g_max * experiment.radius / curve.ca_max() * (1.0 + 1e-12);
    let chi = |log_e: f64| chi_square(curve, data, experiment, log_e.exp());
    // A scan in log E_s, then golden sections about its best point.
    let (a, b) = (
        lowest.ln(),
        lowest.ln() + SEARCH_DECADES * std::f64::consts::LN_10,
    );
    let scan = 240;
    let grid: Vec<f64> = (0..=scan)
        .map(|k| a + (b - a) * k as f64 / scan as f64)
        .collect();
    let best = (0..=scan)
        .min_by(|&i, &j| chi(grid[i]).total_cmp(&chi(grid[j])))
        .unwrap_or(0);
    let (mut lo, mut hi) = (grid[best.saturating_sub(1)], grid[(best + 1).min(scan)]);
    let ratio = (5f64.sqrt() - 1.0) / 2.0;
    for _ in 0..200 {
        let (x1, x2) = (hi - ratio * (hi - lo), lo + ratio * (hi - lo));
        if chi(x1) < chi(x2) {
            hi = x2;
        } else {
            lo = x1;
        }
        if hi - lo < 1e-13 {
            break;
        }
    }
    let modulus = (0.5 * (lo + hi)).exp();
    let chi_square = chi_square(curve, data, experiment, modulus);
    if !chi_square.is_finite() {
        return Err(CapsimError::NoSteadyState {
            parameter: "Ω",
            target: capillary_number(&data[0], experiment, modulus),
            reached: curve.ca_max(),
            cause: "no modulus puts every point on the steady branch".into(),
        });
    }
    refuse_clipped(curve, data, experiment, modulus)?;
    let weighted = data[0].uncertainty.is_some();
    let dof = data.len() - 1;
    let mut information = 0.0;
    let (mut omegas, mut model, mut residuals) = (vec![], vec![], vec![]);
    for m in data {
        let ca = capillary_number(m, experiment, modulus);
        let (d, slope) = curve.deformation(ca).unwrap_or((f64::NAN, f64::NAN));
        let jacobian = -slope * ca / modulus;
        information += weight(m) * jacobian * jacobian;
        omegas.push(ca);
        model.push(d);
        residuals.push(m.deformation - d);
    }
    let scale = if weighted {
        1.0
    } else {
        chi_square / dof as f64
    };
    let standard_error = (scale / information).sqrt();
    let t = if weighted {
        1.959_964
    } else {
        t_quantile_975(dof)
    };
    Ok(ModulusFit {
        modulus,
        standard_error,
        interval: (modulus - t * standard_error, modulus + t * standard_error),
        chi_square,
        degrees_of_freedom: dof,
        weighted,
        capillary_numbers: omegas,
        model,
        residuals,
    })
}
