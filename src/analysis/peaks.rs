//! Exact resonance peaks of a swept response: a peak of the sweep grid (a point above its left
//! neighbour and not below its right one) is only where the true maximum lies within two grid
//! steps, and its value can be far below the true one (a 0.5 Hz grid reads a lightly damped
//! mode's peak several dB low). Each is refined by Brent's search for the maximum of |r(x)| on
//! the bracket of its two neighbours, evaluating the response itself between the grid points
//! (Brent 1973; Press et al., *Numerical Recipes*, 3rd ed., §10.3), and its half-power points
//! |r| = |r_peak|/√2 are found by false position (Illinois), giving the amplification factor
//! Q = x_peak / (x₂ − x₁) of API 684 (§2.8.1: "the critical speed divided by the difference of the
//! half-power speeds"), which for a lightly damped mode is 1/(2ζ).
//!
//! The search assumes |r| unimodal on each bracket, as it is near an isolated resonance. It
//! narrows the bracket to [`X_TOLERANCE`] relative, but near a maximum |r| is flat to second
//! order, so the abscissa is known only to about √ε of the peak's half-power width (a lightly
//! damped mode's is narrow: 1e-10 of its frequency at Q ≈ 300); the value |r| is exact to
//! rounding.

use faer::c64;

use super::AnalysisError;

/// Relative width to which a peak's abscissa (frequency or speed) is located.
pub const X_TOLERANCE: f64 = 1e-10;
/// Relative width to which a half-power point is located.
const HALF_POWER_TOLERANCE: f64 = 1e-10;
/// Evaluations a search may take (each a band LU); both converge in far fewer.
const MAX_STEPS: usize = 100;

/// A refined peak: where (rad/s), the response there, and the amplification factor when both
/// half-power points lie within the sweep.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Peak {
    pub x: f64,
    pub response: c64,
    pub q_factor: Option<f64>,
}

/// The response r(x) at any x within the sweep.
pub type Response<'a> = dyn FnMut(f64) -> Result<c64, AnalysisError> + 'a;

/// The peaks of the response sampled as `magnitude` (= |r|) on the increasing `grid`, each
/// refined between its neighbours with `response`.
pub fn refine(grid: &[f64], magnitude: &[f64], response: &mut Response<'_>) -> Result<Vec<Peak>, AnalysisError> {
    let mut peaks = Vec::new();
    for i in grid_peaks(magnitude) {
        let (mut x, mut r) = maximum(grid[i - 1], grid[i + 1], response)?;
        // Two maxima within the bracket (peaks closer than a grid step) can lead the search to
        // the lower one: the refined peak is never below the grid's own.
        if r.norm() < magnitude[i] {
            (x, r) = (grid[i], response(grid[i])?);
        }
        let q_factor = q_factor(grid, magnitude, x, r.norm(), response)?;
        peaks.push(Peak {
            x,
            response: r,
            q_factor,
        });
    }
    Ok(peaks)
}

/// Interior local maxima of `h`: above the left neighbour, not below the right one.
pub fn grid_peaks(h: &[f64]) -> Vec<usize> {
    (1..h.len().saturating_sub(1))
        .filter(|&i| h[i] > h[i - 1] && h[i] >= h[i + 1])
        .collect()
}

/// The maximum of |r| on [a, b] by Brent's method (golden sections with parabolic steps,
/// *Numerical Recipes* §10.3), which needs about a quarter of the evaluations of golden sections
/// alone on a smooth peak: x and r(x).
fn maximum(a: f64, b: f64, response: &mut Response<'_>) -> Result<(f64, c64), AnalysisError> {
    const GOLDEN: f64 = 0.381_966_011_250_105_1; // (3 − √5)/2
    let (mut a, mut b) = (a.min(b), a.max(b));
    let mut x = a + GOLDEN * (b - a);
    let mut rx = response(x)?;
    // Brent minimises: g = −|r|.
    let (mut w, mut v) = (x, x);
    let mut gx = -rx.norm();
    let (mut gw, mut gv) = (gx, gx);
    let (mut d, mut e) = (0.0f64, 0.0f64);
    for _ in 0..MAX_STEPS {
        let middle = 0.5 * (a + b);
        let tol1 = X_TOLERANCE * x.abs() + f64::MIN_POSITIVE;
        let tol2 = 2.0 * tol1;
        if (x - middle).abs() <= tol2 - 0.5 * (b - a) {
            break;
        }
        let mut golden = true;
        if e.abs() > tol1 {
            let r = (x - w) * (gx - gv);
            let mut q = (x - v) * (gx - gw);
            let mut p = (x - v) * q - (x - w) * r;
            q = 2.0 * (q - r);
            if q > 0.0 {
                p = -p;
            }
            q = q.abs();
            let previous = e;
            e = d;
            if p.abs() < (0.5 * q * previous).abs() && p > q * (a - x) && p < q * (b - x) {
                d = p / q;
                let u = x + d;
                if u - a < tol2 || b - u < tol2 {
                    d = tol1.copysign(middle - x);
                }
                golden = false;
            }
        }
        if golden {
            e = if x >= middle { a - x } else { b - x };
            d = GOLDEN * e;
        }
        let u = if d.abs() >= tol1 { x + d } else { x + tol1.copysign(d) };
        let ru = response(u)?;
        let gu = -ru.norm();
        if gu <= gx {
            if u >= x {
                a = x;
            } else {
                b = x;
            }
            (v, gv, w, gw) = (w, gw, x, gx);
            (x, gx, rx) = (u, gu, ru);
        } else {
            if u < x {
                a = u;
            } else {
                b = u;
            }
            if gu <= gw || w == x {
                (v, gv, w, gw) = (w, gw, u, gu);
            } else if gu <= gv || v == x || v == w {
                (v, gv) = (u, gu);
            }
        }
    }
    Ok((x, rx))
}

/// Q = x_peak / (x₂ − x₁) from the half-power points on each side of the refined peak at `x`,
/// found by walking the grid outward from it to the first point below the half-power level and
/// searching between that point and the peak; `None` when a side leaves the sweep, or meets a
/// rise (another peak) first.
fn q_factor(
    grid: &[f64],
    magnitude: &[f64],
    x: f64,
    peak: f64,
    response: &mut Response<'_>,
) -> Result<Option<f64>, AnalysisError> {
    let level = peak / 2f64.sqrt();
    let below = |k: usize| magnitude[k] < level;
    // The grid points on each side of the refined peak, nearest first (a sharp peak's own grid
    // point may already lie below the half-power level, on either side of the peak).
    let split = grid.partition_point(|&g| g < x);
    let left = (0..split)
        .rev()
        .take_while(|&k| k + 1 == split || magnitude[k] <= magnitude[k + 1])
        .find(|&k| below(k));
    let first_right = grid.partition_point(|&g| g <= x);
    let right = (first_right..grid.len())
        .take_while(|&k| k == first_right || magnitude[k] <= magnitude[k - 1])
        .find(|&k| below(k));
    let (Some(l), Some(r)) = (left, right) else {
        return Ok(None);
    };
    let x1 = crossing(grid[l], x, level, response)?;
    let x2 = crossing(grid[r], x, level, response)?;
    Ok(Some(x / (x2 - x1)))
}

/// Where |r| = `level` between `outside` (below it) and `inside` (above it), by the Illinois
/// variant of false position (Dowell & Jarratt 1971: superlinear, and the bracket always holds).
fn crossing(outside: f64, inside: f64, level: f64, response: &mut Response<'_>) -> Result<f64, AnalysisError> {
    let f = |x: f64, response: &mut Response<'_>| -> Result<f64, AnalysisError> { Ok(response(x)?.norm() - level) };
    let (mut a, mut b) = (outside, inside);
    let (mut fa, mut fb) = (f(a, response)?, f(b, response)?);
    let mut side = 0;
    let mut c = b;
    for _ in 0..MAX_STEPS {
        let next = (a * fb - b * fa) / (fb - fa);
        if !next.is_finite() {
            break;
        }
        let moved = (next - c).abs();
        c = next;
        if moved <= HALF_POWER_TOLERANCE * c.abs() || (a - b).abs() <= HALF_POWER_TOLERANCE * c.abs() {
            break;
        }
        let fc = f(c, response)?;
        if fc == 0.0 {
            break;
        }
        if (fc < 0.0) == (fa < 0.0) {
            (a, fa) = (c, fc);
            if side == -1 {
                fb *= 0.5;
            }
            side = -1;
        } else {
            (b, fb) = (c, fc);
            if side == 1 {
                fa *= 0.5;
            }
            side = 1;
        }
    }
    Ok(c)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Source: the damped SDOF receptance H(ω) = 1/(k − mω² + jcω) (e.g. Inman, *Engineering
    /// Vibration*, §2.3): its peak is at ω_n√(1 − 2ζ²) with |H| = 1/(2kζ√(1 − ζ²)), and its
    /// half-power points ω₁,₂² = ω_n²(1 − 2ζ² ∓ 2ζ√(1 − ζ²)) (from |H|² = |H_peak|²/2). On grids
    /// coarse and offset against the peak, both to 1e-9.
    #[test]
    fn the_sdof_peak_is_found_whatever_the_grid() {
        let (m, k, zeta): (f64, f64, f64) = (10.0, 4.0e6, 0.02);
        let wn = (k / m).sqrt();
        let c = 2.0 * zeta * (k * m).sqrt();
        let calls = std::cell::Cell::new(0usize);
        let mut h = |w: f64| {
            calls.set(calls.get() + 1);
            Ok(c64::new(1.0, 0.0) / c64::new(k - m * w * w, c * w))
        };
        let w_peak = wn * (1.0 - 2.0 * zeta * zeta).sqrt();
        let h_peak = 1.0 / (2.0 * k * zeta * (1.0 - zeta * zeta).sqrt());
        let root = 2.0 * zeta * (1.0 - zeta * zeta).sqrt();
        let w1 = wn * (1.0 - 2.0 * zeta * zeta - root).sqrt();
        let w2 = wn * (1.0 - 2.0 * zeta * zeta + root).sqrt();
        // Steps from 0.5 % to 8 % of ω_n, against a half-power band of 4 %: a peak's own grid
        // point can lie below the half-power level.
        for step in [0.31, 3.7, 17.0, 51.0] {
            let grid: Vec<f64> = (0..)
                .map(|i| 1.0 + i as f64 * step)
                .take_while(|w| *w < 2.0 * wn)
                .collect();
            let magnitude: Vec<f64> = grid.iter().map(|&w| h(w).unwrap().norm()).collect();
            calls.set(0);
            let peaks = refine(&grid, &magnitude, &mut h).expect("refined");
            // Each evaluation is a band LU: Brent and false position take a few dozen in all,
            // where golden sections and bisections took about a hundred.
            assert!(calls.get() <= 50, "step {step}: {} evaluations", calls.get());
            assert_eq!(peaks.len(), 1, "step {step}");
            let p = peaks[0];
            assert!(
                (p.x - w_peak).abs() <= 1e-9 * w_peak,
                "step {step}: ω {} vs {w_peak}",
                p.x
            );
            assert!((p.response.norm() - h_peak).abs() <= 1e-9 * h_peak, "step {step}: |H|");
            let q = p.q_factor.expect("both half-power points in the sweep");
            let want = w_peak / (w2 - w1);
            assert!((q - want).abs() <= 1e-9 * want, "step {step}: Q {q} vs {want}");
        }
    }

    /// A peak at the end of the sweep is no interior maximum; one whose half-power point lies
    /// beyond the sweep has no Q. This broad peak (half-power width 2) is located to about √ε
    /// of its width, where |r| stops differing in floating point: 1e-7.
    #[test]
    fn peaks_need_both_sides() {
        assert_eq!(grid_peaks(&[1.0, 2.0, 3.0]), Vec::<usize>::new());
        assert_eq!(grid_peaks(&[1.0, 3.0, 3.0, 1.0]), vec![1]);
        let mut r = |x: f64| Ok(c64::new(1.0 / (1.0 + (x - 1.0).powi(2)), 0.0));
        let grid = [0.9, 1.0, 1.1];
        let magnitude: Vec<f64> = grid.iter().map(|&x| r(x).unwrap().norm()).collect();
        let peaks = refine(&grid, &magnitude, &mut r).expect("refined");
        assert!((peaks[0].x - 1.0).abs() < 1e-7, "{}", peaks[0].x);
        assert_eq!(peaks[0].q_factor, None);
    }
}
