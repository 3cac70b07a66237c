//! The registry's entries for the rules that are not pass families or fallbacks: the acceptance
//! of contacts, the evidence rule, the tracing stops, free motion, the order and budgets (each
//! switched by a field or part of the core, with the reason) and the rig's rules the planner
//! relies on.

use super::{Group, Rule, Setting, Switch};

/// The rules after the pass families and fallbacks, in the order of the rule list.
pub(super) const RULES: &[Rule] = &[
    Rule {
        name: "new-point",
        title: "A new point",
        group: Group::Acceptance,
        what: "a contact within `same_point_eps_frac · eps` of either end is not new.",
        why: "a split there, or the escape's, would hand back the same area for ever.",
        location: "`Scale::clear_of_ends`.",
        switch: Switch::Core(
            "Without it the escape and the splits hand back the same area for ever: the loop \
         would end only on a budget.",
        ),
    },
    Rule {
        name: "beyond-chord",
        title: "Beyond the chord",
        group: Group::Acceptance,
        what: "a contact counts when the insertion line crossed the chord between its ends \
         first, with `motion.chord_tol_eps` of slack measured across the chord (a contact \
         that close to the chord, between its ends, on a line starting in front of it, \
         counts).",
        why: "the chord and the contour bound the pocket the line entered, so the first thing \
         met beyond the chord is the area's own contour. Slack measured along the line \
         would vanish for a line nearly parallel to the chord, and a wall just in front \
         of it would never count.",
        location: "`Scale::crossed_chord`.",
        switch: Switch::Core(
            "It is the test that says a pass contact belongs to the area at all; with no test \
         no pass line could enter an area.",
        ),
    },
    Rule {
        name: "inside-g",
        title: "Between the ends, inside `G`",
        group: Group::Acceptance,
        what: "for `theorem1` lines, a contact met before the \
         chord also counts when it lies between the perpendiculars at the chord's ends \
         and within `eps` of `G`.",
        why: "a contour bulging over its chord cannot cross the probes that found its ends, so \
         it stays inside `G`; a point outside is another stretch of surface the line met \
         first.",
        location: "`Scale::accepts`, `Scale::between_ends`, `Scale::in_g`.",
        switch: Switch::Core(
            "Theorem 1's line is aimed into `G`, and a contour bulging over its chord is met \
         before the chord: without it the paper's own initial pass would miss such areas.",
        ),
    },
    Rule {
        name: "past-an-end",
        title: "Not past an end on the chord's line",
        group: Group::Acceptance,
        what: "a contact within `same_point_eps_frac · eps` of the chord's line but farther \
         than that beyond an end does not count (pass and side contacts).",
        why: "when a chord lies along a straight wall, lines crossing it near an end land on \
         the same wall just past it; splitting there only moves the end back and forth.",
        location: "`Scale::past_an_end_on_the_line`.",
        switch: Switch::Core(
            "Without it a chord along a straight wall splits at points just past its ends \
         again and again: the ends move back and forth until a budget stops the run.",
        ),
    },
    Rule {
        name: "round-an-end",
        title: "Not round an end",
        group: Group::Acceptance,
        what: "a contact past an end does not count by the crossing when the line passed within \
         a probe diameter of that end after crossing the chord (before a `W3` verdict, \
         `straight-on` takes such a contact on the traced face going on past the end).",
        why: "an end is an axis point a radius off the surface; a line that close may touch \
         the corner behind it, and a compliant arm slides round the corner to what lies \
         past it.",
        location: "`Scale::rounded_an_end`.",
        switch: Switch::Core(
            "Without it a contact behind a convex corner is taken as the area's own contour, \
         and the split records a point of another stretch inside the area.",
        ),
    },
    Rule {
        name: "left-of-way",
        title: "Inside what is left of the way",
        group: Group::Acceptance,
        what: "a trace's jump is Case 2-1 only inside the chord of what is left of the way \
         (from the last point traced to `P_fin`), `trace.inside_margin_eps` beyond it; \
         elsewhere it is Case 2-2.",
        why: "the registration of Case 2-1 splits that stretch; a jump elsewhere lies behind \
         the trace's start (a tip fallen off a convex edge), and would register an area \
         reversed against the contour.",
        location: "`explore/cases/` `left_of_way`, `classify`; `Scale::inside`.",
        switch: Switch::Core(
            "Without it Case 2-1 registers areas reversed against the contour, which breaks \
         the orientation every later test relies on.",
        ),
    },
    Rule {
        name: "lid-end",
        title: "A lid end is never new",
        group: Group::Acceptance,
        what: "a pass contact (tip, graze or side) or a trace's jump within \
         `same_point_eps_frac · eps` of a lid end enters no area (a jump there is Case \
         2-2).",
        why: "a lid end is known and outside every area below the lid; a pass aimed past it \
         meets the corner first, and taking that as new leads traces out of the pit.",
        location: "`Scale::at_a_lid_end`; `explore/entry.rs` `Run::enter`; `TraceWatch::jumped`.",
        switch: Switch::Core(
            "A lid end lies outside every area by construction; taking it as new splits at a \
         known point and leads traces out of the pit.",
        ),
    },
    Rule {
        name: "shut-narrow",
        title: "A touch that shuts a narrow area",
        group: Group::Acceptance,
        what: "a pass's tip touch on the chord's middle half with both stretches of the chord \
         beside it narrower than the probe's diameter stops the entry search \
         (`flush-close` then closes it).",
        why: "the round tip cannot pass between the touch and an end whatever lies behind, so \
         the remaining lines could only spend time.",
        location: "`Scale::shuts`; `explore/entry.rs` `Run::enter`.",
        switch: Switch::Core(
            "A consequence of the tip's size, not a choice: the round tip cannot pass the \
         touch, so the lines left could only end on the same touch.",
        ),
    },
    Rule {
        name: "evidence",
        title: "The evidence rule",
        group: Group::Evidence,
        what: "the loop counts the motions flown to decide an area (pass lines, the \
         re-approaches of its fallbacks) and which failed as motions: \
         a free move to the start that ended `Contact`, `Timeout` or `Blocked`, an \
         insertion that ended `Timeout` or `Blocked` touching nothing. If no pass or \
         fallback entered the area and more than half failed, or a budget ran out in its \
         search, the area stays unknown and the run ends `incomplete`, its reason the \
         commonest failure (`approach-unreachable`, `primitive-timeout`, \
         `motion-blocked`) or the budget. An area into which no motion was flown at all \
         stays unknown too (`area-unflown`). The one `W3` verdict that needs no motion of \
         its own is the paper's `Area(G) = 0` (4.2.1): the posture that found both ends \
         was flown, and `G` is a segment. A free \
         move whose approach waypoints lie outside the arm's reach is not flown; it fails \
         as `approach-unreachable` (it says where the arm can go, not where the surface \
         is).",
        why: "`W3` says \"no posture reaches this\" and must rest on motions that happened; an \
         arm that cannot move would otherwise report `complete` with the whole lid \
         claimed `W3`.",
        location: "`explore/evidence.rs` `Evidence`; `explore/run.rs` `Run::w3_on_evidence`; \
         `planner/reason.rs`; checked by `tests/evidence.rs`.",
        switch: Switch::Core(
            "`W3` claims that no posture reaches an area; without motions that happened \
         behind it, an arm that cannot move would report `complete`.",
        ),
    },
    Rule {
        name: "known-closure",
        title: "The known closure",
        group: Group::Evidence,
        what: "an area is dropped when the sensed contour (`W1` points, `W2` chords) already \
         joins its ends by points less than `eps` apart, all between the chord's ends.",
        why: "a stretch traced end to end can only yield the same points, and through the \
         escape would be split for ever.",
        location: "`planner/known.rs` `joins`; `explore/mod.rs` `Run::area`.",
        switch: Switch::Core(
            "Without it a stretch traced end to end is split for ever by the escape: the loop \
         would end only on a budget.",
        ),
    },
    Rule {
        name: "answered-lines",
        title: "Answered lines are not flown",
        group: Group::Evidence,
        what: "a line whose contact counts only beyond the chord (every family but `theorem1`) \
         and that meets traced `W1` more than \
         `(motion.chord_tol_eps + same_point_eps_frac) · eps` before the chord is \
         skipped, counted in `answered_lines`, and recorded as evidence that happened.",
        why: "such an insertion would stop on known surface; nothing it could touch counts.",
        location: "`known::blocked_before`; `explore/entry.rs` `Run::answered`.",
        switch: Switch::Core(
            "A consequence of the acceptance tests: such a line can only stop on known \
         surface, which no test counts, so flying it changes nothing but the time.",
        ),
    },
    Rule {
        name: "fast-approach",
        title: "The fast approach and the slow zone",
        group: Group::Evidence,
        what: "a pass's insertion flies at `rig.approach_speed_mps` (0.2 m/s) over the longest \
         stretch of its line that keeps `motion.slow_zone_m` (1 cm) from all the planner \
         knows (traced `W1`, the chords of open, `W2` and `W3` areas, every point where \
         known surface ends); the rest, and every bisection and re-approach insertion, at \
         `rig.insert_speed_mps`. A touch in the fast stretch backs off and comes in again \
         slowly.",
        why: "most insertion travel crosses space known to be clear, while every touch read \
         should be a slow one; the contour may bulge in front of a chord, hence the \
         guard.",
        location: "`known::clear_span`; `explore/run.rs` `Run::clear_span`; `Run::pass`.",
        switch: Switch::Setting(Setting::NoFastApproach),
    },
    Rule {
        name: "lid-column",
        title: "The lid's column",
        group: Group::Tracing,
        what: "below the lid's line the end joint stays between the normals to the lid at its \
         ends; a trace whose joint would leave that column stops (Case 4) and the rest is \
         registered.",
        why: "a joint driven in under an overhang leaves the probe where no free move brings \
         it out: retracting goes deeper, rising meets the lip.",
        location: "`explore/cases/` `in_column`, `TraceStop::LeftColumn`.",
        switch: Switch::Core(
            "A joint driven in under an overhang leaves the probe where no free move brings \
         it out; every later pass then fails, so the run is lost rather than slower.",
        ),
    },
    Rule {
        name: "out-over-an-end",
        title: "Out over a lid's end",
        group: Group::Tracing,
        what: "a trace stops (Case 4) when its tip touches more than `eps` beyond a lid end, no \
         lower than `eps/4` below the lid's line.",
        why: "that is the surface outside the hull's lid, where no area lies; a pulling trace \
         can climb a wall nearly parallel to the probe and run along the top. A wall \
         overhanging from a lid end goes down as fast as it goes out, so its points stay \
         inside.",
        location: "`explore/cases/` `out_over_an_end`, `TraceStop::LeftPit`.",
        switch: Switch::Core(
            "Surface outside the hull's lid belongs to no area: a trace along it would record \
         contour outside the pit as the area's.",
        ),
    },
    Rule {
        name: "passed-fin",
        title: "A tip that went by `P_fin` has reached it",
        group: Group::Tracing,
        what: "a tip contact that comes on without a jump, past `P_fin` on the line from the \
         trace's start through it (within `reach_eps` of that line), is Case 1.",
        why: "a tip can pass `P_fin` between two samples (briefly lifted, or sliding fast); \
         the stop that followed would register an area reversed against the contour.",
        location: "`explore/cases/` `TraceWatch::passed_fin`.",
        switch: Switch::Core(
            "Without it the stop after `P_fin` registers an area reversed against the \
         contour.",
        ),
    },
    Rule {
        name: "jumped-fin",
        title: "A tip that jumped to `P_fin` has not reached it",
        group: Group::Tracing,
        what: "Case 1 also needs the tip to have come on within `jump_eps` of the last point \
         traced; a tip landing near `P_fin` from farther is a jump. The probe's side \
         passing `P_fin` is not enough either.",
        why: "otherwise the stretch left out is recorded as one straight `W1` segment and \
         never explored.",
        location: "`explore/cases/` `TraceWatch::sample`.",
        switch: Switch::Core(
            "Without it the stretch jumped over is recorded as one straight `W1` segment: \
         contour claimed that was never traced.",
        ),
    },
    Rule {
        name: "rounded-end",
        title: "A search that rounds an end goes back",
        group: Group::Tracing,
        what: "a bisection insertion that started near an end's perpendicular, passed within a \
         probe diameter of that end and met surface more than `same_point_eps_frac · eps` \
         past it ends the search; the tip goes back on the last point along its posture's \
         own line (or the one before), or, when neither holds, the area splits at the \
         latest point found (`Search::LeftArea`).",
        why: "the swings are bounded by the rays through the ends, so on a contour straight \
         towards an end the search closes in on it; if that end is a convex corner the \
         insertion slides round it and meets the neighbouring stretch.",
        location: "`explore/bisection.rs` `Run::bisection`; `Scale::insertion_rounded_an_end`.",
        switch: Switch::Core(
            "Without it the search follows the neighbouring stretch and reports a point of it \
         as this area's concave point.",
        ),
    },
    Rule {
        name: "get-clear",
        title: "The get-clear ladder",
        group: Group::FreeMotion,
        what: "up to `motion.get_clear_tries` (3) rungs, none repeating the one before: a probe \
         pointing down retracts until its tip clears the lid's line; one pointing up or \
         lying flat with its tip touching backs off `approach_clearance_m` first (a \
         pull); then a rise without retracting; then a back-off. Each rung ends rising \
         above the lid's line.",
        why: "a probe left flat after a trace may have no room behind it, and a rise with the \
         tip on a wall drags it up the wall tip first, which is pushing.",
        location: "`explore/motion.rs` `Run::go_to`, `ladder`.",
        switch: Switch::Core(
            "The free motion itself: a probe under the surface has no other way out than \
         these rungs (a plain rise drags the tip up a wall, which is pushing).",
        ),
    },
    Rule {
        name: "column-rung",
        title: "A joint under a lip gets clear through the lid's column",
        group: Group::FreeMotion,
        what: "when every rung failed with the joint below the lid's line near or outside a lid \
         end's column, the joint moves along the lid to `approach_clearance_m` inside the \
         column, angle kept, and rises (counted as `column_rungs`).",
        why: "a trace ending at a lid end can leave the joint under a lip running out from \
         there; retracting, rising and backing off all meet its underside, and every \
         later pass fails.",
        location: "`explore/motion.rs` `Run::rise_through_the_column`.",
        switch: Switch::Core(
            "The last way out for a joint under a lip: without it every later pass of the run \
         fails.",
        ),
    },
    Rule {
        name: "cruise",
        title: "The cruise above the lid",
        group: Group::FreeMotion,
        what: "the cross above the lid is a `cruise` at `rig.cruise_speed_mps` (1.0 m/s); rungs \
         and the cross end as the joint passes their waypoints (`move_through`). The arm \
         rests only where a leg below the lid's line starts, which runs down the \
         posture's own axis, and at the goal.",
        why: "nothing can be touched above the lid's line and settling at waypoints costs time \
         for nothing; the line a sensed posture lay on leads back out of the pit, while a \
         drop along the lid's normal may meet a slanted wall.",
        location: "`explore/motion.rs` `Run::go_to`; `Probe::move_through`, `Probe::cruise`.",
        switch: Switch::Core(
            "The free motion's path above the lid, where nothing can be touched: it decides \
         how the arm travels, not what the planner senses or concludes.",
        ),
    },
    Rule {
        name: "no-line",
        title: "A posture with no line is not re-approached",
        group: Group::FreeMotion,
        what: "a re-approach along a direction that is not finite is refused.",
        why: "a side contact sensed at the probe's base has its contact at the joint, so \
         `contact − joint` has no direction, and a move to such a goal would only wait \
         out its budget.",
        location: "`explore/motion.rs` `Run::reapproach`.",
        switch: Switch::Core(
            "A goal with no direction cannot be flown: the motion would only wait out its \
         budget.",
        ),
    },
    Rule {
        name: "latest-first",
        title: "Latest first",
        group: Group::Order,
        what: "the next area is the latest registered (the paper's depth-first recursion).",
        why: "an area registered by a trace is next to where the tip is, so the arm moves least.",
        location: "`explore/mod.rs` `explore` (the areas are a stack).",
        switch: Switch::Core(
            "The areas must be taken in some order; the paper's is the one left (the \
         widest-first order carried nothing, see the removed rules).",
        ),
    },
    Rule {
        name: "budgets",
        title: "Budgets",
        group: Group::Order,
        what: "`max_areas` (400) per lid, `max_primitives` (6000, rotation-freedom probes \
         included) and `max_sim_time_s` (7200 s); a run that exhausts one ends \
         `incomplete` with `budget-areas`, `budget-primitives` or `budget-sim-time`.",
        why: "every run must end, and say why it stopped short.",
        location: "`explore/mod.rs` `explore`, `explore/run.rs` `Run::budget_reason`; `planner/counted.rs`.",
        switch: Switch::Core(
            "Every run must end, and say why it stopped short; the limits are fields.",
        ),
    },
    Rule {
        name: "turn-held-short",
        title: "A turn held short of its angle ends `Blocked`",
        group: Group::Rig,
        what: "a swing or `rotate_by` whose set angle has arrived while the probe rests more \
         than 2 mrad short of it ends `Blocked`, as does one lagging 0.15 rad behind.",
        why: "a small bisection swing whose tip friction holds on the surface it started from \
         would otherwise press there until the 20 s timeout; the bisection reads only how \
         far a swing turned.",
        location: "`sim/primitives.rs` `Rig::turn`.",
        switch: Switch::Rig,
    },
    Rule {
        name: "held-way-early",
        title: "A held rotation-freedom way ends early",
        group: Group::Rig,
        what: "each way of `rotation_freedom` ends after 50 ms when the probe rests less than \
         half of `free_turn_rad` from its start; the turn back ends once the probe is \
         back and at rest.",
        why: "a free probe turns `free_turn_rad` within tens of milliseconds; a held one would \
         otherwise wait out the whole probing time on every call of the bisection.",
        location: "`sim/primitives.rs` `rotation_freedom`.",
        switch: Switch::Rig,
    },
    Rule {
        name: "preload-wait",
        title: "A preload waits at most 0.1 s",
        group: Group::Rig,
        what: "after a touch the insertion waits at most 0.1 s beyond its 20 ms preload for the \
         touch to hold for 10 steps.",
        why: "a tip knocked back by a steep face comes in again quickly; one that slid off an \
         edge never does, and waiting longer only spends time.",
        location: "`sim/primitives.rs` `Rig::preload`, `PRELOAD_SETTLE_S`.",
        switch: Switch::Rig,
    },
    Rule {
        name: "confirm-touch",
        title: "A touch is confirmed on a skin that reads phantoms",
        group: Group::Rig,
        what: "on a taxelled skin with noise (`RigConfig::reads_phantoms`), an insertion \
         confirms a touch by its preload, and a swing and a free move by holding still for \
         20 ms: a touch gone by then was not one, and the motion goes on (after 10 such, the \
         next touch ends it).",
        why: "noise on every taxel reads contacts where there is none; a motion that ended on \
         each would stop in free air, and an approach that never arrives leaves its area \
         undecided (`approach-unreachable`). A real driver re-reads before it acts.",
        location: "`sim/primitives.rs` `Rig::insert`, `Rig::turn`; `sim/free_move.rs` \
         `Rig::confirmed`.",
        switch: Switch::Rig,
    },
    Rule {
        name: "no-contact-across-a-gap",
        title: "No tactile contact across a gap",
        group: Group::Rig,
        what: "a contact the solver pushes on across a gap wider than 0.3 mm is not reported.",
        why: "rapier predicts contacts a step ahead; a tip arriving fast would be reported \
         short of the wall, and the trace would record a point off the surface.",
        location: "`sim/rig.rs` `TOUCH_GAP_M`, `Rig::read_sensors`.",
        switch: Switch::Rig,
    },
    Rule {
        name: "free-speed",
        title: "Free moves at the free speed",
        group: Group::Rig,
        what: "a free move's retract runs at `rig.free_speed_mps` (0.5 m/s), and its turn is as \
         fast as moves the tip at that speed about the joint.",
        why: "the ways between sensing motions sense nothing; only the touches need to be \
         slow.",
        location: "`sim/primitives.rs` `Rig::free_motion`; `RigConfig::move_s`.",
        switch: Switch::Rig,
    },
];
