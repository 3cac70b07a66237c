//! Every named rule of the planner does something where it is meant to: for each pass family
//! and each fallback, a world on which leaving it out changes the
//! run (its status, coverage, primitives or `W3`), and a world on which a rule that never fires
//! there leaves the run as it was. A rule whose switch were disconnected, or whose work were
//! dead, fails here.

use pullsense::config::Config;
use pullsense::eval::{Backend, RunRecord, RunSettings, Strategy, run_world};
use pullsense::planner::{Fallback, PassFamily};
use pullsense::world::{Family, World, generate};

/// (rule, backend, mixed-family world seed): leaving the rule out changes this run.
const CHANGES: [(&str, Backend, u64); 12] = [
    ("theorem1", Backend::Ideal, 610265),
    ("lid-to-middle", Backend::Ideal, 610133),
    ("above-chord", Backend::Ideal, 610498),
    ("fan", Backend::Ideal, 610012),
    ("pivot", Backend::Ideal, 610012),
    ("graze", Backend::Ideal, 610227),
    ("reinsert", Backend::Physics, 610033),
    ("felt-graze", Backend::Physics, 610006),
    ("flush-close", Backend::Ideal, 610132),
    ("end-traces", Backend::Ideal, 610455),
    ("tilted-retry", Backend::Physics, 610052),
    ("wall-hug", Backend::Ideal, 610138),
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

fn run(seed: u64, backend: Backend, config: Config) -> RunRecord {
    let w = World::from_file(&generate(seed, Family::Mixed)).unwrap();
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
    for (rule, backend, seed) in CHANGES {
        let full = run(seed, backend, Config::default());
        let off = run(seed, backend, without(rule));
        assert_ne!(
            key(&full),
            key(&off),
            "leaving `{rule}` out changed nothing on random-mixed-{seed} ({backend})"
        );
    }
}

#[test]
fn leaving_a_rule_out_where_it_never_fires_changes_nothing() {
    // On the ideal backend nothing slips: the tilted retry never fires, and without it every
    // run is the full planner's.
    for seed in [610265, 610012] {
        let full = run(seed, Backend::Ideal, Config::default());
        assert_eq!(
            full.found_by.fallbacks.get(&Fallback::TiltedRetry),
            Some(&0)
        );
        let off = run(seed, Backend::Ideal, without("tilted-retry"));
        assert_eq!(key(&full), key(&off), "random-mixed-{seed}");
    }
}
