//! pullsense: the pulling-motion tactile-sensing planner of Kaneko & Tsuji (WAFR 2000), tested
//! under rapier2d physics on hand-made and random concave worlds.
//!
//! Layers, each depending only on those before it: [`geometry`] → [`world`] → [`oracle`];
//! [`geometry`] → [`probe`] → [`sim`] → [`ideal`], and [`probe`] → [`planner`] (which sees only
//! the probe interface); [`config`] gathers their settings; [`replay`] records runs; [`eval`]
//! meets the planner's output with the oracle; [`batch`], [`render`] and [`survey`] build on
//! it. The binary's CLI sits on top and is the only code that touches files (ARCHITECTURE.md,
//! checked by `tests/layering.rs`).
#![warn(missing_docs)]

pub mod batch;
pub mod build_info;
pub mod config;
pub mod eval;
pub mod geometry;
pub mod ideal;
pub mod oracle;
pub mod planner;
pub mod probe;
pub mod render;
pub mod replay;
pub mod report;
pub mod sim;
pub mod survey;
pub mod world;
