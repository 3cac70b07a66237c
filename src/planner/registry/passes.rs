//! The registry's entries for the pass families: what each family's lines are, why the family
//! exists and where its lines are made. An exhaustive match, so a family has exactly one entry.

use super::super::config::PassFamily;
use super::{Group, Rule, Switch};

/// The entry of pass family `p`.
pub(super) fn rule(p: PassFamily) -> Rule {
    let (what, why, location) = match p {
        PassFamily::Theorem1 => (
            "Theorem 1's line, through the middle of `lid ∩ G ∩ V` towards the middle of `AB` \
         (or the apex of two triangles).",
            "the paper's initial pass, switchable like the others so that what it carries can \
         be measured.",
            "`regions::initial_pass`; `passes.rs` `lines`.",
        ),
        PassFamily::GvMiss => (
            "when the lid misses `G ∩ V`, the line from the lid point nearest `AB`'s middle \
         towards it.",
            "postures lying barely above the lid leave `G ∩ V` outside it, and Theorem 1 then \
         has no line for an area that may well be reachable.",
            "`explore/mod.rs` `theorem1_entry`; `passes.rs` `lines`.",
        ),
        PassFamily::QuarterAims => (
            "from Theorem 1's lid point towards points 0.25 and 0.75 of `AB` \
         (`lines.quarter_aims`).",
            "a pass aimed at the middle can find only an end again (a convex corner near the \
         middle).",
            "`passes.rs` `lines`.",
        ),
        PassFamily::LidToMiddle => (
            "from lid points 0.2, 0.5, 0.8 towards `AB`'s middle (`lines.lid_to_middle`).",
            "a line from another side clears a corner that blocks Theorem 1's line.",
            "`passes.rs` `lines`.",
        ),
        PassFamily::LidDown => (
            "straight in along the lid's inward normal from lid points 0.35, 0.65 \
         (`lines.lid_down`).",
            "in a lid's own area whose middle pass failed, the quarter and middle aims lie on \
         the lid itself.",
            "`passes.rs` `lines`.",
        ),
        PassFamily::AboveChord => (
            "straight in above points 0.25, 0.5, 0.75 of `AB` (`lines.above_chord`).",
            "a chord lying along the lid's line (contour next to a lid end) leaves no other \
         line steep enough to cross it.",
            "`passes.rs` `lines`.",
        ),
        PassFamily::Fan => (
            "3 × 3 lines from lid points 0.1, 0.5, 0.9 through points 0.15, 0.5, 0.85 of `AB` \
         (`lines.fan_lid`, `lines.fan_chord`).",
            "a pocket behind a corner is often reachable only on a narrow band of lines.",
            "`passes.rs` `lines`.",
        ),
        PassFamily::Pivot => (
            "lines turned about chord points 1, 2, 4 `eps` from each end (`lines.pivot_eps`, \
         at most a quarter of the chord) by a ladder of turns (`pivot_steps` × \
         `pivot_step_eps`, at most `pivot_max_rad`) and by the steepest turn the lid \
         allows.",
            "behind a corner that stopped a probe (tip on one end, side on the corner at the \
         other) these reach past where that probe could; a sensed end lies a few `eps` \
         from its corner.",
            "`passes.rs` `pivot_lines`.",
        ),
        PassFamily::Graze => (
            "for each end `E` of `AB` and each lid end (0.25 `eps` inside it), the line from \
         that lid point passing `E` at 0.5 and 1 `eps` on the other end's side \
         (`lines.graze_offsets_eps`).",
            "behind a convex corner at `E`, the line from the far lid end grazing `E` is the \
         deepest any straight line from the lid reaches into the pocket; `pivot`'s lines \
         meet the corner itself.",
            "`passes.rs` `graze_lines`.",
        ),
    };
    Rule {
        name: p.name(),
        title: p.name(),
        group: Group::Passes,
        what,
        why,
        location,
        switch: Switch::Pass(p),
    }
}
