//! The replay page in a real browser (headless Chromium: Debian's `chromium`, which `.ci/run`
//! installs), and `replay` reproducing a record of a results file.

mod common;

use common::{root, run, text};
use std::path::{Path, PathBuf};
use std::process::Command;

/// The browser, or a failure saying how to get it (never a silent skip).
fn chromium() -> PathBuf {
    let candidates = [
        std::env::var("CHROMIUM").unwrap_or_default(),
        "chromium".into(),
        "chromium-browser".into(),
    ];
    for c in candidates.iter().filter(|c| !c.is_empty()) {
        if Command::new(c)
            .arg("--version")
            .output()
            .is_ok_and(|o| o.status.success())
        {
            return PathBuf::from(c);
        }
    }
    panic!(
        "headless Chromium is needed for this test and was not found: install it with \
         `apt-get install -y chromium` (.ci/run does), or set CHROMIUM to the browser"
    );
}

fn browse(page: &Path, hash: &str, extra: &[&str]) -> std::process::Output {
    let url = format!("file://{}{hash}", page.display());
    Command::new(chromium())
        .args([
            "--headless",
            "--no-sandbox",
            "--disable-gpu",
            "--hide-scrollbars",
            "--enable-logging=stderr",
            "--v=0",
        ])
        .args(extra)
        .arg(url)
        .output()
        .unwrap()
}

#[test]
fn the_physics_page_works_in_headless_chromium() {
    let dir = common::scratch("replay_page");
    let page = dir.join("v-groove.html");
    let world = root().join("worlds/v-groove.toml");
    let out = run(&[
        "run",
        world.to_str().unwrap(),
        "--backend",
        "physics",
        "--html",
        page.to_str().unwrap(),
    ]);
    assert!(out.status.success(), "{}", text(&out.stderr));
    let html = std::fs::read_to_string(&page).unwrap();
    // Each trace's end names the planner's case (v-groove is traced to both ends: Case 1).
    assert!(html.contains("· Case 1"), "the page names no tracing case");
    // Self-contained: nothing to fetch.
    for banned in ["<script src", "<link", "@import", "url(", "https://"] {
        assert!(!html.contains(banned), "the page names {banned}");
    }
    assert!(
        html.replace("http://www.w3.org/2000/svg", "")
            .find("http://")
            .is_none(),
        "the page names an http address"
    );

    // The page's own self-check: the slider moves the arm, stepping works, no script error.
    let dom = browse(&page, "#selftest", &["--dump-dom"]);
    let stdout = text(&dom.stdout);
    let stderr = text(&dom.stderr);
    let marker = "<pre id=\"selftest\">SELFTEST ";
    let start = stdout
        .find(marker)
        .unwrap_or_else(|| panic!("no self-test result in the page (script failed?): {stderr}"))
        + marker.len();
    let end = start + stdout[start..].find(" END").unwrap();
    let result: serde_json::Value = serde_json::from_str(&stdout[start..end]).unwrap();
    assert_eq!(result["errors"], serde_json::json!([]), "{result}");
    assert_eq!(result["arm_changed"], true, "{result}");
    assert_eq!(result["ok"], true, "{result}");
    assert!(result["frames"].as_u64().unwrap() > 10, "{result}");
    assert!(
        !stderr.contains("Uncaught") && !stderr.contains("console.error"),
        "the browser logged a script error: {stderr}"
    );

    // A screenshot that is not blank.
    let png = dir.join("v-groove.png");
    let shot = browse(
        &page,
        "#t=0.5",
        &[
            "--window-size=900,900",
            &format!("--screenshot={}", png.display()),
        ],
    );
    assert!(png.exists(), "no screenshot: {}", text(&shot.stderr));
    let decoder = png::Decoder::new(std::io::BufReader::new(std::fs::File::open(&png).unwrap()));
    let mut reader = decoder.read_info().unwrap();
    let mut buf = vec![0; reader.output_buffer_size().unwrap()];
    let info = reader.next_frame(&mut buf).unwrap();
    let px = info.color_type.samples();
    let colours: std::collections::HashSet<&[u8]> = buf[..info.buffer_size()].chunks(px).collect();
    assert!(
        info.width >= 800 && colours.len() > 20,
        "a {}x{} screenshot of {} colours",
        info.width,
        info.height,
        colours.len()
    );
}

#[test]
fn replay_reproduces_a_physics_record_and_refuses_one_it_does_not() {
    let dir = common::scratch("replay_cmd");
    let results = dir.join("b.jsonl");
    let world = root().join("worlds/v-groove.toml");
    let out = run(&[
        "batch",
        "--worlds",
        world.to_str().unwrap(),
        "random:1:pits@2",
        "--backend",
        "physics",
        "--out",
        results.to_str().unwrap(),
    ]);
    assert!(out.status.success(), "{}", text(&out.stderr));
    let page = dir.join("r.html");
    for index in ["0", "1"] {
        let out = run(&[
            "replay",
            results.to_str().unwrap(),
            "--index",
            index,
            "--html",
            page.to_str().unwrap(),
            "--worlds",
            root().join("worlds").to_str().unwrap(),
        ]);
        assert!(out.status.success(), "{}", text(&out.stderr));
        assert!(text(&out.stdout).contains("reproduces the record"));
        assert!(std::fs::read_to_string(&page).unwrap().contains("SELFTEST"));
    }
    // A record the rerun does not give (its coverage edited) is refused, with the field named.
    let edited: String = std::fs::read_to_string(&results)
        .unwrap()
        .lines()
        .map(|l| {
            let mut v: serde_json::Value = serde_json::from_str(l).unwrap();
            if v.get("pullsense_results").is_none() {
                v["coverage"] = serde_json::json!(0.5);
            }
            format!("{v}\n")
        })
        .collect();
    let bad = dir.join("edited.jsonl");
    std::fs::write(&bad, edited).unwrap();
    let _ = std::fs::remove_file(&page);
    let out = run(&[
        "replay",
        bad.to_str().unwrap(),
        "--index",
        "1",
        "--html",
        page.to_str().unwrap(),
    ]);
    assert_eq!(out.status.code(), Some(1), "{}", text(&out.stderr));
    let err = text(&out.stderr);
    assert!(
        err.contains("does not reproduce") && err.contains("coverage"),
        "{err}"
    );
    assert!(!page.exists());
    // An index that is not in the file is bad input.
    let out = run(&[
        "replay",
        results.to_str().unwrap(),
        "--index",
        "7",
        "--html",
        page.to_str().unwrap(),
    ]);
    assert_eq!(out.status.code(), Some(2));
}
