//! A user's strategy through the library: registered once, it runs on either backend, is scored
//! by the oracle, batched, compared and replayed like a built-in; the bench counts its
//! primitives itself; the command line names only the strategies it has.

mod common;

#[path = "../examples/raster/raster.rs"]
mod raster;

use pullsense::batch::{BatchJob, CompareConfig, RandomSpec, compare, random_worlds, run_all};
use pullsense::config::Config;
use pullsense::eval::{
    Backend, RunSettings, RunStatus, Strategy, register, registered, run_world, run_world_recorded,
};
use pullsense::planner::{Exploration, Planner, Setup};
use pullsense::probe::Probe;
use pullsense::replay::RecordConfig;
use std::sync::Arc;

fn worlds(n: u64) -> Vec<Arc<pullsense::world::World>> {
    random_worlds(
        RandomSpec::parse(&format!("random:{n}:pits@700"))
            .unwrap()
            .unwrap(),
    )
    .into_iter()
    .map(Arc::new)
    .collect()
}

fn settings(strategy: Strategy, backend: Backend) -> RunSettings {
    RunSettings {
        backend,
        strategy,
        config: Config::default(),
        seed: 0,
    }
}

#[test]
fn a_registered_strategy_is_batched_scored_and_compared_like_a_built_in() {
    let raster = register(Arc::new(raster::Raster::default())).unwrap();
    assert!(registered().contains(&raster));
    let ws = worlds(3);
    let jobs = BatchJob::for_worlds(ws.iter().cloned(), &settings(raster, Backend::Ideal));
    let one = run_all(&jobs, 1).unwrap();
    let two = run_all(&jobs, 2).unwrap();
    let strip = |v: &[pullsense::batch::BatchRecord]| {
        v.iter()
            .map(|r| {
                let mut r = r.clone();
                r.run.wall_time_s = 0.0;
                r
            })
            .collect::<Vec<_>>()
    };
    assert_eq!(
        strip(&one),
        strip(&two),
        "same records whatever the thread count"
    );
    for r in &one {
        assert_eq!(r.run.strategy, raster);
        assert_eq!(r.run.status, RunStatus::Complete, "{:?}", r.run.error);
        // The bench counted what the strategy did; the oracle scored what it found.
        assert!(r.run.insertions > 20 && r.run.primitives >= r.run.insertions);
        assert!(r.run.time_by_primitive.insert_s > 0.0);
        assert!(r.run.metrics.coverage > 0.5, "{}", r.run.metrics.coverage);
        assert_eq!(
            r.run.metrics.w3_length_m, 0.0,
            "raster claims nothing never touchable"
        );
    }
    let pulling = run_all(
        &BatchJob::for_worlds(
            ws.iter().cloned(),
            &settings(Strategy::PULLING, Backend::Ideal),
        ),
        0,
    )
    .unwrap();
    let c = compare(
        &pulling,
        &one,
        &Config::default().success,
        &CompareConfig::default(),
    )
    .unwrap();
    assert_eq!(c.pairs, 3);
}

#[test]
fn a_registered_strategy_runs_on_the_physics_rig_and_replays() {
    // The same settings as the other test's: the registry holds one planner per name.
    let raster = register(Arc::new(raster::Raster::default())).unwrap();
    let w = &worlds(1)[0];
    let s = settings(raster, Backend::Physics);
    let out = run_world(w, &s);
    assert_eq!(
        out.record.status,
        RunStatus::Complete,
        "{:?}",
        out.record.error
    );
    assert!(out.record.steps > 1000 && out.record.metrics.coverage > 0.3);
    let (again, recording) = run_world_recorded(w, &s, &RecordConfig::default());
    let mut a = out.record.clone();
    let mut b = again.record.clone();
    (a.wall_time_s, b.wall_time_s) = (0.0, 0.0);
    assert_eq!(a, b, "a recorded rerun gives the same record");
    assert!(recording.is_some());
}

/// Moves nothing and gives up: what the record says of a strategy that found nothing.
struct Nothing;
impl Planner for Nothing {
    fn name(&self) -> &str {
        "nothing-for-test"
    }
    fn explore(&self, probe: &mut dyn Probe, setup: &Setup<'_>) -> Exploration {
        let mut out = Exploration::empty();
        assert!(setup.eps > 0.0 && !setup.lids.is_empty());
        assert_eq!(probe.arm().probe_m, setup.arm.probe_m);
        out.stop_short(pullsense::planner::Reason::BudgetAreas);
        out
    }
}

#[test]
fn an_unregistered_name_is_a_record_with_its_reason_and_the_cli_refuses_it() {
    let w = &worlds(1)[0];
    let out = run_world(
        w,
        &settings(Strategy::named("never-registered"), Backend::Ideal),
    );
    assert_eq!(out.record.status, RunStatus::Error);
    assert_eq!(
        out.record.reason.map(|r| r.name()),
        Some("unknown-strategy")
    );
    assert!(
        out.record
            .error
            .unwrap()
            .contains("pulling, pushing, naive")
    );
    let s = register(Arc::new(Nothing)).unwrap();
    let out = run_world(w, &settings(s, Backend::Ideal));
    assert_eq!(out.record.status, RunStatus::Incomplete);
    assert_eq!(out.record.metrics.coverage, 0.0);
    let o = common::pullsense(&[
        "run",
        "worlds/v-groove.toml",
        "--strategy",
        "raster",
        "--backend",
        "ideal",
    ]);
    assert_eq!(o.status.code(), Some(2));
    assert!(common::text(&o.stderr).contains("unknown strategy `raster`"));
}
