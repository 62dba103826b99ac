//! Names: files and their imports (`use`, the embedded stdlib), each file's scope of top-level
//! names, and variants (`rotor B = A with { … }`) expanded into plain statement lists.

mod load;
mod scope;
mod variants;

pub use load::{load, Loader, MemoryLoader, Program, Unit};
pub use scope::{a, ItemKind, ItemRef};
pub use variants::{expand, RotorSource, SourcedStmt};

/// The stdlib modules, embedded so an installed `rotor` works from any directory.
pub const STDLIB: &[(&str, &str)] = &[
    ("materials", include_str!("../../stdlib/materials.rotor")),
    ("fluids", include_str!("../../stdlib/fluids.rotor")),
];
