# Scene.schema() and limner.paints(): what the Blender add-on builds its
# material and object properties from (docs/blender.md).
import re

import limner
from conftest import SPHERE_SCENE, run_cli


def entries_by_path(scene):
    return {entry["path"]: entry for entry in scene.schema()}


def test_schema_lists_the_scenes_values_with_their_types():
    entries = entries_by_path(limner.Scene(SPHERE_SCENE))
    spp = entries["/render/spp"]
    assert spp["type"] == "integer" and spp["value"] == 2 and spp["min"] == 1
    paint = entries["/styles/wc/layers/0/paint"]
    assert paint["type"] == "paint" and paint["value"] == "quinacridone_rose"
    assert entries["/styles/wc/layers/1/kind"]["value"] == "unlit"
    assert "diffuse" in entries["/styles/wc/layers/0/kind"]["choices"]
    assert set(entries["/styles/wc/look"]["choices"]) == set(limner.looks())
    assert all(entry["description"] for entry in entries.values()), "every value has a description"


def test_schema_follows_edits():
    scene = limner.Scene(SPHERE_SCENE)
    scene["styles.wc.layers.0.paint"] = "hansa_yellow"
    assert entries_by_path(scene)["/styles/wc/layers/0/paint"]["value"] == "hansa_yellow"


def test_schema_writes_out_the_built_in_watercolor_layers():
    # A watercolor style without layers paints Lum & Ma's two: a lit (diffuse) wash and an unlit one.
    scene = limner.Scene({"objects": [{"mesh": "builtin:cube", "style": "s"}], "styles": {"s": {"look": "watercolor"}}})
    entries = entries_by_path(scene)
    assert entries["/styles/s/layers/0/kind"]["value"] == "diffuse"
    assert entries["/styles/s/layers/1/kind"]["value"] == "unlit"
    assert "/styles/s/layers/2/kind" not in entries


def test_paints_are_the_clis():
    rows = re.findall(r"^\d+\s+(\w+)\s.*(#[0-9a-f]{6})\s+(#[0-9a-f]{6})\s*$", run_cli("paints").stdout, re.M)
    assert len(rows) == 12, "Curtis' twelve paints"
    assert [(p["name"], p["over_white"], p["over_black"]) for p in limner.paints()] == rows
