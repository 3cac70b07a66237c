//! `pullsense sweep`: a grid of strategies × sensor profiles × drives × friction settings × leans
//! × reference torques over a set of worlds, as CSV and pictures, with the recommended band per setting.

use super::batch_cmd::{Execution, execute, report_failures, write_summary_json};
use super::io::bad;
use super::overrides::ResumeArgs;
use super::results_file::read_complete;
use super::shard_flag::ShardFlag;
use super::sweep_grid::{GridArgs, grid};
use super::sweep_report::{Pictures, report};
use super::world_spec;
use clap::Args;
use pullsense::batch::{BatchJob, BatchTag, ResultsKind, Shard, sweep_rows};
use pullsense::config::{Config, Sensing};
use pullsense::eval::{Backend, RunSettings, Strategy};
use std::path::PathBuf;
use std::sync::Arc;

#[derive(Debug, Args)]
#[command(after_help = "Examples:
  pullsense sweep --mu-s 0.3,0.6,0.9 --mu-ratio 0.8 --tau0 0.1,0.2,0.3,0.5 --worlds random:12 -o tau.csv --plot tau.svg
  pullsense sweep --mu-s 0.2:1.0:5 --tau0 0.3 --strategy pulling,pushing,naive --worlds random:20 -o thesis.csv --friction-plot thesis.svg
  pullsense sweep --mu-s 0.2:1.2:6 --tau0 0.3 --lean 20,35,50,65 --strategy pulling,pushing --worlds random:5 -o jam.csv --jam-map jam.svg")]
pub struct SweepArgs {
    #[command(flatten)]
    grid: GridArgs,
    /// Worlds: files, globs, directories, or random:N[:family][@seed].
    #[arg(long, num_args = 1.., required = true, value_name = "SPEC")]
    worlds: Vec<String>,
    /// Probe backend: ideal or physics.
    #[arg(long, default_value = "physics")]
    backend: Backend,
    /// Worker threads; default: all cores.
    #[arg(short = 'j', long, default_value_t = 0)]
    threads: usize,
    /// Seed of the sensor noise.
    #[arg(long, default_value_t = 0)]
    seed: u64,
    /// CSV output, one row per grid point. The runs go to the same path with `.runs.jsonl`
    /// unless `--runs` says otherwise. Not with `--shard` (a shard writes only its runs).
    #[arg(
        short,
        long,
        value_name = "FILE",
        required_unless_present = "shard",
        conflicts_with = "shard"
    )]
    out: Option<PathBuf>,
    /// Also write the rows and the recommended bands as JSON.
    #[arg(long, value_name = "FILE", conflicts_with = "shard")]
    summary_json: Option<PathBuf>,
    /// Draw success and time against tau0 as SVG (one line per strategy, friction setting, drive
    /// and lean).
    #[arg(long, value_name = "FILE", conflicts_with = "shard")]
    plot: Option<PathBuf>,
    /// Draw success (with its 95% interval) and mean coverage against mu_s as SVG, one line per
    /// strategy (and per drive, lean and tau0 when the sweep has several): the thesis picture.
    #[arg(long, value_name = "FILE", conflicts_with = "shard")]
    friction_plot: Option<PathBuf>,
    /// Draw the jam map as SVG: for pushing and pulling side by side (one row of panels per
    /// drive), success (colour) and jams per run (number) over lean and mu_s, pooled over mu_k
    /// and tau0, with the quasi-static boundary mu = cot(lean) of a pushed probe.
    #[arg(long, value_name = "FILE", conflicts_with = "shard")]
    jam_map: Option<PathBuf>,
    /// Draw stick-slip cycles per run against mu_s − mu_k as SVG, one line per strategy and
    /// drive (pooled over the other axes).
    #[arg(long, value_name = "FILE", conflicts_with = "shard")]
    stick_slip_plot: Option<PathBuf>,
    /// The runs file (one JSON record per run); required with `--shard`.
    #[arg(long, value_name = "FILE")]
    runs: Option<PathBuf>,
    /// Run nothing: take every run from this results file (the `merge` of the shards of this
    /// same sweep: the same grid, worlds and settings) and write the CSV, pictures and bands.
    #[arg(long, value_name = "FILE", conflicts_with_all = ["shard", "runs", "resume", "overwrite"])]
    from_runs: Option<PathBuf>,
    /// `--resume` / `--overwrite` act on the runs file.
    #[command(flatten)]
    resume: ResumeArgs,
    #[command(flatten)]
    shard: ShardFlag,
}

/// The sweep of `args` over `config`, with `sensings` as its sensor-profile axis (empty: the
/// config's own sensor fields).
pub fn run(args: SweepArgs, config: &Config, sensings: &[Sensing]) -> anyhow::Result<i32> {
    let grid = grid(&args.grid, config, sensings)?;
    if args.jam_map.is_some() && grid.points.iter().all(|g| g.strategy == Strategy::NAIVE) {
        return Err(bad(
            "command line: --jam-map: the grid has no pushing or pulling strategy",
        ));
    }
    let points = &grid.points;
    let worlds: Vec<Arc<_>> = world_spec::expand(&args.worlds)?
        .into_iter()
        .map(Arc::new)
        .collect();
    let n = worlds.len() as u64;
    let grid_settings: Vec<RunSettings> = points
        .iter()
        .zip(&grid.configs)
        .map(|(g, c)| RunSettings {
            backend: args.backend,
            strategy: g.strategy,
            config: c.clone(),
            seed: args.seed,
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
                "  note: the ideal backend has no friction, no torque law and no drive; grid points that differ only in those give the same runs"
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
                kind: ResultsKind::Sweep,
                labels: &[],
                worlds: n,
                world_specs: &args.worlds,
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
    let rows = sweep_rows(points, n, &records, &config.success);
    let pictures = Pictures {
        plot: args.plot.clone(),
        friction_plot: args.friction_plot.clone(),
        jam_map: args.jam_map.clone(),
        stick_slip: args.stick_slip_plot.clone(),
        title: pullsense::render::plot_title(
            "pullsense sweep",
            &rows,
            &args.worlds.join(" "),
            args.backend.name(),
            &config.success,
        ),
    };
    report(&rows, out, &pictures)?;
    let verdicts = pullsense::batch::paired_bands(points, n, &records, &config.success, 0.05);
    if !verdicts.is_empty() {
        println!(
            "paired verdict per setting (the tau0 values not significantly worse than the best on the same worlds: success by exact McNemar, then robot time by Wilcoxon signed-rank; Holm, alpha 0.05; `pullsense tune` races these tests):"
        );
        for v in &verdicts {
            println!("  {}", v.race.advice("tau0", "N·m", &v.setting));
        }
    }
    if let Some(path) = &args.summary_json {
        let bands = pullsense::batch::recommend_bands(&rows);
        let summary = serde_json::json!({ "rows": rows, "bands": bands });
        write_summary_json(path, &summary, &config.success, &records)?;
    }
    println!("  {:.1} s wall", t0.elapsed().as_secs_f64());
    Ok(if report_failures(&records) { 1 } else { 0 })
}
