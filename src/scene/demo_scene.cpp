#include "scene/scene_loader.h"

namespace limner {

// The built-in demo: the Newell teapot as a watercolor (Lum & Ma 2001,
// Fig. 11): a warm diffuse wash, left as bare paper in the highlight, under a
// cool unlit wash whose thickness has a gain for a hand-painted transition.
// The texture sizes are the defaults, fractions of the teapot's size.
const char* demo_scene_json() {
  return R"json({
  "render": {"width": 640, "height": 480, "spp": 16, "paper": "#f7f1e3"},
  "camera": {"type": "perspective", "fov": 30, "position": [2.3, 2.0, 4.0], "look_at": [0.07, 0.45, 0]},
  "lights": [
    {"type": "directional", "direction": [0.45, -0.75, -0.5], "color": "#fff4e0", "intensity": 1.0},
    {"type": "ambient", "color": "#c8d4ff", "intensity": 0.18}
  ],
  "objects": [
    {"name": "teapot", "mesh": "builtin:teapot", "subdivision": 2, "style": "watercolor"}
  ],
  "styles": {
    "watercolor": {"look": "watercolor", "layers": [
      {"kind": "diffuse", "paint": "brilliant_orange", "k_diffuse": 0.45, "k_specular": 1.0, "shininess": 8,
       "texture": {"follow": "max", "strength": 0.5}},
      {"kind": "unlit", "paint": "french_ultramarine", "k_ambient": 1.2, "thickness_gain": {"gain": 0.65, "bias": 0.35},
       "texture": {"follow": "min", "strength": 0.5}}
    ]}
  }
}
)json";
}

}  // namespace limner
