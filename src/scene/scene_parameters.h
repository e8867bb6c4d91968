// The scene description's own parameters, declared once (core/parameter_table.h):
// the top level, render (and its paper), camera, lights, objects, transforms,
// import, assign, animation and paints. The readers in scene_loader.cpp and
// animation.cpp read through them; docs/scene-format.md, docs/watercolor.md
// § Paper and docs/animation.md document them (a test checks both ways).
#pragma once

#include "core/parameter_table.h"

#include <vector>

namespace limner {

const ParameterTable& render_parameter_table();
const ParameterTable& paper_parameter_table();
const ParameterTable& paper_grain_parameter_table();
const ParameterTable& paper_relief_parameter_table();
const ParameterTable& camera_parameter_table();
const ParameterTable& light_parameter_table();
const ParameterTable& object_parameter_table();
const ParameterTable& transform_parameter_table();  // at objects[].transform; the same keys for import and assign
const ParameterTable& import_parameter_table();
const ParameterTable& assign_parameter_table();
const ParameterTable& animation_parameter_table();
const ParameterTable& animation_track_parameter_table();

// Every table above, with the top level's and the transform at each place it is read.
std::vector<ParameterTable> scene_parameter_tables();

}  // namespace limner
