//! `pullsense merge`: the results files of a sharded batch or sweep, checked and joined into the
//! one results file the unsharded batch would have written.

use super::batch_cmd::report_failures;
use super::io::{bad, write_text};
use super::results_read::read_records;
use anyhow::Context;
use clap::Args;
use pullsense::batch::{
    ResultsHeader, ResultsKind, Shard, ShardFile, Summary, merge_race_shards, merge_shards,
    results_text,
};
use pullsense::config::Config;
use std::path::PathBuf;

#[derive(Debug, Args)]
#[command(after_help = "Examples:
  pullsense merge -o runs.jsonl shard1.jsonl shard2.jsonl shard3.jsonl shard4.jsonl
  pullsense merge -o sweep.runs.jsonl sweep-shard*.jsonl --overwrite")]
pub struct MergeArgs {
    /// The merged results file, written in index order.
    #[arg(short, long, value_name = "FILE")]
    out: PathBuf,
    /// Replace `--out` when it already holds something.
    #[arg(long)]
    overwrite: bool,
    /// The shards' results files (`batch --shard` / `sweep --shard` / `tune --shard`), in any
    /// order.
    #[arg(required = true, value_name = "SHARD")]
    shards: Vec<PathBuf>,
}

pub fn run(args: MergeArgs, config: &Config) -> anyhow::Result<i32> {
    let same_file = |p: &PathBuf| match (p.canonicalize(), args.out.canonicalize()) {
        (Ok(a), Ok(b)) => a == b,
        _ => false,
    };
    if let Some(p) = args.shards.iter().find(|p| same_file(p)) {
        return Err(bad(format!(
            "command line: --out {} is also a shard file to merge ({}); write the merge elsewhere",
            args.out.display(),
            p.display()
        )));
    }
    let held = std::fs::read(&args.out).is_ok_and(|b| b.iter().any(|c| !c.is_ascii_whitespace()));
    if held && !args.overwrite {
        return Err(bad(format!(
            "{}: already holds results; pass --overwrite to replace it",
            args.out.display()
        )));
    }
    let mut read = Vec::with_capacity(args.shards.len());
    let mut headers: Vec<(String, Option<ResultsHeader>)> = Vec::with_capacity(args.shards.len());
    let mut seen = Vec::with_capacity(args.shards.len());
    for path in &args.shards {
        if !path.is_file() {
            return Err(bad(format!("{}: no such file", path.display())));
        }
        let real = path.canonicalize().unwrap_or_else(|_| path.clone());
        if seen.contains(&real) {
            return Err(bad(format!(
                "command line: {} is given twice; give each shard file once",
                path.display()
            )));
        }
        seen.push(real);
        let file = read_records(path)?;
        headers.push((path.display().to_string(), file.header));
        read.push((path.display().to_string(), file.records));
    }
    let files: Vec<ShardFile<'_>> = read
        .iter()
        .map(|(name, records)| ShardFile { name, records })
        .collect();
    // A race flies only part of its grid: the shards of a tune merge without every index.
    let races = headers
        .iter()
        .all(|(_, h)| h.as_ref().is_some_and(|h| h.kind == ResultsKind::Tune));
    let merged = if races {
        merge_race_shards(&files)
    } else {
        merge_shards(&files)
    }
    .map_err(|e| bad(e.to_string()))?;
    let header = merged_header(&headers, args.shards.len())?;
    let text = results_text(header.as_ref(), &merged);
    let tmp = args.out.with_extension("jsonl.tmp");
    write_text(&tmp, &text)?;
    std::fs::rename(&tmp, &args.out)
        .with_context(|| format!("renaming {} to {}", tmp.display(), args.out.display()))?;
    // Every record was checked to come from the same split; the first one says into how many.
    let shards = read
        .iter()
        .flat_map(|(_, records)| records)
        .find_map(|(_, r)| r.batch.as_ref())
        .map_or(1, |t| t.shard.n());
    let runs: Vec<_> = merged.iter().map(|r| r.run.clone()).collect();
    println!(
        "merge: {} runs from {} files ({} shards) → {}",
        runs.len(),
        args.shards.len(),
        shards,
        args.out.display()
    );
    print!("{}", Summary::of(&runs, &config.success));
    Ok(if report_failures(&merged) { 1 } else { 0 })
}

/// The merged file's header: every shard's header must be from one build and one batch (or
/// every shard from before headers); the merge is the whole batch, `1/1`.
fn merged_header(
    headers: &[(String, Option<ResultsHeader>)],
    files: usize,
) -> anyhow::Result<Option<ResultsHeader>> {
    let Some((first_name, first)) = headers.first() else {
        return Ok(None);
    };
    for (name, h) in &headers[1..] {
        match (first, h) {
            (None, None) => {}
            (Some(a), Some(b)) => {
                // Which batch a record belongs to is the records' tags' to say (merge_shards);
                // the headers must agree on the build.
                if let Some(why) = b.build_differs(a) {
                    return Err(bad(format!(
                        "{name}: line 1: {why} (as {first_name} is); merge shards made by one build"
                    )));
                }
            }
            _ => {
                let (old, _) = if first.is_none() {
                    (first_name, name)
                } else {
                    (name, first_name)
                };
                return Err(bad(format!(
                    "{old}: has no header (results schema 1) while other shards have one; merge shards written by one build"
                )));
            }
        }
    }
    Ok(first.clone().map(|mut h| {
        h.shard = Shard::WHOLE;
        h.merged_shards = Some(files as u64);
        h.command = without_shard(&h.command);
        h
    }))
}

/// A shard's command line without its `--shard K/N` (or `--shard=K/N`): the command of the whole
/// batch the merge is.
fn without_shard(command: &[String]) -> Vec<String> {
    let mut out = Vec::with_capacity(command.len());
    let mut skip = false;
    for arg in command {
        if std::mem::take(&mut skip) {
            continue;
        }
        if arg == "--shard" {
            skip = true;
        } else if !arg.starts_with("--shard=") {
            out.push(arg.clone());
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::without_shard;

    #[test]
    fn the_merged_command_is_the_shards_without_their_shard_flag() {
        let args = |s: &str| s.split(' ').map(String::from).collect::<Vec<_>>();
        for shard in [
            "pullsense batch --worlds random:8 --shard 2/4 --runs s2.jsonl",
            "pullsense batch --worlds random:8 --shard=2/4 --runs s2.jsonl",
        ] {
            assert_eq!(
                without_shard(&args(shard)),
                args("pullsense batch --worlds random:8 --runs s2.jsonl")
            );
        }
        let whole = args("pullsense batch --worlds random:8 -o all.jsonl");
        assert_eq!(without_shard(&whole), whole);
    }
}
