#!/usr/bin/env bash
# Fuzzes the libFuzzer targets of fuzz/ (docs/fuzzing.md): builds them with clang++ 14 and
# -fsanitize=fuzzer,address,undefined in build-fuzz/, runs each on data/fuzz/<target>/, merges
# the new coverage back minimised and saves every crash as data/fuzz/<target>/regress-<hash>,
# which the corpus replay test (ctest fuzz_replay.<target>) then runs.
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
BUILD="${HEXABLE_FUZZ_BUILD_DIR:-$ROOT/build-fuzz}"
SECONDS_EACH=60
JOBS=1
MAX_FILES=40
MAX_BYTES=4096
MAX_LEN=8192  # inputs the fuzzers try; the corpus keeps those of at most MAX_BYTES
BUILD_FIRST=1
REPORT=""
TOTALS=""
usage() {
  cat <<'USAGE'
usage: scripts/fuzz.sh TARGET... | all [--seconds N] [--jobs J] [--max-files K] [--report FILE] [--totals FILE] [--no-build]

TARGET is a file name of fuzz/ without .cpp (classify_link, closest_element, gmsh_msh,
graph_json, hex_mesh, libscof, medit, ovm, qtn, repair_field, tet_mesh, vtk_legacy, vtk_xml);
`all` is every one.
For each target, one after the other:
  1. build fuzz_TARGET in build-fuzz/ (or $HEXABLE_FUZZ_BUILD_DIR) with clang++-14 (or
     $HEXABLE_FUZZ_CXX), -DHEXABLE_FUZZ=ON: -fsanitize=fuzzer,address,undefined
     (scripts/build-sanitized.sh);
  2. run it for N seconds (default 60) of wall time in J parallel processes (default 1),
     starting from data/fuzz/TARGET/; after a crash it restarts for the time left (at most 5
     crashes per target);
  3. merge what it found (libFuzzer -merge=1, smallest inputs first) into the corpus: the
     hand-made seeds and regress-* files stay, the files it found are named cov-<hash>, of at
     most 4096 bytes, up to K files in all (default 40; at least 10 cov-* files), and
     redundant cov-* files go;
  4. save every crash, leak, timeout or out-of-memory input as data/fuzz/TARGET/regress-<hash>.
It prints per target: seconds, CPU seconds, executions, coverage (libFuzzer cov: and ft:),
corpus files added and crashes; --report FILE appends the same as a Markdown table row;
--totals FILE (a tab-separated table: target, wall s, CPU s, executions, cov, ft, crashes; e.g.
docs/fuzz-totals.tsv) adds the run to the target's row: the seconds, executions and crashes
summed over all runs, cov and ft the largest any run reached.
Exit status 0 when no target crashed, 1 when one did (or the build failed), 2 on a usage
error. Run it under `nice -n 19` on a shared machine. Needs scripts/install-deps.sh --fuzz.
USAGE
}
positive() { [[ "$2" =~ ^[1-9][0-9]*$ ]] || { echo "fuzz: $1 needs a positive integer, not '$2'" >&2; exit 2; }; }

targets=()
known=()
for src in "$ROOT"/fuzz/*.cpp; do
  name="$(basename "$src" .cpp)"
  [ "$name" = replay_main ] || known+=("$name")
done
while [ $# -gt 0 ]; do
  case "$1" in
    -h|--help) usage; exit 0 ;;
    --seconds) [ $# -ge 2 ] || { echo "fuzz: --seconds needs a value" >&2; exit 2; }; positive --seconds "$2"; SECONDS_EACH="$2"; shift ;;
    --jobs) [ $# -ge 2 ] || { echo "fuzz: --jobs needs a value" >&2; exit 2; }; positive --jobs "$2"; JOBS="$2"; shift ;;
    --max-files) [ $# -ge 2 ] || { echo "fuzz: --max-files needs a value" >&2; exit 2; }; positive --max-files "$2"; MAX_FILES="$2"; shift ;;
    --report) [ $# -ge 2 ] || { echo "fuzz: --report needs a file" >&2; exit 2; }; REPORT="$2"; shift ;;
    --totals) [ $# -ge 2 ] || { echo "fuzz: --totals needs a file" >&2; exit 2; }; TOTALS="$2"; shift ;;
    --no-build) BUILD_FIRST=0 ;;
    all) targets+=("${known[@]}") ;;
    -*) echo "fuzz: unknown option '$1' (see --help)" >&2; exit 2 ;;
    *) [[ " ${known[*]} " == *" $1 "* ]] || { echo "fuzz: unknown target '$1'; targets: all ${known[*]}" >&2; exit 2; }
       targets+=("$1") ;;
  esac
  shift
done
[ ${#targets[@]} -gt 0 ] || { echo "fuzz: name a target or 'all' (see --help)" >&2; exit 2; }

if [ "$BUILD_FIRST" = 1 ]; then
  build_targets=()
  for t in "${targets[@]}"; do build_targets+=("fuzz_$t"); done
  "$ROOT/scripts/build-sanitized.sh" "$JOBS" "${build_targets[@]}"
fi

WORK="$(mktemp -d "${TMPDIR:-/tmp}/hexable-fuzz.XXXXXX")"
trap 'rm -rf "$WORK"' EXIT
export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1"
export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1"

# One fuzzing process: restarts after a crash for the time left. Its logs go to $dir/log.*.
fuzz_loop() {
  local bin="$1" corpus="$2" dir="$3" worker="$4"
  local end=$(( $(date +%s) + SECONDS_EACH )) run=0
  while [ "$run" -lt 5 ]; do
    local left=$(( end - $(date +%s) ))
    [ "$left" -gt 0 ] || break
    run=$((run + 1))
    "$bin" -max_total_time="$left" -timeout=25 -rss_limit_mb=2048 -max_len="$MAX_LEN" -print_final_stats=1 \
      -artifact_prefix="$dir/artifacts/" "$dir/new" "$corpus" >"$dir/log.$worker.$run" 2>&1 && break
  done
}

# Adds one run to the target's row of the totals file (under a lock: campaigns may run in parallel).
add_totals() {
  local file="$1"
  shift
  (
    flock 9
    [ -s "$file" ] || printf '# target\twall_s\tcpu_s\texecutions\tcov\tft\tcrashes\n' >"$file"
    awk -F'\t' -v OFS='\t' -v t="$1" -v w="$2" -v c="$3" -v e="$4" -v cov="$5" -v ft="$6" -v k="$7" '
      $1 == t { $2 += w; $3 += c; $4 += e; if (cov > $5) $5 = cov; if (ft > $6) $6 = ft; $7 += k; done = 1 }
      { print }
      END { if (!done) print t, w, c, e, cov, ft, k }' "$file" >"$file.tmp"
    mv "$file.tmp" "$file"
  ) 9>>"${TMPDIR:-/tmp}/hexable-fuzz-totals.lock"
}

status=0
for t in "${targets[@]}"; do
  bin="$BUILD/fuzz/fuzz_$t"
  corpus="$ROOT/data/fuzz/$t"
  [ -x "$bin" ] || { echo "fuzz: $bin is missing (run without --no-build)" >&2; exit 1; }
  dir="$WORK/$t"
  mkdir -p "$dir/new" "$dir/artifacts" "$dir/seeds" "$dir/old"
  cpu_before="$(awk '{print $14 + $15 + $16 + $17}' /proc/$$/stat)"
  for w in $(seq "$JOBS"); do fuzz_loop "$bin" "$corpus" "$dir" "$w" & done
  wait
  cpu_after="$(awk '{print $14 + $15 + $16 + $17}' /proc/$$/stat)"
  cpu=$(( (cpu_after - cpu_before) / $(getconf CLK_TCK) ))
  execs="$(cat "$dir"/log.* | sed -n 's/^stat::number_of_executed_units: *//p' | awk '{s += $1} END {print s + 0}')"
  cov="$(cat "$dir"/log.* | sed -n 's/.* cov: \([0-9]*\) ft: \([0-9]*\).*/\1 \2/p' | sort -n | tail -1)"
  cov="${cov:-0 0}"

  crashes=0
  for a in "$dir"/artifacts/*; do
    [ -f "$a" ] || continue
    kind="$(basename "$a" | cut -d- -f1)"
    [ "$kind" = slow ] && continue
    hash="$(sha1sum "$a" | cut -c1-12)"
    crashes=$((crashes + 1))
    if [ ! -e "$corpus/regress-$hash" ]; then
      cp "$a" "$corpus/regress-$hash"
      echo "fuzz: $t: $kind saved as data/fuzz/$t/regress-$hash (reproduce: $bin $corpus/regress-$hash)" >&2
    fi
  done
  [ "$crashes" -eq 0 ] || status=1

  # Merge: the files that are not cov-* (seeds, regress-*) stay; the cov-* files and the new
  # inputs compete for what adds coverage to them, smallest first.
  find "$corpus" -maxdepth 1 -type f ! -name 'cov-*' -exec cp {} "$dir/seeds/" \;
  find "$corpus" -maxdepth 1 -type f -name 'cov-*' -exec cp {} "$dir/old/" \;
  ls "$dir/seeds" >"$dir/seed-names"
  if ! "$bin" -merge=1 -max_len="$MAX_LEN" -timeout=25 -rss_limit_mb=2048 "$dir/seeds" "$dir/old" "$dir/new" \
       >"$dir/merge.log" 2>&1; then
    echo "fuzz: $t: merge failed, corpus left as it was: $(tail -1 "$dir/merge.log")" >&2
    status=1
    continue
  fi
  room=$(( MAX_FILES - $(wc -l <"$dir/seed-names") ))
  [ "$room" -ge 10 ] || room=10
  find "$corpus" -maxdepth 1 -type f -name 'cov-*' -delete
  added=0
  while IFS= read -r f; do
    [ "$added" -lt "$room" ] || break
    cp "$f" "$corpus/cov-$(basename "$f" | cut -c1-12)"
    added=$((added + 1))
  done < <(find "$dir/seeds" -maxdepth 1 -type f -size -$((MAX_BYTES + 1))c -printf '%s %f\n' | sort -n |
           while read -r _ name; do grep -qxF "$name" "$dir/seed-names" || echo "$dir/seeds/$name"; done)
  line="| \`$t\` | $SECONDS_EACH | $cpu | $execs | ${cov% *} | ${cov#* } | $added | $crashes |"
  echo "fuzz: $t: ${SECONDS_EACH} s, ${cpu} CPU s, $execs executions, cov: ${cov% *} ft: ${cov#* }, $added corpus files, $crashes crashes"
  [ -z "$REPORT" ] || echo "$line" >>"$REPORT"
  [ -z "$TOTALS" ] || add_totals "$TOTALS" "$t" "$SECONDS_EACH" "$cpu" "$execs" "${cov% *}" "${cov#* }" "$crashes"
done
exit $status
