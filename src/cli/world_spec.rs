//! World specs on the command line: a file, a glob, a directory, or `random:N[:family][@seed]`.

use super::io::{bad, load_world};
use pullsense::batch::{RandomSpec, random_worlds};
use pullsense::world::World;
use std::path::{Path, PathBuf};

/// Every world the specs name, in order (a directory's and a glob's files sorted by path).
pub fn expand(specs: &[String]) -> anyhow::Result<Vec<World>> {
    let mut worlds = Vec::new();
    for spec in specs {
        if let Some(r) = RandomSpec::parse(spec) {
            worlds.extend(random_worlds(r.map_err(|e| bad(format!("--worlds: {e}")))?));
            continue;
        }
        for path in paths(spec)? {
            worlds.push(load_world(&path)?);
        }
    }
    if worlds.is_empty() {
        return Err(bad("--worlds: no world named"));
    }
    Ok(worlds)
}

fn paths(spec: &str) -> anyhow::Result<Vec<PathBuf>> {
    let p = Path::new(spec);
    if p.is_dir() {
        let mut files: Vec<PathBuf> = std::fs::read_dir(p)
            .map_err(|e| bad(format!("{spec}: cannot read directory: {e}")))?
            .filter_map(|e| e.ok().map(|e| e.path()))
            .filter(|f| f.extension().is_some_and(|x| x == "toml") && f.is_file())
            .collect();
        files.sort();
        if files.is_empty() {
            return Err(bad(format!("{spec}: directory holds no .toml world")));
        }
        return Ok(files);
    }
    if spec.contains(['*', '?', '[']) {
        let mut files: Vec<PathBuf> = glob::glob(spec)
            .map_err(|e| bad(format!("--worlds `{spec}`: bad glob: {e}")))?
            .filter_map(Result::ok)
            .filter(|f| f.is_file())
            .collect();
        files.sort();
        if files.is_empty() {
            return Err(bad(format!("--worlds `{spec}`: the glob matches no file")));
        }
        return Ok(files);
    }
    Ok(vec![p.to_path_buf()])
}
