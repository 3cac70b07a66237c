//! Runs a batch's jobs on a rayon pool, handing each record out as soon as its run ends.

use super::{BatchJob, BatchRecord};
use crate::eval::run_world;
use rayon::prelude::*;

/// Run every job whose index `skip` does not claim, on `threads` threads (0 = all cores), calling
/// `sink` with each record as its run finishes (in completion order, from any thread).
///
/// Each run is single-threaded and deterministic, so the records are the same for any thread
/// count. A run that panics or fails becomes a record with its status; the batch carries on.
pub fn run_batch(
    jobs: &[BatchJob],
    threads: usize,
    skip: &(dyn Fn(u64) -> bool + Sync),
    sink: &(dyn Fn(BatchRecord) + Sync),
) -> Result<(), rayon::ThreadPoolBuildError> {
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .thread_name(|i| format!("pullsense-batch-{i}"))
        .build()?;
    pool.install(|| {
        jobs.par_iter()
            .with_max_len(1)
            .filter(|j| !skip(j.index))
            .for_each(|job| {
                let out = run_world(&job.world, &job.settings);
                sink(BatchRecord {
                    index: job.index,
                    run: out.record,
                    batch: None,
                });
            });
    });
    Ok(())
}

/// Every job's record, in index order: [`run_batch`] on `threads` workers (0 = all cores),
/// collected. The records do not depend on `threads` (wall time aside).
pub fn run_all(jobs: &[BatchJob], threads: usize) -> Result<Vec<BatchRecord>, String> {
    let out = std::sync::Mutex::new(Vec::with_capacity(jobs.len()));
    run_batch(jobs, threads, &|_| false, &|r| {
        out.lock().unwrap_or_else(|p| p.into_inner()).push(r)
    })
    .map_err(|e| format!("starting {threads} worker threads: {e}"))?;
    let mut records = out.into_inner().unwrap_or_else(|p| p.into_inner());
    records.sort_by_key(|r| r.index);
    Ok(records)
}
