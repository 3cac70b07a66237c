//! The JSON-lines results file of a batch: its header first, then one record per line, appended
//! and flushed as each run finishes, read back to resume, and rewritten in index order when the
//! batch ends.

use super::io::bad;
use super::results_read::read_records;
use anyhow::Context;
use pullsense::batch::{
    BatchJob, BatchRecord, BatchTag, ResultsHeader, Shard, header_line, record_line, results_text,
};
use pullsense::eval::round_to_record;
use std::collections::BTreeMap;
use std::fs::{File, OpenOptions};
use std::io::Write;
use std::path::{Path, PathBuf};
use std::sync::Mutex;

/// An open results file.
pub struct ResultsFile {
    path: PathBuf,
    file: Mutex<File>,
    header: ResultsHeader,
    /// Records already in the file (resumed), by index.
    pub done: BTreeMap<u64, BatchRecord>,
}

/// How to treat an existing file.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Existing {
    /// Refuse to touch a file that already holds records.
    Refuse,
    /// Keep its records and append the missing ones.
    Resume,
    /// Start it afresh.
    Overwrite,
}

impl Existing {
    /// From the `--resume` and `--overwrite` flags (clap keeps them exclusive).
    pub fn from_flags(resume: bool, overwrite: bool) -> Existing {
        match (resume, overwrite) {
            (true, _) => Existing::Resume,
            (_, true) => Existing::Overwrite,
            _ => Existing::Refuse,
        }
    }
}

/// The records of `path`, which must hold every one of `jobs` (`--from-runs`): each checked as on
/// resume, in index order.
pub fn read_complete(
    path: &Path,
    jobs: &[BatchJob],
    tag: &BatchTag,
) -> anyhow::Result<Vec<BatchRecord>> {
    let shown = path.display().to_string();
    if !path.exists() {
        return Err(bad(format!("{shown}: no such file")));
    }
    let mut done = BTreeMap::new();
    for (line, rec) in read_records(path)?.records {
        check_belongs(&shown, line, &rec, jobs, tag)?;
        done.entry(rec.index).or_insert(rec);
    }
    if let Some(job) = jobs.iter().find(|j| !done.contains_key(&j.index)) {
        return Err(bad(format!(
            "{shown}: index {} (`{}`) is missing: the file holds {} of the {} runs; merge every shard first",
            job.index,
            job.world.name(),
            done.len(),
            jobs.len()
        )));
    }
    Ok(done.into_values().collect())
}

impl ResultsFile {
    /// Open `path` for `jobs` (in index order) of the batch `tag` names, under `header`. On
    /// resume, the file's header must be this build's and this batch's, and every record must
    /// belong to this batch and shard (same index, world, backend, strategy, friction, torque,
    /// and batch identity); a torn last line from a kill is dropped.
    pub fn open(
        path: &Path,
        jobs: &[BatchJob],
        tag: &BatchTag,
        header: &ResultsHeader,
        existing: Existing,
    ) -> anyhow::Result<Self> {
        let shown = path.display().to_string();
        if let Some(dir) = path.parent().filter(|d| !d.as_os_str().is_empty()) {
            std::fs::create_dir_all(dir).with_context(|| format!("creating {}", dir.display()))?;
        }
        let mut done = BTreeMap::new();
        let mut keep_bytes = 0usize;
        match existing {
            Existing::Refuse => {
                let held =
                    std::fs::read(path).is_ok_and(|b| b.iter().any(|c| !c.is_ascii_whitespace()));
                if held {
                    return Err(bad(format!(
                        "{shown}: already holds results; pass --resume to finish that batch or --overwrite to start again"
                    )));
                }
            }
            Existing::Overwrite => {}
            Existing::Resume => {
                let read = read_records(path)?;
                if !read.records.is_empty() || read.header.is_some() {
                    match &read.header {
                        None => {
                            return Err(bad(format!(
                                "{shown}: written by an older pullsense (results schema 1, no header); finish it with that version or pass --overwrite"
                            )));
                        }
                        Some(theirs) => {
                            if let Some(why) = theirs.build_differs(header) {
                                return Err(bad(format!(
                                    "{shown}: line 1: {why}; finish it with the build that started it, or pass --overwrite"
                                )));
                            }
                            if theirs.shard != header.shard {
                                return Err(bad(format!(
                                    "{shown}: line 1: the file holds shard {} of a batch split into {} shards, this is shard {}; resume with the same --shard",
                                    theirs.shard,
                                    theirs.shard.n(),
                                    header.shard
                                )));
                            }
                        }
                    }
                }
                for (line, rec) in read.records {
                    check_belongs(&shown, line, &rec, jobs, tag)?;
                    done.entry(rec.index).or_insert(rec);
                }
                keep_bytes = read.keep_bytes;
            }
        }
        let file = OpenOptions::new()
            .create(true)
            .write(true)
            .truncate(false)
            .open(path)
            .with_context(|| format!("opening {shown}"))?;
        file.set_len(if existing == Existing::Resume {
            keep_bytes as u64
        } else {
            0
        })
        .with_context(|| format!("truncating {shown}"))?;
        let mut file = file;
        use std::io::Seek;
        file.seek(std::io::SeekFrom::End(0))?;
        if keep_bytes == 0 {
            file.write_all(header_line(header).as_bytes())
                .and_then(|_| file.flush())
                .with_context(|| format!("writing {shown}"))?;
        }
        Ok(ResultsFile {
            path: path.to_path_buf(),
            file: Mutex::new(file),
            header: header.clone(),
            done,
        })
    }

    /// Append one record as a line and flush it to the file.
    pub fn append(&self, rec: &BatchRecord) -> anyhow::Result<()> {
        let line = record_line(rec);
        let mut f = self.file.lock().unwrap_or_else(|p| p.into_inner());
        f.write_all(line.as_bytes())
            .and_then(|_| f.flush())
            .with_context(|| format!("writing {}", self.path.display()))
    }

    /// Rewrite the file with its header and `records` in index order (through a temporary file
    /// and a rename).
    pub fn finish(self, records: &[BatchRecord]) -> anyhow::Result<()> {
        let text = results_text(Some(&self.header), records);
        let tmp = self.path.with_extension("jsonl.tmp");
        std::fs::write(&tmp, text).with_context(|| format!("writing {}", tmp.display()))?;
        std::fs::rename(&tmp, &self.path)
            .with_context(|| format!("renaming {} to {}", tmp.display(), self.path.display()))
    }
}

fn check_belongs(
    file: &str,
    line: usize,
    rec: &BatchRecord,
    jobs: &[BatchJob],
    tag: &BatchTag,
) -> anyhow::Result<()> {
    if let Some(theirs) = &rec.batch {
        let why = tag.differs_from(theirs).or_else(|| {
            (theirs.shard != tag.shard).then(|| {
                format!(
                    "it is from shard {}, this is shard {}",
                    theirs.shard, tag.shard
                )
            })
        });
        if let Some(why) = why {
            return Err(bad(format!(
                "{file}: line {line}: record index {} is not from this batch ({why}); resume with the same --worlds, settings and --shard",
                rec.index
            )));
        }
    }
    let Ok(at) = jobs.binary_search_by_key(&rec.index, |j| j.index) else {
        return Err(bad(format!(
            "{file}: line {line}: record index {} is not in this batch ({} runs{}); resume with the same --worlds, settings and --shard",
            rec.index,
            jobs.len(),
            if tag.shard == Shard::WHOLE {
                String::new()
            } else {
                format!(" in shard {}", tag.shard)
            }
        )));
    };
    let job = &jobs[at];
    let r = &rec.run;
    let cfg = &job.settings.config.rig;
    let same = r.world == job.world.name()
        && r.backend == job.settings.backend
        && r.strategy == job.settings.strategy
        && r.seed == job.settings.seed
        && r.mu_s == round_to_record(cfg.mu_s)
        && r.mu_k == round_to_record(cfg.mu_k)
        && r.tau0 == round_to_record(cfg.tau0_nm);
    if !same {
        return Err(bad(format!(
            "{file}: line {line}: record index {} is `{}` [{} {} seed {} mu_s {} mu_k {} tau0 {}], but this batch's index {} is `{}` [{} {} seed {} mu_s {} mu_k {} tau0 {}]; resume with the same --worlds and settings",
            rec.index,
            r.world,
            r.backend,
            r.strategy,
            r.seed,
            r.mu_s,
            r.mu_k,
            r.tau0,
            job.index,
            job.world.name(),
            job.settings.backend.name(),
            job.settings.strategy.name(),
            job.settings.seed,
            cfg.mu_s,
            cfg.mu_k,
            cfg.tau0_nm
        )));
    }
    Ok(())
}
