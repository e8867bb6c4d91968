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

namespace {

enum class PlyType { Int8, UInt8, Int16, UInt16, Int32, UInt32, Float32, Float64, Unknown };

PlyType ply_type(const std::string& type) {
  if (type == "char" || type == "int8") return PlyType::Int8;
  if (type == "uchar" || type == "uint8") return PlyType::UInt8;
  if (type == "short" || type == "int16") return PlyType::Int16;
  if (type == "ushort" || type == "uint16") return PlyType::UInt16;
  if (type == "int" || type == "int32") return PlyType::Int32;
  if (type == "uint" || type == "uint32") return PlyType::UInt32;
  if (type == "float" || type == "float32") return PlyType::Float32;
  if (type == "double" || type == "float64") return PlyType::Float64;
  return PlyType::Unknown;
}

}  // namespace

std::optional<PlyHeader> read_ply_header(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::string line;
  if (!std::getline(in, line) || (line.substr(0, 3) != "ply" && line.substr(0, 3) != "PLY")) return std::nullopt;
  PlyHeader header;
  size_t offset = line.size() + 1;
  while (std::getline(in, line)) {
    offset += line.size() + 1;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    std::istringstream words(line);
    std::string keyword;
    words >> keyword;
    // Only what Turk's format defines: a line read otherwise here than by
    // Assimp would let a file reach Assimp unchecked.
    if (keyword.empty() || keyword == "comment" || keyword == "obj_info") continue;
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
      if (!(words >> property.name) || ply_type(property.type) == PlyType::Unknown ||
          (property.list && ply_type(property.count_type) == PlyType::Unknown))
        return std::nullopt;
      header.elements.back().properties.push_back(std::move(property));
    } else if (keyword == "end_header") {
      header.data_offset = offset;
      return header;
    } else {
      return std::nullopt;
    }
    if (header.elements.size() > 1000000 || offset > (1u << 20)) return std::nullopt;
  }
  return std::nullopt;
}

namespace {

size_t type_size(PlyType type) {
  switch (type) {
    case PlyType::Int8: case PlyType::UInt8: return 1;
    case PlyType::Int16: case PlyType::UInt16: return 2;
    case PlyType::Int32: case PlyType::UInt32: case PlyType::Float32: return 4;
    case PlyType::Float64: return 8;
    case PlyType::Unknown: break;
  }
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

  // The type of a property, resolved once per property rather than per value.
  PlyType type_of(const std::string& type) const {
    const PlyType resolved = ply_type(type);
    if (resolved == PlyType::Unknown) fail("unknown property type '" + type + "'");
    return resolved;
  }

  double read(PlyType type) {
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
    const size_t size = type_size(type);
    if (position_ + size > bytes_.size()) fail("the data ends before the header's elements do");
    unsigned char raw[8];
    std::memcpy(raw, bytes_.data() + position_, size);
    position_ += size;
    if (swap_) std::reverse(raw, raw + size);
    auto as = [&](auto value) {
      std::memcpy(&value, raw, sizeof(value));
      return double(value);
    };
    switch (type) {
      case PlyType::Int8: return as(int8_t());
      case PlyType::UInt8: return as(uint8_t());
      case PlyType::Int16: return as(int16_t());
      case PlyType::UInt16: return as(uint16_t());
      case PlyType::Int32: return as(int32_t());
      case PlyType::UInt32: return as(uint32_t());
      case PlyType::Float32: return as(float());
      default: return as(double());
    }
  }

  // Every value takes at least one byte, in either format.
  size_t bytes_left() const { return bytes_.size() - position_; }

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

// Reads every element of the file in order, handing each scalar and each
// list to the callbacks; the one walk both readers below share.
template <class OnScalar, class OnList>
void walk_ply(PlyValues& values, const PlyHeader& header, OnScalar on_scalar, OnList on_list) {
  std::vector<double> list;
  for (const PlyElement& element : header.elements) {
    std::vector<std::pair<PlyType, PlyType>> types;  // (value, list length) per property
    for (const PlyProperty& property : element.properties)
      types.emplace_back(values.type_of(property.type),
                         property.list ? values.type_of(property.count_type) : PlyType::Unknown);
    for (size_t i = 0; i < element.count; ++i) {
      for (size_t p = 0; p < element.properties.size(); ++p) {
        const PlyProperty& property = element.properties[p];
        if (!property.list) {
          on_scalar(element, i, property, values.read(types[p].first));
          continue;
        }
        const double count = values.read(types[p].second);
        if (!(count >= 0.0) || count > double(values.bytes_left()))
          values.fail("a list in element '" + element.name + "' is longer than the data left in the file");
        list.resize(size_t(count));
        for (double& value : list) value = values.read(types[p].first);
        on_list(element, i, property, list);
      }
    }
  }
}

bool is_face_element(const PlyElement& element) {
  std::string name = element.name;
  for (char& c : name) c = char(std::tolower((unsigned char)c));
  return name == "face";
}

bool is_vertex_index_list(const PlyProperty& property) {
  return property.list && (property.name == "vertex_indices" || property.name == "vertex_index");
}

}  // namespace

TriangleMesh read_ply_triangle_strips(const std::filesystem::path& file, const PlyHeader& header,
                                      const SourceLocation& where) {
  PlyValues values(file, header, where);
  TriangleMesh mesh;
  mesh.name = file.stem().string();
  if (const PlyElement* vertices = header.element("vertex")) {
    auto has = [&](const char* name) {
      for (const PlyProperty& p : vertices->properties)
        if (p.name == name) return true;
      return false;
    };
    mesh.positions.resize(vertices->count, Vec3f::Zero());
    if (has("nx") && has("ny") && has("nz")) mesh.normals.resize(vertices->count, Vec3f::Zero());
    if ((has("u") && has("v")) || (has("s") && has("t")) || (has("texture_u") && has("texture_v")))
      mesh.uvs.resize(vertices->count, Vec2f::Zero());
  }
  std::vector<int> strip;
  auto end_strip = [&] {
    // Triangle i of a strip is (v_i, v_{i+1}, v_{i+2}), every odd one reversed to keep the winding.
    for (size_t i = 0; i + 2 < strip.size(); ++i) {
      const int a = strip[i], b = strip[i + 1 + i % 2], c = strip[i + 2 - i % 2];
      if (a != b && b != c && a != c) mesh.triangles.emplace_back(a, b, c);
    }
    strip.clear();
  };
  auto on_scalar = [&](const PlyElement& element, size_t i, const PlyProperty& property, double value) {
    if (element.name != "vertex") return;
    const std::string& n = property.name;
    Vec3f& p = mesh.positions[i];
    if (n == "x") p.x() = float(value);
    else if (n == "y") p.y() = float(value);
    else if (n == "z") p.z() = float(value);
    else if (!mesh.normals.empty() && (n == "nx" || n == "ny" || n == "nz")) mesh.normals[i][n[1] - 'x'] = float(value);
    else if (!mesh.uvs.empty() && (n == "u" || n == "s" || n == "texture_u")) mesh.uvs[i].x() = float(value);
    else if (!mesh.uvs.empty() && (n == "v" || n == "t" || n == "texture_v")) mesh.uvs[i].y() = float(value);
  };
  auto on_list = [&](const PlyElement& element, size_t, const PlyProperty& property, const std::vector<double>& list) {
    if (element.name != "tristrips" || property.name != "vertex_indices") return;
    for (const double index : list) {
      if (index < 0.0) {
        end_strip();  // −1 restarts the strip
        continue;
      }
      if (index >= double(mesh.positions.size()))
        values.fail("strip index " + std::to_string(int64_t(index)) + " is out of range");
      strip.push_back(int(index));
    }
    end_strip();
  };
  walk_ply(values, header, on_scalar, on_list);
  return mesh;
}

void check_ply_faces(const std::filesystem::path& file, const PlyHeader& header, const SourceLocation& where) {
  PlyValues values(file, header, where);
  const PlyElement* vertices = header.element("vertex");
  const double vertex_count = vertices ? double(vertices->count) : 0.0;
  auto on_list = [&](const PlyElement& element, size_t i, const PlyProperty& property, const std::vector<double>& list) {
    if (!is_face_element(element) || !is_vertex_index_list(property)) return;
    const std::string face = "face " + std::to_string(i);
    if (list.empty()) values.fail(face + " has no vertices");
    for (const double index : list)
      if (!(index >= 0.0 && index < vertex_count))
        values.fail(face + " names vertex " + std::to_string(int64_t(std::clamp(index, -9e18, 9e18))) +
                    " but the file has " + std::to_string(size_t(vertex_count)) + " vertices");
  };
  walk_ply(values, header, [](const PlyElement&, size_t, const PlyProperty&, double) {}, on_list);
}

}  // namespace limner
