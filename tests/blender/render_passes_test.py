"""limner's AOVs as Blender render passes, headless: blender -b --factory-startup --python tests/blender/render_passes_test.py
(ctest's Blender.RenderPasses, with PYTHONPATH naming build/python).

The factory cube (Pass Index 5) rendered by the limner engine with the view
layer's Depth, Normal and Object Index passes and the AOV pass P. The
compositor's Render Layers node feeds each pass to a File Output node (float
EXR), so what is read back is what the compositor saw. Each must equal the
AOV the Python module renders for the same scene, and, independently of
limner, the centre pixel must show the cube as Blender's camera sees it: the
rays through the pixel's corners, from the camera's own frame, hit the cube
[-1, 1]³ at distances around the one Depth says, around the point P says, on
the face whose normal Normal says; IndexOB is 5 on the cube and 0 on the
world. The module's N and P are in limner's world, glTF's Y up; the passes
in Blender's (x, −z, y)."""
import json
import os
import pathlib
import struct
import sys
import tempfile

import bpy
import numpy
from mathutils import Vector

REPO = pathlib.Path(__file__).resolve().parents[2]
sys.path.insert(0, str(REPO / "blender"))
WIDTH, HEIGHT = 48, 36
PASSES = {"Depth": "Z", "Normal": "N", "IndexOB": "objectid", "P": "P"}


def main():
    import limner_render
    limner_render.register()
    scene = bpy.context.scene
    scene.render.engine = "LIMNER"
    scene.render.resolution_x, scene.render.resolution_y, scene.render.resolution_percentage = WIDTH, HEIGHT, 100
    scene.limner.look = "phong"
    scene.limner.spp = 1
    scene.limner.aovs = "P"
    layer = bpy.context.view_layer
    layer.use_pass_z = layer.use_pass_normal = layer.use_pass_object_index = True
    cube = bpy.data.objects["Cube"]
    cube.pass_index = 5

    with tempfile.TemporaryDirectory() as folder:
        passes = composited_passes(scene, folder)
        image = limner_render.limner_scene(bpy.context.evaluated_depsgraph_get(), folder).render(
            aovs=list(PASSES.values()))
        for name, aov in PASSES.items():
            expected = image[aov]
            if name == "IndexOB":
                expected = numpy.where(expected > 0, 5.0, 0.0)  # the only object is the cube
            elif aov in ("N", "P"):
                expected = limner_render.passes.blender_axes(expected)
            got = passes[name][..., :expected.shape[2]]
            assert numpy.allclose(got, expected, atol=1e-5), \
                f"pass {name} differs from AOV {aov} by up to {numpy.abs(got - expected).max()}"

    x, y = WIDTH // 2, HEIGHT // 2  # from the top
    eye, corners = camera_rays(scene, x, y)
    centre_hit = box_hit(eye, (corners[0] + corners[2]) / 2)
    assert centre_hit is not None, "the centre pixel's ray should hit the cube"
    distances = [box_hit(eye, corner)[0] for corner in corners]
    depth = passes["Depth"][y, x, 0]
    assert min(distances) - 1e-4 <= depth <= max(distances) + 1e-4, f"Depth {depth} outside {distances}"
    point = Vector(passes["P"][y, x, :3])
    footprint = max((box_hit(eye, corner)[1] - centre_hit[1]).length for corner in corners)
    assert (point - centre_hit[1]).length <= footprint + 1e-4, f"P {point} is not the cube's point {centre_hit[1]}"
    assert abs((point - eye).length - depth) < 1e-3, "Depth should be P's distance from the eye"
    normal = Vector(passes["Normal"][y, x, :3])
    assert (normal - centre_hit[2]).length < 1e-3, f"Normal {normal} is not the face's {centre_hit[2]}"
    assert passes["IndexOB"][y, x, 0] == 5 and passes["IndexOB"][0, 0, 0] == 0, "IndexOB should be 5 on the cube"
    print(f"limner render passes: Depth, Normal, IndexOB and P reach the compositor as the module's AOVs; "
          f"centre: depth {depth:.4f} in [{min(distances):.4f}, {max(distances):.4f}], normal {tuple(normal)}")
    check_vector(scene, cube)
    check_cryptomatte(scene)


def check_cryptomatte(scene):
    """A sphere beside the cube, the CryptoObject passes on: Blender's own Cryptomatte node, reading the passes and
    the manifest the engine stamps on the render result, cuts the cube's matte, which must be where the module's
    objectid is the cube's (1 sample a pixel: the coverage is 0 or 1), and the sphere's likewise."""
    import limner_render
    bpy.ops.mesh.primitive_uv_sphere_add(radius=0.8, location=(0.0, -2.2, 0.0))
    bpy.context.active_object.name = "Ball"
    bpy.context.view_layer.use_pass_cryptomatte_object = True
    scene.limner.aovs = ""
    layer = bpy.context.view_layer
    layer.use_pass_z = layer.use_pass_normal = layer.use_pass_vector = False
    PASSES.clear()
    tree = scene.node_tree
    mattes = {}
    with tempfile.TemporaryDirectory() as folder:
        for name in ("Cube", "Ball"):
            for node in list(tree.nodes):
                tree.nodes.remove(node)
            layers = tree.nodes.new("CompositorNodeRLayers")
            crypto = tree.nodes.new("CompositorNodeCryptomatteV2")
            crypto.source = "RENDER"
            crypto.scene = scene
            crypto.layer_name = f"{layer.name}.CryptoObject"
            crypto.matte_id = name
            tree.links.new(layers.outputs["Image"], crypto.inputs["Image"])
            output = tree.nodes.new("CompositorNodeOutputFile")
            output.base_path = folder
            output.format.file_format = "OPEN_EXR"
            output.format.color_depth = "32"
            output.file_slots.clear()
            output.file_slots.new(name)
            tree.links.new(crypto.outputs["Matte"], output.inputs[name])
            composite = tree.nodes.new("CompositorNodeComposite")
            tree.links.new(layers.outputs["Image"], composite.inputs["Image"])
            bpy.ops.render.render()
            image = bpy.data.images.load(os.path.join(folder, f"{name}{scene.frame_current:04d}.exr"))
            mattes[name] = numpy.array(image.pixels[:], dtype=numpy.float32).reshape(HEIGHT, WIDTH, 4)[::-1, :, 0]
            bpy.data.images.remove(image)
        limner_scene = limner_render.limner_scene(bpy.context.evaluated_depsgraph_get(), folder)
        ids = limner_scene.render(scene.frame_current, aovs=["objectid"])["objectid"][..., 0]
        objects = [o["name"] for o in limner_scene.info()["objects"]]
    for name, matte in mattes.items():
        expected = (ids == 1 + objects.index(name)).astype(numpy.float32)
        assert expected.sum() > 20, f"{name} should be seen"
        assert numpy.abs(matte - expected).max() < 1e-4, f"{name}'s matte differs from its objectid region"
    print(f"limner Cryptomatte passes: Blender's Cryptomatte node cuts Cube ({int(mattes['Cube'].sum())} pixels) and "
          f"Ball ({int(mattes['Ball'].sum())}) as the objectid AOV has them")
    check_manifest(scene, layer.name)


def check_manifest(scene, view_layer):
    """The manifest the engine stamps reaches the multilayer EXR Blender writes, under the key the specification
    gives Blender's layer name, with each name's MurmurHash3 ID (computed here from the specification)."""
    for node in list(scene.node_tree.nodes):
        scene.node_tree.nodes.remove(node)
    scene.use_nodes = False
    scene.render.image_settings.file_format = "OPEN_EXR_MULTILAYER"
    with tempfile.TemporaryDirectory() as folder:
        scene.render.filepath = os.path.join(folder, "layers.exr")
        bpy.ops.render.render(write_still=True)
        attributes = exr_string_attributes(scene.render.filepath)
    layer_name = f"{view_layer}.CryptoObject"
    key = f"cryptomatte/{murmur3_32(layer_name.encode()):08x}"[:len("cryptomatte/") + 7]
    assert attributes.get(key + "/name") == layer_name, sorted(attributes)
    assert attributes[key + "/hash"] == "MurmurHash3_32"
    manifest = json.loads(attributes[key + "/manifest"])
    assert manifest == {name: f"{cryptomatte_id_bits(name):08x}" for name in ("Ball", "Cube")}, manifest
    print(f"limner Cryptomatte manifest: in Blender's EXR under {key}: {manifest}")


def exr_string_attributes(path):
    """The string attributes of an OpenEXR file's (first) header, read by the file layout's specification."""
    data = pathlib.Path(path).read_bytes()
    assert data[:4] == b"\x76\x2f\x31\x01"
    position, attributes = 8, {}
    while data[position] != 0:
        name_end = data.index(b"\0", position)
        type_end = data.index(b"\0", name_end + 1)
        size = struct.unpack("<i", data[type_end + 1:type_end + 5])[0]
        value = data[type_end + 5:type_end + 5 + size]
        if data[name_end + 1:type_end] == b"string":
            attributes[data[position:name_end].decode()] = value.decode()
        position = type_end + 5 + size
    return attributes


def murmur3_32(data, seed=0):
    """MurmurHash3_x86_32, the Cryptomatte specification's hash."""
    def rotl(x, r):
        return ((x << r) | (x >> (32 - r))) & 0xFFFFFFFF
    c1, c2, h = 0xCC9E2D51, 0x1B873593, seed
    blocks = len(data) // 4
    for i in range(blocks):
        k = struct.unpack("<I", data[4 * i:4 * i + 4])[0]
        k = (rotl((k * c1) & 0xFFFFFFFF, 15) * c2) & 0xFFFFFFFF
        h = (rotl(h ^ k, 13) * 5 + 0xE6546B64) & 0xFFFFFFFF
    tail, k = data[4 * blocks:], 0
    for i, byte in enumerate(tail):
        k |= byte << (8 * i)
    if tail:
        h ^= (rotl((k * c1) & 0xFFFFFFFF, 15) * c2) & 0xFFFFFFFF
    h ^= len(data)
    for shift, multiplier in [(16, 0x85EBCA6B), (13, 0xC2B2AE35)]:
        h = ((h ^ (h >> shift)) * multiplier) & 0xFFFFFFFF
    return h ^ (h >> 16)


def cryptomatte_id_bits(name):
    """The specification's float ID of a name, as bits: the hash with its exponent kept normal and finite."""
    h = murmur3_32(name.encode())
    exponent = min(max((h >> 23) & 0xFF, 1), 254)
    return (h & 0x807FFFFF) | (exponent << 23)


def check_vector(scene, cube):
    """The cube moving +x one unit a frame (linear keys at frames 1 and 3), frame 2 rendered with the Vector pass
    and the AOV pass motion: both must be the module's motion AOV, and at the centre pixel the projection, by Blender's own camera, of the
    cube's point there (the P pass) one frame before and after: (before − now, now − after) in pixels, y up."""
    from bpy_extras.object_utils import world_to_camera_view
    import limner_render
    for frame, x in [(1, -1.0), (3, 1.0)]:
        cube.location.x = x
        cube.keyframe_insert("location", index=0, frame=frame)
    for curve in cube.animation_data.action.fcurves:
        for key in curve.keyframe_points:
            key.interpolation = "LINEAR"
    scene.frame_start, scene.frame_end = 1, 3
    scene.frame_set(2)
    bpy.context.view_layer.use_pass_vector = True
    scene.limner.aovs = "P, motion"
    PASSES.update(Vector="motion", motion="motion")
    with tempfile.TemporaryDirectory() as folder:
        passes = composited_passes(scene, folder)
        image = limner_render.limner_scene(bpy.context.evaluated_depsgraph_get(), folder, animated=True).render(
            2, aovs=["motion"])
    # The compositor's vector sockets carry X, Y, Z of Vector (W reaches Vector Blur only); the motion pass all four.
    for name, channels in [("Vector", 3), ("motion", 4)]:
        difference = numpy.abs(passes[name][..., :channels] - image["motion"][..., :channels]).max()
        assert difference < 1e-4, f"{name} differs from the motion AOV by up to {difference}"
    x, y = WIDTH // 2, HEIGHT // 2
    now = Vector(passes["P"][y, x, :3])

    def pixel(point):
        u, v, _ = world_to_camera_view(scene, scene.camera, point)
        return Vector((u * WIDTH, v * HEIGHT))

    step = Vector((1.0, 0.0, 0.0))
    expected = list(pixel(now - step) - pixel(now)) + list(pixel(now) - pixel(now + step))
    got = passes["motion"][y, x]
    assert max(abs(g - e) for g, e in zip(got, expected)) < 0.05, f"Vector {list(got)}, projected {expected}"
    assert abs(got[0]) > 1, "the cube moves several pixels a frame"
    print(f"limner Vector pass: the module's motion; at the centre {[round(float(v), 3) for v in got]}, "
          f"projected by Blender's camera {[round(v, 3) for v in expected]}")


def composited_passes(scene, folder):
    """Each pass as the compositor's File Output node writes it (float EXR), (height, width, 4), top row first."""
    scene.use_nodes = True
    tree = scene.node_tree
    for node in list(tree.nodes):
        tree.nodes.remove(node)
    layers = tree.nodes.new("CompositorNodeRLayers")
    output = tree.nodes.new("CompositorNodeOutputFile")
    output.base_path = folder
    output.format.file_format = "OPEN_EXR"
    output.format.color_depth = "32"
    output.format.color_mode = "RGBA"  # Vector has four channels
    output.file_slots.clear()
    for name in PASSES:
        output.file_slots.new(name)
        tree.links.new(layers.outputs[name], output.inputs[name])
    composite = tree.nodes.new("CompositorNodeComposite")
    tree.links.new(layers.outputs["Image"], composite.inputs["Image"])
    bpy.ops.render.render()
    passes = {}
    for name in PASSES:
        path = os.path.join(folder, f"{name}{scene.frame_current:04d}.exr")
        image = bpy.data.images.load(path)
        image.colorspace_settings.name = "Non-Color"
        values = numpy.array(image.pixels[:], dtype=numpy.float32).reshape(HEIGHT, WIDTH, 4)
        bpy.data.images.remove(image)
        passes[name] = values[::-1]
    return passes


def camera_rays(scene, x, y):
    """The camera's eye and the world-space points of pixel (x, y from the top)'s four corners on its frame."""
    camera = scene.camera
    frame = [camera.matrix_world @ v for v in camera.data.view_frame(scene=scene)]  # top right, bottom right, bottom left, top left
    top_right, bottom_right, bottom_left, top_left = frame

    def at(u, v):  # u from the left, v from the top, in [0, 1]
        top = top_left + (top_right - top_left) * u
        bottom = bottom_left + (bottom_right - bottom_left) * u
        return top + (bottom - top) * v

    corners = [at(x / WIDTH, y / HEIGHT), at((x + 1) / WIDTH, y / HEIGHT), at((x + 1) / WIDTH, (y + 1) / HEIGHT),
               at(x / WIDTH, (y + 1) / HEIGHT)]
    return camera.matrix_world.translation.copy(), corners


def box_hit(eye, through):
    """(distance, point, outward normal) where the ray from `eye` through `through` enters [-1, 1]³, or None."""
    direction = (through - eye).normalized()
    near, far, axis = -1e30, 1e30, 0
    for a in range(3):
        if abs(direction[a]) < 1e-12:
            continue
        t0, t1 = (-1 - eye[a]) / direction[a], (1 - eye[a]) / direction[a]
        if min(t0, t1) > near:
            near, axis = min(t0, t1), a
        far = min(far, max(t0, t1))
    if near > far or near < 0:
        return None
    normal = Vector((0, 0, 0))
    normal[axis] = -1.0 if direction[axis] > 0 else 1.0
    return near, eye + direction * near, normal


main()  # an exception exits Blender with 1 (--python-exit-code 1)
