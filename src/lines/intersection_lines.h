// Intersection lines: where the surfaces of two objects cross. Every mesh
// edge of each object is traced as a ray segment through the scene's BVH;
// where it pierces another object's triangle, that point lies on the
// intersection curve. Inside a crossing pair of triangles (one of each
// object) the curve is a straight segment between the two such points on
// the pair's edges, so segments join at the pierce points into chains.
#pragma once

#include "lines/feature_edges.h"
#include "lines/feature_lines.h"

#include <functional>
#include <vector>

namespace limner {

struct SegmentHit {
  int object = 0;
  int triangle = 0;
  Vec3f point = Vec3f::Zero();
};

// Every surface the world-space segment from `a` to `b` crosses, except those of `object`.
using SegmentHits = std::function<void(int object, const Vec3f& a, const Vec3f& b, std::vector<SegmentHit>& hits)>;

struct IntersectionChain {
  int first = 0, second = 0;  // the two objects, first < second
  LineChain chain;            // world space; normals point toward `toward_eye` of each point
};

// Whether the world-space segment a–b, which meets `other`'s triangle at
// `barycentric` (Embree's u, v), crosses its surface there rather than only
// touching it: a and b lie on opposite sides of the triangle's plane, each
// farther than `tolerance`, and where the meeting point is on the triangle's
// edge, the segment does not lie in the plane of the face beyond that edge.
// So an edge ending on another object (at its end point) or lying in its
// face (two boxes sharing a face, along the face or across its rim) makes no
// intersection line.
bool segment_crosses_surface(const PlacedEdges& other, int triangle, const Vec2f& barycentric, const Vec3f& a,
                             const Vec3f& b, float tolerance);

// `draws[i]`: whether object i's lines include intersections (a curve is
// found when either object draws them). `toward_eye(p)` gives the unit
// direction from a world point to the eye, used as the visibility offset.
std::vector<IntersectionChain> extract_intersection_lines(const std::vector<PlacedEdges>& objects,
                                                          const std::vector<bool>& draws, const SegmentHits& hits,
                                                          const std::function<Vec3f(const Vec3f&)>& toward_eye);

}  // namespace limner
