//! `tip-rotation`: the paper's second posture (Definition 1) for an area whose two ends one probe
//! posture found, made by turning the probe about its tip before `Area(G) = 0` is believed.

use super::super::area::{Area, Destination, Posture};
use super::super::reason::Reason;
use super::super::regions::one_posture;
use super::hooks::{Line, Motions, Rescue, Touch, free_side_turn};
use super::passes::{Acceptance, Entry, PassLine, entry_of};
use super::{Info, Invalid, PassFamily, positives};
use crate::geometry::{Segment, angle_of, turned};
use crate::probe::{Face, Insertion, MotionEnd, Sensors};
use serde::{Deserialize, Serialize};

/// The registry's entry.
pub(super) const INFO: Info = Info {
    what: "the paper's second posture (Definition 1) for an area whose two ends one posture found \
           (tip on one end, side within `eps` of the other), before a `W3` verdict and where `G` \
           is a segment. Back on the tip's end, the probe turns about its tip, joint to the free \
           side, in the steps `rules.tip-rotation.turns_rad` (0.1, 0.2, 0.35, 0.5 rad): back off \
           `motion.reapproach_back_m`, move round the arc, insert again; the first step that \
           meets anything else or misses the end stops it, and the probe leaves by the same path \
           reversed. The Theorem 1 line of the `G` bounded by the first posture and the widest \
           turn reached is flown as a pass; no step reached means `Area(G) = 0`, but only when \
           the turn met the surface (a contact anywhere but on the end it turns about) or the \
           arm's geometry ruled it out: a turn whose moves timed out or were blocked touching \
           nothing, or that a budget stopped, proves nothing, and the area stays unknown with \
           that reason. A line the arm cannot fly leaves the first posture's verdict standing.",
    why: "the paper calls such an area `W3` only after rotating about the tip, and a second \
          posture may open a line into it. A rotated probe may have no way out along its own \
          axis.",
    location: "`planner/rules/tip_rotation.rs`; `regions::one_posture`.",
};

/// `[planner.rules.tip-rotation]`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct Params {
    /// The turns of the one posture about its tip tried, smallest first, radians (each > 0);
    /// the widest the probe reaches makes the second posture.
    pub turns_rad: Vec<f64>,
}

impl Default for Params {
    fn default() -> Self {
        Params {
            turns_rad: vec![0.1, 0.2, 0.35, 0.5],
        }
    }
}

impl Params {
    pub(super) fn validate(&self) -> Result<(), Invalid> {
        positives("turns_rad", &self.turns_rad, "a turn")
    }
}

/// Before `Area(G) = 0` is believed for an area whose two ends one posture found (its tip on
/// one, its side along the other; [`one_posture`]): the second posture by turning the probe
/// about its tip ([`second_posture`]), and the Theorem 1 line of the `G` the two postures bound
/// (or its stand-in when the lid misses `G ∩ V`), flown as a pass. `Entered` with the contact
/// that line found between the ends; `Nothing` when no posture found both ends, when the probe
/// cannot turn (it met the surface turning: `Area(G) = 0`, the verdict stands), or when the line
/// finds nothing new or cannot be flown; `Undecided` when the motions that should have turned
/// the probe timed out or were blocked touching nothing (or a budget ran out before it turned).
/// `back_m` and `tol_m` are the re-approach's back-off and landing tolerance.
pub fn tip_rotation<M: Motions>(
    m: &mut M,
    area: &Area,
    lid: Segment,
    k: &Params,
    back_m: f64,
    tol_m: f64,
) -> Rescue {
    let probe_m = m.probe().arm().probe_m;
    let Some(end) = one_posture(area, probe_m, m.eps()) else {
        return Rescue::Nothing;
    };
    let q = match second_posture(m, area, end, k, back_m, tol_m) {
        Ok(Some(q)) => q,
        Ok(None) => return Rescue::Nothing,
        Err(reason) => return Rescue::Undecided(reason),
    };
    let rotated = match end {
        Destination::A => Area {
            posture_a: Some(q),
            ..*area
        },
        Destination::B => Area {
            posture_b: Some(q),
            ..*area
        },
    };
    let Some(entry) = entry_of(&rotated, lid) else {
        return Rescue::Nothing;
    };
    let (family, pass) = match entry {
        Entry::Theorem1(p) => (PassFamily::Theorem1, p),
        Entry::GvMiss(p) => (PassFamily::GvMiss, p),
    };
    let line = PassLine {
        family,
        on_lid: pass.on_lid,
        aim: pass.aim,
        accept: Acceptance::BetweenEnds,
    };
    // A line the arm cannot fly leaves the first posture's `Area(G) = 0` standing: that
    // verdict rests on the posture flown, not on this line.
    match m.enters(area, &line) {
        Some(p) => Rescue::Entered(p),
        None => Rescue::Nothing,
    }
}

/// Turn the probe whose tip found `area`'s end `end` about that tip, the joint to the free
/// side of the chord so its side lifts off the other end, through
/// `turns_rad`: the posture at the widest turn whose tip landed on the
/// end again, touching nothing else. `Ok(None)` when the probe could not turn at all (or
/// not get back on the end) because it met the surface; `Err(reason)` when the motions that
/// should have turned it failed as motions (timed out or blocked touching nothing) or a
/// budget ran out before it turned. The paper rotates until contact; here each
/// step backs the tip off `back`, moves the joint round the arc to the
/// next turn and inserts again, and the first step that meets anything, or whose tip lands
/// elsewhere, ends it.
fn second_posture<M: Motions>(
    m: &mut M,
    area: &Area,
    end: Destination,
    k: &Params,
    back: f64,
    tol: f64,
) -> Result<Option<Posture>, Reason> {
    let before = m.mark();
    let l = m.probe().arm().probe_m;
    let p = area.end_posture(end, l);
    let t0 = (p.contact - p.joint).normalize();
    let side = free_side_turn(area, p, l);
    // Back on the end along the posture's own line, or, where that line's probe meets the
    // other end on the way in (a round probe passes it within its radius), along the line
    // of the first turn.
    let turns = k.turns_rad.clone();
    let mut entered = None;
    for turn in std::iter::once(0.0).chain(turns.first().copied()) {
        let line = if turn == 0.0 { Line::Own } else { Line::Turned };
        let t = turned(t0, side * turn);
        // A turned posture the arm cannot take is no turn to try.
        if turn != 0.0 && !m.within_reach(p.contact - t * (l + back)) {
            continue;
        }
        if let Some(q) = m.reapproach(p, t, line, Touch::MustHold) {
            entered = Some((q, turn));
            break;
        }
    }
    // Whether the probe rests against the surface anywhere but on the end it turns about.
    let elsewhere = |s: &Sensors| {
        s.contacts
            .iter()
            .any(|c| c.face != Face::Tip || (s.contact_point(c) - p.contact).norm() >= tol)
    };
    let Some((mut second, first)) = entered else {
        // Met the surface getting back on the end: it cannot turn there.
        if elsewhere(m.probe().sensors()) {
            return Ok(None);
        }
        return match m.drive_failure_since(before) {
            Some(reason) => Err(reason),
            None => Ok(None),
        };
    };
    // A pose: end-joint position and probe angle.
    let at = |turn: f64| {
        let t = turned(t0, side * turn);
        (p.contact - t * (l + back), angle_of(t))
    };
    let backed_off = |s: &Sensors| (s.joint_pos - s.probe_dir * back, s.probe_angle());
    // Each turn the tip landed on the end at, from the line the probe came in on: the pose
    // it was inserted from and the pose `back` behind where the tip landed.
    let mut reached = vec![(first, backed_off(m.probe().sensors()))];
    let mut inserted_from = vec![at(first)];
    // Where a failed step left the probe: `None` at the last turn reached, `Some(None)`
    // stopped on the way to the next, `Some(Some(pose))` inserted from `pose` and landed
    // elsewhere.
    let mut failed = None;
    // Why no turn was made, when it was a failed motion or a budget, not the surface.
    let mut not_turned: Option<Reason> = None;
    for turn in turns.into_iter().filter(|&t| t > first) {
        if let Some(reason) = m.budget() {
            not_turned = Some(reason);
            break;
        }
        let from = at(turn);
        if !m.within_reach(from.0) {
            // The arm's geometry ends the turn here: it cannot take the next posture.
            break;
        }
        let moved = m.probe().move_free(back, from.0, from.1).end;
        m.flown(matches!(moved, MotionEnd::Timeout | MotionEnd::Blocked).then_some(moved));
        if moved != MotionEnd::Limit {
            // A turn that stopped against the surface could not turn; one that stopped
            // touching nothing is a failed motion.
            let touching = elsewhere(m.probe().sensors());
            if matches!(moved, MotionEnd::Timeout | MotionEnd::Blocked) && !touching {
                not_turned = m.drive_failure_since(before);
            }
            failed = Some(None);
            break;
        }
        let ins = m.probe().insert(Insertion::slow(back + tol));
        let stuck = matches!(ins.end, MotionEnd::Timeout | MotionEnd::Blocked);
        let in_contact = m.probe().sensors().in_contact();
        m.flown((stuck && !in_contact).then_some(ins.end));
        let s = m.probe().sensors();
        match Posture::tip_alone(s) {
            Some(q) if (q.contact - p.contact).norm() < tol => {
                second = q;
                reached.push((turn, backed_off(s)));
                inserted_from.push(from);
            }
            _ => {
                if stuck && !in_contact {
                    not_turned = m.drive_failure_since(before);
                }
                failed = Some(Some(from));
                break;
            }
        }
    }
    // Turn back to the line the probe came in on, which it can leave by (the rotated probe
    // may have no way out along its own axis), over the same path reversed: out along the
    // axis to the pose the tip was inserted from, then round to the pose behind the turn
    // before. Any other way back cuts the arc and may drive the tip or the side into the
    // surface. A touch on the way back is no failed motion of the search; a motion that
    // times out or is blocked is.
    let mut way_back = Vec::new();
    if let Some(Some(from)) = failed {
        way_back.push(from);
    }
    way_back.push(reached[reached.len() - 1].1);
    for i in (1..reached.len()).rev() {
        way_back.push(inserted_from[i]);
        way_back.push(reached[i - 1].1);
    }
    for (joint, angle) in way_back {
        let home = m.probe().move_free(0.0, joint, angle).end;
        m.flown(matches!(home, MotionEnd::Timeout | MotionEnd::Blocked).then_some(home));
        if home != MotionEnd::Limit {
            break;
        }
    }
    let turned_by = reached[reached.len() - 1].0;
    if turned_by == 0.0 {
        if let Some(reason) = not_turned {
            return Err(reason);
        }
        m.count_tip_rotation(false);
        return Ok(None);
    }
    m.count_tip_rotation(true);
    Ok(Some(second))
}
