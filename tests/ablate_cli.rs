//! `pullsense ablate`: one variant per named rule, compared with the full planner on the same
//! worlds; a rule that never fires on them changes nothing, and one that carries a world does.

mod common;

#[test]
fn ablate_tables_every_rule_against_the_full_planner() {
    let dir = std::env::temp_dir().join(format!("pullsense-ablate-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let out = dir.join("abl.csv");
    let worlds = common::root().join("worlds");
    let args = [
        "ablate",
        "--worlds",
        &worlds.join("v-groove.toml").display().to_string(),
        &worlds.join("fig18-complex.toml").display().to_string(),
        "--backend",
        "ideal",
        "--threads",
        "2",
        "--out",
        &out.display().to_string(),
    ]
    .map(String::from);
    let r = common::run(&args.iter().map(String::as_str).collect::<Vec<_>>());
    let stdout = common::text(&r.stdout);
    assert!(r.status.success(), "{stdout}\n{}", common::text(&r.stderr));
    let rows: Vec<&str> = stdout.lines().filter(|l| l.starts_with("| ")).collect();
    // Header, full planner, every family, every fallback.
    let rules = pullsense::planner::PassFamily::ALL.len() + pullsense::planner::Fallback::ALL.len();
    assert_eq!(rows.len(), 1 + 1 + rules, "{stdout}");
    assert!(rows[1].contains("nothing (full planner)") && rows[1].contains("2/2"));
    // v-groove is entered by Theorem 1's first line and traced at once: the tilted retry never
    // fires, so leaving it out changes no run; on fig18-complex Theorem 1 does most of the work.
    let row = |name: &str| {
        *rows
            .iter()
            .find(|l| l.starts_with(&format!("| {name} |")))
            .unwrap()
    };
    assert!(
        row("tilted-retry").contains("| 2/2 | 0 |"),
        "{}",
        row("tilted-retry")
    );
    assert!(!row("theorem1").contains("| 2/2 |"), "{}", row("theorem1"));
    assert!(stdout.contains("candidates for removal"), "{stdout}");
    let csv = std::fs::read_to_string(&out).unwrap();
    assert_eq!(csv.lines().count(), 1 + 1 + rules);
    assert!(dir.join("abl.runs.jsonl").exists());
    std::fs::remove_dir_all(&dir).unwrap();
}
