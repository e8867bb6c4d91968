"""The materials' and objects' limner settings as the scene's styles and `assign` entries.

A material whose look is not "render" gets a style of its own, assigned by
material name; an object's own look comes after, so it wins over its
materials' (a later assign entry wins, docs/scene-format.md). Only the
materials the rendered meshes use get a style: limner rejects a style or an
assign entry that paints nothing.
"""

import numpy

MESH_TYPES = {"MESH", "CURVE", "SURFACE", "META", "FONT"}


def glob_escaped(name):
    """`name` as a shell glob matching itself alone (assign matches names by glob)."""
    return "".join(f"[{c}]" if c in "*?[" else c for c in name)


def used_materials(evaluated):
    """The materials an evaluated object's faces use, in slot order."""
    slots = [slot.material for slot in evaluated.material_slots]
    if evaluated.type == "MESH":
        polygons = evaluated.data.polygons
        indices = numpy.zeros(len(polygons), dtype=numpy.int32)
        polygons.foreach_get("material_index", indices)
        used = set(numpy.unique(indices).tolist()) if len(polygons) else set()
        slots = [material for index, material in enumerate(slots) if index in used]
    return [material.original for material in slots if material is not None]


def style_entries(depsgraph, groups):
    """(styles, assign, painted): the scene format's styles and assign entries of the rendered objects, and
    whether they paint every object (then a default style would paint none, which limner rejects)."""
    styles, material_assign, object_assign = {}, [], []
    material_styles = {}  # name → style, for materials some object without its own style uses
    painted = True
    for evaluated in depsgraph.objects:
        if evaluated.type not in MESH_TYPES:
            continue
        style = groups.write_style(evaluated.original.limner)
        if style is not None:
            key = f"object:{evaluated.name}"
            styles[key] = style
            # A mesh of one material is one limner object named as the node; of several, NAME/primitive N.
            name = glob_escaped(evaluated.name)
            object_assign.append({"objects": [name, name + "/primitive *"], "style": key})
            continue
        materials = used_materials(evaluated)
        painted = painted and bool(materials)
        for material in materials:
            if material.name not in material_styles:
                material_styles[material.name] = groups.write_style(material.limner)
            painted = painted and material_styles[material.name] is not None
    for name, style in material_styles.items():
        if style is not None:
            key = f"material:{name}"
            styles[key] = style
            material_assign.append({"material": glob_escaped(name), "style": key})
    return styles, material_assign + object_assign, painted
