"""The Blender add-on's material and object styles and passes, as a script (docs/blender.md):

    PYTHONPATH=build/python blender -b --factory-startup --python examples/blender/material_styles.py -- out/blender

Blender's factory scene with a ball beside the cube, over a paper-coloured world:
- the cube's material is painted in watercolor, its two built-in layers
  written out and given French ultramarine (lit) and burnt umber (unlit);
- the ball has its own material, a red Principled base colour, and the ball
  object is painted in the painterly look with larger strokes (an object's
  style wins over its materials');
- the render's own look (for anything else) is lines.
It renders frame 1 as out/blender/material-styles.png and, with the Depth,
Normal and Cryptomatte Object passes, as a multilayer EXR
out/blender/material-styles.exr (every pass a layer, the Cryptomatte
manifest in the header, for Blender's or Nuke's Cryptomatte node).
"""
import os
import pathlib
import sys

import bpy

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parents[2] / "blender"))
OUT = sys.argv[sys.argv.index("--") + 1] if "--" in sys.argv else "out/blender"

import limner_render  # noqa: E402  (blender/ is on the path now)

limner_render.register()
scene = bpy.context.scene
scene.render.engine = "LIMNER"
scene.render.resolution_x, scene.render.resolution_y, scene.render.resolution_percentage = 480, 270, 100
scene.view_settings.view_transform = "Standard"  # limner's paper as it is, not Filmic's
scene.world.node_tree.nodes["Background"].inputs["Color"].default_value = (0.95, 0.92, 0.85, 1.0)
scene.limner.look = "lines"
scene.limner.spp = 8

cube_material = bpy.data.materials["Material"]
cube_material.limner.look = "watercolor"
limner_render.GROUPS.fill_builtin_layers(cube_material.limner.watercolor)  # the panel's "Built-in Layers"
lit, unlit = cube_material.limner.watercolor.layers
lit.diffuse.paint = "french_ultramarine"
unlit.unlit.paint = "burnt_umber"

bpy.ops.mesh.primitive_uv_sphere_add(radius=0.8, location=(0.0, -2.2, 0.0), segments=64, ring_count=32)
bpy.ops.object.shade_smooth()
ball = bpy.context.active_object
ball.name = "Ball"
ball_material = bpy.data.materials.new("BallPaint")
ball_material.use_nodes = True
ball_material.node_tree.nodes["Principled BSDF"].inputs["Base Color"].default_value = (0.7, 0.08, 0.04, 1.0)
ball.data.materials.append(ball_material)
ball.limner.look = "painterly"
ball.limner.painterly.strokes__size = 2.0  # the key strokes.size: "/" becomes "__"

os.makedirs(OUT, exist_ok=True)
scene.render.image_settings.file_format = "PNG"
scene.render.filepath = os.path.join(os.path.abspath(OUT), "material-styles.png")
bpy.ops.render.render(write_still=True)

layer = bpy.context.view_layer
layer.use_pass_z = layer.use_pass_normal = layer.use_pass_cryptomatte_object = True
scene.render.image_settings.file_format = "OPEN_EXR_MULTILAYER"
scene.render.filepath = os.path.join(os.path.abspath(OUT), "material-styles.exr")
bpy.ops.render.render(write_still=True)
