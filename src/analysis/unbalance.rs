//! Steady synchronous unbalance response over a speed sweep, with the ER damper's Coulomb
//! friction (docs/reference/theory-notes.md; the paper's Fig. 12).
//!
//! In the rotating frame an unbalance m_u at radius e on node k is the constant force
//! Q = m_u e Ω² on Z_k, and for an isotropic rotor the circular whirl Z = u e^{jΩt} is an exact
//! steady state: A(Ω) u = Q with A = K0 + jΩK1 + Ω²K2 (Eq. 7a, z constant). The damper's friction
//! is then a constant force f on its node's Z:
//!
//! - **slip**: the damper whirls, f = −F_ER j u_d/|u_d| (opposite its velocity jΩu_d, Eq. 5b);
//! - **stick**: the damper is held still (u_d = 0) while the force this needs, |f| ≤ F_ER (Eq. 8).
//!
//! With u₀ = A⁻¹Q and h = A⁻¹e_d, u = u₀ + f h. Stick holds iff |u₀_d| ≤ F_ER |h_d|, with
//! f = −u₀_d/h_d. Otherwise, writing u_d = r e^{jθ}, e^{jθ}(r + jF_ER h_d) = u₀_d, so
//! |r + jF h_d| = |u₀_d| and r = F Im h_d + √(|u₀_d|² − F² (Re h_d)²), θ = arg u₀_d − arg(r + jF h_d):
//! a closed form per speed, one LU and two right-hand sides. A(Ω) is P(0) of the rotating frame's
//! banded `Pencil`: each LU is O(n·b²) for half-bandwidth b, and no dense matrix is formed.

use faer::c64;
use serde::Serialize;

use super::frf::SINGULAR_PIVOT;
use super::general::{orbit, Pencils};
use super::peaks::{self, Peak};
use super::AnalysisError;
use crate::assembly::{z_index, Frame, GeneralSystem, System};
use crate::elements::er_damper::{consistent_force, Contact};
use crate::numerics::{report_progress, Pencil};

#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Branch {
    /// No friction (V_ER = 0, or no damper).
    Linear,
    /// The damper slides.
    Slip,
    /// The damper is held by the fluid's yield stress.
    Stick,
}

#[derive(Clone, Debug, Serialize)]
pub struct UnbalanceSeries {
    pub voltage_v: f64,
    pub output: String,
    pub output_node: u32,
    /// Whirl radius |Z| at the output [m].
    pub amplitude_m: Vec<f64>,
    /// Phase of the whirl relative to the unbalance [rad].
    pub phase_rad: Vec<f64>,
    pub branch: Vec<Branch>,
    /// Whirl radius at the damper [m] (empty without a damper).
    pub damper_amplitude_m: Vec<f64>,
    /// A general (anisotropic) system's elliptical orbit at the output (empty otherwise; then
    /// `amplitude_m` is the major semi-axis and `phase_rad` that of the forward part).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub ellipse: Option<Ellipse>,
    /// The resonance peaks of `amplitude_m`, refined between the grid speeds (`analysis::peaks`).
    pub peaks: Vec<UnbalancePeak>,
}

/// A refined peak of an unbalance response.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct UnbalancePeak {
    pub speed_rpm: f64,
    /// The whirl radius there [m] (a general system's major semi-axis).
    pub amplitude_m: f64,
    pub phase_rad: f64,
    /// The amplification factor N / (N₂ − N₁) between the half-power speeds (API 684); `null`
    /// when one lies beyond the sweep.
    pub q_factor: Option<f64>,
}

impl From<Peak> for UnbalancePeak {
    fn from(p: Peak) -> UnbalancePeak {
        UnbalancePeak {
            speed_rpm: p.x * 60.0 / std::f64::consts::TAU,
            amplitude_m: p.response.norm(),
            phase_rad: p.response.im.atan2(p.response.re),
            q_factor: p.q_factor,
        }
    }
}

impl UnbalanceSeries {
    /// Refine the peaks of `amplitude_m` over `speeds` [rad/s] with `response`, the output's
    /// whirl at any speed of the sweep.
    fn refine_peaks(&mut self, speeds: &[f64], response: &mut peaks::Response<'_>) -> Result<(), AnalysisError> {
        let found = peaks::refine(speeds, &self.amplitude_m, response)?;
        self.peaks = found.into_iter().map(UnbalancePeak::from).collect();
        Ok(())
    }
}

/// The orbit at the output of a general system, at each speed (`analysis::general`; ROSS's
/// "major" probe is `major_m`).
#[derive(Clone, Debug, Default, Serialize)]
pub struct Ellipse {
    pub major_m: Vec<f64>,
    pub minor_m: Vec<f64>,
    /// The major axis's angle from +Y towards +Z [rad].
    pub inclination_rad: Vec<f64>,
    pub whirl: Vec<super::Whirl>,
    /// Y(t) = A_Y cos(Ωt + φ_Y) and likewise Z.
    pub y_amplitude_m: Vec<f64>,
    pub y_phase_rad: Vec<f64>,
    pub z_amplitude_m: Vec<f64>,
    pub z_phase_rad: Vec<f64>,
}

#[derive(Clone, Debug, Serialize)]
pub struct UnbalanceResult {
    pub speeds_rad_s: Vec<f64>,
    /// m_u e [kg·m].
    pub unbalance_kg_m: f64,
    pub unbalance_node: u32,
    pub series: Vec<UnbalanceSeries>,
}

/// What the sweep needs to know about the unbalance and where to read.
pub struct Unbalance {
    pub node: u32,
    /// m_u e [kg·m].
    pub moment: f64,
    pub output_node: u32,
    pub output: String,
}

pub fn unbalance(
    system: &System,
    u: &Unbalance,
    speeds: &[f64],
    voltages: &[f64],
) -> Result<UnbalanceResult, AnalysisError> {
    unbalance_with_progress(system, u, speeds, voltages, &mut |_| {})
}

/// [`unbalance`], telling `on_progress` the fraction of the speeds done.
pub fn unbalance_with_progress(
    system: &System,
    u: &Unbalance,
    speeds: &[f64],
    voltages: &[f64],
    on_progress: &mut dyn FnMut(f64),
) -> Result<UnbalanceResult, AnalysisError> {
    if system.coulomb.len() > 1 && voltages.iter().any(|v| *v > 0.0) {
        return Err(AnalysisError::Unsupported(
            "the unbalance study with V_ER > 0 handles one ER damper; this rotor has several".to_string(),
        ));
    }
    let pencil = Pencil::new(&system.in_frame(Frame::Rotating)).static_part();
    let mut solve = Solve::new(&pencil, system, u);
    let mut series: Vec<UnbalanceSeries> = voltages
        .iter()
        .map(|&v| UnbalanceSeries {
            voltage_v: v,
            output: u.output.clone(),
            output_node: u.output_node,
            amplitude_m: Vec::with_capacity(speeds.len()),
            phase_rad: Vec::with_capacity(speeds.len()),
            branch: Vec::with_capacity(speeds.len()),
            damper_amplitude_m: Vec::new(),
            ellipse: None,
            peaks: Vec::new(),
        })
        .collect();
    let friction = |v: f64| system.coulomb.first().map_or(0.0, |(_, f)| f.magnitude(v));
    for (i, &omega) in speeds.iter().enumerate() {
        report_progress(on_progress, i, speeds.len());
        solve.at(omega)?;
        for s in &mut series {
            let (z, branch, damper) = solve.response(friction(s.voltage_v));
            s.amplitude_m.push(z.norm());
            s.phase_rad.push(z.im.atan2(z.re));
            s.branch.push(branch);
            if let Some(d) = damper {
                s.damper_amplitude_m.push(d.norm());
            }
        }
    }
    for s in &mut series {
        let f = friction(s.voltage_v);
        s.refine_peaks(speeds, &mut |omega| {
            solve.at(omega)?;
            Ok(solve.response(f).0)
        })?;
    }
    Ok(UnbalanceResult {
        speeds_rad_s: speeds.to_vec(),
        unbalance_kg_m: u.moment,
        unbalance_node: u.node,
        series,
    })
}

/// One speed's linear solves of the isotropic sweep: A(Ω) = P(0) of the rotating-frame pencil
/// factored, u₀ = A⁻¹Q and h = A⁻¹e_d (the damper's unit force), from which each voltage's
/// response follows in closed form (module doc).
struct Solve<'a> {
    pencil: &'a Pencil,
    lu: crate::numerics::BandLu,
    /// The band positions of the unbalance, the output and the damper's Z.
    k_in: usize,
    k_out: usize,
    damper: Option<usize>,
    moment: f64,
    u0: Vec<c64>,
    h: Vec<c64>,
}

impl<'a> Solve<'a> {
    fn new(pencil: &'a Pencil, system: &System, u: &Unbalance) -> Solve<'a> {
        let n = pencil.len();
        Solve {
            pencil,
            lu: pencil.workspace(),
            k_in: pencil.position(z_index(u.node)),
            k_out: pencil.position(z_index(u.output_node)),
            damper: system.coulomb.first().map(|(i, _)| pencil.position(*i)),
            moment: u.moment,
            u0: vec![c64::new(0.0, 0.0); n],
            h: vec![c64::new(0.0, 0.0); n],
        }
    }

    /// Factor A(Ω) and solve for u₀ and h.
    fn at(&mut self, omega: f64) -> Result<(), AnalysisError> {
        let singular = AnalysisError::Singular { speed_rad_s: omega };
        self.pencil
            .factor_with_threshold(c64::new(0.0, 0.0), omega, &mut self.lu, SINGULAR_PIVOT)
            .map_err(|_| singular.clone())?;
        self.u0.fill(c64::new(0.0, 0.0));
        self.u0[self.k_in] = c64::new(self.moment * omega * omega, 0.0);
        self.lu.solve_in_place(&mut self.u0);
        self.h.fill(c64::new(0.0, 0.0));
        if let Some(d) = self.damper {
            self.h[d] = c64::new(1.0, 0.0);
            self.lu.solve_in_place(&mut self.h);
        }
        if self
            .u0
            .iter()
            .chain(&self.h)
            .all(|x| x.re.is_finite() && x.im.is_finite())
        {
            Ok(())
        } else {
            Err(singular)
        }
    }

    /// The output's whirl, the friction's branch and the damper's whirl for a friction limit
    /// F_ER = `friction` [N] (0: linear).
    fn response(&self, friction: f64) -> (c64, Branch, Option<c64>) {
        let (f, branch) = match self.damper {
            Some(d) if friction > 0.0 => friction_force(self.u0[d], self.h[d], friction),
            _ => (c64::new(0.0, 0.0), Branch::Linear),
        };
        let at = |i: usize| self.u0[i] + f * self.h[i];
        (at(self.k_out), branch, self.damper.map(at))
    }
}

/// The friction force on the damper DOF given u₀_d, h_d and F_ER: stick or slip (module doc).
/// The damper's whirl velocity jΩu_d = jΩ(u₀_d + f h_d) is affine in f, so this is
/// [`consistent_force`] with a = j u₀_d, b = j h_d (the common factor Ω does not change the sign).
pub fn friction_force(u0: c64, h: c64, limit: f64) -> (c64, Branch) {
    let j = c64::new(0.0, 1.0);
    let (f, contact) = consistent_force(j * u0, j * h, limit);
    let branch = match contact {
        Contact::Stick => Branch::Stick,
        Contact::Slip => Branch::Slip,
    };
    (f, branch)
}

/// The unbalance response of a general (conjugate-coupled) system (docs/theory.md §4.6), linear
/// only: in the fixed frame the unbalance is the force m_u e Ω² e^{jΩt} on Z and its conjugate
/// on Z̄, so the steady state is X e^{jΩt} + its conjugate partner with P(jΩ) X = [F; 0] (F on
/// the unbalance node's Z, nothing on its Z̄): one LU and one solve per speed, the pencil rebuilt
/// at each speed when a coefficient is tabulated. The output's orbit is an ellipse
/// (`analysis::general`). With the ER damper's friction (V_ER > 0) the steady orbit of an
/// anisotropic machine is not circular and the closed form of the isotropic case does not hold:
/// refused (`AnalysisError::GeneralFriction`).
pub fn unbalance_general(
    system: &GeneralSystem,
    u: &Unbalance,
    speeds: &[f64],
    voltages: &[f64],
    on_progress: &mut dyn FnMut(f64),
) -> Result<UnbalanceResult, AnalysisError> {
    if !system.coulomb.is_empty() && voltages.iter().any(|v| *v > 0.0) {
        return Err(AnalysisError::GeneralFriction { study: "unbalance" });
    }
    let pencils = Pencils::new(system);
    let (at, z_out, c_out) = (
        system.z[z_index(u.node)],
        system.z[z_index(u.output_node)],
        system.conj[z_index(u.output_node)],
    );
    let damper = system.coulomb.first().map(|(i, _)| (*i, *i + 2));
    let mut e = Ellipse::default();
    let (mut amplitude, mut phase, mut damper_amplitude) = (Vec::new(), Vec::new(), Vec::new());
    let mut lu = pencils.at(speeds.first().copied().unwrap_or(0.0)).workspace();
    // The steady state X at Ω, its positions in the band with it.
    let mut solve = |omega: f64| -> Result<(Vec<c64>, std::rc::Rc<Pencil>), AnalysisError> {
        let singular = AnalysisError::Singular { speed_rad_s: omega };
        let pencil = pencils.at(omega);
        pencil
            .factor_with_threshold(c64::new(0.0, omega), omega, &mut lu, SINGULAR_PIVOT)
            .map_err(|_| singular.clone())?;
        let mut x = vec![c64::new(0.0, 0.0); pencil.len()];
        x[pencil.position(at)] = c64::new(u.moment * omega * omega, 0.0);
        lu.solve_in_place(&mut x);
        if x.iter().all(|v| v.re.is_finite() && v.im.is_finite()) {
            Ok((x, pencil))
        } else {
            Err(singular)
        }
    };
    for (i, &omega) in speeds.iter().enumerate() {
        report_progress(on_progress, i, speeds.len());
        let (x, pencil) = solve(omega)?;
        let (fw, bw) = (x[pencil.position(z_out)], x[pencil.position(c_out)]);
        let o = orbit(&u.output, fw, bw);
        amplitude.push(o.major);
        phase.push(fw.im.atan2(fw.re));
        e.major_m.push(o.major);
        e.minor_m.push(o.minor);
        e.inclination_rad.push(o.inclination_rad);
        e.whirl.push(o.whirl);
        let (y, z) = (fw + bw, c64::new(0.0, -1.0) * (fw - bw));
        e.y_amplitude_m.push(y.norm());
        e.y_phase_rad.push(y.im.atan2(y.re));
        e.z_amplitude_m.push(z.norm());
        e.z_phase_rad.push(z.im.atan2(z.re));
        if let Some((dz, dc)) = damper {
            damper_amplitude.push(orbit("", x[pencil.position(dz)], x[pencil.position(dc)]).major);
        }
    }
    let mut series: Vec<UnbalanceSeries> = voltages
        .iter()
        .map(|&v| UnbalanceSeries {
            voltage_v: v,
            output: u.output.clone(),
            output_node: u.output_node,
            amplitude_m: amplitude.clone(),
            phase_rad: phase.clone(),
            branch: vec![Branch::Linear; speeds.len()],
            damper_amplitude_m: damper_amplitude.clone(),
            ellipse: Some(e.clone()),
            peaks: Vec::new(),
        })
        .collect();
    // The major semi-axis, with the forward part's phase, at any speed: one refinement serves
    // every voltage (the response is linear, the same for each).
    let mut major = |omega: f64| {
        let (x, pencil) = solve(omega)?;
        let (fw, bw) = (x[pencil.position(z_out)], x[pencil.position(c_out)]);
        Ok(c64::from_polar(orbit(&u.output, fw, bw).major, fw.im.atan2(fw.re)))
    };
    if let Some(first) = series.first_mut() {
        first.refine_peaks(speeds, &mut major)?;
        let found = first.peaks.clone();
        for s in &mut series {
            s.peaks.clone_from(&found);
        }
    }
    Ok(UnbalanceResult {
        speeds_rad_s: speeds.to_vec(),
        unbalance_kg_m: u.moment,
        unbalance_node: u.node,
        series,
    })
}
