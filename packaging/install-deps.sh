#!/usr/bin/env bash
# Installs every Debian 12 package Parley needs to build, test and run.
# Idempotent: when everything is present it only checks and exits (no apt-get update).
#   packaging/install-deps.sh          everything (core, CLI, GUI, tests)
#   packaging/install-deps.sh --no-gui core + CLI + tests only (no Qt)
# clang-14 and libclang-rt-14-dev (libFuzzer, ASan, UBSan runtimes) build the fuzz and asan-ubsan presets;
# clang-format-14 and clang-tidy-14 run the lint step (tools/lint.sh).
set -euo pipefail

core_pkgs=(
  build-essential cmake ninja-build ccache pkg-config git
  libeigen3-dev libsndfile1-dev libsamplerate0-dev libopenmesh-dev libassimp-dev libglm-dev
  nlohmann-json3-dev libtinygltf-dev libespeak-ng-dev espeak-ng-data zlib1g-dev
  libpocketsphinx-dev pocketsphinx-en-us pocketsphinx-testdata flite1-dev
  festival festvox-kdlpc16k festvox-us-slt-hts
  libtorch-dev libgloo-dev libopenblas0-pthread
  libgtest-dev libgmock-dev libbenchmark-dev
  clang-14 libclang-rt-14-dev clang-format-14 clang-tidy-14
)
gui_pkgs=(
  qt6-base-dev qt6-base-dev-tools libqt6opengl6-dev libqt6openglwidgets6
  qt6-multimedia-dev qt6-charts-dev libgl-dev libgl1-mesa-dri
  xvfb xauth
  qt6-qpa-plugins
)
pkgs=("${core_pkgs[@]}")
if [[ "${1:-}" != "--no-gui" ]]; then pkgs+=("${gui_pkgs[@]}"); fi

missing=()
for p in "${pkgs[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done
if [[ ${#missing[@]} -eq 0 ]]; then
  echo "install-deps: all ${#pkgs[@]} packages present"
  exit 0
fi
echo "install-deps: installing ${missing[*]}"
SUDO=""
if [[ $(id -u) -ne 0 ]]; then SUDO="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
