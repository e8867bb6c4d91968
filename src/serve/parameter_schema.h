// The preview's parameter panels (issue 6, the "schema" of GET /api/scene in
// the serve HTTP contract): every value `limner render` reads from a scene
// document, with its type, default, current value, hard limits, slider
// range, choices, a one-line description and whether changing it re-runs
// view-independent preparation.
//
// The list is not kept by hand and the loader is not run to find it: the
// document is walked with the parameter declarations (look/parameter_tables.h),
// each object's table in declaration order, array elements and styles (by
// their look) one by one, absent optional objects opened up with their keys
// listed (value null); the keys of a kind other than the object's (a diffuse
// layer's k_ambient) are left out. The document is loaded once, as
// `limner render` loads it, only to refuse one that does not render.
//
// Entry (one JSON object per editable value, in the declarations' order):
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
// "units" is there where the declaration gives units. What it cannot list:
// the keys of an absent `lights` array (the default lights are not in the
// document) and of the default look (objects without a style). A default the
// reader derives from other values (a layer's texture seed, painterly's
// diffuse_color) is null; the description says what it is.
#pragma once

#include "core/json_document.h"
#include "core/preparation_cache.h"

#include <memory>

namespace limner {

// Throws limner::Error (BadInput) when `document` does not load; the
// document is not changed. The check's imports and brushes are kept in
// `cache` (the session's) when it is not null.
Json build_parameter_schema(const std::shared_ptr<JsonDocument>& document, PreparationCache* cache = nullptr);

// A copy of `document` in which every watercolor style without `layers` has
// its two built-in layers written out (default_watercolor_layers_json()), so
// that a preview can edit them; it renders the same pixels. Other styles and
// anything that is not a JSON object are copied unchanged.
std::shared_ptr<JsonDocument> make_watercolor_layers_explicit(const JsonDocument& document);

}  // namespace limner
