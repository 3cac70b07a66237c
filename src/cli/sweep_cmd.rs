//! `pullsense sweep`: a grid of friction settings × reference torques over a set of worlds, as
//! CSV and a plot, with the recommended `tau0` band per friction setting.

use super::batch_cmd::{Execution, execute, report_failures};
use super::io::{bad, write_text};
use super::overrides::{ResumeArgs, flag_names, set};
use super::results_file::read_complete;
use super::shard_flag::ShardFlag;
use super::world_spec;
use anyhow::Context;
use clap::Args;
use pullsense::batch::{
    BatchJob, BatchTag, GridPoint, Shard, parse_list, recommend_bands, round_sig, sweep_rows,
};
use pullsense::config::Config;
use pullsense::eval::{Backend, RunSettings, Strategy};
use pullsense::render::render_sweep;
use std::path::PathBuf;
use std::sync::Arc;

#[derive(Debug, Args)]
pub struct SweepArgs {
    /// Static friction values: a,b,c or START:STOP:N.
    #[arg(long, value_name = "LIST")]
    mu_s: String,
    /// Kinetic friction values (pairs with mu_k > mu_s are skipped).
    #[arg(long, value_name = "LIST", conflicts_with = "mu_ratio")]
    mu_k: Option<String>,
    /// mu_k = R · mu_s (default: the config's mu_k / mu_s).
    #[arg(long, value_name = "R")]
    mu_ratio: Option<f64>,
    /// Reference torques, N·m: a,b,c or START:STOP:N.
    #[arg(long, value_name = "LIST")]
    tau0: String,
    /// Worlds: files, globs, directories, or random:N[:family][@seed].
    #[arg(long, num_args = 1.., required = true, value_name = "SPEC")]
    worlds: Vec<String>,
    /// Probe backend: ideal or physics.
    #[arg(long, default_value = "physics")]
    backend: Backend,
    /// Planners, comma-separated: pulling, pushing, naive (each is a dimension of the grid).
    #[arg(long, default_value = "pulling", value_delimiter = ',')]
    strategy: Vec<Strategy>,
    /// Worker threads; default: all cores.
    #[arg(long, default_value_t = 0)]
    threads: usize,
    /// Seed of the sensor noise.
    #[arg(long, default_value_t = 0)]
    seed: u64,
    /// CSV output, one row per grid point. The runs go to the same path with `.runs.jsonl`
    /// unless `--runs` says otherwise. Not with `--shard` (a shard writes only its runs).
    #[arg(
        long,
        value_name = "FILE",
        required_unless_present = "shard",
        conflicts_with = "shard"
    )]
    out: Option<PathBuf>,
    /// Draw success and time against tau0 as SVG.
    #[arg(long, value_name = "FILE", conflicts_with = "shard")]
    plot: Option<PathBuf>,
    /// The runs file (one JSON record per run); required with `--shard`.
    #[arg(long, value_name = "FILE")]
    runs: Option<PathBuf>,
    /// Run nothing: take every run from this results file (the `merge` of the shards of this
    /// same sweep: the same grid, worlds and settings) and write the CSV, plot and bands.
    #[arg(long, value_name = "FILE", conflicts_with_all = ["shard", "runs", "resume", "overwrite"])]
    from_runs: Option<PathBuf>,
    /// `--resume` / `--overwrite` act on the runs file.
    #[command(flatten)]
    resume: ResumeArgs,
    #[command(flatten)]
    shard: ShardFlag,
}

fn list(flag: &str, text: &str) -> anyhow::Result<Vec<f64>> {
    parse_list(text).map_err(|e| bad(format!("command line: {flag}: {e}")))
}

/// The grid points, in order: friction settings outermost, then `tau0`.
fn grid(args: &SweepArgs, config: &Config) -> anyhow::Result<Vec<GridPoint>> {
    let mu_s = list("--mu-s", &args.mu_s)?;
    let tau0 = list("--tau0", &args.tau0)?;
    let mut friction: Vec<(f64, f64)> = Vec::new();
    match (&args.mu_k, args.mu_ratio) {
        (Some(k), _) => {
            let mu_k = list("--mu-k", k)?;
            for &s in &mu_s {
                for &k in &mu_k {
                    if k <= s {
                        friction.push((s, k));
                    }
                }
            }
            if friction.is_empty() {
                return Err(bad(
                    "command line: --mu-k: every value exceeds every --mu-s (rule: mu_k <= mu_s)",
                ));
            }
        }
        (None, r) => {
            let r = r.unwrap_or(if config.rig.mu_s > 0.0 {
                config.rig.mu_k / config.rig.mu_s
            } else {
                1.0
            });
            if !(0.0..=1.0).contains(&r) {
                return Err(bad(format!(
                    "command line: --mu-ratio: {r} is outside 0..=1 (rule: mu_k <= mu_s)"
                )));
            }
            friction.extend(mu_s.iter().map(|&s| (s, round_sig(s * r))));
        }
    }
    let mut points = Vec::new();
    let mut strategies = args.strategy.clone();
    strategies.dedup();
    for &strategy in &strategies {
        for &(s, k) in &friction {
            for &t in &tau0 {
                let mut c = config.clone();
                set(&mut c, Some(s), Some(k), Some(t));
                c.validate().map_err(|e| {
                    bad(format!(
                        "command line: grid point mu_s {s} mu_k {k} tau0 {t}: {}",
                        flag_names(&e)
                    ))
                })?;
                points.push(GridPoint {
                    strategy,
                    mu_s: s,
                    mu_k: k,
                    tau0: t,
                });
            }
        }
    }
    Ok(points)
}

pub fn run(args: SweepArgs, config: &Config) -> anyhow::Result<i32> {
    let points = grid(&args, config)?;
    let worlds: Vec<Arc<_>> = world_spec::expand(&args.worlds)?
        .into_iter()
        .map(Arc::new)
        .collect();
    let n = worlds.len() as u64;
    let grid_settings: Vec<RunSettings> = points
        .iter()
        .map(|g| {
            let mut c = config.clone();
            set(&mut c, Some(g.mu_s), Some(g.mu_k), Some(g.tau0));
            RunSettings {
                backend: args.backend,
                strategy: g.strategy,
                config: c,
                seed: args.seed,
            }
        })
        .collect();
    let jobs = BatchJob::for_grid(&grid_settings, &worlds);
    let shard = args.shard.resolve()?;
    let t0 = std::time::Instant::now();
    let head = format!(
        "sweep: {} grid points × {} worlds = {} runs ({} backend)",
        points.len(),
        n,
        jobs.len(),
        args.backend.name(),
    );
    let ideal_note = || {
        if args.backend == Backend::Ideal {
            println!(
                "  note: the ideal backend has no friction and no torque law; every grid point gives the same runs"
            );
        }
    };
    let records = if let Some(from) = &args.from_runs {
        println!("{head}; runs from {}", from.display());
        ideal_note();
        read_complete(from, &jobs, &BatchTag::of(&jobs, Shard::WHOLE))?
    } else {
        let runs_path = match (&args.runs, &args.out) {
            (Some(p), _) => p.clone(),
            (None, Some(out)) if shard == Shard::WHOLE => out.with_extension("runs.jsonl"),
            _ => {
                return Err(bad(
                    "command line: --shard needs --runs FILE (each shard writes its own runs file)",
                ));
            }
        };
        if shard == Shard::WHOLE {
            println!("{head}; runs → {}", runs_path.display());
        } else {
            println!(
                "{head}; shard {shard}: {} of them → {}",
                jobs.iter().filter(|j| shard.holds(j.index)).count(),
                runs_path.display()
            );
        }
        ideal_note();
        let records = execute(
            Execution {
                jobs: &jobs,
                threads: args.threads,
                out: &runs_path,
                existing: args.resume.existing(),
            }
            .shard(shard),
        )?;
        if shard != Shard::WHOLE {
            println!(
                "  shard {shard} done: {} runs in {:.1} s wall; `pullsense merge` the {} shards' runs files, then `pullsense sweep` with these grid flags and --from-runs MERGED",
                records.len(),
                t0.elapsed().as_secs_f64(),
                shard.n()
            );
            return Ok(if report_failures(&records) { 1 } else { 0 });
        }
        records
    };
    let out = args
        .out
        .as_ref()
        .ok_or_else(|| bad("command line: --out FILE is required"))?;
    let rows = sweep_rows(&points, n, &records, &config.success);
    let mut w = csv::Writer::from_writer(Vec::new());
    for r in &rows {
        w.serialize(r)?;
    }
    let text = String::from_utf8(w.into_inner().context("writing CSV")?)?;
    write_text(out, &text)?;
    println!(
        "{:>8} {:>6} {:>6} {:>7} {:>6} {:>17} {:>8} {:>8} {:>9} {:>7} {:>7} {:>9}",
        "strategy",
        "mu_s",
        "mu_k",
        "tau0",
        "runs",
        "success (95% CI)",
        "cov",
        "cov p5",
        "slide mm",
        "jams",
        "st-sl",
        "sim s"
    );
    for r in &rows {
        println!(
            "{:>8} {:>6} {:>6} {:>7} {:>6} {:>5.1}% ({:>3.0}–{:>3.0}%) {:>8.3} {:>8.3} {:>9.2} {:>7.2} {:>7.2} {:>9.1}",
            r.strategy,
            r.mu_s,
            r.mu_k,
            r.tau0,
            r.runs,
            100.0 * r.success_rate,
            100.0 * r.success_lo,
            100.0 * r.success_hi,
            r.coverage_mean,
            r.coverage_p5,
            1e3 * r.pushing_slide_mean_m,
            r.jams_mean,
            r.stick_slip_mean,
            r.sim_time_mean_s
        );
    }
    println!(
        "recommended tau0 (success within 2 points of the best; fastest = least sim time per run):"
    );
    for b in recommend_bands(&rows) {
        let within: Vec<String> = b.tau0_within.iter().map(|t| format!("{t}")).collect();
        println!(
            "  {} mu_s {} mu_k {}: best {:.1}%; tau0 in {{{}}}; fastest {} N·m ({:.1} s sim per run)",
            b.strategy,
            b.mu_s,
            b.mu_k,
            100.0 * b.best_rate,
            within.join(", "),
            b.fastest_tau0,
            b.fastest_sim_time_s
        );
    }
    println!("  wrote {}", out.display());
    if let Some(path) = &args.plot {
        let title = format!(
            "pullsense sweep: {} worlds, {} backend",
            n,
            args.backend.name(),
        );
        let svg = render_sweep(&rows, &title).map_err(anyhow::Error::msg)?;
        write_text(path, &svg)?;
        println!("  wrote {}", path.display());
    }
    println!("  {:.1} s wall", t0.elapsed().as_secs_f64());
    Ok(if report_failures(&records) { 1 } else { 0 })
}
