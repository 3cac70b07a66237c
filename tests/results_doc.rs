//! The results document matches the committed results files: `pullsense report --check`
//! re-renders every table and picture of `docs/results.md` from `docs/results/data/` (running
//! no physics) and must find nothing stale; a stale document, or an evaluation range missing
//! from the ledger, is caught.

mod common;

use common::{pullsense, s, scratch, text};
use std::path::Path;

#[test]
fn the_results_document_is_the_rendering_of_the_committed_files() {
    let o = pullsense(&["report", "docs/results/results.toml", "--check"]);
    assert_eq!(
        o.status.code(),
        Some(0),
        "{}{}",
        text(&o.stdout),
        text(&o.stderr)
    );
}

fn copy_tree(from: &Path, to: &Path) {
    std::fs::create_dir_all(to).unwrap();
    for e in std::fs::read_dir(from).unwrap() {
        let p = e.unwrap().path();
        let dest = to.join(p.file_name().unwrap());
        if p.is_dir() {
            copy_tree(&p, &dest);
        } else {
            std::fs::copy(&p, &dest).unwrap();
        }
    }
}

#[test]
fn a_stale_document_and_an_unlisted_evaluation_range_are_caught() {
    let dir = scratch("stale");
    let docs = dir.join("docs");
    copy_tree(&common::root().join("docs/results"), &docs.join("results"));
    copy_tree(&common::root().join("docs/figures"), &docs.join("figures"));
    let manifest = docs.join("results/results.toml");
    // Rendered afresh into the copy, the check reads nothing stale ...
    let o = pullsense(&["report", s(&manifest)]);
    assert_eq!(o.status.code(), Some(0), "{}", text(&o.stderr));
    let o = pullsense(&["report", s(&manifest), "--check"]);
    assert_eq!(o.status.code(), Some(0), "{}", text(&o.stderr));
    // ... and fires on a hand-edited table.
    let md = docs.join("results.md");
    let edited = std::fs::read_to_string(&md)
        .unwrap()
        .replacen("| runs |", "| runs! |", 1);
    std::fs::write(&md, edited).unwrap();
    let o = pullsense(&["report", s(&manifest), "--check"]);
    assert_eq!(o.status.code(), Some(1));
    assert!(
        text(&o.stderr).contains("results.md"),
        "{}",
        text(&o.stderr)
    );

    // A dataset of evaluation seeds that the ledger does not list is refused, naming the file
    // and the rule. (The header is edited to claim evaluation seeds: no evaluation world runs.)
    let runs = dir.join("dev.jsonl");
    let o = pullsense(&[
        "batch",
        "--worlds",
        "random:2:pits@90",
        "--backend",
        "ideal",
        "-o",
        s(&runs),
    ]);
    assert_eq!(o.status.code(), Some(0), "{}", text(&o.stderr));
    let body = std::fs::read_to_string(&runs).unwrap();
    let (head, rest) = body.split_once('\n').unwrap();
    let mut h: serde_json::Value = serde_json::from_str(head).unwrap();
    h["world_specs"] = serde_json::json!(["random:2:pits@5000000"]);
    let claimed = dir.join("eval/data/e.jsonl");
    std::fs::create_dir_all(claimed.parent().unwrap()).unwrap();
    std::fs::write(&claimed, format!("{h}\n{rest}")).unwrap();
    let m = dir.join("eval/results.toml");
    let manifest_text = "title = \"t\"\noutput = \"out.md\"\nfigures = \"fig\"\nfigures_link = \"fig\"\nledger = \"ledger.toml\"\n[[section]]\nid = \"a\"\ntitle = \"A\"\nkind = \"summary\"\ndata = [\"data/e.jsonl\"]\n";
    std::fs::write(&m, manifest_text).unwrap();
    std::fs::write(dir.join("eval/ledger.toml"), "").unwrap();
    common::refused(
        &pullsense(&["report", s(&m)]),
        &[
            "data/e.jsonl",
            "pits 5,000,000–5,000,001",
            "[rule: ledger-lists-every-range]",
        ],
    );
    // Listed with the commit that ran it, it renders.
    let commit = h["git_commit"].as_str().unwrap().to_string();
    std::fs::write(
        dir.join("eval/ledger.toml"),
        format!("[[range]]\nfamily = \"pits\"\nfirst = 5000000\nlast = 5000001\nbackend = \"ideal\"\ncommit = \"{}\"\ndate = \"2026-12-24\"\nmeasured = \"a test\"\n", &commit[..12.min(commit.len())]),
    )
    .unwrap();
    let o = pullsense(&["report", s(&m)]);
    assert_eq!(o.status.code(), Some(0), "{}", text(&o.stderr));
    let out = std::fs::read_to_string(dir.join("eval/out.md")).unwrap();
    assert!(
        out.contains("pits 5,000,000–5,000,001 seeds (evaluation)"),
        "{out}"
    );
}
