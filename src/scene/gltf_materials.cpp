// glTF 2.0 §3.9 materials and §3.8 textures, images and samplers, read into
// limner's Material; see gltf_materials.h.
#include "scene/gltf_materials.h"

#include <filesystem>

namespace limner {

bool gltf_image_capture(tinygltf::Image* image, const int image_index, std::string*, std::string*, int, int,
                        const unsigned char* bytes, int size, void* user) {
  (void)image;
  if (user && bytes && size > 0) (*static_cast<GltfImageBytes*>(user))[image_index].assign(bytes, bytes + size);
  return true;
}

namespace {

TextureWrap wrap_mode(int gl_wrap) {
  switch (gl_wrap) {
    case TINYGLTF_TEXTURE_WRAP_CLAMP_TO_EDGE: return TextureWrap::Clamp;
    case TINYGLTF_TEXTURE_WRAP_MIRRORED_REPEAT: return TextureWrap::Mirror;
    default: return TextureWrap::Repeat;
  }
}

Vec2f value_vec2(const tinygltf::Value& value, const Vec2f& fallback) {
  if (!value.IsArray() || value.ArrayLen() != 2) return fallback;
  Vec2f result;
  for (int i = 0; i < 2; ++i) {
    const tinygltf::Value& element = value.Get(i);
    if (!element.IsNumber()) return fallback;
    result[i] = float(element.GetNumberAsDouble());
  }
  return result.allFinite() ? result : fallback;
}

}  // namespace

GltfMaterials::GltfMaterials(const tinygltf::Model& model, std::string label, const GltfImageBytes& images,
                             SourceLocation where)
    : model_(model), label_(std::move(label)), images_(images), where_(std::move(where)) {}

std::shared_ptr<const Material> GltfMaterials::get(int index) {
  if (index < 0 || index >= int(model_.materials.size())) return nullptr;
  auto found = materials_.find(index);
  if (found == materials_.end()) found = materials_.emplace(index, make(index)).first;
  return found->second;
}

MaterialTexture GltfMaterials::texture(const tinygltf::TextureInfo& info) {
  MaterialTexture result;
  result.texcoord = info.texCoord;
  if (const auto extension = info.extensions.find("KHR_texture_transform"); extension != info.extensions.end()) {
    const tinygltf::Value& transform = extension->second;
    result.transform.offset = value_vec2(transform.Get("offset"), Vec2f::Zero());
    result.transform.scale = value_vec2(transform.Get("scale"), Vec2f::Ones());
    if (transform.Get("rotation").IsNumber()) result.transform.rotation = float(transform.Get("rotation").GetNumberAsDouble());
    if (transform.Get("texCoord").IsNumber()) result.texcoord = transform.Get("texCoord").GetNumberAsInt();
  }
  const int texture_index = info.index;
  if (texture_index < 0 || texture_index >= int(model_.textures.size())) {
    result.problem = "texture " + std::to_string(texture_index) + " does not exist";
    return result;
  }
  const tinygltf::Texture& texture = model_.textures[texture_index];
  if (texture.sampler >= 0 && texture.sampler < int(model_.samplers.size())) {
    result.wrap_s = wrap_mode(model_.samplers[texture.sampler].wrapS);
    result.wrap_t = wrap_mode(model_.samplers[texture.sampler].wrapT);
  }
  const int image_index = texture.source;
  if (image_index < 0 || image_index >= int(model_.images.size())) {
    result.problem = "texture " + std::to_string(texture_index) + " has no image limner reads (an extension's format?)";
    return result;
  }
  const tinygltf::Image& image = model_.images[image_index];
  const bool data_uri = image.uri.rfind("data:", 0) == 0;
  result.source = !image.uri.empty() && !data_uri ? image.uri : label_ + "#image " + std::to_string(image_index);
  if (result.texcoord != 0 && result.texcoord != 1) {
    result.problem = "TEXCOORD_" + std::to_string(result.texcoord) + " (limner reads sets 0 and 1)";
    return result;
  }
  if (auto decoded = decoded_.find(image_index); decoded != decoded_.end()) {
    result.image = decoded->second;
    return result;
  }
  if (auto problem = problems_.find(image_index); problem != problems_.end()) {
    result.problem = problem->second;
    return result;
  }
  const auto bytes = images_.find(image_index);
  if (bytes == images_.end()) {
    result.problem = "the image could not be read";
  } else {
    try {
      result.image = decode_texture_image(bytes->second, result.source, where_);
    } catch (const Error& error) {
      result.problem = error.message();
    }
  }
  if (result.image) decoded_[image_index] = result.image;
  else problems_[image_index] = result.problem;
  return result;
}

std::shared_ptr<const Material> GltfMaterials::make(int index) {
  const tinygltf::Material& source = model_.materials[index];
  auto material = std::make_shared<Material>();
  material->name = source.name.empty() ? "material " + std::to_string(index) : source.name;
  const tinygltf::PbrMetallicRoughness& pbr = source.pbrMetallicRoughness;
  if (pbr.baseColorFactor.size() == 4)
    for (int c = 0; c < 4; ++c) material->base_color_factor[c] = float(pbr.baseColorFactor[c]);
  if (!material->base_color_factor.allFinite()) material->base_color_factor = Vec4f::Ones();
  if (pbr.baseColorTexture.index >= 0) material->base_color_texture = texture(pbr.baseColorTexture);
  material->metallic = float(pbr.metallicFactor);
  material->roughness = float(pbr.roughnessFactor);
  if (source.emissiveFactor.size() == 3)
    material->emissive = Rgb(float(source.emissiveFactor[0]), float(source.emissiveFactor[1]), float(source.emissiveFactor[2]));
  material->alpha_mode = source.alphaMode == "MASK" ? AlphaMode::Mask : source.alphaMode == "BLEND" ? AlphaMode::Blend
                                                                                                     : AlphaMode::Opaque;
  material->alpha_cutoff = float(source.alphaCutoff);
  material->double_sided = source.doubleSided;
  return material;
}

}  // namespace limner
