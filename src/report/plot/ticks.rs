//! Tick choice and tick labels: nice linear steps (degrees by 15, 30, 45, 90…), decades on a log axis.

use super::ranges::Axis;
use super::text::text_width;

pub struct Ticks {
    /// Normalised position and label.
    pub major: Vec<(f64, String)>,
    /// Normalised positions of unlabelled grid lines.
    pub minor: Vec<f64>,
}

/// Linear ticks at multiples of a nice step (see [`step`]): the finest whose labels keep
/// `spacing(width of the widest label)` pixels apart on an axis of `len` pixels; if none does,
/// the coarsest that still has two ticks.
pub fn linear_ticks(axis: &Axis, len: f64, spacing: impl Fn(f64) -> f64, font: f64) -> Ticks {
    let mut raw = (axis.hi - axis.lo) / 15.0;
    if axis.integral {
        raw = raw.max(1.0);
    }
    let mut best = None;
    for _ in 0..64 {
        let Some((t, step)) = nice(axis, raw) else { break };
        if t.major.len() < 2 && best.is_some() {
            break;
        }
        let widest = t.major.iter().map(|(_, l)| text_width(l, font)).fold(0.0, f64::max);
        let gap = match (t.major.first(), t.major.get(1)) {
            (Some(a), Some(b)) => (b.0 - a.0) * len,
            _ => f64::INFINITY,
        };
        let fits = gap >= spacing(widest);
        best = Some(t);
        if fits {
            break;
        }
        raw = step * 1.0001;
    }
    best.unwrap_or_else(|| Ticks {
        major: vec![
            (0.0, crate::number::sig(axis.lo, 4)),
            (1.0, crate::number::sig(axis.hi, 4)),
        ],
        minor: Vec::new(),
    })
}

/// The tick step for about `raw` per tick, and the power of ten its labels must resolve:
/// 1, 2, 2.5 or 5 × 10^e (not 2.5 on an integral axis); on an axis in degrees 10…360 by 15,
/// 30, 45, 90, 180 or 360.
fn step(raw: f64, degrees: bool, integral: bool) -> (f64, i32) {
    if degrees && raw > 5.0 && raw <= 360.0 {
        for s in [10.0, 15.0, 30.0, 45.0, 90.0, 180.0, 360.0] {
            if s >= raw * (1.0 - 1e-9) {
                return (s, 0);
            }
        }
    }
    let e = raw.log10().floor() as i32;
    let f = raw / 10f64.powi(e);
    for (m, resolution) in [(1.0, e), (2.0, e), (2.5, e - 1), (5.0, e)] {
        if integral && m == 2.5 && e <= 0 {
            continue;
        }
        if f <= m * (1.0 + 1e-9) {
            return (m * 10f64.powi(e), resolution);
        }
    }
    (10f64.powi(e + 1), e + 1)
}

/// Ticks at the nice step for about `raw` per tick, and that step.
fn nice(axis: &Axis, raw: f64) -> Option<(Ticks, f64)> {
    if !(raw > 0.0 && raw.is_finite()) {
        return None;
    }
    let (step, e) = step(raw, axis.degrees, axis.integral);
    if !(step > 0.0 && step.is_finite()) {
        return None;
    }
    let k0 = (axis.lo / step - 1e-9).ceil();
    let k1 = (axis.hi / step + 1e-9).floor();
    if !(k1 - k0 >= 0.0 && k1 - k0 <= 1000.0) {
        return None;
    }
    let values: Vec<f64> = (0..=(k1 - k0) as i64).map(|i| (k0 + i as f64) * step).collect();
    let largest = values.iter().fold(0.0f64, |a, v| a.max(v.abs()));
    let decimals = (-e).max(0) as usize;
    let fixed = largest < 1e5 && decimals <= 5 && (largest >= 1e-3 || largest == 0.0);
    let major = values
        .iter()
        .map(|&v| {
            let v = if v.abs() < step * 1e-6 { 0.0 } else { v };
            (axis.norm(v).clamp(0.0, 1.0), linear_label(v, e, decimals, fixed))
        })
        .collect();
    Some((
        Ticks {
            major,
            minor: Vec::new(),
        },
        step,
    ))
}

/// A tick label: fixed with the step's decimals, or scientific with just the digits the step
/// needs (`2.5×10⁶`, `10⁻⁵`).
fn linear_label(v: f64, step_exp: i32, decimals: usize, fixed: bool) -> String {
    if v == 0.0 {
        return "0".to_string();
    }
    if fixed {
        let s = format!("{v:.decimals$}");
        return if s.trim_start_matches('-').chars().all(|c| c == '0' || c == '.') {
            "0".to_string()
        } else {
            s
        };
    }
    let exp: i32 = format!("{v:e}")
        .split_once('e')
        .and_then(|(_, e)| e.parse().ok())
        .unwrap_or(0);
    let digits = (exp - step_exp).clamp(0, 16) as usize;
    let s = format!("{v:.digits$e}");
    let (mantissa, exp) = s.split_once('e').unwrap_or((&s, "0"));
    let mantissa = if mantissa.contains('.') {
        mantissa.trim_end_matches('0').trim_end_matches('.')
    } else {
        mantissa
    };
    power_label(mantissa, exp.parse().unwrap_or(0))
}

/// `m×10ⁿ` with a superscript exponent; `10ⁿ` for a mantissa of 1 (`-10ⁿ` for -1).
pub fn power_label(mantissa: &str, exp: i64) -> String {
    let power = format!("10{}", superscript(exp));
    match mantissa {
        "1" => power,
        "-1" => format!("-{power}"),
        m => format!("{m}×{power}"),
    }
}

/// An integer in superscript digits (`-4` → `⁻⁴`).
fn superscript(n: i64) -> String {
    n.to_string()
        .chars()
        .map(|c| match c {
            '-' => '⁻',
            '0' => '⁰',
            '1' => '¹',
            '2' => '²',
            '3' => '³',
            '4' => '⁴',
            '5' => '⁵',
            '6' => '⁶',
            '7' => '⁷',
            '8' => '⁸',
            _ => '⁹',
        })
        .collect()
}

/// The decades between which a log axis's labels are plain numbers (`0.01` … `10000`); an
/// axis reaching outside is labelled in powers of ten throughout.
const PLAIN_DECADES: (i64, i64) = (-2, 4);

/// The label of m × 10ⁿ on a log axis.
fn decade_label(m: i64, n: i64, plain: bool) -> String {
    if plain {
        crate::number::sig(m as f64 * 10f64.powi(n as i32), 1)
    } else {
        power_label(&m.to_string(), n)
    }
}

/// Decade ticks (`10⁻⁶`, or plain numbers between 0.01 and 10000), every k-th decade when they
/// would crowd; minor grid lines at 2…9 × 10^n when there is room. A range narrower than two
/// decades also gets 2 and 5.
pub fn log_ticks(axis: &Axis, len: f64, min_gap: f64) -> Ticks {
    let (lo, hi) = (axis.lo, axis.hi);
    let plain = lo.floor() as i64 >= PLAIN_DECADES.0 && hi.ceil() as i64 <= PLAIN_DECADES.1;
    let per = len / (hi - lo);
    let d0 = (lo - 1e-9).ceil() as i64;
    let d1 = (hi + 1e-9).floor() as i64;
    let within = |v: f64| v >= lo - 1e-9 && v <= hi + 1e-9;
    let at = |v: f64| axis.norm(v).clamp(0.0, 1.0);
    let mut k = 1i64;
    for candidate in [1, 2, 3, 5, 10, 20, 25, 50, 100, 200, 250, 500, 1000] {
        k = candidate;
        if candidate as f64 * per >= min_gap {
            break;
        }
    }
    let mut major = Vec::new();
    let mut minor = Vec::new();
    if d1 >= d0 && d1 - d0 <= 2000 {
        for n in d0..=d1 {
            if n.rem_euclid(k) == 0 {
                major.push((at(n as f64), decade_label(1, n, plain)));
            } else if per >= 3.0 {
                minor.push(at(n as f64));
            }
        }
    }
    if major.len() >= 2 {
        if k == 1 && per >= 4.0 * min_gap / 2.6 {
            for n in (d0 - 1)..=d1 {
                for m in 2..=9 {
                    let v = n as f64 + (m as f64).log10();
                    if within(v) {
                        minor.push(at(v));
                    }
                }
            }
        }
        return Ticks { major, minor };
    }
    // Less than two decades in view: label 1, 2, 5 (or every digit) × 10^n.
    let (f0, f1) = (lo.floor() as i64, hi.ceil() as i64);
    for digits in [&[1, 2, 5][..], &[1, 2, 3, 4, 5, 6, 7, 8, 9][..]] {
        major.clear();
        minor.clear();
        for n in f0..=f1 {
            for m in 1..=9 {
                let v = n as f64 + (m as f64).log10();
                if !within(v) {
                    continue;
                }
                if digits.contains(&m) {
                    major.push((at(v), decade_label(m, n, plain)));
                } else {
                    minor.push(at(v));
                }
            }
        }
        if major.len() >= 2 {
            break;
        }
    }
    if major.len() < 2 {
        major = vec![(0.0, log_label(lo)), (1.0, log_label(hi))];
    }
    Ticks { major, minor }
}

fn log_label(v: f64) -> String {
    crate::number::sig(10f64.powf(v), 3)
}
