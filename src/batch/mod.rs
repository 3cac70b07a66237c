//! Evaluation at scale: many runs in parallel, their summary, and parameter sweeps.
//!
//! The library side is file-free: jobs come in as worlds and settings, finished records go out
//! through a callback as each run ends (the CLI writes them to JSON lines and reads them back to
//! resume). Runs are independent and each is deterministic, so the records do not depend on the
//! thread count (wall time aside). A batch splits into shards by index (`shard.rs`) to run on
//! many machines; every record carries the batch's identity (`tag.rs`), so the shards' records
//! merge back into the one batch's (`merge.rs`) or are refused.

mod ablation;
mod band;
mod compare;
mod equivalence;
mod flat;
mod jam_map;
mod job;
mod merge;
mod old_files;
mod paired;
mod paired_bands;
mod race;
mod rank_tests;
mod results;
mod runner;
mod shard;
mod spec;
mod stats;
mod stick_slip;
mod summary;
mod sweep;
mod tag;

pub use ablation::{AblationRow, Variant, ablation_rows, same_result, variants};
pub use band::{BAND_TOLERANCE, Band, recommend_bands};
pub use compare::{
    CompareConfig, Comparison, Figure, FigureVerdict, Flip, SuccessVerdict, compare,
};
pub use equivalence::{Equivalence, Margins, equivalence, paired_difference_upper};
pub use flat::{FlatTable, cell_text, flat_table, flatten};
pub use jam_map::{JAM_MAP_STRATEGIES, JamCell, JamMap, JamPanel, jam_boundary};
pub use job::{BatchJob, BatchRecord};
pub use merge::{MergeError, ShardFile, merge_race_shards, merge_shards};
pub use paired::{Interval, binomial_half_cdf, mcnemar_exact, paired_bootstrap};
pub use paired_bands::{PairedBand, paired_bands};
pub use race::{Criterion, Dropped, Outcome, Race, RaceRules, Standing};
pub use rank_tests::{holm, wilcoxon_signed_rank};
pub use results::{
    Provenance, ResultsHeader, ResultsKind, ResultsText, SCHEMA_VERSION, decode_results_bytes,
    header_line, parse_results, record_line, results_text,
};
pub use runner::{run_all, run_batch};
pub use shard::{Shard, SlurmArrayEnv};
pub use spec::{RandomSpec, random_worlds};
pub use stats::{percentile, round_sig, wilson_interval};
pub use stick_slip::{StickSlipLine, stick_slip_lines};
pub use summary::{Summary, jam_phi_mean_deg, reasons, reasons_line};
pub use sweep::{
    GridPoint, Setting, SweepRow, drive_name, parse_drive, parse_list, sensing_name, sensing_words,
    settings, sweep_rows,
};
pub use tag::BatchTag;
