//! `theorem1`: the paper's initial pass, Theorem 1's line into an area (a pass family so that what
//! it carries can be measured like the others').

use super::Info;
use super::passes::{Entry, LineContext};
use crate::geometry::Vec2;

/// The registry's entry.
pub(super) const INFO: Info = Info {
    what: "Theorem 1's line, through the middle of `lid ∩ G ∩ V` towards the middle of `AB` (or \
           the apex of two triangles).",
    why: "the paper's initial pass, switchable like the others so that what it carries can be \
          measured.",
    location: "`planner/rules/theorem1.rs`; `regions::initial_pass`.",
};

/// The line, when the lid meets `G ∩ V`.
pub(super) fn lines(ctx: &LineContext) -> Vec<(Vec2, Vec2)> {
    match ctx.entry {
        Entry::Theorem1(p) => vec![(p.on_lid, p.aim)],
        Entry::LidMissesGv => vec![],
    }
}
