//! `pullsense batch` and `pullsense sweep` end to end: records, determinism across thread
//! counts, resume after a kill, refusals, exit codes.

mod common;

use common::{run, text};

use std::path::Path;
use std::process::{Command, Output};

const WORLDS: &str = "random:6:mixed@30";

fn batch(out: &Path, extra: &[&str]) -> Output {
    let mut args = vec![
        "batch",
        "--worlds",
        WORLDS,
        "worlds/v-groove.toml",
        "--backend",
        "ideal",
        "--out",
        out.to_str().unwrap(),
    ];
    args.extend_from_slice(extra);
    let o = Command::new(env!("CARGO_BIN_EXE_pullsense"))
        .args(&args)
        .current_dir(common::root())
        .output()
        .unwrap();
    assert!(
        matches!(o.status.code(), Some(0 | 1)),
        "{}",
        text(&o.stderr)
    );
    o
}

#[test]
fn records_are_the_same_whatever_the_thread_count() {
    let dir = common::scratch("threads");
    let (a, b) = (dir.join("one.jsonl"), dir.join("two.jsonl"));
    let out = batch(&a, &["--threads", "1"]);
    batch(&b, &["--threads", "2"]);
    let (ra, rb) = (
        common::records_without_wall_time(&a),
        common::records_without_wall_time(&b),
    );
    assert_eq!(ra.len(), 7);
    assert_eq!(ra, rb);
    for (i, r) in ra.iter().enumerate() {
        assert_eq!(r["index"], i as u64, "sorted by index");
        for field in [
            "world",
            "backend",
            "strategy",
            "status",
            "coverage",
            "approach_slide_m",
        ] {
            assert!(r.get(field).is_some(), "{field}");
        }
    }
    assert_eq!(ra[6]["world"], "v-groove");
    let stdout = text(&out.stdout);
    assert!(
        stdout.contains("success") && stdout.contains("Wilson"),
        "{stdout}"
    );
}

#[test]
fn resume_finishes_a_killed_batch_with_every_world_once() {
    let dir = common::scratch("resume");
    let full = dir.join("full.jsonl");
    batch(&full, &[]);
    let all = std::fs::read_to_string(&full).unwrap();
    let header = all.lines().next().unwrap();
    let lines = common::record_lines(&full);
    // What a kill leaves: the header, some finished records out of order, and a torn last line.
    let cut = dir.join("cut.jsonl");
    let torn = &lines[4][..lines[4].len() / 2];
    std::fs::write(
        &cut,
        format!("{header}\n{}\n{}\n{}\n{torn}", lines[3], lines[0], lines[5]),
    )
    .unwrap();
    let out = batch(&cut, &["--resume"]);
    assert!(
        text(&out.stderr).contains("3 of 7 runs already done"),
        "{}",
        text(&out.stderr)
    );
    assert_eq!(
        common::records_without_wall_time(&cut),
        common::records_without_wall_time(&full)
    );

    // A real kill: stop the process once the first record is on disk, then resume.
    let killed = dir.join("killed.jsonl");
    let mut child = Command::new(env!("CARGO_BIN_EXE_pullsense"))
        .args([
            "batch",
            "--worlds",
            WORLDS,
            "worlds/v-groove.toml",
            "--backend",
            "ideal",
        ])
        .args(["--threads", "1", "--out", killed.to_str().unwrap()])
        .current_dir(common::root())
        .spawn()
        .unwrap();
    let t0 = std::time::Instant::now();
    while std::fs::read_to_string(&killed).map_or(true, |t| t.lines().count() < 2)
        && t0.elapsed().as_secs() < 60
    {
        std::thread::sleep(std::time::Duration::from_millis(5));
    }
    child.kill().unwrap();
    child.wait().unwrap();
    batch(&killed, &["--resume"]);
    assert_eq!(
        common::records_without_wall_time(&killed),
        common::records_without_wall_time(&full)
    );
}

#[test]
fn an_existing_file_is_not_overwritten_by_accident() {
    let dir = common::scratch("refuse");
    let f = dir.join("r.jsonl");
    batch(&f, &[]);
    let o = run(&[
        "batch",
        "--worlds",
        WORLDS,
        "--backend",
        "ideal",
        "--out",
        f.to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(2));
    assert!(text(&o.stderr).contains("--resume"), "{}", text(&o.stderr));
    // Resuming with other worlds is refused: the file belongs to another batch.
    let o = run(&[
        "batch",
        "--worlds",
        "random:7:pits",
        "--backend",
        "ideal",
        "--out",
        f.to_str().unwrap(),
        "--resume",
    ]);
    assert_eq!(o.status.code(), Some(2), "{}", text(&o.stderr));
    assert_eq!(text(&o.stderr).lines().count(), 1);
    // Bad specs are bad input.
    for spec in [
        "random:0",
        "random:3:cubes",
        "/nonexistent/*.toml",
        "/nonexistent.toml",
    ] {
        let o = run(&[
            "batch",
            "--worlds",
            spec,
            "--out",
            dir.join("x.jsonl").to_str().unwrap(),
        ]);
        assert_eq!(o.status.code(), Some(2), "{spec}: {}", text(&o.stderr));
    }
}

#[test]
fn a_run_that_fails_is_a_record_and_the_exit_code_says_so() {
    let dir = common::scratch("fail");
    // Links too short to reach any lid: every rig fails to build, and the batch carries on.
    let cfg = dir.join("short.toml");
    std::fs::write(
        &cfg,
        "[rig]\nlink_lengths_m = [0.05, 0.05]\nbase_m = [0.0, 3.0]\n",
    )
    .unwrap();
    let f = dir.join("r.jsonl");
    let o = run(&[
        "batch",
        "--worlds",
        "random:2:pits",
        "--config",
        cfg.to_str().unwrap(),
        "--out",
        f.to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(1), "{}", text(&o.stderr));
    let r = common::records_without_wall_time(&f);
    assert_eq!(r.len(), 2);
    assert!(
        r.iter()
            .all(|r| r["status"] == "error" && r["error"].is_string())
    );
}

/// A small ideal sweep (2 friction settings × 3 torques × 2 strategies over 2 worlds), plus `extra`.
fn sweep(extra: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_pullsense"))
        .args([
            "sweep",
            "--mu-s",
            "0.3,0.6",
            "--mu-ratio",
            "0.8",
            "--tau0",
            "0.2:0.4:3",
        ])
        .args(["--worlds", "worlds/v-groove.toml", "worlds/round-bowl.toml"])
        .args(["--backend", "ideal", "--strategy", "pulling,naive"])
        .args(extra)
        .current_dir(common::root())
        .output()
        .unwrap()
}

#[test]
fn a_sweep_writes_rows_a_plot_and_the_recommended_band() {
    let dir = common::scratch("sweep");
    let (csv, svg) = (dir.join("s.csv"), dir.join("s.svg"));
    let o = sweep(&[
        "--out",
        csv.to_str().unwrap(),
        "--plot",
        svg.to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(0), "{}", text(&o.stderr));
    let rows: Vec<String> = std::fs::read_to_string(&csv)
        .unwrap()
        .lines()
        .map(String::from)
        .collect();
    assert_eq!(rows.len(), 1 + 12, "header and one row per grid point");
    assert!(
        rows[0].starts_with(
            "strategy,mu_s,mu_k,tau0,lean_deg,drive,sensing,runs,successes,success_rate,success_lo"
        ),
        "{}",
        rows[0]
    );
    assert!(
        rows[1].starts_with("pulling,0.3,0.24,0.2,45.0,stiff,ideal,2,"),
        "{}",
        rows[1]
    );
    assert!(rows[12].starts_with("naive,0.6,"), "{}", rows[12]);
    let plot = std::fs::read_to_string(&svg).unwrap();
    assert!(plot.starts_with("<svg") && plot.contains("tau0"));
    let stdout = text(&o.stdout);
    assert_eq!(stdout.matches("fastest").count(), 1 + 4, "{stdout}");
    // The runs file is resumable: a second sweep with --resume runs nothing new.
    let again = sweep(&["--out", csv.to_str().unwrap(), "--resume"]);
    assert!(text(&again.stderr).contains("24 of 24 runs already done"));
    assert_eq!(std::fs::read_to_string(&csv).unwrap().lines().count(), 13);
}
