#!/usr/bin/env bash
# Regenerates docs/aligned_hexme.md: on every HexMe mesh of $HEXABLE_HEXME_DIR, `hexable smooth MESH --json`
# (the generated feature-aligned field) and `hexable repair MESH --aligned --json` with and
# without step (0) (`--no-tighten`). Long (the repairs): run once, with nice.
# Usage: scripts/aligned-hexme.sh [BUILD_DIR [JOBS]] > docs/aligned_hexme.md
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
BUILD="${1:-$ROOT/build}"
JOBS="${2:-$(nproc)}"
# The full HexMe set (data/hexme/ has only the tests' meshes): a folder of HexMe .vtk meshes,
# e.g. out/meshes of the workflow run on a HexMe checkout (workflow/README.md).
MESHES="${HEXABLE_HEXME_DIR:-}"
[ -d "$MESHES" ] || { echo "aligned-hexme: set HEXABLE_HEXME_DIR to a folder of HexMe meshes ('$MESHES' is none)" >&2; exit 1; }
TMP="$(mktemp -d)"
trap 'rm -rf "$TMP"' EXIT
for kind in smooth repair norepair; do mkdir -p "$TMP/$kind"; done
ls "$MESHES"/*.vtk | xargs -P "$JOBS" -I{} sh -c '
  b=$(basename "$1" .vtk)
  OMP_NUM_THREADS=1 "$0" smooth "$1" --json --quiet > "$2/smooth/$b.json" 2>"$2/smooth/$b.err" || true
  OMP_NUM_THREADS=1 "$0" repair "$1" --aligned --json --quiet > "$2/repair/$b.json" 2>"$2/repair/$b.err" || true
  OMP_NUM_THREADS=1 "$0" repair "$1" --aligned --no-tighten --json --quiet > "$2/norepair/$b.json" 2>"$2/norepair/$b.err" || true
' "$BUILD/hexable" {} "$TMP"
python3 "$ROOT/scripts/aligned_hexme_table.py" "$TMP"
