#!/bin/sh
# RUSTC_WRAPPER for stable.sh: adds libFuzzer's coverage instrumentation to rotor and the fuzz
# targets only (sancov with 8-bit counters, PC table and comparison tracing, as cargo-fuzz does).
rustc="$1"
shift
case " $* " in
*" --crate-name rotor "* | *" --crate-name parse_check "* | *" --crate-name run_small "*)
    exec "$rustc" "$@" \
        -Cpasses=sancov-module \
        -Cllvm-args=-sanitizer-coverage-level=4 \
        -Cllvm-args=-sanitizer-coverage-inline-8bit-counters \
        -Cllvm-args=-sanitizer-coverage-pc-table \
        -Cllvm-args=-sanitizer-coverage-trace-compares ;;
*)
    exec "$rustc" "$@" ;;
esac
