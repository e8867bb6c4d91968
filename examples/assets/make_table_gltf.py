#!/usr/bin/env python3
"""Writes table.gltf: a small glTF 2.0 scene made for limner's examples and docs —
a table (a top and four legs instancing one cube mesh under a parent node), a
perspective camera with the 16:9 aspect ratio Blender would export, and
KHR_lights_punctual sun and spot lights. Run: python3 make_table_gltf.py"""
import base64, json, math, struct

# A unit cube (−0.5..0.5) with per-face normals: 24 vertices, 12 triangles.
faces = [((1, 0, 0), (0, 1, 0), (0, 0, 1)), ((-1, 0, 0), (0, 0, 1), (0, 1, 0)),
         ((0, 1, 0), (0, 0, 1), (1, 0, 0)), ((0, -1, 0), (1, 0, 0), (0, 0, 1)),
         ((0, 0, 1), (1, 0, 0), (0, 1, 0)), ((0, 0, -1), (0, 1, 0), (1, 0, 0))]
positions, normals, indices = [], [], []
for n, a, b in faces:
    base = len(positions)
    for sa, sb in ((-1, -1), (1, -1), (1, 1), (-1, 1)):
        positions.append(tuple(0.5 * n[k] + 0.5 * sa * a[k] + 0.5 * sb * b[k] for k in range(3)))
        normals.append(n)
    indices += [base, base + 1, base + 2, base, base + 2, base + 3]
blob = b"".join(struct.pack("<3f", *p) for p in positions) + b"".join(struct.pack("<3f", *n) for n in normals)
index_offset = len(blob)
blob += b"".join(struct.pack("<H", i) for i in indices)
while len(blob) % 4:
    blob += b"\0"

def look_at_quaternion(eye, target):
    # Rotation taking the camera's −Z to (target − eye) with +Y kept up.
    fx, fy, fz = (target[i] - eye[i] for i in range(3))
    yaw = math.atan2(-fx, -fz)
    pitch = math.atan2(fy, math.hypot(fx, fz))
    cy, sy, cp, sp = math.cos(yaw / 2), math.sin(yaw / 2), math.cos(pitch / 2), math.sin(pitch / 2)
    # q = q_yaw(Y) * q_pitch(X)
    return [cy * sp, sy * cp, -sy * sp, cy * cp]

eye = (3.2, 2.4, 4.2)
gltf = {
    "asset": {"version": "2.0", "generator": "limner examples/assets/make_table_gltf.py"},
    "extensionsUsed": ["KHR_lights_punctual"],
    "extensions": {"KHR_lights_punctual": {"lights": [
        {"name": "sun", "type": "directional", "color": [1.0, 0.95, 0.85], "intensity": 1.0},
        {"name": "spot", "type": "spot", "color": [0.7, 0.8, 1.0], "intensity": 12.0,
         "spot": {"innerConeAngle": 0.3, "outerConeAngle": 0.6}}]}},
    "scene": 0,
    "scenes": [{"nodes": [0, 6, 7, 8]}],
    "nodes": [
        {"name": "table", "translation": [0, 0.0, 0], "rotation": [0, math.sin(0.3), 0, math.cos(0.3)], "children": [1, 2, 3, 4, 5]},
        {"name": "top", "mesh": 0, "translation": [0, 1.0, 0], "scale": [2.0, 0.12, 1.2]},
        {"name": "leg 1", "mesh": 0, "translation": [0.85, 0.47, 0.5], "scale": [0.1, 0.94, 0.1]},
        {"name": "leg 2", "mesh": 0, "translation": [-0.85, 0.47, 0.5], "scale": [0.1, 0.94, 0.1]},
        {"name": "leg 3", "mesh": 0, "translation": [0.85, 0.47, -0.5], "scale": [0.1, 0.94, 0.1]},
        {"name": "leg 4", "mesh": 0, "translation": [-0.85, 0.47, -0.5], "scale": [0.1, 0.94, 0.1]},
        {"name": "camera", "camera": 0, "translation": list(eye), "rotation": look_at_quaternion(eye, (0, 0.6, 0))},
        {"name": "sun", "rotation": [-0.3826834, 0.3, 0, 0.8733046],
         "extensions": {"KHR_lights_punctual": {"light": 0}}},
        {"name": "spot", "translation": [-1.5, 3.0, 1.0], "rotation": [-0.6, -0.2, -0.1, 0.77],
         "extensions": {"KHR_lights_punctual": {"light": 1}}},
    ],
    "cameras": [{"name": "camera", "type": "perspective",
                 "perspective": {"yfov": 0.6, "aspectRatio": 16 / 9, "znear": 0.1, "zfar": 100}}],
    "meshes": [{"name": "cube", "primitives": [{"attributes": {"POSITION": 0, "NORMAL": 1}, "indices": 2}]}],
    "buffers": [{"byteLength": len(blob), "uri": "data:application/octet-stream;base64," + base64.b64encode(blob).decode()}],
    "bufferViews": [
        {"buffer": 0, "byteOffset": 0, "byteLength": 24 * 12, "target": 34962},
        {"buffer": 0, "byteOffset": 24 * 12, "byteLength": 24 * 12, "target": 34962},
        {"buffer": 0, "byteOffset": index_offset, "byteLength": 2 * len(indices), "target": 34963}],
    "accessors": [
        {"bufferView": 0, "componentType": 5126, "count": 24, "type": "VEC3", "min": [-0.5] * 3, "max": [0.5] * 3},
        {"bufferView": 1, "componentType": 5126, "count": 24, "type": "VEC3"},
        {"bufferView": 2, "componentType": 5123, "count": len(indices), "type": "SCALAR"}],
}
# Normalise the hand-written light quaternions.
for node in gltf["nodes"]:
    if "rotation" in node:
        q = node["rotation"]
        length = math.sqrt(sum(c * c for c in q))
        node["rotation"] = [c / length for c in q]
with open("table.gltf", "w") as f:
    json.dump(gltf, f, indent=1)
print("wrote table.gltf")
