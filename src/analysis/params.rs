//! Typed access to a checked study's settings. The checker guarantees every field of the kind's
//! schema is present (given or defaulted) with the right type; these accessors only unwrap.

use crate::model::{Param, Range, Study};

fn get<'a>(s: &'a Study, name: &str) -> Option<&'a Param> {
    s.params.get(name)
}

pub fn scalar(s: &Study, name: &str) -> f64 {
    match get(s, name) {
        Some(Param::Scalar(v)) => *v,
        _ => 0.0,
    }
}

pub fn count(s: &Study, name: &str) -> usize {
    match get(s, name) {
        Some(Param::Count(n)) => *n as usize,
        _ => 0,
    }
}

pub fn range(s: &Study, name: &str) -> Vec<f64> {
    match get(s, name) {
        Some(Param::Range(r)) => r.points().collect(),
        _ => Vec::new(),
    }
}

pub fn range_spec(s: &Study, name: &str) -> Option<Range> {
    match get(s, name) {
        Some(Param::Range(r)) => Some(*r),
        _ => None,
    }
}

pub fn list(s: &Study, name: &str) -> Vec<f64> {
    match get(s, name) {
        Some(Param::List(v)) => v.clone(),
        Some(Param::Scalar(v)) => vec![*v],
        _ => Vec::new(),
    }
}

pub fn counts(s: &Study, name: &str) -> Vec<u64> {
    match get(s, name) {
        Some(Param::Counts(v)) => v.clone(),
        _ => Vec::new(),
    }
}

pub fn name(s: &Study, name: &str) -> Option<String> {
    match get(s, name) {
        Some(Param::Name(n)) => Some(n.clone()),
        _ => None,
    }
}

/// A place: its FE node and the name it was given by.
pub fn place(s: &Study, name: &str) -> Option<(u32, Option<String>)> {
    match get(s, name) {
        Some(Param::Node { node, name }) => Some((*node, name.clone())),
        _ => None,
    }
}
