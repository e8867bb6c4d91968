// Files the material tests generate: 8-bit sRGB PNG images and a glTF quad
// (the square [−1, 1]² in z = 0, facing +Z) whose material the test gives.
#pragma once

#include "support/gltf_builder.h"

#include "support/image_files.h"

#include <array>

#include <filesystem>
#include <string>
#include <vector>

namespace limner::testing {

inline std::filesystem::path material_test_dir(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("limner_material_" + name + "_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  return dir;
}

// `pixels`: width × height × channels bytes, rows top first (libpng, not limner's io/).
inline void write_png(const std::filesystem::path& file, int width, int height, int channels,
                      const std::vector<unsigned char>& pixels) {
  write_png_file(file, width, height, channels, pixels);
}

// A checkerboard of `cells` × `cells` squares of `a` and `b` (sRGB bytes), `cell` pixels each; (0, 0) is `a`.
inline std::vector<unsigned char> checker_pixels(int cells, int cell, std::array<unsigned char, 3> a,
                                                 std::array<unsigned char, 3> b) {
  const int size = cells * cell;
  std::vector<unsigned char> pixels(size_t(size) * size * 3);
  for (int y = 0; y < size; ++y)
    for (int x = 0; x < size; ++x) {
      const auto& c = ((x / cell) + (y / cell)) % 2 == 0 ? a : b;
      for (int k = 0; k < 3; ++k) pixels[(size_t(y) * size + x) * 3 + k] = c[k];
    }
  return pixels;
}

// The quad with UVs (0, 0) at its top-left corner (−1, 1) and (1, 1) at the
// bottom-right (1, −1) — the image appears upright seen from +Z — and `material`.
inline std::filesystem::path write_textured_quad(const std::filesystem::path& file, const nlohmann::json& material,
                                                 const nlohmann::json& images = nullptr,
                                                 const std::vector<float>& colors = {}) {
  GltfBuilder gltf;
  const int position = gltf.add_vec3({-1, -1, 0, 1, -1, 0, 1, 1, 0, -1, 1, 0});
  const int normal = gltf.add_vec3({0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1});
  const int uv = gltf.add_floats({0, 1, 1, 1, 1, 0, 0, 0}, "VEC2");
  const int indices = gltf.add_indices(std::vector<uint16_t>{0, 1, 2, 0, 2, 3}, kGltfUnsignedShort);
  nlohmann::json attributes = {{"POSITION", position}, {"NORMAL", normal}, {"TEXCOORD_0", uv}};
  if (!colors.empty()) attributes["COLOR_0"] = gltf.add_floats(colors, "VEC4");
  gltf.doc["materials"] = nlohmann::json::array({material});
  if (!images.is_null()) {
    gltf.doc["images"] = images;
    nlohmann::json textures = nlohmann::json::array();
    for (size_t i = 0; i < images.size(); ++i) textures.push_back({{"source", i}});
    gltf.doc["textures"] = textures;
  }
  gltf.add_mesh("quad", {{"attributes", attributes}, {"indices", indices}, {"material", 0}});
  gltf.set_scene({gltf.add_node({{"name", "Quad"}, {"mesh", 0}})});
  return gltf.write_gltf(file);
}

}  // namespace limner::testing
