//! Analyses read assembled matrices only (never elements or the syntax tree). For now the
//! eigenvalue problems the element tests and `rotor matrices` rely on; the studies come next.

pub mod eigen;
