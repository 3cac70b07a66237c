//! Results files written by earlier versions: the names and keys that changed since, and the
//! migration that lets such a file still read (a record's `found_by`, a header's settings).

use crate::config::MOVED_RULE_PARAMETERS;
use crate::planner::rules::{REMOVED, removed};
use serde_json::{Value, json};

/// A record or header line of an earlier version, without the removed rules (their names in a
/// record's `found_by` and in a header's settings, their parameters and settings), with the
/// rule parameters that moved in their new places, if that makes it parse.
pub(super) fn migrated<T: serde::de::DeserializeOwned>(body: &str) -> Option<T> {
    let mut v: Value = serde_json::from_str(body).ok()?;
    let gone = |x: &Value| x.as_str().is_some_and(|n| removed(n).is_some());
    for list in ["/found_by/passes", "/found_by/fallbacks"] {
        if let Some(m) = v.pointer_mut(list).and_then(|f| f.as_object_mut()) {
            m.retain(|k, _| removed(k).is_none());
        }
    }
    if let Some(settings) = v.get_mut("settings").and_then(|s| s.as_array_mut()) {
        for s in settings {
            let Some(planner) = s.pointer_mut("/config/planner") else {
                continue;
            };
            for list in ["passes", "fallbacks"] {
                if let Some(l) = planner.get_mut(list).and_then(|f| f.as_array_mut()) {
                    l.retain(|x| !gone(x));
                }
            }
            drop_removed_keys(planner);
            move_rule_parameters(planner);
        }
    }
    serde_json::from_value(v).ok()
}

/// Drop the settings and parameters of the removed rules from a header's `planner` settings.
fn drop_removed_keys(planner: &mut Value) {
    for path in REMOVED.iter().flat_map(|r| r.keys) {
        let (table, key) = match path.split_once('.') {
            Some((t, k)) => (planner.get_mut(t), k),
            None => (Some(&mut *planner), *path),
        };
        if let Some(t) = table.and_then(Value::as_object_mut) {
            t.remove(key);
        }
    }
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
    fn files_naming_removed_rules_still_read_and_unknown_names_do_not() {
        // An earlier version's header listed removed rules in its settings (with their
        // parameters and the area order), and its records counted them in `found_by`.
        let mut header: serde_json::Value =
            serde_json::from_str(header_line(&header()).trim()).unwrap();
        header["settings"][0]["config"]["planner"]["fallbacks"]
            .as_array_mut()
            .unwrap()
            .insert(1, "side-split".into());
        header["settings"][0]["config"]["planner"]["passes"]
            .as_array_mut()
            .unwrap()
            .insert(1, "gv-miss".into());
        header["settings"][0]["config"]["planner"]["area_order"] = "widest".into();
        header["settings"][0]["config"]["planner"]["rules"]["tip-rotation"] =
            serde_json::json!({"turns_rad": [0.1, 0.2]});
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
        line["found_by"]["passes"]["quarter-aims"] = 2.into();
        let old = format!("{header}\n{line}\n");
        let back = parse_results(&old, "old.jsonl").unwrap();
        assert_eq!(back.records.len(), 1);
        assert_eq!(back.records[0].1.run.found_by, rec.run.found_by);
        assert_eq!(
            back.header.unwrap().settings[0].config.planner,
            crate::config::Config::default().planner
        );
        // Before the rules had tables of their own, their parameters sat in `lines`, `trace`
        // and `motion`: such a header reads into the same settings.
        let planner = &mut header["settings"][0]["config"]["planner"];
        planner.as_object_mut().unwrap().remove("rules");
        planner["lines"]["fan_lid"] = serde_json::json!([0.1, 0.5, 0.9]);
        planner["lines"]["pivot_lid_inset_eps"] = 0.25.into();
        planner["trace"]["hug_rad"] = 0.07.into();
        planner["motion"]["reinserts"] = 2.into();
        planner["trace"]["tip_rotation_turns_rad"] = serde_json::json!([0.1]);
        planner["lines"]["lid_down"] = serde_json::json!([0.35, 0.65]);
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
