//! A checked rotor: its FE mesh and its elements, in SI units.

use serde::Serialize;

use super::study::Ref;
use super::support::{Pedestal, Support};
use crate::source::Span;

/// Linear-elastic isotropic material.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Material {
    pub name: String,
    /// Young's modulus E [Pa].
    pub e: f64,
    /// Poisson's ratio ν [-].
    pub nu: f64,
    /// Density ρ [kg/m³].
    pub rho: f64,
}

impl Material {
    /// Shear modulus G = E / (2(1 + ν)) [Pa].
    pub fn shear_modulus(&self) -> f64 {
        self.e / (2.0 * (1.0 + self.nu))
    }
}

/// Bingham ER fluid: yield stress τ_Y = α (E / E_ref)^β, plastic viscosity η.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Fluid {
    pub name: String,
    /// α [Pa].
    pub alpha: f64,
    /// β [-].
    pub beta: f64,
    /// E_ref [V/m].
    pub field_ref: f64,
    /// η [Pa·s].
    pub eta: f64,
}

impl Fluid {
    /// Yield stress τ_Y [Pa] under the electric field `field` [V/m].
    pub fn yield_stress(&self, field: f64) -> f64 {
        self.alpha * (field / self.field_ref).powf(self.beta)
    }
}

/// An FE node (shaft station): numbered from 1 by axial position, as the paper numbers them.
#[derive(Clone, Debug, Serialize)]
pub struct FeNode {
    pub number: u32,
    /// Axial position x [m].
    pub x: f64,
    /// The `node` declaration's name, if this FE node is a named station.
    pub name: Option<String>,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum BeamTheory {
    /// Shear deformation and rotary inertia.
    Timoshenko,
    /// Rotary inertia, no shear deformation.
    Rayleigh,
    /// Neither (and so no gyroscopic term from the shaft).
    EulerBernoulli,
}

/// One beam element of a meshed shaft segment.
#[derive(Clone, Debug, Serialize)]
pub struct ShaftElement {
    /// FE node numbers of the left and right ends.
    pub nodes: [u32; 2],
    /// Length [m].
    pub length: f64,
    /// Outer diameter [m].
    pub outer_diameter: f64,
    /// Inner diameter [m] (0 for a solid shaft).
    pub inner_diameter: f64,
    pub material: Material,
    pub theory: BeamTheory,
    /// The `shaft A -> B` segment this element was meshed from.
    pub segment: usize,
}

/// A `shaft A -> B` statement as written, before meshing.
#[derive(Clone, Debug, Serialize)]
pub struct ShaftSegment {
    pub from: String,
    pub to: String,
    pub elements: u32,
    /// Whether `elements` was written (false: the default of 1), for the coarse-mesh warning.
    #[serde(skip)]
    pub elements_given: bool,
    #[serde(skip)]
    pub span: Span,
}

/// A rigid disk: mass and inertias, given or computed from geometry.
#[derive(Clone, Debug, Serialize)]
pub struct Disk {
    pub name: String,
    pub node: u32,
    /// Mass m [kg].
    pub mass: f64,
    /// Polar moment of inertia I_p [kg·m²].
    pub ip: f64,
    /// Diametral moment of inertia I_d [kg·m²].
    pub id: f64,
    #[serde(skip)]
    pub span: Span,
}

/// A flexible annular disk (Kirchhoff plate, one nodal diameter) clamped to a shaft node.
#[derive(Clone, Debug, Serialize)]
pub struct FlexibleDisk {
    pub name: String,
    pub node: u32,
    /// Bore radius r_i [m].
    pub inner_radius: f64,
    /// Outer radius r_o [m].
    pub outer_radius: f64,
    /// Plate thickness h [m].
    pub thickness: f64,
    pub material: Material,
    /// Radius out to which the collar holds the plate rigid [m].
    pub clamp_radius: f64,
    /// Axial thickness of the rigid collar [m].
    pub clamp_thickness: f64,
    /// Radial plate elements from the clamp radius to the outer radius.
    pub elements: u32,
    #[serde(skip)]
    pub span: Span,
}

/// Isotropic spring and dashpot to ground (non-rotating).
#[derive(Clone, Debug, Serialize)]
pub struct Bearing {
    pub name: String,
    pub node: u32,
    /// Stiffness [N/m] and damping [N·s/m] between the node and what carries it.
    #[serde(flatten)]
    pub support: Support,
    /// The pedestal carrying it (index into `Rotor::pedestals`); `None`: ground.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub on: Option<Ref>,
    #[serde(skip)]
    pub span: Span,
}

/// The flexible coupling: a rigid cylinder fixed to its node, carried at each end face by a
/// spring and a dashpot to ground.
#[derive(Clone, Debug, Serialize)]
pub struct Coupling {
    pub name: String,
    pub node: u32,
    /// Density [kg/m³].
    pub density: f64,
    /// Radius [m].
    pub radius: f64,
    /// Axial length [m]; the supports sit at ±length/2 from the node.
    pub length: f64,
    /// Stiffness at each end face [N/m].
    pub k: f64,
    /// Damping at each end face [N·s/m].
    pub c: f64,
    #[serde(skip)]
    pub span: Span,
}

/// The ER damper: a non-rotating mass riding on its node, a pad spring to the housing, and the
/// Bingham fluid between `plates` disk faces.
#[derive(Clone, Debug, Serialize)]
pub struct ErDamper {
    pub name: String,
    pub node: u32,
    pub fluid: Fluid,
    /// Outer radius R_o of the sheared annulus [m].
    pub outer_radius: f64,
    /// Inner radius R_i [m].
    pub inner_radius: f64,
    /// Electrode gap h [m].
    pub gap: f64,
    /// Number of disks n.
    pub plates: u32,
    /// Moving mass m_ER [kg].
    pub mass: f64,
    /// Sealing-pad stiffness k_ER [N/m].
    pub k: f64,
    #[serde(skip)]
    pub span: Span,
}

/// The high-voltage amplifier, τ_A V̇_ER + V_ER = K_A V_o, output limited to 0…max_output.
#[derive(Clone, Debug, Serialize)]
pub struct Amplifier {
    pub name: String,
    /// The ER damper it drives.
    pub damper: String,
    /// τ_A [s].
    pub tau: f64,
    /// K_A [-].
    pub gain: f64,
    /// V_ER,max [V].
    pub max_output: f64,
    #[serde(skip)]
    pub span: Span,
}

/// A whirl-radius sensor at a shaft node.
#[derive(Clone, Debug, Serialize)]
pub struct Sensor {
    pub name: String,
    pub node: u32,
    /// Moving-average window of the measured radius [s] (0: none).
    pub average: f64,
    #[serde(skip)]
    pub span: Span,
}

#[derive(Clone, Debug, Serialize)]
pub struct Controller {
    pub name: String,
    #[serde(flatten)]
    pub law: ControlLaw,
    /// The sensor it reads (`None` for the kinds that read none: `constant`, `bang_bang`).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub sensor: Option<Ref>,
    /// The amplifier it drives.
    pub amplifier: Ref,
    /// Sampling period [s]; `None` for the kinds that are not sampled (`constant`, `bang_bang`).
    pub period: Option<f64>,
    #[serde(skip)]
    pub span: Span,
}

/// The controller kinds and their settings (SI).
#[derive(Clone, Debug, Serialize)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum ControlLaw {
    /// The paper's Eq. (10).
    AiSwitching {
        step: f64,
        settle: f64,
        window: f64,
    },
    /// u = k_P r, limited.
    Proportional {
        gain: f64,
    },
    Pid {
        kp: f64,
        ki: f64,
        kd: f64,
    },
    /// V_ER held at `voltage` through the amplifier.
    Constant {
        voltage: f64,
    },
    /// V_ER = `voltages[i]` for spin speeds in [`speeds[i]`, `speeds[i+1]`).
    BangBang {
        speeds: Vec<f64>,
        voltages: Vec<f64>,
    },
}

#[derive(Clone, Debug, Serialize)]
pub struct Rotor {
    pub name: String,
    pub nodes: Vec<FeNode>,
    pub segments: Vec<ShaftSegment>,
    pub shaft: Vec<ShaftElement>,
    pub disks: Vec<Disk>,
    pub flexible_disks: Vec<FlexibleDisk>,
    pub bearings: Vec<Bearing>,
    pub pedestals: Vec<Pedestal>,
    pub couplings: Vec<Coupling>,
    pub er_dampers: Vec<ErDamper>,
    pub amplifiers: Vec<Amplifier>,
    pub sensors: Vec<Sensor>,
    pub controllers: Vec<Controller>,
    #[serde(skip)]
    pub span: Span,
}

impl Rotor {
    /// Complex degrees of freedom: Z and ψ per FE node, plus A and A′ per radial node of each
    /// flexible disk beyond its clamp circle.
    pub fn dof_count(&self) -> usize {
        2 * self.nodes.len()
            + self
                .flexible_disks
                .iter()
                .map(|d| 2 * d.elements as usize)
                .sum::<usize>()
    }

    /// Axial position of FE node `number` [m].
    pub fn node_x(&self, number: u32) -> f64 {
        self.nodes[number as usize - 1].x
    }

    /// The first support the isotropic formulation cannot represent, described for a message:
    /// an anisotropic, cross-coupled or speed-dependent bearing, a bearing on a pedestal, or a
    /// pedestal.
    pub fn general_support(&self) -> Option<String> {
        let bearing = self.bearings.iter().find_map(|b| match (&b.support, &b.on) {
            (Support::General(_), _) => Some(format!(
                "bearing `{}`, anisotropic, cross-coupled or speed-dependent",
                b.name
            )),
            (_, Some(p)) => Some(format!("bearing `{}` on pedestal `{}`", b.name, p.name)),
            _ => None,
        });
        bearing.or_else(|| self.pedestals.first().map(|p| format!("pedestal `{}`", p.name)))
    }
}
