// A scene's `animation` block: its frame range, its rate, and keyframe tracks
// that animate any value of the scene by the dotted path `--set` uses:
//
//   "animation": {
//     "frames": [1, 48], "fps": 24,
//     "sample_pattern": "fixed",          // or "per_frame"
//     "clip": "Walk",                     // imported glTF animation: NAME, INDEX or "all"
//     "tracks": [{"path": "objects.0.transform.rotate",
//                 "keys": [[1, [0, 0, 0]], [49, [0, 360, 0]]],
//                 "interpolation": "linear"}]}
//
// A frame is made by writing every track's value into a copy of the scene
// document and then reading it as any scene is read, so an animated value
// reaches exactly what `--set` reaches and passes the same checks; an error
// about it names the track and the frame. The format is documented in
// docs/animation.md.
#pragma once

#include "core/json_document.h"
#include "scene/keyframe_track.h"

#include <memory>
#include <string>
#include <vector>

namespace limner {

// Whether the pixel samples change from frame to frame. Fixed (the default)
// keeps the sample positions of every frame the same, so whatever does not
// move renders to the same pixels in every frame (no crawling edges on a
// still background); per_frame decorrelates them (noise that averages out
// when frames are blended).
enum class SamplePattern { Fixed, PerFrame };

struct AnimationTrack {
  std::string path;  // dotted, as --set takes it
  KeyframeTrack keys;
  SourceLocation where;  // the track in the scene file
  int index = 0;         // in animation.tracks
};

// Which of an imported glTF file's animations (clips) play: by default the
// file's clips together when they move different nodes (one action per
// object, as Blender exports them) and only the first when several move the
// same nodes (alternative takes: walk, run…); or the one named or numbered;
// or all of them at once.
struct ClipChoice {
  enum class Kind { Default, All, Index, Name } kind = Kind::Default;
  int index = 0;
  std::string name;
  SourceLocation where;
};

struct Animation {
  bool declared = false;  // the scene has an `animation` block
  int first_frame = 1;
  int last_frame = 1;
  double fps = 24.0;
  SamplePattern sample_pattern = SamplePattern::Fixed;
  std::vector<AnimationTrack> tracks;
  ClipChoice clip;  // `clip`: NAME | INDEX | "all"

  // The time of `frame`: frame f is f/fps seconds, as Blender exports and imports glTF.
  double seconds(double frame) const { return frame / fps; }
  int frame_count() const { return last_frame - first_frame + 1; }
  // The value of RenderOptions::frame for `frame` (0 for a fixed pattern).
  uint32_t sample_frame(int frame) const;
};

// Reads the document's `animation` block (absent: frames [1, 1], 24 fps, no
// tracks). Unknown keys, malformed keys and bad values are BadInput errors at
// their location. Track paths are checked when a frame is applied.
Animation read_animation(const std::shared_ptr<JsonDocument>& document);

// Writes every track's value at `frame` into `document`. A path that does not
// exist is a BadInput error at the track; values written are marked as coming
// from the track at that frame, so later errors about them name it.
void apply_animation(JsonDocument& document, const Animation& animation, double frame);

}  // namespace limner
