// Assimp materials (OBJ/MTL, FBX, Collada, PLY, …) as limner's Material
// (material/material.h): the diffuse (or base) colour, the diffuse (or base
// colour) texture, opacity (below 1: alphaMode BLEND), and vertex colours.
// Used by the mesh-file importer only.
#pragma once

#include "core/error.h"
#include "material/material.h"

#include <assimp/scene.h>

#include <filesystem>
#include <map>
#include <memory>
#include <string>

namespace limner {

class AssimpMaterials {
 public:
  AssimpMaterials(const aiScene& scene, std::filesystem::path file, SourceLocation where);

  // The material of a mesh: its file material, or null for Assimp's
  // placeholder ("DefaultMaterial", what formats without materials get)
  // unless the mesh has vertex colours, which then make the base colour.
  std::shared_ptr<const Material> get(unsigned material_index, bool has_vertex_colors);

 private:
  std::shared_ptr<const Material> make(unsigned material_index, bool placeholder);
  std::shared_ptr<const TextureImage> image(const std::string& reference, std::string& source, std::string& problem);

  const aiScene& scene_;
  std::filesystem::path file_;
  SourceLocation where_;
  std::map<unsigned, std::shared_ptr<const Material>> materials_;
  std::shared_ptr<const Material> vertex_color_material_;
  std::map<std::string, std::shared_ptr<const TextureImage>> images_;
};

}  // namespace limner
