// Picks the importer for a scene piece by its extension: glTF through
// tinygltf, everything else through Assimp.
#include "scene/importer.h"

#include <algorithm>
#include <cctype>

namespace limner {

ImportedScene import_file(const std::filesystem::path& file, const SourceLocation& where) {
  std::error_code status_error;
  if (!std::filesystem::exists(file, status_error))
    throw_input_error(where, "cannot read '" + file.string() + "': no such file");
  std::string extension = file.extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return char(std::tolower(c)); });
  if (extension == ".gltf" || extension == ".glb") return import_gltf(file, where);
  return import_mesh_file(file, where);
}

}  // namespace limner
