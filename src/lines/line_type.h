// The kinds of feature line limner extracts from the traced mesh. The
// numbers are what the `lines.type` AOV stores (0 = no line).
#pragma once

#include <array>
#include <string>

namespace limner {

enum class LineType : int {
  Silhouette = 1,  // where N·V = 0 on the smooth (interpolated-normal) surface, or between a front and a back face
  Crease = 2,      // dihedral angle above the threshold, or split normals (hard edges)
  Border = 3,      // an open mesh boundary: an edge with one triangle
  Intersection = 4,  // where the surfaces of two objects cross
  Suggestive = 5,    // suggestive contours: κ_r = 0 and D_w κ_r > 0 (DeCarlo et al. 2003)
  Material = 6,      // an edge two objects of different materials share
  Ridge = 7,         // k1 > |k2| and maximal along d1 (Ohtake et al. 2004): convex crests
  Valley = 8,        // k2 < −|k1| and minimal along d2: concave troughs
};

inline constexpr int kLineTypeCount = 8;
inline constexpr std::array<const char*, kLineTypeCount> kLineTypeNames = {
    "silhouette", "crease", "border", "intersection", "suggestive", "material", "ridge", "valley"};

inline const char* line_type_name(LineType type) { return kLineTypeNames[int(type) - 1]; }

}  // namespace limner
