//! ER damper (the paper's section 2, Eqs. 1–5): a non-rotating disk of mass m_ER riding on its shaft
//! node through a ball bearing (it translates with the node, does not spin, so no gyroscopic
//! term), the sealing pad k_ER to the housing, and the Bingham fluid between n disk faces:
//!
//! - viscous part, linear: c_ER = 2πn(R_o² − R_i²) η / h (Eq. 3), to ground on Z;
//! - Coulomb part, nonlinear: magnitude F_ER = 2πn(R_o² − R_i²) τ_Y with τ_Y = α (E/E_ref)^β and
//!   E = V_ER / h, opposite the damper's velocity (fixed frame F_ER Ż/|Ż|, Eq. 4; rotating frame
//!   F_ER sgn(jΩz + ż), Eq. 5b); held still while the demand is below F_ER (stiction, Eq. 8).
//!
//! The linear part enters the matrices; the Coulomb part is described by [`CoulombForce`] for the
//! nonlinear analyses and the simulation.

use std::f64::consts::PI;

use faer::c64;

use super::ElementMatrices;
use crate::model::ErDamper;

/// Sheared area of the damper's disk faces, 2πn(R_o² − R_i²).
pub fn sheared_area(d: &ErDamper) -> f64 {
    2.0 * PI * d.plates as f64 * (d.outer_radius.powi(2) - d.inner_radius.powi(2))
}

/// Viscous coefficient c_ER = 2πn(R_o² − R_i²) η / h [N·s/m].
pub fn viscous_coefficient(d: &ErDamper) -> f64 {
    sheared_area(d) * d.fluid.eta / d.gap
}

/// The linear part on (Z, ψ): mass m_ER and pad k_ER and c_ER to ground on Z.
pub fn matrices(d: &ErDamper) -> ElementMatrices {
    let mut e = ElementMatrices::rigid_body(d.mass, 0.0, 0.0);
    e.k0[(0, 0)] = d.k;
    e.c[(0, 0)] = viscous_coefficient(d);
    e
}

/// The Coulomb friction of one damper: where it acts and how large it is.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct CoulombForce {
    pub damper: String,
    /// FE node the damper rides on; the force acts on that node's Z.
    pub node: u32,
    /// 2πn(R_o² − R_i²) [m²].
    pub area: f64,
    /// Electrode gap h [m].
    pub gap: f64,
    /// Yield law α (E/E_ref)^β: α [Pa], β, E_ref [V/m].
    pub alpha: f64,
    pub beta: f64,
    pub field_ref: f64,
}

impl CoulombForce {
    pub fn new(d: &ErDamper) -> CoulombForce {
        CoulombForce {
            damper: d.name.clone(),
            node: d.node,
            area: sheared_area(d),
            gap: d.gap,
            alpha: d.fluid.alpha,
            beta: d.fluid.beta,
            field_ref: d.fluid.field_ref,
        }
    }

    /// F_ER [N] at the damper voltage `voltage` [V] (0 at 0 V).
    pub fn magnitude(&self, voltage: f64) -> f64 {
        let field = voltage.max(0.0) / self.gap;
        self.area * self.alpha * (field / self.field_ref).powf(self.beta)
    }
}

/// Whether the damper slides or is held by the fluid's yield stress.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Contact {
    Slip,
    Stick,
}

/// The Coulomb force f (|f| ≤ `limit`) consistent with a damper motion that is affine in it,
/// v = a + b f (complex; Re b > 0 for a short step or a passive structure, which makes the
/// solution unique): either stick, v = 0 with f = −a/b when |a| ≤ limit·|b| (Eq. 8), or slip,
/// f = −limit·v/|v| (Eq. 5b). In slip, writing v = r e^{jθ}, e^{jθ}(r + b·limit) = a, so
/// r = −limit·Re b + √(|a|² − limit²(Im b)²) and e^{jθ} = a/(r + b·limit): a closed form, no
/// iteration. The steady unbalance response (v the whirl velocity of the damper node) and the
/// simulation's friction step (v the damper's displacement over the step) both reduce to it.
pub fn consistent_force(a: c64, b: c64, limit: f64) -> (c64, Contact) {
    if a.norm() <= limit * b.norm() {
        return (-a / b, Contact::Stick);
    }
    let r = -limit * b.re + (a.norm_sqr() - (limit * b.im).powi(2)).max(0.0).sqrt();
    let direction = a / (c64::new(r, 0.0) + b * limit);
    (-direction / direction.norm() * limit, Contact::Slip)
}

/// [`consistent_force`] for a damper motion that also depends on the force's conjugate,
/// v = a + b f + c f̄ (a general, anisotropic system's: c is the conjugate coupling, a real-linear
/// map of f that is no complex multiple; Re b > |c| for a short step, which makes the real 2×2
/// map's symmetric part positive definite). Stick when the holding force f₀ (b f₀ + c f̄₀ = −a)
/// is within `limit`: v = 0. Otherwise slip, f = −limit·e with e = v/|v|: then
/// a = s e + limit(b e + c ē) for s = |v| > 0, so e = ((s + limit·b̄) a − limit·c ā)/D(s),
/// D(s) = |s + limit·b|² − limit²|c|², and s is the root of |(s + limit·b̄) a − limit·c ā| = D(s)
/// (a quartic; found by Newton's method kept inside a bracket). With c = 0 it is the closed form.
pub fn consistent_force_general(a: c64, b: c64, c: c64, limit: f64) -> (c64, Contact) {
    if c == c64::new(0.0, 0.0) {
        return consistent_force(a, b, limit);
    }
    let det = b.norm_sqr() - c.norm_sqr();
    let hold = -(b.conj() * a - c * a.conj()) / det;
    if hold.norm() <= limit {
        return (hold, Contact::Stick);
    }
    let (lb, lc) = (b * limit, c * limit);
    // g(s) = D(s)² − |(s + L b̄) a − L c ā|², negative at s = 0 (slip), positive for large s.
    let q = lb.conj() * a - lc * a.conj();
    let g = |s: f64| {
        let d = (c64::new(s, 0.0) + lb).norm_sqr() - lc.norm_sqr();
        let w = a * s + q;
        let value = d * d - w.norm_sqr();
        let slope = 2.0 * d * (2.0 * s + 2.0 * lb.re) - 2.0 * (s * a.norm_sqr() + (a.conj() * q).re);
        (value, slope)
    };
    let (mut low, mut high) = (0.0, a.norm() + lb.norm() + lc.norm());
    for _ in 0..SLIP_ITERATIONS {
        if g(high).0 > 0.0 {
            break;
        }
        high *= 2.0;
    }
    let mut s = 0.5 * (low + high);
    for _ in 0..SLIP_ITERATIONS {
        let (value, slope) = g(s);
        if value > 0.0 {
            high = s;
        } else {
            low = s;
        }
        let newton = s - value / slope;
        let next = if newton > low && newton < high {
            newton
        } else {
            0.5 * (low + high)
        };
        let done = (next - s).abs() <= 4.0 * f64::EPSILON * s.abs() || high - low <= 4.0 * f64::EPSILON * high;
        s = next;
        if done {
            break;
        }
    }
    let direction = (c64::new(s, 0.0) + lb.conj()) * a - lc * a.conj();
    (-direction / direction.norm() * limit, Contact::Slip)
}

/// Iterations of the slip root's bracket and Newton steps at most (each halves the bracket at
/// least: 2⁻²⁰⁰ of its start).
const SLIP_ITERATIONS: usize = 200;
