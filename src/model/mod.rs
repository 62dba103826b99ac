//! The checked model: what the compiler hands to the element and analysis phases. SI values
//! only (m, kg, s, N, Pa, V, rad/s), spans kept for later diagnostics, everything serialisable
//! (`rotor check FILE --emit model` prints it as JSON). Vectors are in a fixed order (FE nodes by
//! axial position, elements in declaration order), so output is deterministic.

mod rotor;
mod study;
mod support;

pub use rotor::*;
pub use study::*;
pub use support::*;

use serde::Serialize;

#[derive(Clone, Debug, Serialize)]
pub struct Model {
    /// Every rotor of the root file, variants expanded, in declaration order.
    pub rotors: Vec<Rotor>,
    /// Every study of the root file, in declaration order.
    pub studies: Vec<Study>,
}

impl Model {
    pub fn rotor(&self, name: &str) -> Option<&Rotor> {
        self.rotors.iter().find(|r| r.name == name)
    }
}
