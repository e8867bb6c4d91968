// The Newell teapot ("Utah teapot") as data: 32 bicubic Bézier patches over
// 306 control points, in its original coordinates (Z up, the body's axis is
// the Z axis, the spout points +X, the bottom at z = 0, the knob at z = 3.15).
// Source: Martin Newell's 1975 tea set; the 32-patch version with a bottom as
// described by F. Crow, "The origins of the teapot", IEEE CG&A 7(1), 1987,
// and distributed in S. Baker's "teaset" archive.
#pragma once

#include <array>

namespace limner {

inline constexpr int kTeapotControlPointCount = 306;
inline constexpr int kTeapotPatchCount = 32;

// The pieces that meet edge to edge, so that welding within one gives a connected
// surface: the pot (rim, body, bottom), the lid, the handle, the spout.
// The handle and spout only pierce the pot; they share no edges with it.
enum class TeapotSurface { Pot, Lid, Handle, Spout };

struct TeapotPatch {
  const char* part;  // "rim", "upper body", "lower body", "bottom", "lid top", "lid bottom", "handle", "spout"
  TeapotSurface surface;
  // Control point indices, row-major: point(i, j) = control_points[4 i + j].
  // In every patch i runs along the profile (or along the handle/spout tube)
  // and j runs around the Z axis (or around the tube).
  std::array<int, 16> control_points;
  // A texture parameterisation continuous over each surface: with the patch
  // parameters (s along i, t along j) in [0, 1], u = u0 + du·t and v = v0 + dv·s,
  // so patches that share an edge agree on it (except along each surface's seam).
  float u0, du, v0, dv;
};

// Original coordinates (x, y, z), Z up.
extern const std::array<std::array<double, 3>, kTeapotControlPointCount> kTeapotControlPoints;
extern const std::array<TeapotPatch, kTeapotPatchCount> kTeapotPatches;

}  // namespace limner
