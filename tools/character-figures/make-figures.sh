#!/usr/bin/env bash
# Regenerates docs/character/*.png: a foreign character made in Blender from another synthetic
# speaker's head, its landmarks (five placed, the rest guessed), the fit and the character talking.
# Needs blender, python3-numpy (Blender's glTF exporter) and imagemagick; run after a release build.
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
cli=$root/build/release/app/cli/parley-cli
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"
"$cli" synth --out corpus --speakers 2 --sentences 1 --seed 5 --quiet >/dev/null
"$cli" character landmarks --out template.json >/dev/null
# Speaker02's own positions of the template's landmark vertices (same topology).
python3 - <<'PY'
import json, math
lm = json.load(open("template.json"))
verts = [list(map(float, l.split()[1:4])) for l in open("corpus/templates/Speaker02.obj") if l.startswith("v ")]
for l in lm["landmarks"]:
    l["position"] = verts[l["vertex"]]
json.dump(lm, open("speaker02.json", "w"))
# The five a user places, in the GLB's frame: Blender's OBJ import (x, -z, y), x100, turned 30
# degrees about its up axis, moved by (20, -10, 150); glTF's export (x, z, -y).
c, s = math.cos(math.radians(30)), math.sin(math.radians(30))
def gltf(p):
    b = (p[0] * 100, -p[2] * 100, p[1] * 100)
    r = (c * b[0] - s * b[1] + 20, s * b[0] + c * b[1] - 10, b[2] + 150)
    return [r[0], r[2], -r[1]]
seeds = {"eye_left", "eye_right", "nose_tip", "mouth_corner_left", "mouth_corner_right"}
json.dump({"landmarks": [{"name": l["name"], "position": gltf(l["position"])} for l in lm["landmarks"] if l["name"] in seeds]},
          open("five.json", "w"))
PY
blender -b --python "$root/tools/character-figures/make_character.py" -- corpus/templates/Speaker02.obj speaker02.json \
    character.glb character.fbx >/dev/null
"$cli" character guess --target character.glb --landmarks five.json --out all.json --picture guess.png >/dev/null
"$cli" character fit --target character.glb --landmarks all.json --out character.parleychar --picture fit.png --quiet
"$cli" animate --audio "$root/resources/samples/hello.wav" --character character.parleychar --out talk.pc2 >/dev/null
for f in 0 30 45 60 75 100; do
    "$cli" render --character character.parleychar --sequence talk.pc2 --frame $f --size 260x300 --out "talk_$f.png" >/dev/null
done
"$cli" render --template character.glb --size 360x400 --out before.png >/dev/null
mkdir -p "$root/docs/character"
convert before.png \( guess.png -resize 360x400 \) +append "$root/docs/character/1-imported-and-landmarks.png"
convert fit.png -resize 1080x405 "$root/docs/character/2-fit.png"
convert talk_0.png talk_30.png talk_45.png talk_60.png talk_75.png talk_100.png +append "$root/docs/character/3-talking.png"
echo "wrote $root/docs/character/*.png"
