"""The material's limner properties, headless: blender -b --factory-startup --python tests/blender/style_properties_test.py
(ctest's Blender.StyleProperties, with PYTHONPATH naming build/python).

The factory cube, its Principled base colour red, rendered in the render's
look, watercolor, is red (its layers' paint is from_material). Its
material's limner panel is then set to watercolor with the built-in layers
written out, both painted in French ultramarine; the .blend is saved and opened again, the settings must have
survived, and the render must now be blue: the hue of ultramarine over white
paper, as limner.paints() gives it, and no longer the base colour's red.
Last, the cube object's own panel, watercolor in cadmium yellow, wins over
its material's: the cube turns yellow."""
import colorsys
import os
import pathlib
import sys
import tempfile

import bpy

REPO = pathlib.Path(__file__).resolve().parents[2]
sys.path.insert(0, str(REPO / "blender"))
PAINT = "french_ultramarine"
OBJECT_PAINT = "cadmium_yellow"
WIDTH, HEIGHT = 64, 48


def main():
    import limner
    import limner_render
    limner_render.register()
    set_up(bpy.context.scene)
    # A colour derived from others until set (painterly's underpainting: 0.55 × the base colour)
    # says so in its tooltip, since the grey it shows is only a placeholder.
    painterly = type(bpy.data.materials["Material"].limner.painterly).bl_rna.properties
    underpainting = painterly["underpainting__color"].description
    assert "Automatic until changed" in underpainting, underpainting
    with tempfile.TemporaryDirectory() as folder:
        red = centre_hue(folder, "from_material.png")
        assert hue_distance(red, 0.0) < 0.05, f"from_material should paint the base colour's red, hue {red}"

        material = bpy.data.materials["Material"]
        material.limner.look = "watercolor"
        limner_render.GROUPS.fill_builtin_layers(material.limner.watercolor)  # the panel's "Built-in Layers"
        layers = material.limner.watercolor.layers
        assert [layer.kind for layer in layers] == ["diffuse", "unlit"], [layer.kind for layer in layers]
        for layer in layers:
            getattr(layer, layer.kind).paint = PAINT

        saved = os.path.join(folder, "scene.blend")
        bpy.ops.wm.save_as_mainfile(filepath=saved)
        bpy.ops.wm.read_factory_settings(use_empty=True)  # nothing of the scene left in memory
        bpy.ops.wm.open_mainfile(filepath=saved)

        material = bpy.data.materials["Material"]
        assert material.limner.look == "watercolor", material.limner.look
        layers = material.limner.watercolor.layers
        assert [getattr(layer, layer.kind).paint for layer in layers] == [PAINT, PAINT], "the paints were not saved"

        blue = centre_hue(folder, "watercolor.png")
        expected = paint_hue(limner, PAINT)
        assert hue_distance(blue, expected) < 0.04, f"the cube should have {PAINT}'s hue {expected:.3f}, has {blue:.3f}"

        # The object's own style wins over its material's.
        cube = bpy.data.objects["Cube"]
        cube.limner.look = "watercolor"
        limner_render.GROUPS.fill_builtin_layers(cube.limner.watercolor)
        for layer in cube.limner.watercolor.layers:
            getattr(layer, layer.kind).paint = OBJECT_PAINT
        yellow = centre_hue(folder, "object.png")
        assert hue_distance(yellow, paint_hue(limner, OBJECT_PAINT)) < 0.04, \
            f"the object's {OBJECT_PAINT} should win over the material's {PAINT}: hue {yellow:.3f}"
    print(f"limner style properties: the saved material paints the cube in {PAINT} (hue {blue:.3f}, "
          f"the paint's {expected:.3f}; from_material's red was {red:.3f}); the object's own style, "
          f"{OBJECT_PAINT}, wins (hue {yellow:.3f})")


def set_up(scene):
    scene.render.engine = "LIMNER"
    scene.render.resolution_x, scene.render.resolution_y, scene.render.resolution_percentage = WIDTH, HEIGHT, 100
    scene.world.node_tree.nodes["Background"].inputs["Color"].default_value = (1.0, 1.0, 1.0, 1.0)
    scene.limner.look = "watercolor"
    scene.limner.spp = 2
    principled = bpy.data.materials["Material"].node_tree.nodes["Principled BSDF"]
    principled.inputs["Base Color"].default_value = (0.8, 0.05, 0.03, 1.0)
    scene.view_settings.view_transform = "Standard"
    scene.render.image_settings.file_format = "PNG"


def centre_hue(folder, name):
    """The hue of the mean colour of the render's central 8×8 pixels."""
    bpy.ops.render.render()
    path = os.path.join(folder, name)
    bpy.data.images["Render Result"].save_render(path)
    image = bpy.data.images.load(path)
    values = list(image.pixels)
    bpy.data.images.remove(image)
    mean = [0.0, 0.0, 0.0]
    for y in range(HEIGHT // 2 - 4, HEIGHT // 2 + 4):
        for x in range(WIDTH // 2 - 4, WIDTH // 2 + 4):
            for c in range(3):
                mean[c] += values[4 * (y * WIDTH + x) + c] / 64
    hue, saturation, _ = colorsys.rgb_to_hsv(*mean)
    assert saturation > 0.2, f"the centre of {name} should be painted, is {mean}"
    return hue


def paint_hue(limner, name):
    """The hue of a unit layer of built-in paint `name` over white paper, as limner.paints() gives it."""
    over_white = next(paint["over_white"] for paint in limner.paints() if paint["name"] == name)
    return colorsys.rgb_to_hsv(*(int(over_white[i:i + 2], 16) / 255 for i in (1, 3, 5)))[0]


def hue_distance(a, b):
    return min(abs(a - b), 1 - abs(a - b))


main()  # an exception exits Blender with 1 (--python-exit-code 1)
