//! Pictures: a small SVG canvas in world coordinates and the world view drawn on it.
//!
//! Rendering returns SVG text; the CLI writes it to a file.

mod arm_view;
mod exploration_view;
mod svg;
mod sweep_plot;
mod world_view;

pub use arm_view::render_arm;
pub use exploration_view::render_exploration;
pub use svg::{Style, SvgCanvas};
pub use sweep_plot::render_sweep;
pub use world_view::{WorldPalette, draw_world, legend, render_world};
