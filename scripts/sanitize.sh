#!/usr/bin/env bash
# Runs the unit and property tests and the fuzz replays built with AddressSanitizer and
# UndefinedBehaviorSanitizer (the clang build of scripts/build-sanitized.sh, shared with the
# fuzzers): any report fails the run. docs/fuzzing.md, "Sanitizers".
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
BUILD="${HEXABLE_FUZZ_BUILD_DIR:-$ROOT/build-fuzz}"
JOBS="$(nproc)"
FILTER="*"
BUILD_FIRST=1
usage() {
  cat <<'USAGE'
usage: scripts/sanitize.sh [--jobs J] [--filter GTEST_FILTER] [--no-build]

Builds hexable, hexable_tests and the fuzz replays in build-fuzz/ (or $HEXABLE_FUZZ_BUILD_DIR)
with clang 14, ASan and UBSan (every report fatal; scripts/build-sanitized.sh) with J jobs
(default: all cores), then runs hexable_tests (only GTEST_FILTER's tests with --filter) with
CI's rapidcheck seed, and every fuzz replay over data/fuzz/. Exit status 0 when everything ran
clean, 1 on a sanitizer report or a failing test, 2 on a usage error. Needs
scripts/install-deps.sh --fuzz.
USAGE
}
while [ $# -gt 0 ]; do
  case "$1" in
    -h|--help) usage; exit 0 ;;
    --jobs) [ $# -ge 2 ] && [[ "$2" =~ ^[1-9][0-9]*$ ]] || { echo "sanitize: --jobs needs a positive integer" >&2; exit 2; }
            JOBS="$2"; shift ;;
    --filter) [ $# -ge 2 ] || { echo "sanitize: --filter needs a GoogleTest filter" >&2; exit 2; }
              FILTER="$2"; shift ;;
    --no-build) BUILD_FIRST=0 ;;
    *) echo "sanitize: unknown argument '$1' (see --help)" >&2; exit 2 ;;
  esac
  shift
done

replays=()
for d in "$ROOT"/data/fuzz/*/; do replays+=("replay_$(basename "$d")"); done
[ "$BUILD_FIRST" = 0 ] || "$ROOT/scripts/build-sanitized.sh" "$JOBS" hexable hexable_tests "${replays[@]}"
[ -x "$BUILD/tests/hexable_tests" ] || { echo "sanitize: $BUILD/tests/hexable_tests is missing (run without --no-build)" >&2; exit 1; }

# halt_on_error: the first report ends the run with a failure; detect_leaks: leaks count too.
export ASAN_OPTIONS="halt_on_error=1:detect_leaks=1:abort_on_error=1"
export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1"
export RC_PARAMS="${RC_PARAMS:-seed=20261214 max_success=100}"
status=0
echo "sanitize: hexable_tests --gtest_filter='$FILTER' (RC_PARAMS=$RC_PARAMS)"
"$BUILD/tests/hexable_tests" --gtest_brief=1 --gtest_filter="$FILTER" || status=1
for r in "${replays[@]}"; do
  "$BUILD/fuzz/$r" "$ROOT/data/fuzz/${r#replay_}" >/dev/null || { echo "sanitize: $r failed" >&2; status=1; }
done
[ "$status" = 0 ] && echo "sanitize: clean" || echo "sanitize: FAILED" >&2
exit $status
