//! Exact resonance peaks of a swept response: a peak of the sweep grid (a point above its left
//! neighbour and not below its right one) is only where the true maximum lies within two grid
//! steps, and its value can be far below the true one (a 0.5 Hz grid reads a lightly damped
//! mode's peak several dB low). Each is refined by a golden-section search for the maximum of
//! |r(x)| on the bracket of its two neighbours, evaluating the response itself between the grid
//! points (Kiefer 1953; Press et al., *Numerical Recipes*, 3rd ed., §10.2), and its half-power
//! points |r| = |r_peak|/√2 are found by bisection, giving the amplification factor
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
        let (x, r) = maximum(grid[i - 1], grid[i + 1], response)?;
        let q_factor = q_factor(grid, magnitude, i, x, r.norm(), response)?;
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

/// The maximum of |r| on [a, b] by golden-section search: x and r(x).
fn maximum(mut a: f64, mut b: f64, response: &mut Response<'_>) -> Result<(f64, c64), AnalysisError> {
    let g = (5f64.sqrt() - 1.0) / 2.0;
    let mut x1 = b - g * (b - a);
    let mut x2 = a + g * (b - a);
    let mut r1 = response(x1)?;
    let mut r2 = response(x2)?;
    let width = |a: f64, b: f64| (b - a).abs() <= X_TOLERANCE * a.abs().max(b.abs()).max(f64::MIN_POSITIVE);
    while !width(a, b) {
        if r1.norm() >= r2.norm() {
            (b, x2, r2) = (x2, x1, r1);
            x1 = b - g * (b - a);
            r1 = response(x1)?;
        } else {
            (a, x1, r1) = (x1, x2, r2);
            x2 = a + g * (b - a);
            r2 = response(x2)?;
        }
    }
    Ok(if r1.norm() >= r2.norm() { (x1, r1) } else { (x2, r2) })
}

/// Q = x_peak / (x₂ − x₁) from the half-power points on each side of the peak at grid index
/// `i`, found by walking the grid outward to the first point below the half-power level and
/// bisecting; `None` when a side leaves the sweep, or meets a rise (another peak) first.
fn q_factor(
    grid: &[f64],
    magnitude: &[f64],
    i: usize,
    x: f64,
    peak: f64,
    response: &mut Response<'_>,
) -> Result<Option<f64>, AnalysisError> {
    let level = peak / 2f64.sqrt();
    let below = |k: usize| magnitude[k] < level;
    let left = (0..i)
        .rev()
        .take_while(|&k| k + 1 == i || magnitude[k] <= magnitude[k + 1])
        .find(|&k| below(k));
    let right = (i + 1..grid.len())
        .take_while(|&k| k == i + 1 || magnitude[k] <= magnitude[k - 1])
        .find(|&k| below(k));
    let (Some(l), Some(r)) = (left, right) else {
        return Ok(None);
    };
    // The grid points next to the crossings may lie on the other side of the refined peak
    // (the true peak is anywhere in [i − 1, i + 1]): bracket from the peak itself there.
    let x1 = crossing(grid[l], grid[l + 1].min(x), level, response)?;
    let x2 = crossing(grid[r], grid[r - 1].max(x), level, response)?;
    Ok(Some(x / (x2 - x1)))
}

/// Where |r| = `level` between `outside` (below it) and `inside` (above it), by bisection.
fn crossing(mut outside: f64, mut inside: f64, level: f64, response: &mut Response<'_>) -> Result<f64, AnalysisError> {
    while (outside - inside).abs() > HALF_POWER_TOLERANCE * outside.abs().max(inside.abs()) {
        let mid = 0.5 * (outside + inside);
        if response(mid)?.norm() < level {
            outside = mid;
        } else {
            inside = mid;
        }
    }
    Ok(0.5 * (outside + inside))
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
        let mut h = |w: f64| Ok(c64::new(1.0, 0.0) / c64::new(k - m * w * w, c * w));
        let w_peak = wn * (1.0 - 2.0 * zeta * zeta).sqrt();
        let h_peak = 1.0 / (2.0 * k * zeta * (1.0 - zeta * zeta).sqrt());
        let root = 2.0 * zeta * (1.0 - zeta * zeta).sqrt();
        let w1 = wn * (1.0 - 2.0 * zeta * zeta - root).sqrt();
        let w2 = wn * (1.0 - 2.0 * zeta * zeta + root).sqrt();
        for step in [0.31, 3.7, 17.0] {
            let grid: Vec<f64> = (0..)
                .map(|i| 1.0 + i as f64 * step)
                .take_while(|w| *w < 2.0 * wn)
                .collect();
            let magnitude: Vec<f64> = grid.iter().map(|&w| h(w).unwrap().norm()).collect();
            let peaks = refine(&grid, &magnitude, &mut h).expect("refined");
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
