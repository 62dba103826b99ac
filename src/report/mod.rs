//! Output: the text reports, tables, data files and figures (number formatting: `crate::number`).

pub mod campbell_figure;
pub mod csv;
pub mod drawing;
pub mod figures;
pub mod html;
pub mod json;
pub mod matrices;
pub mod modes_figure;
pub mod plot;
pub mod reference;
pub mod summary;
pub mod tables;
pub mod title;
