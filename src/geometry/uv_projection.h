// Texture coordinates (s, t) for a surface point: the mesh's own, or a
// planar, cylindrical or spherical projection about an axis in object space,
// as Maya's UV projections that Pal 2004 (ch. III, "UV mapping", Fig. 17)
// applies before painting. Projections are fitted to the object so that s and
// t each span [0, 1] over it (the thesis' "texture coordinates which vary from
// 0 to 1 over the entire surface"); a 2D transform then scales, rotates and
// offsets them (the thesis animates brushes by animating UVs).
//
// Conventions, for the unit axis a and the object's centre c (bounds centre
// unless given), d = p − c:
// - frame: `right` = up0 × a and `up` = a × right, with up0 = +Y (−Z when a is
//   along Y), so an axis along +Z gives right = +X, up = +Y; along +Y right =
//   +X, up = −Z; along +X right = −Z, up = +Y.
// - planar: s = (right·d − min)/(max − min), t = (max − up·d)/(max − min),
//   over the object's vertices: seen from the +a end, s runs to the right and
//   t downwards, as image rows do (the built-in plane's own UVs along +Y).
// - cylindrical: s = φ/2π ∈ [0, 1), φ the angle of d about a from the
//   reference direction f0 (−Z projected off a; −Y when a is along Z),
//   counter-clockwise seen from the +a end (towards f1 = a × f0);
//   t = (max − a·d)/(max − min): 0 at the +a end (the built-in cylinder's side UVs).
// - spherical: s as cylindrical, t = arccos(a·d/|d|)/π: 0 at the +a pole,
//   1 at the −a pole (the built-in sphere's UVs about +Y).
// - box: for a mesh with no UVs of its own, any shape. Each point projects
//   along the coordinate axis its normal is closest to (largest |N·axis|):
//   along X (s, t) = (z, −y), along Y (x, z), along Z (x, −y), each
//   coordinate measured from the bounds' lower corner (upper for −y) and
//   divided by the bounds' largest extent, so a tile has one size on every
//   side and s, t ∈ [0, 1]. The look perturbs the normal with noise, so the
//   seams between the sides are ragged like paint rather than straight.
// - auto (the default): the mesh's own UVs if it has them, else box.
// - transform: uv' = R(rotate)·(scale ⊙ uv) + offset, R counter-clockwise in
//   degrees about the origin of UV space.
#pragma once

#include "core/math.h"
#include "geometry/triangle_mesh.h"

#include <optional>
#include <string>
#include <vector>

namespace limner {

enum class UvProjectionKind { Auto, Mesh, Planar, Cylindrical, Spherical, Box };

// The names used in scene files ("auto", "mesh", "planar", "cylindrical", "spherical", "box").
std::vector<std::string> uv_projection_names();
std::string uv_projection_name(UvProjectionKind kind);

struct UvTransform {
  Vec2f scale = Vec2f::Ones();
  Vec2f offset = Vec2f::Zero();
  float rotate_degrees = 0.0f;

  Vec2f apply(const Vec2f& uv) const;
  // The linear part (R·diag(scale)), for mapping UV differences.
  Eigen::Matrix2f linear() const;
};

// What a style asks for; fitted to each object with fit_uv_projection().
struct UvProjectionSpec {
  UvProjectionKind kind = UvProjectionKind::Auto;
  Vec3f axis = Vec3f::UnitY();          // unit; ignored for Mesh
  std::optional<Vec3f> center;          // object space; default: the bounds' centre
  UvTransform transform;
  // Whether s (t) is periodic with period 1 before the transform, so that
  // patterns tiled over it should repeat seamlessly: true for s of the
  // cylindrical and spherical projections by default; the user says so for
  // mesh UVs that wrap (a torus, a lathed vase).
  bool wrap_s = false;
  bool wrap_t = false;
};

// An orthonormal frame about a projection axis (see the conventions above).
struct ProjectionFrame {
  Vec3f axis = Vec3f::UnitY();
  Vec3f right = Vec3f::UnitX();
  Vec3f up = -Vec3f::UnitZ();
  Vec3f reference = -Vec3f::UnitZ();  // f0: s = 0 for cylindrical and spherical
  Vec3f quarter = -Vec3f::UnitX();    // f1 = a × f0: s = 1/4
};
ProjectionFrame projection_frame(const Vec3f& axis);

class UvProjection {
 public:
  UvProjection() = default;
  // Fitted to the vertices of `mesh` (object space). Auto becomes Mesh or Box here.
  UvProjection(const UvProjectionSpec& spec, const TriangleMesh& mesh);

  const UvProjectionSpec& spec() const { return spec_; }
  const ProjectionFrame& frame() const { return frame_; }
  const Vec3f& center() const { return center_; }
  bool periodic_s() const {
    return spec_.kind == UvProjectionKind::Cylindrical || spec_.kind == UvProjectionKind::Spherical;
  }

  // (s, t) before the transform: in [0, 1] over the object (s ∈ [0, 1) when
  // periodic). `normal` (object space, any length) picks the box's side.
  Vec2f project_untransformed(const Vec3f& p_object, const Vec2f& mesh_uv,
                              const Vec3f& normal = Vec3f::UnitY()) const;
  // (s, t) after the transform: what the painterly look tiles.
  Vec2f project(const Vec3f& p_object, const Vec2f& mesh_uv, const Vec3f& normal = Vec3f::UnitY()) const {
    return spec_.transform.apply(project_untransformed(p_object, mesh_uv, normal));
  }

  // dP/ds and dP/dt of `triangle` (object space) for the transformed (s, t),
  // from its three vertices (a triangle across the periodic seam is unwrapped;
  // box: the side its face normal picks).
  // False when its UVs are degenerate (zero area in UV space, e.g. at a pole).
  bool tangents(const TriangleMesh& mesh, uint32_t triangle, Vec3f& dP_ds, Vec3f& dP_dt) const;

 private:
  UvProjectionSpec spec_;
  ProjectionFrame frame_;
  Vec3f center_ = Vec3f::Zero();
  Vec2f s_range_ = Vec2f(0.0f, 1.0f);  // planar: right·d over the vertices
  Vec2f t_range_ = Vec2f(0.0f, 1.0f);  // planar: up·d; cylindrical: a·d
  Vec3f lower_ = Vec3f::Zero(), upper_ = Vec3f::Ones();  // box: the bounds
  float box_extent_ = 1.0f;                              // box: their largest extent
};

}  // namespace limner
