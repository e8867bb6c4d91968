# Writes tests/data/blender_keyed_cube.gltf: Blender's default cube keyed at
# frame 5 (x = 0) and frame 29 (x = 2), linear, at 24 fps, exported by
# Blender's own glTF exporter with its default options. The frame timing
# test (tests/scene/frame_timing_test.cpp) checks limner's frame numbers
# against the key times Blender wrote. Re-run with Debian's Blender 3.4:
#   blender -b --factory-startup --python tests/data/blender_keyed_cube.py -- tests/data/blender_keyed_cube.gltf
import sys

import numpy

numpy.bool = bool  # Blender 3.4's glTF exporter uses numpy.bool, gone from Debian's numpy 1.24

import bpy

output = sys.argv[sys.argv.index("--") + 1]
scene = bpy.context.scene
for name in ("Camera", "Light"):
    bpy.data.objects.remove(bpy.data.objects[name])
scene.render.fps = 24
scene.render.fps_base = 1.0
scene.frame_start = 5
scene.frame_end = 29
cube = bpy.data.objects["Cube"]
cube.name = "keyed"
cube.location = (0.0, 0.0, 0.0)
cube.keyframe_insert("location", frame=5)
cube.location = (2.0, 0.0, 0.0)
cube.keyframe_insert("location", frame=29)
for curve in cube.animation_data.action.fcurves:
    for key in curve.keyframe_points:
        key.interpolation = "LINEAR"
bpy.ops.export_scene.gltf(filepath=output, export_format="GLTF_EMBEDDED", export_materials="NONE")
