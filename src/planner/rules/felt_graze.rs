//! `felt-graze`: inside a pass, a touch that slid off is a tip contact when turning the probe
//! finds one way blocked by its tip (a face met at a grazing angle, which cannot keep the
//! preload).

use super::super::area::Posture;
use super::Info;
use crate::probe::Probe;

/// The registry's entry.
pub(super) const INFO: Info = Info {
    what: "a touch that slid off after the reinserts is a tip contact when the rotation-freedom \
           probe finds one way blocked by a tip contact; `W1` records where that contact was \
           sensed.",
    why: "a face met at a grazing angle cannot keep the preload, so the tip rests against it with \
          no force; one blocked way tells this from a tip that slipped off an edge into free \
          space. The blocking contact must be the tip's: a probe lying on a slope blocks the turn \
          with its side.",
    location: "`planner/rules/felt_graze.rs`; called from `explore/entry.rs` `Run::pass`; \
               `probe::RotationFreedom::blocked`.",
};

/// The tip rests at `at_tip` after a touch that did not hold: feel for the face with the
/// rotation-freedom probe. The touch, sensed on the surface where the blocked turn met it, when
/// exactly one way is blocked and only the tip blocks it.
pub fn felt_graze(probe: &mut dyn Probe, at_tip: Posture) -> Option<Posture> {
    let free = probe.rotation_freedom();
    let felt = free.blocked.as_ref().and_then(Posture::tip_alone)?;
    (free.ccw_free != free.cw_free).then_some(Posture {
        surface: felt.surface,
        ..at_tip
    })
}
