//! Frequency response at a fixed spin speed Ω (not tied to the excitation frequency ω: an impact
//! test on a stationary or spinning rotor). Receptance from a unidirectional force at the input
//! node to the displacement in the same direction at the output node.
//!
//! In complex coordinates the fixed-frame dynamic stiffness at ω is
//! Z(ω) = K0 + Ω²K_c − ω²M + jω(C − jΩG_f) (Eq. 7b's matrices); a force F e^{jωt} gives the
//! complex receptance H(ω) = e_outᵀ Z(ω)⁻¹ e_in. A unidirectional force F cos ωt is half a
//! forward and half a backward rotating force, so the directional receptance is
//! H_yy(ω) = ½ [H(ω) + conj(H(−ω))] (Lee, *Vibration Analysis of Rotors*, 1993, ch. 4); at rest
//! H(−ω) = conj(H(ω)) and H_yy = H. One LU per frequency and sign, one right-hand side each: the
//! full inverse is never formed, nor the dense Z(ω) — Z(ω) = P(jω) of the fixed frame's banded
//! `Pencil`, factored in O(n·b²) for half-bandwidth b.

use faer::c64;
use serde::Serialize;

use super::general::Pencils;
use super::peaks::{self, Peak};
use super::AnalysisError;
use crate::assembly::{z_index, Frame, GeneralSystem, System};
use crate::numerics::{report_progress, BandLu, Pencil};

#[derive(Clone, Debug, Serialize)]
pub struct FrfResult {
    pub speed_rad_s: f64,
    pub input_node: u32,
    pub output_node: u32,
    pub frequencies_hz: Vec<f64>,
    /// Receptance H_yy [m/N], real and imaginary parts.
    #[serde(rename = "re_m_per_n")]
    pub re: Vec<f64>,
    #[serde(rename = "im_m_per_n")]
    pub im: Vec<f64>,
    /// |H| [m/N].
    pub magnitude_m_per_n: Vec<f64>,
    /// 20 log10(|H| / (1 m/N)).
    pub magnitude_db: Vec<f64>,
    pub phase_rad: Vec<f64>,
    /// A general (anisotropic) system's other directions (absent otherwise): the main fields
    /// are H_yy, these H_zy (Z response to a Y force), H_yz and H_zz.
    /// Boxed: six series that isotropic results never carry.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub directions: Option<Box<Directions>>,
    /// The resonance peaks of |H| (of H_yy for a general system), refined between the grid
    /// points (`analysis::peaks`).
    pub peaks: Vec<FrfPeak>,
}

/// A refined FRF peak.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct FrfPeak {
    pub frequency_hz: f64,
    /// |H| [m/N].
    pub amplitude: f64,
    pub phase_rad: f64,
    /// The amplification factor f / (f₂ − f₁) between the half-power points; `null` when one
    /// lies beyond the sweep.
    pub q_factor: Option<f64>,
}

impl From<Peak> for FrfPeak {
    fn from(p: Peak) -> FrfPeak {
        FrfPeak {
            frequency_hz: p.x / std::f64::consts::TAU,
            amplitude: p.response.norm(),
            phase_rad: p.response.im.atan2(p.response.re),
            q_factor: p.q_factor,
        }
    }
}

impl FrfResult {
    /// No points yet, room for `points`.
    fn empty(speed: f64, (input, output): (u32, u32), points: usize, directions: Option<Box<Directions>>) -> FrfResult {
        FrfResult {
            speed_rad_s: speed,
            input_node: input,
            output_node: output,
            frequencies_hz: Vec::with_capacity(points),
            re: Vec::with_capacity(points),
            im: Vec::with_capacity(points),
            magnitude_m_per_n: Vec::with_capacity(points),
            magnitude_db: Vec::with_capacity(points),
            phase_rad: Vec::with_capacity(points),
            directions,
            peaks: Vec::new(),
        }
    }

    /// Refine the peaks of the grid's |H| with `response`, H at any ω [rad/s] of the sweep
    /// `frequencies`.
    fn refine_peaks(&mut self, frequencies: &[f64], response: &mut peaks::Response<'_>) -> Result<(), AnalysisError> {
        let found = peaks::refine(frequencies, &self.magnitude_m_per_n, response)?;
        self.peaks = found.into_iter().map(FrfPeak::from).collect();
        Ok(())
    }

    /// The main receptance `h` at ω [rad/s].
    fn push(&mut self, w: f64, h: c64) {
        self.frequencies_hz.push(w / std::f64::consts::TAU);
        self.re.push(h.re);
        self.im.push(h.im);
        self.magnitude_m_per_n.push(h.norm());
        self.magnitude_db.push(20.0 * h.norm().log10());
        self.phase_rad.push(h.im.atan2(h.re));
    }
}

/// The cross and Z-direction receptances of a general system [m/N], real and imaginary parts.
#[derive(Clone, Debug, Default, Serialize)]
pub struct Directions {
    pub zy_re: Vec<f64>,
    pub zy_im: Vec<f64>,
    pub yz_re: Vec<f64>,
    pub yz_im: Vec<f64>,
    pub zz_re: Vec<f64>,
    pub zz_im: Vec<f64>,
}

/// A pivot of Z(ω) below this × its column's largest entry is zero: Z(ω) is singular and H(ω) has
/// no value (a free-free rotor at 0 Hz, whose rigid-body motion has no stiffness: exact
/// singularity leaves pivots of rounding size, 1e-16..1e-14 relative, and an LU then gives a
/// finite but meaningless receptance, 1.7e8 m/N for a free-free shaft). The same bound as the
/// partial eigensolver's (`numerics::partial_eigen::SINGULAR_PIVOT`); the unbalance solves use it too.
pub(super) const SINGULAR_PIVOT: f64 = 1e-12;

/// The complex (forward-rotating) receptance H(ω) = e_outᵀ Z(ω)⁻¹ e_in at a fixed spin speed.
pub struct Receptance {
    speed: f64,
    /// Z(ω) = P(jω) of the fixed frame's pencil.
    pencil: Pencil,
    /// The band positions of the input and output Z.
    input: usize,
    output: usize,
    /// The LU workspace, reused by every frequency (O(n·b), allocated once).
    lu: BandLu,
    /// The right-hand side and solution, likewise.
    x: Vec<c64>,
}

impl Receptance {
    pub fn new(system: &System, speed: f64, input: u32, output: u32) -> Receptance {
        let pencil = Pencil::new(&system.in_frame(Frame::Fixed));
        Receptance {
            speed,
            input: pencil.position(z_index(input)),
            output: pencil.position(z_index(output)),
            lu: pencil.workspace(),
            x: vec![c64::new(0.0, 0.0); pencil.len()],
            pencil,
        }
    }

    /// H(ω) for a force F e^{jωt} (ω < 0: a backward-rotating force).
    pub fn at(&mut self, w: f64) -> Result<c64, AnalysisError> {
        let singular = AnalysisError::SingularAtFrequency {
            speed_rad_s: self.speed,
            frequency_rad_s: w,
        };
        self.pencil
            .factor_with_threshold(c64::new(0.0, w), self.speed, &mut self.lu, SINGULAR_PIVOT)
            .map_err(|_| singular.clone())?;
        self.x.fill(c64::new(0.0, 0.0));
        self.x[self.input] = c64::new(1.0, 0.0);
        self.lu.solve_in_place(&mut self.x);
        let h = self.x[self.output];
        if h.re.is_finite() && h.im.is_finite() {
            Ok(h)
        } else {
            Err(singular)
        }
    }
}

/// The receptance between FE nodes `input` and `output` at `frequencies` [rad/s].
pub fn frf(
    system: &System,
    speed: f64,
    voltage: f64,
    input: u32,
    output: u32,
    frequencies: &[f64],
) -> Result<FrfResult, AnalysisError> {
    frf_with_progress(system, speed, voltage, (input, output), frequencies, &mut |_| {})
}

/// [`frf`] between the FE nodes (input, output), telling `on_progress` the fraction of the
/// frequencies done.
pub fn frf_with_progress(
    system: &System,
    speed: f64,
    voltage: f64,
    (input, output): (u32, u32),
    frequencies: &[f64],
    on_progress: &mut dyn FnMut(f64),
) -> Result<FrfResult, AnalysisError> {
    if voltage > 0.0 && !system.coulomb.is_empty() {
        return Err(AnalysisError::Nonlinear { study: "frf" });
    }
    let mut r = Receptance::new(system, speed, input, output);
    let mut directional = |w: f64| {
        let forward = r.at(w)?;
        Ok(if speed == 0.0 {
            forward
        } else {
            (forward + r.at(-w)?.conj()) * 0.5
        })
    };
    let mut out = FrfResult::empty(speed, (input, output), frequencies.len(), None);
    for (i, &w) in frequencies.iter().enumerate() {
        report_progress(on_progress, i, frequencies.len());
        out.push(w, directional(w)?);
    }
    out.refine_peaks(frequencies, &mut directional)?;
    Ok(out)
}

/// The receptances of a general (conjugate-coupled) system between FE nodes (input, output) in
/// the fixed frame's directions Y and Z (docs/theory.md §4.6): a force cos ωt in Y is
/// ½e^{jωt} on Z and ½e^{jωt} on Z̄ (plus its conjugate partner), one in Z is j/2 and −j/2; the
/// response X = [u; w] of P(jω)X = f gives Y = Re((u + w)e^{jωt}) and Z = Re(−j(u − w)e^{jωt}),
/// so H_·y and H_·z come from one LU and two solves per frequency. For an isotropic rotor H_yy
/// reduces to the directional receptance ½[H(ω) + conj H(−ω)] of `frf` (C.-W. Lee, *Vibration
/// Analysis of Rotors*, 1993, ch. 4; tested). The pencil is built at the study's speed.
pub fn frf_general(
    system: &GeneralSystem,
    speed: f64,
    voltage: f64,
    (input, output): (u32, u32),
    frequencies: &[f64],
    on_progress: &mut dyn FnMut(f64),
) -> Result<FrfResult, AnalysisError> {
    if voltage > 0.0 && !system.coulomb.is_empty() {
        return Err(AnalysisError::Nonlinear { study: "frf" });
    }
    let pencils = Pencils::new(system);
    let pencil = pencils.at(speed);
    let position = |node: u32| {
        let i = z_index(node);
        (pencil.position(system.z[i]), pencil.position(system.conj[i]))
    };
    let ((zi, ci), (zo, co)) = (position(input), position(output));
    let mut lu = pencil.workspace();
    let mut out = FrfResult::empty(speed, (input, output), frequencies.len(), Some(Box::default()));
    let j = c64::new(0.0, 1.0);
    // [H_yy, H_zy, H_yz, H_zz] at ω.
    let mut receptances = |w: f64| -> Result<[c64; 4], AnalysisError> {
        let singular = AnalysisError::SingularAtFrequency {
            speed_rad_s: speed,
            frequency_rad_s: w,
        };
        pencil
            .factor_with_threshold(c64::new(0.0, w), speed, &mut lu, SINGULAR_PIVOT)
            .map_err(|_| singular.clone())?;
        let response = |fz: c64, fc: c64| {
            let mut x = vec![c64::new(0.0, 0.0); pencil.len()];
            x[zi] += fz;
            x[ci] += fc;
            lu.solve_in_place(&mut x);
            let (u, v) = (x[zo], x[co]);
            (u + v, -j * (u - v))
        };
        let (hyy, hzy) = response(c64::new(0.5, 0.0), c64::new(0.5, 0.0));
        let (hyz, hzz) = response(j * 0.5, -j * 0.5);
        let all = [hyy, hzy, hyz, hzz];
        if all.iter().all(|h| h.re.is_finite() && h.im.is_finite()) {
            Ok(all)
        } else {
            Err(singular)
        }
    };
    for (i, &w) in frequencies.iter().enumerate() {
        report_progress(on_progress, i, frequencies.len());
        let [hyy, hzy, hyz, hzz] = receptances(w)?;
        out.push(w, hyy);
        let d = out.directions.as_mut().expect("set above");
        for (re, im, h) in [
            (&mut d.zy_re, &mut d.zy_im, hzy),
            (&mut d.yz_re, &mut d.yz_im, hyz),
            (&mut d.zz_re, &mut d.zz_im, hzz),
        ] {
            re.push(h.re);
            im.push(h.im);
        }
    }
    out.refine_peaks(frequencies, &mut |w| Ok(receptances(w)?[0]))?;
    Ok(out)
}
