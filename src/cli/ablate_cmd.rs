//! `pullsense ablate`: the planner with each named rule left out in turn, on the same worlds as
//! the full planner; a table of what each rule carries.

use super::batch_cmd::{Execution, execute, report_failures, write_summary_json};
use super::io::write_text;
use super::overrides::{ResumeArgs, RunsArgs};
use super::world_spec;
use anyhow::Context;
use clap::Args;
use pullsense::batch::{BatchJob, ResultsKind, ablation_rows, variants};
use pullsense::config::Config;
use pullsense::eval::RunSettings;
use std::path::PathBuf;
use std::sync::Arc;

#[derive(Debug, Args)]
#[command(after_help = "Examples:
  pullsense ablate --worlds random:300 --backend ideal -o ablation.csv
  pullsense ablate --worlds random:30 -o ablation-physics.csv --summary-json ablation.json")]
pub struct AblateArgs {
    #[command(flatten)]
    runs: RunsArgs,
    /// The table as CSV; the runs go to OUT with the extension `.runs.jsonl` (resumable).
    #[arg(short, long, value_name = "FILE")]
    out: PathBuf,
    /// Also write the table as JSON.
    #[arg(long, value_name = "FILE")]
    summary_json: Option<PathBuf>,
    #[command(flatten)]
    resume: ResumeArgs,
}

pub fn run(args: AblateArgs, config: &Config) -> anyhow::Result<i32> {
    let config = args.runs.friction.apply(config)?;
    let worlds: Vec<Arc<_>> = world_spec::expand(&args.runs.worlds)?
        .into_iter()
        .map(Arc::new)
        .collect();
    let n = worlds.len() as u64;
    let variants = variants(&config.planner);
    let grid: Vec<RunSettings> = variants
        .iter()
        .map(|variant| {
            let mut c = config.clone();
            c.planner = variant.config.clone();
            RunSettings {
                backend: args.runs.plan.backend,
                strategy: args.runs.plan.strategy,
                config: c,
                seed: args.runs.seed,
            }
        })
        .collect();
    let jobs = BatchJob::for_grid(&grid, &worlds);
    let runs_path = args.out.with_extension("runs.jsonl");
    println!(
        "ablate: {} variants × {} worlds = {} runs ({} backend, {} strategy); runs → {}",
        variants.len(),
        n,
        jobs.len(),
        args.runs.plan.backend.name(),
        args.runs.plan.strategy.name(),
        runs_path.display()
    );
    let t0 = std::time::Instant::now();
    let labels: Vec<String> = variants.iter().map(|v| v.name.clone()).collect();
    let records = execute(Execution {
        jobs: &jobs,
        threads: args.runs.threads,
        out: &runs_path,
        existing: args.resume.existing(),
        kind: ResultsKind::Ablate,
        labels: &labels,
        worlds: n,
        world_specs: &args.runs.worlds,
    })?;
    let rows = ablation_rows(&variants, n, &records, &config.success);
    let mut w = csv::Writer::from_writer(Vec::new());
    for r in &rows {
        w.serialize(pullsense::eval::with_record_digits(r))?;
    }
    write_text(
        &args.out,
        &String::from_utf8(w.into_inner().context("writing CSV")?)?,
    )?;
    println!(
        "| left out | success (95% Wilson) | Δ success | coverage | Δ coverage | false W3 (mm) | sim s per run | runs as full | fired in full |"
    );
    println!("|---|---|---|---|---|---|---|---|---|");
    for r in &rows {
        println!(
            "| {} | {}/{} = {:.1}% ({:.1}–{:.1}%) | {:+.1} | {:.4} | {:+.4} | {:.2} | {:.1} | {}/{} | {} |",
            if r.variant == "full" {
                "nothing (full planner)"
            } else {
                r.variant.trim_start_matches('-')
            },
            r.successes,
            r.runs,
            100.0 * r.success_rate,
            100.0 * r.success_lo,
            100.0 * r.success_hi,
            100.0 * r.success_delta,
            r.coverage_mean,
            r.coverage_delta,
            1e3 * r.false_w3_mean_m,
            r.sim_time_mean_s,
            r.same_as_full,
            r.runs,
            if r.variant == "full" {
                "–".to_string()
            } else {
                r.fired_in_full.to_string()
            }
        );
    }
    let idle: Vec<&str> = rows
        .iter()
        .skip(1)
        .filter(|r| r.same_as_full == r.runs)
        .map(|r| r.variant.trim_start_matches('-'))
        .collect();
    if idle.is_empty() {
        println!("every rule changes some run on these worlds");
    } else {
        println!(
            "changed no run on these worlds (candidates for removal): {}",
            idle.join(", ")
        );
    }
    println!("  wrote {}", args.out.display());
    if let Some(path) = &args.summary_json {
        write_summary_json(path, &rows, &config.success, &records)?;
    }
    println!("  {:.1} s wall", t0.elapsed().as_secs_f64());
    Ok(if report_failures(&records) { 1 } else { 0 })
}
