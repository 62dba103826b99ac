//! Axes and their ranges: from the data (padded, whole decades on a log axis) or fixed by the user.

/// An axis in axis space (log10 of the values on a log axis), `lo < hi`, finite span.
#[derive(Clone, Copy, Debug)]
pub struct Axis {
    pub lo: f64,
    pub hi: f64,
    pub log: bool,
    /// The label says degrees: ticks by 15, 30, 45, 90… where that suits the range.
    pub degrees: bool,
    /// Every value on the axis is a whole number (a count): ticks only at whole numbers.
    pub integral: bool,
}

impl Axis {
    /// Position along the axis, 0 at `lo` and 1 at `hi`; far-away values are clamped to ±1e12.
    pub fn norm(&self, v: f64) -> f64 {
        let u = (v - self.lo) / (self.hi - self.lo);
        if u.is_nan() {
            0.5
        } else {
            u.clamp(-1e12, 1e12)
        }
    }
}

const LIMIT: f64 = f64::MAX / 4.0;

/// A range around a single value.
fn around(c: f64) -> (f64, f64) {
    if c == 0.0 {
        return (-1.0, 1.0);
    }
    let d = c.abs() * 0.1;
    let (lo, hi) = ((c - d).max(-LIMIT), (c + d).min(LIMIT));
    if hi > lo {
        (lo, hi)
    } else {
        (c - 1.0, c + 1.0)
    }
}

/// `lo < hi` with a finite span, whatever comes in (finite values).
pub fn settle(lo: f64, hi: f64) -> (f64, f64) {
    let (lo, hi) = (lo.clamp(-LIMIT, LIMIT), hi.clamp(-LIMIT, LIMIT));
    let mid = lo / 2.0 + hi / 2.0;
    if hi - lo <= mid.abs() * 1e-12 {
        around(mid)
    } else {
        (lo, hi)
    }
}

/// The smallest span of an automatic linear range, relative to its centre: tick labels then
/// need at most about five significant figures (a converged frequency is a flat line, its
/// digits are in the table).
const MIN_RELATIVE_SPAN: f64 = 1e-3;

pub fn auto_linear(min: f64, max: f64) -> (f64, f64) {
    let (min, max) = widen(min, max);
    let (lo, hi) = settle(min, max);
    if (lo, hi) != (min, max) {
        return (lo, hi);
    }
    let pad = 0.04 * hi - 0.04 * lo;
    let mut a = lo - pad;
    let mut b = hi + pad;
    if lo >= 0.0 && a < 0.0 {
        a = 0.0;
    }
    if hi <= 0.0 && b > 0.0 {
        b = 0.0;
    }
    settle(a, b)
}

/// `[min, max]` widened about its centre to at least [`MIN_RELATIVE_SPAN`].
fn widen(min: f64, max: f64) -> (f64, f64) {
    let mid = min / 2.0 + max / 2.0;
    let least = mid.abs() * MIN_RELATIVE_SPAN;
    if max - min >= least || !least.is_finite() {
        (min, max)
    } else {
        (mid - least / 2.0, mid + least / 2.0)
    }
}

/// Most decades an automatic log axis spans, down from the data's maximum: a response that
/// starts at zero speed (∝ Ω²) would otherwise spread over eight decades, the part that
/// matters squeezed into a few.
pub const MAX_DECADES: f64 = 5.0;

/// Whole decades around `[min, max]` (log10 values), at most [`MAX_DECADES`].
pub fn auto_log(min: f64, max: f64) -> (f64, f64) {
    let hi = (max - 1e-9).ceil();
    let lo = (min.max(hi - MAX_DECADES) + 1e-9).floor();
    if hi - lo < 1.0 {
        // A single value on a decade: one decade either side.
        (lo.min(hi) - 1.0, lo.min(hi) + 1.0)
    } else {
        (lo, hi)
    }
}

pub fn user_range(range: Option<(f64, f64)>, log: bool) -> Option<(f64, f64)> {
    let (a, b) = range?;
    let (a, b) = if log {
        if !(a > 0.0 && b > 0.0) {
            return None;
        }
        (a.log10(), b.log10())
    } else {
        (a, b)
    };
    if !a.is_finite() || !b.is_finite() {
        return None;
    }
    let (lo, hi) = if a <= b { (a, b) } else { (b, a) };
    if log && hi - lo < 1e-9 {
        return Some((lo - 1.0, hi + 1.0));
    }
    Some(settle(lo, hi))
}

pub fn min_max(values: impl Iterator<Item = f64>) -> Option<(f64, f64)> {
    values.fold(None, |acc, v| match acc {
        None => Some((v, v)),
        Some((a, b)) => Some((a.min(v), b.max(v))),
    })
}
