//! JSON of each result: the documented machine interface (SI units, the unit in the key name).
//! Each result's document also names what it is — `study`, `kind`, `rotor` and the `version` of
//! rotor that wrote it — and gives every top-level spin speed in rpm beside rad/s.

use serde::ser::{Serialize, Serializer};
use serde_json::Value;

use crate::analysis::study::StudyResult;
use crate::model::StudyKind;

/// The result's own fields.
pub fn value(result: &StudyResult) -> Value {
    let v = match result {
        StudyResult::Modes(r) => serde_json::to_value(r),
        StudyResult::Campbell(r) => serde_json::to_value(r).map(number_branches),
        StudyResult::Frf(r) => serde_json::to_value(r),
        StudyResult::Unbalance(r) => serde_json::to_value(r),
        StudyResult::Convergence(r) => serde_json::to_value(r),
        StudyResult::Impulse(r) => serde_json::to_value(r),
        StudyResult::Simulate(r) => serde_json::to_value(r),
    };
    v.unwrap_or(Value::Null)
}

/// A Campbell result's branches numbered from 1 as in the table, the CSV and the figure: each
/// branch gets its `"number"`, and a critical speed's `"branch"` is that number (the Rust
/// `CriticalSpeed::branch` is the 0-based index).
fn number_branches(mut v: Value) -> Value {
    if let Some(Value::Array(branches)) = v.get_mut("branches") {
        for (i, b) in branches.iter_mut().enumerate() {
            if let Value::Object(b) = b {
                b.insert("number".into(), (i + 1).into());
            }
        }
    }
    if let Some(Value::Array(criticals)) = v.get_mut("critical_speeds") {
        for c in criticals {
            if let Some(n) = c.get("branch").and_then(Value::as_u64) {
                c["branch"] = (n + 1).into();
            }
        }
    }
    v
}

/// The document written for study `study` of rotor `rotor` from its result's fields `v`
/// ([`value`]): what it is, and its speeds in rpm (`speed_rpm` beside `speed_rad_s`,
/// `speeds_rpm` beside `speeds_rad_s`).
pub fn document(study: &str, rotor: &str, kind: StudyKind, mut v: Value) -> Value {
    if let Value::Object(map) = &mut v {
        let rpm = |w: &Value| w.as_f64().map(to_rpm);
        if let Some(w) = map.get("speed_rad_s").and_then(rpm) {
            map.insert("speed_rpm".into(), w.into());
        }
        if let Some(Value::Array(ws)) = map.get("speeds_rad_s") {
            let speeds: Vec<Value> = ws.iter().filter_map(rpm).map(Value::from).collect();
            map.insert("speeds_rpm".into(), speeds.into());
        }
        map.insert("study".into(), study.into());
        map.insert("kind".into(), kind.keyword().into());
        map.insert("rotor".into(), rotor.into());
        map.insert("version".into(), env!("CARGO_PKG_VERSION").into());
    }
    v
}

/// `w` [rad/s] in rpm to 12 significant figures: the conversion's rounding (24.999999999999996
/// for 25 rpm) is noise, not precision.
pub fn to_rpm(w: f64) -> f64 {
    let rpm = w * 60.0 / std::f64::consts::TAU;
    format!("{rpm:.11e}").parse().unwrap_or(rpm)
}

/// Documents by study name, serialised as one object in the order given (the file's), not
/// sorted by name.
pub struct InOrder<'a>(pub &'a [(String, Value)]);

impl Serialize for InOrder<'_> {
    fn serialize<S: Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        serializer.collect_map(self.0.iter().map(|(k, v)| (k, v)))
    }
}
