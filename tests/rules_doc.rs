//! The rule list in `docs/rules.md` is the registry's: regenerate it with
//! `pullsense rules --markdown > docs/rules.md` when a rule changes.

use pullsense::planner::rules;

#[test]
fn docs_rules_md_is_the_registry() {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/docs/rules.md");
    let on_disk = std::fs::read_to_string(path).expect("docs/rules.md");
    assert!(
        on_disk == rules::markdown(),
        "docs/rules.md is out of date: run `pullsense rules --markdown > docs/rules.md`"
    );
}

#[test]
fn every_switchable_planner_rule_has_an_ablation_variant_and_no_other_does() {
    let full = pullsense::config::PlannerConfig::default();
    let variants = pullsense::batch::variants(&full);
    for rule in rules::rules() {
        let named = variants.iter().any(|v| v.name == format!("-{}", rule.name));
        assert_eq!(named, rule.left_out(&full).is_some(), "{}", rule.name);
    }
    // The full planner, then every pass family and fallback.
    let planner_switches = rules::rules()
        .iter()
        .filter(|r| r.left_out(&full).is_some())
        .count();
    assert_eq!(variants.len(), 1 + planner_switches);
    assert_eq!(
        planner_switches,
        pullsense::planner::PassFamily::ALL.len() + pullsense::planner::Fallback::ALL.len()
    );
}
