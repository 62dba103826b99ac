//! One eigenpair of the quadratic pencil P(λ) = λ²M + λD + K at a speed, from a nearby one (the
//! branch's eigenvalue extrapolated from the previous speeds and its shape there, or a Krylov
//! Ritz pair to polish): the Campbell sweep's cheap step, one O(n·b²) factorisation of the banded `Pencil` per eigenpair instead of
//! a dense eigen-decomposition of the 2n × 2n first-order problem per speed.
//!
//! With σ the predicted eigenvalue and P(σ) factored once: an inverse-iteration step
//! x ← P(σ)⁻¹P′(σ)x, then residual inverse iteration x ← x − P(σ)⁻¹P(ρ)x, each followed by
//! ρ ← the root nearest the last ρ of the Rayleigh functional xᵀP(ρ)x = 0. P(λ) is complex
//! symmetric (M, C, G, K real symmetric), so the left eigenvector is the conjugate of the right
//! one and the unconjugated form is the two-sided Rayleigh functional, whose error is quadratic
//! in that of x. Each step shrinks the error of x by about |σ − λ|/|σ − λ′| (λ′ the next
//! nearest eigenvalue), tiny for a good prediction; where it is not, P is refactored at ρ (a
//! Rayleigh step). The iteration stops when ρ moves by less than `STEP_TOLERANCE` relative: the
//! error of ρ is then of the order of the square of that — rounding; or when the steps stop
//! shrinking below `ROUNDING_FLOOR` (fine meshes): ρ is then as accurate as the functional's
//! rounding allows. References: P. Lancaster,
//! *Lambda-Matrices and Vibrating Systems*, Pergamon 1966, §5.5 (the Rayleigh functional);
//! A. Neumaier, "Residual inverse iteration for the nonlinear eigenvalue problem", *SIAM J.
//! Numer. Anal.* 22 (1985); H. Voss, "Nonlinear eigenvalue problems", in *Handbook of Linear
//! Algebra*, 2nd ed., 2014, ch. 115.

use faer::c64;

use super::banded::BandLu;
use super::eigen::EigenPair;
use super::pencil::Pencil;

/// At most this many residual steps per eigenpair.
const MAX_STEPS: usize = 8;
/// A residual step that shrinks the change of ρ by less than this factor refactors P at ρ.
const SLOW: f64 = 1e-2;
/// Converged when a step moves ρ by less than this, relative.
const STEP_TOLERANCE: f64 = 1e-10;
/// Converged, too, when the steps stop shrinking (a step at least half the last) below this:
/// the rounding floor of the Rayleigh functional, whose terms xᵀKx and ρ²xᵀMx cancel more as the
/// mesh refines (~5e-10 relative for the 3000-element benchmark rotor, where the 1e-10 above is
/// out of reach).
const ROUNDING_FLOOR: f64 = 1e-8;

/// Where an iteration starts: the products of a unit shape (band order). An iteration returns
/// the one it ended at, for the next speed — the products X x do not depend on Ω.
pub struct Start {
    products: Products,
}

impl Start {
    /// `shape` in DOF order, of any nonzero norm; `None` if it is zero or not finite.
    pub fn new(pencil: &Pencil, shape: &[c64]) -> Option<Start> {
        let mut x: Vec<c64> = (0..pencil.len()).map(|p| shape[pencil.dof(p)]).collect();
        unit(&mut x)?;
        let mut products = Products::new();
        products.update(pencil, &x);
        Some(Start { products })
    }
}

/// The eigenpair of `pencil` at spin speed Ω (λ in the pencil's frame) that the iteration from
/// σ and `start` converges to, and its end as the next start (`lu`: a workspace from
/// `Pencil::workspace`). The shape is in DOF order, of unit norm (its phase is arbitrary: the
/// sweep compares shapes by MAC only). `None` when it does not converge within `MAX_STEPS` or P
/// is singular to the last bit: the caller then solves the full eigenproblem.
pub fn eigenpair_near(
    pencil: &Pencil,
    lu: &mut BandLu,
    omega: f64,
    sigma: c64,
    start: &Start,
) -> Option<(EigenPair, Start)> {
    let n = pencil.len();
    pencil.factor(sigma, omega, lu).ok()?;
    let mut x = vec![c64::new(0.0, 0.0); n];
    start.products.derivative(pencil, sigma, omega, &mut x);
    lu.solve_in_place(&mut x);
    unit(&mut x)?;
    let mut products = Products::new();
    products.update(pencil, &x);
    let mut rho = products.rayleigh(pencil, sigma, omega)?;
    let mut step = vec![c64::new(0.0, 0.0); n];
    let mut previous = f64::INFINITY;
    for _ in 0..MAX_STEPS {
        products.residual(pencil, rho, omega, &mut step);
        lu.solve_in_place(&mut step);
        for (xi, di) in x.iter_mut().zip(&step) {
            *xi -= di;
        }
        unit(&mut x)?;
        products.update(pencil, &x);
        let next = products.rayleigh(pencil, rho, omega)?;
        let change = (next - rho).norm() / next.norm();
        rho = next;
        let stalled = change <= ROUNDING_FLOOR && change >= 0.5 * previous;
        if change <= STEP_TOLERANCE || stalled {
            let mut shape = vec![c64::new(0.0, 0.0); n];
            for (p, &v) in x.iter().enumerate() {
                shape[pencil.dof(p)] = v;
            }
            return Some((EigenPair { lambda: rho, shape }, Start { products }));
        }
        if change > SLOW * previous {
            pencil.factor(rho, omega, lu).ok()?;
        }
        previous = change;
    }
    None
}

/// Scale `v` to unit norm; `None` if it is zero or not finite.
fn unit(v: &mut [c64]) -> Option<()> {
    let norm = v.iter().map(|x| x.norm_sqr()).sum::<f64>().sqrt();
    if !(norm.is_finite() && norm > 0.0) {
        return None;
    }
    for x in v {
        *x /= norm;
    }
    Some(())
}

/// X x for the frame's nonzero matrices X (interleaved as `Pencil::products` gives them) and the
/// forms xᵀXx, for one x in band order.
struct Products {
    xs: Vec<c64>,
    forms: Vec<c64>,
}

impl Products {
    fn new() -> Products {
        Products {
            xs: Vec::new(),
            forms: Vec::new(),
        }
    }

    fn update(&mut self, pencil: &Pencil, x: &[c64]) {
        pencil.products(x, &mut self.xs);
        let t = pencil.terms().len();
        self.forms.clear();
        self.forms.resize(t, c64::new(0.0, 0.0));
        // xᵀXx for a complex symmetric pencil (the two-sided functional); xᴴXx otherwise (the
        // one-sided one: its error is linear in that of x, which the residual steps shrink).
        let symmetric = pencil.is_symmetric();
        for (&xi, products) in x.iter().zip(self.xs.chunks_exact(t)) {
            let xi = if symmetric { xi } else { xi.conj() };
            for (form, &p) in self.forms.iter_mut().zip(products) {
                *form += xi * p;
            }
        }
    }

    /// Σ_t a_t X_t x into `out`.
    fn combine(&self, coefficients: &[c64], out: &mut [c64]) {
        for (o, products) in out.iter_mut().zip(self.xs.chunks_exact(coefficients.len())) {
            *o = products.iter().zip(coefficients).map(|(p, a)| a * p).sum();
        }
    }

    /// P(ρ)x.
    fn residual(&self, pencil: &Pencil, rho: c64, omega: f64, out: &mut [c64]) {
        let coefficients: Vec<c64> = pencil.terms().iter().map(|t| t.coefficient(rho, omega)).collect();
        self.combine(&coefficients, out);
    }

    /// P′(σ)x.
    fn derivative(&self, pencil: &Pencil, sigma: c64, omega: f64, out: &mut [c64]) {
        let coefficients: Vec<c64> = pencil.terms().iter().map(|t| t.derivative(sigma, omega)).collect();
        self.combine(&coefficients, out);
    }

    /// The root nearest σ of xᵀP(ρ)x = aρ² + bρ + c = 0 (`None` if there is none).
    fn rayleigh(&self, pencil: &Pencil, sigma: c64, omega: f64) -> Option<c64> {
        let mut abc = [c64::new(0.0, 0.0); 3];
        for (t, form) in pencil.terms().iter().zip(&self.forms) {
            for (sum, power) in abc.iter_mut().zip(t.powers(omega)) {
                *sum += power * form;
            }
        }
        let [a, b, c] = abc;
        quadratic_roots(a, b, c)?
            .into_iter()
            .filter(|r| r.re.is_finite() && r.im.is_finite())
            .min_by(|p, q| (p - sigma).norm().total_cmp(&(q - sigma).norm()))
    }
}

/// The roots of aρ² + bρ + c = 0, without the cancellation of the textbook formula:
/// q = −(b + s√(b² − 4ac))/2 with the sign s that adds, ρ = q/a and c/q.
fn quadratic_roots(a: c64, b: c64, c: c64) -> Option<[c64; 2]> {
    let zero = c64::new(0.0, 0.0);
    if a == zero {
        return (b != zero).then(|| [-c / b, -c / b]);
    }
    let root = principal_sqrt(b * b - a * c * 4.0);
    let sum = if (b.conj() * root).re >= 0.0 {
        b + root
    } else {
        b - root
    };
    let q = sum * -0.5;
    if q == zero {
        return Some([zero, zero]);
    }
    Some([q / a, c / q])
}

/// √z with Re ≥ 0, from |z| without the polar form's trigonometry:
/// t = √((|z| + |Re z|)/2), then √z = t + j Im z/(2t) or |Im z|/(2t) ± jt.
fn principal_sqrt(z: c64) -> c64 {
    if z == c64::new(0.0, 0.0) {
        return z;
    }
    let t = ((z.norm() + z.re.abs()) / 2.0).sqrt();
    if z.re >= 0.0 {
        c64::new(t, z.im / (2.0 * t))
    } else {
        c64::new(z.im.abs() / (2.0 * t), t.copysign(z.im))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::assembly::{Frame, FrameMatrices};
    use crate::numerics::eigen::eigenpairs;

    /// A damped, spinning chain of 8 DOFs (tridiagonal M, C, G, K0).
    fn chain() -> FrameMatrices {
        let n = 8;
        let tri = |diag: f64, off: f64| {
            crate::assembly::Matrix::from_dense(&faer::Mat::from_fn(n, n, |i, j| match i.abs_diff(j) {
                0 => diag * (1.0 + 0.1 * i as f64),
                1 => off,
                _ => 0.0,
            }))
        };
        FrameMatrices {
            frame: Frame::Fixed,
            m: tri(2.0, 0.3),
            c: tri(0.4, -0.1),
            g: tri(-0.2, 0.05),
            k0: tri(2e4, -9e3),
            k1: crate::assembly::Matrix::zeros(n),
            k2: crate::assembly::Matrix::zeros(n),
        }
    }

    /// Goal: from a perturbed eigenpair the iteration returns the eigenpair of the dense solver
    /// (`eigen::eigenpairs`, the shift-inverted 2n × 2n problem). Every eigenvalue of the chain at
    /// Ω = 30, started 1 % off in λ with a shape perturbed by 1 % of its norm: λ within 1e-12
    /// relative and the shape's MAC with the dense one within 1e-10 of 1.
    #[test]
    fn converges_to_the_dense_eigenpair() {
        let fm = chain();
        let pencil = Pencil::new(&fm);
        let omega = 30.0;
        for pair in eigenpairs(&fm, omega).expect("dense") {
            let start: Vec<c64> = pair
                .shape
                .iter()
                .enumerate()
                .map(|(i, v)| v + c64::new(0.01 * (i as f64).sin(), 0.0))
                .collect();
            let start = Start::new(&pencil, &start).expect("nonzero");
            let mut lu = pencil.workspace();
            let (got, _) = eigenpair_near(&pencil, &mut lu, omega, pair.lambda * 1.01, &start).expect("converged");
            let error = (got.lambda - pair.lambda).norm() / pair.lambda.norm();
            assert!(error <= 1e-12, "λ = {}: {error:e}", pair.lambda);
            let dot: c64 = got.shape.iter().zip(&pair.shape).map(|(a, b)| a.conj() * b).sum();
            let mac = dot.norm_sqr(); // both of unit norm
            let norm = got.shape.iter().map(|v| v.norm_sqr()).sum::<f64>();
            assert!((norm - 1.0).abs() <= 1e-12, "unit norm");
            assert!(1.0 - mac <= 1e-10, "λ = {}: MAC {mac}", pair.lambda);
        }
    }

    /// Goal: the stable quadratic formula gives both roots, including when b² ≫ 4ac (where the
    /// textbook one loses the small root to cancellation): ρ² + 1e8ρ + 1 = 0 has −1e-8 to 1e-15.
    #[test]
    fn quadratic_roots_without_cancellation() {
        let one = c64::new(1.0, 0.0);
        let [big, small] = quadratic_roots(one, c64::new(1e8, 0.0), one).expect("roots");
        assert!((big.re + 1e8).abs() <= 1e-7 && big.im == 0.0);
        assert!((small.re + 1e-8).abs() <= 1e-23 && small.im == 0.0);
    }

    /// Goal: the trigonometry-free square root is num-complex's principal one, in all four
    /// quadrants and on the axes, to 1e-15 relative.
    #[test]
    fn principal_sqrt_is_the_principal_root() {
        for (re, im) in [
            (4.0, 0.0),
            (-4.0, 0.0),
            (-4.0, -0.0),
            (0.0, 2.0),
            (0.0, -2.0),
            (3.0, 4.0),
            (-3.0, 4.0),
            (-3.0, -4.0),
            (3.0, -4.0),
            (1e-300, 1e300),
        ] {
            let z = c64::new(re, im);
            let (got, want) = (principal_sqrt(z), z.sqrt());
            assert!((got - want).norm() <= 1e-15 * want.norm(), "√({z}) = {got}, not {want}");
        }
    }
}
