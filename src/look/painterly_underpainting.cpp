// The painterly look's first stage, the underpainting (Pal 2004, ch. IV,
// Figs. 22–23): layer 0, the base colour Cs, and the underpainting over it,
// painted only where the angle between V and N is below a threshold plus
// noise; beyond it, near a silhouette, nothing is painted and the canvas (or
// what lies behind) shows: the broken silhouette. Also the sides (Fig. 15),
// the UV projection (Fig. 17) the strokes are laid in, and the depth cue
// (Fig. 20) every later colour takes.
#include "look/painterly_look.h"
#include "look/painterly_stages.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace limner {

namespace {

// The box projection's seams: the normal that picks a side is moved by up to
// ±kBoxSeamJitter per component, by noise (painterly_look.cpp's box_seam_noise_).
constexpr float kBoxSeamJitter = 0.3f;

}  // namespace

// The distance along the surface from the point to the silhouette (where
// V·N = 0), to first order: f / |∇f| for f = V·N of the normal interpolated
// over the hit triangle, in object space (V taken there by the inverse of
// the object's linear transform, which keeps V·N's sign and zero set).
// Infinite where the normal does not vary over the triangle (a flat face,
// a faceted mesh without normals), 0 where f ≤ 0 (the shading normal
// already turned away) and for a point without a mesh (a look used
// directly), which keeps the thesis' rule of the normal alone.
float silhouette_distance(const ShadingPoint& point, bool flipped) {
  constexpr float kFar = std::numeric_limits<float>::infinity();
  if (!point.mesh) return 0.0f;
  if (!point.mesh->has_normals()) return kFar;
  const TriangleMesh& mesh = *point.mesh;
  const Vec3i& c = mesh.triangles[point.triangle];
  Vec3f V = point.V;
  if (point.object_to_world) {
    const Eigen::Matrix3f linear = point.object_to_world->topLeftCorner<3, 3>();
    V = linear.inverse() * V;
    if (!V.allFinite() || !(V.squaredNorm() > 0.0f)) return kFar;
    V.normalize();
  }
  const float sign = flipped ? -1.0f : 1.0f;
  const Vec3f n0 = sign * mesh.normals[c[0]], a = sign * (mesh.normals[c[1]] - mesh.normals[c[0]]),
              b = sign * (mesh.normals[c[2]] - mesh.normals[c[0]]);
  const float u = point.barycentric.x(), v = point.barycentric.y();
  const Vec3f N = n0 + u * a + v * b;
  const float length = N.norm();
  if (!(length > 0.0f)) return kFar;
  const float f = V.dot(N) / length;
  if (!(f > 0.0f)) return 0.0f;
  // ∂f/∂u, ∂f/∂v of V·N/|N|, then |∇f|² through the inverse metric of (e1, e2).
  const float fu = (V.dot(a) - f * N.dot(a) / length) / length;
  const float fv = (V.dot(b) - f * N.dot(b) / length) / length;
  const Vec3f e1 = mesh.positions[c[1]] - mesh.positions[c[0]], e2 = mesh.positions[c[2]] - mesh.positions[c[0]];
  const float E = e1.dot(e1), F = e1.dot(e2), G = e2.dot(e2);
  const float determinant = E * G - F * F;
  if (!(determinant > 0.0f)) return kFar;
  const float gradient_squared = (G * fu * fu - 2.0f * F * fu * fv + E * fv * fv) / determinant;
  if (!(gradient_squared > 0.0f) || !std::isfinite(gradient_squared)) return kFar;
  return f / std::sqrt(gradient_squared);
}

bool PainterlyLook::underpainting(const ShadingPoint& point, std::span<const LightSample> lights,
                                  PainterlyShading& shading, ShadeResult& result) const {
  (void)lights;
  const PainterlyParameters& p = parameters_;
  LayerStack& stack = result.stack;
  const PreparedSurface& surface = surface_for(point.object_index);
  const UvProjection& projection = surface.projection;
  shading.projection = &projection;
  shading.object_size = surface.size;
  // Noise is sampled in units of the object's size, so its scales mean the same on an apple and a hill.
  const Vec3f noise_point = point.P_paint() / surface.size;
  shading.noise_point = noise_point;
  Vec3f side_normal = point.N_paint();
  if (projection.spec().kind == UvProjectionKind::Box)
    side_normal += kBoxSeamJitter * Vec3f(2.0f * box_seam_noise_.evaluate(noise_point) - 1.0f,
                                          2.0f * box_seam_noise_.evaluate(noise_point + Vec3f(17.3f, 0, 0)) - 1.0f,
                                          2.0f * box_seam_noise_.evaluate(noise_point + Vec3f(0, 31.7f, 0)) - 1.0f);
  const Vec2f uv = projection.project(point.P_paint(), point.uv, side_normal);
  shading.uv = uv;
  result.write(slots_.uv, uv);

  // Sides (Fig. 15): a single-sided surface is not painted from behind.
  Vec3f N = point.N, Ng = point.Ng;
  if (!point.front_facing) {
    if (p.sides == PaintedSides::Single) {
      stack.coverage = 0.0f;
      stack.see_through = true;  // not painted from behind: what lies further on shows
      return false;
    }
    N = -N;
    Ng = -Ng;
  }
  shading.N = N;
  shading.Ng = Ng;

  // Underpainting region (Figs. 22–23): angle(V, N) < threshold + noise, else the canvas shows.
  const float V_dot_N = std::clamp(point.V.dot(N), -1.0f, 1.0f);
  shading.V_dot_N = V_dot_N;
  const float view_angle = degrees(std::acos(V_dot_N));
  float threshold = p.underpainting.threshold_degrees;
  // The noise is evaluated only where it can decide (within ±noise of the threshold).
  if (p.underpainting.noise_degrees > 0.0f && std::abs(view_angle - threshold) < p.underpainting.noise_degrees)
    threshold += p.underpainting.noise_degrees * (2.0f * underpainting_noise_.evaluate(noise_point) - 1.0f);
  bool broken_edge = false;
  if (p.underpainting.edge == EdgeSource::Lines) {
    // Pal's rim beyond the angle, but only within a band of the silhouette lines measured on
    // the film: at most edge_width pixels wide, so bumps that turn away inside the outline stay
    // painted, and thin parts keep their paint where Pal's rim is thinner than the band.
    const float d = point.silhouette_pixels;
    float band = p.underpainting.edge_width;
    if (p.underpainting.edge_noise > 0.0f && std::abs(d - band) < p.underpainting.edge_noise)
      band += p.underpainting.edge_noise * (2.0f * underpainting_noise_.evaluate(noise_point) - 1.0f);
    broken_edge = d < band && !(view_angle < threshold);
  } else {
    broken_edge = !(view_angle < threshold) && near_silhouette(point, shading);
  }
  if (broken_edge) {
    // The broken edge: the canvas where nothing is behind, else what is behind.
    stack.coverage = 0.0f;
    stack.see_through = true;
    return false;
  }
  stack.coverage = 1.0f;

  // Depth cue (Fig. 20): colours shift toward the cue colour with distance.
  if (p.depth_cue.enabled) {
    shading.depth = clamp01((point.distance - p.depth_cue.near) / (p.depth_cue.far - p.depth_cue.near));
    shading.cue = p.depth_cue.amount * shading.depth;
  }

  // Cs is the material's base colour unless the style sets base_color; the
  // colours the style leaves unset follow Cs as they follow base_color.
  const bool from_material = point.has_material && p.from_material.base;
  const Rgb base_color = from_material ? point.base_color : p.base_color;
  shading.base_color = base_color;
  shading.diffuse_color = from_material && p.from_material.diffuse ? painterly_diffuse_color_of(base_color) : p.diffuse_color;
  shading.shadow_color = from_material && p.from_material.shadow ? painterly_shadow_color_of(base_color) : p.shadow_color;

  // Layer 0 (Cs) and the underpainting.
  stack.layers.push_back(PaintLayer{shading.cued(base_color, p.depth_cue.color), 1.0f});
  const Rgb underpainting_color = shading.cued(from_material && p.from_material.underpainting
                                                   ? painterly_underpainting_color_of(base_color)
                                                   : p.underpainting.color,
                                               p.depth_cue.color);
  stack.layers.push_back(PaintLayer{underpainting_color, p.underpainting.opacity});
  result.write(slots_.underpainting_alpha, p.underpainting.opacity);
  result.write(slots_.underpainting_color, underpainting_color);
  return true;
}

bool PainterlyLook::near_silhouette(const ShadingPoint& point, PainterlyShading& shading) const {
  if (!shading.near_silhouette)
    shading.near_silhouette =
        silhouette_distance(point, !point.front_facing) < parameters_.silhouette_band * shading.object_size;
  return *shading.near_silhouette;
}

}  // namespace limner
