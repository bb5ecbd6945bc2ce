//! A fit's files: fit.csv (its `#` header the provenance, the modulus, the problem and the
//! solver), fit.svg (the data and the fitted curve D(G) up to the burst), residuals.svg, then
//! fit.json.

use crate::records::fit::FitRecord;
use crate::workflow::fit::Fitted;
use anyhow::Result;
use capsim::fit::curve::SteadyCurve;
use capsim::fit::{Experiment, Measurement, ModulusFit};
use capsim_io::output::{csv_text, json_text, OutputDir};
use capsim_io::plot::{line_chart, Curve, Frame, PALETTE};

/// The files of a fit, fit.json last.
pub const FIT_FILES: [&str; 4] = ["fit.json", "fit.csv", "fit.svg", "residuals.svg"];

/// Writes the fit's files into `out`.
pub fn write_fit(out: &OutputDir, f: &Fitted, data: &[Measurement], e: &Experiment) -> Result<()> {
    let record = &f.record;
    out.write("fit.csv", &csv_text(&comments(record)?, &record.points)?)?;
    let (fit_svg, residual_svg) = plots(&f.curve, &f.modulus, data, e, record)?;
    out.write("fit.svg", fit_svg.as_bytes())?;
    out.write("residuals.svg", residual_svg.as_bytes())?;
    out.write("fit.json", &json_text(record)?)?;
    Ok(())
}

/// fit.csv's `#` header: the provenance, the modulus, the problem and the solver.
fn comments(record: &FitRecord) -> Result<[String; 4]> {
    Ok([
        record.provenance.one_line(),
        format!(
            "flow {}, measure {}: E_s = {} N/m ± {} (95 %: {} … {}), μ = {} Pa·s, d = {} m",
            record.flow,
            record.measure,
            record.modulus,
            record.standard_error,
            record.interval[0],
            record.interval[1],
            record.viscosity,
            record.radius
        ),
        format!("problem: {}", serde_json::to_string(&record.problem)?),
        format!("solver: {}", serde_json::to_string(&record.solver)?),
    ])
}

/// fit.svg (the data and the fitted curve D(G) up to the burst) and residuals.svg.
fn plots(
    curve: &SteadyCurve,
    fitted: &ModulusFit,
    data: &[Measurement],
    e: &Experiment,
    record: &FitRecord,
) -> Result<(String, String)> {
    let g_max = data.iter().map(|m| m.shear_rate).fold(0.0, f64::max);
    let top = record.curve_shear_rate.min(1.2 * g_max);
    let (per_g, label) = axis(record);
    let model: Vec<(f64, f64)> = (0..=200)
        .filter_map(|k| {
            let g = top * k as f64 / 200.0;
            let ca = e.viscosity * g * e.radius / fitted.modulus;
            curve.deformation(ca).map(|(d, _)| (per_g * g, d))
        })
        .collect();
    let measured: Vec<(f64, f64)> = data
        .iter()
        .map(|m| (per_g * m.shear_rate, m.deformation))
        .collect();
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
    let title = format!("{} against {}", record.measure, label);
    let frame = Frame::fitted(&title, label, record.measure, &curves);
    let fit_svg = line_chart(&frame, &curves)?;
    Ok((fit_svg, residual_plot(data, fitted, record)?))
}

/// The abscissa of the plots: its value per G and its label (the flow rate Q in µL/s for a
/// tube's data, Q = πR²a·G; else G).
fn axis(record: &FitRecord) -> (f64, &'static str) {
    match record.points.first() {
        Some(row) if row.flow_rate.is_some() && row.shear_rate > 0.0 => (
            row.flow_rate.unwrap_or(0.0) / row.shear_rate * 1e9,
            "Q (µL/s)",
        ),
        _ => (1.0, "G (1/s)"),
    }
}

/// residuals.svg: D − D_model against G (or Q), with the zero line.
fn residual_plot(data: &[Measurement], fitted: &ModulusFit, record: &FitRecord) -> Result<String> {
    let (per_g, label) = axis(record);
    let g_max = data.iter().map(|m| m.shear_rate).fold(0.0, f64::max);
    let residuals: Vec<(f64, f64)> = data
        .iter()
        .zip(&fitted.residuals)
        .map(|(m, r)| (per_g * m.shear_rate, *r))
        .collect();
    let zero = vec![(0.0, 0.0), (1.05 * per_g * g_max, 0.0)];
    let curves = vec![
        Curve {
            label: String::new(),
            points: zero,
            color: capsim_io::plot::GREY,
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
    let frame = Frame::fitted("Residuals of the fit", label, "D − D_model", &curves);
    line_chart(&frame, &curves)
}
