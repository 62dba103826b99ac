//! Exact resonance peaks of a swept response: a peak of the sweep grid (a point above its left
//! neighbour and not below its right one) is only where the true maximum lies within two grid
//! steps, and its value can be far below the true one (a 0.5 Hz grid reads a lightly damped
//! mode's peak several dB low). Each is refined by Brent's search on the bracket of its two
//! neighbours, evaluating the response itself between the grid points (Brent 1973; Press et al.,
//! *Numerical Recipes*, 3rd ed., §10.3), and its half-power points |r| = |r_peak|/√2 are found by
//! interpolation on a bracket, giving the amplification factor Q = x_peak / (x₂ − x₁) of API 684
//! (§2.8.1: "the critical speed divided by the difference of the half-power speeds"), which for a
//! lightly damped mode is 1/(2ζ).
//!
//! Each evaluation is a band LU of the whole model, so both searches are built to need few. They
//! work on g = 1/|r|², not on |r|: near an isolated resonance r ≈ a/(x − p) for a pole
//! p = x₀ + jw with a slowly varying residue a, so g ≈ ((x − x₀)² + w²)/|a|² is a parabola in x
//! across the whole resonance — |r| is one only within its half-power band, narrower than a grid
//! step for a light mode. The maximum's search starts from the three grid points already computed
//! (no evaluation), and its first parabolic step lands near the peak however coarse the grid; the
//! half-power level g = 2 g_peak is then nearly a straight line in s = (x − x_peak)², on which
//! interpolation from the bracket [peak, first grid point below the level] (both values known)
//! converges in two or three steps, its first being the parabola's own estimate. About 10
//! evaluations a peak in all, where Brent on |r| from a golden section and false position in x
//! took about 25.
//!
//! The search assumes one maximum per bracket, as near an isolated resonance; it only ever moves
//! to a point above the best so far, so the refined peak is never below the grid's own.

use faer::c64;

use super::AnalysisError;

/// Relative accuracy of a peak's abscissa (frequency or speed). The results promise 1e-6 in the
/// peak's location and amplitude; this gives the location with a margin of 100, and the
/// amplitude too: near the maximum |r| ≈ |r_peak| (1 − ½(δ/w)²) for an error δ and the
/// half-power half-width w = x/(2Q), so the amplitude's relative error is ½(2Q·1e-8)², below
/// 1e-6 for any Q up to 7·10⁴ (a rotor's modes have Q of at most a few thousand). The search
/// stops after evaluating a parabolic step shorter than this, so the error is far smaller than
/// the tolerance (the parabola's vertex converges superlinearly). A location closer than √ε of
/// w cannot be resolved from |r| (it is flat to second order); for Q ≥ 1 that is below 1e-8.
pub const X_TOLERANCE: f64 = 1e-8;
/// Relative accuracy of s = δ², δ a half-power point's distance from the peak: δ to half of it,
/// so Q = x/(δ₁ + δ₂) to 5e-9 relative (the promise is 1e-6). As for the peak, the search stops
/// when an interpolation step moves less than this, its error then being far below the move.
const HALF_POWER_TOLERANCE: f64 = 1e-8;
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

/// The peaks of the response sampled as `magnitude` (= |r|, as `response` gives it) on the
/// increasing `grid`, each refined between its neighbours with `response`.
pub fn refine(grid: &[f64], magnitude: &[f64], response: &mut Response<'_>) -> Result<Vec<Peak>, AnalysisError> {
    let mut peaks = Vec::new();
    for i in grid_peaks(magnitude) {
        let (x, r) = maximum(grid, magnitude, i, response)?;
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

/// g = 1/|r|², the function both searches work on (module doc).
fn inverse_square(magnitude: f64) -> f64 {
    (magnitude * magnitude).recip()
}

/// The maximum of |r| between the grid peak `i`'s neighbours: x and r(x). Brent's method (golden
/// sections with parabolic steps, *Numerical Recipes* §10.3) minimising g = 1/|r|², started from
/// the three grid points (the peak best, its neighbours next), whose values are known; it stops
/// when the bracket has closed to the tolerance, or after evaluating a parabolic step shorter
/// than it.
fn maximum(
    grid: &[f64],
    magnitude: &[f64],
    i: usize,
    response: &mut Response<'_>,
) -> Result<(f64, c64), AnalysisError> {
    const GOLDEN: f64 = 0.381_966_011_250_105_1; // (3 − √5)/2
    let (mut a, mut b) = (grid[i - 1], grid[i + 1]);
    let g = |k: usize| inverse_square(magnitude[k]);
    let (mut x, mut gx) = (grid[i], g(i));
    // The response at x once evaluated: the grid keeps only |r|.
    let mut rx: Option<c64> = None;
    let (near, far) = if magnitude[i - 1] >= magnitude[i + 1] {
        (i - 1, i + 1)
    } else {
        (i + 1, i - 1)
    };
    let (mut w, mut gw, mut v, mut gv) = (grid[near], g(near), grid[far], g(far));
    // The last two steps: a first parabolic step is accepted anywhere in the bracket.
    let (mut d, mut e) = (b - a, b - a);
    // Each step evaluates once: `evaluations` made before this one.
    for evaluations in 0..MAX_STEPS {
        let middle = 0.5 * (a + b);
        let tol1 = X_TOLERANCE * x.abs() + f64::MIN_POSITIVE;
        let tol2 = 2.0 * tol1;
        if (x - middle).abs() <= tol2 - 0.5 * (b - a) {
            break;
        }
        let mut golden = true;
        let mut last = false;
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
                golden = false;
                // The vertex is within the tolerance of x: evaluate it and stop (x's error is
                // about |d|, the vertex's far less). Not on the grid's own parabola alone.
                last = d.abs() <= tol1 && evaluations > 0;
                let u = x + d;
                if !last && (u - a < tol2 || b - u < tol2) {
                    d = tol1.copysign(middle - x);
                }
            }
        }
        if golden {
            e = if x >= middle { a - x } else { b - x };
            d = GOLDEN * e;
        }
        let u = if last || d.abs() >= tol1 {
            x + d
        } else {
            x + tol1.copysign(d)
        };
        let ru = response(u)?;
        let gu = inverse_square(ru.norm());
        if gu <= gx {
            if u >= x {
                a = x;
            } else {
                b = x;
            }
            (v, gv, w, gw) = (w, gw, x, gx);
            (x, gx, rx) = (u, gu, Some(ru));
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
        if last {
            break;
        }
    }
    let r = match rx {
        Some(r) => r,
        None => response(x)?,
    };
    Ok((x, r))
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
    let d1 = half_power_distance(x, peak, (grid[l], magnitude[l]), response)?;
    let d2 = half_power_distance(x, peak, (grid[r], magnitude[r]), response)?;
    Ok(Some(x / (d1 + d2)))
}

/// The distance from the peak at `x` (|r| = `peak`) to its half-power point on the side of
/// `outside` = (x_o, |r(x_o)|), |r(x_o)| below the level: the root of
/// φ(s) = g(x ± √s)/g_peak − 2 on the bracket [0, (x_o − x)²], whose ends are both known
/// (φ(0) = −1 at the peak, φ(x_o) from the grid). φ is nearly linear in s (module doc): the
/// first step is false position (the parabola's estimate), the next ones inverse quadratic
/// interpolation through the bracket's ends and the end last replaced (Brent 1973, ch. 4:
/// superlinear, order 1.84), false position or a bisection when that leaves the bracket, which
/// always holds the root.
fn half_power_distance(
    x: f64,
    peak: f64,
    (outside, magnitude): (f64, f64),
    response: &mut Response<'_>,
) -> Result<f64, AnalysisError> {
    let sign = (outside - x).signum();
    let phi = |m: f64| (peak / m).powi(2) - 2.0;
    // φ(a) < 0 < φ(b).
    let (mut a, mut fa) = (0.0, -1.0);
    let (mut b, mut fb) = ((outside - x).powi(2), phi(magnitude));
    let mut replaced: Option<(f64, f64)> = None;
    let mut c = b;
    for _ in 0..MAX_STEPS {
        let inside = |s: f64| a < s && s < b;
        let next = replaced
            .map(|d| inverse_quadratic((a, fa), (b, fb), d))
            .filter(|&s| inside(s))
            .unwrap_or_else(|| {
                // |r(x_o)| = 0 makes φ(b) infinite and false position undefined: bisect.
                let s = (a * fb - b * fa) / (fb - fa);
                if inside(s) {
                    s
                } else {
                    0.5 * (a + b)
                }
            });
        let moved = (next - c).abs();
        c = next;
        if moved <= HALF_POWER_TOLERANCE * c || b - a <= HALF_POWER_TOLERANCE * c {
            break;
        }
        let fc = phi(response(x + sign * c.sqrt())?.norm());
        if fc == 0.0 {
            break;
        }
        if fc < 0.0 {
            replaced = Some((a, fa));
            (a, fa) = (c, fc);
        } else {
            replaced = Some((b, fb));
            (b, fb) = (c, fc);
        }
    }
    Ok(c.sqrt())
}

/// The zero of the quadratic s(φ) through three points (s, φ(s)) (inverse quadratic
/// interpolation, Lagrange's form); not finite when two values of φ coincide.
fn inverse_quadratic((a, fa): (f64, f64), (b, fb): (f64, f64), (d, fd): (f64, f64)) -> f64 {
    a * fb * fd / ((fa - fb) * (fa - fd))
        + b * fa * fd / ((fb - fa) * (fb - fd))
        + d * fa * fb / ((fd - fa) * (fd - fb))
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
            // Each evaluation is a band LU: the searches on 1/|r|² from the grid's own values
            // take 10 to 14 here (Brent on |r| from a golden section and false position in x
            // took about 25, golden sections and bisections about a hundred).
            assert!(calls.get() <= 16, "step {step}: {} evaluations", calls.get());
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
