"""make bench: the Blender add-on's export of a 100k-triangle scene against Blender's own glTF export of it
(issue 15), timed inside Blender:

  PYTHONPATH=build/python blender -b --factory-startup --python bench/blender_export_bench.py [-- RUNS]

The scene: the factory scene with its cube replaced by a UV sphere of 320
segments and 160 rings (101 760 triangles) under a Subdivision Surface
modifier at level 0 (so the export applies a modifier, as the add-on's
always does), its material's limner panel set to watercolor. Measured, each
the median of RUNS (default 5) after a warm-up, interleaved:

  gltf    bpy.ops.export_scene.gltf to a .glb with the options the add-on uses
  add-on export + description
          export_frame (the same glTF export) and the scene description with
          the material's style (styles.py): what the add-on adds to the exporter
  add-on, + limner.Scene load
          all the engine does before limner renders: the above, and
          limner.Scene() loading it (the glb parsed, the scene checked and its
          looks built)

The add-on exports through Blender's glTF exporter, so the ratio is that
exporter plus the add-on's own work over the exporter alone.
"""
import os
import pathlib
import statistics
import sys
import tempfile
import time

import bpy

REPO = pathlib.Path(__file__).resolve().parents[1]
sys.path.insert(0, str(REPO / "blender"))
RUNS = int(sys.argv[sys.argv.index("--") + 1]) if "--" in sys.argv[:-1] else 5


def build_scene():
    cube = bpy.data.objects["Cube"]
    material = cube.active_material
    bpy.data.objects.remove(cube)
    bpy.ops.mesh.primitive_uv_sphere_add(segments=320, ring_count=160)
    sphere = bpy.context.active_object
    sphere.data.materials.append(material)
    sphere.modifiers.new("subdivision", "SUBSURF").levels = 0
    material.limner.look = "watercolor"
    sphere.data.calc_loop_triangles()
    return len(sphere.data.loop_triangles)


def gltf_export(folder):
    bpy.ops.export_scene.gltf(filepath=os.path.join(folder, "plain.glb"), export_format="GLB", export_apply=True,
                              export_cameras=True, export_lights=True, export_materials="EXPORT",
                              export_animations=False, use_renderable=True, export_yup=True,
                              export_current_frame=True)


def addon_export(folder):
    import limner_render
    depsgraph = bpy.context.evaluated_depsgraph_get()
    return limner_render.limner_scene(depsgraph, folder)


def addon_description(folder):
    """The add-on's part without limner's load: the glTF export and the scene description."""
    import limner_render
    depsgraph = bpy.context.evaluated_depsgraph_get()
    glb = limner_render.export_frame(depsgraph.scene, folder)
    return limner_render.scene_description(depsgraph, glb, *limner_render.render_size(depsgraph.scene))


def timed(function, folder):
    start = time.perf_counter()
    function(folder)
    return time.perf_counter() - start


def main():
    import limner_render
    limner_render.register()
    bpy.context.scene.render.engine = "LIMNER"
    triangles = build_scene()
    with tempfile.TemporaryDirectory() as folder:
        scene = addon_export(folder)
        objects = scene.info()["objects"]
        assert sum(o["triangles"] for o in objects) == triangles, (objects, triangles)
        gltf_export(folder)
        gltf, description, addon = [], [], []
        for _ in range(RUNS):
            gltf.append(timed(gltf_export, folder))
            description.append(timed(addon_description, folder))
            addon.append(timed(addon_export, folder))
    load = os.getloadavg()[0]
    print(f"blender add-on export vs Blender's glTF export, {triangles} triangles, {RUNS} runs each, interleaved "
          f"(medians; load average {load:.2f} on {os.cpu_count()} cores)")
    print(f"  {'gltf':28} {statistics.median(gltf) * 1000:8.1f} ms  (min {min(gltf) * 1000:.1f})")
    for name, times in [("add-on export + description", description), ("add-on, + limner.Scene load", addon)]:
        print(f"  {name:28} {statistics.median(times) * 1000:8.1f} ms  (min {min(times) * 1000:.1f})"
              f"  ratio {statistics.median(times) / statistics.median(gltf):.3f}")


main()
