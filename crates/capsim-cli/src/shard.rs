//! Sweeps split over a job array: `capsim sweep --shard K/N` computes every N-th point of the
//! list and records its rows in `shards/shard_K_of_N.json`; `capsim merge` checks that the N
//! shards are of one sweep (same list, problem and solver) and writes sweep.csv, sweep.json
//! and sweep.svg as the unsharded sweep does (the same rows, by the same code).

use super::args::MergeArgs;
use super::output::{json_text, OutputDir};
use super::provenance::Provenance;
use super::sweep::{differences, report_rows, write_sweep, SweepRow, DEFAULT_OUT, SWEEP_FILES};
use super::InputError;
use anyhow::Result;
use capsim::problem::ProblemSpec;
use serde::{Deserialize, Serialize};
use serde_json::Value;
use std::path::Path;

/// The folder of the shard records.
const SHARDS: &str = "shards";
/// Most shards of one sweep.
const MAX_SHARDS: usize = 10_000;

/// Shard `index` (1-based) of `count`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub struct Shard {
    pub index: usize,
    pub count: usize,
}

impl std::fmt::Display for Shard {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{}/{}", self.index, self.count)
    }
}

/// A shard's record: the whole list, the problem and solver, and this shard's rows.
#[derive(Debug, Serialize, Deserialize)]
struct ShardFile {
    shard: Shard,
    values: Vec<f64>,
    problem: Value,
    solver: Value,
    provenance: Provenance,
    rows: Vec<SweepRow>,
}

impl Shard {
    /// Parses `K/N` with 1 ≤ K ≤ N ≤ 10 000.
    pub fn parse(text: &str) -> Result<Shard, InputError> {
        let bad = || {
            InputError(format!(
                "invalid shard = {text}: expected K/N, integers with 1 ≤ K ≤ N ≤ {MAX_SHARDS}"
            ))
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
        problem: &Value,
        solver: &Value,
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

/// The shard records in `dir/shards`, checked to be the N shards of one sweep.
fn shard_records(dir: &Path) -> Result<Vec<ShardFile>, InputError> {
    let folder = dir.join(SHARDS);
    let shown = folder.display();
    let entries = std::fs::read_dir(&folder).map_err(|e| {
        InputError(format!(
            "invalid out = {}: no shards to merge ({shown}: {})",
            dir.display(),
            super::output::io_words(&e)
        ))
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
        let record: ShardFile = serde_json::from_slice(&text)
            .map_err(|e| InputError(format!("invalid shard file {}: {e}", path.display())))?;
        records.push(record);
    }
    let Some(first) = records.first() else {
        return Err(InputError(format!(
            "invalid out = {}: no shards to merge in {shown}",
            dir.display()
        )));
    };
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
            return Err(InputError(format!(
                "invalid merge: shard {} is not of the same sweep as shard {} ({})",
                r.shard,
                first.shard,
                found.join("; ")
            )));
        }
    }
    let missing: Vec<String> = (1..=count)
        .filter(|k| !records.iter().any(|r| r.shard.index == *k))
        .map(|k| format!("{k}/{count}"))
        .collect();
    if !missing.is_empty() {
        return Err(InputError(format!(
            "invalid merge: shard {} missing in {shown} (run capsim sweep --shard K/N for it)",
            missing.join(", ")
        )));
    }
    Ok(records)
}

/// `capsim merge`; true when every point has a steady state.
pub fn merge(args: &MergeArgs) -> Result<bool> {
    let dir = args.out.clone().unwrap_or_else(|| DEFAULT_OUT.into());
    let records = shard_records(&dir)?;
    let first = &records[0];
    // The list's rows in its order: point i from shard (i mod N) + 1.
    let mut rows = Vec::with_capacity(first.values.len());
    for (i, ca) in first.values.iter().enumerate() {
        let index = i % first.shard.count + 1;
        let shard = records.iter().find(|r| r.shard.index == index);
        let row = shard.and_then(|r| r.rows.iter().find(|row| row.ca == *ca));
        match row {
            Some(row) => rows.push(row.clone()),
            None => {
                return Err(InputError(format!(
                    "invalid merge: shard {index}/{} has no row for ca = {ca}",
                    first.shard.count
                ))
                .into())
            }
        }
    }
    let mut problem = first.problem.clone();
    if let Some(map) = problem.as_object_mut() {
        map.insert("capillary_number".into(), first.values[0].into());
    }
    let spec: ProblemSpec = serde_json::from_value(problem)
        .map_err(|e| InputError(format!("invalid shard problem: {e}")))?;
    let out = OutputDir::prepare(&dir, &SWEEP_FILES)?;
    write_sweep(&out, &spec, &first.solver, &rows)?;
    report_rows(args.json, &rows, out.path())?;
    Ok(rows.iter().all(SweepRow::solved))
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
}
