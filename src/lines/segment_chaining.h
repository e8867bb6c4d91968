// Joining line segments into chains where exactly two meet: shared by the
// per-mesh feature lines and the intersection lines.
#pragma once

#include "lines/feature_lines.h"

#include <cstdint>
#include <vector>

namespace limner {

struct LineSegment {
  int64_t node[2];  // where the segment ends: ends with the same node join
  Vec3f point[2];
  Vec3f normal[2];
  LineType type;
  float edge_length;
};

// Chains of `segments` (all of one type), each in one direction, in the
// order of their first segment; deterministic.
std::vector<LineChain> chain_segments(const std::vector<LineSegment>& segments);

// Joins open chains whose ends are within `tolerance` of each other (and
// closes a chain whose two ends are), for curves whose segments could not be
// joined by their nodes: an intersection crossing exactly through a mesh edge
// of the other object is found on one of its two faces only.
void join_chain_ends(std::vector<LineChain>& chains, float tolerance);

}  // namespace limner
