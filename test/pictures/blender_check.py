# blender -b --python blender_check.py -- RUN.gltf
#
# Blender opens a recorded run: its glTF importer makes an object of every
# node, and at each recorded time each animated shape is where the file's
# translation track says, in Blender's own z-up world (which is OCE's: the
# file's root node turns OCE's z-up into glTF's y-up, Blender turns it back).
# Exits 1 on the first difference over 1e-5 m.
import base64
import json
import sys

import numpy

# Debian 12's Blender 3.4 glTF importer still uses numpy.bool, which numpy
# 1.24 removed; the alias is what the importer meant.
numpy.bool = bool
import bpy  # noqa: E402

path = sys.argv[sys.argv.index("--") + 1]
bpy.ops.wm.read_factory_settings(use_empty=True)
bpy.ops.import_scene.gltf(filepath=path)

with open(path) as f:
    gltf = json.load(f)
data = base64.b64decode(gltf["buffers"][0]["uri"].split(",", 1)[1])


def floats(accessor):
    a = gltf["accessors"][accessor]
    v = gltf["bufferViews"][a["bufferView"]]
    width = {"SCALAR": 1, "VEC3": 3, "VEC4": 4}[a["type"]]
    start = v.get("byteOffset", 0) + a.get("byteOffset", 0)
    return numpy.frombuffer(data, numpy.float32, a["count"] * width,
                            start).reshape(-1, width)


scene = bpy.context.scene
fps = scene.render.fps / scene.render.fps_base
failures = 0
checked = 0
animation = gltf["animations"][0]
for channel in animation["channels"]:
    if channel["target"]["path"] != "translation":
        continue
    node = gltf["nodes"][channel["target"]["node"]]
    if "mesh" not in node:
        continue  # the camera: Blender turns cameras, a different check
    sampler = animation["samplers"][channel["sampler"]]
    times = floats(sampler["input"])[:, 0]
    where = floats(sampler["output"])
    obj = bpy.data.objects.get(node["name"])
    if obj is None:
        print(f"FAIL: no Blender object for node {node['name']!r}")
        failures += 1
        continue
    for k in range(0, len(times), max(1, len(times) // 8)):
        frame = times[k] * fps
        scene.frame_set(int(frame), subframe=frame - int(frame))
        got = numpy.array(obj.matrix_world.translation)
        off = numpy.abs(got - where[k]).max()
        checked += 1
        if off > 1e-5:
            print(f"FAIL: {node['name']} at t = {times[k]:.4f} s is at {got}, "
                  f"the file says {where[k]} ({off:.2e} m off)")
            failures += 1
print(f"{len(bpy.data.objects)} objects imported, {checked} positions checked,"
      f" {failures} off")
sys.exit(1 if failures or checked == 0 else 0)
