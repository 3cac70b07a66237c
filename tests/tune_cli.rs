//! `pullsense tune`: a real race on the ideal backend, where the tracing speed changes only the
//! robot time (so the slower candidates must drop on it and the fastest stay), its resume, its
//! grid twin sharing the runs file, and its determinism over thread counts.

mod common;

use serde_json::Value;
use std::path::{Path, PathBuf};

fn dir(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("pullsense-tune-{name}-{}", std::process::id()));
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// `pullsense tune` racing the trace speed over 30 development worlds on the ideal backend,
/// with `extra` flags; the JSON outcome.
fn tune(out: &Path, extra: &[&str]) -> Value {
    let mut args = vec![
        "tune",
        "--param",
        "trace-speed",
        "--candidates",
        "0.02,0.05,0.1,0.2",
        "--worlds",
        "random:30@600000",
        "--backend",
        "ideal",
        "--block",
        "5",
        "-o",
        common::s(out),
    ];
    args.extend_from_slice(extra);
    let r = common::run(&args);
    common::ok(&r);
    serde_json::from_str(&std::fs::read_to_string(out).unwrap()).unwrap()
}

fn lines(p: &Path) -> usize {
    std::fs::read_to_string(p).unwrap().lines().count()
}

#[test]
fn a_race_drops_the_slow_speeds_on_robot_time_with_a_third_of_the_grids_runs() {
    let d = dir("race");
    let v = tune(&d.join("race.json"), &["-j", "2"]);
    let race = &v["races"][0];
    println!("{}", race["advice"]);
    assert_eq!(race["band"], serde_json::json!([0.2]));
    assert_eq!(race["ended"], "one left");
    for s in race["standings"].as_array().unwrap()[..3].iter() {
        assert_eq!(s["dropped"]["on"], "robot-time", "{s}");
    }
    // 4 candidates on 10 worlds before the first round drops three: 40 of the grid's 120.
    assert_eq!(
        (v["runs"].as_u64(), v["grid_runs"].as_u64()),
        (Some(40), Some(120))
    );
    assert_eq!(lines(&d.join("race.runs.jsonl")), 1 + 40);
    // The grid on the same runs file flies only what the race did not, and agrees.
    let g = tune(
        &d.join("grid.json"),
        &[
            "--grid",
            "--resume",
            "--runs",
            common::s(&d.join("race.runs.jsonl")),
        ],
    );
    assert_eq!(g["races"][0]["band"], serde_json::json!([0.2]));
    assert_eq!(g["runs"].as_u64(), Some(120));
    assert_eq!(lines(&d.join("race.runs.jsonl")), 1 + 120);
}

#[test]
fn a_race_stopped_by_its_budget_resumes_to_the_same_end_on_any_thread_count() {
    let d = dir("resume");
    let whole = tune(&d.join("whole.json"), &["-j", "1"]);
    let cut = tune(&d.join("cut.json"), &["--budget", "20"]);
    assert_eq!(cut["races"][0]["ended"], "budget spent");
    assert_eq!(cut["runs"].as_u64(), Some(20));
    let resumed = tune(
        &d.join("resumed.json"),
        &[
            "--resume",
            "--runs",
            common::s(&d.join("cut.runs.jsonl")),
            "-j",
            "2",
        ],
    );
    assert_eq!(resumed["races"], whole["races"]);
}

#[test]
fn a_race_of_one_candidate_is_refused_in_one_line() {
    let d = dir("bad");
    let out = d.join("x.json");
    let r = common::run(&[
        "tune",
        "--param",
        "tau0",
        "--candidates",
        "0.3",
        "--worlds",
        "random:2",
        "-o",
        common::s(&out),
    ]);
    common::refused(&r, &["--candidates", "at least two values"]);
}

#[test]
fn candidates_that_change_nothing_are_never_told_apart_and_settle_as_equivalent() {
    // The ideal backend has no torque law: every tau0 gives the same runs, so none may drop.
    let d = dir("same");
    let race = |name: &str, extra: &[&str]| {
        let out = d.join(name);
        let mut args = vec![
            "tune",
            "--param",
            "tau0",
            "--candidates",
            "0.1,0.3,0.6",
            "--worlds",
            "random:40@600000",
            "--backend",
            "ideal",
            "--block",
            "5",
            "-o",
            common::s(&out),
        ];
        args.extend_from_slice(extra);
        common::ok(&common::run(&args));
        let v: Value = serde_json::from_str(&std::fs::read_to_string(&out).unwrap()).unwrap();
        v
    };
    // Raced to the end: all three stay, and the advice says nothing could tell them apart.
    let v = race("none.json", &["--margin", "none"]);
    let r = &v["races"][0];
    assert_eq!(r["band"], serde_json::json!([0.1, 0.3, 0.6]));
    assert_eq!(r["ended"], "worlds exhausted");
    assert_eq!(v["runs"].as_u64(), Some(120));
    assert!(
        r["advice"].as_str().unwrap().contains("could be told"),
        "{r}"
    );
    // With the default margins (10 points, 10%) the race stops once, with no discordant world,
    // the deficit bound falls below 10 points: at 25 worlds (1.645 · sqrt(2/27/27) = 8.6), 75
    // runs.
    let v = race("margins.json", &[]);
    let r = &v["races"][0];
    assert_eq!(r["band"], serde_json::json!([0.1, 0.3, 0.6]));
    assert_eq!(r["ended"], "equivalent");
    assert_eq!(r["worlds"].as_u64(), Some(25));
    assert_eq!(v["runs"].as_u64(), Some(75));
    for e in r["versus"].as_array().unwrap() {
        assert_eq!(e["only_best"].as_u64(), Some(0), "{e}");
        assert_eq!(e["only_other"].as_u64(), Some(0), "{e}");
        assert_eq!(e["within"], true, "{e}");
    }
    let advice = r["advice"].as_str().unwrap();
    assert!(advice.contains("within 10 points"), "{r}");
    assert!(!advice.contains("more worlds may separate"), "{r}");
    // A margin that is not two fractions is refused.
    let r = common::run(&[
        "tune",
        "--param",
        "tau0",
        "--candidates",
        "0.1,0.3",
        "--worlds",
        "random:4@600000",
        "--margin",
        "1.5,0.1",
        "-o",
        common::s(&d.join("bad.json")),
    ]);
    common::refused(&r, &["--margin", "0 < S < 1"]);
}

#[test]
fn shards_race_their_own_frictions_and_merge_to_the_unsharded_outcome() {
    let d = dir("shard");
    let frictions = ["--mu-s", "0.3,0.6,0.9"];
    let whole = tune(&d.join("whole.json"), &frictions);
    let mut files = Vec::new();
    for k in 1..=2 {
        let runs = d.join(format!("shard-{k}.runs.jsonl"));
        let mut extra = frictions.to_vec();
        let shard = format!("{k}/2");
        extra.extend(["--shard", &shard, "--runs", common::s(&runs)]);
        let part = tune(&d.join(format!("shard-{k}.json")), &extra);
        // Shard 1 races the first and third settings, shard 2 the second.
        let mine: Vec<f64> = part["races"]
            .as_array()
            .unwrap()
            .iter()
            .map(|r| r["mu_s"].as_f64().unwrap())
            .collect();
        assert_eq!(mine, if k == 1 { vec![0.3, 0.9] } else { vec![0.6] });
        files.push(runs);
    }
    let merged = d.join("merged.runs.jsonl");
    let mut args = vec!["merge", "-o", common::s(&merged)];
    args.extend(files.iter().map(|f| common::s(f)));
    common::ok(&common::run(&args));
    let mut extra = frictions.to_vec();
    extra.extend(["--resume", "--runs", common::s(&merged)]);
    let all = tune(&d.join("all.json"), &extra);
    assert_eq!(all["races"], whole["races"]);
    assert_eq!(lines(&merged), lines(&d.join("whole.runs.jsonl")));
    // More shards than settings is refused, naming the flag.
    let r = common::run(&[
        "tune",
        "--param",
        "tau0",
        "--candidates",
        "0.2,0.3",
        "--worlds",
        "random:2@600000",
        "--backend",
        "ideal",
        "--shard",
        "2/2",
        "-o",
        common::s(&d.join("refused.json")),
    ]);
    assert_eq!(r.status.code(), Some(2));
    assert!(common::text(&r.stderr).contains("--shard 2/2"));
}

#[test]
fn the_trade_off_picture_shows_every_figure_per_friction() {
    let d = dir("tradeoff");
    let svg = d.join("tradeoff.svg");
    tune(
        &d.join("t.json"),
        &[
            "--mu-s",
            "0.3,0.9",
            "--grid",
            "--tradeoff-plot",
            common::s(&svg),
        ],
    );
    let text = std::fs::read_to_string(&svg).unwrap();
    for name in [
        "success (Wilson 95%)",
        "robot time per run, s",
        "shape error max, mm",
        "areas registered per run",
        "mu_s 0.3",
        "mu_s 0.9",
        "trace-speed (m/s)",
    ] {
        assert!(text.contains(name), "{name}");
    }
}
