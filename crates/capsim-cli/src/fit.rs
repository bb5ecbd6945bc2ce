//! `capsim fit`: the membrane modulus E_s from measured deformations ([`capsim::fit`]): a CSV
//! of (shear_rate in 1/s, deformation, optional uncertainty), the outer viscosity μ (Pa·s) and
//! the capsule radius d (m); writes fit.json, fit.csv, fit.svg (data and fitted curve) and
//! residuals.svg.

use super::args::{layered, names, read_config, FitArgs, OutKey};
use super::output::{csv_text, json_text, OutputDir};
use super::provenance::Provenance;
use super::InputError;
use anyhow::Result;
use capsim::fit::curve::SteadyCurve;
use capsim::fit::law_parameter::{fit_measurements, FreeParameter, ParameterFit};
use capsim::fit::{Experiment, Measurement, ModulusFit};
use capsim::solve::budget::Deadline;
use capsim::solve::continuation::ContinuationOptions;
use capsim_front::keys::model2d::Model2dKeys;
use capsim_io::plot::{line_chart, Curve, Frame, PALETTE};
use serde::Serialize;
use std::path::Path;

/// Default output directory.
pub const DEFAULT_OUT: &str = "out/fit";
/// The files of `fit`, the marker (fit.json) first.
const FIT_FILES: [&str; 4] = ["fit.json", "fit.csv", "fit.svg", "residuals.svg"];
/// Default resolution of the model's branch.
const FIT_NODES: usize = 24;

/// Reads the measurements: a CSV with the header `shear_rate,deformation[,uncertainty]`
/// (`#` comment lines allowed).
pub fn read_measurements(path: &Path) -> Result<Vec<Measurement>, InputError> {
    let shown = path.display();
    let text = std::fs::read_to_string(path).map_err(|e| {
        InputError(format!(
            "invalid data = {shown}: cannot read it ({})",
            super::output::io_words(&e)
        ))
    })?;
    let body: String = text
        .lines()
        .filter(|l| !l.trim_start().starts_with('#'))
        .map(|l| format!("{l}\n"))
        .collect();
    let mut reader = csv::ReaderBuilder::new()
        .trim(csv::Trim::All)
        .from_reader(body.as_bytes());
    let header: Vec<String> = reader
        .headers()
        .map_err(|e| InputError(format!("invalid data = {shown}: {e}")))?
        .iter()
        .map(String::from)
        .collect();
    let column = |name: &str| header.iter().position(|h| h == name);
    let (Some(g), Some(d)) = (column("shear_rate"), column("deformation")) else {
        return Err(InputError(format!(
            "invalid data = {shown}: expected the columns shear_rate (1/s), deformation and optionally uncertainty, found {}",
            header.join(",")
        )));
    };
    let u = column("uncertainty");
    let mut points = Vec::new();
    for (i, record) in reader.records().enumerate() {
        let record = record.map_err(|e| InputError(format!("invalid data = {shown}: {e}")))?;
        let number = |k: usize, name: &str| -> Result<f64, InputError> {
            let cell = record.get(k).unwrap_or("");
            cell.parse::<f64>().map_err(|_| {
                InputError(format!(
                    "invalid {name} = {cell:?} in {shown} (data row {}): expected a number",
                    i + 1
                ))
            })
        };
        points.push(Measurement {
            shear_rate: number(g, "shear_rate")?,
            deformation: number(d, "deformation")?,
            uncertainty: u.map(|k| number(k, "uncertainty")).transpose()?,
        });
    }
    Ok(points)
}

/// fit.json.
#[derive(Serialize)]
struct FitRecord<'a> {
    /// E_s, N/m.
    modulus: f64,
    standard_error: f64,
    /// 95 % confidence interval, N/m.
    interval: [f64; 2],
    /// The shear modulus G_s = E_s/3, N/m.
    shear_modulus: f64,
    chi_square: f64,
    degrees_of_freedom: usize,
    weighted: bool,
    /// Ω_c of the model (the curve's end), and the shear rate at which it is reached (1/s).
    ca_critical: f64,
    critical_shear_rate: f64,
    viscosity: f64,
    radius: f64,
    /// The law's parameter, when fitted (value, standard_error, interval, at_bound).
    #[serde(skip_serializing_if = "Option::is_none")]
    psi: Option<ParameterRecord>,
    #[serde(skip_serializing_if = "Option::is_none")]
    skalak_c: Option<ParameterRecord>,
    points: &'a [FitRow],
    problem: serde_json::Value,
    solver: serde_json::Value,
    provenance: Provenance,
}

/// A fitted law parameter in fit.json.
#[derive(Serialize)]
struct ParameterRecord {
    value: f64,
    standard_error: f64,
    interval: [f64; 2],
    at_bound: bool,
}

impl From<&ParameterFit> for ParameterRecord {
    fn from(p: &ParameterFit) -> Self {
        ParameterRecord {
            value: p.value,
            standard_error: p.standard_error,
            interval: [p.interval.0, p.interval.1],
            at_bound: p.at_bound,
        }
    }
}

/// A row of fit.csv.
#[derive(Serialize)]
struct FitRow {
    shear_rate: f64,
    deformation: f64,
    uncertainty: Option<f64>,
    capillary_number: f64,
    model: f64,
    residual: f64,
}

/// `capsim fit`.
pub fn fit(args: &FitArgs) -> Result<()> {
    let table = read_config(
        &args.model.config,
        &[names::<Model2dKeys>(), names::<OutKey>()],
    )?;
    let model = layered(&args.model.keys, &table)?;
    model
        .refuse_ca("fit finds the modulus, so Ω follows from each point's shear rate")
        .map_err(InputError::from)?;
    let data = read_measurements(&args.data)?;
    let experiment = Experiment {
        viscosity: args.viscosity,
        radius: args.radius,
    };
    capsim::fit::check(&data, &experiment).map_err(InputError::from)?;
    let free = FreeParameter::from_switches(args.fit_psi, args.fit_c).map_err(InputError::from)?;
    let mut keywords = model.keywords().map_err(InputError::from)?;
    if let Some(free) = free {
        capsim_front::keys::problem2d::prepare_free(free, &mut keywords)
            .map_err(InputError::from)?;
    }
    let spec = keywords.resolve(FIT_NODES).map_err(InputError::from)?;
    let max_seconds = model.max_seconds().map_err(InputError::from)?;
    let out = OutputDir::prepare(&layered(&args.out, &table)?.dir(DEFAULT_OUT)?, &FIT_FILES)?;
    let opts = ContinuationOptions::bounded(0.5, Deadline::after_seconds(max_seconds));
    let result = fit_measurements(&spec, free, &data, &experiment, &opts).map_err(|e| match e {
        capsim::CapsimError::Refused { .. } => anyhow::Error::from(InputError::from(e)),
        other => other.into(),
    })?;
    let (curve, fitted, parameter) = (result.curve, result.modulus, result.parameter);
    let spec = match (free, &parameter) {
        (Some(free), Some(p)) => capsim::problem::ProblemSpec {
            law: free.law(p.value),
            ..spec
        },
        _ => spec,
    };
    let rows = fit_rows(&data, &fitted);
    let critical_rate =
        curve.ca_max() * fitted.modulus / (experiment.viscosity * experiment.radius);
    let record = FitRecord {
        modulus: fitted.modulus,
        standard_error: fitted.standard_error,
        interval: [fitted.interval.0, fitted.interval.1],
        shear_modulus: fitted.modulus / 3.0,
        chi_square: fitted.chi_square,
        degrees_of_freedom: fitted.degrees_of_freedom,
        weighted: fitted.weighted,
        ca_critical: curve.ca_max(),
        critical_shear_rate: critical_rate,
        viscosity: experiment.viscosity,
        radius: experiment.radius,
        psi: parameter
            .as_ref()
            .filter(|_| free == Some(FreeParameter::Psi))
            .map(ParameterRecord::from),
        skalak_c: parameter
            .as_ref()
            .filter(|_| free == Some(FreeParameter::SkalakC))
            .map(ParameterRecord::from),
        points: &rows,
        problem: super::sweep::problem_record(&spec),
        solver: super::run::solver_settings(&opts, max_seconds),
        provenance: Provenance::current(),
    };
    let comments = comments(&fitted, &experiment, &record)?;
    out.write("fit.csv", &csv_text(&comments, &rows)?)?;
    let (fit_svg, residual_svg) = plots(&curve, &fitted, &data, &experiment, critical_rate)?;
    out.write("fit.svg", fit_svg.as_bytes())?;
    out.write("residuals.svg", residual_svg.as_bytes())?;
    out.write("fit.json", &json_text(&record)?)?;
    if args.json {
        out!("{}", String::from_utf8(json_text(&record)?)?);
    } else {
        print_fit(&fitted, free.zip(parameter.as_ref()), &record, out.path());
    }
    Ok(())
}

/// One row of fit.csv per measurement.
fn fit_rows(data: &[Measurement], fitted: &ModulusFit) -> Vec<FitRow> {
    data.iter()
        .enumerate()
        .map(|(i, m)| FitRow {
            shear_rate: m.shear_rate,
            deformation: m.deformation,
            uncertainty: m.uncertainty,
            capillary_number: fitted.capillary_numbers[i],
            model: fitted.model[i],
            residual: fitted.residuals[i],
        })
        .collect()
}

/// fit.csv's `#` header: the provenance, the modulus, the problem and the solver.
fn comments(fitted: &ModulusFit, e: &Experiment, record: &FitRecord) -> Result<[String; 4]> {
    Ok([
        Provenance::current().one_line(),
        format!(
            "E_s = {} N/m ± {} (95 %: {} … {}), μ = {} Pa·s, d = {} m",
            fitted.modulus,
            fitted.standard_error,
            fitted.interval.0,
            fitted.interval.1,
            e.viscosity,
            e.radius
        ),
        format!("problem: {}", serde_json::to_string(&record.problem)?),
        format!("solver: {}", serde_json::to_string(&record.solver)?),
    ])
}

/// The result on the terminal.
fn print_fit(
    fitted: &ModulusFit,
    free: Option<(FreeParameter, &ParameterFit)>,
    record: &FitRecord,
    out: &Path,
) {
    outln!(
        "E_s = {:.6e} N/m ± {:.2e} (95 % interval {:.6e} … {:.6e}; G_s = E_s/3 = {:.6e} N/m)",
        fitted.modulus,
        fitted.standard_error,
        fitted.interval.0,
        fitted.interval.1,
        fitted.modulus / 3.0
    );
    if let Some((free, p)) = free {
        outln!(
            "{} = {:.6} ± {:.2e} (95 % interval {:.6} … {:.6}){}",
            free.name(),
            p.value,
            p.standard_error,
            p.interval.0,
            p.interval.1,
            if p.at_bound {
                " — at a bound of its range: the data ask for a value outside the law"
            } else {
                ""
            }
        );
    }
    outln!(
        "χ² = {:.4e} with {} degrees of freedom{}; burst above G = {:.4e} 1/s (Ω_c = {:.5})",
        fitted.chi_square,
        fitted.degrees_of_freedom,
        if fitted.weighted {
            " (weighted by the uncertainties)"
        } else {
            ""
        },
        record.critical_shear_rate,
        record.ca_critical
    );
    outln!(
        "files: {}/fit.{{json,csv,svg}}, residuals.svg",
        out.display()
    );
}

/// fit.svg (the data and the fitted curve D(G) up to the burst) and residuals.svg.
fn plots(
    curve: &SteadyCurve,
    fitted: &ModulusFit,
    data: &[Measurement],
    e: &Experiment,
    critical_rate: f64,
) -> Result<(String, String)> {
    let g_max = data.iter().map(|m| m.shear_rate).fold(0.0, f64::max);
    let top = critical_rate.min(1.2 * g_max);
    let model: Vec<(f64, f64)> = (0..=200)
        .filter_map(|k| {
            let g = top * k as f64 / 200.0;
            let ca = e.viscosity * g * e.radius / fitted.modulus;
            curve.deformation(ca).map(|(d, _)| (g, d))
        })
        .collect();
    let measured: Vec<(f64, f64)> = data.iter().map(|m| (m.shear_rate, m.deformation)).collect();
    let curves = vec![
        Curve {
            label: format!("model, E_s = {:.4e} N/m", fitted.modulus),
            points: model,
            color: PALETTE[0],
            dashed: false,
            markers: false,
            line: true,
        },
        Curve {
            label: "measured".into(),
            points: measured,
            color: PALETTE[1],
            dashed: false,
            markers: true,
            line: false,
        },
    ];
    let frame = Frame::fitted("Deformation against shear rate", "G (1/s)", "D", &curves);
    let fit_svg = line_chart(&frame, &curves)?;
    let residuals: Vec<(f64, f64)> = data
        .iter()
        .zip(&fitted.residuals)
        .map(|(m, r)| (m.shear_rate, *r))
        .collect();
    let zero = vec![(0.0, 0.0), (1.05 * g_max, 0.0)];
    let curves = vec![
        Curve {
            label: String::new(),
            points: zero,
            color: plotters::style::RGBColor(120, 120, 120),
            dashed: true,
            markers: false,
            line: true,
        },
        Curve {
            label: "D − D_model".into(),
            points: residuals,
            color: PALETTE[1],
            dashed: false,
            markers: true,
            line: false,
        },
    ];
    let frame = Frame::fitted("Residuals of the fit", "G (1/s)", "D − D_model", &curves);
    Ok((fit_svg, line_chart(&frame, &curves)?))
}
