#!/usr/bin/env bash
# Runs the property tests and the sampling claims with fresh random seeds (CI uses fixed ones).
# Prints the seeds first: a failure reproduces with RC_PARAMS="seed=<rc>" or --seed <claims>.
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
BUILD="${HEXABLE_BUILD_DIR:-$ROOT/build}"
[ "${1:-}" = "--no-build" ] || "$ROOT/scripts/build.sh" hexable hexable_tests >&2
RC_SEED=$(od -An -N4 -tu4 /dev/urandom | tr -d ' ')
CLAIM_SEED=$(od -An -N4 -tu4 /dev/urandom | tr -d ' ')
echo "fresh seeds: rapidcheck seed=$RC_SEED, claims --seed $CLAIM_SEED"
status=0
RC_PARAMS="seed=$RC_SEED max_success=300" "$BUILD/tests/hexable_tests" --gtest_brief=1 || status=1
"$BUILD/hexable" verify --quiet --seed "$CLAIM_SEED" || status=1
echo "fresh seeds: rapidcheck seed=$RC_SEED, claims --seed $CLAIM_SEED"
exit $status
