#!/usr/bin/env bash
# Builds the unit and property tests, the hexable binary they run and the fuzz replays with
# AddressSanitizer and UndefinedBehaviorSanitizer (g++, -DHEXABLE_SANITIZE=ON, in build-asan/)
# and runs them: any report fails the run. docs/fuzzing.md, "Sanitizers".
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
BUILD="${HEXABLE_ASAN_BUILD_DIR:-$ROOT/build-asan}"
JOBS="$(nproc)"
FILTER="*"
BUILD_FIRST=1
usage() {
  cat <<'USAGE'
usage: scripts/sanitize.sh [--jobs J] [--filter GTEST_FILTER] [--no-build]

Configures build-asan/ (or $HEXABLE_ASAN_BUILD_DIR) with -DHEXABLE_SANITIZE=ON (ASan + UBSan,
every UBSan report fatal), builds hexable, hexable_tests and the fuzz replays with J jobs
(default: all cores), then runs hexable_tests (only GTEST_FILTER's tests with --filter) with
CI's rapidcheck seed and every fuzz replay over data/fuzz/. Exit status 0 when everything ran
clean, 1 on a sanitizer report or a failing test, 2 on a usage error.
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
if [ "$BUILD_FIRST" = 1 ]; then
  "$ROOT/scripts/install-deps.sh"
  launcher=()
  command -v ccache >/dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
  cmake -S "$ROOT" -B "$BUILD" "${launcher[@]}" -DHEXABLE_SANITIZE=ON -DHEXABLE_BENCH=OFF -DCMAKE_BUILD_TYPE=RelWithDebInfo \
        -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g" >/dev/null
  targets=(--target hexable --target hexable_tests)
  for r in "${replays[@]}"; do targets+=(--target "$r"); done
  cmake --build "$BUILD" -j "$JOBS" "${targets[@]}"
fi
[ -x "$BUILD/tests/hexable_tests" ] || { echo "sanitize: $BUILD/tests/hexable_tests is missing (run without --no-build)" >&2; exit 1; }

# halt_on_error: the first report ends the run with a failure; detect_leaks: leaks count too.
export ASAN_OPTIONS="halt_on_error=1:detect_leaks=1:abort_on_error=1"
export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1"
export RC_PARAMS="${RC_PARAMS:-seed=20261214 max_success=100}"
status=0
echo "sanitize: hexable_tests --gtest_filter='$FILTER' (RC_PARAMS=$RC_PARAMS)"
"$BUILD/tests/hexable_tests" --gtest_brief=1 --gtest_filter="$FILTER" || status=1
for r in "${replays[@]}"; do
  target="${r#replay_}"
  "$BUILD/fuzz/$r" "$ROOT/data/fuzz/$target" >/dev/null || { echo "sanitize: $r failed" >&2; status=1; }
done
[ "$status" = 0 ] && echo "sanitize: clean" || echo "sanitize: FAILED" >&2
exit $status
