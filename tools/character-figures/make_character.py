# Blender: a foreign character from a Parley template of another speaker: decimated, then
# Catmull-Clark subdivided (quads, other vertex order), in centimetres, turned 30 degrees,
# with UVs, separate eyeballs and teeth; exported as GLB and FBX.
import bpy, json, math, sys, mathutils
argv = sys.argv[sys.argv.index("--") + 1:]
obj_path, landmarks_path, out_glb, out_fbx = argv
bpy.ops.wm.read_factory_settings(use_empty=True)
bpy.ops.wm.obj_import(filepath=obj_path)
head = bpy.context.selected_objects[0]
head.name = "Head"
bpy.context.view_layer.objects.active = head
bpy.ops.object.transform_apply(location=True, rotation=True, scale=True)  # the importer's axis turn
dec = head.modifiers.new("dec", "DECIMATE"); dec.ratio = 0.55
bpy.ops.object.modifier_apply(modifier="dec")
sub = head.modifiers.new("sub", "SUBSURF"); sub.levels = 1; sub.render_levels = 1
bpy.ops.object.modifier_apply(modifier="sub")
bpy.ops.object.mode_set(mode="EDIT"); bpy.ops.mesh.select_all(action="SELECT")
bpy.ops.uv.smart_project(); bpy.ops.object.mode_set(mode="OBJECT")
mat = bpy.data.materials.new("Skin"); head.data.materials.append(mat)

lm = {l["name"]: l["position"] for l in json.load(open(landmarks_path))["landmarks"]}
def blender(p):  # the OBJ importer's axes: OBJ (x, y, z) -> Blender (x, -z, y); metres
    return mathutils.Vector((p[0], -p[2], p[1]))
for side, name in (("left", "Eye_L"), ("right", "Eye_R")):
    c = blender(lm["eye_" + side]) + mathutils.Vector((0, 0.011, 0))  # behind the opening (-Y is front)
    bpy.ops.mesh.primitive_uv_sphere_add(radius=0.0115, location=c, segments=24, ring_count=12)
    bpy.context.object.name = name
mouth = (blender(lm["upper_lip_mid"]) + blender(lm["lower_lip_mid"])) / 2
for name, dz in (("Teeth_Upper", 0.0045), ("Teeth_Lower", -0.0055)):
    bpy.ops.mesh.primitive_cube_add(size=1, location=mouth + mathutils.Vector((0, 0.013, dz)))
    bpy.context.object.name = name
    bpy.context.object.scale = (0.026, 0.007, 0.006)
# The whole character: centimetres, turned 30 degrees about the up axis, moved.
bpy.ops.object.select_all(action="SELECT")
for o in bpy.context.selected_objects:
    o.location = mathutils.Matrix.Rotation(math.radians(30), 3, "Z") @ (o.location * 100) + mathutils.Vector((20, -10, 150))
    o.rotation_euler = (0, 0, math.radians(30))
    o.scale = o.scale * 100
bpy.ops.object.transform_apply(location=False, rotation=True, scale=True)
bpy.ops.export_scene.gltf(filepath=out_glb, export_format="GLB")
bpy.ops.export_scene.fbx(filepath=out_fbx)
print("vertices", len(head.data.vertices))
