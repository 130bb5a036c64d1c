#!/usr/bin/env bash
# The main job: set up, build, then run every claim (`hexable verify`). Extra arguments go to verify.
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
BUILD="${HEXABLE_BUILD_DIR:-$ROOT/build}"
"$ROOT/scripts/build.sh" hexable >&2
exec "$BUILD/hexable" verify "$@"
