#!/usr/bin/env bash
# Runs Parley's whole test suite from a clean checkout on Debian 12:
# installs what is missing, builds both ways (with the GUI, and core + CLI without Qt),
# and runs every test; GL tests run under xvfb-run.
set -euo pipefail
cd "$(dirname "$0")/.."

packaging/install-deps.sh
export CCACHE_DIR="${CCACHE_DIR:-$HOME/.cache/ccache}"
export CCACHE_MAXSIZE="${CCACHE_MAXSIZE:-5G}"
export CCACHE_SLOPPINESS="${CCACHE_SLOPPINESS:-pch_defines,time_macros,include_file_mtime,include_file_ctime}"
# Paths relative to the checkout, so a clone in another folder reuses the cache.
export CCACHE_BASEDIR="${CCACHE_BASEDIR:-$PWD}"
jobs=$(nproc)

# The release build makes the GUI, the CLI and the GUI suites only (target parley-gui-tests): the
# core suites are compiled once, in the core build below, where they run.
echo "== build: release (core, CLI, GUI, GUI tests)"
cmake --preset release >/dev/null
cmake --build --preset release -j "$jobs" --target parley-gui-tests

echo "== build: core (no Qt)"
cmake --preset core >/dev/null
cmake --build --preset core -j "$jobs"

# Every test runs once: the core suites in the build without Qt (which proves they need none),
# the widget and GL suites in the full build.
echo "== tests: core build (no Qt): base, render/synth, model, hubert, cli"
ctest --preset core

echo "== tests: release build: widgets, GL"
if command -v xvfb-run >/dev/null; then
  xvfb-run -a -s "-screen 0 1280x1024x24" ctest --preset release -L 'widgets|gl'
else
  ctest --preset release -L widgets
fi

# Every parser's libFuzzer target, built with ASan + UBSan and run briefly on its seed corpus: a
# smoke test that each still starts and survives a few hundred thousand mutated inputs. Longer
# runs: tests/fuzz/README.md. FUZZ_SECONDS=0 skips the step.
fuzz_seconds="${FUZZ_SECONDS:-10}"
if [[ "$fuzz_seconds" != 0 ]]; then
  echo "== fuzz: every parser for ${fuzz_seconds} s"
  # A fixed seed: CI replays the same mutations, so it fails on a regression, not on the luck of
  # a new input; exploring is for longer runs by hand (they take a fresh seed).
  FUZZ_SEED="${FUZZ_SEED:-1}" FUZZ_JOBS="$jobs" tests/fuzz/run-fuzzers.sh "$fuzz_seconds"
fi

# Formatting of every tracked C++ file (.clang-format) and clang-tidy (.clang-tidy) on the
# Qt-free, torch-free core areas, from the core build's compile_commands.json; about 3 minutes
# on two cores. LINT=0 skips the step.
if [[ "${LINT:-1}" != 0 ]]; then
  tools/lint.sh build/core
fi
