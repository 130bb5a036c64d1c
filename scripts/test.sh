#!/usr/bin/env bash
# Runs every test: set up, build, then ctest (unit, property, claim and fuzz-replay tests).
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
BUILD="${HEXABLE_BUILD_DIR:-$ROOT/build}"
"$ROOT/scripts/build.sh" ctest_targets
cd "$BUILD"
exec ctest --output-on-failure -j "$(nproc)" "$@"
