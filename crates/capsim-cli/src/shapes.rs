//! `capsim shapes`: the paper's Table 3 recomputed.

use super::args::ShapesArgs;
use super::output::json_text;
use anyhow::Result;
use capsim_report::tables::table3;

/// Runs the command.
pub fn shapes(args: &ShapesArgs) -> Result<()> {
    let rows = table3()?;
    if args.json {
        out!("{}", String::from_utf8(json_text(&rows)?)?);
        return Ok(());
    }
    outln!("Table 3 of Li, Barthès-Biesel & Helmy (1988): isovolumic shapes (V = 4π/3)");
    outln!(
        "{:<9} {:>5}  {:>7} {:>6}  {:>7} {:>6}  {:>7} {:>6}  note",
        "shape",
        "A/B",
        "K_s",
        "paper",
        "A",
        "paper",
        "B",
        "paper"
    );
    for r in &rows {
        let note = if !r.agrees { "DIFFERS" } else { "" };
        outln!(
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
    if rows.iter().any(|r| !r.agrees) {
        outln!("DIFFERS: beyond the rounding of the printed digits (the spheroid 4.00 K_s is a misprint in the paper: exact 0.782).");
    }
    Ok(())
}
