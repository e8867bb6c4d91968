#!/usr/bin/env python3
"""Writes the fuzzers' seed corpora and dictionaries from examples/ and the tests.

    fuzz/make_seed_corpus.py OUT      -> OUT/<target>/seed-*, OUT/<target>.dict

Nothing third-party: the scenes and assets of examples/, the frame lists and
--set arguments the tests and docs use, and small glTF / OBJ / PLY / STL files
written here the way tests/support/gltf_builder.h and the mesh import tests
write theirs. libFuzzer adds what it finds to the same folders.
"""
import base64
import glob
import json
import os
import re
import struct
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def write(folder, name, data):
    os.makedirs(folder, exist_ok=True)
    with open(os.path.join(folder, name), "wb") as f:
        f.write(data if isinstance(data, bytes) else data.encode())


def json_keys(value, out):
    if isinstance(value, dict):
        for key, child in value.items():
            out.add(key)
            json_keys(child, out)
    elif isinstance(value, list):
        for child in value:
            json_keys(child, out)
    elif isinstance(value, str) and len(value) < 40:
        out.add(value)


def write_dict(path, words):
    with open(path, "w") as f:
        for word in sorted(words):
            escaped = "".join(c if c.isprintable() and c not in '"\\' else "\\x%02x" % ord(c) for c in word)
            f.write('"%s"\n' % escaped)


def example_scenes():
    scenes = {}
    for file in sorted(glob.glob(os.path.join(ROOT, "examples", "**", "*.json"), recursive=True)):
        with open(file) as f:
            scenes[os.path.relpath(file, os.path.join(ROOT, "examples"))] = f.read()
    return scenes


def set_arguments():
    """The --set arguments the tests and docs give."""
    found = set()
    for pattern in ("tests/**/*.cpp", "docs/*.md", "README.md"):
        for file in glob.glob(os.path.join(ROOT, pattern), recursive=True):
            with open(file, errors="replace") as f:
                found.update(re.findall(r"--set ([a-z_][a-z_.0-9]*=[^\"` \\]+)", f.read()))
    return sorted(found)


# ---- glTF: one triangle with normals, a node, a camera, a light and an animation.
def triangle_gltf():
    positions = struct.pack("<9f", 0, 0, 0, 1, 0, 0, 0, 1, 0)
    normals = struct.pack("<9f", 0, 0, 1, 0, 0, 1, 0, 0, 1)
    indices = struct.pack("<3H", 0, 1, 2) + b"\0\0"
    times = struct.pack("<2f", 0, 1)
    moves = struct.pack("<6f", 0, 0, 0, 0, 1, 0)
    binary = positions + normals + indices + times + moves
    views, offset = [], 0
    for chunk in (positions, normals, indices, times, moves):
        views.append({"buffer": 0, "byteOffset": offset, "byteLength": len(chunk)})
        offset += len(chunk)
    doc = {
        "asset": {"version": "2.0"},
        "scene": 0,
        "scenes": [{"nodes": [0, 1, 2]}],
        "nodes": [
            {"mesh": 0, "translation": [0, 0.5, 0], "rotation": [0, 0, 0, 1], "scale": [1, 1, 1]},
            {"camera": 0, "translation": [0, 0, 3]},
            {"extensions": {"KHR_lights_punctual": {"light": 0}}, "matrix": [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 2, 0, 1]},
        ],
        "meshes": [{"primitives": [{"attributes": {"POSITION": 0, "NORMAL": 1}, "indices": 2}]}],
        "cameras": [{"type": "perspective", "perspective": {"yfov": 0.7, "znear": 0.1, "aspectRatio": 1.5}}],
        "extensionsUsed": ["KHR_lights_punctual"],
        "extensions": {"KHR_lights_punctual": {"lights": [{"type": "point", "intensity": 5}]}},
        "animations": [{"channels": [{"sampler": 0, "target": {"node": 0, "path": "translation"}}],
                        "samplers": [{"input": 3, "output": 4, "interpolation": "LINEAR"}]}],
        "buffers": [{"byteLength": len(binary)}],
        "bufferViews": views,
        "accessors": [
            {"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3", "min": [0, 0, 0], "max": [1, 1, 0]},
            {"bufferView": 1, "componentType": 5126, "count": 3, "type": "VEC3"},
            {"bufferView": 2, "componentType": 5123, "count": 3, "type": "SCALAR"},
            {"bufferView": 3, "componentType": 5126, "count": 2, "type": "SCALAR", "min": [0], "max": [1]},
            {"bufferView": 4, "componentType": 5126, "count": 2, "type": "VEC3"},
        ],
    }
    return doc, binary


def gltf_text(doc, binary):
    doc = json.loads(json.dumps(doc))
    doc["buffers"][0]["uri"] = "data:application/octet-stream;base64," + base64.b64encode(binary).decode()
    return json.dumps(doc, indent=1)


def glb(doc, binary):
    text = json.dumps(doc).encode()
    text += b" " * (-len(text) % 4)
    binary += b"\0" * (-len(binary) % 4)
    body = struct.pack("<II", len(text), 0x4E4F534A) + text + struct.pack("<II", len(binary), 0x004E4942) + binary
    return b"glTF" + struct.pack("<II", 2, 12 + len(body)) + body


# ---- Mesh files: a unit quad (two triangles) in each format.
QUAD = [(0, 0, 0), (1, 0, 0), (1, 1, 0), (0, 1, 0)]
TRIANGLES = [(0, 1, 2), (0, 2, 3)]


def obj_quad():
    lines = ["# a unit quad", "o quad"] + ["v %g %g %g" % p for p in QUAD]
    lines += ["vt 0 0", "vt 1 0", "vt 1 1", "vt 0 1", "vn 0 0 1", "f 1/1/1 2/2/1 3/3/1 4/4/1"]
    return "\n".join(lines) + "\n"


def ply_ascii():
    head = ["ply", "format ascii 1.0", "element vertex 4", "property float x", "property float y", "property float z",
            "element face 2", "property list uchar int vertex_indices", "end_header"]
    return "\n".join(head + ["%g %g %g" % p for p in QUAD] + ["3 %d %d %d" % t for t in TRIANGLES]) + "\n"


def ply_binary():
    head = ("ply\nformat binary_little_endian 1.0\nelement vertex 4\nproperty float x\nproperty float y\n"
            "property float z\nelement face 2\nproperty list uchar int vertex_indices\nend_header\n").encode()
    body = b"".join(struct.pack("<3f", *p) for p in QUAD) + b"".join(struct.pack("<B3i", 3, *t) for t in TRIANGLES)
    return head + body


def stl_ascii():
    out = ["solid quad"]
    for t in TRIANGLES:
        out += ["facet normal 0 0 1", " outer loop"] + ["  vertex %g %g %g" % QUAD[i] for i in t] + [" endloop", "endfacet"]
    return "\n".join(out + ["endsolid quad"]) + "\n"


def stl_binary():
    body = b"".join(struct.pack("<3f", 0, 0, 1) + b"".join(struct.pack("<3f", *QUAD[i]) for i in t) + b"\0\0"
                    for t in TRIANGLES)
    return b"binary quad".ljust(80, b" ") + struct.pack("<I", len(TRIANGLES)) + body


# ---- HTTP requests for the preview server.
SEPARATOR = "\r\n--next-request--\r\n"


def get(path):
    return "GET %s HTTP/1.1\r\nHost: 127.0.0.1:8080\r\n\r\n" % path


def post(path, body):
    data = json.dumps(body)
    return ("POST %s HTTP/1.1\r\nHost: 127.0.0.1:8080\r\nContent-Type: application/json\r\n"
            "Content-Length: %d\r\n\r\n%s" % (path, len(data.encode()), data))


def main():
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    out = sys.argv[1]
    scenes = example_scenes()
    overrides = set_arguments()

    # Scene loader: every example, and with the --set arguments of the tests and docs.
    scene_words = set()
    for name, text in scenes.items():
        write(os.path.join(out, "scene_loader"), "seed-" + name.replace("/", "-"), text)
        json_keys(json.loads(text), scene_words)
    for i, assignment in enumerate(overrides):
        base = scenes["basics/primitives.json"] if not assignment.startswith("styles.") else scenes["serve/two-looks.json"]
        write(os.path.join(out, "scene_loader"), "seed-set-%02d" % i, base + "\n--set " + assignment)
        scene_words.add(assignment.split("=")[0])
    write_dict(os.path.join(out, "scene_loader.dict"), scene_words | {"builtin:", "--set ", "true", "false", "null"})

    # glTF importer: the table example, and the triangle as .gltf and .glb.
    with open(os.path.join(ROOT, "examples", "assets", "table.gltf")) as f:
        table = f.read()
    doc, binary = triangle_gltf()
    write(os.path.join(out, "gltf_importer"), "seed-table.gltf", table)
    write(os.path.join(out, "gltf_importer"), "seed-triangle.gltf", gltf_text(doc, binary))
    write(os.path.join(out, "gltf_importer"), "seed-triangle.glb", glb(doc, binary))
    gltf_words = set()
    json_keys(json.loads(table), gltf_words)
    json_keys(doc, gltf_words)
    write_dict(os.path.join(out, "gltf_importer.dict"),
               {w for w in gltf_words if not w.startswith("data:")} | {"glTF", "JSON", "BIN\x00", "data:application/octet-stream;base64,",
                                                                        "STEP", "CUBICSPLINE", "orthographic", "spot", "directional"})

    # Mesh files: the first byte names the format (fuzz/mesh_file_importer_fuzzer.cpp).
    with open(os.path.join(ROOT, "examples", "assets", "knot.obj")) as f:
        knot = f.read()
    mesh = os.path.join(out, "mesh_file_importer")
    write(mesh, "seed-knot.obj", "o" + knot[:4000])  # the first few hundred vertices and faces
    write(mesh, "seed-quad.obj", "o" + obj_quad())
    write(mesh, "seed-quad-ascii.ply", "p" + ply_ascii())
    write(mesh, "seed-quad-binary.ply", b"p" + ply_binary())
    write(mesh, "seed-quad-ascii.stl", "s" + stl_ascii())
    write(mesh, "seed-quad-binary.stl", b"s" + stl_binary())

    # Preview server: the page, the API and an edit followed by its preview and a save.
    serve = os.path.join(out, "serve_request")
    small = {"render": {"width": 32, "height": 24, "spp": 1},
             "objects": [{"mesh": "builtin:cube", "style": "clay", "transform": {"rotate": [0, 30, 0]}}],
             "styles": {"clay": {"look": "phong", "diffuse_color": "#8a5ac0"}}}
    write(serve, "seed-page", get("/"))
    write(serve, "seed-scene", get("/api/scene"))
    write(serve, "seed-preview", get("/api/preview?generation=1&level=0&view=color"))
    write(serve, "seed-edit-preview-save", SEPARATOR.join([
        post("/api/scene", {"document": small}), get("/api/preview?generation=2&level=1&view=aov:N"),
        post("/api/save", {"path": "saved.json", "overwrite": False}), get("/api/scene")]))
    # The looks of three examples on a cube: preparing the examples' own
    # meshes takes seconds on the sanitizer build, too slow to fuzz.
    for name in ("serve/two-looks.json", "watercolor/fig03-wash.json", "painterly/layers.json"):
        scene = json.loads(scenes[name])
        scene["render"].update({"width": 32, "height": 24, "spp": 1})
        scene.pop("import", None)
        scene["objects"] = [{"mesh": "builtin:cube", "style": style} for style in scene["styles"]][:2]
        write(serve, "seed-edit-" + os.path.basename(name), SEPARATOR.join([
            post("/api/scene", {"document": scene}), get("/api/preview?generation=2&level=0&view=layer:0")]))
    serve_words = scene_words | {"GET ", "POST ", "HEAD ", " HTTP/1.1\r\n", "Host: ", "localhost", "127.0.0.1",
                                 "Content-Type: application/json\r\n", "Content-Length: ", "Transfer-Encoding: chunked\r\n",
                                 "/api/scene", "/api/preview?", "/api/save", "generation=", "level=", "view=", "aov:",
                                 "layer:", "document", "path", "overwrite", SEPARATOR}
    write_dict(os.path.join(out, "serve_request.dict"), serve_words)

    # Frame lists: those of the frame-list and sequence tests, good and bad.
    frames = set()
    with open(os.path.join(ROOT, "tests", "io", "frame_list_test.cpp")) as f:
        text = f.read()
    # The strings the test parses: parse("1-48"), and its list of malformed specs.
    frames.update(re.findall(r'parse\("([^"]*)"\)', text))
    for block in re.findall(r"for \(const (?:char\*|std::string) spec : \{([^}]*)\}", text):
        frames.update(re.findall(r'"([^"]*)"', block))
    for file in glob.glob(os.path.join(ROOT, "tests", "app", "*.cpp")):
        with open(file, errors="replace") as f:
            frames.update(re.findall(r'--frames ([0-9][0-9,x-]*)', f.read()))
    for i, spec in enumerate(sorted(frames)):
        write(os.path.join(out, "frame_list"), "seed-%02d" % i, spec)
    write_dict(os.path.join(out, "frame_list.dict"), {"-", ",", "x", " ", "1000000000", "999999"})


if __name__ == "__main__":
    main()
