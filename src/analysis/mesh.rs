//! Whether a shaft segment's mesh resolves the modes a study asks for: the rule behind the
//! coarse-mesh warning (docs/theory.md, "Mesh rule").
//!
//! In a uniform segment a mode of angular frequency ω bends with the Euler–Bernoulli wavenumber
//! β = (ω² ρA / EI)^¼, a half-wave of length π/β. Cubic (Hermite) beam elements reproduce a
//! pinned–pinned beam's k-th frequency, whose half-wave is L/k, to within 0.4 % (Euler–Bernoulli)
//! and 0.8 % (Timoshenko, half-waves down to 6 diameters) with 2 elements per half-wave, and miss
//! it by 1.2–1.8 % with 1.5 and 2.3–3.2 % with 1.25 (the measurement in tests/it/analysis.rs
//! `mesh_rule_against_the_pinned_beam`). So a segment of length ℓ keeps the modes up to ω within
//! 1 % with at least ⌈2 ℓ β / π⌉ elements. The frequency a coarse mesh computes is above the true
//! one (the finite-element frequencies bound it from above), so the count this rule gives from
//! it is, if anything, more than enough.

use crate::model::Rotor;

/// Elements per bending half-wave that keep a uniform beam's frequencies within [`ACCURACY`].
pub const PER_HALF_WAVE: f64 = 2.0;
/// The accuracy [`PER_HALF_WAVE`] keeps, as a fraction.
pub const ACCURACY: f64 = 0.01;

/// A segment whose `elements` was left at its default and is too few for a frequency.
#[derive(Clone, Debug, PartialEq)]
pub struct Coarse {
    /// Index into `Rotor::segments`.
    pub segment: usize,
    pub elements: u32,
    /// Elements the rule asks for.
    pub needed: u32,
    /// The bending half-wave at the frequency [m].
    pub half_wave: f64,
}

/// The bending half-wave π/β [m] of a tube (outer `outer`, bore `inner` [m]) of Young's
/// modulus `e` [Pa] and density `rho` [kg/m³] at angular frequency `omega` [rad/s].
pub fn half_wave(omega: f64, outer: f64, inner: f64, e: f64, rho: f64) -> f64 {
    // I/A of an annulus: (D² + d²)/16.
    let i_over_a = (outer * outer + inner * inner) / 16.0;
    let beta = (omega * omega * rho / (e * i_over_a)).powf(0.25);
    std::f64::consts::PI / beta
}

/// Elements a segment of `length` [m] needs for a bending half-wave of `half_wave` [m].
pub fn needed(length: f64, half_wave: f64) -> u32 {
    (PER_HALF_WAVE * length / half_wave - 1e-9).ceil().max(1.0) as u32
}

/// The segments of `rotor` with a default mesh too coarse for frequency `hz` [Hz].
pub fn coarse_segments(rotor: &Rotor, hz: f64) -> Vec<Coarse> {
    let omega = 2.0 * std::f64::consts::PI * hz;
    let mut out = Vec::new();
    for (i, seg) in rotor.segments.iter().enumerate() {
        if seg.elements_given || !omega.is_finite() || omega <= 0.0 {
            continue;
        }
        let elements: Vec<_> = rotor.shaft.iter().filter(|e| e.segment == i).collect();
        let Some(first) = elements.first() else { continue };
        let length: f64 = elements.iter().map(|e| e.length).sum();
        let wave = half_wave(
            omega,
            first.outer_diameter,
            first.inner_diameter,
            first.material.e,
            first.material.rho,
        );
        let n = needed(length, wave);
        if n > seg.elements {
            out.push(Coarse {
                segment: i,
                elements: seg.elements,
                needed: n,
                half_wave: wave,
            });
        }
    }
    out
}
