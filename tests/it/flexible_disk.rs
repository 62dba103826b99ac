//! The flexible-disk element (src/elements/flexible_disk.rs, docs/theory.md §4) against references
//! computed independently of its matrices: the exact Kirchhoff solution of the clamped–free annular
//! plate (Bessel functions, implemented here from their series), Blevins' tabulated frequency,
//! the Southwell form of a spinning disk with its coefficient from a Rayleigh quotient of the exact
//! mode shape over the Lamé stresses, and the rigid-body closed forms of a rigid tilt.

use std::f64::consts::PI;

use nalgebra::{DMatrix, DVector, Matrix4};
use rotor::elements::flexible_disk::*;
use rotor::model::{FlexibleDisk, Material};
use rotor::source::{SourceId, Span};

const NU: f64 = 0.3;

fn steel() -> Material {
    Material {
        name: "steel".into(),
        e: 2.06e11,
        nu: NU,
        rho: 7800.0,
    }
}

fn disk(inner: f64, outer: f64, h: f64, clamp: f64, clamp_thickness: f64, elements: u32) -> FlexibleDisk {
    FlexibleDisk {
        name: "plate".into(),
        node: 1,
        inner_radius: inner,
        outer_radius: outer,
        thickness: h,
        material: steel(),
        clamp_radius: clamp,
        clamp_thickness,
        elements,
        span: Span::new(SourceId(0), 0, 0),
    }
}

/// The test rig's disk (test-rig.md): r_i = 6 mm, r_o = 100 mm, h = 1 mm, collar to r_c = 45 mm,
/// 10 mm thick, on the 3 mm (radius) shaft.
fn rig(elements: u32) -> FlexibleDisk {
    disk(0.006, 0.1, 0.001, 0.045, 0.010, elements)
}

/// Flexural rigidity D = Eh³/(12(1−ν²)).
fn rigidity(d: &FlexibleDisk) -> f64 {
    d.material.e * d.thickness.powi(3) / (12.0 * (1.0 - d.material.nu.powi(2)))
}

/// Rows and columns 2.. (the plate DOFs; Z = ψ = 0).
fn plate(a: &DMatrix<f64>) -> DMatrix<f64> {
    let n = a.nrows() - 2;
    a.view((2, 2), (n, n)).into_owned()
}

/// Generalised symmetric eigenproblem K x = ω² M x, ascending: M = L Lᵀ, S = L⁻¹ K L⁻ᵀ.
fn eig(k: &DMatrix<f64>, m: &DMatrix<f64>) -> Vec<(f64, DVector<f64>)> {
    let l = m.clone().cholesky().expect("M positive definite").l();
    let li = l.clone().try_inverse().unwrap();
    let s = &li * k * li.transpose();
    let s = (&s + s.transpose()) * 0.5;
    let e = s.symmetric_eigen();
    let mut out: Vec<(f64, DVector<f64>)> = (0..e.eigenvalues.len())
        .map(|i| (e.eigenvalues[i], li.transpose() * e.eigenvectors.column(i)))
        .collect();
    out.sort_by(|a, b| a.0.total_cmp(&b.0));
    out
}

/// Lowest eigenpair of K x = ω² M x, refined by two steps of shifted inverse iteration with a
/// Rayleigh-quotient update (the Cholesky reduction alone leaves ~1e-9 relative residuals: the
/// Hermite mass matrix is ill-conditioned at fine meshes).
fn lowest(k: &DMatrix<f64>, m: &DMatrix<f64>) -> (f64, DVector<f64>) {
    let (mut w2, mut x) = eig(k, m).swap_remove(0);
    for _ in 0..2 {
        let lu = (k - m * w2).lu();
        if let Some(y) = lu.solve(&(m * &x)) {
            x = &y / y.norm();
        }
        w2 = (x.transpose() * k * &x)[(0, 0)] / (x.transpose() * m * &x)[(0, 0)];
    }
    (w2, x)
}

/// Bessel functions of the first and second kind, ordinary (J, Y) and modified (I, K), orders 0 and
/// 1, from their ascending series (Abramowitz & Stegun 9.1.10–11, 9.6.10–11). Accurate to ~1e-15
/// relative for the arguments used here (x ≤ 5).
mod bessel {
    const GAMMA: f64 = 0.577_215_664_901_532_9;
    use std::f64::consts::PI;

    /// Σ_k s^k (x/2)^{2k+n} / (k!(k+n)!) and Σ_k s^k [ψ(k+1)+ψ(k+n+1)] (x/2)^{2k+n} / (k!(k+n)!),
    /// s = ±1, ψ the digamma function (ψ(m+1) = −γ + H_m).
    fn series(x: f64, n: u32, s: f64) -> (f64, f64) {
        let q = x * x / 4.0;
        let mut term = (x / 2.0).powi(n as i32) / (1..=n).map(f64::from).product::<f64>();
        let (mut hk, mut hkn) = (0.0, (1..=n).map(|j| 1.0 / j as f64).sum::<f64>());
        let (mut a, mut b) = (0.0, 0.0);
        for k in 0..200 {
            a += term;
            b += term * (hk + hkn - 2.0 * GAMMA);
            let k1 = (k + 1) as f64;
            term *= s * q / (k1 * (k1 + n as f64));
            hk += 1.0 / k1;
            hkn += 1.0 / (k1 + n as f64);
            if term.abs() < 1e-18 * a.abs() {
                break;
            }
        }
        (a, b)
    }

    pub fn j0(x: f64) -> f64 {
        series(x, 0, -1.0).0
    }
    pub fn j1(x: f64) -> f64 {
        series(x, 1, -1.0).0
    }
    pub fn i0(x: f64) -> f64 {
        series(x, 0, 1.0).0
    }
    pub fn i1(x: f64) -> f64 {
        series(x, 1, 1.0).0
    }
    pub fn y0(x: f64) -> f64 {
        let (j, b) = series(x, 0, -1.0);
        2.0 / PI * (x / 2.0).ln() * j - b / PI
    }
    pub fn y1(x: f64) -> f64 {
        let (j, b) = series(x, 1, -1.0);
        -2.0 / (PI * x) + 2.0 / PI * (x / 2.0).ln() * j - b / PI
    }
    pub fn k0(x: f64) -> f64 {
        let (i, b) = series(x, 0, 1.0);
        -(x / 2.0).ln() * i + 0.5 * b
    }
    pub fn k1(x: f64) -> f64 {
        let (i, b) = series(x, 1, 1.0);
        1.0 / x + (x / 2.0).ln() * i - 0.5 * b
    }
}

/// The four n = 1 solutions of (∇² + k²)(∇² − k²)W = 0 at x = k r: (Z(x), dZ/dx, s) with
/// ∇²W = s k² W (s = −1 for J₁, Y₁; +1 for I₁, K₁).
fn bessel_basis(x: f64) -> [(f64, f64, f64); 4] {
    use bessel::*;
    let (j, y, i, k) = (j1(x), y1(x), i1(x), k1(x));
    [
        (j, j0(x) - j / x, -1.0),
        (y, y0(x) - y / x, -1.0),
        (i, i0(x) - i / x, 1.0),
        (k, -k0(x) - k / x, 1.0),
    ]
}

/// Frequency matrix of the clamped (r = β) / free (r = 1) plate, W = Σ C_i Z_i(λ r) cos φ, a = 1:
/// rows W(β) = 0, W′(β) = 0, M_r(1) ∝ W″ + ν(W′/r − W/r²) = 0 and the Kirchhoff shear
/// V_r(1) ∝ (∇²W)′ − (1−ν)(W′/r² − W/r³) = 0 (Leissa 1969, ch. 1 and 2; with ∇²W = s λ² W,
/// W″ = sλ²W − W′/r + W/r²).
fn frequency_matrix(lambda: f64, beta: f64, nu: f64) -> Matrix4<f64> {
    let mut a = Matrix4::zeros();
    let (inner, outer) = (bessel_basis(lambda * beta), bessel_basis(lambda));
    for c in 0..4 {
        let (w, dw) = (inner[c].0, lambda * inner[c].1);
        a[(0, c)] = w;
        a[(1, c)] = dw;
        let (w, dw, s) = (outer[c].0, lambda * outer[c].1, outer[c].2);
        a[(2, c)] = s * lambda * lambda * w - (1.0 - nu) * (dw - w);
        a[(3, c)] = s * lambda * lambda * dw - (1.0 - nu) * (dw - w);
    }
    a
}

/// Exact lowest λ = √(ω a² √(ρh/D)) of the n = 1 mode (first sign change of the column-scaled
/// determinant, then bisection) and its mode-shape coefficients C.
fn exact_mode(beta: f64, nu: f64) -> (f64, [f64; 4]) {
    let scaled_det = |l: f64| {
        let mut a = frequency_matrix(l, beta, nu);
        for c in 0..4 {
            let s = a.column(c).amax();
            a.column_mut(c).scale_mut(1.0 / s);
        }
        a.determinant()
    };
    let step = 1e-3;
    let mut lo = 0.2;
    while scaled_det(lo) * scaled_det(lo + step) > 0.0 {
        lo += step;
        assert!(lo < 10.0, "no root");
    }
    let mut hi = lo + step;
    while hi - lo > 1e-15 * hi {
        let mid = 0.5 * (lo + hi);
        if scaled_det(lo) * scaled_det(mid) <= 0.0 {
            hi = mid
        } else {
            lo = mid
        }
    }
    let l = 0.5 * (lo + hi);
    let svd = frequency_matrix(l, beta, nu).svd(false, true);
    let imin = svd.singular_values.imin();
    let v = svd.v_t.unwrap().row(imin).into_owned();
    (l, [v[0], v[1], v[2], v[3]])
}

/// W(r), W′(r) of the exact mode (a = 1).
fn exact_shape(l: f64, c: &[f64; 4], r: f64) -> (f64, f64) {
    let b = bessel_basis(l * r);
    (0..4).fold((0.0, 0.0), |(w, dw), i| (w + c[i] * b[i].0, dw + c[i] * l * b[i].1))
}

/// Lamé stresses of the spinning annulus β ≤ r ≤ 1 per unit ρΩ²a², from the displacement form
/// u = C₁r + C₂/r − (1−ν²)ρΩ²r³/(8E) (Timoshenko & Goodier §32), u(β) = 0, σ_r(1) = 0; E = 1.
fn lame(beta: f64, nu: f64, r: f64) -> (f64, f64) {
    let c3 = (1.0 - nu * nu) / 8.0;
    // σ_r = [u′ + νu/r]/(1−ν²); at r = 1: (1+ν)C₁ − (1−ν)C₂ − (3+ν)c₃ = 0; u(β) = C₁β + C₂/β − c₃β³ = 0.
    let a = nalgebra::Matrix2::new(beta, 1.0 / beta, 1.0 + nu, -(1.0 - nu));
    let c = a
        .lu()
        .solve(&nalgebra::Vector2::new(c3 * beta.powi(3), (3.0 + nu) * c3))
        .unwrap();
    let u = c[0] * r + c[1] / r - c3 * r.powi(3);
    let du = c[0] - c[1] / (r * r) - 3.0 * c3 * r * r;
    ((du + nu * u / r) / (1.0 - nu * nu), (u / r + nu * du) / (1.0 - nu * nu))
}

/// ∫_β^1 f(r) dr, composite 5-point Gauss–Legendre on 400 panels (f smooth on [β, 1]).
fn integrate(beta: f64, f: impl Fn(f64) -> f64) -> f64 {
    const X: [f64; 5] = [
        -0.906_179_845_938_664,
        -0.538_469_310_105_683_1,
        0.0,
        0.538_469_310_105_683_1,
        0.906_179_845_938_664,
    ];
    const W: [f64; 5] = [
        0.236_926_885_056_189_1,
        0.478_628_670_499_366_5,
        0.568_888_888_888_888_9,
        0.478_628_670_499_366_5,
        0.236_926_885_056_189_1,
    ];
    let panels = 400;
    let h = (1.0 - beta) / panels as f64;
    (0..panels)
        .map(|p| {
            let c = beta + (p as f64 + 0.5) * h;
            (0..5).map(|i| W[i] * f(c + 0.5 * h * X[i])).sum::<f64>() * 0.5 * h
        })
        .sum()
}

/// FE frequency parameter λ² = ω a² √(ρh/D) of the lowest plate mode at rest (Z = ψ = 0).
fn fe_lambda2(d: &FlexibleDisk) -> f64 {
    let fe = matrices(d, 0.003);
    let w2 = lowest(&plate(&fe.k0), &plate(&fe.m)).0;
    let a = d.outer_radius;
    w2.sqrt() * a * a * (d.material.rho * d.thickness / rigidity(d)).sqrt()
}

// ---------------------------------------------------------------------------------------------

/// Source: A&S Table 9.1 / 9.8 values at x = 1 and the Wronskians J₁Y₁′ − J₁′Y₁ = 2/(πx),
/// I₁K₁′ − I₁′K₁ = −1/x (A&S 9.1.16, 9.6.15).
/// Goal: the test's own Bessel functions, on which the exact plate reference rests, are right.
/// Tolerance: 1e-9 on the 10-digit table values, 1e-12 relative on the Wronskians.
#[test]
fn bessel_functions_match_tables_and_wronskians() {
    use bessel::*;
    let table = [
        (j0(1.0), 0.765_197_686_6),
        (j1(1.0), 0.440_050_585_7),
        (y0(1.0), 0.088_256_964_2),
        (y1(1.0), -0.781_212_821_3),
        (i0(1.0), 1.266_065_877_8),
        (i1(1.0), 0.565_159_103_9),
        (k0(1.0), 0.421_024_438_2),
        (k1(1.0), 0.601_907_230_2),
    ];
    for (i, (got, want)) in table.iter().enumerate() {
        assert!((got - want).abs() < 1e-9, "function {i}: {got} vs {want}");
    }
    for x in [0.05, 0.3, 1.0, 2.5, 4.5] {
        let b = bessel_basis(x);
        let wjy = b[0].0 * b[1].1 - b[0].1 * b[1].0;
        let wik = b[2].0 * b[3].1 - b[2].1 * b[3].0;
        assert!(
            (wjy / (2.0 / (PI * x)) - 1.0).abs() < 1e-12,
            "J/Y Wronskian at {x}: {wjy}"
        );
        assert!((wik / (-1.0 / x) - 1.0).abs() < 1e-12, "I/K Wronskian at {x}: {wik}");
    }
}

/// Source: exact Kirchhoff solution, W = [C₁J₁(kr) + C₂Y₁(kr) + C₃I₁(kr) + C₄K₁(kr)] cos φ,
/// clamped at r = b (W = W′ = 0), free at r = a (M_r = 0, V_r = 0) — the frequency determinant of
/// Vogel & Skinner (J. Appl. Mech. 32, 1965) and Leissa (NASA SP-160, 1969, ch. 2) — root found
/// here; and, at b/a = 0.5, Blevins (*Formulas for Natural Frequency and Mode Shape*, 1979,
/// annular plate clamped inside / free outside, ν = 0.3): λ² = 13.3 for n = 1 (three significant
/// figures, as transcribed in the feenox test `annulus-modal.fee`).
/// Goal: the at-rest bending matrices (K_b, M_d) converge to the exact n = 1 frequency at two
/// radius ratios, monotonically (from above, as a conforming Ritz method must).
///
/// ```text
///        ψ = Z = 0 (rows deleted)
///   ▓▓▓▓▓|──────────── plate ────────────┐  free rim: M_r = V_r = 0
///   ▓▓▓▓▓|  r = b (clamped)              r = a
/// ```
/// Tolerance: 0.1 % at 40 elements (the brief's); the error must fall at every refinement;
/// |λ² − 13.3| ≤ 0.05 (Blevins' rounding) at b/a = 0.5.
#[test]
fn clamped_free_annulus_converges_to_the_exact_kirchhoff_frequency() {
    let a = 0.1;
    for beta in [0.1, 0.5] {
        let (l, _) = exact_mode(beta, NU);
        let exact = l * l;
        let mut last = f64::INFINITY;
        for n in [1, 2, 5, 10, 20, 40] {
            let fe = fe_lambda2(&disk(beta * a, a, 0.001, beta * a, 0.0, n));
            let err = (fe - exact) / exact;
            println!("b/a = {beta}: n = {n:2}  λ²_FE = {fe:.9}  exact = {exact:.9}  rel. error = {err:.3e}");
            assert!(err > -1e-12, "FE below the exact value (not a Ritz upper bound)");
            assert!(
                err.abs() < last || err.abs() < 1e-11,
                "error did not decrease at n = {n}"
            );
            last = err.abs();
            if n == 40 {
                assert!(err.abs() < 1e-3, "b/a = {beta}: {fe} vs {exact}");
            }
        }
        if beta == 0.5 {
            assert!((exact - 13.3).abs() <= 0.05, "Blevins: λ² = 13.3, exact here {exact}");
        }
    }
}

/// Source: Lamb & Southwell (Proc. R. Soc. A 99, 1921): a spinning disk's rotating-frame
/// frequencies follow ω² = ω₀² + λ_s Ω² closely. Independent λ_s: the Rayleigh quotient of the
/// membrane energy over the kinetic energy with the exact (Bessel) Ω = 0 mode shape W and the Lamé
/// stresses per unit Ω² (both computed here, not from the element):
/// λ_s = ∫(σ̂_r W′² + σ̂_θ W²/r²) r dr / (ρ ∫ W² r dr) — the exact dω²/dΩ² at Ω = 0.
/// Frames: fixed frame M q̈ − jΩG_f q̇ + (K0 + Ω²K_c) q = 0; with q = e^{jΩt} z the rotating frame is
/// M z̈ + jΩ(2M − G_f) ż + (K0 + Ω²(K_c − M + G_f)) z = 0, which on the plate alone (G_f = 2M_d,
/// K_c = K_σ − M_d) is M_d z̈ + (K_b + Ω²K_σ) z = 0: no Coriolis term, the Southwell problem.
/// Goal: (a) the FE rotating-frame ω² fits the Southwell form; (b) its slope matches λ_s; (c) the
/// fixed-frame matrices give the same modes at Ω ± ω_rot (frame consistency).
///
/// ```text
///        Ω ↻  (spin about the shaft axis)
///   ▓▓▓▓▓|────── spinning plate, σ_r, σ_θ ∝ Ω² ──────┐
///   clamp r = b = 0.45 a                                rim r = a, σ_r = 0
/// ```
/// Tolerance: (a) the least-squares line through 11 speeds Ω = 0, 0.1ω₀, …, ω₀ leaves relative
/// residuals below 1 % (the form is Southwell's approximation: ω²(Ω²) is slightly concave as the
/// mode shape stiffens toward the membrane mode); (b) the FE slope at Ω → 0 (Rayleigh quotient of
/// the FE mode, and a difference quotient at Ω = 0.05ω₀) within 0.1 % of λ_s, the fitted slope
/// within 3 %;
/// (c) fixed-frame residual below 1e-9 relative; rotating-frame G = 0 to 1e-12 relative.
#[test]
fn spinning_disk_follows_the_southwell_form() {
    let beta = 0.45;
    let d = rig(40);
    let a = d.outer_radius;
    let fe = matrices(&d, 0.003);
    let (m, g, k0, kc) = (plate(&fe.m), plate(&fe.g), plate(&fe.k0), plate(&fe.kc));
    let g_rot = &m * 2.0 - &g;
    assert!(
        g_rot.amax() <= 1e-12 * m.amax(),
        "rotating-frame G on the plate: {}",
        g_rot.amax()
    );
    let k2 = &kc - &m + &g;

    // (b) reference λ_s from the exact mode shape (a = 1, ρ = 1).
    let (l, c) = exact_mode(beta, NU);
    let num = integrate(beta, |r| {
        let (w, dw) = exact_shape(l, &c, r);
        let (sr, st) = lame(beta, NU, r);
        (sr * dw * dw + st * w * w / (r * r)) * r
    });
    let den = integrate(beta, |r| exact_shape(l, &c, r).0.powi(2) * r);
    let lambda_ref = num / den;

    let (w00, phi) = lowest(&k0, &m);
    let w0 = w00.sqrt();
    let exact_w0 = l * l / (a * a) * (rigidity(&d) / (d.material.rho * d.thickness)).sqrt();
    println!("ω₀: FE {w0:.6} rad/s, exact {exact_w0:.6} rad/s");

    // Slope at Ω → 0 by the FE mode's Rayleigh quotient (first-order perturbation) and by a small Ω.
    let lambda_fe0 = (phi.transpose() * &k2 * &phi)[(0, 0)] / (phi.transpose() * &m * &phi)[(0, 0)];
    let small = 0.05 * w0;
    let lambda_small = (lowest(&(&k0 + &k2 * (small * small)), &m).0 - w00) / (small * small);

    // (a) Southwell fit over Ω = 0 … ω₀ (the rig runs to 10 000 rpm = 1047 rad/s ≈ 0.62 ω₀).
    let speeds: Vec<f64> = (0..=10).map(|i| 0.1 * i as f64 * w0).collect();
    let w2: Vec<f64> = speeds.iter().map(|o| lowest(&(&k0 + &k2 * (o * o)), &m).0).collect();
    let xs: Vec<f64> = speeds.iter().map(|o| o * o).collect();
    let nf = xs.len() as f64;
    let (sx, sy) = (xs.iter().sum::<f64>(), w2.iter().sum::<f64>());
    let sxx = xs.iter().map(|x| x * x).sum::<f64>();
    let sxy = xs.iter().zip(&w2).map(|(x, y)| x * y).sum::<f64>();
    let slope = (nf * sxy - sx * sy) / (nf * sxx - sx * sx);
    let icpt = (sy - slope * sx) / nf;
    let mut worst: f64 = 0.0;
    for (x, y) in xs.iter().zip(&w2) {
        let res = (y - (icpt + slope * x)) / y;
        println!(
            "Ω/ω₀ = {:.1}: ω_rot/ω₀ = {:.6}, Southwell fit residual {res:+.2e}",
            x.sqrt() / w0,
            y.sqrt() / w0
        );
        worst = worst.max(res.abs());
    }
    println!(
        "λ_s: reference (exact mode, Lamé) {lambda_ref:.6}; FE Rayleigh {lambda_fe0:.6}; FE small-Ω {lambda_small:.6}; \
         FE least-squares 0…ω₀ {slope:.6} (intercept/ω₀² = {:.6})",
        icpt / (w0 * w0)
    );
    assert!(worst < 0.01, "Southwell form residual {worst}");
    assert!(
        (lambda_fe0 / lambda_ref - 1.0).abs() < 1e-3,
        "{lambda_fe0} vs {lambda_ref}"
    );
    assert!(
        (lambda_small / lambda_ref - 1.0).abs() < 1e-3,
        "{lambda_small} vs {lambda_ref}"
    );
    assert!((slope / lambda_ref - 1.0).abs() < 0.03, "{slope} vs {lambda_ref}");

    // (c) The fixed frame, q = z e^{jω t}: (−ω²M + ωΩG_f + K0 + Ω²K_c) z = 0 at ω = Ω ± ω_rot.
    let spin = 1.3 * w0;
    let (w2r, z) = lowest(&(&k0 + &k2 * (spin * spin)), &m);
    for w in [spin + w2r.sqrt(), spin - w2r.sqrt()] {
        let op = &m * (-w * w) + &g * (w * spin) + &k0 + &kc * (spin * spin);
        let res = (&op * &z).norm() / ((&k0 * &z).norm() + w * w * (&m * &z).norm());
        println!("fixed frame ω = {:.6} ω₀: residual {res:.1e}", w / w0);
        assert!(res < 1e-9);
    }
}

/// Source: rigid-body closed forms for the collar (docs/theory.md §3: m = ρπ(r_o² − r_i²)t,
/// I_d = m(3(r_o² + r_i²) + t²)/12, I_p = m(r_o² + r_i²)/2), and for the Kirchhoff annulus r_c…r_o
/// (no rotary inertia): m_p = ρhπ(r_o² − r_c²), I_d = πρh ∫ r³ dr = m_p(r_o² + r_c²)/4, I_p = 2 I_d.
/// Goal: a rigid tilt A = rψ (T: ψ ↦ [ψ; r_iψ, ψ, …]) is a rigid body: Tᵀ K_c T = 0 (the membrane
/// stiffening, the collar rim load and −M_d cancel), Tᵀ K0 T = 0 (no bending), Tᵀ M T = total I_d,
/// Tᵀ G T = total I_p, and M_ZZ = total mass; for both rigid-part rules (collar of thickness t_c,
/// and t_c = 0: the plate material r_i…r_c).
///
/// ```text
///   shaft │▓▓▓ collar r_s…r_c, t_c ▓▓▓│───── plate r_c…r_o, h ─────┐
///         └── tilts by ψ as one rigid body: A(r) = r ψ ─────────────┘
/// ```
/// Tolerance: 1e-10 relative (the brief's), to the plate I_d for K_c and K0.
#[test]
fn rigid_tilt_is_a_rigid_body() {
    let rho = 7800.0;
    for (d, rs) in [
        (rig(2), 0.003),
        (rig(7), 0.003),
        (disk(0.006, 0.1, 0.001, 0.045, 0.0, 3), 0.003),
        (disk(0.006, 0.1, 0.001, 0.006, 0.010, 2), 0.003),
    ] {
        let fe = matrices(&d, rs);
        let n = d.elements as usize;
        let mut t = DVector::zeros(2 + 2 * n);
        t[1] = 1.0;
        for (i, r) in circle_radii(&d).iter().enumerate() {
            t[2 + 2 * i] = *r;
            t[3 + 2 * i] = 1.0;
        }
        let q = |a: &DMatrix<f64>| (t.transpose() * a * &t)[(0, 0)];
        let (rc, ro, h) = (d.clamp_radius, d.outer_radius, d.thickness);
        let (ra, tc) = if d.clamp_thickness > 0.0 {
            (rs, d.clamp_thickness)
        } else {
            (d.inner_radius, h)
        };
        let mc = rho * PI * (rc * rc - ra * ra) * tc;
        let (idc, ipc) = (
            mc * (3.0 * (rc * rc + ra * ra) + tc * tc) / 12.0,
            mc * (rc * rc + ra * ra) / 2.0,
        );
        let mp = rho * h * PI * (ro * ro - rc * rc);
        let idp = mp * (ro * ro + rc * rc) / 4.0;
        let (id, ip, mass) = (idc + idp, ipc + 2.0 * idp, mc + mp);
        println!(
            "r_c = {rc}, t_c = {}, n = {n}: TᵀK_cT = {:.2e}, TᵀK0T = {:.2e}, TᵀMT = {:.9e} (I_d {id:.9e}), \
             TᵀGT = {:.9e} (I_p {ip:.9e}), M_ZZ = {:.9e} (m {mass:.9e})",
            d.clamp_thickness,
            q(&fe.kc),
            q(&fe.k0),
            q(&fe.m),
            q(&fe.g),
            fe.m[(0, 0)]
        );
        assert!(q(&fe.kc).abs() < 1e-10 * idp, "TᵀK_cT = {}", q(&fe.kc));
        assert!(
            q(&fe.k0).abs() < 1e-10 * idp * fe.k0.amax() / fe.m.amax(),
            "TᵀK0T = {}",
            q(&fe.k0)
        );
        assert!((q(&fe.m) / id - 1.0).abs() < 1e-10);
        assert!((q(&fe.g) / ip - 1.0).abs() < 1e-10);
        assert!((fe.m[(0, 0)] / mass - 1.0).abs() < 1e-12);
        // The tilt is a null vector of K0 and of K_c, not only of their quadratic forms.
        assert!((&fe.k0 * &t).amax() < 1e-10 * fe.k0.amax() * ro, "K0 T ≠ 0");
        // Z couples to nothing but its own mass.
        for j in 1..t.len() {
            for a in [&fe.m, &fe.g, &fe.k0, &fe.kc] {
                assert_eq!(a[(0, j)], 0.0);
            }
        }
    }
}

/// Source: energy positivity — ½q̇ᴴMq̇ > 0 for any motion (every DOF carries mass: Z the whole disk,
/// ψ the collar and plate, the plate DOFs the plate), ½qᴴK0q ≥ 0 with exactly two zero modes (Z and
/// the rigid tilt). The matrices come from quadratic forms, so they are symmetric.
/// Goal: structure of all four matrices for a few meshes and both rigid-part rules.
///
/// ```text
///   [Z, ψ, A_1, A'_1, …, A_n, A'_n]  →  M ≻ 0,  K0 ⪰ 0 (null space {Z, rigid tilt}),  Mᵀ = M, …
/// ```
/// Tolerance: exact symmetry; M's smallest eigenvalue > 0; K0's eigenvalues ≥ −1e-12 × largest, the
/// third smallest > 1e-8 × largest.
#[test]
fn matrices_are_symmetric_m_positive_definite_k0_semidefinite() {
    for d in [rig(1), rig(2), rig(10), disk(0.006, 0.1, 0.001, 0.006, 0.0, 4)] {
        let fe = matrices(&d, 0.003);
        let dofs = 2 + 2 * d.elements as usize;
        for a in [&fe.m, &fe.g, &fe.k0, &fe.kc] {
            assert_eq!((a.nrows(), a.ncols()), (dofs, dofs));
            assert_eq!(a, &a.transpose(), "not symmetric");
        }
        assert!(fe.m.clone().cholesky().is_some(), "M not positive definite");
        let em = fe.m.clone().symmetric_eigen().eigenvalues;
        assert!(em.min() > 0.0);
        let mut ek: Vec<f64> = fe.k0.clone().symmetric_eigen().eigenvalues.iter().copied().collect();
        ek.sort_by(f64::total_cmp);
        let top = ek[ek.len() - 1];
        println!(
            "n = {}: M eigenvalues {:.3e}…{:.3e}; K0 eigenvalues {:.2e}, {:.2e}, {:.3e}…{top:.3e}",
            d.elements,
            em.min(),
            em.max(),
            ek[0],
            ek[1],
            ek[2]
        );
        assert!(
            ek[0] >= -1e-12 * top && ek[1] <= 1e-12 * top,
            "K0: two zero modes (Z, tilt)"
        );
        assert!(ek[2] > 1e-8 * top, "K0: only two zero modes");
    }
    // DOF circles: r_i = r_c + i (r_o − r_c)/n, the last exactly on the rim.
    let radii = circle_radii(&rig(2));
    assert!(
        radii.len() == 2 && (radii[0] - 0.0725).abs() < 1e-15 && radii[1] == 0.1,
        "{radii:?}"
    );
}
