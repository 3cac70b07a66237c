//! Whole explorations and batch throughput.
//!
//! - `explore/ideal/*`: the pulling planner on the ideal backend, exploration only (no oracle,
//!   no scoring), on two hand-made worlds.
//! - `explore/physics/*`: the same on the rapier rig (rig construction included).
//! - `batch/threads/N`: a batch of 64 generated `pits` worlds on the ideal backend through
//!   `run_batch` (exploration + oracle + scoring per run) on 1 and on 2 threads; parallel
//!   efficiency = time(1) / (2 · time(2)).

use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use pullsense::batch::{BatchJob, RandomSpec, random_worlds, run_batch};
use pullsense::config::Config;
use pullsense::eval::{Backend, RunSettings};
use pullsense::ideal::IdealProbe;
use pullsense::planner::explore;
use pullsense::sim::Rig;
use pullsense::world::{Family, World};
use std::hint::black_box;
use std::path::Path;
use std::sync::Arc;
use std::time::Duration;

fn hand_made(name: &str) -> World {
    let path = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("worlds")
        .join(format!("{name}.toml"));
    World::from_toml_bytes(&std::fs::read(&path).unwrap(), &path.display().to_string()).unwrap()
}

fn lids(w: &World) -> Vec<(pullsense::geometry::Vec2, pullsense::geometry::Vec2)> {
    w.lids().iter().map(|&l| w.lid_points(l)).collect()
}

fn exploration(c: &mut Criterion) {
    let cfg = Config::default();
    let mut g = c.benchmark_group("explore/ideal");
    g.throughput(Throughput::Elements(1));
    for name in ["fig17-pit", "round-bowl"] {
        let w = hand_made(name);
        let l = lids(&w);
        g.bench_function(name, |b| {
            b.iter(|| {
                let mut p = IdealProbe::new(&w, &cfg.rig).unwrap();
                black_box(explore(&mut p, &l, w.eps(), &cfg.planner))
            })
        });
    }
    g.finish();
    let mut g = c.benchmark_group("explore/physics");
    g.sample_size(10)
        .measurement_time(Duration::from_secs(20))
        .throughput(Throughput::Elements(1));
    for name in ["fig17-pit", "round-bowl"] {
        let w = hand_made(name);
        let l = lids(&w);
        g.bench_function(name, |b| {
            b.iter(|| {
                let mut rig = Rig::new(&w, &cfg.rig).unwrap();
                black_box(explore(&mut rig, &l, w.eps(), &cfg.planner))
            })
        });
    }
    g.finish();
}

fn batch(c: &mut Criterion) {
    let worlds = random_worlds(RandomSpec {
        count: 64,
        family: Family::Pits,
        seed: 0,
    });
    let settings = RunSettings {
        backend: Backend::Ideal,
        ..Default::default()
    };
    let jobs = BatchJob::for_worlds(worlds.into_iter().map(Arc::new), &settings);
    let mut g = c.benchmark_group("batch/threads");
    g.sample_size(10)
        .throughput(Throughput::Elements(jobs.len() as u64));
    for threads in [1, 2] {
        g.bench_function(threads.to_string(), |b| {
            b.iter(|| {
                run_batch(&jobs, threads, &|_| false, &|r| {
                    black_box(r);
                })
            })
        });
    }
    g.finish();
}

criterion_group!(benches, exploration, batch);
criterion_main!(benches);
