// glTF 2.0 import through tinygltf: meshes, the node hierarchy, cameras and
// KHR_lights_punctual. Debian ships tinygltf as a compiled shared library, so
// this file only includes the header (no TINYGLTF_IMPLEMENTATION).
//
// Conventions (glTF 2.0 specification): right-handed, +Y up, metres; node
// matrices are column-major; a node's local matrix is `matrix` or T·R·S;
// cameras and punctual lights look / point down their node's −Z with +Y up,
// which is limner's CameraDesc convention too. The scale of a camera's or a
// light's world matrix is ignored.
//
// Light units: glTF gives point and spot intensity in candela and directional
// intensity in lux. limner keeps the raw number in LightDesc::intensity and
// the renderer treats it as a plain scale factor on the light's colour.
#include "scene/importer.h"

#include "core/checked_size.h"
#include "core/file_confinement.h"
#include "core/json_nesting.h"
#include "core/regular_file.h"
#include "core/stop_request.h"
#include "scene/gltf_materials.h"

#include <tiny_gltf.h>

#include <algorithm>
#include <cctype>
#include <cstring>
#include <map>
#include <numbers>
#include <cmath>
#include <optional>
#include <string_view>
#include <tuple>
#include <utility>

namespace limner {
namespace {

// tinygltf opens a glTF file's buffers and images itself; under a file
// confinement (the preview server) each must lie inside the scene's folder.
bool read_confined_file(std::vector<unsigned char>* out, std::string* error, const std::string& path, void* user) {
  if (!file_allowed(path)) {
    if (error) *error += "'" + path + "' is outside " + confined_folder().string() +
                         ", the folder the preview server may read (limner serve --root widens it)";
    return false;
  }
  return tinygltf::ReadWholeFile(out, error, path, user);
}

// Local matrix of a node: `matrix` (column-major) if given, else T·R·S.
Mat4d node_local_matrix(const tinygltf::Node& node) {
  if (node.matrix.size() == 16) return Eigen::Map<const Mat4d>(node.matrix.data());
  Eigen::Affine3d local = Eigen::Affine3d::Identity();
  if (node.translation.size() == 3)
    local.translate(Vec3d(node.translation[0], node.translation[1], node.translation[2]));
  if (node.rotation.size() == 4) {
    // glTF stores x, y, z, w; Eigen's constructor takes w first.
    Eigen::Quaterniond q(node.rotation[3], node.rotation[0], node.rotation[1], node.rotation[2]);
    if (q.norm() > 0.0) local.rotate(q.normalized());
  }
  if (node.scale.size() == 3) local.scale(Vec3d(node.scale[0], node.scale[1], node.scale[2]));
  return local.matrix();
}

// Normalised value of an integer component (glTF 2.0 §3.11, "normalized" accessors).
double normalized_value(double raw, int component_type) {
  switch (component_type) {
    case TINYGLTF_COMPONENT_TYPE_BYTE: return std::max(raw / 127.0, -1.0);
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return raw / 255.0;
    case TINYGLTF_COMPONENT_TYPE_SHORT: return std::max(raw / 32767.0, -1.0);
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: return raw / 65535.0;
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: return raw / 4294967295.0;
    default: return raw;
  }
}

template <typename T>
double load_component(const unsigned char* bytes) {
  T value;
  std::memcpy(&value, bytes, sizeof(T));  // buffers need not be aligned
  return double(value);
}

double component_value(const unsigned char* bytes, int component_type) {
  switch (component_type) {
    case TINYGLTF_COMPONENT_TYPE_BYTE: return load_component<int8_t>(bytes);
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return load_component<uint8_t>(bytes);
    case TINYGLTF_COMPONENT_TYPE_SHORT: return load_component<int16_t>(bytes);
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: return load_component<uint16_t>(bytes);
    case TINYGLTF_COMPONENT_TYPE_INT: return load_component<int32_t>(bytes);
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: return load_component<uint32_t>(bytes);
    case TINYGLTF_COMPONENT_TYPE_FLOAT: return load_component<float>(bytes);
    case TINYGLTF_COMPONENT_TYPE_DOUBLE: return load_component<double>(bytes);
    default: return 0.0;
  }
}

// Orthonormal camera / light frame of a world matrix: −Z is kept as the
// viewing direction, +Y is made perpendicular to it, scale and shear dropped.
struct Frame {
  Vec3d origin, right, up, forward;
};

// Empty for a degenerate (zero-scale or non-finite) matrix.
std::optional<Frame> orthonormal_frame(const Mat4d& node_to_world) {
  const Vec3d backward = node_to_world.block<3, 1>(0, 2);
  const Vec3d y_axis = node_to_world.block<3, 1>(0, 1);
  const double z_length = backward.norm();
  if (!(z_length > 0.0) || !node_to_world.allFinite()) return std::nullopt;
  const Vec3d z = backward / z_length;
  const Vec3d y_rejected = y_axis - y_axis.dot(z) * z;
  const double y_length = y_rejected.norm();
  if (!(y_length > 1e-12 * y_axis.norm())) return std::nullopt;
  Frame frame;
  frame.origin = node_to_world.block<3, 1>(0, 3);
  frame.forward = -z;
  frame.up = y_rejected / y_length;
  frame.right = frame.up.cross(z);
  return frame;
}

void place_camera(CameraDesc& camera, const Frame& frame) {
  Mat4d camera_to_world = Mat4d::Identity();
  camera_to_world.block<3, 1>(0, 0) = frame.right;
  camera_to_world.block<3, 1>(0, 1) = frame.up;
  camera_to_world.block<3, 1>(0, 2) = -frame.forward;
  camera_to_world.block<3, 1>(0, 3) = frame.origin;
  camera.camera_to_world = camera_to_world.cast<float>();
  camera.position = frame.origin.cast<float>();
  camera.look_at = (frame.origin + frame.forward).cast<float>();
  camera.up = frame.up.cast<float>();
}

void place_light(LightDesc& light, const Frame& frame) {
  light.position = frame.origin.cast<float>();
  light.direction = frame.forward.cast<float>();
}

GltfInterpolation sampler_interpolation(const std::string& text, bool* known) {
  *known = true;
  if (text.empty() || text == "LINEAR") return GltfInterpolation::Linear;
  if (text == "STEP") return GltfInterpolation::Step;
  if (text == "CUBICSPLINE") return GltfInterpolation::CubicSpline;
  *known = false;
  return GltfInterpolation::Linear;
}

// An accessor without a buffer view is zeros with sparse substitutions, so no
// buffer bounds its count; this one does (16.7 million elements, at most 512 MB
// decoded), far above any mesh limner renders.
constexpr size_t kMaxElementsWithoutBuffer = size_t(1) << 24;

class GltfReader {
 public:
  GltfReader(const std::filesystem::path& file, const tinygltf::Model& model, const GltfImageBytes& images,
             const SourceLocation& where)
      : label_(file.string()), model_(model), where_(where), materials_(model, file.string(), images, where) {}

  ImportedScene read() {
    std::vector<int> roots;
    if (model_.defaultScene >= 0 || !model_.scenes.empty()) {
      const int scene = model_.defaultScene >= 0 ? model_.defaultScene : 0;
      if (scene >= int(model_.scenes.size()))
        fail("the default scene " + std::to_string(scene) + " does not exist");
      roots = model_.scenes[scene].nodes;
    } else {
      // No scenes: every node that is nobody's child is a root.
      std::vector<bool> is_child(model_.nodes.size(), false);
      for (const tinygltf::Node& node : model_.nodes)
        for (int child : node.children)
          if (child >= 0 && child < int(model_.nodes.size())) is_child[child] = true;
      for (size_t i = 0; i < model_.nodes.size(); ++i)
        if (!is_child[i]) roots.push_back(int(i));
    }
    on_path_.assign(model_.nodes.size(), false);
    parents_.assign(model_.nodes.size(), -1);
    for (int root : roots) visit(root, Mat4d::Identity());
    read_skins();
    const bool deforms = std::any_of(scene_.object_deformers.begin(), scene_.object_deformers.end(),
                                     [](const ObjectDeformer& d) { return d.deformation != nullptr; });
    if (!model_.animations.empty() || deforms) read_animations();
    warn_about_extensions();
    return std::move(scene_);
  }

 private:
  [[noreturn]] void fail(const std::string& message) const {
    throw_input_error(where_, "glTF file '" + label_ + "': " + message);
  }

  // One warning per kind, the first occurrence's message.
  void warn(const std::string& kind, const std::string& message) {
    for (const SceneWarning& warning : scene_.warnings)
      if (warning.kind == kind) return;
    scene_.warnings.push_back({kind, label_ + ": " + message});
  }

  void visit(int node_index, const Mat4d& parent_to_world) {
    throw_if_stop_requested();  // Ctrl+C during a large import (core/stop_request.h)
    if (node_index < 0 || node_index >= int(model_.nodes.size()))
      fail("node " + std::to_string(node_index) + " does not exist");
    if (on_path_[node_index]) fail("node " + std::to_string(node_index) + " is its own ancestor");
    on_path_[node_index] = true;
    const tinygltf::Node& node = model_.nodes[node_index];
    const Mat4d node_to_world = parent_to_world * node_local_matrix(node);
    for (int child : node.children)
      if (child >= 0 && child < int(model_.nodes.size())) parents_[child] = node_index;
    if (node.mesh >= 0) add_mesh_instance(node_index, node_to_world);
    if (node.camera >= 0) add_camera(node_index, node_to_world);
    if (const int light = node_light(node); light >= 0) add_light(node_index, light, node_to_world);
    for (int child : node.children) visit(child, node_to_world);
    on_path_[node_index] = false;
  }

  std::string node_label(int node_index) const {
    const std::string& name = model_.nodes[node_index].name;
    return name.empty() ? "node " + std::to_string(node_index) : "node '" + name + "'";
  }

  // ---- meshes ----------------------------------------------------------

  void add_mesh_instance(int node_index, const Mat4d& node_to_world) {
    const tinygltf::Node& node = model_.nodes[node_index];
    if (node.mesh >= int(model_.meshes.size()))
      fail(node_label(node_index) + " refers to mesh " + std::to_string(node.mesh) + ", which does not exist");
    const tinygltf::Mesh& mesh = model_.meshes[node.mesh];
    const std::string mesh_name = mesh.name.empty() ? std::to_string(node.mesh) : mesh.name;
    const std::string base_name =
        !node.name.empty() ? node.name : (!mesh.name.empty() ? mesh.name : "mesh " + std::to_string(node.mesh));
    for (size_t p = 0; p < mesh.primitives.size(); ++p) {
      throw_if_stop_requested();
      std::shared_ptr<const TriangleMesh> triangles = primitive_mesh(node.mesh, int(p));
      if (!triangles) {
        warn("point and line primitives", "mesh '" + mesh_name + "' has point or line primitives, which limner does not draw");
        continue;
      }
      ObjectDesc object;
      object.name = mesh.primitives.size() > 1 ? base_name + "/primitive " + std::to_string(p) : base_name;
      object.mesh = std::move(triangles);
      object.mesh_source = label_ + "#" + mesh_name + "/" + std::to_string(p);
      object.transform = node_to_world.cast<float>();
      object.material = materials_.get(mesh.primitives[p].material);
      object.where = where_;
      scene_.objects.push_back(std::move(object));
      scene_.object_nodes.push_back(node_index);
      scene_.object_deformers.push_back(object_deformer(node_index, int(p)));
    }
  }

  // One TriangleMesh per (mesh, primitive), shared by every node instancing it.
  std::shared_ptr<const TriangleMesh> primitive_mesh(int mesh_index, int primitive_index) {
    const auto key = std::make_pair(mesh_index, primitive_index);
    if (auto found = meshes_.find(key); found != meshes_.end()) return found->second;
    std::shared_ptr<const TriangleMesh> mesh = build_primitive(mesh_index, primitive_index);
    meshes_.emplace(key, mesh);
    return mesh;
  }

  std::shared_ptr<const TriangleMesh> build_primitive(int mesh_index, int primitive_index) {
    const tinygltf::Mesh& source = model_.meshes[mesh_index];
    const tinygltf::Primitive& primitive = source.primitives[primitive_index];
    const std::string what = "mesh '" + (source.name.empty() ? std::to_string(mesh_index) : source.name) +
                             "' primitive " + std::to_string(primitive_index);
    const int mode = primitive.mode < 0 ? TINYGLTF_MODE_TRIANGLES : primitive.mode;
    if (mode != TINYGLTF_MODE_TRIANGLES && mode != TINYGLTF_MODE_TRIANGLE_STRIP && mode != TINYGLTF_MODE_TRIANGLE_FAN)
      return nullptr;

    auto mesh = std::make_shared<TriangleMesh>();
    mesh->name = source.name.empty() ? "mesh " + std::to_string(mesh_index) : source.name;
    if (source.primitives.size() > 1) mesh->name += "/" + std::to_string(primitive_index);

    const auto position = primitive.attributes.find("POSITION");
    if (position == primitive.attributes.end()) fail(what + " has no POSITION attribute");
    const std::vector<double> positions = read_accessor(position->second, {TINYGLTF_TYPE_VEC3}, what + " POSITION");
    const size_t vertex_count = positions.size() / 3;
    mesh->positions.resize(vertex_count);
    for (size_t v = 0; v < vertex_count; ++v)
      mesh->positions[v] = Vec3f(float(positions[3 * v]), float(positions[3 * v + 1]), float(positions[3 * v + 2]));

    if (const auto normal = primitive.attributes.find("NORMAL"); normal != primitive.attributes.end()) {
      const std::vector<double> normals = read_accessor(normal->second, {TINYGLTF_TYPE_VEC3}, what + " NORMAL");
      if (normals.size() != positions.size())
        fail(what + " has " + std::to_string(normals.size() / 3) + " normals for " + std::to_string(vertex_count) +
             " vertices");
      mesh->normals.resize(vertex_count);
      for (size_t v = 0; v < vertex_count; ++v)
        mesh->normals[v] = Vec3f(float(normals[3 * v]), float(normals[3 * v + 1]), float(normals[3 * v + 2]));
    }
    if (const auto uv = primitive.attributes.find("TEXCOORD_0"); uv != primitive.attributes.end()) {
      const std::vector<double> uvs = read_accessor(uv->second, {TINYGLTF_TYPE_VEC2}, what + " TEXCOORD_0");
      if (uvs.size() / 2 != vertex_count)
        fail(what + " has " + std::to_string(uvs.size() / 2) + " texture coordinates for " +
             std::to_string(vertex_count) + " vertices");
      mesh->uvs.resize(vertex_count);
      for (size_t v = 0; v < vertex_count; ++v) mesh->uvs[v] = Vec2f(float(uvs[2 * v]), float(uvs[2 * v + 1]));
    }
    read_material_attributes(primitive, what, *mesh);

    std::vector<uint32_t> indices;
    if (primitive.indices >= 0) {
      if (primitive.indices < int(model_.accessors.size())) {
        const int type = model_.accessors[primitive.indices].componentType;
        if (type != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE && type != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT &&
            type != TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT)
          fail(what + " indices must be unsigned byte, short or int (component type " + std::to_string(type) + ")");
      }
      const std::vector<double> values = read_accessor(primitive.indices, {TINYGLTF_TYPE_SCALAR}, what + " indices");
      indices.assign(values.begin(), values.end());
    } else {
      indices.resize(vertex_count);
      for (size_t v = 0; v < vertex_count; ++v) indices[v] = uint32_t(v);
    }
    mesh->triangles = assemble_triangles(indices, mode);

    try {
      validate_mesh(*mesh, where_);
    } catch (const Error& error) {
      fail(error.message());
    }
    if (!mesh->has_normals() || !normals_usable(*mesh))
      compute_vertex_normals(*mesh);
    else
      for (Vec3f& n : mesh->normals) n.normalize();
    return mesh;
  }

  // TEXCOORD_1 and COLOR_0 (linear RGB or RGBA), which materials use.
  void read_material_attributes(const tinygltf::Primitive& primitive, const std::string& what, TriangleMesh& mesh) const {
    const size_t vertex_count = mesh.positions.size();
    if (const auto uv = primitive.attributes.find("TEXCOORD_1"); uv != primitive.attributes.end()) {
      const std::vector<double> uvs = read_accessor(uv->second, {TINYGLTF_TYPE_VEC2}, what + " TEXCOORD_1");
      if (uvs.size() / 2 != vertex_count)
        fail(what + " has " + std::to_string(uvs.size() / 2) + " TEXCOORD_1 for " + std::to_string(vertex_count) + " vertices");
      mesh.uvs1.resize(vertex_count);
      for (size_t v = 0; v < vertex_count; ++v) mesh.uvs1[v] = Vec2f(float(uvs[2 * v]), float(uvs[2 * v + 1]));
    }
    const auto color = primitive.attributes.find("COLOR_0");
    if (color == primitive.attributes.end()) return;
    const std::vector<double> values = read_accessor(color->second, {TINYGLTF_TYPE_VEC3, TINYGLTF_TYPE_VEC4}, what + " COLOR_0");
    const tinygltf::Accessor& accessor = model_.accessors[color->second];
    const int components = accessor.type == TINYGLTF_TYPE_VEC4 ? 4 : 3;
    if (values.size() / components != vertex_count)
      fail(what + " has " + std::to_string(values.size() / components) + " colours for " + std::to_string(vertex_count) + " vertices");
    // Integer colours must be normalised (§3.7.2.1); some exporters forget to say so.
    const bool normalize = !accessor.normalized && accessor.componentType != TINYGLTF_COMPONENT_TYPE_FLOAT;
    mesh.colors.resize(vertex_count);
    for (size_t v = 0; v < vertex_count; ++v) {
      Vec4f c(1.0f, 1.0f, 1.0f, 1.0f);
      for (int k = 0; k < components; ++k) {
        const double value = values[v * components + k];
        c[k] = float(normalize ? normalized_value(value, accessor.componentType) : value);
      }
      mesh.colors[v] = c;
    }
  }

  // glTF 2.0 §3.7.2.1: triangle i of a strip is (v_i, v_{i+1+i%2}, v_{i+2-i%2}),
  // of a fan (v_{i+1}, v_{i+2}, v_0). Strips and fans repeat vertices to stitch;
  // such zero-area triangles are dropped.
  static std::vector<Vec3i> assemble_triangles(const std::vector<uint32_t>& indices, int mode) {
    std::vector<Vec3i> triangles;
    auto add = [&](uint32_t a, uint32_t b, uint32_t c, bool drop_repeats) {
      if (drop_repeats && (a == b || b == c || a == c)) return;
      triangles.emplace_back(int(a), int(b), int(c));
    };
    if (mode == TINYGLTF_MODE_TRIANGLES) {
      triangles.reserve(indices.size() / 3);
      for (size_t i = 0; i + 2 < indices.size(); i += 3) add(indices[i], indices[i + 1], indices[i + 2], false);
    } else if (mode == TINYGLTF_MODE_TRIANGLE_STRIP) {
      for (size_t i = 0; i + 2 < indices.size(); ++i)
        add(indices[i], indices[i + 1 + i % 2], indices[i + 2 - i % 2], true);
    } else {
      for (size_t i = 0; i + 2 < indices.size(); ++i) add(indices[i + 1], indices[i + 2], indices[0], true);
    }
    return triangles;
  }

  static bool normals_usable(const TriangleMesh& mesh) {
    for (const Vec3f& n : mesh.normals)
      if (!(n.squaredNorm() > 0.0f)) return false;
    return true;
  }

  // ---- accessors -------------------------------------------------------

  // Bytes [offset, offset + length) of buffer view `view_index`, bounds-checked.
  const unsigned char* view_bytes(int view_index, size_t offset, size_t length, size_t* stride,
                                  const std::string& what) const {
    if (view_index < 0 || view_index >= int(model_.bufferViews.size()))
      fail(what + " refers to buffer view " + std::to_string(view_index) + ", which does not exist");
    const tinygltf::BufferView& view = model_.bufferViews[view_index];
    if (view.buffer < 0 || view.buffer >= int(model_.buffers.size()))
      fail(what + ": buffer view " + std::to_string(view_index) + " refers to a missing buffer");
    const tinygltf::Buffer& buffer = model_.buffers[view.buffer];
    const std::optional<size_t> view_end = checked_sum({view.byteOffset, view.byteLength});
    if (!view_end || *view_end > buffer.data.size())
      fail(what + ": buffer view " + std::to_string(view_index) + " runs past the end of its buffer");
    const std::optional<size_t> end = checked_sum({offset, length});
    if (!end || *end > view.byteLength)
      fail(what + " runs past the end of buffer view " + std::to_string(view_index));
    if (stride) *stride = view.byteStride;
    return buffer.data.data() + view.byteOffset + offset;
  }

  // All values of an accessor, element by element, normalised if the accessor
  // says so, with sparse substitutions applied.
  std::vector<double> read_accessor(int accessor_index, std::initializer_list<int> types,
                                    const std::string& what) const {
    if (accessor_index < 0 || accessor_index >= int(model_.accessors.size()))
      fail(what + " refers to accessor " + std::to_string(accessor_index) + ", which does not exist");
    const tinygltf::Accessor& accessor = model_.accessors[accessor_index];
    if (std::find(types.begin(), types.end(), accessor.type) == types.end())
      fail(what + ": accessor " + std::to_string(accessor_index) + " has the wrong element type");
    const int components = tinygltf::GetNumComponentsInType(uint32_t(accessor.type));
    const int component_size = tinygltf::GetComponentSizeInBytes(uint32_t(accessor.componentType));
    if (components <= 0 || component_size <= 0)
      fail(what + ": accessor " + std::to_string(accessor_index) + " has an unknown component type");
    const size_t element_size = size_t(components) * size_t(component_size);
    const size_t count = accessor.count;
    const std::string accessor_what = what + ": accessor " + std::to_string(accessor_index);

    // Every size is checked before anything is allocated: the file's counts
    // are only trusted once its buffers are known to hold them.
    const unsigned char* bytes = nullptr;
    size_t stride = 0;
    if (accessor.bufferView >= 0 && count > 0) {
      view_bytes(accessor.bufferView, 0, 0, &stride, what);
      if (stride == 0) stride = element_size;
      if (stride < element_size || stride % size_t(component_size) != 0)
        fail(what + ": byte stride " + std::to_string(stride) + " does not fit its elements");
      const std::optional<size_t> last = checked_product({count - 1, stride});
      const std::optional<size_t> span = last ? checked_sum({*last, element_size}) : std::nullopt;
      if (!span) fail(accessor_what + " has " + std::to_string(count) + " elements, more than any buffer holds");
      bytes = view_bytes(accessor.bufferView, accessor.byteOffset, *span, nullptr, what);
    } else if (count > kMaxElementsWithoutBuffer) {
      // Zeros (and sparse substitutions) only: nothing in the file bounds the count.
      fail(accessor_what + " has " + std::to_string(count) + " elements without a buffer view; limner reads at most " +
           std::to_string(kMaxElementsWithoutBuffer));
    }
    const int sparse_count = accessor.sparse.isSparse ? accessor.sparse.count : 0;
    if (sparse_count < 0 || size_t(sparse_count) > count)
      fail(accessor_what + ": sparse count " + std::to_string(sparse_count) + " is not between 0 and the accessor's " +
           std::to_string(count) + " elements");

    std::vector<double> values(count * components, 0.0);
    auto decode = [&](const unsigned char* bytes, size_t stride, size_t n, double* out) {
      for (size_t e = 0; e < n; ++e)
        for (int c = 0; c < components; ++c) {
          const double raw = component_value(bytes + e * stride + c * component_size, accessor.componentType);
          out[e * components + c] = accessor.normalized ? normalized_value(raw, accessor.componentType) : raw;
        }
    };

    if (bytes) decode(bytes, stride, count, values.data());

    if (sparse_count > 0) {
      const size_t n = size_t(sparse_count);
      const int index_type = accessor.sparse.indices.componentType;
      const int index_size = tinygltf::GetComponentSizeInBytes(uint32_t(index_type));
      if (index_size <= 0) fail(what + ": sparse indices have an unknown component type");
      if (accessor.sparse.indices.byteOffset < 0 || accessor.sparse.values.byteOffset < 0)
        fail(what + ": sparse byte offsets must not be negative");
      // n ≤ count, and count elements fit in memory (values above), so these products cannot overflow.
      const unsigned char* index_bytes = view_bytes(accessor.sparse.indices.bufferView,
                                                    size_t(accessor.sparse.indices.byteOffset), n * size_t(index_size),
                                                    nullptr, what + " (sparse indices)");
      const unsigned char* value_bytes = view_bytes(accessor.sparse.values.bufferView,
                                                    size_t(accessor.sparse.values.byteOffset), n * element_size,
                                                    nullptr, what + " (sparse values)");
      std::vector<double> replacements(n * components);
      decode(value_bytes, element_size, n, replacements.data());
      for (size_t s = 0; s < n; ++s) {
        const double target = component_value(index_bytes + s * index_size, index_type);
        if (!(target >= 0.0 && target < double(count)))
          fail(what + ": sparse index " + std::to_string(target) + " is out of range");
        std::copy_n(&replacements[s * components], components, &values[size_t(target) * components]);
      }
    }
    return values;
  }

  // ---- cameras and lights ------------------------------------------------

  Frame frame_of(int node_index, const Mat4d& node_to_world) const {
    const std::optional<Frame> frame = orthonormal_frame(node_to_world);
    if (!frame) fail(node_label(node_index) + " has a degenerate transform (zero scale)");
    return *frame;
  }

  void add_camera(int node_index, const Mat4d& node_to_world) {
    const tinygltf::Node& node = model_.nodes[node_index];
    if (node.camera >= int(model_.cameras.size()))
      fail(node_label(node_index) + " refers to camera " + std::to_string(node.camera) + ", which does not exist");
    const tinygltf::Camera& source = model_.cameras[node.camera];
    CameraDesc camera;
    camera.name = !source.name.empty() ? source.name : node.name;
    camera.where = where_;
    if (source.type == "perspective") {
      camera.type = CameraType::Perspective;
      if (!(source.perspective.yfov > 0.0)) fail("camera '" + camera.name + "' has no positive yfov");
      camera.fov_degrees = float(source.perspective.yfov * 180.0 / std::numbers::pi);
      if (source.perspective.aspectRatio > 0.0) camera.aspect_ratio = float(source.perspective.aspectRatio);
    } else if (source.type == "orthographic") {
      camera.type = CameraType::Orthographic;
      const double ymag = std::abs(source.orthographic.ymag);
      const double xmag = std::abs(source.orthographic.xmag);
      if (!(ymag > 0.0)) fail("camera '" + camera.name + "' has no positive ymag");
      camera.ortho_height = float(2.0 * ymag);  // ymag is half the visible height
      if (xmag > 0.0) camera.aspect_ratio = float(xmag / ymag);
    } else {
      fail("camera '" + camera.name + "' has unknown type '" + source.type + "'");
    }
    place_camera(camera, frame_of(node_index, node_to_world));
    scene_.cameras.push_back(std::move(camera));
    scene_.camera_nodes.push_back(node_index);
  }

  // KHR_lights_punctual puts the light on a node as extensions.KHR_lights_punctual.light.
  static int node_light(const tinygltf::Node& node) {
    const auto extension = node.extensions.find("KHR_lights_punctual");
    if (extension == node.extensions.end() || !extension->second.Has("light")) return -1;
    const tinygltf::Value& light = extension->second.Get("light");
    return light.IsNumber() ? light.GetNumberAsInt() : -1;
  }

  void add_light(int node_index, int light_index, const Mat4d& node_to_world) {
    if (light_index >= int(model_.lights.size()))
      fail(node_label(node_index) + " refers to light " + std::to_string(light_index) + ", which does not exist");
    const tinygltf::Light& source = model_.lights[light_index];
    LightDesc light;
    light.name = !source.name.empty() ? source.name : model_.nodes[node_index].name;
    light.where = where_;
    if (source.color.size() == 3)
      light.color = Rgb(float(source.color[0]), float(source.color[1]), float(source.color[2]));
    light.intensity = float(source.intensity);
    place_light(light, frame_of(node_index, node_to_world));
    if (source.type == "directional") {
      light.type = LightType::Directional;
    } else if (source.type == "point") {
      light.type = LightType::Point;
    } else if (source.type == "spot") {
      light.type = LightType::Spot;
      light.inner_cone_degrees = float(source.spot.innerConeAngle * 180.0 / std::numbers::pi);
      light.outer_cone_degrees = float(source.spot.outerConeAngle * 180.0 / std::numbers::pi);
    } else {
      fail("light '" + light.name + "' has unknown type '" + source.type + "'");
    }
    scene_.lights.push_back(std::move(light));
    scene_.light_nodes.push_back(node_index);
  }

  // ---- animation ----------------------------------------------------------

  void read_animations() {
    std::vector<GltfNodePose> rest(model_.nodes.size());
    for (size_t n = 0; n < model_.nodes.size(); ++n) {
      const tinygltf::Node& node = model_.nodes[n];
      GltfNodePose& pose = rest[n];
      if (node.matrix.size() == 16) {
        pose.matrix = Eigen::Map<const Mat4d>(node.matrix.data());
        continue;
      }
      if (node.translation.size() == 3) pose.translation = Vec3d(node.translation[0], node.translation[1], node.translation[2]);
      if (node.rotation.size() == 4)
        pose.rotation = Eigen::Quaterniond(node.rotation[3], node.rotation[0], node.rotation[1], node.rotation[2]);
      if (node.scale.size() == 3) pose.scale = Vec3d(node.scale[0], node.scale[1], node.scale[2]);
    }
    std::vector<GltfClip> clips;
    for (size_t a = 0; a < model_.animations.size(); ++a) {
      const tinygltf::Animation& animation = model_.animations[a];
      const std::string what = "animation " + (animation.name.empty() ? std::to_string(a) : "'" + animation.name + "'");
      GltfClip clip;
      clip.name = animation.name;
      clip.channels.resize(model_.nodes.size());
      for (size_t c = 0; c < animation.channels.size(); ++c) {
        const tinygltf::AnimationChannel& channel = animation.channels[c];
        const std::string channel_what = what + " channel " + std::to_string(c);
        const std::string& path = channel.target_path;
        if (path != "translation" && path != "rotation" && path != "scale" && path != "weights") {
          warn("animation path " + path, channel_what + " animates '" + path + "', which limner does not animate");
          continue;
        }
        if (channel.target_node < 0) {
          warn("animation targets from extensions", channel_what + " targets no node (an extension's target), ignored");
          continue;
        }
        if (channel.target_node >= int(model_.nodes.size()))
          fail(channel_what + " targets node " + std::to_string(channel.target_node) + ", which does not exist");
        if (channel.sampler < 0 || channel.sampler >= int(animation.samplers.size()))
          fail(channel_what + " refers to sampler " + std::to_string(channel.sampler) + ", which does not exist");
        const tinygltf::AnimationSampler& source = animation.samplers[channel.sampler];
        GltfSampler sampler;
        bool known = true;
        sampler.interpolation = sampler_interpolation(source.interpolation, &known);
        if (!known) fail(channel_what + " has unknown interpolation '" + source.interpolation + "'");
        sampler.times = read_accessor(source.input, {TINYGLTF_TYPE_SCALAR}, channel_what + " input");
        for (size_t k = 1; k < sampler.times.size(); ++k)
          if (!(sampler.times[k] > sampler.times[k - 1])) fail(channel_what + ": key times must increase");
        const size_t keys_per_time = sampler.interpolation == GltfInterpolation::CubicSpline ? 3 : 1;
        if (path == "weights") {
          sampler.morph_weights = true;
          sampler.values = read_accessor(source.output, {TINYGLTF_TYPE_SCALAR}, channel_what + " output");
          const size_t targets = node_target_count(channel.target_node);
          if (targets == 0) fail(channel_what + " animates the weights of a node without morph targets");
          sampler.components = int(targets);
        } else {
          sampler.components = path == "rotation" ? 4 : 3;
          sampler.values = read_accessor(source.output, {path == "rotation" ? TINYGLTF_TYPE_VEC4 : TINYGLTF_TYPE_VEC3},
                                         channel_what + " output");
        }
        const size_t per_key = size_t(sampler.components) * keys_per_time;
        if (sampler.values.size() != sampler.times.size() * per_key)
          fail(channel_what + " has " + std::to_string(sampler.values.size() / sampler.components) +
               " output elements for " + std::to_string(sampler.times.size()) + " key times");
        if (sampler.times.empty()) continue;
        GltfNodeChannels& target = clip.channels[channel.target_node];
        (path == "translation" ? target.translation
         : path == "rotation"  ? target.rotation
         : path == "scale"     ? target.scale
                               : target.weights) = std::move(sampler);
      }
      clips.push_back(std::move(clip));
    }
    scene_.animation = std::make_shared<GltfSceneAnimation>(std::move(rest), parents_, std::move(clips));
  }

  // ---- skins and morph targets (glTF 2.0 §3.7.2.2, §3.7.3) ------------------

  // The morph targets of the mesh on `node_index` (0: none, or no mesh).
  size_t node_target_count(int node_index) const {
    const int mesh = model_.nodes[node_index].mesh;
    if (mesh < 0 || mesh >= int(model_.meshes.size())) return 0;
    size_t targets = 0;
    for (const tinygltf::Primitive& primitive : model_.meshes[mesh].primitives)
      targets = std::max(targets, primitive.targets.size());
    return targets;
  }

  ObjectDeformer object_deformer(int node_index, int primitive_index) {
    const tinygltf::Node& node = model_.nodes[node_index];
    ObjectDeformer deformer;
    deformer.deformation = primitive_deformation(node.mesh, primitive_index, node.skin >= 0);
    if (!deformer.deformation) return deformer;
    if (node.skin >= 0) {
      if (node.skin >= int(model_.skins.size()))
        fail(node_label(node_index) + " refers to skin " + std::to_string(node.skin) + ", which does not exist");
      if (deformer.deformation->skinned()) deformer.skin = node.skin;
    }
    const size_t targets = deformer.deformation->target_count();
    if (node.weights.size() == targets) deformer.weights = node.weights;
    else deformer.weights = deformer.deformation->default_weights;
    return deformer;
  }

  // Morph targets and skin weights of one primitive, shared by every node instancing it; null when it has neither.
  std::shared_ptr<const MeshDeformation> primitive_deformation(int mesh_index, int primitive_index, bool with_skin) {
    const auto key = std::make_tuple(mesh_index, primitive_index, with_skin);
    if (auto found = deformations_.find(key); found != deformations_.end()) return found->second;
    std::shared_ptr<const MeshDeformation> made = build_deformation(mesh_index, primitive_index, with_skin);
    deformations_.emplace(key, made);
    return made;
  }

  std::shared_ptr<const MeshDeformation> build_deformation(int mesh_index, int primitive_index, bool with_skin) {
    const tinygltf::Mesh& source = model_.meshes[mesh_index];
    const tinygltf::Primitive& primitive = source.primitives[primitive_index];
    const std::string what = "mesh '" + (source.name.empty() ? std::to_string(mesh_index) : source.name) +
                             "' primitive " + std::to_string(primitive_index);
    const std::shared_ptr<const TriangleMesh> mesh = primitive_mesh(mesh_index, primitive_index);
    const size_t vertex_count = mesh->vertex_count();
    auto deformation = std::make_shared<MeshDeformation>();
    auto vectors = [&](const std::map<std::string, int>& attributes, const char* name, const std::string& label) {
      std::vector<Vec3f> out;
      const auto found = attributes.find(name);
      if (found == attributes.end()) return out;
      const std::vector<double> values = read_accessor(found->second, {TINYGLTF_TYPE_VEC3}, label);
      if (values.size() != 3 * vertex_count)
        fail(label + " has " + std::to_string(values.size() / 3) + " elements for " + std::to_string(vertex_count) + " vertices");
      out.resize(vertex_count);
      for (size_t v = 0; v < vertex_count; ++v) out[v] = Vec3f(float(values[3 * v]), float(values[3 * v + 1]), float(values[3 * v + 2]));
      return out;
    };
    for (size_t t = 0; t < primitive.targets.size(); ++t) {
      const std::string label = what + " morph target " + std::to_string(t);
      deformation->target_positions.push_back(vectors(primitive.targets[t], "POSITION", label + " POSITION"));
      deformation->target_normals.push_back(mesh->has_normals() ? vectors(primitive.targets[t], "NORMAL", label + " NORMAL")
                                                                : std::vector<Vec3f>{});
      if (primitive.targets[t].count("TANGENT")) warn("morph target tangents", label + " has tangents, which limner does not use");
    }
    deformation->default_weights.assign(primitive.targets.size(), 0.0);
    if (source.weights.size() == primitive.targets.size()) deformation->default_weights = source.weights;

    if (with_skin) {
      // JOINTS_n / WEIGHTS_n come in pairs of four influences each.
      std::vector<std::vector<double>> joint_sets, weight_sets;
      for (int set = 0;; ++set) {
        const auto joints = primitive.attributes.find("JOINTS_" + std::to_string(set));
        const auto weights = primitive.attributes.find("WEIGHTS_" + std::to_string(set));
        if (joints == primitive.attributes.end() || weights == primitive.attributes.end()) {
          if (joints != weights) fail(what + " has JOINTS_" + std::to_string(set) + " or WEIGHTS_" + std::to_string(set) + " without the other");
          break;
        }
        const std::string n = std::to_string(set);
        joint_sets.push_back(read_accessor(joints->second, {TINYGLTF_TYPE_VEC4}, what + " JOINTS_" + n));
        weight_sets.push_back(read_accessor(weights->second, {TINYGLTF_TYPE_VEC4}, what + " WEIGHTS_" + n));
        if (joint_sets.back().size() != 4 * vertex_count || weight_sets.back().size() != 4 * vertex_count)
          fail(what + " JOINTS_" + n + "/WEIGHTS_" + n + " do not have one element per vertex");
      }
      const int influences = int(4 * joint_sets.size());
      deformation->influences = influences;
      deformation->joints.resize(vertex_count * influences);
      deformation->weights.resize(vertex_count * influences);
      for (size_t v = 0; v < vertex_count; ++v)
        for (int k = 0; k < influences; ++k) {
          const double joint = joint_sets[k / 4][4 * v + k % 4];
          const double weight = weight_sets[k / 4][4 * v + k % 4];
          if (!(joint >= 0.0) || !(weight >= 0.0) || !std::isfinite(weight))
            fail(what + ": vertex " + std::to_string(v) + " has a negative or non-finite joint or weight");
          deformation->joints[v * influences + k] = int(joint);
          deformation->weights[v * influences + k] = float(weight);
        }
    }
    if (deformation->target_count() == 0 && !deformation->skinned()) return nullptr;
    return deformation;
  }

  void read_skins() {
    for (size_t s = 0; s < model_.skins.size(); ++s) {
      const tinygltf::Skin& source = model_.skins[s];
      const std::string what = "skin " + (source.name.empty() ? std::to_string(s) : "'" + source.name + "'");
      ImportedSkin skin;
      skin.name = source.name;
      skin.joints = source.joints;
      for (int joint : skin.joints)
        if (joint < 0 || joint >= int(model_.nodes.size()))
          fail(what + " has joint node " + std::to_string(joint) + ", which does not exist");
      skin.inverse_bind.assign(skin.joints.size(), Mat4d::Identity());
      if (source.inverseBindMatrices >= 0) {
        const std::vector<double> values =
            read_accessor(source.inverseBindMatrices, {TINYGLTF_TYPE_MAT4}, what + " inverseBindMatrices");
        if (values.size() != 16 * skin.joints.size())
          fail(what + " has " + std::to_string(values.size() / 16) + " inverse bind matrices for " +
               std::to_string(skin.joints.size()) + " joints");
        for (size_t j = 0; j < skin.joints.size(); ++j) skin.inverse_bind[j] = Eigen::Map<const Mat4d>(&values[16 * j]);
      }
      scene_.skins.push_back(std::move(skin));
    }
    // Each skinned object's joint indices must name joints of its skin.
    for (size_t i = 0; i < scene_.object_deformers.size(); ++i) {
      const ObjectDeformer& deformer = scene_.object_deformers[i];
      if (!deformer.deformation) continue;
      if (deformer.skin >= 0) {
        const size_t joints = scene_.skins[deformer.skin].joints.size();
        for (size_t k = 0; k < deformer.deformation->joints.size(); ++k)
          if (deformer.deformation->weights[k] > 0.0f && size_t(deformer.deformation->joints[k]) >= joints)
            fail("object '" + scene_.objects[i].name + "' uses joint " + std::to_string(deformer.deformation->joints[k]) +
                 " of a skin with " + std::to_string(joints) + " joints");
        scene_.objects[i].skin_joints = int(joints);
      }
      scene_.objects[i].morph_targets = int(deformer.deformation->target_count());
    }
  }

  // Extensions limner reads; everything else the file uses is reported once.
  void warn_about_extensions() {
    for (const std::string& extension : model_.extensionsUsed) {
      if (extension == "KHR_lights_punctual") continue;
      std::string what = "uses the extension " + extension + ", which limner ignores";
      if (extension.rfind("KHR_materials_", 0) == 0)
        what += " (the looks take their colours from the scene's styles)";
      else if (extension == "EXT_mesh_gpu_instancing")
        what += ": only each node's own mesh is drawn, not its instances";
      else if (extension == "KHR_draco_mesh_compression" || extension == "EXT_meshopt_compression")
        what += " (compressed meshes cannot be read)";
      warn("extension " + extension, what);
    }
  }

  std::string label_;
  const tinygltf::Model& model_;
  SourceLocation where_;
  ImportedScene scene_;
  GltfMaterials materials_;
  std::map<std::pair<int, int>, std::shared_ptr<const TriangleMesh>> meshes_;
  std::map<std::tuple<int, int, bool>, std::shared_ptr<const MeshDeformation>> deformations_;
  std::vector<bool> on_path_;
  std::vector<int> parents_;
};

std::string trimmed(std::string text) {
  while (!text.empty() && (text.back() == '\n' || text.back() == ' ')) text.pop_back();
  return text;
}

// Deeper than any glTF asset nests (a handful of levels, `extras` a few more),
// shallow enough for tinygltf's recursion on any thread's stack.
constexpr int kMaxGltfNesting = 512;

// The JSON of a .gltf (the whole file) or of a .glb (its first chunk, glTF
// 2.0 §4.4.3: a 12-byte header, then the chunk's length and type); an empty
// view for a malformed container, which tinygltf then reports.
std::string_view gltf_json_text(const std::vector<unsigned char>& bytes, bool binary) {
  const char* text = reinterpret_cast<const char*>(bytes.data());
  if (!binary) return std::string_view(text, bytes.size());
  if (bytes.size() < 20) return {};
  uint32_t length = 0;
  std::memcpy(&length, bytes.data() + 12, 4);
  if (length > bytes.size() - 20) return {};
  return std::string_view(text + 20, length);
}

}  // namespace

ImportedScene imported_scene_at(const ImportedScene& scene, double seconds, int clip) {
  if (!scene.animation) return scene;
  const GltfSceneAnimation& animation = *scene.animation;
  ImportedScene posed = scene;
  // Joint matrices per skin, computed once for all the objects bound to it.
  std::vector<std::vector<Mat4d>> joint_matrices(scene.skins.size());
  for (size_t s = 0; s < scene.skins.size(); ++s) {
    const ImportedSkin& skin = scene.skins[s];
    joint_matrices[s].resize(skin.joints.size());
    for (size_t j = 0; j < skin.joints.size(); ++j)
      joint_matrices[s][j] = animation.world_at(skin.joints[j], seconds, clip) * skin.inverse_bind[j];
  }
  for (size_t i = 0; i < posed.objects.size() && i < posed.object_nodes.size(); ++i) {
    ObjectDesc& object = posed.objects[i];
    const int node = posed.object_nodes[i];
    if (animation.moves(node, clip)) object.transform = animation.world_at(node, seconds, clip).cast<float>();
    if (i >= scene.object_deformers.size() || !scene.object_deformers[i].deformation) continue;
    const ObjectDeformer& deformer = scene.object_deformers[i];
    const std::vector<double> weights = animation.weights_at(node, seconds, clip, deformer.weights);
    static const std::vector<Mat4d> no_joints;
    const std::vector<Mat4d>& joints = deformer.skin >= 0 ? joint_matrices[deformer.skin] : no_joints;
    auto deformed = std::make_shared<TriangleMesh>(deform_mesh(*object.mesh, *deformer.deformation, weights, joints));
    object.rest_mesh = object.mesh;
    object.mesh = std::move(deformed);
    // The skinned mesh's own node transform is ignored (glTF 2.0 §3.7.3.3): the joints place it.
    if (deformer.skin >= 0) object.transform = Mat4f::Identity();
  }
  for (size_t i = 0; i < posed.cameras.size() && i < posed.camera_nodes.size(); ++i) {
    if (!animation.moves(posed.camera_nodes[i], clip)) continue;
    const std::optional<Frame> frame = orthonormal_frame(animation.world_at(posed.camera_nodes[i], seconds, clip));
    if (!frame) throw_input_error(posed.cameras[i].where, "the animated camera '" + posed.cameras[i].name + "' degenerates (zero scale)");
    place_camera(posed.cameras[i], *frame);
  }
  for (size_t i = 0; i < posed.lights.size() && i < posed.light_nodes.size(); ++i) {
    if (!animation.moves(posed.light_nodes[i], clip)) continue;
    const std::optional<Frame> frame = orthonormal_frame(animation.world_at(posed.light_nodes[i], seconds, clip));
    if (!frame) throw_input_error(posed.lights[i].where, "the animated light '" + posed.lights[i].name + "' degenerates (zero scale)");
    place_light(posed.lights[i], *frame);
  }
  return posed;
}

ImportedScene import_gltf(const std::filesystem::path& file, const SourceLocation& where) {
  std::string extension = file.extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  const bool binary = extension == ".glb";
  auto refuse = [&](const std::string& reason) {
    throw_input_error(where, "cannot load glTF file '" + file.string() + "': " + reason);
  };
  // Read here rather than by tinygltf, so that the JSON's nesting is checked
  // before tinygltf's recursive reader sees it (and a FIFO is never opened).
  require_regular_file(file, where, "glTF file");
  if (!confined_folder().empty() && !file_allowed(file.string()))
    refuse("it is outside " + confined_folder().string() + ", the folder the preview server may read");
  std::vector<unsigned char> bytes;
  std::string read_error;
  if (!tinygltf::ReadWholeFile(&bytes, &read_error, file.string(), nullptr)) refuse(trimmed(read_error));
  if (bytes.empty()) refuse("the file is empty");
  if (bytes.size() >= (size_t(1) << 32)) refuse("the file is 4 GiB or larger, the most glTF allows");
  const std::string_view json = gltf_json_text(bytes, binary);
  if (json_nesting_depth(json) > kMaxGltfNesting)
    refuse("its JSON nests arrays or objects more than " + std::to_string(kMaxGltfNesting) + " deep");

  tinygltf::TinyGLTF loader;
  // Images are kept encoded and only those a material's base colour uses are
  // decoded (io/image_reader.h); one that cannot be read leaves its material untextured.
  GltfImageBytes images;
  loader.SetImageLoader(gltf_image_capture, &images);
  if (!confined_folder().empty())
    loader.SetFsCallbacks({&tinygltf::FileExists, &tinygltf::ExpandFilePath, &read_confined_file,
                           &tinygltf::WriteWholeFile, nullptr});
  tinygltf::Model model;
  std::string error, warning;
  const std::string base_dir = file.parent_path().string();
  const auto size = static_cast<unsigned int>(bytes.size());
  const bool loaded =
      binary ? loader.LoadBinaryFromMemory(&model, &error, &warning, bytes.data(), size, base_dir)
             : loader.LoadASCIIFromString(&model, &error, &warning, reinterpret_cast<const char*>(bytes.data()), size,
                                          base_dir);
  // Warnings from tinygltf 2.7 only concern images, which limner does not use;
  // they are reported only when the load fails as well.
  if (!loaded) {
    std::string message = trimmed(error);
    if (!trimmed(warning).empty()) message += (message.empty() ? "" : "; ") + trimmed(warning);
    if (message.empty()) message = "tinygltf could not parse it";
    refuse(message);
  }
  return GltfReader(file, model, images, where).read();
}

}  // namespace limner
