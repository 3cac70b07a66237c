//! `pullsense compare`: the regression verdict between two batches over the same worlds.

use super::io::{bad, write_text};
use super::results_read::{Results, read_results};
use clap::Args;
use pullsense::batch::{BatchRecord, CompareConfig, Comparison, Figure, compare, reasons_line};
use pullsense::config::Config;
use std::path::{Path, PathBuf};

#[derive(Debug, Args)]
#[command(after_help = "Examples:
  pullsense compare base.jsonl new.jsonl
  pullsense compare base.jsonl new.jsonl --fail-on coverage,sim-time --json verdict.json

Exit code 1 when NEW is significantly worse on success (or on a --fail-on figure).")]
pub struct CompareArgs {
    /// The baseline results file (JSON lines).
    base: PathBuf,
    /// The new results file, over the same worlds in the same order.
    new: PathBuf,
    /// Significance level of the tests.
    #[arg(long, default_value_t = 0.05)]
    alpha: f64,
    /// Also fail (exit 1) when NEW is significantly worse on these figures: coverage,
    /// sim-time, pushing-slide (comma-separated).
    #[arg(long, value_delimiter = ',', value_name = "FIGURES")]
    fail_on: Vec<String>,
    /// Bootstrap resamples.
    #[arg(long, default_value_t = 10_000)]
    resamples: usize,
    /// Seed of the bootstrap.
    #[arg(long, default_value_t = 0)]
    seed: u64,
    /// Write the verdict as a JSON record.
    #[arg(long, value_name = "FILE")]
    json: Option<PathBuf>,
}

fn settings(path: &Path, recs: &[BatchRecord]) -> String {
    let r = &recs[0].run;
    format!(
        "{} ({} runs, {} {}, mu_s {} mu_k {} tau0 {}, seed {})",
        path.display(),
        recs.len(),
        r.backend,
        r.strategy,
        r.mu_s,
        r.mu_k,
        r.tau0,
        r.seed
    )
}

/// `, pullsense 0.1.0 (3f2a9c1d0e4b)` from a file's header (nothing for a schema 1 file).
fn built_by(file: &Results) -> String {
    file.header.as_ref().map_or(String::new(), |h| {
        format!(", pullsense {} ({})", h.pullsense_version, h.short_commit())
    })
}

fn print(c: &Comparison, args: &CompareArgs) {
    let s = &c.success;
    let pct = |k: u64| 100.0 * k as f64 / c.pairs.max(1) as f64;
    let level = 100.0 * (1.0 - c.alpha);
    println!(
        "  {:<22} {:>14} {:>14}   new − base ({level:.0}% paired bootstrap of the mean)",
        "", "base", "new"
    );
    println!(
        "  {:<22} {:>14} {:>14}   lost {}, gained {}: exact McNemar p = {:.4}{}",
        "success",
        format!("{}/{} = {:.0}%", s.base, c.pairs, pct(s.base)),
        format!("{}/{} = {:.0}%", s.new, c.pairs, pct(s.new)),
        s.only_base,
        s.only_new,
        s.p_value,
        if s.worse { "  WORSE" } else { "" }
    );
    for f in &c.figures {
        let (label, scale, digits) = match f.figure {
            Figure::Coverage => ("coverage (mean)", 1.0, 4),
            Figure::SimTime => ("sim time per run (s)", 1.0, 1),
            Figure::PushingSlide => ("pushing slide (mm)", 1e3, 3),
        };
        let v = |x: f64| format!("{:.*}", digits, x * scale);
        println!(
            "  {:<22} {:>14} {:>14}   {} ({} .. {}){}",
            label,
            v(f.base_mean),
            v(f.new_mean),
            v(f.diff.mean),
            v(f.diff.lo),
            v(f.diff.hi),
            if f.worse {
                "  worse"
            } else if f.better {
                "  better"
            } else {
                ""
            }
        );
    }
    if !(c.base_reasons.is_empty() && c.new_reasons.is_empty()) {
        println!(
            "  {:<22} base: {}; new: {}",
            "not complete, why",
            reasons_line(&c.base_reasons),
            reasons_line(&c.new_reasons)
        );
    }
    if c.flips.is_empty() {
        println!("  no world's success flipped");
    } else {
        println!("  {} worlds whose success flipped:", c.flips.len());
        for f in &c.flips {
            println!(
                "    {:<24} {}   pullsense replay {} --index {} --html {}-new.html",
                f.world,
                if f.new_success {
                    "failure → success"
                } else {
                    "success → failure"
                },
                args.new.display(),
                f.new_index,
                f.world
            );
        }
    }
}

pub fn run(args: CompareArgs, config: &Config) -> anyhow::Result<i32> {
    if !(args.alpha > 0.0 && args.alpha < 1.0) {
        return Err(bad(format!(
            "--alpha {}: must be between 0 and 1",
            args.alpha
        )));
    }
    let fail_on = args
        .fail_on
        .iter()
        .map(|s| s.trim().parse::<Figure>())
        .collect::<Result<Vec<_>, _>>()
        .map_err(|e| bad(format!("--fail-on: {e}")))?;
    let base_file = read_results(&args.base)?;
    let new_file = read_results(&args.new)?;
    let (base, new) = (&base_file.records, &new_file.records);
    let cfg = CompareConfig {
        alpha: args.alpha,
        fail_on,
        resamples: args.resamples.max(1),
        seed: args.seed,
    };
    let c = compare(base, new, &config.success, &cfg).map_err(|e| {
        bad(format!(
            "{} vs {}: {e}",
            args.base.display(),
            args.new.display()
        ))
    })?;
    println!(
        "compare: base {}{}",
        settings(&args.base, base),
        built_by(&base_file)
    );
    println!(
        "         new  {}{}",
        settings(&args.new, new),
        built_by(&new_file)
    );
    print(&c, &args);
    if c.failed() {
        println!(
            "verdict: NEW is significantly worse (alpha {}) on {}",
            c.alpha,
            c.failed_on.join(", ")
        );
    } else {
        println!(
            "verdict: NEW is not significantly worse (alpha {}) on success{}",
            c.alpha,
            cfg.fail_on
                .iter()
                .map(|f| format!(", {}", f.name()))
                .collect::<String>()
        );
    }
    if let Some(path) = &args.json {
        let mut record = serde_json::to_value(&c)?;
        record["base"] = args.base.display().to_string().into();
        record["new"] = args.new.display().to_string().into();
        record["failed"] = c.failed().into();
        pullsense::eval::round_json_floats(&mut record);
        write_text(path, &format!("{record}\n"))?;
    }
    Ok(if c.failed() { 1 } else { 0 })
}
