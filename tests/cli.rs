//! The command line end to end: exit codes, one-line errors, outputs.

mod common;

use common::{run, text};

#[test]
fn world_check_accepts_every_hand_made_world() {
    let files: Vec<String> = common::world_files()
        .iter()
        .map(|p| p.display().to_string())
        .collect();
    let mut args = vec!["world", "check"];
    args.extend(files.iter().map(|s| s.as_str()));
    let out = run(&args);
    assert_eq!(out.status.code(), Some(0), "{}", text(&out.stderr));
    assert_eq!(text(&out.stdout).lines().count(), files.len());
}

#[test]
fn world_check_refuses_each_bad_fixture_with_one_line_and_exit_2() {
    let dir = common::root().join("tests/fixtures/bad");
    for entry in std::fs::read_dir(&dir).unwrap() {
        let path = entry.unwrap().path();
        if path.extension().is_none_or(|e| e != "toml") {
            continue;
        }
        let out = run(&["world", "check", path.to_str().unwrap()]);
        let err = text(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{}: {err}", path.display());
        assert_eq!(err.lines().count(), 1, "{err}");
        assert!(
            err.contains(path.to_str().unwrap()) && err.contains("[rule: "),
            "{err}"
        );
        assert!(!err.contains("panicked"));
    }
    let out = run(&["world", "check", "/nonexistent/world.toml"]);
    assert_eq!(out.status.code(), Some(2));
}

#[test]
fn world_gen_is_byte_identical_and_valid() {
    let a = run(&["world", "gen", "--seed", "5", "--family", "undercut"]);
    let b = run(&["world", "gen", "--seed", "5", "--family", "undercut"]);
    assert_eq!(a.status.code(), Some(0));
    assert_eq!(a.stdout, b.stdout);
    let lib = pullsense::world::generate(5, pullsense::world::Family::Undercut).to_toml_string();
    assert_eq!(text(&a.stdout), lib);
    let dir = std::env::temp_dir().join(format!("pullsense-cli-{}", std::process::id()));
    let file = dir.join("w.toml");
    let out = run(&[
        "world",
        "gen",
        "--seed",
        "5",
        "--out",
        file.to_str().unwrap(),
    ]);
    assert_eq!(out.status.code(), Some(0));
    assert_eq!(
        run(&["world", "check", file.to_str().unwrap()])
            .status
            .code(),
        Some(0)
    );
    let bad = run(&["world", "gen", "--seed", "5", "--family", "caves"]);
    assert_eq!(bad.status.code(), Some(2));
    let _ = std::fs::remove_dir_all(dir);
}

#[test]
fn world_oracle_json_has_exactly_the_documented_shape() {
    let f = common::root().join("worlds/two-lids.toml");
    let out = run(&[
        "world",
        "oracle",
        f.to_str().unwrap(),
        "--json",
        "--probe-length",
        "0.3",
        "--probe-radius",
        "0",
    ]);
    assert_eq!(out.status.code(), Some(0), "{}", text(&out.stderr));
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let keys: Vec<&String> = v.as_object().unwrap().keys().collect();
    assert_eq!(keys, ["lids", "probe_length_m", "probe_radius_m", "world"]);
    assert_eq!(v["world"], "two-lids");
    assert_eq!(v["probe_length_m"], 0.3);
    let lids = v["lids"].as_array().unwrap();
    assert_eq!(lids.len(), 2);
    let lk: Vec<&String> = lids[0].as_object().unwrap().keys().collect();
    assert_eq!(
        lk,
        [
            "a",
            "b",
            "contour_length_m",
            "touchable_length_m",
            "untouchable"
        ]
    );
    let bad = run(&[
        "world",
        "oracle",
        f.to_str().unwrap(),
        "--probe-radius",
        "-1",
    ]);
    assert_eq!(bad.status.code(), Some(2));
    assert!(text(&bad.stderr).contains("--probe-radius"));
}

#[test]
fn world_render_draws_an_svg_with_a_legend() {
    let f = common::root().join("worlds/undercut-pocket.toml");
    let dir = std::env::temp_dir().join(format!("pullsense-render-{}", std::process::id()));
    let svg = dir.join("w.svg");
    let out = run(&[
        "world",
        "render",
        f.to_str().unwrap(),
        "--svg",
        svg.to_str().unwrap(),
    ]);
    assert_eq!(out.status.code(), Some(0), "{}", text(&out.stderr));
    let s = std::fs::read_to_string(&svg).unwrap();
    assert!(s.starts_with("<svg") && s.trim_end().ends_with("</svg>"));
    for label in [
        "never touchable",
        "touchable",
        "A0",
        "B0",
        "mm</text>",
        "lid A0B0",
    ] {
        assert!(s.contains(label), "missing {label}");
    }
    let _ = std::fs::remove_dir_all(dir);
}

#[test]
fn bad_config_is_refused_with_exit_2() {
    let dir = std::env::temp_dir().join(format!("pullsense-cfg-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let cfg = dir.join("c.toml");
    std::fs::write(&cfg, "[rig.probe]\nradius_m = 0.5\n").unwrap();
    let out = run(&[
        "--config",
        cfg.to_str().unwrap(),
        "world",
        "survey",
        "--count",
        "2",
    ]);
    assert_eq!(out.status.code(), Some(2));
    let err = text(&out.stderr);
    assert!(
        err.contains("c.toml") && err.contains("rig.probe.radius_m"),
        "{err}"
    );
    let _ = std::fs::remove_dir_all(dir);
    let ok = run(&["world", "survey", "--count", "3", "--threads", "1"]);
    assert_eq!(ok.status.code(), Some(0), "{}", text(&ok.stderr));
}

#[test]
fn rig_demo_runs_every_primitive_and_draws_the_postures() {
    let f = common::root().join("worlds/v-groove.toml");
    let dir = std::env::temp_dir().join(format!("pullsense-demo-{}", std::process::id()));
    let svg = dir.join("demo.svg");
    let out = run(&[
        "rig",
        "demo",
        f.to_str().unwrap(),
        "--svg",
        svg.to_str().unwrap(),
    ]);
    assert_eq!(out.status.code(), Some(0), "{}", text(&out.stderr));
    let stdout = text(&out.stdout);
    for step in [
        "insert",
        "swing",
        "rotate back half",
        "trace (pull)",
        "move free",
        "pushing slide",
    ] {
        assert!(stdout.contains(step), "missing {step} in\n{stdout}");
    }
    assert!(
        stdout.contains("Contact"),
        "the insertion touched nothing:\n{stdout}"
    );
    let s = std::fs::read_to_string(&svg).unwrap();
    assert!(s.contains("probe postures") && s.matches("<polyline").count() > 6);
    let _ = std::fs::remove_dir_all(dir);
}
