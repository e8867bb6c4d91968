// What a Loop-subdivided mesh will cost, known before subdividing: each level
// splits every triangle in four, and a refined triangle with what is made of
// it (OpenSubdiv's refiner, limit positions and normals, the ray-tracing
// structure, the watercolor look's curvature, direction field and LIC
// textures) takes about kBytesPerRefinedTriangle: measured on the teapot
// (6320 triangles) at levels 3 and 4, peak memory grew by 310 bytes per added
// triangle with the phong look and 485 with the watercolor look
// (docs/reliability.md). A scene asking for more than the budget is refused
// where it names the level, instead of running for minutes into gigabytes.
#pragma once

#include "core/error.h"

#include <cstddef>
#include <string>

namespace limner {

inline constexpr double kBytesPerRefinedTriangle = 500.0;
inline constexpr double kSubdivisionBudgetBytes = 4e9;

// Triangles after `level` levels (in floating point: no level overflows it).
double subdivided_triangles(std::size_t triangles, int level);

// Throws BadInput at `where` when subdividing `triangles` triangles of the
// mesh `label` `level` times exceeds the budget; the message names the
// level, the estimate and the highest level that fits.
void check_subdivision_budget(std::size_t triangles, int level, const std::string& label, const SourceLocation& where);

}  // namespace limner
