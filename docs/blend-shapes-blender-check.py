# Checks a Parley blend-shape .glb or .gltf in Blender (by hand, not in CI):
#   blender -b --python docs/blend-shapes-blender-check.py -- face.glb face.npy
# where face.npy is the same clip exported as a vertex cache (parley-cli animate --out face.npy).
# Prints the shape keys and the action, then compares the evaluated mesh at a few frames with the
# cache. Written for Debian 12's Blender 3.4.
import json
import struct
import sys

import bpy

try:
    import numpy
    numpy.bool = bool  # the 3.4 glTF importer uses an alias that Debian's numpy 1.24 removed
except ImportError:
    pass

glb, npy = sys.argv[sys.argv.index("--") + 1:sys.argv.index("--") + 3]
bpy.ops.wm.read_factory_settings(use_empty=True)
bpy.context.scene.render.fps = 30  # the importer keys the animation in scene frames
bpy.ops.import_scene.gltf(filepath=glb)
obj = [o for o in bpy.context.scene.objects if o.type == 'MESH'][0]
keys = obj.data.shape_keys.key_blocks
action = obj.data.shape_keys.animation_data.action
print("shape keys:", len(keys) - 1, [k.name for k in keys[1:6]], "...")
print("action:", action.name, len(action.fcurves), "curves, frames", tuple(action.frame_range))
# Blender 3.4's importer widens each key's slider range from the first frame only (coords[1:2]
# in gltf2_blender_animation_weight.py), which clamps later values: widen to Parley's [-1, 1].
for kb in keys[1:]:
    kb.slider_min, kb.slider_max = -1.0, 1.0

# Map Blender's vertices to the file's (the importer reorders them) through the rest positions.
data = open(glb, "rb").read()
if glb.endswith(".gltf"):  # text, with the buffer embedded as a base64 data URI
    import base64
    gltf = json.loads(data)
    data = base64.b64decode(gltf["buffers"][0]["uri"].split(",", 1)[1])
    bin_start = 0
else:
    json_len = struct.unpack_from("<I", data, 12)[0]
    gltf = json.loads(data[20:20 + json_len])
    bin_start = 20 + json_len + 8
acc = gltf["accessors"][gltf["meshes"][0]["primitives"][0]["attributes"]["POSITION"]]
view = gltf["bufferViews"][acc["bufferView"]]
n = acc["count"]
rest = struct.unpack_from("<%df" % (3 * n), data, bin_start + view.get("byteOffset", 0))
index, shared = {}, set()
for i in range(n):
    k = (round(rest[3 * i], 6), round(-rest[3 * i + 2], 6), round(rest[3 * i + 1], 6))  # glTF Y-up -> Blender Z-up
    if k in index:
        shared.add(k)
    index[k] = i
for k in shared:
    index[k] = -1  # coincident rest positions (closed lips) cannot be told apart
mapping = [index.get((round(v.co.x, 6), round(v.co.y, 6), round(v.co.z, 6)), -1) for v in keys[0].data]

cache = open(npy, "rb").read()
header = struct.unpack("<H", cache[8:10])[0]
frames = cache[10 + header:]
for frame in (0, 40, 90):  # glTF time 0 is frame 0
    bpy.context.scene.frame_set(frame)
    ev = obj.evaluated_get(bpy.context.evaluated_depsgraph_get())
    mesh = ev.to_mesh()
    err = 0.0
    for v, i in enumerate(mapping):
        if i < 0:
            continue
        x, y, z = struct.unpack_from("<fff", frames, frame * n * 12 + 12 * i)
        co = mesh.vertices[v].co
        err = max(err, abs(co.x - x), abs(co.y + z), abs(co.z - y))
    print("frame %d: max |Blender - cache| = %.3g over %d vertices" % (frame, err, sum(1 for i in mapping if i >= 0)))
    ev.to_mesh_clear()
