//! Results files written by earlier versions: the names and keys that changed since, and the
//! migration that lets such a file still read (a record's `found_by`, a header's settings).

use crate::config::MOVED_RULE_PARAMETERS;
use serde_json::{Value, json};

/// Fallbacks that files written by earlier versions may name and this version no longer has
/// (they changed no run in the ablation on either backend and were removed).
const REMOVED_FALLBACKS: [&str; 2] = ["grazed-touch", "side-split"];

/// A record or header line of an earlier version, without the removed fallbacks' names (in a
/// record's `found_by`, in a header's settings), if that makes it parse.
pub(super) fn migrated<T: serde::de::DeserializeOwned>(body: &str) -> Option<T> {
    let mut v: Value = serde_json::from_str(body).ok()?;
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

/// Move an earlier version's rule parameters (a header's `planner` settings) into `rules`.
fn move_rule_parameters(planner: &mut Value) {
    let Some(p) = planner.as_object_mut() else {
        return;
    };
    for (table, key, rule, to) in MOVED_RULE_PARAMETERS {
        let Some(v) = p.get(table).and_then(|t| t.get(key)).cloned() else {
            continue;
        };
        let rules = p.entry("rules").or_insert_with(|| json!({}));
        if let Some(e) = rules
            .as_object_mut()
            .and_then(|r| r.entry(rule).or_insert_with(|| json!({})).as_object_mut())
        {
            e.insert(to.to_string(), v);
        }
    }
    for (table, key, _, _) in MOVED_RULE_PARAMETERS {
        if let Some(t) = p.get_mut(table).and_then(Value::as_object_mut) {
            t.remove(key);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::super::BatchRecord;
    use super::super::results::tests::header;
    use super::super::results::{header_line, parse_results, record_line};
    use crate::eval::RunSettings;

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
