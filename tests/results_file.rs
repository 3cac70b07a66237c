//! What a results file says of itself and what reads it: the header (schema, version, commit,
//! configuration, command, cores), rounded floats, `--summary-json`, `export --csv`, replay from
//! the stored configuration, the older and newer schemas, and progress off a terminal.

mod common;

use common::{ok, pullsense, refused, s, scratch, text};
use serde_json::Value;
use std::path::Path;

const WORLDS: [&str; 2] = ["random:3:pits@70", "worlds/v-groove.toml"];

fn batch(out: &Path, extra: &[&str]) -> std::process::Output {
    let mut args = vec![
        "batch",
        "--worlds",
        WORLDS[0],
        WORLDS[1],
        "--backend",
        "ideal",
    ];
    args.extend_from_slice(&["-o", s(out)]);
    args.extend_from_slice(extra);
    pullsense(&args)
}

#[test]
fn the_header_says_what_made_the_file() {
    let dir = scratch("header");
    let cfg = dir.join("c.toml");
    std::fs::write(&cfg, "[planner]\nmax_bisections = 7\n").unwrap();
    let f = dir.join("r.jsonl");
    ok(&batch(&f, &["--config", s(&cfg), "-j", "1"]));
    let h = common::header(&f);
    assert_eq!(h["kind"], "batch");
    assert_eq!(h["pullsense_version"], env!("CARGO_PKG_VERSION"));
    let commit = h["git_commit"].as_str().unwrap();
    assert!(
        commit == "unknown" || commit.len() >= 40,
        "a commit or `unknown`: {commit}"
    );
    assert_eq!(h["threads"], 1);
    assert!(h["cores"].as_u64().unwrap() >= 1);
    assert_eq!(h["world_specs"], serde_json::json!(WORLDS));
    assert_eq!(h["worlds"], 4);
    let cmd: Vec<&str> = h["command"]
        .as_array()
        .unwrap()
        .iter()
        .map(|v| v.as_str().unwrap())
        .collect();
    assert_eq!(&cmd[1..3], ["batch", "--worlds"]);
    // The full effective configuration, with the file's change in it.
    let settings = h["settings"].as_array().unwrap();
    assert_eq!(settings.len(), 1);
    assert_eq!(settings[0]["backend"], "ideal");
    assert_eq!(settings[0]["config"]["planner"]["max_bisections"], 7);
    assert_eq!(settings[0]["config"]["rig"]["mu_s"], 0.6);
    assert_eq!(common::record_lines(&f).len(), 4);
}

/// Significant digits of a JSON number as written.
fn digits(n: &serde_json::Number) -> usize {
    let t = n.to_string();
    let mantissa = t.split(['e', 'E']).next().unwrap();
    mantissa
        .chars()
        .filter(char::is_ascii_digit)
        .collect::<String>()
        .trim_start_matches('0')
        .len()
}

fn floats<'a>(v: &'a Value, out: &mut Vec<&'a serde_json::Number>) {
    match v {
        Value::Number(n) if n.is_f64() => out.push(n),
        Value::Array(a) => a.iter().for_each(|x| floats(x, out)),
        Value::Object(m) => m.values().for_each(|x| floats(x, out)),
        _ => {}
    }
}

#[test]
fn record_floats_carry_the_digits_that_mean_something() {
    let dir = scratch("digits");
    let f = dir.join("r.jsonl");
    ok(&batch(&f, &[]));
    let mut n = 0;
    for line in common::record_lines(&f) {
        let v: Value = serde_json::from_str(&line).unwrap();
        let mut fs = Vec::new();
        floats(&v, &mut fs);
        n += fs.len();
        for x in fs {
            assert!(digits(x) <= 7, "{x} has more than 7 significant digits");
        }
        // A length the rig computes as 0.16999999999999998 is written as what it means.
        let l = v["probe_length_m"].as_f64().unwrap();
        assert_eq!(l, (l * 1e7).round() / 1e7, "{l}");
    }
    assert!(n > 40, "{n} floats checked");
}

#[test]
fn the_summary_is_written_as_json_and_the_runs_as_a_flat_csv() {
    let dir = scratch("summary");
    let (f, js, csv) = (dir.join("r.jsonl"), dir.join("s.json"), dir.join("r.csv"));
    ok(&batch(&f, &["--summary-json", s(&js)]));
    let v: Value = serde_json::from_str(&std::fs::read_to_string(&js).unwrap()).unwrap();
    assert_eq!(v["runs"], 4);
    assert_eq!(v["summary"]["runs"], 4);
    let successes = v["summary"]["successes"].as_u64().unwrap();
    let rate = v["summary"]["success_rate"].as_f64().unwrap();
    assert!((rate - successes as f64 / 4.0).abs() < 1e-6);
    assert_eq!(v["success_criteria"]["min_coverage"], 0.95);
    assert_eq!(v["pullsense_version"], env!("CARGO_PKG_VERSION"));

    let o = pullsense(&["export", s(&f), "--csv", s(&csv)]);
    ok(&o);
    let mut reader = csv::Reader::from_path(&csv).unwrap();
    let head: Vec<String> = reader.headers().unwrap().iter().map(String::from).collect();
    assert_eq!(&head[..3], ["index", "world", "backend"]);
    for dotted in [
        "cases.2-1",
        "found_by.passes.theorem1",
        "found_by.fallbacks.wall-hug",
        "time_by_primitive.insert_s",
        "jam_phi_hist.0",
        "batch.shard",
    ] {
        assert!(
            head.iter().any(|h| h == dotted),
            "no `{dotted}` in {head:?}"
        );
    }
    let rows: Vec<csv::StringRecord> = reader.records().map(Result::unwrap).collect();
    assert_eq!(rows.len(), 4);
    let world = head.iter().position(|h| h == "world").unwrap();
    assert_eq!(&rows[3][world], "v-groove");
    // With the configuration: every setting is a column.
    let o = pullsense(&["export", s(&f), "--csv", "-", "--with-config"]);
    ok(&o);
    let out = text(&o.stdout);
    let first = out.lines().next().unwrap();
    assert!(
        first.contains("config.rig.mu_s") && first.contains("config.planner.lean_rad"),
        "{first}"
    );
}

#[test]
fn replay_uses_the_stored_configuration_and_an_old_file_needs_it_handed_back() {
    let dir = scratch("replay");
    let cfg = dir.join("c.toml");
    // A setting no record field shows: only the header can tell replay about it.
    std::fs::write(&cfg, "[planner]\nmax_primitives = 40\n").unwrap();
    let f = dir.join("r.jsonl");
    ok(&batch(&f, &["--config", s(&cfg)]));
    let page = dir.join("p.html");
    let o = pullsense(&["replay", s(&f), "--index", "0", "--html", s(&page)]);
    ok(&o);
    assert!(
        text(&o.stdout).contains("reproduces the record"),
        "{}",
        text(&o.stdout)
    );
    // The same records without their header (schema 1): replayed under the default config,
    // the record is not reproduced, and the message says why it may be.
    let old = dir.join("old.jsonl");
    std::fs::write(&old, common::record_lines(&f).join("\n") + "\n").unwrap();
    let o = pullsense(&["replay", s(&old), "--index", "0", "--html", s(&page)]);
    assert_eq!(o.status.code(), Some(1), "{}", text(&o.stdout));
    assert!(
        text(&o.stderr).contains("does not reproduce") && text(&o.stderr).contains("--config"),
        "{}",
        text(&o.stderr)
    );
    let o = pullsense(&[
        "--config",
        s(&cfg),
        "replay",
        s(&old),
        "--index",
        "0",
        "--html",
        s(&page),
    ]);
    ok(&o);
    // An old file still reads (export), but is not resumed: its build is unknown.
    ok(&pullsense(&[
        "export",
        s(&old),
        "--csv",
        s(&dir.join("o.csv")),
    ]));
    refused(
        &batch(&old, &["--resume", "--config", s(&cfg)]),
        &["old.jsonl", "schema 1", "--overwrite"],
    );
}

#[test]
fn a_file_from_a_newer_schema_or_another_build_is_refused_with_its_rule() {
    let dir = scratch("schema");
    let f = dir.join("r.jsonl");
    ok(&batch(&f, &[]));
    let text_of = std::fs::read_to_string(&f).unwrap();
    let (head, rest) = text_of.split_once('\n').unwrap();
    let mut h: Value = serde_json::from_str(head).unwrap();
    h["pullsense_results"] = 3.into();
    let newer = dir.join("newer.jsonl");
    std::fs::write(&newer, format!("{h}\n{rest}")).unwrap();
    refused(
        &pullsense(&["export", s(&newer), "--csv", "-"]),
        &[
            "newer.jsonl",
            "line 1",
            "schema 3",
            "[rule: schema-version]",
        ],
    );
    let mut h: Value = serde_json::from_str(head).unwrap();
    h["git_commit"] = "0000000000000000000000000000000000000000".into();
    let other = dir.join("other.jsonl");
    std::fs::write(&other, format!("{h}\n{rest}")).unwrap();
    refused(
        &batch(&other, &["--resume"]),
        &["other.jsonl", "line 1", "000000000000", "--overwrite"],
    );
}

#[test]
fn off_a_terminal_progress_is_plain_lines_and_quiet_is_silent() {
    let dir = scratch("progress");
    let f = dir.join("r.jsonl");
    let o = std::process::Command::new(env!("CARGO_BIN_EXE_pullsense"))
        .args([
            "batch",
            "--worlds",
            WORLDS[0],
            "--backend",
            "ideal",
            "-j",
            "1",
        ])
        .args(["-o", s(&f)])
        .env("PULLSENSE_PROGRESS_EVERY_S", "0")
        .current_dir(common::root())
        .output()
        .unwrap();
    ok(&o);
    let err = text(&o.stderr);
    let lines: Vec<&str> = err
        .lines()
        .filter(|l| l.starts_with("progress: "))
        .collect();
    assert_eq!(lines.first(), Some(&"progress: 0/3 runs"), "{err}");
    assert!(
        lines
            .iter()
            .any(|l| l.starts_with("progress: 1/3 runs (33%)")),
        "{err}"
    );
    let last = lines.last().unwrap();
    assert!(
        last.starts_with("progress: 3/3 runs (100%)")
            && last.contains("runs/s")
            && last.contains("ETA"),
        "{last}"
    );
    let o = pullsense(&["-q", "batch", "--worlds", WORLDS[0], "--backend", "ideal"]);
    assert_eq!(o.status.code(), Some(2), "-o is required");
    let o = pullsense(&[
        "batch",
        "--worlds",
        WORLDS[0],
        "--backend",
        "ideal",
        "-o",
        s(&f),
        "--overwrite",
        "--quiet",
    ]);
    ok(&o);
    assert_eq!(text(&o.stderr), "", "quiet");
    assert!(text(&o.stdout).contains("success"));
}

#[test]
fn merge_keeps_the_header_and_counts_its_shards() {
    let dir = scratch("merge");
    let shards: Vec<_> = (1..=2).map(|k| dir.join(format!("s{k}.jsonl"))).collect();
    for (k, f) in shards.iter().enumerate() {
        ok(&batch(f, &["--shard", &format!("{}/2", k + 1)]));
        assert_eq!(common::header(f)["shard"], format!("{}/2", k + 1));
    }
    let m = dir.join("m.jsonl");
    ok(&pullsense(&[
        "merge",
        "-o",
        s(&m),
        s(&shards[0]),
        s(&shards[1]),
    ]));
    let h = common::header(&m);
    assert_eq!(h["shard"], "1/1");
    assert_eq!(h["merged_shards"], 2);
    assert_eq!(h["kind"], "batch");
    assert_eq!(common::record_lines(&m).len(), 4);
}

#[test]
fn completions_and_man_pages_are_generated() {
    for shell in ["bash", "zsh", "fish"] {
        let o = pullsense(&["completions", shell]);
        ok(&o);
        let out = text(&o.stdout);
        for sub in ["batch", "replay", "export"] {
            assert!(out.contains(sub), "{shell} completion lacks {sub}");
        }
    }
    assert_eq!(pullsense(&["completions", "tcsh"]).status.code(), Some(2));
    let o = pullsense(&["man"]);
    ok(&o);
    assert!(text(&o.stdout).starts_with(".ie") || text(&o.stdout).contains(".TH pullsense 1"));
    let dir = scratch("man");
    ok(&pullsense(&["man", "--dir", s(&dir)]));
    for page in [
        "pullsense.1",
        "pullsense-batch.1",
        "pullsense-world-check.1",
    ] {
        let t = std::fs::read_to_string(dir.join(page)).unwrap_or_else(|e| panic!("{page}: {e}"));
        assert!(t.contains(".TH"), "{page}");
    }
}

#[test]
fn every_subcommand_shows_an_example() {
    for sub in [
        &["world", "check"][..],
        &["world", "gen"],
        &["world", "oracle"],
        &["world", "render"],
        &["world", "survey"],
        &["rig", "demo"],
        &["run"],
        &["batch"],
        &["replay"],
        &["sweep"],
        &["ablate"],
        &["merge"],
        &["compare"],
        &["export"],
        &["config"],
        &["completions"],
        &["man"],
    ] {
        let mut args = sub.to_vec();
        args.push("--help");
        let o = pullsense(&args);
        ok(&o);
        let help = text(&o.stdout);
        assert!(
            help.contains("Examples:\n  pullsense "),
            "`pullsense {}` has no example in --help",
            sub.join(" ")
        );
    }
}
