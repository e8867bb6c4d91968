// An object's material as limner uses it: the *base colour* of every shading
// point (glTF 2.0 §3.9.2 pbrMetallicRoughness.baseColorFactor × baseColorTexture
// × COLOR_0; Assimp's diffuse colour, diffuse texture and vertex colours for
// OBJ/MTL, FBX, DAE, PLY) and its alpha (alphaMode OPAQUE / MASK / BLEND).
// The looks turn the base colour into their paint (docs/assets.md):
// phong's diffuse colour, painterly's Cs, watercolor's pigments
// (material/material_paint.h). Metallic, roughness and emissive are kept for
// `limner info` only: no look is physically based.
#pragma once

#include "core/color.h"
#include "core/math.h"
#include "geometry/triangle_mesh.h"
#include "material/texture_image.h"

#include <memory>
#include <optional>
#include <string>

namespace limner {

// KHR_texture_transform: uv' = T(offset) · R(rotation) · S(scale) · uv, where
// R rotates counter-clockwise in UV space by `rotation` radians.
struct TextureTransform {
  Vec2f offset = Vec2f::Zero();
  float rotation = 0.0f;
  Vec2f scale = Vec2f::Ones();

  Vec2f apply(const Vec2f& uv) const;
  // How much longer a length in UV space becomes (the larger scale), for the footprint.
  float stretch() const { return std::max(std::abs(scale.x()), std::abs(scale.y())); }
  bool is_identity() const { return offset.isZero() && rotation == 0.0f && scale == Vec2f::Ones(); }
};

struct MaterialTexture {
  std::shared_ptr<const TextureImage> image;  // null when it could not be loaded (see `problem`)
  std::string source;                         // the file or "file.gltf#image 3", as `limner info` shows it
  std::string problem;                        // why `image` is null, empty otherwise
  int texcoord = 0;                           // TEXCOORD_n set: 0 (TriangleMesh::uvs) or 1 (uvs1)
  TextureTransform transform;
  TextureWrap wrap_s = TextureWrap::Repeat, wrap_t = TextureWrap::Repeat;
};

enum class AlphaMode { Opaque, Mask, Blend };

struct Material {
  std::string name;
  Vec4f base_color_factor = Vec4f::Ones();  // linear RGBA
  std::optional<MaterialTexture> base_color_texture;
  bool vertex_colors = true;  // multiply by the mesh's COLOR_0 where it has them
  AlphaMode alpha_mode = AlphaMode::Opaque;
  float alpha_cutoff = 0.5f;  // MASK: alpha below it is fully transparent, else opaque
  // Not used by any look (listed by `limner info`).
  float metallic = 1.0f, roughness = 1.0f;
  Rgb emissive = Rgb::Zero();
  bool double_sided = false;
};

const char* alpha_mode_name(AlphaMode mode);

// Where on a surface the base colour is wanted.
struct MaterialLookup {
  const TriangleMesh* mesh = nullptr;  // the render mesh (object space)
  uint32_t triangle = 0;
  Vec2f barycentric = Vec2f::Zero();   // Embree's (u, v) on that triangle
  const Mat4f* object_to_world = nullptr;
  // Width in world units of the part of the surface one pixel sees at this
  // point (the renderer's pixel-footprint estimate); 0 = the finest texels.
  float footprint = 0.0f;
};

// The base colour (linear RGB) and alpha at a surface point: factor ×
// texture (trilinear, the footprint mapped into texture space through the
// triangle's UV-to-world scale) × vertex colour. Alpha is as the material's
// alphaMode makes it: 1 for OPAQUE, 0 or 1 for MASK, the product for BLEND.
Vec4f material_base_color(const Material& material, const MaterialLookup& at);

}  // namespace limner
