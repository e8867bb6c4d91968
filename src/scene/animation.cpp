#include "scene/animation.h"

#include "core/check.h"
#include "core/parameters.h"
#include "scene/scene_parameters.h"

#include <cmath>
#include <sstream>

namespace limner {

namespace {

// The JSON pointer a dotted path reached in `root`, after apply_override has
// checked and written it (so every part exists): numbers index arrays,
// anything else names a key.
JsonPointer pointer_of_path(const Json& root, const std::string& path) {
  JsonPointer pointer;
  const Json* node = &root;
  for (const std::string& segment : split_dotted_path(path)) {
    if (node->is_array()) {
      const size_t index = std::stoul(segment);
      LIMNER_CHECK(index < node->size(), "animation path '" + path + "' was not written");
      pointer = pointer / index;
      node = &(*node)[index];
    } else {
      LIMNER_CHECK(node->is_object() && node->contains(segment), "animation path '" + path + "' was not written");
      pointer = pointer / segment;
      node = &(*node)[segment];
    }
  }
  return pointer;
}

std::string frame_text(double frame) {
  std::ostringstream text;
  text << frame;
  return text.str();
}

}  // namespace

uint32_t Animation::sample_frame(int frame) const {
  return sample_pattern == SamplePattern::PerFrame ? uint32_t(frame) : 0u;
}

Animation read_animation(const std::shared_ptr<JsonDocument>& document) {
  Animation animation;
  if (!document->root().is_object() || !document->root().contains("animation")) return animation;
  const Parameters root(document, JsonPointer());
  const Parameters block = root.child("animation");
  animation.declared = true;

  block.accept("frames");
  if (block.has("frames")) {
    const Json& frames = block.get_json("frames");
    const bool well_formed = frames.is_array() && frames.size() == 2 && frames[0].is_number_integer() &&
                             frames[1].is_number_integer();
    if (!well_formed) block.fail("frames", "frames must be [first, last], two integers, e.g. [1, 48]");
    const long long first = frames[0].get<long long>(), last = frames[1].get<long long>();
    if (first > last) block.fail("frames", "the first frame must not come after the last");
    if (first < -1000000000LL || last > 1000000000LL) block.fail("frames", "frame numbers must lie within ±1e9");
    animation.first_frame = int(first);
    animation.last_frame = int(last);
  }
  const ParameterTable& keys = animation_parameter_table();
  animation.fps = read_number(block, keys["fps"]);
  const std::string pattern = read_choice(block, keys["sample_pattern"]);
  animation.sample_pattern = pattern == "per_frame" ? SamplePattern::PerFrame : SamplePattern::Fixed;
  block.accept("clip");
  if (block.has("clip")) {
    const Json& clip = block.get_json("clip");
    animation.clip.where = block.location("clip");
    if (clip.is_number_integer() && clip.get<long long>() >= 0 && clip.get<long long>() < 1000000) {
      animation.clip.kind = ClipChoice::Kind::Index;
      animation.clip.index = clip.get<int>();
    } else if (clip.is_string() && clip.get<std::string>() == "all") {
      animation.clip.kind = ClipChoice::Kind::All;
    } else if (clip.is_string() && !clip.get<std::string>().empty()) {
      animation.clip.kind = ClipChoice::Kind::Name;
      animation.clip.name = clip.get<std::string>();
    } else {
      block.fail("clip", "clip must be the name of an imported glTF animation, its index (0, 1, …) or \"all\"");
    }
  }

  if (block.has("tracks")) {
    const std::vector<Parameters> tracks = block.child_array("tracks");
    for (size_t t = 0; t < tracks.size(); ++t) {
      const Parameters& p = tracks[t];
      const std::string path = p.require_string("path");
      if (path == "animation" || path.rfind("animation.", 0) == 0)
        p.fail("path", "a track cannot animate the animation block itself");
      if (path.find('=') != std::string::npos)
        p.fail("path", "a track's path is a dotted key path such as objects.0.transform.rotate, without '='");
      const Interpolation interpolation =
          parse_interpolation(read_choice(p, animation_track_parameter_table()["interpolation"]), p.location("interpolation"));
      p.accept("keys");
      if (!p.has("keys")) p.fail("keys", "a track needs \"keys\": [[frame, value], ...]");
      const Json& keys = p.get_json("keys");
      if (!keys.is_array() || keys.empty()) p.fail("keys", "keys must be a non-empty array of [frame, value] pairs");
      std::vector<Keyframe> keyframes;
      for (size_t k = 0; k < keys.size(); ++k) {
        Keyframe key;
        key.where = document->locate(p.pointer() / "keys" / k);
        const Json& pair = keys[k];
        if (!pair.is_array() || pair.size() != 2 || !pair[0].is_number())
          throw_input_error(key.where, "a key must be [frame, value], e.g. [1, 0.5] or [24, [0, 90, 0]]");
        key.frame = pair[0].get<double>();
        // The range of frame numbers (animation.frames, --frames): a key beyond it could never be reached.
        if (!(std::abs(key.frame) <= 1e9)) throw_input_error(key.where, "a key's frame must lie within ±1e9");
        key.value = pair[1];
        keyframes.push_back(std::move(key));
      }
      p.finish();
      animation.tracks.push_back(AnimationTrack{path, KeyframeTrack(std::move(keyframes), interpolation), p.location(), int(t)});
    }
  }
  block.finish();
  return animation;
}

void apply_animation(JsonDocument& document, const Animation& animation, double frame) {
  for (const AnimationTrack& track : animation.tracks) {
    const Json value = track.keys.evaluate(frame);
    try {
      apply_override(document, track.path + "=" + value.dump());
    } catch (const Error& error) {
      throw_input_error(track.where, "animation track " + std::to_string(track.index) + " (path '" + track.path +
                                         "'): " + error.message());
    }
    SourceLocation origin = track.where;
    origin.path.clear();
    document.mark_override(pointer_of_path(document.root(), track.path),
                           origin.str() + " (animation track " + std::to_string(track.index) + " at frame " +
                               frame_text(frame) + ")");
  }
}

}  // namespace limner
