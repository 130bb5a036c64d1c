#!/usr/bin/env bash
# Installs dependencies, configures and builds hexable into build/ (or $HEXABLE_BUILD_DIR).
# Arguments are the targets to build (default: all, benchmarks included); verify.sh and
# test.sh build only what they run, which saves most of a first build (docs/performance.md).
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
BUILD="${HEXABLE_BUILD_DIR:-$ROOT/build}"
"$ROOT/scripts/install-deps.sh"
cmake -S "$ROOT" -B "$BUILD" -DCMAKE_BUILD_TYPE=Release >/dev/null
targets=()
for t in "$@"; do targets+=(--target "$t"); done
cmake --build "$BUILD" -j "$(nproc)" "${targets[@]}"
