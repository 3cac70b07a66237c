//! Strategies by name: the registry of [`Planner`]s that runs, batches, sweeps and records name.
//! It starts with the three built-ins; a library user (or the Python package) adds theirs with
//! [`register`], and every run, batch, sweep, comparison and replay through the library then
//! takes that name like a built-in's.

use crate::planner::{NaivePlanner, Planner, PullingPlanner, PushingPlanner};
use serde::{Deserialize, Serialize};
use std::collections::{BTreeMap, BTreeSet};
use std::sync::{Arc, LazyLock, Mutex, RwLock};

/// A strategy's name (`pulling`, `pushing`, `naive`, or a registered one), as records hold it.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct Strategy(&'static str);

/// Names seen in this process, kept for its life so that a name is `Copy` (a record read from
/// a file may name a strategy this process never registered).
static NAMES: LazyLock<Mutex<BTreeSet<&'static str>>> =
    LazyLock::new(|| Mutex::new(["pulling", "pushing", "naive"].into()));

static REGISTRY: LazyLock<RwLock<BTreeMap<&'static str, Arc<dyn Planner>>>> = LazyLock::new(|| {
    let built_in: [Arc<dyn Planner>; 3] = [
        Arc::new(PullingPlanner),
        Arc::new(PushingPlanner),
        Arc::new(NaivePlanner),
    ];
    RwLock::new(
        built_in
            .into_iter()
            .map(|p| (Strategy::named(p.name()).0, p))
            .collect(),
    )
});

impl Strategy {
    /// The pulling-motion algorithm of Kaneko & Tsuji.
    pub const PULLING: Strategy = Strategy("pulling");
    /// The pulling planner's twin with the mirrored tracing law.
    pub const PUSHING: Strategy = Strategy("pushing");
    /// The pushing baseline of the paper's Fig. 2(a).
    pub const NAIVE: Strategy = Strategy("naive");
    /// The built-ins, in report order.
    pub const BUILT_IN: [Strategy; 3] = [Strategy::PULLING, Strategy::PUSHING, Strategy::NAIVE];

    /// The strategy of this name, registered or not (see [`Strategy::registered`]).
    pub fn named(name: &str) -> Strategy {
        let mut names = NAMES.lock().unwrap_or_else(|p| p.into_inner());
        if let Some(&n) = names.get(name) {
            return Strategy(n);
        }
        let n: &'static str = Box::leak(name.to_string().into_boxed_str());
        names.insert(n);
        Strategy(n)
    }

    /// The name in records.
    pub fn name(self) -> &'static str {
        self.0
    }

    /// Whether it is one of the three built-ins.
    pub fn is_built_in(self) -> bool {
        Strategy::BUILT_IN.contains(&self)
    }

    /// The registered planner of this name, if any.
    pub fn planner(self) -> Option<Arc<dyn Planner>> {
        REGISTRY
            .read()
            .unwrap_or_else(|p| p.into_inner())
            .get(self.0)
            .cloned()
    }

    /// The registered strategy called `name`; an error names the registered ones.
    pub fn registered(name: &str) -> Result<Strategy, String> {
        let s = Strategy::named(name);
        if s.planner().is_some() {
            Ok(s)
        } else {
            Err(format!(
                "unknown strategy `{name}` (registered: {})",
                registered()
                    .iter()
                    .map(|s| s.0)
                    .collect::<Vec<_>>()
                    .join(", ")
            ))
        }
    }
}

impl Default for Strategy {
    fn default() -> Self {
        Strategy::PULLING
    }
}

/// Add a planner under its name, so runs, batches, sweeps and replays can name it. A built-in's
/// name cannot be taken; registering a name again replaces the planner (and returns the old).
pub fn register(planner: Arc<dyn Planner>) -> Result<Strategy, String> {
    let name = planner.name().to_string();
    let ok = !name.is_empty()
        && name
            .chars()
            .all(|c| c.is_ascii_lowercase() || c.is_ascii_digit() || c == '-' || c == '_');
    if !ok {
        return Err(format!(
            "strategy name `{name}`: use lowercase letters, digits, `-` and `_` [rule: strategy-name]"
        ));
    }
    let s = Strategy::named(&name);
    if s.is_built_in() {
        return Err(format!(
            "strategy name `{name}` is a built-in's; choose another [rule: strategy-name]"
        ));
    }
    REGISTRY
        .write()
        .unwrap_or_else(|p| p.into_inner())
        .insert(s.0, planner);
    Ok(s)
}

/// Every registered strategy: the built-ins first, then the others by name.
pub fn registered() -> Vec<Strategy> {
    let reg = REGISTRY.read().unwrap_or_else(|p| p.into_inner());
    let mut out: Vec<Strategy> = Strategy::BUILT_IN.to_vec();
    out.extend(
        reg.keys()
            .map(|&k| Strategy(k))
            .filter(|s| !s.is_built_in()),
    );
    out
}

impl std::fmt::Display for Strategy {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.0)
    }
}

impl std::str::FromStr for Strategy {
    type Err = String;
    /// A registered strategy's name.
    fn from_str(s: &str) -> Result<Self, String> {
        Strategy::registered(s)
    }
}

impl Serialize for Strategy {
    fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        s.serialize_str(self.0)
    }
}

impl<'de> Deserialize<'de> for Strategy {
    fn deserialize<D: serde::Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        let name = String::deserialize(d)?;
        Ok(Strategy::named(&name))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::planner::{Exploration, Setup};
    use crate::probe::Probe;

    struct Idle(&'static str);
    impl Planner for Idle {
        fn name(&self) -> &str {
            self.0
        }
        fn explore(&self, _: &mut dyn Probe, _: &Setup<'_>) -> Exploration {
            Exploration::empty()
        }
    }

    #[test]
    fn names_are_interned_and_a_registered_one_resolves() {
        assert_eq!(Strategy::named("pulling"), Strategy::PULLING);
        assert!(Strategy::registered("idle-for-test").is_err());
        let s = register(Arc::new(Idle("idle-for-test"))).unwrap();
        assert_eq!(s.name(), "idle-for-test");
        assert_eq!("idle-for-test".parse::<Strategy>(), Ok(s));
        assert!(registered().contains(&s));
        assert_eq!(&registered()[..3], &Strategy::BUILT_IN);
        assert_eq!(serde_json::to_string(&s).unwrap(), "\"idle-for-test\"");
        let back: Strategy = serde_json::from_str("\"idle-for-test\"").unwrap();
        assert_eq!(back, s);
    }

    #[test]
    fn a_built_in_name_or_a_bad_name_is_refused() {
        assert!(
            register(Arc::new(Idle("pulling")))
                .unwrap_err()
                .contains("built-in")
        );
        assert!(
            register(Arc::new(Idle("Bad Name")))
                .unwrap_err()
                .contains("[rule: strategy-name]")
        );
        let e = "nosuch".parse::<Strategy>().unwrap_err();
        assert!(e.contains("pulling, pushing, naive"), "{e}");
    }
}
