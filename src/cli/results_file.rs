//! The JSON-lines results file of a batch: one record per line, appended and flushed as each run
//! finishes, read back to resume, and rewritten in index order when the batch ends.

use super::io::bad;
use anyhow::Context;
use pullsense::batch::{BatchJob, BatchRecord, BatchTag, Shard};
use std::collections::BTreeMap;
use std::fs::{File, OpenOptions};
use std::io::Write;
use std::path::{Path, PathBuf};
use std::sync::Mutex;

/// An open results file.
pub struct ResultsFile {
    path: PathBuf,
    file: Mutex<File>,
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

/// The records of a results file with their line numbers (from 1), and how many bytes of it they
/// fill: a torn last line (a kill mid-write) is dropped; any other line that is not a record is
/// bad input. A missing file has no records.
pub struct ReadRecords {
    /// The records, in file order.
    pub records: Vec<(usize, BatchRecord)>,
    /// The length of the file without a torn last line.
    pub keep_bytes: usize,
}

/// Read the records of `path` (see [`ReadRecords`]).
pub fn read_records(path: &Path) -> anyhow::Result<ReadRecords> {
    let shown = path.display().to_string();
    let text = match std::fs::read(path) {
        Ok(bytes) => {
            String::from_utf8(bytes).map_err(|_| bad(format!("{shown}: not UTF-8 text")))?
        }
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => String::new(),
        Err(e) => return Err(bad(format!("{shown}: cannot read: {e}"))),
    };
    let mut out = ReadRecords {
        records: Vec::new(),
        keep_bytes: 0,
    };
    let mut offset = 0usize;
    let lines: Vec<&str> = text.split_inclusive('\n').collect();
    for (i, line) in lines.iter().enumerate() {
        let last = i + 1 == lines.len();
        let body = line.trim();
        if !body.is_empty() {
            match serde_json::from_str::<BatchRecord>(body) {
                Ok(rec) => out.records.push((i + 1, rec)),
                // A kill mid-write leaves a torn last line: drop it.
                Err(_) if last && !line.ends_with('\n') => break,
                Err(e) => {
                    return Err(bad(format!(
                        "{shown}: line {}: not a run record: {e}",
                        i + 1
                    )));
                }
            }
        }
        offset += line.len();
        out.keep_bytes = offset;
    }
    Ok(out)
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
    /// Open `path` for `jobs` (in index order) of the batch `tag` names. On resume, every record
    /// must belong to this batch and shard (same index, world, backend, strategy, friction,
    /// torque, and batch identity); a torn last line from a kill is dropped.
    pub fn open(
        path: &Path,
        jobs: &[BatchJob],
        tag: &BatchTag,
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
        Ok(ResultsFile {
            path: path.to_path_buf(),
            file: Mutex::new(file),
            done,
        })
    }

    /// Append one record as a line and flush it to the file.
    pub fn append(&self, rec: &BatchRecord) -> anyhow::Result<()> {
        let mut line = serde_json::to_string(rec)?;
        line.push('\n');
        let mut f = self.file.lock().unwrap_or_else(|p| p.into_inner());
        f.write_all(line.as_bytes())
            .and_then(|_| f.flush())
            .with_context(|| format!("writing {}", self.path.display()))
    }

    /// Rewrite the file with `records` in index order (through a temporary file and a rename).
    pub fn finish(self, records: &[BatchRecord]) -> anyhow::Result<()> {
        let mut text = String::new();
        for r in records {
            text.push_str(&serde_json::to_string(r)?);
            text.push('\n');
        }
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
        && r.mu_s == cfg.mu_s
        && r.mu_k == cfg.mu_k
        && r.tau0 == cfg.tau0_nm;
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
