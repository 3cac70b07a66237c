//! The registry of the planner's rules: every rule beyond the paper's loop, declared once, with
//! what it does, why it exists, where it lives and how it is switched off (or why it cannot be).
//!
//! The configuration's names ([`PassFamily`], [`Fallback`]), `found_by`, the ablation's variants
//! and the rule list in `docs/rules.md` ([`markdown`], printed by `pullsense rules --markdown`)
//! all come from here. A pass family or fallback without an entry does not compile (the entries
//! are exhaustive matches); a rule that is always on names the reason it cannot be off.

mod core_rules;
mod fallbacks;
mod passes;

use super::config::{AreaOrder, Fallback, PassFamily, PlannerConfig};
use std::fmt::Write;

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
    fn intro(self) -> &'static str {
        match self {
            Group::Passes => {
                "Tried in the order of `planner.passes` until one line finds a new point of the \
                 area. Each family is a pure generator of lines from the area, the lid and `eps` \
                 (`explore/passes.rs`, unit-tested there), flown by `explore/entry.rs` \
                 `Run::enter`. A line whose sine with the lid is below `lines.min_dive` (0.1) is \
                 not flown: it would lay the probe along the shoulders."
            }
            Group::Fallbacks => {
                "`reinsert` and `felt-graze` act inside a pass; `flush-close`, `end-traces` and \
                 `tip-rotation` are tried in this order when no pass entered an area (the first \
                 that deals with it ends the search; only then is the area `W3`, and only on \
                 evidence); `tilted-retry` and `wall-hug` act inside tracing. Each is one file of \
                 `explore/rules/`."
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
    /// `planner.area_order = "latest"`: the paper's depth-first recursion instead of widest-first.
    LatestFirst,
    /// `rig.approach_speed_mps = 0`: every insertion at the slow insertion speed (a rig setting,
    /// so not an ablation variant of the planner).
    NoFastApproach,
}

impl Setting {
    /// The setting as it is written in a configuration file.
    pub fn text(self) -> &'static str {
        match self {
            Setting::LatestFirst => "planner.area_order = \"latest\"",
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
            Switch::Setting(Setting::LatestFirst) if cfg.area_order == AreaOrder::Widest => {
                c.area_order = AreaOrder::Latest
            }
            _ => return None,
        }
        Some(c)
    }
}

/// Every rule, in the order of the rule list: the pass families and the fallbacks in their
/// default order, then the rest by group.
pub fn rules() -> Vec<Rule> {
    let mut all: Vec<Rule> = PassFamily::ALL.iter().map(|&p| passes::rule(p)).collect();
    all.extend(Fallback::ALL.iter().map(|&f| fallbacks::rule(f)));
    all.extend(core_rules::RULES.iter().copied());
    all
}

/// The rule named `name`, if there is one.
pub fn find(name: &str) -> Option<Rule> {
    rules().into_iter().find(|r| r.name == name)
}

/// The rule list as Markdown (`docs/rules.md`).
pub fn markdown() -> String {
    let mut s = String::new();
    let intro = wrap(
        "Every rule of the planner beyond the paper's loop, from the registry in \
         `src/planner/registry/` (`pullsense rules --markdown` prints this file; a test fails \
         when it is out of date). A pass family left out of `planner.passes` or a fallback left \
         out of `planner.fallbacks` is switched off, an ablation (`pullsense ablate`, which has \
         a variant for every switchable rule of the planner's own); an unknown name is a configuration error. The run \
         record's `found_by` counts, per name, the areas each family entered and each fallback \
         rescued. A rule that is always on says why it cannot be off. The paper's own parts are \
         in [algorithm.md](algorithm.md).",
        "",
    );
    let _ = writeln!(s, "# The planner's rules\n\n{intro}");
    let all = rules();
    for (i, g) in Group::ALL.iter().enumerate() {
        let _ = writeln!(s, "\n## {}. {}\n", i + 1, g.title());
        if !g.intro().is_empty() {
            let _ = writeln!(s, "{}\n", wrap(g.intro(), ""));
        }
        for r in all.iter().filter(|r| r.group == *g) {
            let head = if r.switchable() && r.name == r.title {
                format!("`{}`", r.name)
            } else if r.title == r.name {
                r.name.to_string()
            } else {
                format!("{} (`{}`)", r.title, r.name)
            };
            let _ = writeln!(s, "### {head}\n");
            let _ = writeln!(s, "{}", wrap(&format!("- **What**: {}", r.what), "  "));
            let _ = writeln!(s, "{}", wrap(&format!("- **Why**: {}", r.why), "  "));
            let _ = writeln!(s, "{}", wrap(&format!("- **Where**: {}", r.location), "  "));
            let switch = match r.switch {
                Switch::Pass(p) => format!(
                    "`planner.passes` entry `{}`; measured: row `{}` of the ablation table in \
                     [results](results.md#ablation).",
                    p.name(),
                    p.name()
                ),
                Switch::Fallback(f) => format!(
                    "`planner.fallbacks` entry `{}`; measured: row `{}` of the ablation table in \
                     [results](results.md#ablation).",
                    f.name(),
                    f.name()
                ),
                Switch::Setting(Setting::LatestFirst) => format!(
                    "`{}`; measured: row `widest-first` of the ablation table in \
                     [results](results.md#ablation).",
                    Setting::LatestFirst.text()
                ),
                Switch::Setting(setting) => {
                    format!("`{}` (a rig setting: no ablation row).", setting.text())
                }
                Switch::Core(reason) => format!("none, part of the core: {reason}"),
                Switch::Rig => "none: a rule of the rig's primitives, part of what the \
                                primitive means (see physics.md)."
                    .to_string(),
            };
            let _ = writeln!(s, "{}\n", wrap(&format!("- **Switch**: {switch}"), "  "));
        }
    }
    s.truncate(s.trim_end().len());
    s.push('\n');
    s
}

/// `text` wrapped at 100 columns, later lines indented by `indent`.
fn wrap(text: &str, indent: &str) -> String {
    let mut out = String::new();
    let mut line = String::new();
    for word in text.split_whitespace() {
        if !line.is_empty() && line.len() + 1 + word.len() > 100 {
            out.push_str(&line);
            out.push('\n');
            line = format!("{indent}{word}");
        } else {
            if !line.is_empty() && line != indent {
                line.push(' ');
            }
            line.push_str(word);
        }
    }
    out.push_str(&line);
    out
}

#[cfg(test)]
mod tests {
    use super::*;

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
        let latest = find("widest-first").unwrap().left_out(&full).unwrap();
        assert_eq!(latest.area_order, AreaOrder::Latest);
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
