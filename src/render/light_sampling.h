// The light reaching a surface point from every light of the scene, with one
// shadow ray per non-ambient light. Shared by the renderer and the
// visibility-only baseline so both trace exactly the same rays.
#pragma once

#include "look/shading_point.h"
#include "render/render_scene.h"

#include <vector>

namespace limner {

// Fills `samples` (one per light, in scene order) for point P whose geometric
// normal, turned toward the viewer, is `Ng_facing`. Returns the number of shadow rays traced.
int sample_lights(const RenderScene& scene, const Vec3f& P, const Vec3f& Ng_facing, std::vector<LightSample>& samples);

}  // namespace limner
