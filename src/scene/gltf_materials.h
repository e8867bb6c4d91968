// glTF 2.0 materials as limner's Material (material/material.h): the
// metallic-roughness base colour factor and texture (its texCoord set,
// sampler wrap modes and KHR_texture_transform), alphaMode and alphaCutoff,
// and, for `limner info`, metallic, roughness, emissive and doubleSided.
// Used by the glTF importer only (it includes tinygltf).
#pragma once

#include "core/error.h"
#include "material/material.h"

#include <tiny_gltf.h>

#include <map>
#include <memory>
#include <string>
#include <vector>

namespace limner {

// The encoded bytes of a glTF file's images, captured while tinygltf loads
// it (gltf_image_capture is its image loader; user data: a GltfImageBytes).
// Only the images a base colour uses are decoded, later.
using GltfImageBytes = std::map<int, std::vector<unsigned char>>;
bool gltf_image_capture(tinygltf::Image* image, const int image_index, std::string* error, std::string* warning,
                        int requested_width, int requested_height, const unsigned char* bytes, int size, void* user);

class GltfMaterials {
 public:
  GltfMaterials(const tinygltf::Model& model, std::string label, const GltfImageBytes& images, SourceLocation where);

  // The material `index` of the file (null for −1, a primitive without one,
  // which then paints in its look's own colours). Made once, shared.
  std::shared_ptr<const Material> get(int index);

 private:
  std::shared_ptr<const Material> make(int index);
  MaterialTexture texture(const tinygltf::TextureInfo& info);

  const tinygltf::Model& model_;
  std::string label_;
  const GltfImageBytes& images_;
  SourceLocation where_;
  std::map<int, std::shared_ptr<const Material>> materials_;
  std::map<int, std::shared_ptr<const TextureImage>> decoded_;
  std::map<int, std::string> problems_;
};

}  // namespace limner
