//! Where a sweep keeps its points: `points/ca_Ω.json` as each point completes (a resumed or
//! interrupted sweep keeps what it finished), and the shards of a job array,
//! `shards/shard_K_of_N.json`, each with the whole list, the problem and the solver, checked
//! to be of one sweep before they are merged.

use crate::records::provenance::Provenance;
use crate::records::sweep::SweepRow;
use crate::CapsimError;
use anyhow::Result;
use capsim_io::output::{io_words, json_text, OutputDir};
use serde::{Deserialize, Serialize};
use serde_json::Value;
use std::path::Path;

/// The folder of the per-point files.
pub const POINTS: &str = "points";
/// The folder of the shard records.
const SHARDS: &str = "shards";
/// Most shards of one sweep.
const MAX_SHARDS: usize = 10_000;

/// A point's file, `points/ca_Ω.json`: its row and the problem it solves.
#[derive(Debug, Serialize, Deserialize)]
struct PointFile {
    problem: Value,
    solver: Value,
    provenance: Provenance,
    row: SweepRow,
}

/// The fields where two recorded problems differ, as `path: old → new`.
pub fn differences(old: &Value, new: &Value, path: &str, found: &mut Vec<String>) {
    match (old, new) {
        (Value::Object(a), Value::Object(b)) => {
            let mut keys: Vec<&String> = a.keys().chain(b.keys()).collect();
            keys.sort();
            keys.dedup();
            for k in keys {
                let sub = if path.is_empty() {
                    k.clone()
                } else {
                    format!("{path}.{k}")
                };
                differences(
                    a.get(k).unwrap_or(&Value::Null),
                    b.get(k).unwrap_or(&Value::Null),
                    &sub,
                    found,
                );
            }
        }
        (a, b) if a != b => found.push(format!("{path}: {a} → {b}")),
        _ => {}
    }
}

/// The file name of a point: the decimal of Ω as typed (shortest round trip).
fn point_name(ca: f64) -> String {
    format!("ca_{ca}.json")
}

/// The file name of a point's surface (`--vtk`).
pub fn surface_name(ca: f64) -> String {
    format!("ca_{ca}.vtp")
}

/// The rows of the earlier points of the same problem in `points` (for `--resume`); refuses a
/// folder holding another problem's points, naming the fields that differ.
pub fn earlier_points(points: &Path, problem: &Value) -> Result<Vec<SweepRow>, CapsimError> {
    let Ok(entries) = std::fs::read_dir(points) else {
        return Ok(vec![]);
    };
    let mut rows = Vec::new();
    let mut names: Vec<_> = entries.flatten().map(|e| e.path()).collect();
    names.sort();
    for path in names {
        let Ok(text) = std::fs::read(&path) else {
            continue;
        };
        let Ok(point) = serde_json::from_slice::<PointFile>(&text) else {
            continue;
        };
        let mut found = Vec::new();
        differences(&point.problem, problem, "", &mut found);
        if !found.is_empty() {
            return Err(CapsimError::refused_setting(
                "resume",
                format!(
                    "{} holds points of another problem ({}); use another out or drop --resume",
                    points.parent().unwrap_or(points).display(),
                    found.join("; ")
                ),
            ));
        }
        rows.push(point.row);
    }
    Ok(rows)
}

/// Keeps a point's row in `points` with the problem's and the solver's `record`.
pub fn keep_point(points: &OutputDir, row: &SweepRow, record: (&Value, &Value)) -> Result<()> {
    let point = PointFile {
        problem: record.0.clone(),
        solver: record.1.clone(),
        provenance: Provenance::current(),
        row: row.clone(),
    };
    points.write(&point_name(row.ca), &json_text(&point)?)?;
    Ok(())
}

/// Shard `index` (1-based) of `count`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub struct Shard {
    /// K, in 1..=N.
    pub index: usize,
    /// N.
    pub count: usize,
}

impl std::fmt::Display for Shard {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{}/{}", self.index, self.count)
    }
}

/// A shard's record: the whole list, the problem and solver, and this shard's rows.
#[derive(Debug, Serialize, Deserialize)]
pub struct ShardFile {
    shard: Shard,
    /// The sweep's whole list of Ω.
    pub values: Vec<f64>,
    /// The problem (without its Ω).
    pub problem: Value,
    /// The solver's settings.
    pub solver: Value,
    provenance: Provenance,
    rows: Vec<SweepRow>,
}

impl Shard {
    /// Parses `K/N` with 1 ≤ K ≤ N ≤ 10 000.
    pub fn parse(text: &str) -> Result<Shard, CapsimError> {
        let bad = || {
            CapsimError::invalid(
                "shard",
                text,
                format!("K/N, integers with 1 ≤ K ≤ N ≤ {MAX_SHARDS}"),
            )
        };
        let (k, n) = text.split_once('/').ok_or_else(bad)?;
        let (index, count) = (
            k.trim().parse::<usize>().map_err(|_| bad())?,
            n.trim().parse::<usize>().map_err(|_| bad())?,
        );
        if !(1..=count).contains(&index) || count > MAX_SHARDS {
            return Err(bad());
        }
        Ok(Shard { index, count })
    }

    /// The shard's points of the list: those at positions i with i mod N = K − 1.
    pub fn values(&self, values: &[f64]) -> Vec<f64> {
        values
            .iter()
            .skip(self.index - 1)
            .step_by(self.count)
            .copied()
            .collect()
    }

    fn file_name(&self) -> String {
        format!("shard_{}_of_{}.json", self.index, self.count)
    }

    /// Writes the shard's record (its rows, in list order) into `out/shards/`.
    pub fn write(
        &self,
        out: &OutputDir,
        values: &[f64],
        (problem, solver): (&Value, &Value),
        rows: &[SweepRow],
    ) -> Result<()> {
        let record = ShardFile {
            shard: *self,
            values: values.to_vec(),
            problem: problem.clone(),
            solver: solver.clone(),
            provenance: Provenance::current(),
            rows: rows.to_vec(),
        };
        let shards = OutputDir::prepare(&out.path().join(SHARDS), &[])?;
        shards.write(&self.file_name(), &json_text(&record)?)?;
        Ok(())
    }
}

/// The shard records in `dir/shards`, sorted by file name.
fn read_shards(dir: &Path) -> Result<Vec<ShardFile>, CapsimError> {
    let folder = dir.join(SHARDS);
    let shown = folder.display();
    let entries = std::fs::read_dir(&folder).map_err(|e| {
        CapsimError::refused(
            "out",
            dir.display(),
            format!("no shards to merge ({shown}: {})", io_words(&e)),
        )
    })?;
    let mut paths: Vec<_> = entries
        .flatten()
        .map(|e| e.path())
        .filter(|p| p.extension().is_some_and(|x| x == "json"))
        .collect();
    paths.sort();
    let mut records = Vec::new();
    for path in paths {
        let text = std::fs::read(&path).unwrap_or_default();
        let record: ShardFile = serde_json::from_slice(&text).map_err(|e| {
            CapsimError::refused_setting(&format!("shard file {}", path.display()), e.to_string())
        })?;
        records.push(record);
    }
    if records.is_empty() {
        return Err(CapsimError::refused(
            "out",
            dir.display(),
            format!("no shards to merge in {shown}"),
        ));
    }
    Ok(records)
}

/// The shard records in `dir/shards`, checked to be the N shards of one sweep.
pub fn shard_records(dir: &Path) -> Result<Vec<ShardFile>, CapsimError> {
    let records = read_shards(dir)?;
    let first = &records[0];
    let count = first.shard.count;
    for r in &records {
        let mut found = Vec::new();
        differences(&first.problem, &r.problem, "problem", &mut found);
        differences(&first.solver, &r.solver, "solver", &mut found);
        if r.values != first.values {
            found.push("the list of ca".into());
        }
        if r.shard.count != count {
            found.push(format!("the shard count ({} and {count})", r.shard.count));
        }
        if !found.is_empty() {
            return Err(CapsimError::refused_setting(
                "merge",
                format!(
                    "shard {} is not of the same sweep as shard {} ({})",
                    r.shard,
                    first.shard,
                    found.join("; ")
                ),
            ));
        }
    }
    let missing: Vec<String> = (1..=count)
        .filter(|k| !records.iter().any(|r| r.shard.index == *k))
        .map(|k| format!("{k}/{count}"))
        .collect();
    if !missing.is_empty() {
        return Err(CapsimError::refused_setting(
            "merge",
            format!(
                "shard {} missing in {} (run capsim sweep --shard K/N for it)",
                missing.join(", "),
                dir.join(SHARDS).display()
            ),
        ));
    }
    Ok(records)
}

/// The rows of the merged list, in its order: point i from shard (i mod N) + 1.
pub fn merged_rows(records: &[ShardFile]) -> Result<Vec<SweepRow>, CapsimError> {
    let first = &records[0];
    let mut rows = Vec::with_capacity(first.values.len());
    for (i, ca) in first.values.iter().enumerate() {
        let index = i % first.shard.count + 1;
        let shard = records.iter().find(|r| r.shard.index == index);
        match shard.and_then(|r| r.rows.iter().find(|row| row.ca == *ca)) {
            Some(row) => rows.push(row.clone()),
            None => {
                return Err(CapsimError::refused_setting(
                    "merge",
                    format!(
                        "shard {index}/{} has no row for ca = {ca}",
                        first.shard.count
                    ),
                ))
            }
        }
    }
    Ok(rows)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn shards_partition_the_list_and_bad_ones_are_refused() {
        let values: Vec<f64> = (1..=7).map(|k| k as f64 * 0.01).collect();
        let parts: Vec<Vec<f64>> = (1..=3)
            .map(|k| Shard { index: k, count: 3 }.values(&values))
            .collect();
        assert_eq!(parts[0], [0.01, 0.04, 0.07]);
        assert_eq!(parts.iter().map(Vec::len).sum::<usize>(), 7);
        assert_eq!(Shard::parse(" 2/3").unwrap(), Shard { index: 2, count: 3 });
        for bad in ["0/3", "4/3", "3", "a/b", "1/0", "1/10001", "-1/2"] {
            let e = Shard::parse(bad).unwrap_err().to_string();
            assert!(e.starts_with(&format!("invalid shard = {bad}")), "{e}");
        }
    }

    #[test]
    fn point_files_are_named_by_the_decimal_typed() {
        assert_eq!(point_name(0.06), "ca_0.06.json");
        assert_eq!(surface_name(0.5), "ca_0.5.vtp");
    }

    #[test]
    fn differences_name_the_fields() {
        let a = serde_json::json!({"law": "NeoHookean", "shape": {"a": 1.0, "b": 1.0}});
        let b = serde_json::json!({"law": "Drop", "shape": {"a": 1.0, "b": 2.0}});
        let mut found = vec![];
        differences(&a, &b, "", &mut found);
        assert_eq!(
            found,
            vec![
                "law: \"NeoHookean\" → \"Drop\"".to_string(),
                "shape.b: 1.0 → 2.0".to_string()
            ]
        );
    }
}
