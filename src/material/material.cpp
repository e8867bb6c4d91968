// The base colour of a shading point; see material.h.
#include "material/material.h"

#include <cmath>

namespace limner {

Vec2f TextureTransform::apply(const Vec2f& uv) const {
  const float c = std::cos(rotation), s = std::sin(rotation);
  const Vec2f scaled = uv.cwiseProduct(scale);
  // KHR_texture_transform's rotation matrix: [c, s; −s, c] on (u, v).
  return Vec2f(c * scaled.x() + s * scaled.y(), -s * scaled.x() + c * scaled.y()) + offset;
}

const char* alpha_mode_name(AlphaMode mode) {
  switch (mode) {
    case AlphaMode::Opaque: return "OPAQUE";
    case AlphaMode::Mask: return "MASK";
    case AlphaMode::Blend: return "BLEND";
  }
  return "?";
}

namespace {

// Texture coordinates per world length on a triangle: √(UV area / world area).
float uv_per_world_length(const TriangleMesh& mesh, const std::vector<Vec2f>& uvs, const Vec3i& tri,
                          const Mat4f* object_to_world) {
  Vec3f e1 = mesh.positions[tri[1]] - mesh.positions[tri[0]];
  Vec3f e2 = mesh.positions[tri[2]] - mesh.positions[tri[0]];
  if (object_to_world) {
    e1 = object_to_world->topLeftCorner<3, 3>() * e1;
    e2 = object_to_world->topLeftCorner<3, 3>() * e2;
  }
  const float world_area = e1.cross(e2).norm();
  const Vec2f d1 = uvs[tri[1]] - uvs[tri[0]], d2 = uvs[tri[2]] - uvs[tri[0]];
  const float uv_area = std::abs(d1.x() * d2.y() - d1.y() * d2.x());
  if (!(world_area > 0.0f) || !std::isfinite(uv_area)) return 0.0f;
  return std::sqrt(uv_area / world_area);
}

}  // namespace

Vec4f material_base_color(const Material& material, const MaterialLookup& at) {
  Vec4f color = material.base_color_factor;
  if (!at.mesh) return color;
  const TriangleMesh& mesh = *at.mesh;
  const Vec3i& tri = mesh.triangles[at.triangle];
  const float u = at.barycentric.x(), v = at.barycentric.y(), w = 1.0f - u - v;
  if (material.base_color_texture && material.base_color_texture->image) {
    const MaterialTexture& texture = *material.base_color_texture;
    const std::vector<Vec2f>& uvs = texture.texcoord == 1 ? mesh.uvs1 : mesh.uvs;
    if (!uvs.empty()) {
      const Vec2f uv = w * uvs[tri[0]] + u * uvs[tri[1]] + v * uvs[tri[2]];
      const float width_uv =
          at.footprint > 0.0f ? at.footprint * uv_per_world_length(mesh, uvs, tri, at.object_to_world) * texture.transform.stretch()
                              : 0.0f;
      const Vec2f transformed = texture.transform.is_identity() ? uv : texture.transform.apply(uv);
      color = color.cwiseProduct(texture.image->sample(transformed, width_uv, texture.wrap_s, texture.wrap_t));
    }
  }
  if (material.vertex_colors && !mesh.colors.empty())
    color = color.cwiseProduct(w * mesh.colors[tri[0]] + u * mesh.colors[tri[1]] + v * mesh.colors[tri[2]]);
  switch (material.alpha_mode) {
    case AlphaMode::Opaque: color.w() = 1.0f; break;
    case AlphaMode::Mask: color.w() = color.w() < material.alpha_cutoff ? 0.0f : 1.0f; break;
    case AlphaMode::Blend: color.w() = clamp01(color.w()); break;
  }
  return color;
}

}  // namespace limner
