#include "geometry/subdivision_budget.h"

#include <cmath>
#include <sstream>

namespace limner {

namespace {

std::string gigabytes(double bytes) {
  std::ostringstream text;
  text.precision(bytes < 1e10 ? 2 : 3);
  text << bytes / 1e9 << " GB";
  return text.str();
}

}  // namespace

double subdivided_triangles(std::size_t triangles, int level) { return double(triangles) * std::pow(4.0, double(level)); }

void check_subdivision_budget(std::size_t triangles, int level, const std::string& label, const SourceLocation& where) {
  if (level <= 0) return;
  const double estimate = subdivided_triangles(triangles, level) * kBytesPerRefinedTriangle;
  if (estimate <= kSubdivisionBudgetBytes) return;
  int fits = level - 1;
  while (fits > 0 && subdivided_triangles(triangles, fits) * kBytesPerRefinedTriangle > kSubdivisionBudgetBytes) --fits;
  std::ostringstream message;
  message.precision(3);
  message << "subdivision level " << level << " of " << label << " (" << triangles << " triangles) makes "
          << subdivided_triangles(triangles, level) << " triangles, about " << gigabytes(estimate)
          << " to subdivide and prepare, over limner's budget of " << gigabytes(kSubdivisionBudgetBytes) << "; ";
  if (fits > 0) message << "level " << fits << " is the highest that fits";
  else message << "the mesh is too large to subdivide at all: use level 0";
  throw_input_error(where, message.str());
}

}  // namespace limner
