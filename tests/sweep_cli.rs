//! `pullsense sweep`'s lean, drive and sensing axes end to end: the grid order and the CSV columns, the
//! lean reaching the naive baseline's follower, the one-line refusals of bad values, a sharded
//! and resumed lean sweep that merges to the one-machine sweep, and the jam map and stick-slip
//! pictures.

mod common;

use common::text;
use std::path::{Path, PathBuf};
use std::process::Output;

use common::{bands, csv_rows, ok, pullsense, refused, s};

/// An ideal sweep over v-groove with the given grid flags, plus `extra`.
fn sweep(grid: &[&str], extra: &[&str]) -> Output {
    let mut args = vec!["sweep", "--worlds", "worlds/v-groove.toml"];
    args.extend(["--backend", "ideal", "--threads", "1"]);
    args.extend_from_slice(grid);
    args.extend_from_slice(extra);
    pullsense(&args)
}

/// The CSV as header names and rows of cells.
fn csv(path: &Path) -> (Vec<String>, Vec<Vec<String>>) {
    let body = std::fs::read_to_string(path).unwrap();
    let mut lines = body
        .lines()
        .map(|l| l.split(',').map(String::from).collect::<Vec<String>>());
    (lines.next().unwrap(), lines.collect())
}

const GRID: [&str; 12] = [
    "--mu-s",
    "0.3,0.9",
    "--mu-ratio",
    "0.8",
    "--tau0",
    "0.2,0.3",
    "--lean",
    "30,60",
    "--drive",
    "stiff",
    "--strategy",
    "pushing,naive",
];

#[test]
fn lean_and_drive_are_grid_axes_and_csv_columns() {
    let dir = common::scratch("axes");
    let out = dir.join("s.csv");
    let (plot, jam, slip) = (dir.join("p.svg"), dir.join("j.svg"), dir.join("ss.svg"));
    let o = sweep(
        &GRID,
        &[
            "--out",
            s(&out),
            "--plot",
            s(&plot),
            "--jam-map",
            s(&jam),
            "--stick-slip-plot",
            s(&slip),
        ],
    );
    ok(&o);
    // pushing and naive: 2 friction × 2 leans × 2 tau0 each.
    assert!(
        text(&o.stdout).contains("sweep: 16 grid points × 1 worlds = 16 runs"),
        "{}",
        text(&o.stdout)
    );
    let (head, rows) = csv(&out);
    assert_eq!(
        head[..8],
        [
            "strategy", "mu_s", "mu_k", "tau0", "lean_deg", "drive", "sensing", "runs"
        ]
    );
    assert_eq!(head.last().unwrap(), "wall_time_mean_s");
    let col = |name: &str| head.iter().position(|h| h == name).unwrap();
    let key: Vec<String> = rows
        .iter()
        .map(|r| {
            [0, 5, 1, 4, 3]
                .iter()
                .map(|&i| r[i].as_str())
                .collect::<Vec<_>>()
                .join(" ")
        })
        .collect();
    // Grid order: strategy, drive, friction, lean, tau0 (innermost).
    assert_eq!(
        key,
        [
            "pushing stiff 0.3 30.0 0.2",
            "pushing stiff 0.3 30.0 0.3",
            "pushing stiff 0.3 60.0 0.2",
            "pushing stiff 0.3 60.0 0.3",
            "pushing stiff 0.9 30.0 0.2",
            "pushing stiff 0.9 30.0 0.3",
            "pushing stiff 0.9 60.0 0.2",
            "pushing stiff 0.9 60.0 0.3",
            "naive stiff 0.3 30.0 0.2",
            "naive stiff 0.3 30.0 0.3",
            "naive stiff 0.3 60.0 0.2",
            "naive stiff 0.3 60.0 0.3",
            "naive stiff 0.9 30.0 0.2",
            "naive stiff 0.9 30.0 0.3",
            "naive stiff 0.9 60.0 0.2",
            "naive stiff 0.9 60.0 0.3",
        ]
    );
    // The lean reaches the follower (the ideal backend has no friction, so only the lean moves
    // its runs): the naive baseline's simulated time differs between the leans, not the
    // frictions (measured 9.00 s at 30°, 9.08 s at 60°), and the twin's not with friction.
    let sim = |i: usize| rows[i][col("sim_time_mean_s")].clone();
    assert_ne!(sim(8), sim(10));
    assert_eq!(sim(8), sim(12));
    assert_eq!(sim(10), sim(14));
    assert_eq!(sim(0), sim(4));
    // One band per strategy, friction and drive, over tau0 × lean.
    let b = bands(&o);
    assert_eq!(b.len(), 1 + 4, "{b:?}");
    assert!(
        b[1].starts_with("  pushing mu_s 0.3 mu_k 0.24 drive stiff: best ")
            && b[1].contains("(0.2, 30)")
            && b[1].contains("(0.3, 60)"),
        "{b:?}"
    );
    assert!(b[3].contains("naive mu_s 0.3") && b[3].contains("(0.2, 30)"));
    // The pictures are SVG and say what they show.
    for p in [&plot, &jam, &slip] {
        let svg = std::fs::read_to_string(p).unwrap();
        assert!(
            svg.starts_with("<svg") && svg.trim_end().ends_with("</svg>"),
            "{}",
            p.display()
        );
    }
    let map = std::fs::read_to_string(&jam).unwrap();
    for needle in [
        "pushing, stiff drive",
        "mu = cot(lean)",
        "lean (°)",
        "mu_s (static friction)",
        "jam episodes per run",
    ] {
        assert!(map.contains(needle), "`{needle}` not in the jam map");
    }
    assert!(
        !map.contains("naive, stiff drive"),
        "the jam map shows pushing and pulling only"
    );
    let st = std::fs::read_to_string(&slip).unwrap();
    assert!(
        st.contains("mu_s − mu_k")
            && st.contains("pushing, stiff drive")
            && st.contains("naive, stiff drive")
    );
    let p = std::fs::read_to_string(&plot).unwrap();
    assert!(
        p.contains("pushing mu_s 0.3 mu_k 0.24 lean 30°"),
        "one line per lean"
    );
}

#[test]
fn bad_leans_and_drives_are_one_line_and_exit_2() {
    let dir = common::scratch("bad");
    let out = dir.join("s.csv");
    let base = ["--mu-s", "0.3", "--tau0", "0.3"];
    for (lean, rule) in [
        ("0", "0 is outside 0 < lean < 90 (degrees)"),
        ("30,90", "90 is outside 0 < lean < 90"),
        ("-5", "-5 is outside"),
        ("thirty", "`thirty` is not a finite number"),
    ] {
        let flag = format!("--lean={lean}");
        let o = sweep(&base, &[&flag, "--out", s(&out)]);
        refused(&o, &["command line: --lean: ", rule]);
    }
    let o = sweep(&base, &["--drive", "stiff,soft", "--out", s(&out)]);
    refused(
        &o,
        &["command line: --drive: `soft` is neither stiff nor compliant"],
    );
    let o = sweep(
        &base,
        &[
            "--strategy",
            "naive",
            "--jam-map",
            s(&dir.join("j.svg")),
            "--out",
            s(&out),
        ],
    );
    refused(&o, &["--jam-map", "no pushing or pulling"]);
    // A drive goes through the config's validation: an underdamped compliant gain set loads
    // (the stiff drive is the active one) but a grid point on it is refused, before any run.
    let config = dir.join("soft.toml");
    std::fs::write(
        &config,
        "[rig]\ncompliant = { kp_n_per_m = 200.0, kd_ns_per_m = 1.0 }\n",
    )
    .unwrap();
    let o = pullsense(&[
        "--config",
        s(&config),
        "sweep",
        "--worlds",
        "worlds/v-groove.toml",
        "--mu-s",
        "0.3",
        "--tau0",
        "0.3",
        "--drive",
        "stiff,compliant",
        "--out",
        s(&out),
    ]);
    refused(
        &o,
        &[
            "command line: grid point pulling drive compliant mu_s 0.3",
            "rig.compliant.kd_ns_per_m",
            "damping ratio",
        ],
    );
    assert!(
        !out.exists() && !dir.join("s.runs.jsonl").exists(),
        "nothing ran"
    );
}

#[test]
fn a_sharded_resumed_lean_sweep_merges_to_the_one_machine_sweep() {
    let dir = common::scratch("shard");
    let grid = [
        "--mu-s",
        "0.6",
        "--tau0",
        "0.3",
        "--lean",
        "30,45,60",
        "--strategy",
        "pulling,pushing",
    ];
    let (one, jam_one) = (dir.join("one.csv"), dir.join("one.svg"));
    let first = sweep(&grid, &["--out", s(&one), "--jam-map", s(&jam_one)]);
    ok(&first);
    // 2 strategies × 3 leans over one world, in 2 shards; shard 2 is cut after one record and
    // resumed.
    let files: Vec<PathBuf> = (1..=2)
        .map(|k| dir.join(format!("runs-{k}.jsonl")))
        .collect();
    for (k, f) in files.iter().enumerate() {
        ok(&sweep(
            &grid,
            &["--shard", &format!("{}/2", k + 1), "--runs", s(f)],
        ));
    }
    let whole = std::fs::read_to_string(&files[1]).unwrap();
    assert_eq!(whole.lines().count(), 1 + 3, "the header and three records");
    let kept: Vec<&str> = whole.lines().take(2).collect();
    std::fs::write(&files[1], kept.join("\n") + "\n").unwrap();
    let o = sweep(
        &grid,
        &["--shard", "2/2", "--runs", s(&files[1]), "--resume"],
    );
    ok(&o);
    assert!(
        text(&o.stderr).contains("1 of 3 runs already done"),
        "{}",
        text(&o.stderr)
    );
    let merged = dir.join("merged.jsonl");
    ok(&pullsense(&[
        "merge",
        "--out",
        s(&merged),
        s(&files[0]),
        s(&files[1]),
    ]));
    assert_eq!(
        common::records_without_wall_time(&merged),
        common::records_without_wall_time(&dir.join("one.runs.jsonl"))
    );
    let (two, jam_two) = (dir.join("two.csv"), dir.join("two.svg"));
    let second = sweep(
        &grid,
        &[
            "--from-runs",
            s(&merged),
            "--out",
            s(&two),
            "--jam-map",
            s(&jam_two),
        ],
    );
    ok(&second);
    assert_eq!(csv_rows(&two), csv_rows(&one));
    assert_eq!(csv_rows(&one).len(), 1 + 6);
    assert_eq!(bands(&second), bands(&first));
    assert_eq!(
        std::fs::read_to_string(&jam_two).unwrap(),
        std::fs::read_to_string(&jam_one).unwrap()
    );
    // The lean is part of the batch's identity: other leans cannot report or finish these runs.
    let other = [
        "--mu-s",
        "0.6",
        "--tau0",
        "0.3",
        "--lean",
        "30,50,60",
        "--strategy",
        "pulling,pushing",
    ];
    let o = sweep(
        &other,
        &["--from-runs", s(&merged), "--out", s(&dir.join("x.csv"))],
    );
    refused(&o, &["merged.jsonl", "settings differ", "lean"]);
    let o = sweep(&other, &["--out", s(&one), "--resume"]);
    refused(&o, &["one.runs.jsonl", "line 2", "settings differ"]);
}

#[test]
fn the_drive_axis_reaches_the_rig() {
    // The physics backend on a 4-primitive budget: a few motions per run, enough for the gains
    // to show (16 runs in about 2 s).
    let dir = common::scratch("drive");
    let config = dir.join("short.toml");
    std::fs::write(&config, "[planner]\nmax_primitives = 4\n").unwrap();
    let out = dir.join("d.csv");
    let (jam, slip) = (dir.join("j.svg"), dir.join("ss.svg"));
    let o = pullsense(&[
        "--config",
        s(&config),
        "sweep",
        "--worlds",
        "worlds/v-groove.toml",
        "--threads",
        "1",
        "--mu-s",
        "0.6,0.9",
        "--tau0",
        "0.3",
        "--lean",
        "30,60",
        "--strategy",
        "pulling,pushing",
        "--drive",
        "stiff,compliant",
        "--out",
        s(&out),
        "--jam-map",
        s(&jam),
        "--stick-slip-plot",
        s(&slip),
    ]);
    ok(&o);
    let (head, rows) = csv(&out);
    let col = |name: &str| head.iter().position(|h| h == name).unwrap();
    assert_eq!(rows.len(), 16);
    assert_eq!(
        head[head.len() - 2..],
        ["jam_phi_mean_deg", "wall_time_mean_s"]
    );
    // Per strategy: 4 stiff rows, then 4 compliant ones, the same friction and lean order.
    for strategy in [0, 8] {
        for i in 0..4 {
            let (stiff, soft) = (&rows[strategy + i], &rows[strategy + 4 + i]);
            assert_eq!(
                (stiff[col("drive")].as_str(), soft[col("drive")].as_str()),
                ("stiff", "compliant")
            );
            assert_eq!(stiff[col("lean_deg")], soft[col("lean_deg")]);
            assert_eq!(stiff[col("mu_s")], soft[col("mu_s")]);
        }
        // The gains move the arm: the same motions take another time on the other drive.
        let sim = |i: usize| rows[strategy + i][col("sim_time_mean_s")].clone();
        assert!((0..4).all(|i| sim(i) != sim(4 + i)), "{rows:?}");
    }
    // The jam angle is there exactly where jams with a tip contact are (never without a jam).
    for r in &rows {
        if r[col("jams_mean")] == "0.0" {
            assert_eq!(r[col("jam_phi_mean_deg")], "", "{r:?}");
        } else if !r[col("jam_phi_mean_deg")].is_empty() {
            let phi: f64 = r[col("jam_phi_mean_deg")].parse().unwrap();
            assert!((0.0..=90.0).contains(&phi), "{r:?}");
        }
    }
    // One band per strategy, friction and drive.
    assert_eq!(bands(&o).len(), 1 + 8);
    let map = std::fs::read_to_string(&jam).unwrap();
    for panel in [
        "pushing, stiff drive",
        "pulling, stiff drive",
        "pushing, compliant drive",
        "pulling, compliant drive",
    ] {
        assert!(map.contains(panel), "no panel `{panel}`");
    }
    let st = std::fs::read_to_string(&slip).unwrap();
    assert!(st.starts_with("<svg") && st.contains("pulling, compliant drive"));
}

#[test]
fn the_sensing_axis_reaches_the_rig_and_other_commands_take_one_profile() {
    // Physics on a short budget: enough motions for the skin's noise and debounce to show.
    let dir = common::scratch("sensing");
    let config = dir.join("short.toml");
    std::fs::write(&config, "[planner]\nmax_primitives = 12\n").unwrap();
    let out = dir.join("n.csv");
    let runs = dir.join("n.runs.jsonl");
    let o = pullsense(&[
        "--config",
        s(&config),
        "--sensing",
        "ideal,skin-arm*2",
        "sweep",
        "--worlds",
        "worlds/v-groove.toml",
        "--threads",
        "1",
        "--mu-s",
        "0.6",
        "--tau0",
        "0.2,0.3",
        "--out",
        s(&out),
    ]);
    ok(&o);
    let (head, rows) = csv(&out);
    let col = |name: &str| head.iter().position(|h| h == name).unwrap();
    // Sensing is outside the friction and tau0 axes: both tau0 under ideal, then under the skin.
    let cells: Vec<(&str, &str)> = rows
        .iter()
        .map(|r| (r[col("sensing")].as_str(), r[col("tau0")].as_str()))
        .collect();
    assert_eq!(
        cells,
        [
            ("ideal", "0.2"),
            ("ideal", "0.3"),
            ("skin-arm*2", "0.2"),
            ("skin-arm*2", "0.3")
        ]
    );
    // Each run records the profile it ran under, and the skin changes what the runs do.
    let recorded: Vec<String> = std::fs::read_to_string(&runs)
        .unwrap()
        .lines()
        .skip(1)
        .map(|l| {
            let v: serde_json::Value = serde_json::from_str(l).unwrap();
            v["sensing"].as_str().unwrap().to_string()
        })
        .collect();
    assert_eq!(recorded, ["ideal", "ideal", "skin-arm*2", "skin-arm*2"]);
    let sim = |i: usize| rows[i][col("sim_time_mean_s")].clone();
    assert!(sim(0) != sim(2) || sim(1) != sim(3), "{rows:?}");
    let stdout = text(&o.stdout);
    assert!(stdout.contains("sensing skin-arm*2:"), "{stdout}");
    // A list is a sweep's axis; a batch takes one profile.
    let o = pullsense(&[
        "--sensing",
        "ideal,skin-arm",
        "batch",
        "--worlds",
        "worlds/v-groove.toml",
        "--out",
        s(&dir.join("b.jsonl")),
    ]);
    refused(&o, &["--sensing", "2 profiles", "sweep"]);
}
