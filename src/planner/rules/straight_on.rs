//! `straight-on`: before a `W3` verdict, a pass contact refused only because its line passed close
//! by one of the area's ends, lying on the traced face going on straight past that end, enters the
//! area after all.
//!
//! What it changes, measured on development worlds on the physics backend (`pullsense batch
//! --worlds random:100:FAMILY@SEED`, with and without it): success on undercut 95 → 97 of 100
//! (@720000) and 96 → 97 (@740000), on slots 97 → 98 and 95 → 97, no run lost; shelves, pits and
//! mixed (@610000) unchanged. It fired in 21 and 21 undercut runs, 9 and 6 slots runs, 1 shelves,
//! 0 pits and 6 mixed runs of 100, and in none of 2,000 ideal ones (`random:500:FAMILY@730000`);
//! median robot time per metre on undercut rose 3% and 9%.

use super::super::area::{Area, Posture};
use super::hooks::{Motions, Rescue};
use super::passes::PassLine;
use super::{Info, Invalid, positive};
use serde::{Deserialize, Serialize};

/// The registry's entry.
pub(super) const INFO: Info = Info {
    what: "before a `W3` verdict, the first pass contact refused only by `round-an-end` (its line \
           passed within a probe diameter of an end) that lies within `rules.straight-on.reach_eps` \
           (2 `eps`) of that end on the straight continuation of the known contour through it \
           (two or more points of `W1` or of `W2` chords, reaching at least half that far behind \
           the end, within `rules.straight-on.tol_eps`, 0.25 `eps`, of one line): its pass line \
           is flown again, and if the tip holds within the re-approach tolerance of that contact, \
           the area goes on from there as from a new point.",
    why: "past a corner at the end, convex or concave, the traced face's continuation runs in free \
          space or in the solid, so a contact on it is the same face going on into the area. The \
          last millimetres of a floor under an overhang are met only by lines that pass that \
          close to the floor's last traced point: without it they were declared `W3`. Last before \
          the verdict, so it changes only areas that would otherwise be `W3`.",
    location: "`planner/rules/straight_on.rs`; `known::straight_through`; `explore/entry.rs`.",
};

/// `[planner.rules.straight-on]`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct Params {
    /// How far behind and past the end the straight face is looked for, in `eps` (> 0).
    pub reach_eps: f64,
    /// How far the sensed points and the contact may lie off the face's line, in `eps` (> 0).
    pub tol_eps: f64,
}

impl Default for Params {
    fn default() -> Self {
        Params {
            reach_eps: 2.0,
            tol_eps: 0.25,
        }
    }
}

impl Params {
    pub(super) fn validate(&self) -> Result<(), Invalid> {
        positive("reach_eps", self.reach_eps)?;
        positive("tol_eps", self.tol_eps)
    }
}

/// Enter `area` at `touch` (the entry search's straight-on contact and the pass line that met
/// it, if it had one): `Done` when that line's tip held there again and the loop went on from
/// it, else `Nothing`.
pub fn straight_on<M: Motions>(
    m: &mut M,
    area: &Area,
    touch: Option<(Posture, PassLine)>,
) -> Rescue {
    match touch {
        Some((p, line)) if m.budget().is_none() && m.enter_by(area, &line, p) => Rescue::Done,
        _ => Rescue::Nothing,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::Vec2;
    use crate::planner::reason::Reason;
    use crate::planner::rules::hooks::Retry;

    /// Motions that record what was asked and answer as told.
    struct Told {
        budget: Option<Reason>,
        holds: bool,
        entered: Vec<Posture>,
    }

    impl Motions for Told {
        fn budget(&self) -> Option<Reason> {
            self.budget
        }
        fn trace_from_end(&mut self, _: &Area, _: Retry) -> Option<bool> {
            unreachable!("straight-on traces nothing itself")
        }
        fn enter_by(&mut self, _: &Area, _: &PassLine, p: Posture) -> bool {
            self.entered.push(p);
            self.holds
        }
    }

    #[test]
    fn a_straight_on_contact_is_entered_when_the_tip_holds_there() {
        let area = Area::lid(Vec2::new(0.0, -0.07), Vec2::new(0.03, -0.04));
        let p = Posture::new(Vec2::new(0.1, 0.05), Vec2::new(-0.002, -0.07));
        let line = PassLine {
            family: crate::planner::PassFamily::Pivot,
            on_lid: Vec2::new(0.05, 0.0),
            aim: Vec2::new(0.0, -0.04),
            accept: crate::planner::rules::passes::Acceptance::BeyondChord,
        };
        let p = (p, line);
        let mut m = Told {
            budget: None,
            holds: true,
            entered: vec![],
        };
        assert_eq!(straight_on(&mut m, &area, Some(p)), Rescue::Done);
        assert_eq!(m.entered, vec![p.0]);
        // The tip did not hold there, there was no such contact, or a budget ran out: nothing.
        m.holds = false;
        assert_eq!(straight_on(&mut m, &area, Some(p)), Rescue::Nothing);
        assert_eq!(straight_on(&mut m, &area, None), Rescue::Nothing);
        m.budget = Some(Reason::BudgetSimTime);
        m.holds = true;
        assert_eq!(straight_on(&mut m, &area, Some(p)), Rescue::Nothing);
        assert_eq!(m.entered.len(), 2);
    }
}
