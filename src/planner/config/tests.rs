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
    c.lines.fan_lid = vec![1.5];
    assert!(c.validate().unwrap_err().contains("planner.lines.fan_lid"));
    let mut c = PlannerConfig::default();
    c.motion.divide_frac = 1.0;
    assert!(
        c.validate()
            .unwrap_err()
            .contains("planner.motion.divide_frac")
    );
    let mut c = PlannerConfig::default();
    c.trace.tip_rotation_turns_rad = vec![0.1, 0.0];
    let e = c.validate().unwrap_err();
    assert!(
        e.contains("planner.trace.tip_rotation_turns_rad") && e.contains("a turn"),
        "{e}"
    );
    let mut c = PlannerConfig::default();
    c.lines.graze_offsets_eps = vec![f64::NAN];
    let e = c.validate().unwrap_err();
    assert!(
        e.contains("planner.lines.graze_offsets_eps") && e.contains("an offset"),
        "{e}"
    );
}
