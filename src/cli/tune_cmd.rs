//! `pullsense tune`: race candidate values of one parameter per friction setting over blocks
//! of worlds, dropping the ones significantly worse than the best on the same worlds (the
//! parameters are `tune_param`; the tables and pictures `tune_report`).

use super::batch_cmd::{Execution, execute, report_failures};
use super::io::{bad, write_text};
use super::overrides::{PlanArgs, ResumeArgs, flag_names};
use super::results_file::Existing;
use super::shard_flag::ShardFlag;
use super::sweep_grid::friction_pairs;
use super::tune_param::{TuneParam, three_digits};
use super::tune_report::{Pictures, RaceOutcome, Versus, print_race, run_at};
use super::world_spec;
use clap::Args;
use pullsense::batch::{
    BatchJob, BatchRecord, Margins, Outcome, Race, RaceRules, ResultsKind, parse_list, round_sig,
};
use pullsense::config::Config;
use pullsense::eval::RunSettings;
use std::path::PathBuf;
use std::sync::Arc;

#[derive(Debug, Args)]
#[command(after_help = "Examples:
  pullsense tune --param tau0 --candidates 0.05:0.8:6 --mu-s 0.3,0.6,0.9 --mu-ratio 0.8 --worlds random:60@600000 -o tau0.json --race-plot race.svg
  pullsense tune --param lean --candidates 20,30,40,50 --worlds random:40@600000 --block 8 --budget 600 -o lean.json")]
pub struct TuneArgs {
    /// The parameter raced.
    #[arg(long, value_enum)]
    param: TuneParam,
    /// Its candidate values (in the parameter's unit): a,b,c or START:STOP:N (whose values are
    /// rounded to 3 significant digits).
    #[arg(long, value_name = "LIST")]
    candidates: String,
    /// Static friction values, one race each: a,b,c or START:STOP:N (default: the config's).
    #[arg(long, value_name = "LIST")]
    mu_s: Option<String>,
    /// Kinetic friction values (pairs with mu_k > mu_s are skipped).
    #[arg(long, value_name = "LIST", conflicts_with = "mu_ratio")]
    mu_k: Option<String>,
    /// mu_k = R · mu_s (default: the config's mu_k / mu_s).
    #[arg(long, value_name = "R")]
    mu_ratio: Option<f64>,
    /// Worlds, in the order the race meets them: files, globs, directories, or
    /// random:N[:family][@seed].
    #[arg(long, num_args = 1.., required = true, value_name = "SPEC")]
    worlds: Vec<String>,
    #[command(flatten)]
    plan: PlanArgs,
    /// Worlds per block: every surviving candidate runs the next block, then the round drops
    /// the significantly worse.
    #[arg(long, default_value_t = 10)]
    block: usize,
    /// Worlds every candidate runs before the first elimination (default: two blocks).
    #[arg(long)]
    min_worlds: Option<usize>,
    /// Family-wise error rate of each round's eliminations (Holm over the challengers).
    #[arg(long, default_value_t = 0.05)]
    alpha: f64,
    /// Stop a race once every survivor is shown no worse than the best by more than S of success
    /// (a fraction: 0.1 = 10 points; Bonett-Price bound on the paired difference) and a factor
    /// 1 + T of robot time (bootstrap bound on the paired ratio), each one-sided at `--alpha`;
    /// `none` races to the last world.
    #[arg(long, value_name = "S,T|none", default_value = "0.1,0.1")]
    margin: String,
    /// Most runs in all (every race together); a block that would pass it is not started.
    #[arg(long, value_name = "RUNS")]
    budget: Option<u64>,
    /// No race: every candidate runs every world, then the same tests once (the full grid the
    /// race saves runs against; it shares the runs file, so `--grid --resume` after a race flies
    /// only the runs the race did not; `--block` is then ignored).
    #[arg(long, conflicts_with_all = ["min_worlds", "budget"])]
    grid: bool,
    /// The outcome as JSON: per friction setting the band, every candidate's standing and the
    /// rounds. The runs go to OUT with the extension `.runs.jsonl` unless `--runs` says
    /// otherwise (resumable).
    #[arg(short, long, value_name = "FILE")]
    out: PathBuf,
    /// The runs file (one JSON record per run).
    #[arg(long, value_name = "FILE")]
    runs: Option<PathBuf>,
    /// Draw the race as SVG: per friction setting, each candidate's worlds run, and why it
    /// dropped.
    #[arg(long, value_name = "FILE")]
    race_plot: Option<PathBuf>,
    /// Draw the trade-off as SVG: per friction setting, success, robot time, shape error and
    /// areas registered per run against the candidate value, with 95% intervals (each candidate
    /// over the worlds it ran; with `--grid`, every world).
    #[arg(long, value_name = "FILE")]
    tradeoff_plot: Option<PathBuf>,
    /// Worker threads; default: all cores.
    #[arg(short = 'j', long, default_value_t = 0)]
    threads: usize,
    /// Seed of the sensor noise.
    #[arg(long, default_value_t = 0)]
    seed: u64,
    #[command(flatten)]
    resume: ResumeArgs,
    /// Race only the friction settings of shard K of N (the K-th, K+N-th, … of `--mu-s`'s
    /// settings; each race is independent of the others). Merge the shards' runs files with
    /// `pullsense merge`, then `tune --resume` on the merged file with no `--shard` writes every
    /// race's outcome without flying a run.
    #[command(flatten)]
    shard: ShardFlag,
}

pub fn run(args: TuneArgs, config: &Config) -> anyhow::Result<i32> {
    let stepped = args.candidates.contains(':');
    let values: Vec<f64> = parse_list(&args.candidates)
        .map_err(|e| bad(format!("command line: --candidates: {e}")))?
        .into_iter()
        .map(|v| {
            if stepped {
                three_digits(v)
            } else {
                round_sig(v)
            }
        })
        .collect();
    if values.len() < 2 {
        return Err(bad(
            "command line: --candidates: a race needs at least two values",
        ));
    }
    if args.block == 0 {
        return Err(bad("command line: --block: 0 worlds (rule: at least 1)"));
    }
    if !(args.alpha > 0.0 && args.alpha < 1.0) {
        return Err(bad(format!(
            "command line: --alpha: {} is outside 0 < alpha < 1",
            args.alpha
        )));
    }
    let margins = parse_margins(&args.margin)?;
    let mu_s = args
        .mu_s
        .clone()
        .unwrap_or_else(|| config.rig.mu_s.to_string());
    let all_friction = friction_pairs(&mu_s, args.mu_k.as_deref(), args.mu_ratio, config)?;
    let shard = args.shard.resolve()?;
    // The races of this shard, by their place among all the settings (which fixes the runs'
    // indices, so the shards' files merge into the unsharded one).
    let mine: Vec<usize> = (0..all_friction.len())
        .filter(|&f| shard.holds(f as u64))
        .collect();
    if mine.is_empty() {
        return Err(bad(format!(
            "command line: --shard {}/{}: there are only {} friction settings to race (rule: at most one shard per setting)",
            shard.k(),
            shard.n(),
            all_friction.len()
        )));
    }
    let friction = all_friction;
    let worlds: Vec<Arc<_>> = world_spec::expand(&args.worlds)?
        .into_iter()
        .map(Arc::new)
        .collect();
    let n = worlds.len();
    let mut grid = Vec::new();
    for &(s, k) in &friction {
        for &v in &values {
            let mut c = config.clone();
            super::overrides::set(&mut c, Some(s), Some(k), None);
            args.param.set(&mut c, v);
            c.validate().map_err(|e| {
                bad(format!(
                    "command line: --candidates: {} {v} at mu_s {s} mu_k {k}: {}",
                    args.param.name(),
                    flag_names(&e)
                ))
            })?;
            grid.push(RunSettings {
                backend: args.plan.backend,
                strategy: args.plan.strategy,
                config: c,
                seed: args.seed,
            });
        }
    }
    let jobs = BatchJob::for_grid(&grid, &worlds);
    let runs_path = args
        .runs
        .clone()
        .unwrap_or_else(|| args.out.with_extension("runs.jsonl"));
    let block = if args.grid { n.max(1) } else { args.block };
    let rules = RaceRules {
        alpha: args.alpha,
        min_worlds: if args.grid {
            n
        } else {
            args.min_worlds.unwrap_or(2 * args.block)
        },
        equivalence: if args.grid { None } else { margins },
    };
    println!(
        "tune: {} over {} candidates × {} friction settings, {} worlds {} (grid: {} runs; {} backend); runs → {}",
        args.param.name(),
        values.len(),
        friction.len(),
        n,
        if args.grid {
            "all at once, no race".to_string()
        } else {
            format!("in blocks of {block}")
        },
        jobs.len(),
        args.plan.backend.name(),
        runs_path.display()
    );
    let t0 = std::time::Instant::now();
    let c = values.len();
    let mut races: Vec<Race> = friction.iter().map(|_| Race::new(values.clone())).collect();
    let mut ended: Vec<Option<&'static str>> = (0..friction.len())
        .map(|f| (!mine.contains(&f)).then_some("another shard's"))
        .collect();
    // Runs this race needed (what the budget counts), and the jobs the runs file is to hold.
    let mut flown_runs = 0usize;
    let mut records: Vec<BatchRecord> = Vec::new();
    let mut existing = args.resume.existing();
    // Runs the file already holds (a resumed race, or the merged runs of its shards) are kept
    // whichever block they are in.
    let mut part: Vec<BatchJob> = Vec::new();
    if args.resume.resume && runs_path.exists() {
        println!(
            "  resuming {}: the runs it holds are not flown again",
            runs_path.display()
        );
        part = super::results_read::read_records(&runs_path)?
            .records
            .iter()
            .filter_map(|(_, r)| jobs.get(r.index as usize).filter(|j| j.index == r.index))
            .cloned()
            .collect();
    }
    let labels: Vec<String> = friction
        .iter()
        .flat_map(|&(s, k)| {
            values
                .iter()
                .map(move |v| format!("mu_s {s} mu_k {k} {} {v}", args.param.name()))
        })
        .collect();
    for start in (0..n).step_by(block) {
        let stop = (start + block).min(n);
        let mut block_jobs = Vec::new();
        for (f, race) in races.iter().enumerate() {
            if ended[f].is_some() {
                continue;
            }
            for cand in race.alive() {
                for w in start..stop {
                    block_jobs.push(jobs[(f * c + cand) * n + w].clone());
                }
            }
        }
        if block_jobs.is_empty() {
            break;
        }
        if let Some(budget) = args.budget
            && (flown_runs + block_jobs.len()) as u64 > budget
        {
            for e in ended.iter_mut().filter(|e| e.is_none()) {
                *e = Some("budget spent");
            }
            break;
        }
        flown_runs += block_jobs.len();
        part.extend(block_jobs);
        part.sort_by_key(|j| j.index);
        part.dedup_by_key(|j| j.index);
        records = execute(
            Execution {
                jobs: &jobs,
                threads: args.threads,
                out: &runs_path,
                existing,
                kind: ResultsKind::Tune,
                labels: &labels,
                worlds: n as u64,
                world_specs: &args.worlds,
            }
            .only(&part),
        )?;
        existing = Existing::Resume;
        let outcome = |i: usize| {
            let r = run_at(&records, i).expect("every flown job has its record");
            Outcome {
                success: r.succeeded(&config.success),
                sim_time_s: r.sim_time_s,
            }
        };
        for (f, race) in races.iter_mut().enumerate() {
            if ended[f].is_some() {
                continue;
            }
            let block: Vec<(usize, Vec<Outcome>)> = race
                .alive()
                .into_iter()
                .map(|cand| {
                    let o = (start..stop)
                        .map(|w| outcome((f * c + cand) * n + w))
                        .collect();
                    (cand, o)
                })
                .collect();
            let dropped = race.add_block(&block, &rules);
            let (s, k) = friction[f];
            let names: Vec<String> = dropped.iter().map(|&d| values[d].to_string()).collect();
            println!(
                "  mu_s {s} mu_k {k}: {} worlds, {} left{}",
                race.worlds(),
                race.alive().len(),
                if names.is_empty() {
                    String::new()
                } else {
                    format!("; dropped {}", names.join(", "))
                }
            );
            if race.alive().len() == 1 {
                ended[f] = Some("one left");
            } else if race.settled(&rules) {
                println!(
                    "  mu_s {s} mu_k {k}: the {} left are equivalent to the best within the margins; stopped",
                    race.alive().len()
                );
                ended[f] = Some("equivalent");
            }
        }
    }
    for e in ended.iter_mut().filter(|e| e.is_none()) {
        *e = Some("worlds exhausted");
    }
    if shard != pullsense::batch::Shard::WHOLE {
        println!(
            "  shard {}/{}: raced {} of {} friction settings; merge the shards' runs files and run `tune --resume` on the merged file without --shard for the outcome of all",
            shard.k(),
            shard.n(),
            mine.len(),
            friction.len()
        );
    }
    let outcomes: Vec<RaceOutcome> = races
        .iter()
        .zip(&friction)
        .zip(&ended)
        .enumerate()
        .filter(|(f, _)| mine.contains(f))
        .map(|(_, ((race, &(mu_s, mu_k)), ended))| {
            let best = race.best().map_or(f64::NAN, |b| values[b]);
            let standings = race.standings();
            let versus: Vec<Versus> = race
                .equivalences(&margins.unwrap_or_default(), rules.alpha)
                .into_iter()
                .map(|(cand, e)| Versus {
                    value: values[cand],
                    equivalence: e,
                })
                .collect();
            let advice = race.advice_settled(
                args.param.name(),
                args.param.unit(),
                &format!("mu_s {mu_s} / mu_k {mu_k}"),
                margins.as_ref().filter(|_| *ended == Some("equivalent")),
            );
            RaceOutcome {
                mu_s,
                mu_k,
                worlds: race.worlds(),
                runs: standings.iter().map(|s| s.runs as u64).sum(),
                best,
                band: race.alive().iter().map(|&a| values[a]).collect(),
                ended: ended.unwrap_or("worlds exhausted"),
                advice,
                standings,
                versus,
                rounds: race.rounds().to_vec(),
            }
        })
        .collect();
    for o in &outcomes {
        print_race(args.param, o);
    }
    let total: u64 = outcomes.iter().map(|o| o.runs).sum();
    let grid_runs = jobs.len() / friction.len() * mine.len();
    println!(
        "  {total} runs flown of the grid's {grid_runs} ({:.0}%); {:.1} s wall",
        100.0 * total as f64 / grid_runs.max(1) as f64,
        t0.elapsed().as_secs_f64()
    );
    let summary = serde_json::json!({
        "param": args.param,
        "unit": args.param.unit(),
        "candidates": values,
        "rules": rules,
        "block": block,
        "grid": args.grid,
        "criterion": "success first (exact McNemar against the best, Holm over each round's challengers), then robot time for those with no more successes (Wilcoxon signed-rank on paired simulated times, Holm)",
        "stop": match margins.filter(|_| !args.grid) {
            Some(_) => "one left, or every survivor no worse than the best by more than the margins (Bonett-Price upper bound of the paired success deficit; bootstrap upper bound of the paired robot-time ratio; each one-sided at alpha, intersection-union)",
            None => "one left, or the worlds exhausted",
        },
        "success": config.success.describe(),
        "runs": total,
        "grid_runs": grid_runs,
        "races": outcomes,
    });
    write_text(&args.out, &(serde_json::to_string_pretty(&summary)? + "\n"))?;
    println!("  wrote {}", args.out.display());
    let pictures = Pictures {
        race: args.race_plot.as_deref(),
        tradeoff: args.tradeoff_plot.as_deref(),
        head: format!(
            "pullsense tune --param {}{} · {} · {} backend",
            args.param.name(),
            if args.grid { " --grid" } else { "" },
            args.worlds.join(" "),
            args.plan.backend.name(),
        ),
        alpha: args.alpha,
        param: args.param,
    };
    pictures.draw(&outcomes, &mine, &records, (c, n), &config.success)?;
    Ok(if report_failures(&records) { 1 } else { 0 })
}

/// `--margin`: `S,T` (success as a fraction in (0, 1), robot time as a fraction above 0) or
/// `none`.
fn parse_margins(text: &str) -> anyhow::Result<Option<Margins>> {
    if text == "none" {
        return Ok(None);
    }
    let rule = "rule: S,T with 0 < S < 1 and T > 0, or none";
    let v: Vec<f64> = text
        .split(',')
        .map(|x| x.trim().parse::<f64>())
        .collect::<Result<_, _>>()
        .map_err(|_| {
            bad(format!(
                "command line: --margin: {text:?} is not two numbers ({rule})"
            ))
        })?;
    match v[..] {
        [s, t] if s > 0.0 && s < 1.0 && t > 0.0 && t.is_finite() => Ok(Some(Margins {
            success: s,
            time: t,
        })),
        _ => Err(bad(format!("command line: --margin: {text:?} ({rule})"))),
    }
}
