//! Column-mapped tables: the one reader of the data files capsim reads (the measurements of
//! `capsim fit`; wall profiles and reference shapes read the same way).
//!
//! A table is text: `#` comment lines and blank lines skipped anywhere, a UTF-8 byte-order mark
//! dropped, then a header line and data rows. The separator is the header's most frequent of
//! `,`, `;` and tab (a spreadsheet's export); with `;` or tab a decimal comma (`0,25`) is read as
//! a decimal point. A column is found by its field's name (`shear_rate`), case and spaces aside
//! (`Shear rate`), or by the header the user maps to the field (`shear_rate = "G [1/s]"`). A
//! header may carry its unit in brackets or parentheses (`G [1/s]`, `D (%)`) or as a `_per_`
//! suffix (`shear_rate_per_s`); the values are converted to the field's unit, and a unit that is
//! not one of the quantity's spellings is refused, naming the column.

use capsim_core::error::CapsimError;
use serde::Serialize;
use std::collections::BTreeMap;
use std::path::Path;

/// What a column measures: the units it may come in.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Quantity {
    /// A rate, in 1/s.
    Rate,
    /// A pure number (`%` allowed).
    Dimensionless,
    /// A length, in m.
    Length,
    /// A volume flow rate, in m³/s.
    FlowRate,
}

impl Quantity {
    /// The accepted spellings (lowercase, without spaces) and their factor to the unit.
    fn units(self) -> &'static [(&'static str, f64)] {
        match self {
            Quantity::Rate => &[
                ("1/s", 1.0),
                ("s^-1", 1.0),
                ("s-1", 1.0),
                ("s⁻¹", 1.0),
                ("/s", 1.0),
                ("1/ms", 1e3),
                ("ms^-1", 1e3),
                ("1/min", 1.0 / 60.0),
            ],
            Quantity::Dimensionless => &[("-", 1.0), ("1", 1.0), ("%", 0.01)],
            Quantity::Length => &[
                ("m", 1.0),
                ("mm", 1e-3),
                ("µm", 1e-6),
                ("μm", 1e-6),
                ("um", 1e-6),
                ("nm", 1e-9),
            ],
            Quantity::FlowRate => &[
                ("m^3/s", 1.0),
                ("m³/s", 1.0),
                ("ml/s", 1e-6),
                ("µl/s", 1e-9),
                ("μl/s", 1e-9),
                ("ul/s", 1e-9),
                ("nl/s", 1e-12),
                ("pl/s", 1e-15),
                ("ml/min", 1e-6 / 60.0),
                ("µl/min", 1e-9 / 60.0),
                ("μl/min", 1e-9 / 60.0),
                ("ul/min", 1e-9 / 60.0),
                ("nl/min", 1e-12 / 60.0),
                ("ml/h", 1e-6 / 3600.0),
                ("µl/h", 1e-9 / 3600.0),
                ("μl/h", 1e-9 / 3600.0),
                ("ul/h", 1e-9 / 3600.0),
            ],
        }
    }

    /// The unit's name in messages.
    fn name(self) -> &'static str {
        match self {
            Quantity::Rate => "a rate (1/s, s^-1, /s, 1/ms or 1/min)",
            Quantity::Dimensionless => "a pure number (no unit, -, 1 or %)",
            Quantity::Length => "a length (m, mm, µm or nm)",
            Quantity::FlowRate => {
                "a flow rate (m^3/s, mL/s, µL/s, nL/s, pL/s, or per min or h: µL/min, mL/h, …)"
            }
        }
    }

    /// The factor of `unit` (as written; none written is the quantity's own unit), or none.
    fn factor(self, unit: &str) -> Option<f64> {
        let key: String = unit.split_whitespace().collect::<String>().to_lowercase();
        if key.is_empty() {
            return Some(1.0);
        }
        self.units()
            .iter()
            .find(|(spelling, _)| *spelling == key)
            .map(|(_, f)| *f)
    }
}

/// A column the caller reads.
#[derive(Debug, Clone, Copy)]
pub struct Column {
    /// The field's name (the key of a mapping, the default header).
    pub field: &'static str,
    /// What it measures.
    pub quantity: Quantity,
    /// Whether a table without it is refused.
    pub required: bool,
}

/// A column as read: where it came from and its values in the field's unit.
#[derive(Debug, Clone, Serialize)]
pub struct ReadColumn {
    /// The field.
    pub field: &'static str,
    /// The header it was read from.
    pub header: String,
    /// The unit written in the header (empty when none: the field's own unit).
    pub unit: String,
    /// The factor applied to the values.
    pub factor: f64,
    /// The values, in the field's unit.
    #[serde(skip)]
    pub values: Vec<f64>,
}

/// A table read by [`read_table`].
#[derive(Debug, Clone)]
pub struct Table {
    /// The columns found, in the order of the caller's list (optional ones when present).
    pub columns: Vec<ReadColumn>,
    /// The table's headers as written.
    pub headers: Vec<String>,
}

impl Table {
    /// The values of `field`, when it was found.
    pub fn values(&self, field: &str) -> Option<&[f64]> {
        self.columns
            .iter()
            .find(|c| c.field == field)
            .map(|c| c.values.as_slice())
    }
}

/// A header's name and unit: `G [1/s]` → (`G`, `1/s`); `shear_rate_per_s` → (`shear_rate`,
/// `1/s`); `D (%)` → (`D`, `%`).
pub fn split_header(header: &str) -> (String, String) {
    let h = header.trim();
    for (open, close) in [('[', ']'), ('(', ')')] {
        if let (Some(start), true) = (h.rfind(open), h.ends_with(close)) {
            let unit = h[start + open.len_utf8()..h.len() - close.len_utf8()].trim();
            return (h[..start].trim().to_string(), unit.to_string());
        }
    }
    if let Some(k) = h.rfind("_per_") {
        return (h[..k].to_string(), format!("1/{}", &h[k + 5..]));
    }
    (h.to_string(), String::new())
}

/// A name compared without case, spaces or underscores' differences.
fn normal(name: &str) -> String {
    name.trim()
        .to_lowercase()
        .split(|c: char| c.is_whitespace() || c == '_')
        .filter(|s| !s.is_empty())
        .collect::<Vec<_>>()
        .join("_")
}

/// The data lines of `text` (no BOM, comment or blank lines), each with its line number.
fn data_lines(text: &str) -> Vec<(usize, &str)> {
    text.trim_start_matches('\u{feff}')
        .lines()
        .enumerate()
        .filter(|(_, l)| !l.trim().is_empty() && !l.trim_start().starts_with('#'))
        .map(|(i, l)| (i + 1, l))
        .collect()
}

/// The header's most frequent separator of `,`, `;`, tab (`,` when it has none).
fn separator(header: &str) -> u8 {
    [b',', b';', b'\t']
        .into_iter()
        .max_by_key(|&s| (header.bytes().filter(|&b| b == s).count(), s == b','))
        .unwrap_or(b',')
}

/// Reads the table at `path`: the `columns` wanted, `mapping` from a field to the header that
/// holds it (the user's; a field not in `columns` is refused).
pub fn read_table(
    path: &Path,
    columns: &[Column],
    mapping: &BTreeMap<String, String>,
) -> Result<Table, CapsimError> {
    let shown = path.display().to_string();
    let text = std::fs::read_to_string(path).map_err(|e| {
        let why = crate::output::io_words(&e);
        CapsimError::refused("data", &shown, format!("cannot read it ({why})"))
    })?;
    if let Some(unknown) = mapping
        .keys()
        .find(|k| !columns.iter().any(|c| c.field == *k))
    {
        let fields: Vec<&str> = columns.iter().map(|c| c.field).collect();
        let what = format!("one of the fields {}", fields.join(", "));
        return Err(CapsimError::invalid("columns", unknown, what));
    }
    let lines = data_lines(&text);
    let Some(&(_, header_line)) = lines.first() else {
        return Err(CapsimError::invalid(
            "data",
            &shown,
            "a header line and data rows (the file has none beside comments)",
        ));
    };
    let delimiter = separator(header_line);
    let rows = parse_rows(&lines, delimiter, &shown)?;
    let headers: Vec<String> = rows[0].1.iter().map(|h| h.trim().to_string()).collect();
    let mut read = Vec::new();
    for column in columns {
        match find_column(column, mapping, &headers, &shown)? {
            Some(k) => read.push(read_column(
                column,
                k,
                &headers[k],
                &rows[1..],
                delimiter,
                &shown,
            )?),
            None if column.required => return Err(missing(column, &headers, &shown)),
            None => {}
        }
    }
    Ok(Table {
        columns: read,
        headers,
    })
}

/// The rows split by `delimiter` (quotes honoured), each with its line number.
fn parse_rows(
    lines: &[(usize, &str)],
    delimiter: u8,
    shown: &str,
) -> Result<Vec<(usize, Vec<String>)>, CapsimError> {
    let mut rows = Vec::new();
    for &(number, line) in lines {
        let mut reader = csv::ReaderBuilder::new()
            .has_headers(false)
            .delimiter(delimiter)
            .from_reader(line.as_bytes());
        let record = reader.records().next().transpose().map_err(|e| {
            CapsimError::invalid("data", shown, format!("a table (line {number}: {e})"))
        })?;
        let cells = record.map_or_else(Vec::new, |r| r.iter().map(String::from).collect());
        rows.push((number, cells));
    }
    Ok(rows)
}

/// The index of the header holding `column`: the mapped one, else the one named as the field.
fn find_column(
    column: &Column,
    mapping: &BTreeMap<String, String>,
    headers: &[String],
    shown: &str,
) -> Result<Option<usize>, CapsimError> {
    let by_name = |wanted: &str| {
        headers
            .iter()
            .position(|h| normal(h) == normal(wanted))
            .or_else(|| {
                headers
                    .iter()
                    .position(|h| normal(&split_header(h).0) == normal(wanted))
            })
    };
    match mapping.get(column.field) {
        Some(wanted) => by_name(wanted).map(Some).ok_or_else(|| {
            let what = format!("a header of {shown}: found {}", quoted(headers));
            CapsimError::invalid(&format!("columns.{}", column.field), wanted, what)
        }),
        None => Ok(by_name(column.field)),
    }
}

/// The refusal of a table without a required column.
fn missing(column: &Column, headers: &[String], shown: &str) -> CapsimError {
    CapsimError::invalid(
        "data",
        shown,
        format!(
            "a column {} ({}); found {}: name one with --column {}=<header> (TOML: [columns] {} = \"<header>\")",
            column.field,
            column.quantity.name(),
            quoted(headers),
            column.field,
            column.field
        ),
    )
}

fn quoted(headers: &[String]) -> String {
    let list: Vec<String> = headers.iter().map(|h| format!("{h:?}")).collect();
    list.join(", ")
}

/// Column `k`'s values, converted by its header's unit.
fn read_column(
    column: &Column,
    k: usize,
    header: &str,
    rows: &[(usize, Vec<String>)],
    delimiter: u8,
    shown: &str,
) -> Result<ReadColumn, CapsimError> {
    let unit = split_header(header).1;
    let factor = column.quantity.factor(&unit).ok_or_else(|| {
        let what = format!(
            "{} for the column {header:?} of {shown}",
            column.quantity.name()
        );
        CapsimError::invalid(&format!("{}'s unit", column.field), &unit, what)
    })?;
    let mut values = Vec::with_capacity(rows.len());
    for (number, cells) in rows {
        let cell = cells.get(k).map_or("", |c| c.trim());
        let text = if delimiter != b',' && !cell.contains('.') {
            cell.replacen(',', ".", 1)
        } else {
            cell.to_string()
        };
        let value = text.parse::<f64>().map_err(|_| {
            let at = format!("{cell:?} in {shown} (line {number}, column {header:?})");
            CapsimError::invalid(column.field, at, "a number")
        })?;
        values.push(value * factor);
    }
    Ok(ReadColumn {
        field: column.field,
        header: header.to_string(),
        unit,
        factor,
        values,
    })
}
