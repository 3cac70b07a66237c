//! The rule names against their serde names and the configuration's checks.

use super::*;

#[test]
fn names_match_the_serde_names() {
    for p in PassFamily::ALL {
        assert_eq!(
            serde_json::to_string(&p).unwrap(),
            format!("\"{}\"", p.name())
        );
    }
    for f in Fallback::ALL {
        assert_eq!(
            serde_json::to_string(&f).unwrap(),
            format!("\"{}\"", f.name())
        );
    }
}

#[test]
fn the_default_is_valid_and_bad_values_are_named() {
    PlannerConfig::default().validate().unwrap();
    let mut c = PlannerConfig::default();
    c.passes.push(PassFamily::Fan);
    assert!(c.validate().unwrap_err().contains("planner.passes"));
    let mut c = PlannerConfig::default();
    c.rules.fan.lid = vec![1.5];
    let e = c.validate().unwrap_err();
    assert!(
        e.contains("planner.rules.fan.lid") && e.contains("[rule: fraction]"),
        "{e}"
    );
    let mut c = PlannerConfig::default();
    c.motion.divide_frac = 1.0;
    assert!(
        c.validate()
            .unwrap_err()
            .contains("planner.motion.divide_frac")
    );
    let mut c = PlannerConfig::default();
    c.rules.end_traces.turns_rad = vec![0.1, -0.1];
    let e = c.validate().unwrap_err();
    assert!(
        e.contains("planner.rules.end-traces.turns_rad") && e.contains("a turn"),
        "{e}"
    );
    let mut c = PlannerConfig::default();
    c.rules.wall_hug.hug_rad = c.lean_rad;
    let e = c.validate().unwrap_err();
    assert!(e.contains("planner.rules.wall-hug.hug_rad"), "{e}");
    let mut c = PlannerConfig::default();
    c.rules.graze.offsets_eps = vec![f64::NAN];
    let e = c.validate().unwrap_err();
    assert!(
        e.contains("planner.rules.graze.offsets_eps") && e.contains("an offset"),
        "{e}"
    );
}
