//! JSON of each result: the documented machine interface (SI units, the unit in the key name).

use crate::analysis::study::StudyResult;

pub fn value(result: &StudyResult) -> serde_json::Value {
    let v = match result {
        StudyResult::Modes(r) => serde_json::to_value(r),
        StudyResult::Campbell(r) => serde_json::to_value(r),
        StudyResult::Frf(r) => serde_json::to_value(r),
        StudyResult::Unbalance(r) => serde_json::to_value(r),
        StudyResult::Convergence(r) => serde_json::to_value(r),
        StudyResult::Impulse(r) => serde_json::to_value(r),
        StudyResult::Simulate(r) => serde_json::to_value(r),
    };
    v.unwrap_or(serde_json::Value::Null)
}
