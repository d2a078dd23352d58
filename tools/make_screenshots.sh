#!/usr/bin/env bash
# Re-takes every screenshot in docs/screenshots with the built app under a virtual display.
#   tools/make_screenshots.sh CORPUS [BUILD_DIR]
# CORPUS: a synthetic corpus (parley-cli synth ...) whose clips fill the library and the mix.
set -euo pipefail
corpus=${1:?usage: tools/make_screenshots.sh CORPUS [BUILD_DIR]}
build=${2:-build/release}
app="$build/app/gui/parley"
out=docs/screenshots
[ -x "$app" ] || { echo "no $app: build first (cmake --build --preset release)" >&2; exit 1; }
[ -f "$corpus/parley-corpus.json" ] || { echo "$corpus: not a synthetic corpus (no parley-corpus.json)" >&2; exit 1; }
shoot() {  # shoot NAME ARGS...
    local name=$1; shift
    xvfb-run -a -s "-screen 0 1600x1000x24" "$app" --no-recovery --screenshot "$out/$name.png" "$@"
    echo "wrote $out/$name.png"
}
mix=(--dataset "$corpus" --mix Speaker25_sentence17 --mix Speaker28_sentence18)
shoot main-window "${mix[@]}" --time 1.2
shoot main-motion "${mix[@]}" --view motion
shoot main-side-by-side --dataset "$corpus" --reference Speaker25_sentence17 --view side-by-side --time 1.2
for panel in library mixer inspector timeline export preferences corpus-generator; do
    shoot "$panel" "${mix[@]}" --panel "$panel"
done
# Live from the committed LibriVox recording, about two seconds in.
shoot live --live-file tests/data/speech/librivox-0930.wav
shoot training --train "$corpus" --preset tiny --epochs 3 --panel training --screenshot-delay 75  # past clip loading
