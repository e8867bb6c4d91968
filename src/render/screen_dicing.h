// The subdivision level a picture can show (issue 16): as RenderMan and
// Cycles dice a surface by its size on screen, an object is subdivided no
// further than where its triangle edges come to about `dicing_rate` pixels,
// up to the level the scene asks for. Preparation (subdivision, curvature,
// the watercolor look's direction field and per-vertex LIC textures) then
// scales with what the image can show, not with the level alone.
//
// The estimate is conservative: the control mesh's mean edge in world units,
// halved by each Loop level (each splits every edge in two), seen from
// where the object's bounding sphere comes nearest the camera (the pixel
// width there is the smallest on the object). A camera at or inside that
// sphere, where the nearest point is at no distance, keeps the asked level.
#pragma once

#include "geometry/triangle_mesh.h"
#include "render/camera.h"

namespace limner {

// Cycles' default dicing rate for final renders (one pixel).
inline constexpr float kDefaultDicingRate = 1.0f;

// The mean length of `control`'s triangle edges, `object_to_world` applied
// (an edge shared by two triangles counts twice).
float mean_world_edge(const TriangleMesh& control, const Mat4f& object_to_world);

// Longest edge on screen, in pixels, of `control` subdivided `level` times,
// by the estimate above; +infinity when the camera is at or inside the
// object's bounding sphere.
float screen_edge_pixels(const TriangleMesh& control, const Mat4f& object_to_world, int level, const Camera& camera);

// The lowest level in [min(1, level), level] whose screen_edge_pixels is at
// most `dicing_rate`, else `level`; `dicing_rate` <= 0 keeps `level`. Level 1
// at least when one is asked: level 0 is the control mesh itself, not a
// point of the limit surface the scene asks for.
int screen_subdivision_level(const TriangleMesh& control, const Mat4f& object_to_world, int level,
                             const Camera& camera, float dicing_rate);

}  // namespace limner
