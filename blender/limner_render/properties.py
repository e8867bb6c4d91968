"""The per-material and per-object limner properties, made from limner's own parameter schema.

Nothing here lists a parameter by hand: for every look, the Python module's
Scene.schema() (the list `limner serve`'s panels are drawn from, with each
key's type, default, limits, slider range, choices and description) is read
for a one-object scene in that look, and each key of the style becomes a
Blender property of a PropertyGroup generated for that look. A parameter
added to a look's reader appears here by itself.

Watercolor layers are a collection of layer groups; a layer's keys depend
on its kind (diffuse, unlit, brush), so each kind has its own generated
group, with that kind's defaults. Painterly's Kubelka-Munk keys appear in
its schema only with "compositing": "km", so that variant is read too.

Blender stores the values in the .blend as ID properties, under the
identifiers made here (a key's path with "__" for "/"), so a file saved with
one limner opens with another; only keys the user has set are written into
the scene (styles.py), so the rest keep limner's defaults.
"""

import json

import bpy

# The style's key in the schema's probe scenes.
PROBE = "s"
SEPARATOR = "__"
LAYER_KINDS = ["diffuse", "unlit", "brush"]
LAYER_SECTION = "layers"


def probe_schema(limner, style):
    """The schema entries of style PROBE = `style` painting a cube, with paths relative to the style."""
    scene = limner.Scene({"objects": [{"mesh": "builtin:cube", "style": PROBE}], "styles": {PROBE: style}})
    prefix = f"/styles/{PROBE}/"
    entries = []
    for entry in scene.schema():
        if entry["path"].startswith(prefix):
            entry = dict(entry, relative=entry["path"][len(prefix):])
            entries.append(entry)
    return entries


def merged(*lists):
    """The entries of several probes, each relative path once (the first probe's wins)."""
    seen, result = set(), []
    for entries in lists:
        for entry in entries:
            if entry["relative"] not in seen:
                seen.add(entry["relative"])
                result.append(entry)
    return result


def identifier(relative):
    return relative.replace("/", SEPARATOR)


def hex_to_rgb(text):
    text = text.lstrip("#")
    return tuple(int(text[i:i + 2], 16) / 255.0 for i in (0, 2, 4))


def clamp(value, low, high):
    if low is not None:
        value = max(value, low)
    if high is not None:
        value = min(value, high)
    return value


def blender_property(entry, paints):
    """The bpy.props property for one schema entry, or None for a section (an "object" entry)."""
    kind, default = entry["type"], entry.get("default")
    name = entry["key"].replace("_", " ").capitalize()
    text = entry.get("description", "")
    if entry.get("units"):  # the declaration's units ("pixels", "fractions of the object's size"), in the tooltip
        text += " [" + entry["units"] + "]"
    value = entry.get("value") if default is None else default
    if value is None and kind not in ("object", "string", "json"):
        # Derived from other values until set (the background is the paper): the grey or 0 shown
        # is a placeholder, and an untouched property is not written.
        text += " Automatic until changed."
    if kind in ("number", "integer"):
        low, high = entry.get("min"), entry.get("max")
        numeric = value if isinstance(value, (int, float)) and not isinstance(value, bool) else 0
        options = dict(name=name, description=text, soft_min=entry["slider_min"], soft_max=entry["slider_max"])
        if low is not None:
            options["min"] = low
        if high is not None:
            options["max"] = high
        if kind == "integer":
            options = {key: (int(value) if isinstance(value, float) else value) for key, value in options.items()}
            return bpy.props.IntProperty(default=int(clamp(numeric, low, high)), **options)
        step = entry.get("step") or 0.01
        # Blender's step is in hundredths.
        return bpy.props.FloatProperty(default=float(clamp(numeric, low, high)), step=max(1, round(step * 100)),
                                       precision=3, **options)
    if kind == "boolean":
        return bpy.props.BoolProperty(name=name, description=text, default=bool(value))
    if kind in ("choice", "paint"):
        choices = list(entry.get("choices") or [])
        if kind == "paint":
            choices = (["from_material"] if value == "from_material" else []) + [paint["name"] for paint in paints]
        if isinstance(value, str) and value not in choices:
            choices.insert(0, value)
        items = [(choice, choice.replace("_", " "), "") for choice in choices]
        return bpy.props.EnumProperty(name=name, description=text, items=items,
                                      default=value if value in choices else choices[0])
    if kind == "color":
        rgb = hex_to_rgb(value) if isinstance(value, str) else (0.5, 0.5, 0.5)
        return bpy.props.FloatVectorProperty(name=name, description=text + " (sRGB)", subtype="COLOR_GAMMA",
                                             size=3, min=0.0, max=1.0, default=rgb)
    if kind in ("vec3", "vec2"):
        size = 3 if kind == "vec3" else 2
        vector = value if isinstance(value, list) and len(value) == size else [0.0] * size
        return bpy.props.FloatVectorProperty(name=name, description=text, size=size, default=vector)
    if kind == "object":
        return None
    # string, json: the text as the scene format has it (json: JSON text).
    shown = value if kind == "string" and isinstance(value, str) else ("" if value is None else json.dumps(value))
    return bpy.props.StringProperty(name=name, description=text + (" (JSON)" if kind == "json" else ""),
                                    default=shown)


class GeneratedGroup:
    """A PropertyGroup class made from schema entries, and what is needed to draw and write it."""

    def __init__(self, class_name, entries, paints, extra=None):
        self.entries = [entry for entry in entries if entry["type"] != "object"]
        self.sections = [entry for entry in entries if entry["type"] == "object"]
        annotations = dict(extra or {})
        for entry in self.entries:
            annotations[identifier(entry["relative"])] = blender_property(entry, paints)
        self.cls = type(class_name, (bpy.types.PropertyGroup,), {"__annotations__": annotations})

    def section_of(self, entry):
        """The top-level section ("" for the style's own keys, "lines", "effects", …)."""
        parts = entry["relative"].split("/")
        return parts[0] if len(parts) > 1 else ""

    def write(self, group):
        """The keys the user has set, as the scene format's nested dict."""
        result = {}
        for entry in self.entries:
            name = identifier(entry["relative"])
            if not group.is_property_set(name):
                continue
            value = getattr(group, name)
            if entry["type"] == "color":
                value = "#" + "".join(f"{round(min(max(c, 0.0), 1.0) * 255):02x}" for c in value)
            elif entry["type"] in ("vec3", "vec2"):
                value = list(value)
            elif entry["type"] == "json":
                value = json.loads(value)
            elif isinstance(value, float):
                value = float(f"{value:.7g}")  # Blender keeps single precision: 0.65, not 0.6499999761581421
            node = result
            parts = entry["relative"].split("/")
            for part in parts[:-1]:
                node = node.setdefault(part, {})
            node[parts[-1]] = value
        return result


class LookGroups:
    """Every generated group: one per look, and watercolor's layer groups per kind."""

    def __init__(self, limner):
        paints = limner.paints()
        self.looks = [look for look in limner.looks()]
        self.look_groups = {}
        self.layer_kinds = {}
        self.builtin_layers = []
        for look in self.looks:
            if look == "watercolor":
                self.add_watercolor(limner, paints)
            elif look == "painterly":
                entries = merged(probe_schema(limner, {"look": look}),
                                 probe_schema(limner, {"look": look, "compositing": "km"}))
                self.look_groups[look] = GeneratedGroup("LimnerLookPainterly", self.without_look(entries), paints)
            else:
                entries = probe_schema(limner, {"look": look})
                self.look_groups[look] = GeneratedGroup(f"LimnerLook{look.capitalize()}", self.without_look(entries),
                                                        paints)

    @staticmethod
    def without_look(entries):
        return [entry for entry in entries if entry["relative"] != "look"]

    def add_watercolor(self, limner, paints):
        defaults = probe_schema(limner, {"look": "watercolor"})
        style = [entry for entry in defaults if not entry["relative"].startswith(LAYER_SECTION + "/")]
        # The built-in layers, as the schema writes them out: their kind and values.
        count = 1 + max(int(entry["relative"].split("/")[1]) for entry in defaults
                        if entry["relative"].startswith(LAYER_SECTION + "/"))
        for index in range(count):
            prefix = f"{LAYER_SECTION}/{index}/"
            values = {entry["relative"][len(prefix):]: entry.get("value") for entry in defaults
                      if entry["relative"].startswith(prefix) and entry["type"] != "object"}
            self.builtin_layers.append({key: value for key, value in values.items() if value is not None})
        for kind in LAYER_KINDS:
            probes = [probe_schema(limner, {"look": "watercolor", "layers": [{"kind": kind, **variant}]})
                      for variant in ([{}] if kind != "brush" else [{"lighting": "unlit"}, {"lighting": "diffuse"}])]
            prefix = f"{LAYER_SECTION}/0/"
            entries = [dict(entry, relative=entry["relative"][len(prefix):]) for entry in merged(*probes)
                       if entry["relative"].startswith(prefix) and entry["relative"] != prefix + "kind"]
            self.layer_kinds[kind] = GeneratedGroup(f"LimnerLayer{kind.capitalize()}", entries, paints)
        kinds = {kind: bpy.props.PointerProperty(type=self.layer_kinds[kind].cls) for kind in LAYER_KINDS}
        kinds["kind"] = bpy.props.EnumProperty(name="Kind", items=[(kind, kind.capitalize(), "") for kind in LAYER_KINDS],
                                               description="diffuse: lit paint, bare in the highlight; unlit: paint "
                                                           "where no light arrives; brush: strokes")
        self.layer_cls = type("LimnerLayer", (bpy.types.PropertyGroup,), {"__annotations__": kinds})
        extra = {LAYER_SECTION: bpy.props.CollectionProperty(type=self.layer_cls),
                 "active_layer": bpy.props.IntProperty(name="Active Layer", default=0, min=0)}
        self.look_groups["watercolor"] = GeneratedGroup("LimnerLookWatercolor", self.without_look(style), paints, extra)

    def classes(self):
        """In registration order (a group before the groups that point to it)."""
        result = [group.cls for group in self.layer_kinds.values()]
        if self.layer_kinds:
            result.append(self.layer_cls)
        return result + [group.cls for group in self.look_groups.values()]

    def write_style(self, settings):
        """The style (a dict in the scene format) that a material's or object's settings describe."""
        look = settings.look
        if look == "render":
            return None
        style = {"look": look}
        style.update(self.look_groups[look].write(getattr(settings, look)))
        if look == "watercolor":
            layers = getattr(settings, look).layers
            if len(layers):
                style[LAYER_SECTION] = [dict(self.layer_kinds[layer.kind].write(getattr(layer, layer.kind)),
                                             kind=layer.kind) for layer in layers]
        return style

    def fill_builtin_layers(self, watercolor):
        """Writes watercolor's built-in layers into `watercolor.layers`, to be edited."""
        watercolor.layers.clear()
        for values in self.builtin_layers:
            layer = watercolor.layers.add()
            layer.kind = values["kind"]
            group = getattr(layer, layer.kind)
            for key, value in values.items():
                if key == "kind":
                    continue
                name = identifier(key)
                entry = next((e for e in self.layer_kinds[layer.kind].entries if e["relative"] == key), None)
                if entry is None:
                    continue
                if entry["type"] == "color" and isinstance(value, str):
                    value = hex_to_rgb(value)
                elif entry["type"] == "json":
                    value = json.dumps(value)
                setattr(group, name, value)


def settings_class(groups):
    """The PropertyGroup on Material and Object: the look (or the render's) and one group per look."""
    annotations = {
        "look": bpy.props.EnumProperty(
            name="Look", description="The look that paints this material or object; Render: the render's look",
            items=[("render", "Render", "The look of the Render properties' limner panel")] +
                  [(look, look.capitalize(), "") for look in groups.looks]),
    }
    for look, group in groups.look_groups.items():
        annotations[look] = bpy.props.PointerProperty(type=group.cls)
    return type("LimnerStyleSettings", (bpy.types.PropertyGroup,), {"__annotations__": annotations})
