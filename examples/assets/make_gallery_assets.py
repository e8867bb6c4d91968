#!/usr/bin/env python3
"""Writes the models of the asset gallery (docs/assets.md), made by the project
so that they can be shipped: stand-ins for the kinds of public models a user
brings, each exercising one way a material reaches the paint.

  helmet.gltf + helmet_bricks.png   a helmet-like glTF: a dome with a generated brick
                                    texture (baseColorTexture, KHR_texture_transform
                                    repeating it 6 x 3), a red trim (baseColorFactor) and a
                                    dark visor (alphaMode BLEND)
  scan.ply                          a scan-like bumpy stone with sRGB vertex colours
                                    and no texture coordinates
  bracket.obj + bracket.mtl         a CAD-like L-bracket with a bolt hole: few, long, thin
                                    triangles and an MTL diffuse colour (Kd)
The mesh without texture coordinates is knot.obj (make_knot_obj.py).
Run: python3 make_gallery_assets.py (no third-party modules)."""
import base64, json, math, random, struct, zlib

random.seed(11)

# ---- a PNG writer (RFC 2083): 8-bit RGB, no filtering ------------------------
def write_png(path, width, height, rgb_rows):
    def chunk(kind, data):
        return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data) & 0xFFFFFFFF)
    raw = b"".join(b"\0" + bytes(row) for row in rgb_rows)
    png = b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", width, height, 8, 2, 0, 0, 0))
    png += chunk(b"IDAT", zlib.compress(raw, 9)) + chunk(b"IEND", b"")
    open(path, "wb").write(png)

# Bricks: 4 courses of 4 bricks in 128 x 128 pixels, every other course offset by half a brick.
size, courses, per_course, mortar = 128, 4, 4, 3
brick_h, brick_w = size // courses, size // per_course
shade = {(c, b): random.uniform(0.8, 1.15) for c in range(courses) for b in range(per_course + 1)}
rows = []
for y in range(size):
    course = y // brick_h
    row = []
    for x in range(size):
        xs = (x + (brick_w // 2 if course % 2 else 0)) % size
        brick = xs // brick_w
        if y % brick_h < mortar or xs % brick_w < mortar:
            row += [200, 194, 180]  # mortar
        else:
            s = shade[(course, brick)] * random.uniform(0.93, 1.07)
            row += [min(255, int(168 * s)), min(255, int(74 * s)), min(255, int(52 * s))]
    rows.append(row)
write_png("helmet_bricks.png", size, size, rows)

# ---- helmet.gltf -----------------------------------------------------------------
blob = bytearray()
views, accessors = [], []

def add(data, fmt, count, type_, component, target=None, minmax=None):
    while len(blob) % 4:
        blob.append(0)
    offset = len(blob)
    for item in data:
        blob.extend(struct.pack("<" + fmt, *item) if isinstance(item, tuple) else struct.pack("<" + fmt, item))
    view = {"buffer": 0, "byteOffset": offset, "byteLength": len(blob) - offset}
    if target:
        view["target"] = target
    views.append(view)
    accessor = {"bufferView": len(views) - 1, "componentType": component, "count": count, "type": type_}
    if minmax:
        accessor["min"], accessor["max"] = minmax
    accessors.append(accessor)
    return len(accessors) - 1

def primitive(positions, normals, uvs, triangles, material):
    lo = [min(p[k] for p in positions) for k in range(3)]
    hi = [max(p[k] for p in positions) for k in range(3)]
    attributes = {"POSITION": add(positions, "3f", len(positions), "VEC3", 5126, 34962, (lo, hi)),
                  "NORMAL": add(normals, "3f", len(normals), "VEC3", 5126, 34962)}
    if uvs:
        attributes["TEXCOORD_0"] = add(uvs, "2f", len(uvs), "VEC2", 5126, 34962)
    flat = [i for t in triangles for i in t]
    return {"attributes": attributes, "indices": add(flat, "H", len(flat), "SCALAR", 5123, 34963), "material": material}

def surface(nu, nv, point, closed_u=True):
    """A (u, v) grid surface: point(u, v) -> (position, normal), u, v in [0, 1]."""
    positions, normals, uvs, triangles = [], [], [], []
    for j in range(nv + 1):
        for i in range(nu + 1):
            u, v = i / nu, j / nv
            p, n = point(u, v)
            positions.append(p)
            normals.append(n)
            uvs.append((u, v))
    for j in range(nv):
        for i in range(nu):
            a = j * (nu + 1) + i
            b, c, d = a + 1, a + nu + 1, a + nu + 2
            triangles += [(a, c, b), (b, c, d)]
    return positions, normals, uvs, triangles

def normalize(v):
    length = math.sqrt(sum(x * x for x in v)) or 1.0
    return tuple(x / length for x in v)

# Dome: a slightly elongated hemisphere (front +Z) down to y = -0.15, with a cut for the visor.
def dome(u, v):
    phi = 2 * math.pi * u
    theta = (0.5 + 0.05) * math.pi * v  # 0 at the top
    x, y, z = math.sin(theta) * math.sin(phi), math.cos(theta), math.sin(theta) * math.cos(phi)
    return (0.95 * x, 1.05 * y, 1.1 * z), normalize((x / 0.95, y / 1.05, z / 1.1))
# Trim: a flattened torus around the rim.
def trim(u, v):
    phi, psi = 2 * math.pi * u, 2 * math.pi * v
    R, r = 1.0, 0.07
    c = R + r * math.cos(psi)
    x, y, z = 0.95 * c * math.sin(phi), -0.16 + 1.3 * r * math.sin(psi), 1.1 * c * math.cos(phi)
    return (x, y, z), normalize((math.cos(psi) * math.sin(phi), math.sin(psi), math.cos(psi) * math.cos(phi)))
# Visor: a band in front, a little outside the dome.
def visor(u, v):
    phi = math.radians(-65 + 130 * u)
    theta = math.radians(58 + 34 * v)
    x, y, z = math.sin(theta) * math.sin(phi), math.cos(theta), math.sin(theta) * math.cos(phi)
    return (1.0 * x, 1.1 * y, 1.16 * z), normalize((x, y, z))

prims = [primitive(*surface(72, 24, dome), 0), primitive(*surface(72, 6, trim), 1), primitive(*surface(24, 6, visor), 2)]
materials = [
    {"name": "Bricks", "pbrMetallicRoughness": {
        "baseColorTexture": {"index": 0, "extensions": {"KHR_texture_transform": {"scale": [6, 3]}}},
        "metallicFactor": 0.0, "roughnessFactor": 0.9}},
    {"name": "Trim", "pbrMetallicRoughness": {"baseColorFactor": [0.62, 0.06, 0.04, 1.0], "metallicFactor": 0.3}},
    {"name": "Visor", "alphaMode": "BLEND", "doubleSided": True,
     "pbrMetallicRoughness": {"baseColorFactor": [0.05, 0.07, 0.1, 0.75], "metallicFactor": 0.0, "roughnessFactor": 0.1}},
]
gltf = {
    "asset": {"version": "2.0", "generator": "limner examples/assets/make_gallery_assets.py"},
    "extensionsUsed": ["KHR_texture_transform"],
    "scene": 0, "scenes": [{"nodes": [0]}],
    "nodes": [{"name": "Helmet", "mesh": 0}],
    "meshes": [{"name": "helmet", "primitives": prims}],
    "materials": materials,
    "textures": [{"source": 0, "sampler": 0}],
    "samplers": [{"wrapS": 10497, "wrapT": 10497}],
    "images": [{"uri": "helmet_bricks.png"}],
    "buffers": [{"byteLength": len(blob), "uri": "data:application/octet-stream;base64," + base64.b64encode(bytes(blob)).decode()}],
    "bufferViews": views, "accessors": accessors,
}
open("helmet.gltf", "w").write(json.dumps(gltf, indent=1) + "\n")

# ---- scan.ply: a bumpy stone with vertex colours ------------------------------------
def bumps(x, y, z):
    return (0.08 * math.sin(5 * x + 1) * math.sin(4 * y + 2) * math.sin(6 * z)
            + 0.04 * math.sin(13 * x + 3 * y) * math.cos(11 * z + 2 * y))
nu, nv = 72, 36
verts, faces = [], []
for j in range(nv + 1):
    theta = math.pi * j / nv
    for i in range(nu):
        phi = 2 * math.pi * i / nu
        d = (math.sin(theta) * math.cos(phi), math.cos(theta), math.sin(theta) * math.sin(phi))
        r = 1.0 + bumps(*d)
        p = (1.2 * r * d[0], 0.8 * r * d[1], r * d[2])
        # Lichen-green in the hollows, sandstone on the bumps, darker underneath.
        t = max(0.0, min(1.0, (r - 0.9) / 0.2))
        under = 0.75 + 0.25 * (d[1] + 1) / 2
        color = tuple(int(255 * under * ((1 - t) * g + t * s)) for g, s in zip((0.42, 0.5, 0.3), (0.8, 0.68, 0.5)))
        verts.append((p, color))
for j in range(nv):
    for i in range(nu):
        a, b = j * nu + i, j * nu + (i + 1) % nu
        c, d = a + nu, b + nu
        faces += [(a, b, c), (b, d, c)]
with open("scan.ply", "w") as out:
    out.write("ply\nformat ascii 1.0\ncomment a scan-like stone written by limner's make_gallery_assets.py\n")
    out.write(f"element vertex {len(verts)}\nproperty float x\nproperty float y\nproperty float z\n")
    out.write("property uchar red\nproperty uchar green\nproperty uchar blue\n")
    out.write(f"element face {len(faces)}\nproperty list uchar int vertex_indices\nend_header\n")
    for p, c in verts:
        out.write("%.4f %.4f %.4f %d %d %d\n" % (p + c))
    for f in faces:
        out.write("3 %d %d %d\n" % f)

# ---- bracket.obj: an L-bracket with a bolt hole, few long triangles ----------------
# The outline of the L in the x-y plane, extruded 0.6 along z; the hole goes through the foot.
outline = [(0, 0), (2.0, 0), (2.0, 0.2), (0.2, 0.2), (0.2, 1.4), (0, 1.4)]
depth = 0.6
vs, fs = [], []
def v(p):
    vs.append(p)
    return len(vs)
# Side walls of the outline.
for k in range(len(outline)):
    (x0, y0), (x1, y1) = outline[k], outline[(k + 1) % len(outline)]
    a, b, c, d = v((x0, y0, 0)), v((x1, y1, 0)), v((x1, y1, depth)), v((x0, y0, depth))
    fs += [(a, b, c), (a, c, d)]
# Front and back caps of the upright (a long thin quad each) and of the foot with a square hole.
for z, flip in ((0, True), (depth, False)):
    quads = [[(0, 0.2), (0.2, 0.2), (0.2, 1.4), (0, 1.4)], [(0, 0), (2.0, 0), (2.0, 0.2), (0, 0.2)]]
    for q in quads:
        ids = [v((x, y, z)) for x, y in q]
        tri = [(ids[0], ids[1], ids[2]), (ids[0], ids[2], ids[3])]
        fs += [(t[0], t[2], t[1]) if flip else t for t in tri]
# Top and bottom of the foot around the hole (the hole spans x 1.0..1.3, z 0.15..0.45).
for y, up in ((0.2, True), (0.0, False)):
    rects = [(0.2 if up else 0.0, 0, 1.0, depth), (1.3, 0, 2.0, depth), (1.0, 0, 1.3, 0.15), (1.0, 0.45, 1.3, depth)]
    for x0, z0, x1, z1 in rects:
        ids = [v((x0, y, z0)), v((x1, y, z0)), v((x1, y, z1)), v((x0, y, z1))]
        tri = [(ids[0], ids[2], ids[1]), (ids[0], ids[3], ids[2])]
        fs += tri if up else [(t[0], t[2], t[1]) for t in tri]
# The hole's four walls.
for (x0, z0), (x1, z1) in (((1.0, 0.15), (1.3, 0.15)), ((1.3, 0.15), (1.3, 0.45)), ((1.3, 0.45), (1.0, 0.45)), ((1.0, 0.45), (1.0, 0.15))):
    a, b, c, d = v((x0, 0, z0)), v((x1, 0, z1)), v((x1, 0.2, z1)), v((x0, 0.2, z0))
    fs += [(a, c, b), (a, d, c)]
with open("bracket.mtl", "w") as out:
    out.write("# written by limner's make_gallery_assets.py\nnewmtl BlueAnodized\nKd 0.12 0.22 0.45\nKs 0.5 0.5 0.5\nNs 60\n")
with open("bracket.obj", "w") as out:
    out.write("# a CAD-like L-bracket written by limner's make_gallery_assets.py\nmtllib bracket.mtl\no Bracket\nusemtl BlueAnodized\n")
    for p in vs:
        out.write("v %.4f %.4f %.4f\n" % p)
    # A normal per face, so the part is flat-shaded with sharp edges as CAD exports are.
    for f in fs:
        a, b, c = (vs[i - 1] for i in f)
        n = normalize(tuple((b[(k + 1) % 3] - a[(k + 1) % 3]) * (c[(k + 2) % 3] - a[(k + 2) % 3])
                            - (b[(k + 2) % 3] - a[(k + 2) % 3]) * (c[(k + 1) % 3] - a[(k + 1) % 3]) for k in range(3)))
        out.write("vn %.4f %.4f %.4f\n" % n)
    for k, f in enumerate(fs):
        out.write("f %d//%d %d//%d %d//%d\n" % (f[0], k + 1, f[1], k + 1, f[2], k + 1))
