//! A strategy of your own, benchmarked by the same bench: register a [`Planner`] and run it
//! through `batch` beside the pulling planner, on the same worlds, with the paired verdict.
//!
//! ```sh
//! cargo run --release --example raster                                   # 20 development worlds, physics
//! cargo run --release --example raster -- --worlds random:50:pits@600000 --backend ideal
//! cargo run --release --example raster -- --out raster.jsonl              # keep the records too
//! ```
//!
//! It prints each strategy's summary (the table `pullsense batch` prints) and the comparison
//! of raster against pulling (`pullsense compare`'s statistics: exact McNemar on success, a
//! paired bootstrap on coverage and time).

mod raster;

use pullsense::batch::{
    BatchJob, BatchTag, CompareConfig, Provenance, RandomSpec, ResultsHeader, ResultsKind, Shard,
    Summary, compare, random_worlds, results_text, run_all,
};
use pullsense::config::Config;
use pullsense::eval::{Backend, RunSettings, Strategy, register};
use std::sync::Arc;

fn arg(args: &[String], flag: &str) -> Option<String> {
    args.iter()
        .position(|a| a == flag)
        .and_then(|i| args.get(i + 1).cloned())
}

fn main() -> Result<(), String> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let spec = arg(&args, "--worlds").unwrap_or_else(|| "random:20@600000".into());
    let backend: Backend = arg(&args, "--backend")
        .unwrap_or_else(|| "physics".into())
        .parse()?;
    let threads: usize =
        arg(&args, "-j").map_or(Ok(0), |t| t.parse().map_err(|e| format!("-j: {e}")))?;
    let raster = register(Arc::new(raster::Raster::default()))?;
    let worlds: Vec<_> =
        random_worlds(RandomSpec::parse(&spec).ok_or("--worlds takes random:N[:family][@seed]")??)
            .into_iter()
            .map(Arc::new)
            .collect();
    let config = Config::default();
    let mut by_strategy = Vec::new();
    let grid: Vec<RunSettings> = [raster, Strategy::PULLING]
        .into_iter()
        .map(|strategy| RunSettings {
            backend,
            strategy,
            config: config.clone(),
            seed: 0,
        })
        .collect();
    for settings in &grid {
        let strategy = settings.strategy;
        let jobs = BatchJob::for_worlds(worlds.iter().cloned(), settings);
        let t0 = std::time::Instant::now();
        let records = run_all(&jobs, threads)?;
        let runs: Vec<_> = records.iter().map(|r| r.run.clone()).collect();
        println!(
            "{strategy} on {spec} ({} backend), {:.1} s wall:",
            backend.name(),
            t0.elapsed().as_secs_f64()
        );
        print!("{}", Summary::of(&runs, &config.success));
        by_strategy.push(records);
    }
    if let Some(path) = arg(&args, "--out") {
        // One results file of the two strategies over the same worlds, with its header.
        let jobs = BatchJob::for_grid(&grid, &worlds);
        let n = worlds.len() as u64;
        let labels = vec!["raster".to_string(), "pulling".to_string()];
        let how = Provenance::of_this_process(std::slice::from_ref(&spec), threads);
        let header = ResultsHeader::of(ResultsKind::Sweep, &jobs, n, &labels, Shard::WHOLE, &how);
        let tag = BatchTag::of(&jobs, Shard::WHOLE);
        let all: Vec<_> = by_strategy
            .iter()
            .enumerate()
            .flat_map(|(g, records)| {
                records.iter().cloned().map(move |mut r| {
                    r.index += g as u64 * n;
                    r
                })
            })
            .map(|mut r| {
                r.batch = Some(tag.clone());
                r
            })
            .collect();
        std::fs::write(&path, results_text(Some(&header), &all))
            .map_err(|e| format!("{path}: {e}"))?;
        println!("wrote {path}");
    }
    let c = compare(
        &by_strategy[1],
        &by_strategy[0],
        &config.success,
        &CompareConfig::default(),
    )?;
    println!(
        "raster against pulling, paired on the same {} worlds: success {} vs {} (exact McNemar p = {:.4}); {}",
        c.pairs,
        c.success.new,
        c.success.base,
        c.success.p_value,
        if c.failed() {
            "raster is significantly worse"
        } else {
            "raster is not significantly worse"
        }
    );
    Ok(())
}
