//! Every named rule of the planner does something where it is meant to: for each pass family
//! and each fallback, a world on which leaving it out changes the
//! run (its status, coverage, primitives or `W3`), and a world on which a rule that never fires
//! there leaves the run as it was. A rule whose switch were disconnected, or whose work were
//! dead, fails here.

use pullsense::config::Config;
use pullsense::eval::{Backend, RunRecord, RunSettings, Strategy, run_world};
use pullsense::planner::{Fallback, PassFamily};
use pullsense::world::{Family, World, generate};

/// (rule, backend, world family and seed): leaving the rule out changes this run.
const CHANGES: [(&str, Backend, Family, u64); 13] = [
    ("theorem1", Backend::Ideal, Family::Mixed, 610265),
    ("lid-to-middle", Backend::Ideal, Family::Mixed, 610133),
    ("above-chord", Backend::Ideal, Family::Mixed, 610498),
    ("fan", Backend::Ideal, Family::Mixed, 610012),
    ("pivot", Backend::Ideal, Family::Mixed, 610012),
    ("graze", Backend::Ideal, Family::Mixed, 610227),
    ("reinsert", Backend::Physics, Family::Mixed, 610033),
    ("felt-graze", Backend::Physics, Family::Mixed, 610006),
    ("flush-close", Backend::Ideal, Family::Mixed, 610132),
    ("end-traces", Backend::Ideal, Family::Mixed, 610455),
    ("tilted-retry", Backend::Physics, Family::Mixed, 610052),
    ("wall-hug", Backend::Ideal, Family::Mixed, 610138),
    ("straight-on", Backend::Physics, Family::Mixed, 610004),
];

fn without(rule: &str) -> Config {
    let mut c = Config::default();
    let (np, nf) = (c.planner.passes.len(), c.planner.fallbacks.len());
    c.planner.passes.retain(|p| p.name() != rule);
    c.planner.fallbacks.retain(|f| f.name() != rule);
    assert_eq!(
        np + nf,
        c.planner.passes.len() + c.planner.fallbacks.len() + 1,
        "`{rule}` is one rule of the default configuration"
    );
    c
}

fn run(family: Family, seed: u64, backend: Backend, config: Config) -> RunRecord {
    let w = World::from_file(&generate(seed, family)).unwrap();
    let s = RunSettings {
        backend,
        strategy: Strategy::PULLING,
        config,
        seed: 0,
    };
    run_world(&w, &s).record
}

fn key(r: &RunRecord) -> String {
    format!(
        "{} {} {} {}",
        r.status, r.metrics.coverage, r.primitives, r.metrics.w3_length_m
    )
}

#[test]
fn every_rule_is_in_the_table() {
    let named: Vec<&str> = CHANGES.iter().map(|c| c.0).collect();
    for p in PassFamily::ALL {
        assert!(named.contains(&p.name()), "pass family `{}`", p.name());
    }
    for f in Fallback::ALL {
        assert!(named.contains(&f.name()), "fallback `{}`", f.name());
    }
}

#[test]
fn leaving_each_rule_out_changes_a_run_it_is_meant_for() {
    for (rule, backend, family, seed) in CHANGES {
        let full = run(family, seed, backend, Config::default());
        let off = run(family, seed, backend, without(rule));
        assert_ne!(
            key(&full),
            key(&off),
            "leaving `{rule}` out changed nothing on random-{}-{seed} ({backend})",
            family.name()
        );
    }
}

#[test]
fn leaving_a_rule_out_where_it_never_fires_changes_nothing() {
    // On the ideal backend nothing slips: the tilted retry never fires, and without it every
    // run is the full planner's.
    for seed in [610265, 610012] {
        let full = run(Family::Mixed, seed, Backend::Ideal, Config::default());
        assert_eq!(
            full.found_by.fallbacks.get(&Fallback::TiltedRetry),
            Some(&0)
        );
        let off = run(Family::Mixed, seed, Backend::Ideal, without("tilted-retry"));
        assert_eq!(key(&full), key(&off), "random-mixed-{seed}");
    }
}
