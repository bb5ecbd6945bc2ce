//! `capsim fit`: the keys and the measurements read, the fit workflow run
//! (`capsim_front::workflow::fit`), its files written and the result printed.

use super::args::{layered, names, read_config, FitArgs, OutKey};
use super::output::{json_text, OutputDir};
use anyhow::Result;
use capsim::fit::law_parameter::FreeParameter;
use capsim::fit::Experiment;
use capsim::solve::budget::Deadline;
use capsim_front::files::fit::{write_fit, FIT_FILES};
use capsim_front::keys::fit::FitKeys;
use capsim_front::keys::model2d::Model2dKeys;
use capsim_front::records::fit::ParameterRecord;
use capsim_front::workflow::fit::{fit as fit_data, read_measurements, FitModel, FitPlan, Fitted};
use std::path::Path;

/// Default output directory.
pub const DEFAULT_OUT: &str = "out/fit";

/// `capsim fit`; its status: steady, or failed when the model has no curve for the data (no
/// steady state, a budget: exit status 4).
pub fn fit(args: &FitArgs) -> Result<String> {
    let table = read_config(
        &args.model.config,
        &[
            names::<Model2dKeys>(),
            names::<OutKey>(),
            names::<FitKeys>(),
        ],
    )?;
    let what = layered(&args.what, &table)?.resolve()?;
    let model = layered(&args.model.keys, &table)?;
    model.refuse_ca("fit finds the modulus, so Ω follows from each point's shear rate")?;
    let experiment = Experiment {
        viscosity: args.viscosity,
        radius: args.radius,
    };
    let max_seconds = model.max_seconds()?;
    let free = FreeParameter::from_switches(args.fit_psi, args.fit_c)?;
    let resolved = FitModel::resolve(&what, model.keywords()?, free, experiment.radius)?;
    let (data, columns) = read_measurements(&args.data, &what, &experiment)?;
    let plan = FitPlan::new(
        (data, columns),
        (&what, resolved),
        experiment,
        (free, max_seconds),
    )?;
    let out = OutputDir::prepare(&layered(&args.out, &table)?.dir(DEFAULT_OUT), &FIT_FILES)?;
    let deadline = Deadline::after_seconds(max_seconds).interruptible();
    let fitted = match fit_data(&plan, deadline, &mut |line| eprintln!("{line}")) {
        Ok(fitted) => fitted,
        // A refusal of the data (exit status 2).
        Err(e @ capsim::CapsimError::Refused { .. }) => return Err(e.into()),
        // Another error is the fit's failure (no steady state, a budget): status failed.
        Err(other) => {
            eprintln!("error: {other}");
            return Ok("failed".into());
        }
    };
    write_fit(&out, &fitted, plan.data(), plan.experiment())?;
    if args.json {
        out!("{}", String::from_utf8(json_text(&fitted.record)?)?);
    } else {
        print_fit(&fitted, out.path());
    }
    Ok("steady".into())
}

/// The fitted second parameter (ψ', C or a tube's α), if any, on the terminal.
fn print_parameter(f: &Fitted) {
    let record = &f.record;
    let parameter = f
        .parameter
        .as_ref()
        .map(|(free, p)| (free.name(), ParameterRecord::from(p)))
        .or_else(|| record.prestress.clone().map(|p| ("prestress α", p)));
    if let Some((name, p)) = parameter {
        outln!(
            "{} = {:.6} ± {:.2e} (95 % interval {:.6} … {:.6}; correlation with E_s {:.4}){}",
            name,
            p.value,
            p.standard_error,
            p.interval[0],
            p.interval[1],
            p.correlation,
            if p.at_bound {
                " — at a bound of its range: the data ask for a value outside the law"
            } else {
                ""
            }
        );
    }
}

/// The result on the terminal.
fn print_fit(f: &Fitted, out: &Path) {
    let (fitted, record) = (&f.modulus, &f.record);
    outln!(
        "flow {} ({}); measure {}: {}",
        record.flow,
        record.flow_description,
        record.measure,
        record.measure_description
    );
    for c in &record.columns {
        let unit = if c.unit.is_empty() {
            "no unit"
        } else {
            &c.unit
        };
        outln!(
            "  {} from the column {:?} ({unit}, ×{})",
            c.field,
            c.header,
            c.factor
        );
    }
    outln!(
        "E_s = {:.6e} N/m ± {:.2e} (95 % interval {:.6e} … {:.6e}; G_s = E_s/3 = {:.6e} N/m)",
        fitted.modulus,
        fitted.standard_error,
        fitted.interval.0,
        fitted.interval.1,
        fitted.modulus / 3.0
    );
    print_parameter(f);
    let end = match (record.critical_shear_rate, record.ca_critical) {
        (Some(g), Some(ca)) => format!("burst above G = {g:.4e} 1/s (Ω_c = {ca:.5})"),
        _ if record.curve_flow_rate.is_some() => format!(
            "the model's curve computed to Q = {:.4e} µL/s (Ca = {:.5})",
            record.curve_flow_rate.unwrap_or(0.0) * 1e9,
            record.curve_ca_max
        ),
        _ => format!(
            "the model's curve computed to G = {:.4e} 1/s (Ω = {:.5}, ca_max)",
            record.curve_shear_rate, record.curve_ca_max
        ),
    };
    outln!(
        "χ² = {:.4e} with {} degrees of freedom{}; {end}",
        fitted.chi_square,
        fitted.degrees_of_freedom,
        if fitted.weighted {
            " (weighted by the uncertainties)"
        } else {
            ""
        },
    );
    for note in &record.notes {
        outln!("note: {note}");
    }
    outln!(
        "files: {}/fit.{{json,csv,svg}}, residuals.svg",
        out.display()
    );
}
