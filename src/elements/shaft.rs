//! Spinning shaft element: a two-node beam with DOFs (Z₁, ψ₁, Z₂, ψ₂).
//!
//! Timoshenko theory (shear deformation and rotary inertia), with Rayleigh (rotary inertia only)
//! and Euler–Bernoulli (neither) as the Φ = 0 limits. Matrices from Friswell, Penny, Garvey &
//! Lees, *Dynamics of Rotating Machines* (Cambridge, 2010), Eqs. (5.83)–(5.90), after Nelson,
//! "A finite rotating shaft element using Timoshenko beam theory", *J. Mech. Des.* 102 (1980):
//! in complex coordinates the planar (v, v′) matrices apply unchanged, and the fixed-frame
//! gyroscopic matrix of a round section is twice the rotary-inertia matrix (polar = 2 × diametral
//! second moment). Shear coefficient: Cowper, "The shear coefficient in Timoshenko's beam theory",
//! *J. Appl. Mech.* 33 (1966), for solid and hollow circular sections.

use std::f64::consts::PI;

use nalgebra::DMatrix;

use super::ElementMatrices;
use crate::model::{BeamTheory, ShaftElement};

/// Cowper's shear coefficient of a circular tube of radius ratio m = r_i / r_o (m = 0: solid,
/// κ = 6(1+ν)/(7+6ν)): κ = 6(1+ν)(1+m²)² / ((7+6ν)(1+m²)² + (20+12ν)m²).
pub fn cowper_shear_coefficient(nu: f64, radius_ratio: f64) -> f64 {
    let m2 = radius_ratio * radius_ratio;
    let a = (1.0 + m2) * (1.0 + m2);
    6.0 * (1.0 + nu) * a / ((7.0 + 6.0 * nu) * a + (20.0 + 12.0 * nu) * m2)
}

/// Section properties: area A = π(r_o² − r_i²) and second moment I = π(r_o⁴ − r_i⁴)/4.
pub fn section(e: &ShaftElement) -> (f64, f64) {
    let (ro, ri) = (e.outer_diameter / 2.0, e.inner_diameter / 2.0);
    (PI * (ro * ro - ri * ri), PI * (ro.powi(4) - ri.powi(4)) / 4.0)
}

/// Shear parameter Φ = 12 E I / (κ G A L²) (0 for Rayleigh and Euler–Bernoulli beams).
pub fn shear_parameter(e: &ShaftElement) -> f64 {
    if e.theory != BeamTheory::Timoshenko {
        return 0.0;
    }
    let (a, i) = section(e);
    let kappa = cowper_shear_coefficient(e.material.nu, e.inner_diameter / e.outer_diameter);
    12.0 * e.material.e * i / (kappa * e.material.shear_modulus() * a * e.length * e.length)
}

/// The element's fixed-frame matrices: M = M_T + M_R, G_f = 2 M_R, K0 = K_B (no damping, K_c = 0).
pub fn matrices(e: &ShaftElement) -> ElementMatrices {
    let (a, i) = section(e);
    let (l, phi, rho) = (e.length, shear_parameter(e), e.material.rho);
    let mut out = ElementMatrices::zeros(4);
    out.k0 = bending(e.material.e * i, l, phi);
    let translational = translational_mass(rho * a * l, l, phi);
    match e.theory {
        BeamTheory::EulerBernoulli => out.m = translational,
        BeamTheory::Rayleigh | BeamTheory::Timoshenko => {
            let rotary = rotary_mass(rho * i, l, phi);
            out.g = &rotary * 2.0;
            out.m = translational + rotary;
        }
    }
    out
}

/// The element's translational shape functions at ξ = x/L ∈ [0, 1]: the deflection there is
/// N · (Z₁, ψ₁, Z₂, ψ₂) (Nelson 1980; Friswell et al. Eq. 5.82). Cubic in ξ; with Φ = 0 the
/// Hermite cubics (ψ = ∂Z/∂x); with shear (Φ > 0, ψ the section's rotation) they are the ones
/// `bending` is derived from, so a span without distributed load — a cantilever under a tip load
/// — is reproduced exactly between the nodes.
pub fn shape_functions(e: &ShaftElement, xi: f64) -> [f64; 4] {
    let (l, phi) = (e.length, shear_parameter(e));
    let (x2, x3, d) = (xi * xi, xi * xi * xi, 1.0 + phi);
    [
        (1.0 + phi - phi * xi - 3.0 * x2 + 2.0 * x3) / d,
        l * ((1.0 + phi / 2.0) * xi - (2.0 + phi / 2.0) * x2 + x3) / d,
        (phi * xi + 3.0 * x2 - 2.0 * x3) / d,
        l * (-(phi / 2.0) * xi - (1.0 - phi / 2.0) * x2 + x3) / d,
    ]
}

/// K_B = EI / (L³(1+Φ)) [12, 6L, −12, 6L; 6L, (4+Φ)L², −6L, (2−Φ)L²; …] (Friswell Eq. 5.84).
fn bending(ei: f64, l: f64, phi: f64) -> DMatrix<f64> {
    let f = ei / (l * l * l * (1.0 + phi));
    let (a, b) = ((4.0 + phi) * l * l, (2.0 - phi) * l * l);
    symmetric(
        f,
        [
            [12.0, 6.0 * l, -12.0, 6.0 * l],
            [0.0, a, -6.0 * l, b],
            [0.0, 0.0, 12.0, -6.0 * l],
            [0.0, 0.0, 0.0, a],
        ],
    )
}

/// M_T = ρAL / (840(1+Φ)²) [312+588Φ+280Φ², …] (Friswell Eq. 5.87).
fn translational_mass(mass: f64, l: f64, phi: f64) -> DMatrix<f64> {
    let p2 = phi * phi;
    let m1 = 312.0 + 588.0 * phi + 280.0 * p2;
    let m2 = (44.0 + 77.0 * phi + 35.0 * p2) * l;
    let m3 = 108.0 + 252.0 * phi + 140.0 * p2;
    let m4 = (26.0 + 63.0 * phi + 35.0 * p2) * l;
    let m5 = (8.0 + 14.0 * phi + 7.0 * p2) * l * l;
    let m6 = (6.0 + 14.0 * phi + 7.0 * p2) * l * l;
    symmetric(
        mass / (840.0 * (1.0 + phi) * (1.0 + phi)),
        [
            [m1, m2, m3, -m4],
            [0.0, m5, m4, -m6],
            [0.0, 0.0, m1, -m2],
            [0.0, 0.0, 0.0, m5],
        ],
    )
}

/// M_R = ρI / (30L(1+Φ)²) [36, (3−15Φ)L, …] (Friswell Eq. 5.88).
fn rotary_mass(rho_i: f64, l: f64, phi: f64) -> DMatrix<f64> {
    let r1 = 36.0;
    let r2 = (3.0 - 15.0 * phi) * l;
    let r3 = (4.0 + 5.0 * phi + 10.0 * phi * phi) * l * l;
    let r4 = (-1.0 - 5.0 * phi + 5.0 * phi * phi) * l * l;
    symmetric(
        rho_i / (30.0 * l * (1.0 + phi) * (1.0 + phi)),
        [
            [r1, r2, -r1, r2],
            [0.0, r3, -r2, r4],
            [0.0, 0.0, r1, -r2],
            [0.0, 0.0, 0.0, r3],
        ],
    )
}

/// `factor` × the symmetric matrix whose upper triangle is given.
fn symmetric(factor: f64, upper: [[f64; 4]; 4]) -> DMatrix<f64> {
    DMatrix::from_fn(4, 4, |r, c| factor * if r <= c { upper[r][c] } else { upper[c][r] })
}
