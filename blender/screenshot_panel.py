"""Draws the add-on's material panel in Blender's UI and saves a screenshot of it (docs/blender.md):

    PYTHONPATH=build/python xvfb-run -s "-screen 0 1100x1500x24" blender --factory-startup \\
        --python blender/screenshot_panel.py -- docs/images/blender/material-panel.png

The factory cube's material in watercolor with the built-in layers, the
first layer painted in French ultramarine, in a Properties editor that takes
the 3D viewport's place; the screenshot is of that area alone. A picture
for the docs, not a test: it needs a display (Xvfb), which CI has not.
"""
import pathlib
import sys

import bpy

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
OUT = sys.argv[sys.argv.index("--") + 1]


def set_up():
    import limner_render
    limner_render.register()
    scene = bpy.context.scene
    scene.render.engine = "LIMNER"
    material = bpy.data.materials["Material"]
    material.limner.look = "watercolor"
    limner_render.GROUPS.fill_builtin_layers(material.limner.watercolor)
    material.limner.watercolor.layers[0].diffuse.paint = "french_ultramarine"
    window = bpy.context.window_manager.windows[0]
    area = max(window.screen.areas, key=lambda a: a.width * a.height)
    bpy.context.view_layer.objects.active = bpy.data.objects["Cube"]
    area.type = "PROPERTIES"
    bpy.app.timers.register(lambda: show_material(window, area), first_interval=0.5)


def show_material(window, area):
    area.spaces[0].context = "MATERIAL"  # its choices exist once the editor has been drawn
    bpy.app.timers.register(lambda: shoot(window, area), first_interval=1.0)


def shoot(window, area):
    with bpy.context.temp_override(window=window, area=area, region=area.regions[-1]):
        bpy.ops.screen.screenshot_area(filepath=OUT)
    bpy.ops.wm.quit_blender()


bpy.app.timers.register(set_up, first_interval=0.5)
