#include "scene/scene_loader.h"

namespace limner {

// The built-in demo: the Newell teapot lit by a key light, as Lum & Ma's Fig. 10.
const char* demo_scene_json() {
  return R"json({
  "render": {"width": 640, "height": 480, "spp": 16, "paper": "#f7f1e3"},
  "camera": {"type": "perspective", "fov": 30, "position": [2.3, 2.0, 4.0], "look_at": [0.07, 0.45, 0]},
  "lights": [
    {"type": "directional", "direction": [0.45, -0.75, -0.5], "color": "#fff4e0", "intensity": 1.0},
    {"type": "ambient", "color": "#c8d4ff", "intensity": 0.18}
  ],
  "objects": [
    {"name": "teapot", "mesh": "builtin:teapot", "style": "porcelain"}
  ],
  "styles": {
    "porcelain": {"look": "phong", "diffuse_color": "#b5532f", "k_specular": 0.5, "shininess": 25}
  }
}
)json";
}

}  // namespace limner
