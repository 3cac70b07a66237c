//! One job of a batch (a world with its settings) and the record it leaves.

use super::BatchTag;
use crate::eval::{RunRecord, RunSettings};
use crate::world::World;
use serde::{Deserialize, Serialize};
use std::sync::Arc;

/// One run to do: its place in the batch, the world and the settings.
#[derive(Debug, Clone)]
pub struct BatchJob {
    /// Position in the batch; records are sorted by it.
    pub index: u64,
    /// The world.
    pub world: Arc<World>,
    /// Backend, strategy, configuration and seed.
    pub settings: RunSettings,
}

impl BatchJob {
    /// One job per world, all with `settings`, indexed in order from 0.
    pub fn for_worlds(
        worlds: impl IntoIterator<Item = Arc<World>>,
        settings: &RunSettings,
    ) -> Vec<BatchJob> {
        worlds
            .into_iter()
            .enumerate()
            .map(|(i, world)| BatchJob {
                index: i as u64,
                world,
                settings: settings.clone(),
            })
            .collect()
    }

    /// Every world under every settings in `grid`: the `g`-th settings' run of world `w` has
    /// index `g · worlds.len() + w` (the layout sweeps and ablations read their rows from).
    pub fn for_grid(grid: &[RunSettings], worlds: &[Arc<World>]) -> Vec<BatchJob> {
        let n = worlds.len() as u64;
        grid.iter()
            .enumerate()
            .flat_map(|(g, settings)| {
                worlds.iter().enumerate().map(move |(w, world)| BatchJob {
                    index: g as u64 * n + w as u64,
                    world: world.clone(),
                    settings: settings.clone(),
                })
            })
            .collect()
    }
}

/// One line of a batch file: the `pullsense run --json` record plus its `index` and the batch's
/// identity.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct BatchRecord {
    /// Position in the batch.
    pub index: u64,
    /// The run record (flattened: its fields sit beside `index`).
    #[serde(flatten)]
    pub run: RunRecord,
    /// The batch and shard this record belongs to (absent in files written before shards).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub batch: Option<BatchTag>,
}

impl BatchRecord {
    /// `None` when `other` records the same run (wall time aside, the one field allowed to
    /// differ between two runs of one job); else the first field that differs, with both values.
    pub fn differs_from(&self, other: &BatchRecord) -> Option<String> {
        let fields = |r: &BatchRecord| {
            let mut r = r.clone();
            r.run.wall_time_s = 0.0;
            match serde_json::to_value(&r).expect("records serialise") {
                serde_json::Value::Object(m) => m,
                _ => unreachable!("a record is an object"),
            }
        };
        let (a, b) = (fields(self), fields(other));
        let null = serde_json::Value::Null;
        a.keys()
            .chain(b.keys().filter(|k| !a.contains_key(*k)))
            .find_map(|k| {
                let (x, y) = (a.get(k).unwrap_or(&null), b.get(k).unwrap_or(&null));
                (x != y).then(|| format!("`{k}` is {x} here and {y} there"))
            })
    }
}
