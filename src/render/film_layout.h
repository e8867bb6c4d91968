// The film's channels for one render, by name: R, G, B, A, then each AOV
// asked for — the renderer's own (N, P, Z, uv, objectid), `motion`,
// Cryptomatte layers, the line layer's and the looks' — and, for a look's
// AOV, the slot of each look that fills it (look/aov_slots.h): the looks
// write by slot, and this maps their names to the film's channels.
#pragma once

#include "look/aov_slots.h"
#include "render/render_scene.h"

#include <map>
#include <string>
#include <vector>

namespace limner {

enum class BuiltinAov { N, P, Z, uv, objectid };

// Where one requested AOV's values come from and which film channels they fill.
struct AovRoute {
  bool builtin = false;
  BuiltinAov which = BuiltinAov::N;
  const Look* look = nullptr;  // for a look's AOV
  int source_offset = 0;       // into ShadeResult::aov_values
  int components = 1;
  int first_channel = 0;       // film channel of the first component
};

// A Cryptomatte layer's film channels and the ID of each object in it.
struct CryptomatteRoute {
  std::string layer;
  int first_channel = 0;
  std::vector<float> object_ids;
};

// The `motion` AOV (Blender's Vector pass layout, in pixels with y up):
// X, Y = where the point was in the previous frame minus where it is;
// Z, W = where it is minus where it will be in the next frame.
inline constexpr const char* kMotionAov = "motion";

struct FilmLayout {
  std::vector<std::string> channel_names;
  std::vector<AovRoute> routes;
  std::vector<CryptomatteRoute> cryptomatte;
  int motion_channel = -1;
  // What the film asks of each look: only its AOVs asked for are stored (look/aov_slots.h).
  std::map<const Look*, AovRequest> look_requests;
  int line_alpha_channel = -1, line_type_channel = -1;  // filled by the line layer after the tiles
};

// The channels of a film carrying `aovs` for `scene`, and where each comes from.
FilmLayout make_film_layout(const RenderScene& scene, const std::vector<std::string>& aovs);

// What names an object in a Cryptomatte layer (the manifest's names).
std::string cryptomatte_name(const std::string& layer, const RenderObject& object);

}  // namespace limner
