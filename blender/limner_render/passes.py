"""limner's AOVs as Blender render passes, so that the compositor's Render Layers node shows them.

Blender's own pass toggles of the view layer (View Layer properties, also in
the limner render panel) map onto limner's AOVs (docs/rendering.md § AOVs):

| Blender pass | limner AOV | what it holds |
| Depth (Z)    | Z          | distance from the camera's eye (along the ray, not the view axis) |
| Normal       | N          | world-space shading normal |
| Vector       | motion     | Blender's Vector layout: pixels, y up; X, Y: previous − now, Z, W: now − next |
| IndexOB      | objectid   | the Blender object's Pass Index (Object › Relations), 0 where no object |
| CryptoObject00…02, CryptoMaterial00…02 | CryptoObject, CryptoMaterial | Cryptomatte's ranked (ID, coverage) pairs, 6 ranks |

Blender's Cryptomatte node finds a layer's manifest in the render result's
metadata under the view layer's name ("ViewLayer.CryptoObject"), so limner's
manifest (the same IDs: MurmurHash3 of the object and material names) is
stamped under that name (cryptomatte_stamps).

Any other AOV named in the render panel's "AOV Passes" becomes a pass of its
own name (lines.alpha, layer0.thickness, P, uv, objectid…), with the AOV's
channels (uv gets a third, zero, as Blender's UV pass has; a four-channel
AOV is a colour pass, since the compositor's vector sockets carry three
values: the Vector pass's fourth reaches Vector Blur, not a File Output). World-space
vectors (N, P, dir1, dir2) are turned back into Blender's axes: the scene
went to limner through glTF, Y up.

For Vector (or a `motion` AOV pass) the engine exports the animation of the
frame range with the frame, so that limner sees the frames around it.
"""

from dataclasses import dataclass

import json

import numpy


@dataclass(frozen=True)
class Pass:
    name: str         # the pass's name in the render result
    aov: str          # the limner AOV it is made from
    channels: int
    channel_ids: str
    kind: str         # VALUE, VECTOR or COLOR
    first: int = 0    # the AOV's first channel in the pass (Cryptomatte: 4 per layer)


BLENDER_PASSES = [
    ("use_pass_z", Pass("Depth", "Z", 1, "Z", "VALUE")),
    ("use_pass_normal", Pass("Normal", "N", 3, "XYZ", "VECTOR")),
    ("use_pass_vector", Pass("Vector", "motion", 4, "XYZW", "VECTOR")),
    ("use_pass_object_index", Pass("IndexOB", "objectid", 1, "X", "VALUE")),
] + [(f"use_pass_cryptomatte_{kind}", Pass(f"{layer}{part:02d}", layer, 4, "RGBA", "COLOR", 4 * part))
     for kind, layer in [("object", "CryptoObject"), ("material", "CryptoMaterial")] for part in range(3)]
# The toggles shown in the limner render panel (each once).
PASS_TOGGLES = list(dict.fromkeys(toggle for toggle, _ in BLENDER_PASSES))
# Channel counts of the AOVs that are not one value per pixel (docs/rendering.md).
VECTOR_AOVS = {"N": 3, "P": 3, "uv": 3, "dir1": 3, "dir2": 3, "motion": 4}
WORLD_VECTORS = {"N", "P", "dir1", "dir2"}


def blender_axes(values):
    """World vectors (…, 3) from glTF's Y up to Blender's Z up: (x, y, z) → (x, −z, y)."""
    return numpy.stack([values[..., 0], -values[..., 2], values[..., 1]], axis=-1)


def custom_pass(aov):
    channels = VECTOR_AOVS.get(aov, 1)
    if channels == 4:  # the compositor's vector sockets hold three values; a colour socket keeps all four
        return Pass(aov, aov, 4, "RGBA", "COLOR")
    return Pass(aov, aov, channels, {1: "X", 3: "XYZ"}[channels], "VALUE" if channels == 1 else "VECTOR")


def wanted(scene, view_layer):
    """The passes to fill for `view_layer`: the view layer's enabled Blender passes, then the panel's AOVs."""
    result = [each for toggle, each in BLENDER_PASSES if getattr(view_layer, toggle, False)]
    names = {each.name for each in result}
    for aov in scene.limner.aovs.replace(",", " ").split():
        if aov not in names:
            names.add(aov)
            result.append(custom_pass(aov))
    return result


def aovs_of(passes):
    """The limner AOVs the passes are made from, each once, in order."""
    return list(dict.fromkeys(each.aov for each in passes))


def object_pass_indices(objects, depsgraph):
    """objectid → Pass Index: limner's objects (limner.Scene.info()["objects"]) are the glTF nodes, named as the
    Blender objects (NAME/primitive N for a mesh of several materials)."""
    lookup = numpy.zeros(len(objects) + 1, dtype=numpy.float32)
    index_of = {evaluated.name: evaluated.pass_index for evaluated in depsgraph.objects}
    for number, limner_object in enumerate(objects, start=1):
        name = limner_object["name"].split("/primitive ")[0]
        lookup[number] = index_of.get(name, 0)
    return lookup


def pass_pixels(each, image, objects, depsgraph):
    """The pass's pixels, top row first, shape (height, width, channels)."""
    values = image[each.aov]
    if each.name == "IndexOB":
        ids = numpy.clip(values[..., 0].astype(numpy.int64), 0, len(objects))
        values = object_pass_indices(objects, depsgraph)[ids][..., None]
    elif each.aov in WORLD_VECTORS:
        values = blender_axes(values)
    if values.shape[2] < each.channels:
        padding = numpy.zeros(values.shape[:2] + (each.channels - values.shape[2],), dtype=numpy.float32)
        values = numpy.concatenate([values, padding], axis=2)
    return values[..., each.first:each.first + each.channels]


def cryptomatte_stamps(limner, image, view_layer_name):
    """The render result's metadata for the image's Cryptomatte layers, named as Blender names them."""
    stamps = {}
    for key, value in image.metadata.items():
        if key.startswith("cryptomatte/") and key.endswith("/name"):
            names = list(json.loads(image.metadata[key[:-len("name")] + "manifest"]))
            stamps.update(limner.cryptomatte_metadata(f"{view_layer_name}.{value}", names))
    return stamps
