#!/usr/bin/env bash
# Lints and tests the optional `highs` cargo feature (src/assign/highs.rs: the assignment's
# MILP handed to HiGHS through the `highs` crate), which CI does not build: HiGHS is C++
# compiled from source by highs-sys (~7 minutes on 2 cores), and CI checks coplan's optima
# against HiGHS through highspy instead (scripts/peers/assign.py). Run this when the feature's
# code or the `highs`/`highs-sys` versions change. Needs cmake, a C++ compiler and libclang:
# installed from Debian's packages when missing (as root).
# Usage: bash scripts/check_highs_feature.sh
set -euo pipefail
cd "$(dirname "$0")/.."
missing=()
command -v cmake >/dev/null 2>&1 || missing+=(cmake)
command -v c++ >/dev/null 2>&1 || missing+=(g++)
command -v clang >/dev/null 2>&1 || missing+=(clang)
compgen -G "/usr/lib/llvm-*/lib/libclang.so" >/dev/null || missing+=(libclang-dev)
if [ "${#missing[@]}" -gt 0 ]; then
  if [ "$(id -u)" -ne 0 ]; then
    echo "missing ${missing[*]}: install them with 'apt-get install ${missing[*]}'" >&2
    exit 1
  fi
  apt-get update -qq
  DEBIAN_FRONTEND=noninteractive apt-get install -y -qq "${missing[@]}" >/dev/null
fi
# The test profile, so that the HiGHS library the lint builds serves the tests too.
cargo clippy --locked --profile test --all-targets --features highs -- -D warnings
cargo test --locked --features highs --test it -- assign:: cli::
echo "highs feature: clippy clean, assignment and CLI tests against HiGHS pass"
