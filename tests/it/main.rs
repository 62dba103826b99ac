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
mod fixtures;
mod flexible_disk;
mod layering;
mod model;
mod partial_eigen;
mod plot;
mod sim;
mod studies;
mod syntax;
mod units;
