//! The one integration-test binary (one binary links once: it matters on a 2-core CI).
//! Modules by subject; fixtures are in tests/fixtures, snapshots in tests/it/snapshots.

mod analysis;
mod assembly;
mod campbell;
mod cli;
mod common;
mod diagnostics;
mod docs;
mod elements;
mod figures;
mod fixtures;
mod flexible_disk;
mod fmt;
mod general;
mod general_sim;
mod hostile;
mod layering;
mod lsp;
mod model;
mod outputs;
mod partial_eigen;
mod plot;
/// ROSS's timing rotor, the one text the benches use too.
#[path = "../../benches/common/refined_rig.rs"]
mod refined;
mod response_figures;
#[path = "../../benches/common/ross.rs"]
mod ross;
mod sim;
mod slicing;
mod storage;
mod studies;
mod supports;
mod syntax;
mod textmate;
mod units;
