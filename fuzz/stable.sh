#!/bin/sh
# Build and run a fuzz target on the stable toolchain, without cargo-fuzz or nightly:
# libFuzzer comes from the libfuzzer-sys crate (built with the system's C++ compiler), and the
# coverage instrumentation is rustc's stable `-C passes=sancov-module`, applied (through
# `wrap-rustc.sh`) to rotor and the targets only, not to the numeric dependencies: their
# coverage does not guide a search of rotor's inputs, and they build much faster without it.
# No AddressSanitizer (that needs nightly): rotor is safe Rust; panics, overflows (debug
# assertions are on) and aborts are what a run finds.
#
#   fuzz/stable.sh TARGET [libFuzzer options…]
#   fuzz/stable.sh parse_check -dict=rotor.dict -max_len=1048576 -max_total_time=600
#   fuzz/stable.sh run_small -max_total_time=600
#
# Corpus in fuzz/corpus/TARGET, crashes in fuzz/artifacts/TARGET (both ignored by git).
set -eu
cd "$(dirname "$0")"
target="$1"
shift
RUSTC_WRAPPER="$PWD/wrap-rustc.sh" \
CARGO_PROFILE_RELEASE_DEBUG_ASSERTIONS=true \
CARGO_PROFILE_RELEASE_OVERFLOW_CHECKS=true \
CARGO_PROFILE_RELEASE_DEBUG=1 \
    cargo build --release --bin "$target"
mkdir -p "corpus/$target" "artifacts/$target"
exec "target/release/$target" -artifact_prefix="artifacts/$target/" "$@" "corpus/$target"
