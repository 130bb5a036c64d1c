#!/usr/bin/env bash
# Configures build-fuzz/ (or $HEXABLE_FUZZ_BUILD_DIR) with clang++ 14 (or $HEXABLE_FUZZ_CXX) and
# -DHEXABLE_FUZZ=ON -- everything instrumented with ASan, UBSan and libFuzzer's coverage -- and
# builds the targets given: the fuzzers for scripts/fuzz.sh, the unit tests for
# scripts/sanitize.sh, from the same objects. Usage: scripts/build-sanitized.sh JOBS TARGET...
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
BUILD="${HEXABLE_FUZZ_BUILD_DIR:-$ROOT/build-fuzz}"
CXX_FUZZ="${HEXABLE_FUZZ_CXX:-clang++-14}"
[ $# -ge 2 ] || { echo "usage: scripts/build-sanitized.sh JOBS TARGET..." >&2; exit 2; }
jobs="$1"
shift
command -v "$CXX_FUZZ" >/dev/null ||
  { echo "build-sanitized: $CXX_FUZZ not found; scripts/install-deps.sh --fuzz installs clang 14" >&2; exit 1; }
launcher=()
command -v ccache >/dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
CXX="$CXX_FUZZ" cmake -S "$ROOT" -B "$BUILD" "${launcher[@]}" -DHEXABLE_FUZZ=ON -DHEXABLE_BENCH=OFF \
  -DCMAKE_BUILD_TYPE=RelWithDebInfo >/dev/null
targets=()
for t in "$@"; do targets+=(--target "$t"); done
cmake --build "$BUILD" -j "$jobs" "${targets[@]}"
