//! `capsim shapes`: the paper's Table 3 recomputed.

use super::args::ShapesArgs;
use super::output::json_text;
use anyhow::Result;
use capsim::shape::{Shape, TABLE3_PRINTED};
use serde::Serialize;

#[derive(Debug, Serialize)]
struct Row {
    shape: String,
    aspect: f64,
    sphericity_index: f64,
    a: f64,
    b: f64,
    paper_sphericity_index: f64,
    paper_a: f64,
    paper_b: f64,
    differs: bool,
}

/// Rows of Table 3: ours (exact, isovolumic V = 4π/3) and the paper's.
fn rows() -> Result<Vec<Row>> {
    TABLE3_PRINTED
        .iter()
        .map(|&(kind, aspect, ks, a, b)| {
            let s = Shape::isovolumic(kind, aspect)?;
            let k = s.sphericity_index();
            // The paper prints 2–3 digits: a difference beyond half a unit of the last digit.
            let differs =
                (k - ks).abs() > 0.0015 || (s.a - a).abs() > 0.0051 || (s.b - b).abs() > 0.0051;
            Ok(Row {
                shape: kind.name().into(),
                aspect,
                sphericity_index: k,
                a: s.a,
                b: s.b,
                paper_sphericity_index: ks,
                paper_a: a,
                paper_b: b,
                differs,
            })
        })
        .collect()
}

/// Runs the command.
pub fn shapes(args: &ShapesArgs) -> Result<()> {
    let rows = rows()?;
    if args.json {
        print!("{}", String::from_utf8(json_text(&rows)?)?);
        return Ok(());
    }
    println!("Table 3 of Li, Barthès-Biesel & Helmy (1988): isovolumic shapes (V = 4π/3)");
    println!(
        "{:<9} {:>5}  {:>7} {:>6}  {:>7} {:>6}  {:>7} {:>6}  note",
        "shape", "A/B", "K_s", "paper", "A", "paper", "B", "paper"
    );
    for r in &rows {
        let note = if r.differs { "DIFFERS" } else { "" };
        println!(
            "{:<9} {:>5.2}  {:>7.4} {:>6.3}  {:>7.4} {:>6.2}  {:>7.4} {:>6.2}  {note}",
            r.shape,
            r.aspect,
            r.sphericity_index,
            r.paper_sphericity_index,
            r.a,
            r.paper_a,
            r.b,
            r.paper_b
        );
    }
    if rows.iter().any(|r| r.differs) {
        println!("DIFFERS: beyond the rounding of the printed digits (the spheroid 4.00 K_s is a misprint in the paper: exact 0.782).");
    }
    Ok(())
}
