#!/usr/bin/env python3
"""Writes knot.obj: a tube around a (2,3) torus knot, quads only, for the
mesh-file example (`limner render examples/assets/knot.obj`)."""
import math

n, m, tube = 96, 16, 0.18

def centre(t):
    return ((2 + math.cos(3 * t)) * math.cos(2 * t) * 0.5, math.sin(3 * t) * 0.5,
            (2 + math.cos(3 * t)) * math.sin(2 * t) * 0.5)

def normalised(v):
    length = math.sqrt(sum(x * x for x in v))
    return [x / length for x in v]

def cross(a, b):
    return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]

vertices, faces = [], []
for i in range(n):
    t = 2 * math.pi * i / n
    p, q = centre(t), centre(t + 1e-3)
    tangent = normalised([q[k] - p[k] for k in range(3)])
    normal = normalised(cross(tangent, [0, 1, 0]))
    binormal = cross(tangent, normal)
    for j in range(m):
        a = 2 * math.pi * j / m
        vertices.append([p[k] + tube * (math.cos(a) * normal[k] + math.sin(a) * binormal[k]) for k in range(3)])
for i in range(n):
    for j in range(m):
        a, b = i * m + j, i * m + (j + 1) % m
        c, d = ((i + 1) % n) * m + (j + 1) % m, ((i + 1) % n) * m + j
        faces.append((a + 1, d + 1, c + 1, b + 1))
with open("knot.obj", "w") as f:
    f.write("# A (2,3) torus knot tube, written by limner's examples/assets/make_knot_obj.py\n")
    for v in vertices:
        f.write("v %.6f %.6f %.6f\n" % tuple(v))
    for quad in faces:
        f.write("f %d %d %d %d\n" % quad)
print("wrote knot.obj:", len(vertices), "vertices,", len(faces), "quads")
