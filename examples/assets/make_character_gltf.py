#!/usr/bin/env python3
"""Writes character.gltf: a small skinned figure made for limner's examples —
a capsule body with a head and two arms in one mesh, bound to a skeleton of
hips → spine → chest → head and chest → shoulder → elbow on each side
(JOINTS_0 / WEIGHTS_0, inverse bind matrices), and one animation "wave",
keyed on every frame 1–48 at 24 fps the way Blender exports (frame f at
f/24 s): the body sways, the chest twists, the right arm waves and the head
nods. Run: python3 make_character_gltf.py"""
import base64, json, math, struct

positions, normals, uvs, joints, weights, indices = [], [], [], [], [], []

# Joints: name, parent, rest position (world; joints are not rotated at rest).
skeleton = [("hips", -1, (0, 0.9, 0)), ("spine", 0, (0, 1.4, 0)), ("chest", 1, (0, 1.9, 0)),
            ("head", 2, (0, 2.35, 0)), ("shoulder.L", 2, (0.42, 2.05, 0)), ("elbow.L", 4, (0.95, 2.05, 0)),
            ("shoulder.R", 2, (-0.42, 2.05, 0)), ("elbow.R", 6, (-0.95, 2.05, 0))]


def add_surface(rings, around, point, weight):
    """Rings 1 … rings−1 of `around` vertices closed around, and one vertex at
    each pole (rings 0 and `rings`); point(i, j) → (position, normal, uv)."""
    base = len(positions)

    def emit(i, j):
        p, n, uv = point(i, j)
        positions.append(p)
        normals.append(n)
        uvs.append(uv)
        js, ws = weight(p)
        joints.append(js)
        weights.append(ws)

    emit(0, 0)
    for i in range(1, rings):
        for j in range(around):
            emit(i, j)
    emit(rings, 0)
    ring = lambda i, j: base + 1 + (i - 1) * around + j % around
    last = base + 1 + (rings - 1) * around
    for j in range(around):
        indices.extend([base, ring(1, j + 1), ring(1, j)])
        indices.extend([last, ring(rings - 1, j), ring(rings - 1, j + 1)])
    for i in range(1, rings - 1):
        for j in range(around):
            a, b, c, d = ring(i, j), ring(i, j + 1), ring(i + 1, j), ring(i + 1, j + 1)
            indices.extend([a, c, b, b, c, d])


def capsule(center_axis, start, end, radius, rings, around, weight, sign=1):
    """A capsule from `start` to `end` (start < end) along axis 'y' or 'x' (times `sign`), hemispherical caps."""
    length = end - start

    def point(i, j):
        t = i / rings  # 0 … 1 along the surface: cap, cylinder, cap
        cap = 0.25
        if t < cap:
            a = math.pi / 2 * (1 - t / cap)
            along, r, slope = start - radius * math.sin(a) + radius, radius * math.cos(a), -math.sin(a)
        elif t > 1 - cap:
            a = math.pi / 2 * (t - (1 - cap)) / cap
            along, r, slope = end - radius + radius * math.sin(a), radius * math.cos(a), math.sin(a)
        else:
            along, r, slope = start + radius + (length - 2 * radius) * (t - cap) / (1 - 2 * cap), radius, 0.0
        phi = 2 * math.pi * j / around
        c, s = math.cos(phi), math.sin(phi)
        radial = math.sqrt(max(0.0, 1 - slope * slope))
        if center_axis == "y":
            p = (r * s, along, r * c)
            n = (radial * s, slope, radial * c)
        else:
            p = (sign * along, 2.05 + r * c, r * s)
            n = (sign * slope, radial * c, radial * s)
        return p, n, (j / around, t)

    add_surface(rings, around, point, weight)


def blend(value, stops):
    """Weights of the two joints around `value` among (joint, position) stops, linear between them."""
    if value <= stops[0][1]:
        return (stops[0][0], 0, 0, 0), (1.0, 0, 0, 0)
    for (j0, v0), (j1, v1) in zip(stops, stops[1:]):
        if value <= v1:
            w = (value - v0) / (v1 - v0)
            return (j0, j1, 0, 0), (1 - w, w, 0, 0)
    return (stops[-1][0], 0, 0, 0), (1.0, 0, 0, 0)


capsule("y", 0.55, 2.2, 0.42, 24, 20, lambda p: blend(p[1], [(0, 0.9), (1, 1.4), (2, 1.9)]))
capsule("y", 2.15, 2.85, 0.32, 12, 16, lambda p: ((3, 0, 0, 0), (1.0, 0, 0, 0)))
capsule("x", 0.3, 1.5, 0.13, 16, 10, lambda p: blend(p[0], [(2, 0.35), (4, 0.5), (5, 0.95)]))
capsule("x", 0.3, 1.5, 0.13, 16, 10, lambda p: blend(-p[0], [(2, 0.35), (6, 0.5), (7, 0.95)]), sign=-1)

# Wind every triangle counter-clockwise seen from outside: agreeing with its vertex normals.
for k in range(0, len(indices), 3):
    pa, pb, pc = (positions[indices[k + m]] for m in range(3))
    u = [pb[q] - pa[q] for q in range(3)]
    v = [pc[q] - pa[q] for q in range(3)]
    face = (u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0])
    n = [sum(normals[indices[k + m]][q] for m in range(3)) for q in range(3)]
    if sum(face[q] * n[q] for q in range(3)) < 0:
        indices[k + 1], indices[k + 2] = indices[k + 2], indices[k + 1]

# Animation: keys on frames 1…48 at 24 fps (time f/24), every joint's rotation.
def quat(axis, degrees):
    h = math.radians(degrees) / 2
    s = math.sin(h)
    return (axis[0] * s, axis[1] * s, axis[2] * s, math.cos(h))


def mul(a, b):
    ax, ay, az, aw = a
    bx, by, bz, bw = b
    return (aw * bx + ax * bw + ay * bz - az * by, aw * by - ax * bz + ay * bw + az * bx,
            aw * bz + ax * by - ay * bx + az * bw, aw * bw - ax * bx - ay * by - az * bz)


frames = list(range(1, 49))
times = [f / 24 for f in frames]
phase = [2 * math.pi * (f - 1) / 48 for f in frames]
rotations = {
    "spine": [quat((0, 0, 1), 8 * math.sin(p)) for p in phase],
    "chest": [mul(quat((0, 1, 0), 15 * math.sin(p)), quat((0, 0, 1), 6 * math.sin(p))) for p in phase],
    "head": [quat((1, 0, 0), 12 * math.sin(2 * p)) for p in phase],
    "shoulder.R": [quat((0, 0, 1), -(55 + 25 * math.sin(2 * p))) for p in phase],
    "elbow.R": [quat((0, 0, 1), -(35 + 35 * math.sin(2 * p + 1))) for p in phase],
    "shoulder.L": [quat((0, 0, 1), -20 - 10 * math.sin(p)) for p in phase],
    "elbow.L": [quat((0, 0, 1), -15) for p in phase],
}

# Binary buffer.
blob = bytearray()
views, accessors = [], []


def add(data, fmt, count, kind, component, extra=None, target=None):
    while len(blob) % 4:
        blob.append(0)
    offset = len(blob)
    for item in data:
        blob.extend(struct.pack("<" + fmt, *item) if isinstance(item, (tuple, list)) else struct.pack("<" + fmt, item))
    view = {"buffer": 0, "byteOffset": offset, "byteLength": len(blob) - offset}
    if target:
        view["target"] = target
    views.append(view)
    accessor = {"bufferView": len(views) - 1, "componentType": component, "count": count, "type": kind}
    accessor.update(extra or {})
    accessors.append(accessor)
    return len(accessors) - 1


lo = [min(p[k] for p in positions) for k in range(3)]
hi = [max(p[k] for p in positions) for k in range(3)]
a_pos = add(positions, "3f", len(positions), "VEC3", 5126, {"min": lo, "max": hi}, 34962)
a_nor = add(normals, "3f", len(normals), "VEC3", 5126, None, 34962)
a_uv = add(uvs, "2f", len(uvs), "VEC2", 5126, None, 34962)
a_joi = add(joints, "4B", len(joints), "VEC4", 5121, None, 34962)
a_wei = add(weights, "4f", len(weights), "VEC4", 5126, None, 34962)
a_idx = add(indices, "H", len(indices), "SCALAR", 5123, None, 34963)
ibm = []
for name, parent, (x, y, z) in skeleton:
    ibm.append((1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, -x, -y, -z, 1))  # column-major inverse of a translation
a_ibm = add(ibm, "16f", len(ibm), "MAT4", 5126)
a_time = add(times, "f", len(times), "SCALAR", 5126, {"min": [times[0]], "max": [times[-1]]})

nodes = [{"name": "figure", "mesh": 0, "skin": 0}]
for index, (name, parent, position) in enumerate(skeleton):
    local = position if parent < 0 else tuple(position[k] - skeleton[parent][2][k] for k in range(3))
    nodes.append({"name": name, "translation": list(local)})
for index, (name, parent, position) in enumerate(skeleton):
    if parent >= 0:
        nodes[parent + 1].setdefault("children", []).append(index + 1)

samplers, channels = [], []
for index, (name, parent, position) in enumerate(skeleton):
    if name not in rotations:
        continue
    samplers.append({"input": a_time, "output": add(rotations[name], "4f", len(frames), "VEC4", 5126), "interpolation": "LINEAR"})
    channels.append({"sampler": len(samplers) - 1, "target": {"node": index + 1, "path": "rotation"}})

gltf = {
    "asset": {"version": "2.0", "generator": "limner examples/assets/make_character_gltf.py"},
    "scene": 0,
    "scenes": [{"nodes": [0, 1]}],
    "nodes": nodes,
    "meshes": [{"name": "figure", "primitives": [{"attributes": {"POSITION": a_pos, "NORMAL": a_nor, "TEXCOORD_0": a_uv,
                                                               "JOINTS_0": a_joi, "WEIGHTS_0": a_wei}, "indices": a_idx}]}],
    "skins": [{"name": "skeleton", "joints": list(range(1, len(skeleton) + 1)), "inverseBindMatrices": a_ibm, "skeleton": 1}],
    "animations": [{"name": "wave", "samplers": samplers, "channels": channels}],
    "accessors": accessors,
    "bufferViews": views,
    "buffers": [{"byteLength": len(blob), "uri": "data:application/octet-stream;base64," + base64.b64encode(bytes(blob)).decode()}],
}
with open(__file__.rsplit("/", 1)[0] + "/character.gltf" if "/" in __file__ else "character.gltf", "w") as out:
    json.dump(gltf, out, separators=(",", ":"))
print(len(positions), "vertices,", len(indices) // 3, "triangles")
