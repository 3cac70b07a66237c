//! The planner's rules beyond the paper's loop, one file each, and their registry: the names the
//! configuration and the records use ([`PassFamily`], [`Fallback`]), what each rule does, why it
//! exists, where it lives and how it is switched off (or why it cannot be), and each rule's own
//! parameters (`[planner.rules.NAME]`, [`RulesConfig`]).
//!
//! The configuration's names, `found_by`, the ablation's variants and the rule list in
//! `docs/rules.md` ([`markdown`], printed by `pullsense rules --markdown`) all come from here. A
//! pass family or fallback without a file does not compile (the entries are exhaustive matches);
//! a rule that is always on (`always_on.rs`) names the reason it cannot be off.
//!
//! A rule sees only what its hook hands it ([`hooks`]): a pass family the area, the lid and `eps`;
//! a fallback the probe (sensors and primitives) and a few of the loop's motions
//! ([`hooks::Motions`]), never the run's state. This folder never imports `explore`.

mod above_chord;
mod always_on;
mod config;
mod end_traces;
mod fan;
mod felt_graze;
mod flush_close;
mod graze;
pub mod hooks;
mod lid_to_middle;
mod list;
pub mod passes;
mod pivot;
mod reinsert;
mod removed;
mod straight_on;
mod theorem1;
mod tilted_retry;
mod wall_hug;

pub use config::{Invalid, RulesConfig};
use config::{fractions, positive, positives};
pub use end_traces::end_traces;
pub use felt_graze::felt_graze;
pub use flush_close::flush_close;
pub use list::markdown;
pub use reinsert::reinsert;
pub use removed::{REMOVED, Removed, removed};
pub use straight_on::straight_on;
pub use tilted_retry::tilted_retry;
pub use wall_hug::wall_hug;

use super::config::PlannerConfig;
use serde::{Deserialize, Serialize};

/// A rule's entry in the registry: what it does, why, where (each rule file has one).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Info {
    /// What it does.
    pub what: &'static str,
    /// Why it exists: the failure it answers.
    pub why: &'static str,
    /// Where it lives in the source.
    pub location: &'static str,
}

/// A closed set of named rules, declared once: the enum (serde names and the order its values
/// sort in), `ALL` (every rule, in the default order) and `name()` all come from one list.
macro_rules! named_rules {
    ($(#[$m:meta])* pub enum $T:ident { $($(#[$vm:meta])* $V:ident => $name:literal,)+ }) => {
        $(#[$m])*
        #[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash, Serialize, Deserialize)]
        pub enum $T {
            $($(#[$vm])* #[serde(rename = $name)] $V,)+
        }

        impl $T {
            /// Every one, in the default order.
            pub const ALL: [$T; [$($name),+].len()] = [$($T::$V),+];

            /// The name used in configs and records.
            pub fn name(self) -> &'static str {
                match self {
                    $($T::$V => $name,)+
                }
            }
        }
    };
}

named_rules! {
    /// A family of insertion lines tried when entering an area ([`passes`]).
    pub enum PassFamily {
        /// Theorem 1's line: through the middle of `lid ∩ G ∩ V` towards the middle of `AB`.
        Theorem1 => "theorem1",
        /// From points spread along the lid towards `AB`'s middle.
        LidToMiddle => "lid-to-middle",
        /// Straight in above points of the area's own chord.
        AboveChord => "above-chord",
        /// A fan of lines from across the lid through points all along `AB`.
        Fan => "fan",
        /// Lines turned about chord points next to each end (the pivot ladder).
        Pivot => "pivot",
        /// Lines that graze two known corners: from just inside a lid end, past an area end on the
        /// area's side (the deepest lines into a pocket behind that end).
        Graze => "graze",
    }
}

named_rules! {
    /// A rule that rescues an area (or a motion) when the passes alone would not.
    pub enum Fallback {
        /// Inside a pass: insert again when the first touch did not hold (the tip slipped off).
        Reinsert => "reinsert",
        /// Inside a pass: a touch that slid off even after the reinserts is a tip contact when the
        /// rotation-freedom probe finds one side blocked (the tip rests against a face it met at a
        /// grazing angle, without the preload holding it there).
        FeltGraze => "felt-graze",
        /// Before a `W3` verdict on an area whose chord is shorter than two `eps`: a pass's tip
        /// touched the surface on the chord's middle half, so the contour lies along the chord
        /// there; the area is closed like a `W2` area.
        FlushClose => "flush-close",
        /// Before a `W3` verdict: trace from each end's posture towards the other end.
        EndTraces => "end-traces",
        /// Before a `W3` verdict: a pass contact refused only because its line passed close by an
        /// end, on the traced face going on straight past that end, enters the area.
        StraightOn => "straight-on",
        /// Inside tracing: a trace whose tip lifted off at once is tried again with the probe tilted.
        TiltedRetry => "tilted-retry",
        /// Inside tracing: a first trace whose probe's side met the surface at once (the probe lay
        /// along a wall) is tried again from the same point with the joint moving nearly along the
        /// probe, turned `trace.hug_rad` away from the side the tip is pressed to.
        WallHug => "wall-hug",
    }
}

impl PassFamily {
    /// The registry's entry for the family (one file of this folder each).
    pub fn rule(self) -> Rule {
        let info = match self {
            PassFamily::Theorem1 => theorem1::INFO,
            PassFamily::LidToMiddle => lid_to_middle::INFO,
            PassFamily::AboveChord => above_chord::INFO,
            PassFamily::Fan => fan::INFO,
            PassFamily::Pivot => pivot::INFO,
            PassFamily::Graze => graze::INFO,
        };
        Rule::of(self.name(), Group::Passes, info, Switch::Pass(self))
    }
}

impl Fallback {
    /// The registry's entry for the fallback (one file of this folder each).
    pub fn rule(self) -> Rule {
        let info = match self {
            Fallback::Reinsert => reinsert::INFO,
            Fallback::FeltGraze => felt_graze::INFO,
            Fallback::FlushClose => flush_close::INFO,
            Fallback::EndTraces => end_traces::INFO,
            Fallback::StraightOn => straight_on::INFO,
            Fallback::TiltedRetry => tilted_retry::INFO,
            Fallback::WallHug => wall_hug::INFO,
        };
        Rule::of(self.name(), Group::Fallbacks, info, Switch::Fallback(self))
    }
}

/// The part of the loop a rule belongs to (the sections of the rule list).
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
pub enum Group {
    /// Lines tried when entering an area.
    Passes,
    /// Rescues inside a pass, before a `W3` verdict and inside tracing.
    Fallbacks,
    /// Which sensed contacts count as points of an area.
    Acceptance,
    /// The evidence behind verdicts, the known contour and the fast approach.
    Evidence,
    /// Tracing and the local concave point search.
    Tracing,
    /// Free motion between sensing motions.
    FreeMotion,
    /// The order areas are taken in, and the budgets.
    Order,
    /// Rules of the physics rig's primitives the planner relies on.
    Rig,
}

impl Group {
    /// Every group, in the order of the rule list.
    pub const ALL: [Group; 8] = [
        Group::Passes,
        Group::Fallbacks,
        Group::Acceptance,
        Group::Evidence,
        Group::Tracing,
        Group::FreeMotion,
        Group::Order,
        Group::Rig,
    ];

    /// The section title in the rule list.
    pub fn title(self) -> &'static str {
        match self {
            Group::Passes => "Pass families",
            Group::Fallbacks => "Fallbacks",
            Group::Acceptance => "Which contacts count",
            Group::Evidence => "The evidence rule, the known contour and the fast approach",
            Group::Tracing => "Tracing and the search",
            Group::FreeMotion => "Free motion",
            Group::Order => "Order and budgets",
            Group::Rig => "Rules in the rig's primitives",
        }
    }

    /// A short name for one-line listings.
    pub fn key(self) -> &'static str {
        match self {
            Group::Passes => "pass",
            Group::Fallbacks => "fallback",
            Group::Acceptance => "acceptance",
            Group::Evidence => "evidence",
            Group::Tracing => "tracing",
            Group::FreeMotion => "free-motion",
            Group::Order => "order",
            Group::Rig => "rig",
        }
    }

    /// What the section says before its rules.
    pub(super) fn intro(self) -> &'static str {
        match self {
            Group::Passes => {
                "Tried in the order of `planner.passes` until one line finds a new point of the \
                 area. Each family is a pure generator of lines from the area, the lid and `eps` \
                 (one file of `planner/rules/` each, unit-tested in `rules/passes.rs`), flown by \
                 `explore/entry.rs` `Run::enter`. A line whose sine with the lid is below `lines.min_dive` (0.1) is \
                 not flown: it would lay the probe along the shoulders."
            }
            Group::Fallbacks => {
                "`reinsert` and `felt-graze` act inside a pass; `flush-close`, `end-traces` and \
                 `straight-on` are tried in this order when no pass entered an area (the first that deals with \
                 it ends the search; only then is the area `W3`, and only on evidence); \
                 `tilted-retry` and `wall-hug` act inside tracing. Each is one file of \
                 `planner/rules/`, its parameters in `[planner.rules.NAME]`."
            }
            Group::Acceptance => {
                "`explore/accept.rs` (`Scale`) decides whether a sensed point is a new point of an \
                 area's own contour, for pass contacts and for a trace's jumps."
            }
            Group::Rig => {
                "The planner relies on these rules of the physics rig's primitives \
                 ([physics.md](physics.md), section 3)."
            }
            _ => "",
        }
    }
}

/// How a rule is switched off.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Switch {
    /// Left out of `planner.passes`.
    Pass(PassFamily),
    /// Left out of `planner.fallbacks`.
    Fallback(Fallback),
    /// By a configuration setting.
    Setting(Setting),
    /// Always on: part of the core, for this reason.
    Core(&'static str),
    /// A rule of the rig's primitives: part of what a primitive means, not of a planner.
    Rig,
}

/// A setting that switches a rule off.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Setting {
    /// `rig.approach_speed_mps = 0`: every insertion at the slow insertion speed (a rig setting,
    /// so not an ablation variant of the planner).
    NoFastApproach,
}

impl Setting {
    /// The setting as it is written in a configuration file.
    pub fn text(self) -> &'static str {
        match self {
            Setting::NoFastApproach => "rig.approach_speed_mps = 0",
        }
    }
}

/// One rule of the planner (or of the rig it relies on).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Rule {
    /// Its name: the configuration's and the records' for a pass family or fallback.
    pub name: &'static str,
    /// Its heading in the rule list.
    pub title: &'static str,
    /// The part of the loop it belongs to.
    pub group: Group,
    /// What it does.
    pub what: &'static str,
    /// Why it exists: the failure it answers.
    pub why: &'static str,
    /// Where it lives in the source.
    pub location: &'static str,
    /// How it is switched off, or why it cannot be.
    pub switch: Switch,
}

impl Rule {
    fn of(name: &'static str, group: Group, info: Info, switch: Switch) -> Rule {
        Rule {
            name,
            title: name,
            group,
            what: info.what,
            why: info.why,
            location: info.location,
            switch,
        }
    }

    /// Whether a run can leave it out (`pullsense ablate` has a variant for it).
    pub fn switchable(&self) -> bool {
        matches!(
            self.switch,
            Switch::Pass(_) | Switch::Fallback(_) | Switch::Setting(_)
        )
    }

    /// `cfg` with this rule left out, when it is in use there and is the planner's to switch:
    /// the variant `pullsense ablate` runs for it.
    pub fn left_out(&self, cfg: &PlannerConfig) -> Option<PlannerConfig> {
        let mut c = cfg.clone();
        match self.switch {
            Switch::Pass(p) if cfg.passes.contains(&p) => c.passes.retain(|&q| q != p),
            Switch::Fallback(f) if cfg.uses(f) => c.fallbacks.retain(|&g| g != f),
            _ => return None,
        }
        Some(c)
    }
}

/// Every rule, in the order of the rule list: the pass families and the fallbacks in their
/// default order, then the rest by group.
pub fn rules() -> Vec<Rule> {
    let mut all: Vec<Rule> = PassFamily::ALL.iter().map(|&p| p.rule()).collect();
    all.extend(Fallback::ALL.iter().map(|&f| f.rule()));
    all.extend(always_on::RULES.iter().copied());
    all
}

/// The rule named `name`, if there is one.
pub fn find(name: &str) -> Option<Rule> {
    rules().into_iter().find(|r| r.name == name)
}

#[cfg(test)]
mod tests {
    use super::*;
    use list::wrap;

    #[test]
    fn every_rule_has_one_unique_name_and_its_texts() {
        let all = rules();
        for (i, r) in all.iter().enumerate() {
            assert!(
                all[..i].iter().all(|o| o.name != r.name),
                "`{}` twice",
                r.name
            );
            assert!(!r.what.is_empty() && !r.why.is_empty() && !r.location.is_empty());
            if let Switch::Core(reason) = r.switch {
                assert!(!reason.is_empty(), "`{}` names no reason", r.name);
            }
        }
        assert_eq!(
            all.iter()
                .filter(|r| matches!(r.switch, Switch::Pass(_)))
                .count(),
            PassFamily::ALL.len()
        );
        assert_eq!(
            all.iter()
                .filter(|r| matches!(r.switch, Switch::Fallback(_)))
                .count(),
            Fallback::ALL.len()
        );
        assert_eq!(find("fan").map(|r| r.group), Some(Group::Passes));
        assert_eq!(find("no-such-rule"), None);
    }

    #[test]
    fn a_rule_left_out_is_out_of_the_variant_and_a_core_rule_has_none() {
        let full = PlannerConfig::default();
        let fan = find("fan").unwrap().left_out(&full).unwrap();
        assert!(!fan.passes.contains(&PassFamily::Fan));
        assert_eq!(fan.passes.len(), full.passes.len() - 1);
        let hug = find("wall-hug").unwrap().left_out(&full).unwrap();
        assert!(!hug.uses(Fallback::WallHug));
        // Already out: no variant.
        assert_eq!(find("fan").unwrap().left_out(&fan), None);
        for name in ["evidence", "fast-approach", "preload-wait"] {
            assert_eq!(find(name).unwrap().left_out(&full), None, "{name}");
        }
    }

    #[test]
    fn wrapping_keeps_every_word_and_the_width() {
        let text = "a ".repeat(120);
        let w = wrap(&text, "  ");
        assert!(w.lines().all(|l| l.len() <= 100));
        assert_eq!(w.split_whitespace().count(), 120);
        assert!(w.lines().skip(1).all(|l| l.starts_with("  a")));
    }
}
