//! One job of a batch (a world with its settings) and the record it leaves.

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
}

/// One line of a batch file: the `pullsense run --json` record plus its `index`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct BatchRecord {
    /// Position in the batch.
    pub index: u64,
    /// The run record (flattened: its fields sit beside `index`).
    #[serde(flatten)]
    pub run: RunRecord,
}
