//! Worlds: the format-1 file, its validation into a [`World`], and the random world generator.
//!
//! This module never touches the file system: it parses text and writes text; the CLI reads and
//! writes the files.

mod error;
mod file;
mod generate;
#[allow(clippy::module_inception)]
mod world;

pub use error::{WorldError, WorldErrorKind};
pub use file::{WORLD_FORMAT, WORLD_KEYS, WorldFile};
pub use generate::{Family, generate};
pub use world::{DEFAULT_EPS, FLOOR_DEPTH, Lid, MAX_COORD, MAX_EPS, World};
