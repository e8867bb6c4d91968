// The preview's parameter panels (issue 6, the "schema" of GET /api/scene in
// the serve HTTP contract): every value `limner render` reads from a scene
// document, with its type, default, current value, hard limits, slider
// range, choices, a one-line description and whether changing it re-runs
// view-independent preparation.
//
// The list is not kept by hand: the document is loaded as `limner render`
// loads it (load_scene_document, then create_look for every style) with a
// ParameterRecorder active (core/parameter_recorder.h), so it holds exactly
// the keys the readers read, with the fallbacks and limits they use.
// Optional nested objects that are absent (a layer's texture, gain_before,
// edge_softening, orientation, depth_cue, uv, the camera, a transform …) hide
// their keys, so they are added as {} to a scratch copy and the load is
// recorded again, to a fixpoint; an addition that makes the load fail is left
// out. Descriptions, slider ranges and geometry flags come from
// the parameter declarations (look/parameter_tables.h).
//
// Entry (one JSON object per editable value, in the order the readers read them):
//   {"path": JSON pointer into the document, "group": the pointer of the object holding it,
//    "key", "type": number | integer | boolean | choice | string | color | vec3 | vec2 |
//                   paint | json | object,
//    "default": what is used when the key is absent (colours "#rrggbb" sRGB; null: none),
//    "value": the value in the document, or null when absent,
//    "min", "max": hard limits (only when the reader has them),
//    "slider_min", "slider_max", "step": always for number and integer (slider_min < slider_max),
//    "choices": for choice,
//    "description": one line,
//    "geometry": bool,
//    "switches_kind": true, "common_keys": [keys] (only on a choice that decides
//        which other keys its object may hold: a style's look, a light's type, a
//        layer's kind, a brush layer's lighting, painterly compositing; the keys
//        every choice accepts, the choice's own included. Changing it keeps
//        those and drops the rest, or the old kind's keys are unknown keys),
//    "animated": bool, "animation_tracks": [indices into animation.tracks]
//        (only when animated: a track sets the key, an object above it or a
//        part of it, at the frame the preview shows, so an edit of it shows
//        nothing there)}
// An "object" entry stands for an optional nested object: "value" is the
// object or null when absent; the keys inside it are listed either way.
//
// What it cannot list: the keys of an absent `lights` array (the default
// lights are not in the document) and of the default look (objects without a
// style); keys a reader reads only in another mode (a diffuse layer's
// k_ambient, painterly base_paint without "compositing": "km") appear once
// the document is in that mode.
#pragma once

#include "core/json_document.h"

#include <memory>

namespace limner {

// Throws limner::Error (BadInput) when `document` does not load; the
// document is not changed.
Json build_parameter_schema(const std::shared_ptr<JsonDocument>& document);

// A copy of `document` in which every watercolor style without `layers` has
// its two built-in layers written out (default_watercolor_layers_json()), so
// that a preview can edit them; it renders the same pixels. Other styles and
// anything that is not a JSON object are copied unchanged.
std::shared_ptr<JsonDocument> make_watercolor_layers_explicit(const JsonDocument& document);

}  // namespace limner
