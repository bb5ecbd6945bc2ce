//! The column-mapped table reader against tables written out by hand: each value read is the
//! literal in the file times its unit's factor, each refusal names the field, the column and
//! what was found.

use capsim_io::table::{read_table, split_header, Column, Quantity};
use std::collections::BTreeMap;
use std::path::PathBuf;

const COLUMNS: [Column; 3] = [
    Column {
        field: "shear_rate",
        quantity: Quantity::Rate,
        required: true,
    },
    Column {
        field: "deformation",
        quantity: Quantity::Dimensionless,
        required: true,
    },
    Column {
        field: "uncertainty",
        quantity: Quantity::Dimensionless,
        required: false,
    },
];

fn file(name: &str, text: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("capsim-table-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join(name);
    std::fs::write(&path, text).unwrap();
    path
}

fn mapping(pairs: &[(&str, &str)]) -> BTreeMap<String, String> {
    pairs
        .iter()
        .map(|(k, v)| (k.to_string(), v.to_string()))
        .collect()
}

fn error(name: &str, text: &str, pairs: &[(&str, &str)]) -> String {
    read_table(&file(name, text), &COLUMNS, &mapping(pairs))
        .unwrap_err()
        .to_string()
}

#[test]
fn headers_split_into_name_and_unit() {
    let cases = [
        ("G [1/s]", ("G", "1/s")),
        ("shear_rate_per_s", ("shear_rate", "1/s")),
        ("D (%)", ("D", "%")),
        ("deformation", ("deformation", "")),
    ];
    for (header, (name, unit)) in cases {
        assert_eq!(split_header(header), (name.into(), unit.into()), "{header}");
    }
}

#[test]
fn comments_blank_lines_and_own_names() {
    let path = file(
        "plain.csv",
        "# measured 2026\n\nshear_rate,deformation,uncertainty\n# a note\n10,0.1,0.01\n\n20,0.2,0.02\n",
    );
    let table = read_table(&path, &COLUMNS, &BTreeMap::new()).unwrap();
    assert_eq!(table.values("shear_rate").unwrap(), &[10.0, 20.0]);
    assert_eq!(table.values("deformation").unwrap(), &[0.1, 0.2]);
    assert_eq!(table.values("uncertainty").unwrap(), &[0.01, 0.02]);
}

#[test]
fn units_in_the_header_are_converted() {
    let path = file("units.csv", "shear_rate_per_s,Deformation (%)\n10,12.5\n");
    let table = read_table(&path, &COLUMNS, &BTreeMap::new()).unwrap();
    assert_eq!(table.values("shear_rate").unwrap(), &[10.0]);
    assert_eq!(table.values("deformation").unwrap(), &[0.125]);
    assert!(table.values("uncertainty").is_none());
    let path = file("ms.csv", "G [1/ms],D\n0.5,0.3\n");
    let map = mapping(&[("shear_rate", "G"), ("deformation", "D")]);
    let table = read_table(&path, &COLUMNS, &map).unwrap();
    assert_eq!(table.values("shear_rate").unwrap(), &[500.0]);
    assert_eq!(table.columns[0].header, "G [1/ms]");
    assert_eq!(table.columns[0].unit, "1/ms");
}

#[test]
fn a_spreadsheets_export_semicolons_decimal_commas_bom_crlf() {
    let text = "\u{feff}\"G [1/s]\";\"D\"\r\n1,5;0,25\r\n3;0,5\r\n";
    let map = mapping(&[("shear_rate", "G [1/s]"), ("deformation", "D")]);
    let table = read_table(&file("excel.csv", text), &COLUMNS, &map).unwrap();
    assert_eq!(table.values("shear_rate").unwrap(), &[1.5, 3.0]);
    assert_eq!(table.values("deformation").unwrap(), &[0.25, 0.5]);
}

#[test]
fn tab_separated() {
    let text = "Shear rate [s^-1]\tdeformation\n100\t0.05\n";
    let table = read_table(&file("tabs.tsv", text), &COLUMNS, &BTreeMap::new()).unwrap();
    assert_eq!(table.values("shear_rate").unwrap(), &[100.0]);
}

#[test]
fn a_missing_column_names_the_columns_found() {
    let e = error("missing.csv", "G [1/s],D\n1,0.1\n", &[]);
    assert!(e.starts_with("invalid data = "), "{e}");
    assert!(e.contains("a column shear_rate"), "{e}");
    assert!(e.contains("found \"G [1/s]\", \"D\""), "{e}");
    assert!(e.contains("--column shear_rate=<header>"), "{e}");
}

#[test]
fn a_unit_that_is_not_the_quantitys_is_refused_naming_the_column() {
    let e = error("badunit.csv", "shear_rate [m],deformation\n1,0.1\n", &[]);
    assert!(
        e.starts_with("invalid shear_rate's unit = m: expected a rate"),
        "{e}"
    );
    assert!(e.contains("column \"shear_rate [m]\""), "{e}");
}

#[test]
fn a_mapping_to_no_header_or_of_no_field_is_refused() {
    let text = "G,D\n1,0.1\n";
    let e = error(
        "map1.csv",
        text,
        &[("shear_rate", "gamma"), ("deformation", "D")],
    );
    assert!(e.starts_with("invalid columns.shear_rate = gamma"), "{e}");
    assert!(e.contains("found \"G\", \"D\""), "{e}");
    let e = error("map2.csv", text, &[("rate", "G")]);
    assert!(
        e.starts_with("invalid columns = rate: expected one of the fields shear_rate"),
        "{e}"
    );
}

#[test]
fn a_cell_that_is_not_a_number_names_its_line() {
    let e = error(
        "cell.csv",
        "# c\nshear_rate,deformation\n1,0.1\n2,abc\n",
        &[],
    );
    assert!(e.starts_with("invalid deformation = \"abc\""), "{e}");
    assert!(e.contains("line 4"), "{e}");
}

#[test]
fn a_file_of_comments_only_is_refused() {
    let e = error("empty.csv", "# nothing\n\n", &[]);
    assert!(e.contains("a header line and data rows"), "{e}");
}

#[test]
fn flow_rates_are_read_in_cubic_metres_per_second() {
    let columns = [Column {
        field: "flow_rate",
        quantity: Quantity::FlowRate,
        required: true,
    }];
    // 0.04 µL/s = 4e-11 m³/s; 2.4 µL/min = 4e-11 m³/s; 144 µL/h = 4e-11 m³/s.
    for header in ["Q [µL/s]", "Q [uL/min]", "Q (µl/h)", "Q [m^3/s]"] {
        let value = match header {
            "Q [µL/s]" => "0.04",
            "Q [uL/min]" => "2.4",
            "Q (µl/h)" => "144",
            _ => "4e-11",
        };
        let path = file("flow.csv", &format!("{header}\n{value}\n"));
        let map = mapping(&[("flow_rate", "Q")]);
        let table = read_table(&path, &columns, &map).unwrap();
        let q = table.values("flow_rate").unwrap()[0];
        assert!((q / 4e-11 - 1.0).abs() < 1e-12, "{header}: {q:e}");
    }
    let path = file("flow_bad.csv", "Q [L/fortnight]\n1\n");
    let e = read_table(&path, &columns, &mapping(&[("flow_rate", "Q")]))
        .unwrap_err()
        .to_string();
    assert!(e.contains("flow_rate") && e.contains("a flow rate"), "{e}");
}
