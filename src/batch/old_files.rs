//! Results files written by earlier versions: the names and keys that changed since, and the
//! migration that lets such a file still read (a record's `found_by`, a header's settings).

/// Fallbacks that files written by earlier versions may name and this version no longer has
/// (they changed no run in the ablation on either backend and were removed).
const REMOVED_FALLBACKS: [&str; 2] = ["grazed-touch", "side-split"];

/// A record or header line of an earlier version, without the removed fallbacks' names (in a
/// record's `found_by`, in a header's settings), if that makes it parse.
pub(super) fn migrated<T: serde::de::DeserializeOwned>(body: &str) -> Option<T> {
    let mut v: serde_json::Value = serde_json::from_str(body).ok()?;
    let removed = |name: &str| REMOVED_FALLBACKS.contains(&name);
    if let Some(m) = v
        .pointer_mut("/found_by/fallbacks")
        .and_then(|f| f.as_object_mut())
    {
        m.retain(|k, _| !removed(k));
    }
    if let Some(settings) = v.get_mut("settings").and_then(|s| s.as_array_mut()) {
        for s in settings {
            if let Some(list) = s
                .pointer_mut("/config/planner/fallbacks")
                .and_then(|f| f.as_array_mut())
            {
                list.retain(|x| !x.as_str().is_some_and(removed));
            }
            if let Some(planner) = s.pointer_mut("/config/planner") {
                move_rule_parameters(planner);
            }
        }
    }
    serde_json::from_value(v).ok()
}

/// Where each rule's parameter lived before the rules had tables of their own: `(table, key,
/// rule, key)`, `planner.TABLE.KEY` → `planner.rules.RULE.KEY`.
const MOVED_PARAMETERS: [(&str, &str, &str, &str); 18] = [
    ("lines", "quarter_aims", "quarter-aims", "aims"),
    ("lines", "lid_to_middle", "lid-to-middle", "starts"),
    ("lines", "lid_down", "lid-down", "starts"),
    ("lines", "above_chord", "above-chord", "at"),
    ("lines", "fan_lid", "fan", "lid"),
    ("lines", "fan_chord", "fan", "chord"),
    ("lines", "pivot_eps", "pivot", "pivots_eps"),
    ("lines", "pivot_max_chord_frac", "pivot", "max_chord_frac"),
    ("lines", "pivot_step_eps", "pivot", "step_eps"),
    ("lines", "pivot_steps", "pivot", "steps"),
    ("lines", "pivot_max_rad", "pivot", "max_rad"),
    // One inset served both families.
    ("lines", "pivot_lid_inset_eps", "graze", "lid_inset_eps"),
    ("lines", "pivot_lid_inset_eps", "pivot", "lid_inset_eps"),
    ("lines", "graze_offsets_eps", "graze", "offsets_eps"),
    ("motion", "reinserts", "reinsert", "tries"),
    ("trace", "end_trace_turns_rad", "end-traces", "turns_rad"),
    ("trace", "hug_rad", "wall-hug", "hug_rad"),
    (
        "trace",
        "tip_rotation_turns_rad",
        "tip-rotation",
        "turns_rad",
    ),
];

/// Move an earlier version's rule parameters (a header's `planner` settings) into `rules`.
fn move_rule_parameters(planner: &mut serde_json::Value) {
    for (table, key, rule, to) in MOVED_PARAMETERS {
        let Some(v) = planner.get(table).and_then(|t| t.get(key)).cloned() else {
            continue;
        };
        if let Some(rules) = planner
            .as_object_mut()
            .map(|p| p.entry("rules").or_insert_with(|| serde_json::json!({})))
            && let Some(r) = rules.as_object_mut()
        {
            let entry = r.entry(rule).or_insert_with(|| serde_json::json!({}));
            if let Some(e) = entry.as_object_mut() {
                e.insert(to.to_string(), v);
            }
        }
    }
    for (table, key, _, _) in MOVED_PARAMETERS {
        if let Some(t) = planner.get_mut(table).and_then(|t| t.as_object_mut()) {
            t.remove(key);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::super::results::{
        ResultsHeader, ResultsKind, SCHEMA_VERSION, header_line, parse_results, record_line,
    };
    use super::super::{BatchRecord, Shard};
    use crate::eval::RunSettings;

    fn header() -> ResultsHeader {
        ResultsHeader {
            pullsense_results: SCHEMA_VERSION,
            pullsense_version: "0.1.0".into(),
            git_commit: "abc".into(),
            command: vec!["pullsense".into(), "batch".into()],
            cores: 2,
            threads: 2,
            kind: ResultsKind::Batch,
            world_specs: vec!["random:2".into()],
            worlds: 2,
            settings: vec![RunSettings::default()],
            labels: vec![],
            shard: Shard::WHOLE,
            merged_shards: None,
        }
    }

    #[test]
    fn files_naming_removed_fallbacks_still_read_and_unknown_names_do_not() {
        // An earlier version's header listed the removed fallbacks in its settings, and its
        // records counted them in `found_by`.
        let mut header: serde_json::Value =
            serde_json::from_str(header_line(&header()).trim()).unwrap();
        header["settings"][0]["config"]["planner"]["fallbacks"]
            .as_array_mut()
            .unwrap()
            .insert(1, "side-split".into());
        let world =
            crate::world::World::from_file(&crate::world::generate(1, crate::world::Family::Pits))
                .unwrap();
        let run = crate::eval::run_world(
            &world,
            &RunSettings {
                backend: crate::eval::Backend::Ideal,
                ..RunSettings::default()
            },
        );
        let rec = BatchRecord {
            index: 0,
            run: run.record,
            batch: None,
        };
        let mut line: serde_json::Value = serde_json::from_str(record_line(&rec).trim()).unwrap();
        line["found_by"]["fallbacks"]["grazed-touch"] = 0.into();
        let old = format!("{header}\n{line}\n");
        let back = parse_results(&old, "old.jsonl").unwrap();
        assert_eq!(back.records.len(), 1);
        assert_eq!(back.records[0].1.run.found_by, rec.run.found_by);
        let fallbacks = &back.header.unwrap().settings[0].config.planner.fallbacks;
        assert_eq!(
            fallbacks,
            &crate::config::Config::default().planner.fallbacks
        );
        // Before the rules had tables of their own, their parameters sat in `lines`, `trace`
        // and `motion`: such a header reads into the same settings.
        let planner = &mut header["settings"][0]["config"]["planner"];
        planner.as_object_mut().unwrap().remove("rules");
        planner["lines"]["fan_lid"] = serde_json::json!([0.1, 0.5, 0.9]);
        planner["lines"]["pivot_lid_inset_eps"] = 0.25.into();
        planner["trace"]["hug_rad"] = 0.07.into();
        planner["motion"]["reinserts"] = 2.into();
        let old = format!("{header}\n{line}\n");
        let back = parse_results(&old, "old.jsonl").unwrap();
        let mut want = crate::config::Config::default().planner;
        want.rules.wall_hug.hug_rad = 0.07;
        assert_eq!(back.header.unwrap().settings[0].config.planner, want);
        // A name no version ever had is still an error.
        line["found_by"]["fallbacks"]["made-up"] = 0.into();
        let bad = format!("{header}\n{line}\n");
        let e = parse_results(&bad, "bad.jsonl").unwrap_err();
        assert!(e.contains("line 2") && e.contains("[rule: record]"), "{e}");
    }
}
