//! `pullsense compare` on batches that do not differ, that differ in success or in a figure,
//! and that are not over the same worlds.

mod common;

use common::{run, text};
use std::path::Path;

fn batch(out: &Path, worlds: &str, extra: &[&str]) {
    let mut args = vec![
        "batch",
        "--worlds",
        worlds,
        "--backend",
        "ideal",
        "--out",
        out.to_str().unwrap(),
    ];
    args.extend_from_slice(extra);
    let o = run(&args);
    assert!(o.status.success(), "{}", text(&o.stderr));
}

/// `src` with `edit` applied to the records whose index is in `which`.
fn edited(src: &Path, dst: &Path, which: &[u64], edit: impl Fn(&mut serde_json::Value)) {
    let out: String = std::fs::read_to_string(src)
        .unwrap()
        .lines()
        .map(|l| {
            let mut v: serde_json::Value = serde_json::from_str(l).unwrap();
            if v.get("pullsense_results").is_some() {
                return format!("{v}\n");
            }
            if which.contains(&v["index"].as_u64().unwrap()) {
                edit(&mut v);
            }
            format!("{v}\n")
        })
        .collect();
    std::fs::write(dst, out).unwrap();
}

fn compare(args: &[&str]) -> (Option<i32>, String, String) {
    let mut all = vec!["compare"];
    all.extend_from_slice(args);
    let o = run(&all);
    (o.status.code(), text(&o.stdout), text(&o.stderr))
}

#[test]
fn compare_judges_batches() {
    let dir = common::scratch("compare");
    let p = |n: &str| dir.join(n).to_str().unwrap().to_string();
    // Two runs of the same batch (another thread count): no difference, exit 0.
    batch(
        &dir.join("base.jsonl"),
        "random:12:pits@40",
        &["--threads", "1"],
    );
    batch(
        &dir.join("again.jsonl"),
        "random:12:pits@40",
        &["--threads", "2"],
    );
    let (code, out, err) = compare(&[
        &p("base.jsonl"),
        &p("again.jsonl"),
        "--fail-on",
        "coverage,sim-time",
    ]);
    assert_eq!(code, Some(0), "{out}{err}");
    assert!(out.contains("no world's success flipped"), "{out}");
    assert!(out.contains("exact McNemar p = 1.0000"), "{out}");

    // Seven runs fail in NEW (status incomplete): McNemar p = 2 / 2^7 = 0.0156 < 0.05, exit 1,
    // each flip listed with the command that replays it.
    let lost = [0, 2, 3, 5, 7, 8, 11];
    edited(
        &dir.join("base.jsonl"),
        &dir.join("worse.jsonl"),
        &lost,
        |v| v["status"] = "incomplete".into(),
    );
    let verdict = dir.join("verdict.json");
    let (code, out, _) = compare(&[
        &p("base.jsonl"),
        &p("worse.jsonl"),
        "--json",
        verdict.to_str().unwrap(),
    ]);
    assert_eq!(code, Some(1), "{out}");
    assert!(
        out.contains("lost 7, gained 0: exact McNemar p = 0.0156"),
        "{out}"
    );
    for i in lost {
        assert!(out.contains(&format!("--index {i} --html")), "{out}");
    }
    let v: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&verdict).unwrap()).unwrap();
    assert_eq!(v["failed"], true);
    assert_eq!(v["failed_on"], serde_json::json!(["success"]));
    assert_eq!(v["flips"].as_array().unwrap().len(), 7);
    assert!((v["success"]["p_value"].as_f64().unwrap() - 2.0 / 128.0).abs() < 1e-12);
    // The same the other way round is an improvement: exit 0.
    let (code, out, _) = compare(&[&p("worse.jsonl"), &p("base.jsonl")]);
    assert_eq!(code, Some(0), "{out}");
    // Five lost is not significant (p = 0.0625): exit 0, the flips still listed.
    edited(
        &dir.join("base.jsonl"),
        &dir.join("five.jsonl"),
        &lost[..5],
        |v| v["status"] = "incomplete".into(),
    );
    let (code, out, _) = compare(&[&p("base.jsonl"), &p("five.jsonl")]);
    assert_eq!(code, Some(0), "{out}");
    assert!(
        out.contains("p = 0.0625") && out.contains("5 worlds whose success flipped"),
        "{out}"
    );

    // Slower everywhere: fails only when sim-time is named.
    edited(
        &dir.join("base.jsonl"),
        &dir.join("slow.jsonl"),
        &(0..12).collect::<Vec<_>>(),
        |v| v["sim_time_s"] = (v["sim_time_s"].as_f64().unwrap() + 30.0).into(),
    );
    let (code, out, _) = compare(&[&p("base.jsonl"), &p("slow.jsonl")]);
    assert_eq!(code, Some(0), "{out}");
    let (code, out, _) = compare(&[&p("base.jsonl"), &p("slow.jsonl"), "--fail-on", "sim-time"]);
    assert_eq!(code, Some(1), "{out}");
    assert!(out.contains("on sim-time"), "{out}");

    // Other worlds, or another order: refused as bad input.
    batch(&dir.join("other.jsonl"), "random:12:pits@41", &[]);
    let (code, _, err) = compare(&[&p("base.jsonl"), &p("other.jsonl")]);
    assert_eq!(code, Some(2), "{err}");
    assert!(err.contains("same worlds in the same order"), "{err}");
    batch(&dir.join("short.jsonl"), "random:11:pits@40", &[]);
    let (code, _, err) = compare(&[&p("base.jsonl"), &p("short.jsonl")]);
    assert_eq!(code, Some(2), "{err}");
    let (code, _, err) = compare(&[&p("base.jsonl"), &p("base.jsonl"), "--fail-on", "speed"]);
    assert_eq!(code, Some(2), "{err}");
}
