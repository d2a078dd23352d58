# Renders one frame of a Parley blend-shape .glb/.gltf with Cycles on the CPU (no GPU needed):
#   blender -b --python docs/blend-shapes-blender-render.py -- face.glb frame40.png 40
# A front camera, a key and a fill light; the shape keys' slider range widened as the check does.
import math
import sys

import bpy
try:
    import numpy; numpy.bool = bool
except ImportError:
    pass
path, out, frame = sys.argv[sys.argv.index("--") + 1:sys.argv.index("--") + 4]
bpy.ops.wm.read_factory_settings(use_empty=True)
sc = bpy.context.scene
sc.render.fps = 30
bpy.ops.import_scene.gltf(filepath=path)
obj = [o for o in sc.objects if o.type == 'MESH'][0]
for kb in obj.data.shape_keys.key_blocks[1:]:
    kb.slider_min, kb.slider_max = -1.0, 1.0
bpy.ops.object.shade_smooth()
sc.frame_set(int(frame))
# Camera in front (glTF +Z forward is Blender -Y), a key light and a fill.
cam = bpy.data.objects.new("cam", bpy.data.cameras.new("cam"))
sc.collection.objects.link(cam)
cam.location = (0, -0.9, -0.02)
cam.rotation_euler = (math.radians(90), 0, 0)
cam.data.lens = 85
sc.camera = cam
for name, loc, energy in (("key", (0.4, -0.8, 0.4), 9), ("fill", (-0.5, -0.6, 0.0), 3)):
    l = bpy.data.objects.new(name, bpy.data.lights.new(name, 'POINT'))
    l.data.energy = energy
    l.location = loc
    sc.collection.objects.link(l)
world = bpy.data.worlds.new("w"); sc.world = world
world.color = (0.05, 0.05, 0.06)
sc.render.engine = 'CYCLES'
sc.cycles.samples = 24
sc.cycles.device = 'CPU'
sc.cycles.use_denoising = False
sc.render.resolution_x, sc.render.resolution_y = 480, 600
sc.render.filepath = out
bpy.ops.render.render(write_still=True)
