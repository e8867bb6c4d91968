// Every declared parameter table of limner (core/parameter_table.h): the
// scene's, and for each look its style's keys (with `look` and the line
// layer every look can draw), its nested objects and its media effects. The
// preview's schema, the Python and Blender panels and the docs check read
// this list; the readers read their own tables.
#pragma once

#include "core/parameter_table.h"

#include <string_view>
#include <vector>

namespace limner {

const std::vector<ParameterTable>& all_parameter_tables();

// The table of the object at `scope` (a pattern, "watercolor:layers[]"), or nullptr.
const ParameterTable* find_parameter_table(std::string_view scope);

// The declaration of the key at `pattern` ("render.spp", "painterly:strokes.size"), or nullptr.
const ParameterSpec* find_parameter_spec(std::string_view pattern);

}  // namespace limner
