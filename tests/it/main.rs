//! The one integration-test binary (one binary links once: it matters on a 2-core CI).
//! Modules by subject; fixtures are in tests/fixtures, snapshots in tests/it/snapshots.

mod common;
mod diagnostics;
mod docs;
mod fixtures;
mod model;
mod syntax;
mod units;
