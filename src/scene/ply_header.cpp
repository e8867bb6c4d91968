#include "scene/ply_header.h"

#include <algorithm>
#include <bit>
#include <cctype>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <iterator>
#include <sstream>

namespace limner {

const PlyElement* PlyHeader::element(const std::string& name) const {
  for (const PlyElement& e : elements)
    if (e.name == name) return &e;
  return nullptr;
}

std::optional<PlyHeader> read_ply_header(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::string line;
  if (!std::getline(in, line) || line.substr(0, 3) != "ply") return std::nullopt;
  PlyHeader header;
  size_t offset = line.size() + 1;
  while (std::getline(in, line)) {
    offset += line.size() + 1;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    std::istringstream words(line);
    std::string keyword;
    words >> keyword;
    if (keyword == "format") {
      words >> header.format;
    } else if (keyword == "element") {
      PlyElement element;
      if (!(words >> element.name >> element.count)) return std::nullopt;
      header.elements.push_back(std::move(element));
    } else if (keyword == "property") {
      if (header.elements.empty()) return std::nullopt;
      PlyProperty property;
      std::string type;
      words >> type;
      if (type == "list") {
        property.list = true;
        words >> property.count_type >> property.type;
      } else {
        property.type = type;
      }
      if (!(words >> property.name)) return std::nullopt;
      header.elements.back().properties.push_back(std::move(property));
    } else if (keyword == "end_header") {
      header.data_offset = offset;
      return header;
    }
    if (header.elements.size() > 1000000 || offset > (1u << 20)) return std::nullopt;
  }
  return std::nullopt;
}

namespace {

size_t type_size(const std::string& type) {
  if (type == "char" || type == "uchar" || type == "int8" || type == "uint8") return 1;
  if (type == "short" || type == "ushort" || type == "int16" || type == "uint16") return 2;
  if (type == "int" || type == "uint" || type == "int32" || type == "uint32" || type == "float" || type == "float32") return 4;
  if (type == "double" || type == "float64") return 8;
  return 0;
}

// Reads one value of a property type from ASCII words or binary bytes.
class PlyValues {
 public:
  PlyValues(const std::filesystem::path& file, const PlyHeader& header, const SourceLocation& where)
      : where_(where), label_(file.string()), ascii_(header.format == "ascii"),
        swap_(header.format == "binary_big_endian" ? std::endian::native != std::endian::big
                                                   : std::endian::native != std::endian::little) {
    std::ifstream in(file, std::ios::binary);
    in.seekg(std::streamoff(header.data_offset));
    bytes_.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    if (header.format != "ascii" && header.format != "binary_little_endian" && header.format != "binary_big_endian")
      fail("unknown format '" + header.format + "'");
  }

  double read(const std::string& type) {
    const size_t size = type_size(type);
    if (size == 0) fail("unknown property type '" + type + "'");
    if (ascii_) {
      while (position_ < bytes_.size() && std::isspace((unsigned char)bytes_[position_])) ++position_;
      const size_t start = position_;
      while (position_ < bytes_.size() && !std::isspace((unsigned char)bytes_[position_])) ++position_;
      if (start == position_) fail("the data ends before the header's elements do");
      const std::string word(bytes_.data() + start, position_ - start);
      try {
        return std::stod(word);
      } catch (const std::exception&) {
        fail("'" + word + "' is not a number");
      }
    }
    if (position_ + size > bytes_.size()) fail("the data ends before the header's elements do");
    unsigned char raw[8];
    std::memcpy(raw, bytes_.data() + position_, size);
    position_ += size;
    if (swap_) std::reverse(raw, raw + size);
    auto as = [&](auto value) {
      std::memcpy(&value, raw, sizeof(value));
      return double(value);
    };
    if (type == "char" || type == "int8") return as(int8_t());
    if (type == "uchar" || type == "uint8") return as(uint8_t());
    if (type == "short" || type == "int16") return as(int16_t());
    if (type == "ushort" || type == "uint16") return as(uint16_t());
    if (type == "int" || type == "int32") return as(int32_t());
    if (type == "uint" || type == "uint32") return as(uint32_t());
    if (type == "float" || type == "float32") return as(float());
    return as(double());
  }

  [[noreturn]] void fail(const std::string& message) const {
    throw_input_error(where_, "PLY file '" + label_ + "': " + message);
  }

 private:
  SourceLocation where_;
  std::string label_;
  bool ascii_;
  bool swap_;
  std::vector<char> bytes_;
  size_t position_ = 0;
};

}  // namespace

TriangleMesh read_ply_triangle_strips(const std::filesystem::path& file, const PlyHeader& header,
                                      const SourceLocation& where) {
  PlyValues values(file, header, where);
  TriangleMesh mesh;
  mesh.name = file.stem().string();
  std::vector<int> strip;
  auto end_strip = [&] {
    // Triangle i of a strip is (v_i, v_{i+1}, v_{i+2}), every odd one reversed to keep the winding.
    for (size_t i = 0; i + 2 < strip.size(); ++i) {
      const int a = strip[i], b = strip[i + 1 + i % 2], c = strip[i + 2 - i % 2];
      if (a != b && b != c && a != c) mesh.triangles.emplace_back(a, b, c);
    }
    strip.clear();
  };
  for (const PlyElement& element : header.elements) {
    const bool vertex = element.name == "vertex", strips = element.name == "tristrips";
    if (vertex) {
      mesh.positions.resize(element.count, Vec3f::Zero());
      auto has = [&](const char* name) {
        for (const PlyProperty& p : element.properties)
          if (p.name == name) return true;
        return false;
      };
      if (has("nx") && has("ny") && has("nz")) mesh.normals.resize(element.count, Vec3f::Zero());
      if ((has("u") && has("v")) || (has("s") && has("t")) || (has("texture_u") && has("texture_v")))
        mesh.uvs.resize(element.count, Vec2f::Zero());
    }
    for (size_t i = 0; i < element.count; ++i) {
      for (const PlyProperty& property : element.properties) {
        if (property.list) {
          const double count = values.read(property.count_type);
          if (!(count >= 0.0) || count > 1e9) values.fail("a list in element '" + element.name + "' has a bad length");
          for (size_t k = 0; k < size_t(count); ++k) {
            const double index = values.read(property.type);
            if (!strips || property.name != "vertex_indices") continue;
            if (index < 0.0) {
              end_strip();  // −1 restarts the strip
              continue;
            }
            if (index >= double(mesh.positions.size()))
              values.fail("strip index " + std::to_string(int64_t(index)) + " is out of range");
            strip.push_back(int(index));
          }
          if (strips) end_strip();
          continue;
        }
        const double value = values.read(property.type);
        if (!vertex) continue;
        const std::string& n = property.name;
        Vec3f& p = mesh.positions[i];
        if (n == "x") p.x() = float(value);
        else if (n == "y") p.y() = float(value);
        else if (n == "z") p.z() = float(value);
        else if (!mesh.normals.empty() && (n == "nx" || n == "ny" || n == "nz")) mesh.normals[i][n[1] - 'x'] = float(value);
        else if (!mesh.uvs.empty() && (n == "u" || n == "s" || n == "texture_u")) mesh.uvs[i].x() = float(value);
        else if (!mesh.uvs.empty() && (n == "v" || n == "t" || n == "texture_v")) mesh.uvs[i].y() = float(value);
      }
    }
  }
  return mesh;
}

}  // namespace limner
