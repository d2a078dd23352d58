#!/usr/bin/env bash
# Builds the fuzz preset and runs every libFuzzer target for SECONDS each, one after another,
# each on a scratch copy of its seed corpus (the committed corpora are never grown by a run).
# Prints one line per target: executions, seconds, and OK or what it found; exits 1 if any found
# something. Crashing inputs are kept in build/fuzz/artifacts/.
#   tests/fuzz/run-fuzzers.sh 15                  every target, 15 s each (the CI step)
#   FUZZ_TARGETS="npy-fuzz pc2-fuzz" tests/fuzz/run-fuzzers.sh 600
#   FUZZ_JOBS=1 (build parallelism, default nproc), FUZZ_NICE=10 (nice level of builds and runs),
#   FUZZ_SCRATCH=DIR (where corpora and inputs go; default /dev/shm when writable),
#   FUZZ_SEED=N (libFuzzer's seed: the same mutations each run; default a fresh one per run),
#   FUZZ_CORPUS_DIR=DIR (a long campaign: each target's corpus lives in DIR/<target>, seeded from
#   the build's on first use and grown by every run, so runs continue where the last one stopped;
#   on tmpfs for speed, e.g. /dev/shm/parley-fuzz; executions add up over the runs)
set -euo pipefail
cd "$(dirname "$0")/../.."

seconds="${1:?usage: tests/fuzz/run-fuzzers.sh SECONDS}"
build=build/fuzz
nice_cmd=(nice -n "${FUZZ_NICE:-0}")

"${nice_cmd[@]}" cmake --preset fuzz >/dev/null
"${nice_cmd[@]}" cmake --build --preset fuzz -j "${FUZZ_JOBS:-$(nproc)}"

targets="${FUZZ_TARGETS:-$(cat "$build/fuzz-targets.txt")}"
# Most targets write each input to a file: on tmpfs that is ~15x faster than on disk.
scratch_root="${FUZZ_SCRATCH:-${TMPDIR:-/tmp}}"
if [[ -z "${FUZZ_SCRATCH:-}" && -d /dev/shm && -w /dev/shm ]]; then scratch_root=/dev/shm; fi
scratch=$(mktemp -d "$scratch_root/parley-fuzz-run.XXXXXX")
trap 'rm -rf "$scratch"' EXIT
artifacts="$PWD/$build/artifacts"
mkdir -p "$artifacts"

failed=0
printf '%-22s %14s %8s  %s\n' target executions seconds result
for target in $targets; do
  work="$scratch/$target"
  mkdir -p "$work/tmp"
  if [[ -n "${FUZZ_CORPUS_DIR:-}" ]]; then
    mkdir -p "$FUZZ_CORPUS_DIR"
    [[ -d "$FUZZ_CORPUS_DIR/$target" ]] || cp -r "$build/corpus/$target" "$FUZZ_CORPUS_DIR/$target"
    ln -s "$(cd "$FUZZ_CORPUS_DIR/$target" && pwd)" "$work/corpus"
  else
    cp -r "$build/corpus/$target" "$work/corpus"
  fi
  start=$(date +%s)
  status=0
  # TMPDIR: the target's per-process input files live in the scratch folder too.
  TMPDIR="$work/tmp" "${nice_cmd[@]}" "$build/$target" -max_total_time="$seconds" -rss_limit_mb=2048 -timeout=10 ${FUZZ_SEED:+-seed="$FUZZ_SEED"} \
    -print_final_stats=1 -artifact_prefix="$artifacts/$target-" "$work/corpus" >"$work/log" 2>&1 || status=$?
  elapsed=$(( $(date +%s) - start ))
  executions=$(sed -n 's/^stat::number_of_executed_units: *//p' "$work/log" | tail -n 1)
  if [[ $status -eq 0 ]]; then
    result=OK
  else
    failed=1
    finding=$(grep -m 1 -oE 'ERROR: (AddressSanitizer|LeakSanitizer|libFuzzer): [a-z -]+|runtime error: .*|invariant broken: .*|does not name the file' "$work/log" || true)
    result="FAILED (exit $status${finding:+: $finding})"
    cp "$work/log" "$artifacts/$target.log"
  fi
  printf '%-22s %14s %8s  %s\n' "$target" "${executions:-?}" "$elapsed" "$result"
done
if [[ $failed -ne 0 ]]; then
  echo "run-fuzzers: findings above; logs and inputs in $artifacts/" >&2
  exit 1
fi
