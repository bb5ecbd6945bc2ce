//! The modulus together with the law's parameter (Mooney ψ' or Skalak C): the profile
//! χ²(p) = min over E_s of χ²(E_s, p), each p with its own steady curve, minimised over p by a
//! scan and golden sections; the errors of (E_s, p) from the 2×2 Gauss–Newton covariance
//! `s² (JᵀWJ)⁻¹`, the p-column of J by central differences of two more curves (one-sided at a
//! bound of p), `s² = χ²/(n − 2)` without uncertainties, 1 with them; 95 % intervals with
//! Student's t at n − 2 degrees of freedom (1.96 with known uncertainties).

use super::curve::SteadyCurve;
use super::{
    capillary_number, fit_modulus, t_quantile_975, weight, Experiment, Measurement, ModulusFit,
};
use crate::error::CapsimError;
use crate::observables::DeformationMeasure;
use crate::problem::{LawSpec, ProblemSpec};
use crate::solve::continuation::ContinuationOptions;

/// The fitted parameter of the law.
#[derive(Debug, Clone, PartialEq)]
pub struct ParameterFit {
    /// The parameter's value.
    pub value: f64,
    /// Its standard error.
    pub standard_error: f64,
    /// Its 95 % confidence interval, clipped to the parameter's range.
    pub interval: (f64, f64),
    /// True when the best value lies on a bound of the range (the interval is then one-sided
    /// in truth: the data ask for a value outside the law's range).
    pub at_bound: bool,
    /// The correlation ρ of the estimates of E_s and the parameter (from the 2×2 covariance).
    pub correlation: f64,
}

/// The largest variance inflation 1/(1 − ρ²) accepted: beyond it (|ρ| > 0.995) E_s's error bar
/// is more than 10 times the one with the parameter known, and the data are said not to tell
/// E_s and the parameter apart.
pub const MAX_VARIANCE_INFLATION: f64 = 100.0;

/// Points of the first scan over the parameter's range.
const SCAN: usize = 5;
/// Golden-section steps after the scan (the bracket shrinks by 0.618 per step).
const GOLDEN_STEPS: usize = 12;

/// Fits E_s and the parameter p (named `name`, e.g. "psi") over `range` (closed; `upper` may
/// be large for C): `curve_at(p)` gives the steady curve with that p (a p without one, no
/// steady state, is a χ² of +∞). Returns the modulus fit at the best p (its error from the
/// 2×2 covariance) and the parameter's. Refused, naming `switch`, when the data cannot tell
/// the two apart: the variance inflation 1/(1 − ρ²) above [`MAX_VARIANCE_INFLATION`], or the
/// parameter's 95 % interval covering its whole range.
pub fn fit_modulus_and_parameter(
    curve_at: &dyn Fn(f64) -> Result<SteadyCurve, CapsimError>,
    (name, switch, range): (&str, &str, (f64, f64)),
    data: &[Measurement],
    experiment: &Experiment,
) -> Result<(ModulusFit, ParameterFit), CapsimError> {
    super::check(data, experiment)?;
    if data.len() < 3 {
        return Err(CapsimError::invalid(
            "data",
            format!("{} points", data.len()),
            "at least three measured points to fit the modulus and the law's parameter",
        ));
    }
    let profile = |p: f64| -> Result<f64, CapsimError> {
        let curve = match curve_at(p) {
            Ok(c) => c,
            Err(CapsimError::NoSteadyState { .. }) => return Ok(f64::INFINITY),
            Err(e) => return Err(e),
        };
        Ok(fit_modulus(&curve, data, experiment).map_or(f64::INFINITY, |f| f.chi_square))
    };
    let (lo, hi) = range;
    let p = profile_minimum(&profile, range)?;
    let curve = curve_at(p)?;
    let mut fit = fit_modulus(&curve, data, experiment)?;
    // The p-column of the Jacobian: D at each point's Ω (fixed E_s) on two nearby curves.
    let h = 1e-3 * (hi - lo).min(1.0);
    let (p_minus, p_plus) = ((p - h).max(lo), (p + h).min(hi));
    let (below, above) = (curve_at(p_minus)?, curve_at(p_plus)?);
    let (mut a11, mut a12, mut a22) = (0.0, 0.0, 0.0);
    for m in data {
        let ca = capillary_number(m, experiment, fit.modulus);
        let (_, slope) = curve.deformation(ca).unwrap_or((f64::NAN, f64::NAN));
        let j_e = -slope * ca / fit.modulus;
        let d = |c: &SteadyCurve| c.deformation(ca).map_or(f64::NAN, |v| v.0);
        let j_p = (d(&above) - d(&below)) / (p_plus - p_minus);
        let w = weight(m);
        a11 += w * j_e * j_e;
        a12 += w * j_e * j_p;
        a22 += w * j_p * j_p;
    }
    let det = a11 * a22 - a12 * a12;
    let dof = data.len() - 2;
    let scale = if fit.weighted {
        1.0
    } else {
        fit.chi_square / dof as f64
    };
    let (var_e, var_p) = (scale * a22 / det, scale * a11 / det);
    let t = if fit.weighted {
        1.959_964
    } else {
        t_quantile_975(dof)
    };
    fit.standard_error = var_e.sqrt();
    fit.interval = (
        fit.modulus - t * fit.standard_error,
        fit.modulus + t * fit.standard_error,
    );
    fit.degrees_of_freedom = dof;
    let se_p = var_p.sqrt();
    let correlation = -a12 / (a11 * a22).sqrt();
    let parameter = ParameterFit {
        value: p,
        standard_error: se_p,
        interval: ((p - t * se_p).max(lo), (p + t * se_p).min(hi)),
        at_bound: p <= lo || p >= hi,
        correlation,
    };
    refuse_indistinct(&parameter, (name, switch), range, t)?;
    Ok((fit, parameter))
}

/// Refuses a fit whose data cannot tell E_s and the parameter apart
/// ([`fit_modulus_and_parameter`]).
fn refuse_indistinct(
    p: &ParameterFit,
    (name, switch): (&str, &str),
    (lo, hi): (f64, f64),
    t: f64,
) -> Result<(), CapsimError> {
    let inflation = 1.0 / (1.0 - p.correlation * p.correlation);
    let value = format!(
        "{name} = {:.4} ± {:.2e}, ρ = {:.5}",
        p.value, p.standard_error, p.correlation
    );
    if inflation.is_nan() || inflation > MAX_VARIANCE_INFLATION {
        return Err(CapsimError::refused(
            switch,
            value,
            format!(
                "the data cannot tell E_s and {name} apart: their estimates are correlated at ρ = {:.5}, \
                 which widens E_s's error bar {:.0}-fold against {name} known (more than {}-fold: \
                 |ρ| above {:.4}); give {name}, or add data that separate them (larger deformations, \
                 another confinement)",
                p.correlation,
                inflation.sqrt(),
                MAX_VARIANCE_INFLATION.sqrt(),
                (1.0 - 1.0 / MAX_VARIANCE_INFLATION).sqrt()
            ),
        ));
    }
    if p.value - t * p.standard_error <= lo && p.value + t * p.standard_error >= hi {
        return Err(CapsimError::refused(
            switch,
            value,
            format!("the data do not determine {name}: its 95 % interval covers its whole range [{lo}, {hi}]; give {name}"),
        ));
    }
    Ok(())
}

/// The parameter minimising the profile χ²(p) over `range`: a scan of [`SCAN`] points, then
/// [`GOLDEN_STEPS`] golden-section steps in the scan's best bracket; the best of the bracket
/// and the scan (a minimum on a bound stays there).
fn profile_minimum(
    profile: &dyn Fn(f64) -> Result<f64, CapsimError>,
    (lo, hi): (f64, f64),
) -> Result<f64, CapsimError> {
    let grid: Vec<f64> = (0..SCAN)
        .map(|k| lo + (hi - lo) * k as f64 / (SCAN - 1) as f64)
        .collect();
    let values = grid
        .iter()
        .map(|&p| profile(p))
        .collect::<Result<Vec<_>, _>>()?;
    let best = (0..SCAN)
        .min_by(|&i, &j| values[i].total_cmp(&values[j]))
        .unwrap_or(0);
    let (mut a, mut b) = (grid[best.saturating_sub(1)], grid[(best + 1).min(SCAN - 1)]);
    let ratio = (5f64.sqrt() - 1.0) / 2.0;
    let (mut x1, mut x2) = (b - ratio * (b - a), a + ratio * (b - a));
    let (mut f1, mut f2) = (profile(x1)?, profile(x2)?);
    for _ in 0..GOLDEN_STEPS {
        if f1 < f2 {
            (b, x2, f2) = (x2, x1, f1);
            x1 = b - ratio * (b - a);
            f1 = profile(x1)?;
        } else {
            (a, x1, f1) = (x1, x2, f2);
            x2 = a + ratio * (b - a);
            f2 = profile(x2)?;
        }
    }
    let mut candidates = vec![(x1, f1), (x2, f2)];
    candidates.extend(grid.iter().copied().zip(values.iter().copied()));
    let (p, _) = candidates
        .into_iter()
        .min_by(|u, v| u.1.total_cmp(&v.1))
        .unwrap_or((lo, f64::INFINITY));
    Ok(p)
}

/// A law parameter fitted with the modulus.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum FreeParameter {
    /// Mooney ψ' in [0, 1].
    Psi,
    /// Skalak C in [0, [`SKALAK_C_MAX`]].
    SkalakC,
}

/// Largest Skalak C searched by a fit.
pub const SKALAK_C_MAX: f64 = 10.0;

impl FreeParameter {
    /// The keyword's name (`psi`, `skalak_c`).
    pub fn name(self) -> &'static str {
        match self {
            FreeParameter::Psi => "psi",
            FreeParameter::SkalakC => "skalak_c",
        }
    }

    /// The switch that asks for it (`fit_psi`, `fit_c`).
    pub fn switch(self) -> &'static str {
        match self {
            FreeParameter::Psi => "fit_psi",
            FreeParameter::SkalakC => "fit_c",
        }
    }

    /// The range searched.
    pub fn range(self) -> (f64, f64) {
        match self {
            FreeParameter::Psi => (0.0, 1.0),
            FreeParameter::SkalakC => (0.0, SKALAK_C_MAX),
        }
    }

    /// The law with the parameter p.
    pub fn law(self, p: f64) -> LawSpec {
        match self {
            FreeParameter::Psi => LawSpec::Mooney { psi: p },
            FreeParameter::SkalakC => LawSpec::Skalak { c: p },
        }
    }

    /// The law the parameter belongs to.
    pub fn law_name(self) -> &'static str {
        self.law(0.0).name()
    }

    /// The parameter asked for by the two fit switches (`fit_psi`, `fit_c`; not both).
    pub fn from_switches(fit_psi: bool, fit_c: bool) -> Result<Option<Self>, CapsimError> {
        match (fit_psi, fit_c) {
            (true, true) => Err(CapsimError::Refused {
                field: "fit_c".into(),
                value: "true".into(),
                reason: "fit either psi (law mooney) or skalak_c (law skalak), not both".into(),
            }),
            (true, false) => Ok(Some(FreeParameter::Psi)),
            (false, true) => Ok(Some(FreeParameter::SkalakC)),
            (false, false) => Ok(None),
        }
    }
}

/// A fit of measurements: the model's curve at the best parameters, the modulus and, when
/// fitted, the law's parameter.
#[derive(Debug, Clone)]
pub struct MeasurementFit {
    /// D(Ω) of the fitted problem.
    pub curve: SteadyCurve,
    /// E_s.
    pub modulus: ModulusFit,
    /// ψ' or C, when fitted.
    pub parameter: Option<ParameterFit>,
}

/// Fits `data` (in `measure`) with the steady curves of `spec` (its Ω unused; its law's
/// parameter replaced when `free` is given, which needs the law it belongs to).
pub fn fit_measurements(
    spec: &ProblemSpec,
    (free, measure): (Option<FreeParameter>, DeformationMeasure),
    data: &[Measurement],
    experiment: &Experiment,
    opts: &ContinuationOptions,
) -> Result<MeasurementFit, CapsimError> {
    let curve_with = |law: LawSpec| {
        let problem = ProblemSpec {
            law,
            capillary_number: opts.ca_start,
            ..spec.clone()
        }
        .build()?;
        SteadyCurve::of(&problem, opts, measure)
    };
    let Some(free) = free else {
        let curve = curve_with(spec.law)?;
        let modulus = fit_modulus(&curve, data, experiment)?;
        return Ok(MeasurementFit {
            curve,
            modulus,
            parameter: None,
        });
    };
    if spec.law.name() != free.law_name() {
        return Err(CapsimError::Refused {
            field: "law".into(),
            value: spec.law.name().into(),
            reason: format!(
                "fitting {} needs law = {} (the parameter belongs to it)",
                free.name(),
                free.law_name()
            ),
        });
    }
    let curve_at = |p: f64| curve_with(free.law(p));
    let (modulus, parameter) = fit_modulus_and_parameter(
        &curve_at,
        (free.name(), free.switch(), free.range()),
        data,
        experiment,
    )?;
    Ok(MeasurementFit {
        curve: curve_at(parameter.value)?,
        modulus,
        parameter: Some(parameter),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn one_fit_switch_at_a_time() {
        assert!(FreeParameter::from_switches(true, true).is_err());
        assert_eq!(
            FreeParameter::from_switches(false, true).unwrap(),
            Some(FreeParameter::SkalakC)
        );
    }
}
