//! A checked study: its kind, its rotor and its settings in SI units (angular rates in rad/s).

use std::collections::BTreeMap;

use serde::Serialize;

use crate::source::Span;

#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum StudyKind {
    Modes,
    Campbell,
    Frf,
    Unbalance,
    Impulse,
    Simulate,
    Convergence,
}

impl StudyKind {
    pub const ALL: [StudyKind; 7] = [
        StudyKind::Modes,
        StudyKind::Campbell,
        StudyKind::Frf,
        StudyKind::Unbalance,
        StudyKind::Impulse,
        StudyKind::Simulate,
        StudyKind::Convergence,
    ];

    pub fn keyword(self) -> &'static str {
        match self {
            StudyKind::Modes => "modes",
            StudyKind::Campbell => "campbell",
            StudyKind::Frf => "frf",
            StudyKind::Unbalance => "unbalance",
            StudyKind::Impulse => "impulse",
            StudyKind::Simulate => "simulate",
            StudyKind::Convergence => "convergence",
        }
    }
}

#[derive(Clone, Debug, Serialize)]
pub struct Study {
    pub name: String,
    pub kind: StudyKind,
    pub rotor: String,
    /// Every field of the study's schema, defaults filled in, by name.
    pub params: BTreeMap<String, Param>,
    #[serde(skip)]
    pub span: Span,
}

/// An evenly stepped range `start to stop step step`; `stop` is included when the steps land on it.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Range {
    pub start: f64,
    pub stop: f64,
    pub step: f64,
}

impl Range {
    /// Number of points: steps that stay within `stop` (a rounding tolerance of 1e-9 steps).
    pub fn len(&self) -> usize {
        ((self.stop - self.start) / self.step + 1e-9).floor() as usize + 1
    }

    pub fn is_empty(&self) -> bool {
        false
    }

    pub fn points(&self) -> impl Iterator<Item = f64> + '_ {
        (0..self.len()).map(|i| self.start + i as f64 * self.step)
    }
}

/// A study setting.
#[derive(Clone, Debug, PartialEq, Serialize)]
#[serde(untagged)]
pub enum Param {
    Scalar(f64),
    Count(u64),
    Range(Range),
    List(Vec<f64>),
    Counts(Vec<u64>),
    /// A named element, sensor or controller of the rotor, or a choice such as `rotating`.
    Name(String),
    /// A place on the rotor: its FE node number, and the name it was given by (an element, a
    /// sensor or a station), if any.
    Node {
        node: u32,
        name: Option<String>,
    },
    Record(BTreeMap<String, Param>),
}
