// Loading other formats into scene pieces: glTF 2.0 through tinygltf (meshes,
// node hierarchy, cameras, KHR_lights_punctual), everything else through Assimp.
#pragma once

#include "core/error.h"
#include "scene/gltf_animation.h"
#include "scene/scene_desc.h"

#include <filesystem>
#include <optional>
#include <vector>

namespace limner {

struct ImportedScene {
  std::vector<ObjectDesc> objects;  // one per glTF mesh primitive / Assimp mesh instance, world transform baked into `transform`
  std::vector<CameraDesc> cameras;  // in file order; the first is used when a scene has no camera of its own
  std::vector<LightDesc> lights;
  // glTF node animation (null when the file has none) and, for each entry of
  // objects / cameras / lights, the node it came from (so it can be posed).
  std::shared_ptr<const GltfSceneAnimation> animation;
  std::vector<int> object_nodes, camera_nodes, light_nodes;
};

// glTF 2.0 (.gltf, .glb). Errors (unreadable, malformed) are BadInput at `where`, naming the file.
ImportedScene import_gltf(const std::filesystem::path& file, const SourceLocation& where);

// Any format Assimp reads (.obj, .ply, .stl, .fbx, .dae, …): one TriangleMesh
// per Assimp mesh, node transforms applied. Cameras and lights are ignored.
ImportedScene import_mesh_file(const std::filesystem::path& file, const SourceLocation& where);

// The scene posed `seconds` into its animation: every object, camera and
// light under an animated node placed by its sampled world matrix. A scene
// without animation comes back as it is. A camera or light whose animated
// matrix degenerates (zero scale) is a BadInput error at its location.
ImportedScene imported_scene_at(const ImportedScene& scene, double seconds);

// Dispatches on the extension.
ImportedScene import_file(const std::filesystem::path& file, const SourceLocation& where);

}  // namespace limner
