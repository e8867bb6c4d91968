// The scene description: what a scene file (JSON, glTF, a mesh file) says,
// resolved into plain data with meshes loaded. Looks read their own
// parameters from `styles` through Parameters, so typos are still caught.
#pragma once

#include "core/color.h"
#include "core/error.h"
#include "core/math.h"
#include "core/parameters.h"
#include "geometry/triangle_mesh.h"

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace limner {

enum class PixelFilter { Box, Tent };

struct RenderSettings {
  int width = 640;
  int height = 480;
  int spp = 4;
  uint64_t seed = 0;
  Rgb paper = Rgb(1.0f, 1.0f, 1.0f);       // the canvas every look paints on (linear)
  Rgb background = Rgb(1.0f, 1.0f, 1.0f);  // colour where the camera sees no object (linear)
  float background_alpha = 0.0f;           // A where no object is seen: 0 (transparent) by default
  PixelFilter filter = PixelFilter::Tent;
  float filter_radius = 1.0f;              // half-width in pixels (box default 0.5, tent 1.0)
};

enum class CameraType { Perspective, Orthographic };

struct CameraDesc {
  CameraType type = CameraType::Perspective;
  Vec3f position = Vec3f(0.0f, 0.0f, 5.0f);
  Vec3f look_at = Vec3f::Zero();
  Vec3f up = Vec3f(0.0f, 1.0f, 0.0f);
  float fov_degrees = 40.0f;   // vertical field of view (perspective)
  float ortho_height = 2.0f;   // visible world height (orthographic)
  // glTF cameras may carry their own aspect ratio; the image size wins for
  // the horizontal extent but we keep it for `limner info`.
  std::optional<float> aspect_ratio;
  // A camera given by a full world matrix (glTF node): overrides position/look_at/up when set.
  std::optional<Mat4f> camera_to_world;
  std::string name;
  SourceLocation where;

  // Camera-to-world with the camera looking down −Z, +Y up (glTF convention).
  Mat4f to_world() const;
};

enum class LightType { Directional, Point, Spot, Ambient };

struct LightDesc {
  LightType type = LightType::Directional;
  std::string name;
  Rgb color = Rgb(1.0f, 1.0f, 1.0f);
  float intensity = 1.0f;
  Vec3f position = Vec3f::Zero();             // point, spot
  Vec3f direction = Vec3f(0.0f, -1.0f, 0.0f);  // directional, spot: the way the light travels (unit)
  float inner_cone_degrees = 0.0f;             // spot: full intensity inside (half-angle)
  float outer_cone_degrees = 45.0f;            // spot: zero outside (half-angle)
  bool cast_shadows = true;
  SourceLocation where;
};

struct ObjectDesc {
  std::string name;
  std::shared_ptr<const TriangleMesh> mesh;
  std::string mesh_source;  // "builtin:teapot", a file path, or "file.gltf#mesh/primitive"
  Mat4f transform = Mat4f::Identity();  // object to world
  std::string style;                    // key of `styles`; empty = the default look
  int subdivision = 0;                  // Loop subdivision level (0 = as given)
  SourceLocation where;
};

struct StyleDesc {
  std::string name;
  std::string look;   // "phong", "watercolor", "painterly", …
  Parameters params;  // the style's JSON object (the `look` key already read)
};

struct SceneDesc {
  std::string source;  // file the scene came from, or "builtin:demo"
  RenderSettings render;
  CameraDesc camera;
  std::vector<LightDesc> lights;
  std::vector<ObjectDesc> objects;
  std::vector<StyleDesc> styles;
  std::optional<Parameters> paints;  // named paints, read by the pigment module
  std::shared_ptr<JsonDocument> document;  // kept so Parameters stay valid and for --set

  const StyleDesc* find_style(const std::string& name) const;
};

}  // namespace limner
