// Assimp's material properties read into limner's Material; see assimp_materials.h.
#include "scene/assimp_materials.h"

#include "core/file_confinement.h"

#include <assimp/material.h>

#include <algorithm>

namespace limner {

namespace {

// Assimp's stand-in for formats without materials (PLY, STL, an OBJ without MTL): unnamed or "DefaultMaterial".
bool is_placeholder(const aiMaterial& material) {
  aiString name;
  if (material.Get(AI_MATKEY_NAME, name) != AI_SUCCESS || name.length == 0) return true;
  return std::string(name.C_Str()) == AI_DEFAULT_MATERIAL_NAME;
}

}  // namespace

AssimpMaterials::AssimpMaterials(const aiScene& scene, std::filesystem::path file, SourceLocation where)
    : scene_(scene), file_(std::move(file)), where_(std::move(where)) {}

std::shared_ptr<const Material> AssimpMaterials::get(unsigned material_index, bool has_vertex_colors) {
  const bool exists = material_index < scene_.mNumMaterials && scene_.mMaterials[material_index];
  const bool placeholder = !exists || is_placeholder(*scene_.mMaterials[material_index]);
  if (placeholder && !has_vertex_colors) return nullptr;
  if (!exists) {
    if (!vertex_color_material_) {
      auto material = std::make_shared<Material>();
      material->name = "vertex colours";
      vertex_color_material_ = material;
    }
    return vertex_color_material_;
  }
  auto found = materials_.find(material_index);
  if (found == materials_.end()) found = materials_.emplace(material_index, make(material_index, placeholder)).first;
  return found->second;
}

std::shared_ptr<const TextureImage> AssimpMaterials::image(const std::string& reference, std::string& source,
                                                           std::string& problem) {
  source = reference;
  if (auto found = images_.find(reference); found != images_.end()) return found->second;
  std::shared_ptr<const TextureImage> result;
  try {
    if (const aiTexture* embedded = scene_.GetEmbeddedTexture(reference.c_str())) {
      source = file_.string() + "#" + reference;
      if (embedded->mHeight == 0) {  // compressed: mWidth bytes of a PNG, JPEG, …
        const auto* bytes = reinterpret_cast<const unsigned char*>(embedded->pcData);
        result = decode_texture_image({bytes, size_t(embedded->mWidth)}, source, where_);
      } else {  // raw BGRA8 texels, sRGB
        std::vector<Vec4f> rgba(size_t(embedded->mWidth) * embedded->mHeight);
        for (size_t i = 0; i < rgba.size(); ++i) {
          const aiTexel& t = embedded->pcData[i];
          rgba[i] = Vec4f(srgb_to_linear(t.r / 255.0f), srgb_to_linear(t.g / 255.0f), srgb_to_linear(t.b / 255.0f),
                          t.a / 255.0f);
        }
        result = std::make_shared<const TextureImage>(source, int(embedded->mWidth), int(embedded->mHeight), std::move(rgba));
      }
    } else {
      std::string relative = reference;
      std::replace(relative.begin(), relative.end(), '\\', '/');  // files written on Windows
      const std::filesystem::path path = (file_.parent_path() / relative).lexically_normal();
      source = path.string();
      if (!file_allowed(path))
        problem = "'" + path.string() + "' is outside " + confined_folder().string() + ", the folder the preview server may read";
      else
        result = read_texture_image(path, where_);
    }
  } catch (const Error& error) {
    problem = error.message();
  }
  images_[reference] = result;
  return result;
}

std::shared_ptr<const Material> AssimpMaterials::make(unsigned material_index, bool placeholder) {
  const aiMaterial& source = *scene_.mMaterials[material_index];
  auto material = std::make_shared<Material>();
  aiString name;
  material->name = source.Get(AI_MATKEY_NAME, name) == AI_SUCCESS && name.length > 0 ? name.C_Str()
                                                                                     : "material " + std::to_string(material_index);
  if (placeholder) {  // only its vertex colours
    material->name = "vertex colours";
    return material;
  }
  aiColor4D color;
  if (source.Get(AI_MATKEY_BASE_COLOR, color) == AI_SUCCESS || source.Get(AI_MATKEY_COLOR_DIFFUSE, color) == AI_SUCCESS)
    material->base_color_factor = Vec4f(color.r, color.g, color.b, 1.0f);
  float opacity = 1.0f;
  if (source.Get(AI_MATKEY_OPACITY, opacity) == AI_SUCCESS && opacity < 1.0f && opacity >= 0.0f) {
    material->base_color_factor.w() = opacity;
    material->alpha_mode = AlphaMode::Blend;
  }
  if (!material->base_color_factor.allFinite()) material->base_color_factor = Vec4f::Ones();
  for (aiTextureType type : {aiTextureType_BASE_COLOR, aiTextureType_DIFFUSE}) {
    aiString path;
    unsigned uv_index = 0;
    if (source.GetTexture(type, 0, &path, nullptr, &uv_index) != AI_SUCCESS || path.length == 0) continue;
    MaterialTexture texture;
    texture.texcoord = uv_index == 1 ? 1 : 0;
    // Assimp keeps the files' texture coordinates, v up from the image's bottom
    // (OpenGL's convention); limner's lookups have v down from the top (glTF's).
    texture.transform.scale = Vec2f(1.0f, -1.0f);
    texture.transform.offset = Vec2f(0.0f, 1.0f);
    texture.image = image(path.C_Str(), texture.source, texture.problem);
    material->base_color_texture = std::move(texture);
    break;
  }
  return material;
}

}  // namespace limner
