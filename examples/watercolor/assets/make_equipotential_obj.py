#!/usr/bin/env python3
"""Writes equipotential.obj, the scientific data set of the watercolor
gallery's Fig. 13 scene: an equipotential surface of the electric potential
of five point charges, phi(x) = sum_i q_i / |x - c_i|, extracted with
marching tetrahedra (each grid cube split into six tetrahedra around its main
diagonal, so neighbouring cubes share faces) and welded through the grid
edges it crosses. Triangles face away from the charges (outward), as limner
expects. Run it from this folder: python3 make_equipotential_obj.py"""
import math

# A central charge with four around it at the corners of a tetrahedron, and a
# weaker fifth off to one side: lobes joined by saddle-shaped necks.
charges = [((0.0, 0.0, 0.0), 1.4)]
for corner in [(1, 1, 1), (1, -1, -1), (-1, 1, -1), (-1, -1, 1)]:
    charges.append((tuple(0.62 * c for c in corner), 1.0))
charges.append(((0.0, 1.4, 0.0), 0.75))
iso = 6.0
lower, upper, n = (-1.5, -1.5, -1.5), (1.5, 2.1, 1.5), 52


def potential(p):
    return sum(q / max(1e-9, math.dist(p, c)) for c, q in charges)


def gradient(p):
    g = [0.0, 0.0, 0.0]
    for c, q in charges:
        d = [p[k] - c[k] for k in range(3)]
        r3 = max(1e-12, sum(x * x for x in d)) ** 1.5
        for k in range(3):
            g[k] -= q * d[k] / r3
    return g


step = [(upper[k] - lower[k]) / n for k in range(3)]
points, values = [], []
for i in range(n + 1):
    for j in range(n + 1):
        for k in range(n + 1):
            p = (lower[0] + i * step[0], lower[1] + j * step[1], lower[2] + k * step[2])
            points.append(p)
            values.append(potential(p))


def grid_index(i, j, k):
    return (i * (n + 1) + j) * (n + 1) + k


# Kuhn's six tetrahedra of the unit cube, all sharing the diagonal 0-7 (corner bits: x=1, y=2, z=4).
tetrahedra = [(0, 1, 3, 7), (0, 3, 2, 7), (0, 2, 6, 7), (0, 6, 4, 7), (0, 4, 5, 7), (0, 5, 1, 7)]
vertices, vertex_of_edge, triangles = [], {}, []


def edge_vertex(a, b):
    key = (min(a, b), max(a, b))
    if key not in vertex_of_edge:
        t = (iso - values[a]) / (values[b] - values[a])
        pa, pb = points[a], points[b]
        vertices.append(tuple(pa[m] + t * (pb[m] - pa[m]) for m in range(3)))
        vertex_of_edge[key] = len(vertices) - 1
    return vertex_of_edge[key]


def add_triangle(a, b, c):
    if a == b or b == c or c == a:
        return
    pa, pb, pc = vertices[a], vertices[b], vertices[c]
    u = [pb[m] - pa[m] for m in range(3)]
    v = [pc[m] - pa[m] for m in range(3)]
    normal = [u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]]
    if sum(x * x for x in normal) < 1e-20:
        return
    centre = [(pa[m] + pb[m] + pc[m]) / 3 for m in range(3)]
    # Outward is down the potential, against its gradient.
    if sum(normal[m] * gradient(centre)[m] for m in range(3)) > 0:
        b, c = c, b
    triangles.append((a, b, c))


for i in range(n):
    for j in range(n):
        for k in range(n):
            corner = [grid_index(i + (b & 1), j + ((b >> 1) & 1), k + ((b >> 2) & 1)) for b in range(8)]
            for tet in tetrahedra:
                ids = [corner[t] for t in tet]
                inside = [g for g in ids if values[g] > iso]
                outside = [g for g in ids if values[g] <= iso]
                if len(inside) in (0, 4):
                    continue
                if len(inside) == 1 or len(inside) == 3:
                    lone, others = (inside[0], outside) if len(inside) == 1 else (outside[0], inside)
                    add_triangle(*[edge_vertex(lone, o) for o in others])
                else:
                    (a, b), (c, d) = inside, outside
                    p, q, r, s = edge_vertex(a, c), edge_vertex(a, d), edge_vertex(b, d), edge_vertex(b, c)
                    add_triangle(p, q, r)
                    add_triangle(p, r, s)

# Keep only the vertices triangles use, numbered in order of first use.
used = {}
for tri in triangles:
    for v in tri:
        used.setdefault(v, len(used))
with open("equipotential.obj", "w") as f:
    f.write("# An equipotential surface of five point charges (marching tetrahedra),\n")
    f.write("# written by limner's examples/watercolor/assets/make_equipotential_obj.py\n")
    for v in sorted(used, key=used.get):
        f.write("v %.5f %.5f %.5f\n" % vertices[v])
    for a, b, c in triangles:
        f.write("f %d %d %d\n" % (used[a] + 1, used[b] + 1, used[c] + 1))
print("wrote equipotential.obj:", len(used), "vertices,", len(triangles), "triangles")
