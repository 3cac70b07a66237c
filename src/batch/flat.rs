//! Records as flat rows: every nested field under a dotted name (`cases.2-1`,
//! `found_by.passes.fan`, `time_by_primitive.insert_s`, `jam_phi_hist.3`), for CSV files and
//! data frames.

use super::{BatchRecord, ResultsHeader};
use serde_json::Value;

/// `value`'s leaves under dotted names, in field order (`prefix` before each).
pub fn flatten(value: &Value, prefix: &str, out: &mut Vec<(String, Value)>) {
    let name = |k: &str| {
        if prefix.is_empty() {
            k.to_string()
        } else {
            format!("{prefix}.{k}")
        }
    };
    match value {
        Value::Object(m) if !m.is_empty() => {
            for (k, v) in m {
                flatten(v, &name(k), out);
            }
        }
        Value::Array(a) if !a.is_empty() && !prefix.is_empty() => {
            for (i, v) in a.iter().enumerate() {
                flatten(v, &name(&i.to_string()), out);
            }
        }
        _ => out.push((prefix.to_string(), value.clone())),
    }
}

/// The columns that lead every table, when present.
const FRONT: [&str; 8] = [
    "index", "label", "world", "backend", "strategy", "seed", "status", "reason",
];

/// A table: column names and one row of cells per record.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct FlatTable {
    /// Column names, in the order of first appearance.
    pub columns: Vec<String>,
    /// One row per record, a cell per column (`Null` where a record lacks the field).
    pub rows: Vec<Vec<Value>>,
}

/// One row per record. With a header, `label` (the ablation's variant) is added where the file
/// names its settings, and with `with_config` every field of the run's configuration under
/// `config.` (`config.rig.mu_s`, `config.planner.lean_rad`, …).
pub fn flat_table(
    records: &[BatchRecord],
    header: Option<&ResultsHeader>,
    with_config: bool,
) -> FlatTable {
    let mut columns: Vec<String> = Vec::new();
    let mut index: std::collections::HashMap<String, usize> = Default::default();
    let mut flat_rows: Vec<Vec<(String, Value)>> = Vec::with_capacity(records.len());
    for r in records {
        let mut cells = Vec::new();
        flatten(
            &serde_json::to_value(r).expect("a record serialises"),
            "",
            &mut cells,
        );
        if let Some(h) = header {
            if let Some(label) = h.label_of(r.index) {
                cells.push(("label".to_string(), Value::String(label.to_string())));
            }
            if with_config && let Some(s) = h.settings_of(r.index) {
                let config = serde_json::to_value(&s.config).expect("a config serialises");
                flatten(&config, "config", &mut cells);
            }
        }
        for (k, _) in &cells {
            if !index.contains_key(k) {
                index.insert(k.clone(), columns.len());
                columns.push(k.clone());
            }
        }
        flat_rows.push(cells);
    }
    // The run's identity first, then the rest as they came (JSON objects keep keys sorted).
    let rank = |c: &String| FRONT.iter().position(|f| f == c).unwrap_or(FRONT.len());
    let mut order: Vec<usize> = (0..columns.len()).collect();
    order.sort_by_key(|&i| rank(&columns[i]));
    let place: Vec<usize> = {
        let mut p = vec![0; columns.len()];
        for (to, &from) in order.iter().enumerate() {
            p[from] = to;
        }
        p
    };
    let columns: Vec<String> = order.iter().map(|&i| columns[i].clone()).collect();
    let rows = flat_rows
        .into_iter()
        .map(|cells| {
            let mut row = vec![Value::Null; columns.len()];
            for (k, v) in cells {
                row[place[index[&k]]] = v;
            }
            row
        })
        .collect();
    FlatTable { columns, rows }
}

/// A cell as CSV text: numbers and booleans as JSON writes them, strings bare, null empty.
pub fn cell_text(v: &Value) -> String {
    match v {
        Value::Null => String::new(),
        Value::String(s) => s.clone(),
        other => other.to_string(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn nested_fields_get_dotted_names_and_arrays_their_indices() {
        let v = serde_json::json!({"a": 1, "b": {"c": 2.5, "d": [3, 4]}, "e": null, "f": {}});
        let mut out = Vec::new();
        flatten(&v, "", &mut out);
        let names: Vec<&str> = out.iter().map(|(k, _)| k.as_str()).collect();
        assert_eq!(names, ["a", "b.c", "b.d.0", "b.d.1", "e", "f"]);
        assert_eq!(cell_text(&out[1].1), "2.5");
        assert_eq!(cell_text(&out[4].1), "");
    }
}
