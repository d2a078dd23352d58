#!/usr/bin/env bash
# From a fresh Debian 12 machine: installs what is missing, builds Parley (Release), and runs its
# main job on the embedded default — the procedural head spoken by the bundled default model —
# then opens the GUI on it when a display is available.
set -euo pipefail
cd "$(dirname "$0")/.."

packaging/install-deps.sh
export CCACHE_DIR="${CCACHE_DIR:-$HOME/.cache/ccache}"
export CCACHE_SLOPPINESS="${CCACHE_SLOPPINESS:-pch_defines,time_macros,include_file_mtime,include_file_ctime}"
# Paths relative to the checkout, so a clone in another folder reuses the cache.
export CCACHE_BASEDIR="${CCACHE_BASEDIR:-$PWD}"
cmake --preset release >/dev/null
cmake --build --preset release -j "$(nproc)"

cli=build/release/app/cli/parley-cli
out=build/release/quickstart
mkdir -p "$out"
"$cli" demo --out "$out"
if [[ -n "${DISPLAY:-}${WAYLAND_DISPLAY:-}" && -x build/release/app/gui/parley && -z "${CI:-}" ]]; then
  build/release/app/gui/parley
fi
