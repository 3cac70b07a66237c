//! Rules the planner no longer has, so that a configuration or a results file that still names
//! one gets a clear answer (a configuration: an error saying the rule was removed; a results
//! file: read without it) and the rule list can say what went and why.

/// A rule that was removed, and the keys of the configuration that went with it.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Removed {
    /// Its name, as configurations and records wrote it.
    pub name: &'static str,
    /// What it did.
    pub what: &'static str,
    /// Why it went: what leaving it out measurably changed.
    pub why: &'static str,
    /// Where a configuration set it or its parameters, as paths under `planner` (`TABLE.KEY`,
    /// `rules.NAME` for a whole table, `KEY` for a setting of `planner` itself).
    pub keys: &'static [&'static str],
}

const LEFT_OUT: &str = "left out with the four others removed at the same time, on the \
                        development worlds of every family: success was nowhere lower beyond its \
                        interval (it rose on shelves) and robot time fell (docs/algorithm.md, \
                        section 4).";

/// Every removed rule.
pub const REMOVED: [Removed; 7] = [
    Removed {
        name: "gv-miss",
        what: "a pass family: when the lid misses `G ∩ V`, the line from the lid point nearest \
               `AB`'s middle towards it.",
        why: LEFT_OUT,
        keys: &[],
    },
    Removed {
        name: "quarter-aims",
        what: "a pass family: from Theorem 1's lid point towards the quarter points of `AB`.",
        why: LEFT_OUT,
        keys: &["rules.quarter-aims", "lines.quarter_aims"],
    },
    Removed {
        name: "lid-down",
        what: "a pass family: straight in (along the lid's inward normal) from points of the lid.",
        why: LEFT_OUT,
        keys: &["rules.lid-down", "lines.lid_down"],
    },
    Removed {
        name: "tip-rotation",
        what: "a fallback: on an area one posture found both ends of, or where `Area(G) = 0`, the \
               probe turned about its tip to a second posture and flew Theorem 1's line of the \
               `G` that made.",
        why: LEFT_OUT,
        keys: &["rules.tip-rotation", "trace.tip_rotation_turns_rad"],
    },
    Removed {
        name: "widest-first",
        what: "an order: the next area was the widest by chord instead of the latest registered \
               (the paper's recursion, now the only order).",
        why: LEFT_OUT,
        keys: &["area_order"],
    },
    Removed {
        name: "grazed-touch",
        what: "a fallback inside a pass.",
        why: "left out, it changed no run of the development worlds on either backend.",
        keys: &[],
    },
    Removed {
        name: "side-split",
        what: "a fallback before a `W3` verdict.",
        why: "left out, it changed no run of the development worlds on either backend.",
        keys: &[],
    },
];

/// The removed rule named `name_or_key`, or the one a configuration key (its path under
/// `planner`, or the path's last part) belonged to.
pub fn removed(name_or_key: &str) -> Option<&'static Removed> {
    REMOVED.iter().find(|r| {
        r.name == name_or_key
            || r.keys
                .iter()
                .any(|k| *k == name_or_key || k.rsplit('.').next() == Some(name_or_key))
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_removed_rule_is_found_by_its_name_and_its_keys_and_a_live_one_is_not() {
        assert_eq!(removed("gv-miss").map(|r| r.name), Some("gv-miss"));
        assert_eq!(removed("area_order").map(|r| r.name), Some("widest-first"));
        assert_eq!(
            removed("tip_rotation_turns_rad").map(|r| r.name),
            Some("tip-rotation")
        );
        assert_eq!(removed("lid_down").map(|r| r.name), Some("lid-down"));
        for live in [
            "fan",
            "graze",
            "end-traces",
            "lid-to-middle",
            "hug_rad",
            "made-up",
        ] {
            assert_eq!(removed(live), None, "{live}");
        }
        // None is both removed and live.
        for r in REMOVED {
            assert!(super::super::find(r.name).is_none(), "{}", r.name);
        }
    }
}
