// Loading other formats into scene pieces: glTF 2.0 through tinygltf (meshes,
// node hierarchy, cameras, KHR_lights_punctual), everything else through Assimp.
#pragma once

#include "core/error.h"
#include "scene/gltf_animation.h"
#include "scene/mesh_deformation.h"
#include "scene/scene_desc.h"

#include <filesystem>
#include <optional>
#include <vector>

namespace limner {

// A glTF skin: its joints (node indices) and their inverse bind matrices.
struct ImportedSkin {
  std::string name;
  std::vector<int> joints;
  std::vector<Mat4d> inverse_bind;  // one per joint (identity when the file gives none)
};

// How one imported object deforms: its primitive's morph targets and skin
// weights, the skin it is bound to (−1: none) and its node's morph weights.
struct ObjectDeformer {
  std::shared_ptr<const MeshDeformation> deformation;  // null: the object is rigid
  int skin = -1;
  std::vector<double> weights;  // the node's `weights`, else the mesh's, else zeros
};

struct ImportedScene {
  std::vector<ObjectDesc> objects;  // one per glTF mesh primitive / Assimp mesh instance, world transform baked into `transform`
  std::vector<CameraDesc> cameras;  // in file order; the first is used when a scene has no camera of its own
  std::vector<LightDesc> lights;
  // glTF node animation (null when the file has none) and, for each entry of
  // objects / cameras / lights, the node it came from (so it can be posed).
  std::shared_ptr<const GltfSceneAnimation> animation;
  std::vector<int> object_nodes, camera_nodes, light_nodes;
  std::vector<ImportedSkin> skins;
  std::vector<ObjectDeformer> object_deformers;  // one per object
  // What the file holds that limner does not use, one entry per kind.
  std::vector<SceneWarning> warnings;
};

// glTF 2.0 (.gltf, .glb). Errors (unreadable, malformed) are BadInput at `where`, naming the file.
ImportedScene import_gltf(const std::filesystem::path& file, const SourceLocation& where);

// Any format Assimp reads (.obj, .ply, .stl, .fbx, .dae, …): one TriangleMesh
// per Assimp mesh, node transforms applied. Cameras and lights are ignored.
ImportedScene import_mesh_file(const std::filesystem::path& file, const SourceLocation& where);

// The scene posed `seconds` into clip `clip` of its animation (kAllClips:
// every clip at once): every object, camera and light under an animated node
// placed by its sampled world matrix, morph targets weighted and skins bound
// (a skinned object's vertices are then in world space and its transform the
// identity, glTF 2.0 §3.7.3.3; its rest_mesh is the mesh as stored). A scene
// without animation, skins or morph targets comes back as it is. A camera or
// light whose animated matrix degenerates (zero scale) is a BadInput error at
// its location.
ImportedScene imported_scene_at(const ImportedScene& scene, double seconds, int clip = kAllClips);

// Dispatches on the extension.
ImportedScene import_file(const std::filesystem::path& file, const SourceLocation& where);

}  // namespace limner
