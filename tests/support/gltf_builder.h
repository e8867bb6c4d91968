// Writes small glTF 2.0 files for the import and animation tests: binary data,
// buffer views and accessors collected in memory, then saved as a .gltf with
// an embedded data URI, a .gltf beside a .bin, or a .glb container.
#pragma once

#include <nlohmann/json.hpp>

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace limner::testing {

// glTF accessor component types (glTF 2.0 §5.1.3).
constexpr int kGltfUnsignedByte = 5121, kGltfUnsignedShort = 5123, kGltfUnsignedInt = 5125, kGltfFloat = 5126;

// RFC 4648 base64, for data: URIs.
inline std::string base64(const std::vector<unsigned char>& bytes) {
  static const char* alphabet = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  for (size_t i = 0; i < bytes.size(); i += 3) {
    const uint32_t b0 = bytes[i], b1 = i + 1 < bytes.size() ? bytes[i + 1] : 0, b2 = i + 2 < bytes.size() ? bytes[i + 2] : 0;
    const uint32_t triple = (b0 << 16) | (b1 << 8) | b2;
    out += alphabet[(triple >> 18) & 63];
    out += alphabet[(triple >> 12) & 63];
    out += i + 1 < bytes.size() ? alphabet[(triple >> 6) & 63] : '=';
    out += i + 2 < bytes.size() ? alphabet[triple & 63] : '=';
  }
  return out;
}

struct GltfBuilder {
  using json = nlohmann::json;

  std::vector<unsigned char> bin;
  json doc = {{"asset", {{"version", "2.0"}}}};

  int add_view(const void* data, size_t bytes, size_t stride = 0) {
    while (bin.size() % 4) bin.push_back(0);
    const size_t offset = bin.size();
    bin.resize(offset + bytes);
    std::memcpy(bin.data() + offset, data, bytes);
    json view = {{"buffer", 0}, {"byteOffset", offset}, {"byteLength", bytes}};
    if (stride) view["byteStride"] = stride;
    doc["bufferViews"].push_back(view);
    return int(doc["bufferViews"].size()) - 1;
  }
  int add_accessor(int view, size_t byte_offset, int component_type, size_t count, const std::string& type,
                   bool normalized = false) {
    json accessor = {{"bufferView", view}, {"byteOffset", byte_offset}, {"componentType", component_type},
                     {"count", count}, {"type", type}};
    if (normalized) accessor["normalized"] = true;
    doc["accessors"].push_back(accessor);
    return int(doc["accessors"].size()) - 1;
  }
  // Float elements of a type ("SCALAR", "VEC3", "VEC4"), each in a view of its own.
  int add_floats(const std::vector<float>& values, const std::string& type) {
    const size_t components = type == "SCALAR" ? 1 : type == "VEC2" ? 2 : type == "VEC3" ? 3 : 4;
    return add_accessor(add_view(values.data(), values.size() * 4), 0, kGltfFloat, values.size() / components, type);
  }
  int add_vec3(const std::vector<float>& values) { return add_floats(values, "VEC3"); }
  template <typename T>
  int add_indices(const std::vector<T>& values, int component_type) {
    return add_accessor(add_view(values.data(), values.size() * sizeof(T)), 0, component_type, values.size(),
                        "SCALAR");
  }
  // A mesh of one primitive; returns the mesh index.
  int add_mesh(const std::string& name, json primitive) {
    doc["meshes"].push_back({{"name", name}, {"primitives", json::array({primitive})}});
    return int(doc["meshes"].size()) - 1;
  }
  int add_node(json node) {
    doc["nodes"].push_back(node);
    return int(doc["nodes"].size()) - 1;
  }
  void set_scene(std::vector<int> roots) {
    doc["scenes"] = json::array({{{"nodes", roots}}});
    doc["scene"] = 0;
  }

  std::filesystem::path write_gltf(const std::filesystem::path& file) const {
    json out = doc;
    if (!bin.empty())
      out["buffers"] = json::array(
          {{{"byteLength", bin.size()}, {"uri", "data:application/octet-stream;base64," + base64(bin)}}});
    std::ofstream(file) << out.dump(1);
    return file;
  }
  std::filesystem::path write_gltf_with_bin(const std::filesystem::path& file, const std::string& bin_name) const {
    json out = doc;
    out["buffers"] = json::array({{{"byteLength", bin.size()}, {"uri", bin_name}}});
    std::ofstream(file) << out.dump(1);
    std::ofstream(file.parent_path() / bin_name, std::ios::binary)
        .write(reinterpret_cast<const char*>(bin.data()), std::streamsize(bin.size()));
    return file;
  }
  // GLB container (glTF 2.0 §4.4): 12-byte header, JSON chunk, BIN chunk.
  std::filesystem::path write_glb(const std::filesystem::path& file) const {
    json out = doc;
    out["buffers"] = json::array({{{"byteLength", bin.size()}}});
    std::string text = out.dump();
    while (text.size() % 4) text += ' ';
    std::vector<unsigned char> payload = bin;
    while (payload.size() % 4) payload.push_back(0);
    std::ofstream stream(file, std::ios::binary);
    auto put32 = [&](uint32_t v) { stream.write(reinterpret_cast<const char*>(&v), 4); };
    put32(0x46546C67);  // "glTF"
    put32(2);
    put32(uint32_t(12 + 8 + text.size() + 8 + payload.size()));
    put32(uint32_t(text.size()));
    put32(0x4E4F534A);  // "JSON"
    stream.write(text.data(), std::streamsize(text.size()));
    put32(uint32_t(payload.size()));
    put32(0x004E4942);  // "BIN\0"
    stream.write(reinterpret_cast<const char*>(payload.data()), std::streamsize(payload.size()));
    return file;
  }
};

}  // namespace limner::testing
