//! Output: number formatting shared by tables, diagnostics and snapshots, and the text reports.

pub mod campbell_figure;
pub mod csv;
pub mod figures;
pub mod json;
pub mod matrices;
pub mod number;
pub mod plot;
pub mod reference;
pub mod summary;
pub mod tables;
