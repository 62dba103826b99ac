//! Decimation that keeps the envelope: a long time history reduced to its least and greatest
//! value in each pixel column, instead of every k-th sample (which aliases a fast oscillation
//! into a slower one and misses its peaks).

/// The points to draw for samples at times `t` with bands `[lo, hi]` (a plain signal: `lo` =
/// `hi`), reduced to at most two per column of `columns` equal columns across `x_range`: the
/// column's least and greatest value, in the order they occur. So the drawn line reaches every
/// column's extremes, and the global maximum and minimum exactly. Samples outside `x_range` are
/// left out; a non-finite sample breaks the line (a NaN point after its column's extremes).
pub fn envelope(t: &[f64], lo: &[f64], hi: &[f64], x_range: (f64, f64), columns: usize) -> Vec<(f64, f64)> {
    let (x0, x1) = x_range;
    let columns = columns.max(1);
    let width = (x1 - x0) / columns as f64;
    let column = |x: f64| (((x - x0) / width).floor().max(0.0) as usize).min(columns - 1);
    let mut out = Vec::new();
    let mut current: Option<Column> = None;
    for ((&x, &a), &b) in t.iter().zip(lo).zip(hi) {
        if !(x >= x0 && x <= x1) {
            continue;
        }
        let c = column(x);
        if let Some(k) = current.take_if(|k| k.index != c) {
            k.emit(&mut out);
        }
        let k = current.get_or_insert_with(|| Column::new(c, x));
        k.take(x, a, b);
    }
    if let Some(k) = current {
        k.emit(&mut out);
    }
    out
}

/// One column's extremes so far.
struct Column {
    index: usize,
    min: (f64, f64),
    max: (f64, f64),
    /// Where a non-finite sample was seen.
    broken: Option<f64>,
    /// Which extreme came first (the minimum's sample index before the maximum's).
    min_first: bool,
    seen: u64,
    min_at: u64,
    max_at: u64,
}

impl Column {
    fn new(index: usize, x: f64) -> Column {
        Column {
            index,
            min: (x, f64::INFINITY),
            max: (x, f64::NEG_INFINITY),
            broken: None,
            min_first: true,
            seen: 0,
            min_at: 0,
            max_at: 0,
        }
    }

    fn take(&mut self, x: f64, lo: f64, hi: f64) {
        self.seen += 1;
        if !(lo.is_finite() && hi.is_finite()) {
            self.broken = Some(x);
            return;
        }
        if lo < self.min.1 {
            self.min = (x, lo);
            self.min_at = self.seen;
        }
        if hi > self.max.1 {
            self.max = (x, hi);
            self.max_at = self.seen;
        }
        // Within one sample's band the order is unknown: rising is as good a guess as any.
        self.min_first = self.min_at <= self.max_at;
    }

    fn emit(self, out: &mut Vec<(f64, f64)>) {
        if self.min.1 <= self.max.1 {
            let (first, second) = if self.min_first {
                (self.min, self.max)
            } else {
                (self.max, self.min)
            };
            out.push(first);
            if second != first {
                out.push(second);
            }
        }
        if let Some(x) = self.broken {
            out.push((x, f64::NAN));
        }
    }
}
