// The scene description: what a scene file (JSON, glTF, a mesh file) says,
// resolved into plain data with meshes loaded. Looks read their own
// parameters from `styles` through Parameters, so typos are still caught.
#pragma once

#include "core/color.h"
#include "core/error.h"
#include "core/math.h"
#include "core/parameters.h"
#include "geometry/triangle_mesh.h"
#include "material/material.h"

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace limner {

enum class PixelFilter { Box, Tent };

// The sheet the picture is painted on (docs/watercolor.md § Paper). It lives
// in image space, fixed while the camera and the objects move: its grain is a
// height field over the image's pixels (procedural, or an image file tiled over
// them), lit as a relief by its own light, and it is what the watercolor's
// granulation and dry brush respond to.
struct PaperDesc {
  float grain_size = 3.0f;   // procedural grain: feature size in pixels of the scene's image size
  uint32_t grain_seed = 0;   // picks another sheet
  int grain_octaves = 3;     // each half the size and amplitude of the previous
  std::string grain_image;   // non-empty: a grey image tiled over the pixels (absolute path) instead
  float relief = 0.12f;      // strength of the paper's own shading (0 = flat paper)
  float light_azimuth_degrees = 135.0f;   // the relief light, in the image plane from +x toward +y (up)
  float light_elevation_degrees = 45.0f;  // above the sheet
  SourceLocation where;
};

struct RenderSettings {
  int width = 640;
  int height = 480;
  int spp = 4;
  uint64_t seed = 0;
  Rgb paper = Rgb(1.0f, 1.0f, 1.0f);       // the canvas every look paints on (linear)
  Rgb background = Rgb(1.0f, 1.0f, 1.0f);  // colour where the camera sees no object (linear)
  // A where no object is seen, the background (the paper) composited behind
  // everything: 1 opaque, 0 transparent; unset = 1 when any object has a
  // painted look (watercolor, painterly: the paper is part of the picture), else 0.
  std::optional<float> background_alpha;
  PaperDesc paper_sheet;   // grain and relief of `paper` (used when `effects` is on)
  // The watercolor's media effects and the paper's grain and relief (docs/watercolor.md
  // § Paper and media); false gives Lum & Ma's look exactly, on flat paper.
  bool effects = true;
  PixelFilter filter = PixelFilter::Tent;
  float filter_radius = 1.0f;              // half-width in pixels (box default 0.5, tent 1.0)
  // Adaptive antialiasing (render/adaptive_sampling.h): spp / 16 samples in
  // every pixel first, then spp where the first pass differs from a
  // neighbour by more than the threshold (linear colour or alpha) or sees
  // an edge of an object, a crease or a depth jump.
  bool adaptive = true;
  float adaptive_threshold = 0.02f;
  // Subdivision by screen size (render/screen_dicing.h): an object is
  // subdivided no further than where its edges come to about this many
  // pixels, up to its `subdivision`; 0 takes every level as asked.
  float dicing_rate = 1.0f;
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

// Something a scene file holds that limner does not use. The application
// prints each kind once (library code never prints).
struct SceneWarning {
  std::string kind;     // e.g. "extension KHR_materials_sheen", "line primitives"
  std::string message;  // "FILE: what is ignored"
};

struct ObjectDesc {
  std::string name;
  std::shared_ptr<const TriangleMesh> mesh;
  // A mesh that deforms (a skin, morph targets): `mesh` is this frame's
  // shape and `rest_mesh` the mesh as the file stores it, with the same
  // triangles and vertex order; the looks prepare the rest mesh once and
  // shade the deformed one with it. Null for a rigid mesh.
  std::shared_ptr<const TriangleMesh> rest_mesh;
  int skin_joints = 0;    // joints of the skin deforming it (0: none)
  int morph_targets = 0;  // morph targets deforming it
  std::string mesh_source;  // "builtin:teapot", a file path, or "file.gltf#mesh/primitive"
  Mat4f transform = Mat4f::Identity();  // object to world
  std::string style;                    // key of `styles`; empty = the default look
  int subdivision = 0;                  // Loop subdivision level (0 = as given)
  // The file's material (glTF, Assimp); null for built-ins and meshes without
  // one, whose looks then paint their own colours.
  std::shared_ptr<const Material> material;
  SourceLocation where;
};

struct StyleDesc {
  std::string name;
  std::string look;   // "phong", "watercolor", "painterly", …
  Parameters params;  // the style's JSON object (the `look` key already read)
};

// An animation of an imported glTF file, for `limner info` and --animation.
struct ClipInfo {
  std::string file;
  int index = 0;
  std::string name;
  double start = 0.0, end = 0.0;  // seconds
  bool playing = false;           // sampled for this scene
};

struct SceneDesc {
  std::string source;  // file the scene came from, or "builtin:demo"
  RenderSettings render;
  CameraDesc camera;
  std::vector<LightDesc> lights;
  std::vector<ObjectDesc> objects;
  std::vector<StyleDesc> styles;
  std::optional<Parameters> paints;  // named paints, read by the pigment module
  // The imported files' cameras (what `camera`: NAME | INDEX picks from) and
  // clips, and how the camera in use was chosen ("scene", "file", "automatic").
  std::vector<CameraDesc> file_cameras;
  std::vector<ClipInfo> clips;
  std::string camera_source;
  std::vector<SceneWarning> warnings;  // one per kind
  std::shared_ptr<JsonDocument> document;  // kept so Parameters stay valid and for --set

  const StyleDesc* find_style(const std::string& name) const;
};

}  // namespace limner
