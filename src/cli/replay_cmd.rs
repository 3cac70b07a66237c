//! `pullsense replay`: re-run one record of a results file with its own settings and seed,
//! check the rerun gives the same record, and write its replay page.

use super::io::bad;
use super::overrides::set;
use super::progress;
use super::results_read::read_results;
use super::run_cmd::{report, write_page};
use super::world_spec;
use clap::Args;
use pullsense::config::Config;
use pullsense::eval::{RunRecord, RunSettings, run_world_recorded};
use pullsense::replay::RecordConfig;
use pullsense::world::{Family, World, generate};
use std::path::PathBuf;

#[derive(Debug, Args)]
#[command(after_help = "Examples:
  pullsense replay runs.jsonl --index 7 --html run7.html
  pullsense replay runs.jsonl --index 0 --html r.html --worlds ../my-worlds/   # worlds moved since")]
pub struct ReplayArgs {
    /// Results file of a batch (JSON lines).
    results: PathBuf,
    /// The record's `index`.
    #[arg(long)]
    index: u64,
    /// Write the replay page here.
    #[arg(long, value_name = "FILE")]
    html: PathBuf,
    /// Where a world is looked up by name: files, globs or directories (default: the world
    /// specs stored in the file's header, else `worlds/`). Random worlds are regenerated from
    /// the seed in their name.
    #[arg(long, num_args = 1.., value_name = "SPEC")]
    worlds: Vec<String>,
}

/// `random-FAMILY-SEED`, regenerated.
fn random_world(name: &str) -> Option<World> {
    let rest = name.strip_prefix("random-")?;
    let (family, seed) = rest.rsplit_once('-')?;
    let family: Family = family.parse().ok()?;
    let world = World::from_file(&generate(seed.parse().ok()?, family)).ok()?;
    (world.name() == name).then_some(world)
}

fn find_world(name: &str, specs: &[String]) -> anyhow::Result<World> {
    if let Some(w) = random_world(name) {
        return Ok(w);
    }
    // Random worlds come back from their names; only the files are searched.
    let files: Vec<String> = specs
        .iter()
        .filter(|s| !s.starts_with("random:"))
        .cloned()
        .collect();
    let specs = if files.is_empty() {
        vec!["worlds".to_string()]
    } else {
        files
    };
    let found = world_spec::expand(&specs)
        .ok()
        .and_then(|ws| ws.into_iter().find(|w| w.name() == name));
    found.ok_or_else(|| {
        bad(format!(
            "world `{name}`: not a random world and no world of that name in {}; pass --worlds with its file",
            specs.join(" ")
        ))
    })
}

/// The fields in which two records differ (wall time aside), with both values.
pub fn differences(a: &RunRecord, b: &RunRecord) -> Vec<String> {
    let (Ok(serde_json::Value::Object(a)), Ok(serde_json::Value::Object(b))) =
        (serde_json::to_value(a), serde_json::to_value(b))
    else {
        return vec!["(records do not serialise)".into()];
    };
    a.iter()
        .filter(|(k, v)| k.as_str() != "wall_time_s" && b.get(k.as_str()) != Some(v))
        .map(|(k, v)| {
            let other = b.get(k.as_str()).cloned().unwrap_or_default();
            format!("{k}: {v} in the file, {other} rerun")
        })
        .collect()
}

pub fn run(args: ReplayArgs, config: &Config, config_given: bool) -> anyhow::Result<i32> {
    let file = read_results(&args.results)?;
    let shown = args.results.display();
    let records = &file.records;
    let Some(rec) = records.iter().find(|r| r.index == args.index) else {
        return Err(bad(format!(
            "{shown}: no record with index {} (it holds indices {}..={})",
            args.index,
            records.iter().map(|r| r.index).min().unwrap_or(0),
            records.iter().map(|r| r.index).max().unwrap_or(0)
        )));
    };
    let r = &rec.run;
    // The header stores every run's settings and where its worlds came from; a file from
    // before headers (schema 1) has only the record's friction and torque, over --config.
    let (settings, specs) = match &file.header {
        Some(h) => {
            let Some(stored) = h.settings_of(args.index) else {
                return Err(bad(format!(
                    "{shown}: line 1: the header holds {} settings of {} worlds each, none for index {} [rule: header-settings]",
                    h.settings.len(),
                    h.worlds,
                    args.index
                )));
            };
            if config_given {
                progress::note(&format!(
                    "note: --config is not used: {shown} stores the configuration its runs used"
                ));
            }
            let specs = if args.worlds.is_empty() {
                h.world_specs.clone()
            } else {
                args.worlds.clone()
            };
            println!(
                "{shown}: written by pullsense {} ({}) as `{}`",
                h.pullsense_version,
                h.short_commit(),
                h.command.join(" ")
            );
            (stored.clone(), specs)
        }
        None => {
            let mut config = config.clone();
            set(&mut config, Some(r.mu_s), Some(r.mu_k), Some(r.tau0));
            println!(
                "{shown}: no header (results schema 1): replaying under the configuration given (--config or the default) with the record's friction and torque"
            );
            let settings = RunSettings {
                backend: r.backend,
                strategy: r.strategy,
                config,
                seed: r.seed,
            };
            (settings, args.worlds.clone())
        }
    };
    if settings.strategy.planner().is_none() {
        return Err(bad(format!(
            "{shown}: index {}: strategy `{}` is not registered in this pullsense (it knows {}); replay it from the program that registered it",
            args.index,
            settings.strategy,
            pullsense::eval::registered()
                .iter()
                .map(|s| s.name())
                .collect::<Vec<_>>()
                .join(", ")
        )));
    }
    let world = find_world(&r.world, &specs)?;
    println!(
        "replaying {shown} index {}: {} [{} {}] seed {}, mu_s {} mu_k {} tau0 {}",
        args.index, r.world, r.backend, r.strategy, r.seed, r.mu_s, r.mu_k, r.tau0
    );
    let (out, recording) = run_world_recorded(&world, &settings, &RecordConfig::default());
    report(&out);
    let diff = differences(r, &out.record);
    if !diff.is_empty() {
        anyhow::bail!(
            "the rerun of {shown} index {} does not reproduce its record ({}); was it made by another build{}?",
            args.index,
            diff.join("; "),
            if file.header.is_some() {
                ""
            } else {
                " or with another --config"
            }
        );
    }
    println!("  the rerun reproduces the record (wall time aside)");
    write_page(&args.html, &world, &out, recording.as_ref())?;
    Ok(0)
}
