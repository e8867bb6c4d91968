"""The limner panels of the Material and Object properties, drawn from the generated groups (properties.py).

Each owner (material, object) has a limner panel with the look; under it,
one collapsible sub-panel per section of the chosen look's schema (the
style's own keys, then lines, effects, strokes, …, and watercolor's layers),
so what is drawn follows the schema as the properties do.
"""

import bpy

from . import properties
from .styles import MESH_TYPES

ENGINE = "LIMNER"
OWNERS = {"MATERIAL": ("material", "Material"), "OBJECT": ("object", "Object")}


def owner_settings(context, owner):
    data = getattr(context, OWNERS[owner][0], None)
    return None if data is None else data.limner


def draw_entries(layout, group, entries, start):
    """The entries' properties; a label before each nested object's keys (paths below `start` levels)."""
    column = layout.column()
    column.use_property_split = True
    column.use_property_decorate = False
    heading = None
    parents = {}  # each nested object's keys together, in the order the objects first appear
    for entry in entries:
        parents.setdefault("/".join(entry["relative"].split("/")[start:-1]), []).append(entry)
    for entry in [entry for group_entries in parents.values() for entry in group_entries]:
        parts = entry["relative"].split("/")
        parent = "/".join(parts[start:-1])
        if parent != heading:
            heading = parent
            if parent:
                column.label(text=parent.replace("/", " › ").replace("_", " ").capitalize())
        column.prop(group, properties.identifier(entry["relative"]))


class LIMNER_UL_layers(bpy.types.UIList):
    def draw_item(self, context, layout, data, item, icon, active_data, active_propname, index=0):
        group = getattr(item, item.kind)
        paint = getattr(group, "paint", "")
        layout.label(text=f"{index}: {item.kind}, {paint.replace('_', ' ')}")


class LayerOperator:
    owner: bpy.props.EnumProperty(items=[(key, key, "") for key in OWNERS])

    def watercolor(self, context):
        return owner_settings(context, self.owner).watercolor


class LIMNER_OT_layer_add(LayerOperator, bpy.types.Operator):
    """Adds a watercolor layer on top"""
    bl_idname = "limner.layer_add"
    bl_label = "Add Layer"
    bl_options = {"UNDO"}

    def execute(self, context):
        watercolor = self.watercolor(context)
        watercolor.layers.add()
        watercolor.active_layer = len(watercolor.layers) - 1
        return {"FINISHED"}


class LIMNER_OT_layer_remove(LayerOperator, bpy.types.Operator):
    """Removes the active watercolor layer (with none left, the look's built-in layers paint)"""
    bl_idname = "limner.layer_remove"
    bl_label = "Remove Layer"
    bl_options = {"UNDO"}

    def execute(self, context):
        watercolor = self.watercolor(context)
        if len(watercolor.layers):
            watercolor.layers.remove(watercolor.active_layer)
            watercolor.active_layer = max(0, min(watercolor.active_layer, len(watercolor.layers) - 1))
        return {"FINISHED"}


class LIMNER_OT_layers_builtin(LayerOperator, bpy.types.Operator):
    """Replaces the layers with watercolor's built-in two (a lit wash and an unlit one), to edit them"""
    bl_idname = "limner.layers_builtin"
    bl_label = "Built-in Layers"
    bl_options = {"UNDO"}

    def execute(self, context):
        from . import GROUPS
        GROUPS.fill_builtin_layers(self.watercolor(context))
        return {"FINISHED"}


def make_panels(groups):
    """The panel classes for both owners, in registration order (parents first)."""
    result = []
    for owner, (context_name, _) in OWNERS.items():
        parent_id = f"{owner}_PT_limner"
        result.append(owner_panel(owner, context_name, parent_id))
        for look, group in groups.look_groups.items():
            sections = [""] + [s["relative"] for s in group.sections if "/" not in s["relative"]]
            if look == "watercolor":
                sections.insert(1, properties.LAYER_SECTION)
            for section in sections:
                result.append(section_panel(owner, context_name, parent_id, look, group, groups, section))
    return result


def owner_panel(owner, context_name, parent_id):
    def poll(cls, context):
        data = getattr(context, context_name, None)
        return context.engine == ENGINE and data is not None and (owner != "OBJECT" or data.type in MESH_TYPES)

    def draw(self, context):
        self.layout.use_property_split = True
        self.layout.prop(owner_settings(context, owner), "look")

    return type(parent_id, (bpy.types.Panel,), {
        "bl_label": "limner", "bl_idname": parent_id, "bl_space_type": "PROPERTIES", "bl_region_type": "WINDOW",
        "bl_context": context_name, "COMPAT_ENGINES": {ENGINE}, "poll": classmethod(poll), "draw": draw})


def section_panel(owner, context_name, parent_id, look, group, groups, section):
    def poll(cls, context):
        data = getattr(context, context_name, None)
        return (context.engine == ENGINE and data is not None and data.limner.look == look and
                (owner != "OBJECT" or data.type in MESH_TYPES))

    def draw(self, context):
        look_settings = getattr(owner_settings(context, owner), look)
        if section == properties.LAYER_SECTION:
            draw_layers(self.layout, look_settings, groups, owner)
            return
        entries = [entry for entry in group.entries if group.section_of(entry) == section]
        draw_entries(self.layout, look_settings, entries, 1 if section else 0)

    name = section or "style"
    idname = f"{owner}_PT_limner_{look}_{name}"
    title = {"": f"{look.capitalize()} Style", properties.LAYER_SECTION: "Layers"}.get(
        section, section.replace("_", " ").capitalize())
    return type(idname, (bpy.types.Panel,), {
        "bl_label": title, "bl_idname": idname, "bl_parent_id": parent_id, "bl_space_type": "PROPERTIES",
        "bl_region_type": "WINDOW", "bl_context": context_name, "COMPAT_ENGINES": {ENGINE},
        "bl_options": set() if section in ("", properties.LAYER_SECTION) else {"DEFAULT_CLOSED"},
        "poll": classmethod(poll), "draw": draw})


def draw_layers(layout, watercolor, groups, owner):
    row = layout.row()
    row.template_list("LIMNER_UL_layers", owner, watercolor, "layers", watercolor, "active_layer", rows=3)
    buttons = row.column(align=True)
    buttons.operator("limner.layer_add", icon="ADD", text="").owner = owner
    buttons.operator("limner.layer_remove", icon="REMOVE", text="").owner = owner
    layout.operator("limner.layers_builtin").owner = owner
    if not len(watercolor.layers):
        layout.label(text="No layers: the look's built-in layers paint.")
        return
    layer = watercolor.layers[min(watercolor.active_layer, len(watercolor.layers) - 1)]
    column = layout.column()
    column.use_property_split = True
    column.prop(layer, "kind")
    kind = groups.layer_kinds[layer.kind]
    draw_entries(layout, getattr(layer, layer.kind), kind.entries, 0)


CLASSES = [LIMNER_UL_layers, LIMNER_OT_layer_add, LIMNER_OT_layer_remove, LIMNER_OT_layers_builtin]
