// The film's channels by name (film_layout.h), and the AOV names a scene
// offers (renderer.h: builtin_aov_channels, available_aov_names, check_aov_names).
#include "render/film_layout.h"

#include "core/json_document.h"
#include "render/cryptomatte.h"
#include "render/frame_passes.h"
#include "render/renderer.h"
#include "render/scene_lines.h"

#include <algorithm>

namespace limner {

namespace {

struct BuiltinAovInfo {
  const char* name;
  AovChannel::Kind kind;
  BuiltinAov which;
};

constexpr BuiltinAovInfo kBuiltinAovs[] = {
    {"N", AovChannel::Kind::Vector, BuiltinAov::N},   {"P", AovChannel::Kind::Vector, BuiltinAov::P},
    {"Z", AovChannel::Kind::Scalar, BuiltinAov::Z},   {"uv", AovChannel::Kind::UV, BuiltinAov::uv},
    {"objectid", AovChannel::Kind::Scalar, BuiltinAov::objectid},
};

}  // namespace

// What names an object in a Cryptomatte layer: the object's name; for
// materials the file's material, else the style that paints it.
std::string cryptomatte_name(const std::string& layer, const RenderObject& object) {
  const ObjectDesc& desc = *object.prepared.desc;
  if (layer == "CryptoObject") return desc.name;
  if (desc.material && !desc.material->name.empty()) return desc.material->name;
  return desc.style.empty() ? std::string("default") : desc.style;
}

FilmLayout make_film_layout(const RenderScene& scene, const std::vector<std::string>& aovs) {
  FilmLayout layout;
  layout.channel_names = {"R", "G", "B", "A"};
  std::map<const Look*, AovLayout> look_layouts;
  for (const Look* look : scene.looks()) {
    const AovLayout& aovs = look_layouts.emplace(look, AovLayout(look->aov_channels())).first->second;
    layout.look_requests.emplace(look, AovRequest(aovs));
  }
  for (const std::string& name : aovs) {
    bool found = false;
    for (const BuiltinAovInfo& info : kBuiltinAovs) {
      if (name != info.name) continue;
      AovChannel channel{info.name, info.kind};
      AovRoute route;
      route.builtin = true;
      route.which = info.which;
      route.components = channel.components();
      route.first_channel = int(layout.channel_names.size());
      for (const std::string& channel_name : channel.channel_names()) layout.channel_names.push_back(channel_name);
      layout.routes.push_back(route);
      found = true;
    }
    if (found) continue;
    if (name == kMotionAov) {
      layout.motion_channel = int(layout.channel_names.size());
      for (const char* axis : {".X", ".Y", ".Z", ".W"}) layout.channel_names.push_back(name + axis);
      continue;
    }
    if (is_cryptomatte_layer(name)) {
      CryptomatteRoute route{name, int(layout.channel_names.size()), {}};
      for (const RenderObject& object : scene.objects()) route.object_ids.push_back(cryptomatte_id(cryptomatte_name(name, object)));
      for (const std::string& channel_name : cryptomatte_channel_names(name)) layout.channel_names.push_back(channel_name);
      layout.cryptomatte.push_back(std::move(route));
      continue;
    }
    if (name == "lines.alpha" || name == "lines.type") {
      (name == "lines.alpha" ? layout.line_alpha_channel : layout.line_type_channel) = int(layout.channel_names.size());
      layout.channel_names.push_back(name);
      continue;
    }
    // A look's AOV: one film channel set shared by every look that provides it.
    const int first_channel = int(layout.channel_names.size());
    int components = 0;
    for (const Look* look : scene.looks()) {
      const AovLayout& aovs = look_layouts.at(look);
      if (!aovs.has(name)) continue;
      const AovSlot slot = aovs.slot(name);
      AovRoute route;
      route.look = look;
      route.source_offset = layout.look_requests.at(look).ask(slot);
      route.components = slot.components;
      route.first_channel = first_channel;
      layout.routes.push_back(route);
      if (components == 0) {
        components = slot.components;
        for (const std::string& channel_name : aovs.channels()[size_t(slot.index)].channel_names())
          layout.channel_names.push_back(channel_name);
      }
    }
  }
  return layout;
}

std::vector<AovChannel> builtin_aov_channels() {
  std::vector<AovChannel> channels;
  for (const BuiltinAovInfo& info : kBuiltinAovs) channels.push_back({info.name, info.kind});
  return channels;
}

std::vector<std::string> available_aov_names(const RenderScene& scene) {
  std::vector<std::string> names;
  for (const BuiltinAovInfo& info : kBuiltinAovs) names.push_back(info.name);
  names.push_back(kMotionAov);
  for (const std::string& layer : cryptomatte_layer_names()) names.push_back(layer);
  for (const Look* look : scene.looks())
    for (const AovChannel& channel : look->aov_channels())
      if (std::find(names.begin(), names.end(), channel.name) == names.end()) names.push_back(channel.name);
  for (const std::string& name : frame_pass_aov_names(scene)) names.push_back(name);
  if (scene_has_lines(scene))
    for (const AovChannel& channel : line_aov_channels()) names.push_back(channel.name);
  return names;
}

void check_aov_names(const RenderScene& scene, const std::vector<std::string>& names, const SourceLocation& where) {
  const std::vector<std::string> available = available_aov_names(scene);
  for (const std::string& name : names) {
    if (std::find(available.begin(), available.end(), name) != available.end()) continue;
    std::string message = "unknown AOV '" + name + "'";
    const std::string suggestion = closest_match(name, available);
    if (!suggestion.empty()) message += " — did you mean '" + suggestion + "'?";
    message += " (available:";
    for (const std::string& candidate : available) message += " " + candidate;
    throw_input_error(where, message + ")");
  }
}

}  // namespace limner
