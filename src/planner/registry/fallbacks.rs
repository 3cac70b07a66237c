//! The registry's entries for the fallbacks: what each does, why it exists and where it lives. An
//! exhaustive match, so a fallback has exactly one entry.

use super::super::config::Fallback;
use super::{Group, Rule, Switch};

/// The entry of fallback `f`.
pub(super) fn rule(f: Fallback) -> Rule {
    let (what, why, location) = match f {
        Fallback::Reinsert => (
            "a pass whose first touch did not hold inserts on, up to `motion.reinserts` (2) \
         times.",
            "a tip that grazes an edge slips off it; inserting on finds the face behind.",
            "`explore/entry.rs` `Run::pass`.",
        ),
        Fallback::FeltGraze => (
            "a touch that slid off after the reinserts is a tip contact when the \
         rotation-freedom probe finds one way blocked by a tip contact; `W1` records \
         where that contact was sensed.",
            "a face met at a grazing angle cannot keep the preload, so the tip rests against \
         it with no force; one blocked way tells this from a tip that slipped off an edge \
         into free space. The blocking contact must be the tip's: a probe lying on a \
         slope blocks the turn with its side.",
            "`explore/entry.rs` `Run::pass`; `probe::RotationFreedom::blocked`.",
        ),
        Fallback::FlushClose => (
            "before a `W3` verdict on an area whose chord is shorter than 2 `eps` (or that a \
         touch shuts: `shut-narrow`), a pass's tip touch on the chord's middle half (within \
         `motion.chord_tol_eps`) closes it like a `W2` area; the touch joins `W1`.",
            "a new point must lie `same_point_eps_frac · eps` from both ends, so a chord just \
         over `eps` leaves a window a few tenths of a millimetre wide that a physical \
         tip's scatter misses; the touch shows the contour lies along the chord there.",
            "`explore/fallbacks.rs` `flush_point`, `Run::rescue`.",
        ),
        Fallback::EndTraces => (
            "before a `W3` verdict, trace from each end's posture towards the other end: on \
         its own line, then turned 0.05 and 0.1 rad to the free side \
         (`trace.end_trace_turns_rad`).",
            "a wall no pass line reaches, or meets only at grazing angles, can still be \
         followed from where the contour is known; the pulling torque holds what an \
         insertion cannot.",
            "`explore/fallbacks.rs` `Run::trace_from_ends`.",
        ),
        Fallback::TipRotation => (
            "the paper's second posture (Definition 1) for an area whose two ends one posture \
         found (tip on one end, side within `eps` of the other), before a `W3` verdict \
         and where `G` is a segment. Back on the tip's end, the probe turns about its \
         tip, joint to the free side, in the steps `trace.tip_rotation_turns_rad` (0.1, \
         0.2, 0.35, 0.5 rad): back off `motion.reapproach_back_m`, move round the arc, \
         insert again; the first step that meets anything else or misses the end stops \
         it, and the probe leaves by the same path reversed. The Theorem 1 line of the \
         `G` bounded by the first posture and the widest turn reached is flown as a pass; \
         no step reached means `Area(G) = 0`, but only when the turn met the surface (a \
         contact anywhere but on the end it turns about) or the arm's geometry ruled it \
         out: a turn whose moves timed out or were blocked touching nothing, or that a \
         budget stopped, proves nothing, and the area stays unknown with that reason. A \
         line the arm cannot fly leaves the first posture's verdict standing.",
            "the paper calls such an area `W3` only after rotating about the tip, and a \
         second posture may open a line into it. A rotated probe may have no way out \
         along its own axis.",
            "`explore/rotation.rs` `Run::tip_rotation`, `Run::second_posture`; \
         `regions::one_posture`.",
        ),
        Fallback::TiltedRetry => (
            "a first trace whose tip lifted off at once (Case 2-3, nothing traced) comes back \
         with the probe tilted along the pulling direction and traces again.",
            "the search can end with the probe near the surface's normal, where no pulling \
         direction keeps the tip down.",
            "`explore/cases/` `follow_up`; `explore/trace.rs` `Run::trace_leg`.",
        ),
        Fallback::WallHug => (
            "a first pulling trace that met a lid end at once (Case 2-2, nothing traced) \
         comes back to the point as the probe stood and pulls with the same torque and \
         destination, the joint `trace.hug_rad` (0.1 rad) off the probe's line away from \
         the pressed side.",
            "for a probe lying along a wall that runs down from a lid end, Theorem 4's \
         direction (`lean_rad` off the probe) drives the joint towards the wall and the \
         side meets the corner above; hugging draws the tip up the wall while the probe \
         leans slowly off it.",
            "`explore/cases/` `follow_up`; `tracing::hugging`.",
        ),
    };
    Rule {
        name: f.name(),
        title: f.name(),
        group: Group::Fallbacks,
        what,
        why,
        location,
        switch: Switch::Fallback(f),
    }
}
