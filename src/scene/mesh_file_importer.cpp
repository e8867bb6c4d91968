// Mesh files in any format Assimp reads (OBJ, PLY, STL, FBX, Collada, …):
// one TriangleMesh per Assimp mesh, shared by the nodes that instance it, with
// the node transforms baked into ObjectDesc::transform. Polygons, quads,
// strips and fans are triangulated (aiProcess_Triangulate), per-corner
// normals and texture coordinates kept. Cameras, lights, animations, bones
// and point or line primitives are not used, each said once in a warning
// (for glTF use import_gltf: Assimp 5.2 gets glTF cameras wrong). PLY
// triangle strips (`tristrips`), which Assimp 5.2 reads as one triangle, are
// read by read_ply_triangle_strips. A file that yields far fewer triangles
// than the faces it declares (PLY `element face N`, OBJ `f` lines) is an error.
#include "scene/importer.h"

#include "core/color.h"
#include "core/file_confinement.h"
#include "core/stop_request.h"
#include "scene/assimp_materials.h"
#include "scene/ply_header.h"

#include <assimp/DefaultIOSystem.h>
#include <assimp/Importer.hpp>
#include <assimp/ProgressHandler.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <cctype>
#include <filesystem>
#include <fstream>
#include <optional>
#include <system_error>

namespace limner {
namespace {

// aiMatrix4x4 is row-major (a1..a4 is the first row) and, like Eigen here,
// acts on column vectors with the translation in the fourth column, so the
// element (row, column) carries over unchanged.
Mat4d to_eigen(const aiMatrix4x4& m) {
  Mat4d result;
  for (unsigned row = 0; row < 4; ++row)
    for (unsigned column = 0; column < 4; ++column) result(row, column) = double(m[row][column]);
  return result;
}

// Checks a mesh read from `label` (BadInput naming the file) and gives it unit
// normals: the file's when every one is usable, else computed from the faces.
void finish_mesh(TriangleMesh& mesh, const std::string& label, const SourceLocation& where) {
  try {
    validate_mesh(mesh, where);
  } catch (const Error& error) {
    throw_input_error(where, "mesh file '" + label + "': " + error.message());
  }
  bool normals_usable = mesh.has_normals();
  for (const Vec3f& n : mesh.normals) normals_usable = normals_usable && n.squaredNorm() > 0.0f;
  if (normals_usable)
    for (Vec3f& n : mesh.normals) n.normalize();
  else
    compute_vertex_normals(mesh);
}

class MeshFileReader {
 public:
  MeshFileReader(const std::filesystem::path& file, const aiScene& scene, const SourceLocation& where)
      : label_(file.string()), scene_(scene), where_(where), meshes_(scene.mNumMeshes), materials_(scene, file, where) {}

  ImportedScene read() {
    if (scene_.mRootNode) visit(*scene_.mRootNode, Mat4d::Identity());
    throw_if_stop_requested();
    if (result_.objects.empty()) fail("the file has no triangles");
    if (scene_.mNumCameras > 0) warn("cameras", "its cameras are not used (limner reads cameras from glTF files and scenes)");
    if (scene_.mNumLights > 0) warn("lights", "its lights are not used (limner reads lights from glTF files and scenes)");
    if (scene_.mNumAnimations > 0) warn("animations", "its animations are not played (limner plays glTF animation)");
    for (unsigned m = 0; m < scene_.mNumMeshes; ++m) {
      const aiMesh& mesh = *scene_.mMeshes[m];
      if (mesh.mNumBones > 0) warn("skins", "mesh '" + mesh_label(m) + "' has bones, which are not used (its rest pose is drawn)");
      if (mesh.mNumAnimMeshes > 0) warn("morph targets", "mesh '" + mesh_label(m) + "' has morph targets, which are not used");
      if (!(mesh.mPrimitiveTypes & aiPrimitiveType_TRIANGLE))
        warn("point and line primitives", "mesh '" + mesh_label(m) + "' holds points or lines, which limner does not draw");
    }
    return std::move(result_);
  }

  // Triangles of the distinct meshes read.
  size_t triangle_count() const {
    size_t total = 0;
    for (const auto& mesh : meshes_)
      if (mesh && *mesh) total += (*mesh)->triangle_count();
    return total;
  }

 private:
  [[noreturn]] void fail(const std::string& message) const {
    throw_input_error(where_, "mesh file '" + label_ + "': " + message);
  }

  void warn(const std::string& kind, const std::string& message) {
    for (const SceneWarning& warning : result_.warnings)
      if (warning.kind == kind) return;
    result_.warnings.push_back({kind, label_ + ": " + message});
  }

  void visit(const aiNode& node, const Mat4d& parent_to_world) {
    throw_if_stop_requested();
    const Mat4d node_to_world = parent_to_world * to_eigen(node.mTransformation);
    for (unsigned i = 0; i < node.mNumMeshes; ++i) {
      const unsigned mesh_index = node.mMeshes[i];
      if (mesh_index >= scene_.mNumMeshes) fail("a node refers to a mesh that does not exist");
      std::shared_ptr<const TriangleMesh> mesh = triangle_mesh(mesh_index);
      if (!mesh) continue;  // points or lines
      ObjectDesc object;
      const std::string node_name = node.mName.C_Str();
      const std::string mesh_name = mesh_label(mesh_index);
      object.name = node_name.empty() ? mesh_name : (node.mNumMeshes > 1 ? node_name + "/" + mesh_name : node_name);
      object.mesh = std::move(mesh);
      object.mesh_source = scene_.mNumMeshes > 1 ? label_ + "#" + mesh_name : label_;
      object.transform = node_to_world.cast<float>();
      object.material = materials_.get(scene_.mMeshes[mesh_index]->mMaterialIndex, object.mesh->colors.size() > 0);
      object.where = where_;
      result_.objects.push_back(std::move(object));
    }
    for (unsigned c = 0; c < node.mNumChildren; ++c) visit(*node.mChildren[c], node_to_world);
  }

  std::string mesh_label(unsigned mesh_index) const {
    const std::string name = scene_.mMeshes[mesh_index]->mName.C_Str();
    return name.empty() ? "mesh " + std::to_string(mesh_index) : name;
  }

  // Built on first use and shared by every node instancing the mesh.
  std::shared_ptr<const TriangleMesh> triangle_mesh(unsigned mesh_index) {
    std::optional<std::shared_ptr<const TriangleMesh>>& cached = meshes_[mesh_index];
    if (!cached) cached = build(*scene_.mMeshes[mesh_index], mesh_label(mesh_index));
    return *cached;
  }

  std::shared_ptr<const TriangleMesh> build(const aiMesh& source, const std::string& name) const {
    // aiProcess_SortByPType leaves each mesh with one primitive type.
    if (!(source.mPrimitiveTypes & aiPrimitiveType_TRIANGLE)) return nullptr;
    auto mesh = std::make_shared<TriangleMesh>();
    mesh->name = name;
    const unsigned vertex_count = source.mNumVertices;
    mesh->positions.resize(vertex_count);
    for (unsigned v = 0; v < vertex_count; ++v) {
      const aiVector3D& p = source.mVertices[v];
      mesh->positions[v] = Vec3f(p.x, p.y, p.z);
    }
    if (source.mNormals) {
      mesh->normals.resize(vertex_count);
      for (unsigned v = 0; v < vertex_count; ++v) {
        const aiVector3D& n = source.mNormals[v];
        mesh->normals[v] = Vec3f(n.x, n.y, n.z);
      }
    }
    if (source.mTextureCoords[0]) {
      mesh->uvs.resize(vertex_count);
      for (unsigned v = 0; v < vertex_count; ++v) {
        const aiVector3D& uv = source.mTextureCoords[0][v];
        mesh->uvs[v] = Vec2f(uv.x, uv.y);
      }
    }
    if (source.mColors[0]) {
      // Vertex colours as the files hold them (PLY's bytes, OBJ's extra columns): sRGB-encoded.
      mesh->colors.resize(vertex_count);
      for (unsigned v = 0; v < vertex_count; ++v) {
        const aiColor4D& c = source.mColors[0][v];
        mesh->colors[v] = Vec4f(srgb_to_linear(c.r), srgb_to_linear(c.g), srgb_to_linear(c.b), c.a);
      }
    }
    mesh->triangles.reserve(source.mNumFaces);
    for (unsigned f = 0; f < source.mNumFaces; ++f) {
      const aiFace& face = source.mFaces[f];
      if (face.mNumIndices != 3) continue;  // a stray point or line
      mesh->triangles.emplace_back(int(face.mIndices[0]), int(face.mIndices[1]), int(face.mIndices[2]));
    }
    finish_mesh(*mesh, label_, where_);
    return mesh;
  }

  std::string label_;
  const aiScene& scene_;
  SourceLocation where_;
  ImportedScene result_;
  std::vector<std::optional<std::shared_ptr<const TriangleMesh>>> meshes_;
  AssimpMaterials materials_;
};

// Assimp asks it now and then while it reads and post-processes: false makes
// ReadFile give up, so Ctrl+C stops a large import (core/stop_request.h).
class StopRequestProgress : public Assimp::ProgressHandler {
 public:
  bool Update(float) override { return !stop_requested(); }
};

// Assimp opens side files itself (an OBJ's .mtl, a glTF's buffers); under a
// file confinement (the preview server) each must lie inside the scene's folder.
class ConfinedIOSystem : public Assimp::DefaultIOSystem {
 public:
  explicit ConfinedIOSystem(std::filesystem::path folder) : folder_(std::move(folder)) {}
  bool Exists(const char* file) const override {
    return path_inside_folder(file, folder_) && Assimp::DefaultIOSystem::Exists(file);
  }
  Assimp::IOStream* Open(const char* file, const char* mode) override {
    if (!path_inside_folder(file, folder_)) return nullptr;
    return Assimp::DefaultIOSystem::Open(file, mode);
  }

 private:
  std::filesystem::path folder_;
};

std::string lowercase_extension(const std::filesystem::path& file) {
  std::string extension = file.extension().string();
  for (char& c : extension) c = char(std::tolower((unsigned char)c));
  return extension;
}

// The faces a file says it has (each gives at least one triangle); 0 when the format does not say.
size_t declared_faces(const std::filesystem::path& file, const std::optional<PlyHeader>& ply) {
  if (ply) {
    const PlyElement* faces = ply->element("face");
    return faces ? faces->count : 0;
  }
  if (lowercase_extension(file) != ".obj") return 0;
  std::ifstream in(file);
  std::string line;
  size_t faces = 0;
  while (std::getline(in, line)) {
    const size_t start = line.find_first_not_of(" \t");
    if (start != std::string::npos && line.compare(start, 2, "f ") == 0) ++faces;
  }
  return faces;
}

ImportedScene import_ply_strips(const std::filesystem::path& file, const PlyHeader& header, const SourceLocation& where) {
  auto mesh = std::make_shared<TriangleMesh>(read_ply_triangle_strips(file, header, where));
  if (mesh->triangles.empty()) throw_input_error(where, "mesh file '" + file.string() + "': its triangle strips hold no triangles");
  finish_mesh(*mesh, file.string(), where);
  ImportedScene scene;
  ObjectDesc object;
  object.name = mesh->name;
  object.mesh = std::move(mesh);
  object.mesh_source = file.string();
  object.where = where;
  scene.objects.push_back(std::move(object));
  scene.object_deformers.resize(1);
  return scene;
}

}  // namespace

ImportedScene import_mesh_file(const std::filesystem::path& file, const SourceLocation& where) {
  const std::string label = file.string();
  std::error_code status_error;
  if (!std::filesystem::is_regular_file(file, status_error))
    throw_input_error(where, "cannot read mesh file '" + label + "': " +
                                 (std::filesystem::exists(file, status_error) ? "not a regular file"
                                                                               : "no such file"));
  if (!std::ifstream(file, std::ios::binary))
    throw_input_error(where, "cannot read mesh file '" + label + "': permission denied");

  const std::optional<PlyHeader> ply = lowercase_extension(file) == ".ply" ? read_ply_header(file) : std::nullopt;
  if (lowercase_extension(file) == ".ply" && !ply)
    throw_input_error(where, "cannot read mesh file '" + label + "': not a PLY file, or its header is malformed");
  if (ply && ply->element("tristrips") && !ply->element("face")) return import_ply_strips(file, *ply, where);
  if (ply) check_ply_faces(file, *ply, where);

  // No aiProcess_ConvertToLeftHanded (limner is right-handed, like the files)
  // and no aiProcess_FlipUVs: texture coordinates stay as the file stores them.
  Assimp::Importer importer;
  if (!confined_folder().empty()) importer.SetIOHandler(new ConfinedIOSystem(confined_folder()));
  importer.SetProgressHandler(new StopRequestProgress());  // owned by the importer, as the IO handler is
  const aiScene* scene = importer.ReadFile(label, aiProcess_Triangulate | aiProcess_JoinIdenticalVertices |
                                                      aiProcess_GenSmoothNormals | aiProcess_SortByPType);
  throw_if_stop_requested();  // Assimp gave up because of it, or it came as the file ended
  if (!scene) {
    std::string message = importer.GetErrorString();
    if (message.empty()) message = "Assimp could not read it";
    throw_input_error(where, "cannot read mesh file '" + label + "': " + message);
  }
  MeshFileReader reader(file, *scene, where);
  ImportedScene imported = reader.read();
  imported.object_deformers.resize(imported.objects.size());
  const size_t declared = declared_faces(file, ply);
  const size_t read = reader.triangle_count();
  if (read < declared / 2)
    throw_input_error(where, "mesh file '" + label + "': it declares " + std::to_string(declared) + " faces but only " +
                                 std::to_string(read) + (read == 1 ? " triangle" : " triangles") +
                                 " could be read from it (a truncated or malformed file?)");
  return imported;
}

}  // namespace limner
