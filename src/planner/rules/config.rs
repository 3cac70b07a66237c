//! `[planner.rules]`: each rule's own parameters, in a table named after the rule
//! (`[planner.rules.fan]`, `[planner.rules.wall-hug]`, …), with their checks.

use super::{
    above_chord, end_traces, fan, graze, lid_to_middle, pivot, reinsert, straight_on, wall_hug,
};
use serde::{Deserialize, Serialize};

/// The parameters of the rules that have any, one table per rule.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, Default)]
#[serde(deny_unknown_fields, default)]
pub struct RulesConfig {
    /// `lid-to-middle`.
    #[serde(rename = "lid-to-middle")]
    pub lid_to_middle: lid_to_middle::Params,
    /// `above-chord`.
    #[serde(rename = "above-chord")]
    pub above_chord: above_chord::Params,
    /// `fan`.
    pub fan: fan::Params,
    /// `pivot`.
    pub pivot: pivot::Params,
    /// `graze`.
    pub graze: graze::Params,
    /// `reinsert`.
    pub reinsert: reinsert::Params,
    /// `end-traces`.
    #[serde(rename = "end-traces")]
    pub end_traces: end_traces::Params,
    /// `straight-on`.
    #[serde(rename = "straight-on")]
    pub straight_on: straight_on::Params,
    /// `wall-hug`.
    #[serde(rename = "wall-hug")]
    pub wall_hug: wall_hug::Params,
}

/// A parameter that broke its rule: the field (`rules.NAME.FIELD`), its value and the rule.
#[derive(Debug, Clone, PartialEq)]
pub struct Invalid {
    /// The field, from `rules.`.
    pub field: String,
    /// The value, as written.
    pub value: String,
    /// The rule it broke ("must be a finite number > 0").
    pub rule: String,
}

impl RulesConfig {
    /// Check every rule's parameters; `lean_rad` bounds `wall-hug`'s angle.
    pub fn validate(&self, lean_rad: f64) -> Result<(), Invalid> {
        let named = |rule: &str, r: Result<(), Invalid>| {
            r.map_err(|e| Invalid {
                field: format!("rules.{rule}.{}", e.field),
                ..e
            })
        };
        named("lid-to-middle", self.lid_to_middle.validate())?;
        named("above-chord", self.above_chord.validate())?;
        named("fan", self.fan.validate())?;
        named("pivot", self.pivot.validate())?;
        named("graze", self.graze.validate())?;
        named("end-traces", self.end_traces.validate())?;
        named("straight-on", self.straight_on.validate())?;
        named("wall-hug", self.wall_hug.validate(lean_rad))
    }
}

/// Every value of `list` is a fraction in 0..=1.
pub(super) fn fractions(field: &str, list: &[f64]) -> Result<(), Invalid> {
    match list.iter().find(|v| !(0.0..=1.0).contains(*v)) {
        Some(v) => Err(invalid(field, v, "holds a fraction outside 0..=1")),
        None => Ok(()),
    }
}

/// Every value of `list` (each `what`) is a finite number > 0.
pub(super) fn positives(field: &str, list: &[f64], what: &str) -> Result<(), Invalid> {
    match list.iter().find(|v| !(v.is_finite() && **v > 0.0)) {
        Some(v) => Err(invalid(
            field,
            v,
            &format!("holds {what} that is not a finite number > 0"),
        )),
        None => Ok(()),
    }
}

/// `v` is a finite number > 0.
pub(super) fn positive(field: &str, v: f64) -> Result<(), Invalid> {
    if v.is_finite() && v > 0.0 {
        Ok(())
    } else {
        Err(invalid(field, &v, "must be a finite number > 0"))
    }
}

pub(super) fn invalid(field: &str, v: &dyn std::fmt::Display, rule: &str) -> Invalid {
    Invalid {
        field: field.to_string(),
        value: v.to_string(),
        rule: rule.to_string(),
    }
}
