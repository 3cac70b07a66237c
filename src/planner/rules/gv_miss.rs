//! `gv-miss`: Theorem 1's stand-in when the lid misses `G ∩ V`, so an area whose postures lie
//! barely above the lid still gets a first line.

use super::Info;
use super::passes::{Entry, LineContext};
use crate::geometry::Vec2;

/// The registry's entry.
pub(super) const INFO: Info = Info {
    what: "when the lid misses `G ∩ V`, the line from the lid point nearest `AB`'s middle towards \
           it.",
    why: "postures lying barely above the lid leave `G ∩ V` outside it, and Theorem 1 then has no \
          line for an area that may well be reachable.",
    location: "`planner/rules/gv_miss.rs`; `rules/passes.rs` `entry_of`.",
};

/// The stand-in line, when the area has no Theorem 1 line.
pub(super) fn lines(ctx: &LineContext) -> Vec<(Vec2, Vec2)> {
    match ctx.entry {
        Entry::GvMiss(p) => vec![(p.on_lid, p.aim)],
        Entry::Theorem1(_) => vec![],
    }
}
