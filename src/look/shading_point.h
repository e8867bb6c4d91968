// What the renderer knows about a visible surface point and the light that
// reaches it; the input of every look.
#pragma once

#include "core/color.h"
#include "core/math.h"
#include "geometry/triangle_mesh.h"

#include <cstdint>
#include <limits>

namespace limner {

struct ShadingPoint {
  Vec3f P = Vec3f::Zero();         // world position
  Vec3f N = Vec3f::UnitY();        // world shading normal (interpolated, unit, outward by winding)
  Vec3f Ng = Vec3f::UnitY();       // world geometric normal (unit, outward by winding)
  Vec3f V = Vec3f::UnitZ();        // unit direction from P toward the eye
  Vec3f P_object = Vec3f::Zero();  // object-space position (textures stick to the surface)
  Vec3f N_object = Vec3f::UnitY(); // object-space shading normal
  // For a skinned or morphing object (deformed = true): the same surface
  // point and its normal before deformation, on the rest mesh.
  bool deformed = false;
  Vec3f P_rest = Vec3f::Zero();
  Vec3f N_rest = Vec3f::UnitY();
  // Where object-space paint is laid, so that it sticks to a deforming surface.
  const Vec3f& P_paint() const { return deformed ? P_rest : P_object; }
  const Vec3f& N_paint() const { return deformed ? N_rest : N_object; }
  Vec2f uv = Vec2f::Zero();        // the mesh's texture coordinates (zero if it has none)
  bool front_facing = true;        // V·Ng > 0
  float distance = 0.0f;           // from the eye to P
  int object_index = 0;            // index into SceneDesc::objects
  uint32_t triangle = 0;           // triangle of the render mesh
  Vec2f barycentric = Vec2f::Zero();  // Embree's (u, v): P = (1−u−v)·p0 + u·p1 + v·p2
  const TriangleMesh* mesh = nullptr; // the render mesh (after subdivision), object space
  const Mat4f* object_to_world = nullptr;
  uint32_t frame = 0;
  // The object's material at P (material/material.h), looked up by the
  // renderer once per point: linear base colour and alpha. Without a material
  // has_material is false and the looks use their own colours.
  bool has_material = false;
  Rgb base_color = Rgb::Ones();
  float alpha = 1.0f;
  // Distance on the film, in pixels, to the nearest visible silhouette line
  // of this object, up to its look's silhouette_reach_pixels(); infinite
  // beyond it, and for looks that do not ask (render/scene_lines.h).
  float silhouette_pixels = std::numeric_limits<float>::infinity();
};

struct LightSample {
  Vec3f L = Vec3f::Zero();  // unit direction from P toward the light; zero for ambient light
  Rgb radiance = Rgb::Zero();  // colour × intensity × falloff (spot cone, 1/d² for point lights)
  float visibility = 1.0f;  // 1 unoccluded, 0 in shadow (from the renderer's shadow ray)
  bool ambient = false;
  int light_index = 0;
};

}  // namespace limner
