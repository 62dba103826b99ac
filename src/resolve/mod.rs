//! Names: files and their imports (`use`, the embedded stdlib), each file's scope of top-level
//! names, and variants (`rotor B = A with { … }`) expanded into plain statement lists.

mod load;
mod scope;
mod variants;

pub use load::{load, ImportPolicy, Loader, MemoryLoader, Program, ReadError, Unit, MAX_FILE_BYTES};
pub use scope::{a, ItemKind, ItemRef};
pub use variants::{expand, Expander, RotorSource, SourcedStmt};

/// The stdlib modules, embedded so an installed `rotor` works from any directory.
pub const STDLIB: &[(&str, &str)] = &[
    ("materials", include_str!("../../stdlib/materials.rotor")),
    ("fluids", include_str!("../../stdlib/fluids.rotor")),
];
