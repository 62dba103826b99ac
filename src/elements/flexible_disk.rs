//! Flexible annular disk on one shaft node: a thin spinning Kirchhoff plate in its one-nodal-diameter
//! (n = 1) out-of-plane bending, with centrifugal stiffening, clamped to a rigid collar.
//!
//! Theory: Kirchhoff plate bending in polar coordinates (Leissa, *Vibration of Plates*, NASA
//! SP-160, 1969, ch. 1–2; Timoshenko & Woinowsky-Krieger, *Theory of Plates and Shells*, 2nd ed.,
//! 1959, ch. 9); the membrane pre-stress of a spinning plane-stress annulus (Lamé solution,
//! Timoshenko & Goodier, *Theory of Elasticity*, 3rd ed., 1970, §32 "rotating disks"); the
//! geometric stiffness of that pre-stress and the fixed-frame kinetic energy of a spinning plate
//! (Lamb & Southwell, *Proc. R. Soc. A* 99, 1921); radial Hermite-cubic annular elements after
//! Kirkhope & Wilson (*Int. J. Numer. Meth. Engng* 4, 1972; *J. Sound Vib.* 44, 1976). The
//! derivation, with every sign checked against the rigid-disk convention, is in `docs/theory.md` §4.
//!
//! Deflection u_x(r, φ) = −Re[A(r) e^{−jφ}] (φ the fixed-frame angle), so a rigid tilt ψ of the
//! shaft is A = r ψ. A(r) is interpolated by cubic Hermite polynomials on `elements` equal radial
//! elements from the clamp radius r_c to the rim r_o; the clamp circle is tied to the shaft node,
//! A(r_c) = r_c ψ, A′(r_c) = ψ. With the plate's complex DOF vector a,
//!
//! ```text
//! T   = ½ πρh ∫ |ȧ·N − jΩ a·N|² r dr          →  M_d,  G_f = 2 M_d,  −Ω² M_d
//! U_b = ½ πD  ∫ [κ_r² + κ_θ² + 2ν κ_r κ_θ + 2(1−ν) κ_rθ²] r dr,
//!       κ_r = A″, κ_θ = κ_rθ = A′/r − A/r²    →  K_b (in K0)
//! U_σ = ½ πh  ∫ [σ_r |A′|² + σ_θ |A|²/r²] r dr →  Ω² K_σ (σ per unit Ω²)
//! ```
//!
//! so that on the plate DOFs M = M_d, G_f = 2 M_d, K0 = K_b, K_c = K_σ − M_d. A rigid collar adds
//! (m, I_d, I_p) on (Z, ψ), the whole plate's mass adds to Z (it translates rigidly in-plane), and
//! the plate's radial membrane pull on the collar rim adds π r_c² h σ_r(r_c) to K_c on ψ (the
//! second-order moment of that pull on the tilted collar; it makes the Ω² terms of a rigid tilt
//! cancel exactly, as they must for a rigid body).

use std::f64::consts::PI;

use nalgebra::DMatrix;

use crate::model::FlexibleDisk;

/// Matrices of one flexible disk over its local DOFs [Z, ψ, A_1, A'_1, …, A_n, A'_n] (all real
/// symmetric). Units: Z, A_i in m; ψ, A′_i in rad.
///
/// Fixed frame: M q̈ − jΩ G_f q̇ + (K0 + Ω² K_c) q = F, with
///
/// - `m`  = M: on Z the collar's and the whole plate's mass; on ψ the collar's I_d; on the plate
///   (through the clamp constraint, also on ψ) the consistent mass M_d = πρh ∫ NᵀN r dr;
/// - `g`  = G_f: the collar's I_p on ψ, and 2 M_d on the plate;
/// - `k0` = K0: the n = 1 Kirchhoff bending stiffness K_b = πD ∫ BᵀD̂B r dr, D = Eh³/(12(1−ν²));
/// - `kc` = K_c (the Ω² coefficient): K_σ − M_d on the plate, K_σ = πh ∫ (σ̂_r N′ᵀN′ + σ̂_θ NᵀN/r²) r dr
///   with σ̂ the spinning annulus' stresses per unit Ω², plus π r_c² h σ̂_r(r_c) on ψ (the collar
///   rim load).
///
/// Rotating frame (Z = e^{jΩt} z), the paper's Eq. (7a) with G = 2M − G_f and K2 = K_c − M + G_f: on
/// the plate alone G = 0 and K2 = K_σ, i.e. M_d z̈ + (K_b + Ω² K_σ) z = 0 — the Southwell problem.
#[derive(Clone, Debug, PartialEq)]
pub struct FlexibleDiskMatrices {
    /// Mass M.
    pub m: DMatrix<f64>,
    /// Fixed-frame gyroscopic matrix G_f (enters as −jΩ G_f q̇).
    pub g: DMatrix<f64>,
    /// Stiffness at rest K0 (plate bending).
    pub k0: DMatrix<f64>,
    /// Ω² coefficient K_c = K_σ − M_d (plus the collar rim load on ψ).
    pub kc: DMatrix<f64>,
}

/// Gauss–Legendre points per quadrature sub-interval. Each radial element is split geometrically
/// into sub-intervals [s, s′] with s′ ≤ 2s ([`MAX_RATIO`]), so the pole at r = 0 of the rational
/// integrand terms (1/r, 1/r², 1/r³ from κ_θ and σ̂) lies at least 3 half-lengths from each
/// sub-interval's centre (Bernstein-ellipse parameter ≥ 3 + √8 ≈ 5.8): the error falls like
/// 5.8^(−2·12) ≈ 1e-18, below rounding (checked against 24 points on s′ ≤ 1.1 s in the unit tests).
/// The polynomial integrands (mass: degree 7 in r; the r² part of the membrane term: degree 7) are
/// integrated exactly (12 points are exact to degree 23).
const GAUSS_POINTS: usize = 12;

/// Largest ratio s′/s of a quadrature sub-interval's end radii (see [`GAUSS_POINTS`]).
const MAX_RATIO: f64 = 2.0;

/// Matrices of the flexible disk `disk` on a shaft of outer radius `shaft_radius` [m] (the collar's
/// bore). Local DOFs [Z, ψ, A_1, A′_1, …, A_n, A′_n], n = `disk.elements`, A_i on the circle
/// r_i = r_c + i (r_o − r_c)/n (see [`circle_radii`]).
///
/// **Rigid part** (a solid annular cylinder r ∈ [r_a, r_b], axial thickness t, the plate's density
/// ρ; m = ρπ(r_b² − r_a²)t, I_d = m(3(r_b² + r_a²) + t²)/12, I_p = m(r_b² + r_a²)/2):
/// - `clamp_thickness` > 0: the collar, r_a = `shaft_radius`, r_b = r_c, t = `clamp_thickness`; the
///   plate's own material under the clamp is counted as part of it (test-rig.md);
/// - `clamp_thickness` = 0 (no collar given): the plate material under the clamp, r_a =
///   `inner_radius`, r_b = r_c, t = h; `shaft_radius` is then unused.
///
/// (If `shaft_radius` exceeds r_c the collar is empty.) Kirchhoff theory has no rotary inertia of
/// the flexible plate: its share of a rigid tilt's I_d is πρh ∫ r³ dr (no h²/12 term).
///
/// Sources: Leissa (NASA SP-160, 1969) and Timoshenko & Woinowsky-Krieger (1959) for the plate
/// energies; Timoshenko & Goodier (1970, §32) for σ̂_r, σ̂_θ; Kirkhope & Wilson (1972, 1976) for
/// the annular elements. Panics if `disk.elements` is 0 or the radii are not 0 < r_c < r_o.
pub fn matrices(disk: &FlexibleDisk, shaft_radius: f64) -> FlexibleDiskMatrices {
    let n = disk.elements as usize;
    let (rc, ro, h) = (disk.clamp_radius, disk.outer_radius, disk.thickness);
    assert!(n >= 1, "flexible disk `{}`: at least one radial element", disk.name);
    assert!(
        0.0 < rc && rc < ro,
        "flexible disk `{}`: need 0 < clamp_radius < outer_radius",
        disk.name
    );
    let (rho, nu) = (disk.material.rho, disk.material.nu);
    let stress = SpinStress::new(rc, ro, nu, rho);

    // Plate matrices over the full plate DOFs [A_0, A′_0, A_1, A′_1, …, A_n, A′_n] (A_0 at r_c).
    let np = 2 * n + 2;
    let (md, kb, ks) = plate_matrices(disk, GAUSS_POINTS, MAX_RATIO);

    // Clamp constraint: local q = [Z, ψ, A_1, …]; plate = T q with A_0 = r_c ψ, A′_0 = ψ.
    debug_assert_eq!(md.nrows(), np);
    let reduce = |a: &DMatrix<f64>| clamped(a, rc);
    let mut m = reduce(&md);
    let mut g = reduce(&md) * 2.0;
    let k0 = reduce(&kb);
    let mut kc = reduce(&(&ks - &md));

    // Rigid part on (Z, ψ), the plate's in-plane mass on Z, the rim load of the membrane pull.
    let (m_rigid, id_rigid, ip_rigid) = rigid_part(disk, shaft_radius);
    m[(0, 0)] += m_rigid + rho * h * PI * (ro * ro - rc * rc);
    m[(1, 1)] += id_rigid;
    g[(1, 1)] += ip_rigid;
    kc[(1, 1)] += PI * rc * rc * h * stress.at(rc).0;

    FlexibleDiskMatrices {
        m: symmetric(m),
        g: symmetric(g),
        k0: symmetric(k0),
        kc: symmetric(kc),
    }
}

/// The plate's M_d, K_b and K_σ (per unit Ω²) over its full DOFs [A_0, A′_0, …, A_n, A′_n]:
/// `points`-point Gauss–Legendre on sub-intervals of each element whose end radii differ by at
/// most the factor `max_ratio`.
fn plate_matrices(disk: &FlexibleDisk, points: usize, max_ratio: f64) -> (DMatrix<f64>, DMatrix<f64>, DMatrix<f64>) {
    let n = disk.elements as usize;
    let (rc, ro, h) = (disk.clamp_radius, disk.outer_radius, disk.thickness);
    let (rho, nu) = (disk.material.rho, disk.material.nu);
    let d = disk.material.e * h.powi(3) / (12.0 * (1.0 - nu * nu));
    let stress = SpinStress::new(rc, ro, nu, rho);
    let np = 2 * n + 2;
    let mut md = DMatrix::<f64>::zeros(np, np);
    let mut kb = DMatrix::<f64>::zeros(np, np);
    let mut ks = DMatrix::<f64>::zeros(np, np);
    let (xg, wg) = gauss_legendre(points);
    let mut nodes = vec![rc];
    nodes.extend(circle_radii(disk));
    for e in 0..n {
        let (r1, r2) = (nodes[e], nodes[e + 1]);
        let len = r2 - r1;
        let subs = (((r2 / r1).ln() / max_ratio.ln()).ceil() as usize).max(1);
        let edge = |s: usize| {
            if s == subs {
                r2
            } else {
                r1 * (r2 / r1).powf(s as f64 / subs as f64)
            }
        };
        for s in 0..subs {
            let (s1, s2) = (edge(s), edge(s + 1));
            for (x, w) in xg.iter().zip(&wg) {
                let r = 0.5 * (s1 + s2) + 0.5 * (s2 - s1) * x;
                let wr = 0.5 * (s2 - s1) * w * r; // weight × r (the area element r dr)
                let (nn, dn, d2n) = hermite((r - r1) / len, len);
                let kt: [f64; 4] = std::array::from_fn(|i| dn[i] / r - nn[i] / (r * r)); // κ_θ = κ_rθ
                let (sr, st) = stress.at(r);
                for i in 0..4 {
                    for j in 0..4 {
                        let (p, q) = (2 * e + i, 2 * e + j);
                        md[(p, q)] += PI * rho * h * nn[i] * nn[j] * wr;
                        kb[(p, q)] += PI
                            * d
                            * (d2n[i] * d2n[j]
                                + nu * (d2n[i] * kt[j] + kt[i] * d2n[j])
                                + (3.0 - 2.0 * nu) * kt[i] * kt[j])
                            * wr;
                        ks[(p, q)] += PI * h * (sr * dn[i] * dn[j] + st * nn[i] * nn[j] / (r * r)) * wr;
                    }
                }
            }
        }
    }
    (md, kb, ks)
}

/// Radii of the plate's DOF circles r_1..r_n (for DOF labels): r_i = r_c + i (r_o − r_c)/n,
/// i = 1..n, r_c = `clamp_radius`, r_o = `outer_radius`, n = `elements`; r_n is exactly r_o.
pub fn circle_radii(disk: &FlexibleDisk) -> Vec<f64> {
    let n = disk.elements as usize;
    let (rc, ro) = (disk.clamp_radius, disk.outer_radius);
    (1..=n)
        .map(|i| {
            if i == n {
                ro
            } else {
                rc + (ro - rc) * i as f64 / n as f64
            }
        })
        .collect()
}

/// (m, I_d, I_p) of the rigid part: the collar r ∈ [shaft_radius, r_c] of thickness
/// `clamp_thickness`, or, when that is 0, the plate itself over r ∈ [inner_radius, r_c].
fn rigid_part(disk: &FlexibleDisk, shaft_radius: f64) -> (f64, f64, f64) {
    let rb = disk.clamp_radius;
    let (ra, t) = if disk.clamp_thickness > 0.0 {
        (shaft_radius.clamp(0.0, rb), disk.clamp_thickness)
    } else {
        (disk.inner_radius.min(rb), disk.thickness)
    };
    let s = rb * rb + ra * ra;
    let m = disk.material.rho * PI * (rb * rb - ra * ra) * t;
    (m, m * (3.0 * s + t * t) / 12.0, m * s / 2.0)
}

/// Membrane stresses of the spinning annulus per unit Ω² (Timoshenko & Goodier §32, plane stress):
/// σ_r = P − Q/r² − (3+ν)ρr²/8, σ_θ = P + Q/r² − (1+3ν)ρr²/8, with P, Q from u_r(r_c) = 0 (i.e.
/// σ_θ = ν σ_r there, as u_r = r(σ_θ − νσ_r)/E) and σ_r(r_o) = 0.
struct SpinStress {
    p: f64,
    q: f64,
    nu: f64,
    rho: f64,
}

impl SpinStress {
    fn new(rc: f64, ro: f64, nu: f64, rho: f64) -> SpinStress {
        // (1−ν) P + (1+ν) Q/r_c² = (1−ν²) ρ r_c²/8;   P − Q/r_o² = (3+ν) ρ r_o²/8.
        let q = (1.0 - nu) * rho / 8.0 * ((1.0 + nu) * rc * rc - (3.0 + nu) * ro * ro)
            / ((1.0 - nu) / (ro * ro) + (1.0 + nu) / (rc * rc));
        let p = q / (ro * ro) + (3.0 + nu) * rho * ro * ro / 8.0;
        SpinStress { p, q, nu, rho }
    }

    /// (σ̂_r, σ̂_θ) at radius r [Pa per (rad/s)²].
    fn at(&self, r: f64) -> (f64, f64) {
        let (r2, b) = (r * r, self.rho * r * r / 8.0);
        (
            self.p - self.q / r2 - (3.0 + self.nu) * b,
            self.p + self.q / r2 - (1.0 + 3.0 * self.nu) * b,
        )
    }
}

/// Cubic Hermite shape functions on an element of length `len` at ξ ∈ [0, 1], DOFs
/// (A_1, A′_1, A_2, A′_2): values, first and second derivatives with respect to r.
fn hermite(xi: f64, len: f64) -> ([f64; 4], [f64; 4], [f64; 4]) {
    let (x2, x3) = (xi * xi, xi * xi * xi);
    let n = [
        1.0 - 3.0 * x2 + 2.0 * x3,
        len * (xi - 2.0 * x2 + x3),
        3.0 * x2 - 2.0 * x3,
        len * (x3 - x2),
    ];
    let dn = [
        (6.0 * x2 - 6.0 * xi) / len,
        1.0 - 4.0 * xi + 3.0 * x2,
        (6.0 * xi - 6.0 * x2) / len,
        3.0 * x2 - 2.0 * xi,
    ];
    let d2n = [
        (12.0 * xi - 6.0) / (len * len),
        (6.0 * xi - 4.0) / len,
        (6.0 - 12.0 * xi) / (len * len),
        (6.0 * xi - 2.0) / len,
    ];
    (n, dn, d2n)
}

/// Gauss–Legendre points and weights on [−1, 1] (Newton iteration on P_n from Chebyshev guesses).
fn gauss_legendre(n: usize) -> (Vec<f64>, Vec<f64>) {
    let (mut x, mut w) = (vec![0.0; n], vec![0.0; n]);
    for i in 0..n {
        let mut z = (PI * (i as f64 + 0.75) / (n as f64 + 0.5)).cos();
        let mut dp = 1.0;
        for _ in 0..100 {
            // P_n(z) and P_n′(z) by the three-term recurrence.
            let (mut p0, mut p1) = (1.0, z);
            for k in 2..=n {
                let p2 = ((2 * k - 1) as f64 * z * p1 - (k - 1) as f64 * p0) / k as f64;
                p0 = p1;
                p1 = p2;
            }
            dp = n as f64 * (z * p1 - p0) / (z * z - 1.0);
            let dz = p1 / dp;
            z -= dz;
            if dz.abs() < 1e-16 {
                break;
            }
        }
        x[i] = z;
        w[i] = 2.0 / ((1.0 - z * z) * dp * dp);
    }
    (x, w)
}

/// (A + Aᵀ)/2: removes rounding asymmetry of the congruence Tᵀ A T.
/// Tᵀ a T for the clamp constraint T (plate = T q, q = [Z, ψ, A_1, …]: A_0 = r_c ψ, A′_0 = ψ,
/// Z not in the plate; T the identity elsewhere): rows 0 and 1 of `a` combined into ψ's, then
/// columns. The two dense products with T cost O(np³), 20 s at 1,000 elements; this is a copy
/// and O(np) more, each entry the same sum of the same products as the dense product's (its
/// other terms are exact zeros).
fn clamped(a: &DMatrix<f64>, rc: f64) -> DMatrix<f64> {
    let np = a.nrows();
    let mut b = a.clone();
    for q in 0..np {
        b[(1, q)] = rc * a[(0, q)] + a[(1, q)];
        b[(0, q)] = 0.0;
    }
    for i in 0..np {
        b[(i, 1)] += b[(i, 0)] * rc;
        b[(i, 0)] = 0.0;
    }
    b
}

fn symmetric(a: DMatrix<f64>) -> DMatrix<f64> {
    (&a + a.transpose()) * 0.5
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The clamp reduction against the dense product Tᵀ a T it replaces (second method), on a
    /// symmetric matrix of mixed signs and magnitudes.
    #[test]
    fn clamped_is_the_dense_triple_product() {
        let np = 9;
        let a = DMatrix::from_fn(np, np, |i, j| {
            let (i, j) = (i.min(j) as f64, i.max(j) as f64);
            (1.0 + i * 0.37 - j * 0.11).sin() * 10f64.powf(i - j)
        });
        let rc = 0.045;
        let mut t = DMatrix::<f64>::zeros(np, np);
        t[(0, 1)] = rc;
        t[(1, 1)] = 1.0;
        for p in 2..np {
            t[(p, p)] = 1.0;
        }
        let dense = t.transpose() * &a * &t;
        let fast = clamped(&a, rc);
        for i in 0..np {
            for j in 0..np {
                let scale = dense[(i, j)].abs().max(1e-300);
                assert!((fast[(i, j)] - dense[(i, j)]).abs() <= 1e-15 * scale, "({i}, {j})");
            }
        }
    }

    #[test]
    fn gauss_legendre_is_exact_to_degree_2n_minus_1() {
        let (x, w) = gauss_legendre(GAUSS_POINTS);
        for deg in 0..2 * GAUSS_POINTS {
            let q: f64 = x.iter().zip(&w).map(|(x, w)| w * x.powi(deg as i32)).sum();
            let exact = if deg % 2 == 1 { 0.0 } else { 2.0 / (deg as f64 + 1.0) };
            assert!((q - exact).abs() < 1e-14, "degree {deg}: {q} vs {exact}");
        }
    }

    /// The rational (1/r) integrands are converged: 12 points on s′ ≤ 2s agree with 24 points on
    /// s′ ≤ 1.1 s to rounding (≤ 1.5e-14 of each matrix's largest entry seen; 1e-13 asserted),
    /// even for one element spanning r = 1 … 100 mm.
    #[test]
    fn quadrature_is_converged() {
        let material = crate::model::Material {
            name: "steel".into(),
            e: 2.06e11,
            nu: 0.3,
            rho: 7800.0,
        };
        for (rc, n) in [(0.001, 1), (0.006, 2), (0.045, 2), (0.045, 40)] {
            let disk = FlexibleDisk {
                name: "plate".into(),
                node: 1,
                inner_radius: rc,
                outer_radius: 0.1,
                thickness: 0.001,
                material: material.clone(),
                clamp_radius: rc,
                clamp_thickness: 0.0,
                elements: n,
                span: crate::source::Span::new(crate::source::SourceId(0), 0, 0),
            };
            let (a, b) = (
                plate_matrices(&disk, GAUSS_POINTS, MAX_RATIO),
                plate_matrices(&disk, 24, 1.1),
            );
            for (x, y) in [(&a.0, &b.0), (&a.1, &b.1), (&a.2, &b.2)] {
                assert!(
                    (x - y).amax() <= 1e-13 * y.amax(),
                    "r_c = {rc}, n = {n}: {:e}",
                    (x - y).amax() / y.amax()
                );
            }
        }
    }

    #[test]
    fn spin_stress_meets_its_boundary_conditions_and_equilibrium() {
        let (rc, ro, nu, rho) = (0.045, 0.1, 0.3, 7800.0);
        let s = SpinStress::new(rc, ro, nu, rho);
        let (src, stc) = s.at(rc);
        assert!((stc - nu * src).abs() < 1e-12 * src.abs(), "u_r(r_c) = 0");
        assert!(s.at(ro).0.abs() < 1e-12 * src.abs(), "σ_r(r_o) = 0");
        // d(r σ_r)/dr − σ_θ + ρ r² = 0 (per unit Ω²), by central differences.
        for r in [0.05, 0.07, 0.09] {
            let dr = 1e-6;
            let d = ((r + dr) * s.at(r + dr).0 - (r - dr) * s.at(r - dr).0) / (2.0 * dr);
            assert!((d - s.at(r).1 + rho * r * r).abs() < 1e-6 * rho * ro * ro);
        }
    }
}
