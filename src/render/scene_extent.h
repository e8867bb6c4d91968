// The region of space limner can trace: every coordinate a ray or a triangle
// can have must lie within ±kMaxSceneCoordinate. Checked before anything is
// handed to Embree, whose debug checks abort on ray origins beyond 1.8e18
// (`ray.valid()`), and whose triangle test multiplies three differences of
// coordinates: with coordinates within ±1e12 the longest distance in the
// scene is below 3.5e12 and its cube, 4.2e37, below the float maximum 3.4e38,
// so that arithmetic stays finite. What exceeds it is bad input, located at
// the camera, light or object that reaches out.
//
// The limit is absolute because finiteness is; precision is relative (a float
// keeps 24 bits, so an object 1e7 times smaller than its distance from the
// origin loses its shape), which is a matter of taste, not of crashing.
#pragma once

#include "render/camera.h"
#include "scene/scene_desc.h"

namespace limner {

inline constexpr double kMaxSceneCoordinate = 1e12;

// World-space bounds of `mesh` under `transform` (the eight corners of its box, transformed).
void world_bounds(const TriangleMesh& mesh, const Mat4f& transform, Vec3f& lower, Vec3f& upper);

// Throws BadInput for a camera whose rays start or point outside the limit
// (its position, or an orthographic window too large), a point or spot light
// beyond it, or an object whose world bounds exceed it or are not finite.
void check_scene_extent(const SceneDesc& scene, const Camera& camera);

}  // namespace limner
