// Adaptive antialiasing (issue 16): a first pass takes a few samples in every
// pixel; only pixels whose first samples differ from their neighbours' (or
// among themselves) get every sample. A non-photorealistic image is smooth
// almost everywhere, so most pixels stop after the first pass.
//
// Deterministic for any thread count: the decision for a pixel reads only
// the finished first pass (its own and its 8 neighbours' results), and a
// refined pixel is rendered again from scratch with the full sampler, so it
// is exactly the pixel a uniform render gives.
#pragma once

#include "core/math.h"
#include "io/image_buffer.h"
#include "scene/scene_desc.h"

#include <cstdint>
#include <vector>

namespace limner {

// What a pixel's first samples saw, for the refinement decision.
struct PixelProbe {
  int object = -1;        // the object the first hitting sample saw; -1 none
  bool mixed = false;     // its samples saw different objects, or some missed
  Vec3f N = Vec3f::Zero();  // the shading normal of the first hit
  float distance = 0.0f;  // camera distance of the first hit
};

// Samples per pixel of the first pass: spp / 16, at least 1; spp itself when
// adaptive sampling is off or spp is too small to gain from it.
int first_pass_spp(const RenderSettings& settings);

// Whether each pixel (row-major) needs every sample: its first samples saw
// different objects or missed some; or, against any of its 8 neighbours, a
// different object, a colour or alpha difference above `threshold`, normals
// more than 25° apart or a depth jump of more than 5 %. `film` holds the
// first pass's colour in its channels 0–3.
std::vector<uint8_t> pixels_to_refine(const ImageBuffer& film, const std::vector<PixelProbe>& probes, float threshold);

}  // namespace limner
