// Built-in primitives, all in object space, Y up, centred near the origin,
// counter-clockwise winding seen from outside, with normals and UVs.
#pragma once

#include "core/error.h"
#include "geometry/triangle_mesh.h"

#include <memory>
#include <string>
#include <vector>

namespace limner {

// Names accepted after "builtin:": teapot, sphere, torus, cylinder, plane, cube, cup.
std::vector<std::string> builtin_mesh_names();

// The mesh for `name`; an unknown name is a BadInput error at `where` with a suggestion.
// Meshes are made once and shared.
std::shared_ptr<const TriangleMesh> builtin_mesh(const std::string& name, const SourceLocation& where);

// The primitives with their shape parameters, for tests and examples.
TriangleMesh make_uv_sphere(float radius, int segments, int rings);
TriangleMesh make_torus(float major_radius, float minor_radius, int major_segments, int minor_segments);
TriangleMesh make_cylinder(float radius, float height, int segments, int rings, bool caps);
TriangleMesh make_plane(float size, int divisions);
TriangleMesh make_cube(float size);
// The Newell teapot tessellated from its 32 bicubic Bézier patches, `divisions` per patch side.
TriangleMesh make_teapot(int divisions);
// A cup: a surface of revolution (wall with thickness, rounded rim, base) plus a handle.
TriangleMesh make_cup(int segments);

}  // namespace limner
