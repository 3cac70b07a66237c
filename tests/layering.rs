//! The module boundaries of ARCHITECTURE.md, checked on the source: every `use` tree (grouped
//! imports, `super::` and `self::` included) and every inline `crate::…` path is resolved to the
//! crate's top-level module it names, and each module may name only the ones its layer allows.

mod common;

use std::collections::{BTreeMap, BTreeSet};

/// The library's files: `(module path, code with comments and strings blanked)`.
fn sources() -> Vec<(Vec<String>, String, String)> {
    let src = common::root().join("src");
    let files = common::rust_files(&src);
    files
        .into_iter()
        .map(|p| {
            let rel = p.strip_prefix(&src).unwrap();
            let mut module: Vec<String> = rel
                .with_extension("")
                .components()
                .map(|c| c.as_os_str().to_string_lossy().into_owned())
                .collect();
            if matches!(
                module.last().map(String::as_str),
                Some("mod" | "lib" | "main")
            ) {
                module.pop();
            }
            let text = std::fs::read_to_string(&p).unwrap();
            (module, rel.display().to_string(), strip(&text))
        })
        .collect()
}

/// `text` with comments, string and char literals replaced by spaces.
fn strip(text: &str) -> String {
    let b: Vec<char> = text.chars().collect();
    let mut out = String::with_capacity(text.len());
    let mut i = 0;
    while i < b.len() {
        let c = b[i];
        let next = b.get(i + 1).copied();
        if c == '/' && next == Some('/') {
            while i < b.len() && b[i] != '\n' {
                i += 1;
            }
        } else if c == '/' && next == Some('*') {
            let mut depth = 0;
            while i < b.len() {
                if b[i] == '/' && b.get(i + 1) == Some(&'*') {
                    depth += 1;
                    i += 2;
                } else if b[i] == '*' && b.get(i + 1) == Some(&'/') {
                    depth -= 1;
                    i += 2;
                    if depth == 0 {
                        break;
                    }
                } else {
                    i += 1;
                }
            }
            out.push(' ');
        } else if c == 'r'
            && (next == Some('"') || next == Some('#'))
            && !ident(b.get(i.wrapping_sub(1)))
        {
            // Raw string r"…" or r#"…"#.
            let mut j = i + 1;
            let mut hashes = 0;
            while b.get(j) == Some(&'#') {
                hashes += 1;
                j += 1;
            }
            if b.get(j) != Some(&'"') {
                out.push(c);
                i += 1;
                continue;
            }
            j += 1;
            loop {
                if j >= b.len() {
                    break;
                }
                if b[j] == '"' && (0..hashes).all(|h| b.get(j + 1 + h) == Some(&'#')) {
                    j += 1 + hashes;
                    break;
                }
                j += 1;
            }
            out.push_str("\"\"");
            i = j;
        } else if c == '"' {
            i += 1;
            while i < b.len() && b[i] != '"' {
                if b[i] == '\\' {
                    i += 1;
                }
                i += 1;
            }
            i += 1;
            out.push_str("\"\"");
        } else if c == '\'' && next.is_some() && b.get(i + 2) == Some(&'\'') {
            out.push_str("' '");
            i += 3;
        } else if c == '\'' && next == Some('\\') {
            i += 2;
            while i < b.len() && b[i] != '\'' {
                i += 1;
            }
            i += 1;
            out.push_str("' '");
        } else {
            out.push(c);
            i += 1;
        }
    }
    out
}

fn ident(c: Option<&char>) -> bool {
    c.is_some_and(|c| c.is_alphanumeric() || *c == '_')
}

/// The leaf paths of a `use` tree such as `crate::{a::b, c::{d, e as f}, g::*}`.
fn expand(tree: &str) -> Vec<Vec<String>> {
    // One space between words; none around `::`, braces and commas; ` as ` kept.
    let words: Vec<&str> = tree.split_whitespace().collect();
    let mut tree = words.join(" ");
    for sep in ["::", "{", "}", ","] {
        tree = tree
            .replace(&format!(" {sep}"), sep)
            .replace(&format!("{sep} "), sep);
    }
    fn go(prefix: &[String], t: &str, out: &mut Vec<Vec<String>>) {
        // Split at top-level commas.
        let mut depth = 0;
        let mut start = 0;
        let mut parts = Vec::new();
        for (i, c) in t.char_indices() {
            match c {
                '{' => depth += 1,
                '}' => depth -= 1,
                ',' if depth == 0 => {
                    parts.push(&t[start..i]);
                    start = i + 1;
                }
                _ => {}
            }
        }
        parts.push(&t[start..]);
        for part in parts.into_iter().filter(|p| !p.is_empty()) {
            if let Some(open) = part.find('{') {
                let head = part[..open].trim_end_matches("::");
                let mut p = prefix.to_vec();
                p.extend(
                    head.split("::")
                        .filter(|s| !s.is_empty())
                        .map(str::to_string),
                );
                go(&p, &part[open + 1..part.len() - 1], out);
            } else {
                let path = part.split(" as ").next().unwrap();
                let mut p = prefix.to_vec();
                p.extend(
                    path.split("::")
                        .filter(|s| !s.is_empty())
                        .map(str::to_string),
                );
                out.push(p);
            }
        }
    }
    let mut out = Vec::new();
    go(&[], &tree, &mut out);
    out
}

/// Every path a file names: its `use` trees' leaves and its inline `crate::`/`super::` paths,
/// resolved to absolute paths within the crate (or left as they are for other crates).
fn named_paths(module: &[String], code: &str, modules: &BTreeSet<Vec<String>>) -> Vec<Vec<String>> {
    let mut paths = Vec::new();
    let mut rest = code;
    while let Some(i) = rest.find("use ") {
        let before = rest[..i].chars().last();
        let after = &rest[i + 4..];
        rest = after;
        if ident(before.as_ref()) {
            continue;
        }
        let Some(end) = after.find(';') else { break };
        paths.extend(expand(&after[..end]));
        rest = &after[end..];
    }
    // Inline paths: `crate::a::b`, `super::x`, `pullsense::a` (the binary), `rapier2d::…`.
    let words: Vec<&str> = code
        .split(|c: char| !(c.is_alphanumeric() || c == '_' || c == ':'))
        .filter(|w| w.contains("::"))
        .collect();
    let roots = ["crate::", "super::", "self::", "pullsense::", "rapier2d::"];
    // A word ending in `::` is the head of a grouped `use` tree, read above.
    let inline = words
        .into_iter()
        .filter(|w| roots.iter().any(|r| w.starts_with(r)) && !w.ends_with("::"));
    for w in inline {
        paths.push(
            w.split("::")
                .filter(|s| !s.is_empty())
                .map(str::to_string)
                .collect(),
        );
    }
    paths
        .into_iter()
        .filter_map(|p| resolve(module, p, modules))
        .collect()
}

/// An absolute path (`["crate", top, …]`, or an external crate's name first).
/// A path not starting with `crate`, `super` or `self` is relative when it names a submodule
/// of `module` (the 2018 edition's rule), and an external crate's otherwise.
fn resolve(
    module: &[String],
    p: Vec<String>,
    modules: &BTreeSet<Vec<String>>,
) -> Option<Vec<String>> {
    let first = p.first()?.as_str();
    let mut child = module.to_vec();
    child.push(first.to_string());
    if modules.contains(&child) {
        let mut out = vec!["crate".to_string()];
        out.extend(module.iter().cloned());
        out.extend(p);
        return Some(out);
    }
    match first {
        "crate" | "pullsense" => {
            let mut out = vec!["crate".to_string()];
            out.extend(p.into_iter().skip(1));
            Some(out)
        }
        "super" | "self" => {
            let mut base: Vec<String> = module.to_vec();
            let mut it = p.into_iter().peekable();
            while let Some(s) = it.peek() {
                match s.as_str() {
                    "super" => {
                        base.pop();
                    }
                    "self" => {}
                    _ => break,
                }
                it.next();
            }
            let mut out = vec!["crate".to_string()];
            out.extend(base);
            out.extend(it);
            Some(out)
        }
        _ => Some(p),
    }
}

/// For each top-level module, the other top-level modules (and external crates) it names.
fn graph() -> BTreeMap<String, BTreeMap<String, BTreeSet<String>>> {
    let mut g: BTreeMap<String, BTreeMap<String, BTreeSet<String>>> = BTreeMap::new();
    let files = sources();
    let modules: BTreeSet<Vec<String>> = files.iter().map(|f| f.0.clone()).collect();
    for (module, file, code) in files {
        let top = module.first().cloned().unwrap_or_else(|| "lib".to_string());
        for p in named_paths(&module, &code, &modules) {
            let target = if p[0] == "crate" {
                match p.get(1) {
                    Some(t) if *t != top => p[1..].join("::"),
                    _ => continue,
                }
            } else {
                p[0].clone()
            };
            g.entry(top.clone())
                .or_default()
                .entry(target)
                .or_default()
                .insert(file.clone());
        }
    }
    g
}

/// The crate-internal modules (and `rapier2d`) that `top` names, with the files naming each.
fn deps(top: &str) -> BTreeMap<String, BTreeSet<String>> {
    let known = [
        "batch", "config", "eval", "geometry", "ideal", "oracle", "planner", "probe", "render",
        "sim", "survey", "world", "rapier2d", "cli",
    ];
    graph()
        .remove(top)
        .unwrap_or_default()
        .into_iter()
        .filter(|(t, _)| known.contains(&t.split("::").next().unwrap()))
        .collect()
}

/// Panic unless every module `top` names is in `allowed` (a module, or `module::Item`).
fn assert_allowed(top: &str, allowed: &[&str]) {
    for (target, files) in deps(top) {
        let module = target.split("::").next().unwrap();
        let ok = allowed
            .iter()
            .any(|a| *a == module || target.starts_with(&format!("{a}::")) || target == *a);
        assert!(
            ok,
            "src/{top} names `{target}` (in {files:?}); allowed: {allowed:?}"
        );
    }
}

#[test]
fn the_parser_reads_grouped_and_relative_imports() {
    let modules: BTreeSet<Vec<String>> = [vec![
        "planner".to_string(),
        "explore".to_string(),
        "entry".to_string(),
    ]]
    .into();
    let paths = named_paths(
        &["planner".into(), "explore".into()],
        &strip(
            "use crate::{sim::{Rig, config::X}, oracle as o};\nuse super::area::Area;\n// use crate::world;\nlet s = \"crate::ideal::P\";\nlet t = crate::eval::run();\nuse entry::Thing;",
        ),
        &modules,
    );
    let joined: Vec<String> = paths.iter().map(|p| p.join("::")).collect();
    for want in [
        "crate::sim::Rig",
        "crate::sim::config::X",
        "crate::oracle",
        "crate::planner::area::Area",
        "crate::eval::run",
        "crate::planner::explore::entry::Thing",
    ] {
        assert!(
            joined.contains(&want.to_string()),
            "{want} not in {joined:?}"
        );
    }
    assert!(
        !joined
            .iter()
            .any(|p| p.contains("world") || p.contains("ideal")),
        "{joined:?}"
    );
}

#[test]
fn the_check_fires_on_a_forbidden_import() {
    // `eval` names far more than geometry: the check must fail on it (an instrument that
    // cannot fire proves nothing).
    let r = std::panic::catch_unwind(|| assert_allowed("eval", &["geometry"]));
    assert!(r.is_err());
}

#[test]
fn geometry_imports_nothing_of_the_crate() {
    assert_allowed("geometry", &[]);
}

#[test]
fn the_probe_interface_sees_only_geometry() {
    assert_allowed("probe", &["geometry"]);
}

#[test]
fn the_planner_sees_only_the_probe_interface() {
    assert_allowed("planner", &["geometry", "probe"]);
}

#[test]
fn worlds_and_the_oracle_sit_on_geometry() {
    assert_allowed("world", &["geometry"]);
    assert_allowed("oracle", &["geometry", "world"]);
}

#[test]
fn the_backends_never_call_the_oracle_or_the_planner() {
    // Nothing that drives a probe may depend on the ground truth.
    assert_allowed("sim", &["geometry", "world", "probe", "rapier2d"]);
    assert_allowed(
        "ideal",
        &[
            "geometry",
            "world",
            "probe",
            "sim::RigConfig",
            "sim::RigError",
            "sim::arm_layout",
            "sim::ProbeConfig",
        ],
    );
}

#[test]
fn config_gathers_the_layers_settings_and_calls_nothing() {
    // The oracle's resolution is a setting; the oracle itself is never called from config.
    assert_allowed(
        "config",
        &[
            "geometry",
            "sim",
            "planner::PlannerConfig",
            "planner::PassFamily",
            "planner::Fallback",
            "planner::rules::removed",
            "oracle::OracleConfig",
        ],
    );
}

#[test]
fn the_results_document_reads_records_and_never_runs_anything() {
    // The report renders what results files hold: it never drives a backend or a planner.
    assert_allowed(
        "report",
        &["batch", "config", "eval", "render", "world::Family"],
    );
    assert_allowed("build_info", &[]);
}

#[test]
fn only_sim_imports_rapier() {
    for (top, ds) in graph() {
        if top != "sim" {
            assert!(!ds.contains_key("rapier2d"), "src/{top} names rapier2d");
        }
    }
}

#[test]
fn batches_drive_runs_only_through_eval() {
    // The rules' registry (names and switches, no runs) gives the ablation its variants.
    assert_allowed(
        "batch",
        &["eval", "config", "world", "geometry", "planner::rules"],
    );
}

#[test]
fn only_the_cli_touches_files() {
    for (module, file, code) in sources() {
        if module.first().is_some_and(|m| m == "cli") {
            continue;
        }
        for banned in ["std::fs", "File::open", "File::create", "OpenOptions"] {
            assert!(
                !code.contains(banned),
                "src/{file} touches files ({banned})"
            );
        }
    }
}

#[test]
fn the_rules_never_reach_into_the_loop() {
    // A rule sees what its hook hands it (`planner::rules::hooks`), never the run's state: no
    // file of `planner/rules/` names the loop's module.
    let mut files = 0;
    for (module, file, code) in sources() {
        if module.len() >= 2 && module[0] == "planner" && module[1] == "rules" {
            files += 1;
            assert!(
                !code.contains("explore"),
                "{file} names the exploration loop"
            );
        }
    }
    assert!(files >= 16, "one file per rule: {files}");
}
