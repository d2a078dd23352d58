#!/usr/bin/env bash
# Parley's lint step (CI runs it from packaging/run-tests.sh):
#   1. format: every tracked .h/.cpp as .clang-format lays it out (clang-format-14 --dry-run --Werror);
#   2. tidy: clang-tidy-14 with .clang-tidy on a bounded set of translation units, read from a
#      build folder's compile_commands.json (the core preset exports one).
# The tidy set is the Qt-free, torch-free core areas render, synth, character, speech and the
# render tests: cheap to parse, so it stays within a few minutes on two cores. Files that include
# torch or Qt take 10-30 s each to parse and are left out; add an area to TIDY_DIRS to widen it.
#   tools/lint.sh [--format-only | --tidy-only] [BUILD_DIR]     (BUILD_DIR default: build/core)
# Reformat after a failed format check: git ls-files '*.h' '*.cpp' | xargs clang-format-14 -i
set -euo pipefail
cd "$(dirname "$0")/.."

mode=all
if [[ "${1:-}" == --format-only || "${1:-}" == --tidy-only ]]; then mode=${1#--}; mode=${mode%-only}; shift; fi
build=${1:-build/core}
jobs=$(nproc)
TIDY_DIRS=(core/src/render core/src/synth core/src/character core/src/speech tests/render)
status=0

if [[ $mode != tidy ]]; then
  echo "== lint: clang-format (every tracked C++ file)"
  start=$SECONDS
  log=$(mktemp)
  if git ls-files -z '*.h' '*.cpp' | xargs -0 -n 50 -P "$jobs" clang-format-14 --dry-run --Werror 2>"$log"; then
    echo "format: clean ($((SECONDS - start)) s)"
  else
    # One line per file (violations counted), not clang-format's excerpt of every one.
    grep -E '^[^ ].*: error: code should be clang-formatted' "$log" | cut -d: -f1 | sort | uniq -c |
      awk '{ print "  " $2 " (" $1 " places)" }'
    echo "format: $(grep -c 'code should be clang-formatted' "$log") places in the files above differ from .clang-format; reformat with"
    echo "  git ls-files '*.h' '*.cpp' | xargs clang-format-14 -i"
    status=1
  fi
  rm -f "$log"
fi

if [[ $mode != format ]]; then
  echo "== lint: clang-tidy (${TIDY_DIRS[*]})"
  if [[ ! -f "$build/compile_commands.json" ]]; then
    echo "tidy: $build/compile_commands.json missing; configure first (cmake --preset core)" >&2
    exit 2
  fi
  start=$SECONDS
  # Only sources the build compiles (the database lists them, with their flags).
  mapfile -t units < <(python3 - "$build/compile_commands.json" "$PWD" "${TIDY_DIRS[@]}" <<'PY'
import json, os, sys
db, root, dirs = sys.argv[1], sys.argv[2], sys.argv[3:]
files = sorted({os.path.relpath(e["file"], root) for e in json.load(open(db))})
print("\n".join(f for f in files if os.path.dirname(f) in dirs))
PY
)
  log=$(mktemp)
  # clang-tidy prints "N warnings generated." for the (filtered-out) system headers; drop that.
  if printf '%s\n' "${units[@]}" | xargs -n 1 -P "$jobs" clang-tidy-14 -p "$build" --quiet >"$log" 2>&1; then tidy_ok=1; else tidy_ok=0; fi
  grep -v -E '^[0-9]+ warnings? (and [0-9]+ errors? )?generated\.$|^Suppressed [0-9]+ warnings|^Use -header-filter' "$log" || true
  rm -f "$log"
  if [[ $tidy_ok == 1 ]]; then
    echo "tidy: ${#units[@]} files clean ($((SECONDS - start)) s)"
  else
    echo "tidy: findings above (${#units[@]} files, $((SECONDS - start)) s)"
    status=1
  fi
fi
exit $status
